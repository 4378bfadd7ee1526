"""Imitation-training throughput of the LACMA transformer: prints a table, writes JSON.

    python bench/bench_train.py                        # cpu preset (and gpu preset on a GPU)
    python bench/bench_train.py --presets cpu,gpu --steps 20 --out docs/bench

One optimizer step of the fine-tuning stage (L_A + L_CL + object + progress, actions
conditioned on Gumbel-sampled meta-actions: the most expensive stage) on synthetic batches
in the training-batch contract (``lacma_mjx.model.make_dummy_batch``), every episode T steps
long (ALFRED's mean is about 50) with L language tokens. Frames/s counts real steps; the
data loader is not included (frames come from the memory-mapped cache).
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


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--presets", default=None, help="comma list (default: cpu, plus gpu on a GPU)")
    p.add_argument("--steps", type=int, default=10)
    p.add_argument("--T", type=int, default=48)
    p.add_argument("--L", type=int, default=80)
    p.add_argument("--S", type=int, default=8)
    p.add_argument("--out", help="directory for bench_train.json / bench_train.md")
    args = p.parse_args(argv)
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
