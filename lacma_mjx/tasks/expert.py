"""The batched expert: executes sub-goal programs as a policy stepping the real env.

Every env runs its own program (``plan.ops_array``), all envs in one jitted step. A NAV op
computes, once when it starts, the view poses of its entity from the *current* world state and a
distance field to them (``navigation``), then descends it and sets the camera pitch; ACT ops
emit their (action, class) pair; STOP ends the episode.

View poses: grid poses are ranked by analytic tests (in reach, target in the view frustum at an
ALFRED pitch, not hidden behind another box; then without the occlusion test; then only some of
the target's box in the image) and by the actions needed to get there, and the best few are
pre-rendered with the env's own ray-caster in a small window of the frame around the target
(``navigation.window_entities``: exactly the env's pixels there, a sixteenth of a frame's
cost). Poses whose window shows the target (the closed container it is in, the faucet with its
basin), with no other instance of its class taking more pixels within reach (the env acts on
the one with most pixels), are the goals. Where none passes at the analytic pitch, the
candidates are rendered again at pitches 15 and 30 degrees up and down from it (``PITCH_STEPS``:
an object in a microwave, or in a mug beside another mug, may show only at another horizon).
What a Put leaves to be picked up again is the object in the hand (the env may have picked up
another instance of the planned one's class). On arrival the expert checks the env's real
frame; a pose that still fails is excluded and the op is planned again.

Plans run only for the envs that need one, ``plan_chunk`` of them at a time gathered into a
smaller batch, so steps where no env starts a navigation pay nothing for them.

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
from mujoco import mjx

from lacma_mjx.scenes import topology as topo
from lacma_mjx.sim.actions import Action, Failure
from lacma_mjx.sim.env import INTERIOR, OPENABLE, HouseEnv, _rot, camera_pose, parent_classes
from lacma_mjx.tasks import navigation as nav
from lacma_mjx.tasks.plan import ACT, NAV, STOP

OBJ0 = topo.OBJECT_SLOTS.start
E = topo.N_ENTITIES

# expert error codes (ExpertState.error); env failures are recorded separately
OK, NO_VIEW_POSE, UNREACHABLE, NAV_TIMEOUT = 0, 1, 2, 3
ERROR_NAMES = ("ok", "no view pose of the target", "no path to a view pose",
               "navigation took too long")
MAX_NAV_STEPS = 250
WIN = 16  # side (pixels) of the window a candidate view pose is pre-rendered in
WIN_AFTER = 24  # ... and the window of the world after the next Put (rivals show more)
CANDIDATES = 16  # view poses pre-rendered per round
ROUNDS = 6  # rounds of candidates per plan
REACH_EPS = 1e-3  # pre-rendered poses: within reach by this much (the env's own distance)
PITCH_STEPS = (0.0, -15.0, 15.0, -30.0, 30.0)  # pitches pre-rendered, from the analytic one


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
    put_into: jax.Array
    pick_after: jax.Array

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
    sole: jax.Array
    error: jax.Array
    fail_op: jax.Array
    fail_code: jax.Array


def _in_avoided(prog: "Program", ptr: jax.Array, world, cls: jax.Array) -> jax.Array:
    """(E,) entities resting in a receptacle of the op's ``avoid_parent`` class (the object
    already placed, in a two-object task)."""
    avoid = prog.avoid_parent[ptr]
    return (parent_classes(world.parent, cls) == avoid) & (avoid > 0)


def _closed_container(world, tab, e: jax.Array) -> tuple[jax.Array, jax.Array]:
    """Whether entity ``e`` rests in a closed fridge / drawer / cabinet (it shows only once
    that is open), and that container (0 where none)."""
    p = world.parent[e]
    pp = jnp.maximum(p, 0)
    return (p >= 0) & INTERIOR[tab.ent_class[pp]] & ~world.is_open[pp], pp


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


def resume_op(prog: Program, subgoal: jax.Array) -> jax.Array:
    """The op one env's expert restarts at when the world shows sub-goal ``subgoal`` as
    current: that sub-goal's first op, or, for an interaction sub-goal, the NAV op of the
    GotoLocation before it (re-planned from the current pose, it walks back to a view pose,
    or arrives at once where the target is already in view); past the last sub-goal, the
    final STOP."""
    live = (prog.kind == NAV) | (prog.kind == ACT) | (prog.kind == STOP)
    mine = live & (prog.subgoal == subgoal)
    stop = jnp.argmax(prog.kind == STOP)
    first = jnp.where(jnp.any(mine), jnp.argmax(mine), stop)
    back = (first > 0) & (prog.kind[first] == ACT) & (prog.kind[jnp.maximum(first - 1, 0)] == NAV)
    return jnp.where(back, first - 1, first).astype(jnp.int32)


class Expert:
    """The batched expert policy over a ``HouseEnv``'s scenes."""

    def __init__(self, env: HouseEnv, plan_chunk: int | None = None):
        self.env = env
        self.plan_chunk = plan_chunk  # envs planned together (default: an eighth of the batch)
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
                           excl_op=z - 1, sole=jnp.zeros(n, bool), error=z,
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

    def _after_entity(self, prog: Program, ptr, world, tab, target) -> jax.Array:
        """What is picked up after the next Put / Open, which the view pose must also show in
        reach in the world after them (-1: nothing): ``pick_after`` (the object in the hand
        if it is of that class: the env may have picked another instance), or the target
        itself when it is in a closed container."""
        boxed, _ = _closed_container(world, tab, target)
        cls = tab.ent_class
        pa = prog.pick_after[ptr]
        held = world.held
        pa = jnp.where((pa >= 0) & (held >= 0) & (cls[jnp.maximum(pa, 0)]
                                                  == cls[jnp.maximum(held, 0)]), held, pa)
        return jnp.where(pa >= 0, pa, jnp.where(boxed, target, -1))

    def _needs_after(self, prog: Program, ptr, sim) -> jax.Array:
        """Whether planning this env's NAV op pre-renders the world after the next Put / Open
        (``_after_entity`` >= 0)."""
        world = sim.world
        tab = self.env.scenes.tables.take(world.scene)
        return self._after_entity(prog, ptr, world, tab,
                                  self._nav_target(prog, ptr, world, tab)) >= 0

    def _plan_one(self, es: ExpertState, prog: Program, sim,
                  with_after: bool = True) -> ExpertState:
        """Plans the NAV op at ``es.ptr``: view poses of its target and the distance field to
        them. ``with_after=False`` leaves out the pre-render of the world after the next Put /
        Open: the same plan for an env that needs none (``_needs_after`` false), for a third
        of the rays."""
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
        if env.config.render:
            # rank poses (the analytic tests passed: all; all but occlusion; only the reach of
            # the target, or of the closed container it is in, and some of its box in the
            # image), then pre-render the best ones in the env's own camera and keep those
            # whose frame shows what the next interactions need
            boxed, pp = _closed_container(world, tab, target)
            # what is taken after the next Put / Open, and the world then
            fe = self._after_entity(prog, es.ptr, world, tab, target)
            rt = jnp.where(boxed, pp, target)
            blo, bhi = lo[rt], hi[rt]
            after = None
            if with_after:
                after = self._after_put(world, data, tab, prog, es.ptr, boxed, pp)
                lo_f, hi_f = env._entity_world_boxes(after[1], after[0], tab)
                blo = jnp.where(fe >= 0, lo_f[jnp.maximum(fe, 0)], blo)
                bhi = jnp.where(fe >= 0, hi_f[jnp.maximum(fe, 0)], bhi)
            near = jnp.linalg.norm(cam - jnp.clip(cam, blo, bhi), axis=-1)
            reachable = (free & (near <= env.config.reach - REACH_EPS))[..., None] & ~excluded

            def attempt(c):
                """Pre-render at the analytic pitch, then (when no pose passed) at the pitches
                PITCH_STEPS away from it: a small or half-hidden target (in a microwave, in a
                mug beside another) may show only at another camera horizon."""
                k, _, _, _ = c
                pt = jnp.clip(pitch + jnp.asarray(PITCH_STEPS)[k], nav.PITCHES[0],
                              nav.PITCHES[-1])
                wide = self._in_image(blo, bhi, pt, free.shape) & reachable
                # (the analytic tests hold at the analytic pitch only)
                rank = jnp.where(k == 0, jnp.where(ok, 0, jnp.where(loose, 1, jnp.where(
                    wide, 2, 3))), jnp.where(wide, 2, 3))
                goal, sole = self._prerender(rank, pt, world, data, tab, target, t2, prog,
                                             es.ptr, free, after, fe)
                return k + 1, goal, sole, pt

            _, goal, sole, pitch_r = jax.lax.while_loop(
                lambda c: (c[0] < len(PITCH_STEPS)) & ~jnp.any(c[1]), attempt,
                (jnp.int32(0), jnp.zeros_like(ok), jnp.bool_(False), pitch))
            found = jnp.any(goal)
            goal = jnp.where(found, goal, jnp.where(jnp.any(ok), ok, loose))
            pitch = jnp.where(found, pitch_r, pitch)
            sole &= found
        else:
            goal = jnp.where(jnp.any(ok), ok, loose)
            sole = jnp.bool_(False)
        cost = jnp.where(goal, jnp.round(jnp.abs(pitch - world.pitch) / 15.0)[..., None]
                         .astype(jnp.int32), nav.INF)
        dist = nav.distance_field(free, cost)
        i, j, h = nav.grid_pose(data.qpos)
        err = jnp.where(~jnp.any(goal), NO_VIEW_POSE,
                        jnp.where(dist[i, j, h] >= nav.INF, UNREACHABLE, OK))
        return es.replace(planned=es.ptr, dist=dist, goal=goal, pitch=pitch, sole=sole,
                          nav_steps=jnp.where(es.excl_op == es.ptr, es.nav_steps, 0),
                          target=target, excluded=excluded, excl_op=es.ptr,
                          error=jnp.where(es.error == OK, err, es.error))

    def _in_image(self, lo, hi, pitch, shape) -> jax.Array:
        """(GX, GY, 4): whether some of box [lo, hi] is in the image of each cell's camera at
        heading h and the cell's pitch."""
        gx, gy = shape
        cfg = self.env.config.camera

        def one(i, j, h):
            q = jnp.stack([topo.GRID * (i + 1.0), topo.GRID * (j + 1.0), h * (math.pi / 2)])
            cam, mat = camera_pose(q, pitch[i, j])
            return nav.project_box(cam, mat, lo, hi, cfg)[1]

        i, j, h = jnp.meshgrid(jnp.arange(gx), jnp.arange(gy), jnp.arange(4), indexing="ij")
        return jax.vmap(one)(i.reshape(-1), j.reshape(-1), h.reshape(-1)).reshape(gx, gy, 4)

    def _after_put(self, world, data, tab, prog, ptr, boxed, container):
        """The world as it will be when ``pick_after`` is taken: the held object put into
        ``put_into`` (at the spot the env's Put takes) and that opened, or the closed container
        of the target opened. Returns (world, data) with objects and doors placed."""
        env = self.env
        put = prog.put_into[ptr]
        held = world.held
        has_put = (put >= 0) & (held >= 0)
        pi, hh = jnp.maximum(put, 0), jnp.maximum(held, 0)
        spot, _ = env.put_spot(world, tab, pi)
        opened = jnp.where(has_put, jnp.where(OPENABLE[tab.ent_class[pi]], pi, -1),
                           jnp.where(boxed, container, -1))
        op = jnp.maximum(opened, 0)
        world_f = world.replace(
            parent=jnp.where(has_put, world.parent.at[hh].set(pi), world.parent),
            spot=jnp.where(has_put, world.spot.at[hh].set(spot), world.spot),
            held=jnp.where(has_put, -1, held).astype(jnp.int32),
            is_open=world.is_open.at[op].set(world.is_open[op] | (opened >= 0)))
        art = topo.ARTICULATED_SLOTS.start
        k = jnp.clip(opened - art, 0, topo.N_ARTICULATED - 1)
        amount = jnp.where(k < topo.N_HINGED, topo.HINGE_OPEN_RAD,
                           topo.DRAWER_OPEN_FRACTION * tab.ent_size[art + k, 1])
        is_door = (opened >= art) & (opened < OBJ0)
        qpos = jnp.where(is_door, data.qpos.at[env._door_q[k]].set(amount), data.qpos)
        data_f = env._place_objects(data.replace(qpos=qpos), world_f, tab)
        data_f = mjx.kinematics(env.scenes.model_for(world.scene), data_f)
        return world_f, data_f

    def _prerender(self, rank, pitch, world, data, tab, target, t2, prog, ptr, free, after,
                   fe) -> tuple[jax.Array, jax.Array]:
        """(GX, GY, 4) view poses whose frame, pre-rendered, shows the target; and whether at
        those the target is the instance of its class the env would act on.

        Up to ROUNDS rounds: the CANDIDATES poses of lowest (rank, actions to get there) not yet
        tried are rendered in a WIN x WIN window of the env's frame around the target
        (``nav.window_entities``: the env's own pixels), with the held object where the hand
        would hold it there. A pose passes when the target (the closed container it is in)
        shows, the second entity too, and no instance of the class already placed shows as
        much within reach; and, where the ops that follow put the held object somewhere and
        then pick something up (or open the target's container), when that thing shows in
        reach in the world after those ops (``_after_put``), with no other instance of its
        class showing as much. The first round with a pass ends the search; the poses kept are
        its passes of the best rank among them, those where no other instance of the target's
        class shows as much within reach first (the env acts on the one with most pixels).
        ``after`` None: no env of the batch needs the world after (the ``fe`` < 0 case)."""
        env = self.env
        cfg = env.config.camera
        reach = env.config.reach
        gx, gy = free.shape
        win = min(WIN, cfg.height, cfg.width)
        win_after = min(WIN_AFTER, cfg.height, cfg.width)
        # actions to get there: walk and turn, then look up / down
        travel = nav.actions_from(free, *nav.grid_pose(data.qpos)) + jnp.round(
            jnp.abs(pitch - world.pitch) / 15.0)[..., None].astype(jnp.int32)
        score = jnp.where((rank < 3) & (travel < nav.INF), rank * nav.INF + travel,
                          4 * nav.INF).reshape(-1)
        rank_flat = rank.reshape(-1)
        boxed, pp = _closed_container(world, tab, target)
        tgt = jnp.where(boxed, pp, target)
        aim = jnp.where(t2 >= 0, jnp.maximum(t2, 0), tgt)
        cls = tab.ent_class
        ar = jnp.arange(E)

        def carried_of(w):
            return (w.held >= 0) & ((ar == w.held) | (w.parent == w.held))

        def scene_of(w, d):
            """What the window renderer needs of a world: boxes, the rendered geoms, which of
            them move with the hand, the hand's position."""
            lo, hi = env._entity_world_boxes(d, w, tab)
            ids = env._render_ids
            ent = env._render_entity
            moves = (ent >= 0) & carried_of(w)[jnp.maximum(ent, 0)]
            return (lo, hi, d.geom_xpos[ids], d.geom_xmat[ids].reshape(-1, 3, 3), moves,
                    env._hand_position(d, w))

        gsize = env.scenes.model_for(world.scene).geom_size[env._render_ids]
        now = scene_of(world, data)
        # instances the env could take instead (it takes the one with most pixels in reach)
        other = (cls == cls[tgt]) & (ar != tgt) & (cls > 0) & ~carried_of(world)
        placed = other & _in_avoided(prog, ptr, world, cls)
        fe_ = jnp.maximum(fe, 0)
        if after is not None:
            world_f, data_f = after
            later = scene_of(world_f, data_f)
            other_f = (cls == cls[fe_]) & (ar != fe_) & (cls > 0) & ~carried_of(world_f)

        def pixels(q, pt, scn, e, win, rivals, others):
            """Pixels of every entity in the win x win window around entity e's box, and the
            distance of every entity from the camera at pose q, pitch pt. A second window
            around the in-reach ``rivals`` entity with the largest projected box (or, with no
            rival in reach, the largest of ``others``: a rival beside the target may fall
            outside the first window) also counts: an entity's pixels are the more of the two
            windows (both are lower bounds of its frame's)."""
            lo, hi, gpos, gmat, moves, hand0 = scn
            cam, mat = camera_pose(q, pt)
            # the held object (and what is in it) stays in the hand
            hand = cam - 0.5 * mat[:, 2] - 0.2 * mat[:, 1]
            rz = jnp.eye(3).at[:2, :2].set(_rot(q[2] - data.qpos[2]))
            pos = jnp.where(moves[:, None], hand + (gpos - hand0) @ rz.T, gpos)
            rot = jnp.where(moves[:, None, None], rz @ gmat, gmat)
            dist = jnp.linalg.norm(jnp.maximum(jnp.maximum(lo - cam, 0.0), cam - hi), axis=-1)
            rects, shown = jax.vmap(lambda a, b: nav.project_box(cam, mat, a, b, cfg))(lo, hi)
            area = (rects[:, 2] - rects[:, 0] + 1) * (rects[:, 3] - rects[:, 1] + 1)
            near = shown & (dist <= reach)
            pick = jnp.where(jnp.any(rivals & near), rivals, others) & near
            r = jnp.argmax(jnp.where(pick, area, -1.0))

            def count(rect):
                r0 = jnp.clip(jnp.round((rect[0] + rect[2]) / 2 - (win - 1) / 2), 0,
                              cfg.height - win).astype(jnp.int32)
                c0 = jnp.clip(jnp.round((rect[1] + rect[3]) / 2 - (win - 1) / 2), 0,
                              cfg.width - win).astype(jnp.int32)
                seen = nav.window_entities(env._render_kind, pos, rot, gsize,
                                           env._render_entity, cam, mat, r0, c0, cfg, win)
                return jnp.sum(seen[:, None] == ar, axis=0)

            return jnp.maximum(count(rects[e]), count(rects[r])), dist

        def shows(k):
            i, j, h = k // (gy * 4), (k // 4) % gy, k % 4
            q = jnp.stack([topo.GRID * (i + 1.0), topo.GRID * (j + 1.0), h * (math.pi / 2)])
            # what the next Put goes into must be the instance the env takes (a movable
            # receptacle among others of its class)
            rivals = jnp.where(prog.put_into[ptr] == tgt, other, placed)
            px, dist = pixels(q, pitch[i, j], now, aim, win, rivals, other)
            beats = (dist <= reach) & (px >= px[tgt])
            e2 = jnp.maximum(t2, 0)
            second = (px[e2] > 0) & (dist[e2] <= reach - REACH_EPS)
            passed = (px[tgt] > 0) & ((t2 < 0) | second) & ~jnp.any(rivals & beats)
            if after is None:
                return passed, ~jnp.any(other & beats)
            pf, df = pixels(q, pitch[i, j], later, fe_, win_after, other_f, other_f)
            then = (pf[fe_] > 0) & (df[fe_] <= reach - REACH_EPS) & ~jnp.any(
                other_f & (df <= reach) & (pf >= pf[fe_]))
            return passed & ((fe < 0) | then), ~jnp.any(other & beats)

        def cond(c):
            tried, goal, r, _ = c
            left = jnp.min(jnp.where(tried, 4 * nav.INF, score)) < 4 * nav.INF
            return (r < ROUNDS) & ~jnp.any(goal) & left

        def body(c):
            tried, goal, r, _ = c
            s = jnp.where(tried, 4 * nav.INF, score)
            neg, k = jax.lax.top_k(-s, CANDIDATES)
            valid = -neg < 4 * nav.INF
            good, sole = jax.vmap(shows)(k)
            good &= valid
            # only the best key that passed (a loose pose may be nearer than a sound one; a
            # pose where the target is the instance the env would take beats one where not)
            key = 2 * rank_flat[k] + (~sole).astype(jnp.int32)
            best = jnp.min(jnp.where(good, key, 9))
            goal = goal.at[k].max(good & (key == best))
            tried = tried.at[k].max(valid)
            return tried, goal, r + 1, (best % 2 == 0) & (best < 9)

        n = gx * gy * 4
        _, goal, _, sole = jax.lax.while_loop(
            cond, body, (jnp.zeros(n, bool), jnp.zeros(n, bool), jnp.int32(0), jnp.bool_(False)))
        return goal.reshape(gx, gy, 4), sole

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
        tab = self.env.scenes.tables.take(world.scene)
        boxed, container = _closed_container(world, tab, tgt)
        tgt = jnp.where(boxed, container, tgt)
        # and no other instance of its class within reach shows as many pixels (the env would
        # act on that one): the one already placed (second object of a two-object task)
        # always, any other where the plan found poses without one
        lo, hi = self.env._entity_world_boxes(data, world, tab)
        cam, _ = camera_pose(data.qpos, world.pitch)
        dist = jnp.linalg.norm(jnp.maximum(jnp.maximum(lo - cam, 0.0), cam - hi), axis=-1)
        cls = tab.ent_class
        carried = (world.held >= 0) & ((jnp.arange(E) == world.held) | (world.parent == world.held))
        rival = ((cls == cls[tgt]) & (jnp.arange(E) != tgt) & (dist <= self.env.config.reach)
                 & ~carried & (_in_avoided(prog, es.ptr, world, cls) | es.sole))
        beaten = jnp.any(rival & (world.vis_pixels >= world.vis_pixels[tgt]))
        e2 = jnp.maximum(t2, 0)
        seen = (world.vis_pixels[tgt] > 0) & ~beaten & (
            (t2 < 0) | ((world.vis_pixels[e2] > 0) & (dist[e2] <= self.env.config.reach)))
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
        es, action, subgoal = self.act(env_state.pipeline_state, es, prog, env_state.done)
        env_state = jax.vmap(self.env._step)(env_state, action)
        return env_state, es, action, subgoal

    def act(self, sim, es: ExpertState, prog: Program, done: jax.Array
            ) -> tuple[ExpertState, jax.Array, jax.Array]:
        """The expert's (action, class) [B, 2] and sub-goal index [B] for every env in the
        batched sim state ``sim`` without stepping it (envs with ``done`` plan nothing): what
        ``_tick_batch`` executes, and what DAgger labels a learner's state with."""
        world = sim.world
        # outcome of what was emitted last step
        failed = es.issued & (world.last_failure != Failure.NONE) & (es.fail_op < 0)
        es = es.replace(fail_op=jnp.where(failed, es.ptr, es.fail_op),
                        fail_code=jnp.where(failed, world.last_failure, es.fail_code))
        last = prog.kind.shape[1] - 1
        es = es.replace(ptr=jnp.minimum(es.ptr + es.issued, last), issued=jnp.zeros_like(es.issued))
        check = jax.vmap(self._check_arrival)
        es = self._plan_where_needed(check(es, prog, sim), prog, sim, done)
        es = self._plan_where_needed(check(es, prog, sim), prog, sim, done)
        es = check(es, prog, sim)
        return jax.vmap(self._act_one)(es, prog, sim)

    def restart(self, es: ExpertState, prog: Program, op: jax.Array, mask: jax.Array
                ) -> ExpertState:
        """``es`` with the envs of ``mask`` [B] starting afresh at op ``op`` [B] of their
        program: nothing planned, no pose excluded, no error, so the next ``act`` plans from
        the world and pose as they are (``resume_op`` picks the op from a tracked
        sub-goal)."""
        fresh = self.init(mask.shape[0]).replace(ptr=jnp.asarray(op, jnp.int32))
        return jax.tree_util.tree_map(
            lambda f, old: jnp.where(mask.reshape((-1,) + (1,) * (old.ndim - 1)), f, old),
            fresh, es)

    def _plan_where_needed(self, es: ExpertState, prog: Program, sim, done) -> ExpertState:
        """Plans the NAV op of every env that starts one, ``plan_chunk`` envs at a time (the
        envs that need it gathered first, those that need the world after the next Put /
        Open before the rest), so a step pays for the plans it needs only, and a chunk with
        no env needing the world after skips its pre-render."""
        kind = jnp.take_along_axis(prog.kind, es.ptr[:, None], 1)[:, 0]
        need = (kind == NAV) & (es.planned != es.ptr) & (done == 0)
        after = need & jax.vmap(self._needs_after)(prog, es.ptr, sim)
        n = need.shape[0]
        m = min(n, self.plan_chunk or max(1, n // 8))
        plan = jax.vmap(self._plan_one)
        plan_before = jax.vmap(lambda e, p, s: self._plan_one(e, p, s, with_after=False))

        def body(c):
            es, need = c
            order = jnp.where(need, jnp.where(after, 0, 1), 2)
            idx = jnp.argsort(order, stable=True)[:m]
            sel = need[idx]

            def take(tree):
                return jax.tree_util.tree_map(lambda a: a[idx], tree)

            args = (take(es), take(prog), take(sim))
            if self.env.config.render:
                new = jax.lax.cond(jnp.any(sel & after[idx]), plan, plan_before, *args)
            else:
                new = plan(*args)
            es = jax.tree_util.tree_map(
                lambda a, b: a.at[idx].set(
                    jnp.where(sel.reshape((-1,) + (1,) * (b.ndim - 1)), b, a[idx])), es, new)
            return es, need.at[idx].set(False)

        es, _ = jax.lax.while_loop(lambda c: jnp.any(c[1]), body, (es, need))
        return es

    def rollout(self, env_state, prog: Program, max_steps: int | None = None
                ) -> dict[str, Any]:
        """Runs the expert until every env is done; returns numpy arrays. (Generation streams
        attempts through slots instead: ``generate.Generator.stream``.)

        Returns a dict with ``actions`` / ``targets`` / ``subgoal_index`` (B, T) (-1 after an
        env's end), ``length`` (B,), the final ``env_state`` and ``expert`` state.
        """
        n = prog.kind.shape[0]
        es = self.init(n)
        max_steps = max_steps or self.env.config.max_steps
        acts, tgts, sgs, live = [], [], [], []
        for _ in range(max_steps):
            was_done = np.asarray(env_state.done) > 0
            if was_done.all():
                break
            env_state, es, action, subgoal = self._tick(env_state, es, prog)
            a = np.asarray(action)
            acts.append(np.where(was_done, -1, a[:, 0]))
            tgts.append(np.where(was_done, -1, a[:, 1]))
            sgs.append(np.where(was_done, -1, np.asarray(subgoal)))
            live.append(~was_done)
        live_arr = np.stack(live, 1) if live else np.zeros((n, 0), bool)
        return {"actions": np.stack(acts, 1), "targets": np.stack(tgts, 1),
                "subgoal_index": np.stack(sgs, 1), "length": live_arr.sum(1),
                "env_state": env_state, "expert": jax.tree_util.tree_map(np.asarray, es)}
