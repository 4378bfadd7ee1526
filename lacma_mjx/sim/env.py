"""The batched household environment: ALFRED's actions on MJX physics, egocentric camera.

One ``HouseEnv`` holds a ``SceneBatch`` (many different floorplans as one batched mjx.Model).
``reset`` / ``step`` work on a single env, following ``brax.envs.Env``; ``jax.vmap`` (or brax's
``VmapWrapper``) batches them, and because the scene index lives in the state, one batch holds
envs of different houses. Everything (physics, interaction rules, rendering) is one jit-able
JAX function.

Semantics follow ALFRED / AI2-THOR:
- MoveAhead moves 0.25 m. Whether it succeeds is decided by the clearance test
  ``_agent_fits``: the goal must keep ``AGENT_CLEARANCE`` (sphere radius + contact margin)
  from the walls, the floor-standing colliders and fixed floor objects, as AI2-THOR decides a
  move by its own movement check rather than by its physics. A move that passes lands exactly
  on the grid target; one that fails is ``BLOCKED``. The agent's planar joints also get a
  velocity for ``substeps`` MJX physics steps, and a move that contact cuts short fails too,
  but that adds nothing in practice (over 1,864 MoveAheads from every cell and heading of
  three scenes, the blocked set is the clearance test's alone). Physics only sets where a
  blocked agent stops: with ``blocked_move="physics"`` (the default) where contact stopped
  it along its heading, or at its start if contact did not stop it short or the stop
  overlaps a collider; with ``"revert"`` always at its start, as in ALFRED.
- RotateLeft / RotateRight turn by 90 degrees; LookUp / LookDown change the camera pitch by 15
  degrees within ALFRED's horizon range [-30, 60] (positive looks down).
- Interaction actions carry a target class; the env picks the visible instance of that class
  (most pixels in the current frame) within 1.5 m of the camera, as ALFRED/E.T. do with masks.
  What is inside a closed receptacle (or in a dish inside one) is never visible, also with
  ``render=False``, whose geometric view-cone test has no occlusion (``visible_in_reach``).
- PutObject takes the first free usable spot of the receptacle where the object (with what it
  carries) does not overlap the objects already there (``put_spot``); when no spot has room
  the Put fails with ``RECEPTACLE_FULL``, as AI2-THOR's placement fails when nothing fits.
- Object states (held, parent receptacle, sliced, clean/dirty, hot, cold, toggled, open) live
  in ``WorldState``. Clean = in a SinkBasin whose Faucet runs; Heat = in a closed,
  switched-on Microwave, or on a StoveBurner that is on (directly or in a pan/pot); Cool = in
  a closed Fridge. The rules also hold at reset (an object starting in a fridge is cold).
- Objects are kinematic (mocap bodies placed on receptacle spots or in the hand); doors and
  drawers are joints that snap to their new position at OpenObject / CloseObject (AI2-THOR's
  doors open at once, and what is inside must be visible to the next action) and are held
  there by damped position servos. Neither
  collides with the agent: an open door does not block it (a simplification), while a floor
  lamp does, through the same clearance guard as furniture.
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from brax.envs.base import Env, State
from flax import struct
from mujoco import mjx

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.loader import SceneBatch
from lacma_mjx.sim import raycast
from lacma_mjx.sim.actions import NUM_ACTIONS, Action, Failure, check_action

HAND = -2  # parent value of a held object
WORLD = -1  # parent value of an object standing on the floor / of non-objects
E = topo.N_ENTITIES
OBJ0 = topo.OBJECT_SLOTS.start
DRAWER0 = topo.DRAWER_SLOTS.start


TARGET_RULES = ("pixels", "alfred")
# objects on a receptacle that overlap by less than this (m) still fit side by side: neighbours
# sized to their spot cells touch
PUT_CLEARANCE = 1e-3


@dataclasses.dataclass(frozen=True)
class EnvConfig:
    """Environment settings (hashable: part of the compiled program).

    Attributes:
      substeps: physics steps per action; MoveAhead's speed is set so that it covers 0.25 m in
        this many steps. Keep 0.25 m / substeps below the agent's contact margin (0.1 m), or
        contacts engage only after the sphere has sunk into furniture.
      blocked_move: where a blocked MoveAhead leaves the agent: ``"physics"`` (where contact
        stopped it, off the grid) or ``"revert"`` (its start, ALFRED's behaviour).
      camera: egocentric camera (resolution, field of view).
      render: render the camera each step. Without it, visibility for interactions falls back
        to a geometric test (centre in the view cone and not behind the camera).
      max_steps / max_failures: episode limits (ALFRED evaluation: 1000 and 10).
      reach: interaction distance (m), from the camera to the nearest point of the target.
      start_pitch: camera pitch at reset (ALFRED starts at 30 degrees down).
      dirty_prob: probability that a cleanable dish starts dirty.
      target_rule: which visible in-reach instance of the class an interaction acts on:
        ``"pixels"`` (the one with most pixels in the last frame; what the expert's
        demonstrations are made with) or ``"alfred"`` (ALFRED's evaluation rule: when the class
        is that of the last successful interaction's entity, the candidate nearest to that
        entity, else the one with most pixels).
    """

    substeps: int = 3
    blocked_move: str = "physics"
    camera: raycast.CameraConfig = raycast.CameraConfig()
    render: bool = True
    max_steps: int = 1000
    max_failures: int = 10
    reach: float = 1.5
    start_pitch: float = 30.0
    pitch_min: float = -30.0
    pitch_max: float = 60.0
    pitch_step: float = 15.0
    rotate_deg: float = 90.0
    move_tolerance: float = 1e-3
    dirty_prob: float = 0.5
    target_rule: str = "pixels"


@struct.dataclass
class WorldState:
    """ALFRED object state and agent bookkeeping of one env (entity arrays have length E).

    parent: objects: receptacle entity they rest on/in, ``HAND``, or ``WORLD``; others WORLD.
    spot: placement spot on the parent. held: entity in hand or -1. pitch: camera pitch (deg,
    positive down). vis_pixels: pixels of each entity in the current frame (drives which
    instance an interaction targets). last_*: the outcome of the last action (last_target: the
    entity an interaction chose, -1 when it found none). last_interacted: the entity of the
    last successful interaction of the episode (-1 before any; ALFRED's target rule).
    """

    scene: jax.Array
    parent: jax.Array
    spot: jax.Array
    is_open: jax.Array
    is_on: jax.Array
    is_sliced: jax.Array
    is_dirty: jax.Array
    is_clean: jax.Array
    is_hot: jax.Array
    is_cold: jax.Array
    held: jax.Array
    pitch: jax.Array
    steps: jax.Array
    failures: jax.Array
    stopped: jax.Array
    last_action: jax.Array
    last_target: jax.Array
    last_failure: jax.Array
    vis_pixels: jax.Array
    last_interacted: jax.Array


@struct.dataclass
class SimState:
    """What brax calls the pipeline state: MJX data plus the world state."""

    data: mjx.Data
    world: WorldState


def _class_table(pred) -> jnp.ndarray:
    """Boolean table over class ids (index 0: background, False)."""
    return jnp.asarray([False] + [bool(pred(c)) for c in catalog.CATEGORIES])


PICKUPABLE = _class_table(lambda c: c.pickupable)
RECEPTACLE = _class_table(lambda c: c.receptacle)
OPENABLE = _class_table(lambda c: c.openable)
TOGGLEABLE = _class_table(lambda c: c.toggleable)
SLICEABLE = _class_table(lambda c: c.sliceable)
CLEANABLE = _class_table(lambda c: c.cleanable)
HEATABLE = _class_table(lambda c: c.heatable)
COOLABLE = _class_table(lambda c: c.coolable)
MOVABLE_RECEPTACLE = _class_table(lambda c: c.name in catalog.MOVABLE_RECEPTACLES)
SLICING_TOOL = _class_table(lambda c: c.name in catalog.SLICING_TOOLS)
INTERIOR = _class_table(lambda c: c.name in catalog.INTERIOR_RECEPTACLES)
STARTS_DIRTY = _class_table(lambda c: c.name in ("Mug", "Cup", "Bowl", "Plate", "Pan", "Pot"))
_CID = catalog.class_id
SINKS = jnp.asarray([_CID("SinkBasin"), _CID("BathtubBasin")])


def parent_classes(parent: jax.Array, ent_class: jax.Array) -> jax.Array:
    """Class id of each entity's parent (0 for the floor, the hand and non-objects)."""
    return jnp.where(parent >= 0, ent_class[jnp.maximum(parent, 0)], 0)


def _is_class(cls: jax.Array, ids: jax.Array) -> jax.Array:
    return jnp.any(cls[..., None] == ids, axis=-1)


def _rot(yaw: jax.Array) -> jax.Array:
    c, s = jnp.cos(yaw), jnp.sin(yaw)
    return jnp.stack([jnp.stack([c, -s]), jnp.stack([s, c])])


def _yaw_quat(yaw: jax.Array) -> jax.Array:
    return jnp.stack([jnp.cos(yaw / 2), jnp.zeros_like(yaw), jnp.zeros_like(yaw),
                      jnp.sin(yaw / 2)], -1)


def camera_pose(qpos: jax.Array, pitch_deg: jax.Array) -> tuple[jax.Array, jax.Array]:
    """Camera position and frame (columns: camera x right, y up, z backwards) of the agent."""
    x, y, yaw = qpos[0], qpos[1], qpos[2]
    p = jnp.deg2rad(pitch_deg)
    fwd = jnp.stack([jnp.cos(yaw) * jnp.cos(p), jnp.sin(yaw) * jnp.cos(p), -jnp.sin(p)])
    right = jnp.stack([jnp.sin(yaw), -jnp.cos(yaw), 0.0 * yaw])
    up = jnp.cross(right, fwd)
    pos = jnp.stack([x, y, jnp.asarray(topo.CAMERA_HEIGHT, qpos.dtype)])
    return pos, jnp.stack([right, up, -fwd], axis=1)


class HouseEnv(Env):
    """ALFRED-style household env over a batch of scenes (brax ``Env`` API).

    Args:
      scenes: the scenes envs are drawn from.
      config: settings; see ``EnvConfig``.

    Actions are int32 pairs ``(action_id, target_class)``; the class is ignored by navigation
    actions and Stop. Observations are a dict: ``rgb`` (H,W,3) uint8, ``depth`` (H,W) float32 in
    metres along the view axis, ``instance`` (H,W) uint8 (entity index + 1, 0 background) and
    ``class`` (H,W) uint8 (catalog class id, 0 background).
    """

    def __init__(self, scenes: SceneBatch, config: EnvConfig = EnvConfig()):
        if config.substeps < 1:
            raise ValueError(f"EnvConfig.substeps must be >= 1, got {config.substeps}")
        if config.target_rule not in TARGET_RULES:
            raise ValueError(f"EnvConfig.target_rule must be one of {TARGET_RULES}, got "
                             f"{config.target_rule!r}")
        if config.blocked_move not in ("physics", "revert"):
            raise ValueError(f"EnvConfig.blocked_move must be 'physics' or 'revert', got "
                             f"{config.blocked_move!r}")
        self.scenes = scenes
        self.config = config
        layout = scenes.layout
        self._render_ids = jnp.asarray(layout.render_ids)
        self._render_kind = np.asarray(layout.render_kind)
        self._render_entity = jnp.asarray(layout.render_entity)
        self._mocap = jnp.asarray(layout.mocap_of_object)
        self._door_q = jnp.asarray(layout.door_qpos)
        self._dt = float(scenes.scenes[0].model.opt.timestep)
        self._speed = topo.GRID / (config.substeps * self._dt)
        self._data0 = mjx.make_data(scenes.base_model)
        self._rays = jnp.asarray(raycast.camera_rays(config.camera))

    # ------------------------------------------------------------------ brax Env API
    @property
    def observation_size(self) -> dict[str, tuple[int, ...]]:
        h, w = self.config.camera.height, self.config.camera.width
        return {"rgb": (h, w, 3), "depth": (h, w), "instance": (h, w), "class": (h, w)}

    @property
    def action_size(self) -> int:
        return NUM_ACTIONS

    @property
    def backend(self) -> str:
        return "mjx"

    def reset(self, rng: jax.Array) -> State:
        """A new episode in a random scene of the batch, from a random free grid cell."""
        k_scene, k = jax.random.split(rng)
        scene = jax.random.randint(k_scene, (), 0, self.scenes.num_scenes)
        return self.reset_to(scene, k)

    def reset_to(self, scene: jax.Array, rng: jax.Array, pose: jax.Array | None = None) -> State:
        """A new episode in scene ``scene``.

        Args:
          scene: scene index into the batch.
          rng: randomness for the start pose and dirty dishes.
          pose: optional (x, y, yaw_deg) start pose; default a random reachable grid cell and
            a random multiple of 90 degrees.
        """
        scene = jnp.asarray(scene, jnp.int32)
        tab = self.scenes.tables.take(scene)
        k_cell, k_yaw, k_dirty = jax.random.split(rng, 3)
        if pose is None:
            cell = jax.random.randint(k_cell, (), 0, tab.n_start)
            xy = tab.start_xy[cell]
            yaw = jnp.deg2rad(90.0 * jax.random.randint(k_yaw, (), 0, 4).astype(jnp.float32))
        else:
            pose = jnp.asarray(pose, jnp.float32)
            xy, yaw = pose[:2], jnp.mod(jnp.deg2rad(pose[2]), 2 * jnp.pi)
        cls = tab.ent_class
        used = cls > 0
        dirty = (STARTS_DIRTY[cls] & used
                 & (jax.random.uniform(k_dirty, (E,)) < self.config.dirty_prob))
        false = jnp.zeros(E, bool)
        world = WorldState(
            scene=scene, parent=tab.obj_parent0, spot=tab.obj_spot0, is_open=false,
            is_on=false, is_sliced=false, is_dirty=dirty, is_clean=false, is_hot=false,
            is_cold=false, held=jnp.int32(-1), pitch=jnp.float32(self.config.start_pitch),
            steps=jnp.int32(0), failures=jnp.int32(0), stopped=jnp.bool_(False),
            last_action=jnp.int32(-1), last_target=jnp.int32(-1),
            last_failure=jnp.int32(0), vis_pixels=jnp.zeros(E, jnp.int32),
            last_interacted=jnp.int32(-1))
        world = self._update_object_states(world, tab)  # e.g. what starts in the fridge is cold
        model = self.scenes.model_for(scene)
        qpos = self.scenes.key_qpos[scene].at[0:2].set(xy).at[2].set(yaw)
        data = self._data0.replace(qpos=qpos, qvel=jnp.zeros_like(self._data0.qvel),
                                   ctrl=jnp.zeros_like(self._data0.ctrl))
        data = self._place_objects(data, world, tab)
        data = mjx.kinematics(model, data)
        obs, world = self._observe(model, data, world, tab)
        zero = jnp.float32(0.0)
        metrics = {"success": jnp.float32(1.0), "failures": zero}
        return State(SimState(data, world), obs, zero, zero, metrics, {})

    def step(self, state: State, action: jax.Array) -> State:
        """Applies one (action_id, target_class) pair.

        From Python with concrete values, an out-of-range action raises ValueError; inside jit
        it is a failed no-op with ``Failure.INVALID_ACTION`` / ``INVALID_TARGET``.
        """
        try:
            concrete = np.asarray(action)
        except jax.errors.TracerArrayConversionError:
            concrete = None
        if concrete is not None:
            check_action(concrete, catalog.NUM_CLASSES)
        return self._step(state, jnp.asarray(action, jnp.int32))

    # ------------------------------------------------------------------ the step
    def _step(self, state: State, action: jax.Array) -> State:
        cfg = self.config
        sim: SimState = state.pipeline_state
        world, data = sim.world, sim.data
        tab = self.scenes.tables.take(world.scene)
        model = self.scenes.model_for(world.scene)
        act, target_cls = action[0], action[1]
        over = state.done > 0
        valid_act = (act >= 0) & (act < NUM_ACTIONS)
        valid_cls = (target_cls > 0) & (target_cls < catalog.NUM_CLASSES)
        is_interaction = (act >= Action.PICKUP) & (act <= Action.SLICE)
        failure = jnp.where(over, Failure.EPISODE_OVER,
                            jnp.where(~valid_act, Failure.INVALID_ACTION,
                                      jnp.where(is_interaction & ~valid_cls,
                                                Failure.INVALID_TARGET, Failure.NONE)))
        ok = failure == Failure.NONE
        act = jnp.where(ok, act, -1)  # a failed check turns the action into a no-op

        # ---- camera pitch and rotations (kinematic, exact)
        up = act == Action.LOOK_UP
        down = act == Action.LOOK_DOWN
        new_pitch = world.pitch + cfg.pitch_step * (down.astype(jnp.float32) - up)
        pitch_bad = (up | down) & ((new_pitch < cfg.pitch_min - 1e-3)
                                   | (new_pitch > cfg.pitch_max + 1e-3))
        failure = jnp.where(pitch_bad, Failure.PITCH_LIMIT, failure)
        pitch = jnp.where(pitch_bad, world.pitch, new_pitch)
        turn = ((act == Action.ROTATE_LEFT).astype(jnp.float32)
                - (act == Action.ROTATE_RIGHT).astype(jnp.float32))
        quarter = jnp.deg2rad(cfg.rotate_deg)
        yaw = data.qpos[2] + turn * quarter
        yaw = jnp.mod(jnp.round(yaw / quarter) * quarter, 2 * jnp.pi)

        # ---- interactions (chosen against the frame the agent saw)
        target, target_failure = self._choose_target(data, world, tab, target_cls)
        world, inter_failure = self._interact(world, tab, act, target)
        failure = jnp.where(is_interaction & ok,
                            jnp.where(target_failure != Failure.NONE, target_failure,
                                      inter_failure), failure)
        world = jax.tree_util.tree_map(
            lambda new, old: jnp.where(is_interaction & ok & (target_failure == 0), new, old),
            world, sim.world)

        # ---- physics: MoveAhead by velocity over the substeps; doors follow their servos
        move = act == Action.MOVE_AHEAD
        fwd = jnp.stack([jnp.cos(yaw), jnp.sin(yaw)])
        start_xy = data.qpos[0:2]
        open_amount = jnp.where(jnp.arange(topo.N_ARTICULATED) < topo.N_HINGED,
                                topo.HINGE_OPEN_RAD,
                                topo.DRAWER_OPEN_FRACTION * tab.ent_size[topo.ARTICULATED_SLOTS.start:
                                                                         topo.OBJECT_SLOTS.start, 1])
        ctrl = jnp.where(world.is_open[topo.ARTICULATED_SLOTS.start:OBJ0], open_amount, 0.0)
        # a door or drawer that was opened / closed snaps to its new position, as in AI2-THOR
        # (what is inside must be visible for the next action); its servo then holds it there
        moved_door = (world.is_open != sim.world.is_open)[topo.ARTICULATED_SLOTS.start:OBJ0]
        qpos = data.qpos.at[2].set(yaw)
        qpos = qpos.at[self._door_q].set(jnp.where(moved_door, ctrl, qpos[self._door_q]))
        qvel = data.qvel.at[0:2].set(jnp.where(move, self._speed, 0.0) * fwd).at[2].set(0.0)
        qvel = qvel.at[self._door_q].set(jnp.where(moved_door, 0.0, qvel[self._door_q]))
        data = data.replace(qpos=qpos, qvel=qvel, ctrl=ctrl)

        def substep(_, d):
            return mjx.step(model, d)

        data = jax.lax.fori_loop(0, cfg.substeps, substep, data)
        moved = jnp.dot(data.qpos[0:2] - start_xy, fwd)
        goal = start_xy + topo.GRID * fwd
        stopped_by_contact = moved < topo.GRID - cfg.move_tolerance
        # Contacts are soft: the goal must also keep the agent's clearance from every collider.
        reached = ~stopped_by_contact & self._agent_fits(goal, tab, topo.AGENT_CLEARANCE)
        if cfg.blocked_move == "physics":
            # where contact stopped it along its heading (a glancing contact would also slide it
            # sideways: moves stay on their line, as the agent's own straight-line motion)
            stop_xy = start_xy + jnp.clip(moved, 0.0, topo.GRID) * fwd
            stay = stopped_by_contact & self._agent_fits(stop_xy, tab, topo.AGENT_RADIUS)
            blocked_xy = jnp.where(stay, stop_xy, start_xy)
        else:
            blocked_xy = start_xy
        xy = jnp.where(move, jnp.where(reached, goal, blocked_xy), start_xy)
        failure = jnp.where(move & ~reached, Failure.BLOCKED, failure)
        data = data.replace(qpos=data.qpos.at[0:2].set(xy).at[2].set(yaw),
                            qvel=data.qvel.at[0:3].set(0.0))

        # ---- state changes that follow from where things are
        world = world.replace(pitch=pitch)
        world = self._update_object_states(world, tab)
        stop = act == Action.STOP
        failed = (failure != Failure.NONE) & ~over
        world = world.replace(
            steps=world.steps + (~over).astype(jnp.int32),
            failures=world.failures + failed.astype(jnp.int32),
            stopped=world.stopped | stop,
            last_action=action[0],
            last_target=jnp.where(is_interaction & ok & (target_failure == Failure.NONE),
                                  target, -1),
            last_interacted=jnp.where(is_interaction & (failure == Failure.NONE), target,
                                      world.last_interacted),
            last_failure=failure)
        if not cfg.render:
            world = world.replace(vis_pixels=jnp.zeros(E, jnp.int32))
        data = self._place_objects(data, world, tab)
        data = mjx.kinematics(model, data)
        obs, world = self._observe(model, data, world, tab)
        done = (world.stopped | (world.steps >= cfg.max_steps)
                | (world.failures >= cfg.max_failures))
        # a finished episode is frozen: stepping it changes nothing
        new = State(SimState(data, world), obs, jnp.float32(0.0), done.astype(jnp.float32),
                    {"success": (failure == Failure.NONE).astype(jnp.float32),
                     "failures": world.failures.astype(jnp.float32)}, state.info)
        frozen = state.replace(pipeline_state=sim.replace(
            world=sim.world.replace(last_failure=jnp.int32(Failure.EPISODE_OVER))),
            metrics={"success": jnp.float32(0.0), "failures": state.metrics["failures"]})
        return jax.tree_util.tree_map(lambda a, b: jnp.where(over, a, b), frozen, new)

    # ------------------------------------------------------------------ helpers
    def _agent_fits(self, xy: jax.Array, tab, clear: float) -> jax.Array:
        """Whether the agent at ``xy`` keeps ``clear`` metres from the walls, from the
        colliders standing on the floor and from fixed floor objects (a floor lamp, which has no
        collider); navigation-grid cells keep AGENT_CLEARANCE + 5 mm from the same things."""
        lo, hi = tab.ent_lo, tab.ent_hi
        is_slot = jnp.arange(E) < OBJ0
        floor_fixture = (~is_slot) & (tab.obj_parent0 == WORLD) & ~PICKUPABLE[tab.ent_class]
        collides = ((tab.ent_class > 0) & (is_slot | floor_fixture)
                    & (lo[:, 2] < topo.AGENT_Z + topo.AGENT_RADIUS))
        gap = jnp.maximum(jnp.maximum(lo[:, :2] - xy, 0.0), xy - hi[:, :2])
        dist = jnp.sqrt(jnp.sum(gap * gap, axis=-1))
        w, d = tab.room_size[0], tab.room_size[1]
        wall = jnp.minimum(jnp.minimum(xy[0], w - xy[0]), jnp.minimum(xy[1], d - xy[1]))
        return jnp.all(jnp.where(collides, dist, jnp.inf) >= clear) & (wall >= clear)

    def _entity_world_boxes(self, data: mjx.Data, world: WorldState, tab) -> tuple:
        """World AABB (lo, hi) of every entity at the current state."""
        obj_pos = self._object_positions(data, world, tab)
        half = tab.ent_size / 2
        is_obj = jnp.arange(E) >= OBJ0
        lo = jnp.where(is_obj[:, None], obj_pos - half, tab.ent_lo)
        hi = jnp.where(is_obj[:, None], obj_pos + half, tab.ent_hi)
        return lo, hi

    @staticmethod
    def _enclosed(world: WorldState, tab) -> jax.Array:
        """(E,) objects inside a closed receptacle: their parent, or for an object in a dish
        the dish's parent, is an openable receptacle that is shut."""
        p = world.parent
        pp = jnp.maximum(p, 0)
        shut = OPENABLE[tab.ent_class] & ~world.is_open
        gp = jnp.where(p >= OBJ0, world.parent[pp], -1)
        inside = ((p >= 0) & shut[pp]) | ((gp >= 0) & shut[jnp.maximum(gp, 0)])
        return inside & (jnp.arange(E) >= OBJ0)

    def _visibility(self, data, world: WorldState, tab):
        """(visible, score, dist, lo, hi) of every entity as the agent sees it now: whether it
        shows in the last frame (``vis_pixels`` > 0; with ``render=False`` whether its centre
        is inside the view cone) and is not shut inside a closed receptacle, how prominent it
        is (pixels, or the cosine to the view axis), the camera's distance to its box, and the
        boxes."""
        cam, mat = camera_pose(data.qpos, world.pitch)
        lo, hi = self._entity_world_boxes(data, world, tab)
        dist = jnp.linalg.norm(jnp.maximum(jnp.maximum(lo - cam, 0.0), cam - hi), axis=-1)
        if self.config.render:
            visible = world.vis_pixels > 0
            score = world.vis_pixels.astype(jnp.float32)
        else:  # geometric fallback: centre inside the view cone (no occlusion)
            centre = (lo + hi) / 2 - cam
            fwd = -mat[:, 2]
            cosang = centre @ fwd / (jnp.linalg.norm(centre, axis=-1) + 1e-6)
            visible = cosang > math.cos(math.radians(self.config.camera.fovy_deg / 2))
            score = cosang
        # a closed fridge / drawer hides what is in it (the renderer occludes it anyway; the
        # geometric fallback would not)
        visible = visible & ~self._enclosed(world, tab) & (tab.ent_class > 0)
        return visible, score, dist, lo, hi

    def visible_in_reach(self, data: mjx.Data, world: WorldState, tab) -> jax.Array:
        """(E,) bool: entities visible to the agent now and within ``config.reach`` of the
        camera: AI2-THOR's ``visible`` flag (in view within the 1.5 m visibility distance),
        which interactions (``_choose_target``) and ALFRED's goal checks
        (``tasks.goals.goal_conditions``) read. Visible as in ``_visibility``: in the last
        frame (``vis_pixels``), or the view-cone test with ``render=False``; never inside a
        closed receptacle. ``tab``: the scene's tables (``scenes.tables.take(world.scene)``)."""
        visible, _, dist, _, _ = self._visibility(data, world, tab)
        return visible & (dist <= self.config.reach)

    def _choose_target(self, data, world: WorldState, tab, target_cls):
        """The instance an interaction acts on: visible, in reach, most pixels (or, with
        ``target_rule="alfred"`` and the class of the last successful interaction's entity,
        the candidate nearest to that entity)."""
        visible, score, dist, lo, hi = self._visibility(data, world, tab)
        in_hand = (jnp.arange(E) == world.held) | self._carried(world)
        cand = (tab.ent_class == target_cls) & visible & ~in_hand & (tab.ent_class > 0)
        near = cand & (dist <= self.config.reach)
        if self.config.target_rule == "alfred":
            prev = jnp.maximum(world.last_interacted, 0)
            again = (world.last_interacted >= 0) & (tab.ent_class[prev] == target_cls)
            centre = (lo + hi) / 2
            gap = jnp.linalg.norm(centre - centre[prev], axis=-1)
            score = jnp.where(again, -gap, score)
        target = jnp.argmax(jnp.where(near, score, -jnp.inf))
        failure = jnp.where(jnp.any(near), Failure.NONE,
                            jnp.where(jnp.any(cand), Failure.OUT_OF_REACH, Failure.NOT_VISIBLE))
        return target.astype(jnp.int32), failure

    def _carried(self, world: WorldState) -> jax.Array:
        """Entities resting in/on the held object (they travel with it)."""
        held = world.held
        return (held >= 0) & (world.parent == held)

    def put_spot(self, world: WorldState, tab, t) -> tuple[jax.Array, jax.Array]:
        """Where PutObject leaves the held object on receptacle ``t``: (spot, room).

        The spot is the first usable spot of ``t`` (``tab.spot_ok``) that no other object
        takes and where the held object's box, and those of what it carries (the contents of a
        held dish), overlap none of the boxes of the objects already on ``t`` or in a dish on
        ``t``; ``room`` says whether there is one (else the Put fails, ``RECEPTACLE_FULL``).
        Boxes are where ``_object_positions`` puts things (centre over the spot, bottom on the
        surface; a dish's contents with their bottom at the dish's centre), of extents
        ``tab.ent_size``, compared in ``t``'s frame: whatever rests on ``t`` turns with it, so
        the test is exact for the rotated boxes. Boxes that overlap by less than
        ``PUT_CLEARANCE`` (touching neighbours on adjacent spots) count as clear.
        """
        ar = jnp.arange(E)
        held = world.held
        p = world.parent
        pp = jnp.maximum(p, 0)
        half = tab.ent_size / 2
        spots = tab.spots[t]  # (N_SPOTS, 3), t's frame
        used = tab.ent_class > 0
        # what rests on t now: objects on it, and the contents of dishes on it
        direct = used & (p == t) & (ar != held)
        in_dish = used & (p >= OBJ0) & (world.parent[pp] == t)
        root = jnp.where(direct, ar, pp)
        base = spots[world.spot[root]]
        z = base[:, 2] + half[root, 2] + jnp.where(in_dish, half[:, 2], 0.0)
        there = jnp.concatenate([base[:, :2], z[:, None]], -1)  # (E, 3)
        # the held object over each spot, with what it carries
        hh = jnp.maximum(held, 0)
        moving = (held >= 0) & used & ((ar == held) | (p == held))
        zc = spots[:, 2:3] + half[hh, 2] + jnp.where(ar == held, 0.0, half[:, 2])[None, :]
        xy = jnp.broadcast_to(spots[:, None, :2], (topo.N_SPOTS, E, 2))
        put = jnp.concatenate([xy, zc[..., None]], -1)  # (N_SPOTS, E, 3)
        gap = jnp.abs(put[:, :, None, :] - there[None, None, :, :])
        apart = (half[:, None, :] + half[None, :, :]) - PUT_CLEARANCE
        hit = (jnp.all(gap < apart[None], -1) & moving[None, :, None]
               & (direct | in_dish)[None, None, :])
        blocked = jnp.any(hit, axis=(1, 2))
        occupied = jnp.any((p[:, None] == t) & (world.spot[:, None] == jnp.arange(
            topo.N_SPOTS)[None, :]) & (ar[:, None] != held), axis=0)
        free = tab.spot_ok[t] & ~occupied & ~blocked
        return jnp.argmax(free).astype(jnp.int32), jnp.any(free)

    def _interact(self, world: WorldState, tab, act, t) -> tuple[WorldState, jax.Array]:
        """Outcome of an interaction on entity ``t`` (assumed visible and in reach)."""
        cls = tab.ent_class
        c = cls[t]
        held = world.held
        has = held >= 0
        hcls = jnp.where(has, cls[jnp.maximum(held, 0)], 0)
        F = Failure
        ar = jnp.arange(E)

        # Pickup
        f_pick = jnp.where(has, F.HANDS_FULL, jnp.where(~PICKUPABLE[c], F.NOT_PICKUPABLE, F.NONE))
        # Put: first free usable spot of the receptacle where the object has room
        spot, room = self.put_spot(world, tab, t)
        hsize = tab.ent_size[jnp.maximum(held, 0)]
        tsize = tab.ent_size[t]
        is_obj_target = t >= OBJ0
        fits_object = (~MOVABLE_RECEPTACLE[hcls]) & (jnp.max(hsize[:2]) <= 1.25 * jnp.max(tsize[:2]))
        # the generator's own rule (spec.surface_rect / interior_height, via the scene tables)
        fits_interior = (hsize[2] <= tab.free_height[t]) & (
            jnp.max(hsize[:2]) <= 2 * jnp.min(tab.surface_half[t]))
        fits = jnp.where(is_obj_target, fits_object, jnp.where(INTERIOR[c], fits_interior, True))
        f_put = jnp.where(
            ~has, F.HANDS_EMPTY,
            jnp.where(~RECEPTACLE[c], F.NOT_RECEPTACLE,
                      jnp.where(OPENABLE[c] & ~world.is_open[t], F.RECEPTACLE_CLOSED,
                                jnp.where(~fits, F.DOES_NOT_FIT,
                                          jnp.where(~room, F.RECEPTACLE_FULL,
                                                    F.NONE)))))
        f_open = jnp.where(~OPENABLE[c], F.NOT_OPENABLE,
                           jnp.where(world.is_open[t], F.ALREADY_OPEN, F.NONE))
        f_close = jnp.where(~OPENABLE[c], F.NOT_OPENABLE,
                            jnp.where(~world.is_open[t], F.ALREADY_CLOSED, F.NONE))
        f_on = jnp.where(~TOGGLEABLE[c], F.NOT_TOGGLEABLE,
                         jnp.where(world.is_on[t], F.ALREADY_ON, F.NONE))
        f_off = jnp.where(~TOGGLEABLE[c], F.NOT_TOGGLEABLE,
                          jnp.where(~world.is_on[t], F.ALREADY_OFF, F.NONE))
        f_slice = jnp.where(~SLICEABLE[c], F.NOT_SLICEABLE,
                            jnp.where(world.is_sliced[t], F.ALREADY_SLICED,
                                      jnp.where(~SLICING_TOOL[hcls], F.NO_KNIFE_IN_HAND, F.NONE)))
        failures = jnp.stack([f_pick, f_put, f_open, f_close, f_on, f_off, f_slice])
        k = jnp.clip(act - Action.PICKUP, 0, 6)
        failure = failures[k]
        good = failure == F.NONE
        at_t = ar == t

        def do(a):
            return good & (act == a)

        parent = jnp.where(do(Action.PICKUP) & at_t, HAND, world.parent)
        parent = jnp.where(do(Action.PUT) & (ar == held), t, parent)
        spot_arr = jnp.where(do(Action.PUT) & (ar == held), spot, world.spot)
        new_held = jnp.where(do(Action.PICKUP), t, jnp.where(do(Action.PUT), -1, held))
        is_open = jnp.where(at_t & do(Action.OPEN), True,
                            jnp.where(at_t & do(Action.CLOSE), False, world.is_open))
        is_on = jnp.where(at_t & do(Action.TOGGLE_ON), True,
                          jnp.where(at_t & do(Action.TOGGLE_OFF), False, world.is_on))
        is_sliced = jnp.where(at_t & do(Action.SLICE), True, world.is_sliced)
        world = world.replace(parent=parent, spot=spot_arr, held=new_held.astype(jnp.int32),
                              is_open=is_open, is_on=is_on, is_sliced=is_sliced)
        return world, failure

    def _update_object_states(self, world: WorldState, tab) -> WorldState:
        """Clean / heat / cool objects by where they are (ALFRED / AI2-THOR rules)."""
        cls = tab.ent_class
        p = world.parent
        pc = parent_classes(p, cls)
        gp = jnp.where((p >= OBJ0), world.parent[jnp.maximum(p, 0)], -1)
        gpc = parent_classes(gp, cls)
        container = jnp.where(p >= OBJ0, gp, p)  # the furniture/appliance it is in, via a dish

        def inside(cid):
            return (pc == cid) | (gpc == cid)

        cont = jnp.maximum(container, 0)
        # a basin runs when a faucet standing on it is on (a bathtub has none)
        faucet_on = (cls == _CID("Faucet")) & world.is_on
        running = jnp.zeros(E, bool).at[jnp.maximum(world.parent, 0)].max(
            faucet_on & (world.parent >= 0))
        in_sink = (container >= 0) & running[cont] & _is_class(cls[cont], SINKS)
        appliance_on = (container >= 0) & world.is_on[cont]
        appliance_closed = (container >= 0) & ~world.is_open[cont]
        clean = CLEANABLE[cls] & in_sink
        heat = HEATABLE[cls] & ((inside(_CID("Microwave")) & appliance_on & appliance_closed)
                                | (inside(_CID("StoveBurner")) & appliance_on))
        cool = COOLABLE[cls] & inside(_CID("Fridge")) & appliance_closed
        return world.replace(
            is_dirty=world.is_dirty & ~clean, is_clean=world.is_clean | clean,
            is_hot=(world.is_hot | heat) & ~cool, is_cold=(world.is_cold | cool) & ~heat)

    def _frames(self, data: mjx.Data, tab) -> tuple[jax.Array, jax.Array]:
        """Position and yaw of every receptacle frame (drawers move with their joint)."""
        pos = tab.ent_pos
        yaw = tab.ent_yaw
        q = data.qpos[self._door_q[topo.N_HINGED:]]  # drawer slide positions
        d_idx = jnp.arange(DRAWER0, DRAWER0 + topo.N_DRAWER)
        offs = jax.vmap(lambda y, s: _rot(y) @ jnp.stack([0.0 * s, s]))(yaw[d_idx], q)
        pos = pos.at[d_idx, 0:2].add(offs)
        return pos, yaw

    def _hand_position(self, data: mjx.Data, world: WorldState) -> jax.Array:
        cam, mat = camera_pose(data.qpos, world.pitch)
        return cam - 0.5 * mat[:, 2] - 0.2 * mat[:, 1]

    def _object_positions(self, data: mjx.Data, world: WorldState, tab) -> jax.Array:
        """World centre of every entity slot (non-objects: their frame origin)."""
        fpos, fyaw = self._frames(data, tab)
        p = world.parent
        pp = jnp.maximum(p, 0)
        half_h = tab.ent_size[:, 2] / 2
        spot_local = tab.spots[pp, world.spot]  # (E, 3)
        on_recep = jax.vmap(lambda fp, fy, s: fp + jnp.concatenate([_rot(fy) @ s[:2], s[2:]]))(
            fpos[pp], fyaw[pp], spot_local)
        on_recep = on_recep.at[:, 2].add(half_h)
        hand = self._hand_position(data, world)
        pos1 = jnp.where((p == WORLD)[:, None], tab.ent_pos,
                         jnp.where((p == HAND)[:, None], hand[None, :], on_recep))
        # objects in/on a movable receptacle: their bottom at the receptacle's centre height
        in_obj = p >= OBJ0
        on_obj = pos1[pp] + jnp.stack([0.0 * half_h, 0.0 * half_h, half_h], -1)
        pos = jnp.where(in_obj[:, None], on_obj, pos1)
        is_obj = (jnp.arange(E) >= OBJ0) & (tab.ent_class > 0)
        hidden = jnp.asarray([0.0, 0.0, topo.HIDDEN_Z])
        return jnp.where(is_obj[:, None], pos, jnp.where((jnp.arange(E) >= OBJ0)[:, None],
                                                         hidden, fpos))

    def _object_yaws(self, data: mjx.Data, world: WorldState, tab) -> jax.Array:
        p = world.parent
        pp = jnp.maximum(p, 0)
        _, fyaw = self._frames(data, tab)
        gp = jnp.where(p >= OBJ0, world.parent[pp], p)
        gpp = jnp.maximum(gp, 0)
        base = jnp.where(p >= OBJ0, jnp.where(gp == HAND, data.qpos[2], fyaw[gpp]), fyaw[pp])
        return jnp.where(p == HAND, data.qpos[2], jnp.where(p == WORLD, tab.ent_yaw, base))

    def _place_objects(self, data: mjx.Data, world: WorldState, tab) -> mjx.Data:
        pos = self._object_positions(data, world, tab)[OBJ0:]
        yaw = self._object_yaws(data, world, tab)[OBJ0:]
        mocap_pos = data.mocap_pos.at[self._mocap].set(pos)
        mocap_quat = data.mocap_quat.at[self._mocap].set(_yaw_quat(yaw))
        return data.replace(mocap_pos=mocap_pos, mocap_quat=mocap_quat)

    def geom_colors(self, model: mjx.Model, world: WorldState, tab) -> jax.Array:
        """Colours of the rendered geoms, tinted by object state (sliced, cooked, dirty, on)."""
        rgb = model.geom_rgba[self._render_ids, :3]
        ent = self._render_entity
        e = jnp.maximum(ent, 0)
        is_ent = ent >= 0

        def mix(c, target, w, mask):
            return jnp.where((mask & is_ent)[:, None], (1 - w) * c + w * jnp.asarray(target), c)

        rgb = mix(rgb, (1.0, 0.92, 0.7), 0.55, world.is_sliced[e])
        rgb = mix(rgb, (0.35, 0.2, 0.08), 0.5, world.is_hot[e] & (e >= OBJ0))
        rgb = mix(rgb, (0.7, 0.85, 1.0), 0.35, world.is_cold[e] & (e >= OBJ0))
        rgb = mix(rgb, (0.4, 0.3, 0.15), 0.45, world.is_dirty[e])
        rgb = mix(rgb, (1.0, 0.95, 0.55), 0.6, world.is_on[e])
        return rgb

    def _observe(self, model, data: mjx.Data, world: WorldState, tab):
        cfg = self.config
        if not cfg.render:
            h, w = cfg.camera.height, cfg.camera.width
            obs = {"rgb": jnp.zeros((h, w, 3), jnp.uint8), "depth": jnp.zeros((h, w)),
                   "instance": jnp.zeros((h, w), jnp.uint8), "class": jnp.zeros((h, w), jnp.uint8)}
            return obs, world
        ids = self._render_ids
        ent = self._render_entity
        cls = jnp.where(ent >= 0, tab.ent_class[jnp.maximum(ent, 0)], 0)
        cam_pos, cam_mat = camera_pose(data.qpos, world.pitch)
        out = raycast.render(
            self._render_kind, data.geom_xpos[ids], data.geom_xmat[ids].reshape(-1, 3, 3),
            model.geom_size[ids], self.geom_colors(model, world, tab),
            jnp.where(ent >= 0, ent + 1, 0).astype(jnp.int32), cls.astype(jnp.int32),
            jnp.ones(ids.shape, bool), cam_pos, cam_mat, cfg.camera)
        inst = out["instance"]
        # one-hot sum, not a scatter-add: 4096 pixels into 40 bins would contend on GPU atomics
        counts = jnp.sum(inst.reshape(-1, 1) == jnp.arange(1, E + 1), axis=0, dtype=jnp.int32)
        obs = {"rgb": out["rgb"], "depth": out["depth"], "instance": inst.astype(jnp.uint8),
               "class": out["class"].astype(jnp.uint8)}
        return obs, world.replace(vis_pixels=counts)

    # ------------------------------------------------------------------ conveniences
    def entity_positions(self, state: State) -> jax.Array:
        """(E, 3) world centre of every entity (objects where they are now)."""
        sim = state.pipeline_state
        tab = self.scenes.tables.take(sim.world.scene)
        return self._object_positions(sim.data, sim.world, tab)


def make_batched(env: HouseEnv) -> tuple[Any, Any]:
    """Jitted, vmapped ``reset_to(scene, rng)`` and ``step(state, action)`` over envs."""
    reset = jax.jit(jax.vmap(env.reset_to))
    step = jax.jit(jax.vmap(env._step))
    return reset, step
