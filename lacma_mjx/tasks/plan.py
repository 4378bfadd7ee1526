"""Sub-goal plans of the 7 task types and the expert program they compile to.

``plan_task`` turns a resolved ``TaskSpec`` into ALFRED's high-level plan (``Subgoal`` list)
and a flat *expert program*: a list of ``Op``, each either NAV (walk to a view pose of an
entity), ACT (one interaction: action id + target class) or STOP, tagged with the index of the
sub-goal it belongs to. The low-level composition of each sub-goal follows ALFRED's expert:

- PickupObject: Pickup, or Open / Pickup / Close when the object is in a closed receptacle.
- PutObject: Put, or Open / Put / Close into a closed receptacle.
- CleanObject: Put in the sink, ToggleOn / ToggleOff the faucet, Pickup.
- HeatObject: Open, Put, Close, ToggleOn, ToggleOff, Open, Pickup, Close (microwave).
- CoolObject: Open, Put, Close, Open, Pickup, Close (fridge).
- ToggleObject: ToggleOn; SliceObject: Slice.
GotoLocation's ``target`` is the place walked to as ALFRED names it (the receptacle holding
the next object, or the object / appliance itself); its NAV op aims at the entity the next
interaction needs in view (the object itself when it stands in the open, else its container).
The final Stop belongs to the last sub-goal.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import spec as sp
from lacma_mjx.sim.actions import Action
from lacma_mjx.tasks.sampler import faucet_of
from lacma_mjx.tasks.spec import NO_ENTITY, Subgoal, TaskSpec

NAV, ACT, STOP, END = 0, 1, 2, 3
MAX_OPS = 48


@dataclasses.dataclass(frozen=True)
class Op:
    """One step of the expert program (see the module docstring)."""

    kind: int
    subgoal: int
    action: int = -1
    target_class: int = 0
    entity: int = NO_ENTITY  # NAV: entity to get in view
    entity2: int = NO_ENTITY  # NAV: a second entity that must be in view too (the faucet)
    avoid_parent: int = 0  # NAV: class id; re-aim at another instance if the entity is in one
    # NAV: the ops that follow at the same pose put the held object into ``put_into`` and then
    # pick up ``pick_after`` (heat / cool / clean, a movable receptacle, the knife after
    # slicing): the view pose must show ``pick_after`` once that is done
    put_into: int = NO_ENTITY
    pick_after: int = NO_ENTITY


class _Builder:
    def __init__(self, scene: sp.SceneSpec):
        self.scene = scene
        self.subgoals: list[Subgoal] = []
        self.ops: list[Op] = []

    def cls(self, e: int) -> int:
        return catalog.class_id(self.scene.entities[e].category)

    def name(self, e: int) -> str:
        return self.scene.entities[e].category

    def container(self, e: int) -> int | None:
        """The closed-interior receptacle an object starts in (None if in the open)."""
        p = self.scene.entities[e].parent
        if p >= 0 and self.scene.entities[p].cat.openable:
            return p
        return None

    def subgoal(self, sg: Subgoal, ops: list[tuple]) -> None:
        k = len(self.subgoals)
        self.subgoals.append(sg)
        for op in ops:
            self.ops.append(Op(op[0], k, *op[1:]))

    def goto_object(self, e: int, avoid_parent: int = 0, put_into: int = NO_ENTITY,
                    pick_after: int = NO_ENTITY) -> None:
        """Walk to where object ``e`` is (ALFRED names the receptacle it stands on)."""
        place = self.scene.entities[e].parent
        if place < 0:  # on the floor: go to the object itself
            place = e
        # aim at the object even inside a closed fridge: it must be in view once that is open
        self.subgoal(Subgoal("GotoLocation", self.name(place), entity=place),
                     [(NAV, -1, 0, e, NO_ENTITY, avoid_parent, put_into, pick_after)])

    def goto(self, e: int, also: int = NO_ENTITY, put_into: int = NO_ENTITY,
             pick_after: int = NO_ENTITY) -> None:
        self.subgoal(Subgoal("GotoLocation", self.name(e), entity=e),
                     [(NAV, -1, 0, e, also, 0, put_into, pick_after)])

    def pickup(self, e: int) -> None:
        holder = self.container(e)
        ops = [(ACT, Action.PICKUP, self.cls(e))]
        if holder is not None:
            ops = [(ACT, Action.OPEN, self.cls(holder))] + ops + [
                (ACT, Action.CLOSE, self.cls(holder))]
        self.subgoal(Subgoal("PickupObject", self.name(e), entity=e), ops)

    def put(self, obj: int, recep: int) -> None:
        ops = [(ACT, Action.PUT, self.cls(recep))]
        if self.scene.entities[recep].cat.openable:
            ops = [(ACT, Action.OPEN, self.cls(recep))] + ops + [
                (ACT, Action.CLOSE, self.cls(recep))]
        self.subgoal(Subgoal("PutObject", self.name(obj), self.name(recep), entity=obj,
                             receptacle_entity=recep), ops)

    def interaction(self, kind: str, e: int, target: int, actions: list[int]) -> None:
        c = self.cls(target)
        self.subgoal(Subgoal(kind, self.name(e), entity=e), [(ACT, a, c) for a in actions])


def plan_task(scene: sp.SceneSpec, task: TaskSpec) -> tuple[list[Subgoal], list[Op]]:
    """ALFRED sub-goals and the expert program of a resolved task (see ``resolve_task``)."""
    if not task.objects:
        raise ValueError("plan_task needs a resolved task (sampler.resolve_task)")
    b = _Builder(scene)
    tt = task.task_type
    obj = task.objects[0]
    oc = b.cls(obj)
    if task.sliced:
        knife = task.knife_entity
        b.goto_object(knife)
        b.pickup(knife)
        b.goto_object(obj, put_into=task.knife_drop_entity, pick_after=obj)
        b.interaction("SliceObject", obj, obj, [Action.SLICE])
        b.put(knife, task.knife_drop_entity)
        b.pickup(obj)
    else:
        b.goto_object(obj)
        b.pickup(obj)
    if tt == "pick_and_place_simple":
        b.goto(task.parent_entity)
        b.put(obj, task.parent_entity)
    elif tt == "pick_two_obj_and_place":
        b.goto(task.parent_entity)
        b.put(obj, task.parent_entity)
        second = task.objects[1]
        b.goto_object(second, avoid_parent=catalog.class_id(task.parent))
        b.pickup(second)
        b.goto(task.parent_entity)
        b.put(second, task.parent_entity)
    elif tt == "look_at_obj_in_light":
        b.goto(task.toggle_entity)
        b.interaction("ToggleObject", task.toggle_entity, task.toggle_entity, [Action.TOGGLE_ON])
    elif tt == "pick_and_place_with_movable_recep":
        m = task.mrecep_entity
        b.goto(m, put_into=m, pick_after=m)
        b.put(obj, m)
        b.pickup(m)
        b.goto(task.parent_entity)
        b.put(m, task.parent_entity)
    else:
        app = task.appliance_entity
        A = Action
        if tt == "pick_clean_then_place_in_recep":
            faucet = faucet_of(scene, app)
            b.goto(app, also=faucet, put_into=app, pick_after=obj)
            fc = b.cls(faucet)
            sink = b.cls(app)
            b.subgoal(Subgoal("CleanObject", b.name(obj), entity=obj),
                      [(ACT, A.PUT, sink), (ACT, A.TOGGLE_ON, fc), (ACT, A.TOGGLE_OFF, fc),
                       (ACT, A.PICKUP, oc)])
        elif tt == "pick_heat_then_place_in_recep":
            b.goto(app, put_into=app, pick_after=obj)
            mc = b.cls(app)
            b.subgoal(Subgoal("HeatObject", b.name(obj), entity=obj),
                      [(ACT, A.OPEN, mc), (ACT, A.PUT, mc), (ACT, A.CLOSE, mc),
                       (ACT, A.TOGGLE_ON, mc), (ACT, A.TOGGLE_OFF, mc), (ACT, A.OPEN, mc),
                       (ACT, A.PICKUP, oc), (ACT, A.CLOSE, mc)])
        else:
            b.goto(app, put_into=app, pick_after=obj)
            fc = b.cls(app)
            b.subgoal(Subgoal("CoolObject", b.name(obj), entity=obj),
                      [(ACT, A.OPEN, fc), (ACT, A.PUT, fc), (ACT, A.CLOSE, fc),
                       (ACT, A.OPEN, fc), (ACT, A.PICKUP, oc), (ACT, A.CLOSE, fc)])
        b.goto(task.parent_entity)
        b.put(obj, task.parent_entity)
    b.ops.append(Op(STOP, len(b.subgoals) - 1, Action.STOP))
    if len(b.ops) > MAX_OPS:
        raise ValueError(f"plan of {len(b.ops)} ops exceeds MAX_OPS={MAX_OPS}")
    return b.subgoals, b.ops


def ops_array(ops: list[Op]) -> dict[str, np.ndarray]:
    """The program as fixed-length int32 arrays (padded with END), for the batched expert."""
    n = MAX_OPS
    out = {k: np.zeros(n, np.int32) for k in ("kind", "subgoal", "action", "target_class",
                                              "entity", "entity2", "avoid_parent", "put_into",
                                              "pick_after")}
    out["kind"][:] = END
    for k in ("entity", "entity2", "put_into", "pick_after"):
        out[k][:] = NO_ENTITY
    for k, op in enumerate(ops):
        for f in out:
            out[f][k] = getattr(op, f)
    out["subgoal"][len(ops):] = ops[-1].subgoal
    return out
