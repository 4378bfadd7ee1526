"""The LACMA meta-action labeller: hand-worked cases, the paper's examples, exact cover,
minimality and tie-break against brute force, bad input, and the CLI on real ALFRED lines."""

from __future__ import annotations

import functools
import gzip
import itertools
import json
import pathlib
import re
import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.data.meta_actions import (
    LACMA_CODE,
    PAPER,
    STOP_CLASS,
    STOP_LABEL,
    MetaAction,
    MetaActionSet,
    get_ma_set,
    label_trajectory,
    parse_letters,
    to_letters,
)

ROOT = pathlib.Path(__file__).resolve().parents[1]
ALFRED = pathlib.Path("/work/shared/alfred/trajectories.jsonl.gz")
SETS = (PAPER, LACMA_CODE)
# One AI2-THOR name per letter (suffixed ones as in raw ALFRED data, too).
ACTION_OF = {
    "m": ("MoveAhead", "MoveAhead_25"),
    "l": ("RotateLeft", "RotateLeft_90"),
    "r": ("RotateRight", "RotateRight_90"),
    "u": ("LookUp", "LookUp_15"),
    "d": ("LookDown", "LookDown_15"),
    "i": ma.INTERACTIONS,
}


def names(letters: str, ma_set=PAPER) -> list[str]:
    return [sp.name for sp in parse_letters(letters, ma_set)]


# ----------------------------------------------------------------------------- sets
def test_sets_are_named_ordered_tuples():
    assert PAPER.names == (
        "StepRight",
        "StepLeft",
        "MoveForward",
        "StepBack",
        "TurnLeft",
        "TurnRight",
        "TurnAround",
        "LookUp",
        "LookDown",
        "Interaction",
    )
    assert LACMA_CODE.names == PAPER.names + ("FaceLeft", "FaceRight")
    assert get_ma_set() is PAPER and get_ma_set("lacma_code") is LACMA_CODE
    assert get_ma_set(LACMA_CODE) is LACMA_CODE
    assert PAPER.class_id("StepBack") == 3 and LACMA_CODE.class_id("FaceRight") == 11
    assert PAPER.class_id(STOP_LABEL) == STOP_CLASS
    assert PAPER.actions[9].pattern == "i" and LACMA_CODE.actions[9].pattern == "i{1,}"


def test_unknown_set_names_it_and_the_valid_ones():
    with pytest.raises(ValueError, match=r"'nope'.*paper.*lacma_code"):
        get_ma_set("nope")
    with pytest.raises(ValueError, match="nope"):
        label_trajectory(["MoveAhead"], [0], "nope")
    with pytest.raises(ValueError, match="FaceLeft"):
        PAPER.class_id("FaceLeft")


def test_a_set_that_cannot_cover_a_letter_is_refused():
    with pytest.raises(ValueError, match="'u'"):
        MetaActionSet("no_look_up", tuple(a for a in PAPER.actions if a.name != "LookUp"))
    with pytest.raises(ValueError, match="duplicate"):
        MetaActionSet("dup", PAPER.actions + (MetaAction("LookUp", "x", "u"),))


def test_letter_caps_bound_every_match():
    caps = {
        a.name: dict(zip(ma.ALPHABET, c.caps))
        for a, c in zip(LACMA_CODE.actions, LACMA_CODE._compiled)
    }
    assert caps["StepBack"] == {"m": float("inf"), "l": 4, "r": 4, "u": 0, "d": 0, "i": 0}
    assert caps["StepRight"] == {"m": 3, "l": 1, "r": 1, "u": 0, "d": 0, "i": 0}
    assert caps["FaceLeft"] == {"m": 2, "l": 1, "r": 0, "u": 0, "d": 0, "i": 0}
    assert caps["TurnAround"]["m"] == 1 and caps["MoveForward"]["l"] == 0
    # Constructs outside the understood subset switch pruning off (all inf), never on.
    assert set(ma._letter_caps(r"(?=m)m").values()) == {float("inf")}


# ----------------------------------------------------------------------------- hand-worked
@pytest.mark.parametrize(
    "letters, expected",
    [
        ("rmml", ["StepRight"]),
        ("rl", ["StepRight"]),
        ("rmmmml", ["TurnRight", "MoveForward", "TurnLeft"]),  # 4 m: too long to be a step
        ("mmmm", ["MoveForward"]),
        ("lmr", ["StepLeft"]),
        ("llmmll", ["StepBack"]),
        ("rrmmmmmmrr", ["StepBack"]),
        ("llrr", ["TurnAround", "TurnAround"]),
        ("ll", ["TurnAround"]),
        ("lml", ["TurnAround"]),
        ("lmml", ["TurnLeft", "MoveForward", "TurnLeft"]),
        ("uud", ["LookUp", "LookDown"]),
        ("mi", ["MoveForward", "Interaction"]),
        ("ii", ["Interaction", "Interaction"]),
        ("lm", ["TurnLeft", "MoveForward"]),  # no FaceLeft in the paper's set
        ("llml", ["TurnLeft", "TurnAround"]),
        ("rmlmr", ["StepRight", "MoveForward", "TurnRight"]),  # a tie: longest first span
    ],
)
def test_hand_worked_paper(letters, expected):
    assert names(letters) == expected


@pytest.mark.parametrize(
    "letters, expected",
    [
        ("lm", ["FaceLeft"]),  # at the segment end
        ("mmlm", ["MoveForward", "FaceLeft"]),
        ("rmm", ["FaceRight"]),
        ("rmmm", ["TurnRight", "MoveForward"]),  # 3 m: too many for Face Right
        ("l", ["FaceLeft"]),  # TurnLeft matches too: the later-listed MA wins
        ("r", ["FaceRight"]),
        ("lr", ["StepLeft"]),
        ("iii", ["Interaction"]),
        ("uud", ["LookUp", "LookDown"]),
        ("lmi", ["TurnLeft", "MoveForward", "Interaction"]),  # lm not at the end
    ],
)
def test_hand_worked_lacma_code(letters, expected):
    assert names(letters, LACMA_CODE) == expected


def test_face_left_needs_the_segment_end():
    acts = ["RotateLeft", "MoveAhead", "PickupObject"]
    assert [s.name for s in label_trajectory(acts, [0, 0, 1], "lacma_code").spans] == [
        "FaceLeft",
        "Interaction",
    ]
    assert [s.name for s in label_trajectory(acts, [0, 0, 0], "lacma_code").spans] == [
        "TurnLeft",
        "MoveForward",
        "Interaction",
    ]


def test_segments_are_parsed_apart():
    acts = ["MoveAhead"] * 4
    assert label_trajectory(acts, [0, 0, 0, 0]).count == 1
    lab = label_trajectory(acts, [0, 0, 1, 1])
    assert [(s.start, s.end, s.name, s.segment) for s in lab.spans] == [
        (0, 2, "MoveForward", 0),
        (2, 4, "MoveForward", 1),
    ]
    assert lab.boundaries == [1, 0, 1, 0] and lab.pos == [0, 0, 1, 1]
    # "ll" across a sub-goal boundary is two turns, not a Turn Around.
    assert [s.name for s in label_trajectory(["RotateLeft"] * 2, [2, 3]).spans] == [
        "TurnLeft",
        "TurnLeft",
    ]


# The paper's MA tables (appendix "Full List of Meta-Actions" and the main-text excerpt), its
# teaser ("Take a half step left" = RotateLeft, MoveAhead, RotateRight, MoveAhead) and its
# worked example in the text (MoveAhead x3 = "m, m, m" = Move Forward). The tables' example
# sequences illustrate a pattern; several are not one MA by their own regexes, which the
# minimal cover shows: "r, r, m, l, l" (listed for Step Right) fits Step Back exactly, and
# "l, l, r, r" (Turn Around) / "i, i, i" (Interaction ``i``) are two and three MAs.
@pytest.mark.parametrize(
    "seq, expected",
    [
        ("r, r, m, l, l", ["StepBack"]),
        ("l, m, m, r", ["StepLeft"]),
        ("m, m, m", ["MoveForward"]),
        ("l, l, m, r, r", ["StepBack"]),
        ("l", ["TurnLeft"]),
        ("r", ["TurnRight"]),
        ("l, l, r, r", ["TurnAround", "TurnAround"]),
        ("u, u, u", ["LookUp"]),
        ("d, d, d", ["LookDown"]),
        ("i, i, i", ["Interaction"] * 3),
        ("l, m, r, m", ["StepLeft", "MoveForward"]),
    ],
)
def test_paper_examples(seq, expected):
    assert names(seq.replace(", ", "")) == expected


def test_paper_example_actions_via_action_names():
    acts = ["RotateLeft", "MoveAhead", "RotateRight", "MoveAhead"]
    assert to_letters(acts) == "lmrm"
    lab = label_trajectory(acts, [0, 0, 0, 0])
    assert lab.labels == ["StepLeft", "StepLeft", "StepLeft", "MoveForward"]
    assert lab.boundaries == [1, 0, 0, 1]
    assert lab.class_ids == [1, 1, 1, 2]
    assert lab.count == 2


def test_suffixed_and_interaction_names():
    acts = ["MoveAhead_25", "RotateLeft_90", "RotateRight_90", "LookDown_15", "LookUp_15"]
    assert to_letters(acts + list(ma.INTERACTIONS)) == "mlrdu" + "i" * 7
    assert label_trajectory(list(ma.INTERACTIONS), None, "lacma_code").count == 1
    assert label_trajectory(list(ma.INTERACTIONS), None, "paper").count == 7


def test_stop_steps():
    lab = label_trajectory(["MoveAhead", "MoveAhead", "<<stop>>"], [0, 0, 0])
    assert lab.labels == ["MoveForward", "MoveForward", STOP_LABEL]
    assert lab.class_ids == [2, 2, STOP_CLASS] and lab.boundaries == [1, 0, 0]
    assert lab.count == 1 and lab.pos == [0, 0, 0]
    # A stop ends the parse unit: no MA spans it, and `$` matches just before it.
    lab = label_trajectory(["RotateLeft", "NoOp", "RotateLeft"], [0, 0, 0])
    assert [s.name for s in lab.spans] == ["TurnLeft", "TurnLeft"]
    assert lab.labels[1] == STOP_LABEL
    lab = label_trajectory(["RotateLeft", "MoveAhead", "Stop", "MoveAhead"], None, "lacma_code")
    assert [s.name for s in lab.spans] == ["FaceLeft", "MoveForward"]
    with pytest.raises(ValueError, match="step 1"):
        to_letters(["MoveAhead", "Stop"])


def test_empty_trajectory():
    lab = label_trajectory([], [])
    assert lab.count == 0 and lab.labels == [] and lab.boundaries == [] and lab.pos == []
    assert parse_letters("") == []


# ----------------------------------------------------------------------------- bad input
def test_unknown_action_names_it_and_the_step():
    with pytest.raises(ValueError, match=r"step 2: unknown action 'Jump'"):
        label_trajectory(["MoveAhead", "RotateLeft", "Jump"], [0, 0, 0])
    with pytest.raises(ValueError, match="MoveAheadX"):
        label_trajectory(["MoveAheadX"], [0])
    with pytest.raises(ValueError, match="step 0"):
        to_letters([None])
    with pytest.raises(ValueError, match="step 1: unknown action \\['a'\\]"):
        label_trajectory(["MoveAhead", ["a"]])
    with pytest.raises(ValueError, match="alphabet"):
        parse_letters("mx")


@pytest.mark.parametrize(
    "high_idx, problem",
    [
        ([0, 0], "2 entries for 3"),
        ([0, 1, 0], "decreases at step 2"),
        ([0, -1, 0], "high_idx\\[1\\]"),
        ([0, 0.5, 1], "high_idx\\[1\\]"),
        (3, "not a list"),
    ],
)
def test_bad_high_idx(high_idx, problem):
    with pytest.raises(ValueError, match=problem):
        label_trajectory(["MoveAhead"] * 3, high_idx)


# ----------------------------------------------------------------------------- brute force
def _valid(pattern: str, letters: str, i: int, j: int) -> bool:
    """Whether ``pattern`` fully matches letters[i:j], ``$`` meaning j == len(letters).

    Independent of the labeller's rewriting of ``$``: a sentinel follows the span, a newline
    at the segment end (where multi-line ``$`` matches) and '#' elsewhere (where it can't)."""
    sentinel = "\n" if j == len(letters) else "#"
    return _sentinel_re(pattern).fullmatch(letters[i:j] + sentinel) is not None


@functools.cache
def _sentinel_re(pattern: str) -> re.Pattern:
    return re.compile(f"(?:{pattern})[\n#]", re.MULTILINE)


def _all_covers(letters: str, cs: MetaActionSet) -> list[list[tuple[int, int, int]]]:
    """Every exact cover of ``letters`` by fully matching spans, by plain recursion."""
    n = len(letters)
    pats = [_sentinel_re(a.pattern).fullmatch for a in cs.actions]
    ok = {}
    for i in range(n):
        for j in range(i + 1, n + 1):
            w = letters[i:j] + ("\n" if j == n else "#")  # as in _valid
            ok[(i, j)] = [k for k, match in enumerate(pats) if match(w)]

    @functools.cache
    def rec(i: int) -> list[list[tuple[int, int, int]]]:
        if i == n:
            return [[]]
        return [
            [(i, j, k), *rest] for j in range(i + 1, n + 1) for k in ok[(i, j)] for rest in rec(j)
        ]

    return rec(0)


def _brute_force_check(letters: str, cs: MetaActionSet) -> None:
    covers = _all_covers(letters, cs)
    assert covers, letters
    fewest = min(map(len, covers))
    # The documented tie-break: the largest cover by (length, class id) span by span.
    expected = max(
        (c for c in covers if len(c) == fewest), key=lambda c: [(e - s, k) for s, e, k in c]
    )
    got = [(sp.start, sp.end, sp.class_id) for sp in parse_letters(letters, cs)]
    assert got == expected, (letters, cs.name, got, expected)


def _strings(alphabet: str, max_len: int):
    for n in range(1, max_len + 1):
        for t in itertools.product(alphabet, repeat=n):
            yield "".join(t)


@pytest.mark.parametrize("cs", SETS, ids=lambda s: s.name)
def test_minimal_and_tie_break_vs_brute_force_full_alphabet(cs):
    """All 9,330 strings over m, l, r, u, d, i up to length 5."""
    for letters in _strings(ma.ALPHABET, 5):
        _brute_force_check(letters, cs)


@pytest.mark.parametrize("cs", SETS, ids=lambda s: s.name)
def test_minimal_and_tie_break_vs_brute_force_navigation(cs):
    """All 3,279 strings over m, l, r (where the MAs overlap) up to length 7."""
    for letters in _strings("mlr", 7):
        _brute_force_check(letters, cs)


def test_constructed_tie():
    """ "lrl": StepLeft+TurnLeft and TurnLeft+StepRight are both minimal; the longer first
    span wins."""
    minimal = sorted(
        [PAPER.actions[k].name for _, _, k in c] for c in _all_covers("lrl", PAPER) if len(c) == 2
    )
    assert minimal == [["StepLeft", "TurnLeft"], ["TurnLeft", "StepRight"]]
    assert names("lrl") == ["StepLeft", "TurnLeft"]
    assert [(s.start, s.end) for s in parse_letters("lrl")] == [(0, 2), (2, 3)]


# ----------------------------------------------------------------------------- properties
segmented = st.lists(st.text(alphabet=ma.ALPHABET, min_size=1, max_size=25), max_size=6)


@settings(max_examples=300, deadline=None)
@given(segments=segmented, cs=st.sampled_from(SETS), data=st.data())
def test_exact_cover_properties(segments, cs, data):
    letters = "".join(segments)
    high_idx = [h for h, seg in enumerate(segments) for _ in seg]
    acts = [data.draw(st.sampled_from(ACTION_OF[c])) for c in letters]
    lab = label_trajectory(acts, high_idx, cs)
    n = len(letters)
    assert len(lab.labels) == len(lab.boundaries) == len(lab.pos) == len(lab.class_ids) == n
    assert lab.pos == high_idx
    t = 0
    for sp in lab.spans:  # contiguous, in order, inside one segment, regex fully matches
        assert sp.start == t < sp.end
        assert set(high_idx[sp.start : sp.end]) == {sp.segment}
        assert cs.actions[sp.class_id].name == sp.name
        seg = segments[sp.segment]
        off = sp.start - high_idx.index(sp.segment)
        assert _valid(cs.actions[sp.class_id].pattern, seg, off, off + sp.end - sp.start)
        assert lab.labels[sp.start : sp.end] == [sp.name] * (sp.end - sp.start)
        assert lab.class_ids[sp.start : sp.end] == [sp.class_id] * (sp.end - sp.start)
        t = sp.end
    assert t == n
    assert "".join(letters[sp.start : sp.end] for sp in lab.spans) == letters
    assert [t for t, b in enumerate(lab.boundaries) if b] == [sp.start for sp in lab.spans]
    assert lab.count == sum(lab.boundaries) == sum(len(parse_letters(s, cs)) for s in segments)
    # The public code's finditer candidates are a subset: never fewer MAs.
    assert label_trajectory(acts, high_idx, cs, "finditer").count >= lab.count


runs = st.lists(
    st.tuples(st.sampled_from("mlrui"), st.integers(1, 12)), min_size=1, max_size=12
).map(lambda rs: "".join(c * n for c, n in rs))


@settings(max_examples=200, deadline=None)
@given(letters=runs, cs=st.sampled_from(SETS))
def test_pruning_changes_nothing(letters, cs):
    """The letter-count bound only skips spans that can't match (long strings of runs)."""
    assert ma._cover(letters, cs, prune=True) == ma._cover(letters, cs, prune=False)


# ----------------------------------------------------------------------------- CLI
@pytest.fixture(scope="module")
def alfred_lines() -> list[str]:
    # the first 8 lines of ../shared/alfred (ALFRED, MIT licence), committed so CI has them
    sample = pathlib.Path(__file__).parent / "data" / "alfred_sample.jsonl"
    return sample.read_text().splitlines(keepends=True)


@pytest.mark.parametrize("ma_set", ["paper", "lacma_code"])
def test_cli_round_trip(tmp_path, alfred_lines, ma_set, capsys):
    src = tmp_path / "in.jsonl.gz"
    with gzip.open(src, "wt") as f:
        f.writelines(alfred_lines)
    out = tmp_path / "labels.jsonl"
    argv = ["--input", str(src), "--ma-set", ma_set, "--output", str(out), "--limit", "5"]
    assert ma.main(argv + ["--stats"]) == 0
    assert "MA mix" in capsys.readouterr().out
    rows = [json.loads(line) for line in out.read_text().splitlines()]
    assert len(rows) == 5
    for row, line in zip(rows, alfred_lines):
        rec = json.loads(line)
        lab = label_trajectory(rec["low_actions"], rec["high_idx"], ma_set)
        n = len(rec["low_actions"])
        assert row["task_id"] == rec["task_id"] and row["split"] == rec["split"]
        assert row["ma_set"] == ma_set
        assert row["count"] == lab.count == sum(row["boundaries"])
        assert row["labels"] == lab.labels and len(row["labels"]) == n
        assert row["boundaries"] == lab.boundaries and row["pos"] == rec["high_idx"]
        assert [tuple(s) for s in row["spans"]] == [(s.start, s.end, s.name) for s in lab.spans]


def test_cli_module_entry_point(tmp_path, alfred_lines):
    src = tmp_path / "in.jsonl"
    src.write_text("".join(alfred_lines[:2]) + "\n")  # a trailing blank line is skipped
    out = tmp_path / "labels.jsonl"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "lacma_mjx.data.meta_actions",
            "--input",
            str(src),
            "--output",
            str(out),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
        env={"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"},
    )
    assert proc.returncode == 0, proc.stderr
    assert len(out.read_text().splitlines()) == 2
    assert "mean MA" in proc.stdout


@pytest.mark.parametrize(
    "bad_line, problem",
    [
        ("{not json", r":2: invalid JSON"),
        ('["a list"]', r":2: not a JSON object"),
        ('{"task_id": "t"}', r":2: missing or bad field 'low_actions'"),
        (
            '{"task_id": "t", "low_actions": ["MoveAhead", "Fly"], "high_idx": [0, 0]}',
            r":2: step 1: unknown action 'Fly'",
        ),
        (
            '{"task_id": "t", "low_actions": ["MoveAhead"], "high_idx": [0, 0]}',
            r":2: high_idx has 2 entries for 1",
        ),
    ],
)
def test_cli_malformed_line(tmp_path, capsys, bad_line, problem):
    good = json.dumps({"task_id": "ok", "low_actions": ["MoveAhead"], "high_idx": [0]})
    src = tmp_path / "in.jsonl"
    src.write_text(good + "\n" + bad_line + "\n")
    out = tmp_path / "labels.jsonl"
    assert ma.main(["--input", str(src), "--output", str(out)]) == 2
    assert re.search(problem, capsys.readouterr().err)
    assert not out.exists()


def test_cli_needs_output_or_stats(tmp_path):
    with pytest.raises(SystemExit):
        ma.main(["--input", str(tmp_path / "x.jsonl")])
