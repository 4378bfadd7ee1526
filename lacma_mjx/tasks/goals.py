"""ALFRED goal conditions, counted from the env's world state inside jit.

Conditions are over classes, as ALFRED checks them: "an apple is in a fridge" holds for any
apple in any fridge. Counts per task type (ALFRED's ``goal_conditions_met``), plus one when the
task needs the object sliced:

- pick_and_place_simple: the object is in the receptacle (1).
- pick_two_obj_and_place: two objects in the receptacle (2; one counts 1).
- look_at_obj_in_light: the object is held; a lamp of the class is on and visible (2).
  ALFRED's checker asks for a lamp with ``isToggled and visible``; AI2-THOR's ``visible`` flag
  means in view within its visibility distance (1.5 m), so "visible" here is the env's
  ``HouseEnv.visible_in_reach`` in the agent's final frame: shown in the frame (or, with
  ``render=False``, inside the view cone and not shut in a closed receptacle) and within
  ``EnvConfig.reach`` (1.5 m) of the camera, the rule interactions target by.
- pick_{clean,heat,cool}_then_place_in_recep: an object in the receptacle; an object cleaned
  (heated, cooled); one object both (3).
- pick_and_place_with_movable_recep: an object in the movable receptacle; the movable
  receptacle in the receptacle; both for one pair (3).
- sliced variants: an object of the class is sliced (+1), and only sliced objects count for
  the conditions above.

SR = all conditions met; GC = met / total (micro-averaged over episodes by the evaluator).
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
from flax import struct

from lacma_mjx.scenes import catalog
from lacma_mjx.sim.env import parent_classes
from lacma_mjx.tasks.spec import TaskSpec

TASK_INDEX = {t: k for k, t in enumerate(catalog.TASK_TYPES)}
SIMPLE, TWO, LOOK, CLEAN, HEAT, COOL, MOVABLE = range(7)


@struct.dataclass
class TaskArrays:
    """A task as jnp scalars (stackable over envs): task type index and target classes (0: none)."""

    task_type: jax.Array
    object: jax.Array
    parent: jax.Array
    toggle: jax.Array
    mrecep: jax.Array
    sliced: jax.Array

    @classmethod
    def from_spec(cls, task: TaskSpec) -> TaskArrays:
        def cid(name):
            return jnp.int32(catalog.class_id(name) if name else 0)

        return cls(task_type=jnp.int32(TASK_INDEX[task.task_type]), object=cid(task.object),
                   parent=cid(task.parent), toggle=cid(task.toggle), mrecep=cid(task.mrecep),
                   sliced=jnp.bool_(task.sliced))

    @classmethod
    def stack(cls, tasks: list[TaskSpec]) -> TaskArrays:
        arrays = [cls.from_spec(t) for t in tasks]
        return jax.tree_util.tree_map(lambda *x: jnp.stack(x), *arrays)


def goal_conditions(task: TaskArrays, world, ent_class: jax.Array,
                    visible: jax.Array | None = None) -> tuple[jax.Array, jax.Array]:
    """(satisfied, total) goal conditions of one env's task in its current world state.

    Args:
      task: the env's task.
      world: the env's ``WorldState``.
      ent_class: (E,) class id of every entity of the env's scene.
      visible: (E,) bool, what the agent sees within reach now
        (``HouseEnv.visible_in_reach(data, world, tab)``): the lamp of look_at_obj_in_light
        must be among it. None (a caller without the agent's view) counts a switched-on lamp
        anywhere in the room, which is looser than ALFRED.
    """
    parent = world.parent
    pcls = parent_classes(parent, ent_class)
    is_obj = (ent_class == task.object) & (ent_class > 0)
    usable = is_obj & (world.is_sliced | ~task.sliced)
    in_recep = usable & (pcls == task.parent)
    n_in = jnp.sum(in_recep)
    sliced_ok = jnp.any(is_obj & world.is_sliced)

    held = jnp.any(usable & (jnp.arange(ent_class.shape[0]) == world.held))
    seen = jnp.ones_like(world.is_on) if visible is None else visible
    lamp_on = jnp.any((ent_class == task.toggle) & (ent_class > 0) & world.is_on & seen)

    changed = jnp.where(task.task_type == CLEAN, world.is_clean,
                        jnp.where(task.task_type == HEAT, world.is_hot, world.is_cold))
    state_any = jnp.any(usable & changed)
    state_placed = jnp.any(in_recep & changed)

    # movable receptacle: object -> mrecep -> receptacle
    is_m = (ent_class == task.mrecep) & (ent_class > 0)
    m_in_recep = is_m & (pcls == task.parent)
    obj_in_m = usable & (pcls == task.mrecep)
    chain = jnp.any(obj_in_m & m_in_recep[jnp.maximum(parent, 0)] & (parent >= 0))

    i32 = jnp.int32
    sat = jnp.select(
        [task.task_type == SIMPLE, task.task_type == TWO, task.task_type == LOOK,
         task.task_type == MOVABLE],
        [(n_in > 0).astype(i32), jnp.minimum(n_in, 2).astype(i32),
         held.astype(i32) + lamp_on.astype(i32),
         jnp.any(obj_in_m).astype(i32) + jnp.any(m_in_recep).astype(i32) + chain.astype(i32)],
        (n_in > 0).astype(i32) + state_any.astype(i32) + state_placed.astype(i32))
    base = jnp.asarray([1, 2, 2, 3, 3, 3, 3], i32)[task.task_type]
    sl = task.sliced.astype(i32)
    return sat + sl * sliced_ok.astype(i32), base + sl
