"""Expert demonstrations end to end: the batched expert, the store, replay, resume, bad config.

The session's tiny generator (4 scenes, 32x32 camera, batches of 4; ``conftest.py``) and its
store serve every test here, so nothing compiles twice.
"""

from __future__ import annotations

import json
import os
import shutil

import pytest
from conftest import TINY_GEN_CONFIG, store_contents

from lacma_mjx.data import generate as gen_mod
from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.scenes import catalog
from lacma_mjx.tasks import goals, language
from lacma_mjx.tasks import plan as planning
from lacma_mjx.tasks.spec import TaskSpec

CFG = gen_mod.GenConfig(**TINY_GEN_CONFIG)


@pytest.fixture(scope="module")
def gen(tiny_generator):
    return tiny_generator


@pytest.fixture(scope="module")
def dataset(tmp_path_factory, tiny_store, gen, monkeypatch_module):
    """A writable copy of the session's tiny store (generated with CFG by the session
    generator) and the summary of generating it again (a resume that redoes nothing)."""
    out = tmp_path_factory.mktemp("ds") / "store"
    shutil.copytree(tiny_store, out)
    monkeypatch_module.setattr(gen_mod, "Generator", lambda cfg, workers=0: gen)
    summary = gen_mod.generate(CFG, out, progress=False)
    return out, summary


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


HAND_TASKS = [("kitchen_000", "pick_heat_then_place_in_recep", False),
              ("kitchen_000", "pick_cool_then_place_in_recep", True),
              ("bathroom_000", "pick_clean_then_place_in_recep", False),
              ("bedroom_000", "pick_and_place_with_movable_recep", False)]


def test_expert_solves_hand_written_tasks(gen):
    """Heat, sliced cool, clean and movable-receptacle tasks (the first feasible of each) in
    one batch of different scenes, all solved."""
    import jax
    import jax.numpy as jnp

    from lacma_mjx.tasks import sampler
    from lacma_mjx.tasks.expert import Program

    tasks, progs, idx = [], [], []
    for name, task_type, sliced in HAND_TASKS:
        spec = gen.specs[name]
        t = next(t for t in sampler.feasible_tasks(spec, task_type) if t.sliced == sliced)
        _, ops = planning.plan_task(spec, t)
        tasks.append(t)
        progs.append(planning.ops_array(ops))
        idx.append(gen.names.index(name))
    keys = jnp.stack([jax.random.PRNGKey(k) for k in range(len(tasks))])
    state = gen._reset(jnp.asarray(idx, jnp.int32), keys)
    out = gen.expert.rollout(state, Program.stack(progs))
    sat, tot = gen._goals(goals.TaskArrays.stack(tasks), out["env_state"].pipeline_state)
    es = out["expert"]
    for b, t in enumerate(tasks):
        assert int(sat[b]) == int(tot[b]), (t.task_type, int(es.error[b]), int(es.fail_op[b]),
                                            int(es.fail_code[b]))
        assert out["actions"][b, out["length"][b] - 1] == 12  # ends with Stop
    assert int(tot[1]) == 4  # sliced cool: 3 + the slicing condition


# Tasks the expert used to give up on ("no view pose of the target": every pose it planned left
# the target out of the 64x64 frame) in the small default dataset's failures.jsonl, with their
# reset seeds; it now pre-renders candidate poses with the env's own ray-caster.
USED_TO_FAIL = [
    (dict(task_type="pick_and_place_simple", scene="bedroom_000", object="Laptop",
          parent="Desk"), 1077516375),
    (dict(task_type="pick_heat_then_place_in_recep", scene="kitchen_000", object="Cup",
          parent="GarbageCan"), 812459001),
    (dict(task_type="pick_two_obj_and_place", scene="bathroom_000", object="Cloth",
          parent="SinkBasin"), 1839696731),
    (dict(task_type="pick_cool_then_place_in_recep", scene="kitchen_000", object="Cup",
          parent="Drawer"), 1222402623),
]


def test_expert_solves_tasks_it_used_to_give_up_on(gen):
    """Small or hidden targets (a laptop lying flat, cups in a cabinet, cloths put in a sink),
    at the test's 32x32 camera."""
    import jax
    import jax.numpy as jnp

    from lacma_mjx.tasks import sampler
    from lacma_mjx.tasks.expert import Program

    tasks = [sampler.resolve_task(gen.specs[t["scene"]], TaskSpec(**t)) for t, _ in USED_TO_FAIL]
    progs = [planning.ops_array(planning.plan_task(gen.specs[t.scene], t)[1]) for t in tasks]
    keys = jnp.stack([jax.random.PRNGKey(seed) for _, seed in USED_TO_FAIL])
    state = gen._reset(jnp.asarray([gen.names.index(t.scene) for t in tasks], jnp.int32), keys)
    out = gen.expert.rollout(state, Program.stack(progs))
    sat, tot = gen._goals(goals.TaskArrays.stack(tasks), out["env_state"].pipeline_state)
    es = out["expert"]
    for b, t in enumerate(tasks):
        assert int(sat[b]) == int(tot[b]), (t.scene, t.task_type, t.object, t.parent,
                                            int(es.error[b]), int(es.fail_op[b]),
                                            int(es.fail_code[b]))


def test_expert_solves_look_at_tasks_with_the_lamp_in_view(gen):
    """look_at_obj_in_light holds only with the lamp on and visible within reach in the final
    frame (ALFRED's ``isToggled and visible``): the expert ends with ToggleOn facing the lamp,
    then Stop, so its last frame shows the lamp within 1.5 m."""
    import jax
    import jax.numpy as jnp

    from lacma_mjx.tasks import sampler
    from lacma_mjx.tasks.expert import Program

    per_scene = [sampler.feasible_tasks(gen.specs[n], "look_at_obj_in_light") for n in gen.names]
    pool = [ts for ts in per_scene if ts]
    assert pool, "no scene of the generator poses look_at_obj_in_light"
    tasks = [pool[k % len(pool)][k // len(pool)] for k in range(CFG.batch)]
    progs = [planning.ops_array(planning.plan_task(gen.specs[t.scene], t)[1]) for t in tasks]
    keys = jnp.stack([jax.random.PRNGKey(100 + k) for k in range(len(tasks))])
    state = gen._reset(jnp.asarray([gen.names.index(t.scene) for t in tasks], jnp.int32), keys)
    out = gen.expert.rollout(state, Program.stack(progs))
    final = out["env_state"].pipeline_state
    sat, tot = gen._goals(goals.TaskArrays.stack(tasks), final)
    for b, t in enumerate(tasks):
        assert (int(sat[b]), int(tot[b])) == (2, 2), (t.scene, t.object, t.toggle)
        sim = jax.tree_util.tree_map(lambda x, b=b: x[b], final)
        seen = gen.env.visible_in_reach(sim.data, sim.world,
                                        gen.scenes.tables.take(sim.world.scene))
        assert bool(seen[t.toggle_entity]) and bool(sim.world.is_on[t.toggle_entity])


def test_dataset_episodes_are_complete(dataset):
    out, summary = dataset
    store = EpisodeStore.open(out)
    assert store.verify() == {"train": 4, "valid_unseen": 2}
    assert summary["train"]["episodes"] == 4
    train = store.load_split("train")
    for ep in train:
        assert ep["success"] and ep["goal_conditions"][0] == ep["goal_conditions"][1]
        n = len(ep["actions"])
        assert len(ep["subgoal_index"]) == n and ep["actions"][-1] == 12
        assert len(ep["annotations"]) == CFG.annotations + CFG.held_out_annotations
        assert [a["held_out"] for a in ep["annotations"]] == [False] * 3 + [True]
        for a in ep["annotations"]:
            assert len(a["instructions"]) == len(ep["subgoals"])
        for name in ("paper", "lacma_code"):
            lab = ep["meta_actions"][name]
            assert len(lab["labels"]) == n and lab["labels"][-1] == -1  # Stop: no MA
            assert sum(lab["boundaries"]) == ep["meta_action_counts"][name]
    # unseen floorplans only in the unseen split
    train_scenes = {ep["scene"] for ep in train}
    unseen = {ep["scene"] for ep in store.load_split("valid_unseen")}
    assert not train_scenes & unseen
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["config"]["camera"] == 32
    assert (out / "vocab.json").exists()


def test_replay_reproduces_frames(dataset, gen):
    """Pixels are not stored: replaying the actions gives identical frames (rgb, and rgb +
    depth + seg) and outcome."""
    out, _ = dataset
    store = EpisodeStore.open(out)
    ep = store.load_split("train")[0]
    state, digests = gen_mod.replay(gen, ep)
    assert set(gen_mod.DIGEST_FIELDS) == {"frames_sha256", "frames_sha256_all"}
    assert digests == {f: ep[f] for f in gen_mod.DIGEST_FIELDS}
    assert ep["frames_sha256"] != ep["frames_sha256_all"]
    task = TaskSpec.from_json(ep["task"])
    import jax

    sim = jax.tree_util.tree_map(lambda x: x[0], state.pipeline_state)
    tab = gen.scenes.tables.take(sim.world.scene)
    seen = gen.env.visible_in_reach(sim.data, sim.world, tab)
    sat, tot = goals.goal_conditions(goals.TaskArrays.from_spec(task), sim.world, tab.ent_class,
                                     seen)
    assert int(sat) == int(tot) == ep["goal_conditions"][1]


def test_resume_redoes_nothing_and_other_config_is_refused(dataset, gen, monkeypatch_module):
    out, _ = dataset
    before = {p: p.read_bytes() for p in out.rglob("*.jsonl.gz")}
    summary = gen_mod.generate(CFG, out, progress=False)
    assert summary["train"]["attempts_this_run"] == 0
    assert {p: p.read_bytes() for p in out.rglob("*.jsonl.gz")} == before
    # a missing shard (interrupted run) is redone, identically
    shard = sorted(before)[0]
    shard.unlink()
    manifest = json.loads((out / "manifest.json").read_text())
    gen_mod.generate(CFG, out, progress=False)
    assert shard.read_bytes() == before[shard]
    assert json.loads((out / "manifest.json").read_text())["splits"] == manifest["splits"]
    # another config on the same directory: refused, nothing touched
    rc = gen_mod.main(["--out", str(out), "--seed", "7", "--no-progress", "--camera", "32"])
    assert rc == 2
    assert {p: p.read_bytes() for p in out.rglob("*.jsonl.gz")} == before


def test_cli_rejects_bad_flags(tmp_path):
    with pytest.raises(SystemExit):
        gen_mod.main(["--out", str(tmp_path), "--train", "-1"])
    with pytest.raises(SystemExit):
        gen_mod.main(["--out", str(tmp_path), "--preset", "huge"])
    with pytest.raises(SystemExit):
        gen_mod.main(["--out", str(tmp_path), "--draw-ahead", "-1"])
    assert not any(tmp_path.iterdir())


def test_language_uses_the_episode_plan(dataset):
    out, _ = dataset
    ep = EpisodeStore.open(out).load_split("train")[0]
    task = TaskSpec.from_json(ep["task"])
    ann = ep["annotations"][0]
    obj_words = {w for s in language.synonyms(task.object) for w in s.split()}
    assert any(w in ann["goal"].lower() for w in obj_words), (task.object, ann["goal"])
    assert task.object in catalog.CATEGORY_NAMES


@pytest.mark.parametrize("before", [None, "cuda"])
def test_cpu_only_children_sets_then_restores_jax_platforms(monkeypatch, before):
    if before is None:
        monkeypatch.delenv("JAX_PLATFORMS", raising=False)
    else:
        monkeypatch.setenv("JAX_PLATFORMS", before)
    with gen_mod.cpu_only_children():
        assert os.environ["JAX_PLATFORMS"] == "cpu"
    assert os.environ.get("JAX_PLATFORMS") == before
    with pytest.raises(RuntimeError), gen_mod.cpu_only_children():
        raise RuntimeError("a failing submit still restores the environment")
    assert os.environ.get("JAX_PLATFORMS") == before


def _obs(rng, n: int, classes: int = 76) -> dict:
    """A random batch of env observations (rgb uint8, depth float32 metres, class ids)."""
    import numpy as np

    return {"rgb": rng.integers(0, 256, (n, 4, 4, 3), dtype=np.uint8),
            "depth": rng.uniform(0.1, 20.0, (n, 4, 4)).astype(np.float32),
            "class": rng.integers(0, classes, (n, 4, 4), dtype=np.uint8),
            "instance": rng.integers(0, 9, (n, 4, 4), dtype=np.uint8)}


def test_frame_hasher_gives_each_episode_the_sha256_of_its_frames_in_order():
    """Sliced over threads by episode key, each episode's digests are still the sha256s of
    its own frames in step order -- ``frames_sha256`` over rgb, ``frames_sha256_all`` over
    rgb, depth as float16 (what the frame cache stores) and class ids per frame -- also when
    episodes move between batch rows (a slot reused for the next attempt) and with rows of no
    episode (-1); hand-computed sequentially here."""
    import hashlib

    import numpy as np

    rng = np.random.default_rng(0)
    frames = [_obs(rng, 3) for _ in range(5)]
    keys = [np.array([0, 1, 2]), np.array([0, 3, 2]), np.array([4, 3, -1]),
            np.array([4, -1, 5]), np.array([-1, 6, 5])]
    with gen_mod.FrameHasher(threads=2) as hasher:
        for f, k in zip(frames, keys):
            hasher.add(f, k)
        got = hasher.digests([3, 0, 6])
        rest = hasher.digests([1, 2, 4, 5])
        with pytest.raises(KeyError, match="no frames"):
            hasher.digests([0])  # already handed out, so forgotten
    want = {}
    for e in range(7):
        h, h_all = hashlib.sha256(), hashlib.sha256()
        for f, k in zip(frames, keys):
            for row in np.nonzero(k == e)[0]:
                h.update(f["rgb"][row].tobytes())
                h_all.update(f["rgb"][row].tobytes())
                h_all.update(f["depth"][row].astype(np.float16).tobytes())
                h_all.update(f["class"][row].tobytes())
        want[e] = {"frames_sha256": h.hexdigest(), "frames_sha256_all": h_all.hexdigest()}
    assert got == [want[3], want[0], want[6]]
    assert rest == [want[1], want[2], want[4], want[5]]
    assert len({w["frames_sha256_all"] for w in want.values()}) == 7


@pytest.mark.parametrize("key", ["depth", "class"])
def test_frame_digests_see_depth_and_classes_that_differ_under_the_same_rgb(key):
    """Depth and segmentation are read by the model too: frames with the same rgb but other
    depth (beyond float16 rounding) or class ids have another ``frames_sha256_all`` (and the
    same ``frames_sha256``); depth differences that float16 rounds away are not seen, as the
    frame cache would not see them either."""
    import numpy as np

    obs = _obs(np.random.default_rng(1), 2)
    other = {k: v.copy() for k, v in obs.items()}
    other[key][1, 2, 3] += 1
    rounded = {k: v.copy() for k, v in obs.items()}
    rounded["depth"][1] = np.nextafter(rounded["depth"][1], np.float32(np.inf))
    out = []
    for o in (obs, other, rounded):
        with gen_mod.FrameHasher(threads=2) as hasher:
            hasher.add(o, np.array([0, 1]))
            out.append(hasher.digests([0, 1]))
    base, changed, same = out
    assert changed[0] == base[0] and same == base
    assert changed[1]["frames_sha256"] == base[1]["frames_sha256"]
    assert changed[1]["frames_sha256_all"] != base[1]["frames_sha256_all"]


def test_frame_hasher_rejects_mismatched_keys_and_reraises_a_failed_hash():
    import numpy as np

    class Broken:
        shape = (2, 4, 4, 3)

        def __array__(self, *args, **kwargs):
            raise RuntimeError("device copy failed")

    with gen_mod.FrameHasher(threads=2) as hasher:
        with pytest.raises(ValueError, match="2 frames but keys"):
            hasher.add(_obs(np.random.default_rng(0), 2), np.zeros(3, int))
    with pytest.raises(RuntimeError, match="device copy failed"), \
            gen_mod.FrameHasher(threads=2) as hasher:
        hasher.add({**_obs(np.random.default_rng(0), 2), "depth": Broken()}, np.arange(2))


def test_streamed_shards_equal_one_batched_rollout_per_shard(gen):
    """A slot starts the next attempt (of the next shard) as soon as its episode ends; each
    attempt's episode is still the one a plain batched rollout of its shard gives (actions,
    targets, sub-goal indices, goal conditions), and its frames digest the replay's."""
    import numpy as np

    queue = iter([0, 1, 2])
    ticks0 = gen.counts["ticks"]
    rolls = list(gen.stream("train", lambda in_flight: next(queue, None)))
    assert [r.shard for r in rolls] == [0, 1, 2]
    longest = []
    for r in rolls:
        tasks, plans, scene_idx, seeds = gen.sample_shard("train", r.shard)
        assert r.seeds == seeds and [t.to_json() for t in r.tasks] == [
            t.to_json() for t in tasks]
        ref = gen.expert.rollout(*gen.reset_shard(plans, scene_idx, seeds))
        longest.append(int(ref["length"].max()))
        np.testing.assert_array_equal(r.length, ref["length"])
        for b in range(CFG.batch):
            n = ref["length"][b]
            np.testing.assert_array_equal(r.actions[b], ref["actions"][b, :n])
            np.testing.assert_array_equal(r.targets[b], ref["targets"][b, :n])
            np.testing.assert_array_equal(r.subgoal_index[b], ref["subgoal_index"][b, :n])
        sat, tot = gen._goals(goals.TaskArrays.stack(tasks), ref["env_state"].pipeline_state)
        np.testing.assert_array_equal(r.goal_conditions, np.stack([sat, tot], 1))
    # the shards overlapped: fewer ticks than one rollout after another
    assert gen.counts["ticks"] - ticks0 < sum(longest)
    last = rolls[-1]
    ep = {"scene": last.tasks[0].scene, "reset_seed": last.seeds[0],
          "start_pose": [float(last.start_poses[0, 0]), float(last.start_poses[0, 1]),
                         float(np.degrees(last.start_poses[0, 2]))],
          "actions": last.actions[0].tolist(), "targets": last.targets[0].tolist()}
    _, digests = gen_mod.replay(gen, ep)
    assert digests == last.frame_digests[0]


def test_a_failed_shard_keeps_the_earlier_ones_and_a_rerun_resumes(tmp_path, gen,
                                                                    monkeypatch):
    """Shard k's host part runs beside shard k+1's rollout: when it fails, the shards already
    finished stay stored, the error reaches the caller, and a rerun completes the split."""
    import dataclasses

    cfg = dataclasses.replace(CFG, episodes={"train": 2 * CFG.batch, "valid_seen": 0,
                                             "valid_unseen": 0, "test_unseen": 0})
    monkeypatch.setattr(gen_mod, "Generator", lambda cfg, workers=0: gen)
    monkeypatch.setattr(gen, "cfg", cfg)  # the session generator, asked for two shards
    finish = gen.finish

    def failing_finish(r):
        if r.shard == 1:
            raise RuntimeError("labelling shard 1 failed")
        return finish(r)

    out = tmp_path / "store"
    monkeypatch.setattr(gen, "finish", failing_finish)
    with pytest.raises(RuntimeError, match="shard 1"):
        gen_mod.generate(cfg, out, progress=False)
    store = EpisodeStore.open(out)
    assert store.has_shard("train", 0) and not store.has_shard("train", 1)
    first = (out / "train" / "shard_00000.jsonl.gz").read_bytes()
    monkeypatch.setattr(gen, "finish", finish)
    summary = gen_mod.generate(cfg, out, progress=False)
    assert summary["train"]["episodes"] == 2 * CFG.batch
    # the resumed run finished and wrote one shard: its seconds per phase say so
    phases = summary["train"]["phase_seconds"]
    assert phases["finish"] > 0 and phases["write"] > 0
    assert (out / "train" / "shard_00000.jsonl.gz").read_bytes() == first
    assert len(EpisodeStore.open(out).load_split("train")) == 2 * CFG.batch


def test_a_plan_without_the_world_after_is_the_same_where_none_is_needed(gen):
    """A chunk of envs none of which picks something up after its next Put / Open skips the
    pre-render of the world after them (``_plan_one(with_after=False)``): the plan of such an
    env (view poses, pitches, distance field, sole flag) is the full plan, bit for bit. Inputs:
    the envs of two shards at every fourth tick of their rollouts."""
    import jax
    import numpy as np

    expert = gen.expert
    full = jax.jit(jax.vmap(expert._plan_one))
    before = jax.jit(jax.vmap(lambda e, p, s: expert._plan_one(e, p, s, with_after=False)))
    needs = jax.jit(jax.vmap(expert._needs_after))
    compared = needed = 0
    for shard in (0, 1):
        state, prog = gen.reset_shard(*gen.sample_shard("train", shard)[1:])
        es = expert.init(CFG.batch)
        for t in range(200):
            if t % 4 == 0:
                sim = state.pipeline_state
                need = np.asarray(needs(prog, es.ptr, sim))
                a, b = full(es, prog, sim), before(es, prog, sim)
                for f in ("goal", "dist", "pitch", "sole", "error"):
                    x, y = np.asarray(getattr(a, f)), np.asarray(getattr(b, f))
                    np.testing.assert_array_equal(x[~need], y[~need], err_msg=f)
                compared += int((~need & np.asarray(a.goal).any((1, 2, 3))).sum())
                needed += int(need.sum())
            if bool(np.all(np.asarray(state.done) > 0)):
                break
            state, es, _, _ = expert._tick(state, es, prog)
    assert compared >= 10 and needed >= 1, (compared, needed)



def test_stored_data_do_not_depend_on_workers_draw_ahead_or_slots(tmp_path, tiny_store, gen,
                                                                  monkeypatch):
    """What a seed stores (every shard's bytes, the manifest's checksums, failures.jsonl) is
    the same whether shards are drawn one ahead on a thread and finished in this process
    through as many env slots as a shard has attempts (the session's tiny store), or drawn 3
    ahead and finished in 2 worker processes, after a compile warm-up, through 6 slots (two
    splits, one shard each). The workers run jax on the CPU (on a GPU machine they would
    fight this process for the GPU's memory); this process's environment is as it was."""
    monkeypatch.setattr(gen_mod, "Generator", lambda cfg, workers=0: gen)
    monkeypatch.setattr(gen, "close", lambda: None)  # keeps the pool to look into it
    monkeypatch.setattr(gen, "workers", 2)
    before = os.environ.get("JAX_PLATFORMS")
    out = tmp_path / "store"
    try:
        summary = gen_mod.generate(CFG, out, progress=False, draw_ahead=3, slots=6)
        assert gen._pool is not None
        assert gen._submit(os.getenv, "JAX_PLATFORMS").result() == "cpu"
    finally:
        type(gen).close(gen)
    assert gen._pool is None and os.environ.get("JAX_PLATFORMS") == before
    assert summary["train"]["phase_seconds"]["warm_up"] > 0
    assert store_contents(out) == store_contents(tiny_store)
    assert len(store_contents(out)[2]) == 2
