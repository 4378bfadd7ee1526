"""Frames of stored episodes: batched replay in the env and an on-disk, memory-mapped cache.

Episodes store actions, not pixels (``docs/EPISODE_FORMAT.md``). Training needs the pixels
many times, so they are rendered once per split by replaying many episodes at once in one
batched env (each env with its own scene) and kept as ``.npy`` files that training reads
through ``mmap``::

    <store_root>/frames/<split>/rgb.npy     uint8   [N, H, W, 3]  N = sum of episode lengths
    <store_root>/frames/<split>/depth.npy   float16 [N, H, W]     metres
    <store_root>/frames/<split>/seg.npy     uint8   [N, H, W]     class ids (obs["class"])
    <store_root>/frames/<split>/index.json  key + episode_id -> (offset, length) + file info

Frame ``t`` of an episode (row ``offset + t``) is the observation *before* step ``t`` (t = 0:
the reset frame), so an episode of T actions has T frames. While replaying, the digests the
generator recorded over the reset frame and the frame after every action (T + 1 frames,
``generate.DIGEST_FIELDS``) are recomputed and compared: ``frames_sha256_all`` over rgb,
depth (float16) and seg, and ``frames_sha256`` over rgb alone. A store made before depth and
seg were hashed has only ``frames_sha256``: its episodes are checked on rgb alone, with a
warning, and the index lists them under ``replay_check.rgb_only``.

The cache is keyed by the store's ``config_hash``, the split's shard sha256s and the camera
size; ``FrameCache.open`` refuses a cache of another key (stale) or with missing / truncated
/ mis-shaped files (corrupt), and ``ensure_frames`` rebuilds it (or refuses with
``on_stale="error"``). A build writes temp files (``.<name>.<random>.tmp``), removes the old
``index.json`` first and writes the new one last, so a crash never leaves an index beside
files it does not describe; leftover temp files are ignored and cleaned by the next build.
One builder per split at a time (a lock file enforces it).

Prebuild caches with ``python -m lacma_mjx.data.frames --dataset DIR [--split train ...]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import datetime
import fcntl
import hashlib
import json
import os
import pathlib
import sys
import tempfile
import time
import warnings
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data import generate as gen_mod
from lacma_mjx.data.store import EpisodeStore, StoreError, package_versions
from lacma_mjx.sim.actions import Action
from lacma_mjx.sim.env import HouseEnv, make_batched
from lacma_mjx.utils import atomic_write_text

FORMAT = "lacma_mjx.frames"
FORMAT_VERSION = 1
INDEX = "index.json"
LOCK = ".lock"
# name -> (obs key, dtype, trailing shape given (H, W))
ARRAYS: dict[str, tuple[str, np.dtype, Callable[[int, int], tuple[int, ...]]]] = {
    "rgb": ("rgb", np.dtype(np.uint8), lambda h, w: (h, w, 3)),
    "depth": ("depth", np.dtype(np.float16), lambda h, w: (h, w)),
    "seg": ("class", np.dtype(np.uint8), lambda h, w: (h, w)),
}
HASH_MODES = ("error", "warn", "off")
_HASH_CHUNK = 1 << 24


class FrameError(Exception):
    """Frames that cannot be rendered or read; the message names the episode or file."""


class ReplayMismatchError(FrameError):
    """A replay rendered other frames than the generator saw (a digest of
    ``generate.DIGEST_FIELDS`` differs); ``differs`` maps each episode id to those fields."""

    def __init__(self, message: str, episode_ids: Sequence[str],
                 differs: Mapping[str, Sequence[str]] | None = None):
        super().__init__(message)
        self.episode_ids = list(episode_ids)
        self.differs = {k: list(v) for k, v in (differs or {}).items()}


class FrameCacheError(FrameError):
    """A frame cache that is missing, stale (another key) or corrupt; ``reason`` says which."""

    def __init__(self, message: str, reason: str):
        super().__init__(message)
        self.reason = reason  # "missing" | "stale" | "corrupt"


# ------------------------------------------------------------------------------ replay


def _resolve_scene_dir(scene_dir: str, store_root: pathlib.Path | None) -> str:
    """A relative ``scene_dir`` of a manifest was relative to the generator's working
    directory: try there, then beside the store, then the source checkout."""
    p = pathlib.Path(scene_dir)
    if p.is_absolute() or p.is_dir():
        return str(p)
    candidates = [pathlib.Path(__file__).resolve().parents[2] / p]
    if store_root is not None:
        candidates.insert(0, store_root.parent / p)
    for c in candidates:
        if c.is_dir():
            return str(c)
    return str(p)


class Replayer:
    """The env of a store's generation config, with its batched reset / step compiled once.

    The scene batch is the generator's own (``generate.generation_scenes``), so scene indices
    and rendering are those of the run that made the episodes.
    """

    def __init__(self, config: Mapping | gen_mod.GenConfig, *, scene_dir: str | None = None,
                 store_root: str | os.PathLike | None = None):
        if isinstance(config, gen_mod.GenConfig):
            cfg = config
        else:
            fields = {f.name for f in dataclasses.fields(gen_mod.GenConfig)}
            unknown = sorted(set(config) - fields)
            if unknown:
                raise FrameError(f"generation config has keys this code does not know: "
                                 f"{unknown} (made by another version?)")
            cfg = gen_mod.GenConfig(**config)
        root = pathlib.Path(store_root) if store_root is not None else None
        cfg = dataclasses.replace(
            cfg, scene_dir=scene_dir or _resolve_scene_dir(cfg.scene_dir, root))
        self.cfg = cfg
        _, self.scenes = gen_mod.generation_scenes(cfg)
        self.env = HouseEnv(self.scenes, cfg.env_config())
        self._reset, self._step = make_batched(self.env)
        self.names = list(self.scenes.names)

    @classmethod
    def from_generator(cls, gen: gen_mod.Generator) -> Replayer:
        """Shares a ``Generator``'s env and compiled functions (no second compile)."""
        self = cls.__new__(cls)
        self.cfg, self.scenes, self.env = gen.cfg, gen.scenes, gen.env
        self._reset, self._step = gen._reset, gen._step
        self.names = list(gen.names)
        return self

    @property
    def camera(self) -> tuple[int, int]:
        """(height, width) of the frames."""
        cam = self.env.config.camera
        return int(cam.height), int(cam.width)

    def replay(self, episodes: Sequence[Mapping], batch_size: int,
               write: Callable[[np.ndarray, np.ndarray, dict[str, np.ndarray]], None],
               ) -> list[dict[str, str]]:
        """Replays ``episodes`` (at most ``batch_size``) in one batched env and returns the
        digests of each one's T + 1 frames (``{field: sha256}``, ``generate.DIGEST_FIELDS``:
        rgb / depth / seg as the cache stores them, and rgb alone).

        ``write(lanes, t, frames)`` receives, before every step t, the frames of the episodes
        still running (``lanes`` index ``episodes``; ``frames`` maps rgb / depth / seg to
        arrays with one row per lane, depth already float16). Unused lanes replay a copy of
        the first episode so every call has the same shape (one compile); shorter action
        streams are padded with Stop and their frames past the end are not passed on.
        """
        n = len(episodes)
        if not 1 <= n <= batch_size:
            raise ValueError(f"need 1..{batch_size} episodes, got {n}")
        lanes = list(episodes) + [episodes[0]] * (batch_size - n)
        scene_idx = []
        for ep in lanes:
            try:
                scene_idx.append(self.names.index(ep["scene"]))
            except ValueError:
                raise FrameError(
                    f"episode {ep['episode_id']!r}: scene {ep['scene']!r} is not among the "
                    f"{len(self.names)} scenes of the generation config") from None
        lengths = np.array([len(ep["actions"]) for ep in lanes])
        horizon = int(lengths[:n].max())
        acts = np.full((batch_size, horizon, 2), [int(Action.STOP), 0], np.int32)
        for b, ep in enumerate(lanes):
            acts[b, : lengths[b], 0] = ep["actions"]
            acts[b, : lengths[b], 1] = ep["targets"]
        keys = jnp.stack([jax.random.PRNGKey(int(ep["reset_seed"])) for ep in lanes])
        poses = jnp.asarray([ep["start_pose"] for ep in lanes], jnp.float32)
        state = self._reset(jnp.asarray(scene_idx, jnp.int32), keys, poses)
        hashes = [gen_mod.FrameDigests() for _ in range(n)]
        real = np.arange(batch_size) < n
        for t in range(horizon + 1):
            obs = gen_mod.host_frames(state.obs)
            frames = {name: obs[name].astype(dtype, copy=False)
                      for name, (_, dtype, _) in ARRAYS.items()}
            for b in range(n):
                if t <= lengths[b]:  # the reset frame and the frame after every action
                    hashes[b].update({name: arr[b] for name, arr in frames.items()})
            live = np.nonzero(real & (t < lengths))[0]
            if live.size:
                write(live, np.full(live.shape, t), {k: v[live] for k, v in frames.items()})
            if t < horizon:
                state = self._step(state, jnp.asarray(acts[:, t]))
        return [h.hexdigests() for h in hashes]

    def render(self, episodes: Sequence[Mapping], batch_size: int | None = None,
               check_hash: str = "error") -> list[dict[str, np.ndarray]]:
        """Frames of a few episodes in memory (``{rgb, depth, seg}`` with T rows each), for
        inspection and tests; the cache (``ensure_frames``) is the path for whole splits."""
        batch_size = batch_size or len(episodes)
        h, w = self.camera
        out = [{k: np.zeros((len(ep["actions"]),) + shape(h, w), dt)
                for k, (_, dt, shape) in ARRAYS.items()} for ep in episodes]
        for i in range(0, len(episodes), batch_size):
            chunk = episodes[i: i + batch_size]

            def write(lanes, t, frames, _i=i):
                for j, (b, tt) in enumerate(zip(lanes, t)):
                    for k, v in frames.items():
                        out[_i + b][k][tt] = v[j]

            digests = self.replay(chunk, batch_size, write)
            if check_hash != "off":
                _check_hashes(chunk, [_differing(ep, d) for ep, d in zip(chunk, digests)],
                              check_hash)
        return out


def _differing(episode: Mapping, digests: Mapping[str, str]) -> list[str]:
    """The digest fields (``generate.DIGEST_FIELDS``) the episode records and the replay's
    ``digests`` differ in (empty: the same frames, as far as the episode's digests tell)."""
    return [field for field in gen_mod.DIGEST_FIELDS
            if episode.get(field) is not None and episode[field] != digests.get(field)]


def _describe(episode: Mapping, fields: Sequence[str]) -> str:
    eid = episode["episode_id"]
    if "frames_sha256" in fields:
        return f"{eid!r} (rgb differs: frames_sha256)"
    if episode.get("frames_sha256") is not None:
        return f"{eid!r} (depth or seg differs, rgb is the same: frames_sha256_all)"
    return f"{eid!r} ({', '.join(fields)})"


def rgb_only(episodes: Sequence[Mapping]) -> list[str]:
    """Ids of the episodes with the rgb digest ``frames_sha256`` but no
    ``frames_sha256_all`` (made before depth and seg were hashed): a replay can check their
    rgb only."""
    return [ep["episode_id"] for ep in episodes
            if ep.get("frames_sha256") is not None and ep.get("frames_sha256_all") is None]


def _check_hashes(episodes: Sequence[Mapping], differs: Sequence[Sequence[str]], mode: str,
                  note: str = "") -> list[str]:
    """Reports the episodes whose replay differs (``differs``: per episode, the digest fields
    that differ, ``_differing``) per ``mode``: raises ``ReplayMismatchError`` naming them
    ("error"), warns ("warn"); returns the mismatched ids."""
    if mode == "off":
        return []
    bad = [(ep, list(f)) for ep, f in zip(episodes, differs) if f]
    if not bad:
        return []
    ids = [ep["episode_id"] for ep, _ in bad]
    msg = (f"replay renders other frames than the generator saw for episode(s) "
           f"{', '.join(_describe(ep, f) for ep, f in bad)}: the simulator, the scenes or "
           f"package versions changed since the store was made{note}")
    if mode == "error":
        raise ReplayMismatchError(msg + " (check_hash='warn' keeps the frames)", ids,
                                  {ep["episode_id"]: f for ep, f in bad})
    warnings.warn(msg, stacklevel=3)
    return ids


_REPLAYERS: dict[tuple[str, str | None], Replayer] = {}


def replayer_for(store: EpisodeStore, scene_dir: str | None = None) -> Replayer:
    """The ``Replayer`` of a store's config, built once per process (compiles are costly)."""
    key = (store.manifest["config_hash"], scene_dir)
    if key not in _REPLAYERS:
        if len(_REPLAYERS) >= 2:
            _REPLAYERS.pop(next(iter(_REPLAYERS)))
        _REPLAYERS[key] = Replayer(store.config, scene_dir=scene_dir, store_root=store.root)
    return _REPLAYERS[key]


# ------------------------------------------------------------------------------ the cache


def cache_dir(store: EpisodeStore, split: str) -> pathlib.Path:
    """``<store_root>/frames/<split>``."""
    return pathlib.Path(store.root) / "frames" / split


def cache_key(store: EpisodeStore, split: str, camera: tuple[int, int]) -> dict:
    """What a cache must have been built from to be valid for ``split`` of ``store``."""
    return {"format": FORMAT, "format_version": FORMAT_VERSION, "split": split,
            "config_hash": store.manifest["config_hash"],
            "shards": [s["sha256"] for s in store.shards(split)],
            "camera": [int(camera[0]), int(camera[1])]}


def store_camera(store: EpisodeStore) -> tuple[int, int]:
    """(height, width) of the generation camera recorded in the store's config."""
    cfg = store.config
    size = int(cfg.get("camera", gen_mod.GenConfig.camera))
    return size, size


class FrameCache:
    """A built, checked frame cache of one split, memory-mapped.

    ``rgb`` / ``depth`` / ``seg`` are read-only ``np.memmap`` arrays over all frames;
    ``span(episode_id)`` gives (offset, length) of an episode's rows.
    """

    def __init__(self, path: pathlib.Path, index: dict, arrays: dict[str, np.ndarray]):
        self.path = path
        self.index = index
        self.key = index["key"]
        self.rgb, self.depth, self.seg = arrays["rgb"], arrays["depth"], arrays["seg"]
        self._spans = {eid: (int(o), int(n)) for eid, o, n in index["episodes"]}

    @classmethod
    def open(cls, path: str | os.PathLike, key: Mapping | None = None) -> FrameCache:
        """Opens the cache at ``path``; raises ``FrameCacheError`` if it is missing, was
        built for another ``key`` (stale) or its files are missing, truncated or of the
        wrong shape / dtype (corrupt)."""
        path = pathlib.Path(path)
        ipath = path / INDEX

        def fail(reason: str, problem: str) -> FrameCacheError:
            return FrameCacheError(f"frame cache {path}: {problem}", reason)

        if not ipath.is_file():
            raise fail("missing", f"no {INDEX} (not built, or a build was interrupted)")
        try:
            index = json.loads(ipath.read_text(encoding="utf-8"))
            spans = index["episodes"]
            total = int(index["frames"])
            files = index["files"]
            camera = index["key"]["camera"]
        except (OSError, UnicodeDecodeError, ValueError, KeyError, TypeError) as err:
            raise fail("corrupt", f"unreadable {INDEX}: {err!r}") from None
        if key is not None and index["key"] != dict(key):
            diff = [f"{k}: cache {_short(index['key'].get(k))} vs wanted {_short(v)}"
                    for k, v in key.items() if index["key"].get(k) != v]
            raise fail("stale", "built for another store config / split / camera ("
                       + "; ".join(diff) + ")")
        end = 0
        for row in spans:
            eid, off, n = row
            if off != end or n < 1:
                raise fail("corrupt", f"{INDEX}: episode {eid!r} spans rows {off}..{off + n} "
                                      f"(expected to start at {end})")
            end += n
        if end != total:
            raise fail("corrupt", f"{INDEX}: episodes cover {end} frames, index says {total}")
        h, w = camera
        arrays = {}
        for name, (_, dtype, shape) in ARRAYS.items():
            fpath = path / f"{name}.npy"
            want = (total,) + shape(h, w)
            if not fpath.is_file():
                raise fail("corrupt", f"{fpath.name} is missing")
            info = files.get(name, {})
            size = fpath.stat().st_size
            if info.get("bytes") is not None and size != info["bytes"]:
                raise fail("corrupt", f"{fpath.name} is {size} bytes, the index says "
                                      f"{info['bytes']} (truncated or replaced)")
            try:
                arr = np.load(fpath, mmap_mode="r" if total else None, allow_pickle=False)
            except (OSError, ValueError, EOFError) as err:
                raise fail("corrupt", f"{fpath.name} is unreadable or truncated: {err}") from None
            if arr.shape != want or arr.dtype != dtype:
                raise fail("corrupt", f"{fpath.name} has shape {arr.shape} {arr.dtype}, "
                                      f"expected {want} {dtype}")
            arrays[name] = arr
        return cls(path, index, arrays)

    def __len__(self) -> int:
        return len(self._spans)

    def __contains__(self, episode_id: str) -> bool:
        return episode_id in self._spans

    @property
    def episode_ids(self) -> list[str]:
        return [row[0] for row in self.index["episodes"]]

    @property
    def camera(self) -> tuple[int, int]:
        h, w = self.key["camera"]
        return int(h), int(w)

    def span(self, episode_id: str) -> tuple[int, int]:
        """(offset, length) of the episode's rows; FrameError if it is not in the cache."""
        try:
            return self._spans[episode_id]
        except KeyError:
            raise FrameError(f"frame cache {self.path}: no frames for episode "
                             f"{episode_id!r}") from None

    def episode(self, episode_id: str) -> dict[str, np.ndarray]:
        """The episode's frames (views into the memory maps): rgb [T,H,W,3], depth, seg."""
        off, n = self.span(episode_id)
        return {"rgb": self.rgb[off: off + n], "depth": self.depth[off: off + n],
                "seg": self.seg[off: off + n]}

    def verify(self) -> None:
        """Reads every file and compares its sha256 with the index (slow: all bytes)."""
        for name in ARRAYS:
            fpath = self.path / f"{name}.npy"
            digest = _file_sha256(fpath)
            if digest != self.index["files"][name]["sha256"]:
                raise FrameCacheError(f"frame cache {self.path}: {fpath.name} checksum "
                                      f"mismatch (corrupt)", "corrupt")


def _short(v: Any, n: int = 80) -> str:
    s = json.dumps(v) if not isinstance(v, str) else repr(v)
    return s if len(s) <= n else s[: n - 3] + "..."


def _file_sha256(path: pathlib.Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(_HASH_CHUNK):
            h.update(chunk)
    return h.hexdigest()


def _fsync_dir(path: pathlib.Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def generation_batch(store: EpisodeStore) -> int:
    """Envs per batch of the generator run that made ``store`` (its ``config["batch"]``)."""
    return max(1, int(store.config.get("batch", 1)))


def build_frames(store: EpisodeStore, split: str, *, batch_size: int | None = None,
                 progress: bool = True, check_hash: str = "error",
                 retry_batch_size: int | None = None, replayer: Replayer | None = None,
                 scene_dir: str | None = None) -> FrameCache:
    """Replays every episode of ``split`` and (re)writes its frame cache atomically.

    Episodes are replayed sorted by length (``batch_size`` at a time, default the
    generator's batch, so short ones do not wait on long ones) and written to their rows in
    store order. XLA may round a shading value differently at another batch size (seen on a
    CPU: one colour step of one pixel in one frame of one episode at batch 32, where the
    generator ran batch 8; no state diverged), so episodes
    whose digests (``frames_sha256_all``: rgb, depth, seg; ``frames_sha256``: rgb) differ are
    replayed again at ``retry_batch_size`` (default the generator's batch; skipped when it
    equals ``batch_size``) and their rows rewritten. ``check_hash`` then decides about what
    still differs: "error" raises ``ReplayMismatchError`` naming the episodes (nothing is
    cached), "warn" warns and keeps their frames (listed in the index), "off" skips the check
    and the retry. Episodes with the rgb digest only (a store made before depth and seg were
    hashed) are checked on rgb, with a warning; the index lists them as ``rgb_only``.
    """
    from tqdm import tqdm

    if check_hash not in HASH_MODES:
        raise ValueError(f"check_hash must be one of {HASH_MODES}, got {check_hash!r}")
    batch_size = batch_size or generation_batch(store)
    retry_batch_size = retry_batch_size or generation_batch(store)
    if batch_size < 1 or retry_batch_size < 1:
        raise ValueError(f"batch sizes must be >= 1, got {batch_size}, {retry_batch_size}")
    episodes = store.load_split(split)
    rp = replayer or replayer_for(store, scene_dir)
    if rp.camera != store_camera(store):
        raise FrameError(f"replayer camera {rp.camera} differs from the store's generation "
                         f"camera {store_camera(store)}")
    key = cache_key(store, split, rp.camera)
    h, w = rp.camera
    lengths = [len(ep["actions"]) for ep in episodes]
    offsets = np.concatenate([[0], np.cumsum(lengths)]).astype(np.int64)
    total = int(offsets[-1])
    path = cache_dir(store, split)
    path.mkdir(parents=True, exist_ok=True)
    with open(path / LOCK, "a+") as lock:
        try:
            fcntl.flock(lock.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise FrameError(f"frame cache {path}: another process is building it") from None
        for leftover in path.glob(".*.tmp"):  # an interrupted build's; no writer runs now
            leftover.unlink(missing_ok=True)
        # The old index goes first: from here until the new one is written, the directory
        # holds no cache anyone would trust.
        (path / INDEX).unlink(missing_ok=True)
        tmp: dict[str, str] = {}
        try:
            arrays = {}
            for name, (_, dtype, shape) in ARRAYS.items():
                fd, tmp[name] = tempfile.mkstemp(dir=path, prefix=f".{name}.npy.", suffix=".tmp")
                os.close(fd)
                full = (total,) + shape(h, w)
                if total:
                    arrays[name] = np.lib.format.open_memmap(tmp[name], mode="w+", dtype=dtype,
                                                             shape=full)
                else:  # np.memmap cannot map an empty file
                    with open(tmp[name], "wb") as f:
                        np.save(f, np.zeros(full, dtype))
            order = sorted(range(len(episodes)), key=lambda i: (lengths[i], i))
            unchecked = [ep["episode_id"] for ep in episodes
                         if not any(ep.get(f) for f in gen_mod.DIGEST_FIELDS)]
            partial = rgb_only(episodes)
            if partial and check_hash != "off":
                warnings.warn(
                    f"{store.root} split {split!r}: {len(partial)} of {len(episodes)} "
                    f"episodes have only the rgb digest frames_sha256 (made before depth and "
                    f"seg were hashed, e.g. {partial[0]!r}): their replayed depth and seg are "
                    f"not checked against the generator's; regenerate the store (into a new "
                    f"directory) for the full check", stacklevel=2)

            def run(order: list[int], bs: int, bar) -> dict[int, list[str]]:
                """Replays episodes ``order`` into their rows; returns the mismatched (index
                -> the digest fields that differ)."""
                bad: dict[int, list[str]] = {}
                t0 = time.time()
                for i in range(0, len(order), bs):
                    idx = order[i: i + bs]
                    chunk = [episodes[j] for j in idx]
                    base = offsets[idx]

                    def write(lanes, t, frames, _base=base):
                        rows = _base[lanes] + t
                        for name, arr in arrays.items():
                            arr[rows] = frames[name]

                    digests = rp.replay(chunk, bs, write)
                    if check_hash != "off":
                        for j, ep, d in zip(idx, chunk, digests):
                            if fields := _differing(ep, d):
                                bad[j] = fields
                    bar.update(sum(lengths[j] for j in idx))
                    bar.set_postfix(fps=f"{bar.n / max(time.time() - t0, 1e-9):.0f}",
                                    mismatched=len(bad))
                bar.close()
                return bad

            bad = run(order, batch_size, tqdm(total=total, desc=f"frames {split}",
                                              unit="frame", disable=not progress))
            retried = [episodes[j]["episode_id"] for j in bad]
            note = ""
            if bad and retry_batch_size != batch_size:
                bad = run(list(bad), retry_batch_size, tqdm(
                    total=sum(lengths[j] for j in bad), desc=f"frames {split} (retry at "
                    f"batch {retry_batch_size})", unit="frame", disable=not progress))
                note = f" (also when replayed again at batch {retry_batch_size})"
            elif bad:
                note = f" (replayed at the generator's batch size {batch_size})"
            mismatched = _check_hashes([episodes[j] for j in bad], list(bad.values()),
                                       check_hash, note)
            files = {}
            for arr in arrays.values():
                arr.flush()
            arrays.clear()  # closes the maps
            for name, tpath in tmp.items():
                with open(tpath, "rb+") as f:
                    os.fsync(f.fileno())
                files[name] = {"bytes": os.path.getsize(tpath),
                               "sha256": _file_sha256(pathlib.Path(tpath))}
            for name, tpath in tmp.items():
                os.replace(tpath, path / f"{name}.npy")
            tmp.clear()
            _fsync_dir(path)
            index = {"key": key, "frames": total,
                     "episodes": [[ep["episode_id"], int(offsets[i]), lengths[i]]
                                  for i, ep in enumerate(episodes)],
                     "files": files,
                     "replay_check": {"mode": check_hash, "batch_size": batch_size,
                                      "retried": retried, "mismatched": mismatched,
                                      "without_hash": unchecked, "rgb_only": partial},
                     "versions": package_versions(),
                     "created": datetime.datetime.now(datetime.timezone.utc).isoformat(
                         timespec="seconds")}
            atomic_write_text(path / INDEX, json.dumps(index) + "\n")
        finally:
            for tpath in tmp.values():
                if os.path.exists(tpath):
                    os.unlink(tpath)
    return FrameCache.open(path, key)


def ensure_frames(store: EpisodeStore | str | os.PathLike, split: str, *,
                  batch_size: int | None = None, progress: bool = True,
                  on_stale: str = "rebuild", check_hash: str = "error",
                  retry_batch_size: int | None = None, replayer: Replayer | None = None,
                  scene_dir: str | None = None) -> FrameCache:
    """The frame cache of ``split``: opened if valid, else built by batched replay.

    A stale (other key) or corrupt cache is rebuilt with a warning saying why, or refused
    with ``FrameCacheError`` when ``on_stale="error"``. See ``build_frames`` for the rest.
    """
    if on_stale not in ("rebuild", "error"):
        raise ValueError(f"on_stale must be 'rebuild' or 'error', got {on_stale!r}")
    if not isinstance(store, EpisodeStore):
        store = EpisodeStore.open(store)
    camera = replayer.camera if replayer is not None else store_camera(store)
    key = cache_key(store, split, camera)
    try:
        return FrameCache.open(cache_dir(store, split), key)
    except FrameCacheError as err:
        if err.reason != "missing":
            if on_stale == "error":
                raise
            warnings.warn(f"{err}; rebuilding it", stacklevel=2)
    return build_frames(store, split, batch_size=batch_size, progress=progress,
                        check_hash=check_hash, retry_batch_size=retry_batch_size,
                        replayer=replayer, scene_dir=scene_dir)



def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description="Builds (or checks) the frame caches of a store.")
    p.add_argument("--dataset", required=True, help="episode store directory")
    p.add_argument("--split", action="append", help="split(s) to build (default: all)")
    p.add_argument("--batch-size", type=int, help="envs replayed at once (default: the "
                   "generator's batch)")
    p.add_argument("--scene-dir", help="scene directory (default: the manifest's)")
    p.add_argument("--check-hash", choices=HASH_MODES, default="error")
    p.add_argument("--no-progress", action="store_true")
    args = p.parse_args(argv)
    try:
        store = EpisodeStore.open(args.dataset)
        for split in args.split or store.splits():
            t0 = time.time()
            cache = ensure_frames(store, split, batch_size=args.batch_size,
                                  progress=not args.no_progress, check_hash=args.check_hash,
                                  scene_dir=args.scene_dir)
            print(f"{split}: {len(cache)} episodes, {cache.rgb.shape[0]} frames "
                  f"{cache.camera} at {cache.path} ({time.time() - t0:.1f}s)")
    except (FrameError, StoreError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
