"""Closed-loop evaluation: metrics (hand-worked), the obstruction fix, the expert / random /
model agents through the evaluation path, the model's history window, the CLI (outputs,
determinism, resume, refusals).

Runs on the session's tiny store (4 train + 2 valid_unseen episodes, 32x32 camera) in the
session generator's env (its batched step and expert are compiled for 4 envs, so every
rollout here uses batch_size 4: valid_unseen's 2 episodes are a padded chunk).
"""

from __future__ import annotations

import json
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.data.vocab import GOAL, INSTR, STOP, Vocab
from lacma_mjx.eval import metrics
from lacma_mjx.eval import rollout as ro
from lacma_mjx.model import LacmaModel, init_params, make_dummy_batch, model_preset
from lacma_mjx.sim.actions import Action, Failure
from train import evaluate
from train.checkpoints import export_model, load_model

B = 4  # envs per chunk: the session generator's compiled batch
TINY_MODEL = dict(d_model=32, num_heads=2, ff_dim=32, contrastive_dim=16, cnn_channels=(8, 8, 8),
                  cnn_out_channels=4, norm_groups=4, seg_embed_dim=4, image_size=32)
WINDOW = 4  # the model agent's history window in every test (one compile)


def rec(task_type, success, sat, tot, steps, lstar, failures=0):
    return {"episode_id": f"e{steps}-{lstar}", "task_type": task_type, "success": success,
            "goal_conditions": [sat, tot], "steps": steps, "expert_length": lstar,
            "failures": failures}


# ------------------------------------------------------------------ metrics (no env)

SIMPLE, CLEAN = "pick_and_place_simple", "pick_clean_then_place_in_recep"
HAND = [rec(CLEAN, True, 3, 3, 40, 20),   # success on a path twice the expert's: s = 0.5
        rec(SIMPLE, True, 1, 1, 10, 10),  # success on the expert's path: s = 1
        rec(SIMPLE, False, 0, 1, 50, 20),
        rec(CLEAN, False, 2, 3, 10, 30, failures=4)]  # 2 of 3 conditions, a short path


def test_metrics_hand_worked():
    s = metrics.summarize(HAND)
    o = s["overall"]
    assert o["episodes"] == 4 and o["sr"] == pytest.approx(0.5)
    # micro: (3 + 1 + 0 + 2) / (3 + 1 + 1 + 3); the mean of per-episode ratios would be 2/3
    assert o["gc"] == pytest.approx(6 / 8) and o["goal_conditions"] == [6, 8]
    # sum(s * L*) / sum(L*): (0.5 * 20 + 1 * 10) / 80
    assert o["plw_sr"] == pytest.approx(20 / 80)
    # GC ratios 1, 1, 0, 2/3 with weights 0.5, 1, 0.4, 1: (10 + 10 + 0 + 20) / 80
    assert o["plw_gc"] == pytest.approx(40 / 80)
    assert o["mean_steps"] == pytest.approx(27.5) and o["mean_failures"] == pytest.approx(1.0)
    by = s["by_task_type"]
    assert list(by) == [SIMPLE, CLEAN]  # ALFRED's order, not the records'
    assert by[SIMPLE]["sr"] == pytest.approx(0.5) and by[SIMPLE]["gc"] == pytest.approx(0.5)
    assert by[SIMPLE]["plw_sr"] == pytest.approx(10 / 30)
    assert by[CLEAN]["gc"] == pytest.approx(5 / 6) and by[CLEAN]["plw_sr"] == pytest.approx(0.2)
    assert by[CLEAN]["plw_gc"] == pytest.approx((10 + 20) / 50)
    table = metrics.markdown_table(s, "hand")
    assert "| pick_and_place_simple | 2 | 50.0 | 50.0 | 33.3 | 33.3 |" in table
    assert "| **overall** | 4 | 50.0 | 75.0 | 25.0 | 50.0 |" in table


def test_metric_edge_cases():
    assert metrics.path_weight(10, 5) == 1.0 and metrics.path_weight(10, 40) == 0.25
    assert metrics.aggregate([])["episodes"] == 0
    one = metrics.episode_scores(rec(SIMPLE, True, 1, 1, 30, 10))
    assert one == pytest.approx({"sr": 1.0, "gc": 1.0, "plw_sr": 1 / 3, "plw_gc": 1 / 3})


def test_obstruction_fix_on_constructed_logits():
    logits = np.zeros((4, 13), np.float32)
    logits[:, Action.MOVE_AHEAD] = 5.0
    logits[0, Action.ROTATE_LEFT], logits[0, Action.ROTATE_RIGHT] = 2.0, 1.0
    logits[1, Action.ROTATE_LEFT], logits[1, Action.ROTATE_RIGHT] = 1.0, 3.0
    logits[2, Action.ROTATE_LEFT] = logits[2, Action.ROTATE_RIGHT] = 1.0  # tie -> right (E.T.)
    pred = np.array([0, 0, 0, 0])
    last_action = np.array([0, 0, 0, 0])
    blocked = np.array([Failure.BLOCKED] * 3 + [Failure.NONE])  # env 3's move succeeded
    out = ro.obstruction_fix(logits, pred, last_action, blocked)
    assert out.tolist() == [Action.ROTATE_LEFT, Action.ROTATE_RIGHT, Action.ROTATE_RIGHT, 0]
    # only a predicted MoveAhead after a failed MoveAhead is replaced
    assert ro.obstruction_fix(logits, np.array([5, 12, 0, 0]), np.array([0, 0, 5, -1]),
                              np.full(4, Failure.BLOCKED)).tolist() == [5, 12, 0, 0]
    jx = ro.obstruction_fix(jnp.asarray(logits), jnp.asarray(pred), jnp.asarray(last_action),
                            jnp.asarray(blocked))
    assert np.asarray(jx).tolist() == out.tolist()


# ------------------------------------------------------------------ env, store, model


@pytest.fixture(scope="module")
def ctx(eval_ctx):
    return eval_ctx


@pytest.fixture(scope="module")
def store(tiny_store):
    return EpisodeStore.open(tiny_store)


@pytest.fixture(scope="module")
def vocab(tiny_store):
    return Vocab.from_json(json.loads((tiny_store / "vocab.json").read_text()))


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory, vocab):
    """A freshly initialised tiny model exported like train.imitate's ``model_finetune``."""
    cfg = model_preset("cpu", vocab_size=len(vocab), **TINY_MODEL)
    batch = make_dummy_batch(cfg, 1, 4, 16, 2, np.random.default_rng(0))
    params = init_params(cfg, jax.random.PRNGKey(0), batch,
                         compiler_options={"xla_backend_optimization_level": 0})
    run = tmp_path_factory.mktemp("run")
    export_model(run / "model_finetune", params, cfg, vocab, "paper", {"test": True})
    return run


@pytest.fixture
def cli(evaluate_cli):
    return evaluate_cli


# ------------------------------------------------------------------ expert and random agents


def test_expert_reproduces_the_demonstrations(ctx, store):
    eps = store.load_split("train")
    records, skipped = ro.evaluate_episodes(ctx, ro.ExpertAgent(), eps, batch_size=B)
    assert not skipped and [r["episode_id"] for r in records] == [e["episode_id"] for e in eps]
    assert metrics.summarize(records)["overall"]["sr"] >= 0.99
    for r, ep in zip(records, eps):
        assert r["success"] and r["goal_conditions"] == ep["goal_conditions"]
        assert r["steps"] == r["expert_length"] == len(ep["actions"]) and r["end"] == "stop"
        assert r["actions"] == ep["actions"] and r["targets"] == ep["targets"]
        # the path: the start pose, then the pose after every action
        assert len(r["path"]) == r["steps"] + 1 and r["trace"] == {}
        np.testing.assert_allclose(r["path"][0][:2], ep["start_pose"][:2], atol=2e-3)
        moves = sum(a == Action.MOVE_AHEAD for a in ep["actions"])
        travelled = np.abs(np.diff(np.asarray(r["path"])[:, :2], axis=0)).sum()
        assert travelled <= 0.25 * moves + 1e-2  # no step moves more than 0.25 m
        turns = np.diff(np.asarray(r["path"])[:, 2])
        rotated = [a in (Action.ROTATE_LEFT, Action.ROTATE_RIGHT) for a in ep["actions"]]
        assert np.all((np.abs((turns + 180) % 360 - 180) > 45) == rotated)
    # replaying the stored actions walks the same path as the re-planned expert
    replayed, _ = ro.evaluate_episodes(ctx, ro.ReplayAgent(), eps, batch_size=B)
    for r, q in zip(records, replayed):
        assert q["success"] and q["actions"] == r["actions"] and q["end"] == "stop"
        np.testing.assert_allclose(q["path"], r["path"], atol=1e-3)


def test_expert_through_the_cli(cli, tmp_path, store, capsys):
    assert cli("--agent", "expert", "--split", "valid_unseen", "--out", tmp_path) == 0
    doc = json.loads((tmp_path / "valid_unseen_expert.json").read_text())
    assert doc["summary"]["overall"]["sr"] >= 0.99 and doc["summary"]["overall"]["episodes"] == 2
    assert doc["summary"]["overall"]["plw_sr"] == pytest.approx(1.0)
    stored = {e["episode_id"]: e for e in store.load_split("valid_unseen")}
    assert all(r["actions"] == stored[r["episode_id"]]["actions"] for r in doc["records"])
    assert "| **overall** | 2 | 100.0 | 100.0 | 100.0 | 100.0 |" in (
        tmp_path / "valid_unseen_expert.md").read_text()
    assert not (tmp_path / "valid_unseen_expert.partial.jsonl").exists()
    assert "**overall**" in capsys.readouterr().out


def test_random_agent_is_the_floor_and_seeded(ctx, store):
    eps = store.load_split("train")
    a, _ = ro.evaluate_episodes(ctx, ro.RandomAgent(seed=1), eps, batch_size=B, max_steps=40)
    b, _ = ro.evaluate_episodes(ctx, ro.RandomAgent(seed=1), eps, batch_size=B, max_steps=40)
    c, _ = ro.evaluate_episodes(ctx, ro.RandomAgent(seed=2), eps, batch_size=B, max_steps=40)
    assert a == b and [r["actions"] for r in a] != [r["actions"] for r in c]
    assert metrics.summarize(a)["overall"]["sr"] <= 0.25
    for r in a:
        assert 1 <= r["steps"] <= 40 and len(r["actions"]) == r["steps"]
        assert r["end"] in ("stop", "max_failures", "max_steps")
        assert (r["end"] == "stop") == (r["actions"][-1] == Action.STOP)
        assert (r["end"] == "max_failures") == (r["failures"] >= 10)


# ------------------------------------------------------------------ the model agent


def test_language_modes(store, vocab):
    ep = store.load_split("valid_unseen")[0]
    ids, instr, k = ro.encode_episode_language(vocab, ep, "first")
    assert k == 0 and len(instr) == len(ep["subgoals"])
    ids_h, _, kh = ro.encode_episode_language(vocab, ep, "held_out")
    assert ep["annotations"][kh]["held_out"]
    goal, no_instr, _ = ro.encode_episode_language(vocab, ep, "goal_only")
    assert len(no_instr) == 0 and vocab.id(INSTR) not in goal.tolist()
    assert goal.tolist()[-2:] == [vocab.id(GOAL), vocab.id(STOP)]
    assert goal.tolist()[:-1] == ids.tolist()[:len(goal) - 1]  # the same goal text
    bare = {**ep, "annotations": [a for a in ep["annotations"] if not a["held_out"]]}
    assert ro.select_annotation(bare, "held_out") == (None, "no held-out annotation")


def test_model_history_window_matches_the_model(ctx, store, model_dir, monkeypatch):
    """The agent's buffer gives the logits of the model run on the same frames and previous
    actions: with frame embeddings cached and a window sliding after WINDOW steps, and with
    raw frames, a longer window and the model run on growing spans (2, 4, 8) of it."""
    monkeypatch.setattr(ro, "MIN_SPAN", 2)
    lm = load_model(model_dir)
    eps = store.load_split("train")
    agents = [ro.ModelAgent(lm, window=WINDOW), ro.ModelAgent(lm, window=8, cache_frames=False)]
    state = ctx.reset_episodes(eps)
    for ag in agents:
        ag.prepare(ctx, eps, max_steps=50)
        ag.begin(ctx, eps, state)
    obs, chosen, logits = [], [[], []], [[], []]
    n = WINDOW + 3
    for t in range(n):
        obs.append(jax.tree_util.tree_map(np.asarray, state.obs))
        for i, ag in enumerate(agents):
            chosen[i].append(np.asarray(ag.step(ctx, state, t)[1])[:, 0])
            logits[i].append(np.asarray(ag.last_logits))
        # drive the env with the expert's actions (long enough, different frames)
        state = ctx.step(state, jnp.asarray([[ep["actions"][t], ep["targets"][t]] for ep in eps],
                                            jnp.int32))
    apply = jax.jit(lambda p, b: LacmaModel(lm.config).apply({"params": p}, b, train=False))
    for i, window in enumerate((WINDOW, 8)):
        for t in (2, n - 1):  # (agent 0: before and after its window filled up)
            steps = list(range(max(0, t - window + 1), t + 1))
            pad = [steps[0]] * (8 - len(steps))  # masked padding steps after the real ones
            batch = dict(agents[i]._lang_dev)
            for key, name in (("rgb", "rgb"), ("depth", "depth"), ("seg", "class")):
                batch[key] = np.stack([obs[s][name] for s in steps + pad], 1)
            batch["depth"] = batch["depth"].astype(np.float16)
            batch["actions"] = np.stack([chosen[i][s] for s in steps + pad], 1).astype(np.int32)
            batch["step_mask"] = np.arange(8)[None].repeat(len(eps), 0) < len(steps)
            out = apply(lm.params, batch)
            np.testing.assert_allclose(np.asarray(out["action_logits"][:, len(steps) - 1]),
                                       logits[i][t], rtol=1e-4, atol=1e-4)


def test_model_agent_cli_end_to_end_and_deterministic(cli, tmp_path, model_dir, store):
    args = ("--model", model_dir, "--split", "valid_unseen", "--max-steps", 30,
            "--window", WINDOW)
    assert cli(*args, "--out", tmp_path / "a") == 0
    assert cli(*args, "--out", tmp_path / "b") == 0
    a = json.loads((tmp_path / "a" / "valid_unseen_model.json").read_text())
    b = json.loads((tmp_path / "b" / "valid_unseen_model.json").read_text())
    assert a["records"] == b["records"] and a["summary"] == b["summary"]
    assert a["config"]["agent"]["window"] == WINDOW and a["model_path"].endswith(model_dir.name)
    assert len(a["records"]) == 2 and a["timing"]["episodes_per_s"] > 0
    stored = {e["episode_id"]: e for e in store.load_split("valid_unseen")}
    for r in a["records"]:
        assert 1 <= r["steps"] <= 30 and r["annotation"] == 0 and r["language"] == "first"
        # per-step traces: the predicted meta-action and the retrieved step instruction
        n_instr = len(stored[r["episode_id"]]["annotations"][0]["instructions"])
        assert len(r["trace"]["ma"]) == len(r["trace"]["retrieved"]) == r["steps"]
        assert all(0 <= m < 10 for m in r["trace"]["ma"])
        assert all(0 <= k < n_instr for k in r["trace"]["retrieved"])
        assert len(r["path"]) == r["steps"] + 1
    assert "**overall**" in (tmp_path / "a" / "valid_unseen_model.md").read_text()
    # the default output directory is beside the model
    assert cli(*args) == 0 and (model_dir / "eval" / "valid_unseen_model.json").exists()


def test_resume_skips_finished_episodes(cli, tmp_path, monkeypatch):
    args = ("--agent", "random", "--split", "train", "--max-steps", 25, "--seed", 3,
            "--out", tmp_path)
    assert cli(*args) == 0
    full = json.loads((tmp_path / "train_random.json").read_text())
    # an interrupted run: the header and the records of two episodes, a torn third line
    partial = tmp_path / "train_random.partial.jsonl"
    lines = [json.dumps({"config": full["config"]})] + [json.dumps(r) for r in full["records"][:2]]
    partial.write_text("\n".join(lines) + "\n{\"episode_id\": \"tr")
    (tmp_path / "train_random.json").unlink()
    ran = []
    real = ro.run_chunk

    def spy(ctx, agent, episodes, *a, **k):
        ran.extend(ep["episode_id"] for ep in episodes)
        return real(ctx, agent, episodes, *a, **k)

    monkeypatch.setattr(ro, "run_chunk", spy)
    assert cli(*args) == 2  # an unfinished run is not silently restarted
    assert cli(*args, "--resume") == 0
    done = {r["episode_id"] for r in full["records"][:2]}
    assert sorted(ran) == sorted(r["episode_id"] for r in full["records"][2:])
    assert not done & set(ran)
    resumed = json.loads((tmp_path / "train_random.json").read_text())
    # per-episode seeding: the resumed episodes (other chunk mates) give the same records
    assert resumed["records"] == full["records"] and resumed["summary"] == full["summary"]
    assert not partial.exists()
    # a finished evaluation resumes to itself without running anything
    ran.clear()
    assert cli(*args, "--resume") == 0 and ran == []


def test_sigterm_keeps_the_finished_chunks_for_resume(cli, tmp_path, monkeypatch, capsys):
    """A job stopped by SIGTERM after its first chunk exits 130 with that chunk saved, and
    ``--resume`` finishes it with the records of an uninterrupted run."""
    import os
    import signal

    args = ("--agent", "random", "--split", "valid_unseen", "--max-steps", 8, "--seed", 5,
            "--batch-size", 1)
    assert cli(*args, "--out", tmp_path / "straight") == 0
    full = json.loads((tmp_path / "straight" / "valid_unseen_random.json").read_text())
    assert len(full["records"]) >= 2
    real, calls = ro.run_chunk, []

    def stopped_after_the_first(*a, **k):
        if calls:
            os.kill(os.getpid(), signal.SIGTERM)
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(ro, "run_chunk", stopped_after_the_first)
    assert cli(*args, "--out", tmp_path / "cut") == 130
    assert "--resume" in capsys.readouterr().err
    partial = tmp_path / "cut" / "valid_unseen_random.partial.jsonl"
    assert len(partial.read_text().splitlines()) == 2  # the config and the first episode
    assert signal.getsignal(signal.SIGTERM) is not signal.default_int_handler
    monkeypatch.setattr(ro, "run_chunk", real)
    assert cli(*args, "--out", tmp_path / "cut", "--resume") == 0
    resumed = json.loads((tmp_path / "cut" / "valid_unseen_random.json").read_text())
    assert resumed["records"] == full["records"]


def test_resume_refuses_another_config(cli, tmp_path, capsys):
    args = ("--agent", "random", "--split", "valid_unseen", "--max-steps", 5, "--out", tmp_path)
    assert cli(*args, "--seed", 1) == 0
    capsys.readouterr()
    assert cli(*args, "--seed", 2, "--resume") == 2
    err = capsys.readouterr().err
    assert "another evaluation config" in err and "seed" in err
    assert cli(*args, "--seed", 2, "--overwrite") == 0


# ------------------------------------------------------------------ refusals


def _export_variant(path: pathlib.Path, model_dir: pathlib.Path, **kw) -> pathlib.Path:
    lm = load_model(model_dir)
    cfg = lm.config if "image_size" not in kw else model_preset(
        "cpu", vocab_size=lm.config.vocab_size, **{**TINY_MODEL, **kw})
    return export_model(path, lm.params, cfg, kw.get("vocab", lm.vocab), "paper")


@pytest.mark.parametrize("case, match", [
    ("split", "has no split 'bogus'; it has train, valid_unseen"),
    ("dataset", "no dataset at"),
    ("export", "no exported model"),
    ("vocab", "does not match the dataset's vocabulary"),
    ("image", "image_size 64"),
])
def test_errors_name_the_problem(case, match, cli, tmp_path, model_dir, capsys):
    args = ["--model", model_dir, "--split", "valid_unseen", "--out", tmp_path / "o"]
    if case == "split":
        args[3] = "bogus"
    elif case == "dataset":
        args += ["--data", tmp_path / "nowhere"]
    elif case == "export":
        (tmp_path / "empty").mkdir()
        args[1] = tmp_path / "empty"
    elif case == "vocab":
        other = Vocab.from_words(["apple", "fridge"])
        args[1] = _export_variant(tmp_path / "m", model_dir, vocab=other)
    elif case == "image":
        args[1] = _export_variant(tmp_path / "m", model_dir, image_size=64)
    assert cli(*args) == 2
    assert match in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_target_rule_reaches_the_env_and_names_the_output(monkeypatch, ctx, tiny_store,
                                                           tmp_path):
    """--target-rule alfred builds the env with ALFRED's rule, is part of the config (a
    resume compares it) and of the output name; an unknown rule is refused by argparse."""
    asked = []
    monkeypatch.setattr(evaluate, "build_eval_env",
                        lambda store, max_steps, rule="pixels": asked.append(rule) or ctx)
    argv = ["--data", str(tiny_store), "--batch-size", str(B), "--no-progress", "--agent",
            "random", "--split", "valid_unseen", "--max-steps", "5", "--out", str(tmp_path)]
    assert evaluate.main(argv + ["--target-rule", "alfred"]) == 0
    doc = json.loads((tmp_path / "valid_unseen_random_alfred.json").read_text())
    assert asked == ["alfred"] and doc["config"]["target_rule"] == "alfred"
    assert evaluate.main(argv) == 0 and asked[-1] == "pixels"
    assert (tmp_path / "valid_unseen_random.json").exists()
    with pytest.raises(SystemExit):
        evaluate.main(argv + ["--target-rule", "nearest"])
