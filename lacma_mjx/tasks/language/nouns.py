"""Object names: ALFRED-like synonyms per catalog category (by room), their plurals and
articles, and what a slice of a sliceable object (or a cracked egg) is called."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping

from lacma_mjx.scenes import catalog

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
