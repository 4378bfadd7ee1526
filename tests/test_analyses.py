"""The paper's analyses: fidelity metrics (hand-worked PC / LS / CLS), the retrieval probe and
its recall on constructed features, perturbations on constructed episodes and a tiny model,
and ``python -m train.analyze`` end to end on the session's tiny store (every subcommand and
its refusals).

Model runs share one compile per batch shape (batch 4, the tiny model); rollouts run in the
session generator's env (4 envs), as in tests/test_evaluate.py.
"""

from __future__ import annotations

import dataclasses
import json
import math

import jax
import numpy as np
import pytest

from lacma_mjx.data.batches import ImitationDataset
from lacma_mjx.data.vocab import Vocab
from lacma_mjx.eval import analyses as an
from lacma_mjx.model import init_params, make_dummy_batch, model_preset
from lacma_mjx.model.transformer import LanguageEncoder
from train import analyze, evaluate
from train.checkpoints import export_model, load_model

B = 4  # envs per chunk / episodes per model call: the session's compiled batch
TINY_MODEL = dict(d_model=32, num_heads=2, ff_dim=32, contrastive_dim=16, cnn_channels=(8, 8, 8),
                  cnn_out_channels=4, norm_groups=4, seg_embed_dim=4, image_size=32)
D = an.DEFAULT_D_TH
LINE = np.array([[0.0, 0.0], [0.25, 0.0], [0.5, 0.0], [0.75, 0.0], [1.0, 0.0]])  # 1 m, 5 nodes


# ------------------------------------------------------------------ fidelity (hand-worked)


def test_identical_path_scores_one():
    assert an.path_coverage(LINE, LINE) == 1.0
    assert an.length_score(LINE, LINE) == 1.0 and an.cls_score(LINE, LINE) == 1.0


def test_offset_path():
    """Every reference node is d = 0.1 m from its copy (the next node is farther): PC =
    exp(-d / d_th); both paths are 1 m, so EPL = PC, LS = PC / (PC + 1 - PC) = PC, CLS = PC^2."""
    off = LINE + [0.0, 0.1]
    pc = math.exp(-0.1 / D)
    assert an.path_coverage(off, LINE) == pytest.approx(pc)
    assert an.length_score(off, LINE) == pytest.approx(pc)
    assert an.cls_score(off, LINE) == pytest.approx(pc ** 2)
    assert an.path_coverage(off, LINE, d_th=1.0) == pytest.approx(math.exp(-0.1))


def test_path_twice_as_long():
    """Out and back along the reference: PC = 1, EPL = 1 m, PL(P) = 2 m -> LS = 1 / (1 + 1)."""
    back = np.concatenate([LINE, LINE[::-1][1:]])
    assert an.path_length(back) == pytest.approx(2.0)
    assert an.path_coverage(back, LINE) == 1.0
    assert an.length_score(back, LINE) == pytest.approx(0.5)
    assert an.cls_score(back, LINE) == pytest.approx(0.5)


def test_half_path():
    """The first 0.5 m only: the last two reference nodes are 0.25 and 0.5 m from P."""
    half = LINE[:3]
    pc = (3 + math.exp(-0.25 / D) + math.exp(-0.5 / D)) / 5
    assert an.path_coverage(half, LINE) == pytest.approx(pc)
    epl = pc * 1.0
    assert an.length_score(half, LINE) == pytest.approx(epl / (epl + abs(epl - 0.5)))
    # PC is not symmetric: every node of the half path lies on the full one
    assert an.path_coverage(LINE, half) == 1.0


def test_repeated_positions_count_once_and_yaw_is_ignored():
    """Rotations at the start (same xy, other yaw) are one node: PC of a path that never
    leaves the start against start + one step is (1 + exp(-0.25 / d_th)) / 2, not
    (4 + exp(...)) / 5."""
    ref = [[0, 0, 0], [0, 0, 90], [0, 0, 180], [0, 0, 270], [0.25, 0, 270]]
    assert an.dedupe_path(ref).tolist() == [[0, 0], [0.25, 0]]
    assert an.path_coverage([[0, 0, 0]], ref) == pytest.approx((1 + math.exp(-0.25 / D)) / 2)
    assert an.path_length(an.dedupe_path(ref)) == pytest.approx(0.25)
    # a revisit is kept (it is not consecutive)
    assert len(an.dedupe_path([[0, 0], [1, 0], [0, 0]])) == 3


def test_zero_length_paths():
    still = [[0.0, 0.0], [0.0, 0.0]]
    # neither moves: lengths agree (0/0 -> LS 1)
    assert an.length_score(still, still) == 1.0 and an.cls_score(still, still) == 1.0
    # the reference stays, the agent walks 1 m: EPL = 0 -> LS = 0 / (0 + 1)
    assert an.path_coverage(LINE, still) == 1.0 and an.length_score(LINE, still) == 0.0
    # the agent stays, the reference walks: LS = EPL / (EPL + EPL) = 1/2
    assert an.length_score(still, LINE) == pytest.approx(0.5)
    with pytest.raises(an.AnalysisError, match="non-empty"):
        an.path_coverage([], LINE)
    with pytest.raises(an.AnalysisError, match="d_th"):
        an.path_coverage(LINE, LINE, d_th=0)


def _rec(eid, task_type, path):
    return {"episode_id": eid, "task_type": task_type, "success": True,
            "path": [[x, y, 0.0] for x, y in path]}


def test_fidelity_means_per_task_type():
    simple, clean = "pick_and_place_simple", "pick_clean_then_place_in_recep"
    back = np.concatenate([LINE, LINE[::-1][1:]]).tolist()
    refs = [_rec(e, t, LINE.tolist()) for e, t in (("a", clean), ("b", simple), ("c", simple))]
    recs = [_rec("a", clean, LINE.tolist()), _rec("b", simple, back), _rec("c", simple, LINE)]
    res = an.fidelity(recs, refs[::-1])  # matched by id, not by order
    assert list(res["by_task_type"]) == [simple, clean]  # ALFRED's order
    s = res["by_task_type"][simple]
    assert s["episodes"] == 2 and s["pc"] == 1.0 and s["ls"] == pytest.approx(0.75)
    assert s["cls"] == pytest.approx(0.75) and s["pl"] == pytest.approx(1.5)
    assert res["overall"]["cls"] == pytest.approx((1 + 0.5 + 1) / 3)
    assert res["overall"]["ref_pl"] == pytest.approx(1.0)
    assert [r["episode_id"] for r in res["episodes"]] == ["a", "b", "c"]
    with pytest.raises(an.AnalysisError, match="no reference path"):
        an.fidelity(recs, refs[:1])
    with pytest.raises(an.AnalysisError, match="has no 'path'"):
        an.fidelity([{"episode_id": "a", "task_type": clean}], refs)


# ------------------------------------------------------------------ retrieval (constructed)


def _unit(x):
    return (x / np.linalg.norm(x, axis=-1, keepdims=True)).astype(np.float32)


def _feats(z_v, z_w_table, steps_per_instr, episode=None, annotation=None):
    ids = np.repeat(np.arange(len(z_w_table)), steps_per_instr)
    ep = ids if episode is None else np.asarray(episode)
    ann = np.zeros_like(ids) if annotation is None else np.asarray(annotation)
    return an.ProbeFeatures(np.asarray(z_v, np.float32), z_w_table[ids], ids, ep, ann)


IDENTITY = an.LinearProbe(np.eye(32, dtype=np.float32), np.zeros(32, np.float32))


def test_recall_of_aligned_and_of_random_features():
    rng = np.random.default_rng(0)
    table = _unit(rng.normal(size=(400, 32)))
    ids = np.repeat(np.arange(400), 5)
    aligned = an.retrieval_recall(IDENTITY, _feats(table[ids], table, 5), (100, 1000))
    assert aligned["100"]["r@1"] == 1.0 and aligned["100"]["effective_mean"] == 100
    # 1,000 asked, 400 distinct instructions: all 400 are ranked, and that is what it says
    assert aligned["1000"]["requested"] == 1000
    assert aligned["1000"]["effective_min"] == aligned["1000"]["effective_max"] == 400
    assert aligned["1000"]["r@1"] == 1.0 and aligned["1000"]["instructions"] == 400
    noise = _feats(rng.normal(size=(2000, 32)), table, 5)
    rand = an.retrieval_recall(IDENTITY, noise, (100,), ks=(1, 5), seed=1)["100"]
    assert rand["queries"] == 2000
    assert rand["r@1"] == pytest.approx(1 / 100, abs=0.01)
    assert rand["r@5"] == pytest.approx(5 / 100, abs=0.02)
    assert an.retrieval_recall(IDENTITY, noise, (100,), seed=1) == {"100": rand}
    assert an.retrieval_recall(IDENTITY, noise, (100,), seed=2) != {"100": rand}
    # a pool of one is the positive alone
    assert an.retrieval_recall(IDENTITY, noise, (1,))["1"]["r@1"] == 1.0


def test_recall_leaves_out_the_episodes_other_annotations_and_ties_count_against():
    """2 episodes x 2 annotations x 2 sub-goals. Annotation 1 of episode 0 repeats annotation
    0's vectors exactly: as negatives they would tie with the positive; they are left out, so
    a query of episode 0 ranks among its other sub-goal + episode 1's 4 instructions."""
    rng = np.random.default_rng(3)
    base = _unit(rng.normal(size=(6, 32)))
    table = base[[0, 1, 0, 1, 2, 3, 4, 5]]  # ids 0..7: (ep, ann, sub) in order
    ep, ann = np.repeat([0, 0, 0, 0, 1, 1, 1, 1], 2), np.repeat([0, 0, 1, 1, 0, 0, 1, 1], 2)
    feats = _feats(table[np.repeat(np.arange(8), 2)], table, 2, ep, ann)
    r = an.retrieval_recall(IDENTITY, feats, (100,))["100"]
    assert r["effective_min"] == r["effective_max"] == 6 and r["r@1"] == 1.0
    # the same vector as an eligible negative (another episode) ties: rank 2, not 1
    tied = _feats(table[[0, 0]], base[[0, 0]], 1, [0, 1], [0, 0])
    assert an.retrieval_recall(IDENTITY, tied, (100,), ks=(1, 2))["100"]["r@1"] == 0.0
    assert an.retrieval_recall(IDENTITY, tied, (100,), ks=(1, 2))["100"]["r@2"] == 1.0


def test_probe_learns_a_linear_map_and_is_deterministic():
    """z^w = u A (A random, u unit vectors: of about one norm, as the LayerNorm outputs the
    probe sees), z^v = u + noise: trained on 150 instructions, the probe retrieves 150 others
    it never saw; the same seed gives the same weights."""
    rng = np.random.default_rng(0)
    u = _unit(rng.normal(size=(300, 16)))
    table = (u @ rng.normal(size=(16, 16))).astype(np.float32)
    z_v = np.repeat(u, 4, axis=0) + 0.025 * rng.normal(size=(1200, 16))
    feats = _feats(z_v, table, 4)
    train = an.ProbeFeatures(*(x[:600] for x in feats))
    test = an.ProbeFeatures(*(x[600:] for x in feats))
    probe = an.train_probe(train, epochs=20, batch_size=128, lr=1e-2, seed=0)
    assert len(probe.history) == 20 and probe.history[-1]["loss"] < probe.history[0]["loss"]
    r = an.retrieval_recall(probe, test, (100,))["100"]
    assert r["effective_max"] == 100 and r["r@1"] > 0.9 and r["r@5"] > 0.98
    again = an.train_probe(train, epochs=20, batch_size=128, lr=1e-2, seed=0)
    np.testing.assert_array_equal(probe.w, again.w)
    other = an.train_probe(train, epochs=2, batch_size=128, lr=1e-2, seed=1)
    assert not np.array_equal(other.w, an.train_probe(train, epochs=2, batch_size=128,
                                                      lr=1e-2, seed=0).w)
    with pytest.raises(an.AnalysisError, match="2 distinct"):
        an.train_probe(an.ProbeFeatures(*(x[:4] for x in feats)))


# ------------------------------------------------------------------ perturbations (constructed)


def _episode(eid, task_type, n, objects=("Apple",)):
    ann = {"goal": f"goal of {eid}", "instructions": [f"{eid} step {i}" for i in range(n)],
           "held_out": False}
    return {"episode_id": eid, "task": {"task_type": task_type, "objects": list(objects)},
            "annotations": [ann, {"goal": f"held {eid}", "held_out": True,
                                  "instructions": [f"{eid} held {i}" for i in range(n)]}]}


def test_perturbations_on_constructed_episodes():
    eps = [_episode("a", "pick_and_place_simple", 3), _episode("b", "pick_and_place_simple", 2),
           _episode("c", "pick_heat_then_place_in_recep", 4)]
    goal, ins, note = an.perturb_annotation(eps, 0, 0, "drop")
    assert (goal, ins, note) == ("goal of a", [], "")
    goal, ins, note = an.perturb_annotation(eps, 0, 0, "swap", seed=5)
    assert goal == "goal of a" and ins == eps[2]["annotations"][0]["instructions"]
    assert note == "other_type"  # the only donor of another task type; same held-out flag
    assert an.perturb_annotation(eps, 0, 1, "swap")[1] == eps[2]["annotations"][1]["instructions"]
    for seed in range(5):
        _, ins, _ = an.perturb_annotation(eps, 2, 0, "shuffle", seed=seed)
        assert sorted(ins) == sorted(eps[2]["annotations"][0]["instructions"])
        assert ins != eps[2]["annotations"][0]["instructions"]
        assert an.perturb_annotation(eps, 2, 0, "shuffle", seed=seed)[1] == ins  # seeded
    one = [_episode("x", "pick_and_place_simple", 1)]
    assert an.perturb_annotation(one, 0, 0, "shuffle")[2] == "unchanged"
    # one task type in the split: another task of that type is the donor
    same = eps[:2]
    same[1]["task"]["objects"] = ["Mug"]
    assert an.perturb_annotation(same, 0, 0, "swap")[2] == "same_type"
    with pytest.raises(an.AnalysisError, match="no episode with another task"):
        an.perturb_annotation([eps[0], {**eps[0], "episode_id": "a2"}], 0, 0, "swap")
    with pytest.raises(an.AnalysisError, match="unknown perturbation"):
        an.perturb_annotation(eps, 0, 0, "reverse")


def test_output_changes_counts_hand_worked():
    pred = {"action": np.array([0, 1, 5, 5, 12, 0]), "object": np.array([0, 3, 7, 7, 2, 9])}
    pert = {"action": np.array([0, 2, 5, 6, 12, 3]), "object": np.array([4, 3, 8, 7, 2, 1])}
    mask = np.array([1, 1, 1, 1, 1, 0], bool)  # the last step is padding
    inter = np.array([0, 0, 1, 1, 0, 1], bool)
    c = an.output_changes(pred, pert, mask, inter, actions=np.array([0, 1, 5, 6, 12, 0]),
                          targets=np.array([0, 0, 7, 7, 0, 9]))
    assert c == {"steps": 5, "interact_steps": 2, "action_changed": 2, "object_changed": 1,
                 "action_correct": 4, "action_correct_perturbed": 4, "object_correct": 2,
                 "object_correct_perturbed": 1}


# ------------------------------------------------------------------ the tiny store and model


@pytest.fixture(scope="module")
def data(tiny_data):
    return tiny_data


@pytest.fixture(scope="module")
def vocab(tiny_store):
    return Vocab.from_json(json.loads((tiny_store / "vocab.json").read_text()))


def _export(path, vocab, **kw):
    cfg = model_preset("cpu", vocab_size=len(vocab), **{**TINY_MODEL, **kw})
    batch = make_dummy_batch(cfg, 1, 4, 16, 2, np.random.default_rng(0))
    params = init_params(cfg, jax.random.PRNGKey(0), batch,
                         compiler_options={"xla_backend_optimization_level": 0})
    return export_model(path, params, cfg, vocab, "paper", {"test": True})


@pytest.fixture(scope="module")
def model_dir(tmp_path_factory, vocab):
    """A freshly initialised tiny LACMA model, exported as train.imitate does."""
    run = tmp_path_factory.mktemp("run")
    _export(run / "model_finetune", vocab)
    return run


@pytest.fixture(scope="module")
def lm(model_dir):
    return load_model(model_dir)


@pytest.fixture(scope="module")
def valid(data, lm):
    return ImitationDataset(data, "valid_unseen", lm.vocab, annotations="first",
                            progress=False)


def test_probe_features_are_z_v_and_the_instr_outputs(lm, valid):
    feats = an.extract_probe_features(lm, valid, B)
    n_steps = sum(e.length for e in valid.episodes)
    n_instr = sum(valid.episodes[e].num_subgoals for e, _ in valid.samples)
    assert feats.z_v.shape == (n_steps, lm.config.d_model) == feats.z_w.shape
    assert len(np.unique(feats.instr_id)) == n_instr
    # z^w of sample 0 = the language encoder (its own params subtree) at the <<instr>> marks
    batch = valid.collate([0])
    lang_out = LanguageEncoder(lm.config).apply({"params": lm.params["lang_enc"]},
                                                batch["lang"], batch["lang_mask"], False)
    e0 = valid.episodes[0]
    sub = e0.steps["subgoal"]
    want = np.asarray(lang_out)[0, batch["instr_index"][0, sub]]
    np.testing.assert_allclose(feats.z_w[:e0.length], want, rtol=1e-4, atol=1e-5)
    assert list(feats.instr_id[:e0.length]) == list(sub)
    proj = an.extract_probe_features(lm, valid, B, features="projection")
    assert proj.z_v.shape == (n_steps, lm.config.contrastive_dim)
    half = an.extract_probe_features(lm, valid, B, keep=0.5, seed=1)
    assert 0 < len(half.z_v) < n_steps
    assert np.array_equal(half.z_v, an.extract_probe_features(lm, valid, B, keep=0.5,
                                                              seed=1).z_v)


def test_perturbation_on_the_tiny_model(lm, valid):
    def identity(episodes, i, k, seed=0):
        a = episodes[i]["annotations"][k]
        return a["goal"], list(a["instructions"]), ""

    res = an.perturbation_sensitivity(lm, valid, [identity, "drop", "shuffle"], seed=0,
                                      batch_size=B)
    n_steps = sum(e.length for e in valid.episodes)
    same = res["identity"]
    assert same["overall"]["steps"] == n_steps and same["overall"]["action_changed"] == 0
    assert same["overall"]["object_changed"] == 0
    assert same["notes"] == {"unchanged": len(valid)}
    assert same["overall"]["action_acc"] == same["overall"]["action_acc_perturbed"]
    drop = res["drop"]
    assert drop["notes"] == {} and drop["perturb"] == "drop"
    # the perturbed language reaches the model: dropping it moves a random model's argmax
    assert 0.0 < drop["overall"]["action_changed_rate"] <= 1.0
    assert sum(t["steps"] for t in drop["by_task_type"].values()) == n_steps
    # deterministic; the same numbers alone as in a list
    assert an.perturbation_sensitivity(lm, valid, "drop", batch_size=B) == drop
    # a language-blind model (every weight 0: constant outputs) never changes its output
    blind = dataclasses.replace(lm, params=jax.tree_util.tree_map(np.zeros_like, lm.params))
    zero = an.perturbation_sensitivity(blind, valid, "drop", batch_size=B)["overall"]
    assert zero["action_changed"] == 0 and zero["object_changed"] == 0 and zero["steps"] > 0


# ------------------------------------------------------------------ the CLI


@pytest.fixture
def cli(monkeypatch, eval_ctx, data):
    """``python -m train.analyze`` / ``train.evaluate`` in-process in the session env."""
    ctx = eval_ctx
    monkeypatch.setattr(evaluate, "build_eval_env", lambda store, max_steps, *rule: ctx)

    def run(*argv, tool=analyze):
        argv = [str(a) for a in argv]
        if tool is evaluate:
            argv += ["--data", str(data), "--batch-size", str(B)]
        return tool.main([*argv, "--no-progress"])

    return run


def test_probe_cli(cli, model_dir, data, tmp_path, capsys):
    assert cli("probe", "--model", model_dir, "--data", data, "--splits", "valid_unseen",
               "--epochs", 2, "--batch-size", 16, "--extract-batch-size", B, "--pools", 3, 100,
               "--out", tmp_path) == 0
    doc = json.loads((tmp_path / "probe.json").read_text())
    r = doc["recall"]["valid_unseen"]
    assert set(r) == {"3", "100"} and r["100"]["effective_max"] < 100
    assert r["3"]["effective_min"] == 3 and 0.0 <= r["3"]["r@1"] <= 1.0
    assert len(doc["train"]["history"]) == 2 and doc["config"]["features"] == "hidden"
    md = (tmp_path / "probe.md").read_text()
    assert "(all the split has)" in md and "53.9" in md
    assert "R@5" in capsys.readouterr().out


def test_perturb_cli(cli, model_dir, data, tmp_path):
    assert cli("perturb", "--model", model_dir, "--data", data, "--splits", "train",
               "--perturb", "drop", "swap", "--batch-size", B, "--out", tmp_path) == 0
    doc = json.loads((tmp_path / "perturb.json").read_text())
    res = doc["results"]["train"]
    assert set(res) == {"drop", "swap"} and res["drop"]["samples"] == 4
    assert res["swap"]["overall"]["steps"] == res["drop"]["overall"]["steps"] > 0
    assert "| train | drop | 4 |" in (tmp_path / "perturb.md").read_text()
    # the default output directory is beside the model
    assert cli("perturb", "--model", model_dir, "--data", data, "--splits", "valid_unseen",
               "--perturb", "drop", "--batch-size", B) == 0
    assert (model_dir / "analysis" / "perturb.json").exists()


def test_fidelity_cli(cli, data, tmp_path):
    ev = tmp_path / "eval"
    assert cli("--agent", "random", "--split", "valid_unseen", "--max-steps", 15, "--out", ev,
               tool=evaluate) == 0
    assert cli("--agent", "replay", "--split", "valid_unseen", "--out", ev, tool=evaluate) == 0
    rnd, rep = ev / "valid_unseen_random.json", ev / "valid_unseen_replay.json"
    # the reference replayed now
    assert cli("fidelity", "--eval", rnd, "--out", tmp_path / "a") == 0
    doc = json.loads((tmp_path / "a" / "fidelity_valid_unseen_random.json").read_text())
    assert doc["config"]["reference"] == "replayed" and doc["reference_success"] == 1.0
    o = doc["summary"]["overall"]
    assert o["episodes"] == 2 and 0.0 <= o["cls"] <= o["pc"] <= 1.0
    replayed = {r["episode_id"]: r["path"] for r in doc["reference_records"]}
    stored = json.loads(rep.read_text())["records"]
    assert replayed == {r["episode_id"]: r["path"] for r in stored}
    assert "| **overall** | 2 |" in (tmp_path / "a" / "fidelity_valid_unseen_random.md"
                                     ).read_text()
    # the replay against itself scores 100 everywhere; --reference is the same as replaying
    assert cli("fidelity", "--eval", rep, "--reference", rep, "--out", tmp_path / "b") == 0
    same = json.loads((tmp_path / "b" / "fidelity_valid_unseen_replay.json").read_text())
    assert same["summary"]["overall"]["cls"] == 1.0 and same["config"]["reference"] == str(rep)
    assert cli("fidelity", "--eval", rnd, "--reference", rep, "--out", tmp_path / "c") == 0
    by_ref = json.loads((tmp_path / "c" / "fidelity_valid_unseen_random.json").read_text())
    assert by_ref["summary"] == doc["summary"]
    # the default output directory is beside the evaluation
    assert cli("fidelity", "--eval", rnd, "--reference", rep) == 0
    assert (ev / "analysis" / "fidelity_valid_unseen_random.json").exists()
    # a reference that is not the expert's
    assert cli("fidelity", "--eval", rnd, "--reference", rnd, "--out", tmp_path / "d") == 2
    assert not (tmp_path / "d").exists()


@pytest.mark.parametrize("case, match", [
    ("split", "has no split 'bogus'"),
    ("dataset", "no dataset at"),
    ("model", "no exported model"),
    ("projection", "has no contrastive head"),
    ("eval", "does not exist"),
    ("notjson", "is not a train.evaluate output"),
])
def test_errors_name_the_problem(case, match, cli, model_dir, data, vocab, tmp_path, capsys):
    args = ["probe", "--model", model_dir, "--data", data, "--splits", "valid_unseen",
            "--out", tmp_path / "o"]
    if case == "split":
        args[6] = "bogus"
    elif case == "dataset":
        args[4] = tmp_path / "nowhere"
    elif case == "model":
        (tmp_path / "empty").mkdir()
        args[2] = tmp_path / "empty"
    elif case == "projection":  # an E.T. model (no contrastive head, no MA head)
        lm = load_model(model_dir)
        cfg = model_preset("cpu", vocab_size=len(vocab), contrastive=False, ma_head=False,
                           ma_condition="none", **TINY_MODEL)
        args[2] = export_model(tmp_path / "et", lm.params, cfg, vocab, "paper")
        args += ["--features", "projection"]
    elif case == "eval":
        args = ["fidelity", "--eval", tmp_path / "none.json", "--out", tmp_path / "o"]
    elif case == "notjson":
        (tmp_path / "x.json").write_text("{\"records\": 3}")
        args = ["fidelity", "--eval", tmp_path / "x.json", "--out", tmp_path / "o"]
    assert cli(*args) == 2
    assert match in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_probe_of_an_et_model(data, vocab, tmp_path):
    """The probe needs only z_v and z_w: it runs on E.T. (no contrastive head) too."""
    et = load_model(_export(tmp_path / "et", vocab, contrastive=False, ma_head=False,
                            ma_condition="none"))
    ds = ImitationDataset(data, "valid_unseen", vocab, annotations="first", progress=False)
    feats = an.extract_probe_features(et, ds, B)
    assert feats.z_v.shape[1] == feats.z_w.shape[1] == 32 and len(feats.z_v) > 0
    with pytest.raises(an.AnalysisError, match="contrastive head"):
        an.extract_probe_features(et, ds, B, features="projection")


@pytest.mark.parametrize("argv", [
    ["bogus"], ["probe"],  # no such analysis; --model is required
    ["probe", "--model", "m", "--pools", "0"], ["perturb", "--model", "m", "--seed", "-1"],
    ["perturb", "--model", "m", "--perturb", "reverse"], ["fidelity", "--eval", "e", "--d-th", "0"],
])
def test_bad_flags_exit_2(argv, capsys):
    with pytest.raises(SystemExit) as e:
        analyze.main(argv)
    assert e.value.code == 2 and capsys.readouterr().err
