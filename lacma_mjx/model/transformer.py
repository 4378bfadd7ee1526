"""The LACMA transformer (E.T. backbone + contrastive projection + meta-action head), Flax linen.

Data flow for a batch (``docs/TRAINING_DATA.md`` keys)::

    lang [B,L] -> LanguageEncoder (embed + sinusoid + LN, lang_layers, language-only mask)
               -> lang_out [B,L,d]
    rgb/depth/seg [B,T,H,W] -> VisualEncoder (CNN, GroupNorm) -> frames [B,T,d]
    actions [B,T] -> shift right (start token) -> action embeddings [B,T,d]
    [lang_out, frames, prev actions] + sinusoid positions -> LN -> mm_layers (mask of
        ``masks.attention_mask``; by default E.T.'s: frame t sees the previous action
        a_{t-1} only, ``ModelConfig.action_attention``) -> z_v = outputs at the frame
        positions [B,T,d]
    z_v -> heads: action (tied, optionally conditioned on a meta-action), object class,
        meta-action + boundary, progress; contrastive projections of z_v and of lang_out
        at the ``<<instr>>`` positions.

Design choices (E.T. where it is specified, else said here):
  * Transformer layers are post-LN (x = LN(x + sublayer(x))), ReLU feed-forward, as PyTorch's
    ``nn.TransformerEncoderLayer`` defaults that E.T. uses; dropout on attention weights and on
    both residual branches.
  * Positions are sinusoidal. Language token i has position i; frame t and action token t
    share position L_b + t with L_b = the episode's REAL language length (sum of lang_mask),
    as E.T. does. Outputs therefore do not depend on how far L is padded (bucketing), and
    are unchanged when steps after t are appended (closed-loop evaluation on prefixes).
  * No modality-type embeddings (E.T.). The concatenated multimodal input gets LN + dropout.
  * Every norm is per-sample (LayerNorm / GroupNorm): no BatchNorm, so there is no mutable
    ``batch_stats`` collection and one frame's features never depend on other frames of the
    batch (which would break causality and padding invariance).
  * Meta-action conditioning enters the action head only (LACMA), never the transformer.
    At evaluation (``train=False``) it always uses the argmax of the model's own MA logits;
    LACMA's public code samples Gumbel noise at test time too -- we do not.
"""

from __future__ import annotations

from collections.abc import Mapping

import flax.linen as nn
import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.model.config import ModelConfig
from lacma_mjx.model.masks import attention_mask, language_mask, shift_actions

Array = jnp.ndarray
Batch = Mapping[str, "np.ndarray | Array"]


# ---------------------------------------------------------------------------- building blocks
def sinusoidal(positions: Array, d_model: int) -> Array:
    """Transformer sinusoidal encodings of integer ``positions`` [...] -> [..., d_model]
    (interleaved sin/cos, wavelengths 2pi .. 10000*2pi)."""
    i = jnp.arange(d_model // 2, dtype=jnp.float32)
    inv_freq = jnp.exp(-jnp.log(10000.0) * 2.0 * i / d_model)
    ang = positions.astype(jnp.float32)[..., None] * inv_freq
    return jnp.stack([jnp.sin(ang), jnp.cos(ang)], axis=-1).reshape(positions.shape + (d_model,))


def l2_normalize(x: Array, eps: float = 1e-12) -> Array:
    """x / ||x|| over the last axis (eps keeps a zero vector finite)."""
    return x * jax.lax.rsqrt(jnp.maximum(jnp.sum(x * x, axis=-1, keepdims=True), eps))


def straight_through_gumbel(logits: Array, rng: Array, tau: float = 1.0) -> Array:
    """Hard Gumbel-softmax with the straight-through estimator.

    Forward: the exact one-hot of argmax(logits + g), g ~ Gumbel(0, 1) drawn by
    ``jax.random.gumbel(rng, logits.shape)``. Backward: the gradient of
    softmax((logits + g) / tau), so the MA head learns through the action loss.
    """
    g = jax.random.gumbel(rng, logits.shape, logits.dtype)
    soft = jax.nn.softmax((logits + g) / tau, axis=-1)
    hard = jax.nn.one_hot(jnp.argmax(soft, axis=-1), logits.shape[-1], dtype=logits.dtype)
    # hard + (soft - sg(soft)): forward exactly `hard` (the bracket is exactly 0)
    return hard + (soft - jax.lax.stop_gradient(soft))


class EncoderLayer(nn.Module):
    """Post-LN transformer encoder layer (self-attention + ReLU feed-forward)."""

    d_model: int
    num_heads: int
    ff_dim: int
    dropout: float

    @nn.compact
    def __call__(self, x: Array, mask: Array, train: bool) -> Array:
        det = not train
        h = nn.MultiHeadDotProductAttention(
            num_heads=self.num_heads, qkv_features=self.d_model, out_features=self.d_model,
            dropout_rate=self.dropout, deterministic=det, name="attn")(x, mask=mask)
        x = nn.LayerNorm(name="ln_attn")(x + nn.Dropout(self.dropout)(h, deterministic=det))
        h = nn.relu(nn.Dense(self.ff_dim, name="ff_in")(x))
        h = nn.Dropout(self.dropout)(h, deterministic=det)
        h = nn.Dense(self.d_model, name="ff_out")(h)
        return nn.LayerNorm(name="ln_ff")(x + nn.Dropout(self.dropout)(h, deterministic=det))


class Encoder(nn.Module):
    """A stack of ``num_layers`` ``EncoderLayer``s sharing one mask."""

    num_layers: int
    d_model: int
    num_heads: int
    ff_dim: int
    dropout: float

    @nn.compact
    def __call__(self, x: Array, mask: Array, train: bool) -> Array:
        for i in range(self.num_layers):
            x = EncoderLayer(self.d_model, self.num_heads, self.ff_dim, self.dropout,
                             name=f"layer_{i}")(x, mask, train)
        return x


class LanguageEncoder(nn.Module):
    """Learned word embeddings + sinusoidal positions + LN + dropout, then ``lang_layers``
    language-only layers. Its ``<<instr>>`` outputs are the z^w of the contrastive loss."""

    cfg: ModelConfig

    @nn.compact
    def __call__(self, lang: Array, lang_mask: Array, train: bool) -> Array:
        c = self.cfg
        x = nn.Embed(c.vocab_size, c.d_model, name="embed")(lang)
        x = x + sinusoidal(jnp.arange(lang.shape[1]), c.d_model)[None]
        x = nn.LayerNorm(name="ln_in")(x)
        x = nn.Dropout(c.dropout)(x, deterministic=not train)
        return Encoder(c.lang_layers, c.d_model, c.num_heads, c.ff_dim, c.dropout,
                       name="encoder")(x, language_mask(lang_mask), train)


class VisualEncoder(nn.Module):
    """Per-frame CNN from pixels (E.T. uses frozen ResNet features; we learn from 64x64 frames).

    Input channels: rgb / 255 (3), clip(depth / max_depth_m, 0, 1) (1) and, with ``use_seg``,
    a learned ``seg_embed_dim`` embedding of the class id. Three 3x3 stride-2 convs
    (``cnn_channels``) and a 1x1 conv (``cnn_out_channels``, E.T.'s channel squeeze), each
    followed by GroupNorm + ReLU -- GroupNorm instead of E.T.'s BatchNorm so there are no
    mutable batch statistics and frames stay independent -- then flatten -> Dense(d_model)
    -> visual dropout (``vis_dropout``, on the frame embedding). ``input_pool`` > 1 average-
    pools the input channels first (the cpu preset: a quarter of the work). Works for any
    image size divisible by 8 x input_pool. The three convs are ``cnn_trunk``, which
    segmentation pre-training (``seg_pretrain``) can train beforehand (``vision_init``).
    """

    cfg: ModelConfig

    @nn.compact
    def __call__(self, rgb: Array, depth: Array, seg: Array, train: bool) -> Array:
        c = self.cfg
        lead = rgb.shape[:-3]
        seg_features = None
        if c.use_seg:
            cls = jnp.clip(seg.astype(jnp.int32), 0, c.num_classes - 1)
            seg_features = nn.Embed(c.num_classes, c.seg_embed_dim, name="seg_embed")(cls)
        x = cnn_trunk(c, frame_input(c, rgb, depth, seg_features))
        x = nn.Conv(c.cnn_out_channels, (1, 1), name="conv_squeeze")(x)
        x = nn.relu(nn.GroupNorm(num_groups=c.norm_groups, name="gn_squeeze")(x))
        x = nn.Dense(c.d_model, name="proj")(x.reshape((x.shape[0], -1)))
        x = nn.Dropout(c.vis_dropout)(x, deterministic=not train)
        return x.reshape(lead + (c.d_model,))


# The parameters of ``cnn_trunk`` inside ``vis_enc``: what segmentation pre-training trains
# (``model/seg_pretrain.py``) and what ``freeze_vision`` freezes -- E.T.'s split between its
# frozen pre-trained backbone and its learned 1x1 squeeze + projection.
TRUNK_PARAMS = ("conv_0", "gn_0", "conv_1", "gn_1", "conv_2", "gn_2")


def frame_input(cfg: ModelConfig, rgb: Array, depth: Array,
                seg_features: Array | None = None) -> Array:
    """The CNN's input [N, h, w, C] from frames [..., H, W, *]: rgb / 255,
    clip(depth / max_depth_m, 0, 1), optionally ``seg_features`` [..., H, W, E], all frames
    flattened into N and average-pooled by ``input_pool``."""
    h, w = rgb.shape[-3:-1]
    chans = [rgb.astype(jnp.float32) / 255.0]
    d = jnp.nan_to_num(depth.astype(jnp.float32), nan=0.0, posinf=cfg.max_depth_m)
    chans.append(jnp.clip(d / cfg.max_depth_m, 0.0, 1.0)[..., None])
    if seg_features is not None:
        chans.append(seg_features.astype(jnp.float32))
    x = jnp.concatenate(chans, axis=-1)
    x = x.reshape((-1, h, w, x.shape[-1]))
    if cfg.input_pool > 1:
        k = (cfg.input_pool, cfg.input_pool)
        x = nn.avg_pool(x, k, strides=k)
    return x


def cnn_trunk(cfg: ModelConfig, x: Array) -> Array:
    """Three 3x3 stride-2 convs, each + GroupNorm + ReLU, created in the calling module's
    scope (names ``TRUNK_PARAMS``) so the frame encoder and the segmentation pre-trainer
    hold the same parameter tree for them."""
    for i, ch in enumerate(cfg.cnn_channels):
        x = nn.Conv(ch, (3, 3), strides=(2, 2), padding="SAME", name=f"conv_{i}")(x)
        x = nn.relu(nn.GroupNorm(num_groups=cfg.norm_groups, name=f"gn_{i}")(x))
    return x


# ---------------------------------------------------------------------------- the model
def _head_init(cfg: ModelConfig) -> nn.initializers.Initializer:
    """Kernel init of the Dense before a tied (dot with an N(0, 1) table) head: variance
    1 / (fan_in * d_model), so the initial logits have unit scale instead of sqrt(d_model)."""
    return nn.initializers.variance_scaling(1.0 / cfg.d_model, "fan_in", "truncated_normal")


class LacmaModel(nn.Module):
    """E.T. + LACMA. ``__call__(batch, train=...)`` returns a dict of per-step outputs.

    Outputs: ``action_logits`` [B,T,A], ``object_logits`` [B,T,C], ``progress`` [B,T,2]
    (sigmoid: progress, subgoal_progress), ``z_v`` [B,T,d]; with ``ma_head``:
    ``ma_logits`` [B,T,M], ``boundary_logits`` [B,T]; with ``ma_condition != "none"``:
    ``ma_condition`` [B,T,M] (the one-hot the action head was conditioned on); with
    ``contrastive``: ``frame_proj`` [B,T,P], ``instr_proj`` [B,S,P] (L2-normalised),
    ``log_temp`` [] (log temperature, initial 0 = temperature 1).

    RNG streams at ``train=True``: "dropout", and "gumbel" when ``ma_condition="gumbel"``.
    ``ma_condition="labels"`` reads ``batch["ma_labels"]`` at training.
    """

    cfg: ModelConfig

    def _check(self, batch: Batch) -> tuple[int, int, int]:
        c = self.cfg
        b, n_lang = batch["lang"].shape
        n_steps = batch["actions"].shape[1]
        rgb = batch["rgb"].shape
        if rgb[:2] != (b, n_steps) or rgb[2:] != (c.image_size, c.image_size, 3):
            raise ValueError(f"batch['rgb'] has shape {rgb}, expected "
                             f"({b}, {n_steps}, {c.image_size}, {c.image_size}, 3) "
                             "(ModelConfig.image_size)")
        if n_lang + n_steps > c.max_len:
            raise ValueError(f"L + T = {n_lang} + {n_steps} exceeds ModelConfig.max_len "
                             f"({c.max_len})")
        return b, n_lang, n_steps

    @nn.compact
    def __call__(self, batch: Batch, *, train: bool) -> dict[str, Array]:
        c = self.cfg
        b, n_lang, n_steps = self._check(batch)
        lang = jnp.asarray(batch["lang"], jnp.int32)
        lang_mask = jnp.asarray(batch["lang_mask"], bool)
        step_mask = jnp.asarray(batch["step_mask"], bool)
        actions = jnp.asarray(batch["actions"], jnp.int32)

        lang_out = LanguageEncoder(c, name="lang_enc")(lang, lang_mask, train)
        frames = VisualEncoder(c, name="vis_enc")(
            jnp.asarray(batch["rgb"]), jnp.asarray(batch["depth"]), jnp.asarray(batch["seg"]),
            train)
        action_embed = nn.Embed(c.num_actions + 1, c.d_model, name="action_embed")  # + start
        prev = action_embed(shift_actions(jnp.clip(actions, 0, c.num_actions - 1),
                                          c.num_actions))

        lang_len = jnp.sum(lang_mask, axis=1, dtype=jnp.int32)  # L_b
        step_pos = lang_len[:, None] + jnp.arange(n_steps)[None]
        pos = jnp.concatenate(
            [jnp.broadcast_to(jnp.arange(n_lang)[None], (b, n_lang)), step_pos, step_pos], 1)
        x = jnp.concatenate([lang_out, frames, prev], axis=1) + sinusoidal(pos, c.d_model)
        x = nn.LayerNorm(name="mm_ln_in")(x)
        x = nn.Dropout(c.dropout)(x, deterministic=not train)
        x = Encoder(c.mm_layers, c.d_model, c.num_heads, c.ff_dim, c.dropout,
                    name="mm_enc")(x, attention_mask(lang_mask, step_mask, c.action_attention),
                                   train)
        z_v = x[:, n_lang:n_lang + n_steps]

        out: dict[str, Array] = {"z_v": z_v}
        hid = nn.relu(nn.Dense(c.d_model, name="object_hidden")(z_v))
        out["object_logits"] = nn.Dense(c.num_classes, name="object_head")(hid)
        out["progress"] = nn.sigmoid(nn.Dense(2, name="progress_head")(z_v))

        if c.ma_head:
            ma_table = self.param("ma_embed", nn.initializers.normal(1.0),
                                  (c.num_meta_actions, c.d_model))
            ma_logits = nn.Dense(c.d_model, kernel_init=_head_init(c), name="ma_proj")(z_v)
            ma_logits = ma_logits @ ma_table.T
            out["ma_logits"] = ma_logits
            out["boundary_logits"] = nn.Dense(1, name="boundary_head")(z_v)[..., 0]

        if c.ma_condition == "none":
            h = nn.Dense(c.d_model, kernel_init=_head_init(c), name="action_proj")(z_v)
        else:
            m = c.num_meta_actions
            if not train:
                onehot = jax.nn.one_hot(jnp.argmax(ma_logits, -1), m, dtype=z_v.dtype)
            elif c.ma_condition == "gumbel":
                onehot = straight_through_gumbel(ma_logits, self.make_rng("gumbel"), c.gumbel_tau)
            else:  # "labels": the DP labels of the batch; zeros where there is none (-1)
                labels = jnp.asarray(batch["ma_labels"], jnp.int32)
                onehot = jax.nn.one_hot(jnp.clip(labels, 0, m - 1), m, dtype=z_v.dtype)
                onehot = onehot * (labels >= 0)[..., None]
            out["ma_condition"] = onehot
            h = nn.Dense(c.d_model, kernel_init=_head_init(c), name="action_ma_proj")(
                jnp.concatenate([z_v, onehot @ ma_table], axis=-1))
        # tied: Linear(z) . E_action^T, without the start token's row
        out["action_logits"] = action_embed.attend(h)[..., :c.num_actions]

        if c.contrastive:
            idx = jnp.clip(jnp.asarray(batch["instr_index"], jnp.int32), 0, n_lang - 1)
            z_w = jnp.take_along_axis(lang_out, idx[..., None], axis=1)  # [B,S,d]
            out["frame_proj"] = l2_normalize(nn.Dense(c.contrastive_dim, name="frame_proj")(z_v))
            out["instr_proj"] = l2_normalize(nn.Dense(c.contrastive_dim, name="instr_proj")(z_w))
            out["log_temp"] = self.param("log_temp", nn.initializers.zeros, ())
        return out


def init_params(cfg: ModelConfig, rng: Array, batch: Batch, *,
                compiler_options: dict | None = None) -> dict:
    """Fresh parameters of ``LacmaModel(cfg)`` for batches shaped like ``batch`` (any B, T,
    L, S work afterwards; only image_size is baked in).

    Init runs once, so on a CPU ``compiler_options={"xla_backend_optimization_level": 0}``
    saves most of its compile time (XLA's LLVM passes) at no real cost.
    """
    model = LacmaModel(cfg)
    init = jax.jit(lambda r, b: model.init({"params": r}, b, train=False),
                   compiler_options=compiler_options)
    return init(rng, batch)["params"]


def make_rngs(rng: Array) -> dict[str, Array]:
    """The rng streams a training call needs: ``{"dropout": ..., "gumbel": ...}``."""
    k_drop, k_gumbel = jax.random.split(rng)
    return {"dropout": k_drop, "gumbel": k_gumbel}
