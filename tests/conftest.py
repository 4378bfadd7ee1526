"""Shared fixtures for the environment tests: scenes, one env, its jitted functions, helpers.

Compiling the batched step takes ~30 s on a CPU, so everything here is session-scoped and every
test steps the same compiled function with the same batch size (``B`` envs): another batch size
or another ``EnvConfig`` would be another compile.
"""

from __future__ import annotations

import collections
import json
import math
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lacma_mjx.scenes import catalog
from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.loader import SceneBatch
from lacma_mjx.sim import raycast
from lacma_mjx.sim.actions import Action
from lacma_mjx.sim.env import EnvConfig, HouseEnv, make_batched

ROOT = pathlib.Path(__file__).resolve().parents[1]
# Compiled programs persist across runs (the step alone is ~30 s to compile on a CPU).
jax.config.update("jax_compilation_cache_dir", str(ROOT / ".cache" / "jax"))
jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.5)

SCENE_NAMES = ("kitchen_000", "living_room_000", "bedroom_000", "bathroom_000")
B = 4  # envs per batched call, in every test
CAMERA = raycast.CameraConfig(width=32, height=32)
HEADINGS = ((1, 0), (0, 1), (-1, 0), (0, -1))  # grid direction of yaw 0, 90, 180, 270 degrees
HALF_HFOV = math.degrees(math.atan(math.tan(math.radians(CAMERA.fovy_deg / 2))
                                   * CAMERA.width / CAMERA.height))
# Furniture whose top surface is its bounding box top (objects put on it rest at ent_hi z).
FLAT_TOPS = ("CounterTop", "DiningTable", "CoffeeTable", "SideTable", "Desk", "Dresser",
             "Shelf", "TVStand")


def cid(name: str) -> int:
    return catalog.class_id(name)


def lane(tree, i: int = 0):
    """Env ``i`` of a batched pytree, as numpy."""
    return jax.tree_util.tree_map(lambda x: np.asarray(x)[i], tree)


class Sim:
    """The env's jitted batched functions plus scene-table queries and a grid planner.

    Scenario tests run ``B`` copies of one scene (same pose, seeds 0..B-1, so they differ only
    in which dishes start dirty) and read env 0; property tests use the ``B`` different scenes.
    """

    def __init__(self, env: HouseEnv):
        self.env = env
        self.cfg = env.config
        self._reset, self._step = make_batched(env)
        self._positions = jax.jit(jax.vmap(env.entity_positions))
        self.tab = jax.tree_util.tree_map(np.asarray, env.scenes.tables)
        self.names = list(env.scenes.names)
        self.door_q = np.asarray(env.scenes.layout.door_qpos)

    # ---------------------------------------------------------------- driving the env
    def reset(self, scenes, seeds) -> object:
        """Random start poses (the env's own reset_to with pose=None)."""
        keys = jnp.stack([jax.random.PRNGKey(int(s)) for s in seeds])
        return self._reset(jnp.asarray(scenes, jnp.int32), keys)

    def place(self, scene: int, pose, seeds=range(B)) -> object:
        """``B`` copies of ``scene`` with the agent at ``pose`` = (x, y, yaw_deg)."""
        keys = jnp.stack([jax.random.PRNGKey(int(s)) for s in seeds])
        poses = jnp.tile(jnp.asarray(pose, jnp.float32)[None], (B, 1))
        return self._reset(jnp.full((B,), scene, jnp.int32), keys, poses)

    def place_batch(self, scenes, poses, seeds=range(B)) -> object:
        """One env per (scene, pose); ``B`` of each."""
        keys = jnp.stack([jax.random.PRNGKey(int(s)) for s in seeds])
        return self._reset(jnp.asarray(scenes, jnp.int32), keys, jnp.asarray(poses, jnp.float32))

    def step(self, state, action):
        """One step; ``action`` is an (action, class) pair for every env, or (B, 2)."""
        a = np.asarray(action, np.int32)
        if a.shape == (2,):
            a = np.tile(a, (B, 1))
        return self._step(state, jnp.asarray(a))

    def run(self, state, actions):
        """Steps a list of actions; returns the final state and the state after every step."""
        history = []
        for a in actions:
            state = self.step(state, a)
            history.append(state)
        return state, history

    def positions(self, state) -> np.ndarray:
        return np.asarray(self._positions(state))

    # ---------------------------------------------------------------- reading state
    @staticmethod
    def world(state, i: int = 0):
        return lane(state.pipeline_state.world, i)

    @staticmethod
    def qpos(state, i: int = 0) -> np.ndarray:
        return np.asarray(state.pipeline_state.data.qpos)[i]

    def grid_pose(self, state, i: int = 0) -> tuple[int, int, int]:
        q = self.qpos(state, i)
        return (round(float(q[0]) / topo.GRID), round(float(q[1]) / topo.GRID),
                round(float(q[2]) / (math.pi / 2)) % 4)

    def door(self, state, entity: int, i: int = 0) -> float:
        return float(self.qpos(state, i)[self.door_q[entity - topo.ARTICULATED_SLOTS.start]])

    # ---------------------------------------------------------------- scene tables
    def scene(self, name: str) -> int:
        return self.names.index(name)

    def entities(self, s: int, name: str) -> list[int]:
        return [int(e) for e in np.nonzero(self.tab.ent_class[s] == cid(name))[0]]

    def entity(self, s: int, name: str) -> int:
        ents = self.entities(s, name)
        assert ents, f"{self.names[s]} has no {name}"
        return ents[0]

    def class_of(self, s: int, e: int) -> str:
        return catalog.class_name(int(self.tab.ent_class[s, e]))

    def cells(self, s: int) -> set[tuple[int, int]]:
        xy = self.tab.start_xy[s, : self.tab.n_start[s]]
        return {(round(float(x) / topo.GRID), round(float(y) / topo.GRID)) for x, y in xy}

    def colliders(self, s: int) -> tuple[np.ndarray, np.ndarray]:
        """xy (lo, hi) rectangles of the obstacles the agent must keep clear of: colliders its
        sphere can touch, and fixed objects standing on the floor (a floor lamp)."""
        lo, hi, cls = self.tab.ent_lo[s], self.tab.ent_hi[s], self.tab.ent_class[s]
        slot = np.arange(topo.N_ENTITIES) < topo.OBJECT_SLOTS.start
        fixture = ~slot & (self.tab.obj_parent0[s] == -1) & np.array(
            [c > 0 and not catalog.category(catalog.class_name(int(c))).pickupable for c in cls])
        used = (cls > 0) & (slot | fixture) & (lo[:, 2] < topo.AGENT_Z + topo.AGENT_RADIUS)
        return lo[used, :2], hi[used, :2]

    def clearance(self, s: int, xy) -> float:
        """Signed distance from the agent's centre to the nearest collider or wall."""
        xy = np.asarray(xy, np.float64)
        lo, hi = self.colliders(s)
        gap = np.maximum(lo - xy, 0.0) + np.maximum(xy - hi, 0.0)
        outside = np.linalg.norm(gap, axis=-1)
        inside = np.minimum(np.min(xy - lo, -1), np.min(hi - xy, -1))
        d = np.where(outside > 0, outside, -inside)
        w, dd = self.tab.room_size[s]
        walls = min(xy[0], w - xy[0], xy[1], dd - xy[1])
        return float(min(d.min(initial=np.inf), walls))

    # ---------------------------------------------------------------- planning
    def path(self, s: int, start: tuple[int, int, int], goal: tuple[int, int, int]) -> list:
        """Shortest MoveAhead/Rotate sequence between grid poses (i, j, heading)."""
        cells = self.cells(s)
        prev = {start: None}
        queue = collections.deque([start])
        while queue:
            node = queue.popleft()
            if node == goal:
                break
            i, j, h = node
            di, dj = HEADINGS[h]
            nexts = [((i, j, (h + 1) % 4), Action.ROTATE_LEFT),
                     ((i, j, (h - 1) % 4), Action.ROTATE_RIGHT)]
            if (i + di, j + dj) in cells:
                nexts.append(((i + di, j + dj, h), Action.MOVE_AHEAD))
            for nxt, a in nexts:
                if nxt not in prev:
                    prev[nxt] = (node, a)
                    queue.append(nxt)
        if goal not in prev:
            return None
        out = []
        node = goal
        while prev[node] is not None:
            node, a = prev[node]
            out.append((int(a), 0))
        return out[::-1]

    def box(self, s: int, e: int, state=None) -> tuple[np.ndarray, np.ndarray]:
        """World bounds of entity ``e``; an object's where ``state`` (env 0) has it now."""
        if state is not None and e >= topo.OBJECT_SLOTS.start:
            c = self.positions(state)[0, e].astype(np.float64)
            half = self.tab.ent_size[s, e] / 2
            return c - half, c + half
        return self.tab.ent_lo[s, e].astype(np.float64), self.tab.ent_hi[s, e].astype(np.float64)

    def view_poses(self, s: int, e: int, state=None, point=None, reach: float | None = None,
                   min_dist: float = 0.0, limit: int = 12):
        """Grid poses (i, j, heading, pitch) from which ``e`` should be in view and in reach.

        ``point``: where to look (default: the entity's centre, or for a flat-top furniture
        piece the middle of its top). ``reach``: the largest camera-to-box distance (default
        the env's, less float slack); ``min_dist``: the smallest (for out-of-reach tests).
        """
        reach = self.cfg.reach - 0.005 if reach is None else reach
        lo, hi = self.box(s, e, state)
        if point is None:
            point = (lo + hi) / 2
            if self.class_of(s, e) in FLAT_TOPS:
                point[2] = hi[2] - 0.05
        point = np.asarray(point, np.float64)
        out = []
        for i, j in self.cells(s):
            cam = np.array([i * topo.GRID, j * topo.GRID, topo.CAMERA_HEIGHT])
            dist = np.linalg.norm(np.maximum(np.maximum(lo - cam, 0), cam - hi))
            if not min_dist <= dist <= reach:
                continue
            v = point - cam
            for h, (di, dj) in enumerate(HEADINGS):
                fwd = v[0] * di + v[1] * dj
                lat = v[1] * di - v[0] * dj
                if fwd < 0.15:
                    continue
                yaw_off = math.degrees(math.atan2(abs(lat), fwd))
                if yaw_off > HALF_HFOV - 10:
                    continue
                elev = math.degrees(math.atan2(-v[2], fwd))  # positive: below the horizon
                pitch = int(np.clip(15 * round(elev / 15), self.cfg.pitch_min, self.cfg.pitch_max))
                if abs(elev - pitch) > 20:
                    continue
                score = dist + 0.02 * yaw_off + 0.05 * abs(pitch - self.cfg.start_pitch) / 15
                out.append((score, (i, j, h, pitch)))
        out.sort()
        return [p for _, p in out[:limit]]

    def pitch_actions(self, from_pitch: float, to_pitch: float) -> list:
        n = round((float(to_pitch) - float(from_pitch)) / self.cfg.pitch_step)
        a = Action.LOOK_DOWN if n > 0 else Action.LOOK_UP
        return [(int(a), 0)] * abs(n)

    def in_view(self, state, s: int, e: int, i: int = 0) -> bool:
        """Whether an interaction on e's class would pick e now: seen, in reach, most pixels."""
        w = self.world(state, i)
        same = self.tab.ent_class[s] == self.tab.ent_class[s, e]
        return w.vis_pixels[e] > 0 and np.argmax(np.where(same, w.vis_pixels, -1)) == e

    def go_to(self, state, s: int, e: int, **kw):
        """Walks the agent (env 0's pose, all envs) to a pose where ``e`` is targeted.

        Tries the best view poses in turn; returns the state once ``e`` is visible and the
        pixel-most of its class, or None.
        """
        start = self.grid_pose(state)
        pitch0 = float(self.world(state).pitch)
        for i, j, h, pitch in self.view_poses(s, e, state, **kw):
            acts = self.path(s, start, (i, j, h))
            if acts is None:
                continue
            new, _ = self.run(state, acts + self.pitch_actions(pitch0, pitch))
            w = self.world(new)
            assert w.failures == self.world(state).failures, "a planned move failed"
            if self.in_view(new, s, e):
                return new
        return None

    def start_at(self, s: int, e: int, seeds=range(B), **kw):
        """Resets ``B`` copies of scene ``s`` straight at a pose that targets entity ``e`` (or
        returns None if no pose does)."""
        for i, j, h, pitch in self.view_poses(s, e, **kw):
            state = self.place(s, (i * topo.GRID, j * topo.GRID, 90.0 * h), seeds)
            state, _ = self.run(state, self.pitch_actions(self.cfg.start_pitch, pitch))
            if self.in_view(state, s, e):
                return state
        return None


@pytest.fixture(scope="session")
def scenes() -> SceneBatch:
    return SceneBatch.from_files([ROOT / "scenes_xml" / f"{n}.xml" for n in SCENE_NAMES])


@pytest.fixture(scope="session")
def env(scenes) -> HouseEnv:
    return HouseEnv(scenes, EnvConfig(camera=CAMERA))


@pytest.fixture(scope="session")
def sim(env) -> Sim:
    return Sim(env)


# ----------------------------------------------------------------- the tiny expert dataset
# One generator (4 scenes per split, 32x32 camera, batches of 4) and one store made with it
# (4 train + 2 valid_unseen episodes), shared by the generation, batch and training tests.
TINY_GEN_CONFIG = dict(scene_dir=str(ROOT / "scenes_xml"), batch=4, scenes_per_split=4,
                       camera=32, episodes={"train": 4, "valid_seen": 0, "valid_unseen": 2,
                                            "test_unseen": 0})


@pytest.fixture(scope="session")
def tiny_generator():
    from lacma_mjx.data import generate as gen_mod

    return gen_mod.Generator(gen_mod.GenConfig(**TINY_GEN_CONFIG))


@pytest.fixture(scope="session")
def tiny_store(tmp_path_factory, tiny_generator):
    """Path of the tiny store (read-only for tests: copy it before writing into it)."""
    from lacma_mjx.data import generate as gen_mod

    out = tmp_path_factory.mktemp("tiny_store")
    mp = pytest.MonkeyPatch()
    mp.setattr(gen_mod, "Generator", lambda cfg, workers=0: tiny_generator)
    try:
        gen_mod.generate(gen_mod.GenConfig(**TINY_GEN_CONFIG), out, progress=False)
    finally:
        mp.undo()
    return out


@pytest.fixture(scope="session")
def tiny_data(tiny_store, tiny_generator):
    """The tiny store with the frame caches of its train and valid_unseen splits built (by
    replay in the session generator's compiled env): what training tests read."""
    from lacma_mjx.data import frames as fr

    replayer = fr.Replayer.from_generator(tiny_generator)
    for split in ("train", "valid_unseen"):
        fr.ensure_frames(tiny_store, split, batch_size=B, progress=False, replayer=replayer)
    return tiny_store


# ``--set`` overrides of a tiny model (cpu preset) for training on the tiny store
TINY_TRUNK_SETS = {"model.cnn_channels": "[8, 8, 8]", "model.cnn_out_channels": "4",
                   "model.norm_groups": "4"}
TINY_MODEL_SETS = {**TINY_TRUNK_SETS, "model.d_model": "32", "model.num_heads": "2",
                   "model.ff_dim": "32", "model.contrastive_dim": "16",
                   "model.seg_embed_dim": "4", "batch_size": "4", "warmup_steps": "2",
                   "log_every": "1"}


@pytest.fixture(scope="session")
def eval_ctx(tiny_generator):
    """The evaluation env of the tiny store: the session generator's env and compiled batched
    functions (``B`` envs per call), shared by the evaluation, video and analysis tests."""
    from lacma_mjx.eval.rollout import EvalEnv

    return EvalEnv.from_generator(tiny_generator)


@pytest.fixture
def evaluate_cli(monkeypatch, eval_ctx, tiny_store):
    """``python -m train.evaluate`` in-process on the tiny store, in ``eval_ctx`` (no second
    compile: whatever the step limit or target rule asked for, the session env serves)."""
    from train import evaluate

    monkeypatch.setattr(evaluate, "build_eval_env", lambda store, max_steps, *rule: eval_ctx)

    def run(*argv):
        return evaluate.main(["--data", str(tiny_store), "--batch-size", str(B),
                              "--no-progress", *map(str, argv)])

    return run


def store_contents(out: pathlib.Path) -> tuple:
    """What a store holds for its config: the manifest's shard entries (checksums), the
    failure records, every shard's bytes (what "the same data" means between two runs)."""
    manifest = json.loads((out / "manifest.json").read_text())
    fails = out / "failures.jsonl"
    return (manifest["splits"], fails.read_bytes() if fails.exists() else b"",
            {p.relative_to(out): p.read_bytes() for p in out.rglob("*.jsonl.gz")})
