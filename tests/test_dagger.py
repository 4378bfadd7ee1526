"""DAgger with the batched in-env expert: a beta = 1 round is the demonstrations, labels on the
learner's states are the expert's own plan from a reset to them, aggregated episodes replay
bit-exactly, unlabelled states are cut and counted, and a run resumed mid-round ends where an
uninterrupted one does.

One collector (``B`` envs over the tiny store's train tasks, 32x32 frames, a tiny model) is
compiled once for the module; the trainer runs reuse it."""

from __future__ import annotations

import json

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lacma_mjx.data import frames as fr
from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.rl import dagger as D
from lacma_mjx.rl import tasks as T
from lacma_mjx.rl.env import TaskEnv, TaskEnvConfig
from lacma_mjx.rl.policy import ActorCritic
from lacma_mjx.sim.actions import Action
from lacma_mjx.tasks import expert as X
from lacma_mjx.tasks import plan as planning
from conftest import B
from test_rl import rl_store, tiny_init  # noqa: F401  (session fixtures shared with test_rl)

MAX_STEPS = 64


@pytest.fixture(scope="module")
def collector(rl_store, tiny_generator, tiny_init):  # noqa: F811
    from train.checkpoints import load_model

    _, vocab, episodes = rl_store
    pool = T.build_pool(episodes, tiny_generator.scenes, vocab)
    env = TaskEnv(tiny_generator.env, pool, TaskEnvConfig(num_envs=B, max_steps=MAX_STEPS,
                                                          window=4, reset_slots=B))
    loaded = load_model(tiny_init)
    ac = ActorCritic(loaded.config)
    params = {"model": loaded.params, "value": ac.init_value(jax.random.PRNGKey(0))}
    return D.DaggerCollector(env, ac, episodes, unroll=8), params


@pytest.fixture(scope="module")
def learner_round(collector):
    """A round with beta 0.3 on every pool task: raw episodes, counts."""
    col, params = collector
    order = np.arange(col.env.pool.size)
    return col.collect(params, order, col.env.pool.size, 0.3, jax.random.PRNGKey(3))


def test_held_before_follows_pickups_and_puts():
    ops = [planning.Op(planning.NAV, 0), planning.Op(planning.ACT, 1, Action.PICKUP, 7),
           planning.Op(planning.NAV, 2), planning.Op(planning.ACT, 3, Action.PUT, 9),
           planning.Op(planning.STOP, 3, Action.STOP)]
    held = D.held_before(ops)
    assert held[:5].tolist() == [0, 0, 7, 7, 0] and held[5:].max() == 0
    assert D.beta_schedule(1.0, 0.5, 3) == [1.0, 0.5, 0.25]


def test_resume_op_points_at_the_walk_before_an_interaction():
    ops = [planning.Op(planning.NAV, 0), planning.Op(planning.ACT, 1, Action.OPEN, 3),
           planning.Op(planning.ACT, 1, Action.PICKUP, 4),
           planning.Op(planning.ACT, 1, Action.CLOSE, 3), planning.Op(planning.NAV, 2),
           planning.Op(planning.ACT, 3, Action.PUT, 5), planning.Op(planning.STOP, 3, 12)]
    prog = jax.tree_util.tree_map(lambda x: x[0], X.Program.stack([planning.ops_array(ops)]))
    got = [int(X.resume_op(prog, jnp.int32(k))) for k in range(5)]
    # GotoLocation 0 -> its walk; PickupObject 1 -> the walk before it; Goto 2 -> op 4;
    # PutObject 3 -> walk 4; every sub-goal done -> the final Stop
    assert got == [0, 0, 4, 4, 6]


def test_beta_one_reproduces_the_demonstrations(collector, rl_store):
    col, params = collector
    _, _, episodes = rl_store
    pool = col.env.pool
    order = np.arange(pool.size)
    raws, counts = col.collect(params, order, pool.size, 1.0, jax.random.PRNGKey(0))
    assert len(raws) == pool.size
    for raw in raws:
        src = episodes[int(pool.task_index[raw["row"]])]
        rec = D.episode_record(raw, src, "dagger_000", 0, 1.0)
        assert rec["actions"] == src["actions"] and rec["targets"] == src["targets"]
        assert rec["expert_actions"] == src["actions"]
        assert rec["subgoal_index"] == src["subgoal_index"]
        assert all(rec["expert_acted"]) and rec["end"] == "stop" and rec["success"]
        assert rec["unlabelled_reason"] is None
        assert rec["frames_sha256_all"] == src["frames_sha256_all"]
        for name in D.MA_SETS:
            assert rec["meta_actions"][name] == src["meta_actions"][name]
    assert counts["plans"] > 0


def test_labels_on_learner_states_are_the_experts_plan_from_that_state(
        collector, learner_round, tiny_generator):
    """Replay a stored learner episode to a state where the expert re-planned (in the
    generator's env, ``B`` lanes of it), restart a fresh expert there and compare its action
    with the stored label."""
    col, _ = collector
    raws, _ = learner_round
    pool = col.env.pool
    exp = tiny_generator.expert
    act = jax.jit(lambda sim, es, prog, op: exp.act(
        sim, exp.restart(es, prog, op, jnp.ones(B, bool)), prog, jnp.zeros(B, bool)))
    checked = 0
    for raw in raws:
        src = col.episodes[int(pool.task_index[raw["row"]])]
        rec = D.episode_record(raw, src, "dagger_000", 0, 0.3)
        ts = [] if rec is None else [t for t, r in enumerate(rec["expert_replanned"])
                                     if r and t > 0]
        if not ts:
            continue
        t = ts[-1]
        state = tiny_generator._reset(
            jnp.full(B, tiny_generator.names.index(src["scene"]), jnp.int32),
            jnp.stack([jax.random.PRNGKey(src["reset_seed"])] * B),
            jnp.asarray([src["start_pose"]] * B, jnp.float32))
        for a, c in zip(rec["actions"][:t], rec["targets"][:t]):
            state = tiny_generator._step(state, jnp.asarray([[a, c]] * B, jnp.int32))
        ep = int(pool.task_index[raw["row"]])
        prog = jax.tree_util.tree_map(lambda x: jnp.stack([x[ep]] * B), col.programs.prog)
        op = X.resume_op(jax.tree_util.tree_map(lambda x: x[0], prog),
                         jnp.int32(rec["tracked_subgoal"][t]))
        _, action, _ = act(state.pipeline_state, exp.init(B), prog, jnp.full(B, op))
        assert tuple(np.asarray(action)[0]) == (rec["expert_actions"][t],
                                                rec["expert_targets"][t]), (rec["episode_id"], t)
        checked += 1
        if checked == 2:
            break
    assert checked >= 1


def test_aggregated_episodes_replay_bit_exactly(collector, learner_round, rl_store,
                                               tiny_generator, tmp_path):
    """The stored episodes of a learner round round-trip through the store and replay in the
    store's env to exactly the frames the round saw (``frames_sha256_all`` is checked by the
    frame-cache build, which refuses any difference)."""
    col, _ = collector
    raws, counts = learner_round
    store, _, _ = rl_store
    pool = col.env.pool
    records = [D.episode_record(r, col.episodes[int(pool.task_index[r["row"]])],
                                "dagger_000", 0, 0.3) for r in raws]
    kept = [ep for ep in records if ep is not None]
    assert kept and all(ep["frames_sha256_all"] for ep in kept)
    # the learner acted and was labelled: some of its actions differ from the labels
    assert any(not all(ep["expert_acted"]) for ep in kept)
    out = EpisodeStore.create(tmp_path / "agg", store.config)
    out.write_shard("dagger_000", 0, kept)
    assert out.load_split("dagger_000") == json.loads(json.dumps(kept))
    cache = fr.ensure_frames(out, "dagger_000", batch_size=B, progress=False,
                             replayer=fr.Replayer.from_generator(tiny_generator))
    for ep in kept:
        assert cache.span(ep["episode_id"])[1] == len(ep["actions"])
    view = D.training_view(kept[0])
    assert view["actions"] == kept[0]["expert_actions"]
    assert view["subgoal_index"] == sorted(view["subgoal_index"])
    summary = D.round_summary(raws, records, counts, 0.3)
    assert summary["episodes"] == len(raws) == pool.size
    assert summary["labelled_steps"] == sum(len(ep["actions"]) for ep in kept)
    assert summary["expert_acted"] + summary["learner_acted"] == summary["labelled_steps"]
    assert sum(summary["unlabelled"].values()) == sum(r["reason"] is not None for r in raws)
    for r in raws:  # a cut episode keeps exactly the states before its first unlabelled one
        assert (r["end"] == "cut") == (r["reason"] is not None)


def test_unrecoverable_states_are_named(collector, tiny_generator):
    """Hand-made states: the plan holds an object the agent put down (lost), the agent holds
    one the plan does not, the expert's planning failed."""
    col, _ = collector
    env = col.env
    dev = jax.devices()[0]  # the collector's compiled reset (committed input, as it takes)
    state = col._reset(jax.device_put(jnp.arange(env.pool.size, dtype=jnp.int32), dev))[0]
    world = state.pipeline_state.world
    ep = env.pool.task_index[state.info["task"]]
    held = np.asarray(col.programs.held)[np.asarray(ep)]
    after_pickup = jnp.asarray([int(np.argmax(h > 0)) for h in held], jnp.int32)
    es = col.expert.init(B)
    assert np.all(np.asarray(col._unrecoverable(es, world, ep)) == D.OK)
    lost = col._unrecoverable(es.replace(ptr=after_pickup), world, ep)
    assert np.all(np.asarray(lost) == D.LOST)
    some_object = jnp.full(B, X.OBJ0, jnp.int32)
    wrong = col._unrecoverable(es, world.replace(held=some_object), ep)
    assert np.all(np.asarray(wrong) == D.WRONG_HELD)
    no_pose = col._unrecoverable(es.replace(error=jnp.full(B, X.NO_VIEW_POSE)), world, ep)
    assert np.all(np.asarray(no_pose) == D.NO_VIEW_POSE)
    assert D.REASONS[D.LOST].startswith("lost")


DAGGER_SETS = {"rounds": "1", "episodes_per_round": str(B), "epochs": "2", "batch_size": "4",
               "warmup_steps": "2", "log_every": "1", "unroll": "8", "env.num_envs": str(B),
               "env.max_steps": str(MAX_STEPS), "env.window": "4", "env.reset_slots": str(B)}


def test_resume_mid_round_ends_where_an_uninterrupted_run_does(collector, tiny_data, tiny_init,
                                                               tiny_generator, tmp_path):
    from train import dagger as TD
    from train.checkpoints import load_model
    from train.runs import Interrupted

    col, _ = collector
    cfg = TD.make_config("cpu", DAGGER_SETS, data=str(tiny_data), init=str(tiny_init))
    parts = TD.build_parts(cfg, collector=col,
                           replayer=fr.Replayer.from_generator(tiny_generator))
    full = TD.dagger(cfg, tmp_path / "full", progress=False, evaluate=False, parts=parts)
    with pytest.raises(Interrupted):
        TD.dagger(cfg, tmp_path / "cut", progress=False, evaluate=False, parts=parts,
                  stop_after_steps=1)
    resumed = TD.dagger(cfg, tmp_path / "cut", resume=True, progress=False, evaluate=False,
                        parts=parts)
    a = load_model(tmp_path / "full" / "model_dagger").params
    b = load_model(tmp_path / "cut" / "model_dagger").params
    for x, y in zip(jax.tree_util.tree_leaves(a), jax.tree_util.tree_leaves(b)):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))
    def counts(summary):  # the round's summary without its timings
        return {k: v for k, v in summary.items() if not k.endswith("_s")}

    c0 = full["rounds"]["0"]["collect"]
    assert counts(c0) == counts(resumed["rounds"]["0"]["collect"])
    assert c0["episodes"] == B and full["done"] and resumed["done"]
    steps = full["rounds"]["0"]["train"]["optimizer_steps"]
    assert steps == resumed["rounds"]["0"]["train"]["optimizer_steps"] > 1
    stored = [EpisodeStore.open(tmp_path / d / "store").load_split("dagger_000")
              for d in ("full", "cut")]
    assert stored[0] == stored[1]
    md = (tmp_path / "full" / "results.md").read_text()
    assert "| 1 | 0.5 |" in md
    # a resume with another config is refused, naming the key
    other = TD.make_config("cpu", {**DAGGER_SETS, "beta": "0.9"}, data=str(tiny_data),
                           init=str(tiny_init))
    from train.runs import RunError
    with pytest.raises(RunError, match="beta"):
        TD.dagger(other, tmp_path / "full", resume=True, progress=False, evaluate=False,
                  parts=parts)


def test_cli_errors_exit_2_with_the_problem_named(tiny_store, tiny_init, tmp_path, capsys):
    from train import dagger as TD

    base = ["--out", str(tmp_path), "--no-progress", "--compile-cache", ""]
    assert TD.main(["--data", str(tmp_path / "none"), "--init", str(tiny_init), *base]) == 2
    assert "no dataset" in capsys.readouterr().err
    assert TD.main(["--data", str(tiny_store), *base]) == 2
    assert "--init is required" in capsys.readouterr().err
    assert TD.main(["--data", str(tiny_store), "--init", str(tiny_init), "--set", "rounds=0",
                    *base]) == 2
    assert "rounds" in capsys.readouterr().err
    assert TD.main(["--data", str(tiny_store), "--init", str(tiny_init), "--set",
                    "env.bogus=1", *base]) == 2
    assert "env.bogus" in capsys.readouterr().err
    assert TD.main(["--data", str(tiny_store), "--init", str(tmp_path / "no_model"),
                    "--set", "beta=0.5", *base]) == 2
    assert "model" in capsys.readouterr().err
