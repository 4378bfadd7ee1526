"""Where things are: prepositions for being in / on a receptacle, putting a thing into / onto
it and taking it from it, and the phrases relating a piece of furniture to another one
("to the left of", "under", "with {x} in it")."""

from __future__ import annotations

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import spec as sp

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


def _overlap(a: sp.EntitySpec, b: sp.EntitySpec) -> bool:
    ax0, ay0, ax1, ay1 = sp.footprint(a)
    bx0, by0, bx1, by1 = sp.footprint(b)
    return ax0 < bx1 and bx0 < ax1 and ay0 < by1 and by0 < ay1
