"""Tests of the tokenizer, the vocabulary built from the grammar and the E.T. language layout."""

from __future__ import annotations

import ast
import json
import pathlib
import random
import subprocess
import sys

import pytest

from lacma_mjx.data import vocab as V
from lacma_mjx.tasks import language as lang

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import test_language as tl  # its scene and plan builders


@pytest.fixture(scope="module")
def voc() -> V.Vocab:
    return V.Vocab.from_grammar()


def test_normalize():
    assert V.normalize("Turn left, then go to the Fridge.") == [
        "turn",
        "left",
        ",",
        "then",
        "go",
        "to",
        "the",
        "fridge",
        ".",
    ]
    assert V.normalize("  Walk!  Now? ok;  fine: yes ") == [
        "walk",
        ".",
        "now",
        ".",
        "ok",
        ",",
        "fine",
        ",",
        "yes",
    ]
    assert V.normalize("Don't touch the T.V. stand...") == [
        "don't",
        "touch",
        "the",
        "t",
        ".",
        "v",
        ".",
        "stand",
        ".",
    ]
    assert V.normalize("go - now") == ["go", ",", "now"]
    assert V.normalize("hand-towel 2") == ["hand", "towel", "2"]
    assert V.normalize("") == []


def test_specials_first_and_pad_is_zero(voc):
    assert voc.words[: len(V.SPECIAL)] == V.SPECIAL
    assert voc.pad_id == 0 and voc.id("<<pad>>") == 0
    assert voc.id(V.GOAL) == 2 and voc.id(V.INSTR) == 3 and voc.id(V.STOP) == 4
    assert "," in voc and "." in voc and "fridge" in voc
    assert len(voc) == len(V.SPECIAL) + len(lang.all_words())


def test_round_trip_and_unknown(voc):
    words = V.normalize("Put the apple in the fridge, then turn around.")
    ids = voc.encode(words)
    assert voc.unk_id not in ids
    assert voc.decode(ids) == words
    ids = voc.encode(["put", "the", "flibbertigibbet", "."])
    assert ids[2] == voc.unk_id and voc.decode(ids)[2] == V.UNK
    with pytest.raises(TypeError):
        voc.encode("put the apple")
    with pytest.raises(ValueError, match="out of range"):
        voc.decode([len(voc)])


def test_ids_do_not_depend_on_word_order():
    words = ["b", "a", "c"]
    assert V.Vocab.from_words(words).words == V.Vocab.from_words(words[::-1]).words
    assert V.Vocab.from_grammar().words == V.Vocab.from_grammar().words


def test_json_round_trip_and_fingerprint(voc):
    d = json.loads(json.dumps(voc.to_json()))
    back = V.Vocab.from_json(d)
    assert back.words == voc.words and back.fingerprint == voc.fingerprint
    assert len(voc.fingerprint) == 64
    other = V.Vocab.from_words(list(voc.words[len(V.SPECIAL) :]) + ["zebra"])
    assert other.fingerprint != voc.fingerprint
    swapped = list(voc.words)
    swapped[6], swapped[7] = swapped[7], swapped[6]
    assert V.Vocab(swapped).fingerprint != voc.fingerprint
    tampered = dict(d, words=d["words"] + ["zebra"])
    with pytest.raises(ValueError, match="fingerprint"):
        V.Vocab.from_json(tampered)
    voc.check_fingerprint(voc.fingerprint)
    with pytest.raises(ValueError, match="rebuild"):
        voc.check_fingerprint(other.fingerprint)


def test_bad_vocab_lists():
    with pytest.raises(ValueError, match="special"):
        V.Vocab(["apple", "pear"])
    with pytest.raises(ValueError, match="duplicate"):
        V.Vocab(list(V.SPECIAL) + ["apple", "apple"])


def test_encode_language_layout_by_hand():
    voc = V.Vocab.from_words(["go", "left", "pick", "up", "it", "put", "apple", ".", ","])
    ids, sub = V.encode_language(voc, "Put apple.", ["Go left.", "Pick it up."])
    toks = voc.decode(ids)
    assert toks == [
        "put",
        "apple",
        ".",
        "<<goal>>",
        "go",
        "left",
        ".",
        "<<instr>>",
        "pick",
        "it",
        "up",
        ".",
        "<<instr>>",
        "<<stop>>",
    ]
    assert sub == [-1, -1, -1, -1, 0, 0, 0, 0, 1, 1, 1, 1, 1, 2]
    # the <<instr>> marker of sub-goal k: position of the INSTR token with sub == k
    instr = [i for i, (t, k) in enumerate(zip(ids, sub)) if t == voc.id(V.INSTR)]
    assert instr == [7, 12] and [sub[i] for i in instr] == [0, 1]
    assert toks.index("<<goal>>") == 3 and ids[-1] == voc.id(V.STOP)
    with pytest.raises(TypeError):
        V.encode_language(voc, "Put apple.", "Go left.")
    ids, sub = V.encode_language(voc, "", [])
    assert voc.decode(ids) == ["<<goal>>", "<<stop>>"] and sub == [-1, 0]


def test_generated_language_has_no_unknown_words(voc):
    rng = random.Random(0)
    n_tokens = 0
    for _, s, task, plan, nav in tl.EPISODES:
        for split in ("train", "held_out"):
            for a in lang.annotate(
                s, task, plan, nav, seed=rng.randrange(1000), n=3, template_split=split
            ):
                ids, sub = V.encode_language(voc, a.goal, a.instructions)
                assert voc.unk_id not in ids, [
                    w for w in V.normalize(" ".join((a.goal,) + a.instructions)) if w not in voc
                ]
                assert sum(t == voc.id(V.INSTR) for t in ids) == len(plan)
                assert max(sub) == len(plan)
                n_tokens += len(ids)
    assert n_tokens > 1000


def test_language_never_imports_vocab():
    """The layers run one way: data.vocab imports the grammar's tokenizer and word list from
    tasks.language.words; nothing in tasks.language imports data.vocab, not even lazily."""
    code = (
        "import sys\n"
        "from lacma_mjx.tasks import language\n"
        "language.all_words()\n"
        "print('lacma_mjx.data.vocab' in sys.modules)\n"
    )
    root = pathlib.Path(__file__).resolve().parents[1]
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=root, capture_output=True, text=True, check=True
    )
    assert out.stdout.split()[-1] == "False", out.stdout + out.stderr
    path = pathlib.Path(lang.__file__)
    files = sorted(path.parent.glob("*.py")) if path.name == "__init__.py" else [path]
    for f in files:
        for node in ast.walk(ast.parse(f.read_text())):
            if isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                mods = [f"{node.module}.{a.name}" for a in node.names] + [node.module or ""]
            else:
                continue
            assert not any(m.startswith("lacma_mjx.data.vocab") for m in mods), (f.name, mods)
