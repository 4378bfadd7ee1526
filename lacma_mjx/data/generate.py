"""Builds expert demonstration sets: ``python -m lacma_mjx.data.generate``.

For every split (train / valid_seen on the training floorplans, valid_unseen / test_unseen on
held-out floorplans) it samples feasible tasks, runs the batched expert in the env, keeps the
episodes whose goal is met, labels meta-actions (both sets), writes annotations (train
templates, plus one from the held-out templates) and stores shards in an ``EpisodeStore``.
Every expert failure is appended to ``failures.jsonl`` with its reason.

A shard is one batch of ``batch`` attempts whose seeds follow from (seed, split, shard index),
so an interrupted run resumes at the first missing shard and produces the same data; a run
with another config on the same directory is refused by the store.

The device steps every attempt's env and expert (``Generator.stream``); the host work of a
shard, drawing its tasks before it runs and labelling and annotating its episodes after, runs
beside it, for big batches in worker processes (``--workers``) that draw several shards
ahead, so the device waits for neither. Where a shard is drawn, finished or stepped changes
nothing stored.

The small default finishes in a few minutes on a CPU; ``--preset alfred`` mirrors ALFRED's
size (21,000 train episodes, 800 per evaluation split) and wants a GPU.
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import dataclasses
import functools
import hashlib
import json
import multiprocessing
import os
import pathlib
import sys
import threading
import time
from concurrent.futures import Future, ProcessPoolExecutor, ThreadPoolExecutor
from typing import Any, Callable, Iterator

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.data.store import EpisodeStore, StoreError
from lacma_mjx.data.vocab import Vocab
from lacma_mjx.parallel import ParallelError, check_divisible, data_mesh, shard_leading
from lacma_mjx.scenes.loader import SceneBatch, load_splits, scene_paths
from lacma_mjx.sim import raycast
from lacma_mjx.sim.actions import ACTION_NAMES, Failure
from lacma_mjx.sim.env import EnvConfig, HouseEnv, make_batched
from lacma_mjx.tasks import goals, language, sampler
from lacma_mjx.tasks import plan as planning
from lacma_mjx.tasks.expert import ERROR_NAMES, Expert, Program
from lacma_mjx.tasks.spec import InfeasibleTask, TaskSpec
from lacma_mjx.utils import atomic_write_text, enable_compile_cache

SPLITS = ("train", "valid_seen", "valid_unseen", "test_unseen")
SCENE_SPLIT = {"train": "train", "valid_seen": "train", "valid_unseen": "valid_unseen",
               "test_unseen": "test_unseen"}
PRESETS = {
    "small": dict(episodes={"train": 48, "valid_seen": 8, "valid_unseen": 8, "test_unseen": 8},
                  batch=8, scenes_per_split=8),
    "alfred": dict(episodes={"train": 21000, "valid_seen": 820, "valid_unseen": 821,
                             "test_unseen": 800}, batch=1024, scenes_per_split=0),
}


@dataclasses.dataclass
class GenConfig:
    """What a dataset is made from (saved in the manifest; resuming demands the same)."""

    scene_dir: str = "scenes_xml"
    episodes: dict = dataclasses.field(default_factory=lambda: dict(PRESETS["small"]["episodes"]))
    batch: int = 8
    scenes_per_split: int = 8  # 0: every scene of the split
    seed: int = 0
    camera: int = 64
    annotations: int = 3
    held_out_annotations: int = 1
    hash_frames: bool = True

    def env_config(self) -> EnvConfig:
        return EnvConfig(camera=raycast.CameraConfig(width=self.camera, height=self.camera))


def _split_scenes(cfg: GenConfig) -> dict[str, list[str]]:
    splits = load_splits(cfg.scene_dir)
    out = {}
    for split in SPLITS:
        names = list(splits[SCENE_SPLIT[split]])
        if cfg.scenes_per_split:
            # an even spread over room types (names sort by room type)
            by_room = collections.defaultdict(list)
            for n in names:
                by_room[n.rsplit("_", 1)[0]].append(n)
            per = max(1, cfg.scenes_per_split // len(by_room))
            names = [n for room in sorted(by_room) for n in by_room[room][:per]]
        out[split] = names
    return out


def generation_scenes(cfg: GenConfig) -> tuple[dict[str, list[str]], SceneBatch]:
    """The scenes a generation run loads: (scene names per split, one ``SceneBatch`` of their
    sorted union). Scene indices of a run refer to this batch, so a replay of the run's
    episodes (``lacma_mjx.data.frames``) loads the same one."""
    split_scenes = _split_scenes(cfg)
    names = sorted({n for v in split_scenes.values() for n in v})
    paths = {p.stem: p for p in scene_paths(cfg.scene_dir)}
    missing = [n for n in names if n not in paths]
    if missing:
        raise FileNotFoundError(f"{cfg.scene_dir}: no scene file for {missing[:5]}")
    return split_scenes, SceneBatch.from_files([paths[n] for n in names])


def goal_checker(env: HouseEnv) -> Any:
    """Jitted ``(TaskArrays [B], SimState [B]) -> (satisfied [B], total [B])`` over a batch
    of envs of ``env`` (the ``SimState`` is ``state.pipeline_state``: the world and the agent's
    pose, for what it sees within reach, ``HouseEnv.visible_in_reach``): what the generator
    keeps an episode by, and what evaluation (``lacma_mjx.eval``) scores an agent's final
    state with."""
    tables = env.scenes.tables

    def check(task, sim):
        world = sim.world
        tab = tables.take(world.scene)
        seen = env.visible_in_reach(sim.data, world, tab)
        return goals.goal_conditions(task, world, tab.ent_class, seen)

    return jax.jit(jax.vmap(check))


def episode_tasks(episodes: list[dict]) -> goals.TaskArrays:
    """The stacked ``TaskArrays`` of stored episodes (their ``task`` field), for
    ``goal_checker``."""
    return goals.TaskArrays.stack([TaskSpec.from_json(ep["task"]) for ep in episodes])


# What the frame digests of an episode cover: the arrays the model reads, as the frame cache
# stores them (``lacma_mjx.data.frames.ARRAYS``): name -> (obs key, dtype hashed).
HASHED_ARRAYS: dict[str, tuple[str, np.dtype]] = {
    "rgb": ("rgb", np.dtype(np.uint8)),
    "depth": ("depth", np.dtype("<f2")),  # float16, as the cache stores it (not the env's f32)
    "seg": ("class", np.dtype(np.uint8)),
}
# episode field -> the arrays its sha256 covers, each frame's in this order, frames in step
# order (the reset frame and the frame after every action). ``frames_sha256`` (rgb only) is
# what stores made before depth and seg were hashed have; ``frames_sha256_all`` covers every
# array the model consumes (docs/EPISODE_FORMAT.md).
DIGEST_FIELDS: dict[str, tuple[str, ...]] = {
    "frames_sha256": ("rgb",),
    "frames_sha256_all": ("rgb", "depth", "seg"),
}


class FrameDigests:
    """The running ``DIGEST_FIELDS`` sha256s of one episode's frames, fed a frame at a time."""

    __slots__ = ("_h",)

    def __init__(self):
        self._h = {field: hashlib.sha256() for field in DIGEST_FIELDS}

    def update(self, frame: Any) -> None:
        """Adds one frame: ``frame`` maps rgb [H, W, 3], depth [H, W] and seg [H, W] (numpy;
        converted to the ``HASHED_ARRAYS`` dtypes, so depth may be the env's float32)."""
        data = {name: np.ascontiguousarray(frame[name], dtype).tobytes()
                for name, (_, dtype) in HASHED_ARRAYS.items()}
        for field, names in DIGEST_FIELDS.items():
            h = self._h[field]
            for name in names:
                h.update(data[name])

    def hexdigests(self) -> dict[str, str]:
        """``{field: hex digest}`` of the frames so far, per ``DIGEST_FIELDS``."""
        return {field: h.hexdigest() for field, h in self._h.items()}


def host_frames(obs: Any) -> dict[str, np.ndarray]:
    """The hashed arrays of an env observation (batched or not) as numpy, by
    ``HASHED_ARRAYS`` name (rgb / depth / seg), in the env's dtypes."""
    return {name: np.asarray(obs[key]) for name, (key, _) in HASHED_ARRAYS.items()}


def _shard_seed(cfg: GenConfig, split: str, shard: int) -> int:
    h = hashlib.sha256(f"{cfg.seed}/{split}/{shard}".encode()).digest()
    return int.from_bytes(h[:4], "little")


@dataclasses.dataclass
class HostContext:
    """What the host part of generation reads, picklable so that worker processes get a copy:
    the config, the scene names per split, the scene order of the run's ``SceneBatch``, the
    specs, and ``feasible``, a cache of ``sampler.feasible_by_type`` per scene name (filled on
    first use, about 80 ms a floorplan)."""

    cfg: GenConfig
    split_scenes: dict[str, list[str]]
    names: list[str]
    specs: dict
    feasible: dict


@dataclasses.dataclass
class DrawnShard:
    """A shard's attempts as drawn from its seed, with the device's inputs already built on
    the host (numpy), so the main process only copies them: tasks, (sub-goals, ops) and scene
    index and reset seed per task, the reset PRNG keys [B, 2], the expert programs
    (``Program`` fields, [B, MAX_OPS]) and the stacked ``TaskArrays``."""

    tasks: list
    plans: list
    scene_idx: np.ndarray
    seeds: list[int]
    keys: np.ndarray
    prog: dict[str, np.ndarray]
    task: goals.TaskArrays


def reset_keys(seeds: list[int]) -> np.ndarray:
    """[B, 2] uint32: ``jax.random.PRNGKey`` of each reset seed (integer arithmetic, so any
    process and backend gives the same keys)."""
    return np.stack([np.asarray(jax.random.PRNGKey(s)) for s in seeds])


def program_arrays(plans: list) -> dict[str, np.ndarray]:
    """The expert programs of ``plans`` ((sub-goals, ops) per task) as stacked
    ``Program`` fields."""
    arrays = [planning.ops_array(ops) for _, ops in plans]
    return {k: np.stack([a[k] for a in arrays]) for k in arrays[0]}


def draw_shard(host: HostContext, split: str, shard: int) -> DrawnShard:
    """The shard's ``batch`` feasible tasks, drawn from its seed alone (sampling, planning):
    pure host work, the same in any process, so shards are drawn ahead in worker processes."""
    cfg = host.cfg
    rng = np.random.default_rng(_shard_seed(cfg, split, shard))
    pool = host.split_scenes[split]
    tasks, plans, scene_idx, seeds = [], [], [], []
    while len(tasks) < cfg.batch:
        name = pool[int(rng.integers(len(pool)))]
        if name not in host.feasible:
            host.feasible[name] = sampler.feasible_by_type(host.specs[name])
        try:
            task = sampler.sample_task(host.specs[name], rng, feasible=host.feasible[name])
        except InfeasibleTask:
            continue
        tasks.append(task)
        plans.append(planning.plan_task(host.specs[name], task))
        scene_idx.append(host.names.index(name))
        seeds.append(int(rng.integers(2**31 - 1)))
    return DrawnShard(tasks, plans, np.asarray(scene_idx, np.int32), seeds, reset_keys(seeds),
                      program_arrays(plans),
                      jax.tree_util.tree_map(np.asarray, goals.TaskArrays.stack(tasks)))


class Generator:
    """Holds the env, the expert and their compiled steps for one scene set."""

    def __init__(self, cfg: GenConfig, workers: int = 0):
        """``workers`` > 1: the host part of generation -- drawing shards ahead (sampling,
        planning) and each shard's labels and annotations -- runs in that many worker
        processes (spawned on first use; ``close`` ends them); else here, the draw on a
        thread."""
        self.cfg = cfg
        self.workers = workers
        self._pool: ProcessPoolExecutor | None = None
        self._pool_lock = threading.Lock()
        self.split_scenes, self.scenes = generation_scenes(cfg)
        self.names = list(self.scenes.names)
        self.specs = {s.name: s.spec for s in self.scenes.scenes}
        self.env = HouseEnv(self.scenes, cfg.env_config())
        self.expert = Expert(self.env)
        self._reset, self._step = make_batched(self.env)
        self._feasible: dict[str, dict] = {}  # scene name -> sampler.feasible_by_type
        self._goals = goal_checker(self.env)
        self._refill = jax.jit(self._refill_slots)
        # several devices: env slots and each shard's queued attempts split over them
        # (lacma_mjx.parallel); every env's computation is its own, so the data do not change
        self.mesh = data_mesh()
        self._warm: set[int] = set()  # slot counts whose stream programs are compiled
        self.timing: collections.Counter = collections.Counter()  # seconds per phase
        self.counts: collections.Counter = collections.Counter()  # ticks, slot / env steps

    def _host(self) -> HostContext:
        return HostContext(self.cfg, self.split_scenes, self.names, self.specs, self._feasible)

    def _submit(self, fn: Callable, *args: Any) -> Future:
        """``fn(*args)`` in a worker process. The pool starts on the first call; its workers
        run jax on the CPU (``cpu_only_children``; the lock keeps two threads from
        interleaving that environment change)."""
        with self._pool_lock, cpu_only_children():
            if self._pool is None:
                self._pool = ProcessPoolExecutor(
                    self.workers, mp_context=multiprocessing.get_context("spawn"),
                    initializer=_init_worker, initargs=(self._host(),))
            return self._pool.submit(fn, *args)

    def close(self) -> None:
        """Ends the worker processes, if any."""
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None

    def sample_shard(self, split: str, shard: int) -> tuple[list, list, list[int], list[int]]:
        """The shard's ``batch`` feasible tasks, drawn from its seed (``draw_shard``): (tasks,
        (sub-goals, ops) per task, scene index per task, reset seed per task)."""
        d = draw_shard(self._host(), split, shard)
        return d.tasks, d.plans, [int(i) for i in d.scene_idx], d.seeds

    def reset_shard(self, plans: list, scene_idx: list[int], seeds: list[int]
                    ) -> tuple[Any, Program]:
        """The batched env reset and the expert programs of ``sample_shard``'s draw."""
        return self._reset_arrays(scene_idx, reset_keys(seeds), program_arrays(plans))

    def _reset_arrays(self, scene_idx: Any, keys: np.ndarray, prog: dict[str, np.ndarray]
                      ) -> tuple[Any, Program]:
        state = self._reset(jnp.asarray(scene_idx, jnp.int32), jnp.asarray(keys))
        return state, Program(**{k: jnp.asarray(v) for k, v in prog.items()})

    def load_shard(self, split: str, shard: int, drawn: Future | None = None) -> "LoadedShard":
        """A shard's draw (``drawn``: a future of its ``DrawnShard``, drawn ahead; None: drawn
        here) and its env resets (device): the queue of attempts ``stream`` feeds into free
        env slots. Seconds (the wait for ``drawn`` and the reset's dispatch) go to
        ``timing["tasks"]``."""
        t0 = time.perf_counter()
        d = draw_shard(self._host(), split, shard) if drawn is None else drawn.result()
        state, prog = self._reset_arrays(d.scene_idx, d.keys, d.prog)
        poses = state.pipeline_state.data.qpos[:, :3]
        state, prog, task = shard_leading(
            (state, prog, jax.tree_util.tree_map(jnp.asarray, d.task)), self.mesh,
            self.cfg.batch)
        loaded = LoadedShard(split, shard, d.tasks, d.plans, d.seeds, poses, state, prog, task)
        self.timing["tasks"] += time.perf_counter() - t0
        return loaded

    def _refill_slots(self, slots, queue, src, mask):
        """Slots ``mask`` start the queue's attempts ``src``: env state, expert program,
        task and a fresh expert state (jitted)."""
        tm = jax.tree_util.tree_map

        def pick(cur, new):
            return tm(lambda c, n: jnp.where(mask.reshape((-1,) + (1,) * (c.ndim - 1)), n, c),
                      cur, new)

        state, es, prog, task = slots
        q_state, q_prog, q_task = (tm(lambda a: a[src], q) for q in queue)
        return (pick(state, q_state), pick(es, self.expert.init(mask.shape[0])),
                pick(prog, q_prog), pick(task, q_task))

    def _idle_slots(self, queue: tuple, n: int) -> tuple:
        """``n`` env slots shaped after a queue of attempts (env state, program, task), every
        slot idle (done) until it is filled: (env state, expert state, program, task)."""
        state, prog, task = jax.tree_util.tree_map(
            lambda a: a[np.arange(n) % self.cfg.batch], queue)
        return shard_leading((state.replace(done=jnp.ones_like(state.done)),
                              self.expert.init(n), prog, task), self.mesh, n)

    def _warm_up(self, split: str, n: int) -> None:
        """Compiles the reset, the refill, the tick and the goal check at the shapes of a
        stream of ``n`` slots, on a stand-in shard (one task of the split, repeated; every
        slot idle, so the tick plans nothing), while the workers draw the first real shards:
        the first draw (workers starting, every floorplan's feasible tasks) then hides behind
        the compile instead of coming before it. Seconds go to ``timing["warm_up"]``."""
        t0 = time.perf_counter()
        self._warm.add(n)
        b = self.cfg.batch
        one = draw_shard(dataclasses.replace(self._host(), cfg=dataclasses.replace(
            self.cfg, batch=1)), split, 0)
        rep = functools.partial(jax.tree_util.tree_map, lambda x: np.repeat(x, b, 0))
        state, prog = self._reset_arrays(rep(one.scene_idx), rep(one.keys), rep(one.prog))
        queue = shard_leading((state, prog, jax.tree_util.tree_map(jnp.asarray, rep(one.task))),
                              self.mesh, b)
        slots = self._refill(self._idle_slots(queue, n), queue,
                             jnp.asarray(np.zeros(n, np.int32)), jnp.asarray(np.zeros(n, bool)))
        state, es, prog, task = slots
        state, es, action, _ = self.expert._tick(state, es, prog)
        jax.block_until_ready((action, self._goals(task, state.pipeline_state)))
        self.timing["warm_up"] += time.perf_counter() - t0

    def stream(self, split: str, next_shard: Callable[[int], int | None],
               slots: int | None = None, draw_ahead: int | None = None,
               upcoming: Callable[[int, int, int], list[int]] | None = None
               ) -> Iterator["ShardRollout"]:
        """The device part of generation: shards of ``batch`` expert attempts run through
        ``slots`` env slots (default ``batch``), a slot starting the next queued attempt as soon
        as its episode ends, so the batch is not held up by each shard's longest episode.

        ``next_shard(in_flight)`` gives the shard to queue next (None: no more), asked whenever
        a slot is free and the queue is empty; ``in_flight``: shards queued and not yet yielded.
        Yields each shard's ``ShardRollout`` once all its attempts ended, in the order queued.
        An attempt's episode does not depend on its slot or on the other slots (every env and
        expert computation is per env), so the data equal one batched rollout per shard.

        While the device runs, up to ``draw_ahead`` shards are drawn ahead (default: one per
        worker process, in the pool; without workers one, on a thread; 0: none):
        ``upcoming(shard, in_flight, k)`` guesses the at most ``k`` shards ``next_shard`` will
        give after ``shard`` (default: the ``k`` after it); a wrong guess is drawn for
        nothing. Seconds accumulate in ``self.timing`` (tasks: waiting for a shard's draw,
        and its reset; rollout: the expert ticks, of which tick_wait is waiting for a tick's
        result, the rest host work; hash_wait: waiting for a shard's frame digests);
        ``self.counts`` gets ``ticks``, ``slot_steps`` (slots x ticks) and ``env_steps``
        (slots acting)."""
        cfg = self.cfg
        n = slots or cfg.batch
        pooled = self.workers > 1
        depth = (self.workers if pooled else 1) if draw_ahead is None else draw_ahead
        upcoming = upcoming or (lambda shard, in_flight, k: list(range(shard + 1,
                                                                       shard + 1 + k)))
        t_max = self.env.config.max_steps
        owner = np.full(n, -1, np.int64)  # attempt key (load index x batch + index) per slot
        steps = np.zeros(n, np.int64)  # steps of the slot's episode so far
        record = np.full((3, n, t_max), -1, np.int32)  # action, target class, sub-goal index
        loaded: dict[int, LoadedShard] = {}  # load index -> shard, until yielded
        feed: collections.deque = collections.deque()  # load indices with attempts to place
        n_loaded = 0
        slots_state = None
        hasher = FrameHasher() if cfg.hash_frames else None
        ahead: dict[int, Future] = {}  # shard -> its draw, under way while the device runs
        with hasher or contextlib.nullcontext(), ThreadPoolExecutor(max_workers=1) as thread:

            def draw(k: int) -> Future:
                return (self._submit(_worker_draw, split, k) if pooled
                        else thread.submit(draw_shard, self._host(), split, k))

            try:
                while True:
                    free = np.nonzero(owner < 0)[0]
                    while free.size:
                        while feed and loaded[feed[0]].placed == cfg.batch:
                            feed.popleft()
                        if not feed:
                            shard = next_shard(len(loaded))
                            if shard is None:
                                break
                            drawn = ahead.pop(shard, None)
                            if drawn is None and depth:
                                drawn = draw(shard)
                            guess = upcoming(shard, len(loaded) + 1, depth) if depth else []
                            for k in [k for k in ahead if k not in guess]:
                                ahead.pop(k).cancel()
                            for k in guess:
                                if k not in ahead:
                                    ahead[k] = draw(k)
                            if pooled and n not in self._warm:
                                self._warm_up(split, n)
                            ld = self.load_shard(split, shard, drawn)
                            loaded[n_loaded] = ld
                            feed.append(n_loaded)
                            if hasher is not None:  # each attempt's first frame: its reset
                                hasher.add(ld.state.obs,
                                           n_loaded * cfg.batch + np.arange(cfg.batch))
                            n_loaded += 1
                            if slots_state is None:
                                slots_state = self._idle_slots((ld.state, ld.prog, ld.task), n)
                            continue
                        key0 = feed[0]
                        ld = loaded[key0]
                        k = min(free.size, cfg.batch - ld.placed)
                        src = np.zeros(n, np.int32)
                        mask = np.zeros(n, bool)
                        src[free[:k]] = np.arange(ld.placed, ld.placed + k)
                        mask[free[:k]] = True
                        slots_state = self._refill(slots_state, (ld.state, ld.prog, ld.task),
                                                   jnp.asarray(src), jnp.asarray(mask))
                        owner[free[:k]] = key0 * cfg.batch + src[free[:k]]
                        steps[free[:k]] = 0
                        ld.placed += k
                        free = free[k:]
                    live = owner >= 0
                    if not live.any():
                        break
                    t0 = time.perf_counter()
                    state, es, prog, task = slots_state
                    state, es, action, subgoal = self.expert._tick(state, es, prog)
                    slots_state = (state, es, prog, task)
                    tw = time.perf_counter()
                    a = np.asarray(action)
                    self.timing["tick_wait"] += time.perf_counter() - tw
                    sg = np.asarray(subgoal)
                    li = np.nonzero(live)[0]
                    record[0, li, steps[li]] = a[li, 0]
                    record[1, li, steps[li]] = a[li, 1]
                    record[2, li, steps[li]] = sg[li]
                    steps[li] += 1
                    if hasher is not None:
                        hasher.add(state.obs, np.where(live, owner, -1))
                    ended = live & ((np.asarray(state.done) > 0) | (steps >= t_max))
                    if ended.any():
                        sat, tot = (np.asarray(x) for x in self._goals(
                            task, state.pipeline_state))
                        err, fop, fcode = (np.asarray(x) for x in (es.error, es.fail_op,
                                                                   es.fail_code))
                        for s in np.nonzero(ended)[0]:
                            ld = loaded[int(owner[s]) // cfg.batch]
                            ld.end(int(owner[s]) % cfg.batch, record[:, s, :steps[s]],
                                   (sat[s], tot[s]), (err[s], fop[s], fcode[s]))
                        owner[ended] = -1
                    self.counts["ticks"] += 1
                    self.counts["slot_steps"] += n
                    self.counts["env_steps"] += li.size
                    self.timing["rollout"] += time.perf_counter() - t0
                    while loaded and loaded[min(loaded)].ended == cfg.batch:
                        key = min(loaded)
                        ld = loaded.pop(key)
                        digests = None
                        if hasher is not None:
                            tw = time.perf_counter()
                            digests = hasher.digests(key * cfg.batch + np.arange(cfg.batch))
                            self.timing["hash_wait"] += time.perf_counter() - tw
                        yield ld.rollout(digests)
            finally:
                for f in ahead.values():
                    f.cancel()

    def finish(self, r: "ShardRollout") -> tuple[list[dict], list[dict]]:
        """The host part of a shard (``finish_attempts``): failures with their reason,
        meta-action labels and annotations of the episodes kept (goal met); returns (episodes,
        failures). In the worker processes, if any (4 chunks a worker even out the load),
        else here. Its seconds accumulate in ``self.timing["finish"]``."""
        t0 = time.perf_counter()
        attempts = [(b, task, r.plans[b][0], r.seeds[b], r.start_poses[b], r.actions[b],
                     r.targets[b], r.subgoal_index[b], r.goal_conditions[b],
                     r.expert_failure[b], None if r.frame_digests is None
                     else r.frame_digests[b]) for b, task in enumerate(r.tasks)]
        if self.workers > 1 and len(attempts) >= 2 * self.workers:
            step = -(-len(attempts) // (4 * self.workers))
            futures = [self._submit(_worker_finish, r.split, r.shard, attempts[i:i + step])
                       for i in range(0, len(attempts), step)]
            parts = [f.result() for f in futures]
        else:
            parts = [finish_attempts(self._host(), r.split, r.shard, attempts)]
        self.timing["finish"] += time.perf_counter() - t0
        return [e for eps, _ in parts for e in eps], [f for _, fls in parts for f in fls]

@dataclasses.dataclass
class ShardDraw:
    """A shard's attempts as drawn: split, shard index, and per attempt its task, (sub-goals,
    ops), reset seed and the agent's start pose (x, y, yaw in radians; in a ``LoadedShard``
    the device array, fetched when the shard ends)."""

    split: str
    shard: int
    tasks: list
    plans: list
    seeds: list[int]
    start_poses: Any


@dataclasses.dataclass
class LoadedShard(ShardDraw):
    """A shard queued in ``Generator.stream``: its draw, its reset envs, and the outcome of
    each attempt as it ends."""

    state: Any  # the reset envs (device, batch)
    prog: Program
    task: goals.TaskArrays
    placed: int = 0  # attempts given a slot
    ended: int = 0
    outcome: dict = dataclasses.field(default_factory=dict)  # index -> (record, goal, expert)

    def end(self, b: int, record: np.ndarray, goal: tuple, expert: tuple) -> None:
        self.outcome[b] = (record.copy(), goal, expert)
        self.ended += 1

    def rollout(self, digests: list[dict[str, str]] | None) -> "ShardRollout":
        rec = [self.outcome[b][0] for b in range(len(self.tasks))]
        return ShardRollout(
            **{f.name: getattr(self, f.name) for f in dataclasses.fields(ShardDraw)
               if f.name != "start_poses"}, start_poses=np.asarray(self.start_poses),
            length=np.asarray([r.shape[1] for r in rec]), actions=[r[0] for r in rec],
            targets=[r[1] for r in rec], subgoal_index=[r[2] for r in rec],
            goal_conditions=np.asarray([self.outcome[b][1] for b in range(len(rec))]),
            expert_failure=np.asarray([self.outcome[b][2] for b in range(len(rec))]),
            frame_digests=digests)


@dataclasses.dataclass
class ShardRollout(ShardDraw):
    """What ``Generator.stream`` hands to ``Generator.finish``: the draw and, per attempt,
    the episode's actions / target classes / sub-goal indices, (satisfied, total) goal
    conditions at its end, the expert's (error, failed op, env failure code), and the
    digests of its frames (``{field: sha256}``, see ``DIGEST_FIELDS``; None: not hashed)."""

    length: np.ndarray
    actions: list[np.ndarray]
    targets: list[np.ndarray]
    subgoal_index: list[np.ndarray]
    goal_conditions: np.ndarray
    expert_failure: np.ndarray
    frame_digests: list[dict[str, str]] | None


class FrameHasher:
    """The ``DIGEST_FIELDS`` sha256s of every episode's frames in step order, on worker
    threads while the device runs the next step (hashlib and the device-to-host copy release
    the GIL): one thread copies a step's rgb / depth / seg to the host, ``threads`` threads
    hash them (``FrameDigests``), each the episodes whose key falls to it (key modulo
    threads), so each episode's frames are hashed in order even though its slot in the batch
    changes from one episode to the next. At batch 1024, 64x64, one thread hashed a step's
    rgb alone in about 14 ms on the development CPU; both digests (rgb twice, depth converted
    to float16 as the frame cache does, seg) take about 5x as long (10 vs 47 ms measured on
    one core of a shared 2-core CPU), a third of it the float16 conversion.

    Use as a context manager: leaving it waits for every frame and re-raises a failed hash
    (rather than storing a wrong sha256)."""

    def __init__(self, threads: int | None = None):
        self._threads = threads or max(1, min(4, (os.cpu_count() or 1) - 1))
        self._hashes: dict[int, FrameDigests] = {}
        self._copier = ThreadPoolExecutor(max_workers=1)
        self._workers = [ThreadPoolExecutor(max_workers=1) for _ in range(self._threads)]
        self._futures: list = []

    def add(self, obs: Any, keys: np.ndarray) -> None:
        """Queues the observation ``obs`` (the env's: ``rgb`` [n, H, W, 3], ``depth`` [n, H, W],
        ``class`` [n, H, W], device arrays) as the next frame of the episodes ``keys`` [n]
        (int; -1: a frame of no episode, skipped)."""
        keys = np.asarray(keys, np.int64).copy()
        n = obs["rgb"].shape[0]
        if keys.shape != (n,):
            raise ValueError(f"FrameHasher.add: {n} frames but keys of shape {keys.shape}")
        arrays = {key: obs[key] for key, _ in HASHED_ARRAYS.values()}
        frames = self._copier.submit(host_frames, arrays)
        self._futures += [w.submit(self._hash, frames, keys, t)
                          for t, w in enumerate(self._workers)]
        # drop finished hashes (``result`` re-raises a failed one here already)
        self._futures = [f for f in self._futures if not f.done() or f.result() is not None]

    def _hash(self, frames, keys: np.ndarray, thread: int) -> None:
        arrays = frames.result()
        for i in np.nonzero((keys >= 0) & (keys % self._threads == thread))[0]:
            h = self._hashes.get(int(keys[i]))
            if h is None:
                h = self._hashes[int(keys[i])] = FrameDigests()
            h.update({name: arr[i] for name, arr in arrays.items()})

    def digests(self, keys: Any) -> list[dict[str, str]]:
        """The digests (``{field: hex}``, ``DIGEST_FIELDS``) of episodes ``keys`` once every
        frame queued so far is hashed; those episodes are forgotten (a key never given a
        frame is an error)."""
        for f in self._futures:
            f.result()
        self._futures = []
        missing = [int(k) for k in keys if int(k) not in self._hashes]
        if missing:
            raise KeyError(f"FrameHasher: no frames for episodes {missing[:5]}")
        return [self._hashes.pop(int(k)).hexdigests() for k in keys]

    def __enter__(self) -> "FrameHasher":
        return self

    def __exit__(self, *exc) -> None:
        try:
            for f in self._futures:
                f.result()
        finally:
            for w in (self._copier, *self._workers):
                w.shutdown()


def _episode_record(spec: Any, job: tuple, annotations: int, held_out: int) -> dict:
    """The stored record of one successful expert attempt: meta-action labels of both sets,
    the annotations (``annotations`` from the train templates, ``held_out`` from the
    held-out ones) and the rest of ``job`` (see ``Generator.finish``). Pure host work, so
    it may run in a worker process."""
    base, task, subgoals, goal_conditions, frame_digests = job
    actions, sg_index = base["actions"], base["subgoal_index"]
    names = [ACTION_NAMES[a] for a in actions]
    labels = {}
    for set_name in ("paper", "lacma_code"):
        lab = ma.label_trajectory(names, sg_index, set_name)
        labels[set_name] = {"labels": lab.class_ids, "boundaries": lab.boundaries,
                            "count": lab.count}
    nav = [[nm for nm, k in zip(names, sg_index) if k == j] for j in range(len(subgoals))]
    seed = base["reset_seed"]
    ann = language.annotate(spec, task, subgoals, nav, seed, n=annotations)
    if held_out:
        ann += language.annotate(spec, task, subgoals, nav, seed + 1, n=held_out,
                                 template_split="held_out")
    ep = {**base, "subgoals": [s.to_json() for s in subgoals],
          "meta_actions": {k: {"labels": v["labels"], "boundaries": v["boundaries"]}
                           for k, v in labels.items()},
          "meta_action_counts": {k: v["count"] for k, v in labels.items()},
          "annotations": [a.to_json() for a in ann],
          "goal_conditions": goal_conditions, "success": True}
    if frame_digests is not None:
        ep.update(frame_digests)  # frames_sha256 (rgb) and frames_sha256_all
    return ep


def finish_attempts(host: HostContext, split: str, shard: int, attempts: list[tuple]
                    ) -> tuple[list[dict], list[dict]]:
    """The stored records of a shard's ``attempts`` (see ``Generator.finish``): (episodes of
    the attempts whose goal was met, ``_episode_record``; failures with their reason). Pure
    host work, so it may run in a worker process."""
    cfg = host.cfg
    episodes, failures = [], []
    for b, task, subgoals, seed, pose, actions, targets, sg, goal, expert, digests in attempts:
        n = len(actions)
        sat, tot = (int(x) for x in goal)
        base = {"split": split, "scene": task.scene, "task": task.to_json(),
                "reset_seed": seed, "shard": shard}
        if sat != tot:
            error, fo, code = (int(x) for x in expert)
            reason = (ERROR_NAMES[error] if error else
                      f"{Failure(code).name} at op {fo}" if fo >= 0 else "goal not met")
            failures.append({**base, "reason": reason, "goal_conditions": [sat, tot],
                             "length": n})
            continue
        base.update(episode_id=f"{split}-{shard:05d}-{b:04d}",
                    start_pose=[float(pose[0]), float(pose[1]), float(np.degrees(pose[2]))],
                    actions=[int(a) for a in actions], targets=[int(c) for c in targets],
                    subgoal_index=[int(x) for x in sg])
        episodes.append(_episode_record(host.specs[task.scene],
                                        (base, task, subgoals, [sat, tot], digests),
                                        cfg.annotations, cfg.held_out_annotations))
    return episodes, failures


_WORKER: dict = {}  # in a worker process: its HostContext


@contextlib.contextmanager
def cpu_only_children() -> Iterator[None]:
    """Processes started inside see ``JAX_PLATFORMS=cpu``; this process keeps the backend it
    has already initialised (building the generator's env made its arrays before any worker
    starts).

    Why: a spawned worker re-imports this module, and importing the env builds jax arrays, so
    on a GPU machine each worker would open the GPU, where this process already holds most of
    the memory (XLA preallocates it): the workers died with CUDA_ERROR_OUT_OF_MEMORY on an
    H100. They only draw, label and annotate on the host, so the CPU backend is what they
    need.
    """
    saved = os.environ.get("JAX_PLATFORMS")
    os.environ["JAX_PLATFORMS"] = "cpu"
    try:
        yield
    finally:
        if saved is None:
            os.environ.pop("JAX_PLATFORMS", None)
        else:
            os.environ["JAX_PLATFORMS"] = saved


def _init_worker(host: HostContext) -> None:
    _WORKER["host"] = host


def _worker_draw(split: str, shard: int) -> DrawnShard:
    return draw_shard(_WORKER["host"], split, shard)


def _worker_finish(split: str, shard: int, attempts: list[tuple]
                   ) -> tuple[list[dict], list[dict]]:
    return finish_attempts(_WORKER["host"], split, shard, attempts)


def replay(gen: Generator, episode: dict) -> tuple[Any, dict[str, str]]:
    """Re-runs a stored episode's actions in the env; returns (final state, the digests of
    its frames: ``{field: sha256}`` per ``DIGEST_FIELDS``, to compare with the episode's)."""
    scene = gen.names.index(episode["scene"])
    key = jax.random.PRNGKey(episode["reset_seed"])[None]
    state = gen._reset(jnp.asarray([scene], jnp.int32), key,
                       jnp.asarray([episode["start_pose"]], jnp.float32))
    digests = FrameDigests()
    digests.update({k: v[0] for k, v in host_frames(state.obs).items()})
    for a, c in zip(episode["actions"], episode["targets"]):
        state = gen._step(state, jnp.asarray([[a, c]], jnp.int32))
        digests.update({k: v[0] for k, v in host_frames(state.obs).items()})
    return state, digests.hexdigests()


def default_workers(batch: int) -> int:
    """Worker processes for the host part of shards (draws, labels, annotations): none for
    small batches (spawning one imports jax and mujoco, about 8 s on a 2-core CPU, while 64
    episodes take 0.3 s in process), else one per core but one, at most 8 (the main process
    and the frame hashing threads keep the rest)."""
    return 0 if batch < 256 else max(0, min(8, (os.cpu_count() or 1) - 1))


def generate(cfg: GenConfig, out: str | pathlib.Path, progress: bool = True,
             workers: int | None = None, slots: int | None = None,
             draw_ahead: int | None = None) -> dict:
    """Builds (or resumes) the dataset at ``out``; returns per-split counts, failures and
    seconds per phase. ``workers``: see ``Generator`` (default ``default_workers``);
    ``slots``: envs stepped together (default ``cfg.batch``), ``draw_ahead``: shards drawn
    while the device runs (``Generator.stream``); the data depend on neither."""
    if slots is not None and slots < 1:
        raise ValueError(f"slots must be >= 1, got {slots}")
    if draw_ahead is not None and draw_ahead < 0:
        raise ValueError(f"draw_ahead must be >= 0, got {draw_ahead}")
    mesh = data_mesh()  # several devices: the batch and the slots must split over them
    check_divisible(cfg.batch, mesh, "batch")
    check_divisible(slots or cfg.batch, mesh, "slots")
    vocab = Vocab.from_grammar()
    store = EpisodeStore.create(out, dataclasses.asdict(cfg), vocab_fingerprint=vocab.fingerprint)
    atomic_write_text(pathlib.Path(out) / "vocab.json", json.dumps(vocab.to_json()))
    gen = Generator(cfg, default_workers(cfg.batch) if workers is None else workers)
    try:
        return _generate_splits(gen, store, out, progress, slots, draw_ahead)
    finally:
        gen.close()


def _generate_splits(gen: Generator, store: EpisodeStore, out, progress: bool,
                     slots: int | None = None, draw_ahead: int | None = None) -> dict:
    """Each split's shards streamed through the env slots (``Generator.stream``); each
    shard's ``finish`` (labels, annotations, the store write) runs on a thread, in shard
    order, while the device goes on. A shard is queued only while the stored episodes plus a
    full batch per shard in flight fall short of the split's count; shards that end once the
    count is reached are dropped, so only the last stored shard is partly kept and what is
    stored does not depend on timing. Shards are drawn ahead only as far as that count
    reaches."""
    from tqdm import tqdm

    cfg = gen.cfg
    fail_path = pathlib.Path(out) / "failures.jsonl"
    summary = {}
    for split in SPLITS:
        want = int(cfg.episodes.get(split, 0))
        if want <= 0:
            continue
        have = sum(s["episodes"] for s in store.shards(split)
                   if store.has_shard(split, s["index"])) if split in store.splits() else 0
        count = {"have": have, "attempts": 0, "fails": 0}
        bar = tqdm(total=want, initial=min(have, want), desc=split, disable=not progress,
                   unit="ep")
        t0 = time.time()
        timing0, counts0 = dict(gen.timing), dict(gen.counts)

        def finish_and_store(r: ShardRollout) -> None:
            if count["have"] >= want:
                return  # queued before the count was reached, ended after
            episodes, failures = gen.finish(r)
            episodes = episodes[: want - count["have"]]
            tw = time.perf_counter()
            store.write_shard(r.split, r.shard, episodes)
            with open(fail_path, "a") as f:
                f.writelines(json.dumps(fl) + "\n" for fl in failures)
            gen.timing["write"] += time.perf_counter() - tw
            count["attempts"] += cfg.batch
            count["fails"] += len(failures)
            count["have"] += len(episodes)
            bar.update(len(episodes))
            bar.set_postfix(fail=count["fails"],
                            eps=f"{(count['have'] - have) / max(time.time() - t0, 1e-9):.1f}/s")

        shard = 0
        pending: list = []  # futures of the shards being finished

        stored = {s["index"] for s in store.shards(split)} if split in store.splits() else set()

        def left(in_flight: int) -> int:
            """Shards still to queue if every attempt succeeds."""
            busy = sum(not f.done() for f in pending)  # (read before the count it updates)
            return -(-(want - count["have"] - cfg.batch * (in_flight + busy)) // cfg.batch)

        def next_shard(in_flight: int) -> int | None:
            nonlocal shard
            if left(in_flight) <= 0:
                return None
            while store.has_shard(split, shard):
                shard += 1
            shard += 1
            return shard - 1

        def upcoming(last: int, in_flight: int, k: int) -> list[int]:
            """The shards ``next_shard`` gives after ``last`` (a guess: the count may grow
            with failures, and a stored shard may not check)."""
            k = min(k, left(in_flight))
            out = []
            while len(out) < k:
                last += 1
                if last not in stored:
                    out.append(last)
            return out

        with ThreadPoolExecutor(max_workers=1) as finisher:
            while count["have"] < want:
                for rollout in gen.stream(split, next_shard, slots, draw_ahead, upcoming):
                    for f in [f for f in pending if f.done()]:
                        f.result()  # re-raises what failed in finish or in the write
                        pending.remove(f)
                    pending.append(finisher.submit(finish_and_store, rollout))
                tw = time.perf_counter()
                for f in pending:
                    f.result()
                pending = []
                gen.timing["finish_wait"] += time.perf_counter() - tw
        bar.close()
        wall = time.time() - t0
        ticks = gen.counts["ticks"] - counts0.get("ticks", 0)
        summary[split] = {"episodes": count["have"], "attempts_this_run": count["attempts"],
                          "failures_this_run": count["fails"], "seconds": round(wall, 2),
                          # batched steps, and the share of their env slots acting
                          "rollout_ticks": ticks,
                          "batch_utilisation": round(
                              (gen.counts["env_steps"] - counts0.get("env_steps", 0))
                              / max(1, gen.counts["slot_steps"] - counts0.get("slot_steps", 0)),
                              3),
                          "phase_seconds": {k: round(v - timing0.get(k, 0.0), 2)
                                            for k, v in gen.timing.items()}}
    return summary


def build_parser() -> argparse.ArgumentParser:
    """The command line of ``main`` (``bench/bench_gen.py generate`` takes the same)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="data/episodes", help="dataset directory (resumed if present)")
    p.add_argument("--preset", choices=sorted(PRESETS), default="small")
    p.add_argument("--scene-dir", default="scenes_xml")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--batch", type=int, help="envs per expert rollout (= attempts per shard)")
    p.add_argument("--slots", type=int,
                   help="envs stepped together (default: --batch); a slot takes the next "
                        "attempt when its episode ends. The data do not depend on it")
    p.add_argument("--camera", type=int, default=64, help="egocentric camera resolution")
    p.add_argument("--train", type=int, help="train episodes (overrides the preset)")
    p.add_argument("--eval", type=int, help="episodes per evaluation split (overrides)")
    p.add_argument("--workers", type=int,
                   help="processes for drawing shards ahead and for labels and annotations "
                        "(default: cores - 1, at most 8, for batches of 256 or more; 0: in "
                        "this process)")
    p.add_argument("--draw-ahead", type=int,
                   help="shards drawn while the device runs (default: one per worker, else "
                        "1; 0: none). The data do not depend on it")
    p.add_argument("--compile-cache", default="~/.cache/lacma_mjx/jax",
                   help="persistent jax compilation cache ('' : off); a later run on the "
                        "machine skips most of the compile (about 80 s on an H100)")
    p.add_argument("--no-progress", action="store_true")
    return p


def config_from_args(p: argparse.ArgumentParser, args: argparse.Namespace) -> GenConfig:
    """The ``GenConfig`` of parsed ``build_parser`` arguments; bad values end in
    ``p.error``."""
    if args.workers is not None and args.workers < 0:
        p.error(f"--workers {args.workers}: must be >= 0")
    preset = PRESETS[args.preset]
    episodes = dict(preset["episodes"])
    if args.train is not None:
        episodes["train"] = args.train
    if args.eval is not None:
        for s in SPLITS[1:]:
            episodes[s] = args.eval
    if any(v < 0 for v in episodes.values()):
        p.error("episode counts must be >= 0")
    if args.camera < 8:
        p.error(f"--camera {args.camera}: need at least 8 pixels")
    cfg = GenConfig(scene_dir=args.scene_dir, episodes=episodes,
                    batch=args.batch or preset["batch"],
                    scenes_per_split=preset["scenes_per_split"], seed=args.seed,
                    camera=args.camera)
    if cfg.batch < 1:
        p.error("--batch must be >= 1")
    if args.slots is not None and args.slots < 1:
        p.error(f"--slots {args.slots}: must be >= 1")
    if args.draw_ahead is not None and args.draw_ahead < 0:
        p.error(f"--draw-ahead {args.draw_ahead}: must be >= 0")
    return cfg


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)
    cfg = config_from_args(p, args)
    enable_compile_cache(args.compile_cache)
    try:
        summary = generate(cfg, args.out, progress=not args.no_progress, workers=args.workers,
                           slots=args.slots, draw_ahead=args.draw_ahead)
    except (StoreError, ParallelError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps(summary, indent=1))
    print(f"dataset: {args.out} (manifest.json, failures.jsonl)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
