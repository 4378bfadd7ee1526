"""Path-derived navigation instructions: a GotoLocation's executed low-level path is
compressed into legs (turns, runs of MoveAhead, a step to the side, the camera tilt) and
written with one of the registers of ``templates`` ("Turn left and walk to the counter to the
left of the fridge."), as a summary of it, a turn only, or "the fridge is right in front of
you"."""

from __future__ import annotations

from collections.abc import Sequence

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.scenes import spec as sp
from lacma_mjx.scenes import topology as topo
from lacma_mjx.tasks.language.phrases import _PhraseWriter, _sentence
from lacma_mjx.tasks.language.state import _HELD, _World
from lacma_mjx.tasks.language.templates import (
    NAV_BRIEF,
    NAV_DIRS,
    NAV_HERE,
    NAV_HERE_PITCH,
    NAV_TURN,
    NAV_WALK,
    _Register,
)
from lacma_mjx.tasks.spec import Subgoal

_LONG_FRACTION = 0.5  # a run of MoveAhead this fraction of the room or more is "across"
_MAX_LEGS = 3  # longer paths keep their first two legs, then "make your way to ..."
_NAV_ACTIONS = ("MoveAhead", "RotateLeft", "RotateRight", "LookUp", "LookDown")
_ALFRED_ACTIONS = frozenset(
    _NAV_ACTIONS + ma.INTERACTIONS + ("Stop", "ToggleObject", "NoOp")
)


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


def _before_interaction(actions: Sequence[str]) -> list[str]:
    out = []
    for a in actions:
        if a not in _NAV_ACTIONS:
            break
        out.append(a)
    return out


def _dir(q: int) -> str:
    return NAV_DIRS[0] if q == 1 else NAV_DIRS[1]


class _NavigationWriter(_PhraseWriter):
    """The writer's navigation instructions: the destination and the path to it."""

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
