"""Template ids (``goal.pick_heat.3``, ``PutObject.2``, ``nav.walk.1``) and the held-out
split: which templates the ``"train"``, ``"held_out"`` and ``"all"`` splits may use."""

from __future__ import annotations

from lacma_mjx.tasks.language.templates import (
    GOAL_TEMPLATES,
    NAV_BRIEF,
    NAV_HERE,
    NAV_TURN,
    NAV_WALK,
    STEP_TEMPLATES,
)

SPLITS = ("train", "held_out", "all")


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
