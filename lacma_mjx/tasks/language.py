"""Template grammar that writes ALFRED-style language for an expert episode.

ALFRED's crowd workers wrote, for every expert demonstration, a goal ("Put a washed apple in
the fridge.") and one step instruction per sub-goal ("Turn around and walk to the sink.",
"Rinse the apple in the sink."). This module writes the same two kinds of text from what the
expert did, so that instructions carry the information a learner needs:

- navigation instructions are read off the executed path (turns, steps forward, a step to the
  side, looking up or down) and end at the destination, named with a synonym and optionally a
  colour or a relation to nearby furniture ("the counter to the left of the fridge");
- objects are named with ALFRED-like synonyms ("fridge" / "refrigerator"), a colour taken from
  the entity's rgb and where they are ("the apple on the counter"); the text follows the
  episode (a sliced apple becomes "a slice of apple", a bowl that got an apple becomes "the
  bowl with the apple in it").

Every sentence comes from a template with a stable id (``goal.pick_heat.3``, ``PutObject.2``,
``nav.walk.1``). A fixed quarter of them, at least one per sub-goal kind, navigation path shape
and task type, forms the held-out split, so an evaluation can ask how a model copes with
phrasings it never saw. All text is built from the tables below, which is how ``all_words``
can list every word the grammar produces (the vocabulary is built from it).
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
import random
import re
from collections.abc import Iterator, Mapping, Sequence

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.tasks.spec import NO_ENTITY, SUBGOAL_KINDS, Subgoal, TaskSpec

SPLITS = ("train", "held_out", "all")


@dataclasses.dataclass(frozen=True)
class Annotation:
    """One crowd-worker-like annotation of an episode.

    Attributes:
      goal: goal description ("Put a washed apple in the fridge.").
      instructions: one step instruction per sub-goal of the plan, in order.
      template_ids: the template of the goal, then of each instruction (len(plan) + 1).
      held_out: True if any template used is in the held-out split (always True for
        ``template_split="held_out"``, always False for ``"train"``).
    """

    goal: str
    instructions: tuple[str, ...]
    template_ids: tuple[str, ...]
    held_out: bool

    def to_json(self) -> dict:
        return {
            "goal": self.goal,
            "instructions": list(self.instructions),
            "template_ids": list(self.template_ids),
            "held_out": self.held_out,
        }

    @classmethod
    def from_json(cls, d: Mapping) -> Annotation:
        return cls(
            d["goal"], tuple(d["instructions"]), tuple(d["template_ids"]), bool(d["held_out"])
        )


# --------------------------------------------------------------------------- nouns
# Synonyms per catalog category, most common first (counted in ALFRED's annotations where
# the category exists there). Markers: "*" a mass noun (no plural, indefinite "some"),
# "|x" an irregular plural, "@k,w" only in those rooms (k kitchen, l living room, b bedroom,
# w bathroom).
NOUNS: Mapping[str, tuple[str, ...]] = {
    "CounterTop": (
        "counter",
        "counter top",
        "countertop",
        "kitchen counter@k",
        "bathroom counter@w",
    ),
    "DiningTable": ("table", "dining table", "kitchen table@k", "wooden table"),
    "CoffeeTable": ("coffee table", "table", "low table"),
    "SideTable": ("side table", "end table", "small table", "nightstand@b", "night stand@b"),
    "Desk": ("desk", "work desk", "writing desk"),
    "Dresser": ("dresser", "chest of drawers|chests of drawers", "bureau"),
    "Shelf": ("shelf|shelves", "shelving unit", "bookshelf|bookshelves", "shelf unit"),
    "TVStand": ("tv stand", "television stand", "tv table"),
    "SinkBasin": ("sink", "basin", "kitchen sink@k", "bathroom sink@w", "sink basin"),
    "BathtubBasin": ("tub", "bathtub", "bath", "bath tub"),
    "StoveBurner": ("stove", "burner", "stove top", "stovetop"),
    "Sofa": ("couch", "sofa"),
    "ArmChair": ("chair", "armchair", "arm chair"),
    "Bed": ("bed",),
    "GarbageCan": (
        "trash can",
        "bin",
        "trash bin",
        "garbage can",
        "garbage bin",
        "waste basket",
        "recycling bin",
    ),
    "Toilet": ("toilet",),
    "HandTowelHolder": ("towel holder", "towel rack", "towel ring", "hand towel holder"),
    "Ottoman": ("ottoman", "footstool", "stool", "foot rest"),
    "Fridge": ("fridge", "refrigerator"),
    "Microwave": ("microwave", "microwave oven"),
    "Cabinet": ("cabinet", "cupboard"),
    "Safe": ("safe", "small safe", "lock box|lock boxes"),
    "Drawer": ("drawer",),
    "Faucet": ("faucet", "tap", "water tap"),
    "DeskLamp": ("lamp", "desk lamp", "light", "table lamp", "small lamp"),
    "FloorLamp": ("lamp", "floor lamp", "light", "tall lamp", "standing lamp"),
    "Apple": ("apple",),
    "Tomato": ("tomato|tomatoes",),
    "Potato": ("potato|potatoes",),
    "Bread": ("bread*", "loaf of bread|loaves of bread", "bread loaf|bread loaves"),
    "Lettuce": ("lettuce*", "head of lettuce|heads of lettuce"),
    "Egg": ("egg",),
    "Mug": ("mug", "coffee mug", "cup"),
    "Cup": ("cup", "glass|glasses", "drinking glass|drinking glasses"),
    "Bowl": ("bowl",),
    "Plate": ("plate", "dish|dishes"),
    "Pan": ("pan", "frying pan", "skillet"),
    "Pot": ("pot", "cooking pot", "saucepan"),
    "Kettle": ("kettle", "tea kettle", "teapot"),
    "Knife": ("knife|knives", "kitchen knife|kitchen knives", "large knife|large knives"),
    "ButterKnife": ("butter knife|butter knives", "knife|knives", "small knife|small knives"),
    "Spoon": ("spoon",),
    "Fork": ("fork",),
    "Spatula": ("spatula", "turner"),
    "Ladle": ("ladle", "large spoon", "scoop"),
    "DishSponge": ("sponge", "dish sponge", "kitchen sponge@k"),
    "SaltShaker": ("salt shaker", "salt*", "shaker"),
    "PepperShaker": ("pepper shaker", "pepper*", "shaker"),
    "WineBottle": ("wine bottle", "bottle", "bottle of wine|bottles of wine"),
    "Book": ("book",),
    "CellPhone": ("phone", "cell phone", "cellphone", "mobile phone"),
    "CreditCard": ("credit card", "card"),
    "KeyChain": ("set of keys|sets of keys", "key chain", "keychain", "key ring"),
    "RemoteControl": ("remote", "remote control", "tv remote", "controller"),
    "Pillow": ("pillow", "cushion", "throw pillow"),
    "AlarmClock": ("alarm clock", "clock", "alarm"),
    "Pencil": ("pencil",),
    "Pen": ("pen", "ink pen", "ballpoint pen"),
    "Vase": ("vase", "flower vase"),
    "Box": ("box|boxes", "cardboard box|cardboard boxes"),
    "Statue": ("statue", "figurine", "sculpture", "small statue"),
    "Newspaper": ("newspaper", "paper"),
    "Watch": ("watch|watches", "wristwatch|wristwatches", "wrist watch|wrist watches"),
    "Laptop": ("laptop", "computer", "laptop computer"),
    "CD": ("cd", "disc", "compact disc"),
    "TissueBox": ("tissue box|tissue boxes", "box of tissues|boxes of tissues"),
    "Candle": ("candle",),
    "SoapBar": ("bar of soap|bars of soap", "soap bar", "soap*"),
    "SoapBottle": ("soap bottle", "bottle of soap|bottles of soap", "soap dispenser", "dispenser"),
    "Cloth": ("cloth", "rag", "washcloth"),
    "HandTowel": ("hand towel", "towel", "small towel"),
    "ToiletPaper": (
        "toilet paper*",
        "roll of toilet paper|rolls of toilet paper",
        "toilet paper roll",
        "toilet roll",
    ),
    "SprayBottle": ("spray bottle", "spray", "bottle of spray|bottles of spray", "cleaner"),
    "Plunger": ("plunger", "toilet plunger"),
    "ScrubBrush": ("scrub brush|scrub brushes", "brush|brushes", "toilet brush|toilet brushes"),
}
# What a slice of a sliceable category is called (``{x}`` is a mass form of the food).
SLICE_BASES: Mapping[str, tuple[str, ...]] = {
    "Apple": ("apple",),
    "Tomato": ("tomato",),
    "Potato": ("potato",),
    "Bread": ("bread",),
    "Lettuce": ("lettuce",),
}
SLICE_FORMS = ("slice of {x}|slices of {x}", "piece of {x}|pieces of {x}", "{x} slice|{x} slices")
# An egg is "sliced" by cracking it, as in ALFRED.
EGG_SLICED = ("cracked egg", "broken egg")
SLICE_VERBS = ("slice", "cut")
EGG_VERBS = ("crack", "break")
FLOOR = "floor"
CORNER = "in the corner"

_ROOM_CODES = {"k": "kitchen", "l": "living_room", "b": "bedroom", "w": "bathroom"}


@dataclasses.dataclass(frozen=True)
class _Noun:
    text: str
    plural: str | None  # None: a mass noun
    rooms: tuple[str, ...] | None


def _plural(word: str) -> str:
    """Regular English plural of a noun phrase (its head is the last word, or the word before
    "of")."""
    head, sep, rest = word.partition(" of ")
    words = head.split()
    w = words[-1]
    if w.endswith(("s", "x", "ch", "sh")):
        w += "es"
    elif w.endswith("fe"):
        w = w[:-2] + "ves"
    elif w.endswith("y") and w[-2:-1] not in "aeiou":
        w = w[:-1] + "ies"
    else:
        w += "s"
    return " ".join(words[:-1] + [w]) + (sep + rest if sep else "")


def _parse_noun(entry: str) -> _Noun:
    rooms = None
    if "@" in entry:
        entry, codes = entry.split("@")
        rooms = tuple(_ROOM_CODES[c] for c in codes.split(","))
    if entry.endswith("*"):
        return _Noun(entry[:-1], None, rooms)
    text, _, plural = entry.partition("|")
    return _Noun(text, plural or _plural(text), rooms)


_NOUNS: dict[str, tuple[_Noun, ...]] = {
    c: tuple(_parse_noun(e) for e in v) for c, v in NOUNS.items()
}


def synonyms(category: str, room: str | None = None, countable: bool = False) -> list[str]:
    """Phrases naming ``category`` (in ``room`` if given; countable ones only if asked)."""
    return [n.text for n in _nouns(category, room, countable)]


def _nouns(category: str, room: str | None, countable: bool = False) -> list[_Noun]:
    catalog.category(category)  # a KeyError naming it if unknown
    try:
        table = _NOUNS[category]
    except KeyError:
        raise ValueError(f"no synonyms for category {category!r}") from None
    out = [
        n
        for n in table
        if (room is None or n.rooms is None or room in n.rooms)
        and (not countable or n.plural is not None)
    ]
    return out or [n for n in table if not countable or n.plural is not None]


def _article(phrase: str) -> str:
    return "an" if phrase[:1] in "aeiou" else "a"


# --------------------------------------------------------------------------- colours
# A small nearest-colour table (sRGB in [0, 1]); matched in CIE Lab so that "nearest" is
# roughly perceptual.
COLOURS: Mapping[str, tuple[float, float, float]] = {
    "red": (0.8, 0.1, 0.1),
    "orange": (0.95, 0.5, 0.1),
    "yellow": (0.95, 0.85, 0.15),
    "green": (0.2, 0.6, 0.25),
    "blue": (0.15, 0.35, 0.85),
    "light blue": (0.6, 0.8, 0.95),
    "purple": (0.5, 0.25, 0.6),
    "pink": (0.95, 0.6, 0.75),
    "brown": (0.5, 0.32, 0.18),
    "tan": (0.8, 0.68, 0.5),
    "white": (0.96, 0.96, 0.96),
    "light grey": (0.75, 0.75, 0.75),
    "grey": (0.5, 0.5, 0.5),
    "black": (0.08, 0.08, 0.08),
}


def _lab(rgb: Sequence[float]) -> tuple[float, float, float]:
    def lin(c):
        c = min(max(float(c), 0.0), 1.0)
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (lin(c) for c in rgb)
    x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047
    y = 0.2126 * r + 0.7152 * g + 0.0722 * b
    z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883

    def f(t):
        return t ** (1 / 3) if t > 216 / 24389 else (24389 / 27 * t + 16) / 116

    fx, fy, fz = f(x), f(y), f(z)
    return 116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)


_COLOUR_LAB = {name: _lab(rgb) for name, rgb in COLOURS.items()}


def colour_name(rgb: Sequence[float]) -> str:
    """Name of the table colour nearest to ``rgb`` (sRGB in [0, 1])."""
    lab = _lab(rgb)
    return min(_COLOUR_LAB, key=lambda n: math.dist(lab, _COLOUR_LAB[n]))


# --------------------------------------------------------------------------- prepositions
_CONTAINERS = frozenset(
    catalog.INTERIOR_RECEPTACLES
    | {"SinkBasin", "BathtubBasin", "GarbageCan", "Box", "Bowl", "Cup", "Mug", "Pot", "Pan"}
)
PREP_AT = {"in": "in", "on": "on"}  # where a thing is
PREP_TO = {"in": ("in", "into", "inside"), "on": ("on", "onto", "on top of")}  # put it ...
PREP_FROM = {"in": ("from", "out of"), "on": ("from", "off", "off of")}


def _prep(category: str | None) -> str:
    return "in" if category in _CONTAINERS else "on"


# --------------------------------------------------------------------------- relations
REL_LEFT = ("to the left of", "left of")
REL_RIGHT = ("to the right of", "right of")
REL_NEAR = ("next to", "by", "near", "beside")
REL_UNDER = ("under", "below")
REL_ON = ("on", "on top of")
REL_CONTAINS = ("with {x} in it", "with {x} inside", "holding {x}", "containing {x}")
REL_CONTAINS_ON = ("with {x} on it", "holding {x}")
_REL_MAX_GAP = 1.0  # metres between footprints for "next to"
_WALL_GAP = 0.25  # a piece whose back is this close to a wall stands against it

# --------------------------------------------------------------------------- templates


@dataclasses.dataclass(frozen=True)
class _T:
    """A sentence template: ``{slot}`` fields, the held-out flag and the context flags it
    needs ("!flag": must be false)."""

    text: str
    held_out: bool = False
    when: tuple[str, ...] = ()


H = True  # marks held-out templates in the tables below

GOAL_NAMES: Mapping[str, str] = {
    "pick_and_place_simple": "pick_place",
    "pick_two_obj_and_place": "pick_two",
    "look_at_obj_in_light": "look_at",
    "pick_clean_then_place_in_recep": "pick_clean",
    "pick_heat_then_place_in_recep": "pick_heat",
    "pick_cool_then_place_in_recep": "pick_cool",
    "pick_and_place_with_movable_recep": "pick_movable",
}
# Goal slots: {obj_a} an object ("a slice of apple" when sliced), {obj_x} "a"/"the" object,
# {whole_a} the whole object before slicing, {st_obj_a} the object with its state adjective
# ("a heated apple"), {objs} the plural noun, {recep} the parent receptacle, {in} a
# preposition for putting into/onto it ({at}: "in"/"on" only), {app} the sink/microwave/fridge, {lamp} the light,
# {mrecep_a} / {mrecep} the movable receptacle, {cin} "in"/"on" for what it holds.
GOAL_TEMPLATES: Mapping[str, tuple[_T, ...]] = {
    "pick_place": (
        _T("Put {obj_a} {in} {recep}."),
        _T("Place {obj_a} {in} {recep}."),
        _T("Move {obj_a} to {recep}."),
        _T("Take {obj_a} and set it {in} {recep}.", H),
        _T("Pick up {obj_a} and put it {in} {recep}."),
        _T("Bring {obj_a} to {recep}."),
        _T("Leave {obj_a} {at} {recep}.", H),
        _T("Put {obj_a} away {in} {recep}.", when=("recep_interior",)),
        _T("Cut {whole_a} and put a slice of it {in} {recep}.", when=("sliced", "!egg")),
    ),
    "pick_two": (
        _T("Put two {objs} {in} {recep}."),
        _T("Place two {objs} {in} {recep}."),
        _T("Move two {objs} to {recep}."),
        _T("Put a pair of {objs} {in} {recep}.", H),
        _T("Take two {objs} and put them {in} {recep}."),
        _T("Bring two {objs} over to {recep}."),
        _T("Pick up two {objs} and place them {in} {recep}."),
        _T("Find two {objs} and leave them {at} {recep}.", H),
    ),
    "look_at": (
        _T("Examine {obj_x} under {lamp}."),
        _T("Look at {obj_x} in the light of {lamp}."),
        _T("Pick up {obj_x} and turn on {lamp}."),
        _T("Turn on {lamp} while holding {obj_x}.", H),
        _T("Inspect {obj_x} by the light of {lamp}."),
        _T("Hold {obj_x} and switch on {lamp}."),
        _T("Look at {obj_x} under the light of {lamp}."),
        _T("Carry {obj_x} to {lamp} and turn it on.", H),
    ),
    "pick_clean": (
        _T("Put {st_obj_a} {in} {recep}."),
        _T("Place {st_obj_a} {in} {recep}."),
        _T("Wash {obj_a} and put it {in} {recep}."),
        _T("Rinse {obj_a} in {app}, then place it {in} {recep}.", H),
        _T("Clean {obj_a} and put it {in} {recep}."),
        _T("Put {obj_a} {in} {recep} after washing it."),
        _T("Move {st_obj_a} to {recep}."),
        _T("Clean {obj_a} in {app} and leave it {at} {recep}.", H),
        _T("Slice {whole_a}, wash a piece of it and put it {in} {recep}.", when=("sliced", "!egg")),
    ),
    "pick_heat": (
        _T("Put {st_obj_a} {in} {recep}."),
        _T("Place {st_obj_a} {in} {recep}."),
        _T("Heat {obj_a} and put it {in} {recep}."),
        _T("Warm up {obj_a} in {app}, then put it {in} {recep}.", H),
        _T("Cook {obj_a} in {app} and place it {in} {recep}."),
        _T("Put {obj_a} {in} {recep} after heating it."),
        _T("Move {st_obj_a} to {recep}."),
        _T("Heat up {obj_a} and leave it {at} {recep}.", H),
        _T("Slice {whole_a}, heat a piece of it and put it {in} {recep}.", when=("sliced", "!egg")),
    ),
    "pick_cool": (
        _T("Put {st_obj_a} {in} {recep}."),
        _T("Place {st_obj_a} {in} {recep}."),
        _T("Chill {obj_a} and put it {in} {recep}."),
        _T("Cool {obj_a} in {app}, then place it {in} {recep}.", H),
        _T("Cool down {obj_a} and put it {in} {recep}."),
        _T("Put {obj_a} {in} {recep} after chilling it."),
        _T("Move {st_obj_a} to {recep}."),
        _T("Chill {obj_a} in {app} and leave it {at} {recep}.", H),
        _T(
            "Slice {whole_a}, chill a piece of it and put it {in} {recep}.", when=("sliced", "!egg")
        ),
    ),
    "pick_movable": (
        _T("Put {mrecep_a} with {obj_a} {cin} it {in} {recep}."),
        _T("Place {obj_a} {cin} {mrecep_a} and move it to {recep}."),
        _T("Move {mrecep_a} containing {obj_a} to {recep}."),
        _T("Put {obj_a} {cin} {mrecep_a}, then put {mrecep} {in} {recep}.", H),
        _T("Place {mrecep_a} with {obj_a} {cin} it {in} {recep}."),
        _T("Carry {obj_a} {cin} {mrecep_a} to {recep}."),
        _T("Put {mrecep_a} holding {obj_a} {in} {recep}."),
        _T("Set {obj_a} {cin} {mrecep_a} and bring it to {recep}.", H),
    ),
}
STATE_ADJECTIVES: Mapping[str, tuple[str, ...]] = {
    "pick_clean": ("clean", "washed", "rinsed", "cleaned"),
    "pick_heat": ("heated", "hot", "warm", "cooked", "microwaved"),
    "pick_cool": ("cooled", "chilled", "cold"),
}

# Interaction slots: {obj} the object acted on (may carry a colour, location or contents),
# {obj_c} the same without a location, {it} a pronoun, {loc} where the object is now,
# {from} "from"/"off"/"out of", {recep} PutObject's receptacle, {in} "in"/"on"/"into"...
# ({at}: only "in"/"on", for verbs of leaving),
# {app} the appliance of clean/heat/cool, {onoff} "on"/"off", {held} what the agent holds,
# {tool} the knife in hand, {slice} "slice"/"cut" ("crack" for an egg), {noun} a bare noun.
STEP_TEMPLATES: Mapping[str, tuple[_T, ...]] = {
    "PickupObject": (
        _T("Pick up {obj}."),
        _T("Take {obj}."),
        _T("Grab {obj}."),
        _T("Pick {obj_c} up {from} {loc}.", H),
        _T("Pick up {obj_c} {from} {loc}."),
        _T("Grab {obj_c} {from} {loc}."),
        _T("Take {obj_c} {from} {loc}."),
        _T("Get {obj}.", H),
        _T("Pick up another {noun}.", when=("repeat",)),
        _T("Now grab another {noun} {from} {loc}.", when=("repeat",)),
        _T("Open {loc}, take {obj_c} out, then close it.", when=("opens", "closes")),
        _T("Open {loc} and take out {obj_c}.", H, when=("opens",)),
    ),
    "PutObject": (
        _T("Put {obj} {in} {recep}."),
        _T("Place {obj} {in} {recep}."),
        _T("Set {obj} down {in} {recep}."),
        _T("Drop {obj} {in} {recep}.", H),
        _T("Put {obj} down {in} {recep}."),
        _T("Leave {obj} {at} {recep}."),
        _T("Put {it} {in} {recep}."),
        _T("Set {it} {in} {recep}.", H),
        _T("Put {obj} back {in} {recep}.", when=("back",)),
        _T("Open {recep}, put {obj} inside and close it.", when=("opens", "closes")),
        _T("Put {obj} {in} {recep}, then close it.", H, when=("closes",)),
    ),
    "OpenObject": (
        _T("Open {obj}."),
        _T("Pull {obj} open."),
        _T("Open up {obj}."),
        _T("Pull open {obj}.", H),
        _T("Open the door of {obj}.", when=("hinged",)),
        _T("Open {obj} in front of you."),
        _T("Slide {obj} open.", when=("drawer",)),
        _T("Reach out and open {obj}.", H),
    ),
    "CloseObject": (
        _T("Close {obj}."),
        _T("Shut {obj}."),
        _T("Close {obj} again."),
        _T("Push {obj} closed.", H),
        _T("Close the door of {obj}.", when=("hinged",)),
        _T("Close {obj} back up."),
        _T("Slide {obj} shut.", when=("drawer",)),
        _T("Swing {obj} shut.", H, when=("hinged",)),
        _T("Shut {obj} again.", H),
    ),
    "ToggleObject": (
        _T("Turn {onoff} {obj}."),
        _T("Switch {onoff} {obj}."),
        _T("Turn {obj} {onoff}."),
        _T("Flip {onoff} {obj}.", H),
        _T("Switch {obj} {onoff}."),
        _T("Turn {onoff} {obj} while holding {held}.", when=("holding",)),
        _T("Click {obj} {onoff}."),
        _T("Holding {held}, switch {onoff} {obj}.", H, when=("holding",)),
    ),
    "SliceObject": (
        _T("{slice} {obj}."),
        _T("{slice} {obj} with {tool}."),
        _T("Use {tool} to {slice} {obj}."),
        _T("Carefully {slice} {obj}.", H),
        _T("Cut {obj} into slices.", when=("!egg",)),
        _T("Make slices of {obj}.", when=("!egg",)),
        _T("{slice} {obj} using {tool}."),
        _T("With {tool}, {slice} {obj}.", H),
    ),
    "CleanObject": (
        _T("Rinse {obj} in {app}."),
        _T("Wash {obj} in {app}."),
        _T("Clean {obj} in {app}."),
        _T("Put {obj} in {app}, turn on the water, then take it out.", H),
        _T("Rinse off {obj} in {app}."),
        _T("Wash {obj} off in {app} and pick it back up."),
        _T("Run water over {obj} in {app}."),
        _T("Place {obj} in {app}, rinse it, and take it back out.", H),
    ),
    "HeatObject": (
        _T("Heat {obj} in {app}."),
        _T("Warm up {obj} in {app}."),
        _T("Cook {obj} in {app}."),
        _T("Put {obj} in {app}, heat it up, then take it out.", H),
        _T("Heat up {obj} in {app}, then take it out."),
        _T("Microwave {obj} and take it out.", when=("microwave",)),
        _T("Place {obj} in {app} to heat it, then remove it."),
        _T("Warm {obj} in {app} and take it back out.", H),
    ),
    "CoolObject": (
        _T("Chill {obj} in {app}."),
        _T("Cool {obj} in {app}."),
        _T("Put {obj} in {app} to cool it, then take it out."),
        _T("Cool down {obj} in {app}, then remove it.", H),
        _T("Chill {obj} in {app} and take it back out."),
        _T("Place {obj} in {app} until it is cold, then take it out."),
        _T("Cool {obj} off in {app}."),
        _T("Leave {obj} in {app} to chill, then take it out.", H),
    ),
}
# An interaction whose actions start by tilting the camera may say so first.
PITCH_PREFIX = ("look {pdir} and ", "look {pdir}, then ")


# --------------------------------------------------------------------------- navigation
# A navigation template is a register: the phrases it uses for turns, runs of MoveAhead, a
# step to the side and the final approach, and how it joins them. Slots: {dir} left/right,
# {dest} the destination, {pdir} up/down.
@dataclasses.dataclass(frozen=True)
class _Register:
    held_out: bool = False
    turn: tuple[str, ...] = ("turn {dir}", "turn to the {dir}")
    around: tuple[str, ...] = ("turn around", "turn all the way around")
    leg_join: str = " and "  # a turn and the walk after it
    conn: str = ", "  # between legs
    last: str = ", then "  # before the last leg
    move: Mapping[str, tuple[str, ...]] = dataclasses.field(
        default_factory=lambda: {
            "step": ("take a step forward", "step forward"),
            "couple": ("take a couple of steps forward", "take two steps forward"),
            "short": ("walk forward a bit", "go forward a few steps"),
            "mid": ("walk forward", "go straight", "walk straight ahead"),
            "long": ("walk across the room", "cross the room", "go all the way across the room"),
        }
    )
    final: Mapping[str, tuple[str, ...]] = dataclasses.field(
        default_factory=lambda: {
            "step": ("step up to {dest}", "take a step to {dest}"),
            "couple": ("take a couple of steps to {dest}", "walk a couple of steps to {dest}"),
            "short": ("go to {dest}", "walk to {dest}"),
            "mid": ("go to {dest}", "walk to {dest}"),
            "long": ("walk across the room to {dest}", "cross the room to {dest}"),
        }
    )
    final_turn: tuple[str, ...] = ("turn {dir} to face {dest}", "turn {dir} to {dest}")
    final_around: tuple[str, ...] = ("turn around to face {dest}",)
    side: tuple[str, ...] = ("take a step to the {dir}", "step to the {dir}")
    side2: tuple[str, ...] = ("take a couple of steps to the {dir}", "take two steps {dir}")
    final_side: tuple[str, ...] = (
        "take a step to the {dir} to face {dest}",
        "step {dir} to {dest}",
    )
    wander: tuple[str, ...] = ("make your way to {dest}", "go around to {dest}")
    pitch: tuple[str, ...] = (" and look {pdir}", ", then look {pdir}")


def _reg(**kw) -> _Register:
    base = _Register()
    for key in ("move", "final"):
        if key in kw:
            kw[key] = {**getattr(base, key), **kw[key]}
    return dataclasses.replace(base, **kw)


NAV_WALK: tuple[_Register, ...] = (
    _reg(),
    _reg(
        turn=("turn to your {dir}", "turn to the {dir}"),
        conn=", then ",
        last=" and then ",
        move={"mid": ("go straight", "head forward"), "short": ("head forward a little",)},
        final={
            "mid": ("head to {dest}", "walk over to {dest}"),
            "short": ("head over to {dest}", "walk over to {dest}"),
        },
    ),
    _reg(
        turn=("make a {dir}", "turn {dir}"),
        last=", and ",
        move={"mid": ("move forward", "walk on"), "short": ("move forward a little",)},
        final={
            "mid": ("move to {dest}", "approach {dest}"),
            "short": ("move over to {dest}", "approach {dest}"),
        },
        final_turn=("turn {dir} and face {dest}",),
    ),
    _reg(
        held_out=True,
        turn=("hang a {dir}", "veer {dir}"),
        around=("turn around", "spin around"),
        conn=". Then ",
        last=". Then ",
        move={
            "mid": ("proceed forward", "keep going straight"),
            "short": ("proceed a few steps",),
            "long": ("proceed across the room",),
        },
        final={
            "mid": ("proceed to {dest}", "continue to {dest}"),
            "short": ("proceed to {dest}",),
            "long": ("proceed across the room to {dest}",),
        },
        final_turn=("hang a {dir} to face {dest}",),
        side=("sidestep to the {dir}",),
        side2=("sidestep two steps to the {dir}",),
        pitch=(". Look {pdir}",),
    ),
    _reg(
        turn=("turn {dir}", "go {dir}"),
        last=", and then ",
        final={
            "mid": ("walk up to {dest}", "go up to {dest}"),
            "short": ("walk up to {dest}", "go up to {dest}"),
        },
    ),
    _reg(
        turn=("take a {dir}", "turn {dir}"),
        last=", and then ",
        move={"mid": ("walk ahead", "go ahead")},
        final={
            "mid": ("walk until you reach {dest}", "walk over to {dest}"),
            "short": ("walk over to {dest}",),
        },
        wander=("find your way to {dest}",),
    ),
    _reg(
        turn=("turn {dir}", "turn towards the {dir}"),
        leg_join=" then ",
        last=", after that ",
        final={"mid": ("head towards {dest}", "go towards {dest}")},
        side=("move one step to the {dir}",),
        side2=("move a couple of steps to the {dir}",),
    ),
    _reg(
        held_out=True,
        turn=("face {dir}", "face to the {dir}"),
        around=("face the other way", "face the opposite direction"),
        last=", then finally ",
        move={
            "mid": ("walk on ahead", "carry on straight"),
            "long": ("walk the length of the room",),
        },
        final={
            "mid": ("arrive at {dest}", "walk on to {dest}"),
            "short": ("arrive at {dest}",),
            "long": ("walk the length of the room to {dest}",),
        },
        final_turn=("face {dir} towards {dest}",),
        final_around=("face the other way towards {dest}",),
        wander=("work your way over to {dest}",),
        pitch=(", looking {pdir}",),
    ),
)
# A summary of the path: its first turn and the destination. Each entry: (after a left or
# right turn, no turn, turn around).
NAV_BRIEF: tuple[tuple[tuple[str, str, str], bool], ...] = (
    (
        (
            "Turn {dir} and walk to {dest}.",
            "Walk forward to {dest}.",
            "Turn around and walk to {dest}.",
        ),
        False,
    ),
    (
        ("Go to {dest} on your {dir}.", "Go to {dest} ahead of you.", "Go to {dest} behind you."),
        False,
    ),
    (
        ("Head {dir} to {dest}.", "Head straight to {dest}.", "Turn around and head to {dest}."),
        False,
    ),
    (
        (
            "Walk over to {dest} to your {dir}.",
            "Walk over to {dest} in front of you.",
            "Walk over to {dest} behind you.",
        ),
        H,
    ),
    (
        (
            "Turn {dir}, then go to {dest}.",
            "Move forward to {dest}.",
            "Turn around, then go to {dest}.",
        ),
        False,
    ),
    (("Go {dir} to {dest}.", "Go forward to {dest}.", "Head over to {dest} behind you."), False),
)
# Only turns: (left or right, around).
NAV_TURN: tuple[tuple[tuple[str, str], bool], ...] = (
    (("Turn {dir} to face {dest}.", "Turn around to face {dest}."), False),
    (("Turn to {dest} on your {dir}.", "Turn to {dest} behind you."), False),
    (("Face {dest} to your {dir}.", "Face {dest} behind you."), False),
    (("Rotate {dir} towards {dest}.", "Rotate around towards {dest}."), H),
    (("Turn {dir}, facing {dest}.", "Turn around, facing {dest}."), False),
)
# No move at all: {look} is "look", "look down" or "look up"; {pitch} says which way to look
# where {look} does not.
NAV_HERE: tuple[tuple[str, bool], ...] = (
    ("{look} at {dest} in front of you.", False),
    ("Face {dest} in front of you{pitch}.", False),
    ("Stay where you are and {look} at {dest}.", False),
    ("{dest} is right in front of you.{pitch}", H),
    ("You are already at {dest}.{pitch}", False),
)
NAV_HERE_PITCH = {"Face": " and look {pdir}", ".": " Look {pdir}"}
NAV_DIRS = ("left", "right")
PITCH_DIRS = ("up", "down")
PUNCT = (",", ".")
_LONG_FRACTION = 0.5  # a run of MoveAhead this fraction of the room or more is "across"
_MAX_LEGS = 3  # longer paths keep their first two legs, then "make your way to ..."
_NAV_ACTIONS = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown")
_ALFRED_ACTIONS = frozenset(
    _NAV_ACTIONS + ma.INTERACTIONS + ("Stop", "ToggleObject", "NoOp")
)


def _template_table() -> dict[str, bool]:
    """Every template id and whether it is held out, in a stable order."""
    out: dict[str, bool] = {}
    for name, ts in GOAL_TEMPLATES.items():
        for i, t in enumerate(ts):
            out[f"goal.{name}.{i}"] = t.held_out
    for kind, ts in STEP_TEMPLATES.items():
        for i, t in enumerate(ts):
            out[f"{kind}.{i}"] = t.held_out
    for i, r in enumerate(NAV_WALK):
        out[f"nav.walk.{i}"] = r.held_out
    for group, ts in (("brief", NAV_BRIEF), ("turn", NAV_TURN), ("here", NAV_HERE)):
        for i, (_, held) in enumerate(ts):
            out[f"nav.{group}.{i}"] = held
    return out


_TEMPLATES = _template_table()


def template_ids(split: str) -> list[str]:
    """Template ids of a split ("train", "held_out" or "all"), in a stable order."""
    _check_split(split)
    return [t for t, held in _TEMPLATES.items() if split == "all" or held == (split == "held_out")]


def _check_split(split: str) -> None:
    if split not in SPLITS:
        raise ValueError(f"unknown template split {split!r}; expected one of {SPLITS}")


# --------------------------------------------------------------------------- all words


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
    """Every token (words, and the punctuation tokens of ``vocab.normalize``) that
    ``annotate`` can produce, after normalisation."""
    from lacma_mjx.data.vocab import normalize  # the vocabulary module imports this one

    words: set[str] = set(PUNCT)
    for s in _word_sources():
        words.update(normalize(re.sub(r"\{\w+\}", " ", s)))
    return words


# --------------------------------------------------------------------------- path parsing


def path_legs(actions: Sequence[str]) -> tuple[list[tuple], int]:
    """Compresses a low-level path into moves.

    Returns:
      (ops, pitch): ops is a list of ("turn", q) with q 1 left / -1 right / 2 around,
      ("move", n steps) and ("side", q, n) for a short step sideways (turn, at most 2 steps,
      turn back); pitch is the net camera tilt in steps (positive: down).
    """
    ops: list[list] = []
    pitch = 0
    for a in actions:
        if a not in _ALFRED_ACTIONS:
            raise ValueError(
                f"unknown action {a!r} in a path; expected ALFRED action names "
                f"such as {', '.join(_NAV_ACTIONS)}"
            )
        if a == "MoveAhead":
            if ops and ops[-1][0] == "move":
                ops[-1][1] += 1
            else:
                ops.append(["move", 1])
        elif a in ("RotateLeft", "RotateRight"):
            q = 1 if a == "RotateLeft" else -1
            if ops and ops[-1][0] == "turn":
                ops[-1][1] += q
            else:
                ops.append(["turn", q])
        elif a == "LookDown":
            pitch += 1
        elif a == "LookUp":
            pitch -= 1
    merged: list[list] = []
    for op in ops:  # drop turns that cancel out, then merge the runs they separated
        if op[0] == "turn":
            q = op[1] % 4
            if q == 0:
                continue
            op = ["turn", {1: 1, 2: 2, 3: -1}[q]]
        if merged and merged[-1][0] == op[0] == "move":
            merged[-1][1] += op[1]
        elif merged and merged[-1][0] == op[0] == "turn":
            q = (merged[-1][1] + op[1]) % 4
            if q == 0:
                merged.pop()
            else:
                merged[-1][1] = {1: 1, 2: 2, 3: -1}[q]
        else:
            merged.append(list(op))
    out: list[tuple] = []
    i = 0
    while i < len(merged):
        op = merged[i]
        if (
            op[0] == "turn"
            and op[1] in (1, -1)
            and i + 2 < len(merged)
            and merged[i + 1][0] == "move"
            and merged[i + 1][1] <= 2
            and merged[i + 2] == ["turn", -op[1]]
        ):
            out.append(("side", op[1], merged[i + 1][1]))
            i += 3
            continue
        out.append(tuple(op))
        i += 1
    return out, pitch


# --------------------------------------------------------------------------- the renderer
_HELD = -2  # location of an entity in the agent's hand


@dataclasses.dataclass
class _World:
    """What the text must know of the episode so far: where things are, what is held,
    what was sliced or put into what."""

    location: dict[int, int]
    held: int | None = None
    sliced: set = dataclasses.field(default_factory=set)
    slice_taken: set = dataclasses.field(default_factory=set)
    contents: dict[int, list[int]] = dataclasses.field(default_factory=dict)
    picked: dict[str, int] = dataclasses.field(default_factory=dict)
    origin: dict[int, int] = dataclasses.field(default_factory=dict)


class _Writer:
    """Writes one annotation; ``used`` carries the choices of the earlier annotations of the
    same episode so that this one differs from them where it can."""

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

    # ------------------------------------------------------------- goal
    def goal(self) -> tuple[str, str]:
        t = self.task
        name = GOAL_NAMES[t.task_type]
        obj_e = self.entity(t.objects[0], t.object, "task object") if t.objects else None
        flags = {"sliced"} if t.sliced else set()
        if t.object == "Egg":
            flags.add("egg")
        if t.parent in catalog.INTERIOR_RECEPTACLES:
            flags.add("recep_interior")
        tid, i = self.template("goal", f"goal.{name}", GOAL_TEMPLATES[name], flags)
        self.avoid = frozenset(normalize_words(GOAL_TEMPLATES[name][i].text))
        slots: dict[str, str] = {}
        slots["obj_a"] = self.np(t.object, obj_e, "a", colour=0.15, sliced=t.sliced)
        slots["obj_x"] = self.np(
            t.object, obj_e, self.pick(("det",), ("a", "the")), colour=0.15, sliced=t.sliced
        )
        slots["whole_a"] = self.np(t.object, obj_e, "a")
        if name in STATE_ADJECTIVES:
            adj = self.pick(("adj", name), STATE_ADJECTIVES[name])
            head = self.sliced_noun(t.object) if t.sliced else self.noun(t.object).text
            det = "some" if not t.sliced and self.noun(t.object).plural is None else _article(adj)
            slots["st_obj_a"] = f"{det} {adj} {head}"
        if name == "pick_two":
            slots["objs"] = (
                self.sliced_noun(t.object, plural=True)
                if t.sliced
                else self.noun(t.object, countable=True).plural
            )
        if t.parent:
            pe = self.entity(t.parent_entity, t.parent, "task parent")
            det = "the" if self.count(t.parent) <= 1 else self.pick(("det-parent",), ("a", "the"))
            slots["recep"] = self.np(t.parent, pe, det)
            slots["in"] = self.pick(("prep-to",), PREP_TO[_prep(t.parent)])
            slots["at"] = PREP_AT[_prep(t.parent)]
        if t.toggle:
            le = self.entity(t.toggle_entity, t.toggle, "task toggle")
            slots["lamp"] = self.np(t.toggle, le, self.pick(("det-lamp",), ("a", "the")))
        if t.mrecep:
            me = self.entity(t.mrecep_entity, t.mrecep, "task movable receptacle")
            slots["mrecep_a"] = self.np(t.mrecep, me, "a")
            slots["mrecep"] = self.np(t.mrecep, me, "the")
            slots["cin"] = PREP_AT[_prep(t.mrecep)]
        app = self.entity(t.appliance_entity, None, "task appliance")
        app_cat = (
            app.category
            if app
            else {"pick_clean": "SinkBasin", "pick_heat": "Microwave", "pick_cool": "Fridge"}.get(
                name
            )
        )
        if app_cat:
            slots["app"] = self.np(app_cat, app)
        return tid, _sentence(GOAL_TEMPLATES[name][i].text.format(**slots))

    # ------------------------------------------------------------- navigation
    def dest(self, sg: Subgoal, world: _World) -> str:
        e = self.entity(sg.entity, sg.target, f"GotoLocation({sg.target})")
        if e is None:
            return self.np(sg.target, None)
        if e.index in topo.OBJECT_SLOTS:
            parent = world.location.get(e.index, e.parent)
            p = self.scene.entities.get(parent)
            if p is not None and parent != _HELD and self.chance(0.35):
                return self.np(p.category, p, relation=0.2)  # "the counter" for "the apple"
            if parent == sp.PARENT_WORLD and self.chance(0.5):
                corner = self.floor_phrase(e)
                if corner:
                    return f"{self.np(sg.target, e, colour=0.2)} {corner}"
            return self.np(sg.target, e, colour=0.2, where=0.6, world=world)
        rel = 0.6 if self.count(e.category) > 1 else 0.3
        return self.np(sg.target, e, colour=0.1, relation=rel, world=world)

    def navigation(
        self, k: int, sg: Subgoal, actions: Sequence[str], world: _World
    ) -> tuple[str, str]:
        ops, pitch = path_legs(actions)
        self.avoid = frozenset()
        dest = self.dest(sg, world)
        pdir = ("down" if pitch > 0 else "up") if pitch else None
        say_pitch = pdir is not None and self.chance(0.6)
        if not any(op[0] in ("move", "side") for op in ops):
            turns = [op[1] for op in ops if op[0] == "turn"]
            q = sum(turns) % 4 if turns else 0
            if q == 0:
                tid, i = self.template(k, "nav.here", NAV_HERE, set())
                t = NAV_HERE[i][0]
                look = f"look {pdir}" if say_pitch else "look"
                pitch_text = ""
                if say_pitch and "{pitch}" in t:
                    style = NAV_HERE_PITCH["Face" if t.startswith("Face") else "."]
                    pitch_text = style.format(pdir=pdir)
                return tid, _sentence(t.format(dest=dest, look=look, pitch=pitch_text))
            tid, i = self.template(k, "nav.turn", NAV_TURN, set())
            lr, around = NAV_TURN[i][0]
            text = around if q == 2 else lr.replace("{dir}", NAV_DIRS[0 if q == 1 else 1])
            text = text.format(dest=dest)
            if say_pitch:
                text = text[:-1] + f" and look {pdir}."
            return tid, _sentence(text)
        if self.chance(0.3):
            tid, i = self.template(k, "nav.brief", NAV_BRIEF, set())
            lr, straight, around = NAV_BRIEF[i][0]
            first = ops[0]
            if first[0] == "turn" and first[1] == 2:
                text = around
            elif first[0] in ("turn", "side"):
                text = lr.replace("{dir}", _dir(first[1]))
            else:
                text = straight
            return tid, _sentence(text.format(dest=dest))
        tid, i = self.template(k, "nav.walk", NAV_WALK, set())
        reg = NAV_WALK[i]
        text = self.walk(reg, ops, dest, tid)
        if say_pitch:
            text += self.pick(("pitch", tid), reg.pitch).format(pdir=pdir)
        return tid, _sentence(text + ".")

    def bucket(self, n: int) -> str:
        if n == 1:
            return "step"
        if n == 2:
            return "couple"
        if n * topo.GRID >= _LONG_FRACTION * self.extent and n >= 8:
            return "long"
        return "short" if n <= 4 else "mid"

    def walk(self, reg: _Register, ops: list[tuple], dest: str, tid: str) -> str:
        """The detailed path: legs (a turn and the walk after it, or a step aside) joined
        by the register's connectors, the last one reaching ``dest``."""
        pk = self.pick

        def turn(q):
            return (
                pk((tid, "around"), reg.around)
                if q == 2
                else pk((tid, "turn"), reg.turn).format(dir=_dir(q))
            )

        legs: list[str] = []
        pending: str | None = None  # a turn waiting for the walk that follows it
        last_move = max(i for i, op in enumerate(ops) if op[0] in ("move", "side"))
        final_done = False
        for i, op in enumerate(ops):
            is_last = i == last_move
            tail_turn = is_last and i + 1 < len(ops)  # a turn after the last move faces dest
            if op[0] == "turn":
                if i > last_move:
                    q = op[1]
                    fin = (
                        pk((tid, "final_around"), reg.final_around)
                        if q == 2
                        else pk((tid, "final_turn"), reg.final_turn).replace("{dir}", _dir(q))
                    )
                    legs.append(fin.format(dest=dest))
                    final_done = True
                    break
                if pending is not None:
                    legs.append(pending)
                pending = turn(op[1])
                continue
            if op[0] == "side":
                if pending is not None:
                    legs.append(pending)
                    pending = None
                q, n = op[1], op[2]
                if is_last and not tail_turn:
                    legs.append(
                        pk((tid, "final_side"), reg.final_side).format(dir=_dir(q), dest=dest)
                    )
                    final_done = True
                else:
                    legs.append(
                        pk((tid, "side", n), reg.side if n == 1 else reg.side2).format(dir=_dir(q))
                    )
                continue
            b = self.bucket(op[1])
            if is_last and not tail_turn:
                phrase = pk((tid, "final", b), reg.final[b]).format(dest=dest)
                final_done = True
            else:
                phrase = pk((tid, "move", b), reg.move[b])
            legs.append(phrase if pending is None else pending + reg.leg_join + phrase)
            pending = None
        if not final_done:  # the path ended on a sideways step followed by turns: name dest
            legs.append(pk((tid, "wander"), reg.wander).format(dest=dest))
        if len(legs) > _MAX_LEGS:
            legs = legs[: _MAX_LEGS - 1] + [pk((tid, "wander"), reg.wander).format(dest=dest)]
        if len(legs) == 1:
            return legs[0]
        return reg.conn.join(legs[:-1]) + reg.last + legs[-1]

    # ------------------------------------------------------------- interactions
    def step(
        self,
        k: int,
        sg: Subgoal,
        actions: Sequence[str],
        world: _World,
        last_dest: sp.EntitySpec | None,
    ) -> tuple[str, str]:
        t = self.task
        kind = sg.kind
        e = self.entity(sg.entity, sg.target, sg.alfred())
        idx = e.index if e is not None else None
        flags: set[str] = set()
        sliced = idx is not None and idx in world.sliced
        det = "the"
        if kind == "PickupObject" and sliced:  # a pickup of a sliced object takes a new slice
            det = "another" if idx in world.slice_taken else "a"
        if sg.target == "Egg":
            flags.add("egg")
        cat = catalog.category(sg.target)
        if cat.kind == catalog.KIND_HINGED:
            flags.add("hinged")
        if cat.kind == catalog.KIND_DRAWER:
            flags.add("drawer")
        if world.held in self.scene.entities and world.held != idx:
            flags.add("holding")
        loc = world.location.get(idx, e.parent) if e is not None else sp.PARENT_WORLD
        if kind == "PickupObject" and world.picked.get(sg.target, 0) and not sliced:
            flags.add("repeat")
        re_ = (
            self.entity(sg.receptacle_entity, sg.receptacle, sg.alfred()) if sg.receptacle else None
        )
        if (
            kind == "PutObject"
            and re_ is not None
            and idx is not None
            and world.origin.get(idx) == re_.index
        ):
            flags.add("back")
        app = self.entity(t.appliance_entity, None, "task appliance")
        if kind in ("CleanObject", "HeatObject", "CoolObject"):
            want = {
                "CleanObject": ("SinkBasin", "BathtubBasin"),
                "HeatObject": ("Microwave",),
                "CoolObject": ("Fridge",),
            }[kind]
            if app is None or app.category not in want:
                app = last_dest if last_dest is not None and last_dest.category in want else None
            app_cat = app.category if app is not None else want[0]
            if app_cat == "Microwave":
                flags.add("microwave")
        if kind in ("PickupObject", "PutObject"):  # ALFRED's expert opens closed receptacles
            if "OpenObject" in actions:
                flags.add("opens")
            if "CloseObject" in actions:
                flags.add("closes")
        tid, i = self.template(k, kind, STEP_TEMPLATES[kind], flags)
        text = STEP_TEMPLATES[kind][i].text
        self.avoid = frozenset(normalize_words(text))
        slots: dict[str, str] = {"it": "it"}
        in_hand = kind in ("PutObject", "CleanObject", "HeatObject", "CoolObject")
        slots["obj"] = self.np(
            sg.target,
            e,
            det,
            colour=0.3,
            where=0.0 if in_hand else 0.5,
            world=world,
            sliced=sliced,
            relation=0.3,
        )
        if "{obj_c}" in text:
            slots["obj_c"] = self.np(sg.target, e, det, colour=0.3, world=world, sliced=sliced)
        if "{loc}" in text or "{from}" in text:
            slots["loc"] = self.loc_np(loc)
            p = self.scene.entities.get(loc)
            slots["from"] = self.pick(("from",), PREP_FROM[_prep(p.category if p else None)])
        if "{noun}" in text:
            slots["noun"] = self.noun(sg.target, countable=True).text
        if re_ is not None or sg.receptacle:
            rc = sg.receptacle
            slots["recep"] = self.np(
                rc, re_, colour=0.1, where=0.4, world=world, relation=0.25, contents=0.0
            )
            slots["in"] = self.pick(("prep-to",), PREP_TO[_prep(rc)])
            slots["at"] = PREP_AT[_prep(rc)]
        if kind in ("CleanObject", "HeatObject", "CoolObject"):
            slots["app"] = self.np(app_cat, app)
        if kind == "ToggleObject":
            off = "ToggleObjectOff" in actions and "ToggleObjectOn" not in actions
            slots["onoff"] = "off" if off else "on"
        if "{held}" in text:
            he = self.scene.entities[world.held]
            slots["held"] = self.np(he.category, he, colour=0.2, sliced=world.held in world.sliced)
        if kind == "SliceObject":
            slots["slice"] = self.pick(
                ("slice-verb",), EGG_VERBS if "egg" in flags else SLICE_VERBS
            )
            tool = self.scene.entities.get(world.held) if world.held is not None else None
            tool_cat = tool.category if tool else "Knife"
            slots["tool"] = self.np(tool_cat, tool)
        text = text.format(**slots)
        _, pitch = path_legs(_before_interaction(actions))
        if pitch and self.chance(0.4):
            prefix = self.pick(("pitch-prefix",), PITCH_PREFIX)
            text = prefix.format(pdir="down" if pitch > 0 else "up") + text[0].lower() + text[1:]
        return tid, _sentence(text)


def normalize_words(template: str) -> list[str]:
    """The literal words of a template (slots removed), lower case."""
    return re.findall(r"[a-z]+", re.sub(r"\{\w+\}", " ", template.lower()))


def _before_interaction(actions: Sequence[str]) -> list[str]:
    out = []
    for a in actions:
        if a not in _NAV_ACTIONS:
            break
        out.append(a)
    return out


def _overlap(a: sp.EntitySpec, b: sp.EntitySpec) -> bool:
    ax0, ay0, ax1, ay1 = sp.footprint(a)
    bx0, by0, bx1, by1 = sp.footprint(b)
    return ax0 < bx1 and bx0 < ax1 and ay0 < by1 and by0 < ay1


def _dir(q: int) -> str:
    return NAV_DIRS[0] if q == 1 else NAV_DIRS[1]


def _sentence(text: str) -> str:
    """Single spaces, a capital letter at the start of every sentence, a final period."""
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"\s+([,.])", r"\1", text)
    if not text.endswith("."):
        text += "."
    return re.sub(r"(^|[.] )([a-z])", lambda m: m.group(1) + m.group(2).upper(), text)


def _advance(world: _World, sg: Subgoal) -> None:
    """Updates the episode state after sub-goal ``sg``."""
    e = sg.entity
    if e == NO_ENTITY:
        if sg.kind in ("PickupObject", "PutObject"):
            world.held = None
        return
    if sg.kind == "PickupObject":
        if e in world.sliced:
            world.slice_taken.add(e)
        else:
            for c in world.contents.values():
                if e in c:
                    c.remove(e)
            world.location[e] = _HELD
        world.picked[sg.target] = world.picked.get(sg.target, 0) + 1
        world.held = e
    elif sg.kind == "PutObject":
        if e not in world.sliced:
            world.location[e] = sg.receptacle_entity
        if sg.receptacle_entity in topo.OBJECT_SLOTS:
            world.contents.setdefault(sg.receptacle_entity, []).append(e)
        world.held = None
    elif sg.kind == "SliceObject":
        world.sliced.add(e)


def _episode_seed(
    seed: int, scene: sp.SceneSpec, task: TaskSpec, plan: Sequence[Subgoal], j: int
) -> int:
    """Mixes the seed with the episode, so that episodes sharing a seed do not all start with
    the same template choices (sha256: stable across processes, unlike ``hash``)."""
    key = "|".join(
        [str(int(seed)), scene.name, task.task_type, str(j)]
        + [f"{p.alfred()}#{p.entity}" for p in plan]
    )
    return int.from_bytes(hashlib.sha256(key.encode()).digest()[:8], "little")


def annotate(
    scene: sp.SceneSpec,
    task: TaskSpec,
    plan: Sequence[Subgoal],
    nav_actions: Sequence[Sequence[str]],
    seed: int,
    n: int = 3,
    template_split: str = "train",
) -> list[Annotation]:
    """Writes ``n`` annotations (goal + one instruction per sub-goal) of an expert episode.

    Args:
      scene: the scene the episode runs in (names, colours, positions of its entities).
      task: the task (its type, targets and the entities the expert uses).
      plan: the expert's sub-goals.
      nav_actions: per sub-goal, the low-level ALFRED action names the expert executed
        (a GotoLocation's path; an interaction's actions), from which navigation text is read.
      seed: the same seed gives the same text.
      n: annotations to write; they use different templates and synonyms where the grammar
        has enough of them (as ALFRED's three workers per episode did).
      template_split: "train", "held_out" or "all": which templates may be used.

    Returns:
      ``n`` annotations.
    """
    _check_split(template_split)
    if len(plan) != len(nav_actions):
        raise ValueError(
            f"plan has {len(plan)} sub-goals but nav_actions has "
            f"{len(nav_actions)} entries; one action list per sub-goal is needed"
        )
    if not plan:
        raise ValueError("empty plan: nothing to annotate")
    if n < 1:
        raise ValueError(f"n must be at least 1, got {n}")
    if task.scene and scene.name and task.scene != scene.name:
        raise ValueError(f"task is for scene {task.scene!r} but scene {scene.name!r} was given")
    for k, sg in enumerate(plan):
        if sg.kind not in SUBGOAL_KINDS:  # pragma: no cover - Subgoal checks this itself
            raise ValueError(f"sub-goal {k}: unknown kind {sg.kind!r}")
        if isinstance(nav_actions[k], str):
            raise TypeError(f"nav_actions[{k}] is a string; expected a list of action names")
    used: dict = {}
    out = []
    for j in range(n):
        rng = random.Random(_episode_seed(seed, scene, task, plan, j))
        w = _Writer(scene, task, rng, template_split, used)
        world = _World(
            location={i: e.parent for i, e in scene.entities.items() if i in topo.OBJECT_SLOTS}
        )
        world.origin = dict(world.location)
        gid, goal = w.goal()
        ids, texts = [gid], []
        last_dest = None
        for k, (sg, acts) in enumerate(zip(plan, nav_actions)):
            if sg.kind == "GotoLocation":
                tid, text = w.navigation(k, sg, acts, world)
                last_dest = w.entity(sg.entity, sg.target, sg.alfred())
            else:
                tid, text = w.step(k, sg, acts, world, last_dest)
                _advance(world, sg)
            ids.append(tid)
            texts.append(text)
        held = any(_TEMPLATES[t] for t in ids)
        out.append(Annotation(goal, tuple(texts), tuple(ids), held))
    return out
