"""The writer's choices and noun phrases: picking a template of the split and a synonym,
preferring ones the earlier annotations of the episode did not use, and naming an entity
with a determiner, maybe a colour, what it holds, where it is or a relation to nearby
furniture ("the red mug on the counter", "the cabinet under the microwave")."""

from __future__ import annotations

import math
import random
import re
from collections.abc import Sequence

from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.tasks.language.colours import colour_name
from lacma_mjx.tasks.language.nouns import (
    CORNER,
    EGG_SLICED,
    FLOOR,
    SLICE_BASES,
    SLICE_FORMS,
    _article,
    _Noun,
    _nouns,
    _plural,
)
from lacma_mjx.tasks.language.relations import (
    PREP_AT,
    REL_CONTAINS,
    REL_CONTAINS_ON,
    REL_LEFT,
    REL_NEAR,
    REL_ON,
    REL_RIGHT,
    REL_UNDER,
    _REL_MAX_GAP,
    _WALL_GAP,
    _overlap,
    _prep,
)
from lacma_mjx.tasks.language.splits import _TEMPLATES
from lacma_mjx.tasks.language.state import _HELD, _World
from lacma_mjx.tasks.language.templates import _T
from lacma_mjx.tasks.spec import NO_ENTITY, TaskSpec


class _PhraseWriter:
    """The part of an annotation's writer that makes choices and noun phrases; ``used``
    carries the choices of the earlier annotations of the same episode so that this one
    differs from them where it can."""

    def __init__(
        self, scene: sp.SceneSpec, task: TaskSpec, rng: random.Random, split: str, used: dict
    ):
        self.scene, self.task, self.rng, self.split, self.used = scene, task, rng, split, used
        self.room = scene.room_type
        self.noun_of: dict[str, _Noun] = {}  # this annotation's word for each category
        self.avoid: frozenset[str] = frozenset()  # words of the template being filled
        self.extent = max(scene.width, scene.depth)

    # ------------------------------------------------------------- choices
    def pick(self, key, options: Sequence):
        """A random option, preferring those the earlier annotations did not use for
        ``key``."""
        options = list(options)
        seen = self.used.setdefault(key, [])
        fresh = [o for o in options if o not in seen] or options
        choice = fresh[self.rng.randrange(len(fresh))]
        seen.append(choice)
        return choice

    def template(self, slot, group: str, templates: Sequence, flags: set[str]) -> tuple[str, int]:
        """(id, index) of a template of ``group`` in this split whose conditions hold."""
        ok = []
        for i, t in enumerate(templates):
            tid = f"{group}.{i}"
            held = _TEMPLATES[tid]
            if self.split != "all" and held != (self.split == "held_out"):
                continue
            when = t.when if isinstance(t, _T) else ()
            if all((w[1:] not in flags) if w.startswith("!") else (w in flags) for w in when):
                ok.append(i)
        if not ok:
            raise ValueError(f"no {self.split} template of {group} fits flags {sorted(flags)}")
        i = self.pick(("template", slot), ok)
        return f"{group}.{i}", i

    def chance(self, p: float) -> bool:
        return self.rng.random() < p

    # ------------------------------------------------------------- nouns and phrases
    def noun(self, cat: str, countable: bool = False) -> _Noun:
        options = _nouns(cat, self.room, countable)
        # "by the light of the light": skip a synonym the template already says
        options = [n for n in options if n.text not in self.avoid] or options
        n = self.noun_of.get(cat)
        if n is None or n not in options or self.chance(0.15):
            n = self.pick(("noun", cat, countable), options)
            self.noun_of[cat] = n
        return n

    def entity(
        self, index: int, cat: str | None = None, what: str = "entity"
    ) -> sp.EntitySpec | None:
        """The scene entity ``index`` (None for -1), checked against its category."""
        if index == NO_ENTITY or index is None:
            return None
        e = self.scene.entities.get(index)
        if e is None:
            raise ValueError(
                f"{what}: entity {index} is not in scene {self.scene.name} "
                f"(entities {sorted(self.scene.entities)})"
            )
        if cat is not None and e.category != cat:
            raise ValueError(
                f"{what}: entity {index} of scene {self.scene.name} is a {e.category}, not a {cat}"
            )
        return e

    def count(self, cat: str) -> int:
        return sum(e.category == cat for e in self.scene.entities.values())

    def sliced_noun(self, cat: str, plural: bool = False) -> str:
        if cat == "Egg":
            t = self.pick(("sliced", cat), EGG_SLICED)
            return _plural(t) if plural else t
        base = self.pick(("slice-base", cat), SLICE_BASES.get(cat, (self.noun(cat).text,)))
        forms = [f.split("|") for f in SLICE_FORMS]
        forms = [many for _, many in forms if many] if plural else [one for one, _ in forms]
        return self.pick(("slice-form", cat, plural), forms).replace("{x}", base)

    def np(
        self,
        cat: str,
        e: sp.EntitySpec | None,
        det: str = "the",
        *,
        colour: float = 0.0,
        where: float = 0.0,
        world: _World | None = None,
        sliced: bool = False,
        contents: float = 0.7,
        relation: float = 0.0,
    ) -> str:
        """A noun phrase for ``cat`` (entity ``e``): determiner, maybe a colour, the noun,
        maybe what it holds, where it is, or its relation to nearby furniture."""
        if sliced:
            head = self.sliced_noun(cat)
        else:
            n = self.noun(cat)
            head = n.text
            if det == "a" and n.plural is None:
                det = "some"
            if e is not None and self.chance(colour):
                head = f"{colour_name(e.rgb)} {head}"
        if det == "a":
            det = _article(head)
        text = f"{det} {head}" if det else head
        if e is None or sliced:
            return text
        if world is not None and world.contents.get(e.index) and self.chance(contents):
            inner = world.contents[e.index][-1]
            icat = self.scene.entities[inner].category
            inner_np = self.np(icat, self.scene.entities[inner], sliced=inner in world.sliced)
            rels = REL_CONTAINS_ON if _prep(cat) == "on" else REL_CONTAINS
            return f"{text} {self.pick(('contains',), rels).format(x=inner_np)}"
        if e.index in topo.OBJECT_SLOTS:
            if self.chance(where):
                loc = world.location.get(e.index, e.parent) if world else e.parent
                phrase = self.location_phrase(loc)
                if phrase:
                    return f"{text} {phrase}"
            return text
        if self.chance(relation):
            rel = self.relation(e)
            if rel:
                return f"{text} {rel}"
        return text

    def location_phrase(self, parent: int) -> str | None:
        """Where an object is: "on the counter", "in the fridge", "on the floor"."""
        if parent == _HELD:
            return None
        if parent == sp.PARENT_WORLD:
            return None
        p = self.scene.entities.get(parent)
        if p is None:
            return None
        return f"{PREP_AT[_prep(p.category)]} the {self.noun(p.category).text}"

    def floor_phrase(self, e: sp.EntitySpec) -> str | None:
        x, y = e.pos[0], e.pos[1]
        near = sum(d < 0.7 for d in (x, y, self.scene.width - x, self.scene.depth - y))
        return CORNER if near >= 2 else None

    def loc_np(self, parent: int) -> str:
        """The object's current support as a noun phrase, for "from {loc}"."""
        p = self.scene.entities.get(parent)
        if p is None:
            return f"the {FLOOR}"
        return f"the {self.noun(p.category).text}"

    def relation(self, a: sp.EntitySpec) -> str | None:
        """Where furniture ``a`` is relative to the nearest other large piece, as seen by an
        agent facing its front: "to the left of the fridge", "under the microwave"."""
        ax0, ay0, ax1, ay1 = sp.footprint(a)
        cands = []
        for b in self.scene.entities.values():
            if (
                b.index in topo.OBJECT_SLOTS
                or b.index == a.index
                or b.category == a.category
                or b.pos[2] < -1.0
            ):
                continue
            bx0, by0, bx1, by1 = sp.footprint(b)
            gap = math.hypot(max(bx0 - ax1, ax0 - bx1, 0.0), max(by0 - ay1, ay0 - by1, 0.0))
            if gap <= _REL_MAX_GAP:
                cands.append((gap, b.index))
        if not cands:
            return None
        cands.sort()
        b = self.scene.entities[cands[0][1] if len(cands) == 1 or self.chance(0.7) else cands[1][1]]
        own = self.noun_of.get(a.category)
        other = [n for n in _nouns(b.category, self.room) if own is None or n.text != own.text]
        if not other:  # "the table next to the table"
            return None
        nb = self.noun(b.category)
        ref = f"the {(nb if nb in other else self.pick(('noun', b.category, False), other)).text}"
        if b.pos[2] > a.pos[2] + 0.3 and _overlap(a, b):
            return f"{self.pick(('rel-under',), REL_UNDER)} {ref}"
        if a.pos[2] > b.pos[2] + 0.3 and _overlap(a, b):
            return f"{self.pick(('rel-on',), REL_ON)} {ref}"
        d = sp.rot_z(-a.yaw_deg) @ (
            [b.pos[0] - a.pos[0], b.pos[1] - a.pos[1]]
        )  # b in a's frame, +y = a's front
        if self._against_wall(a) and abs(d[0]) > abs(d[1]):
            # facing a's front the viewer's left is a's +x: b at -x lies to the right
            rels = REL_LEFT if d[0] < 0 else REL_RIGHT
            return f"{self.pick(('rel-side',), rels)} {ref}"
        return f"{self.pick(('rel-near',), REL_NEAR)} {ref}"

    def _against_wall(self, a: sp.EntitySpec) -> bool:
        back = sp.rot_z(a.yaw_deg) @ [0.0, -a.size[1] / 2]
        x, y = a.pos[0] + back[0], a.pos[1] + back[1]
        return min(x, y, self.scene.width - x, self.scene.depth - y) < _WALL_GAP


def _sentence(text: str) -> str:
    """Single spaces, a capital letter at the start of every sentence, a final period."""
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,.])", r"\1", text)
    if not text.endswith("."):
        text += "."
    return re.sub(r"(^|[.] )([a-z])", lambda m: m.group(1) + m.group(2).upper(), text)
