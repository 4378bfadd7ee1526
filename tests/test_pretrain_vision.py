"""Segmentation pre-training of the frame encoder's trunk and its frozen use in imitation:
targets, metrics against hand-worked cases, the shared parameter tree, the run end to end
(exported trunk, exact resume), the trunk kept fixed (or not) by train.imitate, refusals.

Runs on the session's tiny expert dataset (32x32 camera) with a tiny trunk.
"""

from __future__ import annotations

import json

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from conftest import TINY_MODEL_SETS, TINY_TRUNK_SETS

from lacma_mjx.data import frames as fr
from lacma_mjx.model import seg_pretrain
from lacma_mjx.model.config import model_preset
from lacma_mjx.model.dummy import make_dummy_batch
from lacma_mjx.model.transformer import TRUNK_PARAMS, LacmaModel
from train import imitate, pretrain_vision
from train.checkpoints import CheckpointError, load_model, load_vision, tree_shapes
from train.configs import ConfigError, make_config

TINY_TRUNK = TINY_TRUNK_SETS
TINY_MODEL = TINY_MODEL_SETS


@pytest.fixture(scope="module")
def data(tiny_data):
    return tiny_data


def vision_config(data, **over):
    sets = {**TINY_TRUNK, "batch_size": "8", "warmup_steps": "2", "log_every": "1",
            "valid_splits": '["valid_unseen"]', "epochs": "2"}
    sets.update({k: str(v) for k, v in over.items()})
    return pretrain_vision.make_vision_config("cpu", sets, data=str(data), generate_preset="")


@pytest.fixture(scope="module")
def vision_run(data, tmp_path_factory):
    run = tmp_path_factory.mktemp("vision") / "run"
    results = pretrain_vision.train(vision_config(data), run, progress=False)
    return run, results


def leaves_equal(a, b) -> bool:
    return all(np.array_equal(np.asarray(x), np.asarray(y))
               for x, y in zip(jax.tree_util.tree_leaves(a), jax.tree_util.tree_leaves(b)))


# ------------------------------------------------------------------ pieces (hand-worked)


def test_seg_targets_sample_the_cell_centres():
    seg = np.arange(16, dtype=np.uint8).reshape(1, 4, 4)
    # 2x2 cells of 2x2 pixels: centres at rows / cols 1 and 3
    np.testing.assert_array_equal(seg_pretrain.seg_targets(seg, 2), [[[5, 7], [13, 15]]])
    with pytest.raises(ValueError, match="3x3"):
        seg_pretrain.seg_targets(seg, 3)


def test_iou_metrics_hand_worked():
    conf = np.array([[5, 1, 0], [2, 2, 0], [0, 0, 0]])  # rows true, columns predicted
    m = seg_pretrain.iou_metrics(conf)
    # IoU: class 0 = 5 / (6 + 7 - 5), class 1 = 2 / (4 + 3 - 2); class 2 absent
    assert m["pixel_acc"] == pytest.approx(7 / 10)
    assert m["miou"] == pytest.approx((5 / 8 + 2 / 5) / 2)
    assert m["object_miou"] == pytest.approx(2 / 5)
    assert m["classes_present"] == 2


def test_confusion_counts_and_leaves_out_invalid_maps():
    targets = jnp.array([[[0, 1], [1, 1]], [[2, 2], [2, 2]]])
    pred = jnp.array([[[0, 1], [0, 1]], [[1, 1], [1, 1]]])
    logits = jax.nn.one_hot(pred, 3) * 5.0
    conf = np.asarray(seg_pretrain.confusion(logits, targets, 3))
    np.testing.assert_array_equal(conf, [[1, 0, 0], [1, 2, 0], [0, 4, 0]])
    conf = np.asarray(seg_pretrain.confusion(logits, targets, 3, jnp.array([True, False])))
    np.testing.assert_array_equal(conf, [[1, 0, 0], [1, 2, 0], [0, 0, 0]])
    loss, m = seg_pretrain.seg_loss(logits[:1], targets[:1])
    assert float(m["pixel_acc"]) == pytest.approx(3 / 4)
    assert float(m["object_pixel_acc"]) == pytest.approx(2 / 3)
    assert float(loss) > 0


def test_pretrainer_and_frame_encoder_share_the_trunk_tree():
    cfg = model_preset("cpu", use_seg=False, image_size=32, vocab_size=16)
    batch = make_dummy_batch(cfg, 1, 2, 6, 1, np.random.default_rng(0))
    model_params = LacmaModel(cfg).init(jax.random.PRNGKey(0), batch, train=False)["params"]
    net = seg_pretrain.SegPretrainNet(cfg)
    net_params = net.init(jax.random.PRNGKey(1), batch["rgb"][0], batch["depth"][0])["params"]
    trunk = seg_pretrain.trunk_of(model_params["vis_enc"])
    assert tree_shapes(seg_pretrain.trunk_of(net_params)) == tree_shapes(trunk)
    logits = net.apply({"params": net_params}, batch["rgb"][0], batch["depth"][0])
    side = seg_pretrain.output_resolution(cfg)
    assert side == 32 // 2 // 8 * seg_pretrain.UPSAMPLE
    assert logits.shape == (2, side, side, cfg.num_classes)


# ------------------------------------------------------------------ the run


def test_run_exports_the_trunk_and_learns(vision_run, data):
    run, results = vision_run
    assert results["done"] and [e["epoch"] for e in results["epochs"]] == [1, 2]
    val = results["epochs"][-1]["validation"]["valid_unseen"]
    assert 0 <= val["miou"] <= val["pixel_acc"] <= 1 and 0 < val["background_share"] < 1
    vision = load_vision(run)  # a run directory resolves to its vision/
    assert set(vision.params) == set(TRUNK_PARAMS) and not vision.config.use_seg
    assert vision.info["validation"]["valid_unseen"] == val
    losses = [json.loads(line)["loss"] for line in (run / "metrics.jsonl").read_text().splitlines()
              if json.loads(line)["tag"] == "vision/train"]
    assert losses[-1] < losses[0]  # per-pixel CE falls from its ~log(C) start
    assert "| 2 | valid_unseen |" in (run / "results.md").read_text()
    from PIL import Image

    png = np.asarray(Image.open(run / "predictions.png"))
    n = min(8, len(fr.ensure_frames(data, "valid_unseen", progress=False).seg))
    # the tiny store's 32x32 camera: rows RGB, target, prediction; one column per frame
    assert png.shape == (3 * 32, n * 32, 3)
    assert results["predictions"]["split"] == "valid_unseen"


def test_interrupted_run_resumes_exactly(data, vision_run, tmp_path):
    run = tmp_path / "cut"
    with pytest.raises(pretrain_vision.Interrupted):
        pretrain_vision.train(vision_config(data), run, progress=False, stop_after_steps=1)
    with pytest.raises(pretrain_vision.RunError, match="pass --resume"):
        pretrain_vision.train(vision_config(data), run, progress=False)
    pretrain_vision.train(vision_config(data), run, progress=False, resume=True)
    assert leaves_equal(load_vision(run).params, load_vision(vision_run[0]).params)


def test_imitation_keeps_the_pretrained_trunk_frozen(data, vision_run, tmp_path):
    run = vision_run[0]
    cfg = make_config("cpu", "et", {**TINY_MODEL, "finetune_epochs": "1",
                                     "vision_init": str(run)}, data=str(data),
                      generate_preset="")
    assert not cfg.model.use_seg  # the trunk's input: RGB-D
    imitate.train(cfg, tmp_path / "frozen", progress=False)
    trained = load_model(tmp_path / "frozen").params["vis_enc"]
    trunk = load_vision(run).params
    assert leaves_equal(seg_pretrain.trunk_of(trained), trunk)
    assert not leaves_equal(trained["proj"], jax.tree_util.tree_map(jnp.zeros_like,
                                                                      trained["proj"]))

    free = make_config("cpu", "et", {**TINY_MODEL, "finetune_epochs": "1",
                                      "vision_init": str(run), "freeze_vision": "false"},
                       data=str(data), generate_preset="")
    imitate.train(free, tmp_path / "free", progress=False)
    tuned = load_model(tmp_path / "free").params["vis_enc"]
    assert not leaves_equal(seg_pretrain.trunk_of(tuned), trunk)


def test_frozen_labels_cover_exactly_the_trunk():
    params = {"vis_enc": {"conv_0": {"kernel": 1}, "gn_2": {"scale": 1},
                          "conv_squeeze": {"kernel": 1}, "proj": {"kernel": 1}},
              "lang_enc": {"conv_0": {"kernel": 1}}}
    labels = imitate.frozen_trunk_labels(params)
    assert labels["vis_enc"]["conv_0"]["kernel"] == "frozen"
    assert labels["vis_enc"]["gn_2"]["scale"] == "frozen"
    assert labels["vis_enc"]["conv_squeeze"]["kernel"] == "train"
    assert labels["vis_enc"]["proj"]["kernel"] == "train"
    assert labels["lang_enc"]["conv_0"]["kernel"] == "train"


# ------------------------------------------------------------------ refusals


def test_refusals(data, vision_run, tmp_path):
    run = vision_run[0]
    with pytest.raises(ConfigError, match="use_seg must be false"):
        make_config("cpu", "et", {"vision_init": str(run), "model.use_seg": "true"})
    with pytest.raises(ConfigError, match="use_seg must be false"):
        pretrain_vision.make_vision_config("cpu", {"model.use_seg": "true"})
    with pytest.raises(ConfigError, match="unknown config key 'epoch'"):
        pretrain_vision.make_vision_config("cpu", {"epoch": "3"})
    with pytest.raises(ConfigError, match="unknown preset"):
        pretrain_vision.make_vision_config("tpu")
    other = make_config("cpu", "et", {**TINY_MODEL, "model.cnn_channels": "[8, 16, 8]",
                                       "vision_init": str(run)}, data=str(data),
                        generate_preset="")
    with pytest.raises(ConfigError, match="cnn_channels: trunk has"):
        imitate.train(other, tmp_path / "other", progress=False)
    assert not (tmp_path / "other" / "checkpoints").exists()
    missing = make_config("cpu", "et", {**TINY_MODEL, "vision_init": str(tmp_path / "nope")},
                          data=str(data), generate_preset="")
    with pytest.raises(CheckpointError, match="no pre-trained vision trunk"):
        imitate.train(missing, tmp_path / "missing", progress=False)


def test_cli(data, tmp_path, capsys):
    argv = ["--data", str(data), "--out", str(tmp_path), "--name", "cli", "--no-progress",
            "--compile-cache", "", "--no-generate", "--set", "epochs=1",
            "--set", "valid_splits=[\"valid_unseen\"]"]
    argv += [f"--set={k}={v}" for k, v in TINY_TRUNK.items()]
    assert pretrain_vision.main(argv) == 0
    out = capsys.readouterr().out
    assert "--set vision_init=" in out and (tmp_path / "cli" / "vision" / "vision.json").exists()
    assert pretrain_vision.main(argv) == 2  # the directory holds a run: refused, kept
    assert "pass --resume" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        pretrain_vision.main(["--set", "model.nope=1"])


def test_a_corrupt_validation_shard_stops_pretraining_before_anything_is_rendered(
        tiny_store, tmp_path):
    from lacma_mjx.data.store import StoreError
    from test_imitate import _store_with_corrupt_shard

    path, shard = _store_with_corrupt_shard(tiny_store, tmp_path)
    with pytest.raises(StoreError, match="checksum mismatch") as err:
        pretrain_vision.train(vision_config(path), tmp_path / "run", progress=False)
    assert str(shard) in str(err.value)
    assert not (path / "frames").exists()
