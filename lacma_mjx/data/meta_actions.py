"""LACMA meta-action (MA) labels for ALFRED low-level action sequences.

LACMA (Yang et al., EMNLP 2023) describes a low-level action (LA) trajectory by the fewest
*meta-actions* - regular expressions over one letter per LA - that cover it exactly. The
labels are a training signal (an MA head, MA boundaries) that sits closer to the language of
the instructions ("take a step left") than single LAs do.

Letters. ``MoveAhead`` m, ``RotateRight`` r, ``RotateLeft`` l, ``LookUp`` u, ``LookDown`` d,
every interaction (``PickupObject``, ``PutObject``, ``OpenObject``, ``CloseObject``,
``ToggleObjectOn``, ``ToggleObjectOff``, ``SliceObject``) i. AI2-THOR names with a suffix
(``MoveAhead_25``, ``RotateLeft_90``, ``LookDown_15``) map by the part before the first
``_``. Any other name is an error.

Stop. ``Stop``, ``<<stop>>`` and ``NoOp`` are not letters. A stop step ends the current parse
unit (as a segment end does, so ``$`` matches just before it), gets the label ``"Stop"``
(class id -1, outside every MA set: an ignore index for an MA head), boundary 0 and no span,
and is not counted in ``count``. ALFRED's expert trajectories contain none.

MA sets. ``"paper"`` (the default) is the 10 MAs of the paper's appendix table; ``"lacma_code"``
is the 12 of the public code (adds FaceLeft / FaceRight, which need ``$`` = end of the
sub-goal segment, and Interaction ``i{1,}``). Each set is an ordered tuple: the index of an MA
is its class id.

Parsing. Per sub-goal segment (consecutive equal ``high_idx``), and within one segment per
stop-free unit. A candidate span ``[s, e)`` for MA ``k`` is valid iff the regex of ``k``
*fully matches* the letters ``s..e``, with ``$`` true only where ``e`` is the unit's end. A
dynamic program over the unit picks a cover of the letters by valid spans with the fewest
MAs. The public code takes its candidates from ``re.finditer`` (leftmost, non-overlapping
matches, Move Forward also any prefix of a match); every finditer candidate also fully
matches, so our candidate set is a superset and our cover is a true minimum, never longer
(often shorter) than the public code's. Every single letter is an MA of both sets (m Move
Forward, l Turn Left, r Turn Right, u / d Look Up / Down, i Interaction), so a cover always
exists. ``candidates="finditer"`` reproduces the public candidate set, for comparison only.

Tie-break (deterministic). Among the minimal covers, take the one whose spans, read left to
right, are longest: compare covers span by span on (length, class id) and take the largest.
So the first span is as long as any minimal cover allows, then the second, and so on; where
two MAs fully match the same span, the one listed later in the set wins (in ``lacma_code`` a
lone ``l`` at a segment end is FaceLeft, not TurnLeft, as in the public code). Example:
``"lrl"`` has the minimal covers StepLeft+TurnLeft (``lr|l``) and TurnLeft+StepRight
(``l|rl``); we return StepLeft+TurnLeft.

Speed. Spans are pruned by an exact bound: the most times each letter can occur in a match of
an MA, read from the parsed regex (e.g. Step Back holds at most 4 l and 4 r, Move Forward no
l at all). Counts only grow with ``e``, so stopping at the first excess drops no valid span.
Results are cached per unit string. All 7,080 ALFRED trajectories take a few seconds.

CLI::

    python -m lacma_mjx.data.meta_actions --input trajectories.jsonl.gz --ma-set paper \\
        --output labels.jsonl [--stats] [--limit N] [--candidates {fullmatch,finditer}]
"""

from __future__ import annotations

import argparse
import gzip
import json
import math
import numbers
import re
import sys
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Literal, NamedTuple

from lacma_mjx.sim.actions import ACTION_NAMES
from lacma_mjx.sim.actions import INTERACTIONS as _INTERACTION_IDS

try:  # Python >= 3.11
    from re import _constants as _sre_c
    from re import _parser as _sre_parse
except ImportError:  # pragma: no cover - Python 3.10
    import sre_constants as _sre_c  # type: ignore[no-redef]
    import sre_parse as _sre_parse  # type: ignore[no-redef]

from lacma_mjx.utils import atomic_write_text

ALPHABET = "mlrudi"
"""The letters of the parsed string, one per low-level action."""

INTERACTIONS = tuple(ACTION_NAMES[a] for a in sorted(_INTERACTION_IDS))
_LETTER_OF = {
    "MoveAhead": "m",
    "RotateRight": "r",
    "RotateLeft": "l",
    "LookUp": "u",
    "LookDown": "d",
    **{name: "i" for name in INTERACTIONS},
}
STOP_ACTIONS = frozenset({"Stop", "<<stop>>", "NoOp"})
"""Action names that end an episode: no letter, label ``STOP_LABEL``, no MA."""
STOP_LABEL = "Stop"
STOP_CLASS = -1

Candidates = Literal["fullmatch", "finditer"]


# ----------------------------------------------------------------------------- MA sets
@dataclass(frozen=True)
class MetaAction:
    """One meta-action: a short name (the label), the paper's title and its regex.

    ``pattern`` is a Python regex over ``ALPHABET``; ``$`` means "at the end of the sub-goal
    segment", ``^`` is not supported. ``finditer_prefixes`` marks Move Forward, whose
    finditer matches the public code also lets end early (only for ``candidates="finditer"``).
    """

    name: str
    title: str
    pattern: str
    finditer_prefixes: bool = False


def _ma(name: str, title: str, pattern: str) -> MetaAction:
    return MetaAction(name, title, pattern, finditer_prefixes=name == "MoveForward")


_PAPER = (
    _ma("StepRight", "Step Right", r"rm{,3}l"),
    _ma("StepLeft", "Step Left", r"lm{,3}r"),
    _ma("MoveForward", "Move Forward", r"m{1,}"),
    _ma("StepBack", "Step Back", r"(ll|rr)m+(ll|rr)"),
    _ma("TurnLeft", "Turn Left", r"l{1}"),
    _ma("TurnRight", "Turn Right", r"r{1}"),
    _ma("TurnAround", "Turn Around", r"(lm?l)|(rm?r)"),
    _ma("LookUp", "Look Up", r"u{1,}"),
    _ma("LookDown", "Look Down", r"d{1,}"),
    _ma("Interaction", "Interaction", r"i"),
)
_LACMA_CODE = (
    *_PAPER[:9],
    _ma("Interaction", "Interaction", r"i{1,}"),
    _ma("FaceLeft", "Face Left", r"(lm{0,2}$)|(l$)"),
    _ma("FaceRight", "Face Right", r"(rm{0,2}$)|(r$)"),
)


class _Unsupported(Exception):
    pass


def _letter_caps(pattern: str) -> dict[str, float]:
    """The most times each letter can occur in one match of ``pattern`` (inf: unbounded).

    Read from Python's parse of the regex; any construct not understood gives inf for every
    letter, i.e. no pruning, so the bound is always safe."""

    def walk(items) -> dict[str, float]:
        total: Counter = Counter()
        for op, av in items:
            if op is _sre_c.LITERAL:
                total[chr(av)] += 1
            elif op is _sre_c.IN:
                if not all(o is _sre_c.LITERAL for o, _ in av):
                    raise _Unsupported
                for c in {chr(a) for _, a in av}:
                    total[c] += 1
            elif op is _sre_c.SUBPATTERN:
                total.update(walk(av[-1]))
            elif op is _sre_c.BRANCH:
                branch: Counter = Counter()
                for alt in av[1]:
                    for c, n in walk(alt).items():
                        branch[c] = max(branch[c], n)
                total.update(branch)
            elif op in (_sre_c.MAX_REPEAT, _sre_c.MIN_REPEAT) or op is getattr(
                _sre_c, "POSSESSIVE_REPEAT", None
            ):
                _, hi, sub = av
                times = math.inf if hi == _sre_c.MAXREPEAT else hi
                for c, n in walk(sub).items():
                    if n and times:
                        total[c] += n * times
            elif op is _sre_c.AT:
                pass
            else:
                raise _Unsupported
        return total

    try:
        caps = walk(_sre_parse.parse(pattern))
    except _Unsupported:
        return {c: math.inf for c in ALPHABET}
    return {c: caps.get(c, 0) for c in ALPHABET}


class _Compiled(NamedTuple):
    mid: re.Pattern  # ``$`` can't match: a span that ends before the unit's end
    end: re.Pattern  # the regex as written: a span that ends at the unit's end
    raw: re.Pattern  # for finditer over the unit
    caps: tuple[float, ...]  # per letter of ALPHABET
    prefixes: bool


@dataclass(frozen=True)
class MetaActionSet:
    """A named, ordered tuple of MAs; the index of an MA is its class id."""

    name: str
    actions: tuple[MetaAction, ...]
    _compiled: tuple[_Compiled, ...] = field(init=False, repr=False, compare=False)
    _cache: dict = field(init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        names = [ma.name for ma in self.actions]
        if len(set(names)) != len(names):
            raise ValueError(f"MA set {self.name!r}: duplicate MA names in {names}")
        compiled = []
        for ma in self.actions:
            mid = re.sub(r"(?<!\\)\$", "(?!)", ma.pattern)
            caps = _letter_caps(ma.pattern)
            compiled.append(
                _Compiled(
                    re.compile(mid),
                    re.compile(ma.pattern),
                    re.compile(ma.pattern),
                    tuple(caps[c] for c in ALPHABET),
                    ma.finditer_prefixes,
                )
            )
        for c in ALPHABET:  # an exact cover must always exist
            if not any(p.mid.fullmatch(c) for p in compiled):
                raise ValueError(f"MA set {self.name!r}: no MA covers a lone {c!r}")
        object.__setattr__(self, "_compiled", tuple(compiled))
        object.__setattr__(self, "_cache", {})

    @property
    def names(self) -> tuple[str, ...]:
        """MA names in class-id order."""
        return tuple(ma.name for ma in self.actions)

    def class_id(self, name: str) -> int:
        """Class id of the MA ``name`` (``STOP_CLASS`` for ``STOP_LABEL``)."""
        if name == STOP_LABEL:
            return STOP_CLASS
        try:
            return self.names.index(name)
        except ValueError:
            raise ValueError(f"MA {name!r} is not in set {self.name!r}: {self.names}") from None

    def __len__(self) -> int:
        return len(self.actions)


PAPER = MetaActionSet("paper", _PAPER)
LACMA_CODE = MetaActionSet("lacma_code", _LACMA_CODE)
MA_SETS: dict[str, MetaActionSet] = {s.name: s for s in (PAPER, LACMA_CODE)}
DEFAULT_SET = "paper"


def get_ma_set(name: str | MetaActionSet = DEFAULT_SET) -> MetaActionSet:
    """The MA set called ``name`` (a set passes through)."""
    if isinstance(name, MetaActionSet):
        return name
    try:
        return MA_SETS[name]
    except KeyError:
        raise ValueError(f"unknown MA set {name!r}; valid sets: {', '.join(MA_SETS)}") from None


# ----------------------------------------------------------------------------- letters
def action_letter(action: str) -> str | None:
    """The letter of one AI2-THOR action name; None for a stop. ValueError if unknown."""
    name = action if isinstance(action, str) else ""  # a non-string is an unknown action
    if name in STOP_ACTIONS:
        return None
    letter = _LETTER_OF.get(name) or _LETTER_OF.get(name.split("_", 1)[0])
    if letter is None:
        raise ValueError(f"unknown action {action!r}")
    return letter


def to_letters(actions: Sequence[str]) -> str:
    """The letter string of a stop-free action sequence (the paper's translation table)."""
    out = []
    for t, a in enumerate(actions):
        try:
            letter = action_letter(a)
        except ValueError as e:
            raise ValueError(f"step {t}: {e}") from None
        if letter is None:
            raise ValueError(f"step {t}: stop action {a!r} has no letter")
        out.append(letter)
    return "".join(out)


# ----------------------------------------------------------------------------- the DP
def _candidates(letters: str, cs: MetaActionSet, how: Candidates, prune: bool) -> list[list]:
    """Valid spans per start: ``cands[s]`` = list of (end, class id)."""
    n = len(letters)
    cands: list[list] = [[] for _ in range(n)]
    if how == "finditer":
        for k, p in enumerate(cs._compiled):
            for mt in p.raw.finditer(letters):
                s, e = mt.span()
                if e > s:
                    ends = range(s + 1, e + 1) if p.prefixes else (e,)
                    cands[s].extend((end, k) for end in ends)
        return cands
    if how != "fullmatch":
        raise ValueError(f"unknown candidate rule {how!r}; valid: fullmatch, finditer")
    idx = [ALPHABET.index(c) for c in letters]
    for s in range(n):
        row = cands[s]
        for k, p in enumerate(cs._compiled):
            caps, counts = p.caps, [0] * len(ALPHABET)
            for e in range(s + 1, n + 1):
                c = idx[e - 1]
                counts[c] += 1
                if prune and counts[c] > caps[c]:
                    break
                if (p.end if e == n else p.mid).fullmatch(letters, s, e):
                    row.append((e, k))
    return cands


def _cover(
    letters: str, cs: MetaActionSet, how: Candidates = "fullmatch", prune: bool = True
) -> tuple[tuple[int, int, int], ...]:
    """Minimal exact cover of one unit as (start, end, class id) spans, with the tie-break
    of the module docstring."""
    n = len(letters)
    cands = _candidates(letters, cs, how, prune)
    inf = n + 1
    best = [inf] * (n + 1)  # best[s]: fewest MAs covering letters[s:]
    best[n] = 0
    for s in range(n - 1, -1, -1):
        best[s] = min((best[e] + 1 for e, _ in cands[s]), default=inf)
    if best[0] >= inf:
        raise ValueError(f"no exact cover of {letters!r} by MA set {cs.name!r} ({how})")
    spans, s = [], 0
    while s < n:
        e, k = max((e, k) for e, k in cands[s] if best[e] == best[s] - 1)
        spans.append((s, e, k))
        s = e
    return tuple(spans)


def _cover_cached(letters: str, cs: MetaActionSet, how: Candidates) -> tuple:
    key = (letters, how)
    hit = cs._cache.get(key)
    if hit is None:
        hit = cs._cache[key] = _cover(letters, cs, how)
    return hit


class MASpan(NamedTuple):
    """One MA over low-level steps ``start <= t < end`` of sub-goal ``segment``."""

    start: int
    end: int
    name: str
    class_id: int
    segment: int


def parse_letters(
    letters: str, ma_set: str | MetaActionSet = DEFAULT_SET, candidates: Candidates = "fullmatch"
) -> list[MASpan]:
    """Minimal MA cover of a letter string taken as one sub-goal segment (``$`` at its end)."""
    cs = get_ma_set(ma_set)
    bad = sorted(set(letters) - set(ALPHABET))
    if bad:
        raise ValueError(f"letters {bad} are not in the alphabet {ALPHABET!r}")
    return [
        MASpan(s, e, cs.actions[k].name, k, 0) for s, e, k in _cover_cached(letters, cs, candidates)
    ]


@dataclass
class MALabels:
    """MA labels of one trajectory, per low-level step and as spans."""

    ma_set: str
    labels: list[str]  # MA name per step (STOP_LABEL at a stop)
    class_ids: list[int]  # class id per step (STOP_CLASS at a stop)
    boundaries: list[int]  # 1 at each MA's first step
    pos: list[int]  # sub-goal index (high_idx) per step
    spans: list[MASpan]

    @property
    def count(self) -> int:
        """Number of MAs."""
        return len(self.spans)

    def to_json(self) -> dict:
        return {
            "ma_set": self.ma_set,
            "count": self.count,
            "labels": self.labels,
            "boundaries": self.boundaries,
            "pos": self.pos,
            "spans": [[sp.start, sp.end, sp.name] for sp in self.spans],
        }


def _check_high_idx(high_idx: Sequence[int] | None, n: int) -> list[int]:
    if high_idx is None:
        return [0] * n
    try:
        high_idx = list(high_idx)
    except TypeError:
        raise ValueError(f"high_idx {high_idx!r} is not a list") from None
    if len(high_idx) != n:
        raise ValueError(f"high_idx has {len(high_idx)} entries for {n} low-level actions")
    for t, h in enumerate(high_idx):
        if not isinstance(h, numbers.Integral) or isinstance(h, bool) or h < 0:
            raise ValueError(f"high_idx[{t}] = {h!r} is not a non-negative integer")
        high_idx[t] = h = int(h)
        if t and h < high_idx[t - 1]:
            raise ValueError(f"high_idx decreases at step {t}: {high_idx[t - 1]} -> {h}")
    return high_idx


def label_trajectory(
    actions: Sequence[str],
    high_idx: Sequence[int] | None = None,
    ma_set: str | MetaActionSet = DEFAULT_SET,
    candidates: Candidates = "fullmatch",
) -> MALabels:
    """MA labels of one trajectory: AI2-THOR action names plus ALFRED's ``high_idx`` (sub-goal
    of each action; None: one segment). Parsed per segment, so no MA crosses a sub-goal."""
    cs = get_ma_set(ma_set)
    n = len(actions)
    pos = _check_high_idx(high_idx, n)
    letters: list[str | None] = []
    for t, a in enumerate(actions):
        try:
            letters.append(action_letter(a))
        except ValueError as e:
            raise ValueError(f"step {t}: {e}") from None
    labels = [STOP_LABEL] * n
    class_ids = [STOP_CLASS] * n
    boundaries = [0] * n
    spans: list[MASpan] = []
    t = 0
    while t < n:  # units: maximal stop-free runs within one segment
        if letters[t] is None:
            t += 1
            continue
        u = t
        while u < n and letters[u] is not None and pos[u] == pos[t]:
            u += 1
        for s, e, k in _cover_cached("".join(letters[t:u]), cs, candidates):
            span = MASpan(t + s, t + e, cs.actions[k].name, k, pos[t])
            spans.append(span)
            boundaries[span.start] = 1
            labels[span.start : span.end] = [span.name] * (e - s)
            class_ids[span.start : span.end] = [k] * (e - s)
        t = u
    return MALabels(cs.name, labels, class_ids, boundaries, pos, spans)


# ----------------------------------------------------------------------------- CLI
@dataclass
class _SplitStats:
    trajectories: int = 0
    actions: int = 0
    max_actions: int = 0
    mas: int = 0
    max_mas: int = 0
    segments: int = 0
    mix: Counter = field(default_factory=Counter)

    def add(self, n_actions: int, lab: MALabels) -> None:
        self.trajectories += 1
        self.actions += n_actions
        self.max_actions = max(self.max_actions, n_actions)
        self.mas += lab.count
        self.max_mas = max(self.max_mas, lab.count)
        self.segments += len({sp.segment for sp in lab.spans})
        self.mix.update(sp.name for sp in lab.spans)

    def merge(self, other: _SplitStats) -> None:
        self.trajectories += other.trajectories
        self.actions += other.actions
        self.max_actions = max(self.max_actions, other.max_actions)
        self.mas += other.mas
        self.max_mas = max(self.max_mas, other.max_mas)
        self.segments += other.segments
        self.mix.update(other.mix)


def _open_text(path: str):
    return gzip.open(path, "rt", encoding="utf-8") if path.endswith(".gz") else open(path)


def _record_problem(rec: object) -> str | None:
    """What is wrong with one decoded line, if anything (labelling checks the rest)."""
    if not isinstance(rec, dict):
        return "not a JSON object"
    for key, kind in (("task_id", str), ("low_actions", list)):
        if not isinstance(rec.get(key), kind):
            return f"missing or bad field {key!r}"
    return None


def _records(path: str, limit: int | None) -> Iterator[tuple[int, dict]]:
    """(line number, object) of each non-blank line; ValueError naming a malformed line."""
    seen = 0
    with _open_text(path) as f:
        for lineno, line in enumerate(f, 1):
            if limit is not None and seen >= limit:
                return
            if not line.strip():
                continue
            try:
                rec = json.loads(line)
            except json.JSONDecodeError as e:
                raise ValueError(f"{path}:{lineno}: invalid JSON ({e.msg})") from None
            problem = _record_problem(rec)
            if problem:
                raise ValueError(f"{path}:{lineno}: {problem}")
            seen += 1
            yield lineno, rec


def _print_stats(console, stats: dict[str, _SplitStats], cs: MetaActionSet, full: bool) -> None:
    from rich.table import Table

    order = sorted(stats, key=lambda s: (s != "train", s))
    total = _SplitStats()
    for s in order:
        total.merge(stats[s])
    rows = [(s, stats[s]) for s in order] + ([("all", total)] if len(order) != 1 else [])
    table = Table(title=f"meta-actions ({cs.name}, {len(cs)} MAs)")
    for col in ("split", "traj", "mean LA", "max LA", "mean MA", "max MA", "LA/MA"):
        table.add_column(col, justify="left" if col == "split" else "right")
    for name, st in rows:
        n = max(st.trajectories, 1)
        table.add_row(
            name,
            f"{st.trajectories:,}",
            f"{st.actions / n:.2f}",
            f"{st.max_actions}",
            f"{st.mas / n:.2f}",
            f"{st.max_mas}",
            f"{st.actions / max(st.mas, 1):.2f}",
        )
    console.print(table)
    mix = Table(title="MA mix (% of MAs)")
    mix.add_column("MA")
    shown = rows if full else rows[-1:]
    for name, _ in shown:
        mix.add_column(name, justify="right")
    for ma in cs.names:
        mix.add_row(ma, *(f"{100 * st.mix[ma] / max(st.mas, 1):.2f}" for _, st in shown))
    console.print(mix)


def main(argv: Sequence[str] | None = None) -> int:
    """Labels every trajectory of a jsonl(.gz) file; writes one JSON line per trajectory."""
    from rich.console import Console
    from tqdm import tqdm

    ap = argparse.ArgumentParser(
        prog="python -m lacma_mjx.data.meta_actions",
        description="Minimal LACMA meta-action labels for ALFRED trajectories.",
    )
    ap.add_argument("--input", required=True, help="jsonl or jsonl.gz, one trajectory a line")
    ap.add_argument("--ma-set", default=DEFAULT_SET, choices=sorted(MA_SETS))
    ap.add_argument("--output", help="labels.jsonl (written atomically)")
    ap.add_argument("--stats", action="store_true", help="also print the per-split MA mix")
    ap.add_argument("--limit", type=int, help="only the first N trajectories")
    ap.add_argument(
        "--candidates",
        default="fullmatch",
        choices=("fullmatch", "finditer"),
        help="span candidates: fullmatch (minimal, default) or finditer (public code's)",
    )
    args = ap.parse_args(argv)
    if args.output is None and not args.stats:
        ap.error("give --output, --stats or both")
    if args.limit is not None and args.limit < 0:
        ap.error("--limit must be >= 0")
    cs = get_ma_set(args.ma_set)
    stats: dict[str, _SplitStats] = {}
    out_lines = []
    try:
        bar = tqdm(_records(args.input, args.limit), total=args.limit, unit="traj", desc=cs.name)
        for lineno, rec in bar:
            try:
                lab = label_trajectory(rec["low_actions"], rec.get("high_idx"), cs, args.candidates)
            except ValueError as e:
                raise ValueError(f"{args.input}:{lineno}: {e}") from None
            split = str(rec.get("split", "unknown"))
            stats.setdefault(split, _SplitStats()).add(len(rec["low_actions"]), lab)
            if args.output:
                row = {"task_id": rec["task_id"], "split": split, **lab.to_json()}
                out_lines.append(json.dumps(row, separators=(",", ":")))
    except (OSError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.output:
        atomic_write_text(args.output, "".join(line + "\n" for line in out_lines))
    console = Console()
    _print_stats(console, stats, cs, full=args.stats)
    if args.output:
        console.print(f"wrote {len(out_lines):,} trajectories to {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
