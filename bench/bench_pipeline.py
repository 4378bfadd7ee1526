"""The imitation pipeline end to end, as a user runs it: generation, time to the first
optimizer step on a store whose frames are not rendered yet, and steady training speed
against the bare train step. Prints one table, writes JSON + markdown.

    python bench/bench_pipeline.py --out bench_out/pipeline                  # small, any machine
    python bench/bench_pipeline.py --train 4000 --eval 100 --gen-batch 1024 \\
        --preset gpu --steps 400 --out bench_out/pipeline                    # on a GPU

Stages (each one's result is written as soon as it is measured; a rerun into the same
``--work`` directory reuses a store that was generated completely):

1. ``generate``: ``lacma_mjx.data.generate.generate`` of ``--train`` train episodes and
   ``--eval`` per evaluation split (ALFRED-size scenes: every scene of each split), batch
   ``--gen-batch``: seconds, episodes/s, seconds per phase (compile included: run with a
   cold compile cache for the cold figure).
2. ``train`` per frame source (``--sources``, default ``device,host``): ``train.imitate.train``
   of the fine-tuning stage (``--recipe``, no pre-training, so the step matches the bare one)
   for ``--steps`` optimizer steps. The first source's run renders the frame caches (by
   replay on the device): ``first_step_s`` is from the call's start to the first optimizer
   step's end, rendering, uploads and compiles included. Steady frames/s: the median of the
   logged windows (``log_every`` steps each) of the run's second half, real frames only.
3. ``bare``: ``bench/bench_train.py``'s step (the same preset, batch and stage's losses, every
   episode ``--T`` real steps, no padding, no loader): real frames/s, and each source's steady
   rate as a share of it.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import platform
import statistics
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))

import jax  # noqa: E402

from lacma_mjx.utils import atomic_write_text, enable_compile_cache  # noqa: E402


def generate_store(store: pathlib.Path, n_train: int, n_eval: int, batch: int,
                   scenes_per_split: int) -> dict:
    from lacma_mjx.data import generate as gen

    cfg = gen.GenConfig(episodes={"train": n_train, "valid_seen": n_eval,
                                  "valid_unseen": n_eval, "test_unseen": 0},
                        batch=batch, scenes_per_split=scenes_per_split)
    t0 = time.time()
    summary = gen.generate(cfg, store, progress=True)
    wall = time.time() - t0
    train = summary.get("train", {})
    return {"seconds": round(wall, 2), "train_episodes": n_train, "eval_episodes": n_eval,
            "batch": batch, "train_seconds": train.get("seconds"),
            "train_episodes_per_s": round(n_train / train["seconds"], 1)
            if train.get("seconds") else None,
            "phase_seconds": train.get("phase_seconds", {})}


def train_run(store: pathlib.Path, run_dir: pathlib.Path, preset: str, recipe: str,
              source: str, steps: int, log_every: int) -> dict:
    from train import imitate
    from train.configs import make_config

    cfg = make_config(preset, recipe, {"pretrain_epochs": "0", "finetune_epochs": "1000",
                                       "log_every": str(log_every)},
                      data=str(store), generate_preset="")
    t0 = time.time()
    try:
        imitate.train(cfg, run_dir, progress=True, stop_after_steps=steps, frames=source,
                      checkpoint_every_s=0)
    except imitate.Interrupted:
        pass
    wall = time.time() - t0
    lines = [json.loads(x) for x in (run_dir / "metrics.jsonl").read_text().splitlines()]
    setup = next(x for x in lines if x["tag"] == "setup")
    windows = [x["frames_per_s"] for x in lines if x["tag"].endswith("/train")]
    steady = windows[len(windows) // 2:] or windows
    return {"source": source, "steps": steps, "batch": cfg.batch_size,
            "length_buckets": imitate.resolve_length_buckets(cfg, run_dir, False).length_buckets,
            "first_step_s": round(setup["first_step_s"], 2),
            "frames_on_device": bool(setup["frames_on_device"]),
            "steady_frames_per_s": round(statistics.median(steady), 1),
            "windows": len(windows), "wall_s": round(wall, 2)}


def bare_step(preset: str, batch: int, T: int, L: int, S: int, steps: int) -> dict:
    sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
    import bench_train

    r = bench_train.bench(preset, batch, T, L, S, steps)
    return {k: r[k] for k in ("frames_per_s", "step_ms", "compile_s", "batch", "T", "L",
                              "params_M")}


def table(res: dict) -> str:
    lines = [f"device: {res['meta']['device']} (jax {res['meta']['jax']})", ""]
    g = res.get("generate")
    if g:
        ph = ", ".join(f"{k} {v:.1f}" for k, v in g["phase_seconds"].items())
        lines += ["| generation | train episodes | seconds (all splits) | train episodes/s "
                  "| phases of train (s) |", "|---|---|---|---|---|",
                  f"| batch {g['batch']} | {g['train_episodes']} | {g['seconds']:.1f} | "
                  f"{g['train_episodes_per_s']} | {ph} |", ""]
    bare = res.get("bare")
    lines += ["| frames | first step (s) | steady real frames/s | bare step frames/s | ratio |",
              "|---|---|---|---|---|"]
    for r in res.get("train", []):
        bare_fps, ratio = ((f"{bare['frames_per_s']:.0f}",
                            f"{r['steady_frames_per_s'] / bare['frames_per_s']:.2f}")
                           if bare else ("-", "-"))
        lines.append(f"| {r['source']} | {r['first_step_s']:.1f} | "
                     f"{r['steady_frames_per_s']:.0f} | {bare_fps} | {ratio} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--train", type=int, default=48, help="train episodes to generate")
    p.add_argument("--eval", type=int, default=8, help="episodes per evaluation split")
    p.add_argument("--gen-batch", type=int, default=16)
    p.add_argument("--scenes-per-split", type=int, default=0, help="0: every scene")
    p.add_argument("--preset", choices=("cpu", "gpu"), default="cpu")
    p.add_argument("--recipe", default="lacma")
    p.add_argument("--sources", default="device,host", help="frame sources to train with")
    p.add_argument("--steps", type=int, default=40, help="optimizer steps per source")
    p.add_argument("--log-every", type=int, default=10)
    p.add_argument("--T", type=int, default=48, help="bare step: real steps per episode")
    p.add_argument("--L", type=int, default=80)
    p.add_argument("--S", type=int, default=8)
    p.add_argument("--work", default="/tmp/bench_pipeline", help="store and run directories")
    p.add_argument("--out", help="directory for bench_pipeline.json / .md")
    p.add_argument("--compile-cache", help="JAX persistent compilation cache directory")
    args = p.parse_args(argv)
    enable_compile_cache(args.compile_cache)
    work = pathlib.Path(args.work)
    store = work / "store"
    res: dict = {"meta": {"device": jax.devices()[0].device_kind, "jax": jax.__version__,
                          "python": platform.python_version(), "args": vars(args)}}
    out = pathlib.Path(args.out) if args.out else None

    def save() -> None:
        print(table(res), flush=True)
        if out:
            out.mkdir(parents=True, exist_ok=True)
            atomic_write_text(out / "bench_pipeline.json", json.dumps(res, indent=1))
            atomic_write_text(out / "bench_pipeline.md", table(res) + "\n")

    if not (store / "manifest.json").exists() or not (work / "generate.json").exists():
        res["generate"] = generate_store(store, args.train, args.eval, args.gen_batch,
                                         args.scenes_per_split)
        atomic_write_text(work / "generate.json", json.dumps(res["generate"]))
    else:
        res["generate"] = json.loads((work / "generate.json").read_text())
    save()
    res["train"] = []
    for source in args.sources.split(","):
        run = work / f"run_{source}"
        if run.exists():
            import shutil

            shutil.rmtree(run)
        res["train"].append(train_run(store, run, args.preset, args.recipe, source, args.steps,
                                      args.log_every))
        save()
    res["bare"] = bare_step(args.preset, res["train"][0]["batch"] if res["train"] else 32,
                            args.T, args.L, args.S, 20)
    save()
    return 0


if __name__ == "__main__":
    sys.exit(main())
