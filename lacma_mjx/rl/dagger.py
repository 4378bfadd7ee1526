"""DAgger's data collection: the learner acts in ``TaskEnv``, the batched expert labels every
state it visits, planned from that state.

One round (``DaggerCollector.collect``) rolls the current policy out on train tasks in the
batched env of PPO (``rl.env.TaskEnv``: tasks in a shuffled pool order, capped auto-reset,
the transformer on its history window through ``rl.policy.ActorCritic``). At every step of
every env the expert (``tasks.expert.Expert.act``) gives its action for the state as it is;
the action executed is the expert's with probability ``beta`` and the learner's otherwise.

**The expert from any state.** While the executed actions are the expert's own and succeed,
its program runs on as in a demonstration (so with ``beta = 1`` a round reproduces the
stored demonstrations exactly). After a step where another action was executed, or an
action failed, the expert restarts from the world the learner left: the sub-goal the reward
tracker (``rl.reward``) shows as current picks the op (``expert.resume_op``: that sub-goal's
first op, or the walk before an interaction sub-goal), nothing is planned yet, so its
navigation is planned afresh from the agent's pose, what is held and what is open, toggled
or sliced now. The label of a state is therefore the expert's own plan from a reset to it.

**States it cannot recover from** are labelled with a reason (``REASONS``): its planning
failed (no view pose of the target, no path, a walk too long), the object the plan holds at
this op was put down ("lost") or another object is held, the object to slice is already
sliced before its sub-goal, or the expert's own action failed there. The env is then sent a
Stop, and the episode is kept up to that state: everything before it replays exactly and is
labelled; the state and what follows are dropped from training and counted per reason.

What a round returns per finished episode is what ``episode_record`` turns into a store
episode: the executed actions (which replay bit-exactly in the store's env), the expert's
labels, which of the two acted, the label's sub-goal index, the tracked sub-goal, and the
digests of its frames.
"""

from __future__ import annotations

import collections
import time
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.data.generate import FrameDigests
from lacma_mjx.rl.env import TaskEnv
from lacma_mjx.rl.policy import FRAME_KEYS, ActorCritic
from lacma_mjx.sim.actions import ACTION_NAMES, Action, Failure
from lacma_mjx.tasks import expert as X
from lacma_mjx.tasks import plan as planning
from lacma_mjx.tasks.spec import TaskSpec

# why a state is not labelled (0: it is); the first three are the expert's planning errors
REASONS = ("ok", "no view pose of the target", "no path to a view pose",
           "navigation took too long", "lost: the object the plan holds was put down",
           "holds an object the plan does not", "sliced before its sub-goal",
           "the expert's own action failed")
OK, NO_VIEW_POSE, NO_PATH, NAV_TIMEOUT, LOST, WRONG_HELD, SLICED, EXPERT_FAILED = range(8)
MA_SETS = ("paper", "lacma_code")  # the label sets the demonstrations carry


class DaggerError(ValueError):
    """Episodes that cannot be DAgger tasks (their plan differs from the stored one)."""


@struct.dataclass
class Programs:
    """The expert programs of a pool's episodes (leading axis: the episode, as
    ``TaskPool.task_index`` numbers them), with what the plan holds before each op
    (``held`` [N, MAX_OPS], class id, 0: nothing) and the op slicing the task's object and
    that object (``slice_op`` / ``slice_entity``, -1 where the task slices nothing)."""

    prog: X.Program
    held: jax.Array
    slice_op: jax.Array
    slice_entity: jax.Array


def held_before(ops: Sequence[planning.Op]) -> np.ndarray:
    """(MAX_OPS,) class the plan holds before each op: a Pickup takes its class into the
    hand, a Put empties it."""
    out = np.zeros(planning.MAX_OPS, np.int32)
    held = 0
    for k, op in enumerate(ops):
        out[k] = held
        if op.kind == planning.ACT and op.action == Action.PICKUP:
            held = op.target_class
        elif op.kind == planning.ACT and op.action == Action.PUT:
            held = 0
    out[len(ops):] = held
    return out


def build_programs(episodes: Sequence[Mapping], specs: Mapping[str, Any]) -> Programs:
    """The programs of stored ``episodes`` re-planned from their tasks (``plan.plan_task``,
    as the generator planned them); ``specs``: scene name -> ``SceneSpec``."""
    progs, held, slice_op, slice_ent = [], [], [], []
    for ep in episodes:
        task = TaskSpec.from_json(ep["task"])
        subgoals, ops = planning.plan_task(specs[ep["scene"]], task)
        if len(subgoals) != len(ep["subgoals"]):
            raise DaggerError(f"episode {ep['episode_id']!r}: its task plans {len(subgoals)} "
                              f"sub-goals, the episode stores {len(ep['subgoals'])}")
        progs.append(planning.ops_array(ops))
        held.append(held_before(ops))
        k = [i for i, op in enumerate(ops) if op.kind == planning.ACT
             and op.action == Action.SLICE]
        slice_op.append(k[0] if k else -1)
        slice_ent.append(task.objects[0] if k else -1)
    return Programs(prog=X.Program.stack(progs), held=jnp.asarray(np.stack(held)),
                    slice_op=jnp.asarray(slice_op, jnp.int32),
                    slice_entity=jnp.asarray(slice_ent, jnp.int32))


def beta_schedule(beta0: float, decay: float, rounds: int) -> list[float]:
    """beta_k = beta0 x decay^k: the probability that the expert's action is executed."""
    return [float(beta0 * decay ** k) for k in range(rounds)]


class DaggerCollector:
    """The jitted DAgger unroll over a ``TaskEnv`` and the host loop that turns it into
    finished episodes (see the module docstring).

    ``episodes``: the stored demonstrations the env's pool was built from (the pool's
    ``task_index`` numbers them); ``sample``: the learner samples its action (else argmax);
    ``unroll``: env steps per device call; ``hash_frames``: bring every frame to the host
    for the episodes' frame digests (what a replay is checked against)."""

    def __init__(self, env: TaskEnv, ac: ActorCritic, episodes: Sequence[Mapping], *,
                 sample: bool = True, unroll: int = 8, hash_frames: bool = True,
                 plan_chunk: int | None = None):
        if unroll < 1:
            raise ValueError(f"unroll must be >= 1, got {unroll}")
        self.env, self.ac = env, ac
        self.episodes = list(episodes)
        specs = {s.name: s.spec for s in env.house.scenes.scenes}
        self.programs = build_programs(self.episodes, specs)
        self.expert = X.Expert(env.house, plan_chunk)
        self.sample, self.unroll, self.hash_frames = bool(sample), int(unroll), bool(hash_frames)
        self._reset = jax.jit(self._start)
        self._unroll = jax.jit(self._unroll_steps)

    # ------------------------------------------------------------------ device
    def _start(self, order: jax.Array) -> tuple:
        b = self.env.config.num_envs
        state = self.env.reset_rows(order[jnp.arange(b) % order.shape[0]], order)
        z = jnp.zeros(b, bool)
        return state, self.expert.init(b), z, z

    def _unrecoverable(self, es: X.ExpertState, world, ep: jax.Array) -> jax.Array:
        """[B] reason code (``REASONS``) of each env's state after the expert's ``act``."""
        p = self.programs
        ent_class = self.env.ent_class[world.scene]  # [B, E]
        rows = jnp.arange(ep.shape[0])
        held = jnp.where(world.held >= 0, ent_class[rows, jnp.maximum(world.held, 0)], 0)
        expected = p.held[ep, es.ptr]
        s_op, s_ent = p.slice_op[ep], p.slice_entity[ep]
        sliced = (s_op >= 0) & (es.ptr <= s_op) & world.is_sliced[rows, jnp.maximum(s_ent, 0)]
        return jnp.select(
            [es.error == X.NO_VIEW_POSE, es.error == X.UNREACHABLE, es.error == X.NAV_TIMEOUT,
             (held != expected) & (held == 0), held != expected, sliced],
            [NO_VIEW_POSE, NO_PATH, NAV_TIMEOUT, LOST, WRONG_HELD, SLICED], OK).astype(jnp.int32)

    def _step(self, params: Any, carry: tuple, key: jax.Array, beta: jax.Array
              ) -> tuple[tuple, dict]:
        """One env step of every env: label, mix, step, auto-reset (module docstring)."""
        env, expert = self.env, self.expert
        state, es, deviated, force_stop = carry
        info = state.info
        sim = state.pipeline_state
        waiting = info["waiting"]
        valid = ~waiting
        ep = env.pool.task_index[info["task"]]
        prog = jax.tree_util.tree_map(lambda x: x[ep], self.programs.prog)
        tracked = info["tracker"].subgoal
        new_ep = state.obs["count"] == 0
        es = expert.restart(es, prog, jnp.zeros_like(tracked), new_ep & valid)
        replan = deviated & ~new_ep & valid
        es = expert.restart(es, prog, jax.vmap(X.resume_op)(prog, tracked), replan)
        planned_before = es.planned
        es, label, label_sg = expert.act(sim, es, prog, waiting)
        plans = valid & (es.planned >= 0) & (es.planned != planned_before)
        reason = jnp.where(force_stop & ~new_ep, EXPERT_FAILED,
                           self._unrecoverable(es, sim.world, ep))
        reason = jnp.where(valid, reason, OK)
        k_learn, k_mix = jax.random.split(key)
        dist = self.ac.dist.create_dist(self.ac(params, state.obs)["logits"])
        learner = dist.sample(k_learn) if self.sample else dist.mode()
        expert_turn = jax.random.uniform(k_mix, waiting.shape) < beta
        stop = reason != OK
        stop_action = jnp.asarray([Action.STOP, 0], jnp.int32)
        executed = jnp.where(stop[:, None], stop_action,
                             jnp.where(expert_turn[:, None], label, learner)).astype(jnp.int32)
        nxt, finished = env.transition(state, executed)
        failed = nxt.pipeline_state.world.last_failure != Failure.NONE
        same = jnp.all(executed == label, axis=-1)
        ended = nxt.done > 0
        expert_failed = valid & ~stop & same & failed
        reason = jnp.where(expert_failed, EXPERT_FAILED, reason)
        nstate = env._auto_reset(nxt, finished)
        rec = {"valid": valid, "task": info["task"], "count": state.obs["count"],
               "executed": executed, "label": label, "label_subgoal": label_sg,
               "tracked": tracked, "expert_acted": valid & ~stop & expert_turn,
               "replanned": replan | (new_ep & valid), "plans": plans, "reason": reason,
               "done": ended, "truncation": nxt.info["truncation"] > 0,
               "success": nxt.info["ep_success"] > 0, "gc": nxt.info["ep_gc"],
               "started": finished & ~nstate.info["waiting"], "draws": info["draws"]}
        if self.hash_frames:
            rec["frame_before"] = {f: state.obs[f][:, -1] for f in FRAME_KEYS}
            rec["frame_after"] = {f: nxt.obs[f][:, -1] for f in FRAME_KEYS}
        carry = (nstate, es, valid & (~same | failed), expert_failed & ~ended)
        return carry, rec

    def _unroll_steps(self, params: Any, carry: tuple, key: jax.Array, beta: jax.Array
                      ) -> tuple[tuple, dict]:
        def body(c, k):
            return self._step(params, c, k, beta)

        return jax.lax.scan(body, carry, jax.random.split(key, self.unroll))

    # ------------------------------------------------------------------ host
    def collect(self, params: Any, order: np.ndarray, n_episodes: int, beta: float,
                key: jax.Array, *, on_unroll: Callable[[int], None] | None = None,
                should_stop: Callable[[], bool] | None = None) -> tuple[list[dict], dict]:
        """Runs the policy ``params`` (``{"model", "value"}`` as ``ActorCritic`` takes them)
        until the first ``n_episodes`` tasks of the pool ``order`` (a permutation of the pool
        rows) have finished; returns (their raw episodes in draw order, counts).

        ``on_unroll(finished)`` is called after every device call (progress);
        ``should_stop()`` true ends the round early (an interrupt): the episodes returned are
        then incomplete and must not be stored."""
        b = self.env.config.num_envs
        order = jnp.asarray(order, jnp.int32)
        if order.shape != (self.env.pool.size,):
            raise ValueError(f"order must be a permutation of the {self.env.pool.size} pool "
                             f"rows, got shape {order.shape}")
        # every input committed to the device, as the unroll's outputs are: a carry of
        # uncommitted arrays (a reset from host data) would compile the unroll a second time
        dev = jax.devices()[0]
        params = jax.device_put(params, dev)
        carry = jax.device_put(self._reset(jax.device_put(order, dev)), dev)
        beta_arr = jax.device_put(jnp.float32(beta), dev)
        draw_of = np.arange(b)
        draws = b
        buffers: list[list[dict]] = [[] for _ in range(b)]
        done: dict[int, dict] = {}
        counts: collections.Counter = collections.Counter()
        t_device = 0.0
        calls = 0
        while len(done) < n_episodes:
            if should_stop is not None and should_stop():
                break
            t0 = time.perf_counter()
            carry, recs = self._unroll(params, carry,
                                       jax.device_put(jax.random.fold_in(key, calls), dev),
                                       beta_arr)
            recs = jax.device_get(recs)
            t_device += time.perf_counter() - t0
            if calls == 0:  # the first call compiles (or loads the compiled program)
                counts["first_call_s"] = t_device
                counts["first_call_steps"] = int(recs["valid"].sum())
                counts["first_call_plans"] = int(recs["plans"].sum())
            calls += 1
            for t in range(self.unroll):
                r = {k: (v[t] if not isinstance(v, dict) else {f: a[t] for f, a in v.items()})
                     for k, v in recs.items()}
                counts["plans"] += int(r["plans"].sum())
                counts["env_steps"] += int(r["valid"].sum())
                for e in np.nonzero(r["valid"])[0]:
                    buffers[e].append(_step_row(r, e))
                    if r["done"][e]:
                        if draw_of[e] < n_episodes and draw_of[e] not in done:
                            done[int(draw_of[e])] = self._finish(buffers[e], r, e)
                        buffers[e] = []
                if int(r["draws"]) != draws:
                    raise RuntimeError(f"draw bookkeeping: env says {int(r['draws'])}, "
                                       f"host {draws}")
                for e in np.nonzero(r["started"])[0]:
                    draw_of[e] = draws
                    draws += 1
            if on_unroll is not None:
                on_unroll(len(done))
        counts["device_s"] = t_device
        counts["device_calls"] = calls
        return [dict(done[d], draw=d) for d in sorted(done)], dict(counts)

    def _finish(self, steps: list[dict], r: Mapping, e: int) -> dict:
        """A finished episode from its buffered steps: the part before the first unlabelled
        state, its end, its frame digests."""
        reasons = [s["reason"] for s in steps]
        cut = next((t for t, x in enumerate(reasons) if x != OK), None)
        kept = steps if cut is None else steps[:cut]
        last = steps[-1]
        if cut is not None:
            end = "cut"
        elif last["executed"][0] == Action.STOP:
            end = "stop"
        elif last["truncation"]:
            end = "max_steps"
        else:
            end = "failures"
        raw = {"row": int(steps[0]["task"]), "steps": kept, "end": end,
               "reason": REASONS[reasons[cut]] if cut is not None else None,
               "success": bool(r["success"][e]) and cut is None, "gc": float(r["gc"][e])}
        if self.hash_frames and kept:
            digests = FrameDigests()
            digests.update(steps[0]["frame_before"])
            for s in kept:
                digests.update(s["frame_after"])
            raw["digests"] = digests.hexdigests()
        for s in steps:
            s.pop("frame_before", None)
            s.pop("frame_after", None)
        return raw


def _step_row(r: Mapping, e: int) -> dict:
    """Env ``e``'s entries of one step's record (host scalars; frames kept for hashing)."""
    row = {k: r[k][e] for k in ("label_subgoal", "tracked", "truncation")}
    row.update(executed=(int(r["executed"][e, 0]), int(r["executed"][e, 1])),
               label=(int(r["label"][e, 0]), int(r["label"][e, 1])),
               expert_acted=bool(r["expert_acted"][e]), replanned=bool(r["replanned"][e]),
               reason=int(r["reason"][e]), task=int(r["task"][e]))
    if "frame_before" in r:
        row["frame_before"] = {f: r["frame_before"][f][e] for f in FRAME_KEYS}
        row["frame_after"] = {f: r["frame_after"][f][e] for f in FRAME_KEYS}
    return row


def episode_record(raw: Mapping, source: Mapping, split: str, round_index: int,
                   beta: float) -> dict | None:
    """The store episode of a collected one (None: no labelled step). ``actions`` /
    ``targets`` are what was executed (they replay in the store's env), ``expert_actions`` /
    ``expert_targets`` the labels; ``subgoal_index`` the labels' sub-goals (kept
    non-decreasing, as the format asks), ``meta_actions`` labelled on the expert's label
    sequence. Language, task, scene and start state are the source demonstration's."""
    steps = raw["steps"]
    if not steps:
        return None
    s = len(source["subgoals"])
    sub = np.maximum.accumulate(np.clip([int(x["label_subgoal"]) for x in steps], 0, s - 1))
    labels = [x["label"] for x in steps]
    names = [ACTION_NAMES[a] for a, _ in labels]
    metas = {}
    for set_name in MA_SETS:
        lab = ma.label_trajectory(names, [int(k) for k in sub], set_name)
        metas[set_name] = {"labels": lab.class_ids, "boundaries": lab.boundaries}
    ep = {"episode_id": f"{split}-{raw['draw']:05d}", "split": split,
          "scene": source["scene"], "task": source["task"],
          "reset_seed": source["reset_seed"], "start_pose": source["start_pose"],
          "actions": [x["executed"][0] for x in steps],
          "targets": [x["executed"][1] for x in steps],
          "subgoal_index": [int(k) for k in sub], "subgoals": source["subgoals"],
          "meta_actions": metas, "annotations": source["annotations"],
          "expert_actions": [a for a, _ in labels], "expert_targets": [c for _, c in labels],
          "expert_acted": [x["expert_acted"] for x in steps],
          "expert_replanned": [x["replanned"] for x in steps],
          "tracked_subgoal": [int(x["tracked"]) for x in steps],
          "source_episode": source["episode_id"], "dagger_round": int(round_index),
          "beta": float(beta), "end": raw["end"], "unlabelled_reason": raw["reason"],
          "success": bool(raw["success"]), "goal_condition_rate": float(raw["gc"])}
    if "digests" in raw:
        ep.update(raw["digests"])
    return ep


def training_view(ep: Mapping) -> dict:
    """A stored DAgger episode as an imitation sample: the frames of the executed steps,
    the expert's labels as the actions (the batch contract's one action sequence, so the
    previous-action input of a step is the previous label, not the executed action)."""
    return {**ep, "actions": list(ep["expert_actions"]), "targets": list(ep["expert_targets"])}


def round_summary(raws: Sequence[Mapping], records: Sequence[Mapping | None],
                  counts: Mapping, beta: float) -> dict:
    """Counts of a round for logs and results: episodes, labelled steps, who acted, how
    often the learner chose the expert's action, unlabelled states per reason, plans."""
    steps = [s for r in raws for s in r["steps"]]
    learner = [s for s in steps if not s["expert_acted"]]
    agree = sum(s["executed"] == s["label"] for s in learner)
    cut = collections.Counter(r["reason"] for r in raws if r["reason"])
    ends = collections.Counter(r["end"] for r in raws)
    device_s = float(counts.get("device_s", 0.0))
    # rates after the first device call (which compiles, or loads the compiled program)
    steady_s = device_s - float(counts.get("first_call_s", 0.0))
    steady_steps = int(counts.get("env_steps", 0)) - int(counts.get("first_call_steps", 0))
    steady_plans = int(counts.get("plans", 0)) - int(counts.get("first_call_plans", 0))
    kept = [r for r in records if r is not None]
    return {"beta": float(beta), "episodes": len(raws), "stored": len(kept),
            "empty": len(raws) - len(kept), "labelled_steps": len(steps),
            "env_steps": int(counts.get("env_steps", 0)),
            "expert_acted": sum(s["expert_acted"] for s in steps),
            "learner_acted": len(learner),
            "learner_agreement": agree / len(learner) if learner else None,
            "success": float(np.mean([r["success"] for r in raws])) if raws else 0.0,
            "unlabelled": {k: int(cut.get(k, 0)) for k in REASONS[1:]},
            "ends": dict(sorted(ends.items())), "expert_plans": int(counts.get("plans", 0)),
            "device_s": round(device_s, 3),
            "first_call_s": round(float(counts.get("first_call_s", 0.0)), 3),
            "plans_per_s": steady_plans / steady_s if steady_s > 0 else None,
            "labels_per_s": steady_steps / steady_s if steady_s > 0 else None}
