"""Plain-Python description of one scene: what the generator makes and the MJCF encodes."""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import topology as topo

PARENT_WORLD = -1  # an object standing on the floor (its pos is in the world frame)


@dataclasses.dataclass
class EntitySpec:
    """One filled slot.

    Attributes:
      index: entity index (see ``topology``).
      category: catalog name.
      pos: origin of the local frame in the world (furniture/articulated), or for objects
        the centre of the object in the world at the start.
      yaw_deg: rotation about z, a multiple of 90 for furniture.
      size: full extents (x, y, z) in the local frame.
      rgb: colour.
      parent: receptacle entity the object starts on (objects only), or ``PARENT_WORLD``.
      spot: spot index on the parent (objects only).
    """

    index: int
    category: str
    pos: tuple[float, float, float]
    yaw_deg: float
    size: tuple[float, float, float]
    rgb: tuple[float, float, float]
    parent: int = PARENT_WORLD
    spot: int = 0

    @property
    def cat(self) -> catalog.Category:
        return catalog.category(self.category)


@dataclasses.dataclass
class SceneSpec:
    """A whole floorplan: room size and the filled entity slots."""

    name: str
    room_type: str
    seed: int
    width: float
    depth: float
    entities: dict[int, EntitySpec]
    start: tuple[float, float, float] = (1.0, 1.0, 0.0)  # x, y, yaw (deg) for the keyframe
    wall_rgb: tuple[float, float, float] = (0.85, 0.83, 0.78)
    floor_rgb: tuple[float, float, float] = (0.55, 0.45, 0.35)


def rot_z(yaw_deg: float) -> np.ndarray:
    """2x2 rotation of the xy plane."""
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    return np.array([[c, -s], [s, c]])


def footprint(e: EntitySpec) -> tuple[float, float, float, float]:
    """World xy rectangle (x0, y0, x1, y1) of a furniture or articulated entity."""
    w, d, _ = e.size
    corners = np.array([[-w / 2, -d / 2], [w / 2, d / 2], [-w / 2, d / 2], [w / 2, -d / 2]])
    world = corners @ rot_z(e.yaw_deg).T + np.array(e.pos[:2])
    return (world[:, 0].min(), world[:, 1].min(), world[:, 0].max(), world[:, 1].max())


def world_aabb(e: EntitySpec) -> tuple[np.ndarray, np.ndarray]:
    """World axis-aligned bounds (lo, hi) of a furniture/articulated entity."""
    x0, y0, x1, y1 = footprint(e)
    z0 = e.pos[2]
    return np.array([x0, y0, z0]), np.array([x1, y1, z0 + e.size[2]])


def receptacle_surface(e: EntitySpec) -> tuple[float, float, float]:
    """(half_x, half_y, z) of the surface or interior floor where objects rest, local frame."""
    cat = e.cat
    w, d, h = e.size
    if cat.kind == catalog.KIND_FURNITURE:
        v0, v1, z = topo.furniture_parts(cat.name, e.size)
        if cat.name in ("Sofa", "ArmChair", "Toilet", "SinkBasin", "BathtubBasin", "Bed"):
            return v0.half[0], v0.half[1], z  # the seat / basin / mattress, not the backrest
        return w / 2, d / 2, z
    if cat.kind == catalog.KIND_HINGED:
        return w / 2 - topo.PANEL, d / 2 - topo.PANEL, topo.interior_floor_z()
    if cat.kind == catalog.KIND_DRAWER:
        return w / 2 - 2 * topo.PANEL, d / 2 - topo.PANEL, topo.drawer_floor_z()
    # movable receptacle objects: one spot on top of the object centre
    return 0.0, 0.0, h / 2


def local_spots(e: EntitySpec) -> np.ndarray:
    """(N_SPOTS, 3) spots of a receptacle in its local frame (objects: spot 0 only)."""
    hx, hy, z = receptacle_surface(e)
    if e.cat.kind == catalog.KIND_OBJECT:
        return np.tile(np.array([[0.0, 0.0, z]], np.float32), (topo.N_SPOTS, 1))
    inset = 0.12 if min(hx, hy) > 0.15 else 0.05
    return topo.surface_spots(hx, hy, z, inset=inset)


def spot_world(parent: EntitySpec, spot_local: np.ndarray) -> np.ndarray:
    """World position of a spot of a furniture/articulated receptacle."""
    xy = rot_z(parent.yaw_deg) @ spot_local[:2] + np.array(parent.pos[:2])
    return np.array([xy[0], xy[1], parent.pos[2] + spot_local[2]])


def spot_valid(scene: SceneSpec, e: EntitySpec) -> np.ndarray:
    """Spots of ``e`` not covered by another piece of furniture (a microwave on a counter)."""
    spots = local_spots(e)
    ok = np.ones(len(spots), bool)
    if e.cat.kind == catalog.KIND_OBJECT:
        ok[1:] = False
        return ok
    for k, sp in enumerate(spots):
        w = spot_world(e, sp)
        for o in scene.entities.values():
            if o.index == e.index or o.index in topo.OBJECT_SLOTS:
                continue
            x0, y0, x1, y1 = footprint(o)
            if x0 - 0.05 <= w[0] <= x1 + 0.05 and y0 - 0.05 <= w[1] <= y1 + 0.05 and (
                o.pos[2] <= w[2] + 0.05 <= o.pos[2] + o.size[2] + 0.05
            ):
                ok[k] = False
    return ok
