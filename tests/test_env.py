"""Behaviour of HouseEnv's 13 actions, episode limits, invalid input, determinism, batching
and observations, with hand-worked expectations.

Every test steps the one compiled batched step (``conftest.Sim``). Scenario tests run ``B``
copies of one scene and read env 0; targets are found from the scene tables, not hard-coded,
and the agent gets to them by a reset at a chosen pose or by a planned walk on the grid.
"""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from conftest import FLAT_TOPS, HEADINGS, B, cid, lane

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import topology as topo
from lacma_mjx.sim.actions import NUM_ACTIONS
from lacma_mjx.sim.actions import Action as A
from lacma_mjx.sim.actions import Failure as F
from lacma_mjx.sim.env import HAND

OBJ0 = topo.OBJECT_SLOTS.start
SINKS = ("SinkBasin", "BathtubBasin")


def act(a, name: str | None = None):
    return (int(a), cid(name) if name else 0)


def yaw_deg(sim, state, i=0) -> float:
    return math.degrees(float(sim.qpos(state, i)[2])) % 360.0


def angle_diff(a, b) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def idle(sim, state, n: int):
    """``n`` (even) look down/up steps that change nothing in the end."""
    assert n % 2 == 0
    pitch = float(sim.world(state).pitch)
    pair = [act(A.LOOK_DOWN), act(A.LOOK_UP)] if pitch < sim.cfg.pitch_max else \
        [act(A.LOOK_UP), act(A.LOOK_DOWN)]
    return sim.run(state, pair * (n // 2))


def expect(sim, state, failure, i=0):
    w = sim.world(state, i)
    assert F(int(w.last_failure)) == failure, (
        f"expected {failure.name}, got {F(int(w.last_failure)).name}")
    return w


def pickable_on_surface(sim, s, surfaces=FLAT_TOPS, unique=False):
    """Pickupable objects resting on furniture of ``surfaces`` (None: any that is not closed
    or a sink): those of a class with one instance first (only those if ``unique``), then by
    size, biggest first."""
    out = []
    for e in topo.OBJECT_SLOTS:
        name = sim.class_of(s, e) if sim.tab.ent_class[s, e] else None
        if name is None or not catalog.category(name).pickupable:
            continue
        parent = int(sim.tab.obj_parent0[s, e])
        if parent < 0:
            continue
        pcat = catalog.category(sim.class_of(s, parent))
        if (pcat.name not in surfaces) if surfaces else (pcat.openable or pcat.name == "SinkBasin"):
            continue
        single = len(sim.entities(s, name)) == 1
        if (unique and not single) or max(sim.tab.ent_size[s, e]) < 0.08:
            continue
        out.append((not single, -float(np.prod(sim.tab.ent_size[s, e])), e))
    return [e for *_, e in sorted(out)]


def start_at_object(sim, s, candidates, seeds=range(B)):
    for e in candidates:
        state = sim.start_at(s, e, seeds)
        if state is not None:
            return e, state
    pytest.fail(f"no candidate object visible in {sim.names[s]}")


# =============================================================== navigation
def test_move_ahead_in_open_space_moves_exactly_one_grid_step(sim):
    poses, fwds = [], []
    for s in range(B):
        cells = sim.cells(s)
        cand = sorted((i, j, h) for i, j in cells for h in range(4)
                      if all((i + k * HEADINGS[h][0], j + k * HEADINGS[h][1]) in cells
                             for k in (1, 2, 3)))
        i, j, h = cand[len(cand) // 2]
        poses.append((i * topo.GRID, j * topo.GRID, 90.0 * h))
        fwds.append(HEADINGS[h])
    state = sim.place_batch(range(B), poses)
    for k in (1, 2, 3):
        state = sim.step(state, act(A.MOVE_AHEAD))
        for s in range(B):
            q = sim.qpos(state, s)
            want = np.array(poses[s][:2]) + k * topo.GRID * np.array(fwds[s])
            np.testing.assert_allclose(q[:2], want, atol=1e-6)
            assert angle_diff(yaw_deg(sim, state, s), poses[s][2]) < 1e-4
            w = expect(sim, state, F.NONE, s)
            assert w.failures == 0 and w.steps == k
    assert np.all(np.asarray(state.done) == 0)
    assert np.all(np.asarray(state.metrics["success"]) == 1)


def blocked_poses(sim, s, kind):
    """Free cells whose next cell ahead is too close to a wall ('wall') or furniture."""
    w, d = sim.tab.room_size[s]
    out = []
    for i, j in sorted(sim.cells(s)):
        for h, (di, dj) in enumerate(HEADINGS):
            x, y = (i + di) * topo.GRID, (j + dj) * topo.GRID
            wall = min(x, w - x, y, d - y)
            lo, hi = sim.colliders(s)
            gap = np.maximum(lo - (x, y), 0) + np.maximum(np.array((x, y)) - hi, 0)
            furn = np.linalg.norm(gap, axis=-1).min()
            if kind == "wall" and wall < topo.AGENT_CLEARANCE - 0.05 and furn > 0.5:
                out.append((i, j, h))
            if kind == "furniture" and furn < topo.AGENT_CLEARANCE - 0.05 and wall > 0.5:
                out.append((i, j, h))
    return out


@pytest.mark.parametrize("kind", ["wall", "furniture"])
def test_move_ahead_blocked_fails_and_stays_put(sim, kind):
    poses = []
    for s in range(B):
        cand = blocked_poses(sim, s, kind)
        assert cand, f"{sim.names[s]}: no pose facing {kind}"
        i, j, h = cand[len(cand) // 2]
        poses.append((i * topo.GRID, j * topo.GRID, 90.0 * h))
    state = sim.place_batch(range(B), poses)
    for k in (1, 2, 3):
        state = sim.step(state, act(A.MOVE_AHEAD))
        for s in range(B):
            w = expect(sim, state, F.BLOCKED, s)
            assert w.failures == k
            q = sim.qpos(state, s)
            np.testing.assert_array_equal(q[:2], np.float32(poses[s][:2]))
            assert angle_diff(yaw_deg(sim, state, s), poses[s][2]) < 1e-4
            assert sim.clearance(s, q[:2]) >= topo.AGENT_RADIUS - 0.01
    assert np.all(np.asarray(state.metrics["success"]) == 0)
    assert np.all(np.asarray(state.metrics["failures"]) == 3)


def test_walking_into_things_never_enters_them(sim):
    """Straight walks from random starts: each MoveAhead either lands exactly one cell ahead on
    a clear cell, or is BLOCKED with an unclear cell ahead and leaves the agent where contact
    stopped it: short of the goal along its heading, never inside furniture."""
    n_blocked = n_moved = n_partial = 0
    rng = np.random.default_rng(0)
    for seed in range(3):
        state = sim.reset(range(B), range(seed * B, seed * B + B))
        turn = np.zeros(B, bool)
        for k in range(25):
            before = [sim.qpos(state, s).copy() for s in range(B)]
            fails = [int(sim.world(state, s).failures) for s in range(B)]
            # walk straight on; after a blocked move turn left or right at random
            acts = [act(rng.choice([A.ROTATE_LEFT, A.ROTATE_RIGHT]) if t else A.MOVE_AHEAD)
                    for t in turn]
            state = sim.step(state, acts)
            for s in range(B):
                if turn[s]:
                    turn[s] = False
                    continue
                q, q0 = sim.qpos(state, s), before[s]
                fwd = np.array([math.cos(q0[2]), math.sin(q0[2])])
                goal = q0[:2] + topo.GRID * fwd
                w = sim.world(state, s)
                if F(int(w.last_failure)) == F.NONE:
                    n_moved += 1
                    np.testing.assert_allclose(q[:2], goal, atol=1e-5)
                    assert sim.clearance(s, q[:2]) >= topo.AGENT_CLEARANCE - 1e-4
                else:
                    n_blocked += 1
                    assert F(int(w.last_failure)) == F.BLOCKED
                    along = float(np.dot(q[:2] - q0[:2], fwd))
                    lateral = float(np.linalg.norm(q[:2] - q0[:2] - along * fwd))
                    # stopped on its line of motion, short of the goal, never behind the start
                    assert 0.0 <= along < topo.GRID - 1e-3 and lateral < 1e-5, (along, lateral)
                    n_partial += along > 0.01
                    assert sim.clearance(s, goal) < topo.AGENT_CLEARANCE + 1e-4
                    assert w.failures == fails[s] + 1
                    turn[s] = True
                assert sim.clearance(s, q[:2]) >= topo.AGENT_RADIUS - 0.01
                assert q[2] == q0[2]
    assert n_blocked > 5 and n_moved > 20
    assert n_partial > 0, "some blocked moves should end part-way, where contact stopped them"


def test_floor_lamp_blocks_the_way_without_a_collider(sim):
    """A floor lamp has no collider (objects are kinematic), yet the agent may not walk into
    it: a move whose goal comes within the contact clearance of the lamp fails and leaves the
    agent where it was."""
    s = sim.scene("living_room_000")
    (lamp,) = sim.entities(s, "FloorLamp")
    lo, hi = sim.tab.ent_lo[s, lamp, :2], sim.tab.ent_hi[s, lamp, :2]
    poses = []
    for i, j in sorted(sim.cells(s)):
        for h, (di, dj) in enumerate(HEADINGS):
            goal = np.array([(i + di) * topo.GRID, (j + dj) * topo.GRID])
            gap = np.maximum(np.maximum(lo - goal, 0.0), goal - hi)
            if np.linalg.norm(gap) < topo.AGENT_CLEARANCE:
                poses.append((i * topo.GRID, j * topo.GRID, 90.0 * h))
    assert poses, "some free cell should face the lamp"
    state = sim.place(s, poses[0])
    state = sim.step(state, act(A.MOVE_AHEAD))
    expect(sim, state, F.BLOCKED)
    np.testing.assert_array_equal(sim.qpos(state)[:2], np.float32(poses[0][:2]))


def test_move_ahead_agrees_with_the_navigation_grid(sim):
    """Moves between neighbouring cells of the scene's grid (where starts and the planner live)
    always succeed; a move succeeds exactly when its goal keeps the agent's clearance."""
    rng = np.random.default_rng(3)
    jobs = []
    for s in range(B):
        cells = sorted(sim.cells(s))
        for k in rng.choice(len(cells), size=40, replace=False):
            jobs.append((s, *cells[k], int(rng.integers(4))))
    n_grid = n_other = 0
    for k in range(0, len(jobs), B):
        chunk = jobs[k:k + B]
        state = sim.place_batch([j[0] for j in chunk],
                                [(i * topo.GRID, j * topo.GRID, 90.0 * h) for _, i, j, h in chunk])
        state = sim.step(state, act(A.MOVE_AHEAD))
        for lane_i, (s, i, j, h) in enumerate(chunk):
            goal = (i + HEADINGS[h][0], j + HEADINGS[h][1])
            ok = F(int(sim.world(state, lane_i).last_failure)) == F.NONE
            clear = sim.clearance(s, np.array(goal) * topo.GRID)
            if goal in sim.cells(s):
                n_grid += 1
                assert ok, (sim.names[s], (i, j, h))
            elif abs(clear - topo.AGENT_CLEARANCE) > 1e-4:
                n_other += 1
                assert ok == (clear > topo.AGENT_CLEARANCE), (sim.names[s], (i, j, h), clear)
    assert n_grid > 50 and n_other > 10


def test_substeps_must_be_positive(scenes):
    from lacma_mjx.sim.env import EnvConfig, HouseEnv

    with pytest.raises(ValueError, match="substeps"):
        HouseEnv(scenes, EnvConfig(substeps=0))


def test_rotations_turn_by_exactly_90_degrees(sim):
    state = sim.reset(range(B), range(100, 100 + B))
    yaw0 = [yaw_deg(sim, state, s) for s in range(B)]
    xy0 = [sim.qpos(state, s)[:2].copy() for s in range(B)]
    seq = [A.ROTATE_LEFT] * 5 + [A.ROTATE_RIGHT] * 7
    turn = 0
    for a in seq:
        state = sim.step(state, act(a))
        turn += 90 if a == A.ROTATE_LEFT else -90
        for s in range(B):
            expect(sim, state, F.NONE, s)
            assert angle_diff(yaw_deg(sim, state, s), yaw0[s] + turn) < 1e-4
            q = sim.qpos(state, s)
            np.testing.assert_array_equal(q[:2], xy0[s])
            assert 0.0 <= q[2] < 2 * math.pi
            assert sim.world(state, s).pitch == sim.cfg.start_pitch
    assert np.all(np.asarray(state.pipeline_state.world.failures) == 0)


def test_look_up_down_in_15_degree_steps_within_limits(sim):
    state = sim.reset(range(B), range(200, 200 + B))
    xy0 = np.asarray(state.pipeline_state.data.qpos[:, :3])
    seq = [(A.LOOK_DOWN, 45, F.NONE), (A.LOOK_DOWN, 60, F.NONE), (A.LOOK_DOWN, 60, F.PITCH_LIMIT)]
    seq += [(A.LOOK_UP, p, F.NONE) for p in (45, 30, 15, 0, -15, -30)]
    seq += [(A.LOOK_UP, -30, F.PITCH_LIMIT), (A.LOOK_DOWN, -15, F.NONE)]
    n_fail = 0
    for a, pitch, failure in seq:
        state = sim.step(state, act(a))
        n_fail += failure != F.NONE
        for s in range(B):
            w = expect(sim, state, failure, s)
            assert w.pitch == pitch and w.failures == n_fail
    np.testing.assert_array_equal(np.asarray(state.pipeline_state.data.qpos[:, :3]), xy0)


# =============================================================== pickup / put
@pytest.mark.parametrize("scene", range(B))
def test_pickup_and_put(sim, scene):
    s = scene
    e, state = start_at_object(sim, s, pickable_on_surface(sim, s))
    name = sim.class_of(s, e)
    recep = int(sim.tab.obj_parent0[s, e])
    rname = sim.class_of(s, recep)

    state = sim.step(state, act(A.PICKUP, name))
    w = expect(sim, state, F.NONE)
    assert w.held == e and w.parent[e] == HAND and w.last_target == e
    assert np.count_nonzero(w.parent == HAND) == 1
    # the held object is in front of the camera (0.5 m ahead, 0.2 m below the view axis) and
    # turns with the agent
    for a in (A.ROTATE_LEFT, A.LOOK_UP, A.ROTATE_RIGHT, A.LOOK_DOWN, None):
        w = sim.world(state)
        q = sim.qpos(state)
        p = math.radians(float(w.pitch))
        fwd = np.array([math.cos(q[2]) * math.cos(p), math.sin(q[2]) * math.cos(p), -math.sin(p)])
        up = np.array([math.cos(q[2]) * math.sin(p), math.sin(q[2]) * math.sin(p), math.cos(p)])
        hand = np.array([q[0], q[1], topo.CAMERA_HEIGHT]) + 0.5 * fwd - 0.2 * up
        np.testing.assert_allclose(sim.positions(state)[0, e], hand, atol=1e-5)
        if a is not None:
            state = sim.step(state, act(a))

    # full hands: another pickup fails, even of a visible thing
    state = sim.step(state, act(A.PICKUP, rname))
    w = expect(sim, state, F.HANDS_FULL)
    assert w.held == e and w.failures == 1
    assert w.last_interacted == e  # a failed interaction leaves it

    state = sim.step(state, act(A.PUT, rname))
    w = expect(sim, state, F.NONE)
    recep = int(w.last_target)  # the pixel-most one if the room has several
    assert w.last_interacted == recep
    assert w.held == -1 and w.parent[e] == recep and sim.class_of(s, recep) == rname
    pos = sim.positions(state)[0, e]
    half = sim.tab.ent_size[s, e] / 2
    lo, hi = sim.tab.ent_lo[s, recep], sim.tab.ent_hi[s, recep]
    assert np.all(pos[:2] >= lo[:2]) and np.all(pos[:2] <= hi[:2]), (pos, lo, hi)
    assert abs(pos[2] - half[2] - hi[2]) < 1e-4  # resting on the top surface

    state = sim.step(state, act(A.PUT, rname))
    w = expect(sim, state, F.HANDS_EMPTY)
    assert w.parent[e] == recep and w.failures == 2
    state = sim.step(state, act(A.PICKUP, rname))
    expect(sim, state, F.NOT_PICKUPABLE)
    absent = next(c for c in catalog.CATEGORY_NAMES if c not in
                  {sim.class_of(s, x) for x in np.nonzero(sim.tab.ent_class[s])[0]})
    state = sim.step(state, act(A.PICKUP, absent))
    w = expect(sim, state, F.NOT_VISIBLE)
    assert w.last_target == -1
    # turned away, until no instance of the class is in view
    same = sim.tab.ent_class[s] == sim.tab.ent_class[s, e]
    for _ in range(3):
        state = sim.step(state, act(A.ROTATE_LEFT))
        if not sim.world(state).vis_pixels[same].any():
            break
    assert sim.world(state).vis_pixels[same].sum() == 0
    state = sim.step(state, act(A.PICKUP, name))
    w = expect(sim, state, F.NOT_VISIBLE)
    assert w.held == -1 and w.parent[e] == recep and w.failures == 5
    assert np.all(np.asarray(state.done) == 0)


@pytest.mark.parametrize("scene", range(B))
def test_out_of_reach(sim, scene):
    s = scene
    furniture = [e for e in range(OBJ0) if sim.tab.ent_class[s, e]
                 and len(sim.entities(s, sim.class_of(s, e))) == 1]
    furniture.sort(key=lambda e: -np.prod(sim.tab.ent_size[s, e][:2]))
    for e in furniture:
        state = sim.start_at(s, e, reach=4.0, min_dist=sim.cfg.reach + 0.3)
        if state is not None:
            break
    else:
        pytest.fail("no far view of any furniture")
    name = sim.class_of(s, e)
    for a in (A.PICKUP, A.OPEN, A.TOGGLE_ON):
        state = sim.step(state, act(a, name))
        w = expect(sim, state, F.OUT_OF_REACH)
        assert w.last_target == -1
    assert w.failures == 3


def test_pickup_put_stack_movable_receptacle(sim):
    """An object put into a bowl/mug travels with it and is freed when the bowl is put down."""
    s = sim.scene("kitchen_000")
    on_top = pickable_on_surface(sim, s)
    dishes = [e for e in on_top if sim.class_of(s, e) in catalog.MOVABLE_RECEPTACLES]
    small = [e for e in on_top if sim.class_of(s, e) not in catalog.MOVABLE_RECEPTACLES]
    state = None
    for dish in dishes:
        for e in small:
            if sim.tab.ent_size[s, e][:2].max() > 1.25 * sim.tab.ent_size[s, dish][:2].max():
                continue
            st = sim.start_at(s, e)
            if st is None:
                continue
            st = sim.step(st, act(A.PICKUP, sim.class_of(s, e)))
            if sim.world(st).held != e:
                continue
            st = sim.go_to(st, s, dish)
            if st is not None:
                state = st
                break
        if state is not None:
            break
    assert state is not None, "no dish and object to stack"
    dname, ename = sim.class_of(s, dish), sim.class_of(s, e)
    state = sim.step(state, act(A.PUT, dname))
    w = expect(sim, state, F.NONE)
    assert w.parent[e] == dish and w.held == -1
    pos = sim.positions(state)[0]
    np.testing.assert_allclose(pos[e, :2], pos[dish, :2], atol=1e-5)
    assert abs(pos[e, 2] - sim.tab.ent_size[s, e][2] / 2 - pos[dish, 2]) < 1e-5
    # picking the dish up takes what is in it along
    state = sim.step(state, act(A.PICKUP, dname))
    w = expect(sim, state, F.NONE)
    assert w.held == dish and w.parent[e] == dish
    pos = sim.positions(state)[0]
    np.testing.assert_allclose(pos[e, :2], pos[dish, :2], atol=1e-5)  # carried along
    # the carried object is not a target while it is in the held dish
    state = sim.step(state, act(A.PICKUP, ename))
    assert sim.world(state).held == dish and sim.world(state).parent[e] == dish
    assert F(int(sim.world(state).last_failure)) in (F.HANDS_FULL, F.NOT_VISIBLE)
    recep = int(sim.tab.obj_parent0[s, dish])
    state = sim.go_to(state, s, recep)
    assert state is not None
    state = sim.step(state, act(A.PUT, sim.class_of(s, recep)))
    w = expect(sim, state, F.NONE)
    assert w.parent[dish] == w.last_target and w.parent[e] == dish and w.held == -1
    pos = sim.positions(state)[0]
    np.testing.assert_allclose(pos[e, :2], pos[dish, :2], atol=1e-5)


# =============================================================== open / close
ARTICULATED = [("kitchen_000", "Fridge"), ("kitchen_000", "Microwave"), ("kitchen_000", "Drawer"),
               ("living_room_000", "Cabinet"), ("bedroom_000", "Drawer"),
               ("bathroom_000", "Cabinet")]


@pytest.mark.parametrize("scene_name,name", ARTICULATED)
def test_open_close(sim, scene_name, name):
    s = sim.scene(scene_name)
    e = None
    for cand in sim.entities(s, name):
        state = sim.start_at(s, cand)
        if state is not None:
            e = cand
            break
    assert e is not None, f"no view of a {name}"
    hinged = e in topo.HINGED_SLOTS
    target = topo.HINGE_OPEN_RAD if hinged else topo.DRAWER_OPEN_FRACTION * sim.tab.ent_size[s, e][1]
    tol = 0.05 * target
    assert abs(sim.door(state, e)) < 1e-6

    state = sim.step(state, act(A.OPEN, name))
    w = expect(sim, state, F.NONE)
    assert w.is_open[e] and w.last_target == e
    assert abs(sim.door(state, e) - target) < tol  # open at once, as AI2-THOR's doors
    state = sim.step(state, act(A.OPEN, name))
    w = expect(sim, state, F.ALREADY_OPEN)
    assert w.is_open[e]
    state, hist = idle(sim, state, 6)  # and its servo holds it there
    assert abs(sim.door(state, e) - target) < tol, sim.door(state, e)
    assert max(sim.door(h, e) for h in hist) < 1.1 * target

    state = sim.step(state, act(A.CLOSE, name))
    w = expect(sim, state, F.NONE)
    assert not w.is_open[e]
    assert abs(sim.door(state, e)) < tol
    state = sim.step(state, act(A.CLOSE, name))
    expect(sim, state, F.ALREADY_CLOSED)
    state, _ = idle(sim, state, 6)
    assert abs(sim.door(state, e)) < tol
    assert sim.world(state).failures == 2
    # other doors did not move
    for other in topo.ARTICULATED_SLOTS:
        if other != e:
            assert abs(sim.door(state, other)) < 1e-6


def test_open_not_openable(sim):
    s = sim.scene("kitchen_000")
    state = None
    for cand in sim.entities(s, "CounterTop"):
        state = sim.start_at(s, cand)
        if state is not None:
            break
    assert state is not None
    for a, failure in ((A.OPEN, F.NOT_OPENABLE), (A.CLOSE, F.NOT_OPENABLE),
                       (A.TOGGLE_ON, F.NOT_TOGGLEABLE), (A.TOGGLE_OFF, F.NOT_TOGGLEABLE),
                       (A.SLICE, F.NOT_SLICEABLE), (A.PUT, F.HANDS_EMPTY)):
        state = sim.step(state, act(a, "CounterTop"))
        w = expect(sim, state, failure)
        assert not w.is_open.any() and not w.is_on.any()
    assert w.last_target in sim.entities(s, "CounterTop") and w.failures == 6


# =============================================================== toggles
TOGGLES = [("kitchen_000", "Faucet"), ("kitchen_000", "Microwave"),
           ("living_room_000", "FloorLamp"), ("bedroom_000", "DeskLamp"),
           ("bathroom_000", "Faucet")]


@pytest.mark.parametrize("scene_name,name", TOGGLES)
def test_toggle_on_off(sim, scene_name, name):
    s = sim.scene(scene_name)
    e = sim.entity(s, name)
    state = sim.start_at(s, e)
    assert state is not None, f"no view of {name}"
    inst0 = np.asarray(state.obs["instance"][0])
    rgb0 = np.asarray(state.obs["rgb"][0]).astype(int)
    state = sim.step(state, act(A.TOGGLE_ON, name))
    w = expect(sim, state, F.NONE)
    assert w.is_on[e] and np.count_nonzero(w.is_on) == 1 and w.last_target == e
    if name in ("FloorLamp", "DeskLamp"):
        # a lamp that is on is drawn in another colour; nothing else changes
        inst = np.asarray(state.obs["instance"][0])
        rgb = np.asarray(state.obs["rgb"][0]).astype(int)
        np.testing.assert_array_equal(inst, inst0)
        mask = inst == e + 1
        assert mask.sum() > 0
        assert np.abs(rgb[mask] - rgb0[mask]).sum(-1).min() > 0
        assert rgb[mask].mean() > rgb0[mask].mean()
        np.testing.assert_array_equal(rgb[~mask], rgb0[~mask])
    state = sim.step(state, act(A.TOGGLE_ON, name))
    w = expect(sim, state, F.ALREADY_ON)
    assert w.is_on[e]
    state = sim.step(state, act(A.TOGGLE_OFF, name))
    w = expect(sim, state, F.NONE)
    assert not w.is_on.any()
    if name in ("FloorLamp", "DeskLamp"):
        np.testing.assert_array_equal(np.asarray(state.obs["rgb"][0]), rgb0.astype(np.uint8))
    state = sim.step(state, act(A.TOGGLE_OFF, name))
    w = expect(sim, state, F.ALREADY_OFF)
    assert not w.is_on.any() and w.failures == 2


def test_toggle_not_toggleable(sim):
    s = sim.scene("bedroom_000")
    e, state = start_at_object(sim, s, [e for e in pickable_on_surface(sim, s)
                                        if not catalog.category(sim.class_of(s, e)).toggleable])
    name = sim.class_of(s, e)
    assert not catalog.category(name).toggleable
    for a in (A.TOGGLE_ON, A.TOGGLE_OFF):
        state = sim.step(state, act(a, name))
        w = expect(sim, state, F.NOT_TOGGLEABLE)
        assert not w.is_on.any()
    state = sim.step(state, act(A.OPEN, name))
    expect(sim, state, F.NOT_OPENABLE)
    state = sim.step(state, act(A.PUT, name))
    expect(sim, state, F.HANDS_EMPTY)


# =============================================================== kitchen recipes
def seek(sim, state, s, e):
    """The state itself if ``e`` is targeted from there, else after walking to a view of it."""
    if sim.in_view(state, s, e):
        return state
    state = sim.go_to(state, s, e)
    assert state is not None, f"no view of {sim.class_of(s, e)} (entity {e})"
    return state


def fetch(sim, state, s, e):
    """Walks to ``e`` (opening its closed container first) and picks it up."""
    parent = int(sim.world(state).parent[e])
    if parent >= 0 and catalog.category(sim.class_of(s, parent)).openable \
            and not sim.world(state).is_open[parent]:
        state = sim.go_to(state, s, parent)
        assert state is not None, f"no view of {sim.class_of(s, parent)}"
        state = sim.step(state, act(A.OPEN, sim.class_of(s, parent)))
        expect(sim, state, F.NONE)
        state, _ = idle(sim, state, 10)
    state = seek(sim, state, s, e)
    state = sim.step(state, act(A.PICKUP, sim.class_of(s, e)))
    w = expect(sim, state, F.NONE)
    assert w.held == e
    return state


def put_into(sim, state, s, recep, close_after=True):
    """Walks to articulated ``recep``, opens it, puts the held object in (and closes it)."""
    rname = sim.class_of(s, recep)
    held = int(sim.world(state).held)
    state = sim.go_to(state, s, recep)
    assert state is not None, f"no view of {rname}"
    state = sim.step(state, act(A.PUT, rname))
    expect(sim, state, F.RECEPTACLE_CLOSED)
    assert sim.world(state).held == held
    state = sim.step(state, act(A.OPEN, rname))
    expect(sim, state, F.NONE)
    state, _ = idle(sim, state, 8)
    state = sim.step(state, act(A.PUT, rname))
    w = expect(sim, state, F.NONE)
    assert w.parent[held] == recep and w.held == -1
    pos = sim.positions(state)[0, held]
    lo, hi = sim.tab.ent_lo[s, recep], sim.tab.ent_hi[s, recep]
    assert np.all(pos >= lo - 1e-4) and np.all(pos <= hi + 1e-4), (pos, lo, hi)
    if close_after:
        state = sim.step(state, act(A.CLOSE, rname))
        expect(sim, state, F.NONE)
    return state


def kitchen_food(sim, s, names=("Potato", "Apple", "Tomato", "Bread")):
    food = [e for e in pickable_on_surface(sim, s) if sim.class_of(s, e) in names]
    for e in food:
        if sim.view_poses(s, e):
            return e
    pytest.fail("no food on a surface")


def test_heat_in_microwave_then_cool_in_fridge(sim):
    s = sim.scene("kitchen_000")
    food = kitchen_food(sim, s)
    mw, fridge = sim.entity(s, "Microwave"), sim.entity(s, "Fridge")
    state = sim.start_at(s, food)
    assert state is not None
    state = fetch(sim, state, s, food)
    state = put_into(sim, state, s, mw, close_after=False)
    # on while open: no heat
    state = sim.step(state, act(A.TOGGLE_ON, "Microwave"))
    w = expect(sim, state, F.NONE)
    assert w.is_on[mw] and not w.is_hot[food]
    state = sim.step(state, act(A.CLOSE, "Microwave"))
    w = expect(sim, state, F.NONE)
    assert w.is_hot[food] and not w.is_cold[food]
    assert np.count_nonzero(w.is_hot) == 1  # the microwave heats what is in it only
    state = sim.step(state, act(A.TOGGLE_OFF, "Microwave"))
    state = sim.step(state, act(A.OPEN, "Microwave"))
    state, _ = idle(sim, state, 8)
    state = seek(sim, state, s, food)
    state = sim.step(state, act(A.PICKUP, sim.class_of(s, food)))
    w = expect(sim, state, F.NONE)
    assert w.is_hot[food] and w.held == food  # heat stays with the object
    state = put_into(sim, state, s, fridge)
    w = sim.world(state)
    assert w.is_cold[food] and not w.is_hot[food]
    inside = w.parent == fridge
    assert np.all(w.is_cold[inside & catalog_mask(sim, s, "coolable")])


def catalog_mask(sim, s, attr):
    return np.array([bool(c) and getattr(catalog.category(catalog.class_name(int(c))), attr)
                     for c in sim.tab.ent_class[s]])


def test_slice_needs_a_knife(sim):
    s = sim.scene("kitchen_000")
    food = kitchen_food(sim, s)
    fname = sim.class_of(s, food)
    knives = [e for n in catalog.SLICING_TOOLS for e in sim.entities(s, n)]
    assert knives
    state = sim.start_at(s, food)
    assert state is not None
    state = sim.step(state, act(A.SLICE, fname))
    w = expect(sim, state, F.NO_KNIFE_IN_HAND)
    assert not w.is_sliced.any()
    state = fetch(sim, state, s, knives[0])
    state = sim.go_to(state, s, food)
    assert state is not None
    state = sim.step(state, act(A.SLICE, fname))
    w = expect(sim, state, F.NONE)
    assert w.is_sliced[food] and np.count_nonzero(w.is_sliced) == 1
    assert w.held == knives[0]
    state = sim.step(state, act(A.SLICE, fname))
    expect(sim, state, F.ALREADY_SLICED)
    recep = int(sim.tab.obj_parent0[s, food])
    state = sim.step(state, act(A.SLICE, sim.class_of(s, recep)))
    expect(sim, state, F.NOT_SLICEABLE)
    assert sim.world(state).failures == 3


def dirty_seed(sim, s, e, pose):
    for seed in range(0, 64, B):
        state = sim.place(s, pose, seeds=range(seed, seed + B))
        dirty = np.asarray(state.pipeline_state.world.is_dirty)[:, e]
        if dirty.any():
            return seed + int(np.argmax(dirty))
    pytest.fail("never dirty")


@pytest.mark.parametrize("scene_name", ["kitchen_000", "bathroom_000"])
def test_clean_in_sink_with_faucet_running(sim, scene_name):
    s = sim.scene(scene_name)
    sink, faucet = sim.entity(s, "SinkBasin"), sim.entity(s, "Faucet")
    cleanable = [e for e in pickable_on_surface(sim, s, surfaces=None, unique=False)
                 if catalog.category(sim.class_of(s, e)).cleanable]
    assert cleanable, "nothing to clean"
    for e in cleanable:
        poses = sim.view_poses(s, e)
        if not poses:
            continue
        i, j, h, _ = poses[0]
        seed = dirty_seed(sim, s, e, (i * topo.GRID, j * topo.GRID, 90.0 * h)) \
            if sim.class_of(s, e) in ("Mug", "Cup", "Bowl", "Plate", "Pan", "Pot") else 0
        state = sim.start_at(s, e, seeds=[seed] * B)
        if state is not None:
            break
    else:
        pytest.fail("no view of anything to clean")
    dirty0 = bool(sim.world(state).is_dirty[e])
    assert dirty0 or not sim.class_of(s, e) in ("Mug", "Cup", "Bowl", "Plate", "Pan", "Pot")
    state = fetch(sim, state, s, e)
    state = sim.go_to(state, s, sink)
    assert state is not None
    state = sim.step(state, act(A.PUT, "SinkBasin"))
    w = expect(sim, state, F.NONE)
    assert w.parent[e] == sink and not w.is_clean[e] and w.is_dirty[e] == dirty0
    state = seek(sim, state, s, faucet)
    state = sim.step(state, act(A.TOGGLE_ON, "Faucet"))
    w = expect(sim, state, F.NONE)
    assert w.is_clean[e] and not w.is_dirty[e]
    # only what is in the basin under the running faucet is washed (a bathtub has no faucet)
    basin = int(w.parent[faucet])
    assert sim.class_of(s, basin) == "SinkBasin"
    assert not np.any(w.is_clean & (w.parent != basin))
    assert np.all(w.is_clean[(w.parent == basin) & catalog_mask(sim, s, "cleanable")])


# =============================================================== episode end
def test_stop_ends_and_freezes_the_episode(sim):
    state = sim.reset(range(B), range(300, 300 + B))
    state = sim.step(state, act(A.ROTATE_LEFT))
    state = sim.step(state, act(A.STOP))
    assert np.all(np.asarray(state.done) == 1)
    w = sim.world(state)
    assert w.stopped and w.last_failure == F.NONE and w.steps == 2
    frozen = state
    for a in (act(A.MOVE_AHEAD), act(A.ROTATE_RIGHT), act(A.PICKUP, "Apple"), act(A.STOP)):
        state = sim.step(state, a)
        assert np.all(np.asarray(state.done) == 1)
        for s in range(B):
            assert sim.world(state, s).last_failure == F.EPISODE_OVER
        same = state.replace(pipeline_state=state.pipeline_state.replace(
            world=state.pipeline_state.world.replace(
                last_failure=frozen.pipeline_state.world.last_failure)),
            metrics=frozen.metrics)
        assert_trees_equal(same, frozen)
        assert np.all(np.asarray(state.metrics["success"]) == 0)
        assert np.all(np.asarray(state.pipeline_state.world.failures) == 0)


def test_ten_failures_end_the_episode(sim):
    state = sim.reset(range(B), range(400, 400 + B))
    for k in range(1, sim.cfg.max_failures + 1):
        state = sim.step(state, act(A.PUT, "CounterTop"))  # hands empty or not in view
        assert np.all(np.asarray(state.pipeline_state.world.failures) == k)
        assert np.all(np.asarray(state.done) == (k == sim.cfg.max_failures))
    state = sim.step(state, act(A.ROTATE_LEFT))
    assert np.all(np.asarray(state.pipeline_state.world.last_failure) == F.EPISODE_OVER)
    assert np.all(np.asarray(state.pipeline_state.world.steps) == sim.cfg.max_failures)


def test_max_steps_ends_the_episode(sim):
    state = sim.reset(range(B), range(500, 500 + B))
    n = sim.cfg.max_steps
    world = state.pipeline_state.world
    state = state.replace(pipeline_state=state.pipeline_state.replace(
        world=world.replace(steps=jnp.full_like(world.steps, n - 2))))
    state = sim.step(state, act(A.ROTATE_LEFT))
    assert np.all(np.asarray(state.done) == 0)
    state = sim.step(state, act(A.ROTATE_LEFT))
    assert np.all(np.asarray(state.done) == 1)
    assert np.all(np.asarray(state.pipeline_state.world.steps) == n)
    assert np.all(np.asarray(state.pipeline_state.world.last_failure) == F.NONE)
    yaw = np.asarray(state.pipeline_state.data.qpos[:, 2])
    state = sim.step(state, act(A.ROTATE_LEFT))
    np.testing.assert_array_equal(np.asarray(state.pipeline_state.data.qpos[:, 2]), yaw)
    assert np.all(np.asarray(state.pipeline_state.world.steps) == n)


# =============================================================== invalid input
def test_invalid_actions_from_python_raise(sim):
    single = lane(sim.reset(range(B), range(B)), 0)
    single = jax.tree_util.tree_map(jnp.asarray, single)
    with pytest.raises(ValueError, match="action id 13"):
        sim.env.step(single, np.array([13, 0]))
    with pytest.raises(ValueError, match="action id -1"):
        sim.env.step(single, np.array([-1, 0]))
    with pytest.raises(ValueError, match=f"target class id {catalog.NUM_CLASSES}"):
        sim.env.step(single, np.array([int(A.PICKUP), catalog.NUM_CLASSES]))
    with pytest.raises(ValueError, match="target class id -3"):
        sim.env.step(single, np.array([int(A.PICKUP), -3]))
    with pytest.raises(ValueError, match="shape"):
        sim.env.step(single, np.array([1, 2, 3]))
    with pytest.raises(ValueError, match="integers"):
        sim.env.step(single, np.array([1.0, 2.0]))


def test_invalid_actions_in_jit_are_failed_no_ops(sim):
    state = sim.reset(range(B), range(600, 600 + B))
    before = state
    bad = np.array([[99, 0], [-1, 0], [int(A.PICKUP), 0], [int(A.OPEN), 10_000]], np.int32)
    state = sim.step(state, bad)
    w = state.pipeline_state.world
    np.testing.assert_array_equal(
        np.asarray(w.last_failure),
        [F.INVALID_ACTION, F.INVALID_ACTION, F.INVALID_TARGET, F.INVALID_TARGET])
    np.testing.assert_array_equal(np.asarray(w.failures), 1)
    np.testing.assert_array_equal(np.asarray(w.steps), 1)
    np.testing.assert_array_equal(np.asarray(w.last_target), -1)
    np.testing.assert_array_equal(np.asarray(state.pipeline_state.data.qpos),
                                  np.asarray(before.pipeline_state.data.qpos))
    for name in ("parent", "held", "pitch", "is_open", "is_on", "is_dirty", "vis_pixels"):
        np.testing.assert_array_equal(np.asarray(getattr(w, name)),
                                      np.asarray(getattr(before.pipeline_state.world, name)))
    for leaf in jax.tree_util.tree_leaves(state):
        leaf = np.asarray(leaf)
        if np.issubdtype(leaf.dtype, np.floating):
            assert np.all(np.isfinite(leaf))
    # the env goes on normally afterwards
    state = sim.step(state, act(A.ROTATE_LEFT))
    np.testing.assert_array_equal(np.asarray(state.pipeline_state.world.last_failure), 0)


# =============================================================== determinism and batching
def assert_trees_equal(a, b):
    la, ta = jax.tree_util.tree_flatten(a)
    lb, tb = jax.tree_util.tree_flatten(b)
    assert ta == tb
    for x, y in zip(la, lb):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))


def random_actions(rng, n, batch=B):
    ids = rng.choice(NUM_ACTIONS - 1, size=(n, batch), p=None)
    cls = rng.integers(1, catalog.NUM_CLASSES, size=(n, batch))
    return np.stack([ids, cls], -1).astype(np.int32)


def test_same_seed_and_actions_give_identical_states(sim):
    acts = random_actions(np.random.default_rng(0), 25)
    runs = []
    for _ in range(2):
        state = sim.reset(range(B), range(700, 700 + B))
        state, _ = sim.run(state, acts)
        runs.append(state)
    assert_trees_equal(runs[0], runs[1])
    other = sim.reset(range(B), range(800, 800 + B))
    assert not np.array_equal(np.asarray(other.pipeline_state.data.qpos),
                              np.asarray(sim.reset(range(B), range(700, 700 + B))
                                         .pipeline_state.data.qpos))


def test_heterogeneous_batch_envs_are_independent(sim):
    """Four different houses in one batch; rotating the batch order rotates the results."""
    rng = np.random.default_rng(1)
    acts = random_actions(rng, 30)
    seeds = np.arange(900, 900 + B)
    scenes = np.arange(B)
    state = sim.reset(scenes, seeds)
    assert len(set(np.asarray(state.pipeline_state.world.scene).tolist())) == B
    state, _ = sim.run(state, acts)
    perm = np.roll(np.arange(B), 1)
    pstate = sim.reset(scenes[perm], seeds[perm])
    pstate, _ = sim.run(pstate, acts[:, perm])
    permuted = jax.tree_util.tree_map(lambda x: np.asarray(x)[perm], state)
    assert_trees_equal(pstate, permuted)


# =============================================================== observations
def test_observations(sim, env):
    state = sim.reset(range(B), range(1000, 1000 + B))
    state, _ = sim.run(state, [act(A.MOVE_AHEAD), act(A.LOOK_DOWN)])
    h, w = env.config.camera.height, env.config.camera.width
    obs = state.obs
    assert env.observation_size == {"rgb": (h, w, 3), "depth": (h, w), "instance": (h, w),
                                    "class": (h, w)}
    assert set(obs) == {"rgb", "depth", "instance", "class"}
    assert obs["rgb"].shape == (B, h, w, 3) and obs["rgb"].dtype == jnp.uint8
    assert obs["depth"].shape == (B, h, w) and obs["depth"].dtype == jnp.float32
    assert obs["instance"].shape == (B, h, w) and obs["instance"].dtype == jnp.uint8
    assert obs["class"].shape == (B, h, w) and obs["class"].dtype == jnp.uint8
    inst = np.asarray(obs["instance"]).astype(int)
    cls = np.asarray(obs["class"]).astype(int)
    depth = np.asarray(obs["depth"])
    assert np.all(depth > 0) and np.all(np.isfinite(depth))
    assert depth.max() <= env.config.camera.max_depth
    for s in range(B):
        assert inst[s].max() <= topo.N_ENTITIES
        used = np.nonzero(sim.tab.ent_class[s])[0] + 1
        assert np.all(np.isin(inst[s][inst[s] > 0], used))  # only filled slots are drawn
        # class map = class of the instance; background has class 0
        want = np.where(inst[s] > 0, sim.tab.ent_class[s][np.maximum(inst[s] - 1, 0)], 0)
        np.testing.assert_array_equal(cls[s], want)
        vis = sim.world(state, s).vis_pixels
        np.testing.assert_array_equal(
            vis, np.bincount(inst[s].ravel(), minlength=topo.N_ENTITIES + 1)[1:])
        assert vis.sum() > 0
    # a room is closed: the walls/floor (instance 0) fill what no entity covers, nothing is sky
    assert np.all(depth < env.config.camera.max_depth)


def test_alfred_target_rule_prefers_the_instance_nearest_the_last_interaction(sim):
    """``EnvConfig.target_rule``: "pixels" takes the visible in-reach instance with most
    pixels; "alfred" (ALFRED's evaluation rule) takes, when the class is that of the last
    successful interaction's entity, the candidate nearest to it. Checked on a constructed
    world (pixel counts and the last interaction set by hand) of a real reset state; the
    choice is called unjitted, so the ALFRED env needs no compile."""
    import dataclasses

    from lacma_mjx.sim.env import HouseEnv

    # a scene with 3 instances of one class (any class: the choice reads only classes)
    s, c = next((i, int(c)) for i in range(len(sim.names))
                for c in np.unique(sim.tab.ent_class[i])
                if c > 0 and np.count_nonzero(sim.tab.ent_class[i] == c) >= 3)
    tops = [int(e) for e in np.nonzero(sim.tab.ent_class[s] == c)[0]]
    state = sim.place(s, (1.0, 1.0, 0.0))
    data = jax.tree_util.tree_map(lambda x: x[0], state.pipeline_state.data)
    world = lane(state.pipeline_state.world)
    world = jax.tree_util.tree_map(jnp.asarray, world)
    env = sim.env
    tab = env.scenes.tables.take(world.scene)
    lo, hi = env._entity_world_boxes(data, world, tab)
    centre = np.asarray((lo + hi) / 2)
    # the last interaction's entity: tops[0]; of the two others, the nearer one to it gets
    # fewer pixels than the farther one
    d = [np.linalg.norm(centre[t] - centre[tops[0]]) for t in tops[1:3]]
    near_one, far_one = (tops[1], tops[2]) if d[0] < d[1] else (tops[2], tops[1])
    pixels = np.zeros(world.vis_pixels.shape, np.int32)
    pixels[near_one], pixels[far_one] = 5, 40
    world = world.replace(vis_pixels=jnp.asarray(pixels), last_interacted=jnp.int32(tops[0]))
    alfred = HouseEnv(env.scenes, dataclasses.replace(env.config, target_rule="alfred"))
    # everything within reach: reach checks are the env's own (this tests the choice)
    far = dataclasses.replace(env.config, reach=100.0)
    pick_px = HouseEnv(env.scenes, far)._choose_target(data, world, tab, c)
    pick_al = HouseEnv(env.scenes, dataclasses.replace(alfred.config, reach=100.0)
                       )._choose_target(data, world, tab, c)
    assert int(pick_px[0]) == far_one and int(pick_px[1]) == F.NONE
    assert int(pick_al[0]) == near_one and int(pick_al[1]) == F.NONE
    # another class than the last interaction's: the rule falls back to most pixels
    other_cls = np.nonzero((sim.tab.ent_class[s] != c) & (sim.tab.ent_class[s] > 0))[0]
    other = world.replace(last_interacted=jnp.int32(int(other_cls[0])))
    pick = HouseEnv(env.scenes, dataclasses.replace(alfred.config, reach=100.0)
                    )._choose_target(data, other, tab, c)
    assert int(pick[0]) == far_one
    with pytest.raises(ValueError, match="target_rule"):
        HouseEnv(env.scenes, dataclasses.replace(env.config, target_rule="nearest"))



# =============================================================== room on a receptacle, closed ones
def _spot_box(sim, s, r, spot, e, size=None):
    """Centre and half extents, in receptacle ``r``'s frame, of object ``e`` resting on spot
    ``spot`` of ``r`` (what rests on ``r`` turns with it); ``size``: (E, 3) extents (default the
    scene's)."""
    size = sim.tab.ent_size[s] if size is None else size
    half = np.asarray(size[e], np.float64) / 2
    c = sim.tab.spots[s, r, spot].astype(np.float64).copy()
    c[2] += half[2]
    return c, half


def _first_spot_with_room(sim, s, w, r, size=None):
    """The spot the rule gives the held object on ``r`` (None: no room): the first usable spot
    no object takes where its box overlaps none of those on ``r`` (by 1 mm or more)."""
    from lacma_mjx.sim.env import PUT_CLEARANCE

    held = int(w.held)
    objs = [o for o in range(OBJ0, topo.N_ENTITIES) if sim.tab.ent_class[s, o]]
    on = [o for o in objs if int(w.parent[o]) == r]
    assert not any(int(w.parent[o]) in on + [held] for o in objs), "no dish contents here"
    taken = {int(w.spot[o]) for o in on}
    for k in range(topo.N_SPOTS):
        if not sim.tab.spot_ok[s, r, k] or k in taken:
            continue
        c, h = _spot_box(sim, s, r, k, held, size)
        if all(np.any(np.abs(c - c2) >= h + h2 - PUT_CLEARANCE)
               for c2, h2 in (_spot_box(sim, s, r, int(w.spot[o]), o, size) for o in on)):
            return k
    return None


def test_put_takes_the_first_spot_with_room_and_fails_when_none_has(sim):
    """bathroom_000's towel holder: its hand towel (spot 1) covers most of the rail, so a Put
    must skip the spots whose box would overlap it (the env used to take spot 0, inside the
    towel) and, once no spot has room, fails with RECEPTACLE_FULL, leaving the object in
    hand (AI2-THOR fails a placement where nothing fits)."""
    s = sim.scene("bathroom_000")
    holder, towel = sim.entity(s, "HandTowelHolder"), sim.entity(s, "HandTowel")
    assert sim.tab.obj_parent0[s, towel] == holder
    small = sorted((e for e in pickable_on_surface(sim, s, surfaces=None) if e != towel),
                   key=lambda e: float(sim.tab.ent_size[s, e][:2].max()))
    e, state = start_at_object(sim, s, small)
    outcomes = []
    for k in range(2):
        state = sim.step(state, act(A.PICKUP, sim.class_of(s, e)))
        expect(sim, state, F.NONE)
        at = sim.go_to(state, s, holder)
        assert at is not None, "no view of the towel holder"
        before = sim.world(at)
        want = _first_spot_with_room(sim, s, before, holder)
        state = sim.step(at, act(A.PUT, "HandTowelHolder"))
        w = sim.world(state)
        if want is None:
            expect(sim, state, F.RECEPTACLE_FULL)
            assert w.held == e and w.parent[e] == HAND
            np.testing.assert_array_equal(w.parent, before.parent)
        else:
            expect(sim, state, F.NONE)
            assert w.parent[e] == holder and w.spot[e] == want and w.held == -1
        outcomes.append(want)
        if k == 0:  # on to the next small object
            nxt = next(((o, st) for o in small if o != e and w.parent[o] != holder
                        for st in [sim.go_to(state, s, o)] if st is not None), None)
            assert nxt is not None, "no second object to carry"
            e, state = nxt
    # the first object found room beside the towel, none was left for the second
    assert outcomes[0] not in (None, 0) and outcomes[1] is None, outcomes


def test_put_spot_clears_the_neighbours_and_what_the_held_dish_carries(sim):
    """``HouseEnv.put_spot`` (unjitted) on a constructed world, a counter with one neighbour
    on spot 1 and sizes set by hand: the held object takes the first free spot clear of the
    neighbour (spot 0 beside a small one, the next clear spot when it reaches over spot 0),
    the contents of a held dish count with it, and a neighbour over the whole counter leaves
    no room."""
    from lacma_mjx.sim.env import WORLD

    env = sim.env
    s = sim.scene("bathroom_000")
    counter = sim.entity(s, "CounterTop")
    assert sim.tab.spot_ok[s, counter].all()
    state = sim.place(s, (1.0, 1.0, 0.0))
    world = jax.tree_util.tree_map(jnp.asarray, lane(state.pipeline_state.world))
    tab = env.scenes.tables.take(jnp.int32(s))
    objs = [o for o in range(OBJ0, topo.N_ENTITIES) if sim.tab.ent_class[s, o]]
    nb, held, inside = objs[:3]
    parent = world.parent.at[jnp.asarray(objs)].set(WORLD).at[nb].set(counter)
    world = world.replace(parent=parent.at[held].set(HAND), spot=world.spot.at[nb].set(1),
                          held=jnp.int32(held))
    spots = sim.tab.spots[s, counter]
    assert abs(spots[0, 1] - spots[1, 1]) < 1e-6  # spots 0 and 1: neighbours in one row
    over_0 = 2 * abs(float(spots[1, 0] - spots[0, 0]))  # this long on spot 1 reaches spot 0

    def put(sizes, w=world):
        size = tab.ent_size
        for e, v in sizes.items():
            size = size.at[e].set(jnp.asarray(v, jnp.float32))
        k, room = env.put_spot(w, tab.replace(ent_size=size), counter)
        return (int(k) if bool(room) else None), np.asarray(size)

    cube = [0.06, 0.06, 0.06]
    wn = jax.tree_util.tree_map(np.asarray, world)
    k, size = put({nb: [0.05, 0.05, 0.1], held: cube})
    assert k == 0 == _first_spot_with_room(sim, s, wn, counter, size)
    k, size = put({nb: [over_0, 0.05, 0.1], held: cube})
    assert k not in (0, None) and k == _first_spot_with_room(sim, s, wn, counter, size), k
    # the held object carries something wide (a dish's contents ride on its centre)
    carrying = world.replace(parent=world.parent.at[inside].set(held))
    k, _ = put({nb: [0.05, 0.05, 0.1], held: cube, inside: [over_0, 0.05, 0.05]}, carrying)
    assert k not in (0, None), k
    k, _ = put({nb: [10.0, 10.0, 1.0], held: cube})
    assert k is None


def test_closed_receptacles_hide_their_contents_without_rendering(sim, scenes):
    """With ``EnvConfig(render=False)`` visibility is a view-cone test without occlusion: a CD
    in a closed drawer (bedroom_000), in the cone and in reach, must be neither visible nor a
    target (the env used to pick it up through the drawer); with the drawer open it is both.
    Called unjitted, so the render-free env needs no compile."""
    import dataclasses

    from lacma_mjx.sim.env import HouseEnv

    blind = HouseEnv(scenes, dataclasses.replace(sim.env.config, render=False))
    s = sim.scene("bedroom_000")
    cd = next(e for e in sim.entities(s, "CD")
              if catalog.category(sim.class_of(s, int(sim.tab.obj_parent0[s, e]))).openable)
    drawer = int(sim.tab.obj_parent0[s, cd])
    tab = blind.scenes.tables.take(jnp.int32(s))
    for i, j, h, pitch in sim.view_poses(s, cd):
        state = sim.place(s, (i * topo.GRID, j * topo.GRID, 90.0 * h))
        data = jax.tree_util.tree_map(lambda x: x[0], state.pipeline_state.data)
        world = jax.tree_util.tree_map(jnp.asarray, lane(state.pipeline_state.world))
        world = world.replace(pitch=jnp.float32(pitch),
                              vis_pixels=jnp.zeros_like(world.vis_pixels))
        opened = world.replace(is_open=world.is_open.at[drawer].set(True))
        t, f = blind._choose_target(data, opened, tab, cid("CD"))
        if int(f) == F.NONE and int(t) == cd:
            break
    else:
        pytest.fail("no pose with the CD in the view cone")
    assert not bool(world.is_open[drawer])
    t, f = blind._choose_target(data, world, tab, cid("CD"))
    assert int(t) != cd or int(f) != F.NONE
    assert bool(blind.visible_in_reach(data, opened, tab)[cd])
    assert not bool(blind.visible_in_reach(data, world, tab)[cd])
