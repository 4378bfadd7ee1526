"""Imitation-training throughput of the LACMA transformer: prints a table, writes JSON.

    python bench/bench_train.py                        # cpu preset (and gpu preset on a GPU)
    python bench/bench_train.py --presets cpu,gpu --steps 20 --out docs/bench

One optimizer step of the fine-tuning stage (L_A + L_CL + object + progress, actions
conditioned on Gumbel-sampled meta-actions: the most expensive stage) on synthetic batches
in the training-batch contract (``lacma_mjx.model.make_dummy_batch``), every episode T steps
long (ALFRED's mean is about 50) with L language tokens. Frames/s counts real steps; the
data loader is not included (frames come from the memory-mapped cache).

    python bench/bench_train.py --padding data/episodes    # padded share, no model, no GPU

``--padding STORE`` instead counts, over the epochs of a store's splits (as ``train.imitate``
batches them: B fixed, a short batch filled with masked rows), how much of the padded batch
is real with one shape for the run (every batch padded to the longest sample of any split)
and with length buckets (``ImitationDataset.bucketed_batches``): real frames / padded frames
(the CNN's work), real tokens / padded tokens (L + 2T rows of the multimodal encoder) and the
attention work, the sum of (L + 2T)^2 per row, bucketed against one shape. It reads the
store's frame caches (built by a training run or ``python -m lacma_mjx.data.frames``) and
writes nothing there.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import platform
import sys
import time

import jax
import numpy as np
import optax

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

from lacma_mjx.model import (LacmaModel, LossWeights, compute_losses, make_dummy_batch,  # noqa: E402
                             make_rngs, model_preset)
from train.configs import DEFAULT_LENGTH_BUCKETS  # noqa: E402

BATCH = {"cpu": 8, "gpu": 32}


def bench(preset: str, batch_size: int, T: int, L: int, S: int, steps: int) -> dict:
    cfg = model_preset(preset)
    batch = make_dummy_batch(cfg, batch_size, T, L, S, np.random.default_rng(0), full=True)
    batch = jax.device_put(batch)
    model = LacmaModel(cfg)
    params = jax.jit(lambda r, b: model.init({"params": r}, b, train=False))(
        jax.random.PRNGKey(0), batch)["params"]
    tx = optax.adamw(1e-4, weight_decay=0.33)
    weights = LossWeights.finetune()

    @jax.jit
    def step(params, opt_state, batch, rng):
        def loss_fn(p):
            out = model.apply({"params": p}, batch, train=True, rngs=make_rngs(rng))
            return compute_losses(out, batch, weights)[0]
        loss, grads = jax.value_and_grad(loss_fn)(params)
        updates, opt_state = tx.update(grads, opt_state, params)
        return optax.apply_updates(params, updates), opt_state, loss

    opt_state = tx.init(params)
    t0 = time.perf_counter()
    params, opt_state, loss = step(params, opt_state, batch, jax.random.PRNGKey(1))
    loss.block_until_ready()
    compile_s = time.perf_counter() - t0
    t0 = time.perf_counter()
    for i in range(steps):
        params, opt_state, loss = step(params, opt_state, batch, jax.random.PRNGKey(i))
    loss.block_until_ready()
    dt = (time.perf_counter() - t0) / steps
    n_params = sum(int(np.prod(x.shape)) for x in jax.tree_util.tree_leaves(params))
    return {"preset": preset, "batch": batch_size, "T": T, "L": L, "params_M": n_params / 1e6,
            "d_model": cfg.d_model, "compile_s": compile_s, "step_ms": dt * 1e3,
            "frames_per_s": batch_size * T / dt, "episodes_per_s": batch_size / dt,
            "loss": float(loss)}


def padding_report(store_path: str, batch_size: int, epochs: int,
                   max_shapes: int | None = DEFAULT_LENGTH_BUCKETS,
                   splits: tuple[str, ...] = ("train", "valid_seen", "valid_unseen")
                   ) -> list[dict]:
    """Per split: real / padded frames and tokens of ``epochs`` epochs, one shape against
    length buckets (the ladder of at most ``max_shapes`` shapes, None = one per multiple of
    16, over every split read, as ``train.imitate`` makes it)."""
    from lacma_mjx.data.batches import ImitationDataset, bucket_shapes
    from lacma_mjx.data.frames import FrameCache, cache_dir, cache_key, store_camera
    from lacma_mjx.data.store import EpisodeStore

    store = EpisodeStore.open(store_path)
    sets = {}
    for split in splits:
        if split not in store.splits() or store.num_episodes(split) == 0:
            continue
        frames = FrameCache.open(cache_dir(store, split),
                                 cache_key(store, split, store_camera(store)))
        sets[split] = ImitationDataset(store, split, None, frames=frames,
                                       annotations="train" if split == "train" else "first")
    sizes = {k: max(ds.max_sizes[k] for ds in sets.values()) for k in ("L", "T", "S")}
    shapes = bucket_shapes(list(sets.values()), max_shapes=max_shapes)
    rows = []
    for split, ds in sets.items():
        real = ds.sample_sizes()
        rungs = ds.sample_rungs(shapes)
        shuffle = split == "train"  # validation batches in store order, as validate() does
        acc = {k: 0.0 for k in ("real_frames", "real_tokens", "fixed_frames", "fixed_tokens",
                                "fixed_attn", "bucket_frames", "bucket_tokens", "bucket_attn",
                                "batches")}
        used = set()
        per_rung: dict[int, int] = {}
        for epoch in range(epochs):
            for ix in ds.batch_indices(batch_size, seed=0, epoch=epoch, shuffle=shuffle):
                acc["fixed_frames"] += batch_size * sizes["T"]
                acc["fixed_tokens"] += batch_size * (sizes["L"] + 2 * sizes["T"])
                acc["fixed_attn"] += batch_size * (sizes["L"] + 2 * sizes["T"]) ** 2
                acc["batches"] += 1
            for ix in ds.bucketed_batch_indices(batch_size, shapes, seed=0, epoch=epoch,
                                                shuffle=shuffle):
                r = int(rungs[ix].max())
                used.add(r)
                per_rung[r] = per_rung.get(r, 0) + 1
                t, ll = shapes[r]["T"], shapes[r]["L"]
                acc["bucket_frames"] += batch_size * t
                acc["bucket_tokens"] += batch_size * (ll + 2 * t)
                acc["bucket_attn"] += batch_size * (ll + 2 * t) ** 2
            acc["real_frames"] += int(real["T"].sum())
            acc["real_tokens"] += int((real["L"] + 2 * real["T"]).sum())
        rows.append({
            "split": split, "samples": len(ds), "batch": batch_size, "epochs": epochs,
            "mean_T": float(real["T"].mean()), "mean_L": float(real["L"].mean()),
            "one_shape": f"{sizes['T']}/{sizes['L']}/{sizes['S']}",
            "bucket_shapes_used": len(used), "ladder_shapes": len(shapes),
            "batches_per_rung_T": {str(shapes[r]["T"]): n for r, n in sorted(per_rung.items())},
            "frames_real_share_fixed": acc["real_frames"] / acc["fixed_frames"],
            "frames_real_share_buckets": acc["real_frames"] / acc["bucket_frames"],
            "tokens_real_share_fixed": acc["real_tokens"] / acc["fixed_tokens"],
            "tokens_real_share_buckets": acc["real_tokens"] / acc["bucket_tokens"],
            "frames_buckets_over_fixed": acc["bucket_frames"] / acc["fixed_frames"],
            "attention_buckets_over_fixed": acc["bucket_attn"] / acc["fixed_attn"]})
    ladder = ", ".join(f"{x['T']}/{x['L']}/{x['S']}" for x in shapes)
    print(f"{store_path}: batch {batch_size}, {epochs} epoch(s) per split; length-bucket "
          f"ladder (T/L/S) {ladder}; one shape {sizes['T']}/{sizes['L']}/{sizes['S']}")
    return rows


def padding_table(rows: list[dict]) -> str:
    lines = ["| split | samples | mean T | mean L | real frames, one shape | real frames, "
             "buckets | real tokens, one shape | real tokens, buckets | shapes used | padded "
             "frames, buckets / one shape | attention, buckets / one shape |",
             "|" + "---|" * 11]
    for r in rows:
        lines.append(
            f"| {r['split']} | {r['samples']} | {r['mean_T']:.1f} | {r['mean_L']:.1f} | "
            f"{r['frames_real_share_fixed']:.1%} | {r['frames_real_share_buckets']:.1%} | "
            f"{r['tokens_real_share_fixed']:.1%} | {r['tokens_real_share_buckets']:.1%} | "
            f"{r['bucket_shapes_used']} | {r['frames_buckets_over_fixed']:.2f} | "
            f"{r['attention_buckets_over_fixed']:.2f} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--presets", default=None, help="comma list (default: cpu, plus gpu on a GPU)")
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--T", type=int, default=48)
    p.add_argument("--L", type=int, default=80)
    p.add_argument("--S", type=int, default=8)
    p.add_argument("--out", help="directory for bench_train.json / bench_train.md")
    p.add_argument("--padding", metavar="STORE",
                   help="report the padded share of a store's epochs, one shape against "
                        "length buckets (no model is run)")
    p.add_argument("--batch", type=int, default=BATCH["cpu"],
                   help="batch size of --padding (default: the cpu preset's)")
    p.add_argument("--epochs", type=int, default=5, help="epochs counted by --padding")
    p.add_argument("--buckets", type=int, default=DEFAULT_LENGTH_BUCKETS,
                   help="--padding: the most shapes of the ladder (train.imitate's "
                        "length_buckets; default its default, 4; 0 = one per multiple of 16)")
    args = p.parse_args(argv)
    if args.padding:
        rows = padding_report(args.padding, args.batch, args.epochs, args.buckets or None)
        table = padding_table(rows)
        print(table)
        if args.out:
            out = pathlib.Path(args.out)
            out.mkdir(parents=True, exist_ok=True)
            (out / "bench_padding.json").write_text(json.dumps({"rows": rows}, indent=1))
            (out / "bench_padding.md").write_text(table + "\n")
        return 0
    backend = jax.default_backend()
    presets = args.presets.split(",") if args.presets else (
        ["cpu", "gpu"] if backend == "gpu" else ["cpu"])
    device = jax.devices()[0].device_kind
    rows = []
    for preset in presets:
        r = bench(preset, BATCH[preset], args.T, args.L, args.S, args.steps)
        r["device"] = device
        rows.append(r)
        print(f"{preset}: {r['frames_per_s']:.0f} frames/s", flush=True)
    head = ("| device | preset | d_model | params (M) | batch | T | L | compile (s) | step (ms) "
            "| frames/s | episodes/s |")
    lines = [head, "|" + "---|" * 11]
    for r in rows:
        lines.append(f"| {r['device']} | {r['preset']} | {r['d_model']} | {r['params_M']:.2f} | "
                     f"{r['batch']} | {r['T']} | {r['L']} | {r['compile_s']:.1f} | "
                     f"{r['step_ms']:.1f} | {r['frames_per_s']:.0f} | {r['episodes_per_s']:.1f} |")
    table = "\n".join(lines)
    print(table)
    if args.out:
        out = pathlib.Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        meta = {"jax": jax.__version__, "backend": backend, "python": platform.python_version(),
                "cpu_count": __import__("os").cpu_count()}
        (out / "bench_train.json").write_text(json.dumps({"meta": meta, "rows": rows}, indent=1))
        (out / "bench_train.md").write_text(table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
