"""ALFRED's dense reward, computed in jit from one env transition, with every term apart.

ALFRED's reward (``../shared/REFERENCE.md``; values are ``RewardConfig``'s defaults):

============================  =====================================================================
term                          when
============================  =====================================================================
``nav_progress``              during a GotoLocation sub-goal: 0.2 x the decrease of the shortest-path
                              distance (actions on the 0.25 m x 4-heading grid) to the pose where
                              the expert's walk for that sub-goal ended
``nav_reached``               +4 when a GotoLocation ends: an instance of the class the next
                              interaction acts on is visible within reach (the env would find a
                              target for it)
``interact_in_nav``           -0.5 for an interaction action during a GotoLocation (except a
                              successful CloseObject: the expert closes the fridge it just took
                              something from, or put something into, after that sub-goal ended)
``subgoal``                   an interaction sub-goal done: PickupObject +2, PutObject +2,
                              ToggleObject +1, SliceObject +1, Clean / Heat / CoolObject +2
``failed_interaction``        a failed interaction action during an interaction sub-goal, by the
                              action: Pickup -1, Put -1, Open -0.05, Close 0, ToggleOn / Off -1,
                              Slice -4
``invalid``                   -0.1 for any other failed action (a blocked MoveAhead, the pitch
                              limit, an invalid action or target)
``goal``                      +5 once, the first time every goal condition holds
``step_cost``                 -0.01 per step beyond the expert's length
============================  =====================================================================

When a sub-goal is done (checked on the world after each action; one sub-goal per step):

- GotoLocation: ``nav_reached``'s condition above; an episode that starts with its first
  target already in view within reach settles that walk before its first action;
- PickupObject: an object of the class is held; Clean / Heat / CoolObject: the held object is of
  the class and clean / hot / cold;
- PutObject: a successful PutObject of a held object of the class into a receptacle of the
  receptacle class; ToggleObject / SliceObject: a successful ToggleObjectOn / SliceObject on an
  entity of the class.

Sub-goal rewards can therefore be earned once each, in order: repeating an action earns
nothing. The tracker's current sub-goal also selects the step instruction the contrastive
auxiliary loss aligns the agent's state with.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
from flax import struct

from lacma_mjx.rl import tasks as T
from lacma_mjx.sim.actions import Action, Failure
from lacma_mjx.tasks.navigation import grid_pose

TERMS = ("nav_progress", "nav_reached", "interact_in_nav", "subgoal", "failed_interaction",
         "invalid", "goal", "step_cost")


@dataclasses.dataclass(frozen=True)
class RewardConfig:
    """Values of the reward terms (ALFRED's by default; see the module docstring)."""

    nav_progress: float = 0.2
    nav_reached: float = 4.0
    interact_in_nav: float = -0.5
    pickup: tuple[float, float] = (2.0, -1.0)
    put: tuple[float, float] = (2.0, -1.0)
    open: tuple[float, float] = (2.0, -0.05)
    close: tuple[float, float] = (1.0, 0.0)
    toggle: tuple[float, float] = (1.0, -1.0)
    slice: tuple[float, float] = (1.0, -4.0)
    clean_heat_cool: float = 2.0
    invalid: float = -0.1
    goal: float = 5.0
    step_cost: float = -0.01

    def to_json(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v
                for k, v in dataclasses.asdict(self).items()}

    @classmethod
    def from_json(cls, d: dict) -> RewardConfig:
        return cls(**{k: tuple(v) if isinstance(v, list) else v for k, v in d.items()})

    def subgoal_values(self) -> jax.Array:
        """Reward of finishing each sub-goal code (``tasks.GOTO`` ... ``tasks.CLOSE``)."""
        v = [0.0] * 10
        v[T.GOTO] = self.nav_reached
        v[T.PICKUP], v[T.PUT] = self.pickup[0], self.put[0]
        v[T.TOGGLE], v[T.SLICE] = self.toggle[0], self.slice[0]
        v[T.CLEAN] = v[T.HEAT] = v[T.COOL] = self.clean_heat_cool
        v[T.OPEN], v[T.CLOSE] = self.open[0], self.close[0]
        return jnp.asarray(v, jnp.float32)

    def failure_values(self) -> jax.Array:
        """Reward of a failed interaction action, by action id (0 for navigation actions)."""
        v = [0.0] * 13
        v[Action.PICKUP], v[Action.PUT] = self.pickup[1], self.put[1]
        v[Action.OPEN], v[Action.CLOSE] = self.open[1], self.close[1]
        v[Action.TOGGLE_ON] = v[Action.TOGGLE_OFF] = self.toggle[1]
        v[Action.SLICE] = self.slice[1]
        return jnp.asarray(v, jnp.float32)


@struct.dataclass
class Tracker:
    """Per-env progress through the task: current sub-goal, the walk's last distance, whether
    the goal bonus was paid, and ``at_target``: the episode's first sub-goal is a
    GotoLocation whose target was already in view within reach at the start (the expert then
    interacts at once), which the first transition settles."""

    subgoal: jax.Array
    distance: jax.Array
    goal_paid: jax.Array
    at_target: jax.Array


def distance_to_go(pool: T.TaskPool, task: T.TaskPool, k: jax.Array, qpos: jax.Array
                   ) -> jax.Array:
    """Actions to go from the agent's grid pose to the expert's end pose of sub-goal ``k``
    (0 when ``k`` is not a GotoLocation); poses off the grid or unreachable count as the
    field's largest finite value of that sub-goal."""
    row = task.sg_field[jnp.clip(k, 0, task.sg_field.shape[0] - 1)]
    field = pool.fields[jnp.maximum(row, 0)]
    gx, gy = field.shape[:2]
    i, j, h = (jnp.clip(x, 0, n - 1) for x, n in zip(grid_pose(qpos), (gx, gy, 4)))
    d = field[i, j, h].astype(jnp.int32)
    d = jnp.where(d >= T.FIELD_INF, pool.field_max[jnp.maximum(row, 0)], d)
    return jnp.where(row >= 0, d, 0)


def start_tracker(pool: T.TaskPool, task: T.TaskPool, qpos: jax.Array,
                  reachable: jax.Array) -> Tracker:
    """The tracker at an episode's start: sub-goal 0, its distance from the start pose;
    ``reachable``: sub-goal 0's class is visible within reach in the first frame."""
    k = jnp.int32(0)
    return Tracker(subgoal=k, distance=distance_to_go(pool, task, k, qpos),
                   goal_paid=jnp.bool_(False),
                   at_target=reachable & (task.sg_kind[0] == T.GOTO))


def settle_start(cfg: RewardConfig, pool: T.TaskPool, task: T.TaskPool, tr: Tracker,
                 qpos: jax.Array) -> tuple[Tracker, jax.Array]:
    """Before an episode's first action: a GotoLocation already done at the start
    (``Tracker.at_target``) ends here, paying ``nav_reached``, so the action is judged
    against the next sub-goal. Returns (tracker, that reward); ``qpos``: the pose before
    the action."""
    done = tr.at_target & (tr.subgoal == 0)
    k = tr.subgoal + done.astype(jnp.int32)
    return tr.replace(subgoal=k, at_target=jnp.bool_(False),
                      distance=jnp.where(done, distance_to_go(pool, task, k, qpos),
                                         tr.distance)), \
        jnp.where(done, cfg.nav_reached, 0.0)


def transition_reward(cfg: RewardConfig, pool: T.TaskPool, task: T.TaskPool, tr: Tracker,
                      prev_world, world, qpos: jax.Array, ent_class: jax.Array,
                      action: jax.Array, reachable: jax.Array, goal_met: jax.Array
                      ) -> tuple[Tracker, dict[str, jax.Array]]:
    """(new tracker, {term: reward}) of one transition of one env.

    ``prev_world`` / ``world``: the ``WorldState`` before / after the action; ``qpos``: the
    agent's pose after it; ``action``: the (action, class) pair taken; ``reachable``: an instance
    of the current sub-goal's class (``sg_class``) is visible within reach in the new frame
    (``HouseEnv._choose_target`` finds one); ``goal_met``: all goal conditions hold in ``world``.
    """
    g = task.sg_kind.shape[0]
    k = jnp.clip(tr.subgoal, 0, g - 1)
    in_task = tr.subgoal < task.num_subgoals
    kind = jnp.where(in_task, task.sg_kind[k], T.NO_SUBGOAL)
    cls, recep = task.sg_class[k], task.sg_recep[k]
    act = action[0]
    failure = world.last_failure
    ok = failure == Failure.NONE
    is_interaction = (act >= Action.PICKUP) & (act <= Action.SLICE)
    in_nav = kind == T.GOTO

    held = world.held
    held_cls = jnp.where(held >= 0, ent_class[jnp.maximum(held, 0)], 0)
    prev_held = prev_world.held
    prev_held_cls = jnp.where(prev_held >= 0, ent_class[jnp.maximum(prev_held, 0)], 0)
    target_cls = jnp.where(world.last_target >= 0,
                           ent_class[jnp.maximum(world.last_target, 0)], 0)
    h = jnp.maximum(held, 0)
    done_by_kind = jnp.stack([
        reachable,                                                        # GOTO
        (held >= 0) & (held_cls == cls),                                  # PICKUP
        ok & (act == Action.PUT) & (prev_held_cls == cls) & (target_cls == recep),  # PUT
        ok & (act == Action.TOGGLE_ON) & (target_cls == cls),             # TOGGLE
        ok & (act == Action.SLICE) & (target_cls == cls),                 # SLICE
        (held >= 0) & (held_cls == cls) & world.is_clean[h],              # CLEAN
        (held >= 0) & (held_cls == cls) & world.is_hot[h],                # HEAT
        (held >= 0) & (held_cls == cls) & world.is_cold[h],               # COOL
        ok & (act == Action.OPEN) & (target_cls == cls),                  # OPEN
        ok & (act == Action.CLOSE) & (target_cls == cls),                 # CLOSE
    ])
    sub_done = in_task & done_by_kind[jnp.clip(kind, 0, 9)]

    dist_now = distance_to_go(pool, task, k, qpos)
    nav_progress = jnp.where(in_nav, cfg.nav_progress * (tr.distance - dist_now), 0.0)
    values = cfg.subgoal_values()
    reached = jnp.where(sub_done & in_nav, values[T.GOTO], 0.0)
    subgoal = jnp.where(sub_done & ~in_nav, values[jnp.clip(kind, 0, 9)], 0.0)
    # a successful CloseObject in a walk closes what the last sub-goal opened (ALFRED's expert
    # picks up / puts into a fridge as Open, Pickup / Put, Close): not charged
    closing = ok & (act == Action.CLOSE)
    interact_in_nav = jnp.where(in_nav & is_interaction & ~closing, cfg.interact_in_nav, 0.0)
    failed = ~ok & (failure != Failure.EPISODE_OVER)
    failed_interaction = jnp.where(
        failed & is_interaction & ~in_nav,
        cfg.failure_values()[jnp.clip(act, 0, 12)], 0.0)
    # a failed interaction is priced by its own term (or by interact_in_nav during a walk)
    invalid = jnp.where(failed & ~is_interaction, cfg.invalid, 0.0)
    goal = jnp.where(goal_met & ~tr.goal_paid, cfg.goal, 0.0)
    step_cost = jnp.where(world.steps > task.expert_length, cfg.step_cost, 0.0)

    nxt = tr.subgoal + sub_done.astype(jnp.int32)
    tracker = Tracker(subgoal=nxt,
                      distance=jnp.where(sub_done, distance_to_go(pool, task, nxt, qpos),
                                         dist_now),
                      goal_paid=tr.goal_paid | goal_met, at_target=jnp.bool_(False))
    terms = {"nav_progress": nav_progress, "nav_reached": reached,
             "interact_in_nav": interact_in_nav, "subgoal": subgoal,
             "failed_interaction": failed_interaction, "invalid": invalid, "goal": goal,
             "step_cost": step_cost}
    return tracker, {k: v.astype(jnp.float32) for k, v in terms.items()}
