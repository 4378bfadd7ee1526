"""Throughput of PPO fine-tuning: env steps/s of the whole loop (rollout + update) and its split.

For each number of envs: builds the task pool of a store's train split, a freshly initialised
model of a preset (the paper-size ``gpu`` or the small ``cpu``; the weights do not change the
cost), the ``TaskEnv`` and PPO of ``train.finetune_ppo``'s preset, then times ``--updates``
updates after one untimed (compiling) update. Prints a table and writes ``bench_ppo.json`` /
``bench_ppo.md`` to ``--out``.

    python bench/bench_ppo.py --data data/episodes --preset cpu --envs 16       # CPU
    python bench/bench_ppo.py --data data/episodes --preset gpu --envs 256,1024  # one GPU
    python bench/bench_ppo.py ... --env-only    # + the env alone (random actions, no policy)

Columns: ``env steps/s`` = envs x unroll / (rollout + update) seconds; ``rollout`` and
``update`` seconds per update; ``rollout steps/s`` the acting alone; ``env-only steps/s``
the ``TaskEnv`` stepped by a ``lax.scan`` with random actions (the simulator's share).
"""

from __future__ import annotations

import argparse
import json
import pathlib
import sys
import time

import jax
import jax.numpy as jnp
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
    from lacma_mjx.rl.env import TaskEnv, TaskEnvConfig
    from lacma_mjx.rl.policy import ActorCritic
    from lacma_mjx.rl.ppo import PPO, PPOConfig, init_train_state
    from lacma_mjx.rl.tasks import build_pool
    from train.finetune_ppo import PRESETS

    root = pathlib.Path(args.data)
    store = EpisodeStore.open(root)
    vocab = Vocab.from_json(json.loads((root / "vocab.json").read_text()))
    house = Replayer(store.config, store_root=root).env
    pool = build_pool(store.load_split("train"), house.scenes, vocab)
    preset = PRESETS[args.preset]
    env_kw = {**preset["env"], "num_envs": n_envs}
    if args.window:
        env_kw["window"] = args.window
    env = TaskEnv(house, pool, TaskEnvConfig(**env_kw))
    ppo_kw = dict(preset["ppo"])
    ppo_kw["unroll_length"] = args.unroll or ppo_kw["unroll_length"]
    ppo_kw["minibatches"] = min(ppo_kw["minibatches"], n_envs)
    cfg = model_preset(args.preset, vocab_size=len(vocab), image_size=house.config.camera.height,
                       num_meta_actions=len(meta_actions.get_ma_set("paper").actions))
    ppo = PPO(env, ActorCritic(cfg), PPOConfig(**ppo_kw))
    batch = dummy.make_dummy_batch(cfg, 2, 8, 16, 4, np.random.default_rng(0))
    params = init_params(cfg, jax.random.PRNGKey(0), batch)
    train = init_train_state(ppo, params, jax.random.PRNGKey(1))
    return ppo, train, pool


def measure(args, n_envs: int) -> dict:
    ppo, train, pool = build(args, n_envs)
    init = train["params"]
    t0 = time.perf_counter()
    state = jax.jit(ppo.env.reset)(jax.random.PRNGKey(0))
    jax.block_until_ready(state.reward)
    t_reset = time.perf_counter() - t0
    times = []
    for u in range(args.updates + 1):
        k1, k2 = jax.random.split(jax.random.PRNGKey(100 + u))
        t0 = time.perf_counter()
        state, traj = ppo.rollout(train["params"], state, k1)
        jax.block_until_ready(traj["reward"])
        t1 = time.perf_counter()
        train, m = ppo.update(train, init, traj, k2)
        jax.block_until_ready(m["loss"])
        t2 = time.perf_counter()
        times.append((t1 - t0, t2 - t1))
        print(f"  envs {n_envs} update {u}: rollout {t1 - t0:.2f} s, update {t2 - t1:.2f} s"
              + (" (compile)" if u == 0 else ""), flush=True)
    steps = n_envs * ppo.cfg.unroll_length
    roll = float(np.median([t for t, _ in times[1:]]))
    upd = float(np.median([t for _, t in times[1:]]))
    row = {"envs": n_envs, "unroll": ppo.cfg.unroll_length, "window": ppo.env.config.window,
           "preset": args.preset, "tasks": pool.size, "reset_compile_s": round(t_reset, 2),
           "first_update_s": round(sum(times[0]), 2), "rollout_s": round(roll, 4),
           "update_s": round(upd, 4), "env_steps_per_s": round(steps / (roll + upd), 1),
           "rollout_steps_per_s": round(steps / roll, 1)}
    if args.env_only:
        env = ppo.env

        def scan(st, key):
            def body(s, k):
                a = jax.random.randint(k, (env.config.num_envs,), 0, 13)
                c = jax.random.randint(jax.random.fold_in(k, 1), (env.config.num_envs,), 1, 80)
                return env.step(s, jnp.stack([a, c], -1).astype(jnp.int32)), None
            return jax.lax.scan(body, st, jax.random.split(key, ppo.cfg.unroll_length))[0]

        run = jax.jit(scan)
        jax.block_until_ready(run(state, jax.random.PRNGKey(0)).reward)
        t0 = time.perf_counter()
        for r in range(args.updates):
            state = run(state, jax.random.PRNGKey(r + 1))
        jax.block_until_ready(state.reward)
        row["env_only_steps_per_s"] = round(
            steps * args.updates / (time.perf_counter() - t0), 1)
    return row


def table(rows: list[dict], device: str) -> str:
    cols = ["envs", "unroll", "window", "env_steps_per_s", "rollout_s", "update_s",
            "rollout_steps_per_s", "env_only_steps_per_s", "first_update_s"]
    lines = [f"PPO throughput ({rows[0]['preset']} preset model) on {device}", "",
             "| " + " | ".join(cols) + " |", "|" + "---:|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(str(r.get(c, "-")) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--data", default="data/episodes")
    p.add_argument("--preset", choices=("cpu", "gpu"), default="cpu")
    p.add_argument("--envs", default="16", help="comma-separated numbers of envs")
    p.add_argument("--unroll", type=int, default=0, help="steps per update (default: preset's)")
    p.add_argument("--window", type=int, default=0, help="history window (default: preset's)")
    p.add_argument("--updates", type=int, default=3, help="timed updates after the first")
    p.add_argument("--env-only", action="store_true")
    p.add_argument("--compile-cache", default="~/.cache/lacma_mjx/jax")
    p.add_argument("--out", default="bench_out/ppo")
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
        atomic_write_text(out / "bench_ppo.json", json.dumps(doc, indent=1))
        atomic_write_text(out / "bench_ppo.md", table(rows, device))
    print(table(rows, device))
    return 0


if __name__ == "__main__":
    sys.exit(main())
