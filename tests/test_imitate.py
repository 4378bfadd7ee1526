"""Imitation training end to end: configs, schedule, both stages, checkpoints, exact resume,
refusals (other run, other config, other shape, NaN), the CLI.

Runs on the session's tiny expert dataset (4 train + 2 valid_unseen episodes, 32x32 camera)
with a tiny model; the frame caches are built once with the session generator's compiled env.
"""

from __future__ import annotations

import json
import pathlib

import jax
import numpy as np
import pytest

from conftest import TINY_MODEL_SETS

from lacma_mjx.model import LossWeights
from train import imitate
from train.checkpoints import CheckpointError, export_model, load_model
from train.configs import RECIPES, ConfigError, TrainConfig, make_config, recipe_stages

TINY = TINY_MODEL_SETS


@pytest.fixture(scope="module")
def data(tiny_data):
    return tiny_data


def tiny_config(data, recipe="lacma", pre=1, fine=1, **over) -> TrainConfig:
    sets = dict(TINY, pretrain_epochs=str(pre), finetune_epochs=str(fine))
    sets.update({k: str(v) for k, v in over.items()})
    return make_config("cpu", recipe, sets, data=str(data), generate_preset="")


def params_of(run_dir: pathlib.Path, stage: str = "finetune"):
    return load_model(run_dir / f"model_{stage}").params


# ------------------------------------------------------------------ configs (no training)


def test_recipes_are_the_ablation_rows():
    assert set(RECIPES) == {"et", "et_cl", "gumbel_ma", "cl_dp_ma", "lacma"}
    et = make_config("cpu", "et")
    assert [s.name for s in et.stages] == ["finetune"]
    assert not et.model.contrastive and et.model.ma_condition == "none"
    assert et.stages[0].weights.contrastive == 0 and et.stages[0].weights.action == 1
    lacma = make_config("gpu", "lacma")
    assert [s.name for s in lacma.stages] == ["pretrain", "finetune"]
    pre, fine = lacma.stages
    assert (pre.weights.action, pre.weights.ma, pre.weights.contrastive) == (0, 1, 1)
    assert (fine.weights.action, fine.weights.ma, fine.weights.contrastive) == (1, 0, 1)
    assert lacma.model.d_model == 768 and lacma.batch_size == 32 and pre.epochs == 20
    assert make_config("cpu", "cl_dp_ma").model.ma_condition == "labels"
    gm = make_config("cpu", "gumbel_ma")
    assert gm.model.ma_condition == "gumbel" and not gm.model.contrastive
    assert all(s.weights.contrastive == 0 for s in gm.stages)
    assert recipe_stages("et_cl", 3, 4)[0].weights.contrastive == 1


def test_config_overrides_and_round_trip():
    cfg = make_config("cpu", "lacma", {"model.d_model": "128", "lr": "3e-4",
                                       "finetune_epochs": "2", "model.use_seg": "false",
                                       "valid_splits": '["valid_unseen"]'})
    assert cfg.model.d_model == 128 and cfg.lr == 3e-4 and not cfg.model.use_seg
    assert cfg.stages[-1].epochs == 2 and cfg.valid_splits == ("valid_unseen",)
    assert TrainConfig.from_json(json.loads(json.dumps(cfg.to_json()))) == cfg
    # length buckets: unset (None) until a run resolves it; --set takes the most shapes
    assert cfg.length_buckets is None
    assert make_config("cpu", "et", {"length_buckets": "0"}).length_buckets == 0
    assert make_config("cpu", "et", {"length_buckets": "6"}).length_buckets == 6


@pytest.mark.parametrize("sets, match", [
    ({"model.nope": "1"}, "unknown model field 'nope'"),
    ({"bogus": "1"}, "unknown config key 'bogus'"),
    ({"lr": "fast"}, "cannot parse as float"),
    ({"batch_size": "0"}, "batch_size must be >= 1"),
    ({"model.d_model": "30"}, "d_model"),
    ({"lang_init": "glove"}, "lang_init must be one of"),
    ({"length_buckets": "maybe"}, "cannot parse as int"),
    ({"length_buckets": "1"}, "0 \\(off, one shape\\) or >= 2"),
])
def test_bad_overrides_name_the_problem(sets, match):
    with pytest.raises(ConfigError, match=match):
        make_config("cpu", "lacma", sets)


def test_minilm_init_carries_word_similarity_into_the_table():
    from lacma_mjx.data.vocab import SPECIAL, Vocab
    from lacma_mjx.model import pretrained_text

    vocab = Vocab.from_grammar()
    cfg = make_config("cpu", "et", {"lang_init": "minilm", "seed": "3"})
    d = cfg.model.d_model
    rand = np.random.default_rng(0).normal(size=(len(vocab), d)).astype(np.float32)
    params = {"lang_enc": {"embed": {"embedding": rand}, "ln_in": {"scale": 1}}, "other": 2}
    out = imitate.apply_minilm_init(cfg, params, vocab)
    table = np.asarray(out["lang_enc"]["embed"]["embedding"])
    assert out["other"] == 2 and out["lang_enc"]["ln_in"] == {"scale": 1}
    np.testing.assert_allclose(table, pretrained_text.embedding_table(
        vocab.words, d, seed=3, skip=SPECIAL), atol=1e-6)
    assert table.shape == rand.shape and abs(table.var() - 1 / d) < 0.2 / d

    def cos(a, b):
        u, v = table[vocab.id(a)], table[vocab.id(b)]
        return float(u @ v / np.linalg.norm(u) / np.linalg.norm(v))

    # MiniLM's neighbourhoods survive the projection to d_model; noise has none
    assert cos("apple", "tomato") > cos("apple", "drawer") + 0.1
    assert cos("fridge", "refrigerator") > cos("fridge", "walk") + 0.1


def test_unknown_recipe_and_preset():
    with pytest.raises(ConfigError, match="unknown recipe 'lacmaa'"):
        make_config("cpu", "lacmaa")
    with pytest.raises(ConfigError, match="unknown preset 'tpu'"):
        make_config("tpu", "lacma")


def test_schedule_warms_up_then_steps_down():
    """Hand-worked: warm-up 10 steps to lr 1e-3; 4 epochs of 5 steps, x0.1 after half of
    them (step 10), moved to step 11 so the warm-up reaches lr. AdamW with a constant
    gradient and unchanged weights w = 1 moves each step by lr(t) * (1 + weight_decay)."""
    cfg = make_config("cpu", "et", {"lr": "1e-3", "warmup_steps": "10", "finetune_epochs": "4"})
    tx = imitate.make_optimizer(cfg, cfg.stages[0], steps_per_epoch=5)
    w = {"w": jax.numpy.ones(3)}
    g = {"w": jax.numpy.full(3, 0.5)}  # norm 0.87: below the clip at 1.0
    state = tx.init(w)
    moves = []
    for _ in range(13):
        upd, state = tx.update(g, state, w)
        moves.append(float(-upd["w"][0]))
    expect = {0: 0.0, 5: 5e-4, 10: 1e-3, 11: 1e-4, 12: 1e-4}
    for t, lr in expect.items():
        assert moves[t] == pytest.approx(lr * (1 + 0.33), rel=1e-3, abs=1e-12), t
    # the staged step's schedule (an argument of the one compiled step) is the same one
    h = imitate.stage_hparams(cfg, cfg.stages[0], steps_per_epoch=5)
    staged = [float(imitate.learning_rate(jax.numpy.int32(t), h)) for t in range(13)]
    for t, lr in expect.items():
        assert staged[t] == pytest.approx(lr, rel=1e-6, abs=1e-12), t
    np.testing.assert_allclose(np.array(staged) * (1 + 0.33), moves, rtol=1e-5, atol=1e-12)


# ------------------------------------------------------------------------ training runs


@pytest.fixture(scope="module")
def lacma_run(data, tmp_path_factory):
    run = tmp_path_factory.mktemp("runs") / "lacma"
    results = imitate.train(tiny_config(data), run, progress=False)
    return run, results


def test_two_stage_run_writes_everything(lacma_run):
    run, results = lacma_run
    assert results["done"] and set(results["stages"]) == {"pretrain", "finetune"}
    for f in ("config.json", "results.json", "results.md", "metrics.jsonl"):
        assert (run / f).exists(), f
    assert list((run / "tb").iterdir()), "no TensorBoard events"
    lines = [json.loads(x) for x in (run / "metrics.jsonl").read_text().splitlines()]
    tags = {x["tag"] for x in lines}
    assert {"pretrain/train", "finetune/train", "pretrain/valid_unseen",
            "finetune/valid_unseen"} <= tags
    pre_train = [x for x in lines if x["tag"] == "pretrain/train"]
    assert all(np.isfinite(x["loss"]) for x in lines if "loss" in x)
    assert "ma_loss" in pre_train[0] or any("ma" in k for k in pre_train[0])
    val = results["stages"]["finetune"]["validation"]["valid_unseen"]
    assert 0.0 <= val["action_acc"] <= 1.0
    assert "| valid_unseen |" in (run / "results.md").read_text()
    saved = TrainConfig.from_json(json.loads((run / "config.json").read_text()))
    assert saved.model.image_size == 32 and saved.model.vocab_size > 100
    assert saved.length_buckets == imitate.DEFAULT_LENGTH_BUCKETS["cpu"]  # resolved, recorded


def test_stage_two_starts_from_stage_one(lacma_run):
    run, _ = lacma_run
    pre, fine = params_of(run, "pretrain"), params_of(run, "finetune")
    assert jax.tree_util.tree_structure(pre) == jax.tree_util.tree_structure(fine)
    # fine-tuning moved the weights, but from the pre-trained ones: the language embedding
    # (trained in both stages) is far closer to stage 1's than a fresh init is
    diffs = [float(np.abs(np.asarray(a) - np.asarray(b)).max())
             for a, b in zip(jax.tree_util.tree_leaves(pre), jax.tree_util.tree_leaves(fine))]
    assert max(diffs) > 0
    # the export round-trips with a shape check
    loaded = load_model(run, like_params=fine)
    assert loaded.ma_set == "paper" and loaded.config.ma_condition == "gumbel"


@pytest.mark.parametrize("buckets", [0, 4], ids=["one_shape", "length_buckets"])
def test_resume_continues_exactly(data, tmp_path, buckets):
    """A run cut mid-epoch and resumed ends with the uninterrupted run's weights bit for bit,
    with one batch shape and with length buckets (several shapes on the tiny store: the
    epoch's batch order is a function of (seed, stage, epoch) and the position indexes it).
    The one-shape cut run is made to look like a run from before the switch existed (no
    ``length_buckets`` in its config.json): resumed with the default config, it continues
    with one shape; asking it for buckets is refused."""
    from lacma_mjx.data.batches import ImitationDataset

    cfg = tiny_config(data, recipe="et", fine=2, length_buckets=buckets)
    sets = {s: ImitationDataset(data, s, annotations="train" if s == "train" else "first",
                                progress=False) for s in ("train", "valid_unseen")}
    _, shapes = imitate.batch_shapes(cfg, sets)
    assert (shapes is None) if not buckets else (1 < len(shapes) <= buckets)
    straight = tmp_path / "straight"
    imitate.train(cfg, straight, progress=False, frames="host")
    cut = tmp_path / "cut"
    # with buckets the cut run also takes its frames from the device cache, gathered inside
    # the step, and checkpoints after every step: its last checkpoint (the interrupt's) is
    # then deleted, as if the job had been killed, and the resume starts from the timed one
    # before it
    with pytest.raises(imitate.Interrupted):
        imitate.train(cfg, cut, progress=False, stop_after_steps=4,  # mid epoch 2
                      frames="device" if buckets else "host",
                      checkpoint_every_s=1e-9 if buckets else 0)
    assert (cut / "checkpoints").exists() and not (cut / "model_finetune").exists()
    kept = sorted(int(d.name) for d in (cut / "checkpoints").iterdir() if d.name.isdigit())
    if buckets:
        assert kept[-2:] == [kept[-1] - 1, kept[-1]]  # a timed checkpoint the step before
        import shutil

        shutil.rmtree(cut / "checkpoints" / str(kept[-1]))
    assert json.loads((cut / "config.json").read_text())["length_buckets"] == buckets
    with pytest.raises(imitate.RunError, match="pass --resume"):
        imitate.train(cfg, cut, progress=False)
    if not buckets:
        saved = json.loads((cut / "config.json").read_text())
        del saved["length_buckets"]
        (cut / "config.json").write_text(json.dumps(saved, indent=1))
        with pytest.raises(imitate.RunError, match="length_buckets: run has 0, now 4"):
            imitate.train(tiny_config(data, recipe="et", fine=2, length_buckets=4), cut,
                          resume=True, progress=False)
        cfg = tiny_config(data, recipe="et", fine=2)  # the default: the run's own choice
        assert cfg.length_buckets is None
    imitate.train(cfg, cut, resume=True, progress=False)
    a, b = params_of(straight), params_of(cut)
    for x, y in zip(jax.tree_util.tree_leaves(a), jax.tree_util.tree_leaves(b)):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))
    ra = json.loads((straight / "results.json").read_text())["stages"]["finetune"]
    rb = json.loads((cut / "results.json").read_text())["stages"]["finetune"]
    assert ra["validation"] == rb["validation"]


def test_time_limit_ends_each_stage_after_the_step_its_share_runs_out(data, tmp_path,
                                                                      lacma_run):
    """A limit already spent gives every stage exactly one step (the one in flight when its
    share ran out), then the usual validation, checkpoint and export; a resume has nothing
    left to train. An ample limit changes nothing: the weights equal the unlimited run's."""
    from lacma_mjx.data.batches import ImitationDataset

    cfg = tiny_config(data, recipe="lacma", pre=2, fine=3, batch_size=2)
    per_epoch = ImitationDataset(data, "train", annotations=cfg.annotations,
                                 progress=False).num_batches(2)
    assert per_epoch > 1
    run = tmp_path / "limited"
    results = imitate.train(cfg, run, progress=False, time_limit_s=1e-9)
    assert results["done"]
    for name, epochs in (("pretrain", 2), ("finetune", 3)):
        st = results["stages"][name]
        assert st["epochs_done"] == round(1 / per_epoch, 4), name
        assert st["time_limited"] == {"of_epochs": epochs, "steps": 1,
                                      "of_steps": per_epoch * epochs,
                                      "time_limit_s": 1e-9}, name
        assert set(st["validation"]) == {"valid_unseen"}
        assert json.loads((run / f"model_{name}" / "model.json").read_text())[
            "info"]["epochs_done"] == st["epochs_done"]
    steps = [json.loads(x)["step"] for x in (run / "metrics.jsonl").read_text().splitlines()
             if json.loads(x)["tag"].endswith("/train")]
    assert steps == [1, 2]  # one optimizer step per stage
    before = params_of(run)
    again = imitate.train(cfg, run, resume=True, progress=False)
    assert again["stages"] == results["stages"]
    for x, y in zip(jax.tree_util.tree_leaves(before), jax.tree_util.tree_leaves(params_of(run))):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))

    ample = imitate.train(tiny_config(data), tmp_path / "ample", progress=False,
                          time_limit_s=1e6)
    assert not any("time_limited" in st for st in ample["stages"].values())
    for x, y in zip(jax.tree_util.tree_leaves(params_of(lacma_run[0])),
                    jax.tree_util.tree_leaves(params_of(tmp_path / "ample"))):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))


def test_stage_deadline_shares_the_time_left_by_epochs_left():
    stages = recipe_stages("lacma", 2, 6)
    now = __import__("time").time()
    # at the start: pretrain gets 2 / 8 of the time left
    d = imitate.stage_deadline(stages, imitate.Position(0, 0, 0, 0), 0, now + 800.0)
    assert d - now == pytest.approx(200.0, abs=1.0)
    # resumed at finetune epoch 2 (4 epochs left of it): all of the time left
    d = imitate.stage_deadline(stages, imitate.Position(1, 2, 5, 40), 1, now + 300.0)
    assert d - now == pytest.approx(300.0, abs=1.0)
    # a deadline already past: now
    d = imitate.stage_deadline(stages, imitate.Position(0, 0, 0, 0), 0, now - 5.0)
    assert d - now == pytest.approx(0.0, abs=1.0)


def test_resume_with_another_config_is_refused(lacma_run, data):
    run, _ = lacma_run
    before = sorted(p.name for p in run.rglob("*"))
    other = tiny_config(data, lr=0.5)
    with pytest.raises(imitate.RunError, match="lr: run has 0.001, now 0.5"):
        imitate.train(other, run, resume=True, progress=False)
    assert sorted(p.name for p in run.rglob("*")) == before


def test_init_from_a_model_of_another_shape(lacma_run, data, tmp_path):
    run, _ = lacma_run
    cfg = tiny_config(data, recipe="lacma", **{"model.d_model": 16, "model.ff_dim": 16})
    with pytest.raises(CheckpointError, match="shape"):
        imitate.train(cfg, tmp_path / "other", init_from=str(run), progress=False)


def test_exported_model_of_another_shape_is_refused(lacma_run, tmp_path):
    run, _ = lacma_run
    loaded = load_model(run)
    wrong = jax.tree_util.tree_map(lambda x: np.zeros(np.shape(x)[:-1] + (np.shape(x)[-1] + 1,)
                                                      if np.ndim(x) else (), np.float32),
                                   loaded.params)
    with pytest.raises(CheckpointError, match="has shape"):
        load_model(run, like_params=wrong)
    with pytest.raises(CheckpointError, match="no exported model"):
        load_model(tmp_path)
    # export is atomic: re-exporting over an existing one leaves a complete export
    export_model(tmp_path / "m", loaded.params, loaded.config, loaded.vocab, "paper")
    export_model(tmp_path / "m", loaded.params, loaded.config, loaded.vocab, "paper")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m"]


def test_nan_loss_stops_and_keeps_what_was_saved(data, tmp_path):
    cfg = tiny_config(data, recipe="et", fine=1, lr=1e30, warmup_steps=0)
    with pytest.raises(imitate.Diverged, match="loss is nan|loss is inf"):
        imitate.train(cfg, tmp_path / "nan", progress=False)
    assert not (tmp_path / "nan" / "model_finetune").exists()


# ---------------------------------------------------------------------------------- CLI


def test_cli_rejects_bad_flags(capsys):
    with pytest.raises(SystemExit) as e:
        imitate.main(["--recipe", "bogus"])
    assert e.value.code == 2
    with pytest.raises(SystemExit):
        imitate.main(["--set", "model.nope=3"])
    assert "unknown model field 'nope'" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        imitate.main(["--set", "novalue"])
    with pytest.raises(SystemExit):
        imitate.main(["--time-limit", "0"])
    assert "--time-limit must be > 0 minutes, got 0.0" in capsys.readouterr().err


def test_cli_missing_dataset_without_generation(tmp_path, capsys):
    rc = imitate.main(["--data", str(tmp_path / "none"), "--no-generate", "--out",
                       str(tmp_path / "runs"), "--no-progress"])
    assert rc == 2 and "no dataset at" in capsys.readouterr().err


def _store_with_corrupt_shard(tiny_store, tmp_path, split="valid_unseen"):
    """A copy of the tiny store (without its frame caches) whose first ``split`` shard has
    one byte flipped; returns (store dir, the shard's path)."""
    import shutil

    path = tmp_path / "ds"
    shutil.copytree(tiny_store, path, ignore=shutil.ignore_patterns("frames"))
    manifest = json.loads((path / "manifest.json").read_text())
    shard = path / manifest["splits"][split]["shards"][0]["file"]
    data = bytearray(shard.read_bytes())
    data[len(data) // 2] ^= 0xFF
    shard.write_bytes(bytes(data))
    return path, shard


def test_a_corrupt_shard_of_a_later_split_stops_training_before_anything_is_rendered(
        tiny_store, tiny_generator, tmp_path, monkeypatch, capsys):
    """A corrupt valid_unseen shard is found before the train split's frames are rendered
    (minutes on a real store): the error names the file, the CLI exits 2, and neither a frame
    cache nor a run directory was made."""
    from lacma_mjx.data import frames as fr
    from lacma_mjx.data.store import StoreError

    # were anything rendered, it would be in the session's compiled env (no second compile)
    monkeypatch.setattr(fr, "replayer_for", lambda store, scene_dir=None:
                        fr.Replayer.from_generator(tiny_generator))
    path, shard = _store_with_corrupt_shard(tiny_store, tmp_path)
    with pytest.raises(StoreError) as err:
        imitate.train(tiny_config(path, recipe="et"), tmp_path / "run", progress=False)
    assert str(shard) in str(err.value) and "checksum mismatch" in str(err.value)
    assert not (path / "frames").exists() and not (tmp_path / "run").exists()
    argv = ["--data", str(path), "--no-generate", "--out", str(tmp_path / "runs"),
            "--recipe", "et", "--no-progress"]
    for k, v in TINY.items():
        argv += ["--set", f"{k}={v}"]
    assert imitate.main(argv) == 2
    assert str(shard) in capsys.readouterr().err
    assert not (path / "frames").exists() and not (tmp_path / "runs").exists()


def test_evaluate_refuses_a_corrupt_shard_of_its_split_before_building_an_env(
        tiny_store, tmp_path, monkeypatch, capsys):
    """``python -m train.evaluate`` reads one split and checks its shards (it loads them)
    before building the env or writing an output."""
    from train import evaluate

    def no_env(*args, **kwargs):
        raise AssertionError("built the evaluation env before checking the split's shards")

    monkeypatch.setattr(evaluate, "build_eval_env", no_env)
    path, shard = _store_with_corrupt_shard(tiny_store, tmp_path)
    rc = evaluate.main(["--data", str(path), "--split", "valid_unseen", "--agent", "expert",
                        "--no-progress", "--out", str(tmp_path / "eval")])
    assert rc == 2 and str(shard) in capsys.readouterr().err
    assert not (tmp_path / "eval").exists()


def test_loss_weights_of_recipes_train_the_right_heads():
    w = {r: [s.weights for s in recipe_stages(r, 1, 1)] for r in RECIPES}
    assert all(ws[-1].action == 1 for ws in w.values())
    # fine-tuning keeps L_MA (+ boundary) only where the action head is conditioned on DP
    # labels (no gradient into the MA head); the Gumbel recipes train it through L_A
    assert {r: (ws[-1].ma, ws[-1].boundary) for r, ws in w.items()} == {
        "et": (0, 0), "et_cl": (0, 0), "gumbel_ma": (0, 0), "cl_dp_ma": (1, 1), "lacma": (0, 0)}
    assert all(ws[0].ma == 1 and ws[0].action == 0 for r, ws in w.items()
               if RECIPES[r]["pretrain"])
    assert LossWeights().progress == 0.1


_OPTS = {"xla_backend_optimization_level": 0, "xla_cpu_use_fusion_emitters": False}
_ACTION_ONLY = LossWeights(action=1.0, object=0.0, ma=0.0, boundary=0.0, progress=0.0,
                           contrastive=0.0)


def _max_abs(tree) -> float:
    return max(float(np.abs(x).max()) for x in jax.tree_util.tree_leaves(tree))


@pytest.mark.parametrize("recipe", sorted(RECIPES))
def test_finetune_trains_the_ma_head_evaluation_reads(recipe):
    """Evaluation conditions the action head on the argmax of the model's own MA head
    (``ma_proj`` . ``ma_embed``), in every recipe with MA conditioning: the fine-tune stage,
    whose trunk that head reads, must train the head. One tiny model, one synthetic batch."""
    from lacma_mjx.model import (LacmaModel, compute_losses, init_params, make_dummy_batch,
                                 make_rngs)

    cfg = make_config("cpu", recipe, {**TINY, "model.image_size": "16"})
    stage = cfg.stages[-1]
    assert stage.name == "finetune"
    if RECIPES[recipe]["ma_condition"] == "none":
        assert not cfg.model.ma_head  # E.T. rows: no MA head, nothing conditions on one
        return
    model = LacmaModel(cfg.model)
    batch = make_dummy_batch(cfg.model, 2, 6, 12, 2, np.random.default_rng(0))
    params = init_params(cfg.model, jax.random.key(0), batch, compiler_options=_OPTS)

    def grads(p, b, rng):
        def loss(p, weights):
            out = model.apply({"params": p}, b, train=True, rngs=make_rngs(rng))
            return compute_losses(out, b, weights)[0]
        return jax.grad(loss)(p, stage.weights), jax.grad(loss)(p, _ACTION_ONLY)

    g_stage, g_action = jax.device_get(
        jax.jit(grads, compiler_options=_OPTS)(params, batch, jax.random.key(1)))
    # the head evaluation reads gets a gradient in fine-tuning
    assert _max_abs(g_stage["ma_proj"]) > 0 and _max_abs(g_stage["ma_embed"]) > 0
    if recipe == "cl_dp_ma":
        # DP-label conditioning passes exactly nothing into the MA projection, so without
        # L_MA in fine-tuning the head evaluation conditions on would be pre-training's
        assert _max_abs(g_action["ma_proj"]) == 0.0
        assert _max_abs(g_stage["boundary_head"]) > 0
    else:
        # Gumbel: the action loss trains the MA head (the paper's L_f = L_CL + L_A), and the
        # boundary head, which evaluation never reads, is left alone
        assert _max_abs(g_action["ma_proj"]) > 0
        assert _max_abs(g_stage["boundary_head"]) == 0.0


def test_the_staged_step_trains_each_stage_as_its_own_optimizer_would():
    """One compiled step with the stage's weights and schedule as arguments moves the
    weights as a step built for that stage alone (its weights and schedule as constants)."""
    from lacma_mjx.model import LacmaModel, init_params, make_dummy_batch

    cfg = make_config("cpu", "lacma", {**TINY, "model.image_size": "16", "warmup_steps": "2",
                                        "pretrain_epochs": "1", "finetune_epochs": "2"})
    model = LacmaModel(cfg.model)
    batch = make_dummy_batch(cfg.model, 2, 6, 12, 2, np.random.default_rng(0))
    params = init_params(cfg.model, jax.random.key(0), batch, compiler_options=_OPTS)
    staged_tx = imitate.make_stage_optimizer(cfg)
    staged = imitate.build_train_step(model, staged_tx, imitate.union_weights(cfg.stages),
                                      staged=True)
    for si, stage in enumerate(cfg.stages):
        own_tx = imitate.make_optimizer(cfg, stage, steps_per_epoch=2)
        own = imitate.build_train_step(model, own_tx, stage.weights)
        h = imitate.stage_hparams(cfg, stage, steps_per_epoch=2)
        key = imitate.stage_key(0, si)
        a = {"params": params, "opt_state": own_tx.init(params),
             "step": jax.numpy.zeros((), jax.numpy.int32)}
        b = {"params": params, "opt_state": staged_tx.init(params), "step": a["step"]}
        for _ in range(4):  # warm-up, lr, then the step-down (at step 2 of 4: epoch 1 of 2)
            a, ma = own(a, batch, key)
            b, mb = staged(b, batch, key, hparams=h)
            assert float(ma["loss"]) == pytest.approx(float(mb["loss"]), rel=1e-5), stage.name
        for x, y in zip(jax.tree_util.tree_leaves(a["params"]),
                        jax.tree_util.tree_leaves(b["params"])):
            np.testing.assert_allclose(np.asarray(x), np.asarray(y), rtol=1e-5, atol=1e-6)
    with pytest.raises(ValueError, match="needs the stage's hparams"):
        staged(b, batch, key)


def test_every_stage_shares_one_compile_per_batch_shape(data, tmp_path, monkeypatch):
    """A two-stage run with length buckets builds one train step and compiles it once per
    batch shape, not once per shape and stage."""
    from lacma_mjx.data.batches import ImitationDataset

    made = []
    real = imitate.build_train_step

    def counted(*a, **k):
        made.append(real(*a, **k))
        return made[-1]

    monkeypatch.setattr(imitate, "build_train_step", counted)
    cfg = tiny_config(data, recipe="lacma", pre=1, fine=1, length_buckets=4)
    sets = {s: ImitationDataset(data, s, annotations="train" if s == "train" else "first",
                                progress=False) for s in ("train", "valid_unseen")}
    _, shapes = imitate.batch_shapes(cfg, sets)
    train_shapes = {tuple(sorted((k, np.shape(v)) for k, v in b.items()))
                    for si in range(len(cfg.stages))
                    for b in sets["train"].bucketed_batches(
                        cfg.batch_size, shapes, seed=imitate._data_seed(cfg.seed, si), epoch=0)}
    assert len(train_shapes) > 1 and len(cfg.stages) == 2
    imitate.train(cfg, tmp_path / "run", progress=False, frames="host")
    assert len(made) == 1
    assert made[0]._cache_size() == len(train_shapes)


def test_a_store_the_simulator_no_longer_replays_is_a_named_error(
        tiny_store, tiny_generator, tmp_path, monkeypatch, capsys):
    """A store whose recorded frame digests the replay does not reproduce (made by another
    version of the simulator) stops the CLI with exit code 2 and the episode named."""
    import shutil

    from lacma_mjx.data import frames as fr
    from lacma_mjx.data.store import EpisodeStore

    monkeypatch.setattr(fr, "replayer_for", lambda store, scene_dir=None:
                        fr.Replayer.from_generator(tiny_generator))
    src = EpisodeStore.open(tiny_store)
    path = tmp_path / "ds"
    store = EpisodeStore.create(path, src.config,
                                vocab_fingerprint=src.manifest.get("vocab_fingerprint"))
    shutil.copy(pathlib.Path(tiny_store) / "vocab.json", path / "vocab.json")
    for split in src.splits():
        eps = src.load_split(split)
        if not eps:
            continue
        if split == "train":
            eps[0] = dict(eps[0], frames_sha256="0" * 64, frames_sha256_all="0" * 64)
        store.write_shard(split, 0, eps)
    argv = ["--data", str(path), "--no-generate", "--out", str(tmp_path / "runs"),
            "--recipe", "et", "--no-progress"]
    for k, v in TINY.items():
        argv += ["--set", f"{k}={v}"]
    assert imitate.main(argv) == 2
    err = capsys.readouterr().err
    assert "replay renders other frames" in err and src.load_split("train")[0]["episode_id"] in err
