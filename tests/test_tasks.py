"""Tasks: resolution and sampling, sub-goal plans, goal conditions, the grid planner."""

from __future__ import annotations

import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes.loader import load_scene
from lacma_mjx.sim.actions import Action
from lacma_mjx.tasks import goals, navigation, sampler
from lacma_mjx.tasks import plan as planning
from lacma_mjx.tasks.spec import InfeasibleTask, Subgoal, TaskSpec

ROOT = pathlib.Path(__file__).resolve().parents[1]
NAMES = ("kitchen_000", "living_room_000", "bedroom_000", "bathroom_000")


@pytest.fixture(scope="module")
def specs():
    return {n: load_scene(ROOT / "scenes_xml" / f"{n}.xml").spec for n in NAMES}


def test_every_room_poses_every_task_type_of_its_room(specs):
    for name, spec in specs.items():
        types = {t.task_type for t in sampler.feasible_tasks(spec)}
        want = {t for t in catalog.TASK_TYPES if spec.room_type in catalog.TASK_ROOMS[t]}
        assert types == want, (name, want - types)


def test_resolved_tasks_are_consistent(specs):
    for spec in specs.values():
        for t in sampler.feasible_tasks(spec):
            ents = spec.entities
            assert all(ents[o].category == t.object for o in t.objects)
            if t.parent:
                assert ents[t.parent_entity].category == t.parent
            if t.mrecep:
                assert ents[t.mrecep_entity].category == t.mrecep
            if t.sliced:
                assert ents[t.knife_entity].category in catalog.SLICING_TOOLS
            # the goal is not met at the start
            assert all(ents[ents[o].parent].category != t.parent for o in t.objects
                       if ents[o].parent >= 0)
            assert sampler.resolve_task(spec, t) == t  # resolving is idempotent
            assert TaskSpec.from_json(t.to_json()) == t


def test_sampler_is_seeded_and_mixes_types(specs):
    spec = specs["kitchen_000"]
    a = [sampler.sample_task(spec, np.random.default_rng(s)) for s in range(30)]
    b = [sampler.sample_task(spec, np.random.default_rng(s)) for s in range(30)]
    assert a == b
    assert len({t.task_type for t in a}) >= 5
    assert any(t.sliced for t in a)


@pytest.mark.parametrize("task,reason", [
    (dict(task_type="look_at_obj_in_light", object="Apple", toggle="DeskLamp"),
     "not posed in kitchen"),
    (dict(task_type="pick_and_place_simple", object="Pillow", parent="CounterTop"), "no Pillow"),
    (dict(task_type="pick_and_place_simple", object="Apple", parent="Apple"),
     "not a furniture receptacle"),
    (dict(task_type="pick_and_place_simple", object="Fridge", parent="CounterTop"),
     "not pickupable"),
    (dict(task_type="pick_and_place_simple", object="Mug", parent="CounterTop", sliced=True),
     "not sliceable"),
    (dict(task_type="pick_heat_then_place_in_recep", object="Knife", parent="CounterTop"),
     "cannot be heat"),
    (dict(task_type="pick_heat_then_place_in_recep", object="Apple", parent="Fridge"),
     "cool the heated object"),
    (dict(task_type="pick_cool_then_place_in_recep", object="Apple", parent="Fridge"),
     "trivial"),
    (dict(task_type="pick_and_place_simple", object="Apple"), "needs parent"),
    (dict(task_type="pick_two_obj_and_place", object="Apple", parent="Fridge", sliced=True),
     "not posed"),
])
def test_infeasible_tasks_name_the_reason(specs, task, reason):
    with pytest.raises(InfeasibleTask, match=reason):
        sampler.resolve_task(specs["kitchen_000"], TaskSpec(scene="kitchen_000", **task))


def test_bad_spec_fields_are_rejected():
    with pytest.raises(InfeasibleTask, match="unknown task type"):
        TaskSpec("pick_and_juggle", "k", "Apple")
    with pytest.raises(InfeasibleTask, match="unknown object category 'Apel'"):
        TaskSpec("pick_and_place_simple", "k", "Apel", parent="Fridge")
    with pytest.raises(ValueError, match="unknown sub-goal kind"):
        Subgoal("Teleport", "Apple")
    with pytest.raises(ValueError, match="receptacle only for PutObject"):
        Subgoal("PickupObject", "Apple", receptacle="Fridge")


def first_task(spec, task_type: str, sliced: bool = False) -> TaskSpec:
    """The first feasible task of a type (deterministic: feasible_tasks is ordered)."""
    return next(t for t in sampler.feasible_tasks(spec, task_type) if t.sliced == sliced)


def test_plans_follow_alfred_composition(specs):
    spec = specs["kitchen_000"]
    heat = first_task(spec, "pick_heat_then_place_in_recep")
    subgoals, ops = planning.plan_task(spec, heat)
    kinds = [s.kind for s in subgoals]
    assert kinds == ["GotoLocation", "PickupObject", "GotoLocation", "HeatObject",
                     "GotoLocation", "PutObject"]
    assert subgoals[-1].alfred() == f"PutObject({heat.object.lower()},{heat.parent.lower()})"
    heat_ops = [o.action for o in ops if o.subgoal == 3]
    A = Action
    assert heat_ops == [A.OPEN, A.PUT, A.CLOSE, A.TOGGLE_ON, A.TOGGLE_OFF, A.OPEN, A.PICKUP,
                        A.CLOSE]
    assert ops[-1].kind == planning.STOP and ops[-1].subgoal == len(subgoals) - 1
    # every sub-goal has ops; NAV ops only in GotoLocation; ops ordered by sub-goal
    assert [o.subgoal for o in ops] == sorted(o.subgoal for o in ops)
    assert {o.subgoal for o in ops} == set(range(len(subgoals)))
    for o in ops:
        assert (o.kind == planning.NAV) == (subgoals[o.subgoal].kind == "GotoLocation")

    cool = first_task(spec, "pick_cool_then_place_in_recep", sliced=True)
    subgoals, ops = planning.plan_task(spec, cool)
    assert [s.kind for s in subgoals][:6] == ["GotoLocation", "PickupObject", "GotoLocation",
                                             "SliceObject", "PutObject", "PickupObject"]
    assert subgoals[1].target in catalog.SLICING_TOOLS
    arr = planning.ops_array(ops)
    assert arr["kind"].shape == (planning.MAX_OPS,)
    assert (arr["kind"][len(ops):] == planning.END).all()


def test_goal_conditions_hand_worked(sim):
    """Counts as ALFRED: heat = placed + heated + heated-and-placed (+ sliced)."""
    s = sim.scene("kitchen_000")
    state = sim.place(s, (1.0, 1.0, 0.0))
    world = jax.tree_util.tree_map(lambda x: jnp.asarray(x)[0], state.pipeline_state.world)
    cls = jnp.asarray(sim.tab.ent_class[s])
    apple = sim.entity(s, "Apple")
    table = sim.entity(s, "DiningTable")
    spec = TaskSpec("pick_heat_then_place_in_recep", "kitchen_000", "Apple",
                    parent="DiningTable", sliced=True)
    t = goals.TaskArrays.from_spec(spec)

    def gc(w):
        sat, tot = goals.goal_conditions(t, w, cls)
        return int(sat), int(tot)

    assert gc(world) == (0, 4)
    parent = world.parent.at[apple].set(table)
    assert gc(world.replace(parent=parent)) == (0, 4)  # not sliced: placing it doesn't count
    sliced = world.is_sliced.at[apple].set(True)
    assert gc(world.replace(is_sliced=sliced)) == (1, 4)
    assert gc(world.replace(is_sliced=sliced, parent=parent)) == (2, 4)
    hot = world.is_hot.at[apple].set(True)
    assert gc(world.replace(is_sliced=sliced, is_hot=hot)) == (2, 4)
    assert gc(world.replace(is_sliced=sliced, is_hot=hot, parent=parent)) == (4, 4)

    two = goals.TaskArrays.from_spec(TaskSpec("pick_two_obj_and_place", "kitchen_000", "Apple",
                                              parent="DiningTable"))
    apples = sim.entities(s, "Apple")
    already = sum(int(world.parent[a]) == table for a in apples if a != apple)
    sat, tot = goals.goal_conditions(two, world.replace(parent=parent), cls)
    assert (int(sat), int(tot)) == (min(1 + already, 2), 2)
    others = world.parent
    for a in apples:
        others = others.at[a].set(table)
    assert int(goals.goal_conditions(two, world.replace(parent=others), cls)[0]) == min(
        len(apples), 2)


def test_goal_conditions_look_and_movable(sim):
    s = sim.scene("bedroom_000")
    state = sim.place(s, (1.0, 1.0, 0.0))
    world = jax.tree_util.tree_map(lambda x: jnp.asarray(x)[0], state.pipeline_state.world)
    cls = jnp.asarray(sim.tab.ent_class[s])
    book, lamp = sim.entity(s, "Book"), sim.entity(s, "DeskLamp")
    look = goals.TaskArrays.from_spec(TaskSpec("look_at_obj_in_light", "bedroom_000", "Book",
                                               toggle="DeskLamp"))
    on = world.is_on.at[lamp].set(True)
    assert [int(x) for x in goals.goal_conditions(look, world, cls)] == [0, 2]
    assert [int(x) for x in goals.goal_conditions(look, world.replace(is_on=on), cls)] == [1, 2]
    held = world.replace(is_on=on, held=jnp.int32(book), parent=world.parent.at[book].set(-2))
    assert [int(x) for x in goals.goal_conditions(look, held, cls)] == [2, 2]

    mug, desk = sim.entity(s, "Mug"), sim.entity(s, "Desk")
    pencil = sim.entity(s, "Pencil")
    mov = goals.TaskArrays.from_spec(TaskSpec("pick_and_place_with_movable_recep", "bedroom_000",
                                              "Pencil", parent="Desk", mrecep="Mug"))
    p = world.parent.at[pencil].set(mug)
    assert [int(x) for x in goals.goal_conditions(mov, world.replace(parent=p), cls)] == [
        1 + int(sim.class_of(s, int(world.parent[mug])) == "Desk") * 2, 3]
    p = p.at[mug].set(desk)
    assert [int(x) for x in goals.goal_conditions(mov, world.replace(parent=p), cls)] == [3, 3]


def test_look_at_needs_the_lamp_visible_within_reach(sim):
    """ALFRED checks the lamp of look_at_obj_in_light as ``isToggled and visible``, and
    AI2-THOR's ``visible`` means in view within 1.5 m: through the goal checker
    (``generate.goal_checker``, the env's ``visible_in_reach`` in the agent's current frame), a
    lamp that is on counts only when the frame shows it within reach. The book is held
    throughout (set by hand, as the lamp's switch)."""
    from conftest import B, lane

    from lacma_mjx.data.generate import goal_checker
    from lacma_mjx.sim.env import HAND

    check = goal_checker(sim.env)
    s = sim.scene("bedroom_000")
    book, lamp = sim.entity(s, "Book"), sim.entity(s, "DeskLamp")
    spec = TaskSpec("look_at_obj_in_light", "bedroom_000", "Book", toggle="DeskLamp")
    look = goals.TaskArrays.stack([spec] * B)

    def gc(state, on=True):
        p = state.pipeline_state
        w = p.world
        w = w.replace(is_on=w.is_on.at[:, lamp].set(on), held=jnp.full_like(w.held, book),
                      parent=w.parent.at[:, book].set(HAND))
        sat, tot = check(look, p.replace(world=w))
        return [int(sat[0]), int(tot[0])]

    near = sim.start_at(s, lamp)
    assert near is not None
    assert gc(near) == [2, 2]
    assert gc(near, on=False) == [1, 2]
    away, _ = sim.run(near, [(int(Action.ROTATE_LEFT), 0)] * 2)  # the lamp behind the agent
    assert sim.world(away).vis_pixels[lamp] == 0
    assert gc(away) == [1, 2]
    far = sim.start_at(s, lamp, reach=4.0, min_dist=sim.cfg.reach + 0.3)  # in view, too far
    assert far is not None and sim.world(far).vis_pixels[lamp] > 0
    assert gc(far) == [1, 2]
    # a caller without the agent's view (visible=None) counts a lamp that is on anywhere
    w = jax.tree_util.tree_map(jnp.asarray, lane(away.pipeline_state.world))
    w = w.replace(is_on=w.is_on.at[lamp].set(True), held=jnp.int32(book),
                  parent=w.parent.at[book].set(HAND))
    cls = jnp.asarray(sim.tab.ent_class[s])
    assert [int(x) for x in goals.goal_conditions(goals.TaskArrays.from_spec(spec), w, cls)] == [
        2, 2]


def test_distance_field_hand_worked():
    """A 3x1 corridor: from (0, 0) facing +x, the goal (2, 0, +x) is 2 moves away."""
    free = jnp.asarray([[True], [True], [True]])
    cost = jnp.full((3, 1, 4), navigation.INF, jnp.int32).at[2, 0, 0].set(0)
    d = navigation.distance_field(free, cost)
    assert int(d[2, 0, 0]) == 0 and int(d[1, 0, 0]) == 1 and int(d[0, 0, 0]) == 2
    assert int(d[0, 0, 1]) == 3  # facing +y: turn right, then two moves
    assert int(d[0, 0, 2]) == 4  # facing -x: two turns, two moves
    assert int(navigation.next_action(d, free, 0, 0, 0)) == Action.MOVE_AHEAD
    assert int(navigation.next_action(d, free, 0, 0, 1)) == Action.ROTATE_RIGHT
    # a wall in the middle: unreachable
    blocked = free.at[1, 0].set(False)
    d = navigation.distance_field(blocked, cost)
    assert int(d[0, 0, 0]) >= navigation.INF


def test_distance_field_matches_bfs(sim):
    """On a real scene the JAX field equals a breadth-first search over the same graph."""
    s = sim.scene("living_room_000")
    free = navigation.free_grid(sim.env.scenes)[s]
    cells = sorted(sim.cells(s))
    goal = (cells[len(cells) // 2][0], cells[len(cells) // 2][1], 1)
    cost = np.full(free.shape + (4,), navigation.INF, np.int32)
    cost[goal[0] - 1, goal[1] - 1, goal[2]] = 0
    d = np.asarray(navigation.distance_field(jnp.asarray(free), jnp.asarray(cost)))
    for start in cells[:: max(1, len(cells) // 12)]:
        for h in range(4):
            path = sim.path(s, (start[0], start[1], h), goal)
            assert path is not None
            assert d[start[0] - 1, start[1] - 1, h] == len(path)


def test_actions_from_matches_bfs(sim):
    """Actions from one pose to every other (the distance field run backwards) equal BFS."""
    s = sim.scene("kitchen_000")
    free = jnp.asarray(navigation.free_grid(sim.env.scenes)[s])
    cells = sorted(sim.cells(s))
    start = (cells[len(cells) // 3][0], cells[len(cells) // 3][1], 2)
    d = np.asarray(navigation.actions_from(free, start[0] - 1, start[1] - 1, start[2]))
    for goal in cells[:: max(1, len(cells) // 10)]:
        for h in range(4):
            path = sim.path(s, start, (goal[0], goal[1], h))
            assert d[goal[0] - 1, goal[1] - 1, h] == len(path)


def test_window_render_is_the_env_frame(sim):
    """The expert's pre-render of a window of the frame shows exactly the env's own pixels,
    and ``project_box`` bounds every pixel of an entity."""
    from conftest import B, lane

    from lacma_mjx.sim.env import camera_pose

    env = sim.env
    cfg = env.config.camera
    ids = env._render_ids
    win = 8

    @jax.jit
    def window(data, world, r0, c0):
        model = env.scenes.model_for(world.scene)
        cam, mat = camera_pose(data.qpos, world.pitch)
        return navigation.window_entities(
            env._render_kind, data.geom_xpos[ids], data.geom_xmat[ids], model.geom_size[ids],
            env._render_entity, cam, mat, jnp.int32(r0), jnp.int32(c0), cfg, win)

    @jax.jit
    def rects(data, world):
        tab = env.scenes.tables.take(world.scene)
        lo, hi = env._entity_world_boxes(data, world, tab)
        cam, mat = camera_pose(data.qpos, world.pitch)
        return jax.vmap(lambda a, b: navigation.project_box(cam, mat, a, b, cfg))(lo, hi)

    state = sim.reset(range(B), range(B))
    shown = 0
    for b in range(B):
        data = lane(state.pipeline_state.data, b)
        world = lane(state.pipeline_state.world, b)
        inst = np.asarray(state.obs["instance"])[b].astype(int) - 1
        for r0, c0 in [(0, 0), (cfg.height - win, cfg.width - win), (5, 11), (12, 3)]:
            got = np.asarray(window(data, world, r0, c0)).reshape(win, win)
            np.testing.assert_array_equal(got, inst[r0:r0 + win, c0:c0 + win])
        (rect, meets) = (np.asarray(x) for x in rects(data, world))
        for e in np.unique(inst[inst >= 0]):
            rows, cols = np.nonzero(inst == e)
            assert meets[e]
            assert rect[e, 0] - 1 <= rows.min() and rows.max() <= rect[e, 2] + 1, e
            assert rect[e, 1] - 1 <= cols.min() and cols.max() <= rect[e, 3] + 1, e
            shown += 1
    assert shown >= 8


def test_objects_out_of_sight_in_their_receptacle_are_not_posed():
    """A cup at the back of a cabinet's bottom shelf is within reach only from cells whose
    sight line crosses the cabinet's top panel: tasks with it are rejected, with the reason
    (the expert used to give up on them, "no view pose of the target"). Where another
    instance stands in the open, that one is used; a cup in a cabinet that can be seen once
    it is open is still posed."""
    def spec(name):
        return load_scene(ROOT / "scenes_xml" / f"{name}.xml").spec

    hidden = spec("kitchen_017")
    cup = hidden.entities[32]
    assert cup.category == "Cup" and hidden.entities[cup.parent].category == "Cabinet"
    assert not sampler.seen_when_open(hidden, cup)
    with pytest.raises(InfeasibleTask, match="no Cup in sight and reach once its receptacle"):
        sampler.resolve_task(hidden, TaskSpec("pick_and_place_simple", "kitchen_017", "Cup",
                                              parent="CounterTop"))
    two = spec("kitchen_042")  # one mug hidden in a cabinet, one on a shelf
    assert not sampler.seen_when_open(two, two.entities[18])
    t = sampler.resolve_task(two, TaskSpec("pick_and_place_simple", "kitchen_042", "Mug",
                                           parent="Drawer"))
    assert t.objects == (33,)
    seen = spec("kitchen_032")
    cup = seen.entities[32]
    assert seen.entities[cup.parent].category == "Cabinet"
    assert sampler.seen_when_open(seen, cup)
    t = sampler.resolve_task(seen, TaskSpec("pick_and_place_simple", "kitchen_032", "Cup",
                                            parent="Drawer"))
    assert t.objects == (32,)
