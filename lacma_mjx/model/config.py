"""``ModelConfig``: every size and switch of the LACMA transformer, in one frozen dataclass.

The config is plain data so it can travel with a checkpoint (``to_json``) and be compared on
load (``from_json`` + ``==`` or ``fingerprint``): a checkpoint of another architecture is then
a clear error, not a shape mismatch deep inside flax.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from collections.abc import Mapping
from typing import Any

from lacma_mjx.scenes.catalog import NUM_CLASSES

MA_CONDITIONS = ("none", "gumbel", "labels")
# which previous-action tokens the multimodal encoder's step rows see (masks.attention_mask):
# "previous" = E.T.'s (num_input_actions=1: frame t sees a_{t-1} only), "all" = a_0..a_{t-1}
ACTION_ATTENTIONS = ("previous", "all")
# what a serialised config without ``action_attention`` gets: it was written before the
# field existed, when every model was trained with the wide mask
LEGACY_ACTION_ATTENTION = "all"
# 420 = len(lacma_mjx.data.vocab.Vocab.from_grammar()); trainers pass len(vocab) explicitly.
DEFAULT_VOCAB_SIZE = 420


@dataclasses.dataclass(frozen=True)
class ModelConfig:
    """Sizes and switches of ``LacmaModel``.

    Ablations of the paper's table "ablation" map to (contrastive, ma_head, ma_condition):
    E.T. = (False, False, "none"); +L_CL = (True, False, "none"); Gumbel MA without L_CL =
    (False, True, "gumbel"); L_CL + DP-labelled MA = (True, True, "labels"); LACMA =
    (True, True, "gumbel").
    """

    vocab_size: int = DEFAULT_VOCAB_SIZE
    num_actions: int = 13
    num_classes: int = NUM_CLASSES
    num_meta_actions: int = 10  # MA set "paper"; "lacma_code" has 12
    d_model: int = 768
    lang_layers: int = 2
    mm_layers: int = 2
    num_heads: int = 12
    ff_dim: int = 768
    dropout: float = 0.1
    vis_dropout: float = 0.3
    image_size: int = 64
    # CNN: three 3x3 stride-2 convs (so image_size must be divisible by 8), then a 1x1 conv
    # average-pool the input frame by this factor first (the cpu preset's 2 quarters the CNN's
    # work: 64x64 frames enter the convs at 32x32)
    input_pool: int = 1
    cnn_channels: tuple[int, int, int] = (32, 64, 128)
    cnn_out_channels: int = 32
    norm_groups: int = 8  # GroupNorm groups in the CNN (must divide every CNN width)
    use_seg: bool = True  # class segmentation through a learned class embedding
    seg_embed_dim: int = 8
    max_depth_m: float = 5.0
    contrastive: bool = True
    contrastive_dim: int = 512
    ma_head: bool = True
    ma_condition: str = "gumbel"
    gumbel_tau: float = 1.0
    max_len: int = 2048  # largest L + T (positions of the multimodal sequence)
    # action tokens a step's rows attend to (ACTION_ATTENTIONS): "previous" = E.T.'s mask
    # (frame t sees the previous action a_{t-1} only), "all" = every previous action
    action_attention: str = "previous"

    def __post_init__(self) -> None:
        def positive(*names: str) -> None:
            for n in names:
                v = getattr(self, n)
                if not isinstance(v, int) or isinstance(v, bool) or v <= 0:
                    raise ValueError(f"ModelConfig.{n} must be a positive int, got {v!r}")

        positive("vocab_size", "num_actions", "num_classes", "d_model", "lang_layers",
                 "mm_layers", "num_heads", "ff_dim", "image_size", "cnn_out_channels",
                 "norm_groups", "contrastive_dim", "max_len", "input_pool")
        if self.use_seg:
            positive("seg_embed_dim")
        if self.ma_head:
            positive("num_meta_actions")
        if self.d_model % self.num_heads:
            raise ValueError(f"ModelConfig.d_model ({self.d_model}) must be divisible by "
                             f"num_heads ({self.num_heads})")
        if self.d_model % 2:
            raise ValueError(f"ModelConfig.d_model ({self.d_model}) must be even "
                             "(sinusoidal positions pair sin/cos)")
        for n in ("dropout", "vis_dropout"):
            v = getattr(self, n)
            if not 0.0 <= v < 1.0:
                raise ValueError(f"ModelConfig.{n} must be in [0, 1), got {v!r}")
        if self.image_size % (8 * self.input_pool):
            raise ValueError(f"ModelConfig.image_size ({self.image_size}) must be divisible by "
                             f"8 x input_pool = {8 * self.input_pool} (pooling, then three "
                             "stride-2 convs)")
        if len(self.cnn_channels) != 3 or any(int(c) <= 0 for c in self.cnn_channels):
            raise ValueError(f"ModelConfig.cnn_channels must be 3 positive ints, got "
                             f"{self.cnn_channels!r}")
        object.__setattr__(self, "cnn_channels", tuple(int(c) for c in self.cnn_channels))
        for c in (*self.cnn_channels, self.cnn_out_channels):
            if c % self.norm_groups:
                raise ValueError(f"ModelConfig.norm_groups ({self.norm_groups}) must divide "
                                 f"every CNN width {(*self.cnn_channels, self.cnn_out_channels)}")
        if not self.max_depth_m > 0:
            raise ValueError(f"ModelConfig.max_depth_m must be > 0, got {self.max_depth_m!r}")
        if self.ma_condition not in MA_CONDITIONS:
            raise ValueError(f"ModelConfig.ma_condition must be one of {MA_CONDITIONS}, got "
                             f"{self.ma_condition!r}")
        if self.ma_condition != "none" and not self.ma_head:
            raise ValueError(f"ModelConfig.ma_condition={self.ma_condition!r} conditions on the "
                             "meta-action head: set ma_head=True (or ma_condition='none')")
        if not self.gumbel_tau > 0:
            raise ValueError(f"ModelConfig.gumbel_tau must be > 0, got {self.gumbel_tau!r}")
        if self.action_attention not in ACTION_ATTENTIONS:
            raise ValueError(f"ModelConfig.action_attention must be one of {ACTION_ATTENTIONS}, "
                             f"got {self.action_attention!r}")

    # ------------------------------------------------------------------ serialisation
    def to_json(self) -> dict[str, Any]:
        """JSON-ready dict (tuples become lists); ``from_json`` inverts it."""
        d = dataclasses.asdict(self)
        d["cnn_channels"] = list(self.cnn_channels)
        return d

    @classmethod
    def from_json(cls, d: Mapping[str, Any] | str) -> ModelConfig:
        """From ``to_json``'s dict or its JSON text; unknown keys are an error (a config
        written by another version of the model), missing keys take the defaults -- except
        ``action_attention``: a config without it was written before the field existed, by a
        model trained with the wide mask, so it gets ``LEGACY_ACTION_ATTENTION`` ("all"), not
        the default "previous", and the model behaves as trained."""
        if isinstance(d, str):
            d = json.loads(d)
        names = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - names)
        if unknown:
            raise ValueError(f"ModelConfig.from_json: unknown fields {unknown}")
        kw = dict(d)
        kw.setdefault("action_attention", LEGACY_ACTION_ATTENTION)
        if "cnn_channels" in kw:
            kw["cnn_channels"] = tuple(kw["cnn_channels"])
        return cls(**kw)

    @property
    def fingerprint(self) -> str:
        """sha256 of the sorted JSON: equal iff the configs are equal."""
        text = json.dumps(self.to_json(), sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()


PRESETS: dict[str, dict[str, Any]] = {
    # paper sizes (E.T./LACMA): 768-d, 2 language + 2 multimodal layers, 12 heads, FF 768
    "gpu": dict(d_model=768, lang_layers=2, mm_layers=2, num_heads=12, ff_dim=768,
                contrastive_dim=512, cnn_channels=(32, 64, 128), cnn_out_channels=32),
    # small enough that a CPU trains it on a small episode set in minutes
    "cpu": dict(d_model=64, lang_layers=1, mm_layers=1, num_heads=4, ff_dim=128,
                contrastive_dim=64, cnn_channels=(16, 32, 32), cnn_out_channels=16, input_pool=2),
}


def model_preset(name: str, **overrides: Any) -> ModelConfig:
    """``ModelConfig`` of preset ``name`` ("gpu" = paper sizes, "cpu" = small), with
    ``overrides`` (e.g. ``vocab_size=len(vocab)``, ``ma_condition="none"``) applied."""
    if name not in PRESETS:
        raise ValueError(f"unknown model preset {name!r}; expected one of {sorted(PRESETS)}")
    return ModelConfig(**{**PRESETS[name], **overrides})
