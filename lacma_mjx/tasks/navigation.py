"""Shortest paths on the 0.25 m x 4-heading grid, in JAX, for the batched expert.

The agent's poses are grid cells (the scene's reachable free floor, the cells the env starts
episodes on) times four headings; MoveAhead between two such cells always succeeds in the env
(checked over every edge of 20 scenes), RotateLeft / RotateRight change the heading. The
expert navigates to *view poses* of a target: cells whose camera is within reach of the target
and sees it (in the view frustum at one of ALFRED's camera pitches, not hidden behind another
entity's box). A multi-source distance field from those poses (initial cost = the LookUp /
LookDown steps still needed there) gives every pose its number of actions to go, and the policy
descends it. Everything is jnp over fixed-size grids, so it runs under ``vmap`` for thousands of
envs of different scenes.

The analytic tests only rank poses: ``project_box`` (where a box lands in the image) and
``window_entities`` (the env camera's own pixel rays, hit-tested like ``raycast.render``, in a
small window of the frame) let the expert check candidates in the env's real image, and
``actions_from`` orders them by the actions needed to get there.

Grid convention: cell (i, j) is the point (GRID * (i + 1), GRID * (j + 1)); heading h has yaw
h * 90 degrees (0: +x, 1: +y, 2: -x, 3: -y); RotateLeft is h + 1.
"""

from __future__ import annotations

import math
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.loader import SceneBatch
from lacma_mjx.sim import raycast
from lacma_mjx.sim.actions import Action

INF = 10_000  # distance of poses that cannot reach the goal
PITCHES = np.arange(-30.0, 61.0, 15.0)  # ALFRED's camera horizons (positive looks down)
VIEW_MARGIN_DEG = 5.0  # keep the aim point this far inside the image border
REACH_MARGIN = 0.05  # plan view poses this much inside the interaction reach
INTERIOR_MARGIN = 0.2  # ... and a fridge's / drawer's front this much inside it
_DIRS = ((1, 0), (0, 1), (-1, 0), (0, -1))


def free_grid(scenes: SceneBatch) -> np.ndarray:
    """(S, GX, GY) bool: the cells episodes start on (the largest free component) per scene."""
    tab = scenes.tables
    room = np.asarray(tab.room_size)
    gx = int(round(float(room[:, 0].max()) / topo.GRID)) - 1
    gy = int(round(float(room[:, 1].max()) / topo.GRID)) - 1
    start, n = np.asarray(tab.start_xy), np.asarray(tab.n_start)
    free = np.zeros((len(room), gx, gy), bool)
    for s in range(len(room)):
        ij = np.rint(start[s, : n[s]] / topo.GRID).astype(int) - 1
        free[s, ij[:, 0], ij[:, 1]] = True
    return free


def grid_pose(qpos: jax.Array, xp: Any = jnp) -> tuple[jax.Array, jax.Array, jax.Array]:
    """Cell (i, j) and heading of the agent's planar pose (x, y, yaw in radians): the one
    grid convention, in jit (``xp=jnp``) or on the host (``xp=np``)."""
    i = xp.round(qpos[0] / topo.GRID).astype(xp.int32) - 1
    j = xp.round(qpos[1] / topo.GRID).astype(xp.int32) - 1
    h = xp.mod(xp.round(qpos[2] / (math.pi / 2)).astype(xp.int32), 4)
    return i, j, h


def _shift(x: jax.Array, di: int, dj: int, fill) -> jax.Array:
    """y[i, j] = x[i + di, j + dj] (``fill`` outside)."""
    gx, gy = x.shape[:2]
    pad = jnp.pad(x, ((1, 1), (1, 1)) + ((0, 0),) * (x.ndim - 2), constant_values=fill)
    return pad[1 + di: 1 + di + gx, 1 + dj: 1 + dj + gy]


def distance_field(free: jax.Array, goal_cost: jax.Array) -> jax.Array:
    """Actions-to-go (GX, GY, 4) int32 from every pose to the cheapest goal pose.

    ``goal_cost`` (GX, GY, 4) is the cost of finishing at each pose (INF: not a goal). Relaxes
    the Bellman equation of the MoveAhead / RotateLeft / RotateRight graph until it is fixed.
    """
    free4 = free[..., None]
    ahead_free = jnp.stack([_shift(free, di, dj, False) for di, dj in _DIRS], -1) & free4

    def relax(d):
        ahead = jnp.stack([_shift(d[..., h], di, dj, INF) for h, (di, dj) in enumerate(_DIRS)],
                          -1)
        best = jnp.minimum(d, jnp.where(ahead_free, ahead + 1, INF))
        best = jnp.minimum(best, jnp.roll(d, -1, axis=-1) + 1)  # RotateLeft: h -> h + 1
        best = jnp.minimum(best, jnp.roll(d, 1, axis=-1) + 1)  # RotateRight: h -> h - 1
        return jnp.where(free4, jnp.minimum(best, INF), INF)

    def cond(c):
        d, prev, k = c
        return jnp.any(d != prev) & (k < free.size * 4)

    def body(c):
        d, _, k = c
        return relax(d), d, k + 1

    d0 = jnp.where(free4, jnp.minimum(goal_cost, INF), INF).astype(jnp.int32)
    d, _, _ = jax.lax.while_loop(cond, body, (relax(d0), d0, jnp.int32(1)))
    return d


def actions_from(free: jax.Array, i, j, h) -> jax.Array:
    """Actions (GX, GY, 4) from pose (i, j, h) to every pose (INF: unreachable).

    Paths reverse in this graph with the heading turned around (MoveAhead at heading h from c to
    c' is MoveAhead at h + 2 from c' to c; a left turn reversed is a right turn), so this is the
    distance field to the pose turned around, read at every pose turned around."""
    gx, gy = free.shape
    back = jnp.full((gx, gy, 4), INF, jnp.int32).at[i, j, (h + 2) % 4].set(0)
    return jnp.roll(distance_field(free, back), 2, axis=-1)


def _segment_hits_box(p: jax.Array, q: jax.Array, lo: jax.Array, hi: jax.Array) -> jax.Array:
    """Whether the open segment p -> q (..., 3) crosses the boxes [lo, hi] (B, 3): (..., B)."""
    v = (q - p)[..., None, :]
    p = p[..., None, :]
    inv = 1.0 / jnp.where(jnp.abs(v) < 1e-9, 1e-9, v)
    t0 = (lo - p) * inv
    t1 = (hi - p) * inv
    tmin = jnp.max(jnp.minimum(t0, t1), -1)
    tmax = jnp.min(jnp.maximum(t0, t1), -1)
    return (tmax >= tmin) & (tmax > 1e-3) & (tmin < 1.0 - 1e-3)


def cell_cameras(gx: int, gy: int) -> jax.Array:
    """(GX, GY, 3) camera position of every cell."""
    i, j = jnp.meshgrid(jnp.arange(gx), jnp.arange(gy), indexing="ij")
    return jnp.stack([topo.GRID * (i + 1.0), topo.GRID * (j + 1.0),
                      jnp.full(i.shape, topo.CAMERA_HEIGHT)], -1)


def view_poses(
    free: jax.Array, lo: jax.Array, hi: jax.Array, target: jax.Array, occluders: jax.Array,
    interior: jax.Array, inner_aim: jax.Array, reach: float, hfov_deg: float, vfov_deg: float,
) -> tuple[jax.Array, jax.Array, jax.Array]:
    """Poses that see entity ``target`` within reach.

    Args:
      free: (GX, GY) navigable cells.
      lo, hi: (E, 3) world boxes of all entities now.
      target: entity index.
      occluders: (E,) which entities' boxes may hide the target.
      interior: whether the target is a closed-interior receptacle: the pose then looks at
        ``inner_aim`` (world point where the next object put in it will rest) and keeps its
        front INTERIOR_MARGIN inside the reach, so that the object is in view and in reach
        when it is taken out again.
      reach: interaction distance (camera to the nearest point of the box).

    Returns:
      ok (GX, GY, 4): view poses that pass every test; loose (GX, GY, 4): poses in reach and in
      the frustum, ignoring occlusion and the interior margin (a fallback); pitch (GX, GY): the
      camera pitch to use.
    """
    gx, gy = free.shape
    cam = cell_cameras(gx, gy)
    tlo, thi = lo[target], hi[target]
    near = jnp.clip(cam, tlo, thi)
    dist = jnp.linalg.norm(cam - near, axis=-1)
    in_reach = dist <= reach - REACH_MARGIN
    # an object put into a fridge / microwave / drawer lies inside, behind the front face
    strict_reach = dist <= reach - jnp.where(interior, INTERIOR_MARGIN, REACH_MARGIN)
    margin = jnp.minimum((thi - tlo) / 2, 0.1)
    aim = jnp.where(interior, inner_aim, jnp.clip(cam, tlo + margin, thi - margin))
    v = aim - cam
    horiz = jnp.linalg.norm(v[..., :2], axis=-1)
    yaw = jnp.degrees(jnp.arctan2(v[..., 1], v[..., 0]))
    dyaw = jnp.mod(yaw[..., None] - 90.0 * jnp.arange(4) + 180.0, 360.0) - 180.0
    in_width = jnp.abs(dyaw) <= hfov_deg / 2 - VIEW_MARGIN_DEG
    need = jnp.degrees(jnp.arctan2(-v[..., 2], horiz))
    pitch = jnp.clip(jnp.round(need / 15.0) * 15.0, PITCHES[0], PITCHES[-1])
    in_height = jnp.abs(need - pitch) <= vfov_deg / 2 - VIEW_MARGIN_DEG
    hidden = jnp.any(_segment_hits_box(cam, aim, lo, hi) & occluders, -1)
    loose = free[..., None] & in_reach[..., None] & in_width & in_height[..., None]
    return loose & (strict_reach & ~hidden)[..., None], loose, pitch


def project_box(cam_pos: jax.Array, cam_mat: jax.Array, lo: jax.Array, hi: jax.Array,
                cfg: raycast.CameraConfig) -> tuple[jax.Array, jax.Array]:
    """Pixel rectangle of box [lo, hi] in the image of a camera (``camera_pose`` frame).

    Returns (rect, overlaps): rect = (row0, col0, row1, col1) float pixel coordinates bounding
    the projected corners, clipped to the image (the whole image for a box reaching behind the
    camera); ``overlaps``: whether the box may show in the image (a corner in front of the
    camera and the rectangle meeting the image, or the box straddling the camera plane).
    """
    corners = jnp.stack([jnp.where(jnp.asarray([(k >> a) & 1 for a in range(3)], bool), hi, lo)
                         for k in range(8)])  # (8, 3)
    q = (corners - cam_pos) @ cam_mat  # camera frame: x right, y up, z backwards
    front = q[:, 2] < -0.02
    depth = jnp.maximum(-q[:, 2], 0.02)
    tan_half = math.tan(math.radians(cfg.fovy_deg) / 2)
    h, w = cfg.height, cfg.width
    col = (q[:, 0] / depth / (tan_half * w / h) + 1.0) / 2.0 * w - 0.5
    row = (1.0 - q[:, 1] / depth / tan_half) / 2.0 * h - 0.5
    big = 1e6
    r0 = jnp.min(jnp.where(front, row, big))
    r1 = jnp.max(jnp.where(front, row, -big))
    c0 = jnp.min(jnp.where(front, col, big))
    c1 = jnp.max(jnp.where(front, col, -big))
    straddle = jnp.any(front) & ~jnp.all(front)
    meets = (r1 >= -0.5) & (r0 <= h - 0.5) & (c1 >= -0.5) & (c0 <= w - 0.5)
    rect = jnp.stack([jnp.clip(r0, 0, h - 1), jnp.clip(c0, 0, w - 1),
                      jnp.clip(r1, 0, h - 1), jnp.clip(c1, 0, w - 1)])
    # a box reaching behind the camera may cover any part of the image
    rect = jnp.where(straddle, jnp.asarray([0.0, 0.0, h - 1.0, w - 1.0]), rect)
    return rect, jnp.any(front) & (meets | straddle)


def window_entities(
    kind: np.ndarray, geom_pos: jax.Array, geom_mat: jax.Array, geom_size: jax.Array,
    geom_entity: jax.Array, cam_pos: jax.Array, cam_mat: jax.Array, row0: jax.Array,
    col0: jax.Array, cfg: raycast.CameraConfig, win: int,
) -> jax.Array:
    """Entity index seen at every pixel of a ``win`` x ``win`` window of the env's frame.

    The window's top-left pixel is (row0, col0). Rays are the env camera's own pixel rays
    (``raycast.camera_rays``) and the hit test is the ray-caster's, so a pixel here shows what
    the same pixel of ``raycast.render`` shows (-1: background), at 1 / (H * W / win^2) of the
    cost of a frame. ``geom_*``: the rendered geoms (``HouseEnv._render_ids``) as placed.
    """
    g = kind.shape[0]
    w = cfg.width
    rays = raycast.camera_rays(cfg)
    rays_z1 = jnp.asarray(rays / (-rays[:, 2:3]))
    dr, dc = np.meshgrid(np.arange(win), np.arange(win), indexing="ij")
    idx = (row0 + jnp.asarray(dr.reshape(-1))) * w + col0 + jnp.asarray(dc.reshape(-1))
    d = rays_z1[idx] @ cam_mat.T
    mat = geom_mat.reshape(g, 3, 3)
    size = jnp.where(jnp.asarray(kind == raycast.GEOM_PLANE)[:, None], 1.0, geom_size)
    a_all, o_all = raycast._local_scaled(mat, geom_pos, size, cam_pos)
    visible = jnp.ones(g, bool)
    best_t = jnp.full((d.shape[0],), jnp.inf, jnp.float32)
    best_g = jnp.zeros((d.shape[0],), jnp.int32)
    for code in (raycast.GEOM_PLANE, raycast.GEOM_BOX, raycast.GEOM_ELLIPSOID):
        ids = np.nonzero(kind == code)[0]
        if ids.size == 0:
            continue
        if code == raycast.GEOM_PLANE:
            t = raycast._plane_t(d, mat[ids], geom_pos[ids], cam_pos, visible[ids])
        elif code == raycast.GEOM_BOX:
            t = raycast._box_t(d, a_all[ids], o_all[ids], visible[ids])
        else:
            t = raycast._ellipsoid_t(d, a_all[ids], o_all[ids], visible[ids])
        tg, ig = raycast._min_argmin(t)
        closer = tg < best_t
        best_t = jnp.where(closer, tg, best_t)
        best_g = jnp.where(closer, jnp.asarray(ids, jnp.int32)[ig], best_g)
    hit = best_t <= cfg.max_depth
    return jnp.where(hit, geom_entity[best_g], -1)


def next_action(dist: jax.Array, free: jax.Array, i, j, h) -> jax.Array:
    """The navigation action that descends the distance field from pose (i, j, h)."""
    gx, gy = free.shape
    di = jnp.asarray([d[0] for d in _DIRS])[h]
    dj = jnp.asarray([d[1] for d in _DIRS])[h]
    ni, nj = i + di, j + dj
    inside = (ni >= 0) & (ni < gx) & (nj >= 0) & (nj < gy)
    ci, cj = jnp.clip(ni, 0, gx - 1), jnp.clip(nj, 0, gy - 1)
    ahead = jnp.where(inside & free[ci, cj], dist[ci, cj, h], INF)
    left = dist[i, j, (h + 1) % 4]
    right = dist[i, j, (h + 3) % 4]
    costs = jnp.stack([ahead, left, right])
    return jnp.asarray([Action.MOVE_AHEAD, Action.ROTATE_LEFT, Action.ROTATE_RIGHT])[
        jnp.argmin(costs)]
