"""The on-disk episode store: gzip'd JSON-lines shards plus a manifest with checksums.

An episode is small (task spec, actions, target classes, sub-goal indices, meta-action labels,
instructions): pixels are re-rendered by replaying the actions in the simulator, so a
100k-episode dataset is megabytes. Layout and every field are documented in
``docs/EPISODE_FORMAT.md``::

    <root>/manifest.json                 # rewritten atomically after every shard
    <root>/<split>/shard_00000.jsonl.gz  # one JSON episode per line, gzip with mtime=0

Integrity rules that the generator relies on for resuming:

* shard files and the manifest are written with ``atomic_write_bytes`` (temp file + rename),
  the shard first, then the manifest; a crash leaves either the old or the new file;
* a shard counts as done (``has_shard``) only when the manifest lists it, its file exists and
  the file's sha256 matches the manifest: a shard written just before a crash, not yet in the
  manifest, is simply redone;
* ``create`` on an existing store resumes it only if the generation config is the same
  (``config_hash``); otherwise it raises, naming the differing keys, and touches nothing.

A store has one writer at a time: two processes writing shards to one store would each
rewrite the manifest from their own copy.
"""

from __future__ import annotations

import copy
import datetime
import gzip
import hashlib
import importlib.metadata
import json
import math
import pathlib
import platform
import re
import warnings
import zlib
from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import Any, NoReturn

import lacma_mjx
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import INTERACTIONS, NUM_ACTIONS
from lacma_mjx.tasks.spec import Subgoal, TaskSpec
from lacma_mjx.utils import atomic_write_bytes, atomic_write_text, config_diff

FORMAT = "lacma_mjx.episodes"
FORMAT_VERSION = 1
MANIFEST = "manifest.json"

REQUIRED_KEYS: tuple[str, ...] = (
    "episode_id",
    "split",
    "scene",
    "task",
    "reset_seed",
    "start_pose",
    "actions",
    "targets",
    "subgoal_index",
    "subgoals",
    "meta_actions",
    "annotations",
)
STEP_KEYS: tuple[str, ...] = ("actions", "targets", "subgoal_index")
ANNOTATION_KEYS: tuple[str, ...] = ("goal", "instructions", "template_ids", "held_out")
VERSION_PACKAGES: tuple[str, ...] = ("lacma_mjx", "mujoco", "jax")

# Split names become directory names: keep them to one plain path component.
_SPLIT_RE = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-]*$")
# Level 6 is zlib's default: ~2x faster than 9 and within a few percent on JSON text.
_GZIP_LEVEL = 6


class StoreError(Exception):
    """A store that cannot be created, opened, written or read; the message says which file
    or episode and what is wrong."""


# ------------------------------------------------------------------------------- helpers


def canonical_json(obj: Any) -> str:
    """Sorted keys, no whitespace, no NaN: the same value always gives the same text (for
    hashes and deterministic shard bytes)."""
    return json.dumps(
        obj,
        sort_keys=True,
        separators=(",", ":"),
        ensure_ascii=False,
        allow_nan=False,
        default=_json_default,
    )


def config_hash(config: Mapping) -> str:
    """sha256 (hex) of the canonical JSON of a generation config."""
    try:
        text = canonical_json(config)
    except (TypeError, ValueError) as err:
        raise StoreError(f"config is not JSON-serialisable: {err}") from None
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def package_versions() -> dict[str, str]:
    """Versions of the packages that decide what a replay renders, for the manifest."""
    out = {}
    for name in VERSION_PACKAGES:
        try:
            out[name] = importlib.metadata.version(name)
        except importlib.metadata.PackageNotFoundError:
            # Run from a checkout (PYTHONPATH=.) the package has no metadata; the code that
            # runs still knows its own version.
            out[name] = lacma_mjx.__version__ if name == "lacma_mjx" else "unknown"
    out["python"] = platform.python_version()
    return out


def shard_name(index: int) -> str:
    return f"shard_{index:05d}.jsonl.gz"


def encode_shard(episodes: Sequence[Mapping]) -> bytes:
    """Episodes -> shard bytes: canonical JSON lines, gzip with mtime 0 (deterministic)."""
    text = "".join(canonical_json(ep) + "\n" for ep in episodes)
    return gzip.compress(text.encode("utf-8"), compresslevel=_GZIP_LEVEL, mtime=0)


def _json_default(obj: Any) -> Any:
    # numpy scalars and arrays (what a batched generator produces) without importing numpy.
    if hasattr(obj, "tolist"):
        return obj.tolist()
    if hasattr(obj, "item"):
        return obj.item()
    raise TypeError(f"{type(obj).__name__} is not JSON-serialisable")


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _short(value: Any, limit: int = 80) -> str:
    try:
        text = canonical_json(value)
    except (TypeError, ValueError):
        text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


# ---------------------------------------------------------------------------- validation


def _is_int(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool)


def _is_number(x: Any) -> bool:
    return (isinstance(x, (int, float)) and not isinstance(x, bool)) and math.isfinite(x)


def validate_episode(ep: Mapping) -> None:
    """Checks one episode (plain JSON types: lists, ints, strs) against the format.

    Called on write, so a bad generator fails at the shard it makes, and on read, so a
    trainer never sees a malformed episode. Raises ``StoreError`` naming the episode and the
    field.
    """
    if not isinstance(ep, Mapping):
        raise StoreError(f"episode must be a dict, got {type(ep).__name__}")
    eid = ep.get("episode_id", "<no episode_id>")

    def fail(field: str, problem: str) -> NoReturn:
        raise StoreError(f"episode {eid!r}: {field}: {problem}")

    for key in REQUIRED_KEYS:
        if key not in ep:
            fail(key, "missing key")
    for key in ("episode_id", "split", "scene"):
        if not isinstance(ep[key], str) or not ep[key]:
            fail(key, f"must be a non-empty str, got {_short(ep[key])}")
    if not _is_int(ep["reset_seed"]):
        fail("reset_seed", f"must be an int, got {_short(ep['reset_seed'])}")
    pose = ep["start_pose"]
    if not isinstance(pose, (list, tuple)) or len(pose) != 3 or not all(map(_is_number, pose)):
        fail("start_pose", f"must be [x, y, yaw_deg] (3 finite numbers), got {_short(pose)}")

    # The task and sub-goals must parse as the dataclasses the replay and the model build.
    if not isinstance(ep["task"], Mapping):
        fail("task", "must be a dict (TaskSpec.to_json())")
    try:
        task = TaskSpec.from_json(ep["task"])
    except (TypeError, ValueError) as err:
        fail("task", f"not a TaskSpec: {err}")
    if task.scene != ep["scene"]:
        fail("task", f"task scene {task.scene!r} differs from the episode's {ep['scene']!r}")
    subgoals = ep["subgoals"]
    if not isinstance(subgoals, list) or not subgoals:
        fail("subgoals", "must be a non-empty list of Subgoal.to_json() dicts")
    for i, sg in enumerate(subgoals):
        if not isinstance(sg, Mapping):
            fail(f"subgoals[{i}]", "must be a dict (Subgoal.to_json())")
        try:
            Subgoal.from_json(sg)
        except (TypeError, ValueError) as err:
            fail(f"subgoals[{i}]", f"not a Subgoal: {err}")

    # Per-step lists.
    for key in STEP_KEYS:
        if not isinstance(ep[key], (list, tuple)):
            fail(key, f"must be a list, got {type(ep[key]).__name__}")
        bad = [x for x in ep[key] if not _is_int(x)]
        if bad:
            fail(key, f"must hold ints, found {_short(bad[0])}")
    n = len(ep["actions"])
    if n < 1:
        fail("actions", "must have at least one step")
    for key in STEP_KEYS[1:]:
        if len(ep[key]) != n:
            fail(key, f"length {len(ep[key])} differs from len(actions) = {n}")
    for t, (a, c) in enumerate(zip(ep["actions"], ep["targets"])):
        if not 0 <= a < NUM_ACTIONS:
            fail("actions", f"step {t}: action id {a} out of range 0..{NUM_ACTIONS - 1}")
        if not 0 <= c < catalog.NUM_CLASSES:
            fail("targets", f"step {t}: class id {c} out of range 0..{catalog.NUM_CLASSES - 1}")
        if c != 0 and a not in INTERACTIONS:
            fail("targets", f"step {t}: class {c} on non-interaction action {a} (must be 0)")
    prev = 0
    for t, s in enumerate(ep["subgoal_index"]):
        if not 0 <= s < len(subgoals):
            fail("subgoal_index", f"step {t}: {s} out of range 0..{len(subgoals) - 1}")
        if s < prev:
            fail("subgoal_index", f"step {t}: decreases from {prev} to {s}")
        prev = s

    meta = ep["meta_actions"]
    if not isinstance(meta, Mapping):
        fail("meta_actions", "must be a dict {set_name: {labels, boundaries}}")
    for name, entry in meta.items():
        field = f"meta_actions[{name!r}]"
        if not isinstance(name, str) or not isinstance(entry, Mapping):
            fail(field, "must map a str set name to {'labels': [...], 'boundaries': [...]}")
        for key in ("labels", "boundaries"):
            seq = entry.get(key)
            if not isinstance(seq, (list, tuple)):
                fail(f"{field}.{key}", "missing or not a list")
            if len(seq) != n:
                fail(f"{field}.{key}", f"length {len(seq)} differs from len(actions) = {n}")
        if not all(_is_int(x) and x >= -1 for x in entry["labels"]):
            fail(f"{field}.labels", "must hold MA class ids >= 0 (-1: the final Stop, no MA)")
        if not all(_is_int(x) and x in (0, 1) for x in entry["boundaries"]):
            fail(f"{field}.boundaries", "must hold 0/1")

    anns = ep["annotations"]
    if not isinstance(anns, list) or not anns:
        fail("annotations", "must be a non-empty list")
    for i, ann in enumerate(anns):
        field = f"annotations[{i}]"
        if not isinstance(ann, Mapping):
            fail(field, "must be a dict")
        for key in ANNOTATION_KEYS:
            if key not in ann:
                fail(f"{field}.{key}", "missing key")
        if not isinstance(ann["goal"], str):
            fail(f"{field}.goal", "must be a str")
        ins = ann["instructions"]
        if not isinstance(ins, list) or not all(isinstance(s, str) for s in ins):
            fail(f"{field}.instructions", "must be a list of str")
        if len(ins) != len(subgoals):
            fail(
                f"{field}.instructions",
                f"{len(ins)} instructions for {len(subgoals)} subgoals (need one per subgoal)",
            )
        if not isinstance(ann["template_ids"], list):
            fail(f"{field}.template_ids", "must be a list")
        if not isinstance(ann["held_out"], bool):
            fail(f"{field}.held_out", "must be a bool")

    if "goal_conditions" in ep:
        gc = ep["goal_conditions"]
        if (
            not isinstance(gc, (list, tuple))
            or len(gc) != 2
            or not all(map(_is_int, gc))
            or not 0 <= gc[0] <= gc[1]
        ):
            fail(
                "goal_conditions",
                f"must be [satisfied, total], 0 <= satisfied <= total, got {_short(gc)}",
            )
    if "success" in ep and not isinstance(ep["success"], bool):
        fail("success", "must be a bool")
    for key in ("frames_sha256", "frames_sha256_all"):
        if key in ep and not isinstance(ep[key], str):
            fail(key, "must be a str")


# -------------------------------------------------------------------------------- store


class EpisodeStore:
    """A dataset directory of episode shards and its manifest.

    Use ``create`` to start or resume generation and ``open`` to read. Attributes: ``root``
    (the directory), ``manifest`` (the parsed manifest.json), ``config`` (the generation
    config it records).
    """

    def __init__(self, root: pathlib.Path, manifest: dict):
        # Use create() / open(); the constructor trusts a checked manifest.
        self.root = root
        self.manifest = manifest
        self._ids: dict[str, dict[int, set[str]]] = {}  # split -> shard index -> episode ids

    @property
    def config(self) -> dict:
        return self.manifest["config"]

    # ---------------------------------------------------------------- creating / opening
    @classmethod
    def create(
        cls,
        root: str | pathlib.Path,
        config: dict,
        *,
        vocab_fingerprint: str | None = None,
        exist_ok: bool = True,
    ) -> EpisodeStore:
        """Starts a new store at ``root``, or resumes the one there if its config matches.

        Resuming with a different config raises ``StoreError`` naming the differing top-level
        keys, before anything is written: shards made under another config must not be mixed
        with new ones, nor silently thrown away.
        """
        root = pathlib.Path(root)
        if root.exists() and not root.is_dir():
            raise StoreError(f"{root}: exists and is not a directory")
        new_hash = config_hash(config)
        config = json.loads(canonical_json(config))  # plain JSON types, as reopened
        versions = package_versions()
        if (root / MANIFEST).exists():
            if not exist_ok:
                raise StoreError(f"{root}: a store already exists there (exist_ok=False)")
            store = cls.open(root)
            if store.manifest["config_hash"] != new_hash:
                raise StoreError(
                    f"{root}: the existing store was made with another config; differing "
                    f"keys: {'; '.join(config_diff(store.config, config, old_name='store has'))}. "
                    f"Use another directory or "
                    f"the same config (nothing was changed)"
                )
            old_fp = store.manifest.get("vocab_fingerprint")
            if vocab_fingerprint is not None and old_fp not in (None, vocab_fingerprint):
                raise StoreError(
                    f"{root}: vocab_fingerprint {vocab_fingerprint!r} differs from the "
                    f"store's {old_fp!r} (nothing was changed)"
                )
            changed = {
                k: (v, versions.get(k))
                for k, v in store.manifest["versions"].items()
                if versions.get(k) != v
            }
            if changed:
                warnings.warn(
                    f"{root}: resuming with other package versions than the store was "
                    f"created with (old, now): {changed}; the manifest keeps the old ones",
                    stacklevel=2,
                )
            if vocab_fingerprint is not None and old_fp is None:
                manifest = copy.deepcopy(store.manifest)
                manifest["vocab_fingerprint"] = vocab_fingerprint
                store._write_manifest(manifest)
            return store
        now = _now()
        manifest = {
            "format": FORMAT,
            "format_version": FORMAT_VERSION,
            "config": config,
            "config_hash": new_hash,
            "versions": versions,
            "vocab_fingerprint": vocab_fingerprint,
            "splits": {},
            "created": now,
            "updated": now,
        }
        store = cls(root, manifest)
        root.mkdir(parents=True, exist_ok=True)
        store._write_manifest(manifest, touch=False)
        return store

    @classmethod
    def open(cls, root: str | pathlib.Path) -> EpisodeStore:
        """Opens an existing store for reading (or writing more shards)."""
        root = pathlib.Path(root)
        path = root / MANIFEST
        if not root.is_dir():
            raise StoreError(f"{root}: no such store directory")
        if not path.is_file():
            raise StoreError(f"{path}: missing manifest (not an episode store?)")
        try:
            manifest = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            raise StoreError(f"{path}: unreadable manifest: {err}") from None
        _check_manifest(path, manifest)
        return cls(root, manifest)

    # ---------------------------------------------------------------------- writing
    def write_shard(self, split: str, index: int, episodes: list[dict]) -> dict:
        """Validates ``episodes``, writes them as shard ``index`` of ``split``, then records
        the shard in the manifest; returns the manifest entry.

        Rewriting an existing index replaces that shard. Episode ids must be unique within
        the split and every episode's ``split`` must be ``split``.
        """
        _check_split_name(split)
        if not _is_int(index) or index < 0:
            raise StoreError(f"shard index must be an int >= 0, got {index!r}")
        rel = f"{split}/{shard_name(index)}"
        plain = []
        for i, ep in enumerate(episodes):
            try:
                # JSON round trip: numpy values become ints / lists, tuples lists, so the
                # episode validated is the one that will be read back.
                ep = json.loads(canonical_json(ep))
            except (TypeError, ValueError) as err:
                raise StoreError(f"{rel}: episode #{i} is not JSON-serialisable: {err}") from None
            try:
                validate_episode(ep)
            except StoreError as err:
                raise StoreError(f"{rel}: episode #{i}: {err}") from None
            if ep["split"] != split:
                raise StoreError(
                    f"{rel}: episode {ep['episode_id']!r} has split {ep['split']!r}, "
                    f"written to split {split!r}"
                )
            plain.append(ep)
        ids = [ep["episode_id"] for ep in plain]
        others = self._split_ids(split)
        seen: set[str] = set()
        for eid in ids:
            if eid in seen:
                raise StoreError(f"{rel}: duplicate episode_id {eid!r} within the shard")
            seen.add(eid)
            for other, other_ids in others.items():
                if other != index and eid in other_ids:
                    raise StoreError(
                        f"{rel}: episode_id {eid!r} is already in {split}/{shard_name(other)}"
                    )

        data = encode_shard(plain)
        atomic_write_bytes(self.root / rel, data)
        entry = {"file": rel, "index": index, "episodes": len(plain), "sha256": _sha256(data)}
        manifest = copy.deepcopy(self.manifest)
        split_info = manifest["splits"].setdefault(split, {"shards": [], "episodes": 0})
        shards = [s for s in split_info["shards"] if s["index"] != index] + [entry]
        shards.sort(key=lambda s: s["index"])
        split_info["shards"] = shards
        split_info["episodes"] = sum(s["episodes"] for s in shards)
        manifest["splits"] = dict(sorted(manifest["splits"].items()))
        self._write_manifest(manifest)
        others[index] = seen
        return dict(entry)

    def _write_manifest(self, manifest: dict, *, touch: bool = True) -> None:
        # Only adopt the new manifest once it is on disk, so a failed write leaves this
        # object agreeing with the file.
        if touch:
            manifest["updated"] = _now()
        atomic_write_text(self.root / MANIFEST, json.dumps(manifest, indent=2) + "\n")
        self.manifest = manifest

    def _split_ids(self, split: str) -> dict[int, set[str]]:
        """Episode ids per shard of ``split``, read once per store object (for the uniqueness
        check on write). Shards that fail their checksum are skipped: they will be redone."""
        if split not in self._ids:
            ids = {}
            for entry in self.manifest["splits"].get(split, {}).get("shards", []):
                try:
                    eps = self._read_shard(split, entry)
                except StoreError:
                    continue
                ids[entry["index"]] = {ep["episode_id"] for ep in eps}
            self._ids[split] = ids
        return self._ids[split]

    # ---------------------------------------------------------------------- reading
    def splits(self) -> list[str]:
        """The split names, sorted."""
        return sorted(self.manifest["splits"])

    def shards(self, split: str) -> list[dict]:
        """The manifest entries of ``split``'s shards, by index."""
        return [dict(s) for s in self._split(split)["shards"]]

    def num_episodes(self, split: str) -> int:
        return int(self._split(split)["episodes"])

    def has_shard(self, split: str, index: int) -> bool:
        """Whether shard ``index`` of ``split`` is done: listed, present and matching its
        checksum. False (never an error) for an unknown split, so a generator can ask."""
        info = self.manifest["splits"].get(split)
        if info is None:
            return False
        for entry in info["shards"]:
            if entry["index"] == index:
                try:
                    data = (self.root / entry["file"]).read_bytes()
                except OSError:
                    return False
                return _sha256(data) == entry["sha256"]
        return False

    def iter_episodes(self, split: str) -> Iterator[dict]:
        """Episodes of ``split`` in shard order, each shard checked (checksum, gzip, JSON,
        count, validation) before any of its episodes is yielded."""
        seen: dict[str, str] = {}
        for entry in self._split(split)["shards"]:
            episodes = self._read_shard(split, entry)
            for ep in episodes:
                eid = ep["episode_id"]
                if eid in seen:
                    raise StoreError(
                        f"{self.root / entry['file']}: duplicate episode_id {eid!r} "
                        f"(also in {seen[eid]})"
                    )
                seen[eid] = entry["file"]
            yield from episodes

    def load_split(self, split: str) -> list[dict]:
        """All episodes of ``split`` in memory (the dataset is megabytes)."""
        return list(self.iter_episodes(split))

    def check_shards(self, splits: Iterable[str] | None = None) -> dict[str, int]:
        """Checks that every shard file of ``splits`` (default: all) exists and matches its
        manifest sha256, without decoding it; returns the shard count per split.

        Cheap (the store is megabytes), so a job that reads several splits runs it before
        any work: a corrupt shard of the last split it reads then stops it at once rather
        than after the earlier splits were rendered. Raises ``StoreError`` naming the file
        (``shard file is missing``, ``checksum mismatch``) or an unknown split.
        """
        counts = {}
        for split in self.splits() if splits is None else splits:
            entries = self._split(split)["shards"]
            for entry in entries:
                self._shard_bytes(entry)
            counts[split] = len(entries)
        return counts

    def verify(self) -> dict[str, int]:
        """Reads and checks every shard of every split; returns the episode count per split."""
        counts = {}
        for split in self.splits():
            n = sum(1 for _ in self.iter_episodes(split))
            if n != self.num_episodes(split):
                raise StoreError(
                    f"{self.root / MANIFEST}: split {split!r} lists {self.num_episodes(split)} "
                    f"episodes, its shards hold {n}"
                )
            counts[split] = n
        return counts

    def _split(self, split: str) -> dict:
        info = self.manifest["splits"].get(split)
        if info is None:
            known = ", ".join(self.splits()) or "none"
            raise StoreError(f"{self.root}: unknown split {split!r}; known splits: {known}")
        return info

    def _shard_bytes(self, entry: Mapping) -> bytes:
        """The bytes of a shard, checked against the manifest's sha256."""
        path = self.root / entry["file"]
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            raise StoreError(f"{path}: shard file is missing") from None
        except OSError as err:
            raise StoreError(f"{path}: unreadable: {err}") from None
        digest = _sha256(data)
        if digest != entry["sha256"]:
            raise StoreError(f"{path}: checksum mismatch (manifest {entry['sha256'][:12]}..., "
                             f"file {digest[:12]}...)")
        return data

    def _read_shard(self, split: str, entry: Mapping) -> list[dict]:
        path = self.root / entry["file"]

        def fail(problem: str) -> NoReturn:
            raise StoreError(f"{path}: {problem}")

        data = self._shard_bytes(entry)
        try:
            text = gzip.decompress(data).decode("utf-8")
        except (OSError, EOFError, zlib.error) as err:
            fail(f"bad gzip: {err}")
        except UnicodeDecodeError as err:
            fail(f"not UTF-8 text: {err}")
        if text and not text.endswith("\n"):
            fail("truncated: the last line has no newline")
        episodes = []
        for n, line in enumerate(text.splitlines(), 1):
            try:
                ep = json.loads(line)
            except json.JSONDecodeError as err:
                fail(f"bad JSON at line {n}: {err}")
            try:
                validate_episode(ep)
            except StoreError as err:
                fail(f"line {n}: {err}")
            if ep["split"] != split:
                fail(f"line {n}: episode {ep['episode_id']!r} has split {ep['split']!r}")
            episodes.append(ep)
        if len(episodes) != entry["episodes"]:
            fail(f"episode count differs (manifest {entry['episodes']}, file {len(episodes)})")
        return episodes


# ---------------------------------------------------------------------- manifest checks


def _check_split_name(split: str) -> None:
    if not isinstance(split, str) or not _SPLIT_RE.match(split):
        raise StoreError(
            f"split name {split!r} must be one path component of letters, digits, '_', '-', '.'"
        )


def _check_manifest(path: pathlib.Path, m: Any) -> None:
    """Rejects manifests of another format or version, or with a broken structure, before
    any shard is trusted."""

    def fail(problem: str) -> NoReturn:
        raise StoreError(f"{path}: {problem}")

    if not isinstance(m, dict):
        fail("manifest is not a JSON object")
    if m.get("format") != FORMAT:
        fail(f"unknown format {m.get('format')!r} (expected {FORMAT!r})")
    if m.get("format_version") != FORMAT_VERSION:
        fail(
            f"unsupported format_version {m.get('format_version')!r} "
            f"(this code reads {FORMAT_VERSION})"
        )
    for key in ("config", "config_hash", "versions", "splits", "created", "updated"):
        if key not in m:
            fail(f"missing key {key!r}")
    if config_hash(m["config"]) != m["config_hash"]:
        fail("config_hash does not match config (manifest edited by hand?)")
    if not isinstance(m["splits"], dict):
        fail("splits must be an object")
    for split, info in m["splits"].items():
        try:
            _check_split_name(split)
        except StoreError as err:
            fail(str(err))
        if not isinstance(info, dict) or not isinstance(info.get("shards"), list):
            fail(f"split {split!r}: no shard list")
        for s in info["shards"]:
            if not isinstance(s, dict) or not {"file", "index", "episodes", "sha256"} <= set(s):
                fail(f"split {split!r}: bad shard entry {_short(s)}")
            file = pathlib.PurePosixPath(s["file"])
            if file.is_absolute() or ".." in file.parts or file.parts[:1] != (split,):
                fail(f"split {split!r}: shard file {s['file']!r} outside the split directory")
        if info.get("episodes") != sum(s["episodes"] for s in info["shards"]):
            fail(f"split {split!r}: episode total differs from the sum over its shards")
