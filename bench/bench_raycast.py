"""Throughput of the dense ray caster (lacma_mjx.sim.raycast), frames/s.

A random room per env (floor plane + boxes + ellipsoids, all poses batched,
size/colour/id tables shared) and a random camera per env, rendered with one
jitted `render_batch` call per step. Prints compile time and steady-state
frames/s per batch size.

  python bench/bench_raycast.py                         # CPU, small batches
  python bench/bench_raycast.py --batch-sizes 1024,4096,16384   # GPU
"""

import argparse
import math
import statistics
import time

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.sim import raycast


def _rotz(yaw: np.ndarray) -> np.ndarray:
    c, s = np.cos(yaw), np.sin(yaw)
    z, o = np.zeros_like(yaw), np.ones_like(yaw)
    return np.stack(
        [np.stack([c, -s, z], -1), np.stack([s, c, z], -1), np.stack([z, z, o], -1)], -2
    )


def make_scene(batch: int, n_geoms: int, ellipsoid_frac: float, seed: int = 0):
    """Random per-env scenes: geom 0 is the floor, then boxes, then ellipsoids."""
    rng = np.random.default_rng(seed)
    n_ell = int(round(n_geoms * ellipsoid_frac))
    n_box = n_geoms - n_ell
    kind = np.array(
        [raycast.GEOM_PLANE] + [raycast.GEOM_BOX] * n_box + [raycast.GEOM_ELLIPSOID] * n_ell,
        np.int32,
    )
    g = kind.shape[0]
    size = rng.uniform(0.05, 0.6, (g, 3)).astype(np.float32)
    pos = np.concatenate(
        [rng.uniform(-5, 5, (batch, g, 2)), rng.uniform(0.0, 1.5, (batch, g, 1))], -1
    ).astype(np.float32)
    pos[:, 0] = 0.0
    mat = _rotz(rng.uniform(0, 2 * np.pi, (batch, g))).astype(np.float32)
    mat[:, 0] = np.eye(3, dtype=np.float32)
    rgb = rng.uniform(0, 1, (g, 3)).astype(np.float32)
    inst = np.arange(1, g + 1, dtype=np.int32)
    cls = rng.integers(1, 20, g).astype(np.int32)
    visible = np.ones((g,), bool)
    # Cameras: random position at eye height, random yaw, pitched down 30 deg.
    cam_pos = np.concatenate([rng.uniform(-4, 4, (batch, 2)), np.full((batch, 1), 1.5)], -1).astype(
        np.float32
    )
    yaw = rng.uniform(0, 2 * np.pi, batch)
    pitch = math.radians(60.0)  # rotation about camera x from looking down
    rx = np.array(
        [[1, 0, 0], [0, math.cos(pitch), -math.sin(pitch)], [0, math.sin(pitch), math.cos(pitch)]]
    )
    cam_mat = (_rotz(yaw) @ rx).astype(np.float32)
    arrays = (pos, mat, size, rgb, inst, cls, visible, cam_pos, cam_mat)
    return kind, tuple(jnp.asarray(a) for a in arrays)


def bench_one(
    batch: int,
    cfg: raycast.CameraConfig,
    n_geoms: int,
    ellipsoid_frac: float,
    iters: int,
    only: str,
):
    kind, args = make_scene(batch, n_geoms, ellipsoid_frac)
    kind_t = tuple(int(k) for k in kind)

    @jax.jit
    def step(*a):
        out = raycast.render_batch(kind_t, *a, cfg=cfg)
        return out if only == "all" else out[only]

    t0 = time.perf_counter()
    compiled = step.lower(*args).compile()
    compile_s = time.perf_counter() - t0
    try:  # scratch memory XLA needs: shows whether (rays x geoms) was fused
        temp_mb = compiled.memory_analysis().temp_size_in_bytes / 2**20
    except Exception:  # pylint: disable=broad-except
        temp_mb = float("nan")
    jax.block_until_ready(compiled(*args))  # warm-up
    times = []
    for _ in range(iters):
        t0 = time.perf_counter()
        jax.block_until_ready(compiled(*args))
        times.append(time.perf_counter() - t0)
    med = statistics.median(times)
    return compile_s, temp_mb, med, batch / med


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--batch-sizes", default="16,64", help="comma-separated env batch sizes")
    p.add_argument(
        "--geoms", type=int, default=100, help="boxes + ellipsoids (plus one floor plane)"
    )
    p.add_argument("--ellipsoid-frac", type=float, default=0.3)
    p.add_argument("--width", type=int, default=64)
    p.add_argument("--height", type=int, default=64)
    p.add_argument("--iters", type=int, default=10)
    p.add_argument(
        "--only",
        default="all",
        choices=("all", "depth", "rgb", "instance", "class"),
        help="return one output only (lets XLA drop the rest)",
    )
    a = p.parse_args()
    cfg = raycast.CameraConfig(width=a.width, height=a.height)
    print(
        f"backend={jax.default_backend()} device={jax.devices()[0]} "
        f"{a.width}x{a.height} geoms={a.geoms}+plane "
        f"ellipsoid_frac={a.ellipsoid_frac} outputs={a.only}"
    )
    print(f"{'batch':>8} {'compile_s':>10} {'temp_MiB':>10} {'step_ms':>10} {'frames/s':>12}")
    for b in [int(x) for x in a.batch_sizes.split(",") if x]:
        compile_s, temp_mb, med, fps = bench_one(b, cfg, a.geoms, a.ellipsoid_frac, a.iters, a.only)
        print(
            f"{b:>8} {compile_s:>10.2f} {temp_mb:>10.1f} {med * 1e3:>10.2f} {fps:>12,.0f}",
            flush=True,
        )


if __name__ == "__main__":
    main()
