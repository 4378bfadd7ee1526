"""Throughput of the batched HouseEnv (physics + ALFRED rules + egocentric camera).

For every mode (``physics``: ``EnvConfig(render=False)``; ``render``: RGB-D + instance /
class segmentation at ``--resolution``) and batch size, the script builds a heterogeneous
batch (envs assigned round-robin over ``--scenes`` different houses), jit-compiles a
vmapped ``reset_to`` and a ``jax.lax.scan`` of vmapped ``step`` calls over a pre-generated
``(T, B, 2)`` int32 action array, and reports:

- compile time of reset and of the scanned step (trace + lower + XLA compile, separately);
- env steps/s = batch * steps / seconds (median of ``--repeats`` timed runs, each ended by
  ``block_until_ready``) and microseconds per env step (its inverse);
- memory: on GPU the allocator's peak bytes so far (it cannot be reset between
  measurements, so it is a running maximum) and bytes in use after; on CPU the process's
  max RSS (also a running maximum).

The scan carries the env state only and returns one float32 checksum per step, so no stack
of observations is kept, whatever the batch size.

``--profile-parts`` then splits one step at ``--profile-batch`` into its parts, each timed
alone in the same kind of scan: the physics substeps (``mjx.step`` on the per-env gathered
model), forward kinematics (object placement + ``mjx.kinematics``), the ray-cast render
(``HouseEnv._observe``) and the full env step.

The last thing printed is a markdown table. Examples::

  PYTHONPATH=. python bench/bench_env.py                      # CPU defaults: batch 16,64
  PYTHONPATH=. python bench/bench_env.py --profile-parts --out /tmp/bench
  bash bench/run_gpu.sh bench_out/env                         # on a CUDA machine
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import statistics
import sys
import time
from collections.abc import Callable
from typing import Any


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0],
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    p.add_argument("--batch-sizes", default="16,64", help="comma-separated env batch sizes")
    p.add_argument("--scenes", type=int, default=16,
                   help="different scenes in the batch (envs assigned round-robin)")
    p.add_argument("--scene-dir", default="scenes_xml")
    p.add_argument("--split", default="train",
                   help="split of splits.json to draw scenes from ('' = all scene files); "
                        "scenes are taken evenly spaced over the split so room types mix")
    p.add_argument("--steps", type=int, default=20, help="timed env steps per measurement")
    p.add_argument("--warmup", type=int, default=1,
                   help="untimed runs of the compiled scan before timing")
    p.add_argument("--repeats", type=int, default=3, help="timed runs; the median is reported")
    p.add_argument("--resolution", type=int, default=64, help="camera width = height")
    p.add_argument("--substeps", type=int, default=None,
                   help="physics steps per action (default: EnvConfig's)")
    p.add_argument("--modes", default="physics,render", help="comma list of physics,render")
    p.add_argument("--unroll", type=int, default=None,
                   help="K env steps per jitted lax.scan call (the --steps timed steps are "
                        "ceil(steps/K) calls); default K = --steps, i.e. one call. K=1 "
                        "shows the Python dispatch overhead of one call per step")
    p.add_argument("--move-prob", type=float, default=0.6,
                   help="probability of MoveAhead; the rest is uniform over the other "
                        "actions but Stop, with a uniform random target class")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", default=None,
                   help="directory for bench_env.json and bench_env.md (written atomically "
                        "after every measurement, so a killed run keeps what it measured)")
    p.add_argument("--time-budget-s", type=float, default=None,
                   help="stop starting larger batch sizes once the table's elapsed time "
                        "(or the estimate for the next size) exceeds this")
    p.add_argument("--profile-parts", action="store_true",
                   help="also time physics substeps / kinematics / render / full step alone")
    p.add_argument("--parts-only", action="store_true",
                   help="skip the table: only --profile-parts (implies it)")
    p.add_argument("--profile-gather", action="store_true",
                   help="with --profile-parts, also time the physics on a model gathered once "
                        "before the scan (shows the cost of the per-step model gather; one "
                        "more compile)")
    p.add_argument("--profile-batch", type=int, default=None,
                   help="batch size of --profile-parts (default: the largest batch size)")
    p.add_argument("--compile-cache", default=None,
                   help="JAX persistent compilation cache directory (off if unset). Note "
                        "compile_s of a cache hit is the cache's load time, not a compile")
    p.add_argument("--no-preallocate", action="store_true",
                   help="set XLA_PYTHON_CLIENT_PREALLOCATE=false (GPU: allocate on demand)")
    a = p.parse_args(argv)
    if a.parts_only:
        a.profile_parts = True
    a.batch_list = [int(x) for x in a.batch_sizes.split(",") if x.strip()]
    a.mode_list = [m.strip() for m in a.modes.split(",") if m.strip()]
    bad = set(a.mode_list) - {"physics", "render"}
    if bad:
        p.error(f"unknown modes {sorted(bad)}; expected physics,render")
    if not a.batch_list:
        p.error("--batch-sizes is empty")
    if a.unroll is not None and a.unroll < 1:
        p.error("--unroll must be >= 1")
    return a


# Environment variables must be set before jax is imported (in main, below).
def _set_env(args: argparse.Namespace) -> None:
    os.environ.setdefault("XLA_PYTHON_CLIENT_MEM_FRACTION", "0.9")  # only read on GPU
    if args.no_preallocate:
        os.environ["XLA_PYTHON_CLIENT_PREALLOCATE"] = "false"


# --------------------------------------------------------------------------- helpers
def _block(x):
    import jax
    return jax.block_until_ready(x)


def memory_now() -> dict[str, float | None]:
    """Peak (running maximum) and current memory in MB: device allocator, else process RSS."""
    import jax
    stats = None
    try:
        stats = jax.devices()[0].memory_stats()
    except Exception:  # noqa: BLE001  (best effort: backends differ)
        stats = None
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KB on Linux
    if stats and "peak_bytes_in_use" in stats:
        return {"peak_mem_MB": stats["peak_bytes_in_use"] / 2**20,
                "mem_in_use_MB": stats.get("bytes_in_use", float("nan")) / 2**20,
                "mem_kind": "device", "max_rss_MB": rss_mb}
    return {"peak_mem_MB": rss_mb, "mem_in_use_MB": None, "mem_kind": "host_max_rss",
            "max_rss_MB": rss_mb}


def _temp_mb(compiled) -> float | None:
    try:
        return compiled.memory_analysis().temp_size_in_bytes / 2**20
    except Exception:  # noqa: BLE001  (best effort: backends differ)
        return None


def aot_compile(fn: Callable, *args, donate: tuple[int, ...] = ()) -> tuple[Any, float]:
    """jit + lower + compile ``fn`` for ``args``; returns (compiled, seconds)."""
    import jax
    t0 = time.perf_counter()
    compiled = jax.jit(fn, donate_argnums=donate).lower(*args).compile()
    return compiled, time.perf_counter() - t0


def time_chained(compiled, carry, xs_list: list, warmup: int, repeats: int):
    """Runs ``carry, chk = compiled(carry, xs)`` over ``xs_list`` per repeat; median seconds.

    The carry is threaded through every call (it may be donated). Returns
    (median_s, all_s, carry, last checksum).
    """
    chk = None
    for _ in range(warmup):
        for xs in xs_list:
            carry, chk = compiled(carry, xs)
        _block((carry, chk))
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for xs in xs_list:
            carry, chk = compiled(carry, xs)
        _block((carry, chk))
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times, carry, chk


def random_actions(rng, steps: int, batch: int, move_prob: float, num_classes: int):
    """(steps, batch, 2) int32: MoveAhead with ``move_prob``, else uniform over actions 1..11
    (rotations, looks and the seven interactions; Stop is left out so that no episode
    freezes), with a uniform target class in 1..num_classes-1."""
    import jax
    import jax.numpy as jnp

    from lacma_mjx.sim.actions import Action
    k1, k2, k3 = jax.random.split(rng, 3)
    move = jax.random.uniform(k1, (steps, batch)) < move_prob
    other = jax.random.randint(k2, (steps, batch), Action.ROTATE_LEFT, Action.STOP)
    act = jnp.where(move, jnp.int32(Action.MOVE_AHEAD), other).astype(jnp.int32)
    cls = jax.random.randint(k3, (steps, batch), 1, num_classes).astype(jnp.int32)
    return jnp.stack([act, cls], -1)


def _chunks(total: int, k: int) -> list[tuple[int, int]]:
    return [(s, min(k, total - s)) for s in range(0, total, k)]


def _fmt(v, nd=2):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    if isinstance(v, float):
        if abs(v) >= 1e5:
            return f"{v:,.0f}"
        return f"{v:.{nd}f}"
    return str(v)


def markdown_table(rows: list[dict], cols: list[str]) -> str:
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r.get(c)) for c in cols) + " |")
    return "\n".join(lines)


TABLE_COLS = ["mode", "batch", "compile_s", "reset_compile_s", "steps_per_s",
              "us_per_env_step", "peak_mem_MB", "mem_in_use_MB", "step_temp_MB"]
PART_COLS = ["part", "batch", "compile_s", "calls_per_s", "us_per_env_step", "share_of_step"]


# --------------------------------------------------------------------------- the bench
class Bench:
    def __init__(self, args: argparse.Namespace):
        import jax
        import mujoco

        from lacma_mjx.scenes import catalog
        from lacma_mjx.scenes.loader import SceneBatch, scene_paths
        from lacma_mjx.sim.env import EnvConfig

        self.args = args
        self.t_start = time.perf_counter()
        paths = scene_paths(args.scene_dir, args.split or None)
        if not paths:
            raise SystemExit(f"no scenes found in {args.scene_dir} (split {args.split!r})")
        n = min(args.scenes, len(paths))
        idx = sorted({int(i) for i in
                      [round(j * len(paths) / n) for j in range(n)]})  # evenly spaced
        paths = [paths[i] for i in idx]
        t0 = time.perf_counter()
        self.scenes = SceneBatch.from_files(paths)
        self.load_s = time.perf_counter() - t0
        self.num_classes = catalog.NUM_CLASSES
        base = EnvConfig()
        self.substeps = args.substeps if args.substeps is not None else base.substeps
        dev = jax.devices()[0]
        self.meta: dict[str, Any] = {
            "device_kind": dev.device_kind, "platform": dev.platform,
            "num_devices": jax.device_count(), "jax": jax.__version__,
            "jaxlib": getattr(__import__("jaxlib"), "__version__", None),
            "mujoco": mujoco.__version__, "python": platform.python_version(),
            "host": platform.node(), "cpu_count": os.cpu_count(),
            "scenes": self.scenes.names, "num_scenes": self.scenes.num_scenes,
            "scene_load_s": round(self.load_s, 2),
            "stacked_model_fields": self.scenes.stacked_fields,
            "substeps": self.substeps, "resolution": args.resolution,
            "steps": args.steps, "unroll": args.unroll or args.steps,
            "repeats": args.repeats, "warmup": args.warmup, "move_prob": args.move_prob,
            "compile_cache": args.compile_cache,
            "env": {k: os.environ.get(k) for k in (
                "XLA_PYTHON_CLIENT_MEM_FRACTION", "XLA_PYTHON_CLIENT_PREALLOCATE",
                "XLA_FLAGS", "JAX_PLATFORMS")},
            "argv": sys.argv,
        }
        self.rows: list[dict] = []
        self.parts: list[dict] = []
        self.skipped: list[str] = []
        self._envs: dict[str, Any] = {}

    # ---------------------------------------------------------------- env + functions
    def env(self, mode: str):
        if mode not in self._envs:
            import dataclasses

            from lacma_mjx.sim import raycast
            from lacma_mjx.sim.env import EnvConfig, HouseEnv
            r = self.args.resolution
            cfg = EnvConfig(substeps=self.substeps, render=(mode == "render"),
                            camera=raycast.CameraConfig(width=r, height=r))
            # Keep every episode live (no step / failure limit) so all code paths keep
            # running; a frozen env costs the same (branchless), but would stop changing.
            cfg = dataclasses.replace(cfg, max_steps=2**30, max_failures=2**30)
            self._envs[mode] = HouseEnv(self.scenes, cfg)
        return self._envs[mode]

    def describe(self):
        import numpy as np
        env = self.env(self.args.mode_list[0])
        d0 = env._data0  # pylint: disable=protected-access
        impl = getattr(d0, "_impl", d0)
        contact = getattr(impl, "contact", None)
        ncon = int(contact.dist.shape[0]) if contact is not None else None
        efc = getattr(impl, "efc_J", None)
        kinds = np.bincount(np.asarray(self.scenes.layout.render_kind), minlength=3)
        m = self.scenes.base_model
        self.meta.update({
            "contacts_per_env": ncon,
            "efc_rows_per_env": int(efc.shape[0]) if efc is not None else None,
            "render_geoms": len(self.scenes.layout.render_ids),
            "render_geoms_plane_box_ellipsoid": [int(k) for k in kinds[:3]],
            "ngeom": int(m.ngeom), "nbody": int(m.nbody), "nv": int(m.nv),
            "nmocap": int(m.nmocap),
        })

    def scene_idx(self, batch: int):
        import jax.numpy as jnp
        return jnp.arange(batch, dtype=jnp.int32) % self.scenes.num_scenes

    def reset_batch(self, mode: str, batch: int):
        """Compiles the vmapped reset and returns (state, compile_s, compiled)."""
        import jax
        env = self.env(mode)
        keys = jax.random.split(jax.random.key(self.args.seed), batch)
        scene = self.scene_idx(batch)
        compiled, c_s = aot_compile(jax.vmap(env.reset_to), scene, keys)
        state = _block(compiled(scene, keys))
        return state, c_s, compiled

    def rollout_fn(self, step_one: Callable, checksum: Callable) -> Callable:
        """(carry, actions (K, B, ...)) -> (carry, (K,) float32 checksums) by lax.scan."""
        import jax

        def rollout(carry, xs):
            def body(c, x):
                c = step_one(c, x)
                return c, checksum(c)
            return jax.lax.scan(body, carry, xs)
        return rollout

    def env_step_rollout(self, mode: str) -> Callable:
        import jax
        import jax.numpy as jnp
        env = self.env(mode)
        vstep = jax.vmap(env.step)

        def checksum(s):
            return (jnp.mean(s.obs["depth"]) + jnp.mean(s.pipeline_state.data.qpos[:, :2])
                    + jnp.mean(s.metrics["success"]))
        return self.rollout_fn(vstep, checksum)

    def time_rollout(self, rollout: Callable, carry, xs_full, donate: bool = True):
        """Compiles ``rollout`` for K-step chunks of ``xs_full`` and times all --steps.

        ``donate``: let XLA reuse the carry's buffers (the caller must not use ``carry``
        again; off where the carry shares buffers with arrays used later)."""
        k = self.args.unroll or self.args.steps
        chunks = _chunks(xs_full.shape[0], k)
        xs_list = [xs_full[s:s + n] for s, n in chunks]
        # a last short chunk would need a second compile: only allow full chunks
        if len({n for _, n in chunks}) > 1:
            raise SystemExit(f"--steps {self.args.steps} must be a multiple of --unroll {k}")
        compiled, c_s = aot_compile(rollout, carry, xs_list[0], donate=(0,) if donate else ())
        med, times, carry, chk = time_chained(compiled, carry, xs_list, self.args.warmup,
                                              self.args.repeats)
        return c_s, med, times, carry, chk, compiled

    # ---------------------------------------------------------------- one table row
    def measure(self, mode: str, batch: int) -> dict:
        import jax
        import numpy as np
        a = self.args
        t0 = time.perf_counter()
        state, reset_c, _ = self.reset_batch(mode, batch)
        t_reset = time.perf_counter() - t0
        acts = random_actions(jax.random.key(a.seed + 1), a.steps, batch, a.move_prob,
                              self.num_classes)
        c_s, med, times, state, chk, compiled = self.time_rollout(
            self.env_step_rollout(mode), state, acts)
        chk = np.asarray(chk)
        world = state.pipeline_state.world
        fails = np.asarray(world.last_failure)
        row = {
            "mode": mode, "batch": batch, "compile_s": c_s, "reset_compile_s": reset_c,
            "steps_per_s": batch * a.steps / med, "us_per_env_step": med / (batch * a.steps) * 1e6,
            "step_call_s": med, "times_s": times,
            "best_steps_per_s": batch * a.steps / min(times), "step_temp_MB": _temp_mb(compiled),
            "checksum_finite": bool(np.all(np.isfinite(chk))),
            "last_success_frac": float(np.mean(fails == 0)),
            "held_frac": float(np.mean(np.asarray(world.held) >= 0)),
            "wall_s": None,
        }
        row.update(memory_now())
        row["wall_s"] = time.perf_counter() - t0
        row["reset_call_s"] = t_reset - reset_c
        del state
        return row

    # ---------------------------------------------------------------- parts
    def profile_parts(self, batch: int, full_row: dict | None) -> None:
        import jax
        import jax.numpy as jnp
        from mujoco import mjx

        from lacma_mjx.sim import env as env_mod

        a = self.args
        mode = "render" if "render" in a.mode_list else a.mode_list[0]
        env = self.env(mode)
        renv = self.env("render") if mode == "render" else None
        scenes = self.scenes
        state, _, _ = self.reset_batch(mode, batch)
        data, world = state.pipeline_state.data, state.pipeline_state.world
        scene = world.scene
        t_steps = a.steps
        steps_idx = jnp.arange(t_steps, dtype=jnp.float32)
        speed = env._speed  # pylint: disable=protected-access
        substeps = self.substeps

        def add(part, c_s, med, times, note):
            self.parts.append({"part": part, "batch": batch, "compile_s": c_s,
                               "calls_per_s": batch * t_steps / med,
                               "us_per_env_step": med / (batch * t_steps) * 1e6,
                               "times_s": times, "note": note})
            self._report_progress(f"part {part}: {self.parts[-1]['us_per_env_step']:.2f} us/env"
                                  f" (compile {c_s:.1f}s)")
            self.save()

        # 1. physics: the substeps of one MoveAhead (all agents walk; walls stop them)
        def move_and_step(m, d):
            yaw = d.qpos[2]
            fwd = jnp.stack([jnp.cos(yaw), jnp.sin(yaw)])
            d = d.replace(qvel=d.qvel.at[0:2].set(speed * fwd).at[2].set(0.0))
            d = jax.lax.fori_loop(0, substeps, lambda _, x: mjx.step(m, x), d)
            return d.replace(qvel=d.qvel.at[0:3].set(0.0))

        def phys_step(c, _):  # the model gathered per env inside every step, as the env does
            d, sc = c
            return (jax.vmap(lambda d1, s1: move_and_step(scenes.model_for(s1), d1))(d, sc),
                    sc)

        def phys_chk(c):
            return jnp.mean(c[0].qpos[:, :2])
        c_s, med, times, *_ = self.time_rollout(self.rollout_fn(phys_step, phys_chk),
                                         (data, scene), steps_idx, donate=False)
        add("physics", c_s, med, times,
            f"{substeps} x mjx.step, model gathered per env and step")

        # 1b. the same on a batched model gathered once before the scan: the difference is
        # the cost of the per-step model gather
        if a.profile_gather:
            # stacked (per-scene) fields gathered to (B, ...), shared fields left unbatched,
            # exactly what model_for gives under vmap, but done once outside the loop
            # pylint: disable=protected-access
            treedef = scenes._treedef
            models = jax.tree_util.tree_unflatten(treedef, [
                x[scene] if st else x for x, st in zip(scenes._leaves, scenes._stacked)])
            axes = jax.tree_util.tree_unflatten(treedef, [
                0 if st else None for st in scenes._stacked])

            def phys_pre_step(c, _):
                d, m = c
                return (jax.vmap(move_and_step, in_axes=(axes, 0))(m, d), m)
            c_s, med, times, *_ = self.time_rollout(self.rollout_fn(phys_pre_step, phys_chk),
                                             (data, models), steps_idx, donate=False)
            add("physics_pregathered", c_s, med, times,
                "same, batched model gathered once before the scan")
            del models

        # 2. kinematics: object placement + mjx.kinematics (run after every step)
        def kin_one(d, w, sc, t):
            tab = scenes.tables.take(sc)
            m = scenes.model_for(sc)
            d = d.replace(qpos=d.qpos.at[2].add(0.01 * (t + 1.0)))
            d = env._place_objects(d, w, tab)  # pylint: disable=protected-access
            return mjx.kinematics(m, d)

        def kin_step(c, t):
            d, w = c
            return (jax.vmap(kin_one, in_axes=(0, 0, 0, None))(d, w, w.scene, t), w)

        def kin_chk(c):
            return jnp.mean(c[0].geom_xpos)
        c_s, med, times, *_ = self.time_rollout(self.rollout_fn(kin_step, kin_chk), (data, world),
                                         steps_idx, donate=False)
        add("kinematics", c_s, med, times, "_place_objects + mjx.kinematics")

        # 3. render alone (the camera turns a little every step so nothing is loop-invariant)
        if renv is not None:
            def ren_one(d, w, sc, t):
                tab = scenes.tables.take(sc)
                m = scenes.model_for(sc)
                d = d.replace(qpos=d.qpos.at[2].add(0.05 * (t + 1.0)))
                obs, w = renv._observe(m, d, w, tab)  # pylint: disable=protected-access
                return obs, d, w

            def ren_step(c, t):
                _, d, w = c
                return jax.vmap(ren_one, in_axes=(0, 0, 0, None))(d, w, w.scene, t)

            def ren_chk(c):
                return jnp.mean(c[0]["depth"]) + jnp.mean(c[2].vis_pixels)
            c_s, med, times, *_ = self.time_rollout(self.rollout_fn(ren_step, ren_chk),
                                             (state.obs, data, world), steps_idx,
                                             donate=False)
            add("render", c_s, med, times,
                f"HouseEnv._observe: {a.resolution}x{a.resolution} RGB-D + segmentation")
        del data, world

        # 4. the full env step (reuse the table's measurement when there is one)
        if full_row is not None:
            self.parts.append({"part": f"full_step_{mode}", "batch": batch,
                               "compile_s": full_row["compile_s"],
                               "calls_per_s": full_row["steps_per_s"],
                               "us_per_env_step": full_row["us_per_env_step"],
                               "note": "from the table"})
        else:
            acts = random_actions(jax.random.key(a.seed + 1), t_steps, batch,
                                  a.move_prob, self.num_classes)
            c_s, med, times, *_ = self.time_rollout(self.env_step_rollout(mode), state, acts)
            add(f"full_step_{mode}", c_s, med, times, "HouseEnv.step, random actions")
        full = self.parts[-1]["us_per_env_step"]
        phys_row = next((r for r in self.rows if r["batch"] == batch
                         and r["mode"] == "physics"), None)
        if mode == "render" and phys_row is not None:
            self.parts.append({"part": "full_step_physics", "batch": batch,
                               "compile_s": phys_row["compile_s"],
                               "calls_per_s": phys_row["steps_per_s"],
                               "us_per_env_step": phys_row["us_per_env_step"],
                               "note": "from the table (render=False)"})
        for p in self.parts:
            p["share_of_step"] = p["us_per_env_step"] / full if full else None
        named = {p["part"]: p["us_per_env_step"] for p in self.parts}
        rest = full - named["physics"] - named["kinematics"] - named.get("render", 0.0)
        self.parts.append({"part": f"rest of full_step_{mode}", "batch": batch,
                           "compile_s": None, "calls_per_s": None, "us_per_env_step": rest,
                           "share_of_step": rest / full if full else None,
                           "note": "full step - physics - kinematics - render: rules, "
                                   "table/model gathers, the frozen-episode select"})
        del env_mod

    # ---------------------------------------------------------------- output
    def _report_progress(self, msg: str) -> None:
        print(f"[{time.perf_counter() - self.t_start:7.1f}s] {msg}", flush=True)

    def save(self) -> None:
        if not self.args.out:
            return
        from lacma_mjx.utils import atomic_write_text
        out = os.path.abspath(self.args.out)
        doc = {"meta": self.meta, "rows": self.rows, "parts": self.parts,
               "skipped": self.skipped,
               "elapsed_s": time.perf_counter() - self.t_start}
        atomic_write_text(os.path.join(out, "bench_env.json"),
                          json.dumps(doc, indent=1, default=str) + "\n")
        atomic_write_text(os.path.join(out, "bench_env.md"), self.markdown() + "\n")

    def header(self) -> str:
        m = self.meta
        return (f"device: {m['device_kind']} ({m['platform']}, {m['num_devices']} device(s)) | "
                f"jax {m['jax']} | mujoco {m['mujoco']} | scenes {m['num_scenes']} | "
                f"contacts/env {m.get('contacts_per_env')} | render geoms "
                f"{m.get('render_geoms')} (plane/box/ellipsoid "
                f"{m.get('render_geoms_plane_box_ellipsoid')}) | substeps {m['substeps']} | "
                f"{m['resolution']}x{m['resolution']} | steps {m['steps']} "
                f"(scan of {m['unroll']}) x median of {m['repeats']}")

    def markdown(self) -> str:
        parts = [self.header(), "", markdown_table(self.rows, TABLE_COLS)]
        if self.parts:
            parts += ["", markdown_table(self.parts, PART_COLS)]
        if self.skipped:
            parts += ["", "skipped: " + "; ".join(self.skipped)]
        return "\n".join(parts)


def run_profile(bench: Bench, args: argparse.Namespace) -> None:
    pb = args.profile_batch or max(args.batch_list)
    mode = "render" if "render" in args.mode_list else args.mode_list[0]
    full = next((r for r in bench.rows if r["batch"] == pb and r["mode"] == mode), None)
    try:
        bench.profile_parts(pb, full)
    except Exception as e:  # noqa: BLE001  (note the failure, go on)
        msg = f"profile-parts batch {pb}: failed: {type(e).__name__}: {str(e)[:300]}"
        bench.skipped.append(msg)
        bench._report_progress(msg)
    bench.save()


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    _set_env(args)
    from lacma_mjx.utils import enable_compile_cache  # pylint: disable=import-outside-toplevel
    cache_entries = None
    if args.compile_cache:
        os.makedirs(args.compile_cache, exist_ok=True)
        cache_entries = len(os.listdir(args.compile_cache))
        enable_compile_cache(args.compile_cache)

    bench = Bench(args)
    bench.meta["compile_cache_entries_at_start"] = cache_entries
    bench.describe()
    if cache_entries:
        bench._report_progress(f"note: compile cache {args.compile_cache} already holds "
                               f"{cache_entries} entries: compile_s of a hit is a cache load")
    bench._report_progress(bench.header())
    bench._report_progress(f"loaded {bench.meta['num_scenes']} scenes in {bench.load_s:.1f}s")
    bench.save()
    budget = args.time_budget_s
    profile_batch = args.profile_batch or max(args.batch_list)
    profiled = False
    prev = None  # (batch, compile seconds, run seconds) of the last batch size
    for batch in ([] if args.parts_only else args.batch_list):
        elapsed = time.perf_counter() - bench.t_start
        if budget is not None and prev is not None:
            pb, pc, pr = prev
            estimate = pc + pr * batch / pb  # compiles ~flat in batch, running ~linear
            if elapsed + estimate > budget:
                msg = (f"batch {batch}: skipped (elapsed {elapsed:.0f}s + estimate "
                       f"{estimate:.0f}s > budget {budget:.0f}s)")
                bench.skipped.append(msg)
                bench._report_progress(msg)
                continue
        comp = run = 0.0
        for mode in args.mode_list:
            try:
                row = bench.measure(mode, batch)
            except Exception as e:  # noqa: BLE001  (note the failure, go on)
                # e.g. out of device memory at a large batch: note it and go on
                msg = f"{mode} batch {batch}: failed: {type(e).__name__}: {str(e)[:300]}"
                bench.skipped.append(msg)
                bench._report_progress(msg)
                bench.save()
                continue
            bench.rows.append(row)
            comp += row["compile_s"] + row["reset_compile_s"]
            run += row["wall_s"] - row["compile_s"] - row["reset_compile_s"]
            bench._report_progress(
                f"{mode:8s} batch {batch:6d}: compile reset {row['reset_compile_s']:.1f}s "
                f"step {row['compile_s']:.1f}s | {row['steps_per_s']:,.0f} steps/s "
                f"({row['us_per_env_step']:.2f} us/env-step) | peak "
                f"{row['peak_mem_MB']:,.0f} MB")
            bench.save()
        prev = (batch, comp, run)
        # the profile right after its own batch size (reusing its rows), so that a run cut
        # short by the budget or a timeout still has it (its time counts in `elapsed`)
        if args.profile_parts and not profiled and batch == profile_batch:
            run_profile(bench, args)
            profiled = True

    if args.profile_parts and not profiled:
        run_profile(bench, args)

    bench.meta["elapsed_s"] = round(time.perf_counter() - bench.t_start, 1)
    bench.save()
    print()
    print(bench.markdown(), flush=True)


if __name__ == "__main__":
    main()
