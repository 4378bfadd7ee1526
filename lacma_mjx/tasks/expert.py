"""The batched expert: executes sub-goal programs as a policy stepping the real env.

Every env runs its own program (``plan.ops_array``), all envs in one jitted step. A NAV op
computes, once when it starts, the view poses of its entity from the *current* world state and a
distance field to them (``navigation``), then descends it and sets the camera pitch; ACT ops
emit their (action, class) pair; STOP ends the episode. The distance fields are computed under a
batch-level ``lax.cond``, so steps where no env starts a navigation pay nothing for them.

What the expert records is what the simulator did: actions go through ``HouseEnv.step`` like
any agent's, so demonstrations replay exactly. Failures are kept with their reason: the env's
failure code and the op of the first failed action, or an expert error (no view pose of a
target, navigation taking too long).
"""

from __future__ import annotations

import math
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from lacma_mjx.scenes import topology as topo
from lacma_mjx.sim.actions import Action, Failure
from lacma_mjx.sim.env import INTERIOR, HouseEnv, _rot, camera_pose, parent_classes
from lacma_mjx.tasks import navigation as nav
from lacma_mjx.tasks.plan import ACT, NAV, STOP

OBJ0 = topo.OBJECT_SLOTS.start
E = topo.N_ENTITIES

# expert error codes (ExpertState.error); env failures are recorded separately
OK, NO_VIEW_POSE, UNREACHABLE, NAV_TIMEOUT = 0, 1, 2, 3
ERROR_NAMES = ("ok", "no view pose of the target", "no path to a view pose",
               "navigation took too long")
MAX_NAV_STEPS = 250


@struct.dataclass
class Program:
    """An env's expert program: (MAX_OPS,) int32 arrays per field (see ``plan.Op``)."""

    kind: jax.Array
    subgoal: jax.Array
    action: jax.Array
    target_class: jax.Array
    entity: jax.Array
    entity2: jax.Array
    avoid_parent: jax.Array

    @classmethod
    def stack(cls, arrays: list[dict[str, np.ndarray]]) -> Program:
        return cls(**{k: jnp.asarray(np.stack([a[k] for a in arrays])) for k in arrays[0]})


@struct.dataclass
class ExpertState:
    """Per-env expert bookkeeping. ``dist`` / ``goal`` / ``pitch`` belong to the NAV op
    ``planned``; ``issued``: the op at ``ptr`` was emitted last step."""

    ptr: jax.Array
    issued: jax.Array
    planned: jax.Array
    dist: jax.Array
    goal: jax.Array
    pitch: jax.Array
    nav_steps: jax.Array
    target: jax.Array
    excluded: jax.Array
    excl_op: jax.Array
    error: jax.Array
    fail_op: jax.Array
    fail_code: jax.Array


def _in_avoided(prog: "Program", ptr: jax.Array, world, cls: jax.Array) -> jax.Array:
    """(E,) entities resting in a receptacle of the op's ``avoid_parent`` class (the object
    already placed, in a two-object task)."""
    avoid = prog.avoid_parent[ptr]
    return (parent_classes(world.parent, cls) == avoid) & (avoid > 0)


def _door_box(tab, e: jax.Array) -> tuple[jax.Array, jax.Array]:
    """World box of hinged entity ``e``'s door when open (a panel along its left side, standing
    out in front of it by the door's width)."""
    w, d, h = tab.ent_size[e, 0], tab.ent_size[e, 1], tab.ent_size[e, 2]
    c, s = jnp.cos(tab.ent_yaw[e]), jnp.sin(tab.ent_yaw[e])
    xs = jnp.stack([-w / 2 - topo.PANEL, -w / 2, -w / 2 - topo.PANEL, -w / 2])
    ys = jnp.stack([d / 2, d / 2, d / 2 + w, d / 2 + w])
    wx = tab.ent_pos[e, 0] + c * xs - s * ys
    wy = tab.ent_pos[e, 1] + s * xs + c * ys
    z0 = tab.ent_pos[e, 2]
    return (jnp.stack([wx.min(), wy.min(), z0]), jnp.stack([wx.max(), wy.max(), z0 + h]))


class Expert:
    """The batched expert policy over a ``HouseEnv``'s scenes."""

    def __init__(self, env: HouseEnv):
        self.env = env
        self.free = jnp.asarray(nav.free_grid(env.scenes))
        cam = env.config.camera
        self.vfov = cam.fovy_deg
        self.hfov = math.degrees(2 * math.atan(math.tan(math.radians(cam.fovy_deg / 2))
                                               * cam.width / cam.height))
        self._tick = jax.jit(self._tick_batch)

    def init(self, n: int) -> ExpertState:
        gx, gy = self.free.shape[1:]
        z = jnp.zeros(n, jnp.int32)
        return ExpertState(ptr=z, issued=jnp.zeros(n, bool), planned=z - 1,
                           dist=jnp.full((n, gx, gy, 4), nav.INF, jnp.int32),
                           goal=jnp.zeros((n, gx, gy, 4), bool),
                           pitch=jnp.zeros((n, gx, gy), jnp.float32), nav_steps=z,
                           target=z - 1, excluded=jnp.zeros((n, gx, gy, 4), bool),
                           excl_op=z - 1, error=z,
                           fail_op=z - 1, fail_code=z)

    # ------------------------------------------------------------------ one env
    def _nav_target(self, prog: Program, ptr, world, tab) -> jax.Array:
        """The NAV op's entity, or another instance of its class if it already sits in a
        receptacle of class ``avoid_parent`` (the second object of a two-object task)."""
        e = prog.entity[ptr]
        cls = tab.ent_class
        bad = _in_avoided(prog, ptr, world, cls) | (jnp.arange(E) == world.held)
        alt = (cls == cls[e]) & ~bad & (cls > 0)
        return jnp.where(bad[e] & jnp.any(alt), jnp.argmax(alt), e).astype(jnp.int32)

    def _plan_one(self, es: ExpertState, prog: Program, sim) -> ExpertState:
        env = self.env
        world, data = sim.world, sim.data
        tab = env.scenes.tables.take(world.scene)
        free = self.free[world.scene]
        lo, hi = env._entity_world_boxes(data, world, tab)
        target = self._nav_target(prog, es.ptr, world, tab)
        t2 = prog.entity2[es.ptr]
        carried = (world.held >= 0) & (world.parent == world.held)

        def occluders(t):  # (E,)
            ar = jnp.arange(E)
            p = world.parent[t]
            gp = jnp.where(p >= 0, world.parent[jnp.maximum(p, 0)], -1)
            mask = (tab.ent_class > 0) & (ar != t) & (ar != p) & (ar != gp) & (ar != t2)
            mask &= (ar != world.held) & ~carried
            # furniture hides anything; objects hide only objects
            return mask & ((ar < OBJ0) | (t >= OBJ0))

        interior = INTERIOR[tab.ent_class]
        # where Put leaves an object in a fridge / drawer: its first spot (front centre)
        frames, fyaw = env._frames(data, tab)
        spot0 = jax.vmap(lambda fp, fy, sp: fp + jnp.concatenate([_rot(fy) @ sp[:2],
                                                                  sp[2:] + 0.05]))(
            frames, fyaw, tab.spots[:, 0])
        # the open door of the target's own fridge / cabinet hides what stands behind it
        container = jnp.where(interior[target], target, world.parent[target])
        dlo, dhi = _door_box(tab, jnp.maximum(container, 0))
        has_door = (container >= topo.HINGED_SLOTS.start) & (container < topo.HINGED_SLOTS.stop)
        lo = jnp.concatenate([lo, dlo[None]])
        hi = jnp.concatenate([hi, dhi[None]])

        def view(t):
            occ = jnp.concatenate([occluders(t), has_door[None]])
            return nav.view_poses(free, lo, hi, t, occ, interior[t], spot0[t],
                                  env.config.reach, self.hfov, self.vfov)

        ok, loose, pitch = view(target)
        # into a fridge / drawer one sees through its open front only: the sight line must
        # cross the front face within the opening
        c = jnp.maximum(container, 0)
        aim = jnp.where(interior[target], spot0[target], (lo[target] + hi[target]) / 2)
        cam = nav.cell_cameras(*free.shape)
        cy, sy = jnp.cos(tab.ent_yaw[c]), jnp.sin(tab.ent_yaw[c])

        def local(p):
            d = p[..., :2] - frames[c, :2]
            return d[..., 0] * cy + d[..., 1] * sy, -d[..., 0] * sy + d[..., 1] * cy

        (cx, cyl), (ax, ay) = local(cam), local(aim)
        half_w, half_d = tab.ent_size[c, 0] / 2, tab.ent_size[c, 1] / 2
        t = (cyl - half_d) / jnp.maximum(cyl - ay, 1e-6)
        cross = cx + t * (ax - cx)
        through = (cyl > half_d + 0.05) & (jnp.abs(cross) < half_w - topo.PANEL - 0.03)
        ok &= jnp.where(INTERIOR[tab.ent_class[c]] & (container >= 0), through, True)[..., None]
        e2 = jnp.maximum(t2, 0)
        _, loose2, pitch2 = view(e2)
        both = ok & loose2 & (pitch2 == pitch)[..., None]
        ok = jnp.where((t2 >= 0) & jnp.any(both), both, ok)
        # the second object of a two-object task: keep the first, already placed, out of view
        cls = tab.ent_class
        distractor = ((cls == cls[target]) & _in_avoided(prog, es.ptr, world, cls)
                      & (jnp.arange(E) != target))
        d = jnp.argmax(distractor)
        _, loose_d, _ = view(d)
        clean = ok & ~(loose_d & jnp.any(distractor))
        ok = jnp.where(jnp.any(clean), clean, ok)
        # poses already tried for this op that did not show the target
        excluded = jnp.where(es.excl_op == es.ptr, es.excluded, False)
        ok &= ~excluded
        loose &= ~excluded
        goal = jnp.where(jnp.any(ok), ok, loose)
        cost = jnp.where(goal, jnp.round(jnp.abs(pitch - world.pitch) / 15.0)[..., None]
                         .astype(jnp.int32), nav.INF)
        dist = nav.distance_field(free, cost)
        i, j, h = nav.grid_pose(data.qpos)
        err = jnp.where(~jnp.any(goal), NO_VIEW_POSE,
                        jnp.where(dist[i, j, h] >= nav.INF, UNREACHABLE, OK))
        return es.replace(planned=es.ptr, dist=dist, goal=goal, pitch=pitch,
                          nav_steps=jnp.where(es.excl_op == es.ptr, es.nav_steps, 0),
                          target=target, excluded=excluded, excl_op=es.ptr,
                          error=jnp.where(es.error == OK, err, es.error))

    def _check_arrival(self, es: ExpertState, prog: Program, sim) -> ExpertState:
        """At a planned view pose with the right pitch: done if the env's frame shows the
        target (and the second target); otherwise exclude the pose and plan again."""
        world, data = sim.world, sim.data
        i, j, h = nav.grid_pose(data.qpos)
        arrived = ((prog.kind[es.ptr] == NAV) & (es.planned == es.ptr) & es.goal[i, j, h]
                   & (jnp.abs(world.pitch - es.pitch[i, j]) < 1.0))
        t2 = prog.entity2[es.ptr]
        tgt = jnp.maximum(es.target, 0)
        # an object in a closed fridge / drawer shows once that is open: check the container
        p = world.parent[tgt]
        tab = self.env.scenes.tables.take(world.scene)
        boxed = (p >= 0) & INTERIOR[tab.ent_class[jnp.maximum(p, 0)]] & ~world.is_open[
            jnp.maximum(p, 0)]
        tgt = jnp.where(boxed, p, tgt)
        # and (second object of a two-object task) the one already placed, within reach, does
        # not show more pixels: the env would take that one back
        lo, hi = self.env._entity_world_boxes(data, world, tab)
        cam, _ = camera_pose(data.qpos, world.pitch)
        dist = jnp.linalg.norm(jnp.maximum(jnp.maximum(lo - cam, 0.0), cam - hi), axis=-1)
        cls = tab.ent_class
        rival = ((cls == cls[tgt]) & (jnp.arange(E) != tgt) & (dist <= self.env.config.reach)
                 & _in_avoided(prog, es.ptr, world, cls))
        beaten = jnp.any(rival & (world.vis_pixels >= world.vis_pixels[tgt]))
        seen = (world.vis_pixels[tgt] > 0) & ~beaten & (
            (t2 < 0) | (world.vis_pixels[jnp.maximum(t2, 0)] > 0))
        if not self.env.config.render:
            seen = jnp.bool_(True)
        done = arrived & seen
        retry = arrived & ~seen
        return es.replace(ptr=es.ptr + done,
                          planned=jnp.where(retry, -1, es.planned),
                          excluded=es.excluded.at[i, j, h].set(es.excluded[i, j, h] | retry))

    def _act_one(self, es: ExpertState, prog: Program, sim):
        world, data = sim.world, sim.data
        ptr = es.ptr
        kind = prog.kind[ptr]
        i, j, h = nav.grid_pose(data.qpos)
        at_goal = es.goal[i, j, h] & (es.planned == ptr)
        pitch_goal = es.pitch[i, j]
        look = jnp.where(world.pitch < pitch_goal, Action.LOOK_DOWN, Action.LOOK_UP)
        move = nav.next_action(es.dist, self.free[world.scene], i, j, h)
        # (a stale plan only happens after two failed arrivals in one step: turn and replan)
        nav_action = jnp.where(es.planned != ptr, Action.ROTATE_LEFT,
                               jnp.where(at_goal, look, move))
        action = jnp.select([kind == NAV, kind == ACT], [nav_action, prog.action[ptr]],
                            Action.STOP)
        cls = jnp.where(kind == ACT, prog.target_class[ptr], 0)
        nav_steps = es.nav_steps + (kind == NAV)
        error = jnp.where((es.error == OK) & (nav_steps > MAX_NAV_STEPS), NAV_TIMEOUT, es.error)
        action = jnp.where(error != OK, Action.STOP, action)
        cls = jnp.where(error != OK, 0, cls)
        es = es.replace(ptr=ptr, issued=(kind == ACT) | (kind == STOP), nav_steps=nav_steps,
                        error=error)
        return es, jnp.stack([action, cls]).astype(jnp.int32), prog.subgoal[ptr]

    # ------------------------------------------------------------------ the batch
    def _tick_batch(self, env_state, es: ExpertState, prog: Program):
        """Expert action for every env, then one env step: (env_state, es, action, subgoal)."""
        sim = env_state.pipeline_state
        world = sim.world
        # outcome of what was emitted last step
        failed = es.issued & (world.last_failure != Failure.NONE) & (es.fail_op < 0)
        es = es.replace(fail_op=jnp.where(failed, es.ptr, es.fail_op),
                        fail_code=jnp.where(failed, world.last_failure, es.fail_code))
        last = prog.kind.shape[1] - 1
        es = es.replace(ptr=jnp.minimum(es.ptr + es.issued, last), issued=jnp.zeros_like(es.issued))
        check = jax.vmap(self._check_arrival)
        es = self._plan_where_needed(check(es, prog, sim), prog, sim, env_state.done)
        es = self._plan_where_needed(check(es, prog, sim), prog, sim, env_state.done)
        es = check(es, prog, sim)
        es, action, subgoal = jax.vmap(self._act_one)(es, prog, sim)
        env_state = jax.vmap(self.env._step)(env_state, action)
        return env_state, es, action, subgoal

    def _plan_where_needed(self, es: ExpertState, prog: Program, sim, done) -> ExpertState:
        kind = jnp.take_along_axis(prog.kind, es.ptr[:, None], 1)[:, 0]
        need = (kind == NAV) & (es.planned != es.ptr) & (done == 0)

        def plan():
            new = jax.vmap(self._plan_one)(es, prog, sim)
            return jax.tree_util.tree_map(
                lambda a, b: jnp.where(need.reshape((-1,) + (1,) * (a.ndim - 1)), a, b), new, es)

        return jax.lax.cond(jnp.any(need), plan, lambda: es)

    def rollout(self, env_state, prog: Program, max_steps: int | None = None,
                on_step=None) -> dict[str, Any]:
        """Runs the expert until every env is done; returns numpy arrays.

        Returns a dict with ``actions`` / ``targets`` / ``subgoal_index`` (B, T) (-1 after an
        env's end), ``length`` (B,), the final ``env_state`` and ``expert`` state.
        ``on_step(t, env_state, live)`` is called after every step (e.g. to record frames;
        ``live``: the envs that acted in it).
        """
        n = prog.kind.shape[0]
        es = self.init(n)
        max_steps = max_steps or self.env.config.max_steps
        acts, tgts, sgs, live = [], [], [], []
        for t in range(max_steps):
            was_done = np.asarray(env_state.done) > 0
            if was_done.all():
                break
            env_state, es, action, subgoal = self._tick(env_state, es, prog)
            a = np.asarray(action)
            acts.append(np.where(was_done, -1, a[:, 0]))
            tgts.append(np.where(was_done, -1, a[:, 1]))
            sgs.append(np.where(was_done, -1, np.asarray(subgoal)))
            live.append(~was_done)
            if on_step is not None:
                on_step(t, env_state, ~was_done)
        live_arr = np.stack(live, 1) if live else np.zeros((n, 0), bool)
        return {"actions": np.stack(acts, 1), "targets": np.stack(tgts, 1),
                "subgoal_index": np.stack(sgs, 1), "length": live_arr.sum(1),
                "env_state": env_state, "expert": jax.tree_util.tree_map(np.asarray, es)}
