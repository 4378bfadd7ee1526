"""Words: the tokenizer of instruction text and every token the grammar can write.

Tokenisation follows E.T.'s (ALFRED's revtok, lower-cased) closely enough for generated and
for human text: lower case, words are runs of letters and digits (an apostrophe inside a word
is kept: "don't"), and sentence punctuation becomes two tokens only: "," (also for ; : and
dashes between words) and "." (also for ! and ?). Everything else is dropped.

``all_words`` lists every token ``annotation.annotate`` can produce, after ``normalize``,
from the tables of ``nouns``, ``colours``, ``relations`` and ``templates``; the vocabulary
(``lacma_mjx.data.vocab``) is built from it and re-exports ``normalize``.
"""

from __future__ import annotations

import dataclasses
import re
from collections.abc import Iterator, Mapping

from lacma_mjx.scenes import catalog
from lacma_mjx.tasks.language.colours import COLOURS
from lacma_mjx.tasks.language.nouns import (
    _NOUNS,
    CORNER,
    EGG_SLICED,
    EGG_VERBS,
    FLOOR,
    SLICE_BASES,
    SLICE_FORMS,
    SLICE_VERBS,
)
from lacma_mjx.tasks.language.relations import (
    PREP_AT,
    PREP_FROM,
    PREP_TO,
    REL_CONTAINS,
    REL_CONTAINS_ON,
    REL_LEFT,
    REL_NEAR,
    REL_ON,
    REL_RIGHT,
    REL_UNDER,
)
from lacma_mjx.tasks.language.templates import (
    GOAL_TEMPLATES,
    NAV_BRIEF,
    NAV_DIRS,
    NAV_HERE,
    NAV_HERE_PITCH,
    NAV_TURN,
    NAV_WALK,
    PITCH_DIRS,
    PITCH_PREFIX,
    STATE_ADJECTIVES,
    STEP_TEMPLATES,
    _Register,
    _T,
)

PUNCT = (",", ".")

_TOKEN = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|[,;:]|(?<=\s)-+(?=\s)|[.!?]+")
_PUNCT_MAP = {";": ",", ":": ",", "!": ".", "?": "."}


def normalize(text: str) -> list[str]:
    """Lower-cased word and punctuation tokens of ``text`` ("Turn left, then go." ->
    ["turn", "left", ",", "then", "go", "."])."""
    out = []
    for tok in _TOKEN.findall(text.lower()):
        if tok[0] in "-":
            tok = ","
        elif tok[0] in ".!?":
            tok = "."
        else:
            tok = _PUNCT_MAP.get(tok, tok)
        out.append(tok)
    return out


def _strings(obj) -> Iterator[str]:
    if isinstance(obj, str):
        yield obj
    elif isinstance(obj, _T):
        yield obj.text
    elif isinstance(obj, _Register):
        for f in dataclasses.fields(obj):
            yield from _strings(getattr(obj, f.name))
    elif isinstance(obj, Mapping):
        for v in obj.values():
            yield from _strings(v)
    elif isinstance(obj, (tuple, list)):
        for v in obj:
            yield from _strings(v)


def _word_sources() -> Iterator[str]:
    tables = (
        GOAL_TEMPLATES,
        STEP_TEMPLATES,
        NAV_WALK,
        [t for t, _ in NAV_BRIEF],
        [t for t, _ in NAV_TURN],
        [t for t, _ in NAV_HERE],
        NAV_HERE_PITCH,
        PITCH_PREFIX,
        STATE_ADJECTIVES,
        list(COLOURS),
        PREP_AT,
        PREP_TO,
        PREP_FROM,
        REL_LEFT,
        REL_RIGHT,
        REL_NEAR,
        REL_UNDER,
        REL_ON,
        REL_CONTAINS,
        REL_CONTAINS_ON,
        EGG_SLICED,
        SLICE_VERBS,
        EGG_VERBS,
        NAV_DIRS,
        PITCH_DIRS,
        (FLOOR, CORNER, "look"),
        ("a", "an", "the", "some", "two", "another", "it", "them", "on", "off"),
    )
    yield from _strings(tables)
    for cat, nouns in _NOUNS.items():
        for n in nouns:
            yield n.text
            if n.plural and catalog.category(cat).pickupable:  # only objects come in twos
                yield n.plural
    for bases in SLICE_BASES.values():
        for x in bases:
            for form in SLICE_FORMS:
                yield form.replace("{x}", x).replace("|", " ")


def all_words() -> set[str]:
    """Every token (words, and the punctuation tokens of ``normalize``) that
    ``annotate`` can produce, after normalisation."""
    words: set[str] = set(PUNCT)
    for s in _word_sources():
        words.update(normalize(re.sub(r"\{\w+\}", " ", s)))
    return words


def normalize_words(template: str) -> list[str]:
    """The literal words of a template (slots removed), lower case."""
    return re.findall(r"[a-z]+", re.sub(r"\{\w+\}", " ", template.lower()))
