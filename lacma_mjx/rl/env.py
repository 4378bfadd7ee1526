"""``TaskEnv``: a batched brax ``Env`` of ALFRED tasks over ``HouseEnv``, for on-policy RL.

``reset(rng)`` starts ``num_envs`` episodes on tasks of a ``TaskPool``; ``step(state, action)``
steps every env at once (``action`` [B, 2] int32 (action, class) pairs), pays ALFRED's dense
reward (``lacma_mjx.rl.reward``, every term in ``state.info["terms"]``) and resets finished
episodes onto the next tasks, inside jit, so a batch keeps stepping different houses.

- **Tasks** are drawn in a fixed shuffled order of the pool (``order``, from the reset's rng),
  one after another, so the tasks running at once are distinct while the pool is larger than
  the batch, and every task comes up equally often.
- **Resets are capped**: at most ``reset_slots`` finished envs are reset per step (the rest
  wait, frozen, and their transitions carry ``info["valid"] = 0``): a reset renders a frame,
  so resetting every env at every step would double a step's cost, while episodes of ~50
  steps finish about ``num_envs / 50`` envs a step.
- **History**: the transformer reads the last ``window`` frames and previous actions of the
  episode. Brax's acting code passes only ``obs`` to a policy and keeps no recurrent state,
  so the history travels in the state, as MuJoCo Playground keeps its frame stacks: ``obs``
  holds right-aligned windows (the current frame last) ``rgb`` [B, K, H, W, 3] uint8,
  ``depth`` [B, K, H, W] float16 (as the frame cache stores it), ``seg`` [B, K, H, W] uint8
  (class ids), ``actions`` [B, K] (the action taken at each step of the window; the current
  step's is a placeholder the model cannot see), ``count`` [B] (steps so far in the episode),
  the task's language (``lang``, ``lang_mask``, ``instr_index``, ``instr_mask``), the tracked
  ``subgoal`` and the ``task_index``.
- **Episodes** end as ``HouseEnv``'s do: Stop, ``max_steps`` actions (a time limit:
  ``info["truncation"] = 1``) or ``max_failures`` failed actions.

Per finished episode, ``info`` carries its return, length, success and goal conditions
(``ep_*``, read where ``done`` is 1), for logging.
"""

from __future__ import annotations

import dataclasses
from typing import Any

import jax
import jax.numpy as jnp
from brax.envs.base import Env, State

from lacma_mjx.rl import reward as R
from lacma_mjx.rl.tasks import TaskPool
from lacma_mjx.sim.actions import NUM_ACTIONS, Failure
from lacma_mjx.sim.env import HouseEnv
from lacma_mjx.tasks import goals


@dataclasses.dataclass(frozen=True)
class TaskEnvConfig:
    """Batch and episode settings of ``TaskEnv``.

    ``max_steps``: the episode's time limit in training (ALFRED evaluates with 1000; shorter
    training episodes spend the batch on the parts of tasks an agent can still finish).
    ``window``: frames of history the policy sees (K). ``reset_slots``: most envs reset per
    step (0: ``max(1, num_envs // 8)``).
    """

    num_envs: int = 16
    max_steps: int = 200
    max_failures: int = 10
    window: int = 16
    reset_slots: int = 0
    reward: R.RewardConfig = R.RewardConfig()

    def slots(self) -> int:
        return min(self.num_envs, self.reset_slots or max(1, self.num_envs // 8))


class TaskEnv(Env):
    """ALFRED tasks of ``pool`` in ``house``'s scenes; see the module docstring."""

    def __init__(self, house: HouseEnv, pool: TaskPool, config: TaskEnvConfig = TaskEnvConfig()):
        if config.num_envs < 1 or config.window < 1 or config.max_steps < 1:
            raise ValueError(f"TaskEnvConfig needs num_envs, window, max_steps >= 1: {config}")
        self.config = config
        self.house = HouseEnv(house.scenes, dataclasses.replace(
            house.config, max_steps=config.max_steps, max_failures=config.max_failures))
        self.pool = pool
        self.ent_class = house.scenes.tables.ent_class  # [scenes, E]

    # ------------------------------------------------------------------ brax Env API
    @property
    def observation_size(self) -> dict[str, tuple[int, ...]]:
        k = self.config.window
        cam = self.house.config.camera
        return {"rgb": (k, cam.height, cam.width, 3), "depth": (k, cam.height, cam.width),
                "seg": (k, cam.height, cam.width), "actions": (k,)}

    @property
    def action_size(self) -> int:
        return NUM_ACTIONS

    @property
    def backend(self) -> str:
        return "mjx"

    def reset(self, rng: jax.Array) -> State:
        """``num_envs`` episodes on the first tasks of a pool order drawn from ``rng``."""
        b, n = self.config.num_envs, self.pool.size
        order = jax.random.permutation(rng, n).astype(jnp.int32)
        return self.reset_rows(order[jnp.arange(b) % n], order)

    def reset_rows(self, rows: jax.Array, order: jax.Array | None = None) -> State:
        """``num_envs`` episodes on the pool tasks ``rows`` [B]; later resets continue with
        ``order`` (default the pool's own order) after its first B entries."""
        b = self.config.num_envs
        if order is None:
            order = jnp.arange(self.pool.size, dtype=jnp.int32)
        rows = jnp.asarray(rows, jnp.int32)
        inner, obs, tracker = jax.vmap(self._start)(rows)
        zeros = jnp.zeros(b, jnp.float32)
        terms = {t: zeros for t in R.TERMS}
        info = {"task": rows, "tracker": tracker, "inner": inner.replace(pipeline_state=None),
                "order": order, "draws": jnp.int32(b), "valid": zeros, "truncation": zeros,
                "waiting": jnp.zeros(b, bool), "terms": terms, "running_return": zeros,
                "running_terms": terms, "ep_return": zeros, "ep_terms": terms,
                "ep_length": zeros, "ep_success": zeros, "ep_gc": zeros}
        return State(pipeline_state=inner.pipeline_state, obs=obs, reward=zeros, done=zeros,
                     metrics={}, info=info)

    def step(self, state: State, action: jax.Array) -> State:
        return self._auto_reset(*self.transition(state, action))

    def transition(self, state: State, action: jax.Array) -> tuple[State, jax.Array]:
        """``step`` before its auto-reset: (the state after the action, whose obs still show
        the frame it led to, even where the episode ended; the envs that are finished or
        waiting). ``step`` is ``_auto_reset`` of this."""
        cfg = self.config
        info = state.info
        action = jnp.asarray(action, jnp.int32)
        inner = info["inner"].replace(pipeline_state=state.pipeline_state)
        waiting = info["waiting"]
        valid = ~waiting
        nxt = jax.vmap(self.house._step)(inner, action)
        task = self.pool.take(info["task"])
        tracker, terms, goal = jax.vmap(self._reward)(
            task, info["tracker"], inner.pipeline_state, nxt.pipeline_state, action)
        terms = {k: jnp.where(valid, v, 0.0) for k, v in terms.items()}
        tracker = jax.tree_util.tree_map(lambda new, old: _where(valid, new, old), tracker,
                                         info["tracker"])
        reward = sum(terms.values())
        world = nxt.pipeline_state.world
        done = (nxt.done > 0) & valid
        timeout = (world.steps >= cfg.max_steps) & ~world.stopped & (
            world.failures < cfg.max_failures)
        obs = self._push(state.obs, nxt.obs, action[:, 0], valid, tracker.subgoal)
        ep_return = info["running_return"] + reward
        ep_terms = {k: info["running_terms"][k] + v for k, v in terms.items()}
        sat, tot = goal
        out_info = dict(info, inner=nxt.replace(pipeline_state=None), tracker=tracker,
                        valid=valid.astype(jnp.float32),
                        truncation=(done & timeout).astype(jnp.float32), terms=terms,
                        running_return=ep_return, running_terms=ep_terms,
                        ep_return=ep_return, ep_terms=ep_terms, ep_length=world.steps.astype(jnp.float32),
                        ep_success=(sat == tot).astype(jnp.float32),
                        ep_gc=sat.astype(jnp.float32) / jnp.maximum(tot, 1))
        out = State(pipeline_state=nxt.pipeline_state, obs=obs, reward=reward,
                    done=done.astype(jnp.float32), metrics={}, info=out_info)
        return out, waiting | done

    # ------------------------------------------------------------------ pieces
    def _start(self, row: jax.Array) -> tuple[State, dict, R.Tracker]:
        """One env's episode start on pool task ``row``: the inner state (without its
        pipeline state, which the outer state holds), the policy's obs, the tracker."""
        t = self.pool.take(row)
        key = jax.random.PRNGKey(t.reset_seed)
        inner = self.house.reset_to(t.scene, key, t.start_pose)
        k = self.config.window
        frame = _frame(inner.obs)
        obs = {name: jnp.zeros((k,) + v.shape, v.dtype).at[-1].set(v) for name, v in
               frame.items()}
        obs.update(actions=jnp.zeros(k, jnp.int32), count=jnp.int32(0), lang=t.lang,
                   lang_mask=t.lang_mask, instr_index=t.instr_index, instr_mask=t.instr_mask,
                   subgoal=jnp.int32(0), task_index=t.task_index)
        sim = inner.pipeline_state
        tab = self.house.scenes.tables.take(t.scene)
        _, why = self.house._choose_target(sim.data, sim.world, tab, t.sg_class[0])
        tracker = R.start_tracker(self.pool, t, sim.data.qpos, why == Failure.NONE)
        return inner, obs, tracker

    def _reward(self, task: TaskPool, tracker: R.Tracker, prev, sim, action):
        world = sim.world
        ent_class = self.ent_class[world.scene]
        tab = self.house.scenes.tables.take(world.scene)
        tracker, settled = R.settle_start(self.config.reward, self.pool, task, tracker,
                                          prev.data.qpos)
        k = jnp.clip(tracker.subgoal, 0, task.sg_class.shape[0] - 1)
        _, why = self.house._choose_target(sim.data, world, tab, task.sg_class[k])
        sat, tot = goals.goal_conditions(task.task, world, ent_class,
                                         self.house.visible_in_reach(sim.data, world, tab))
        tracker, terms = R.transition_reward(
            self.config.reward, self.pool, task, tracker, prev.world, world, sim.data.qpos,
            ent_class, action, why == Failure.NONE, sat == tot)
        terms["nav_reached"] = terms["nav_reached"] + settled
        return tracker, terms, (sat, tot)

    def _push(self, obs: dict, inner_obs: dict, action: jax.Array, valid: jax.Array,
              subgoal: jax.Array) -> dict:
        """The windows one step on: the action taken fills the last slot, then every window
        slides left and the new frame (and a placeholder action) enters at the end."""
        frame = _frame(inner_obs)
        out = dict(obs)
        acts = obs["actions"].at[:, -1].set(action)
        acts = jnp.roll(acts, -1, axis=1).at[:, -1].set(0)
        out["actions"] = jnp.where(valid[:, None], acts, obs["actions"])
        for name, v in frame.items():
            moved = jnp.roll(obs[name], -1, axis=1).at[:, -1].set(v)
            out[name] = _where(valid, moved, obs[name])
        out["count"] = jnp.where(valid, obs["count"] + 1, obs["count"])
        out["subgoal"] = subgoal
        return out

    def _auto_reset(self, state: State, finished: jax.Array) -> State:
        """Resets up to ``reset_slots`` finished envs onto the next tasks of the order; the
        others keep waiting (``info["waiting"]``)."""
        m = self.config.slots()
        info = state.info
        idx = jnp.argsort(~finished, stable=True)[:m].astype(jnp.int32)
        take = finished[idx]
        rank = jnp.cumsum(take.astype(jnp.int32)) - 1
        n = self.pool.size
        rows = info["order"][(info["draws"] + rank) % n]
        inner, obs, tracker = jax.vmap(self._start)(rows)

        def put(full, part):
            old = full[idx]
            return full.at[idx].set(_where(take, part, old))

        inner_all = info["inner"].replace(pipeline_state=state.pipeline_state)
        inner_all = jax.tree_util.tree_map(put, inner_all, inner)
        new_info = dict(info, inner=inner_all.replace(pipeline_state=None),
                        task=put(info["task"], rows),
                        tracker=jax.tree_util.tree_map(put, info["tracker"], tracker),
                        draws=info["draws"] + jnp.sum(take, dtype=jnp.int32),
                        waiting=finished.at[idx].set(finished[idx] & ~take),
                        running_return=put(info["running_return"], jnp.zeros(m)),
                        running_terms={k: put(v, jnp.zeros(m))
                                       for k, v in info["running_terms"].items()})
        return state.replace(pipeline_state=inner_all.pipeline_state,
                             obs=jax.tree_util.tree_map(put, state.obs, obs), info=new_info)


def _frame(inner_obs: dict) -> dict:
    """The frame arrays the model reads, in the frame cache's dtypes."""
    return {"rgb": inner_obs["rgb"], "depth": inner_obs["depth"].astype(jnp.float16),
            "seg": inner_obs["class"].astype(jnp.uint8)}


def _where(mask: jax.Array, a: Any, b: Any) -> Any:
    """``jnp.where`` with ``mask`` [B] broadcast over the trailing axes of ``a`` / ``b``."""
    return jnp.where(mask.reshape(mask.shape + (1,) * (a.ndim - mask.ndim)), a, b)
