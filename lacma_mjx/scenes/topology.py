"""The one slot topology that every scene shares.

MJX keeps ~160 model fields as static numpy arrays (geom types, contact bits, body tree, ...)
that must be identical for all scenes stepped in one compiled batch. So every scene has the
same slots, in the same order, with the same geom types: what differs between scenes is only
sizes, positions, colours and which category fills a slot. An unused slot is parked below the
floor (``HIDDEN_Z``), where the agent never touches it and the camera never sees it.

Entities (interactable things) are numbered in one table:
  [0, N_FURNITURE)                      static furniture receptacles
  [N_FURNITURE, +N_HINGED)              carcass + hinged door (Fridge, Microwave, Cabinet, Safe)
  [.., +N_DRAWER)                       carcass + sliding drawer (Drawer)
  [.., +N_OBJECT)                       small kinematic objects (mocap bodies)

Local frame of a furniture or articulated entity: origin at the centre of its footprint on the
floor (or on the surface it stands on), +y towards the room (its front), z up; ``yaw`` rotates
it in the world.
"""

from __future__ import annotations

import dataclasses

import numpy as np

N_FURNITURE = 10
N_HINGED = 3
N_DRAWER = 2
N_OBJECT = 24
N_ARTICULATED = N_HINGED + N_DRAWER
N_ENTITIES = N_FURNITURE + N_ARTICULATED + N_OBJECT

FURNITURE_SLOTS = range(0, N_FURNITURE)
HINGED_SLOTS = range(N_FURNITURE, N_FURNITURE + N_HINGED)
DRAWER_SLOTS = range(N_FURNITURE + N_HINGED, N_FURNITURE + N_ARTICULATED)
ARTICULATED_SLOTS = range(N_FURNITURE, N_FURNITURE + N_ARTICULATED)
OBJECT_SLOTS = range(N_FURNITURE + N_ARTICULATED, N_ENTITIES)
RECEPTACLE_SLOTS = range(0, N_FURNITURE + N_ARTICULATED)

N_SPOTS = 6  # placement spots per receptacle (objects use spot 0 only)
HIDDEN_Z = -50.0  # where unused slots are parked
WALL_HEIGHT = 2.6
WALL_THICKNESS = 0.1
PANEL = 0.03  # carcass panel thickness
HINGE_OPEN_RAD = 1.5708  # doors open by 90 degrees
DRAWER_OPEN_FRACTION = 0.7  # drawers slide out by this fraction of their depth

AGENT_RADIUS = 0.12
AGENT_MARGIN = 0.1  # contact margin: contacts act before the sphere touches
AGENT_CLEARANCE = AGENT_RADIUS + AGENT_MARGIN
AGENT_Z = 0.3  # centre height of the collision sphere
CAMERA_HEIGHT = 1.5
GRID = 0.25  # ALFRED's MoveAhead step and navigation grid

ENTITY_PREFIX = "ent"

# Visual part names of each slot type, in MJCF order (the renderer and the loader index these).
FURNITURE_PARTS = ("v0", "v1")
HINGED_PARTS = ("back", "left", "right", "top", "bottom")
HINGED_DOOR_PARTS = ("door",)
DRAWER_PARTS = ("back", "left", "right", "top", "bottom")
DRAWER_DOOR_PARTS = ("front", "tray")
OBJECT_PARTS = ("box", "ell")


def entity_name(index: int) -> str:
    """MJCF body name of entity ``index`` (``ent07``)."""
    return f"{ENTITY_PREFIX}{index:02d}"


def slot_kind(index: int) -> str:
    """Slot type (catalog ``KIND_*``) of entity ``index``."""
    from lacma_mjx.scenes import catalog

    if index in FURNITURE_SLOTS:
        return catalog.KIND_FURNITURE
    if index in HINGED_SLOTS:
        return catalog.KIND_HINGED
    if index in DRAWER_SLOTS:
        return catalog.KIND_DRAWER
    if index in OBJECT_SLOTS:
        return catalog.KIND_OBJECT
    raise IndexError(f"entity index {index} out of range 0..{N_ENTITIES - 1}")


@dataclasses.dataclass(frozen=True)
class Box:
    """An axis-aligned box in an entity's local frame: centre and half-extents."""

    pos: tuple[float, float, float]
    half: tuple[float, float, float]


def furniture_parts(name: str, size: tuple[float, float, float]) -> tuple[Box, Box, float]:
    """The two visual boxes of a static furniture piece and the height of its surface.

    Shapes are simple (a seat and a backrest, a table top and its pedestal, a basin and its
    rim) so that a scene is made of boxes only, which MJX collides and the ray caster draws.

    Returns:
      (v0, v1, surface_z): boxes in the local frame and the height where objects rest.
    """
    w, d, h = size
    hw, hd = w / 2, d / 2
    if name in ("DiningTable", "Desk", "CoffeeTable", "SideTable"):
        top = Box((0, 0, h - 0.025), (hw, hd, 0.025))
        ped = Box((0, 0, (h - 0.05) / 2), (min(hw, 0.6 * hw), min(hd, 0.6 * hd), (h - 0.05) / 2))
        return top, ped, h
    if name in ("Sofa", "ArmChair"):
        seat_h = 0.45
        seat = Box((0, 0.1, seat_h / 2), (hw, hd - 0.1, seat_h / 2))
        back = Box((0, -hd + 0.1, h / 2), (hw, 0.1, h / 2))
        return seat, back, seat_h
    if name == "Bed":
        mat = Box((0, 0.05, h / 2), (hw, hd - 0.05, h / 2))
        head = Box((0, -hd + 0.05, 0.5), (hw, 0.05, 0.5))
        return mat, head, h
    if name == "Toilet":
        bowl_h = 0.42
        bowl = Box((0, 0.1, bowl_h / 2), (0.6 * hw, hd - 0.1, bowl_h / 2))
        tank = Box((0, -hd + 0.1, h / 2), (hw, 0.1, h / 2))
        return bowl, tank, bowl_h
    if name == "SinkBasin":
        basin_h = h - 0.12
        basin = Box((0, 0, basin_h / 2), (hw, hd, basin_h / 2))
        rim = Box((0, -hd + 0.06, h / 2), (hw, 0.06, h / 2))
        return basin, rim, basin_h
    if name == "BathtubBasin":
        floor_h = 0.15
        tub = Box((0, 0, floor_h / 2), (hw, hd, floor_h / 2))
        wall = Box((0, -hd + 0.05, h / 2), (hw, 0.05, h / 2))
        return tub, wall, floor_h
    if name == "StoveBurner":
        # the hot plate covers the top (3 cm border) so that pots and pans rest on it
        # (the plate's top is the entity's top, so bounds and colliders contain it)
        body = Box((0, 0, (h - 0.02) / 2), (hw, hd, (h - 0.02) / 2))
        plate = Box((0, 0, h - 0.01), (hw - 0.03, hd - 0.03, 0.01))
        return body, plate, h
    if name == "HandTowelHolder":
        plate = Box((0, -hd + 0.02, h / 2 + 0.3), (hw, 0.02, h / 2 - 0.3))
        bar = Box((0, 0, h - 0.05), (hw, hd, 0.02))
        return plate, bar, h - 0.03
    if name == "GarbageCan":
        can = Box((0, 0, (h - 0.03) / 2), (hw, hd, (h - 0.03) / 2))
        lid = Box((0, 0, h - 0.015), (hw * 0.9, hd * 0.9, 0.015))
        return can, lid, h
    # CounterTop, Dresser, Shelf, TVStand, Ottoman: a block with a top slab of another shade.
    body = Box((0, 0, (h - 0.04) / 2), (hw, hd, (h - 0.04) / 2))
    top = Box((0, 0, h - 0.02), (hw, hd, 0.02))
    return body, top, h


def carcass_parts(size: tuple[float, float, float]) -> tuple[Box, ...]:
    """The five panels of an articulated receptacle's carcass (open at the front, +y)."""
    w, d, h = size
    hw, hd, hh, t = w / 2, d / 2, h / 2, PANEL / 2
    return (
        Box((0, -hd + t, hh), (hw, t, hh)),  # back
        Box((-hw + t, 0, hh), (t, hd, hh)),  # left
        Box((hw - t, 0, hh), (t, hd, hh)),  # right
        Box((0, 0, h - t), (hw - 2 * t, hd - 2 * t, t)),  # top
        Box((0, 0, interior_floor_z(h) - t), (hw - 2 * t, hd - 2 * t, t)),  # bottom / shelf
    )


TALL_CARCASS = 1.2  # carcasses taller than this (a fridge) hold objects on a raised shelf
SHELF_HEIGHT = 0.85


def interior_floor_z(height: float = 0.0) -> float:
    """Height of an articulated receptacle's interior floor above its own origin: the bottom
    panel, or for a tall carcass a shelf at SHELF_HEIGHT, so that what is put in a fridge stays
    within the 1.5 m reach of a camera 1.5 m above the floor."""
    return SHELF_HEIGHT if height > TALL_CARCASS else PANEL


def door_parts(size: tuple[float, float, float]) -> tuple[Box, ...]:
    """Hinged door panel in the door body's frame (the hinge at the front-left edge)."""
    w, d, h = size
    return (Box((w / 2, PANEL / 2, h / 2), (w / 2, PANEL / 2, h / 2)),)


def drawer_parts(size: tuple[float, float, float]) -> tuple[Box, Box]:
    """Drawer front and tray in the drawer body's frame (origin at the carcass origin)."""
    w, d, h = size
    t = PANEL / 2
    front = Box((0, d / 2 + t, h / 2), (w / 2, t, h / 2))
    tray = Box((0, 0, 2 * PANEL + t), (w / 2 - 2 * PANEL, d / 2 - PANEL, t))
    return front, tray


def drawer_floor_z() -> float:
    """Height of a drawer tray's top surface above the drawer body's origin."""
    return 3 * PANEL


SPOT_LAYOUTS = ((3, 2), (2, 3), (6, 1), (1, 6))  # (columns, rows) of the spot grid
assert all(c * r == N_SPOTS for c, r in SPOT_LAYOUTS)


def surface_spots(half_x: float, half_y: float, z: float, n: int = N_SPOTS) -> np.ndarray:
    """Placement spots on a rectangular surface: the centres of the cells of a grid of
    ``N_SPOTS`` cells over it (3 x 2, 2 x 3, 6 x 1 or 1 x 6, whichever has the squarest cells).

    An object no larger than a cell, put on any spot, lies inside the surface and clear of the
    objects on the other spots. Spots are ordered front row (+y) first, and within a row the
    centre first, so that a receptacle fills up from its front centre.

    Returns:
      (n, 3) float32 spot centres in the surface's frame (its centre at the origin).
    """
    if half_x <= 0.0 or half_y <= 0.0:
        return np.tile(np.array([[0.0, 0.0, z]], np.float32), (n, 1))

    def skew(layout):
        cols, rows = layout
        return abs(np.log((half_x / cols) / (half_y / rows)))

    cols, rows = min(SPOT_LAYOUTS, key=skew)
    xs = -half_x + (2 * np.arange(cols) + 1) * half_x / cols
    ys = half_y - (2 * np.arange(rows) + 1) * half_y / rows  # front row first
    xs = sorted(xs, key=lambda x: (round(abs(x), 9), x))  # centre first, then left, right
    spots = np.array([(x, y, z) for y in ys for x in xs], np.float32)
    return spots[:n]
