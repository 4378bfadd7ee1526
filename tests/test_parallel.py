"""Data parallelism (``lacma_mjx.parallel``): an imitation train step on 4 devices equals the
one-device step at the same global batch, and batches that do not split are refused.

The 4 devices are CPU devices forced by ``XLA_FLAGS=--xla_force_host_platform_device_count=4``,
which must be set before JAX starts: that part runs in a child process."""

from __future__ import annotations

import json
import os
import pathlib
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from conftest import TINY_GEN_CONFIG, store_contents

from lacma_mjx import parallel

ROOT = pathlib.Path(__file__).resolve().parents[1]
FOUR_CPUS = {"XLA_FLAGS": "--xla_force_host_platform_device_count=4", "JAX_PLATFORMS": "cpu"}

CHILD = textwrap.dedent('''
    import json, sys
    import jax, jax.numpy as jnp, numpy as np
    from lacma_mjx import parallel
    from lacma_mjx.model import LacmaModel, LossWeights, make_dummy_batch, model_preset
    from train.imitate import build_train_step, stage_key
    import optax

    assert jax.device_count() == 4, jax.devices()
    cfg = model_preset("cpu", d_model=32, num_heads=2, ff_dim=32, contrastive_dim=16,
                       cnn_channels=(8, 8, 8), cnn_out_channels=4, norm_groups=4,
                       seg_embed_dim=4, vocab_size=64, num_meta_actions=8, image_size=32,
                       input_pool=1)
    batch = make_dummy_batch(cfg, 8, 16, 16, 4, np.random.default_rng(0))
    model = LacmaModel(cfg)
    params = model.init({"params": jax.random.PRNGKey(0), "dropout": jax.random.PRNGKey(1),
                         "gumbel": jax.random.PRNGKey(2)}, batch, train=False)["params"]
    tx = optax.sgd(0.1)  # (Adam would turn float-level differences of ~0 gradients into
    # steps of lr: sgd keeps the weights a linear read-out of the reduced gradients)
    step = build_train_step(model, tx, LossWeights.finetune())
    key = stage_key(0, 1)

    def run(mesh):
        state = parallel.replicate({"params": params, "opt_state": tx.init(params),
                                    "step": jnp.zeros((), jnp.int32)}, mesh)
        losses = []
        for _ in range(3):
            state, m = step(state, parallel.shard_batch(batch, mesh), key)
            losses.append(float(m["loss"]))
        return state, losses

    one, l1 = run(None)
    mesh = parallel.data_mesh()
    four, l4 = run(mesh)
    shard = parallel.shard_batch(batch, mesh)["rgb"]
    leaf = jax.tree_util.tree_leaves(four["params"])[0]
    diff = max(float(np.abs(np.asarray(a) - np.asarray(b)).max())
               for a, b in zip(jax.tree_util.tree_leaves(one["params"]),
                               jax.tree_util.tree_leaves(four["params"])))
    scale = max(float(np.abs(np.asarray(a)).max())
                for a in jax.tree_util.tree_leaves(one["params"]))
    env_like = {"obs": np.zeros((8, 3)), "order": np.arange(5), "draws": np.int32(8)}
    placed = parallel.shard_leading(env_like, mesh, 8)
    placement = {k: [len(v.sharding.device_set), v.sharding.is_fully_replicated]
                 for k, v in placed.items()}
    try:
        parallel.shard_batch({k: v[:6] for k, v in batch.items()}, mesh)
        refused = ""
    except parallel.ParallelError as e:
        refused = str(e)
    print(json.dumps({"losses_one": l1, "losses_four": l4, "param_diff": diff,
                      "param_scale": scale, "mesh": mesh.size,
                      "batch_devices": len(shard.sharding.device_set),
                      "shard_rows": shard.addressable_shards[0].data.shape[0],
                      "params_replicated": leaf.sharding.is_fully_replicated,
                      "refused": refused, "env_placement": placement}))
''')


def run_on_four_devices(code: str, *args: str, timeout: int = 900) -> str:
    """Runs ``code`` in a child Python that sees 4 CPU devices; returns its stdout."""
    env = dict(os.environ, PYTHONPATH=str(ROOT), **FOUR_CPUS)
    out = subprocess.run([sys.executable, "-c", code, *args], cwd=ROOT, env=env,
                         capture_output=True, text=True, timeout=timeout)
    assert out.returncode == 0, out.stderr[-3000:]
    return out.stdout


@pytest.fixture(scope="module")
def four_devices() -> dict:
    return json.loads(run_on_four_devices(CHILD).strip().splitlines()[-1])


def test_four_device_step_equals_the_one_device_step(four_devices):
    r = four_devices
    assert r["mesh"] == 4 and r["batch_devices"] == 4 and r["shard_rows"] == 2
    assert r["params_replicated"]
    # three SGD steps: the gradients are reduced over the devices by XLA, so the losses and
    # the weights follow the one-device run to float tolerance
    np.testing.assert_allclose(r["losses_four"], r["losses_one"], rtol=1e-5)
    assert r["losses_one"][0] != r["losses_one"][2]  # the steps did move the weights
    assert r["param_diff"] <= 1e-5 * max(1.0, r["param_scale"])


def test_a_batch_that_does_not_split_is_refused(four_devices):
    assert "does not split over 4 devices" in four_devices["refused"]


def test_env_state_rows_split_and_the_rest_replicated(four_devices):
    # PPO's env state: arrays with one row per env slot are split over the devices, the
    # pool order (another length) and scalars are on every device whole
    place = four_devices["env_placement"]
    assert place["obs"] == [4, False]
    assert place["order"] == [4, True] and place["draws"] == [4, True]


def test_one_device_needs_no_mesh():
    import jax

    assert parallel.data_mesh(jax.devices()[:1]) is None
    tree = {"a": np.arange(3)}
    assert parallel.replicate(tree, None) is tree
    assert parallel.process_rows(8, None) == slice(0, 8)
    parallel.check_divisible(7, None)  # nothing to split


def test_multi_host_variables_must_come_together(monkeypatch):
    monkeypatch.setenv("JAX_COORDINATOR_ADDRESS", "10.0.0.1:1234")
    monkeypatch.delenv("JAX_NUM_PROCESSES", raising=False)
    monkeypatch.setenv("JAX_PROCESS_ID", "0")
    with pytest.raises(parallel.ParallelError, match="JAX_NUM_PROCESSES not set"):
        parallel.initialize_distributed()
    monkeypatch.delenv("JAX_COORDINATOR_ADDRESS")
    assert parallel.initialize_distributed() is False  # a one-host run


GENERATE = textwrap.dedent('''
    import json, sys
    from lacma_mjx import parallel
    from lacma_mjx.data import generate as gen
    print("devices", parallel.data_mesh().size)
    cfg = json.loads(sys.argv[1])
    gen.generate(gen.GenConfig(**cfg), sys.argv[2], progress=False, workers=0)
    try:
        gen.generate(gen.GenConfig(**dict(cfg, batch=6)), sys.argv[3], progress=False,
                     workers=0)
        print("not refused")
    except parallel.ParallelError as e:
        print(e)
''')


def test_generation_on_four_devices_stores_the_one_device_episodes(tiny_store, tmp_path):
    """The tiny store generated with its env slots split over 4 devices holds exactly the
    bytes of the one-device store of the same seed (every env's computation is its own);
    a batch that does not split is refused before anything is written."""
    import dataclasses

    from lacma_mjx.data import generate as gen

    cfg = dataclasses.asdict(gen.GenConfig(**TINY_GEN_CONFIG))
    out, bad = tmp_path / "four", tmp_path / "bad"
    said = run_on_four_devices(GENERATE, json.dumps(cfg), str(out), str(bad), timeout=1500)
    assert "devices 4" in said and "batch 6 does not split over 4 devices" in said
    assert not bad.exists()
    assert store_contents(out) == store_contents(tiny_store)
