"""Segmentation pre-training of the frame encoder's CNN trunk: ``python -m train.pretrain_vision``.

E.T. (and LACMA after it) feeds the transformer features of a frozen backbone pre-trained on
ALFRED frames as part of a detector. This job is that step here: the trunk of the model's
frame encoder (``transformer.cnn_trunk``, RGB-D input) plus a light decoder learn to predict
the class-segmentation map of the expert frames of the train split
(``lacma_mjx/model/seg_pretrain.py``); per epoch, pixel accuracy and mean IoU on the
validation splits. The trunk is exported to ``<run>/vision/`` and used by imitation with

    python -m train.pretrain_vision                      # cpu preset, small dataset (~1 min)
    python -m train.imitate --set vision_init=runs/vision/cpu      # trunk copied and frozen
    python -m train.imitate --set vision_init=runs/vision/cpu --set freeze_vision=false

A run directory (``--out``/``--name``, default ``runs/vision/<preset>``) holds
``config.json``, ``checkpoints/`` (orbax, every epoch and on interrupt; ``--resume``
continues), ``vision/`` (the exported trunk), ``tb/``, ``metrics.jsonl`` and
``results.json`` / ``results.md`` and ``predictions.png`` (frames of the last validation
split: RGB, target and predicted class maps). Exit codes as ``train.imitate``: 0 done, 2 bad input,
3 NaN loss, 130 interrupted.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import pathlib
import sys
import time
from collections.abc import Callable
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
import optax

from lacma_mjx.data.frames import FrameCache, ensure_frames
from lacma_mjx.model import seg_pretrain
from lacma_mjx.model.config import ModelConfig, model_preset
from lacma_mjx.scenes.catalog import NUM_CLASSES
from lacma_mjx.utils import atomic_write_bytes, atomic_write_text, enable_compile_cache
from train.checkpoints import RunCheckpoints, export_vision
from train.configs import ConfigError, model_override, parse_like, replace_model
from train.imitate import prepare_data
from train.runs import (Diverged, Interrupted, InterruptFlag, RunError, RunLogger,
                        check_run_dir, parse_sets, run_job,
                        trainer_parser)

DEFAULT_OUT = "runs/vision"

PRESETS: dict[str, dict[str, Any]] = {
    "cpu": dict(epochs=15, batch_size=32, lr=3e-3),
    "gpu": dict(epochs=10, batch_size=256, lr=1e-3),
}


@dataclasses.dataclass(frozen=True)
class VisionConfig:
    """Everything a segmentation pre-training run depends on (saved as ``config.json``)."""

    preset: str = "cpu"
    data: str = "data/episodes"
    generate_preset: str = "small"
    model: ModelConfig = dataclasses.field(
        default_factory=lambda: model_preset("cpu", use_seg=False))
    epochs: int = 15
    batch_size: int = 32
    lr: float = 3e-3
    weight_decay: float = 1e-4
    warmup_steps: int = 50
    grad_clip: float = 1.0
    seed: int = 0
    valid_splits: tuple[str, ...] = ("valid_seen", "valid_unseen")
    log_every: int = 10

    def __post_init__(self) -> None:
        if self.model.use_seg:
            raise ConfigError("segmentation pre-training cannot see the class map: "
                              "model.use_seg must be false")
        if self.epochs < 0 or self.batch_size < 1 or not self.lr > 0:
            raise ConfigError(f"epochs must be >= 0, batch_size >= 1 and lr > 0; got "
                              f"{self.epochs}, {self.batch_size}, {self.lr}")

    def to_json(self) -> dict:
        d = dataclasses.asdict(self)
        d["model"] = self.model.to_json()
        return d


def make_vision_config(preset: str = "cpu", overrides: dict[str, str] | None = None,
                       **fields: Any) -> VisionConfig:
    """A config from a preset (the model preset of the same name, without the seg input),
    typed ``fields`` and ``--set`` string ``overrides`` (``model.<field>`` or a top key)."""
    if preset not in PRESETS:
        raise ConfigError(f"unknown preset {preset!r}; choose from {sorted(PRESETS)}")
    model = model_preset(preset, use_seg=False)
    flat: dict[str, Any] = {**PRESETS[preset], **fields}
    model_over: dict[str, Any] = {}
    defaults = {f.name: f.default for f in dataclasses.fields(VisionConfig)}
    for key, text in (overrides or {}).items():
        if key.startswith("model."):
            name, model_over[name] = model_override(model, key, text)
        elif key in defaults and key not in ("model", "preset"):
            flat[key] = parse_like(flat.get(key, defaults[key]), text, key)
        else:
            raise ConfigError(f"unknown config key {key!r} (in --set {key}={text}); keys are "
                              f"{sorted(set(defaults) - {'model', 'preset'})} and model.<field>")
    model = replace_model(model, model_over)
    return VisionConfig(preset=preset, model=model, **flat)


def build_steps(net: seg_pretrain.SegPretrainNet, tx: optax.GradientTransformation
                ) -> tuple[Callable, Callable]:
    """Jitted ``train_step(state, rgb, depth, seg)`` and ``eval_step(params, rgb, depth, seg,
    valid) -> confusion``."""
    side = seg_pretrain.output_resolution(net.cfg)

    def loss_fn(params, rgb, depth, seg):
        logits = net.apply({"params": params}, rgb, depth)
        return seg_pretrain.seg_loss(logits, seg_pretrain.seg_targets(seg, side))

    @jax.jit
    def train_step(state, rgb, depth, seg):
        (loss, metrics), grads = jax.value_and_grad(loss_fn, has_aux=True)(
            state["params"], rgb, depth, seg)
        updates, opt_state = tx.update(grads, state["opt_state"], state["params"])
        params = optax.apply_updates(state["params"], updates)
        return ({"params": params, "opt_state": opt_state, "step": state["step"] + 1},
                dict(metrics, loss=loss))

    @jax.jit
    def eval_step(params, rgb, depth, seg, valid):
        logits = net.apply({"params": params}, rgb, depth)
        return seg_pretrain.confusion(logits, seg_pretrain.seg_targets(seg, side),
                                      net.cfg.num_classes, valid)

    return train_step, eval_step


def _batch(cache: FrameCache, idx: np.ndarray) -> tuple[jax.Array, ...]:
    idx = np.sort(idx)  # memmap reads in file order
    return (jnp.asarray(cache.rgb[idx]), jnp.asarray(cache.depth[idx]),
            jnp.asarray(cache.seg[idx]))


def validate(eval_step: Callable, params: Any, cache: FrameCache, batch_size: int,
             num_classes: int) -> dict[str, float]:
    """Pixel accuracy, mIoU (all classes present / object classes) and the background share
    of the target pixels (the accuracy of always answering background) over a split."""
    n = len(cache.seg)
    conf = np.zeros((num_classes, num_classes), np.int64)
    for start in range(0, n, batch_size):
        idx = np.arange(start, start + batch_size)
        valid = idx < n
        rgb, depth, seg = _batch(cache, np.where(valid, idx, 0))
        conf += np.asarray(jax.device_get(eval_step(params, rgb, depth, seg,
                                                    jnp.asarray(valid))))
    out = seg_pretrain.iou_metrics(conf)
    out["background_share"] = float(conf[0].sum() / max(conf.sum(), 1))
    return out


def write_predictions(path: pathlib.Path, net: seg_pretrain.SegPretrainNet, params: Any,
                      cache: FrameCache, n: int = 8) -> None:
    """A PNG to eyeball what the trunk sees: ``n`` frames spread over a split, one column
    each; rows: RGB, target class map, predicted class map (one fixed colour per class)."""
    import io

    from PIL import Image

    from lacma_mjx.tools.render_scene import instance_palette

    idx = np.linspace(0, len(cache.seg) - 1, min(n, len(cache.seg))).astype(int)
    rgb, depth, seg = _batch(cache, idx)
    side = seg_pretrain.output_resolution(net.cfg)
    pred = np.asarray(jnp.argmax(net.apply({"params": params}, rgb, depth), -1))
    target = np.asarray(seg_pretrain.seg_targets(seg, side))
    h = rgb.shape[1]

    def up(m: np.ndarray) -> np.ndarray:  # class map -> colour image at frame size
        return instance_palette(np.repeat(np.repeat(m, h // side, 0), h // side, 1))

    columns = [np.concatenate([np.asarray(rgb[i]), up(target[i]), up(pred[i])], 0)
               for i in range(len(idx))]
    buf = io.BytesIO()
    Image.fromarray(np.concatenate(columns, 1).astype(np.uint8)).save(buf, format="PNG")
    atomic_write_bytes(path, buf.getvalue())


def train(cfg: VisionConfig, run_dir: str | pathlib.Path, *, resume: bool = False,
          progress: bool = True, stop_after_steps: int | None = None) -> dict:
    """Runs (or resumes) the pre-training in ``run_dir``; exports ``run_dir/vision``."""
    from tqdm import tqdm

    run_dir = pathlib.Path(run_dir)
    store, _ = prepare_data(cfg.data, cfg.generate_preset, progress)
    camera = int(store.config.get("camera", cfg.model.image_size))
    cfg = dataclasses.replace(cfg, model=dataclasses.replace(
        cfg.model, image_size=camera, num_classes=NUM_CLASSES))
    resuming = check_run_dir(run_dir, cfg.to_json(), resume)
    splits = [split for split in ("train", *cfg.valid_splits)
              if split in store.splits() and store.num_episodes(split) > 0]
    store.check_shards(splits)  # a corrupt shard stops the run before anything is rendered
    caches = {split: ensure_frames(store, split, progress=progress) for split in splits}
    train_frames = caches["train"]
    n = len(train_frames.seg)
    steps_per_epoch = n // cfg.batch_size
    if steps_per_epoch == 0:
        raise RunError(f"the train split has {n} frames, fewer than one batch of "
                       f"{cfg.batch_size} (--set batch_size=...)")
    run_dir.mkdir(parents=True, exist_ok=True)
    if not resuming:
        atomic_write_text(run_dir / "config.json", json.dumps(cfg.to_json(), indent=1))

    net = seg_pretrain.SegPretrainNet(cfg.model)
    rgb0, depth0, _ = _batch(train_frames, np.arange(min(2, n)))
    params = net.init(jax.random.PRNGKey(cfg.seed), rgb0, depth0)["params"]
    total = max(cfg.epochs * steps_per_epoch, cfg.warmup_steps + 1)
    schedule = optax.warmup_cosine_decay_schedule(0.0, cfg.lr, max(cfg.warmup_steps, 1), total)
    tx = optax.chain(optax.clip_by_global_norm(cfg.grad_clip),
                     optax.adamw(schedule, weight_decay=cfg.weight_decay))
    state = {"params": params, "opt_state": tx.init(params), "step": jnp.zeros((), jnp.int32)}
    train_step, eval_step = build_steps(net, tx)
    ckpts = RunCheckpoints(run_dir)
    epoch0, batch0 = 0, 0
    if resuming and ckpts.latest_step() is not None:
        state, meta = ckpts.restore(ckpts.latest_step(), state)
        epoch0, batch0 = meta["position"]["epoch"], meta["position"]["batch"]
        print(f"resumed {run_dir} at epoch {epoch0 + 1}, batch {batch0}")
    logger = RunLogger(run_dir)
    results: dict[str, Any] = {"run_dir": str(run_dir), "preset": cfg.preset,
                               "train_frames": n, "epochs": []}
    if (run_dir / "results.json").exists():
        results = json.loads((run_dir / "results.json").read_text())
    steps_this_call = 0
    try:
        with InterruptFlag() as interrupt:
            for epoch in range(epoch0, cfg.epochs):
                order = np.random.default_rng(cfg.seed * 1009 + epoch).permutation(n)
                start = batch0 if epoch == epoch0 else 0
                bar = tqdm(total=steps_per_epoch, initial=start, disable=not progress,
                           desc=f"vision {epoch + 1}/{cfg.epochs}", unit="batch")
                t0, frames = time.time(), 0
                for bi in range(start, steps_per_epoch):
                    batch = _batch(train_frames, order[bi * cfg.batch_size:
                                                       (bi + 1) * cfg.batch_size])
                    step = int(state["step"])
                    state, metrics = train_step(state, *batch)
                    steps_this_call += 1
                    frames += cfg.batch_size
                    if step % cfg.log_every == 0 or bi == steps_per_epoch - 1:
                        m = jax.device_get(metrics)
                        if not np.isfinite(m["loss"]):
                            raise Diverged(f"loss is {m['loss']} at epoch {epoch + 1}, step "
                                           f"{step}; the last checkpoint in {ckpts.dir} is kept")
                        fps = frames / max(time.time() - t0, 1e-9)
                        logger.log("vision/train", step + 1, {**m, "frames_per_s": fps})
                        bar.set_postfix(loss=f"{float(m['loss']):.3f}", fps=f"{fps:.0f}")
                    bar.update(1)
                    if interrupt.set or (stop_after_steps is not None
                                         and steps_this_call >= stop_after_steps):
                        bar.close()
                        ckpts.save(int(state["step"]), state,
                                   {"position": {"epoch": epoch, "batch": bi + 1}})
                        raise Interrupted(f"stopped at epoch {epoch + 1}, batch {bi + 1}")
                bar.close()
                fps = frames / max(time.time() - t0, 1e-9)
                val = {split: validate(eval_step, state["params"], cache, cfg.batch_size,
                                       cfg.model.num_classes)
                       for split, cache in caches.items() if split != "train"}
                for split, m in val.items():
                    logger.log(f"vision/{split}", int(state["step"]), m, epoch=epoch + 1)
                ckpts.save(int(state["step"]), state,
                           {"position": {"epoch": epoch + 1, "batch": 0}})
                results["epochs"] = [e for e in results["epochs"] if e["epoch"] <= epoch]
                results["epochs"].append({"epoch": epoch + 1, "validation": val,
                                          "train_frames_per_s": fps})
                atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
                if progress:
                    print(f"[vision epoch {epoch + 1}] " + " | ".join(
                        f"{s}: pixel_acc {m['pixel_acc']:.3f} miou {m['miou']:.3f}"
                        for s, m in val.items()))
    except KeyboardInterrupt:
        raise Interrupted("interrupted twice; the last epoch checkpoint is kept") from None
    finally:
        logger.close()
        ckpts.close()
    last = results["epochs"][-1]["validation"] if results["epochs"] else {}
    export_vision(run_dir / "vision", seg_pretrain.trunk_of(state["params"]), cfg.model,
                  {"epochs": cfg.epochs, "train_frames": n, "validation": last,
                   "data": str(cfg.data)})
    shown = [s for s in caches if s != "train"][-1:] or ["train"]
    write_predictions(run_dir / "predictions.png", net, state["params"], caches[shown[0]])
    results["done"] = True
    results["predictions"] = {"split": shown[0], "png": str(run_dir / "predictions.png")}
    atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
    atomic_write_text(run_dir / "results.md", results_table(results))
    return results


def results_table(results: dict) -> str:
    """Markdown: the validation of every epoch, one row per (epoch, split)."""
    lines = [f"# Segmentation pre-training `{results['run_dir']}` ({results['preset']} preset, "
             f"{results['train_frames']} train frames)", "",
             "| epoch | split | pixel_acc | miou | object_miou | background_share |",
             "|---|---|---|---|---|---|"]
    for e in results["epochs"]:
        for split, m in e["validation"].items():
            lines.append(f"| {e['epoch']} | {split} | " + " | ".join(
                f"{m[k]:.3f}" if math.isfinite(m[k]) else "-"
                for k in ("pixel_acc", "miou", "object_miou", "background_share")) + " |")
    return "\n".join(lines) + "\n"


def build_parser() -> argparse.ArgumentParser:
    p = trainer_parser("python -m train.pretrain_vision", __doc__, DEFAULT_OUT, "<preset>",
                       "epochs=8, model.cnn_channels=[16,32,32]")
    p.add_argument("--preset", choices=sorted(PRESETS), default="cpu",
                   help="trunk sizes (the model preset of that name) and schedule")
    return p


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)
    try:
        cfg = make_vision_config(args.preset, parse_sets(args.set, p), data=args.data,
                                 seed=args.seed,
                                 generate_preset="" if args.no_generate else "small")
    except ConfigError as e:
        p.error(str(e))
    run_dir = pathlib.Path(args.out) / (args.name or cfg.preset)
    enable_compile_cache(args.compile_cache)
    code, results = run_job(lambda: train(cfg, run_dir, resume=args.resume,
                                          progress=not args.no_progress),
                            "train.pretrain_vision", run_dir, argv, args.resume)
    if code:
        return code
    print(results_table(results))
    print(f"run: {run_dir}\n  trunk       {run_dir / 'vision'}  (python -m train.imitate "
          f"--set vision_init={run_dir})\n  tensorboard {run_dir / 'tb'}\n"
          f"  results     {run_dir / 'results.json'}, {run_dir / 'results.md'}, "
          f"{run_dir / 'predictions.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
