"""Dense in-graph egocentric ray caster for planes, boxes and ellipsoids.

Why this exists: vmapping ``mjx.ray`` once per pixel tops out near 50k
frames/s on an H100. Scenes here are made of a few dozen to a hundred
analytic primitives, so we instead test *every* ray against *every* geom in
one dense, fusable jax.numpy expression (slab test for boxes, a quadratic for
ellipsoids, one dot product for planes), reduce with a single min/argmin over
geoms, and only then gather the winning geom's attributes per ray to shade.
Nothing per-(ray, geom) besides the hit distance is ever formed, which lets
XLA fuse the intersection math into the reduction.

Conventions (chosen to match ``mujoco.Renderer``):

* Camera frame as MuJoCo's: looks along -z, +y up, +x right; ``fovy`` is the
  vertical field of view and the horizontal one follows from the aspect
  ratio. Pixel (0, 0) is the top-left of the image; rays go through pixel
  centres.
* ``depth`` is the distance along the viewing axis (-z of the camera), not the
  Euclidean ray length, like MuJoCo's depth buffer after linearisation.
* Planes are infinite and one-sided (hit only when ``dir . normal < 0``); the
  normal is the third column of ``geom_mat``. ``geom_size`` of planes is
  ignored (MuJoCo's finite-plane rendering is not modelled).
* Boxes and ellipsoids are closed solids rendered with back-face culling: a
  ray whose origin is inside a solid never hits that solid (a camera inside a
  box sees out of it), exactly as MuJoCo's rasteriser with culled back faces.
* Only hits in front of the camera count (boxes and planes: depth >
  ``EPS``; ellipsoids: both roots positive). Hits beyond
  ``max_depth`` are treated as misses (the far clipping plane): depth is
  ``max_depth``, instance and class are 0 and the colour is ``SKY_RGB``.
  There is no near clipping plane.
* Exact depth ties go to the lower geom index within a kind, and to planes,
  then boxes, then ellipsoids across kinds.
* Shading is ambient + Lambert (sun at ``cfg.light_dir`` and a headlight at
  the camera) with normals turned towards the camera: no shadows, textures,
  specular or materials. It is not meant to match MuJoCo's RGB.
"""

import dataclasses
import math
from typing import Any, Dict, Sequence, Tuple

import jax
import jax.numpy as jnp
import numpy as np

# Our own kind codes (not MuJoCo's mjtGeom enum).
GEOM_PLANE, GEOM_BOX, GEOM_ELLIPSOID = 0, 1, 2

# Background colour written where no geom is hit (linear RGB in [0, 1]);
# as uint8 this is (158, 189, 219).
SKY_RGB = (0.62, 0.74, 0.86)

# Smallest depth (metres along the view axis) that counts as a hit.
EPS = 1e-4

_SUN_WEIGHT = 0.65


@dataclasses.dataclass(frozen=True)
class CameraConfig:
    """Static camera and shading settings (hashable, usable as a jit static)."""

    width: int = 64
    height: int = 64
    fovy_deg: float = 60.0  # vertical field of view, as MuJoCo's camera fovy
    max_depth: float = 20.0  # depth written where nothing is hit (far clip)
    # shading
    ambient: float = 0.35
    light_dir: tuple = (0.3, 0.2, 1.0)  # towards the light, world frame
    headlight: float = 0.35  # diffuse term from a light at the camera


def camera_rays(cfg: CameraConfig) -> np.ndarray:
    """Unit ray directions through pixel centres, in the camera frame.

    MuJoCo convention: the camera looks along -z, +y is up, +x is right, and
    ``fovy`` spans the image height; the horizontal extent is scaled by
    width / height. Rows go down the image, so row 0 is the top.

    Args:
      cfg: camera configuration.

    Returns:
      (H*W, 3) float32 unit directions, row-major over (row, column).
    """
    h, w = cfg.height, cfg.width
    tan_half = math.tan(math.radians(cfg.fovy_deg) / 2.0)
    cols = (np.arange(w, dtype=np.float64) + 0.5) / w  # 0..1 left to right
    rows = (np.arange(h, dtype=np.float64) + 0.5) / h  # 0..1 top to bottom
    x = (2.0 * cols - 1.0) * tan_half * (w / h)
    y = (1.0 - 2.0 * rows) * tan_half
    xx, yy = np.meshgrid(x, y)  # (H, W), indexing='xy'
    d = np.stack([xx, yy, -np.ones_like(xx)], axis=-1).reshape(-1, 3)
    d /= np.linalg.norm(d, axis=-1, keepdims=True)
    return d.astype(np.float32)


def _min_argmin(t: jax.Array) -> Tuple[jax.Array, jax.Array]:
    """Min and argmin over the last axis in one variadic reduction.

    One reduce (rather than jnp.min + jnp.argmin) so that XLA evaluates the
    fused per-(ray, geom) intersection math once.
    """
    idx = jax.lax.broadcasted_iota(jnp.int32, t.shape, t.ndim - 1)

    def comp(a, b):
        (ta, ia), (tb, ib) = a, b
        take_b = (tb < ta) | ((tb == ta) & (ib < ia))
        return jnp.where(take_b, tb, ta), jnp.where(take_b, ib, ia)

    init = (jnp.array(jnp.inf, t.dtype), jnp.array(0, jnp.int32))
    tmin, imin = jax.lax.reduce((t, idx), init, comp, (t.ndim - 1,))
    return tmin, imin


def _local_scaled(
    mat: jax.Array, pos: jax.Array, size: jax.Array, cam_pos: jax.Array
) -> Tuple[jax.Array, jax.Array]:
    """Per-geom world->unit-shape transform: A = mat / size, o' = A^T (c - p).

    With these, a world direction d maps to the unit-shape frame as d @ A and
    the camera origin maps to o'. Boxes become [-1, 1]^3, ellipsoids the unit
    sphere.
    """
    a = mat / size[:, None, :]  # (G, 3, 3): column j scaled by 1 / size_j
    o = jnp.einsum("gkj,gk->gj", a, cam_pos[None, :] - pos)  # (G, 3)
    return a, o


def _dirs_local(d: jax.Array, a: jax.Array) -> Tuple[jax.Array, ...]:
    """(R, G) components of every ray direction in every geom frame.

    Written as broadcast multiply-adds (not a dot) so it fuses with the
    intersection test and the reduction instead of materialising (R, G, 3).
    """
    return tuple(
        d[:, None, 0] * a[None, :, 0, j]
        + d[:, None, 1] * a[None, :, 1, j]
        + d[:, None, 2] * a[None, :, 2, j]
        for j in range(3)
    )


def _box_t(d: jax.Array, a: jax.Array, o: jax.Array, visible: jax.Array) -> jax.Array:
    """Depth of the entry hit of every ray with every (unit-scaled) box."""
    tmin = jnp.full((), -jnp.inf, d.dtype)
    tmax = jnp.full((), jnp.inf, d.dtype)
    for j, dj in enumerate(_dirs_local(d, a)):  # static loop over 3 axes
        dj = jnp.where(jnp.abs(dj) < 1e-12, 1e-12, dj)
        inv = 1.0 / dj
        oj = o[None, :, j]
        t1 = (-1.0 - oj) * inv
        t2 = (1.0 - oj) * inv
        tmin = jnp.maximum(tmin, jnp.minimum(t1, t2))
        tmax = jnp.minimum(tmax, jnp.maximum(t1, t2))
    # tmin > EPS also rejects rays starting inside the box (back-face culling).
    hit = (tmin <= tmax) & (tmin > EPS) & visible[None, :]
    return jnp.where(hit, tmin, jnp.inf)


def _ellipsoid_t(d: jax.Array, a: jax.Array, o: jax.Array, visible: jax.Array) -> jax.Array:
    """Depth of the entry hit of every ray with every (unit-scaled) ellipsoid."""
    d0, d1, d2 = _dirs_local(d, a)
    qa = d0 * d0 + d1 * d1 + d2 * d2
    qb = d0 * o[None, :, 0] + d1 * o[None, :, 1] + d2 * o[None, :, 2]
    qc = jnp.sum(o * o, axis=-1)[None, :] - 1.0  # > 0: origin outside
    disc = qb * qb - qa * qc
    t = (-qb - jnp.sqrt(jnp.maximum(disc, 0.0))) / qa
    # Origin outside (qc > 0) and heading towards the centre (qb < 0) means
    # both roots are positive, so t > 0 needs no separate test; a ray starting
    # inside (qc <= 0) is culled like a back face. Using t only once here keeps
    # it inside the reduction fusion.
    hit = (disc >= 0.0) & (qc > 0.0) & (qb < 0.0) & visible[None, :]
    return jnp.where(hit, t, jnp.inf)


def _plane_t(
    d: jax.Array, mat: jax.Array, pos: jax.Array, cam_pos: jax.Array, visible: jax.Array
) -> jax.Array:
    """Depth of every ray with every infinite one-sided plane."""
    n = mat[:, :, 2]  # (G, 3)
    dn = d @ n.T  # (R, G), K=3
    num = jnp.sum((pos - cam_pos[None, :]) * n, axis=-1)[None, :]
    t = num / jnp.where(dn < 0.0, dn, -1.0)
    hit = (dn < 0.0) & (t > EPS) & visible[None, :]
    return jnp.where(hit, t, jnp.inf)


def render(
    geom_kind: Any,
    geom_pos: jax.Array,
    geom_mat: jax.Array,
    geom_size: jax.Array,
    geom_rgb: jax.Array,
    geom_instance: jax.Array,
    geom_class: jax.Array,
    geom_visible: jax.Array,
    cam_pos: jax.Array,
    cam_mat: jax.Array,
    cfg: CameraConfig,
) -> Dict[str, jax.Array]:
    """Ray-casts one egocentric frame: RGB, depth, instance and class maps.

    jit/vmap friendly; ``geom_kind`` and ``cfg`` must be static (close over
    them, or pass ``geom_kind`` as a tuple through ``static_argnames``): geoms
    are split into per-kind groups with static numpy indices so each group's
    intersection is one dense (rays x geoms) fused computation.

    Args:
      geom_kind: (G,) static ints (numpy/tuple), GEOM_PLANE/BOX/ELLIPSOID.
      geom_pos: (G, 3) world centres (MuJoCo ``data.geom_xpos``).
      geom_mat: (G, 3, 3) or (G, 9) world rotations (``data.geom_xmat``),
        columns are the geom's local axes.
      geom_size: (G, 3) box half-extents / ellipsoid semi-axes; unused for
        planes.
      geom_rgb: (G, 3) base colour in [0, 1].
      geom_instance: (G,) int32 id written to the instance map (0 = none).
      geom_class: (G,) int32 id written to the class map (0 = none).
      geom_visible: (G,) bool; invisible geoms are never hit.
      cam_pos: (3,) camera position (``data.cam_xpos``).
      cam_mat: (3, 3) or (9,) camera frame in world, columns = camera x, y, z
        (``data.cam_xmat``).
      cfg: static camera/shading config.

    Returns:
      dict with ``rgb`` uint8 (H, W, 3), ``depth`` float32 (H, W) along the
      viewing axis, ``instance`` int32 (H, W), ``class`` int32 (H, W).
    """
    kind = np.asarray(geom_kind, dtype=np.int32).reshape(-1)
    unknown = set(kind.tolist()) - {GEOM_PLANE, GEOM_BOX, GEOM_ELLIPSOID}
    if unknown:
        raise ValueError(f"unknown geom kinds {sorted(unknown)}")
    g = kind.shape[0]
    f32 = jnp.float32
    pos = jnp.asarray(geom_pos, f32).reshape(g, 3)
    mat = jnp.asarray(geom_mat, f32).reshape(g, 3, 3)
    size = jnp.asarray(geom_size, f32).reshape(g, 3)
    # Planes ignore size; keep it nonzero so the unit-scaling is finite.
    size = jnp.where(jnp.asarray(kind == GEOM_PLANE)[:, None], 1.0, size)
    visible = jnp.asarray(geom_visible).astype(bool).reshape(g)
    cam_pos = jnp.asarray(cam_pos, f32).reshape(3)
    cam_mat = jnp.asarray(cam_mat, f32).reshape(3, 3)

    rays_cam = camera_rays(cfg)  # (R, 3) unit, static
    # Rescale so the camera-frame z component is -1: then the ray parameter t
    # *is* the depth along the viewing axis, which is what we output.
    rays_cam_z1 = rays_cam / (-rays_cam[:, 2:3])
    d = jnp.asarray(rays_cam_z1) @ cam_mat.T  # (R, 3) world, not unit

    a_all, o_all = _local_scaled(mat, pos, size, cam_pos)

    # Per-kind dense intersection + fused min/argmin; combine the few groups.
    best_t = jnp.full((d.shape[0],), jnp.inf, f32)
    best_g = jnp.zeros((d.shape[0],), jnp.int32)
    for code in (GEOM_PLANE, GEOM_BOX, GEOM_ELLIPSOID):
        idx = np.nonzero(kind == code)[0]
        if idx.size == 0:
            continue
        if code == GEOM_PLANE:
            t = _plane_t(d, mat[idx], pos[idx], cam_pos, visible[idx])
        elif code == GEOM_BOX:
            t = _box_t(d, a_all[idx], o_all[idx], visible[idx])
        else:
            t = _ellipsoid_t(d, a_all[idx], o_all[idx], visible[idx])
        tg, ig = _min_argmin(t)
        closer = tg < best_t
        best_t = jnp.where(closer, tg, best_t)
        best_g = jnp.where(closer, jnp.asarray(idx, jnp.int32)[ig], best_g)

    hit = best_t <= cfg.max_depth  # also False where best_t is inf
    depth = jnp.where(hit, best_t, f32(cfg.max_depth))

    # Per-ray gather of the winner only; normals in the unit-shape frame.
    kind_w = jnp.asarray(kind)[best_g]  # (R,)
    a_w = a_all[best_g]  # (R, 3, 3)
    p_loc = o_all[best_g] + depth[:, None] * jnp.einsum("rk,rkj->rj", d, a_w)
    # Box: face whose unit-cube coordinate is largest in magnitude.
    ax = jnp.argmax(jnp.abs(p_loc), axis=-1)
    n_box = jax.nn.one_hot(ax, 3, dtype=f32) * jnp.sign(p_loc)
    # Unit-scaled normals map back to world with A (= mat / size): for the
    # box face normal e_j / s_j direction is preserved; for the ellipsoid the
    # gradient p / s^2 in local = A applied to the unit-sphere point p'.
    n_plane = jnp.broadcast_to(jnp.array([0.0, 0.0, 1.0], f32), p_loc.shape)
    n_loc = jnp.where(
        (kind_w == GEOM_BOX)[:, None],
        n_box,
        jnp.where((kind_w == GEOM_ELLIPSOID)[:, None], p_loc, n_plane),
    )
    # Planes were given size 1, so A = mat and n_plane maps to mat[:, 2].
    n = jnp.einsum("rkj,rj->rk", a_w, n_loc)
    n = n / jnp.maximum(jnp.linalg.norm(n, axis=-1, keepdims=True), 1e-12)
    view = d / jnp.linalg.norm(d, axis=-1, keepdims=True)  # unit ray dir
    n = jnp.where(jnp.sum(n * view, -1, keepdims=True) > 0.0, -n, n)

    light = np.asarray(cfg.light_dir, np.float64)
    light = jnp.asarray(light / np.linalg.norm(light), f32)
    sun = jnp.maximum(n @ light, 0.0)
    head = jnp.maximum(-jnp.sum(n * view, -1), 0.0)
    diffuse = jnp.clip(_SUN_WEIGHT * sun + cfg.headlight * head, 0.0, 1.0)
    shade = cfg.ambient + (1.0 - cfg.ambient) * diffuse
    base = jnp.asarray(geom_rgb, f32).reshape(g, 3)[best_g]
    rgb = jnp.where(hit[:, None], base * shade[:, None], jnp.asarray(SKY_RGB, f32))
    rgb = jnp.clip(jnp.round(rgb * 255.0), 0, 255).astype(jnp.uint8)

    inst = jnp.asarray(geom_instance, jnp.int32).reshape(g)[best_g]
    cls = jnp.asarray(geom_class, jnp.int32).reshape(g)[best_g]
    h, w = cfg.height, cfg.width
    return {
        "rgb": rgb.reshape(h, w, 3),
        "depth": depth.reshape(h, w),
        "instance": jnp.where(hit, inst, 0).reshape(h, w),
        "class": jnp.where(hit, cls, 0).reshape(h, w),
    }


# Rank of each per-env array argument of `render` (after geom_kind).
_ARG_RANKS = (2, 3, 2, 2, 1, 1, 1, 1, 2)


def render_batch(
    geom_kind: Any,
    geom_pos: jax.Array,
    geom_mat: jax.Array,
    geom_size: jax.Array,
    geom_rgb: jax.Array,
    geom_instance: jax.Array,
    geom_class: jax.Array,
    geom_visible: jax.Array,
    cam_pos: jax.Array,
    cam_mat: jax.Array,
    cfg: CameraConfig,
) -> Dict[str, jax.Array]:
    """`render` vmapped over a leading env axis (not jitted; jit the caller).

    Each array argument is batched if it has one more axis than `render`
    takes in canonical shape (geom_mat (G, 3, 3), cam_mat (3, 3)) and shared
    across envs otherwise, so static per-scene tables (size, rgb, ids) need not
    be tiled. ``geom_kind`` and ``cfg`` are shared and static.

    Returns:
      dict of `render` outputs with a leading batch axis.
    """
    args = (
        geom_pos,
        geom_mat,
        geom_size,
        geom_rgb,
        geom_instance,
        geom_class,
        geom_visible,
        cam_pos,
        cam_mat,
    )
    in_axes = tuple(0 if jnp.ndim(x) == r + 1 else None for x, r in zip(args, _ARG_RANKS))
    for x, r in zip(args, _ARG_RANKS):
        if jnp.ndim(x) not in (r, r + 1):
            raise ValueError(f"array of shape {jnp.shape(x)}: expected rank {r} or {r + 1}")
    if all(ax is None for ax in in_axes):
        raise ValueError("render_batch: no argument has a batch axis")

    def one(*xs):
        return render(geom_kind, *xs, cfg=cfg)

    return jax.vmap(one, in_axes=in_axes)(*args)


def make_renderer(geom_kind: Sequence[int], cfg: CameraConfig, batched: bool = True):
    """Jitted `render` / `render_batch` with ``geom_kind`` and ``cfg`` bound.

    Args:
      geom_kind: (G,) static kind codes.
      cfg: camera config.
      batched: vmap over a leading env axis (see `render_batch`).

    Returns:
      jitted fn(geom_pos, geom_mat, geom_size, geom_rgb, geom_instance,
      geom_class, geom_visible, cam_pos, cam_mat) -> dict.
    """
    kind = tuple(int(k) for k in np.asarray(geom_kind).reshape(-1))
    fn = render_batch if batched else render

    @jax.jit
    def f(*args):
        return fn(kind, *args, cfg=cfg)

    return f
