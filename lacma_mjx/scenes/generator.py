"""Seeded procedural floorplans: kitchens, living rooms, bedrooms and bathrooms as MJCF.

A floorplan is a rectangular room of realistic size with furniture against the walls (and
tables in the middle), articulated fridges / microwaves / cabinets / drawers, and objects on
receptacle surfaces. A layout is kept only if every receptacle and object can be reached from
one connected region of the 0.25 m navigation grid, and if the room type supports every ALFRED
task type that ALFRED has in that room type. Doors and drawers open without sweeping through
other furniture; objects start on the free surface (or inside the interior) of a receptacle where
their category may start, clear of each other and of anything standing on that receptacle. The
same (room type, seed) always gives the same MJCF, byte for byte.

Command line (regenerates the committed scenes and the split file)::

    python -m lacma_mjx.scenes.generator --out scenes_xml --per-room 50
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib

import numpy as np

from lacma_mjx.scenes import catalog, navgrid, spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.mjcf import scene_to_mjcf
from lacma_mjx.utils import atomic_write_text

ROOM_SIZE = {  # (min, max) extents in metres, ALFRED-like
    "kitchen": ((4.0, 7.0), (4.0, 6.5)),
    "living_room": ((4.5, 8.0), (4.0, 7.0)),
    "bedroom": ((3.75, 6.5), (3.75, 6.0)),
    "bathroom": ((2.75, 4.0), (2.75, 3.75)),
}

# Furniture per room type: (category, required) in placement order; optional items are kept
# with probability 0.6. Islands stand in the room; everything else against a wall.
FURNITURE = {
    "kitchen": [("CounterTop", True), ("SinkBasin", True), ("StoveBurner", True),
                ("CounterTop", True), ("DiningTable", True), ("GarbageCan", True),
                ("Shelf", False)],
    "living_room": [("Sofa", True), ("TVStand", True), ("CoffeeTable", True),
                    ("SideTable", True), ("ArmChair", False), ("Shelf", False),
                    ("Dresser", False), ("GarbageCan", True), ("SideTable", False),
                    ("Ottoman", False)],
    "bedroom": [("Bed", True), ("Desk", True), ("Dresser", True), ("SideTable", True),
                ("Shelf", False), ("GarbageCan", True), ("ArmChair", False),
                ("SideTable", False)],
    "bathroom": [("Toilet", True), ("SinkBasin", True), ("BathtubBasin", True),
                 ("CounterTop", True), ("GarbageCan", True), ("HandTowelHolder", True),
                 ("Shelf", False)],
}
HINGED = {
    "kitchen": [("Fridge", True), ("Microwave", True), ("Cabinet", True)],
    "living_room": [("Cabinet", True), ("Safe", False)],
    "bedroom": [("Safe", False), ("Cabinet", False)],
    "bathroom": [("Cabinet", True)],
}
DRAWERS = {
    "kitchen": [("Drawer", True), ("Drawer", False)],
    "living_room": [("Drawer", True)],
    "bedroom": [("Drawer", True), ("Drawer", False)],
    "bathroom": [("Drawer", True)],
}
ISLANDS = frozenset({"DiningTable", "CoffeeTable", "Ottoman"})
# Objects that must be present so that every task type of the room can be posed.
REQUIRED_OBJECTS = {
    "kitchen": ["Faucet", "Apple", "Bowl", "Mug", "Knife", "Potato", "Plate", "Egg"],
    "living_room": ["FloorLamp", "Box", "RemoteControl", "KeyChain", "CreditCard", "Vase"],
    "bedroom": ["DeskLamp", "Book", "CellPhone", "Mug", "AlarmClock", "Pencil", "CD"],
    "bathroom": ["Faucet", "SoapBar", "Cloth", "ToiletPaper", "SprayBottle", "HandTowel"],
}
MIN_OBJECTS, MAX_OBJECTS = 14, topo.N_OBJECT
MAX_ATTEMPTS = 200
_RNG_SALT = {"kitchen": 1, "living_room": 2, "bedroom": 3, "bathroom": 4}


class LayoutError(RuntimeError):
    """A room could not be laid out for this seed (should not happen for sane tables)."""


def _jitter_rgb(rng: np.random.Generator, rgb, amount=0.08) -> tuple[float, float, float]:
    return tuple(float(np.clip(c + rng.uniform(-amount, amount), 0.02, 0.98)) for c in rgb)


def _scaled_size(rng: np.random.Generator, cat: catalog.Category, lo=0.85, hi=1.15):
    w, d, h = cat.size
    if cat.name in ("CounterTop",):
        w = rng.uniform(1.2, 2.6)
    s = rng.uniform(lo, hi)
    return (round(w * s, 3), round(d * s, 3), round(h * (s if cat.kind == "object" else 1.0), 3))


def _overlaps(r, rects, gap) -> bool:
    x0, y0, x1, y1 = r
    for a0, b0, a1, b1 in rects:
        if x0 < a1 + gap and a0 < x1 + gap and y0 < b1 + gap and b0 < y1 + gap:
            return True
    return False


def _slot_of(name: str) -> int:
    """A representative slot index of ``name``'s kind (for ``spec.swing_zone``)."""
    kind = catalog.category(name).kind
    if kind == catalog.KIND_HINGED:
        return topo.HINGED_SLOTS.start
    if kind == catalog.KIND_DRAWER:
        return topo.DRAWER_SLOTS.start
    return topo.FURNITURE_SLOTS.start


def _clear_of(e: sp.EntitySpec, rects, keepout, gap) -> bool:
    """Whether ``e``'s footprint keeps ``gap`` from ``rects`` and out of the door / drawer
    sweeps ``keepout``, and its own sweep (if any) stays clear of ``rects``."""
    r = sp.footprint(e)
    if _overlaps(r, rects, gap) or _overlaps(r, keepout, 0.0):
        return False
    zone = sp.swing_zone(e)
    return zone is None or not _overlaps(zone, rects, 0.0)


def _place_against_wall(rng, name, size, width, depth, rects, gap=0.05, keepout=()):
    """A (pos, yaw) flush with a random wall, not overlapping ``rects`` nor ``keepout`` (door
    sweeps), with its own door sweep clear of ``rects``; None if none found."""
    w, d, _ = size
    slot = _slot_of(name)
    for _ in range(60):
        wall = int(rng.integers(4))
        if wall == 0:  # south wall, front faces +y
            yaw, length = 0.0, width
        elif wall == 1:  # north wall
            yaw, length = 180.0, width
        elif wall == 2:  # west wall, front faces +x
            yaw, length = -90.0, depth
        else:  # east wall
            yaw, length = 90.0, depth
        if w + 0.1 > length:
            continue
        c = rng.uniform(w / 2 + 0.05, length - w / 2 - 0.05)
        c = round(c / 0.05) * 0.05
        if wall == 0:
            pos = (c, d / 2)
        elif wall == 1:
            pos = (c, depth - d / 2)
        elif wall == 2:
            pos = (d / 2, c)
        else:
            pos = (width - d / 2, c)
        e = sp.EntitySpec(slot, name, (pos[0], pos[1], 0.0), yaw, size, (0, 0, 0))
        if _clear_of(e, rects, keepout, gap):
            return (pos[0], pos[1], 0.0), yaw
    return None


def _place_island(rng, size, width, depth, rects, clearance=0.8, keepout=()):
    w, d, _ = size
    for _ in range(80):
        yaw = float(rng.choice([0.0, 90.0]))
        ww, dd = (w, d) if yaw == 0.0 else (d, w)
        if ww + 2 * clearance > width or dd + 2 * clearance > depth:
            continue
        x = round(rng.uniform(ww / 2 + clearance, width - ww / 2 - clearance) / 0.05) * 0.05
        y = round(rng.uniform(dd / 2 + clearance, depth - dd / 2 - clearance) / 0.05) * 0.05
        r = (x - ww / 2, y - dd / 2, x + ww / 2, y + dd / 2)
        if not _overlaps(r, rects, clearance) and not _overlaps(r, keepout, 0.05):
            return (x, y, 0.0), yaw
    return None


def _place_on_counter(rng, size, counters):
    """A microwave stands at the back of a counter, flush with its back edge."""
    for counter in rng.permutation(len(counters)):
        c = counters[int(counter)]
        cw, cd, ch = c.size
        w, d, _ = size
        if w > cw - 0.1 or d > cd:
            continue
        lx = cw / 2 - w / 2 - 0.02  # at the counter's right end, leaving its left free
        ly = -cd / 2 + d / 2
        xy = sp.rot_z(c.yaw_deg) @ np.array([lx, ly]) + np.array(c.pos[:2])
        return (float(xy[0]), float(xy[1]), float(c.pos[2] + ch)), c.yaw_deg
    return None


def _check_reachable(scene: sp.SceneSpec, comp: np.ndarray, entities) -> None:
    """Raises a LayoutError if some entity is out of reach of every cell of ``comp``."""
    cams = navgrid.component_cameras(comp, scene.width, scene.depth)
    for e in entities:
        lo, hi = sp.entity_aabb(e)
        reach = navgrid.OBJECT_REACH if e.index in topo.OBJECT_SLOTS else navgrid.REACH - 0.1
        if not navgrid.reachable_cameras(cams, lo, hi, reach):
            raise LayoutError(f"{e.category} unreachable")


def _try_layout(rng: np.random.Generator, room_type: str, name: str, seed: int) -> sp.SceneSpec:
    (wl, wh), (dl, dh) = ROOM_SIZE[room_type]
    width = round(rng.uniform(wl, wh) / topo.GRID) * topo.GRID
    depth = round(rng.uniform(dl, dh) / topo.GRID) * topo.GRID
    scene = sp.SceneSpec(name, room_type, seed, width, depth, {})
    scene.wall_rgb = _jitter_rgb(rng, (0.86, 0.84, 0.8), 0.06)
    scene.floor_rgb = _jitter_rgb(rng, {"kitchen": (0.7, 0.68, 0.62), "bathroom": (0.8, 0.8, 0.82),
                                        "living_room": (0.55, 0.42, 0.3),
                                        "bedroom": (0.6, 0.48, 0.36)}[room_type], 0.06)
    rects: list = []
    keepout: list = []  # floor area swept by doors and drawers

    def add(slot, name, pos, yaw, size):
        cat = catalog.category(name)
        e = sp.EntitySpec(slot, name, pos, yaw, size, _jitter_rgb(rng, cat.rgb))
        scene.entities[slot] = e
        if pos[2] == 0.0:
            rects.append(sp.footprint(e))
            zone = sp.swing_zone(e)
            if zone is not None:
                keepout.append(zone)
        return e

    def place(slot, name, optional_ok: bool) -> bool:
        cat = catalog.category(name)
        size = _scaled_size(rng, cat)
        if name == "Microwave":
            counters = [e for e in scene.entities.values() if e.category == "CounterTop"]
            where = _place_on_counter(rng, size, counters)
        elif name in ISLANDS:
            where = _place_island(rng, size, width, depth, rects, keepout=keepout)
        else:
            where = _place_against_wall(rng, name, size, width, depth, rects, keepout=keepout)
        if where is None:
            if optional_ok:
                return False
            raise LayoutError(f"no room for {name}")
        add(slot, name, where[0], where[1], size)
        return True

    # Articulated first (fridge needs a long free wall), then furniture.
    tables = [("hinged", HINGED, topo.HINGED_SLOTS), ("drawer", DRAWERS, topo.DRAWER_SLOTS),
              ("furniture", FURNITURE, topo.FURNITURE_SLOTS)]
    order = []
    for _, table, slots in tables:
        items = table[room_type]
        order.append((items, list(slots)))
    # Counters must exist before the microwave: place furniture before hinged in kitchens.
    if room_type == "kitchen":
        order = [order[2], order[0], order[1]]
    for items, slots in order:
        free_slots = list(slots)
        for name, required in items:
            if not required and rng.uniform() > 0.6:
                continue
            if not free_slots:
                break
            if place(free_slots[0], name, optional_ok=not required):
                free_slots.pop(0)

    # Navigation check for furniture before adding objects.
    free = navgrid.free_cells(width, depth, rects)
    comp = navgrid.largest_component(free)
    if comp.sum() < 8:
        raise LayoutError("too little free floor")
    _check_reachable(scene, comp, list(scene.entities.values()))

    _spawn_objects(rng, scene, room_type, comp, keepout)
    # Floor objects (a floor lamp) are obstacles too: check the final grid again.
    comp = navgrid.largest_component(navgrid.free_cells(width, depth, sp.floor_rects(scene)))
    if comp.sum() < 8:
        raise LayoutError("too little free floor")
    _check_reachable(scene, comp, list(scene.entities.values()))
    cells = np.argwhere(comp)
    i, j = cells[int(rng.integers(len(cells)))]
    xs, ys = navgrid.grid_axes(width, depth)
    scene.start = (float(xs[i]), float(ys[j]), float(90.0 * rng.integers(4)))
    return scene


def _rects_overlap(a, b, gap: float = 0.0) -> bool:
    return a[0] < b[2] + gap and b[0] < a[2] + gap and a[1] < b[3] + gap and b[1] < a[3] + gap


def _fits_at(scene: sp.SceneSpec, r: sp.EntitySpec, local: np.ndarray, size, placed,
             cams: np.ndarray) -> bool:
    """Whether an object of ``size`` may start at spot ``local`` of receptacle ``r``: it lies on the
    free surface (or inside the interior) of ``r`` including its height, clear of the other
    objects already there (``placed``: their world footprints), of furniture standing on ``r``
    and of that furniture's door sweep, and some camera of ``cams`` (the free navigation cells)
    is within reach of it (``local`` is in ``r``'s frame)."""
    cx, cy, hx, hy, z = sp.surface_rect(r)
    w, d, h = size
    tol = 1e-6
    if (abs(local[0] - cx) + w / 2 > hx + tol or abs(local[1] - cy) + d / 2 > hy + tol
            or h > sp.interior_height(r) + tol):
        return False
    world = sp.spot_world(r, local)
    e = sp.EntitySpec(topo.OBJECT_SLOTS.start, "", (float(world[0]), float(world[1]),
                      float(world[2] + h / 2)), r.yaw_deg, size, (0, 0, 0))
    foot = sp.object_footprint(e)
    if any(_rects_overlap(foot, o, 0.01) for o in placed):
        return False
    for o in scene.entities.values():  # a microwave standing on the counter, and its door
        if (o.index in topo.OBJECT_SLOTS or o.index == r.index or o.pos[2] == 0.0
                or abs(o.pos[2] - world[2]) > 0.05):
            continue
        zone = sp.swing_zone(o)
        if _rects_overlap(foot, sp.footprint(o), 0.01) or (
                zone is not None and _rects_overlap(foot, zone, 0.0)):
            return False
    lo, hi = sp.entity_aabb(e)
    return navgrid.reachable_cameras(cams, lo, hi, navgrid.OBJECT_REACH)


def _spawn_objects(rng, scene: sp.SceneSpec, room_type: str, comp: np.ndarray,
                   keepout=()) -> None:
    receptacles = [e for e in scene.entities.values() if e.cat.kind != catalog.KIND_OBJECT]
    occupied: dict[int, set[int]] = {e.index: set() for e in receptacles}
    placed: dict[int, list] = {e.index: [] for e in receptacles}
    valid = {e.index: sp.spot_valid(scene, e) for e in receptacles}
    spots = {e.index: sp.local_spots(e) for e in receptacles}
    cams = navgrid.component_cameras(comp, scene.width, scene.depth)
    pool = [c.name for c in catalog.categories_where(
        lambda c: c.pickupable, rooms=[room_type], kinds=[catalog.KIND_OBJECT])]
    wanted = list(REQUIRED_OBJECTS[room_type])
    n_total = int(rng.integers(MIN_OBJECTS, MAX_OBJECTS + 1))
    while len(wanted) < n_total:
        wanted.append(str(rng.choice(pool)))
    slots = list(topo.OBJECT_SLOTS)
    n_required = len(REQUIRED_OBJECTS[room_type])
    for k, name in enumerate(wanted):
        if not slots:
            break
        cat = catalog.category(name)
        size = _scaled_size(rng, cat, 0.9, 1.1)
        if cat.spawn_on == ("Floor",):
            pos = _floor_spot(rng, scene, size, keepout)
            if pos is None:
                if k < n_required:
                    raise LayoutError(f"no floor spot for {name}")
                continue
            slot = slots.pop(0)
            scene.entities[slot] = sp.EntitySpec(slot, name, pos, 0.0, size,
                                                 _jitter_rgb(rng, cat.rgb), sp.PARENT_WORLD, 0)
            continue
        options = []
        for r in receptacles:
            if r.category not in cat.spawn_on:
                continue
            for s in range(topo.N_SPOTS):
                if (valid[r.index][s] and s not in occupied[r.index]
                        and _fits_at(scene, r, spots[r.index][s], size, placed[r.index],
                                     cams)):
                    options.append((r, s))
        if not options:
            if k < n_required:
                raise LayoutError(f"nowhere to put {name}")
            continue
        r, s = options[int(rng.integers(len(options)))]
        occupied[r.index].add(s)
        slot = slots.pop(0)
        world = sp.spot_world(r, spots[r.index][s])
        pos = (float(world[0]), float(world[1]), float(world[2] + size[2] / 2))
        e = sp.EntitySpec(slot, name, pos, r.yaw_deg, size, _jitter_rgb(rng, cat.rgb), r.index, s)
        scene.entities[slot] = e
        placed[r.index].append(sp.object_footprint(e))


def _floor_spot(rng, scene: sp.SceneSpec, size, keepout=()):
    """A floor position in a room corner, clear of furniture and of door / drawer sweeps, for
    a floor lamp (``size[:2]`` is its footprint)."""
    rects = sp.floor_rects(scene)
    hx, hy = size[0] / 2 + 0.05, size[1] / 2 + 0.05
    for corner in rng.permutation(4):
        x = hx + 0.02 if corner in (0, 2) else scene.width - hx - 0.02
        y = hy + 0.02 if corner in (0, 1) else scene.depth - hy - 0.02
        r = (x - hx, y - hy, x + hx, y + hy)
        if not _overlaps(r, rects, 0.05) and not _overlaps(r, keepout, 0.0):
            return (x, y, size[2] / 2)
    return None


def generate_scene(room_type: str, seed: int, name: str | None = None) -> sp.SceneSpec:
    """Lays out one room; deterministic in (room_type, seed).

    Raises:
      ValueError: unknown room type.
      LayoutError: no valid layout in ``MAX_ATTEMPTS`` tries.
    """
    if room_type not in ROOM_SIZE:
        raise ValueError(f"unknown room type {room_type!r}; expected one of {catalog.ROOM_TYPES}")
    name = name or f"{room_type}_{seed:03d}"
    last = None
    for attempt in range(MAX_ATTEMPTS):
        rng = np.random.default_rng([_RNG_SALT[room_type], seed, attempt])
        try:
            scene = _try_layout(rng, room_type, name, seed)
        except LayoutError as err:
            last = err
            continue
        missing = missing_task_types(scene)
        if missing:
            last = LayoutError(f"task types not possible: {missing}")
            continue
        return scene
    raise LayoutError(f"{name}: no valid layout in {MAX_ATTEMPTS} attempts (last: {last})")


def missing_task_types(scene: sp.SceneSpec) -> list[str]:
    """ALFRED task types of the scene's room type that its contents cannot pose."""
    cats = [e.cat for e in scene.entities.values()]
    names = {c.name for c in cats}
    pick = [c for c in cats if c.pickupable]
    recs = [c for c in cats if c.receptacle and c.kind != catalog.KIND_OBJECT]
    counts: dict[str, int] = {}
    for c in pick:
        counts[c.name] = counts.get(c.name, 0) + 1
    ok = {
        "pick_and_place_simple": bool(pick) and bool(recs),
        "pick_two_obj_and_place": any(v >= 2 for v in counts.values()) and bool(recs),
        "look_at_obj_in_light": bool(names & {"DeskLamp", "FloorLamp"}) and bool(pick),
        "pick_clean_then_place_in_recep": {"SinkBasin", "Faucet"} <= names
        and any(c.cleanable for c in pick),
        "pick_heat_then_place_in_recep": "Microwave" in names and any(c.heatable for c in pick),
        "pick_cool_then_place_in_recep": "Fridge" in names and any(c.coolable for c in pick),
        "pick_and_place_with_movable_recep": any(
            c.name in catalog.MOVABLE_RECEPTACLES for c in pick)
        and any(c.name not in catalog.MOVABLE_RECEPTACLES for c in pick),
    }
    return [t for t in catalog.TASK_TYPES
            if scene.room_type in catalog.TASK_ROOMS[t] and not ok[t]]


def scene_seeds(per_room: int) -> list[tuple[str, int]]:
    """The (room_type, seed) pairs of the committed floorplans."""
    return [(room, s) for room in catalog.ROOM_TYPES for s in range(per_room)]


def make_splits(per_room: int, n_valid_unseen: int = 5, n_test_unseen: int = 5) -> dict:
    """Split by floorplan: the last floorplans of each room type are held out as unseen.

    Raises:
      ValueError: if ``per_room`` leaves no training floorplan of a room type.
    """
    held = n_valid_unseen + n_test_unseen
    if n_valid_unseen < 1 or n_test_unseen < 1 or per_room <= held:
        raise ValueError(f"per_room={per_room} floorplans per room type cannot hold out "
                         f"n_valid_unseen={n_valid_unseen} and n_test_unseen={n_test_unseen} "
                         "(each >= 1) and keep some for train")
    splits = {"train": [], "valid_unseen": [], "test_unseen": []}
    for room in catalog.ROOM_TYPES:
        names = [f"{room}_{s:03d}" for s in range(per_room)]
        splits["train"] += names[: per_room - held]
        splits["valid_unseen"] += names[per_room - held: per_room - n_test_unseen]
        splits["test_unseen"] += names[per_room - n_test_unseen:]
    return splits


def write_scenes(out: str | os.PathLike, per_room: int = 50) -> list[pathlib.Path]:
    """Generates and writes all floorplans and ``splits.json`` (atomically, file by file)."""
    out = pathlib.Path(out)
    splits = make_splits(per_room)  # fails early on a per_room too small to split
    out.mkdir(parents=True, exist_ok=True)
    paths = []
    for room, seed in scene_seeds(per_room):
        scene = generate_scene(room, seed)
        path = out / f"{scene.name}.xml"
        atomic_write_text(path, scene_to_mjcf(scene))
        paths.append(path)
    splits["_note"] = ("Split by floorplan: valid_unseen and test_unseen floorplans never "
                       "appear in train. valid_seen/test_seen episodes use train floorplans.")
    atomic_write_text(out / "splits.json", json.dumps(splits, indent=1) + "\n")
    return paths


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", default="scenes_xml", help="output folder")
    parser.add_argument("--per-room", type=int, default=50, help="floorplans per room type")
    args = parser.parse_args(argv)
    paths = write_scenes(args.out, args.per_room)
    print(f"wrote {len(paths)} scenes and splits.json to {args.out}")


if __name__ == "__main__":
    main()
