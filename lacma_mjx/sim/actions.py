"""ALFRED's 13 low-level actions and the reasons an action can fail."""

from __future__ import annotations

import enum

import numpy as np


class Action(enum.IntEnum):
    """Low-level action ids, in ALFRED's order (E.T.'s vocabulary)."""

    MOVE_AHEAD = 0
    ROTATE_LEFT = 1
    ROTATE_RIGHT = 2
    LOOK_UP = 3
    LOOK_DOWN = 4
    PICKUP = 5
    PUT = 6
    OPEN = 7
    CLOSE = 8
    TOGGLE_ON = 9
    TOGGLE_OFF = 10
    SLICE = 11
    STOP = 12


ACTION_NAMES: tuple[str, ...] = (
    "MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown", "PickupObject",
    "PutObject", "OpenObject", "CloseObject", "ToggleObjectOn", "ToggleObjectOff",
    "SliceObject", "Stop",
)
NUM_ACTIONS = len(ACTION_NAMES)
INTERACTIONS = frozenset(range(Action.PICKUP, Action.SLICE + 1))
NAVIGATION = frozenset({Action.MOVE_AHEAD, Action.ROTATE_LEFT, Action.ROTATE_RIGHT,
                        Action.LOOK_UP, Action.LOOK_DOWN})


class Failure(enum.IntEnum):
    """Why the last action failed (0: it succeeded)."""

    NONE = 0
    BLOCKED = 1  # MoveAhead stopped by furniture or a wall
    NOT_VISIBLE = 2  # no instance of the target class in view
    OUT_OF_REACH = 3  # visible, but farther than the interaction distance
    HANDS_FULL = 4
    HANDS_EMPTY = 5
    NOT_PICKUPABLE = 6
    NOT_RECEPTACLE = 7
    RECEPTACLE_CLOSED = 8
    RECEPTACLE_FULL = 9
    DOES_NOT_FIT = 10
    NOT_OPENABLE = 11
    ALREADY_OPEN = 12
    ALREADY_CLOSED = 13
    NOT_TOGGLEABLE = 14
    ALREADY_ON = 15
    ALREADY_OFF = 16
    NOT_SLICEABLE = 17
    ALREADY_SLICED = 18
    NO_KNIFE_IN_HAND = 19
    PITCH_LIMIT = 20
    INVALID_ACTION = 21  # action id out of range
    INVALID_TARGET = 22  # target class id out of range or background
    EPISODE_OVER = 23  # the episode already ended (Stop, step or failure limit)


FAILURE_NAMES: tuple[str, ...] = tuple(f.name.lower() for f in Failure)


def action_id(name: str) -> int:
    """Id of an action given its ALFRED name (``"PickupObject"``)."""
    try:
        return ACTION_NAMES.index(name)
    except ValueError:
        raise ValueError(f"unknown action {name!r}; expected one of {ACTION_NAMES}") from None


def check_action(action, num_classes: int) -> None:
    """Raises ValueError naming the bad value if a concrete (action, target class) is invalid.

    Inside jit an invalid action is a failed no-op (``Failure.INVALID_ACTION``); from Python,
    where the values are known, a clear error is more useful.
    """
    a = np.asarray(action)
    if a.shape[-1:] != (2,):
        raise ValueError(f"an action is an int pair (action id, target class id); got shape {a.shape}")
    if not np.issubdtype(a.dtype, np.integer):
        raise ValueError(f"action must be integers (action id, target class id); got {a.dtype}")
    ids, cls = a[..., 0], a[..., 1]
    bad = (ids < 0) | (ids >= NUM_ACTIONS)
    if np.any(bad):
        raise ValueError(f"action id {int(ids[bad].flat[0])} out of range 0..{NUM_ACTIONS - 1} "
                         f"({ACTION_NAMES[0]}..{ACTION_NAMES[-1]})")
    bad = (cls < 0) | (cls >= num_classes)
    if np.any(bad):
        raise ValueError(f"target class id {int(cls[bad].flat[0])} out of range 0..{num_classes - 1}")
