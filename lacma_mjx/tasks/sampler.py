"""Feasible ALFRED tasks per scene: resolution of a task spec to instances, and a seeded sampler.

``resolve_task`` takes a (possibly hand-written) ``TaskSpec`` naming only classes and fills in
the instances the expert will use, or raises ``InfeasibleTask`` saying why the task cannot be
posed in the scene (class absent, receptacle cannot hold the object, goal already satisfied at
the start, ...). ``sample_task`` draws uniformly over the feasible (task type, object,
receptacle, ...) class combinations of a scene with a seeded generator.

Rules mirror the env's (``HouseEnv._interact``): a receptacle holds an object when it has a
free usable spot where the object's box clears the objects there (``room_for``, as
``HouseEnv.put_spot``) and, for closed-interior receptacles, the object fits under the top
panel and within the interior; a movable receptacle holds one object that is not itself a
receptacle and whose footprint is at most 1.25 x its own. Object-receptacle compatibility (``accepts``), as
ALFRED's receptacle-compatibility table: general furniture takes anything that fits; special
receptacles take what the catalog lets start there (``spawn_on``), fridges what can be cooled,
microwaves what can be heated, basins what can be cleaned.

Simplifications (documented, enforced here so that the expert's plans are sound): objects to be
sliced, the second object of a two-object task and movable receptacles must start on an open
surface (not inside a fridge, drawer, ...); the knife is put back on the sliced object's own
receptacle; sliced two-object tasks are not posed (slicing does not spawn slices).
"""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.tasks.spec import NO_ENTITY, InfeasibleTask, TaskSpec

OBJ0 = topo.OBJECT_SLOTS.start
APPLIANCE = {"pick_clean_then_place_in_recep": "SinkBasin",
             "pick_heat_then_place_in_recep": "Microwave",
             "pick_cool_then_place_in_recep": "Fridge"}
LAMPS = ("DeskLamp", "FloorLamp")
SLICEABLE_TASKS = frozenset({
    "pick_and_place_simple", "pick_clean_then_place_in_recep", "pick_heat_then_place_in_recep",
    "pick_cool_then_place_in_recep", "pick_and_place_with_movable_recep"})


# Receptacles that take any object that fits (ALFRED puts cloths in cabinets, pens in drawers,
# credit cards on sofas); the others (appliances, basins, toilets, towel holders, stoves) take
# what the catalog lets start on them, plus what their task type puts there.
GENERAL_RECEPTACLES = frozenset({
    "CounterTop", "DiningTable", "Shelf", "Cabinet", "Drawer", "Desk", "Dresser", "SideTable",
    "CoffeeTable", "TVStand", "Bed", "Sofa", "ArmChair", "GarbageCan", "Safe", "Ottoman"})


def accepts(receptacle: str, obj: catalog.Category) -> bool:
    """Whether tasks may ask for ``obj`` to be put in/on ``receptacle`` (class-level rule)."""
    if receptacle in GENERAL_RECEPTACLES or receptacle in obj.spawn_on:
        return True
    if receptacle == "Fridge":
        return obj.coolable
    if receptacle == "Microwave":
        return obj.heatable
    if receptacle in ("SinkBasin", "BathtubBasin"):
        return obj.cleanable
    return False


def _ents(scene: sp.SceneSpec, name: str) -> list[sp.EntitySpec]:
    return [scene.entities[i] for i in sorted(scene.entities) if scene.entities[i].category == name]


def _parent(scene: sp.SceneSpec, e: sp.EntitySpec) -> sp.EntitySpec | None:
    return scene.entities.get(e.parent) if e.parent >= 0 else None


def _parent_name(scene: sp.SceneSpec, e: sp.EntitySpec) -> str:
    p = _parent(scene, e)
    return p.category if p is not None else "Floor"


def _in_open_place(scene: sp.SceneSpec, e: sp.EntitySpec) -> bool:
    p = _parent(scene, e)
    return p is not None and not p.cat.openable


def reachable_when_open(scene: sp.SceneSpec, e: sp.EntitySpec) -> bool:
    """Whether an object can be seen and taken once its receptacle is open: not on a drawer
    tray's rear part, which stays under the carcass top when the drawer slides out."""
    p = _parent(scene, e)
    if p is None or p.index not in topo.DRAWER_SLOTS:
        return True
    spot_y = float(sp.local_spots(p)[e.spot][1])
    depth = p.size[1]
    return spot_y - e.size[1] / 2 > depth / 2 - topo.DRAWER_OPEN_FRACTION * depth - 0.02


_SEEN_CACHE: dict[tuple, bool] = {}
HALF_HFOV_DEG = 30.0  # the env camera's (square image, 60 degree field of view)


def _segments_hit_boxes(p: np.ndarray, q: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """(P, B): whether the open segment p[k] -> q[k] crosses box [lo[b], hi[b]]."""
    v = (q - p)[:, None, :]
    v = np.where(np.abs(v) < 1e-9, 1e-9, v)
    t0 = (lo[None] - p[:, None]) / v
    t1 = (hi[None] - p[:, None]) / v
    tmin = np.minimum(t0, t1).max(-1)
    tmax = np.maximum(t0, t1).min(-1)
    return (tmax >= tmin) & (tmax > 1e-3) & (tmin < 1.0 - 1e-3)


def seen_when_open(scene: sp.SceneSpec, e: sp.EntitySpec) -> bool:
    """Whether an object inside a closed receptacle can be seen and taken once that is open:
    from some free grid cell's camera within reach (1.5 m) of the object, a sight line to a
    point of its top face within the camera's horizontal field of view at one of the four
    headings misses the receptacle's own panels (carcass, open door, drawer front). A low
    object at the back of a cabinet, under the top panel, is out of sight from where it is in
    reach. Objects in the open, or in a movable receptacle, pass."""
    p = _parent(scene, e)
    if p is None or not p.cat.openable or p.index >= OBJ0:
        return True
    key = (scene.name, scene.seed, e.index, e.parent, e.spot)
    if key in _SEEN_CACHE:
        return _SEEN_CACHE[key]
    from lacma_mjx.scenes import navgrid

    w, d, h = p.size
    boxes = [(b.pos, b.half) for b in topo.carcass_parts(p.size)]
    shift = np.zeros(3)
    if p.index in topo.DRAWER_SLOTS:  # the drawer slides out with what is on it
        shift[1] = topo.DRAWER_OPEN_FRACTION * d
        front, _ = topo.drawer_parts(p.size)
        boxes.append((tuple(np.asarray(front.pos) + shift), front.half))
    else:  # the open door stands out in front of the left side
        boxes.append(((-w / 2 - topo.PANEL / 2, d / 2 + w / 2, h / 2),
                      (topo.PANEL / 2, w / 2, h / 2)))
    lo_b = np.array([np.subtract(c, hv) for c, hv in boxes])
    hi_b = np.array([np.add(c, hv) for c, hv in boxes])
    # the object in the receptacle's frame (objects keep their receptacle's yaw or a quarter turn)
    rot = sp.rot_z(p.yaw_deg)
    centre = np.concatenate([rot.T @ (np.asarray(e.pos[:2]) - np.asarray(p.pos[:2])),
                             [e.pos[2] - p.pos[2]]]) + shift
    ex, ey, ez = (np.asarray(e.size) if round(e.yaw_deg - p.yaw_deg) % 180 == 0
                  else np.asarray(e.size)[[1, 0, 2]]) / 2
    olo, ohi = centre - [ex, ey, ez], centre + [ex, ey, ez]
    top = np.array([[centre[0] + fx * ex, centre[1] + fy * ey, centre[2] + ez]
                    for fx, fy in ((0, 0), (-0.8, -0.8), (0.8, -0.8), (-0.8, 0.8), (0.8, 0.8))])
    comp = navgrid.largest_component(navgrid.free_cells(scene.width, scene.depth,
                                                        sp.floor_rects(scene)))
    cams = navgrid.component_cameras(comp, scene.width, scene.depth)
    local = np.concatenate([(cams[:, :2] - np.asarray(p.pos[:2])) @ rot,
                            cams[:, 2:] - p.pos[2]], -1)
    near = navgrid.aabb_distance(local, olo, ohi) <= navgrid.REACH - 0.005
    ok = False
    for c, cw in zip(local[near], cams[near]):
        tw = np.concatenate([(top[:, :2] @ rot.T) + np.asarray(p.pos[:2]), top[:, 2:]], -1)
        dx, dy = tw[:, 0] - cw[0], tw[:, 1] - cw[1]
        yaw = np.degrees(np.arctan2(dy, dx))
        off = np.abs((yaw + 45.0) % 90.0 - 45.0)  # to the nearest of the four headings
        clear = ~_segments_hit_boxes(np.repeat(c[None], len(top), 0), top, lo_b, hi_b).any(-1)
        if np.any(clear & (off <= HALF_HFOV_DEG - 1.0)):
            ok = True
            break
    _SEEN_CACHE[key] = ok
    return ok


PUT_CLEARANCE = 1e-3  # as the env's (``lacma_mjx.sim.env.PUT_CLEARANCE``)


def room_for(scene: sp.SceneSpec, r: sp.EntitySpec, loads, ignore: tuple[int, ...] = (),
             spot_ok: dict[int, np.ndarray] | None = None) -> bool:
    """Whether the env's Put (``HouseEnv.put_spot``) finds room on receptacle ``r`` for each of
    ``loads``, put one after the other onto ``r`` as it is at the start (objects in ``ignore``
    leave it first). A load is a sequence of sizes: the object put, then what it carries (the
    contents of a dish, resting on the dish's centre). Each Put takes the first usable spot
    that no object takes and where the load's boxes overlap none of those already on ``r``
    (or in a dish on ``r``) by ``PUT_CLEARANCE`` or more; sizes are in ``r``'s frame, as
    objects resting on ``r`` turn with it. ``spot_ok``: a per-scene memo of ``spot_valid``
    (entity index -> mask), filled on use; the callers resolving many tasks of one scene share
    one (the mask is most of the cost)."""
    ok = spot_ok.get(r.index) if spot_ok is not None else None
    if ok is None:
        ok = sp.spot_valid(scene, r)
        if spot_ok is not None:
            spot_ok[r.index] = ok
    spots = sp.local_spots(r).astype(np.float64)

    def boxes(spot: int, sizes) -> list[tuple[np.ndarray, np.ndarray]]:
        """(centre, half) in r's frame of an object of sizes[0] on ``spot`` and of what it
        carries (sizes[1:])."""
        base = spots[spot]
        h0 = float(sizes[0][2])
        out = [(np.array([base[0], base[1], base[2] + h0 / 2]), np.asarray(sizes[0]) / 2)]
        for c in sizes[1:]:
            out.append((np.array([base[0], base[1], base[2] + h0 / 2 + float(c[2]) / 2]),
                        np.asarray(c) / 2))
        return out

    taken, there = set(), []
    for o in scene.entities.values():
        if o.index >= OBJ0 and o.parent == r.index and o.index not in ignore:
            taken.add(o.spot)
            inside = [c.size for c in scene.entities.values()
                      if c.index >= OBJ0 and c.parent == o.index and c.index not in ignore]
            there += boxes(o.spot, [o.size, *inside])
    for load in loads:
        for k in range(len(ok)):
            if not ok[k] or k in taken:
                continue
            new = boxes(k, load)
            if not any(np.all(np.abs(c - c2) < h + h2 - PUT_CLEARANCE)
                       for c, h in new for c2, h2 in there):
                taken.add(k)
                there += new
                break
        else:
            return False
    return True


def fits(r: sp.EntitySpec, obj_size, obj_category: str) -> bool:
    """Whether an object of ``obj_size`` may be put in/on ``r`` (the env's rule)."""
    size = np.asarray(obj_size)
    if r.index >= OBJ0:  # a movable receptacle
        return (obj_category not in catalog.MOVABLE_RECEPTACLES
                and float(size[:2].max()) <= 1.25 * float(max(r.size[:2])))
    if r.category in catalog.INTERIOR_RECEPTACLES:
        _, _, hx, hy, _ = sp.surface_rect(r)
        return float(size[2]) <= sp.interior_height(r) and float(size[:2].max()) <= 2 * min(hx, hy)
    return True


def _holders(scene, name: str, objs: list[sp.EntitySpec], ignore=(), spot_ok=None,
             carried=()) -> list[sp.EntitySpec]:
    """Receptacles of class ``name`` that take ``objs`` put one after the other (the first
    carrying objects of sizes ``carried``)."""
    loads = [[o.size] for o in objs]
    loads[0] += list(carried)
    return [r for r in _ents(scene, name)
            if r.index < OBJ0 and all(fits(r, o.size, o.category) for o in objs)
            and room_for(scene, r, loads, ignore, spot_ok)]


def resolve_task(scene: sp.SceneSpec, task: TaskSpec,
                 spot_ok: dict[int, np.ndarray] | None = None) -> TaskSpec:
    """The task with the instances the expert uses; ``InfeasibleTask`` says why it can't be.
    ``spot_ok``: see ``room_for`` (one dict per scene when resolving many tasks)."""
    tt = task.task_type
    if scene.room_type not in catalog.TASK_ROOMS[tt]:
        raise InfeasibleTask(f"{tt} is not posed in {scene.room_type} scenes (ALFRED's rooms: "
                             f"{', '.join(catalog.TASK_ROOMS[tt])})")
    cat = catalog.category(task.object)
    if not cat.pickupable:
        raise InfeasibleTask(f"{task.object} is not pickupable")
    if task.sliced and (tt not in SLICEABLE_TASKS or not cat.sliceable):
        raise InfeasibleTask(f"sliced {task.object} is not posed for {tt}"
                             + ("" if cat.sliceable else f": {task.object} is not sliceable"))
    needs_parent = tt != "look_at_obj_in_light"
    if needs_parent != (task.parent is not None):
        raise InfeasibleTask(f"{tt} {'needs' if needs_parent else 'takes no'} parent receptacle")
    if (tt == "look_at_obj_in_light") != (task.toggle is not None):
        raise InfeasibleTask("look_at_obj_in_light needs a toggle target, other tasks none")
    if (tt == "pick_and_place_with_movable_recep") != (task.mrecep is not None):
        raise InfeasibleTask("only pick_and_place_with_movable_recep takes a movable receptacle")
    if task.parent is not None:
        pcat = catalog.category(task.parent)
        if not pcat.receptacle or pcat.kind == catalog.KIND_OBJECT:
            raise InfeasibleTask(f"{task.parent} is not a furniture receptacle")
    objects = _ents(scene, task.object)
    if not objects:
        raise InfeasibleTask(f"no {task.object} in {scene.name}")
    holder_name = task.mrecep or task.parent
    if holder_name is not None and not accepts(holder_name, cat) and tt != (
            "pick_and_place_with_movable_recep"):
        raise InfeasibleTask(f"{task.object} does not go in/on {holder_name}")
    if task.parent is not None and any(_parent_name(scene, o) == task.parent for o in objects):
        raise InfeasibleTask(f"a {task.object} already starts in/on a {task.parent}")

    def pick_objects(k: int) -> list[sp.EntitySpec]:
        ok = [o for o in objects if _in_open_place(scene, o) or (
            k == 1 and not task.sliced and reachable_when_open(scene, o)
            and seen_when_open(scene, o))]
        if len(ok) < k:
            hidden = [o for o in objects if not seen_when_open(scene, o)]
            if k == 1 and not task.sliced and hidden:
                raise InfeasibleTask(f"no {task.object} in sight and reach once its receptacle "
                                     f"is open ({_parent_name(scene, hidden[0])})")
            raise InfeasibleTask(f"fewer than {k} {task.object} on open surfaces")
        return ok[:k]

    fields: dict = {}
    if tt == "pick_two_obj_and_place":
        if task.sliced:
            raise InfeasibleTask("sliced two-object tasks are not posed (no slices are spawned)")
        objs = pick_objects(2)
        rs = _holders(scene, task.parent, objs, spot_ok=spot_ok)
        if not rs:
            raise InfeasibleTask(f"no {task.parent} can take two {task.object}")
        fields.update(objects=tuple(o.index for o in objs), parent_entity=rs[0].index)
    elif tt == "look_at_obj_in_light":
        if task.toggle not in LAMPS:
            raise InfeasibleTask(f"toggle target must be one of {LAMPS}, got {task.toggle!r}")
        lamps = _ents(scene, task.toggle)
        if not lamps:
            raise InfeasibleTask(f"no {task.toggle} in {scene.name}")
        obj = pick_objects(1)[0]
        fields.update(objects=(obj.index,), toggle_entity=lamps[0].index)
    elif tt == "pick_and_place_with_movable_recep":
        if task.mrecep not in catalog.MOVABLE_RECEPTACLES:
            raise InfeasibleTask(f"{task.mrecep} is not a movable receptacle")
        if task.object in catalog.MOVABLE_RECEPTACLES:
            raise InfeasibleTask(f"{task.object} is itself a movable receptacle")
        ms = [m for m in _ents(scene, task.mrecep) if _in_open_place(scene, m)
              and _parent_name(scene, m) != task.parent
              and not any(o.parent == m.index for o in scene.entities.values())]
        if not ms:
            raise InfeasibleTask(f"no empty {task.mrecep} on an open surface away from the "
                                 f"{task.parent}")
        obj = pick_objects(1)[0]
        ms = [m for m in ms if fits(m, obj.size, obj.category)]
        if not ms:
            raise InfeasibleTask(f"{task.object} does not fit in a {task.mrecep}")
        if not accepts(task.parent, catalog.category(task.mrecep)):
            raise InfeasibleTask(f"{task.mrecep} does not go in/on {task.parent}")
        rs = _holders(scene, task.parent, [ms[0]], spot_ok=spot_ok, carried=[obj.size])
        if not rs:
            raise InfeasibleTask(f"no {task.parent} can take the {task.mrecep}")
        fields.update(objects=(obj.index,), mrecep_entity=ms[0].index, parent_entity=rs[0].index)
    else:
        obj = pick_objects(1)[0]
        if tt in APPLIANCE:
            app_name = APPLIANCE[tt]
            if task.parent == app_name:
                raise InfeasibleTask(f"{tt} into the {app_name} itself is trivial")
            if app_name == "Microwave" and task.parent == "Fridge":
                raise InfeasibleTask("the fridge would cool the heated object again")
            flag = {"SinkBasin": cat.cleanable, "Microwave": cat.heatable,
                    "Fridge": cat.coolable}[app_name]
            if not flag:
                raise InfeasibleTask(f"{task.object} cannot be {tt.split('_')[1]}ed")
            apps = _holders(scene, app_name, [obj], spot_ok=spot_ok)
            if app_name == "SinkBasin":
                apps = [a for a in apps if _faucet(scene, a) is not None]
            if not apps:
                raise InfeasibleTask(f"no {app_name} that can take the {task.object}")
            if app_name == "Fridge" and any(_parent_name(scene, o) == "Fridge" for o in objects):
                raise InfeasibleTask(f"a {task.object} starts in the fridge (already cold)")
            fields.update(appliance_entity=apps[0].index)
        rs = _holders(scene, task.parent, [obj], spot_ok=spot_ok)
        if not rs:
            raise InfeasibleTask(f"no {task.parent} can take the {task.object}")
        fields.update(objects=(obj.index,), parent_entity=rs[0].index)
    if task.sliced:
        obj = scene.entities[fields["objects"][0]]
        knives = [k for name in sorted(catalog.SLICING_TOOLS) for k in _ents(scene, name)
                  if reachable_when_open(scene, k) and seen_when_open(scene, k)]
        if not knives:
            raise InfeasibleTask(f"no knife in {scene.name} to slice the {task.object}")
        drop = _parent(scene, obj)
        knife = knives[0]
        if drop is None or drop.cat.openable or not fits(drop, knife.size, knife.category) or (
                not room_for(scene, drop, [[knife.size]], (knife.index,), spot_ok)):
            raise InfeasibleTask(f"no room for the knife beside the {task.object}")
        fields.update(knife_entity=knife.index, knife_drop_entity=drop.index)
    return dataclasses.replace(task, scene=scene.name, **fields)


def _faucet(scene: sp.SceneSpec, basin: sp.EntitySpec) -> sp.EntitySpec | None:
    for e in _ents(scene, "Faucet"):
        if e.parent == basin.index:
            return e
    return None


def faucet_of(scene: sp.SceneSpec, basin_index: int) -> int:
    """The faucet entity standing on a sink basin (-1 if none)."""
    f = _faucet(scene, scene.entities[basin_index])
    return f.index if f is not None else NO_ENTITY


def _class_combos(scene: sp.SceneSpec, tt: str) -> list[TaskSpec]:
    names = sorted({e.category for e in scene.entities.values()})
    pick = [n for n in names if catalog.category(n).pickupable]
    recs = [n for n in names if catalog.category(n).receptacle
            and catalog.category(n).kind != catalog.KIND_OBJECT]
    out = []
    sliced_opts = (False, True) if tt in SLICEABLE_TASKS else (False,)
    if tt == "look_at_obj_in_light":
        for o, lamp in itertools.product(pick, [n for n in names if n in LAMPS]):
            out.append(TaskSpec(tt, scene.name, o, toggle=lamp))
    elif tt == "pick_and_place_with_movable_recep":
        movs = [n for n in pick if n in catalog.MOVABLE_RECEPTACLES]
        for o, m, r, s in itertools.product(pick, movs, recs, sliced_opts):
            out.append(TaskSpec(tt, scene.name, o, parent=r, mrecep=m, sliced=s))
    else:
        for o, r, s in itertools.product(pick, recs, sliced_opts):
            out.append(TaskSpec(tt, scene.name, o, parent=r, sliced=s))
    return out


def _types(scene: sp.SceneSpec, task_type: str | None) -> list[str]:
    return [task_type] if task_type else [t for t in catalog.TASK_TYPES
                                          if scene.room_type in catalog.TASK_ROOMS[t]]


def feasible_tasks(scene: sp.SceneSpec, task_type: str | None = None,
                   spot_ok: dict[int, np.ndarray] | None = None) -> list[TaskSpec]:
    """Every feasible class combination of the scene (one resolved spec each); ``spot_ok``:
    see ``room_for``."""
    out, spot_ok = [], {} if spot_ok is None else spot_ok
    for tt in _types(scene, task_type):
        for t in _class_combos(scene, tt):
            try:
                out.append(resolve_task(scene, t, spot_ok))
            except InfeasibleTask:
                pass
    return out


def feasible_by_type(scene: sp.SceneSpec) -> dict[str, list[TaskSpec]]:
    """``feasible_tasks`` of every task type of the room, computed once (it resolves every
    class combination, about 50 ms per scene on the dev CPU: callers sampling many tasks keep
    it)."""
    spot_ok: dict[int, np.ndarray] = {}
    return {tt: feasible_tasks(scene, tt, spot_ok) for tt in _types(scene, None)}


def sample_task(scene: sp.SceneSpec, rng: np.random.Generator,
                task_type: str | None = None, sliced_prob: float = 0.25,
                feasible: dict[str, list[TaskSpec]] | None = None) -> TaskSpec:
    """A feasible task: task type uniform over the room's types (or ``task_type``), then a
    uniform class combination; sliced variants with probability ``sliced_prob`` when possible
    (ALFRED: about 14% of trajectories are sliced tasks). ``feasible``: the scene's
    ``feasible_by_type``, if the caller keeps it."""
    types = _types(scene, task_type)
    order = list(rng.permutation(len(types)))
    for k in order:
        cands = feasible[types[k]] if feasible is not None else feasible_tasks(scene, types[k])
        if not cands:
            continue
        sliced = [t for t in cands if t.sliced]
        plain = [t for t in cands if not t.sliced]
        pool = sliced if sliced and (not plain or rng.random() < sliced_prob) else plain
        return pool[int(rng.integers(len(pool)))]
    raise InfeasibleTask(f"no feasible task of type(s) {types} in {scene.name}")
