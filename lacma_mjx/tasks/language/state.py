"""What the text knows of the episode so far (where things are, what is held, what was
sliced or put into what) and how a sub-goal changes it."""

from __future__ import annotations

import dataclasses

from lacma_mjx.scenes import topology as topo
from lacma_mjx.tasks.spec import NO_ENTITY, Subgoal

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
