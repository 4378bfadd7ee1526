"""Tests of the instruction grammar on hand-built plans in real generated scenes."""

from __future__ import annotations

import functools
import pathlib
import random

import pytest

from lacma_mjx.data.vocab import normalize
from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.loader import load_scene
from lacma_mjx.tasks import language as lang
from lacma_mjx.tasks.spec import SUBGOAL_KINDS, Subgoal, TaskSpec

ROOT = pathlib.Path(__file__).resolve().parents[1]
MOVE, LEFT, RIGHT, UP, DOWN = "MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown"


@functools.cache
def scene(name: str):
    return load_scene(ROOT / "scenes_xml" / f"{name}.xml").spec


def ents(s, cat: str) -> list[int]:
    return [i for i, e in sorted(s.entities.items()) if e.category == cat]


def goto(s, e: int) -> Subgoal:
    return Subgoal("GotoLocation", s.entities[e].category, entity=e)


def sg(kind: str, s, e: int, recep: int | None = None) -> Subgoal:
    if recep is None:
        return Subgoal(kind, s.entities[e].category, entity=e)
    return Subgoal(
        kind, s.entities[e].category, s.entities[recep].category, entity=e, receptacle_entity=recep
    )


def kitchen_heat():
    """Heat an apple (or another heatable object): the plan of the brief, with hand-made paths,
    in the first kitchen that has one on a piece of furniture, a microwave and a counter."""
    for i in range(50):
        s = scene(f"kitchen_{i:03d}")
        foods = [
            e
            for c in ("Apple", "Potato", "Tomato", "Egg")
            for e in ents(s, c)
            if s.entities[e].parent in topo.RECEPTACLE_SLOTS
        ]
        if foods and ents(s, "Microwave") and ents(s, "CounterTop"):
            break
    else:  # pragma: no cover - the generator puts these in kitchens
        pytest.skip("no kitchen with a heatable object, a microwave and a counter")
    obj, mw, counter = foods[0], ents(s, "Microwave")[0], ents(s, "CounterTop")[0]
    parent = s.entities[obj].parent
    task = TaskSpec(
        "pick_heat_then_place_in_recep",
        s.name,
        s.entities[obj].category,
        "CounterTop",
        objects=(obj,),
        parent_entity=counter,
        appliance_entity=mw,
    )
    plan = [
        goto(s, parent),
        sg("PickupObject", s, obj),
        goto(s, mw),
        sg("HeatObject", s, obj),
        goto(s, counter),
        sg("PutObject", s, obj, counter),
    ]
    nav = [
        [LEFT, LEFT] + [MOVE] * 6 + [RIGHT] + [MOVE] * 2,
        ["PickupObject"],
        [RIGHT] + [MOVE] * 5,
        [
            "OpenObject",
            "PutObject",
            "CloseObject",
            "ToggleObjectOn",
            "ToggleObjectOff",
            "OpenObject",
            "PickupObject",
            "CloseObject",
        ],
        [LEFT, MOVE, RIGHT],
        ["PutObject"],
    ]
    return s, task, plan, nav


def toy_kitchen() -> sp.SceneSpec:
    """A hand-made 5 x 5 m kitchen: against the east wall (facing west), from south to north,
    a sink, a counter with a microwave on it and a fridge; a table in the middle; an apple on
    the counter."""

    def ent(i, cat, pos, size, yaw=90.0, rgb=(0.8, 0.8, 0.8), parent=-1):
        return sp.EntitySpec(i, cat, pos, yaw, size, rgb, parent)

    es = [
        ent(0, "SinkBasin", (4.69, 0.9, 0.0), (0.9, 0.62, 0.92)),
        ent(1, "CounterTop", (4.69, 2.5, 0.0), (2.0, 0.62, 0.92)),
        ent(2, "DiningTable", (2.5, 2.5, 0.0), (1.4, 0.9, 0.76), yaw=0.0),
        ent(10, "Fridge", (4.64, 4.2, 0.0), (0.8, 0.72, 1.8)),
        ent(11, "Microwave", (4.72, 2.9, 0.92), (0.55, 0.4, 0.32)),
        ent(15, "Apple", (4.69, 2.2, 0.96), (0.08, 0.08, 0.08), rgb=(1.0, 0.0, 0.0), parent=1),
    ]
    return sp.SceneSpec("toy_kitchen", "kitchen", 0, 5.0, 5.0, {e.index: e for e in es})


def random_path(rng: random.Random) -> list[str]:
    path = []
    for _ in range(rng.randrange(0, 5)):
        path += [rng.choice([LEFT, RIGHT])] * rng.choice([1, 1, 2])
        path += [MOVE] * rng.choice([0, 1, 2, 3, 5, 9, 16])
    if rng.random() < 0.4:
        path += [rng.choice([UP, DOWN])] * rng.randrange(1, 3)
    return path


def build(s, task_type: str, rng: random.Random, sliced: bool = False):
    """A plausible ALFRED-style (task, plan, nav_actions) in scene ``s``, or None."""
    objs = [i for i in topo.OBJECT_SLOTS if i in s.entities]
    recs = [i for i in topo.RECEPTACLE_SLOTS if i in s.entities]

    def cat(i):
        return s.entities[i].cat

    def pick(pred, pool):
        c = [i for i in pool if pred(cat(i))]
        return rng.choice(c) if c else None

    need = {
        "pick_clean_then_place_in_recep": "cleanable",
        "pick_heat_then_place_in_recep": "heatable",
        "pick_cool_then_place_in_recep": "coolable",
    }.get(task_type, "pickupable")
    obj = pick(
        lambda c: (
            getattr(c, need)
            and c.pickupable
            and (c.sliceable or not sliced)
            and c.name not in catalog.MOVABLE_RECEPTACLES | catalog.SLICING_TOOLS
        ),
        objs,
    )
    if obj is None:
        return None
    parent = pick(lambda c: c.receptacle and c.name != s.entities[obj].category, recs)
    plan, nav = [], []

    def add(*pairs):
        for p, a in pairs:
            plan.append(p)
            nav.append(a)

    def fetch(o):
        loc = s.entities[o].parent
        acts = ["PickupObject"]
        if loc >= 0 and cat(loc).openable:  # the planner opens and closes around the pickup
            acts = ["OpenObject", "PickupObject", "CloseObject"]
        add(
            (goto(s, loc if loc >= 0 else o), random_path(rng)),
            (sg("PickupObject", s, o), [DOWN] + acts if rng.random() < 0.3 else acts),
        )

    def put(o, r):
        add((goto(s, r), random_path(rng)))
        if cat(r).openable and rng.random() < 0.5:  # as the planner does it
            add((sg("PutObject", s, o, r), ["OpenObject", "PutObject", "CloseObject"]))
            return
        if cat(r).openable:  # or as separate sub-goals
            add((sg("OpenObject", s, r), ["OpenObject"]))
        add((sg("PutObject", s, o, r), ["PutObject"]))
        if cat(r).openable:
            add((sg("CloseObject", s, r), ["CloseObject"]))

    kw: dict = {}
    if sliced:
        knife = pick(lambda c: c.name in catalog.SLICING_TOOLS, objs)
        if knife is None:
            return None
        fetch(knife)
        add(
            (goto(s, s.entities[obj].parent), random_path(rng)),
            (sg("SliceObject", s, obj), ["SliceObject"]),
        )
        drop = pick(lambda c: c.name == "CounterTop", recs) or parent
        put(knife, drop)
        kw.update(knife_entity=knife, knife_drop_entity=drop, sliced=True)
    second = None
    if task_type == "pick_two_obj_and_place":
        same = [i for i in objs if s.entities[i].category == s.entities[obj].category and i != obj]
        if not same and not sliced:
            return None
        second = obj if sliced else same[0]  # two slices of one sliced object
    fetch(obj)
    mrecep = None
    if task_type == "look_at_obj_in_light":
        lamp = pick(lambda c: c.name in ("DeskLamp", "FloorLamp"), objs)
        if lamp is None:
            return None
        add((goto(s, lamp), random_path(rng)), (sg("ToggleObject", s, lamp), ["ToggleObjectOn"]))
        return (
            TaskSpec(
                task_type,
                s.name,
                s.entities[obj].category,
                toggle=s.entities[lamp].category,
                objects=(obj,),
                toggle_entity=lamp,
                **kw,
            ),
            plan,
            nav,
        )
    if parent is None:
        return None
    app = {
        "pick_clean_then_place_in_recep": "SinkBasin",
        "pick_heat_then_place_in_recep": "Microwave",
        "pick_cool_then_place_in_recep": "Fridge",
    }.get(task_type)
    if app:
        a = pick(lambda c: c.name == app, recs)
        if a is None:
            return None
        kind = {"SinkBasin": "CleanObject", "Microwave": "HeatObject", "Fridge": "CoolObject"}[app]
        add((goto(s, a), random_path(rng)), (sg(kind, s, obj), ["PutObject", "PickupObject"]))
        kw["appliance_entity"] = a
    if task_type == "pick_and_place_with_movable_recep":
        mrecep = pick(lambda c: c.name in catalog.MOVABLE_RECEPTACLES, objs)
        if mrecep is None:
            return None
        add(
            (goto(s, mrecep), random_path(rng)),
            (sg("PutObject", s, obj, mrecep), ["PutObject"]),
            (sg("PickupObject", s, mrecep), ["PickupObject"]),
        )
        put(mrecep, parent)
        kw.update(mrecep=s.entities[mrecep].category, mrecep_entity=mrecep)
    else:
        put(obj, parent)
    objects = (obj,)
    if second is not None:
        fetch(second)
        put(second, parent)
        objects = (obj, second)
    return (
        TaskSpec(
            task_type,
            s.name,
            s.entities[obj].category,
            s.entities[parent].category,
            objects=objects,
            parent_entity=parent,
            **kw,
        ),
        plan,
        nav,
    )


SCENE_NAMES = [f"{room}_{i:03d}" for room in catalog.ROOM_TYPES for i in range(4)]


def episodes(limit_per_type: int = 3):
    """(name, scene, task, plan, nav) for every task type (sliced too) on several scenes."""
    rng = random.Random(0)
    out = []
    for task_type in catalog.TASK_TYPES:
        for sliced in (False, True):
            found = 0
            for name in SCENE_NAMES:
                s = scene(name)
                if s.room_type not in catalog.TASK_ROOMS[task_type]:
                    continue
                built = build(s, task_type, rng, sliced)
                if built is not None:
                    out.append((f"{task_type}/{name}/{sliced}", s) + built)
                    found += 1
                if found >= limit_per_type:
                    break
    return out


EPISODES = episodes()


def test_episode_builder_covers_every_task_type():
    types = {(t.task_type, t.sliced) for _, _, t, _, _ in EPISODES}
    assert {t for t, _ in types} == set(catalog.TASK_TYPES)
    assert ("pick_heat_then_place_in_recep", True) in types


# ----------------------------------------------------------------------------- basics


def test_heat_task_one_instruction_per_subgoal_and_format():
    s, task, plan, nav = kitchen_heat()
    anns = lang.annotate(s, task, plan, nav, seed=0, n=3)
    assert len(anns) == 3
    for a in anns:
        assert len(a.instructions) == len(plan)
        assert len(a.template_ids) == len(plan) + 1
        assert a.template_ids[0].startswith("goal.pick_heat.")
        for text in (a.goal,) + a.instructions:
            assert text[0].isupper() and text.endswith("."), text
            assert "  " not in text and "{" not in text, text
        assert lang.synonyms(task.object)[0] in a.instructions[1].lower()
        assert "microwave" in a.instructions[3].lower()


@pytest.mark.parametrize("seed", range(12))
def test_navigation_follows_the_path(seed):
    s, task, plan, nav = kitchen_heat()
    for split in ("train", "held_out"):
        for a in lang.annotate(s, task, plan, nav, seed=seed, n=3, template_split=split):
            first = a.instructions[0].lower()  # starts with RotateLeft, RotateLeft
            assert any(w in first for w in ("around", "other way", "opposite", "behind")), first
            second = a.instructions[2].lower()  # RotateRight, MoveAhead x5 to the microwave
            assert "right" in second and "left" not in second, second
            if "your right" not in second:  # "go to the microwave on your right"
                assert second.index("right") < second.index("microwave"), second
            third = a.instructions[4].lower()  # a step to the left
            assert "left" in third and "counter" in third, third


def test_path_legs_compresses_runs_and_side_steps():
    ops, pitch = lang.path_legs([LEFT, LEFT] + [MOVE] * 6 + [RIGHT] + [MOVE] * 2 + [DOWN])
    assert ops == [("turn", 2), ("move", 6), ("turn", -1), ("move", 2)] and pitch == 1
    assert lang.path_legs([LEFT, MOVE, RIGHT])[0] == [("side", 1, 1)]
    assert lang.path_legs([RIGHT, MOVE, MOVE, LEFT, MOVE])[0] == [("side", -1, 2), ("move", 1)]
    assert lang.path_legs([LEFT, RIGHT, MOVE, MOVE])[0] == [("move", 2)]  # cancelled turns
    assert lang.path_legs([LEFT, LEFT, LEFT])[0] == [("turn", -1)]
    assert lang.path_legs([UP, UP, DOWN]) == ([], -1)
    with pytest.raises(ValueError, match="Teleport"):
        lang.path_legs(["Teleport"])


def nav_only(path, seed=0, split="train", n=1):
    s, task, plan, nav = kitchen_heat()
    return [
        a.instructions[2]
        for a in lang.annotate(
            s, task, plan, nav[:2] + [path] + nav[3:], seed=seed, n=n, template_split=split
        )
    ]


def test_navigation_lengths_and_special_paths():
    texts = [t.lower() for seed in range(30) for t in nav_only([], seed)]
    assert all("microwave" in t for t in texts)
    assert any("in front of you" in t for t in texts)
    # a long straight run in a 6.5 m kitchen is "across the room"; one step is "a step"
    long_ = [t.lower() for seed in range(30) for t in nav_only([MOVE] * 16, seed)]
    assert any("across" in t or "length of the room" in t for t in long_)
    short = [t.lower() for seed in range(30) for t in nav_only([MOVE], seed)]
    assert all("across" not in t for t in short)
    assert any("step" in t for t in short)
    down = [t.lower() for seed in range(30) for t in nav_only([DOWN, DOWN], seed)]
    assert any("look down" in t for t in down) and all("look up" not in t for t in down)
    turn = [t.lower() for seed in range(20) for t in nav_only([RIGHT], seed)]
    assert all("right" in t and "left" not in t for t in turn), turn


def test_long_paths_are_summarised():
    path = ([LEFT] + [MOVE] * 3 + [RIGHT] + [MOVE] * 2) * 4 + [LEFT]
    for seed in range(10):
        t = nav_only(path, seed)[0]
        assert "microwave" in t.lower() and len(t.split()) < 45, t


def test_relations_in_a_hand_made_kitchen():
    s = toy_kitchen()
    task = TaskSpec(
        "pick_and_place_simple", s.name, "Apple", "DiningTable", objects=(15,), parent_entity=2
    )
    w = lang._Writer(s, task, random.Random(0), "train", {})
    sinks, fridges = set(lang.synonyms("SinkBasin", "kitchen")), set(lang.synonyms("Fridge"))
    mws = set(lang.synonyms("Microwave"))

    def rels(i):
        out = {w.relation(s.entities[i]) for _ in range(300)}
        return {tuple(r.rsplit(" the ", 1)) for r in out if r}

    counter = rels(1)  # facing the counter: the fridge is on the left, the sink on the right
    assert {rel for rel, ref in counter if ref in sinks} <= {"to the left of", "left of"}
    assert {rel for rel, ref in counter if ref in fridges} <= {"to the right of", "right of"}
    assert {rel for rel, ref in counter if ref in mws} <= {"under", "below"}
    refs = {ref for _, ref in counter}
    assert refs & sinks and refs & mws
    counters = set(lang.synonyms("CounterTop", "kitchen"))
    mw = rels(11)  # the microwave stands on the counter, south of (right of) the fridge
    assert {rel for rel, ref in mw if ref in counters} == {"on", "on top of"}
    assert {rel for rel, ref in mw if ref in fridges} <= {"to the right of", "right of"}
    assert rels(2) == set()  # nothing within a metre of the table
    # and the text uses them
    plan = [goto(s, 1), sg("PickupObject", s, 15), goto(s, 2), sg("PutObject", s, 15, 2)]
    nav = [[RIGHT, MOVE], ["PickupObject"], [LEFT, LEFT, MOVE, MOVE], ["PutObject"]]
    text = " ".join(
        t
        for seed in range(30)
        for a in lang.annotate(s, task, plan, nav, seed)
        for t in a.instructions
    ).lower()
    assert any(f"apple on the {c}" in text for c in lang.synonyms("CounterTop", "kitchen"))
    assert "red apple" in text and "left of the" in text


# ----------------------------------------------------------------------------- templates


def test_splits_are_disjoint_and_cover_every_kind_and_task_type():
    train, held, every = (set(lang.template_ids(x)) for x in ("train", "held_out", "all"))
    assert train and held and not train & held and train | held == every
    assert len(every) == len(lang.template_ids("all"))
    assert 0.18 <= len(held) / len(every) <= 0.32
    for kind in SUBGOAL_KINDS:
        prefix = "nav." if kind == "GotoLocation" else f"{kind}."
        assert any(t.startswith(prefix) for t in train), kind
        assert any(t.startswith(prefix) for t in held), kind
    for group in ("walk", "brief", "turn", "here"):
        assert any(t.startswith(f"nav.{group}.") for t in held), group
        assert any(t.startswith(f"nav.{group}.") for t in train), group
    for task_type in catalog.TASK_TYPES:
        prefix = f"goal.{lang.GOAL_NAMES[task_type]}."
        n_kind = sum(t.startswith(prefix) for t in every)
        assert n_kind >= 4
        assert any(t.startswith(prefix) for t in train), task_type
        assert any(t.startswith(prefix) for t in held), task_type
    for kind, ts in lang.STEP_TEMPLATES.items():
        assert len(ts) >= 4, kind
    assert lang.template_ids("all") == lang.template_ids("all")  # stable order


@pytest.mark.parametrize("split", ["train", "held_out"])
def test_split_only_uses_its_templates(split):
    allowed = set(lang.template_ids(split))
    for name, s, task, plan, nav in EPISODES:
        for a in lang.annotate(s, task, plan, nav, seed=3, n=3, template_split=split):
            assert set(a.template_ids) <= allowed, (name, a.template_ids)
            assert a.held_out == (split == "held_out")


def test_all_split_marks_held_out_use():
    s, task, plan, nav = kitchen_heat()
    held = set(lang.template_ids("held_out"))
    for seed in range(5):
        for a in lang.annotate(s, task, plan, nav, seed=seed, template_split="all"):
            assert a.held_out == bool(set(a.template_ids) & held)


def test_deterministic_and_annotations_differ():
    s, task, plan, nav = kitchen_heat()
    a = lang.annotate(s, task, plan, nav, seed=7, n=3)
    assert a == lang.annotate(s, task, plan, nav, seed=7, n=3)
    assert a != lang.annotate(s, task, plan, nav, seed=8, n=3)
    assert len({x.goal for x in a}) == 3
    for k in range(len(plan)):
        assert len({x.instructions[k] for x in a}) >= 2, k
    # the first annotation does not depend on how many are asked for
    assert lang.annotate(s, task, plan, nav, seed=7, n=1)[0] == a[0]
    for name, s, task, plan, nav in EPISODES:
        anns = lang.annotate(s, task, plan, nav, seed=1, n=3)
        assert len({(x.goal, x.instructions) for x in anns}) == 3, name


def test_every_episode_reads_well():
    for name, s, task, plan, nav in EPISODES:
        for split in ("train", "held_out"):
            for a in lang.annotate(s, task, plan, nav, seed=11, n=3, template_split=split):
                assert len(a.instructions) == len(plan)
                for text in (a.goal,) + a.instructions:
                    assert text[0].isupper() and text.endswith("."), (name, text)
                    assert "{" not in text and "  " not in text and " ." not in text, text
                    assert " a a" not in text and " an a " not in text


def test_generated_words_are_in_the_grammar():
    words = lang.all_words()
    assert "fridge" in words and "refrigerator" in words and "," in words and "." in words
    seen = set()
    for name, s, task, plan, nav in EPISODES:
        for seed in range(4):
            for split in ("train", "held_out"):
                for a in lang.annotate(s, task, plan, nav, seed=seed, n=3, template_split=split):
                    for text in (a.goal,) + a.instructions:
                        toks = set(normalize(text))
                        assert toks <= words, (name, text, toks - words)
                        seen |= toks
    assert len(seen) > 0.5 * len(words)


# ----------------------------------------------------------------------------- task phrasing


def goals_of(task_type, sliced=False, seeds=range(6)):
    out = []
    for name, s, task, plan, nav in EPISODES:
        if task.task_type == task_type and task.sliced == sliced:
            out += [(task, a) for seed in seeds for a in lang.annotate(s, task, plan, nav, seed)]
    assert out, task_type
    return out


def test_sliced_goals_and_pickups_name_a_slice():
    for task, a in goals_of("pick_heat_then_place_in_recep", sliced=True):
        text = " ".join((a.goal,) + a.instructions).lower()
        assert any(w in text for w in ("slice", "piece", "cracked", "broken")), text


def test_two_object_and_movable_goals():
    for task, a in goals_of("pick_two_obj_and_place"):
        assert "two" in a.goal.lower()
        assert any("another" in t.lower() for t in a.instructions) or True
    texts = [a for _, a in goals_of("pick_two_obj_and_place", seeds=range(20))]
    assert any(any("another" in t for t in a.instructions) for a in texts)
    for task, a in goals_of("pick_and_place_with_movable_recep"):
        nouns = lang.synonyms(task.mrecep, countable=False)
        assert any(n in a.goal.lower() for n in nouns), a.goal
    # picking up the movable receptacle may mention what it holds
    texts = [a for _, a in goals_of("pick_and_place_with_movable_recep", seeds=range(10))]
    assert any(
        " with " in t or "holding" in t or "containing" in t for a in texts for t in a.instructions
    )


def test_look_at_goal_mentions_the_lamp():
    for task, a in goals_of("look_at_obj_in_light"):
        assert "lamp" in a.goal.lower() or "light" in a.goal.lower()
        assert a.instructions[-1].lower().split()[0] in (
            "turn",
            "switch",
            "flip",
            "click",
            "holding",
            "look",
        )


def test_toggle_off_reads_off():
    s, task, plan, nav = next(
        (s, t, p, n) for _, s, t, p, n in EPISODES if t.task_type == "look_at_obj_in_light"
    )
    nav = list(nav[:-1]) + [["ToggleObjectOff"]]
    for seed in range(5):
        assert " off" in lang.annotate(s, task, plan, nav, seed)[0].instructions[-1]


# ----------------------------------------------------------------------------- words


def test_every_category_has_synonyms():
    for c in catalog.CATEGORIES:
        assert lang.synonyms(c.name), c.name
        for room in c.rooms:
            assert lang.synonyms(c.name, room), (c.name, room)
        if c.pickupable:
            assert lang.synonyms(c.name, countable=True), c.name
    assert set(lang.NOUNS) == set(catalog.CATEGORY_NAMES)
    assert "refrigerator" in lang.synonyms("Fridge")
    assert "kitchen counter" in lang.synonyms("CounterTop", "kitchen")
    assert "kitchen counter" not in lang.synonyms("CounterTop", "bathroom")
    with pytest.raises(KeyError, match="Spaceship"):
        lang.synonyms("Spaceship")


def test_plurals():
    assert lang._plural("knife") == "knives"
    assert lang._plural("glass") == "glasses"
    assert lang._plural("bar of soap") == "bars of soap"
    assert lang._plural("pen") == "pens"
    assert lang._parse_noun("potato|potatoes").plural == "potatoes"
    assert lang._parse_noun("bread*").plural is None


@pytest.mark.parametrize(
    "rgb,name",
    [
        ((1, 0, 0), "red"),
        ((0, 1, 0), "green"),
        ((0, 0, 1), "blue"),
        ((1, 1, 1), "white"),
        ((0, 0, 0), "black"),
        ((1, 1, 0), "yellow"),
        ((0.5, 0.5, 0.5), "grey"),
        ((0.84, 0.12, 0.09), "red"),
        ((0.5, 0.32, 0.18), "brown"),
        ((0.95, 0.5, 0.1), "orange"),
    ],
)
def test_colour_names(rgb, name):
    assert lang.colour_name(rgb) == name


def test_catalog_colours_have_sensible_names():
    names = {c.name: lang.colour_name(c.rgb) for c in catalog.CATEGORIES}
    assert names["Apple"] == "red" and names["Lettuce"] == "green"
    assert names["Plate"] == "white" and names["Pan"] == "black"
    assert all(n in lang.COLOURS for n in names.values())


# ----------------------------------------------------------------------------- errors


def test_bad_input_names_the_problem():
    s, task, plan, nav = kitchen_heat()
    with pytest.raises(ValueError, match="split"):
        lang.annotate(s, task, plan, nav, 0, template_split="test")
    with pytest.raises(ValueError, match="split"):
        lang.template_ids("validation")
    with pytest.raises(ValueError, match="6 sub-goals but nav_actions has 5"):
        lang.annotate(s, task, plan, nav[:-1], 0)
    with pytest.raises(ValueError, match="empty plan"):
        lang.annotate(s, task, [], [], 0)
    with pytest.raises(ValueError, match="n must be"):
        lang.annotate(s, task, plan, nav, 0, n=0)
    with pytest.raises(ValueError, match="Fly"):
        lang.annotate(s, task, plan, [["Fly"]] + nav[1:], 0)
    with pytest.raises(TypeError, match="string"):
        lang.annotate(s, task, plan, ["MoveAhead"] + nav[1:], 0)
    bad = list(plan)
    wrong = "Tomato" if task.object != "Tomato" else "Apple"
    bad[1] = Subgoal("PickupObject", wrong, entity=plan[1].entity)
    with pytest.raises(ValueError, match=f"is a {task.object}, not a {wrong}"):
        lang.annotate(s, task, bad, nav, 0)
    bad[1] = Subgoal("PickupObject", task.object, entity=99)  # no such entity in the scene
    with pytest.raises(ValueError, match="entity 99 is not in scene"):
        lang.annotate(s, task, bad, nav, 0)
    other = TaskSpec(task.task_type, "bedroom_001", "Apple", "CounterTop")
    with pytest.raises(ValueError, match="bedroom_001"):
        lang.annotate(s, other, plan, nav, 0)


def test_unknown_entities_still_read():
    """Sub-goals without a chosen entity (-1) are named by category alone."""
    s, task, plan, nav = kitchen_heat()
    loose = [Subgoal(p.kind, p.target, p.receptacle) for p in plan]
    bare = TaskSpec(task.task_type, s.name, task.object, "CounterTop")
    for a in lang.annotate(s, bare, loose, nav, seed=2):
        assert len(a.instructions) == len(plan)
        assert "microwave" in a.instructions[3].lower()


def test_annotation_json_round_trip():
    s, task, plan, nav = kitchen_heat()
    a = lang.annotate(s, task, plan, nav, seed=0, n=1)[0]
    assert lang.Annotation.from_json(a.to_json()) == a
