"""Cost of one DAgger round: learner rollout with the expert labelling every state, and the
store write, at a given number of envs.

For each number of envs: builds the task pool of a store's train split, a freshly
initialised model of a preset (the paper-size ``gpu`` or the small ``cpu``; the weights do
not change the cost, though a random policy deviates from the expert at almost every step,
so the expert re-plans about as often as it can), the ``TaskEnv`` of ``train.dagger``'s
preset and the collector, then times a round of ``--episodes`` learner episodes after an
untimed (compiling) one. Prints a table and writes ``bench_dagger.json`` /
``bench_dagger.md`` to ``--out``.

    python bench/bench_dagger.py --data data/episodes --preset cpu --envs 8 --episodes 16
    python bench/bench_dagger.py --data data/alfred --preset gpu --envs 1024 --episodes 10000

Columns: ``round_s`` = ``rollout_s`` (device: policy, expert labels, env steps) +
``records_s`` (host: episode records, meta-action labels of the labels) + ``store_s`` (the
shard write); ``labels/s`` labelled env steps per rollout second; ``plans/s`` navigation
plans the expert made per rollout second; ``beta`` the expert's share of executed actions.
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import tempfile
import time

import jax
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from lacma_mjx.utils import atomic_write_text, enable_compile_cache  # noqa: E402


def build(args, n_envs: int):
    from lacma_mjx.data import meta_actions
    from lacma_mjx.data.frames import Replayer
    from lacma_mjx.data.store import EpisodeStore
    from lacma_mjx.data.vocab import Vocab
    from lacma_mjx.model import dummy
    from lacma_mjx.model.config import model_preset
    from lacma_mjx.model.transformer import init_params
    from lacma_mjx.rl.dagger import DaggerCollector
    from lacma_mjx.rl.env import TaskEnv, TaskEnvConfig
    from lacma_mjx.rl.policy import ActorCritic
    from lacma_mjx.rl.tasks import build_pool
    from train.dagger import PRESETS

    root = pathlib.Path(args.data)
    store = EpisodeStore.open(root)
    vocab = Vocab.from_json(json.loads((root / "vocab.json").read_text()))
    house = Replayer(store.config, store_root=root).env
    episodes = store.load_split("train")
    pool = build_pool(episodes, house.scenes, vocab)
    preset = PRESETS[args.preset]
    env_kw = {**preset["env"], "num_envs": n_envs,
              "reset_slots": min(n_envs, preset["env"]["reset_slots"])}
    if args.max_steps:
        env_kw["max_steps"] = args.max_steps
    env = TaskEnv(house, pool, TaskEnvConfig(**env_kw))
    cfg = model_preset(args.preset, vocab_size=len(vocab), image_size=house.config.camera.height,
                       num_meta_actions=len(meta_actions.get_ma_set("paper").actions))
    ac = ActorCritic(cfg)
    col = DaggerCollector(env, ac, episodes, unroll=args.unroll or preset["unroll"],
                          hash_frames=not args.no_hash, plan_chunk=args.plan_chunk or None)
    batch = dummy.make_dummy_batch(cfg, 2, 8, 16, 4, np.random.default_rng(0))
    params = {"model": init_params(cfg, jax.random.PRNGKey(0), batch),
              "value": ac.init_value(jax.random.PRNGKey(1))}
    return store, col, params


def measure(args, n_envs: int) -> dict:
    from lacma_mjx.data.store import EpisodeStore
    from lacma_mjx.rl.dagger import episode_record, round_summary

    store, col, params = build(args, n_envs)
    pool = col.env.pool
    n = args.episodes
    t0 = time.perf_counter()
    col.collect(params, np.arange(pool.size), min(n_envs, n), args.beta, jax.random.PRNGKey(9))
    compile_s = time.perf_counter() - t0
    print(f"  envs {n_envs}: first (compiling) round {compile_s:.1f} s", flush=True)
    order = np.random.default_rng(0).permutation(pool.size)
    t0 = time.perf_counter()
    raws, counts = col.collect(params, order, n, args.beta, jax.random.PRNGKey(0))
    t1 = time.perf_counter()
    records = [episode_record(r, col.episodes[int(pool.task_index[r["row"]])], "dagger_000",
                              0, args.beta) for r in raws]
    t2 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        out = EpisodeStore.create(tmp, store.config)
        out.write_shard("dagger_000", 0, [ep for ep in records if ep is not None])
    t3 = time.perf_counter()
    s = round_summary(raws, records, counts, args.beta)
    return {"envs": n_envs, "episodes": len(raws), "preset": args.preset, "beta": args.beta,
            "plan_chunk": col.expert.plan_chunk or max(1, n_envs // 8),
            "max_steps": col.env.config.max_steps, "unroll": col.unroll,
            "frame_digests": col.hash_frames, "round_s": round(t3 - t0, 2),
            "rollout_s": round(t1 - t0, 2), "records_s": round(t2 - t1, 2),
            "store_s": round(t3 - t2, 2), "labelled_steps": s["labelled_steps"],
            "env_steps": s["env_steps"], "expert_plans": s["expert_plans"],
            "labels_per_s": round(s["env_steps"] / (t1 - t0), 1),
            "plans_per_s": round(s["expert_plans"] / (t1 - t0), 1),
            "unlabelled": s["unlabelled"], "first_round_s": round(compile_s, 1)}


def table(rows: list[dict], device: str) -> str:
    cols = ["envs", "episodes", "beta", "round_s", "rollout_s", "records_s", "store_s",
            "env_steps", "labels_per_s", "expert_plans", "plans_per_s", "first_round_s"]
    lines = [f"DAgger round ({rows[0]['preset']} preset model) on {device}", "",
             "| " + " | ".join(cols) + " |", "|" + "---:|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(str(r.get(c, "-")) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--data", default="data/episodes")
    p.add_argument("--preset", choices=("cpu", "gpu"), default="cpu")
    p.add_argument("--envs", default="8", help="comma-separated numbers of envs")
    p.add_argument("--episodes", type=int, default=16, help="learner episodes of the round")
    p.add_argument("--beta", type=float, default=0.5, help="expert's share of actions")
    p.add_argument("--max-steps", type=int, default=0, help="episode limit (default: preset's)")
    p.add_argument("--unroll", type=int, default=0, help="env steps per device call")
    p.add_argument("--no-hash", action="store_true", help="no frame digests (no frames to host)")
    p.add_argument("--plan-chunk", type=int, default=0,
                   help="envs the expert plans together (0: its default, an eighth)")
    p.add_argument("--compile-cache", default="~/.cache/lacma_mjx/jax")
    p.add_argument("--out", default="bench_out/dagger")
    args = p.parse_args(argv)
    enable_compile_cache(args.compile_cache)
    out = pathlib.Path(args.out)
    dev = jax.devices()[0]
    device = f"{dev.platform}: {dev.device_kind}"
    rows = []
    for n in (int(x) for x in args.envs.split(",")):
        rows.append(measure(args, n))
        doc = {"device": device, "jax": jax.__version__, "rows": rows,
               "command": " ".join(sys.argv)}
        atomic_write_text(out / "bench_dagger.json", json.dumps(doc, indent=1))
        atomic_write_text(out / "bench_dagger.md", table(rows, device))
    print(table(rows, device))
    return 0


if __name__ == "__main__":
    sys.exit(main())
