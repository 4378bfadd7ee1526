"""Loads scene MJCF files, checks them, and stacks them into one batched mjx.Model.

MJX keeps many model fields as static numpy arrays (geom types, contact bits, the body tree)
that one compiled program bakes in, and the rest as jax arrays. Scenes of the shared slot
topology agree on the static fields, so one scene's model serves as the base and only the jax
fields that differ between scenes are stacked along a leading scene axis. ``model_for(i)``
gathers one scene's model from the stack; under ``jax.vmap`` over envs it gathers per env, so
thousands of different houses step in one program.
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import pathlib
import re
from typing import Sequence

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from flax import struct
from mujoco import mjx

from lacma_mjx.scenes import catalog, navgrid
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo

# Static model fields allowed to differ between scenes because MJX's computation never reads
# them: height-field bounds (no scene has height fields), the compiler's "same frame" flags
# (MJX 3.17 does not use them), name addresses and keyframes.
_STATIC_FIELDS_ALLOWED_TO_DIFFER = frozenset(
    {"geom_rbound_hfield", "body_sameframe", "geom_sameframe", "site_sameframe"})
_STATIC_PREFIXES_ALLOWED_TO_DIFFER = ("name_", "key_", "names", "paths")
_OBJECT_ENTRY = re.compile(r"^(\w+) on=(world|ent\d\d) spot=(\d+)$")
RENDER_PLANE, RENDER_BOX, RENDER_ELLIPSOID = 0, 1, 2  # ray-caster kind codes


class SceneError(ValueError):
    """A scene file is malformed or inconsistent; the message names the file and field."""


def _err(path, msg: str) -> SceneError:
    return SceneError(f"{path}: {msg}")


def _texts(model: mujoco.MjModel) -> dict[str, str]:
    out = {}
    raw = model.text_data.tobytes() if hasattr(model.text_data, "tobytes") else bytes(model.text_data)
    for i in range(model.ntext):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_TEXT, i)
        a = int(model.text_adr[i])
        out[name] = raw[a: a + int(model.text_size[i])].split(b"\0")[0].decode()
    return out


def compile_scene(path: str | os.PathLike) -> mujoco.MjModel:
    """Compiles a scene file with MuJoCo, naming the file in any error."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise _err(path, "scene file does not exist")
    try:
        return mujoco.MjModel.from_xml_path(str(path))
    except ValueError as e:  # MuJoCo's compiler errors
        raise _err(path, f"MuJoCo could not compile the scene: {e}") from None


_POS_TOL = 2e-3  # positions are written with 4 decimals


def _fmt(xs) -> str:
    return "(" + ", ".join(f"{float(x):.3f}" for x in xs) + ")"


def spec_from_model(model: mujoco.MjModel, path: str | os.PathLike = "<model>") -> sp.SceneSpec:
    """Reads the scene description back out of a compiled scene, checking it.

    Besides the format (every ``lacma.*`` field present and well formed, categories known and in
    a slot of their kind), it checks that the scene is consistent: used slots stand in the
    room and unused ones are parked below it, an object shows the geom of its category's
    shape, and an object's start (``on=entNN spot=K``) names a receptacle where its category
    may start, a usable spot that no other object takes, and matches the object's position.

    Raises:
      SceneError: naming ``path`` and the offending field.
    """
    texts = _texts(model)
    for key in ("lacma.room_type", "lacma.size", "lacma.seed"):
        if key not in texts:
            raise _err(path, f"missing <custom><text name=\"{key}\"> (not a lacma_mjx scene?)")
    room = texts["lacma.room_type"]
    if room not in catalog.ROOM_TYPES:
        raise _err(path, f"lacma.room_type: unknown room type {room!r}; expected one of "
                         f"{', '.join(catalog.ROOM_TYPES)}")
    try:
        width, depth = (float(v) for v in texts["lacma.size"].split())
    except ValueError:
        raise _err(path, f"lacma.size: expected 'width depth' in metres, got "
                         f"{texts['lacma.size']!r}") from None
    if not (width > 0 and depth > 0):
        raise _err(path, f"lacma.size: room extents must be positive, got {texts['lacma.size']!r}")
    try:
        seed = int(texts["lacma.seed"])
    except ValueError:
        raise _err(path, f"lacma.seed: expected an integer, got {texts['lacma.seed']!r}") from None
    names = {model.body(i).name for i in range(model.nbody)}
    for i in range(topo.N_ENTITIES):
        if topo.entity_name(i) not in names:
            raise _err(path, f"missing body {topo.entity_name(i)}: not the lacma_mjx slot topology")
    scene = sp.SceneSpec(pathlib.Path(path).stem, room, seed, width, depth, {})
    entries = {}
    for key, value in texts.items():
        m = re.fullmatch(r"lacma\.ent(\d\d)", key)
        if m:
            entries[int(m.group(1))] = value
        elif key not in ("lacma.room_type", "lacma.size", "lacma.seed"):
            raise _err(path, f"unknown custom text field {key!r}")
    for i, value in sorted(entries.items()):
        if i >= topo.N_ENTITIES:
            raise _err(path, f"lacma.ent{i:02d}: entity index out of range "
                             f"0..{topo.N_ENTITIES - 1}")
        field = f"lacma.{topo.entity_name(i)}"
        parent, spot = sp.PARENT_WORLD, 0
        if i in topo.OBJECT_SLOTS:
            m = _OBJECT_ENTRY.match(value)
            if not m:
                raise _err(path, f"{field}: expected 'Category on=entNN|world spot=K', got {value!r}")
            cat_name, on, spot = m.group(1), m.group(2), int(m.group(3))
            parent = sp.PARENT_WORLD if on == "world" else int(on[3:])
        else:
            cat_name = value
        try:
            cat = catalog.category(cat_name)
        except KeyError as e:
            raise _err(path, f"{field}: {e.args[0]}") from None
        if cat.kind != topo.slot_kind(i):
            raise _err(path, f"{field}: category {cat_name} needs a {cat.kind} slot, but "
                             f"{topo.entity_name(i)} is a {topo.slot_kind(i)} slot")
        body = model.body(topo.entity_name(i))
        if i in topo.OBJECT_SLOTS:
            shape = "ell" if cat.shape == "round" else "box"
            other = "box" if shape == "ell" else "ell"
            g = model.geom(f"{topo.entity_name(i)}_{shape}")
            if np.any(np.abs(g.pos) > 1e-6) or model.geom(
                    f"{topo.entity_name(i)}_{other}").pos[2] > topo.HIDDEN_Z / 2:
                raise _err(path, f"{field}: {cat_name} is {cat.shape}, so geom "
                                 f"{topo.entity_name(i)}_{shape} must be shown at the body "
                                 f"origin and {topo.entity_name(i)}_{other} parked at z="
                                 f"{topo.HIDDEN_Z:g}")
            size = tuple(float(2 * s) for s in g.size)
            rgb = tuple(float(c) for c in g.rgba[:3])
            pos = tuple(float(v) for v in body.pos)
        else:
            g = model.geom(f"{topo.entity_name(i)}_col")
            size = tuple(float(2 * s) for s in g.size)
            rgb = tuple(float(c) for c in model.geom(
                f"{topo.entity_name(i)}_{'v0' if i in topo.FURNITURE_SLOTS else 'back'}").rgba[:3])
            pos = tuple(float(v) for v in body.pos)
        if pos[2] < topo.HIDDEN_Z / 2:
            raise _err(path, f"{field}: declares a {cat_name}, but body {topo.entity_name(i)} "
                             f"is parked below the floor at z={pos[2]:g}")
        q = body.quat
        yaw = math.degrees(2 * math.atan2(q[3], q[0]))
        if abs(yaw - 90.0 * round(yaw / 90.0)) < 0.01:
            # the file's 4-decimal radians of a quarter turn; snap so that footprints (and so
            # the navigation grid) come out exactly as the generator had them
            yaw = 90.0 * round(yaw / 90.0)
        scene.entities[i] = sp.EntitySpec(i, cat_name, pos, round(yaw, 6), size, rgb, parent, spot)
    for i in range(topo.N_ENTITIES):
        z = float(model.body(topo.entity_name(i)).pos[2])
        if i not in scene.entities and z > topo.HIDDEN_Z / 2:
            raise _err(path, f"body {topo.entity_name(i)} stands in the room (z={z:g}) but has no "
                             f"lacma.{topo.entity_name(i)} entry naming its category; park unused "
                             f"slots at z={topo.HIDDEN_Z:g}")
    for i, e in scene.entities.items():
        if i in topo.OBJECT_SLOTS:
            continue
        x0, y0, x1, y1 = sp.footprint(e)
        if x0 < -_POS_TOL or y0 < -_POS_TOL or x1 > width + _POS_TOL or y1 > depth + _POS_TOL:
            raise _err(path, f"lacma.{topo.entity_name(i)}: the {e.category}'s footprint "
                             f"{_fmt((x0, y0, x1, y1))} is not inside the {width:g} x "
                             f"{depth:g} m room")
    taken: dict[tuple[int, int], int] = {}
    usable: dict[int, np.ndarray] = {}
    for i, e in scene.entities.items():
        if i not in topo.OBJECT_SLOTS:
            continue
        _check_object_start(path, scene, e, taken, usable)
    if not model.nkey:
        raise _err(path, "missing <keyframe><key name=\"start\">: the agent's start pose")
    x, y, yaw = (float(v) for v in model.key_qpos[0][:3])
    if not (0 < x < width and 0 < y < depth):
        raise _err(path, f"keyframe start: agent start ({x:g}, {y:g}) is outside the "
                         f"{width:g} x {depth:g} m room")
    scene.start = (x, y, math.degrees(yaw))
    return scene


def _check_object_start(path, scene: sp.SceneSpec, e: sp.EntitySpec,
                        taken: dict[tuple[int, int], int], usable: dict[int, np.ndarray]) -> None:
    """Checks where object ``e`` starts (see ``spec_from_model``); ``taken`` and ``usable``
    carry the spots taken so far and each receptacle's usable spots between calls."""
    field = f"lacma.{topo.entity_name(e.index)}"
    cat = e.cat
    if e.parent == sp.PARENT_WORLD:
        if "Floor" not in cat.spawn_on:
            raise _err(path, f"{field}: {e.category} starts on=world (the floor), but it may only "
                             f"start on {', '.join(cat.spawn_on)}")
        x0, y0, x1, y1 = sp.object_footprint(e)
        bottom = e.pos[2] - e.size[2] / 2
        if (x0 < -_POS_TOL or y0 < -_POS_TOL or x1 > scene.width + _POS_TOL
                or y1 > scene.depth + _POS_TOL or abs(bottom) > _POS_TOL):
            raise _err(path, f"{field}: {e.category} on the floor must stand on it (bottom z=0) "
                             f"inside the room; its centre is at {_fmt(e.pos)}")
        return
    on = topo.entity_name(e.parent)
    if not 0 <= e.parent < topo.N_ENTITIES:
        raise _err(path, f"{field}: on={on}: entity index out of range 0..{topo.N_ENTITIES - 1}")
    p = scene.entities.get(e.parent)
    if p is None:
        raise _err(path, f"{field}: starts on {on}, an empty slot")
    if not p.cat.receptacle or e.parent in topo.OBJECT_SLOTS:
        raise _err(path, f"{field}: starts on {on} ({p.category}), which is not a furniture "
                         "receptacle")
    if p.category not in cat.spawn_on:
        raise _err(path, f"{field}: {e.category} may not start on {on} ({p.category}); it may "
                         f"start on {', '.join(cat.spawn_on)}")
    if not 0 <= e.spot < topo.N_SPOTS:
        raise _err(path, f"{field}: spot {e.spot} out of range 0..{topo.N_SPOTS - 1}")
    if e.parent not in usable:
        usable[e.parent] = sp.spot_valid(scene, p)
    if not usable[e.parent][e.spot]:
        raise _err(path, f"{field}: spot {e.spot} of {on} ({p.category}) is not usable (covered "
                         "by furniture standing on it or in its door's sweep)")
    if (e.parent, e.spot) in taken:
        raise _err(path, f"{field}: spot {e.spot} of {on} ({p.category}) is already taken by "
                         f"{topo.entity_name(taken[e.parent, e.spot])}")
    taken[e.parent, e.spot] = e.index
    want = sp.spot_world(p, sp.local_spots(p)[e.spot]) + np.array([0.0, 0.0, e.size[2] / 2])
    if np.max(np.abs(np.array(e.pos) - want)) > _POS_TOL:
        raise _err(path, f"{field}: {e.category} at {_fmt(e.pos)} does not rest on spot {e.spot} "
                         f"of {on} ({p.category}), whose object centre is {_fmt(want)}")


@dataclasses.dataclass
class LoadedScene:
    """One compiled, checked scene."""

    path: pathlib.Path
    model: mujoco.MjModel
    spec: sp.SceneSpec

    @property
    def name(self) -> str:
        return self.path.stem


def load_scene(path: str | os.PathLike) -> LoadedScene:
    """Compiles and checks one scene file."""
    path = pathlib.Path(path)
    model = compile_scene(path)
    return LoadedScene(path, model, spec_from_model(model, path))


def load_splits(scene_dir: str | os.PathLike) -> dict[str, list[str]]:
    """Reads ``splits.json`` and checks that every named scene exists and splits are disjoint."""
    scene_dir = pathlib.Path(scene_dir)
    path = scene_dir / "splits.json"
    try:
        raw = json.loads(path.read_text())
    except FileNotFoundError:
        raise SceneError(f"{path}: split file does not exist") from None
    except json.JSONDecodeError as e:
        raise SceneError(f"{path}: not valid JSON ({e})") from None
    if not isinstance(raw, dict):
        raise SceneError(f"{path}: expected a JSON object mapping split names to scene lists, "
                         f"got a {type(raw).__name__}")
    splits = {k: v for k, v in raw.items() if not k.startswith("_")}
    seen: dict[str, str] = {}
    for split, names in splits.items():
        if not isinstance(names, list):
            raise SceneError(f"{path}: split {split!r} must be a list of scene names")
        for n in names:
            if not isinstance(n, str) or not n or "/" in n or "\\" in n:
                raise SceneError(f"{path}: split {split!r} has {n!r}, which is not a scene name")
            if not (scene_dir / f"{n}.xml").is_file():
                raise SceneError(f"{path}: split {split!r} names scene {n!r}, but "
                                 f"{scene_dir / (n + '.xml')} does not exist")
            if n in seen:
                where = (f"listed twice in {split!r}" if seen[n] == split
                         else f"in both {seen[n]!r} and {split!r}")
                raise SceneError(f"{path}: scene {n!r} is {where}")
            seen[n] = split
    return splits


def scene_paths(scene_dir: str | os.PathLike, split: str | None = None) -> list[pathlib.Path]:
    """Scene files of a split (or all scenes, sorted by name)."""
    scene_dir = pathlib.Path(scene_dir)
    if split is None:
        return sorted(scene_dir.glob("*.xml"))
    splits = load_splits(scene_dir)
    if split not in splits:
        raise SceneError(f"{scene_dir / 'splits.json'}: no split {split!r}; has {sorted(splits)}")
    return [scene_dir / f"{n}.xml" for n in splits[split]]


@struct.dataclass
class SceneTables:
    """Per-scene entity tables, each with a leading scene axis (jnp arrays).

    ent_class: (S, E) class ids (0: empty slot). ent_pos / ent_yaw: local frame origin (furniture,
    articulated) or starting centre (objects). ent_size: full extents. ent_lo / ent_hi: world
    bounds of furniture and carcasses. spots: (S, E, N_SPOTS, 3) local spots; spot_ok: usable.
    surface_half: (S, E, 2) half-extents of the surface or interior floor objects rest on;
    free_height: (S, E) height free above it (what fits inside a fridge, drawer, ...).
    obj_parent0 / obj_spot0: where each object starts (-1: the floor / not an object).
    start_xy: (S, C, 2) free cells of the reachable floor, padded; n_start: (S,) how many.
    """

    ent_class: jax.Array
    ent_pos: jax.Array
    ent_yaw: jax.Array
    ent_size: jax.Array
    ent_lo: jax.Array
    ent_hi: jax.Array
    spots: jax.Array
    spot_ok: jax.Array
    surface_half: jax.Array
    free_height: jax.Array
    obj_parent0: jax.Array
    obj_spot0: jax.Array
    room_size: jax.Array
    start_xy: jax.Array
    n_start: jax.Array

    def take(self, i: jax.Array) -> "SceneTables":
        """The tables of scene ``i`` (batched under vmap)."""
        return jax.tree_util.tree_map(lambda x: x[i], self)


def _tables(scenes: Sequence[LoadedScene]) -> SceneTables:
    S, E = len(scenes), topo.N_ENTITIES
    cls = np.zeros((S, E), np.int32)
    pos = np.zeros((S, E, 3), np.float32)
    pos[:, :, 2] = topo.HIDDEN_Z
    yaw = np.zeros((S, E), np.float32)
    size = np.full((S, E, 3), 0.1, np.float32)
    lo = np.full((S, E, 3), topo.HIDDEN_Z, np.float32)
    hi = np.full((S, E, 3), topo.HIDDEN_Z, np.float32)
    spots = np.zeros((S, E, topo.N_SPOTS, 3), np.float32)
    spot_ok = np.zeros((S, E, topo.N_SPOTS), bool)
    surface_half = np.zeros((S, E, 2), np.float32)
    free_height = np.zeros((S, E), np.float32)
    parent0 = np.full((S, E), -1, np.int32)
    spot0 = np.zeros((S, E), np.int32)
    room = np.zeros((S, 2), np.float32)
    cells = []
    for s, sc in enumerate(scenes):
        scene = sc.spec
        room[s] = (scene.width, scene.depth)
        for i, e in scene.entities.items():
            cls[s, i] = catalog.class_id(e.category)
            pos[s, i] = e.pos
            yaw[s, i] = math.radians(e.yaw_deg)
            size[s, i] = e.size
            if e.cat.receptacle:
                spots[s, i] = sp.local_spots(e)
                spot_ok[s, i] = sp.spot_valid(scene, e)
                surface_half[s, i] = sp.surface_rect(e)[2:4]
                free_height[s, i] = sp.interior_height(e)
            if i in topo.OBJECT_SLOTS:
                parent0[s, i] = e.parent
                spot0[s, i] = e.spot
            lo[s, i], hi[s, i] = sp.entity_aabb(e)
        # start cells: the reachable free floor, around furniture and floor objects (a lamp)
        rects = sp.floor_rects(scene)
        comp = navgrid.largest_component(navgrid.free_cells(scene.width, scene.depth, rects))
        xs, ys = navgrid.grid_axes(scene.width, scene.depth)
        ij = np.argwhere(comp)
        cells.append(np.stack([xs[ij[:, 0]], ys[ij[:, 1]]], -1).astype(np.float32))
    n = np.array([len(c) for c in cells], np.int32)
    start = np.zeros((S, int(n.max()), 2), np.float32)
    for s, c in enumerate(cells):
        start[s, : len(c)] = c
    arrays = dict(ent_class=cls, ent_pos=pos, ent_yaw=yaw, ent_size=size, ent_lo=lo, ent_hi=hi,
                  spots=spots, spot_ok=spot_ok, surface_half=surface_half,
                  free_height=free_height, obj_parent0=parent0, obj_spot0=spot0,
                  room_size=room, start_xy=start, n_start=n)
    return SceneTables(**{k: jnp.asarray(v) for k, v in arrays.items()})


@dataclasses.dataclass(frozen=True)
class GeomLayout:
    """Static per-geom facts shared by all scenes of the topology (numpy).

    render_ids: geoms the egocentric camera draws (visual geoms, not colliders or the agent).
    render_kind: ray-caster kind code of each of those. render_entity: entity index of each
    (-1 for walls, floor, ceiling). object_geoms: (N_OBJECT, 2) box and ellipsoid geom of each
    object slot. mocap_of_entity: mocap index of each object slot.
    """

    render_ids: np.ndarray
    render_kind: np.ndarray
    render_entity: np.ndarray
    mocap_of_object: np.ndarray
    door_qpos: np.ndarray  # (N_ARTICULATED,) qpos address of each door / drawer joint
    agent_geom: int


def geom_layout(model: mujoco.MjModel) -> GeomLayout:
    """Reads the static geom layout off a scene model of the slot topology."""
    from lacma_mjx.scenes.mjcf import COLLIDER_GROUP, AGENT_VISUAL_GROUP

    kinds = {mujoco.mjtGeom.mjGEOM_PLANE: RENDER_PLANE, mujoco.mjtGeom.mjGEOM_BOX: RENDER_BOX,
             mujoco.mjtGeom.mjGEOM_ELLIPSOID: RENDER_ELLIPSOID}
    ids, kind, ent = [], [], []
    for g in range(model.ngeom):
        if model.geom_group[g] in (COLLIDER_GROUP, AGENT_VISUAL_GROUP):
            continue
        name = model.geom(g).name
        ids.append(g)
        kind.append(kinds[int(model.geom_type[g])])
        m = re.match(r"ent(\d\d)_", name)
        ent.append(int(m.group(1)) if m else -1)
    mocap = np.array([model.body_mocapid[model.body(topo.entity_name(i)).id]
                      for i in topo.OBJECT_SLOTS], np.int32)
    door_q = np.array([model.jnt_qposadr[model.joint(f"{topo.entity_name(i)}_joint").id]
                       for i in topo.ARTICULATED_SLOTS], np.int32)
    return GeomLayout(np.array(ids, np.int32), np.array(kind, np.int32), np.array(ent, np.int32),
                      mocap, door_q, model.geom("agent_col").id)


def _static_signature(m: mjx.Model) -> dict[str, np.ndarray]:
    """The static (numpy) fields of an mjx.Model, by dotted name."""
    out = {}

    def walk(obj, prefix):
        for f in dataclasses.fields(obj):
            v = getattr(obj, f.name)
            if dataclasses.is_dataclass(v) and not isinstance(v, type):
                walk(v, f"{prefix}{f.name}.")
            elif isinstance(v, np.ndarray):
                out[prefix + f.name] = v
            elif isinstance(v, (int, float, bool, str, tuple)) or v is None:
                out[prefix + f.name] = v
    walk(m, "")
    return out


_OBJ_OF_PREFIX = {"geom_": mujoco.mjtObj.mjOBJ_GEOM, "body_": mujoco.mjtObj.mjOBJ_BODY,
                  "jnt_": mujoco.mjtObj.mjOBJ_JOINT, "actuator_": mujoco.mjtObj.mjOBJ_ACTUATOR,
                  "cam_": mujoco.mjtObj.mjOBJ_CAMERA, "light_": mujoco.mjtObj.mjOBJ_LIGHT}


def _describe_difference(key: str, ref, val, ref_model: mujoco.MjModel,
                         model: mujoco.MjModel) -> str:
    """Where a static field of a scene differs from the batch's first scene, in words."""
    if not isinstance(ref, np.ndarray) or not isinstance(val, np.ndarray):
        return f"{val} here, {ref} there"
    if ref.shape != val.shape:
        return f"shape {val.shape} here, {ref.shape} there"
    idx = tuple(int(i) for i in np.argwhere(ref != val)[0])
    where = f"at index {idx[0] if len(idx) == 1 else idx}"
    field = key.split(".")[-1]
    for prefix, obj in _OBJ_OF_PREFIX.items():
        if field.startswith(prefix) and idx:
            name = mujoco.mj_id2name(model, obj, idx[0])
            if name:
                where += f" ({prefix.rstrip('_')} {name!r})"
            break
    return f"{where}: {val[idx].tolist()!r} here, {ref[idx].tolist()!r} there"


class SceneBatch:
    """Scenes of one topology as a single batched mjx.Model plus entity tables.

    Args:
      scenes: loaded scenes (at least one).

    Raises:
      SceneError: if a scene's static model fields differ from the first scene's (a different
        topology), naming the scene file and the field.
    """

    def __init__(self, scenes: Sequence[LoadedScene]):
        if not scenes:
            raise SceneError("a SceneBatch needs at least one scene")
        self.scenes = list(scenes)
        self.names = [s.name for s in self.scenes]
        mjx_models = [mjx.put_model(s.model) for s in self.scenes]
        base = mjx_models[0]
        ref_sig = _static_signature(base)
        for sc, m in zip(self.scenes[1:], mjx_models[1:]):
            sig = _static_signature(m)
            for k, v in ref_sig.items():
                field = k.split(".")[-1]
                if (field in _STATIC_FIELDS_ALLOWED_TO_DIFFER
                        or field.startswith(_STATIC_PREFIXES_ALLOWED_TO_DIFFER)):
                    continue
                w = sig.get(k)
                same = (np.array_equal(v, w) if isinstance(v, np.ndarray)
                        else (v == w or (isinstance(v, float) and np.isnan(v) and np.isnan(w))))
                if not same:
                    raise SceneError(
                        f"{sc.path}: model field {k!r} differs from {self.scenes[0].path} "
                        f"({_describe_difference(k, v, w, self.scenes[0].model, sc.model)}): "
                        "scenes of one batch must share the slot topology")
        leaves, self._treedef = jax.tree_util.tree_flatten(base)
        all_leaves = [jax.tree_util.tree_flatten(m)[0] for m in mjx_models]
        for sc, lv in zip(self.scenes, all_leaves):
            if len(lv) != len(leaves) or any(a.shape != b.shape for a, b in zip(lv, leaves)):
                raise SceneError(f"{sc.path}: model arrays have different shapes from "
                                 f"{self.scenes[0].path}")
        self._stacked = []
        self._leaves = []
        for k, leaf in enumerate(leaves):
            vals = [np.asarray(lv[k]) for lv in all_leaves]
            differ = any(not np.array_equal(vals[0], v) for v in vals[1:])
            self._stacked.append(differ)
            self._leaves.append(jnp.stack([jnp.asarray(v) for v in vals]) if differ else leaf)
        self.base_model = base
        self.tables = _tables(self.scenes)
        self.layout = geom_layout(self.scenes[0].model)
        self.key_qpos = jnp.asarray(np.stack([s.model.key_qpos[0] for s in self.scenes]))

    @classmethod
    def from_files(cls, paths: Sequence[str | os.PathLike]) -> "SceneBatch":
        """Loads, checks and stacks scene files."""
        return cls([load_scene(p) for p in paths])

    @property
    def num_scenes(self) -> int:
        return len(self.scenes)

    @property
    def stacked_fields(self) -> int:
        """How many model arrays differ between the scenes (and are stacked)."""
        return sum(self._stacked)

    def model_for(self, scene_idx: jax.Array) -> mjx.Model:
        """The mjx.Model of scene ``scene_idx``; under vmap, a per-env gather."""
        leaves = [x[scene_idx] if st else x for x, st in zip(self._leaves, self._stacked)]
        return jax.tree_util.tree_unflatten(self._treedef, leaves)
