"""SceneSpec -> MJCF text, in the one slot topology of ``topology.py``.

The file is a normal MJCF that MuJoCo's compiler and viewer open. Semantics that MJCF has no
field for (room type, each slot's category, where an object starts) are written as
``<custom><text>`` entries named ``lacma.*``, so the scene file alone is the whole scene.
Collision geometry is separate from visual geometry: colliders are boxes in geom group 3
(hidden in viewers) that collide with the agent sphere only; visual geoms collide with nothing.
"""

from __future__ import annotations

import math

from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo

# Timestep of one physics substep. MoveAhead covers 0.25 m in the env's substeps per action.
TIMESTEP = 0.05
# Doors and drawers: position servos with stiffness DOOR_KP on a joint of armature DOOR_ARMATURE
# carrying DOOR_MASS of panels, damped near-critically (c = 2 sqrt(kp * inertia)); the env snaps
# a door to its new position at Open/Close and the servo holds it there without oscillation.
DOOR_KP = 400.0
DOOR_ARMATURE = 1.0
DOOR_MASS = 1.0  # kg, split over the moving panels (geom masses, not density)


def _door_damping(drawer: bool, width: float) -> float:
    """Critical damping of a door (hinge: panel inertia about its edge) or a drawer (slide)."""
    inertia = DOOR_ARMATURE + (DOOR_MASS if drawer else DOOR_MASS * width**2 / 3)
    return round(2.0 * math.sqrt(DOOR_KP * inertia), 2)
COLLIDER_GROUP = 3
CEILING_GROUP = 1
AGENT_VISUAL_GROUP = 2


def _f(*xs: float) -> str:
    return " ".join(f"{x:.4f}".rstrip("0").rstrip(".") if x != 0 else "0" for x in xs)


def _rgba(rgb, a=1.0) -> str:
    return _f(*rgb, a)


def _box(name: str, b: topo.Box, rgb, extra: str = "") -> str:
    return (f'<geom name="{name}" type="box" pos="{_f(*b.pos)}" size="{_f(*b.half)}" '
            f'rgba="{_rgba(rgb)}"{extra}/>')


def _collider(name: str, size, rgb=(0.9, 0.2, 0.2)) -> str:
    w, d, h = size
    return (f'<geom name="{name}" type="box" pos="{_f(0, 0, h / 2)}" size="{_f(w / 2, d / 2, h / 2)}" '
            f'contype="0" conaffinity="1" group="{COLLIDER_GROUP}" rgba="{_rgba(rgb, 0.3)}"/>')


def _shade(rgb, k: float):
    return tuple(min(max(c * k, 0.0), 1.0) for c in rgb)


_PLACEHOLDER = sp.EntitySpec(-1, "", (0.0, 0.0, topo.HIDDEN_Z), 0.0, (0.3, 0.3, 0.3), (0.5, 0.5, 0.5))


def _furniture(i: int, e: sp.EntitySpec | None) -> list[str]:
    name = topo.entity_name(i)
    used = e is not None
    e = e or _PLACEHOLDER
    v0, v1, _ = topo.furniture_parts(e.category if used else "Shelf", e.size)
    yaw = math.radians(e.yaw_deg)
    return [
        f'<body name="{name}" pos="{_f(*e.pos)}" euler="0 0 {_f(yaw)}">',
        "  " + _box(f"{name}_v0", v0, e.rgb),
        "  " + _box(f"{name}_v1", v1, _shade(e.rgb, 0.8)),
        "  " + _collider(f"{name}_col", e.size),
        "</body>",
    ]


def _articulated(i: int, e: sp.EntitySpec | None, drawer: bool) -> list[str]:
    name = topo.entity_name(i)
    e = e or _PLACEHOLDER
    w, d, h = e.size
    yaw = math.radians(e.yaw_deg)
    panels = topo.carcass_parts(e.size)
    lines = [f'<body name="{name}" pos="{_f(*e.pos)}" euler="0 0 {_f(yaw)}">']
    for part, b in zip(topo.HINGED_PARTS, panels):
        lines.append("  " + _box(f"{name}_{part}", b, e.rgb))
    lines.append("  " + _collider(f"{name}_col", e.size))
    joint = (f'<joint name="{name}_joint" type="{"slide" if drawer else "hinge"}" '
             f'axis="{"0 1 0" if drawer else "0 0 1"}" damping="{_door_damping(drawer, w)}" '
             f'armature="{DOOR_ARMATURE}"/>')
    half_mass = f' mass="{_f(DOOR_MASS / 2)}"'
    full_mass = f' mass="{_f(DOOR_MASS)}"'
    if drawer:
        front, tray = topo.drawer_parts(e.size)
        lines += [f'  <body name="{name}_door" pos="0 0 0">', "    " + joint,
                  "    " + _box(f"{name}_front", front, _shade(e.rgb, 0.85), half_mass),
                  "    " + _box(f"{name}_tray", tray, _shade(e.rgb, 0.7), half_mass), "  </body>"]
    else:
        (door,) = topo.door_parts(e.size)
        lines += [f'  <body name="{name}_door" pos="{_f(-w / 2, d / 2, 0)}">', "    " + joint,
                  "    " + _box(f"{name}_door", door, _shade(e.rgb, 0.85), full_mass), "  </body>"]
    lines.append("</body>")
    return lines


def _object(i: int, e: sp.EntitySpec | None) -> list[str]:
    name = topo.entity_name(i)
    used = e is not None
    e = e or _PLACEHOLDER
    half = tuple(s / 2 for s in e.size)
    round_shape = used and e.cat.shape == "round"
    box_pos = (0.0, 0.0, topo.HIDDEN_Z) if round_shape else (0.0, 0.0, 0.0)
    ell_pos = (0.0, 0.0, 0.0) if round_shape else (0.0, 0.0, topo.HIDDEN_Z)
    pos = e.pos if used else (0.0, 0.0, topo.HIDDEN_Z)
    yaw = math.radians(e.yaw_deg)
    return [
        f'<body name="{name}" mocap="true" pos="{_f(*pos)}" euler="0 0 {_f(yaw)}">',
        f'  <geom name="{name}_box" type="box" pos="{_f(*box_pos)}" size="{_f(*half)}" '
        f'rgba="{_rgba(e.rgb)}"/>',
        f'  <geom name="{name}_ell" type="ellipsoid" pos="{_f(*ell_pos)}" size="{_f(*half)}" '
        f'rgba="{_rgba(e.rgb)}"/>',
        "</body>",
    ]


def scene_to_mjcf(scene: sp.SceneSpec) -> str:
    """Writes a scene as MJCF text (deterministic: same spec, same bytes)."""
    W, D, H, T = scene.width, scene.depth, topo.WALL_HEIGHT, topo.WALL_THICKNESS
    wall = f'contype="0" conaffinity="1" rgba="{_rgba(scene.wall_rgb)}"'
    out = [
        f'<mujoco model="{scene.name}">',
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{TIMESTEP}" iterations="6" ls_iterations="6" integrator="Euler" '
        'cone="pyramidal" jacobian="dense">',
        '    <flag gravity="disable"/>',
        "  </option>",
        "  <visual>",
        '    <global fovy="60" offwidth="640" offheight="480"/>',
        '    <map znear="0.002" zfar="10"/>',
        '    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0 0 0"/>',
        "  </visual>",
        "  <asset>",
        '    <material name="lacma_default" specular="0" shininess="0"/>',
        "  </asset>",
        "  <default>",
        '    <geom contype="0" conaffinity="0" condim="1" material="lacma_default"/>',
        "  </default>",
        "  <worldbody>",
        f'    <light name="sun" directional="true" pos="{_f(W / 2, D / 2, 5)}" dir="-0.3 -0.2 -1" '
        'diffuse="0.5 0.5 0.5" castshadow="false"/>',
        f'    <geom name="floor" type="plane" pos="{_f(W / 2, D / 2, 0)}" size="0 0 0.05" '
        f'rgba="{_rgba(scene.floor_rgb)}"/>',
        f'    <geom name="wall_s" type="box" pos="{_f(W / 2, -T / 2, H / 2)}" '
        f'size="{_f(W / 2 + T, T / 2, H / 2)}" {wall}/>',
        f'    <geom name="wall_n" type="box" pos="{_f(W / 2, D + T / 2, H / 2)}" '
        f'size="{_f(W / 2 + T, T / 2, H / 2)}" {wall}/>',
        f'    <geom name="wall_w" type="box" pos="{_f(-T / 2, D / 2, H / 2)}" '
        f'size="{_f(T / 2, D / 2, H / 2)}" {wall}/>',
        f'    <geom name="wall_e" type="box" pos="{_f(W + T / 2, D / 2, H / 2)}" '
        f'size="{_f(T / 2, D / 2, H / 2)}" {wall}/>',
        f'    <geom name="ceiling" type="box" pos="{_f(W / 2, D / 2, H + T / 2)}" '
        f'size="{_f(W / 2 + T, D / 2 + T, T / 2)}" group="{CEILING_GROUP}" '
        f'rgba="{_rgba(_shade(scene.wall_rgb, 1.05))}"/>',
    ]
    # The agent comes first so that its joints are qpos[0:3] (x, y, yaw).
    out += [
        f'    <body name="agent" pos="0 0 {_f(topo.AGENT_Z)}">',
        '      <joint name="agent_x" type="slide" axis="1 0 0"/>',
        '      <joint name="agent_y" type="slide" axis="0 1 0"/>',
        '      <joint name="agent_yaw" type="hinge" axis="0 0 1"/>',
        f'      <geom name="agent_col" type="sphere" size="{_f(topo.AGENT_RADIUS)}" mass="40" '
        f'contype="1" conaffinity="0" margin="{_f(topo.AGENT_MARGIN)}" group="{COLLIDER_GROUP}"/>',
        f'      <geom name="agent_body" type="capsule" fromto="0 0 {_f(-topo.AGENT_Z + 0.15)} 0 0 0.95" '
        f'size="0.12" group="{AGENT_VISUAL_GROUP}" rgba="0.2 0.6 0.9 1"/>',
        f'      <camera name="ego" pos="0 0 {_f(topo.CAMERA_HEIGHT - topo.AGENT_Z)}" '
        'xyaxes="0 -1 0 0 0 1" fovy="60"/>',
        "    </body>",
    ]
    ents = scene.entities
    for i in topo.FURNITURE_SLOTS:
        out += ["    " + x for x in _furniture(i, ents.get(i))]
    for i in topo.HINGED_SLOTS:
        out += ["    " + x for x in _articulated(i, ents.get(i), drawer=False)]
    for i in topo.DRAWER_SLOTS:
        out += ["    " + x for x in _articulated(i, ents.get(i), drawer=True)]
    for i in topo.OBJECT_SLOTS:
        out += ["    " + x for x in _object(i, ents.get(i))]
    out += [
        "  </worldbody>",
        "  <actuator>",
    ]
    for i in topo.ARTICULATED_SLOTS:
        name = topo.entity_name(i)
        out.append(f'    <position name="{name}_act" joint="{name}_joint" kp="{DOOR_KP}"/>')
    out += ["  </actuator>", "  <custom>",
            f'    <text name="lacma.room_type" data="{scene.room_type}"/>',
            f'    <text name="lacma.seed" data="{scene.seed}"/>',
            f'    <text name="lacma.size" data="{_f(scene.width, scene.depth)}"/>']
    for i in sorted(ents):
        e = ents[i]
        entry = e.category
        if i in topo.OBJECT_SLOTS:
            parent = "world" if e.parent == sp.PARENT_WORLD else topo.entity_name(e.parent)
            entry += f" on={parent} spot={e.spot}"
        out.append(f'    <text name="lacma.{topo.entity_name(i)}" data="{entry}"/>')
    x, y, yaw = scene.start
    nq_doors = topo.N_ARTICULATED
    out += ["  </custom>", "  <keyframe>",
            f'    <key name="start" qpos="{_f(x, y, math.radians(yaw), *([0.0] * nq_doors))}"/>',
            "  </keyframe>", "</mujoco>", ""]
    return "\n".join(out)
