"""Where a generation shard's device time goes (the profile behind docs/BENCHMARKS.md).

Runs ``--shards`` shards of ``--batch`` expert attempts of the ALFRED preset's train split, as
``lacma_mjx.data.generate`` does but timing every expert tick (blocked, so the numbers are the
device's), and prints per shard: steps until the last env is done, mean / max episode length,
the mean fraction of envs still live per step (the batch's utilisation), ticks with and without
any navigation plan, seconds per tick of each kind; plus one bare env step (physics and
render) at the same batch for comparison. The first shard includes compilation.

  PYTHONPATH=. python bench/bench_gen.py --batch 64 --shards 2        # a CPU smoke run
  PYTHONPATH=. python bench/bench_gen.py --batch 16 --scenes 8 --shards 0 --plan-parts

``generate`` instead runs ``lacma_mjx.data.generate`` itself (its flags; ``--out DIR``: the
store goes to DIR/store, made afresh, and the figures to DIR/bench_gen_run.json) and prints
each split's seconds per phase and episodes/s, and the run's wall time:

  PYTHONPATH=. python bench/bench_gen.py generate --preset small --out /tmp/gen_run
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import pathlib
import shutil
import sys
import time

T_START = time.perf_counter()  # (imports of jax and the package included in the run's wall)

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data import generate as G
from lacma_mjx.sim.env import HouseEnv
from lacma_mjx.tasks import navigation as nav
from lacma_mjx.tasks.expert import Expert
from lacma_mjx.utils import enable_compile_cache

# The phases of a split's summary, in the order they happen (docs/BENCHMARKS.md says what each
# covers; rollout includes tick_wait, finish runs beside the rollout on a thread).
PHASES = ("warm_up", "tasks", "rollout", "tick_wait", "hash_wait", "finish", "write",
          "finish_wait")


def shard_inputs(gen: G.Generator, shard: int):
    """The shard's (reset state, program), drawn as ``Generator.load_shard`` draws them."""
    return gen.reset_shard(*gen.sample_shard("train", shard)[1:])


def profile_shard(gen: G.Generator, shard: int) -> dict:
    state, prog = shard_inputs(gen, shard)
    expert = gen.expert
    es = expert.init(prog.kind.shape[0])
    t_plan, t_free, live_frac, lengths = [], [], [], np.zeros(prog.kind.shape[0], int)
    t0 = time.perf_counter()
    for _ in range(gen.env.config.max_steps):
        was_done = np.asarray(state.done) > 0
        if was_done.all():
            break
        planned0 = np.asarray(es.planned)
        ts = time.perf_counter()
        state, es, action, _ = expert._tick(state, es, prog)
        jax.block_until_ready(action)
        dt = time.perf_counter() - ts
        (t_plan if np.any(np.asarray(es.planned) != planned0) else t_free).append(dt)
        live_frac.append(1.0 - was_done.mean())
        lengths += ~was_done
    wall = time.perf_counter() - t0
    steps = len(live_frac)
    return {"shard": shard, "seconds": round(wall, 2), "steps": steps,
            "mean_len": round(float(lengths.mean()), 1), "max_len": int(lengths.max()),
            "live": round(float(np.mean(live_frac)), 3),
            "plan_ticks": len(t_plan), "free_ticks": len(t_free),
            "ms_plan_tick": round(1e3 * float(np.median(t_plan)), 2) if t_plan else None,
            "ms_free_tick": round(1e3 * float(np.median(t_free)), 2) if t_free else None,
            "s_in_plan_ticks": round(float(np.sum(t_plan)), 2)}


def bare_step_ms(gen: G.Generator, reps: int = 20) -> float:
    state, _ = shard_inputs(gen, 0)
    action = jnp.zeros((gen.cfg.batch, 2), jnp.int32)
    s = gen._step(state, action)
    jax.block_until_ready(s.obs["rgb"])
    t0 = time.perf_counter()
    for _ in range(reps):
        s = gen._step(s, action)
    jax.block_until_ready(s.obs["rgb"])
    return 1e3 * (time.perf_counter() - t0) / reps


def plan_parts(gen: G.Generator, reps: int = 3) -> dict[str, float]:
    """ms per call of one batched navigation plan (every env of shard 0 planning its first
    NAV op): whole, without the after-world windows (what a chunk of envs that need none
    runs), without any pre-rendered candidate windows, and the distance field alone: which
    part of planning costs."""
    state, prog = shard_inputs(gen, 0)
    sim = state.pipeline_state
    es = gen.expert.init(prog.kind.shape[0])

    def ms(f, *args):
        out = jax.block_until_ready(f(*args))  # compiles
        t0 = time.perf_counter()
        for _ in range(reps):
            out = f(*args)
        jax.block_until_ready(out)
        return out, round(1e3 * (time.perf_counter() - t0) / reps, 2)

    planned, with_render = ms(jax.jit(jax.vmap(gen.expert._plan_one)), es, prog, sim)
    _, before = ms(jax.jit(jax.vmap(lambda e, p, s: gen.expert._plan_one(
        e, p, s, with_after=False))), es, prog, sim)
    needs = int(np.sum(np.asarray(jax.vmap(gen.expert._needs_after)(prog, es.ptr, sim))))
    blind = Expert(HouseEnv(gen.scenes, dataclasses.replace(gen.env.config, render=False)))
    _, without = ms(jax.jit(jax.vmap(blind._plan_one)), es, prog, sim)
    cost = jnp.where(planned.goal, 0, nav.INF).astype(jnp.int32)
    _, field = ms(jax.jit(jax.vmap(nav.distance_field)), gen.expert.free[sim.world.scene], cost)
    return {"ms_plan": with_render, "ms_plan_without_after_world": before,
            "envs_needing_after_world": needs, "ms_plan_without_prerender": without,
            "ms_distance_field": field}


def run_generate(argv: list[str]) -> dict:
    """``generate`` mode: one generation run with ``lacma_mjx.data.generate``'s flags."""
    p = G.build_parser()
    p.prog = "bench_gen.py generate"
    p.set_defaults(out="bench_out/gen_run")  # never the default dataset directory
    args = p.parse_args(argv)
    cfg = G.config_from_args(p, args)
    out = pathlib.Path(args.out)
    store = out / "store"
    shutil.rmtree(store, ignore_errors=True)
    enable_compile_cache(args.compile_cache)
    t0 = time.perf_counter()
    summary = G.generate(cfg, store, progress=not args.no_progress, workers=args.workers,
                         slots=args.slots, draw_ahead=args.draw_ahead)
    wall = time.perf_counter() - t0
    workers = G.default_workers(cfg.batch) if args.workers is None else args.workers
    dev = jax.devices()[0].device_kind
    print(f"device {dev}, {os.cpu_count()} CPU cores, batch {cfg.batch}, slots "
          f"{args.slots or cfg.batch}, workers {workers}, draw ahead "
          f"{args.draw_ahead if args.draw_ahead is not None else 'default'}, compile cache "
          f"{args.compile_cache or 'off'}")
    cols = ["split", "episodes", "seconds", "episodes/s", "ticks", "utilisation", *PHASES]
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for split, r in summary.items():
        ph = r["phase_seconds"]
        print("| " + " | ".join(str(x) for x in (
            split, r["episodes"], r["seconds"],
            round(r["episodes"] / max(r["seconds"], 1e-9), 2),
            r["rollout_ticks"], r["batch_utilisation"], *(ph.get(k, 0.0) for k in PHASES)))
            + " |")
    episodes = sum(r["episodes"] for r in summary.values())
    since_start = time.perf_counter() - T_START
    print(f"{episodes} episodes: generate() {wall:.1f} s ({episodes / wall:.1f} episodes/s), "
          f"{since_start:.1f} s since the process started")
    result = {"device": dev, "cpu_cores": os.cpu_count(), "argv": argv, "config":
              dataclasses.asdict(cfg), "workers": workers, "slots": args.slots or cfg.batch,
              "draw_ahead": args.draw_ahead, "generate_seconds": round(wall, 2),
              "seconds_since_start": round(since_start, 2), "episodes": episodes,
              "episodes_per_second": round(episodes / wall, 2), "splits": summary}
    out.mkdir(parents=True, exist_ok=True)
    (out / "bench_gen_run.json").write_text(json.dumps(result, indent=1))
    return result


def main() -> None:
    if sys.argv[1:2] == ["generate"]:
        run_generate(sys.argv[2:])
        return
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--batch", type=int, default=1024)
    p.add_argument("--shards", type=int, default=3)
    p.add_argument("--scenes", type=int, default=0, help="scenes per split (0: all)")
    p.add_argument("--plan-chunk", type=int, default=0,
                   help="envs planned together (0: the expert's default, an eighth of the batch)")
    p.add_argument("--plan-parts", action="store_true",
                   help="also time one batched plan with / without its pre-render")
    p.add_argument("--out", help="directory for bench_gen.json")
    a = p.parse_args()
    gen = G.Generator(G.GenConfig(batch=a.batch, scenes_per_split=a.scenes), workers=0)
    gen.expert.plan_chunk = a.plan_chunk or None  # read when the tick is first traced
    rows = [profile_shard(gen, k) for k in range(a.shards)]
    step_ms = bare_step_ms(gen)
    dev = jax.devices()[0].device_kind
    chunk = a.plan_chunk or max(1, a.batch // 8)
    print(f"device {dev}, batch {a.batch}, plan chunk {chunk}, bare env step {step_ms:.2f} ms")
    if rows:
        keys = list(rows[0])
        print("| " + " | ".join(keys) + " |")
        print("|" + "---|" * len(keys))
        for r in rows:
            print("| " + " | ".join(str(r[k]) for k in keys) + " |")
    parts = plan_parts(gen) if a.plan_parts else None
    if parts:
        print(f"one plan of {a.batch} envs: " + ", ".join(f"{k} {v}" for k, v in parts.items()))
    if a.out:
        pathlib.Path(a.out).mkdir(parents=True, exist_ok=True)
        (pathlib.Path(a.out) / "bench_gen.json").write_text(json.dumps(
            {"device": dev, "batch": a.batch, "plan_chunk": chunk, "bare_step_ms": step_ms,
             "shards": rows, "plan_parts": parts}, indent=1))


if __name__ == "__main__":
    main()
