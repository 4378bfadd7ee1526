"""Invariants of HouseEnv under random action sequences, in a batch of four different houses.

Actions are random but biased towards interactions with classes in view (and present in the
scene), so that objects actually get picked up, put, opened and switched; finished episodes are
reset in place. After every step every env is checked against the invariants below (among
them: no two objects on one receptacle overlap, nothing is taken out of a closed receptacle,
interactions act only on what ``HouseEnv.visible_in_reach`` shows), and each run must have had
successful interactions to count.
"""

from __future__ import annotations

import math
import types

import jax
import jax.numpy as jnp
import numpy as np
from conftest import B
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import topology as topo
from lacma_mjx.sim.actions import Action as A
from lacma_mjx.sim.actions import Failure as F
from lacma_mjx.sim.env import HAND, PUT_CLEARANCE, WORLD

OBJ0 = topo.OBJECT_SLOTS.start
INTERACTIONS = [A.PICKUP, A.PUT, A.OPEN, A.CLOSE, A.TOGGLE_ON, A.TOGGLE_OFF, A.SLICE]


def _has(cls_id: int, attr: str) -> bool:
    return cls_id > 0 and bool(getattr(catalog.category(catalog.class_name(cls_id)), attr))


AFF = {attr: np.array([_has(c, attr) for c in range(catalog.NUM_CLASSES)])
       for attr in ("pickupable", "receptacle", "openable", "toggleable", "sliceable",
                    "cleanable", "heatable", "coolable")}
MOVABLE = np.array([c > 0 and catalog.class_name(c) in catalog.MOVABLE_RECEPTACLES
                    for c in range(catalog.NUM_CLASSES)])


def camera_distance(sim, s, q, pos):
    """(E,) distance from the camera of an agent at ``q`` to every entity's box (objects
    where ``pos`` puts them)."""
    cls = sim.tab.ent_class[s]
    half = sim.tab.ent_size[s] / 2
    is_obj = np.arange(len(cls)) >= OBJ0
    lo = np.where(is_obj[:, None], pos - half, sim.tab.ent_lo[s])
    hi = np.where(is_obj[:, None], pos + half, sim.tab.ent_hi[s])
    cam = np.array([q[0], q[1], topo.CAMERA_HEIGHT])
    return np.linalg.norm(np.maximum(np.maximum(lo - cam, 0), cam - hi), axis=-1)


def in_reach(sim, s, w, q, pos):
    """Entities seen in the last frame whose box is within reach of the camera."""
    dist = camera_distance(sim, s, q, pos)
    return (w.vis_pixels > 0) & (dist <= sim.cfg.reach) & (np.arange(len(dist)) != w.held)


def enclosed(sim, s, w) -> np.ndarray:
    """(E,) objects shut in a closed receptacle: directly, or in a dish that is."""
    cls = sim.tab.ent_class[s]
    shut = AFF["openable"][cls] & ~w.is_open
    out = np.zeros(len(cls), bool)
    for e in range(OBJ0, len(cls)):
        p = int(w.parent[e])
        while p >= 0 and not out[e]:
            out[e] = shut[p]
            p = int(w.parent[p]) if p >= OBJ0 else -1
    return out


_VISIBLE = {}


def visible_in_reach(sim, state) -> np.ndarray:
    """(B, E) ``HouseEnv.visible_in_reach`` of every env of a batched state (jitted once)."""
    env = sim.env
    if env not in _VISIBLE:
        _VISIBLE[env] = jax.jit(jax.vmap(lambda p: env.visible_in_reach(
            p.data, p.world, env.scenes.tables.take(p.world.scene))))
    return np.asarray(_VISIBLE[env](state.pipeline_state))


def check_room(sim, s, w, pos, where):
    """No two objects resting on one receptacle overlap (by PUT_CLEARANCE or more): their
    world boxes, the extents turned with the receptacle (a multiple of 90 degrees)."""
    cls = sim.tab.ent_class[s]
    for p in np.unique(w.parent[OBJ0:][cls[OBJ0:] > 0]):
        if p < 0:
            continue
        on = [e for e in range(OBJ0, len(cls)) if cls[e] and w.parent[e] == p]
        yaw = float(sim.tab.ent_yaw[s, p]) if p < OBJ0 else 0.0
        quarter = yaw / (math.pi / 2)
        assert abs(quarter - round(quarter)) < 1e-4, where
        half = {e: sim.tab.ent_size[s, e].astype(np.float64) / 2 for e in on}
        if round(quarter) % 2:
            half = {e: h[[1, 0, 2]] for e, h in half.items()}
        for i, a in enumerate(on):
            for b in on[i + 1:]:
                depth = half[a] + half[b] - np.abs(pos[a] - pos[b])
                assert depth.min() < PUT_CLEARANCE + 1e-4, (
                    f"{where}: {sim.class_of(s, a)} and {sim.class_of(s, b)} on "
                    f"{sim.class_of(s, p)} overlap by {np.round(depth * 100, 1)} cm")


def promising(sim, s, w, near):
    """(action, class) pairs that the rules allow now on something within reach."""
    cls = sim.tab.ent_class[s]
    out = []
    holding = w.held >= 0
    knife = holding and catalog.class_name(int(cls[w.held])) in catalog.SLICING_TOOLS
    for e in np.nonzero(near)[0]:
        c = int(cls[e])
        if AFF["pickupable"][c] and not holding:
            out.append((A.PICKUP, c))
        if AFF["receptacle"][c] and holding and (w.is_open[e] or not AFF["openable"][c]):
            out.append((A.PUT, c))
        if AFF["openable"][c]:
            out.append((A.CLOSE if w.is_open[e] else A.OPEN, c))
        if AFF["toggleable"][c]:
            out.append((A.TOGGLE_OFF if w.is_on[e] else A.TOGGLE_ON, c))
        if AFF["sliceable"][c] and knife and not w.is_sliced[e]:
            out.append((A.SLICE, c))
    return out


def choose_actions(rng, sim, host, pos):
    """One biased random (action, class) per env: often an interaction that the rules allow
    on something within reach, else navigation or a random interaction (which mostly fails)."""
    out = []
    for s in range(B):
        w = sim.world(host, s)
        scene = int(w.scene)
        cls = sim.tab.ent_class[scene]
        near = in_reach(sim, scene, w, sim.qpos(host, s), pos[s])
        good = promising(sim, scene, w, near)
        r = rng.random()
        if r < 0.004:
            out.append((int(A.STOP), 0))
        elif r < 0.45 and good:
            a, c = good[rng.integers(len(good))]
            out.append((int(a), c))
        elif r < 0.85:
            r = rng.random()
            if r < 0.6:
                out.append((int(A.MOVE_AHEAD), 0))
            elif r < 0.85:
                out.append((int(rng.choice([A.ROTATE_LEFT, A.ROTATE_RIGHT])), 0))
            else:
                out.append((int(rng.choice([A.LOOK_UP, A.LOOK_DOWN])), 0))
        else:
            a = INTERACTIONS[rng.integers(len(INTERACTIONS))]
            seen = np.unique(cls[near])
            u = rng.random()
            if u < 0.6 and len(seen):
                c = rng.choice(seen)
            elif u < 0.95:
                c = rng.choice(np.unique(cls[cls > 0]))
            else:
                c = rng.integers(1, catalog.NUM_CLASSES)
            out.append((int(a), int(c)))
    return np.array(out, np.int32)


def hand_position(q, pitch_deg):
    p = math.radians(float(pitch_deg))
    fwd = np.array([math.cos(q[2]) * math.cos(p), math.sin(q[2]) * math.cos(p), -math.sin(p)])
    up = np.array([math.cos(q[2]) * math.sin(p), math.sin(q[2]) * math.sin(p), math.cos(p)])
    return np.array([q[0], q[1], topo.CAMERA_HEIGHT]) + 0.5 * fwd - 0.2 * up


def receptacle_box(sim, s, r, q):
    """World bounds of receptacle ``r`` now (a drawer's contents move with its slide)."""
    lo, hi = sim.tab.ent_lo[s, r].copy(), sim.tab.ent_hi[s, r].copy()
    if r in topo.DRAWER_SLOTS:
        yaw = sim.tab.ent_yaw[s, r]
        slide = q[sim.door_q[r - topo.ARTICULATED_SLOTS.start]]
        off = np.array([-math.sin(yaw) * slide, math.cos(yaw) * slide])
        lo[:2] += off
        hi[:2] += off
    return lo, hi


def check_invariants(sim, state, pos, s_lane, counts):
    """All invariants of env ``s_lane`` of a batched state; ``pos``: entity positions."""
    w = sim.world(state, s_lane)
    s = int(w.scene)
    q = sim.qpos(state, s_lane)
    cls = sim.tab.ent_class[s]
    E = len(cls)
    ar = np.arange(E)
    is_obj = (ar >= OBJ0) & (cls > 0)
    where = f"{sim.names[s]} (env {s_lane}, step {int(w.steps)})"

    # ---- one held object at most, and it is the one whose parent is the hand
    assert np.count_nonzero(w.parent == HAND) == (1 if w.held >= 0 else 0), where
    if w.held >= 0:
        assert is_obj[w.held] and AFF["pickupable"][cls[w.held]], where
        assert w.parent[w.held] == HAND, where
        np.testing.assert_allclose(pos[w.held], hand_position(q, w.pitch), atol=1e-4)
    # ---- every object is in exactly one valid place
    assert np.all(w.parent[~is_obj] == WORLD), where
    taken = set()
    for e in np.nonzero(is_obj)[0]:
        p, half = int(w.parent[e]), sim.tab.ent_size[s, e] / 2
        assert np.all(np.isfinite(pos[e])) and pos[e, 2] > topo.HIDDEN_Z / 2, where
        if p == WORLD:
            assert sim.tab.obj_parent0[s, e] == WORLD, where  # only floor objects
            np.testing.assert_allclose(pos[e], sim.tab.ent_pos[s, e], atol=1e-5)
            continue
        if p == HAND:
            continue
        assert 0 <= p < E and p != e and cls[p] > 0 and AFF["receptacle"][cls[p]], where
        key = (p, int(w.spot[e]))
        assert key not in taken, f"{where}: two objects on spot {key}"
        taken.add(key)
        assert sim.tab.spot_ok[s, p, w.spot[e]], where
        if p >= OBJ0:  # in or on a movable receptacle, which is not itself inside an object
            assert MOVABLE[cls[p]] and not MOVABLE[cls[e]], where
            assert w.parent[p] < OBJ0, where
            np.testing.assert_allclose(pos[e, :2], pos[p, :2], atol=1e-4)
            assert abs(pos[e, 2] - half[2] - pos[p, 2]) < 1e-4, where
        else:  # inside the receptacle's xy bounds, resting between its bottom and top
            lo, hi = receptacle_box(sim, s, p, q)
            assert np.all(pos[e, :2] >= lo[:2] - 1e-4) and np.all(pos[e, :2] <= hi[:2] + 1e-4), (
                f"{where}: {sim.class_of(s, e)} outside {sim.class_of(s, p)}")
            assert lo[2] - 1e-4 <= pos[e, 2] - half[2] <= hi[2] + 1e-4, (
                f"{where}: {sim.class_of(s, e)} bottom {pos[e, 2] - half[2]} not within the "
                f"height of {sim.class_of(s, p)} [{lo[2]}, {hi[2]}]")
    assert np.all(pos[(ar >= OBJ0) & (cls == 0), 2] == topo.HIDDEN_Z)
    check_room(sim, s, w, pos, where)

    # ---- the agent: heading a multiple of 90, pitch in range, never in furniture; on a grid
    # cell it keeps its contact clearance (off the grid only where contact stopped a move)
    on_grid = np.allclose(q[:2] / topo.GRID, np.round(q[:2] / topo.GRID), atol=1e-4)
    quarter = q[2] / (math.pi / 2)
    assert abs(quarter - round(quarter)) < 1e-5 and 0 <= q[2] < 2 * math.pi, where
    assert sim.cfg.pitch_min <= w.pitch <= sim.cfg.pitch_max and w.pitch % 15 == 0, where
    clear = sim.clearance(s, q[:2])
    assert clear >= topo.AGENT_RADIUS - 0.01, f"{where}: agent inside furniture ({clear})"
    assert clear >= topo.AGENT_CLEARANCE - 1e-4 or not on_grid, where

    # ---- object states only where the catalog allows them
    c = cls
    assert not np.any(w.is_open & ~AFF["openable"][c]), where
    assert not np.any(w.is_on & ~AFF["toggleable"][c]), where
    assert not np.any(w.is_sliced & ~AFF["sliceable"][c]), where
    assert not np.any(w.is_clean & ~AFF["cleanable"][c]), where
    assert not np.any(w.is_hot & ~AFF["heatable"][c]), where
    assert not np.any(w.is_cold & ~AFF["coolable"][c]), where
    assert not np.any(w.is_hot & w.is_cold) and not np.any(w.is_clean & w.is_dirty), where

    # ---- bookkeeping: failures counted, episode end, what was seen
    n_steps, n_fail = counts
    assert w.steps == n_steps and w.failures == n_fail, where
    done = bool(w.stopped) or n_fail >= sim.cfg.max_failures or n_steps >= sim.cfg.max_steps
    assert float(np.asarray(state.done)[s_lane]) == float(done), where
    inst = np.asarray(state.obs["instance"][s_lane]).astype(int)
    np.testing.assert_array_equal(w.vis_pixels, np.bincount(inst.ravel(), minlength=E + 1)[1:])
    if w.last_target >= 0:
        assert cls[w.last_target] > 0, where


def to_host(state):
    """The parts of a batched state the checks read, as numpy (one transfer)."""
    world, qpos, done, inst = jax.device_get((state.pipeline_state.world,
                                              state.pipeline_state.data.qpos, state.done,
                                              state.obs["instance"]))
    return types.SimpleNamespace(
        pipeline_state=types.SimpleNamespace(world=world, data=types.SimpleNamespace(qpos=qpos)),
        done=done, obs={"instance": inst})


def check_visible(sim, host, seen, pos, s_lane):
    """``visible_in_reach`` of env ``s_lane`` is what its last frame shows within reach, less
    what is shut in a closed receptacle (distances within 0.1 mm of the reach not judged)."""
    w = sim.world(host, s_lane)
    s = int(w.scene)
    q = sim.qpos(host, s_lane)
    cls = sim.tab.ent_class[s]
    dist = camera_distance(sim, s, q, pos)
    want = (w.vis_pixels > 0) & (dist <= sim.cfg.reach) & ~enclosed(sim, s, w) & (cls > 0)
    sure = np.abs(dist - sim.cfg.reach) > 1e-4
    np.testing.assert_array_equal(seen[s_lane][sure], want[sure])


def random_run(sim, seed: int, n_steps: int) -> dict:
    """Runs biased random actions with auto-reset and checks the invariants after each step."""
    rng = np.random.default_rng(seed)
    seeds = iter(range(seed * 1000, seed * 1000 + 10_000))
    scenes = np.arange(B)
    state = sim.reset(scenes, [next(seeds) for _ in range(B)])
    counts = [[0, 0] for _ in range(B)]
    successes = {a: 0 for a in INTERACTIONS}
    pos = sim.positions(state)
    for s in range(B):
        check_invariants(sim, to_host(state), pos[s], s, counts[s])
    host = to_host(state)
    for _ in range(n_steps):
        acts = choose_actions(rng, sim, host, pos)
        before, seen = host, visible_in_reach(sim, state)
        for s in range(B):
            check_visible(sim, before, seen, pos[s], s)
        state = sim.step(state, acts)
        host = to_host(state)
        pos = sim.positions(state)
        for s in range(B):
            w = sim.world(host, s)
            fail = F(int(w.last_failure))
            counts[s][0] += 1
            counts[s][1] += fail != F.NONE
            a = int(acts[s, 0])
            if fail == F.NONE and a in successes:
                successes[a] += 1
                t = int(w.last_target)
                assert sim.tab.ent_class[int(w.scene), t] == acts[s, 1]
                assert seen[s, t], "an interaction on what was not visible within reach"
            if fail == F.NONE and a == A.PICKUP:
                assert w.held == w.last_target
                was = sim.world(before, s)
                assert not enclosed(sim, int(w.scene), was)[w.held], (
                    f"{sim.names[int(w.scene)]}: picked up out of a closed receptacle")
            if fail == F.NONE and a == A.PUT:
                held = int(sim.world(before, s).held)
                assert w.parent[held] == w.last_target and w.held == -1
            check_invariants(sim, host, pos[s], s, counts[s])
        # finished episodes start again (same scene, a fresh seed)
        done = np.asarray(state.done) > 0
        if done.any():
            fresh = sim.reset(scenes, [next(seeds) for _ in range(B)])
            state = jax.tree_util.tree_map(
                lambda new, old, done=done: jnp.where(
                    jnp.reshape(done, (B,) + (1,) * (old.ndim - 1)), new, old), fresh, state)
            for s in np.nonzero(done)[0]:
                counts[s] = [0, 0]
            host = to_host(state)
            pos = sim.positions(state)
    return successes


@settings(max_examples=6, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2**20))
def test_invariants_under_random_actions(sim, seed):
    successes = random_run(sim, seed, 50)
    assert sum(successes.values()) >= 10, successes


def test_long_random_run_exercises_every_interaction(sim):
    successes = random_run(sim, 12345, 300)
    for a in (A.PICKUP, A.PUT, A.OPEN, A.CLOSE, A.TOGGLE_ON, A.TOGGLE_OFF):
        assert successes[a] > 0, (a.name, successes)
