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
