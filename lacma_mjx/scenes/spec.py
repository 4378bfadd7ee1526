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


def surface_rect(e: EntitySpec) -> tuple[float, float, float, float, float]:
    """(centre_x, centre_y, half_x, half_y, z) of the free surface or interior floor where
    objects rest, in the receptacle's local frame.

    The rectangle is the part of the receptacle an object may stand on without running into
    another of its parts: a sofa's seat in front of the backrest, a sink basin in front of its
    rim, a stove's hot plate, a carcass's interior between its panels.
    """
    cat = e.cat
    w, d, h = e.size
    if cat.kind == catalog.KIND_FURNITURE:
        v0, v1, z = topo.furniture_parts(cat.name, e.size)
        if cat.name in ("Sofa", "ArmChair", "Toilet", "Bed"):
            # the seat / bowl / mattress, which lies in front of the backrest / tank / headboard
            return v0.pos[0], v0.pos[1], v0.half[0], v0.half[1], z
        if cat.name in ("SinkBasin", "BathtubBasin"):
            # the basin / tub floor in front of the taller rim / wall at the back (v1)
            back = v1.pos[1] + v1.half[1]  # front face of the rim
            front = v0.pos[1] + v0.half[1]
            return v0.pos[0], (back + front) / 2, v0.half[0], (front - back) / 2, z
        if cat.name == "StoveBurner":
            return v1.pos[0], v1.pos[1], v1.half[0], v1.half[1], z  # the hot plate on top
        return 0.0, 0.0, w / 2, d / 2, z
    if cat.kind == catalog.KIND_HINGED:
        return 0.0, 0.0, w / 2 - topo.PANEL, d / 2 - topo.PANEL, topo.interior_floor_z(h)
    if cat.kind == catalog.KIND_DRAWER:
        return 0.0, 0.0, w / 2 - 2 * topo.PANEL, d / 2 - topo.PANEL, topo.drawer_floor_z()
    # movable receptacle objects: one spot on top of the object centre
    return 0.0, 0.0, 0.0, 0.0, h / 2


def receptacle_surface(e: EntitySpec) -> tuple[float, float, float]:
    """(half_x, half_y, z) of the surface or interior floor where objects rest, local frame
    (the rectangle is centred at ``surface_rect(e)[:2]``)."""
    _, _, hx, hy, z = surface_rect(e)
    return hx, hy, z


def interior_height(e: EntitySpec) -> float:
    """Free height above the resting surface: the interior of a carcass or drawer up to its
    top panel, or (open surfaces) up to the ceiling."""
    kind = e.cat.kind
    if kind == catalog.KIND_HINGED:
        return e.size[2] - topo.interior_floor_z(e.size[2]) - topo.PANEL  # floor to top panel
    if kind == catalog.KIND_DRAWER:
        return e.size[2] - topo.PANEL - topo.drawer_floor_z()  # tray to the carcass top panel
    return topo.WALL_HEIGHT - (e.pos[2] + surface_rect(e)[4])


def local_spots(e: EntitySpec) -> np.ndarray:
    """(N_SPOTS, 3) spots of a receptacle in its local frame (objects: spot 0 only)."""
    cx, cy, hx, hy, z = surface_rect(e)
    if e.cat.kind == catalog.KIND_OBJECT:
        return np.tile(np.array([[0.0, 0.0, z]], np.float32), (topo.N_SPOTS, 1))
    spots = topo.surface_spots(hx, hy, z)
    return spots + np.array([cx, cy, 0.0], np.float32)


def spot_world(parent: EntitySpec, spot_local: np.ndarray) -> np.ndarray:
    """World position of a spot of a furniture/articulated receptacle."""
    xy = rot_z(parent.yaw_deg) @ spot_local[:2] + np.array(parent.pos[:2])
    return np.array([xy[0], xy[1], parent.pos[2] + spot_local[2]])


def local_rect_world(e: EntitySpec, x0: float, y0: float, x1: float, y1: float):
    """World xy bounds (x0, y0, x1, y1) of a rectangle given in ``e``'s local frame."""
    corners = np.array([[x0, y0], [x1, y1], [x0, y1], [x1, y0]])
    world = corners @ rot_z(e.yaw_deg).T + np.array(e.pos[:2])
    return (world[:, 0].min(), world[:, 1].min(), world[:, 0].max(), world[:, 1].max())


def swing_zone(e: EntitySpec) -> tuple[float, float, float, float] | None:
    """World xy rectangle swept by the door (bounding box of its quarter circle) or the
    drawer of an articulated entity when it opens; None for other entities."""
    w, d, _ = e.size
    if e.index in topo.HINGED_SLOTS:
        reach = w
    elif e.index in topo.DRAWER_SLOTS:
        reach = topo.DRAWER_OPEN_FRACTION * d + topo.PANEL
    else:
        return None
    return local_rect_world(e, -w / 2, d / 2, w / 2, d / 2 + reach)


def object_footprint(e: EntitySpec) -> tuple[float, float, float, float]:
    """World xy rectangle of an object (its yaw is a multiple of 90 degrees)."""
    w, d, _ = e.size
    return local_rect_world(e, -w / 2, -d / 2, w / 2, d / 2)


def entity_aabb(e: EntitySpec) -> tuple[np.ndarray, np.ndarray]:
    """World axis-aligned bounds (lo, hi) of any entity (objects: where they start)."""
    if e.index in topo.OBJECT_SLOTS:
        x0, y0, x1, y1 = object_footprint(e)
        hz = e.size[2] / 2
        return np.array([x0, y0, e.pos[2] - hz]), np.array([x1, y1, e.pos[2] + hz])
    return world_aabb(e)


def floor_rects(scene: SceneSpec) -> list[tuple[float, float, float, float]]:
    """Footprints of everything standing on the floor (furniture, carcasses and floor objects
    such as a floor lamp): the obstacles of the navigation grid."""
    rects = []
    for i in sorted(scene.entities):
        e = scene.entities[i]
        if i in topo.OBJECT_SLOTS:
            if e.parent == PARENT_WORLD:
                rects.append(object_footprint(e))
        elif e.pos[2] == 0.0:
            rects.append(footprint(e))
    return rects


def _inside(pt, rect, margin: float) -> bool:
    x0, y0, x1, y1 = rect
    return x0 - margin <= pt[0] <= x1 + margin and y0 - margin <= pt[1] <= y1 + margin


def spot_valid(scene: SceneSpec, e: EntitySpec) -> np.ndarray:
    """Spots of ``e`` usable for objects: not covered by another piece of furniture standing
    on it (a microwave on a counter) nor in the sweep of that furniture's door, and not a
    repeat of an earlier spot."""
    spots = local_spots(e)
    ok = np.ones(len(spots), bool)
    if e.cat.kind == catalog.KIND_OBJECT:
        ok[1:] = False
        return ok
    others = []
    for o in scene.entities.values():
        if o.index == e.index or o.index in topo.OBJECT_SLOTS:
            continue
        zone = swing_zone(o) if o.pos[2] > 0.0 else None
        others.append((o, footprint(o), zone))
    for k, sp_ in enumerate(spots):
        if k and np.any(np.max(np.abs(spots[:k] - sp_), axis=-1) < 1e-4):
            ok[k] = False  # spots collapse on a surface too small for the grid
            continue
        w = spot_world(e, sp_)
        for o, foot, zone in others:
            if not o.pos[2] <= w[2] + 0.05 <= o.pos[2] + o.size[2] + 0.05:
                continue
            if _inside(w, foot, 0.05) or (
                    zone is not None and abs(o.pos[2] - w[2]) < 0.05 and _inside(w, zone, 0.0)):
                ok[k] = False
                break
    return ok
