"""Annotating an episode: ``annotate`` writes ``Annotation``s (a goal and one instruction
per sub-goal of the expert's plan) with the goal and interaction templates, on top of the
navigation and noun-phrase writers, following the episode's state from sub-goal to
sub-goal."""

from __future__ import annotations

import dataclasses
import hashlib
import random
from collections.abc import Mapping, Sequence

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.tasks.language.navigation import _before_interaction, _NavigationWriter, path_legs
from lacma_mjx.tasks.language.nouns import EGG_VERBS, SLICE_VERBS, _article
from lacma_mjx.tasks.language.phrases import _sentence
from lacma_mjx.tasks.language.relations import PREP_AT, PREP_FROM, PREP_TO, _prep
from lacma_mjx.tasks.language.splits import _TEMPLATES, _check_split
from lacma_mjx.tasks.language.state import _advance, _World
from lacma_mjx.tasks.language.templates import (
    GOAL_NAMES,
    GOAL_TEMPLATES,
    PITCH_PREFIX,
    STATE_ADJECTIVES,
    STEP_TEMPLATES,
)
from lacma_mjx.tasks.language.words import normalize_words
from lacma_mjx.tasks.spec import SUBGOAL_KINDS, Subgoal, TaskSpec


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


class _Writer(_NavigationWriter):
    """Writes one annotation; ``used`` carries the choices of the earlier annotations of the
    same episode so that this one differs from them where it can."""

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
