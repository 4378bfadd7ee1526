"""Sentence templates and paraphrase tables: the goal templates per task type, the step
templates per interaction sub-goal, the state adjectives of a goal object, and the
navigation registers and summaries that ``navigation`` fills from a path. Each template's
held-out flag is set here (``H``); ``splits`` numbers them into template ids."""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping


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
