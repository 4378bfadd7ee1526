"""Object and receptacle catalog, named as in ALFRED / AI2-THOR.

Every entity of a scene (a piece of furniture, an articulated receptacle or a small object)
has one category from this table. A category fixes its affordances (what the 13 low-level
actions may do to it), a plausible size and colour, its shape primitive and the room types
where it appears. Class ids are indices into ``CATEGORY_NAMES`` shifted by one, so that id
0 is the background (walls, floor, ceiling, nothing hit) in segmentation maps.
"""

from __future__ import annotations

import dataclasses
from typing import Iterable, Mapping

ROOM_TYPES: tuple[str, ...] = ("kitchen", "living_room", "bedroom", "bathroom")

# What kind of scene slot a category occupies (see ``topology.py``).
KIND_FURNITURE = "furniture"  # static block against a wall or in the room
KIND_HINGED = "hinged"  # carcass + door on a hinge (fridge, microwave, cabinet, safe)
KIND_DRAWER = "drawer"  # carcass + drawer on a slide
KIND_OBJECT = "object"  # small kinematic object (pickupable or a fixture such as a lamp)


@dataclasses.dataclass(frozen=True)
class Category:
    """One ALFRED category and its affordances.

    Attributes:
      name: ALFRED/AI2-THOR category name, e.g. ``"Apple"``.
      kind: which slot type holds it (``KIND_*``).
      size: full extents (x width, y depth, z height) in metres.
      rgb: base colour in [0, 1].
      shape: ``"box"`` or ``"round"`` (rendered as an ellipsoid).
      rooms: room types where the generator may place it.
      pickupable, receptacle, openable, toggleable, sliceable, cleanable, heatable,
      coolable: ALFRED affordances.
      spawn_on: receptacle categories on or in which the object may start (objects only).
    """

    name: str
    kind: str
    size: tuple[float, float, float]
    rgb: tuple[float, float, float]
    shape: str = "box"
    rooms: tuple[str, ...] = ROOM_TYPES
    pickupable: bool = False
    receptacle: bool = False
    openable: bool = False
    toggleable: bool = False
    sliceable: bool = False
    cleanable: bool = False
    heatable: bool = False
    coolable: bool = False
    spawn_on: tuple[str, ...] = ()


K, L, B, W = "kitchen", "living_room", "bedroom", "bathroom"

_SURFACES_K = ("CounterTop", "DiningTable", "Shelf")
_SURFACES_L = ("CoffeeTable", "SideTable", "TVStand", "Shelf", "Dresser")
_SURFACES_B = ("Desk", "SideTable", "Dresser", "Shelf", "Bed")
_SURFACES_W = ("CounterTop", "Shelf")
_FOOD = dict(
    pickupable=True, sliceable=True, heatable=True, coolable=True, cleanable=True, rooms=(K,)
)
_DISH = dict(pickupable=True, cleanable=True, heatable=True, coolable=True, rooms=(K,))
_DISH_ANY_ROOM = dict(_DISH, rooms=(K, L, B))  # ALFRED bedrooms and living rooms hold mugs, bowls
_CUTLERY = dict(pickupable=True, cleanable=True, rooms=(K,))


def _obj(name, size, rgb, shape="box", spawn_on=(), **kw) -> Category:
    return Category(name, KIND_OBJECT, size, rgb, shape, spawn_on=tuple(spawn_on), **kw)


def _furn(name, size, rgb, rooms, kind=KIND_FURNITURE, **kw) -> Category:
    return Category(name, kind, size, rgb, "box", rooms=rooms, receptacle=True, **kw)


CATEGORIES: tuple[Category, ...] = (
    # ---- static receptacles (furniture slots) ----
    _furn("CounterTop", (2.0, 0.62, 0.92), (0.78, 0.76, 0.72), (K, W)),
    _furn("DiningTable", (1.4, 0.9, 0.76), (0.55, 0.36, 0.2), (K, L)),
    _furn("CoffeeTable", (1.0, 0.6, 0.45), (0.45, 0.3, 0.18), (L,)),
    _furn("SideTable", (0.5, 0.5, 0.6), (0.6, 0.45, 0.3), (L, B)),
    _furn("Desk", (1.3, 0.65, 0.75), (0.5, 0.38, 0.26), (B, L)),
    _furn("Dresser", (1.1, 0.5, 0.9), (0.42, 0.28, 0.18), (B, L)),
    _furn("Shelf", (0.9, 0.35, 1.2), (0.65, 0.55, 0.42), ROOM_TYPES),
    _furn("TVStand", (1.4, 0.45, 0.55), (0.25, 0.25, 0.28), (L,)),
    _furn("SinkBasin", (0.9, 0.62, 0.92), (0.85, 0.87, 0.9), (K, W)),
    _furn("BathtubBasin", (1.6, 0.8, 0.55), (0.93, 0.93, 0.95), (W,)),
    _furn("StoveBurner", (0.8, 0.62, 0.92), (0.2, 0.2, 0.22), (K,), toggleable=True),
    _furn("Sofa", (2.0, 0.9, 0.8), (0.3, 0.4, 0.6), (L,)),
    _furn("ArmChair", (0.85, 0.85, 0.8), (0.6, 0.3, 0.3), (L, B)),
    _furn("Bed", (1.6, 2.0, 0.6), (0.85, 0.85, 0.95), (B,)),
    _furn("GarbageCan", (0.35, 0.35, 0.55), (0.3, 0.35, 0.3), ROOM_TYPES),
    _furn("Toilet", (0.45, 0.7, 0.75), (0.95, 0.95, 0.97), (W,)),
    _furn("HandTowelHolder", (0.4, 0.12, 1.1), (0.7, 0.7, 0.72), (W,)),
    _furn("Ottoman", (0.6, 0.6, 0.42), (0.5, 0.4, 0.55), (L, B)),
    # ---- articulated receptacles ----
    _furn("Fridge", (0.8, 0.72, 1.8), (0.9, 0.9, 0.92), (K,), KIND_HINGED, openable=True),
    _furn(
        "Microwave", (0.55, 0.4, 0.32), (0.15, 0.15, 0.17), (K,), KIND_HINGED,
        openable=True, toggleable=True,
    ),
    _furn("Cabinet", (0.6, 0.5, 0.85), (0.62, 0.5, 0.36), ROOM_TYPES, KIND_HINGED, openable=True),
    _furn("Safe", (0.5, 0.5, 0.55), (0.35, 0.36, 0.4), (L, B), KIND_HINGED, openable=True),
    _furn("Drawer", (0.55, 0.5, 0.7), (0.55, 0.42, 0.3), ROOM_TYPES, KIND_DRAWER, openable=True),
    # ---- fixtures (object slots, not pickupable) ----
    _obj("Faucet", (0.08, 0.2, 0.3), (0.75, 0.75, 0.8), spawn_on=("SinkBasin",),
         toggleable=True, rooms=(K, W)),
    _obj("DeskLamp", (0.22, 0.22, 0.45), (0.9, 0.85, 0.6), "round",
         spawn_on=("Desk", "SideTable", "Dresser"), toggleable=True, rooms=(L, B)),
    _obj("FloorLamp", (0.35, 0.35, 1.6), (0.85, 0.8, 0.65), "round", spawn_on=("Floor",),
         toggleable=True, rooms=(L, B)),
    # ---- pickupable objects ----
    _obj("Apple", (0.08, 0.08, 0.08), (0.8, 0.1, 0.1), "round", _SURFACES_K + ("Fridge",), **_FOOD),
    _obj("Tomato", (0.08, 0.08, 0.07), (0.9, 0.2, 0.1), "round", _SURFACES_K + ("Fridge",), **_FOOD),
    _obj("Potato", (0.1, 0.07, 0.07), (0.6, 0.45, 0.25), "round", _SURFACES_K, **_FOOD),
    _obj("Bread", (0.25, 0.12, 0.12), (0.85, 0.65, 0.35), "box", _SURFACES_K, **_FOOD),
    _obj("Lettuce", (0.16, 0.16, 0.14), (0.4, 0.75, 0.3), "round", _SURFACES_K + ("Fridge",),
         **_FOOD),
    _obj("Egg", (0.05, 0.05, 0.06), (0.95, 0.92, 0.85), "round", _SURFACES_K + ("Fridge",),
         pickupable=True, heatable=True, coolable=True, sliceable=True, rooms=(K,)),
    _obj("Mug", (0.1, 0.1, 0.11), (0.9, 0.9, 0.85), "box",
         _SURFACES_K + ("Cabinet", "Desk", "SideTable", "CoffeeTable"), receptacle=True,
         **_DISH_ANY_ROOM),
    _obj("Cup", (0.08, 0.08, 0.12), (0.7, 0.85, 0.95), "round", _SURFACES_K + ("Cabinet",),
         receptacle=True, **_DISH),
    _obj("Bowl", (0.18, 0.18, 0.07), (0.3, 0.5, 0.85), "round",
         _SURFACES_K + ("Cabinet", "Desk", "Dresser", "CoffeeTable"), receptacle=True,
         **_DISH_ANY_ROOM),
    _obj("Plate", (0.25, 0.25, 0.03), (0.95, 0.95, 0.95), "round", _SURFACES_K + ("Cabinet",),
         receptacle=True, **_DISH),
    _obj("Pan", (0.3, 0.3, 0.06), (0.15, 0.15, 0.15), "round", ("StoveBurner", "CounterTop"),
         receptacle=True, **_DISH),
    _obj("Pot", (0.26, 0.26, 0.18), (0.5, 0.5, 0.52), "box", ("StoveBurner", "CounterTop"),
         receptacle=True, **_DISH),
    _obj("Kettle", (0.2, 0.16, 0.22), (0.6, 0.6, 0.65), "round", ("StoveBurner", "CounterTop"),
         pickupable=True, cleanable=True, rooms=(K,)),
    _obj("Knife", (0.3, 0.04, 0.02), (0.7, 0.7, 0.75), "box", _SURFACES_K + ("Drawer",), **_CUTLERY),
    _obj("ButterKnife", (0.2, 0.03, 0.015), (0.8, 0.8, 0.82), "box", _SURFACES_K + ("Drawer",),
         **_CUTLERY),
    _obj("Spoon", (0.17, 0.04, 0.02), (0.75, 0.75, 0.8), "box", _SURFACES_K + ("Drawer",),
         **_CUTLERY),
    _obj("Fork", (0.18, 0.03, 0.02), (0.72, 0.72, 0.78), "box", _SURFACES_K + ("Drawer",),
         **_CUTLERY),
    _obj("Spatula", (0.3, 0.08, 0.02), (0.2, 0.2, 0.2), "box", _SURFACES_K + ("Drawer",),
         **_CUTLERY),
    _obj("Ladle", (0.3, 0.08, 0.06), (0.3, 0.3, 0.3), "box", _SURFACES_K + ("Drawer",),
         **_CUTLERY),
    _obj("DishSponge", (0.1, 0.07, 0.04), (0.95, 0.85, 0.2), "box", ("SinkBasin", "CounterTop"),
         pickupable=True, rooms=(K, W)),
    _obj("SaltShaker", (0.05, 0.05, 0.1), (0.95, 0.95, 0.95), "round", _SURFACES_K,
         pickupable=True, rooms=(K,)),
    _obj("PepperShaker", (0.05, 0.05, 0.1), (0.15, 0.12, 0.1), "round", _SURFACES_K,
         pickupable=True, rooms=(K,)),
    _obj("WineBottle", (0.08, 0.08, 0.3), (0.2, 0.4, 0.2), "round", _SURFACES_K + ("Fridge",),
         pickupable=True, coolable=True, rooms=(K,)),
    _obj("Book", (0.22, 0.16, 0.04), (0.6, 0.2, 0.25), "box", _SURFACES_L + _SURFACES_B,
         pickupable=True, rooms=(L, B)),
    _obj("CellPhone", (0.08, 0.15, 0.015), (0.1, 0.1, 0.12), "box",
         _SURFACES_L + _SURFACES_B + ("Sofa",), pickupable=True, rooms=(L, B)),
    _obj("CreditCard", (0.085, 0.055, 0.01), (0.2, 0.5, 0.8), "box",
         _SURFACES_L + _SURFACES_B + ("Drawer",), pickupable=True, rooms=(L, B)),
    _obj("KeyChain", (0.07, 0.04, 0.02), (0.85, 0.75, 0.3), "box",
         _SURFACES_L + _SURFACES_B + ("Drawer", "Safe"), pickupable=True, rooms=(L, B)),
    _obj("RemoteControl", (0.05, 0.18, 0.025), (0.12, 0.12, 0.14), "box",
         ("CoffeeTable", "Sofa", "ArmChair", "SideTable", "TVStand"), pickupable=True,
         rooms=(L,)),
    _obj("Pillow", (0.45, 0.35, 0.12), (0.9, 0.8, 0.6), "round", ("Sofa", "ArmChair", "Bed"),
         pickupable=True, rooms=(L, B)),
    _obj("AlarmClock", (0.12, 0.07, 0.1), (0.8, 0.3, 0.2), "box",
         ("SideTable", "Desk", "Dresser", "Shelf"), pickupable=True, rooms=(B,)),
    _obj("Pencil", (0.17, 0.01, 0.01), (0.95, 0.8, 0.1), "box", ("Desk", "SideTable", "Shelf"),
         pickupable=True, rooms=(L, B)),
    _obj("Pen", (0.15, 0.012, 0.012), (0.1, 0.2, 0.7), "box", ("Desk", "SideTable", "Shelf"),
         pickupable=True, rooms=(L, B)),
    _obj("Vase", (0.14, 0.14, 0.28), (0.3, 0.6, 0.6), "round", _SURFACES_L + ("Shelf",),
         pickupable=True, rooms=(L, B)),
    _obj("Box", (0.35, 0.3, 0.25), (0.75, 0.6, 0.4), "box",
         ("CoffeeTable", "Sofa", "Desk", "Dresser"), pickupable=True, receptacle=True,
         rooms=(L, B)),
    _obj("Statue", (0.12, 0.12, 0.25), (0.75, 0.7, 0.6), "box", _SURFACES_L + _SURFACES_B,
         pickupable=True, rooms=(L, B)),
    _obj("Newspaper", (0.3, 0.2, 0.02), (0.85, 0.85, 0.82), "box", ("CoffeeTable", "Sofa"),
         pickupable=True, rooms=(L,)),
    _obj("Watch", (0.05, 0.05, 0.015), (0.7, 0.6, 0.2), "round",
         _SURFACES_L + _SURFACES_B + ("Drawer", "Safe"), pickupable=True, rooms=(L, B)),
    _obj("Laptop", (0.34, 0.24, 0.03), (0.35, 0.35, 0.38), "box", ("Desk", "Bed", "CoffeeTable"),
         pickupable=True, toggleable=True, rooms=(L, B)),
    _obj("CD", (0.12, 0.12, 0.01), (0.85, 0.85, 0.9), "round", ("Desk", "Shelf", "Drawer"),
         pickupable=True, rooms=(B,)),
    _obj("TissueBox", (0.2, 0.12, 0.1), (0.6, 0.75, 0.85), "box",
         ("SideTable", "Dresser", "CounterTop", "Shelf"), pickupable=True, rooms=(L, B, W)),
    _obj("Candle", (0.07, 0.07, 0.14), (0.95, 0.9, 0.75), "round",
         ("CounterTop", "Shelf", "BathtubBasin", "CoffeeTable", "SideTable"), pickupable=True,
         rooms=(L, W)),
    _obj("SoapBar", (0.09, 0.06, 0.03), (0.95, 0.7, 0.8), "box",
         ("CounterTop", "SinkBasin", "BathtubBasin", "Toilet"), pickupable=True,
         cleanable=True, rooms=(W,)),
    _obj("SoapBottle", (0.07, 0.07, 0.18), (0.4, 0.7, 0.4), "round",
         ("CounterTop", "Shelf", "Toilet"), pickupable=True, rooms=(K, W)),
    _obj("Cloth", (0.25, 0.25, 0.02), (0.55, 0.3, 0.6), "box",
         ("CounterTop", "BathtubBasin", "Shelf", "Toilet"), pickupable=True, cleanable=True,
         rooms=(W,)),
    _obj("HandTowel", (0.3, 0.05, 0.4), (0.3, 0.6, 0.85), "box", ("HandTowelHolder",),
         pickupable=True, rooms=(W,)),
    _obj("ToiletPaper", (0.11, 0.11, 0.11), (0.97, 0.97, 0.97), "round",
         ("Toilet", "CounterTop", "Shelf"), pickupable=True, rooms=(W,)),
    _obj("SprayBottle", (0.08, 0.08, 0.25), (0.2, 0.5, 0.9), "round",
         ("CounterTop", "Shelf", "Toilet"), pickupable=True, rooms=(W,)),
    _obj("Plunger", (0.15, 0.15, 0.45), (0.5, 0.2, 0.1), "round", ("Toilet", "BathtubBasin"),
         pickupable=True, rooms=(W,)),
    _obj("ScrubBrush", (0.12, 0.12, 0.3), (0.2, 0.6, 0.3), "box", ("Toilet", "CounterTop"),
         pickupable=True, rooms=(W,)),
)

BACKGROUND_CLASS = 0
CATEGORY_NAMES: tuple[str, ...] = tuple(c.name for c in CATEGORIES)
_BY_NAME: Mapping[str, Category] = {c.name: c for c in CATEGORIES}
if len(_BY_NAME) != len(CATEGORIES):  # pragma: no cover - guards edits of the table above
    raise RuntimeError("duplicate category names in the catalog")

# Receptacles that contain their objects (interior, hidden when closed) rather than hold them on
# top; objects placed in them sit on the interior floor.
INTERIOR_RECEPTACLES = frozenset({"Fridge", "Microwave", "Cabinet", "Safe", "Drawer"})
# Movable receptacles (ALFRED's pick_and_place_with_movable_recep).
MOVABLE_RECEPTACLES = frozenset(c.name for c in CATEGORIES if c.pickupable and c.receptacle)
# Tools that slice (ALFRED requires a knife in hand for SliceObject).
SLICING_TOOLS = frozenset({"Knife", "ButterKnife"})


def category(name: str) -> Category:
    """Looks a category up by its ALFRED name; raises a KeyError naming it if unknown."""
    try:
        return _BY_NAME[name]
    except KeyError:
        raise KeyError(
            f"unknown object category {name!r}; known categories: {', '.join(CATEGORY_NAMES)}"
        ) from None


def class_id(name: str) -> int:
    """Segmentation / action-target class id of a category (0 is the background)."""
    category(name)
    return CATEGORY_NAMES.index(name) + 1


def class_name(cid: int) -> str:
    """Inverse of ``class_id``; id 0 is ``"Background"``."""
    if cid == BACKGROUND_CLASS:
        return "Background"
    if not 1 <= cid <= len(CATEGORY_NAMES):
        raise ValueError(f"class id {cid} out of range 0..{len(CATEGORY_NAMES)}")
    return CATEGORY_NAMES[cid - 1]


NUM_CLASSES = len(CATEGORY_NAMES) + 1  # including the background


def categories_where(
    pred=lambda c: True, rooms: Iterable[str] | None = None, kinds: Iterable[str] | None = None
) -> list[Category]:
    """Categories satisfying ``pred`` that may appear in one of ``rooms`` and have a kind in
    ``kinds`` (None: any)."""
    rooms = set(rooms) if rooms is not None else None
    kinds = set(kinds) if kinds is not None else None
    out = []
    for c in CATEGORIES:
        if rooms is not None and not rooms.intersection(c.rooms):
            continue
        if kinds is not None and c.kind not in kinds:
            continue
        if pred(c):
            out.append(c)
    return out


# ALFRED's 7 task types and the room types where ALFRED has them.
TASK_TYPES: tuple[str, ...] = (
    "pick_and_place_simple",
    "pick_two_obj_and_place",
    "look_at_obj_in_light",
    "pick_clean_then_place_in_recep",
    "pick_heat_then_place_in_recep",
    "pick_cool_then_place_in_recep",
    "pick_and_place_with_movable_recep",
)
TASK_ROOMS: Mapping[str, tuple[str, ...]] = {
    "pick_and_place_simple": ROOM_TYPES,
    "pick_two_obj_and_place": ROOM_TYPES,
    "look_at_obj_in_light": (L, B),
    "pick_clean_then_place_in_recep": (K, W),
    "pick_heat_then_place_in_recep": (K,),
    "pick_cool_then_place_in_recep": (K,),
    "pick_and_place_with_movable_recep": (K, L, B),
}
