"""The task pool of on-policy training: every (episode, annotation) of a store split as arrays.

An RL episode starts where a stored demonstration started (scene, ``reset_seed``,
``start_pose``), pursues the same task (``TaskArrays``: what the goal checker counts) and reads
the same language as imitation (one pool entry per training annotation, as
``ImitationDataset(annotations="train")`` makes one sample per annotation). What the reward
needs of the demonstration is kept too:

- the sub-goal sequence (ALFRED's high-level actions) as codes and classes, which the reward
  tracks from the world state (``lacma_mjx.rl.reward``);
- for every GotoLocation sub-goal, the pose where the expert's walk for it ended and the
  shortest-path distance field to that pose on the 0.25 m x 4-heading grid
  (``tasks.navigation.distance_field``): ALFRED's navigation reward is the decrease of that
  distance. The expert's poses are dead-reckoned from its actions on the grid (its MoveAheads
  never fail: they are edges between free cells, checked here), so no replay is needed.
- the class the next interaction acts on, whose being visible within reach ends the walk
  (``HouseEnv._choose_target`` would find an instance to act on);
- the expert's length (the step cost applies beyond it).

Everything lives on the device as arrays with a leading pool axis, so an env reset draws a
task inside jit. ``TaskPoolError`` names the episode that cannot become a task.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np
from flax import struct

from lacma_mjx.data.batches import L_BUCKET, S_BUCKET, bucket
from lacma_mjx.data.vocab import INSTR, Vocab, encode_language
from lacma_mjx.scenes import catalog
from lacma_mjx.scenes.loader import SceneBatch
from lacma_mjx.sim.actions import INTERACTIONS, Action
from lacma_mjx.tasks import goals
from lacma_mjx.tasks import navigation as nav
from lacma_mjx.tasks.spec import Subgoal, TaskSpec

# sub-goal codes of the reward tracker (ALFRED's high-level actions that plans use)
GOTO, PICKUP, PUT, TOGGLE, SLICE, CLEAN, HEAT, COOL, OPEN, CLOSE = range(10)
SUBGOAL_CODES = {"GotoLocation": GOTO, "PickupObject": PICKUP, "PutObject": PUT,
                 "ToggleObject": TOGGLE, "SliceObject": SLICE, "CleanObject": CLEAN,
                 "HeatObject": HEAT, "CoolObject": COOL, "OpenObject": OPEN,
                 "CloseObject": CLOSE}
NO_SUBGOAL = -1
FIELD_INF = np.iinfo(np.int16).max  # distance of poses that cannot reach the goal pose


class TaskPoolError(ValueError):
    """An episode that cannot become an RL task; the message names it and the problem."""


@struct.dataclass
class TaskPool:
    """Device arrays of ``n`` tasks (leading axis) plus the distance fields they index.

    Per task: ``scene`` (index into the env's scene batch), ``reset_seed``, ``start_pose``
    [3], ``task`` (``goals.TaskArrays``), ``expert_length``, language ``lang`` / ``lang_mask``
    [L], ``instr_index`` / ``instr_mask`` [S] (the ``<<instr>>`` positions, one per sub-goal),
    ``task_index`` (the episode, shared by its annotations: same-task rows are no contrastive
    negatives), and per sub-goal [G]: ``sg_kind`` (a code above, ``NO_SUBGOAL`` past the
    end), ``sg_class`` (the class acted on; for a GotoLocation the class of the next
    interaction, whose visibility within reach ends the walk), ``sg_recep`` (PutObject's
    receptacle class), ``sg_field`` (row of ``fields`` for a GotoLocation, else -1),
    ``num_subgoals``. ``fields`` [F, GX, GY, 4] int16: actions to go to the expert's end pose
    of each GotoLocation (``FIELD_INF`` where unreachable), ``field_max`` [F] int32 each
    field's largest finite value (the distance the reward prices an unreachable pose at);
    ``free`` [scenes, GX, GY] the grid.
    """

    scene: jax.Array
    reset_seed: jax.Array
    start_pose: jax.Array
    task: goals.TaskArrays
    expert_length: jax.Array
    lang: jax.Array
    lang_mask: jax.Array
    instr_index: jax.Array
    instr_mask: jax.Array
    task_index: jax.Array
    sg_kind: jax.Array
    sg_class: jax.Array
    sg_recep: jax.Array
    sg_field: jax.Array
    num_subgoals: jax.Array
    fields: jax.Array
    field_max: jax.Array
    free: jax.Array
    episode_ids: tuple = struct.field(pytree_node=False, default=())

    @property
    def size(self) -> int:
        return int(self.scene.shape[0])

    def take(self, idx: jax.Array) -> TaskPool:
        """The tasks ``idx`` (any shape) without the shared ``fields`` / ``field_max`` /
        ``free`` (None), so the result maps over its leading axes (``jax.vmap``); read fields
        from the pool."""
        per_task = {f.name for f in dataclasses.fields(self)} - {"fields", "field_max", "free",
                                                                  "episode_ids"}
        return self.replace(fields=None, field_max=None, free=None, **{
            k: jax.tree_util.tree_map(lambda x: x[idx], getattr(self, k)) for k in per_task})


def expert_poses(free: np.ndarray, start_pose: Sequence[float],
                 actions: Sequence[int]) -> list[tuple[int, int, int]]:
    """Grid poses (i, j, heading) before every action and after the last (T + 1), by dead
    reckoning: MoveAhead into a free cell moves one cell, otherwise it stays (a failed move);
    RotateLeft / RotateRight turn by one heading."""
    i, j, h = (int(x) for x in nav.grid_pose(
        np.asarray([start_pose[0], start_pose[1], math.radians(start_pose[2])]), xp=np))
    out = [(i, j, h)]
    gx, gy = free.shape
    dirs = ((1, 0), (0, 1), (-1, 0), (0, -1))
    for a in actions:
        if a == Action.MOVE_AHEAD:
            ni, nj = i + dirs[h][0], j + dirs[h][1]
            if 0 <= ni < gx and 0 <= nj < gy and free[ni, nj]:
                i, j = ni, nj
        elif a == Action.ROTATE_LEFT:
            h = (h + 1) % 4
        elif a == Action.ROTATE_RIGHT:
            h = (h - 1) % 4
        out.append((i, j, h))
    return out


def _subgoal_rows(ep: Mapping, free: np.ndarray, num_g: int
                  ) -> tuple[list[int], list[int], list[int], list[tuple[int, int, int] | None]]:
    """(kind codes, classes, receptacle classes, expert end pose of GotoLocations) of an
    episode's sub-goals."""
    eid = ep["episode_id"]
    subgoals = [Subgoal.from_json(s) for s in ep["subgoals"]]
    if len(subgoals) > num_g:
        raise TaskPoolError(f"episode {eid!r}: {len(subgoals)} sub-goals, more than the "
                            f"pool's {num_g}")
    actions = [int(a) for a in ep["actions"]]
    targets = [int(c) for c in ep["targets"]]
    sub_index = [int(k) for k in ep["subgoal_index"]]
    poses = expert_poses(free, ep["start_pose"], actions)
    kinds, classes, receps, ends = [], [], [], []
    for k, sg in enumerate(subgoals):
        if sg.kind not in SUBGOAL_CODES:
            raise TaskPoolError(f"episode {eid!r}: sub-goal {k} is {sg.kind!r}, which the "
                                f"reward does not track ({sorted(SUBGOAL_CODES)})")
        code = SUBGOAL_CODES[sg.kind]
        kinds.append(code)
        steps = [t for t, s in enumerate(sub_index) if s == k]
        if code == GOTO:
            later = [t for t, s in enumerate(sub_index) if s > k and actions[t] in INTERACTIONS]
            if not later:
                raise TaskPoolError(f"episode {eid!r}: GotoLocation sub-goal {k} is followed "
                                    "by no interaction")
            classes.append(targets[later[0]])
            receps.append(0)
            ends.append(poses[steps[-1] + 1] if steps else poses[
                min(t for t, s in enumerate(sub_index) if s > k)])
        else:
            classes.append(catalog.class_id(sg.target))
            receps.append(catalog.class_id(sg.receptacle) if sg.receptacle else 0)
            ends.append(None)
    return kinds, classes, receps, ends


def build_pool(episodes: Sequence[Mapping], scenes: SceneBatch, vocab: Vocab, *,
               annotations: str = "train", lang_len: int | None = None,
               num_instr: int | None = None, num_subgoals: int | None = None,
               field_chunk: int = 256) -> TaskPool:
    """The pool of ``episodes`` (a store split) in the env of ``scenes``.

    ``annotations``: "train" (every non-held-out annotation is an entry, as imitation's
    samples), "first" (annotation 0 only). ``lang_len`` / ``num_instr`` / ``num_subgoals``:
    padded sizes (default: the pool's own maxima, bucketed as training batches are).
    """
    if annotations not in ("train", "first"):
        raise TaskPoolError(f"annotations must be 'train' or 'first', got {annotations!r}")
    if not episodes:
        raise TaskPoolError("no episodes: the split has no tasks to train on")
    names = list(scenes.names)
    free_all = nav.free_grid(scenes)
    entries, langs = [], []
    for n, ep in enumerate(episodes):
        eid = ep.get("episode_id", f"#{n}")
        if ep.get("scene") not in names:
            raise TaskPoolError(f"episode {eid!r}: scene {ep.get('scene')!r} is not among the "
                                f"env's {len(names)} scenes")
        anns = ep.get("annotations") or []
        chosen = [0] if annotations == "first" else [
            k for k, a in enumerate(anns) if not a.get("held_out")]
        if not anns or not chosen:
            raise TaskPoolError(f"episode {eid!r}: no {annotations} annotation")
        for k in chosen:
            ids, _ = encode_language(vocab, anns[k]["goal"], list(anns[k]["instructions"]))
            ids = np.asarray(ids, np.int32)
            instr = np.nonzero(ids == vocab.id(INSTR))[0]
            if len(instr) != len(ep["subgoals"]):
                raise TaskPoolError(f"episode {eid!r} annotation {k}: {len(instr)} step "
                                    f"instructions for {len(ep['subgoals'])} sub-goals")
            entries.append((n, ep))
            langs.append((ids, instr))
    L = lang_len or bucket(max(len(i) for i, _ in langs), L_BUCKET)
    S = num_instr or bucket(max(max(len(x) for _, x in langs), 1), S_BUCKET)
    G = num_subgoals or bucket(max(len(ep["subgoals"]) for ep in episodes), S_BUCKET)
    if max(len(i) for i, _ in langs) > L or max(len(x) for _, x in langs) > S:
        raise TaskPoolError(f"language longer than lang_len={L} / num_instr={S}")
    N = len(entries)
    arr = {k: np.zeros((N,) + shape, dtype) for k, shape, dtype in (
        ("scene", (), np.int32), ("reset_seed", (), np.uint32), ("start_pose", (3,), np.float32),
        ("expert_length", (), np.int32), ("lang", (L,), np.int32), ("lang_mask", (L,), bool),
        ("instr_index", (S,), np.int32), ("instr_mask", (S,), bool),
        ("task_index", (), np.int32), ("sg_kind", (G,), np.int32), ("sg_class", (G,), np.int32),
        ("sg_recep", (G,), np.int32), ("sg_field", (G,), np.int32),
        ("num_subgoals", (), np.int32))}
    arr["sg_kind"][:] = NO_SUBGOAL
    arr["sg_field"][:] = -1
    goals_at: list[tuple[int, tuple[int, int, int]]] = []  # (scene, goal pose) per field
    field_of: dict[tuple[int, int], int] = {}  # (episode, sub-goal) -> field row
    specs = []
    for row, ((n, ep), (ids, instr)) in enumerate(zip(entries, langs)):
        s = names.index(ep["scene"])
        kinds, classes, receps, ends = _subgoal_rows(ep, free_all[s], G)
        for k, end in enumerate(ends):
            if end is not None and (n, k) not in field_of:
                field_of[(n, k)] = len(goals_at)
                goals_at.append((s, end))
        g = len(kinds)
        arr["scene"][row] = s
        arr["reset_seed"][row] = int(ep["reset_seed"])
        arr["start_pose"][row] = ep["start_pose"]
        arr["expert_length"][row] = len(ep["actions"])
        arr["lang"][row, :len(ids)] = ids
        arr["lang_mask"][row, :len(ids)] = True
        arr["instr_index"][row, :len(instr)] = instr
        arr["instr_mask"][row, :len(instr)] = True
        arr["task_index"][row] = n
        arr["sg_kind"][row, :g] = kinds
        arr["sg_class"][row, :g] = classes
        arr["sg_recep"][row, :g] = receps
        arr["sg_field"][row, :g] = [field_of.get((n, k), -1) for k in range(g)]
        arr["num_subgoals"][row] = g
        specs.append(TaskSpec.from_json(ep["task"]))
    fields = _distance_fields(free_all, goals_at, field_chunk)
    dev = {k: jnp.asarray(v) for k, v in arr.items()}
    return TaskPool(task=goals.TaskArrays.stack(specs), fields=fields,
                    field_max=_finite_max(fields), free=jnp.asarray(free_all),
                    episode_ids=tuple(ep["episode_id"] for _, ep in entries), **dev)


def _distance_fields(free: np.ndarray, goals_at: list[tuple[int, tuple[int, int, int]]],
                     chunk: int) -> jax.Array:
    """(F, GX, GY, 4) int16 actions-to-go to each goal pose, computed on the device in
    chunks (``navigation.distance_field``, vmapped)."""
    _, gx, gy = free.shape
    if not goals_at:
        return jnp.zeros((1, gx, gy, 4), jnp.int16)
    fn = jax.jit(jax.vmap(nav.distance_field))
    out = []
    chunk = max(1, min(chunk, len(goals_at)))
    for lo in range(0, len(goals_at), chunk):
        part = goals_at[lo:lo + chunk]
        part = part + [part[0]] * (chunk - len(part))  # one shape, one compile
        fr = np.stack([free[s] for s, _ in part])
        cost = np.full((chunk, gx, gy, 4), nav.INF, np.int32)
        for c, (_, (i, j, h)) in enumerate(part):
            cost[c, i, j, h] = 0
        d = np.asarray(fn(jnp.asarray(fr), jnp.asarray(cost)))
        out.append(d[:len(goals_at) - lo])
    d = np.concatenate(out)[:len(goals_at)]
    return jnp.asarray(np.where(d >= nav.INF, FIELD_INF, d).astype(np.int16))


def _finite_max(fields: jax.Array) -> jax.Array:
    """(F,) int32: each field's largest value below ``FIELD_INF`` (0 if it has none)."""
    finite = jnp.where(fields < FIELD_INF, fields, 0).astype(jnp.int32)
    return finite.reshape(fields.shape[0], -1).max(axis=1)


def pool_summary(pool: TaskPool) -> dict[str, Any]:
    """Counts for logs and results: tasks, episodes, sub-goals, navigation fields."""
    kinds = np.asarray(pool.sg_kind)
    return {"tasks": pool.size, "episodes": int(len(np.unique(np.asarray(pool.task_index)))),
            "subgoals_mean": float(np.mean(np.asarray(pool.num_subgoals))),
            "goto_subgoals": int(np.sum(kinds == GOTO)),
            "expert_length_mean": float(np.mean(np.asarray(pool.expert_length))),
            "distance_fields": int(pool.fields.shape[0]),
            "grid": list(map(int, pool.fields.shape[1:3])),
            "max_field": int(np.max(np.asarray(pool.field_max), initial=0))}
