"""Task specifications and sub-goal plans in ALFRED's vocabulary (plain Python).

A ``TaskSpec`` is what ALFRED calls the PDDL parameters (object, parent receptacle, toggle
target, movable receptacle, sliced) plus the scene entities the expert plans with (the
instances the sampler chose). Goal conditions are counted over *classes*, as ALFRED counts
them, so an agent may use any apple for "put an apple in the fridge".

A plan is a list of ``Subgoal``: ALFRED's high-level actions (GotoLocation, PickupObject,
PutObject, OpenObject, CloseObject, ToggleObject, SliceObject, CleanObject, HeatObject,
CoolObject). ``Subgoal.alfred()`` gives ALFRED's string form, e.g. ``PutObject(apple,fridge)``.
"""

from __future__ import annotations

import dataclasses

from lacma_mjx.scenes import catalog

SUBGOAL_KINDS: tuple[str, ...] = (
    "GotoLocation",
    "PickupObject",
    "PutObject",
    "OpenObject",
    "CloseObject",
    "ToggleObject",
    "SliceObject",
    "CleanObject",
    "HeatObject",
    "CoolObject",
)

NO_ENTITY = -1


class InfeasibleTask(ValueError):
    """A task that cannot be posed in a scene; the message says why."""


@dataclasses.dataclass(frozen=True)
class TaskSpec:
    """One ALFRED task in one scene.

    Attributes:
      task_type: one of ``catalog.TASK_TYPES``.
      scene: scene name (file stem, e.g. ``kitchen_003``).
      object: ALFRED ``object_target`` (category name).
      parent: ``parent_target`` receptacle category (None for look_at_obj_in_light).
      toggle: ``toggle_target`` (DeskLamp / FloorLamp) for look_at_obj_in_light, else None.
      mrecep: ``mrecep_target`` (movable receptacle) for pick_and_place_with_movable_recep.
      sliced: ``object_sliced``: the object must be sliced first (with a knife).
      objects: entities of the object(s) the expert picks (two for pick_two_obj_and_place).
      parent_entity / toggle_entity / mrecep_entity: the instances the expert uses.
      appliance_entity: the SinkBasin / Microwave / Fridge of clean / heat / cool tasks.
      knife_entity: the knife (or butter knife) for sliced tasks.
      knife_drop_entity: where the expert puts the knife down after slicing.
    """

    task_type: str
    scene: str
    object: str
    parent: str | None = None
    toggle: str | None = None
    mrecep: str | None = None
    sliced: bool = False
    objects: tuple[int, ...] = ()
    parent_entity: int = NO_ENTITY
    toggle_entity: int = NO_ENTITY
    mrecep_entity: int = NO_ENTITY
    appliance_entity: int = NO_ENTITY
    knife_entity: int = NO_ENTITY
    knife_drop_entity: int = NO_ENTITY

    def __post_init__(self):
        if self.task_type not in catalog.TASK_TYPES:
            raise InfeasibleTask(f"unknown task type {self.task_type!r}; known: "
                                 f"{', '.join(catalog.TASK_TYPES)}")
        for field in ("object", "parent", "toggle", "mrecep"):
            name = getattr(self, field)
            if name is not None:
                try:
                    catalog.category(name)
                except KeyError as err:
                    raise InfeasibleTask(f"task {field}: {err.args[0]}") from None

    @property
    def pddl_params(self) -> dict:
        """ALFRED's ``pddl_params`` dict (empty strings for unused targets)."""
        return {"object_target": self.object, "parent_target": self.parent or "",
                "toggle_target": self.toggle or "", "mrecep_target": self.mrecep or "",
                "object_sliced": self.sliced}

    def to_json(self) -> dict:
        d = dataclasses.asdict(self)
        d["objects"] = list(self.objects)
        return d

    @classmethod
    def from_json(cls, d: dict) -> TaskSpec:
        d = dict(d)
        d["objects"] = tuple(d.get("objects", ()))
        return cls(**d)


@dataclasses.dataclass(frozen=True)
class Subgoal:
    """One ALFRED high-level action.

    Attributes:
      kind: one of ``SUBGOAL_KINDS``.
      target: category acted on; for GotoLocation the category of the place walked to (the
        receptacle holding the next object, or the object/appliance itself).
      receptacle: PutObject's receptacle category (None otherwise).
      entity: the scene entity of ``target`` the expert chose (-1: none).
      receptacle_entity: the entity of ``receptacle`` (PutObject), else -1.
    """

    kind: str
    target: str
    receptacle: str | None = None
    entity: int = NO_ENTITY
    receptacle_entity: int = NO_ENTITY

    def __post_init__(self):
        if self.kind not in SUBGOAL_KINDS:
            raise ValueError(f"unknown sub-goal kind {self.kind!r}; known: {', '.join(SUBGOAL_KINDS)}")
        if (self.kind == "PutObject") != (self.receptacle is not None):
            raise ValueError(f"{self.kind} takes a receptacle only for PutObject, got "
                             f"{self.receptacle!r}")

    def alfred(self) -> str:
        """ALFRED's string form, e.g. ``PutObject(apple,countertop)``."""
        args = [self.target.lower()] + ([self.receptacle.lower()] if self.receptacle else [])
        return f"{self.kind}({','.join(args)})"

    def to_json(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def from_json(cls, d: dict) -> Subgoal:
        return cls(**d)
