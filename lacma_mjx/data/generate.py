"""Builds expert demonstration sets: ``python -m lacma_mjx.data.generate``.

For every split (train / valid_seen on the training floorplans, valid_unseen / test_unseen on
held-out floorplans) it samples feasible tasks, runs the batched expert in the env, keeps the
episodes whose goal is met, labels meta-actions (both sets), writes annotations (train
templates, plus one from the held-out templates) and stores shards in an ``EpisodeStore``.
Every expert failure is appended to ``failures.jsonl`` with its reason.

A shard is one batch of ``batch`` attempts whose seeds follow from (seed, split, shard index),
so an interrupted run resumes at the first missing shard and produces the same data; a run
with another config on the same directory is refused by the store.

The small default finishes in a few minutes on a CPU; ``--preset alfred`` mirrors ALFRED's
size (21,000 train episodes, 800 per evaluation split) and wants a GPU.
"""

from __future__ import annotations

import argparse
import collections
import contextlib
import dataclasses
import hashlib
import json
import multiprocessing
import os
import pathlib
import sys
import time
from concurrent.futures import ProcessPoolExecutor, ThreadPoolExecutor
from typing import Any, Iterator

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.data.store import EpisodeStore, StoreError
from lacma_mjx.data.vocab import Vocab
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


def goal_checker(scenes: SceneBatch) -> Any:
    """Jitted ``(TaskArrays [B], WorldState [B]) -> (satisfied [B], total [B])`` over a batch
    of envs of ``scenes``: what the generator keeps an episode by, and what evaluation
    (``lacma_mjx.eval``) scores an agent's final state with."""
    return jax.jit(jax.vmap(
        lambda t, w: goals.goal_conditions(t, w, scenes.tables.ent_class[w.scene])))


def episode_tasks(episodes: list[dict]) -> goals.TaskArrays:
    """The stacked ``TaskArrays`` of stored episodes (their ``task`` field), for
    ``goal_checker``."""
    return goals.TaskArrays.stack([TaskSpec.from_json(ep["task"]) for ep in episodes])


def _shard_seed(cfg: GenConfig, split: str, shard: int) -> int:
    h = hashlib.sha256(f"{cfg.seed}/{split}/{shard}".encode()).digest()
    return int.from_bytes(h[:4], "little")


class Generator:
    """Holds the env, the expert and their compiled steps for one scene set."""

    def __init__(self, cfg: GenConfig, workers: int = 0):
        """``workers`` > 1: the host part of each shard (labels, annotations) runs in that
        many worker processes (spawned on first use; ``close`` ends them)."""
        self.cfg = cfg
        self.workers = workers
        self._pool: ProcessPoolExecutor | None = None
        self.split_scenes, self.scenes = generation_scenes(cfg)
        self.names = list(self.scenes.names)
        self.specs = {s.name: s.spec for s in self.scenes.scenes}
        self.env = HouseEnv(self.scenes, cfg.env_config())
        self.expert = Expert(self.env)
        self._reset, self._step = make_batched(self.env)
        self._feasible: dict[str, dict] = {}  # scene name -> sampler.feasible_by_type
        self._goals = goal_checker(self.scenes)
        self.timing: collections.Counter = collections.Counter()  # seconds per phase

    def _episode_records(self, jobs: list[tuple]) -> list[dict]:
        cfg = self.cfg
        if self.workers <= 1 or len(jobs) < 2 * self.workers:
            return _records(self.specs, cfg.annotations, cfg.held_out_annotations, jobs)
        if self._pool is None:
            self._pool = ProcessPoolExecutor(
                self.workers, mp_context=multiprocessing.get_context("spawn"),
                initializer=_init_worker,
                initargs=(self.specs, cfg.annotations, cfg.held_out_annotations))
        step = -(-len(jobs) // (4 * self.workers))  # 4 chunks a worker evens out the load
        chunks = [jobs[i:i + step] for i in range(0, len(jobs), step)]
        with cpu_only_children():  # the pool spawns its workers on the first submit
            futures = [self._pool.submit(_worker_records, chunk) for chunk in chunks]
        return [ep for future in futures for ep in future.result()]

    def close(self) -> None:
        """Ends the worker processes, if any."""
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None

    def sample_shard(self, split: str, shard: int) -> tuple[list, list, list[int], list[int]]:
        """The shard's ``batch`` feasible tasks, drawn from its seed: (tasks, (sub-goals, ops)
        per task, scene index per task, reset seed per task)."""
        rng = np.random.default_rng(_shard_seed(self.cfg, split, shard))
        pool = self.split_scenes[split]
        tasks, plans, scene_idx, seeds = [], [], [], []
        while len(tasks) < self.cfg.batch:
            name = pool[int(rng.integers(len(pool)))]
            if name not in self._feasible:
                self._feasible[name] = sampler.feasible_by_type(self.specs[name])
            try:
                task = sampler.sample_task(self.specs[name], rng, feasible=self._feasible[name])
            except InfeasibleTask:
                continue
            tasks.append(task)
            plans.append(planning.plan_task(self.specs[name], task))
            scene_idx.append(self.names.index(name))
            seeds.append(int(rng.integers(2**31 - 1)))
        return tasks, plans, scene_idx, seeds

    def reset_shard(self, plans: list, scene_idx: list[int], seeds: list[int]
                    ) -> tuple[Any, Program]:
        """The batched env reset and the expert programs of ``sample_shard``'s draw."""
        keys = jnp.stack([jax.random.PRNGKey(s) for s in seeds])
        state = self._reset(jnp.asarray(scene_idx, jnp.int32), keys)
        return state, Program.stack([planning.ops_array(ops) for _, ops in plans])

    def start(self, split: str, shard: int) -> "ShardRollout":
        """The device part of a shard of ``batch`` expert attempts (``finish`` is the host
        part; the generator runs shard k's finish beside shard k+1's start): samples and
        plans its tasks on the host, runs the batched expert and hashes every frame. Seconds
        accumulate in ``self.timing`` (tasks: sampling and planning; rollout: the batched
        expert on the device; hash_wait: the part of the frame hashing not hidden behind the
        rollout)."""
        cfg = self.cfg
        t0 = time.perf_counter()
        tasks, plans, scene_idx, seeds = self.sample_shard(split, shard)
        t1 = time.perf_counter()
        state, prog = self.reset_shard(plans, scene_idx, seeds)
        start_poses = np.asarray(state.pipeline_state.data.qpos[:, :3])
        hasher = FrameHasher(len(tasks)) if cfg.hash_frames else None
        on_step = None
        if hasher is not None:
            hasher.add(state.obs["rgb"], np.ones(len(tasks), bool))

            def on_step(t, s, live):
                hasher.add(s.obs["rgb"], live)

        with hasher or contextlib.nullcontext():
            out = self.expert.rollout(state, prog, on_step=on_step)
            t2 = time.perf_counter()
        t3 = time.perf_counter()  # (leaving the hasher waits for its last frames)
        for k, v in (("tasks", t1 - t0), ("rollout", t2 - t1), ("hash_wait", t3 - t2)):
            self.timing[k] += v
        return ShardRollout(split, shard, tasks, plans, seeds, start_poses, out,
                            hasher.hexdigests() if hasher is not None else None)

    def finish(self, r: "ShardRollout") -> tuple[list[dict], list[dict]]:
        """The host part of a shard: goal check, failures with their reason, meta-action
        labels and annotations of the episodes kept; returns (episodes, failures). Its
        seconds accumulate in ``self.timing["finish"]``."""
        t3 = time.perf_counter()
        out, tasks, split, shard = r.out, r.tasks, r.split, r.shard
        sat, tot = (np.asarray(x) for x in self._goals(goals.TaskArrays.stack(tasks),
                                                        out["env_state"].pipeline_state.world))
        es = out["expert"]
        jobs, failures = [], []
        for b, task in enumerate(tasks):
            n = int(out["length"][b])
            base = {"split": split, "scene": task.scene, "task": task.to_json(),
                    "reset_seed": r.seeds[b], "shard": shard}
            if sat[b] != tot[b]:
                fo = int(es.fail_op[b])
                reason = (ERROR_NAMES[int(es.error[b])] if es.error[b] else
                          f"{Failure(int(es.fail_code[b])).name} at op {fo}" if fo >= 0 else
                          "goal not met")
                failures.append({**base, "reason": reason, "goal_conditions": [int(sat[b]),
                                 int(tot[b])], "length": n})
                continue
            base.update(episode_id=f"{split}-{shard:05d}-{b:04d}",
                        start_pose=[float(r.start_poses[b, 0]), float(r.start_poses[b, 1]),
                                    float(np.degrees(r.start_poses[b, 2]))],
                        actions=[int(a) for a in out["actions"][b, :n]],
                        targets=[int(c) for c in out["targets"][b, :n]],
                        subgoal_index=[int(x) for x in out["subgoal_index"][b, :n]])
            jobs.append((base, task, r.plans[b][0], [int(sat[b]), int(tot[b])],
                         r.frames_sha256[b] if r.frames_sha256 is not None else None))
        episodes = self._episode_records(jobs)
        self.timing["finish"] += time.perf_counter() - t3
        return episodes, failures


@dataclasses.dataclass
class ShardRollout:
    """What ``Generator.start`` hands to ``Generator.finish``: the shard's tasks, plans and
    reset seeds, the agent's start poses, the rollout's arrays and the frames' sha256."""

    split: str
    shard: int
    tasks: list
    plans: list
    seeds: list[int]
    start_poses: np.ndarray
    out: dict
    frames_sha256: list[str] | None


class FrameHasher:
    """sha256 of every env's frames in step order, on worker threads while the device runs
    the next step (hashlib and the device-to-host copy release the GIL): one thread copies a
    step's frames to the host, ``threads`` threads hash a slice of the envs each (one slice
    per thread keeps each env's frames in order). At batch 1024, 64x64, one thread hashed a
    step in about 14 ms on the development CPU; larger batches need the slices.

    Use as a context manager: leaving it waits for every frame and re-raises a failed hash
    (rather than storing a wrong sha256)."""

    def __init__(self, n: int, threads: int | None = None):
        threads = threads or max(1, min(4, (os.cpu_count() or 1) - 1))
        self._hashes = [hashlib.sha256() for _ in range(n)]
        step = -(-n // threads)
        self._slices = [slice(i, min(n, i + step)) for i in range(0, n, step)]
        self._copier = ThreadPoolExecutor(max_workers=1)
        self._workers = [ThreadPoolExecutor(max_workers=1) for _ in self._slices]
        self._futures: list = []

    def add(self, rgb: Any, live: np.ndarray) -> None:
        """Queues one step's frames ``rgb`` [n, H, W, 3] (a device array) of the envs
        ``live`` [n]."""
        frames = self._copier.submit(np.asarray, rgb)
        self._futures += [w.submit(self._hash, frames, live, sl)
                          for w, sl in zip(self._workers, self._slices)]
        # drop finished hashes (``result`` re-raises a failed one here already)
        self._futures = [f for f in self._futures if not f.done() or f.result() is not None]

    def _hash(self, frames, live, sl: slice) -> None:
        arr = frames.result()
        for b in range(sl.start, sl.stop):
            if live[b]:
                self._hashes[b].update(arr[b].tobytes())

    def hexdigests(self) -> list[str]:
        return [h.hexdigest() for h in self._hashes]

    def __enter__(self) -> "FrameHasher":
        return self

    def __exit__(self, *exc) -> None:
        for f in self._futures:
            f.result()
        for w in (self._copier, *self._workers):
            w.shutdown()


def _episode_record(spec: Any, job: tuple, annotations: int, held_out: int) -> dict:
    """The stored record of one successful expert attempt: meta-action labels of both sets,
    the annotations (``annotations`` from the train templates, ``held_out`` from the
    held-out ones) and the rest of ``job`` (see ``Generator.finish``). Pure host work, so
    it may run in a worker process."""
    base, task, subgoals, goal_conditions, frames_sha = job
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
    if frames_sha is not None:
        ep["frames_sha256"] = frames_sha
    return ep


_WORKER: dict = {}  # in a worker process: the scene specs and annotation counts


@contextlib.contextmanager
def cpu_only_children() -> Iterator[None]:
    """Processes started inside see ``JAX_PLATFORMS=cpu``; this process keeps the backend it
    has already initialised (the rollout ran before any worker starts).

    Why: a spawned worker re-imports this module, and importing the env builds jax arrays, so
    on a GPU machine each worker would open the GPU, where this process already holds most of
    the memory (XLA preallocates it): the workers died with CUDA_ERROR_OUT_OF_MEMORY on an
    H100. They only label and annotate on the host, so the CPU backend is what they need.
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


def _init_worker(specs: dict, annotations: int, held_out: int) -> None:
    _WORKER.update(specs=specs, annotations=annotations, held_out=held_out)


def _records(specs: dict, annotations: int, held_out: int, jobs: list[tuple]) -> list[dict]:
    return [_episode_record(specs[job[1].scene], job, annotations, held_out) for job in jobs]


def _worker_records(jobs: list[tuple]) -> list[dict]:
    return _records(_WORKER["specs"], _WORKER["annotations"], _WORKER["held_out"], jobs)


def replay(gen: Generator, episode: dict) -> tuple[Any, str]:
    """Re-runs a stored episode's actions in the env; returns (final state, frames sha256)."""
    scene = gen.names.index(episode["scene"])
    key = jax.random.PRNGKey(episode["reset_seed"])[None]
    state = gen._reset(jnp.asarray([scene], jnp.int32), key,
                       jnp.asarray([episode["start_pose"]], jnp.float32))
    h = hashlib.sha256(np.asarray(state.obs["rgb"])[0].tobytes())
    for a, c in zip(episode["actions"], episode["targets"]):
        state = gen._step(state, jnp.asarray([[a, c]], jnp.int32))
        h.update(np.asarray(state.obs["rgb"])[0].tobytes())
    return state, h.hexdigest()


def default_workers(batch: int) -> int:
    """Worker processes for the host part of a shard: none for small batches (spawning one
    imports jax and mujoco, about 8 s on a 2-core CPU, while 64 episodes take 0.3 s in
    process), else one per core but one, at most 8."""
    return 0 if batch < 256 else max(0, min(8, (os.cpu_count() or 1) - 1))


def generate(cfg: GenConfig, out: str | pathlib.Path, progress: bool = True,
             workers: int | None = None) -> dict:
    """Builds (or resumes) the dataset at ``out``; returns per-split counts, failures and
    seconds per phase. ``workers``: see ``Generator`` (default ``default_workers``)."""
    vocab = Vocab.from_grammar()
    store = EpisodeStore.create(out, dataclasses.asdict(cfg), vocab_fingerprint=vocab.fingerprint)
    atomic_write_text(pathlib.Path(out) / "vocab.json", json.dumps(vocab.to_json()))
    gen = Generator(cfg, default_workers(cfg.batch) if workers is None else workers)
    try:
        return _generate_splits(gen, store, out, progress)
    finally:
        gen.close()


def _generate_splits(gen: Generator, store: EpisodeStore, out, progress: bool) -> dict:
    """Shards in order, two at a time: shard k's ``finish`` (labels, annotations, the store
    write) runs on a thread beside shard k+1's rollout, which the device runs meanwhile. A new
    shard starts only while the stored episodes plus a full batch for the shard in flight fall
    short of the split's count, so at most the last shard is partly kept."""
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
        count = {"have": have, "attempts": 0, "fails": 0, "ticks": 0, "env_steps": 0}
        bar = tqdm(total=want, initial=min(have, want), desc=split, disable=not progress,
                   unit="ep")
        t0 = time.time()
        timing0 = dict(gen.timing)

        def finish_and_store(r: ShardRollout) -> None:
            episodes, failures = gen.finish(r)
            episodes = episodes[: want - count["have"]]
            store.write_shard(r.split, r.shard, episodes)
            with open(fail_path, "a") as f:
                f.writelines(json.dumps(fl) + "\n" for fl in failures)
            count["attempts"] += cfg.batch
            count["ticks"] += r.out["actions"].shape[1]
            count["env_steps"] += int(r.out["length"].sum())
            count["fails"] += len(failures)
            count["have"] += len(episodes)
            bar.update(len(episodes))
            bar.set_postfix(fail=count["fails"],
                            eps=f"{(count['have'] - have) / max(time.time() - t0, 1e-9):.1f}/s")

        shard = 0
        pending = None  # the future of the shard being finished
        with ThreadPoolExecutor(max_workers=1) as finisher:
            while True:
                rollout = None
                if count["have"] + (cfg.batch if pending else 0) < want:
                    while store.has_shard(split, shard):
                        shard += 1
                    rollout = gen.start(split, shard)
                    shard += 1
                if pending is not None:
                    tw = time.perf_counter()
                    pending.result()  # re-raises what failed in finish or in the write
                    gen.timing["finish_wait"] += time.perf_counter() - tw
                    pending = None
                if rollout is not None:
                    pending = finisher.submit(finish_and_store, rollout)
                elif count["have"] >= want:
                    break
        bar.close()
        wall = time.time() - t0
        summary[split] = {"episodes": count["have"], "attempts_this_run": count["attempts"],
                          "failures_this_run": count["fails"], "seconds": round(wall, 2),
                          # batched steps, and the share of their env slots still acting
                          "rollout_ticks": count["ticks"],
                          "batch_utilisation": round(count["env_steps"] / max(
                              1, count["ticks"] * cfg.batch), 3),
                          "phase_seconds": {k: round(v - timing0.get(k, 0.0), 2)
                                            for k, v in gen.timing.items()}}
    return summary


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default="data/episodes", help="dataset directory (resumed if present)")
    p.add_argument("--preset", choices=sorted(PRESETS), default="small")
    p.add_argument("--scene-dir", default="scenes_xml")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--batch", type=int, help="envs per expert rollout (= attempts per shard)")
    p.add_argument("--camera", type=int, default=64, help="egocentric camera resolution")
    p.add_argument("--train", type=int, help="train episodes (overrides the preset)")
    p.add_argument("--eval", type=int, help="episodes per evaluation split (overrides)")
    p.add_argument("--workers", type=int,
                   help="processes for labels and annotations (default: cores - 1, at most "
                        "8, for batches of 256 or more; 0: in this process)")
    p.add_argument("--compile-cache", default="~/.cache/lacma_mjx/jax",
                   help="persistent jax compilation cache ('' : off); a later run on the "
                        "machine skips most of the compile (about 80 s on an H100)")
    p.add_argument("--no-progress", action="store_true")
    args = p.parse_args(argv)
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
    enable_compile_cache(args.compile_cache)
    try:
        summary = generate(cfg, args.out, progress=not args.no_progress, workers=args.workers)
    except StoreError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps(summary, indent=1))
    print(f"dataset: {args.out} (manifest.json, failures.jsonl)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
