"""Word vocabulary for the language part of E.T./LACMA inputs.

The tokenizer (``normalize``: E.T.'s lower-cased revtok, with "," and "." as the only
punctuation tokens) lives beside the grammar, in ``lacma_mjx.tasks.language.words``, and is
re-exported here. The layers run one way: this module imports the grammar's word list, and
``lacma_mjx.tasks.language`` never imports this module.

The vocabulary is built from the grammar (``language.all_words``), not from a dataset, so that
every generated instruction encodes without unknown words and the ids do not depend on which
episodes happened to be generated. A fingerprint (sha256 of the ordered word list) is stored
beside a dataset so that loading it with another vocabulary fails loudly.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable, Mapping, Sequence

from lacma_mjx.tasks.language.words import PUNCT, all_words, normalize

PAD, UNK, GOAL, INSTR, STOP = "<<pad>>", "<<unk>>", "<<goal>>", "<<instr>>", "<<stop>>"
SPECIAL = (PAD, UNK, GOAL, INSTR, STOP)  # ids 0..4; pad is 0

__all__ = [
    "PAD", "UNK", "GOAL", "INSTR", "STOP", "SPECIAL", "PUNCT", "normalize", "Vocab",
    "encode_language",
]


class Vocab:
    """Word <-> id table with the special tokens first (``<<pad>>`` is 0)."""

    def __init__(self, words: Iterable[str]):
        words = list(words)
        if tuple(words[: len(SPECIAL)]) != SPECIAL:
            raise ValueError(
                f"a vocabulary starts with the special tokens {SPECIAL}; got "
                f"{words[: len(SPECIAL)]}"
            )
        if len(set(words)) != len(words):
            dup = sorted({w for w in words if words.count(w) > 1})
            raise ValueError(f"duplicate words in vocabulary: {dup[:10]}")
        self.words: tuple[str, ...] = tuple(words)
        self._ids = {w: i for i, w in enumerate(self.words)}

    @classmethod
    def from_words(cls, words: Iterable[str]) -> Vocab:
        """Specials, then ``words`` sorted (so the ids are independent of the set's order)."""
        rest = sorted(set(words) - set(SPECIAL))
        return cls(SPECIAL + tuple(rest))

    @classmethod
    def from_grammar(cls) -> Vocab:
        """Every token the instruction grammar can write."""
        return cls.from_words(all_words())

    def __len__(self) -> int:
        return len(self.words)

    def __contains__(self, word: str) -> bool:
        return word in self._ids

    @property
    def pad_id(self) -> int:
        return self._ids[PAD]

    @property
    def unk_id(self) -> int:
        return self._ids[UNK]

    def id(self, word: str) -> int:
        return self._ids.get(word, self._ids[UNK])

    def encode(self, words: Sequence[str]) -> list[int]:
        """Ids of ``words`` (tokens, e.g. from ``normalize``); unknown ones -> ``<<unk>>``."""
        if isinstance(words, str):
            raise TypeError("encode takes a list of tokens; use normalize(text) first")
        return [self._ids.get(w, self._ids[UNK]) for w in words]

    def decode(self, ids: Iterable[int]) -> list[str]:
        out = []
        for i in ids:
            i = int(i)
            if not 0 <= i < len(self.words):
                raise ValueError(f"token id {i} out of range 0..{len(self.words) - 1}")
            out.append(self.words[i])
        return out

    @property
    def fingerprint(self) -> str:
        """sha256 of the ordered word list: equal fingerprints mean equal ids."""
        return hashlib.sha256("\n".join(self.words).encode("utf-8")).hexdigest()

    def to_json(self) -> dict:
        return {"words": list(self.words), "fingerprint": self.fingerprint}

    @classmethod
    def from_json(cls, d: Mapping) -> Vocab:
        v = cls(d["words"])
        if "fingerprint" in d and d["fingerprint"] != v.fingerprint:
            raise ValueError(
                f"vocabulary fingerprint mismatch: stored {d['fingerprint'][:12]}, "
                f"words hash to {v.fingerprint[:12]} (edited or corrupted)"
            )
        return v

    def check_fingerprint(self, fingerprint: str) -> None:
        """Raises ValueError if data encoded with another vocabulary is read with this one."""
        if fingerprint != self.fingerprint:
            raise ValueError(
                f"dataset was encoded with vocabulary {fingerprint[:12]}, but this "
                f"vocabulary is {self.fingerprint[:12]}: rebuild one or the other"
            )


def encode_language(
    vocab: Vocab, goal: str, instructions: Sequence[str]
) -> tuple[list[int], list[int]]:
    """E.T./LACMA language input: goal tokens, ``<<goal>>``, then per instruction its tokens
    and ``<<instr>>``, then ``<<stop>>``.

    Returns:
      (ids, subgoal): token ids and, per token, the sub-goal it belongs to: -1 for the goal
      tokens and the ``<<goal>>`` marker, k for instruction k and its ``<<instr>>`` marker,
      and ``len(instructions)`` for ``<<stop>>`` (ALFRED's final NoOp/Stop step index), so
      the marker of sub-goal k is the ``<<instr>>`` token with subgoal == k.
    """
    if isinstance(instructions, str):
        raise TypeError("instructions must be a sequence of strings, not one string")
    ids = vocab.encode(normalize(goal)) + [vocab.id(GOAL)]
    sub = [-1] * len(ids)
    for k, text in enumerate(instructions):
        toks = vocab.encode(normalize(text)) + [vocab.id(INSTR)]
        ids += toks
        sub += [k] * len(toks)
    ids.append(vocab.id(STOP))
    sub.append(len(instructions))
    return ids, sub
