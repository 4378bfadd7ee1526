"""The quick-start job: a batch of different houses stepping random ALFRED actions.

It builds a batch of scenes, steps random low-level actions in the jit-compiled batched env
(MJX physics plus the in-graph ray-cast camera), and writes to ``--out``:
  ego_frames.png     egocentric RGB / instance frames of a few envs over the first steps
  ego_env0.gif       env 0's egocentric RGB over the run
  native_view.png    MuJoCo's own renderer: top-down view and agent view at the end, of the env
                     whose last frame shows the most object classes (a random walk often
                     ends facing a bare wall)
  summary.json       steps/s, action outcomes by failure reason (and summary.md, a table)
  tb/                TensorBoard scalars (success rate and failures per step)

    python -m lacma_mjx.demo --envs 8 --steps 40 --out runs/demo
"""

from __future__ import annotations

import argparse
import io
import json
import pathlib
import time

import lacma_mjx  # noqa: F401  (headless GL before mujoco loads)
import jax
import jax.numpy as jnp
import numpy as np
from PIL import Image
from rich.console import Console
from rich.progress import track
from rich.table import Table

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes.loader import SceneBatch, scene_paths
from lacma_mjx.sim import raycast
from lacma_mjx.sim.actions import ACTION_NAMES, FAILURE_NAMES, NUM_ACTIONS, Action
from lacma_mjx.sim.env import EnvConfig, HouseEnv, make_batched
from lacma_mjx.sim.native_render import NativeRenderer, mjdata_from_state
from lacma_mjx.tools.render_scene import instance_palette
from lacma_mjx.utils import atomic_write_bytes, atomic_write_text

REPO = pathlib.Path(__file__).resolve().parent.parent


def random_actions(rng: np.random.Generator, tables, scene_idx: np.ndarray) -> np.ndarray:
    """Random (action, class) pairs: mostly navigation, interactions aimed at classes present
    in each env's scene so that some of them succeed."""
    n = len(scene_idx)
    p = np.full(NUM_ACTIONS, 0.35 / (NUM_ACTIONS - 5))
    p[: Action.LOOK_DOWN + 1] = [0.35, 0.1, 0.1, 0.05, 0.05]
    p[Action.STOP] = 0.0
    p /= p.sum()
    acts = rng.choice(NUM_ACTIONS, size=n, p=p)
    cls = np.asarray(tables.ent_class)[scene_idx]
    targets = np.array([rng.choice(c[c > 0]) for c in cls])
    return np.stack([acts, targets], -1).astype(np.int32)


def _png(image: np.ndarray) -> bytes:
    buf = io.BytesIO()
    Image.fromarray(image).save(buf, format="PNG")
    return buf.getvalue()


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene-dir", default=str(REPO / "scenes_xml"))
    parser.add_argument("--split", default="train", help="which split's scenes to use")
    parser.add_argument("--scenes", type=int, default=8, help="number of different scenes")
    parser.add_argument("--envs", type=int, default=8, help="envs in the batch")
    parser.add_argument("--steps", type=int, default=40)
    parser.add_argument("--resolution", type=int, default=64)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", default="runs/demo")
    args = parser.parse_args(argv)
    for flag in ("scenes", "envs", "steps", "resolution"):
        if getattr(args, flag) < 1:
            parser.error(f"--{flag} must be >= 1, got {getattr(args, flag)}")
    console = Console()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    paths = scene_paths(args.scene_dir, args.split)
    # spread the chosen scenes over room types: take every k-th scene of the split
    paths = paths[:: max(1, len(paths) // args.scenes)][: args.scenes]
    console.print(f"loading {len(paths)} scenes: {', '.join(p.stem for p in paths)}")
    batch = SceneBatch.from_files(paths)
    cam = raycast.CameraConfig(width=args.resolution, height=args.resolution)
    # random actions fail often; keep the episodes going instead of ending them at 10 failures
    env = HouseEnv(batch, EnvConfig(camera=cam, max_failures=10**6))
    reset, step = make_batched(env)
    scene_idx = np.arange(args.envs) % batch.num_scenes

    t0 = time.time()
    state = reset(jnp.asarray(scene_idx), jax.random.split(jax.random.PRNGKey(args.seed), args.envs))
    jax.block_until_ready(state.obs)
    t_reset = time.time() - t0
    rng = np.random.default_rng(args.seed)
    from tensorboardX import SummaryWriter

    writer = SummaryWriter(str(out / "tb"))
    frames, gif = [], []
    outcome = np.zeros((NUM_ACTIONS, len(FAILURE_NAMES)), np.int64)
    t_compile, t_run = None, 0.0
    for t in track(range(args.steps), description="stepping", console=console):
        actions = random_actions(rng, batch.tables, scene_idx)
        t1 = time.time()
        state = step(state, jnp.asarray(actions))
        jax.block_until_ready(state.obs)
        if t_compile is None:
            t_compile = time.time() - t1
        else:
            t_run += time.time() - t1
        fail = np.asarray(state.pipeline_state.world.last_failure)
        for a, f in zip(actions[:, 0], fail):
            outcome[a, f] += 1
        writer.add_scalar("env/success_rate", float(np.mean(fail == 0)), t)
        writer.add_scalar("env/failures_mean", float(np.mean(state.metrics["failures"])), t)
        obs = jax.device_get(state.obs)
        gif.append(obs["rgb"][0])
        if t < 6:
            k = min(4, args.envs)
            rows = [np.concatenate([obs["rgb"][i], instance_palette(obs["instance"][i])], 0)
                    for i in range(k)]
            frames.append(np.concatenate(rows, 0))
    writer.close()

    atomic_write_bytes(out / "ego_frames.png", _png(np.concatenate(frames, 1)))
    big = [np.asarray(Image.fromarray(f).resize((256, 256), Image.NEAREST)) for f in gif]
    buf = io.BytesIO()
    Image.fromarray(big[0]).save(buf, format="GIF", save_all=True,
                                 append_images=[Image.fromarray(f) for f in big[1:]], duration=150)
    atomic_write_bytes(out / "ego_env0.gif", buf.getvalue())

    # the agent view of the env that shows most: distinct classes in its last frame, then
    # the spread of its depth (a bare wall has neither)
    n_classes = [len({int(c) for c in np.unique(obs["class"][b]) if c}) for b in range(args.envs)]
    depth_std = [float(np.std(obs["depth"][b])) for b in range(args.envs)]
    view = max(range(args.envs), key=lambda b: (n_classes[b], depth_std[b]))
    d = jax.device_get(state.pipeline_state.data)
    scene_v = batch.scenes[int(scene_idx[view])]
    data_v = mjdata_from_state(scene_v.model, d.qpos[view], d.mocap_pos[view],
                               d.mocap_quat[view])
    renderer = NativeRenderer(scene_v.model, 480, 360)
    try:
        pitch = float(state.pipeline_state.world.pitch[view])
        native = np.concatenate([renderer.topdown(data_v, scene_v.spec.width, scene_v.spec.depth),
                                 renderer.ego(data_v, pitch)], 1)
    finally:
        renderer.close()
    atomic_write_bytes(out / "native_view.png", _png(native))

    steps_per_s = args.envs * (args.steps - 1) / max(t_run, 1e-9) if args.steps > 1 else 0.0
    by_action = {ACTION_NAMES[a]: {FAILURE_NAMES[f]: int(outcome[a, f])
                                   for f in range(len(FAILURE_NAMES)) if outcome[a, f]}
                 for a in range(NUM_ACTIONS) if outcome[a].sum()}
    summary = {
        "scenes": [p.stem for p in paths], "envs": args.envs, "steps": args.steps,
        "resolution": args.resolution, "device": jax.devices()[0].device_kind,
        "reset_compile_s": round(t_reset, 2), "step_compile_s": round(t_compile or 0.0, 2),
        "env_steps_per_s": round(steps_per_s, 1), "outcomes": by_action,
        "native_view_env": view, "native_view_scene": scene_v.name,
        "classes_in_view": sorted({catalog.class_name(int(c))
                                   for c in np.unique(obs["class"][view]) if c}),
        "classes_in_view_per_env": n_classes,
    }
    atomic_write_text(out / "summary.json", json.dumps(summary, indent=1) + "\n")
    table = Table(title=f"{args.envs} envs x {args.steps} random steps, {summary['device']}")
    table.add_column("action")
    table.add_column("outcomes (count by result)")
    lines = ["| action | outcomes |", "|---|---|"]
    for a, res in by_action.items():
        text = ", ".join(f"{k}: {v}" for k, v in sorted(res.items(), key=lambda kv: -kv[1]))
        table.add_row(a, text)
        lines.append(f"| {a} | {text} |")
    lines.append(f"\nenv steps/s (after compile): {summary['env_steps_per_s']}")
    atomic_write_text(out / "summary.md", "\n".join(lines) + "\n")
    console.print(table)
    console.print(f"compile: reset {t_reset:.1f} s, step {t_compile:.1f} s; "
                  f"{steps_per_s:.0f} env steps/s on {summary['device']}; wrote {out}/")
    return summary


if __name__ == "__main__":
    main()
