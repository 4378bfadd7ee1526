"""Batched closed-loop rollouts of an agent in the env, one record per stored episode.

Every env of a chunk is reset to its episode's start state (the scene, ``reset_seed`` and
``start_pose`` the expert started from, so the world is the demonstration's) and stepped until
the env says done: the agent issued Stop, took ``max_steps`` actions, or failed 10 actions
(E.T./ALFRED's protocol; failures are counted by the env). Then the goal conditions of the
episode's task are computed from the final world state and what the agent sees then, in jit
(``generate.goal_checker``, the same function the generator kept its episodes by). A chunk
always has ``batch_size`` envs, so one compile serves a whole split: the last chunk is padded
with copies of its first episode, whose results are dropped.

Agents (all step every env of the chunk at once):

- ``ModelAgent``: an exported ``LacmaModel`` run on a fixed-size history buffer (``window``
  frames and previous actions, ``step_mask`` = the steps so far), jitted over the batch; the
  action is the argmax (or a seeded sample) of the action logits at the current step, the
  interaction target the argmax of the object logits over classes 1.. (the env picks the
  instance of the class, as ALFRED/E.T. do with masks). Optional E.T. obstruction fix.
- ``ExpertAgent``: the batched expert (``tasks.expert``) re-planned from the episode's task;
  it reproduces the stored demonstrations (a sanity check of the evaluation path, ~100% SR).
- ``ReplayAgent``: the stored demonstration replayed action for action (reference paths).
- ``RandomAgent``: uniform random actions (Stop included) and random target classes (the
  floor, ~0% SR).

Agents are deterministic for their seed, per episode (random streams are keyed by the seed and
the episode id, not by the chunk), so results do not depend on which episodes share a chunk.
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import time
import zlib
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import flax.linen as nn
import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data import generate as gen_mod
from lacma_mjx.data.batches import L_BUCKET, S_BUCKET, bucket
from lacma_mjx.data.vocab import INSTR, encode_language
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import INTERACTIONS, NUM_ACTIONS, Action, Failure
from lacma_mjx.sim.env import HouseEnv, make_batched
from lacma_mjx.tasks import plan as planning
from lacma_mjx.tasks.spec import TaskSpec

MAX_STEPS = 1000  # ALFRED / E.T. evaluation
LANGUAGE_MODES = ("first", "held_out", "goal_only")
# the model runs on the history buffer's first 16, 32, 64, ... steps (one compile each), never
# on more than the steps so far need
MIN_SPAN = 16
END_STOP, END_FAILURES, END_MAX_STEPS = "stop", "max_failures", "max_steps"


class EvalError(ValueError):
    """Input evaluation cannot run on: another camera, an episode of an unknown scene, a
    window the model cannot hold; the message names the problem."""


def episode_key(episode_id: str) -> int:
    """A stable 32-bit key of an episode id (seeds per-episode random streams)."""
    return zlib.crc32(str(episode_id).encode("utf-8"))


# ------------------------------------------------------------------------------ the env


class EvalEnv:
    """The env of a store's generation config with its jitted batched reset / step, the goal
    checker and (lazily) the batched expert; compiled once, shared by all agents."""

    def __init__(self, env: HouseEnv, reset: Callable, step: Callable,
                 goals: Callable | None = None, expert: Any = None):
        self.env = env
        self.scenes = env.scenes
        self.names = list(env.scenes.names)
        self.specs = {s.name: s.spec for s in env.scenes.scenes}
        self.reset, self.step = reset, step
        self.goals = goals if goals is not None else gen_mod.goal_checker(env)
        self._expert = expert

    @classmethod
    def from_generator(cls, gen: gen_mod.Generator) -> EvalEnv:
        """Shares a ``Generator``'s env, compiled functions, goal checker and expert."""
        return cls(gen.env, gen._reset, gen._step, gen._goals, gen.expert)

    @classmethod
    def from_store(cls, store: Any, max_steps: int = MAX_STEPS,
                   scene_dir: str | None = None, target_rule: str = "pixels") -> EvalEnv:
        """The env the store's episodes were generated in (same scenes, camera, dirty-dish
        probability), with the episode limit at ``max_steps`` and interaction targets chosen
        by ``target_rule`` (``EnvConfig.target_rule``: the demonstrations' "pixels" or
        ALFRED's "alfred")."""
        from lacma_mjx.data.frames import Replayer

        rep = Replayer(store.config, scene_dir=scene_dir, store_root=store.root)
        env = rep.env
        if (env.config.max_steps, env.config.target_rule) != (max_steps, target_rule):
            env = HouseEnv(rep.scenes, dataclasses.replace(env.config, max_steps=max_steps,
                                                           target_rule=target_rule))
        reset, step = make_batched(env)
        return cls(env, reset, step)

    @property
    def camera(self) -> tuple[int, int]:
        """(height, width) of the egocentric frames."""
        cam = self.env.config.camera
        return int(cam.height), int(cam.width)

    @property
    def expert(self) -> Any:
        if self._expert is None:
            from lacma_mjx.tasks.expert import Expert

            self._expert = Expert(self.env)
        return self._expert

    def scene_index(self, episode: Mapping) -> int:
        try:
            return self.names.index(episode["scene"])
        except ValueError:
            raise EvalError(f"episode {episode['episode_id']!r}: scene {episode['scene']!r} is "
                            f"not among the {len(self.names)} scenes of the env") from None

    def reset_episodes(self, episodes: Sequence[Mapping]) -> Any:
        """Batched env state at the start of each episode (scene, reset seed, start pose)."""
        scenes = jnp.asarray([self.scene_index(ep) for ep in episodes], jnp.int32)
        keys = jnp.stack([jax.random.PRNGKey(int(ep["reset_seed"])) for ep in episodes])
        poses = jnp.asarray([ep["start_pose"] for ep in episodes], jnp.float32)
        return self.reset(scenes, keys, poses)


# ------------------------------------------------------------------------------ agents


class Agent:
    """An agent acting in every env of a chunk at once.

    ``prepare`` sees every episode of the split once (fixed input shapes, episodes it cannot
    evaluate); ``begin`` starts a chunk (``lanes``: its episodes, padding included); ``step``
    acts and steps the env, returning the new state and the (B, 2) (action, class) pairs.
    """

    name = "agent"

    def config(self) -> dict[str, Any]:
        """What determines this agent's records (compared on resume)."""
        return {"agent": self.name}

    def prepare(self, ctx: EvalEnv, episodes: Sequence[Mapping],
                max_steps: int = MAX_STEPS) -> dict[str, str]:
        """Called once with all the split's episodes (and the evaluation's step limit);
        returns {episode_id: why} of those to skip."""
        return {}

    def begin(self, ctx: EvalEnv, lanes: Sequence[Mapping], state: Any) -> None:
        raise NotImplementedError

    def act(self, ctx: EvalEnv, state: Any, t: int) -> Any:
        """(B, 2) int32 (action, target class) for every env."""
        raise NotImplementedError

    def step(self, ctx: EvalEnv, state: Any, t: int) -> tuple[Any, Any]:
        action = jnp.asarray(self.act(ctx, state, t), jnp.int32)
        return ctx.step(state, action), action

    def lane_info(self, b: int) -> dict[str, Any]:
        """Extra fields for the record of lane ``b`` of the current chunk."""
        return {}

    def step_info(self) -> dict[str, np.ndarray]:
        """Per-step traces of the last ``step`` ({name: (B,) array}), kept in the record's
        ``trace`` (e.g. the model's predicted meta-action and retrieved instruction)."""
        return {}


class RandomAgent(Agent):
    """Uniform random actions over all 13 (Stop included) and uniform target classes
    1..NUM_CLASSES-1 for interactions: the floor of the metrics."""

    name = "random"

    def __init__(self, seed: int = 0):
        self.seed = int(seed)

    def config(self) -> dict[str, Any]:
        return {"agent": self.name, "seed": self.seed}

    def begin(self, ctx: EvalEnv, lanes: Sequence[Mapping], state: Any) -> None:
        self._rngs = [np.random.default_rng([self.seed, episode_key(ep["episode_id"])])
                      for ep in lanes]

    def act(self, ctx: EvalEnv, state: Any, t: int) -> np.ndarray:
        out = np.zeros((len(self._rngs), 2), np.int32)
        for b, rng in enumerate(self._rngs):
            a, c = int(rng.integers(NUM_ACTIONS)), int(rng.integers(1, catalog.NUM_CLASSES))
            out[b] = a, (c if a in INTERACTIONS else 0)
        return out


class ExpertAgent(Agent):
    """The batched expert, re-planned from each episode's stored task (``plan.plan_task``)
    and run through the evaluation path; it should reproduce the demonstrations."""

    name = "expert"

    def begin(self, ctx: EvalEnv, lanes: Sequence[Mapping], state: Any) -> None:
        from lacma_mjx.tasks.expert import Program

        progs = []
        for ep in lanes:
            task = TaskSpec.from_json(ep["task"])
            _, ops = planning.plan_task(ctx.specs[ep["scene"]], task)
            progs.append(planning.ops_array(ops))
        self._prog = Program.stack(progs)
        self._es = ctx.expert.init(len(lanes))

    def step(self, ctx: EvalEnv, state: Any, t: int) -> tuple[Any, Any]:
        state, self._es, action, _ = ctx.expert._tick(state, self._es, self._prog)
        return state, action


def stop_padded_plan(lanes: Sequence[Mapping], horizon: int) -> np.ndarray:
    """(len(lanes), horizon, 2) int32 (action, target) per lane and step: each lane's
    ``actions`` / ``targets`` (an episode's or a record's), then Stop."""
    plan = np.zeros((len(lanes), horizon, 2), np.int32)
    plan[:, :, 0] = Action.STOP
    for b, lane in enumerate(lanes):
        k = len(lane["actions"])
        plan[b, :k, 0], plan[b, :k, 1] = lane["actions"], lane["targets"]
    return plan


class ReplayAgent(Agent):
    """Replays each episode's stored demonstration (``actions`` / ``targets``), then Stop:
    the expert's path through the evaluation path without re-planning (the reference path of
    the fidelity metrics; cheap videos of demonstrations)."""

    name = "replay"

    def begin(self, ctx: EvalEnv, lanes: Sequence[Mapping], state: Any) -> None:
        self._plan = stop_padded_plan(lanes, max(len(ep["actions"]) for ep in lanes) + 1)

    def act(self, ctx: EvalEnv, state: Any, t: int) -> np.ndarray:
        return self._plan[:, min(t, self._plan.shape[1] - 1)]


def obstruction_fix(action_logits: Any, actions: Any, last_action: Any, last_failure: Any
                    ) -> Any:
    """E.T.'s obstruction fix: where the previous action was a MoveAhead that failed and
    MoveAhead is predicted again, take the rotation (RotateLeft / RotateRight) of higher logit
    instead (RotateRight on a tie, as E.T.). Works on numpy and jax arrays ([..., A] logits,
    [...] actions / last action / last failure code)."""
    xp = jnp if isinstance(action_logits, jax.Array) else np
    blocked = (xp.asarray(last_action) == Action.MOVE_AHEAD) & (
        xp.asarray(last_failure) != Failure.NONE)
    left = action_logits[..., Action.ROTATE_LEFT] > action_logits[..., Action.ROTATE_RIGHT]
    rot = xp.where(left, int(Action.ROTATE_LEFT), int(Action.ROTATE_RIGHT))
    actions = xp.asarray(actions)
    return xp.where(blocked & (actions == Action.MOVE_AHEAD), rot, actions).astype(actions.dtype)


def select_annotation(episode: Mapping, mode: str) -> tuple[int | None, str | None]:
    """(annotation index, None) of the language used in ``mode``, or (None, why not).

    "first" and "goal_only" use annotation 0 (goal_only keeps its goal only); "held_out" the
    first annotation written from held-out templates."""
    anns = episode.get("annotations") or []
    if not anns:
        return None, "no annotations"
    if mode in ("first", "goal_only"):
        return 0, None
    if mode == "held_out":
        for k, a in enumerate(anns):
            if a.get("held_out"):
                return k, None
        return None, "no held-out annotation"
    raise EvalError(f"unknown language mode {mode!r}; expected one of {LANGUAGE_MODES}")


def encode_episode_language(vocab: Any, episode: Mapping, mode: str
                            ) -> tuple[np.ndarray, np.ndarray, int]:
    """(token ids, positions of the ``<<instr>>`` markers, annotation index) of an episode's
    language in ``mode``, as ``ImitationDataset`` encodes it. "goal_only" (instruction
    removal) is ``encode_language(goal, [])``: goal, ``<<goal>>``, ``<<stop>>``, no
    ``<<instr>>`` tokens (so ``instr_mask`` is all False)."""
    k, why = select_annotation(episode, mode)
    if k is None:
        raise EvalError(f"episode {episode['episode_id']!r}: {why}")
    ann = episode["annotations"][k]
    instructions = [] if mode == "goal_only" else list(ann["instructions"])
    ids, _ = encode_language(vocab, ann["goal"], instructions)
    ids = np.asarray(ids, np.int32)
    return ids, np.nonzero(ids == vocab.id(INSTR))[0].astype(np.int32), k


def _params_digest(params: Any) -> str:
    """sha256 over every parameter array (path, dtype, shape, bytes): which weights ran."""
    h = hashlib.sha256()
    for path, leaf in jax.tree_util.tree_flatten_with_path(params)[0]:
        a = np.asarray(leaf)
        h.update(f"{jax.tree_util.keystr(path)}|{a.dtype}|{a.shape}|".encode())
        h.update(np.ascontiguousarray(a).tobytes())
    return h.hexdigest()


@functools.lru_cache(maxsize=8)
def _policy_fn(cfg: Any, window: int, cache_frames: bool, sample: bool, temperature: float,
               fix: bool) -> Callable:
    """The jitted policy step for a model config and buffer size (cached, so every agent of
    one config shares its compile).

    ``fn(params, buf, obs, lang, count, last_action, last_failure, keys, span) -> (buf,
    action, target, action_logits, info)``: pushes the current frame into the history buffer
    (sliding it once full), runs the model on the buffer's first ``span`` steps (static:
    a bucket >= the steps so far, so early steps do not pay for the whole window; the model
    is causal and masks the rest, so the outputs are those of the whole buffer) with
    ``step_mask`` = steps so far, reads the logits at the current step and writes the
    chosen action into the buffer. ``info``: the predicted meta-action (``ma``, with an MA
    head) and the index of the episode's step instruction whose projection is closest to the
    step's (``retrieved``, -1 without step instructions; with the contrastive head).

    ``cache_frames``: the buffer holds each frame's visual embedding (computed once, by the
    model's own ``VisualEncoder`` and parameters) and the model's visual encoder is
    intercepted to return them; otherwise it holds the raw frames and the CNN reruns on the
    whole window every step (same outputs, for checking).
    """
    from lacma_mjx.model.transformer import LacmaModel, VisualEncoder

    model, vis = LacmaModel(cfg), VisualEncoder(cfg)
    size = cfg.image_size

    def push(x: jax.Array, new: jax.Array, count: jax.Array) -> jax.Array:
        b = x.shape[0]
        full = (count >= window).reshape((b,) + (1,) * (x.ndim - 1))
        x = jnp.where(full, jnp.roll(x, -1, axis=1), x)
        return x.at[jnp.arange(b), jnp.minimum(count, window - 1)].set(new.astype(x.dtype))

    def fn(params, buf, obs, lang, count, last_action, last_failure, keys, span):
        b = count.shape[0]
        rgb, seg = obs["rgb"], obs["class"].astype(jnp.uint8)
        depth = obs["depth"].astype(jnp.float16)  # as the frame cache stores it
        buf = dict(buf)
        if cache_frames:
            emb = vis.apply({"params": params["vis_enc"]}, rgb, depth, seg, False)
            buf["emb"] = push(buf["emb"], emb, count)
            frames = {"rgb": jnp.zeros((b, span, size, size, 3), jnp.uint8),
                      "depth": jnp.zeros((b, span, size, size), jnp.float16),
                      "seg": jnp.zeros((b, span, size, size), jnp.uint8)}  # unused (DCE)
        else:
            for k, v in (("rgb", rgb), ("depth", depth), ("seg", seg)):
                buf[k] = push(buf[k], v, count)
            frames = {k: buf[k][:, :span] for k in ("rgb", "depth", "seg")}
        buf["actions"] = push(buf["actions"], jnp.zeros(b, jnp.int32), count)
        pos = jnp.minimum(count, window - 1)
        batch = {**lang, **frames, "actions": buf["actions"][:, :span],
                 "step_mask": jnp.arange(span)[None] <= pos[:, None]}

        def intercept(next_fun, args, kwargs, context):
            if isinstance(context.module, VisualEncoder) and context.method_name == "__call__":
                return buf["emb"][:, :span]
            return next_fun(*args, **kwargs)

        if cache_frames:
            with nn.intercept_methods(intercept):
                out = model.apply({"params": params}, batch, train=False)
        else:
            out = model.apply({"params": params}, batch, train=False)
        rows = jnp.arange(b)
        logits = out["action_logits"][rows, pos]
        obj = out["object_logits"][rows, pos]
        if sample:
            step_keys = jax.vmap(jax.random.fold_in)(keys, count)
            action = jax.vmap(lambda k, lg: jax.random.categorical(k, lg / temperature))(
                step_keys, logits)
        else:
            action = jnp.argmax(logits, axis=-1)
        action = action.astype(jnp.int32)
        if fix:
            action = obstruction_fix(logits, action, last_action, last_failure)
        target = (jnp.argmax(obj[:, 1:], axis=-1) + 1).astype(jnp.int32)
        interact = (action >= Action.PICKUP) & (action <= Action.SLICE)
        target = jnp.where(interact, target, 0)
        buf["actions"] = buf["actions"].at[rows, pos].set(action)
        info = {}
        if "ma_logits" in out:  # the meta-action the model predicts at this step
            info["ma"] = jnp.argmax(out["ma_logits"][rows, pos], axis=-1).astype(jnp.int32)
        if "frame_proj" in out:  # the step instruction z^v_t is closest to (cosine)
            sims = jnp.einsum("bc,bsc->bs", out["frame_proj"][rows, pos], out["instr_proj"])
            sims = jnp.where(lang["instr_mask"], sims, -jnp.inf)
            info["retrieved"] = jnp.where(jnp.any(lang["instr_mask"], axis=1),
                                          jnp.argmax(sims, axis=-1), -1).astype(jnp.int32)
        return buf, action, target, logits, info

    return jax.jit(fn, static_argnames="span")


class ModelAgent(Agent):
    """A trained (exported) LACMA / E.T. model acting closed-loop.

    Args:
      model: ``train.checkpoints.LoadedModel``.
      language: "first" (annotation 0), "held_out" (the held-out-template annotation;
        episodes without one are skipped) or "goal_only" (annotation 0's goal, no step
        instructions: the paper's instruction-removal analysis).
      window: frames of history the model sees (default ``max_steps`` of the evaluation, set
        by ``prepare``): the buffer has this fixed size and slides once full, dropping the
        oldest frame and its action (the start token then stands before the oldest kept
        frame, which the model never saw in training). Each step runs the model on the
        buffer's first ``MIN_SPAN``, 2x, 4x, ... positions that cover the steps so far (one
        compile per span), so a long window costs only once episodes get long: attention over
        L + 2 * span tokens. Smaller windows are cheaper on long episodes but forget.
      obstruction_fix: E.T.'s fix (``obstruction_fix``).
      sample: sample actions from softmax(logits / temperature) instead of the argmax, with
        per-episode streams from ``seed``.
      cache_frames: keep per-frame visual embeddings instead of re-encoding the window
        (identical outputs; the CNN then runs on one frame per step).

    ``last_logits`` holds the action logits of the last step (after ``step``), for checks.
    """

    name = "model"

    def __init__(self, model: Any, *, language: str = "first", window: int | None = None,
                 obstruction_fix: bool = False, sample: bool = False, temperature: float = 1.0,
                 seed: int = 0, cache_frames: bool = True):
        if language not in LANGUAGE_MODES:
            raise EvalError(f"unknown language mode {language!r}; expected one of "
                            f"{LANGUAGE_MODES}")
        if window is not None and window < 1:
            raise EvalError(f"window must be >= 1, got {window}")
        if not temperature > 0:
            raise EvalError(f"temperature must be > 0, got {temperature}")
        self.model, self.cfg = model, model.config
        self.vocab = model.vocab
        self.language, self.window = language, window
        self.fix, self.sample, self.temperature = bool(obstruction_fix), bool(sample), temperature
        self.seed = int(seed)
        self.cache_frames = bool(cache_frames) and "vis_enc" in model.params
        self.params = jax.device_put(model.params)
        self._digest: str | None = None
        self._lang: dict[str, tuple[np.ndarray, np.ndarray, int]] = {}

    def config(self) -> dict[str, Any]:
        if self._digest is None:
            self._digest = _params_digest(self.model.params)
        return {"agent": self.name, "model_config": self.cfg.fingerprint,
                "params_sha256": self._digest, "vocab": self.vocab.fingerprint,
                "ma_set": self.model.ma_set, "language": self.language, "window": self.window,
                "obstruction_fix": self.fix, "sample": self.sample,
                "temperature": self.temperature if self.sample else None,
                "seed": self.seed if self.sample else None}

    def prepare(self, ctx: EvalEnv, episodes: Sequence[Mapping],
                max_steps: int = MAX_STEPS) -> dict[str, str]:
        h, w = ctx.camera
        size = self.cfg.image_size
        if (h, w) != (size, size):
            raise EvalError(f"the model takes {size}x{size} frames (image_size {size}) but the "
                            f"dataset's camera renders {h}x{w}: evaluate it on a dataset "
                            f"generated with --camera {size}")
        self._win = int(max_steps) if self.window is None else int(self.window)
        skipped = {}
        self._lang = {}
        for ep in episodes:
            k, why = select_annotation(ep, self.language)
            if k is None:
                skipped[ep["episode_id"]] = why
                continue
            self._lang[ep["episode_id"]] = encode_episode_language(self.vocab, ep, self.language)
        if not self._lang:
            raise EvalError(f"no episode has language for mode {self.language!r}")
        self.L = bucket(max(len(v[0]) for v in self._lang.values()), L_BUCKET)
        self.S = bucket(max(max(len(v[1]) for v in self._lang.values()), 1), S_BUCKET)
        if self.L + self._win > self.cfg.max_len:
            raise EvalError(f"language {self.L} + window {self._win} tokens exceed the "
                            f"model's max_len {self.cfg.max_len}: use a smaller --window")
        self._fn = _policy_fn(self.cfg, self._win, self.cache_frames, self.sample,
                              float(self.temperature), self.fix)
        return skipped

    def begin(self, ctx: EvalEnv, lanes: Sequence[Mapping], state: Any) -> None:
        b, win = len(lanes), self._win
        lang = {"lang": np.zeros((b, self.L), np.int32),
                "lang_mask": np.zeros((b, self.L), bool),
                "instr_index": np.zeros((b, self.S), np.int32),
                "instr_mask": np.zeros((b, self.S), bool)}
        self._ann = []
        for i, ep in enumerate(lanes):
            ids, instr, k = self._lang[ep["episode_id"]]
            lang["lang"][i, :len(ids)] = ids
            lang["lang_mask"][i, :len(ids)] = True
            lang["instr_index"][i, :len(instr)] = instr
            lang["instr_mask"][i, :len(instr)] = True
            self._ann.append(k)
        self._lang_dev = {k: jnp.asarray(v) for k, v in lang.items()}
        size = self.cfg.image_size
        buf = {"actions": jnp.zeros((b, win), jnp.int32)}
        if self.cache_frames:
            buf["emb"] = jnp.zeros((b, win, self.cfg.d_model), jnp.float32)
        else:
            buf.update(rgb=jnp.zeros((b, win, size, size, 3), jnp.uint8),
                       depth=jnp.zeros((b, win, size, size), jnp.float16),
                       seg=jnp.zeros((b, win, size, size), jnp.uint8))
        self._buf = buf
        base = jax.random.PRNGKey(self.seed)
        self._keys = jnp.stack([jax.random.fold_in(base, episode_key(ep["episode_id"]))
                                for ep in lanes])
        self._count = 0

    def step(self, ctx: EvalEnv, state: Any, t: int) -> tuple[Any, Any]:
        world = state.pipeline_state.world
        b = self._keys.shape[0]
        count = jnp.full((b,), self._count, jnp.int32)
        span = min(self._win, max(MIN_SPAN, 1 << self._count.bit_length()))  # >= count + 1
        self._buf, action, target, self.last_logits, self._info = self._fn(
            self.params, self._buf, state.obs, self._lang_dev, count, world.last_action,
            world.last_failure, self._keys, span=span)
        self._count += 1
        pair = jnp.stack([action, target], axis=-1)
        return ctx.step(state, pair), pair

    def lane_info(self, b: int) -> dict[str, Any]:
        return {"annotation": self._ann[b], "language": self.language}

    def step_info(self) -> dict[str, np.ndarray]:
        return {k: np.asarray(v) for k, v in self._info.items()}


# ------------------------------------------------------------------------------ rollouts


def agent_poses(state: Any) -> np.ndarray:
    """(B, 3) [x, y, yaw_deg] of every env's agent (metres; degrees in [0, 360)), rounded to
    mm / 0.1 deg as records keep them (``path``: the start pose, then one per action)."""
    q = np.asarray(state.pipeline_state.data.qpos[:, :3], np.float64)
    yaw = np.mod(np.degrees(q[:, 2]), 360.0)
    return np.stack([q[:, 0].round(3), q[:, 1].round(3), yaw.round(1) % 360.0], axis=1)


def _end_reason(stopped: bool, failures: int, max_failures: int) -> str:
    if stopped:
        return END_STOP
    return END_FAILURES if failures >= max_failures else END_MAX_STEPS


def run_chunk(ctx: EvalEnv, agent: Agent, episodes: Sequence[Mapping], batch_size: int,
              max_steps: int = MAX_STEPS) -> list[dict[str, Any]]:
    """Rolls out ``agent`` on up to ``batch_size`` episodes at once; one record each.

    The batch is padded to ``batch_size`` envs with copies of the first episode (ignored);
    the loop ends when every real env is done or after ``max_steps`` steps.
    """
    n = len(episodes)
    if not 1 <= n <= batch_size:
        raise ValueError(f"need 1..{batch_size} episodes, got {n}")
    lanes = list(episodes) + [episodes[0]] * (batch_size - n)
    state = ctx.reset_episodes(lanes)
    agent.begin(ctx, lanes, state)
    taken: list[list[tuple[int, int]]] = [[] for _ in range(n)]
    paths: list[list[list[float]]] = [[p] for p in agent_poses(state)[:n].tolist()]
    traces: list[dict[str, list[int]]] = [{} for _ in range(n)]
    for t in range(max_steps):
        done = np.asarray(state.done)[:n] > 0
        if done.all():
            break
        state, action = agent.step(ctx, state, t)
        a, pose, info = np.asarray(action), agent_poses(state), agent.step_info()
        for b in np.nonzero(~done)[0]:
            taken[b].append((int(a[b, 0]), int(a[b, 1])))
            paths[b].append(pose[b].tolist())
            for k, v in info.items():
                traces[b].setdefault(k, []).append(int(v[b]))
    world = state.pipeline_state.world
    sat, tot = (np.asarray(x) for x in ctx.goals(gen_mod.episode_tasks(lanes),
                                                 state.pipeline_state))
    steps, fails = np.asarray(world.steps), np.asarray(world.failures)
    stopped = np.asarray(world.stopped)
    max_failures = ctx.env.config.max_failures
    records = []
    for b, ep in enumerate(episodes):
        records.append({
            "episode_id": ep["episode_id"], "scene": ep["scene"],
            "task_type": ep["task"]["task_type"],
            "success": bool(sat[b] == tot[b]), "goal_conditions": [int(sat[b]), int(tot[b])],
            "steps": int(steps[b]), "expert_length": len(ep["actions"]),
            "failures": int(fails[b]),
            "end": _end_reason(bool(stopped[b]), int(fails[b]), max_failures),
            "actions": [x[0] for x in taken[b]], "targets": [x[1] for x in taken[b]],
            "path": paths[b], "trace": traces[b], **agent.lane_info(b)})
    return records


def evaluate_episodes(ctx: EvalEnv, agent: Agent, episodes: Sequence[Mapping], *,
                      batch_size: int, max_steps: int = MAX_STEPS,
                      skip_ids: Sequence[str] = (),
                      on_chunk: Callable[[list[dict], float], None] | None = None,
                      progress: Any = None) -> tuple[list[dict], dict[str, str]]:
    """Evaluates ``agent`` on ``episodes`` in chunks of ``batch_size`` envs.

    ``skip_ids``: episodes already evaluated (a resume); ``on_chunk(records, seconds)`` is
    called as each chunk finishes (to save it); ``progress``: a tqdm-like bar to ``update(n)``.
    Returns (records of the episodes run now, in input order; {episode_id: why} of the
    episodes the agent cannot evaluate, e.g. no held-out annotation).
    """
    if batch_size < 1:
        raise ValueError(f"batch_size must be >= 1, got {batch_size}")
    skipped = agent.prepare(ctx, episodes, max_steps=max_steps)
    done = set(skip_ids)
    todo = [ep for ep in episodes if ep["episode_id"] not in done
            and ep["episode_id"] not in skipped]
    out: list[dict] = []
    for i in range(0, len(todo), batch_size):
        chunk = todo[i:i + batch_size]
        t0 = time.perf_counter()
        records = run_chunk(ctx, agent, chunk, batch_size, max_steps)
        out += records
        if on_chunk is not None:
            on_chunk(records, time.perf_counter() - t0)
        if progress is not None:
            progress.update(len(chunk))
    return out, skipped
