"""Two-stage imitation training of the LACMA transformer: ``python -m train.imitate``.

With no arguments this is the project's main job on a small CPU default: it generates the
small expert dataset if ``data/episodes`` does not exist, renders its frames by replay,
pre-trains on meta-actions + the contrastive loss, fine-tunes on actions conditioned on
Gumbel-sampled meta-actions, validates on valid_seen / valid_unseen after every epoch and
prints where the checkpoints, logs and results are.

    python -m train.imitate                               # LACMA, cpu preset (minutes)
    python -m train.imitate --recipe et                   # the E.T. baseline
    python -m train.imitate --preset gpu --data data/alfred --recipe lacma
    python -m train.imitate --set model.d_model=128 --set finetune_epochs=4
    python -m train.imitate --resume                      # continue a killed run exactly
    python -m train.imitate --set length_buckets=0        # one batch shape, no length buckets
    python -m train.imitate --preset gpu --time-limit 20  # end every stage in time for a job

A run directory (``--out``/``--name``, default ``runs/imitate/<recipe>_<preset>``) holds
``config.json`` (the resolved config), ``checkpoints/`` (orbax, every epoch and on
interrupt), ``model_pretrain/`` and ``model_finetune/`` (exported models), ``tb/``
(TensorBoard), ``metrics.jsonl`` (one line per log point and validation) and
``results.json`` / ``results.md``. A run directory of another config is never overwritten.

``--time-limit MIN`` fits the run into a job of that length: each stage still to run gets a
share of the time left in proportion to its epochs left, and a stage whose share is spent
ends after the step in flight (validated, checkpointed and exported as usual; ``results.json``
records ``time_limited`` with the epochs and steps it got). A resumed run gets a new limit.

Exit codes: 0 done, 2 bad input (config, data, checkpoint), 3 the loss became NaN/inf,
130 interrupted (a checkpoint was saved; ``--resume`` continues).
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import math
import pathlib
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
import optax
from jax.sharding import Mesh

from lacma_mjx.data import meta_actions
from lacma_mjx.data.batches import ImitationDataset, bucket_shapes
from lacma_mjx.data.feed import (FRAME_SOURCES, DeviceFrames, frame_source, gather_frames,
                                 prefetch)
from lacma_mjx.data.frames import ensure_frames
from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.parallel import (check_divisible, data_mesh, initialize_distributed,
                                process_rows, replicate, replicated, shard_batch)
from lacma_mjx.data.vocab import SPECIAL, Vocab
from lacma_mjx.model.config import ModelConfig
from lacma_mjx.model.losses import LossWeights, compute_losses, metric_counts
from lacma_mjx.model.seg_pretrain import TRUNK_FIELDS, trunk_of
from lacma_mjx.model.transformer import TRUNK_PARAMS, LacmaModel
from lacma_mjx.utils import atomic_write_text, enable_compile_cache
from train.checkpoints import (RunCheckpoints, check_same_shapes, export_model,
                               load_model, load_vision, tree_shapes)
from train.configs import (DEFAULT_LENGTH_BUCKETS, LEGACY_KEYS, ConfigError, StageConfig,
                           TrainConfig, make_config)
from train.runs import (Diverged, Interrupted, InterruptFlag, RunError, RunLogger,
                        check_run_dir, parse_sets, run_job, run_paths,
                        trainer_parser)

DEFAULT_OUT = "runs/imitate"
CHECKPOINT_EVERY_S = 300.0  # a mid-epoch checkpoint at least this often (pre-emptible jobs)


# ----------------------------------------------------------------------------- data


def prepare_data(data: str | pathlib.Path, generate_preset: str = "small",
                 progress: bool = True) -> tuple[EpisodeStore, Vocab]:
    """Opens the dataset at ``data``, generating the ``generate_preset`` set first if it is
    missing ('' = refuse instead)."""
    root = pathlib.Path(data)
    if not (root / "manifest.json").exists():
        if not generate_preset:
            raise RunError(f"no dataset at {root} (manifest.json missing); build one with "
                           f"python -m lacma_mjx.data.generate --out {root}")
        from lacma_mjx.data import generate as gen

        print(f"no dataset at {root}: generating the {generate_preset!r} set "
              f"(python -m lacma_mjx.data.generate --preset {generate_preset})")
        preset = gen.PRESETS[generate_preset]
        gen.generate(gen.GenConfig(episodes=dict(preset["episodes"]), batch=preset["batch"],
                                   scenes_per_split=preset["scenes_per_split"]),
                     root, progress=progress)
    store = EpisodeStore.open(root)
    vocab_path = root / "vocab.json"
    if not vocab_path.exists():
        raise RunError(f"{vocab_path} is missing: the dataset has no vocabulary")
    vocab = Vocab.from_json(json.loads(vocab_path.read_text()))
    if "train" not in store.splits() or store.num_episodes("train") == 0:
        raise RunError(f"dataset {root} has no train episodes")
    return store, vocab


def load_datasets(cfg: TrainConfig, store: EpisodeStore, vocab: Vocab,
                  progress: bool = True) -> dict[str, ImitationDataset]:
    """The train split and every validation split present in the store, with frames.

    Every shard of every split read is checked against the manifest first
    (``EpisodeStore.check_shards``), so a corrupt shard of a validation split stops the run
    at once (``StoreError`` naming the file) rather than after the train frames were
    rendered."""
    splits = []
    for split in ("train", *cfg.valid_splits):
        if split not in store.splits() or store.num_episodes(split) == 0:
            if split != "train":
                print(f"note: dataset has no {split} split; skipping its validation")
            continue
        splits.append(split)
    store.check_shards(splits)
    out = {}
    for split in splits:
        frames = ensure_frames(store, split, progress=progress)
        out[split] = ImitationDataset(store, split, vocab, frames=frames, ma_set=cfg.ma_set,
                                      annotations=cfg.annotations if split == "train"
                                      else "first")
    return out


# ---------------------------------------------------------------------------- state


@dataclasses.dataclass
class Position:
    """Where training is: ``stage`` index, ``epoch`` within it, next ``batch`` of the epoch."""

    stage: int = 0
    epoch: int = 0
    batch: int = 0
    global_step: int = 0

    def to_json(self) -> dict:
        return dataclasses.asdict(self)


def _schedule_points(cfg: TrainConfig, stage: StageConfig, steps_per_epoch: int
                     ) -> tuple[int, int]:
    """(warm-up steps, the step the lr steps down at) of a stage."""
    warm = max(cfg.warmup_steps, 0)
    return warm, max(int(round(cfg.decay_fraction * stage.epochs)) * steps_per_epoch, warm + 1)


def _adamw(cfg: TrainConfig, learning_rate: float | optax.Schedule
           ) -> optax.GradientTransformation:
    """Global-norm clipping, then AdamW; a frozen vision trunk gets no update."""
    tx = optax.chain(optax.clip_by_global_norm(cfg.grad_clip),
                     optax.adamw(learning_rate, weight_decay=cfg.weight_decay))
    if cfg.vision_init and cfg.freeze_vision:
        # the pre-trained trunk gets no update (nor weight decay); clipping sees the rest only
        tx = optax.multi_transform({"train": tx, "frozen": optax.set_to_zero()},
                                   frozen_trunk_labels)
    return tx


def make_optimizer(cfg: TrainConfig, stage: StageConfig, steps_per_epoch: int
                   ) -> optax.GradientTransformation:
    """AdamW with the paper's schedule: linear warm-up to ``lr``, then x``decay_factor``
    after ``decay_fraction`` of the stage's epochs; global-norm gradient clipping."""
    warm, decay_at = _schedule_points(cfg, stage, steps_per_epoch)
    schedule = optax.join_schedules(
        [optax.linear_schedule(0.0, cfg.lr, max(warm, 1)),
         optax.piecewise_constant_schedule(cfg.lr, {decay_at - warm: cfg.decay_factor})],
        [warm])
    return _adamw(cfg, schedule)


def make_stage_optimizer(cfg: TrainConfig) -> optax.GradientTransformation:
    """``make_optimizer`` without its schedule (lr 1): the staged train step scales the
    updates by ``learning_rate`` of the stage's ``stage_hparams``, so every stage shares one
    optimizer and one compiled step."""
    return _adamw(cfg, 1.0)


def stage_hparams(cfg: TrainConfig, stage: StageConfig, steps_per_epoch: int
                  ) -> dict[str, Any]:
    """What differs between stages, as arrays for the staged train step: the loss weights
    and the learning-rate schedule's numbers."""
    warm, decay_at = _schedule_points(cfg, stage, steps_per_epoch)
    return {"lr": np.float32(cfg.lr), "warmup": np.int32(warm),
            "ramp": np.int32(max(warm, 1)), "decay_at": np.int32(decay_at),
            "decay_factor": np.float32(cfg.decay_factor),
            "weights": {f.name: np.float32(getattr(stage.weights, f.name))
                        for f in dataclasses.fields(LossWeights)}}


def learning_rate(step: jax.Array, h: dict[str, Any]) -> jax.Array:
    """``make_optimizer``'s schedule at optimizer step ``step`` of a stage, from its
    ``stage_hparams`` ``h`` (traceable): linear warm-up from 0 over ``warmup`` steps, then
    ``lr``, x``decay_factor`` from ``decay_at`` on."""
    t = jnp.asarray(step, jnp.float32)
    ramp = jnp.asarray(h["ramp"], jnp.float32)
    frac = 1.0 - jnp.clip(t, 0.0, ramp) / ramp
    warming = (0.0 - h["lr"]) * frac + h["lr"]
    after = jnp.where(step >= h["decay_at"], h["lr"] * h["decay_factor"], h["lr"])
    return jnp.where(step < h["warmup"], warming, after)


def union_weights(stages: Sequence[StageConfig]) -> LossWeights:
    """Every term some stage with epochs trains, at its largest weight: the terms the
    staged step computes (each stage's ``stage_hparams`` weighs them, 0 leaving one out)."""
    training = [s for s in stages if s.epochs > 0] or list(stages)
    return LossWeights(**{f.name: max(getattr(s.weights, f.name) for s in training)
                          for f in dataclasses.fields(LossWeights)})


def frozen_trunk_labels(params: Any) -> Any:
    """"frozen" for the CNN trunk's leaves (``vis_enc/TRUNK_PARAMS``), "train" elsewhere."""
    def label(path, _):
        keys = [getattr(k, "key", None) for k in path]
        return "frozen" if keys[:1] == ["vis_enc"] and keys[1:2] and keys[1] in TRUNK_PARAMS \
            else "train"
    return jax.tree_util.tree_map_with_path(label, params)


def apply_minilm_init(cfg: TrainConfig, params: Any, vocab: Vocab) -> Any:
    """``params`` with the word-embedding table built from MiniLM vectors of the vocabulary
    (``pretrained_text.embedding_table``; special tokens keep a random row)."""
    from lacma_mjx.model import pretrained_text

    try:
        table = pretrained_text.embedding_table(vocab.words, cfg.model.d_model, seed=cfg.seed,
                                                skip=SPECIAL)
    except pretrained_text.PretrainedTextError as e:
        raise ConfigError(f"lang_init=minilm: {e}") from e
    embed = params["lang_enc"]["embed"]
    return {**params, "lang_enc": {**params["lang_enc"], "embed": {
        **embed, "embedding": jnp.asarray(table, embed["embedding"].dtype)}}}


def apply_vision_init(cfg: TrainConfig, params: Any) -> Any:
    """``params`` with the frame encoder's trunk replaced by the pre-trained one of
    ``cfg.vision_init``, after checking that it was trained for this trunk."""
    vision = load_vision(cfg.vision_init)
    differ = [f"{f}: trunk has {getattr(vision.config, f)!r}, model has "
              f"{getattr(cfg.model, f)!r}" for f in TRUNK_FIELDS
              if getattr(vision.config, f) != getattr(cfg.model, f)]
    if differ:
        raise ConfigError(f"vision_init {cfg.vision_init} was pre-trained for another trunk: "
                          + "; ".join(differ))
    trunk_like = trunk_of(params["vis_enc"])
    check_same_shapes(trunk_like, tree_shapes(vision.params), f"vision_init {cfg.vision_init}")
    trunk = jax.tree_util.tree_map(lambda a, like: jnp.asarray(a, like.dtype),
                                   vision.params, trunk_like)
    return {**params, "vis_enc": {**params["vis_enc"], **trunk}}


def stage_key(seed: int, stage: int) -> jax.Array:
    """The key a stage's per-step noise (dropout, Gumbel) is folded from."""
    return jax.random.fold_in(jax.random.PRNGKey(seed), stage)


def step_rngs(key: jax.Array, step: jax.Array | int) -> dict[str, jax.Array]:
    """Dropout and Gumbel keys of optimizer step ``step`` of the stage of ``key``
    (traceable: the train step derives them from its own counter, with no host sync)."""
    k1, k2 = jax.random.split(jax.random.fold_in(key, step))
    return {"dropout": k1, "gumbel": k2}


def _data_seed(seed: int, stage: int) -> int:
    return seed * 1009 + stage


def build_train_step(model: LacmaModel, tx: optax.GradientTransformation,
                     weights: LossWeights, staged: bool = False) -> Callable:
    """Jitted ``train_step(state, batch, key, frames=None, hparams=None) -> (state,
    metrics)``: ``key`` is the stage's (``stage_key``), the step's noise is folded from it
    and ``state["step"]`` inside; ``frames``: the split's ``DeviceFrames.arrays`` for a
    batch collated with ``frames="index"`` (None: the batch holds its frames).

    ``staged``: ``hparams`` is the stage's ``stage_hparams`` (its loss weights and
    schedule, traced), ``weights`` the ``union_weights`` of the stages and ``tx`` a
    ``make_stage_optimizer``: one compile per batch shape serves every stage (on a GPU a
    shape of the paper's model compiles in about a minute). Otherwise ``weights`` and
    ``tx`` (``make_optimizer``) are the stage's own, and ``hparams`` is unused."""

    def loss_fn(params, batch, rngs, scale):
        out = model.apply({"params": params}, batch, train=True, rngs=rngs)
        return compute_losses(out, batch, weights, scale)

    @jax.jit
    def train_step(state, batch, key, frames=None, hparams=None):
        if staged and hparams is None:
            raise ValueError("a staged train step needs the stage's hparams")
        if frames is not None:
            batch = gather_frames(frames, batch)
        (loss, metrics), grads = jax.value_and_grad(loss_fn, has_aux=True)(
            state["params"], batch, step_rngs(key, state["step"]),
            hparams["weights"] if staged else None)
        updates, opt_state = tx.update(grads, state["opt_state"], state["params"])
        if staged:
            lr = learning_rate(state["step"], hparams)
            updates = jax.tree_util.tree_map(lambda u: (lr * u).astype(u.dtype), updates)
        params = optax.apply_updates(state["params"], updates)
        metrics = dict(metrics, loss=loss, grad_norm=optax.tree.norm(grads))
        return {"params": params, "opt_state": opt_state, "step": state["step"] + 1}, metrics

    return train_step


def eval_weights(cfg: ModelConfig) -> LossWeights:
    """Every term the model has an output for: validation reports all heads in every stage
    (and one compiled evaluation step serves every stage)."""
    return LossWeights(action=1.0, object=1.0, ma=float(cfg.ma_head),
                       boundary=float(cfg.ma_head), progress=0.1,
                       contrastive=float(cfg.contrastive))


def build_eval_step(model: LacmaModel) -> Callable:
    """Jitted ``eval_step(params, batch, frames=None) -> (metrics, counts)`` (teacher-forced,
    no dropout; ``frames`` as in ``build_train_step``)."""
    weights = eval_weights(model.cfg)

    @jax.jit
    def eval_step(params, batch, frames=None):
        if frames is not None:
            batch = gather_frames(frames, batch)
        out = model.apply({"params": params}, batch, train=False)
        loss, metrics = compute_losses(out, batch, weights)
        return dict(metrics, loss=loss), metric_counts(batch)

    return eval_step


def validate(eval_step: Callable, params: Any, ds: ImitationDataset, batch_size: int,
             sizes: dict[str, int], shapes: list[dict[str, int]] | None = None,
             frames: DeviceFrames | None = None, mesh: Mesh | None = None
             ) -> dict[str, float]:
    """Teacher-forced metrics over a whole split, each averaged over the steps it covers.
    ``shapes``: length-bucketed batches of that ladder (store order sorted by length within
    a pool) instead of one shape ``sizes``; ``frames``: the split's frames on the device;
    ``mesh``: batches split over its devices (``lacma_mjx.parallel``)."""
    sums: dict[str, float] = {}
    weights: dict[str, float] = {}
    mode = "host" if frames is None else "index"
    batches = (ds.bucketed_batches(batch_size, shapes, seed=0, epoch=0, shuffle=False,
                                   frames=mode)
               if shapes else ds.fixed_batches(batch_size, sizes, seed=0, epoch=0,
                                               shuffle=False, frames=mode))
    arrays = None if frames is None else frames.arrays
    for batch in prefetch(batches, transfer=functools.partial(_device, mesh=mesh)):
        metrics, counts = eval_step(params, batch, arrays)
        counts = jax.device_get(counts)
        for k, v in jax.device_get(metrics).items():
            w = float(counts[k])
            if w > 0 and np.isfinite(v):
                sums[k] = sums.get(k, 0.0) + float(v) * w
                weights[k] = weights.get(k, 0.0) + w
    return {k: sums[k] / weights[k] for k in sorted(sums)}


def _device(batch: dict, mesh: Mesh | None = None) -> dict:
    """A host batch on the device, or split along B over the mesh's devices (on several
    hosts each process sends its own rows, ``parallel.process_rows``)."""
    rows = process_rows(len(batch["length"]), mesh)
    return shard_batch({k: v[rows] for k, v in batch.items()}, mesh)


def _counted(batch: dict, mesh: Mesh | None = None) -> tuple[dict, int]:
    """(the batch on the device(s), its real steps): the count is taken on the host before
    the transfer (the prefetch thread's work)."""
    return _device(batch, mesh), int(batch["step_mask"].sum())


# ------------------------------------------------------------------------------ run


def resolve_length_buckets(cfg: TrainConfig, run_dir: pathlib.Path,
                           resume: bool) -> TrainConfig:
    """``cfg`` with ``length_buckets`` decided: as set, else (None, the default) the run's
    own value when resuming a run directory (``LEGACY_KEYS``' value, 0 = one shape, for a
    config.json written before the switch existed), else ``DEFAULT_LENGTH_BUCKETS`` of the
    preset."""
    if cfg.length_buckets is not None:
        return cfg
    value = DEFAULT_LENGTH_BUCKETS.get(cfg.preset, DEFAULT_LENGTH_BUCKETS["gpu"])
    path = run_dir / "config.json"
    if resume and path.is_file():
        try:
            saved = json.loads(path.read_text())
        except (OSError, ValueError):
            saved = {}  # check_run_dir reports an unreadable config.json
        if isinstance(saved, dict):
            value = saved.get("length_buckets", LEGACY_KEYS["length_buckets"])
    return dataclasses.replace(cfg, length_buckets=value)


def batch_shapes(cfg: TrainConfig, datasets: dict[str, ImitationDataset]
                 ) -> tuple[dict[str, int], list[dict[str, int]] | None]:
    """(the one-shape sizes: L / T / S of the longest sample of every split, the
    length-bucket ladder over every split, at most ``cfg.length_buckets`` shapes, or None
    when it is 0: one shape)."""
    sizes = {k: max(ds.max_sizes[k] for ds in datasets.values()) for k in ("L", "T", "S")}
    shapes = (bucket_shapes(list(datasets.values()), max_shapes=cfg.length_buckets)
              if cfg.length_buckets else None)
    return sizes, shapes


def train(cfg: TrainConfig, run_dir: str | pathlib.Path, *, resume: bool = False,
          init_from: str | None = None, progress: bool = True,
          stop_after_steps: int | None = None, frames: str = "auto",
          checkpoint_every_s: float = CHECKPOINT_EVERY_S,
          time_limit_s: float | None = None) -> dict:
    """Runs (or resumes) every stage of ``cfg`` in ``run_dir``; returns the results dict.

    ``stop_after_steps`` behaves like an interrupt after that many optimizer steps of this
    call (checkpoint, then ``Interrupted``): it is how tests and preemptible jobs cut a run.
    ``frames``: where batches take their frames from (``lacma_mjx.data.feed``: "auto",
    "host" or "device"); the run's numbers do not depend on it. ``checkpoint_every_s``: a
    checkpoint also lands within an epoch once this many seconds passed since the last one
    (a pre-empted job loses at most that much; 0 = only at the end of each epoch).
    ``time_limit_s``: this call's wall-clock from its start (setup included); each stage
    left ends early once its share of it is spent (``stage_deadline``).
    """
    from tqdm import tqdm

    t_start = time.time()
    run_dir = pathlib.Path(run_dir)
    store, vocab = prepare_data(cfg.data, cfg.generate_preset, progress)
    n_ma = len(meta_actions.get_ma_set(cfg.ma_set).actions)
    camera = int(store.config.get("camera", cfg.model.image_size))
    cfg = dataclasses.replace(cfg, model=dataclasses.replace(
        cfg.model, vocab_size=len(vocab), num_meta_actions=n_ma, image_size=camera))
    cfg = resolve_length_buckets(cfg, run_dir, resume)
    resuming = check_run_dir(run_dir, cfg.to_json(), resume, legacy=LEGACY_KEYS)
    datasets = load_datasets(cfg, store, vocab, progress)
    train_ds = datasets["train"]
    source = frame_source(frames, [ds.frames for ds in datasets.values()])
    mesh = data_mesh()
    check_divisible(cfg.batch_size, mesh)
    if progress and mesh is not None:
        print(f"data parallel over {mesh.size} devices ({jax.process_count()} processes): "
              f"{cfg.batch_size // mesh.size} samples per device and step")
    device_frames = ({split: DeviceFrames(replicate(DeviceFrames.upload(ds.frames).arrays,
                                                     mesh))
                      for split, ds in datasets.items()} if source == "device" else {})
    mode = "index" if device_frames else "host"
    if progress and device_frames:
        print(f"frames on the device: "
              f"{sum(f.nbytes for f in device_frames.values()) / 2**30:.2f} GiB "
              f"({time.time() - t_start:.1f} s after the start)")
    run_dir.mkdir(parents=True, exist_ok=True)
    if not resuming:
        atomic_write_text(run_dir / "config.json", json.dumps(cfg.to_json(), indent=1))

    sizes, shapes = batch_shapes(cfg, datasets)
    if progress:
        print("batch shapes (T/L/S): " + (
            f"{len(shapes)} length buckets " + ", ".join(f"{x['T']}/{x['L']}/{x['S']}"
                                                         for x in shapes)
            if shapes else f"one, {sizes['T']}/{sizes['L']}/{sizes['S']}")
            + " (a train and an eval step compile per shape)")
    model = LacmaModel(cfg.model)
    first = _device(next(train_ds.fixed_batches(cfg.batch_size, sizes, seed=0, epoch=0,
                                                 shuffle=False)))
    params = model.init({"params": jax.random.PRNGKey(cfg.seed),
                         **step_rngs(stage_key(cfg.seed, 0), 0)}, first, train=False)["params"]
    if cfg.lang_init == "minilm" and not resuming:
        params = apply_minilm_init(cfg, params, vocab)
        print("word embeddings from MiniLM (all-MiniLM-L6-v2)")
    if cfg.vision_init and not resuming:
        params = apply_vision_init(cfg, params)
        print(f"frame encoder trunk from {cfg.vision_init}"
              f"{' (frozen)' if cfg.freeze_vision else ''}")
    if init_from and not resuming:
        loaded = load_model(init_from, like_params=params)
        params = loaded.params
        print(f"initialised from {init_from}")
    eval_step = build_eval_step(model)
    # one optimizer and one compiled step for every stage (each stage's numbers are arguments)
    tx = make_stage_optimizer(cfg)
    train_step = build_train_step(model, tx, union_weights(cfg.stages), staged=True)
    ckpts = RunCheckpoints(run_dir)
    pos = Position()
    if resuming and ckpts.latest_step() is not None:
        pos = Position(**ckpts.meta(ckpts.latest_step())["position"])
    logger = RunLogger(run_dir)
    results: dict[str, Any] = {"run_dir": str(run_dir), "recipe": cfg.recipe,
                               "preset": cfg.preset, "stages": {}}
    if (run_dir / "results.json").exists():
        results = json.loads((run_dir / "results.json").read_text())
    steps_this_call = 0
    first_step_s = None
    last_save = time.time()
    try:
        with InterruptFlag() as interrupt:
            for si, stage in enumerate(cfg.stages):
                if si < pos.stage:
                    continue
                steps_per_epoch = train_ds.num_batches(cfg.batch_size)
                # on the device once per stage, not copied from the host at every step
                hparams = jax.device_put(stage_hparams(cfg, stage, steps_per_epoch),
                                         replicated(mesh))
                state = replicate({"params": params, "opt_state": tx.init(params),
                                   "step": jnp.zeros((), jnp.int32)}, mesh)
                if resuming and ckpts.latest_step() is not None and si == pos.stage:
                    state, _ = ckpts.restore(ckpts.latest_step(), state)
                    state = replicate(state, mesh)
                    print(f"resumed {run_dir} at stage {stage.name}, epoch {pos.epoch + 1}, "
                          f"batch {pos.batch}")
                deadline = (stage_deadline(cfg.stages, pos, si, t_start + time_limit_s)
                            if time_limit_s is not None else None)
                key = stage_key(cfg.seed, si)
                step = int(state["step"])  # the host's copy: no device sync per step
                train_frames = (device_frames["train"].arrays if device_frames else None)
                for epoch in range(pos.epoch if si == pos.stage else 0, stage.epochs):
                    start_batch = pos.batch if (si == pos.stage and epoch == pos.epoch) else 0
                    bar = tqdm(total=steps_per_epoch, initial=start_batch, disable=not progress,
                               desc=f"{stage.name} {epoch + 1}/{stage.epochs}", unit="batch")
                    t0, frames, episodes = time.time(), 0, 0
                    mark = (t0, 0, 0)  # (time, frames, episodes) at the last log point
                    cut = None  # the batch after which the stage's time share ran out
                    # the epoch's batches: a pure function of (seed, stage, epoch)
                    data_seed = _data_seed(cfg.seed, si)
                    batches = (train_ds.bucketed_batches(cfg.batch_size, shapes, seed=data_seed,
                                                         epoch=epoch, start=start_batch,
                                                         frames=mode)
                               if shapes else
                               train_ds.fixed_batches(cfg.batch_size, sizes, seed=data_seed,
                                                      epoch=epoch, start=start_batch,
                                                      frames=mode))
                    for bi, batch in enumerate(prefetch(batches, transfer=functools.partial(
                            _counted, mesh=mesh)),
                                               start_batch):
                        batch, real = batch
                        state, metrics = train_step(state, batch, key, train_frames,
                                                    hparams)
                        if first_step_s is None:
                            jax.block_until_ready(metrics["loss"])
                            first_step_s = time.time() - t_start
                            logger.log("setup", pos.global_step + 1,
                                       {"first_step_s": first_step_s,
                                        "frames_on_device": float(bool(device_frames))})
                        steps_this_call += 1
                        frames += real
                        episodes += cfg.batch_size
                        gstep = pos.global_step + 1
                        pos = Position(si, epoch, bi + 1, gstep)
                        if step % cfg.log_every == 0 or bi == steps_per_epoch - 1:
                            m = jax.device_get(metrics)
                            if not np.isfinite(m["loss"]):
                                raise Diverged(
                                    f"loss is {m['loss']} at stage {stage.name}, epoch "
                                    f"{epoch + 1}, step {step}; the last checkpoint in "
                                    f"{ckpts.dir} is kept (lower --set lr=..?)")
                            # since the last log point (the epoch's mean is in results.json)
                            now = time.time()
                            dt = max(now - mark[0], 1e-9)
                            rates = {"frames_per_s": (frames - mark[1]) / dt,
                                     "episodes_per_s": (episodes - mark[2]) / dt}
                            mark = (now, frames, episodes)
                            logger.log(f"{stage.name}/train", gstep, {**m, **rates})
                            bar.set_postfix(loss=f"{float(m['loss']):.3f}",
                                            fps=f"{rates['frames_per_s']:.0f}")
                        step += 1
                        bar.update(1)
                        if interrupt.set or (stop_after_steps is not None
                                             and steps_this_call >= stop_after_steps):
                            bar.close()
                            ckpts.save(gstep, state, {"position": pos.to_json()})
                            raise Interrupted(f"stopped at stage {stage.name}, epoch "
                                              f"{epoch + 1}, batch {bi + 1}")
                        if (deadline is not None and bi < steps_per_epoch - 1
                                and time.time() >= deadline):
                            cut = bi + 1
                            break
                        if (checkpoint_every_s and bi < steps_per_epoch - 1
                                and time.time() - last_save >= checkpoint_every_s):
                            ckpts.save(gstep, state, {"position": pos.to_json()})
                            last_save = time.time()
                    bar.close()
                    train_rate = {"frames_per_s": frames / max(time.time() - t0, 1e-9),
                                  "episodes_per_s": episodes / max(time.time() - t0, 1e-9)}
                    val = {}
                    for split, ds in datasets.items():
                        if split == "train":
                            continue
                        val[split] = validate(eval_step, state["params"], ds, cfg.batch_size,
                                              sizes, shapes, device_frames.get(split), mesh)
                        logger.log(f"{stage.name}/{split}", pos.global_step, val[split],
                                   epoch=epoch + 1)
                    stopped = cut is not None or (deadline is not None and time.time()
                                                  >= deadline and epoch + 1 < stage.epochs)
                    # a stage cut by its time share is over: its position says every epoch
                    pos = Position(si, stage.epochs if stopped else epoch + 1, 0,
                                   pos.global_step)
                    ckpts.save(pos.global_step, state, {"position": pos.to_json()})
                    last_save = time.time()
                    done = epoch + (cut / steps_per_epoch if cut is not None else 1)
                    results["stages"][stage.name] = {"epochs_done": round(done, 4),
                                                     "validation": val, "train": train_rate}
                    if stopped:
                        results["stages"][stage.name]["time_limited"] = {
                            "of_epochs": stage.epochs, "steps": int(state["step"]),
                            "of_steps": stage.epochs * steps_per_epoch,
                            "time_limit_s": time_limit_s}
                    atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
                    if progress:
                        print(_val_line(stage.name, epoch + 1, val))
                        if stopped:
                            print(f"[{stage.name}] its share of --time-limit is spent: ended "
                                  f"after {done:.2f} of {stage.epochs} epochs")
                    if stopped:
                        break
                params = state["params"]
                ran = results["stages"].get(stage.name, {})
                export_model(run_dir / f"model_{stage.name}", params, cfg.model, vocab,
                             cfg.ma_set, {"stage": stage.name, "recipe": cfg.recipe,
                                          "epochs": stage.epochs,
                                          "epochs_done": ran.get("epochs_done", stage.epochs)})
                pos = Position(si + 1, 0, 0, pos.global_step)
    except KeyboardInterrupt:
        raise Interrupted("interrupted twice; the last epoch checkpoint is kept") from None
    finally:
        logger.close()
        ckpts.close()
    results["done"] = True
    atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
    atomic_write_text(run_dir / "results.md", results_table(results))
    return results


def stage_deadline(stages: Sequence[StageConfig], pos: Position, si: int,
                   deadline: float) -> float:
    """When stage ``si`` must end for every stage left to fit before ``deadline``: its share
    of the time left is its epochs left over all stages' epochs left (``pos``: where the run
    is)."""
    left = [s.epochs - (pos.epoch if j == pos.stage else 0)
            for j, s in enumerate(stages) if j >= si]
    now = time.time()
    return now + max(deadline - now, 0.0) * max(left[0], 0) / max(sum(left), 1)


def _val_line(stage: str, epoch: int, val: dict) -> str:
    parts = []
    for split, m in val.items():
        keys = [k for k in ("action_acc", "object_acc", "ma_acc", "retrieval_acc") if k in m]
        parts.append(f"{split}: " + " ".join(f"{k} {m[k]:.3f}" for k in keys))
    return f"[{stage} epoch {epoch}] " + " | ".join(parts)


def results_table(results: dict) -> str:
    """Markdown: the last validation of every stage, one row per split."""
    lines = [f"# Imitation run `{results['run_dir']}` ({results['recipe']}, "
             f"{results['preset']} preset)", ""]
    for stage, r in results["stages"].items():
        lines += [f"## {stage} (epochs {r['epochs_done']}; train "
                  f"{r['train']['frames_per_s']:.0f} frames/s, "
                  f"{r['train']['episodes_per_s']:.1f} episodes/s)", ""]
        keys = sorted({k for m in r["validation"].values() for k in m})
        if not keys:
            lines += ["(no validation split)", ""]
            continue
        lines.append("| split | " + " | ".join(keys) + " |")
        lines.append("|---|" + "---|" * len(keys))
        for split, m in r["validation"].items():
            lines.append(f"| {split} | " + " | ".join(
                f"{m[k]:.3f}" if k in m and math.isfinite(m[k]) else "-" for k in keys) + " |")
        lines.append("")
    return "\n".join(lines)


# ------------------------------------------------------------------------------ CLI


def build_parser() -> argparse.ArgumentParser:
    from train.configs import PRESETS, RECIPES

    p = trainer_parser("python -m train.imitate", __doc__, DEFAULT_OUT, "<recipe>_<preset>",
                       "model.d_model=128, finetune_epochs=2")
    p.add_argument("--preset", choices=sorted(PRESETS), default="cpu",
                   help="sizes and schedule: cpu (small, minutes) or gpu (the paper's)")
    p.add_argument("--recipe", choices=sorted(RECIPES), default="lacma",
                   help="losses and MA conditioning: one row of the paper's ablation table")
    p.add_argument("--init-from", help="exported model (or run directory) to start from")
    p.add_argument("--frames", choices=FRAME_SOURCES, default="auto",
                   help="where batches take their frames from: the frame caches in device "
                        "memory, gathered inside the step, or copied from the host's "
                        "memory-mapped cache; auto: device on a GPU they fit (the results "
                        "do not depend on it)")
    p.add_argument("--time-limit", type=float, metavar="MIN",
                   help="end within about this many minutes (setup included): each stage "
                        "left gets a share in proportion to its epochs and ends early once "
                        "it is spent, validated and exported (results.json: time_limited)")
    p.add_argument("--checkpoint-every", type=float, default=CHECKPOINT_EVERY_S / 60,
                   metavar="MIN", help="minutes between mid-epoch checkpoints (0: only at "
                                       "each epoch's end; default %(default)s)")
    return p


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)
    try:
        cfg = make_config(args.preset, args.recipe, parse_sets(args.set, p), data=args.data,
                          seed=args.seed, generate_preset="" if args.no_generate else "small")
    except ConfigError as e:
        p.error(str(e))
    if args.time_limit is not None and not args.time_limit > 0:
        p.error(f"--time-limit must be > 0 minutes, got {args.time_limit}")
    run_dir = pathlib.Path(args.out) / (args.name or f"{cfg.recipe}_{cfg.preset}")
    initialize_distributed()  # a multi-host job: JAX_COORDINATOR_ADDRESS etc. (parallel.py)
    enable_compile_cache(args.compile_cache)
    code, results = run_job(lambda: train(cfg, run_dir, resume=args.resume,
                                          init_from=args.init_from,
                                          progress=not args.no_progress,
                                          frames=args.frames,
                                          checkpoint_every_s=60 * args.checkpoint_every,
                                          time_limit_s=(60 * args.time_limit
                                                        if args.time_limit else None)),
                            "train.imitate", run_dir, argv, args.resume)
    if code:
        return code
    print(results_table(results))
    print(run_paths(run_dir, "model_finetune"))
    return 0


if __name__ == "__main__":
    sys.exit(main())

