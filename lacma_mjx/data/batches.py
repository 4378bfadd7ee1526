"""Episodes + cached frames -> padded numpy training batches (imitation learning).

The batch layout is the contract shared with ``lacma_mjx/model/`` (documented in
``docs/TRAINING_DATA.md``; this module is its source of truth, see ``BATCH_KEYS``). A sample
is one (episode, annotation) pair: the language comes from the annotation, everything else
(frames, actions, meta-action labels, progress) from the episode, so two samples of one
episode share ``task_index``.

Annotation modes (``annotations=``):

* ``"train"``: every non-held-out annotation of every episode is its own sample, as E.T.
  counts each ALFRED annotation a sample; an epoch visits each pair once.
* ``"held_out"``: the annotations from held-out templates (unseen phrasing evaluation);
  episodes without one are skipped (``skipped`` lists them).
* ``"first"``: annotation 0 of each episode, one sample per episode.

Batches are deterministic for (seed, epoch); padded sizes are rounded up to buckets (L and T
to multiples of 16, S to a multiple of 4) so a jitted model retraces rarely.

Batch shapes for a jitted trainer (B fixed, a short last batch filled with masked rows):

* ``fixed_batches``: one shape for the whole run (L / T / S of the longest sample of every
  split), the batches cut from the seeded permutation in order.
* ``bucketed_batches`` (length buckets): a short ladder of shapes (``bucket_shapes``: one
  rung per T bucket, T a multiple of 16, at most ``max_shapes`` of them, L / S the most any
  sample of that rung or a lower one needs); each batch is padded to the smallest rung that
  holds all its samples. So that a batch's samples share a rung the sampler groups samples
  of similar length: the seeded permutation is cut into pools of ``POOL_BATCHES`` batches,
  each pool is sorted (stably) by rung and cut into batches, and the order of all batches is
  shuffled again. Every sample is still seen exactly once per epoch and the order is a pure
  function of (seed, epoch); only which samples share a batch differs from
  ``fixed_batches``.
"""

from __future__ import annotations

import json
import math
import os
import pathlib
import warnings
from collections.abc import Iterator, Mapping, Sequence

import numpy as np

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.data.frames import FrameCache, FrameError, cache_key, ensure_frames
from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.data.vocab import INSTR, Vocab, encode_language
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import INTERACTIONS, NUM_ACTIONS

ANNOTATION_MODES = ("train", "held_out", "first")
L_BUCKET, T_BUCKET, S_BUCKET = 16, 16, 4
# length buckets: the sampler sorts pools of this many batches by rung (bucketed_batch_indices).
# Changing it (or the ladder) changes the batch order of an epoch: not under a run to resume.
POOL_BATCHES = 100
# key -> (dtype, dims); dims name the padded axes (H, W: camera)
BATCH_KEYS: dict[str, tuple[np.dtype, tuple[str, ...]]] = {
    "lang": (np.dtype(np.int32), ("B", "L")),
    "lang_mask": (np.dtype(bool), ("B", "L")),
    "instr_index": (np.dtype(np.int32), ("B", "S")),
    "instr_mask": (np.dtype(bool), ("B", "S")),
    "rgb": (np.dtype(np.uint8), ("B", "T", "H", "W", "3")),
    "depth": (np.dtype(np.float16), ("B", "T", "H", "W")),
    "seg": (np.dtype(np.uint8), ("B", "T", "H", "W")),
    "actions": (np.dtype(np.int32), ("B", "T")),
    "step_mask": (np.dtype(bool), ("B", "T")),
    "targets": (np.dtype(np.int32), ("B", "T")),
    "interact": (np.dtype(bool), ("B", "T")),
    "ma_labels": (np.dtype(np.int32), ("B", "T")),
    "ma_boundary": (np.dtype(np.float32), ("B", "T")),
    "subgoal": (np.dtype(np.int32), ("B", "T")),
    "progress": (np.dtype(np.float32), ("B", "T")),
    "subgoal_progress": (np.dtype(np.float32), ("B", "T")),
    "length": (np.dtype(np.int32), ("B",)),
    "num_subgoals": (np.dtype(np.int32), ("B",)),
    "task_index": (np.dtype(np.int32), ("B",)),
}
# value of padded entries (everything else pads with 0 / False)
PAD_VALUES = {"ma_labels": -1}
_STEP_KEYS = ("actions", "targets", "interact", "ma_labels", "ma_boundary", "subgoal",
              "progress", "subgoal_progress")
FRAME_KEYS = ("rgb", "depth", "seg")
# where a batch's frames come from: "host" (rgb / depth / seg copied from the memory-mapped
# cache into the batch) or "index" (``frame_index`` [B, T] int32 rows of the split's cache,
# -1 on padded steps, for ``DeviceFrames.gather`` inside a jitted step)
FRAME_MODES = ("host", "index")


class BatchError(ValueError):
    """An episode, annotation, vocabulary or cache that cannot make a batch; the message
    names the episode (and annotation) and what is wrong."""


def bucket(n: int, multiple: int) -> int:
    """``n`` rounded up to a multiple of ``multiple`` (at least one multiple)."""
    return max(multiple, -(-int(n) // multiple) * multiple)


def bucket_shapes(datasets: Sequence[ImitationDataset], *,
                  t_sizes: Sequence[int] | None = None,
                  max_shapes: int | None = None) -> list[dict[str, int]]:
    """The shape ladder of length-bucketed batches over every sample of ``datasets``.

    Candidate T sizes: each episode length rounded up to a multiple of ``T_BUCKET`` (or to the
    smallest of ``t_sizes``, an explicit ladder such as a geometric one, that holds it); only
    sizes some sample needs are kept. With more candidates than ``max_shapes`` the ladder keeps
    the ``max_shapes`` of them (always the largest) that pad the fewest steps in all, each
    sample padded to the smallest kept size that holds it (an exact dynamic programme over the
    candidates). Each rung's L and S are the (bucketed) most that any sample of this rung or a
    lower one needs. Rungs grow in T, L and S, so a batch padded to the rung of its
    longest-T sample holds every sample of it, and the top rung is the one-shape size
    (``fixed_batches``' maxima). Returns ``[{"T", "L", "S"}, ...]`` ascending: the set of
    shapes a trainer compiles (one step per rung; warm them by running each once).
    """
    sizes = [ds.sample_sizes() for ds in datasets]
    if not sizes:
        raise ValueError("bucket_shapes needs at least one dataset")
    if max_shapes is not None and (not isinstance(max_shapes, (int, np.integer))
                                   or isinstance(max_shapes, bool) or max_shapes < 1):
        raise ValueError(f"max_shapes must be an int >= 1, got {max_shapes!r}")
    t, l, s = (np.concatenate([x[k] for x in sizes]) for k in ("T", "L", "S"))
    if t_sizes is None:
        ladder = np.unique(-(-t // T_BUCKET) * T_BUCKET)
    else:
        ladder = np.unique(np.asarray([int(x) for x in t_sizes], np.int64))
        if ladder.size == 0 or ladder[0] < 1:
            raise ValueError(f"t_sizes must be positive step counts, got {list(t_sizes)}")
        if ladder[-1] < t.max():
            raise ValueError(f"t_sizes {ladder.tolist()}: the largest is below the longest "
                             f"episode ({int(t.max())} steps)")
        ladder = ladder[np.unique(np.searchsorted(ladder, t, side="left"))]  # the sizes used
    if max_shapes is not None and len(ladder) > max_shapes:
        ladder = _fewest_padded_steps(ladder, np.searchsorted(ladder, t, side="left"),
                                      int(max_shapes))
    rung = np.searchsorted(ladder, t, side="left")  # the smallest T size >= the length
    shapes = []
    for r in np.unique(rung):
        below = rung <= r
        shapes.append({"T": int(ladder[r]), "L": bucket(l[below].max(), L_BUCKET),
                       "S": bucket(s[below].max(), S_BUCKET)})
    return shapes


def _fewest_padded_steps(sizes: np.ndarray, rung: np.ndarray, k: int) -> np.ndarray:
    """The ``k`` of ascending ``sizes`` (the largest always among them) that minimise the
    summed size each sample is padded to, a sample of candidate ``rung[i]`` going to the
    smallest kept size >= ``sizes[rung[i]]``."""
    m = len(sizes)
    count = np.bincount(rung, minlength=m).astype(np.int64)
    cum = np.concatenate([[0], np.cumsum(count)])  # samples of candidates < j: cum[j]
    inf = np.iinfo(np.int64).max
    # best[j][q]: least cost of candidates 0..j covered by q kept sizes, the last being j
    best = np.full((m, k + 1), inf, np.int64)
    back = np.full((m, k + 1), -1, np.int64)
    for j in range(m):
        best[j, 1] = cum[j + 1] * sizes[j]
        for q in range(2, k + 1):
            for i in range(q - 2, j):
                if best[i, q - 1] == inf:
                    continue
                c = best[i, q - 1] + (cum[j + 1] - cum[i + 1]) * sizes[j]
                if c < best[j, q]:
                    best[j, q], back[j, q] = c, i
    q = int(np.argmin(best[m - 1, 1:])) + 1  # fewer than k can be as good (never better)
    keep, j = [], m - 1
    while j >= 0 and q >= 1:
        keep.append(j)
        j, q = int(back[j, q]), q - 1
    return sizes[np.asarray(sorted(keep))]


def _check_shapes(shapes: Sequence[Mapping[str, int]]) -> np.ndarray:
    """``shapes`` as an int array [rungs, (T, L, S)], checked: non-empty, non-decreasing."""
    if not shapes:
        raise ValueError("no batch shapes")
    arr = np.asarray([[int(x["T"]), int(x["L"]), int(x["S"])] for x in shapes], np.int64)
    if (np.diff(arr, axis=0) < 0).any():
        raise ValueError(f"batch shapes must grow in T, L and S rung by rung (bucket_shapes), "
                         f"got {[dict(x) for x in shapes]}")
    return arr


def store_vocab(store: EpisodeStore) -> tuple[Vocab | None, str | None]:
    """(vocabulary saved beside the store or None, the fingerprint the store records)."""
    fp = store.manifest.get("vocab_fingerprint")
    path = pathlib.Path(store.root) / "vocab.json"
    if not path.is_file():
        return None, fp
    try:
        vocab = Vocab.from_json(json.loads(path.read_text(encoding="utf-8")))
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise BatchError(f"{path}: unreadable vocabulary: {err}") from None
    if fp is not None and vocab.fingerprint != fp:
        raise BatchError(f"{path}: vocabulary fingerprint {vocab.fingerprint[:12]} differs "
                         f"from the manifest's vocab_fingerprint {fp[:12]}")
    return vocab, fp or vocab.fingerprint


def check_vocab(store: EpisodeStore, vocab: Vocab | None) -> Vocab:
    """The vocabulary to encode ``store``'s language with: ``vocab`` if the store was made
    with the same one (else ``BatchError``), the store's own ``vocab.json`` if None."""
    saved, fp = store_vocab(store)
    if vocab is None:
        if saved is None:
            raise BatchError(f"{store.root}: no vocab.json beside the store; pass a Vocab")
        return saved
    if fp is None:
        warnings.warn(f"{store.root}: the store records no vocabulary fingerprint; cannot "
                      f"check that {vocab.fingerprint[:12]} is the one it was made with",
                      stacklevel=3)
        return vocab
    try:
        vocab.check_fingerprint(fp)
    except ValueError as err:
        raise BatchError(f"{store.root}: {err}") from None
    return vocab


class _Episode:
    """Per-step arrays of one episode (unpadded), checked."""

    def __init__(self, ep: Mapping, index: int, ma_set: str, num_ma: int | None,
                 frames: FrameCache):
        eid = ep.get("episode_id", f"#{index}")

        def fail(problem: str) -> BatchError:
            return BatchError(f"episode {eid!r}: {problem}")

        self.episode_id = eid
        actions = np.asarray(ep["actions"], np.int64)
        n = len(actions)
        if n < 1:
            raise fail("no actions")
        if actions.min() < 0 or actions.max() >= NUM_ACTIONS:
            raise fail(f"action id out of range 0..{NUM_ACTIONS - 1}")
        targets = np.asarray(ep["targets"], np.int64)
        if targets.shape != (n,) or targets.min() < 0 or targets.max() >= catalog.NUM_CLASSES:
            raise fail(f"targets must be {n} class ids in 0..{catalog.NUM_CLASSES - 1}")
        s = len(ep["subgoals"])
        if s < 1:
            raise fail("no subgoals")
        sub = np.asarray(ep["subgoal_index"], np.int64)
        if sub.shape != (n,):
            raise fail(f"subgoal_index has {sub.size} entries for {n} actions")
        bad = np.nonzero((sub < 0) | (sub >= s))[0]
        if bad.size:
            raise fail(f"subgoal_index out of range at step {int(bad[0])}: {int(sub[bad[0]])} "
                       f"not in 0..{s - 1}")
        if np.any(np.diff(sub) < 0):
            raise fail("subgoal_index decreases")
        sets = ep.get("meta_actions") or {}
        if ma_set not in sets:
            raise fail(f"no meta-action labels of set {ma_set!r} (the episode has: "
                       f"{sorted(sets) or 'none'})")
        labels = np.asarray(sets[ma_set].get("labels", []), np.int64)
        bounds = np.asarray(sets[ma_set].get("boundaries", []), np.int64)
        if labels.shape != (n,) or bounds.shape != (n,):
            raise fail(f"meta-action set {ma_set!r}: {labels.size} labels / {bounds.size} "
                       f"boundaries for {n} actions")
        hi = num_ma - 1 if num_ma is not None else None
        if labels.min() < -1 or (hi is not None and labels.max() > hi):
            raise fail(f"meta-action set {ma_set!r}: label out of range -1..{hi}")
        if not np.isin(bounds, (0, 1)).all():
            raise fail(f"meta-action set {ma_set!r}: boundaries must be 0/1")
        try:
            self.offset, length = frames.span(eid)
        except FrameError as err:
            raise fail(f"{err} (cache of another split or store?)") from None
        if length != n:
            raise fail(f"the frame cache holds {length} frames for {n} actions (stale cache?)")
        t = np.arange(n)
        self.length, self.num_subgoals = n, s
        self.steps = {
            "actions": actions.astype(np.int32), "targets": targets.astype(np.int32),
            "interact": np.isin(actions, sorted(INTERACTIONS)),
            "ma_labels": labels.astype(np.int32), "ma_boundary": bounds.astype(np.float32),
            "subgoal": sub.astype(np.int32),
            "progress": ((t + 1) / n).astype(np.float32),
            "subgoal_progress": ((sub + 1) / s).astype(np.float32),
        }


class ImitationDataset:
    """Samples (episode, annotation) of one split, with their frames, as padded batches.

    Args:
      store: the episode store (or its path).
      split: which split.
      vocab: the vocabulary to encode with; must be the store's (fingerprint), None takes the
        store's ``vocab.json``.
      ma_set: meta-action label set (``episode["meta_actions"][ma_set]``).
      annotations: "train" | "held_out" | "first" (module docstring).
      frames: the split's ``FrameCache``; None opens or builds it (``ensure_frames``).
      progress: progress bar if the frames must be rendered.
    """

    def __init__(self, store: EpisodeStore | str | os.PathLike, split: str,
                 vocab: Vocab | None = None, *, ma_set: str = ma.DEFAULT_SET,
                 annotations: str = "train", frames: FrameCache | None = None,
                 progress: bool = True):
        if not isinstance(store, EpisodeStore):
            store = EpisodeStore.open(store)
        vocab = check_vocab(store, vocab)
        episodes = store.load_split(split)
        if frames is None:
            frames = ensure_frames(store, split, progress=progress)
        elif frames.key != cache_key(store, split, frames.camera):
            raise BatchError(f"frame cache {frames.path} was not built for {store.root} split "
                             f"{split!r} as it is now (stale or another store's)")
        self.store, self.split = store, split
        self._setup(episodes, frames, vocab, ma_set, annotations, f"{store.root}:{split}")

    @classmethod
    def from_episodes(cls, episodes: Sequence[Mapping], frames: FrameCache, vocab: Vocab, *,
                      ma_set: str = ma.DEFAULT_SET, annotations: str = "train",
                      name: str = "episodes") -> ImitationDataset:
        """A dataset of episodes already in memory (no store, no vocabulary check)."""
        self = cls.__new__(cls)
        self.store, self.split = None, None
        self._setup(list(episodes), frames, vocab, ma_set, annotations, name)
        return self

    def _setup(self, episodes: list, frames: FrameCache, vocab: Vocab, ma_set: str,
               annotations: str, name: str) -> None:
        if annotations not in ANNOTATION_MODES:
            raise ValueError(f"annotations must be one of {ANNOTATION_MODES}, got "
                             f"{annotations!r}")
        try:
            num_ma = len(ma.get_ma_set(ma_set).actions)
        except ValueError:
            num_ma = None  # a set this code does not define: labels are taken as they are
        self.name, self.vocab, self.frames = name, vocab, frames
        self.ma_set, self.num_meta_actions, self.annotations = ma_set, num_ma, annotations
        self.episodes = [_Episode(ep, i, ma_set, num_ma, frames) for i, ep in enumerate(episodes)]
        self.raw_episodes = episodes
        instr = vocab.id(INSTR)
        self.samples: list[tuple[int, int]] = []  # (episode index, annotation index)
        self._lang: list[np.ndarray] = []
        self._instr: list[np.ndarray] = []
        self.skipped: list[str] = []
        for i, ep in enumerate(episodes):
            e = self.episodes[i]
            anns = ep.get("annotations") or []
            if not anns:
                raise BatchError(f"episode {e.episode_id!r}: no annotations")
            if annotations == "first":
                chosen = [0]
            else:
                held = annotations == "held_out"
                chosen = [k for k, a in enumerate(anns) if bool(a.get("held_out")) == held]
            if not chosen:
                if annotations == "train":
                    raise BatchError(f"episode {e.episode_id!r}: no training annotation (all "
                                     f"{len(anns)} are held out)")
                self.skipped.append(e.episode_id)
                continue
            for k in chosen:
                ann = anns[k]
                ins = ann.get("instructions")
                if not isinstance(ins, list) or len(ins) != e.num_subgoals:
                    got = len(ins) if isinstance(ins, list) else type(ins).__name__
                    raise BatchError(f"episode {e.episode_id!r} annotation {k}: {got} "
                                     f"instructions for {e.num_subgoals} subgoals")
                if not isinstance(ann.get("goal"), str) or not all(isinstance(x, str)
                                                                   for x in ins):
                    raise BatchError(f"episode {e.episode_id!r} annotation {k}: goal and "
                                     f"instructions must be strings")
                ids, sub = encode_language(vocab, ann["goal"], ins)
                ids, sub = np.asarray(ids, np.int32), np.asarray(sub)
                pos = np.nonzero(ids == instr)[0]
                if len(pos) != e.num_subgoals or list(sub[pos]) != list(range(e.num_subgoals)):
                    raise BatchError(f"episode {e.episode_id!r} annotation {k}: <<instr>> "
                                     f"markers at sub-goals {list(sub[pos])}, expected one per "
                                     f"sub-goal 0..{e.num_subgoals - 1} (marker in the text?)")
                self.samples.append((i, k))
                self._lang.append(ids)
                self._instr.append(pos.astype(np.int32))
        if not self.samples:
            raise BatchError(f"{name}: no samples in annotation mode {annotations!r}")
        if self.skipped:
            warnings.warn(f"{name}: {len(self.skipped)} episode(s) have no {annotations!r} "
                          f"annotation and are skipped", stacklevel=3)
        # real (unpadded) T / L / S of every sample
        self._sizes = {
            "T": np.asarray([self.episodes[e].length for e, _ in self.samples], np.int64),
            "L": np.asarray([len(x) for x in self._lang], np.int64),
            "S": np.asarray([self.episodes[e].num_subgoals for e, _ in self.samples], np.int64)}
        self.max_sizes = {
            "L": bucket(max(len(x) for x in self._lang), L_BUCKET),
            "T": bucket(max(e.length for e in self.episodes), T_BUCKET),
            "S": bucket(max(e.num_subgoals for e in self.episodes), S_BUCKET)}

    # ------------------------------------------------------------------ sizes
    def __len__(self) -> int:
        """Number of samples (one epoch)."""
        return len(self.samples)

    def num_batches(self, batch_size: int, drop_last: bool = False) -> int:
        """Batches per epoch."""
        _check_batch_size(batch_size)
        n = len(self.samples)
        return n // batch_size if drop_last else math.ceil(n / batch_size)

    def sample_sizes(self) -> dict[str, np.ndarray]:
        """Real (unpadded) sizes of every sample: ``{"T": steps, "L": language tokens,
        "S": sub-goals}``, each an int array of ``len(self)``."""
        return {k: v.copy() for k, v in self._sizes.items()}

    def sample_rungs(self, shapes: Sequence[Mapping[str, int]]) -> np.ndarray:
        """Per sample, the index of the smallest of ``shapes`` (a ``bucket_shapes`` ladder)
        that holds it; ``BatchError`` naming the episode if none does."""
        arr = _check_shapes(shapes)
        need = np.stack([self._sizes["T"], self._sizes["L"], self._sizes["S"]], axis=1)
        fits = (arr[None, :, :] >= need[:, None, :]).all(axis=2)  # [samples, rungs]
        bad = np.nonzero(~fits.any(axis=1))[0]
        if bad.size:
            i = int(bad[0])
            eid = self.episodes[self.samples[i][0]].episode_id
            raise BatchError(f"episode {eid!r} (T {need[i, 0]}, L {need[i, 1]}, S {need[i, 2]}) "
                             f"fits no batch shape; the largest is {dict(shapes[-1])} (a ladder "
                             f"of other splits?)")
        return np.argmax(fits, axis=1)

    @property
    def sizes(self) -> dict[str, int]:
        """Output sizes a model needs: actions, classes, meta-actions, vocabulary."""
        return {"actions": NUM_ACTIONS, "classes": catalog.NUM_CLASSES,
                "meta_actions": self.num_meta_actions or 0, "vocab": len(self.vocab)}

    # ------------------------------------------------------------------ batching
    def epoch_order(self, *, seed: int, epoch: int, shuffle: bool = True) -> np.ndarray:
        """Sample indices of one epoch: a permutation fixed by (seed, epoch)."""
        if shuffle:
            if seed < 0 or epoch < 0:
                raise ValueError(f"seed and epoch must be >= 0, got {seed}, {epoch}")
            return np.random.default_rng([seed, epoch]).permutation(len(self.samples))
        return np.arange(len(self.samples))

    def batch_indices(self, batch_size: int, *, seed: int, epoch: int, shuffle: bool = True,
                      drop_last: bool = False) -> list[np.ndarray]:
        """The sample indices of each batch of the epoch (what ``iter_batches`` collates)."""
        n = self.num_batches(batch_size, drop_last)
        order = self.epoch_order(seed=seed, epoch=epoch, shuffle=shuffle)
        return [order[i * batch_size: (i + 1) * batch_size] for i in range(n)]

    def iter_batches(self, batch_size: int, *, seed: int, epoch: int, shuffle: bool = True,
                     drop_last: bool = False, fixed_shape: bool = False
                     ) -> Iterator[dict[str, np.ndarray]]:
        """Batches of one epoch, deterministic for (seed, epoch). ``fixed_shape`` pads L, T, S
        to the dataset's (bucketed) maxima, so every batch of full size has one shape."""
        for idx in self.batch_indices(batch_size, seed=seed, epoch=epoch, shuffle=shuffle,
                                      drop_last=drop_last):
            yield self.collate(idx, sizes=self.max_sizes if fixed_shape else None)

    def fixed_batches(self, batch_size: int, sizes: Mapping[str, int], *, seed: int,
                      epoch: int, shuffle: bool = True, start: int = 0, frames: str = "host"
                      ) -> Iterator[dict[str, np.ndarray]]:
        """Batches of one shape (B = ``batch_size``, L / T / S = ``sizes``) so one compiled
        step serves a whole run: a short last batch is filled with masked copies of its first
        row (no step, instruction or label of a filler row counts). ``start``: skip (without
        collating) the epoch's first ``start`` batches, as a resumed run does. ``frames``:
        see ``collate``."""
        for idx in self.batch_indices(batch_size, seed=seed, epoch=epoch,
                                      shuffle=shuffle)[start:]:
            yield self._full_batch(idx, batch_size, sizes, frames)

    def bucketed_batch_indices(self, batch_size: int, shapes: Sequence[Mapping[str, int]], *,
                               seed: int, epoch: int, shuffle: bool = True,
                               pool_batches: int = POOL_BATCHES) -> list[np.ndarray]:
        """The sample indices of each batch of a length-bucketed epoch (``bucketed_batches``).

        The epoch's permutation (``epoch_order``) is cut into pools of ``pool_batches``
        batches; each pool is sorted stably by rung (``sample_rungs``: within a rung the
        permuted order stays) and cut into batches of ``batch_size``; with ``shuffle`` the
        order of the batches is then permuted (``default_rng([seed, epoch, 1])``). Every
        sample appears exactly once, there are ``num_batches(batch_size)`` batches (only the
        last one of the last pool can be short, wherever it lands), and all of it is a pure
        function of (seed, epoch) and the dataset. ``shuffle=False``: store order, sorted by
        rung within each pool, batches in that order.
        """
        _check_batch_size(batch_size)
        if not isinstance(pool_batches, (int, np.integer)) or pool_batches < 1:
            raise ValueError(f"pool_batches must be an int >= 1, got {pool_batches!r}")
        rungs = self.sample_rungs(shapes)
        order = self.epoch_order(seed=seed, epoch=epoch, shuffle=shuffle)
        pool = batch_size * int(pool_batches)
        out: list[np.ndarray] = []
        for p in range(0, len(order), pool):
            chunk = order[p: p + pool]
            chunk = chunk[np.argsort(rungs[chunk], kind="stable")]
            out += [chunk[i: i + batch_size] for i in range(0, len(chunk), batch_size)]
        if shuffle:
            perm = np.random.default_rng([seed, epoch, 1]).permutation(len(out))
            out = [out[i] for i in perm]
        return out

    def bucketed_batches(self, batch_size: int, shapes: Sequence[Mapping[str, int]], *,
                         seed: int, epoch: int, shuffle: bool = True, start: int = 0,
                         pool_batches: int = POOL_BATCHES, frames: str = "host"
                         ) -> Iterator[dict[str, np.ndarray]]:
        """Length-bucketed batches of one epoch: B = ``batch_size`` always (a short batch is
        filled with masked rows as in ``fixed_batches``), L / T / S = the smallest of
        ``shapes`` (``bucket_shapes``) that holds every sample of the batch, so a jitted step
        compiles once per rung. Order and composition: ``bucketed_batch_indices``. ``start``:
        skip (without collating) the first ``start`` batches (resume). ``frames``: see
        ``collate``."""
        rungs = self.sample_rungs(shapes)
        for idx in self.bucketed_batch_indices(batch_size, shapes, seed=seed, epoch=epoch,
                                               shuffle=shuffle,
                                               pool_batches=pool_batches)[start:]:
            yield self._full_batch(idx, batch_size, shapes[int(rungs[idx].max())], frames)

    def _full_batch(self, idx: np.ndarray, batch_size: int, sizes: Mapping[str, int],
                    frames: str = "host") -> dict[str, np.ndarray]:
        """``collate(idx, sizes, frames)`` with rows past ``len(idx)`` filled by fully masked
        copies of the first row, so B = ``batch_size``."""
        n = len(idx)
        idx = np.concatenate([idx, np.full(batch_size - n, idx[0])])
        batch = self.collate(idx, sizes=sizes, frames=frames)
        if n < batch_size:
            for k in ("step_mask", "instr_mask", "interact"):
                batch[k][n:] = False
            batch["ma_labels"][n:] = -1
            batch["ma_boundary"][n:] = 0.0
        return batch

    def language(self, index: int) -> np.ndarray:
        """The token ids of sample ``index`` (its annotation's goal and instructions)."""
        return self._lang[int(index)]

    def collate(self, indices: Sequence[int], sizes: Mapping[str, int] | None = None,
                frames: str = "host") -> dict[str, np.ndarray]:
        """The batch of samples ``indices`` (the contract's keys, dtypes and padding).
        ``sizes``: padded L / T / S, at least the batch's real maxima (default: those maxima,
        bucketed). ``frames="index"``: instead of rgb / depth / seg the batch holds
        ``frame_index`` (each step's row in this split's frame cache, -1 on padding), and
        ``DeviceFrames.gather`` turns it into exactly the frames ``"host"`` copies."""
        if frames not in FRAME_MODES:
            raise ValueError(f"frames must be one of {FRAME_MODES}, got {frames!r}")
        indices = [int(i) for i in indices]
        if not indices:
            raise ValueError("an empty batch")
        eps = [self.episodes[self.samples[i][0]] for i in indices]
        langs = [self._lang[i] for i in indices]
        need = {"L": max(len(x) for x in langs), "T": max(e.length for e in eps),
                "S": max(e.num_subgoals for e in eps)}
        if sizes is None:
            want = {"L": bucket(need["L"], L_BUCKET), "T": bucket(need["T"], T_BUCKET),
                    "S": bucket(need["S"], S_BUCKET)}
        else:
            for k, v in need.items():
                if sizes[k] < v:
                    raise ValueError(f"sizes[{k!r}] = {sizes[k]} < {v} needed by this batch")
            want = {k: int(sizes[k]) for k in need}
        h, w = self.frames.camera
        dims = {"B": len(indices), "H": h, "W": w, "3": 3, **want}
        host = frames == "host"
        out = {k: np.full([dims[d] for d in shape], PAD_VALUES.get(k, 0), dtype)
               for k, (dtype, shape) in BATCH_KEYS.items() if host or k not in FRAME_KEYS}
        if not host:
            out["frame_index"] = np.full((dims["B"], dims["T"]), -1, np.int32)
        for b, (i, e, lang) in enumerate(zip(indices, eps, langs)):
            n, s = e.length, e.num_subgoals
            out["lang"][b, : len(lang)] = lang
            out["lang_mask"][b, : len(lang)] = True
            out["instr_index"][b, :s] = self._instr[i]
            out["instr_mask"][b, :s] = True
            for k in _STEP_KEYS:
                out[k][b, :n] = e.steps[k]
            out["step_mask"][b, :n] = True
            if host:
                sl = slice(e.offset, e.offset + n)
                out["rgb"][b, :n] = self.frames.rgb[sl]
                out["depth"][b, :n] = self.frames.depth[sl]
                out["seg"][b, :n] = self.frames.seg[sl]
            else:
                out["frame_index"][b, :n] = np.arange(e.offset, e.offset + n, dtype=np.int32)
            out["length"][b] = n
            out["num_subgoals"][b] = s
            out["task_index"][b] = self.samples[i][0]
        return out


def _check_batch_size(batch_size: int) -> None:
    if not isinstance(batch_size, (int, np.integer)) or batch_size < 1:
        raise ValueError(f"batch_size must be an int >= 1, got {batch_size!r}")
