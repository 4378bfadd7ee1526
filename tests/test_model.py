"""LACMA transformer: masks, causality, heads, MA conditioning, losses, ablations, config.

CPU-cheap on purpose: compiling, not running, is what costs here. One cpu-preset model at
16x16 frames is shared by the module fixtures; configs whose parameter tree matches it reuse
its parameters, the others get random ones without an init compile; everything (even the
small checks) runs under jit with XLA's CPU options that compile ~3x faster (LLVM level 0,
no fusion emitters) -- eager ops would compile every primitive at full optimisation; keys
are rbg (threefry's hash is a lot of HLO).
"""

from __future__ import annotations

import dataclasses
import json
import math

import jax
import jax.numpy as jnp
import numpy as np
import optax
import pytest

from lacma_mjx.model import (LacmaModel, LossWeights, ModelConfig, attention_mask,
                             compute_losses, contrastive_loss, init_params, language_mask,
                             make_dummy_batch, make_rngs, model_preset, shift_actions,
                             straight_through_gumbel)

OPTS = {"xla_backend_optimization_level": 0, "xla_cpu_use_fusion_emitters": False}
B, T, L, S = 3, 8, 16, 3
T_KEYS = ("action_logits", "object_logits", "ma_logits", "boundary_logits", "progress", "z_v",
          "frame_proj", "ma_condition")


def key(seed: int) -> jax.Array:
    return jax.random.key(seed, impl="rbg")


def jit(f, **kw):
    return jax.jit(f, compiler_options=OPTS, **kw)


# ---------------------------------------------------------------------------- fixtures
@pytest.fixture(scope="module")
def cfg() -> ModelConfig:
    # LACMA (contrastive + Gumbel MA); no dropout so train=True is deterministic but for Gumbel
    return model_preset("cpu", image_size=16, dropout=0.0, vis_dropout=0.0)


@pytest.fixture(scope="module")
def batch(cfg) -> dict:
    return make_dummy_batch(cfg, B, T, L, S, np.random.default_rng(0))


@pytest.fixture(scope="module")
def params(cfg, batch):
    return init_params(cfg, key(0), batch, compiler_options=OPTS)


@pytest.fixture(scope="module")
def forward(cfg):
    model = LacmaModel(cfg)
    return jit(lambda p, b: model.apply({"params": p}, b, train=False))


@pytest.fixture(scope="module")
def outputs(forward, params, batch):
    return jax.device_get(forward(params, batch))


_STEPS: dict = {}


def train_step(cfg: ModelConfig, weights: LossWeights, lr: float = 3e-3):
    """Jitted adam step of ``cfg`` (cached: the overfit and ablation tests share one)."""
    k = (cfg, weights, lr)
    if k not in _STEPS:
        model, opt = LacmaModel(cfg), optax.adam(lr)

        def loss_fn(p, b, rng):
            out = model.apply({"params": p}, b, train=True, rngs=make_rngs(rng))
            return compute_losses(out, b, weights)

        def step(p, s, b, rng):
            (_, metrics), g = jax.value_and_grad(loss_fn, has_aux=True)(p, b, rng)
            u, s = opt.update(g, s, p)
            gnorm = jnp.sqrt(sum(jnp.sum(x * x) for x in jax.tree_util.tree_leaves(g)))
            return optax.apply_updates(p, u), s, dict(metrics, grad_norm=gnorm)

        _STEPS[k] = (jit(step), opt)
    return _STEPS[k]


# ---------------------------------------------------------------------------- config
def test_config_validation():
    cases = [(dict(d_model=66, num_heads=4), "d_model"),
             (dict(ma_condition="sampled"), "ma_condition"),
             (dict(ma_condition="gumbel", ma_head=False), "ma_head"),
             (dict(ma_condition="labels", ma_head=False), "ma_head"),
             (dict(image_size=20), "image_size"),
             (dict(dropout=1.0), "dropout"),
             (dict(gumbel_tau=0.0), "gumbel_tau"),
             (dict(vocab_size=0), "vocab_size"),
             (dict(norm_groups=3), "norm_groups"),
             (dict(action_attention="last"), "action_attention")]
    for kw, field in cases:
        with pytest.raises(ValueError, match=field):
            model_preset("cpu", **kw)
    with pytest.raises(ValueError, match="preset"):
        model_preset("tpu")
    ModelConfig(ma_head=False, ma_condition="none")  # E.T. baseline is valid


def test_config_json_round_trip():
    gpu = model_preset("gpu", vocab_size=123, ma_condition="labels")
    assert (gpu.d_model, gpu.lang_layers, gpu.mm_layers, gpu.num_heads, gpu.ff_dim) == \
        (768, 2, 2, 12, 768)
    for c in (gpu, model_preset("cpu", contrastive=False, ma_head=False, ma_condition="none")):
        text = json.dumps(c.to_json())
        assert ModelConfig.from_json(text) == c
        assert ModelConfig.from_json(json.loads(text)) == c
        assert ModelConfig.from_json(text).fingerprint == c.fingerprint
    assert gpu.fingerprint != dataclasses.replace(gpu, gumbel_tau=0.5).fingerprint
    with pytest.raises(ValueError, match="unknown fields"):
        ModelConfig.from_json({**gpu.to_json(), "n_layers": 3})


def test_config_action_attention_default_and_legacy_json():
    # a fresh config has E.T.'s mask; the wide one is an option that round-trips
    assert ModelConfig().action_attention == "previous"
    assert model_preset("cpu").action_attention == "previous"
    wide = model_preset("cpu", action_attention="all")
    assert ModelConfig.from_json(json.dumps(wide.to_json())) == wide
    fresh = model_preset("cpu")
    assert ModelConfig.from_json(fresh.to_json()) == fresh
    # a config exported before the field existed was trained with the wide mask: it loads
    # as "all", everything else as written
    old = {k: v for k, v in fresh.to_json().items() if k != "action_attention"}
    loaded = ModelConfig.from_json(old)
    assert loaded.action_attention == "all"
    assert loaded == dataclasses.replace(fresh, action_attention="all")
    assert ModelConfig.from_json(json.dumps(old)).action_attention == "all"


# ---------------------------------------------------------------------------- masks
def test_attention_mask_previous_action_hand_worked():
    # L=2, T=3, all real: l0 l1 | f0 f1 f2 | a0 a1 a2, a_t = the action of step t-1 (a0: start)
    # E.T. (the default): frame t and action row t see language, frames <= t, action token t
    expected = np.array([
        # l0 l1 f0 f1 f2 a0 a1 a2
        [1, 1, 0, 0, 0, 0, 0, 0],  # l0: language only
        [1, 1, 0, 0, 0, 0, 0, 0],  # l1
        [1, 1, 1, 0, 0, 1, 0, 0],  # f0: language, f0, a0 (the start token)
        [1, 1, 1, 1, 0, 0, 1, 0],  # f1: language, f0-1, a1 (= action 0) only
        [1, 1, 1, 1, 1, 0, 0, 1],  # f2: language, f0-2, a2 (= action 1) only
        [1, 1, 1, 0, 0, 1, 0, 0],  # a0 mirrors f0
        [1, 1, 1, 1, 0, 0, 1, 0],  # a1 mirrors f1
        [1, 1, 1, 1, 1, 0, 0, 1],  # a2 mirrors f2
    ], bool)
    wide = expected.copy()  # "all": action tokens <= t
    wide[[3, 6], 5] = True
    wide[[4, 7], 5:7] = True
    lm, sm = np.ones((1, 2), bool), np.ones((1, 3), bool)
    masks = jit(lambda lm, sm: (attention_mask(lm, sm), attention_mask(lm, sm, "previous"),
                                attention_mask(lm, sm, "all")))
    default, previous, all_ = jax.device_get(masks(lm, sm))
    np.testing.assert_array_equal(previous[0, 0], expected)
    np.testing.assert_array_equal(default[0, 0], expected)  # E.T.'s is the default
    np.testing.assert_array_equal(all_[0, 0], wide)
    with pytest.raises(ValueError, match="action_attention"):
        attention_mask(lm, sm, "last")


@pytest.mark.parametrize("action_attention", ["previous", "all"])
def test_attention_mask_truth_table(action_attention):
    # one episode: 2 real tokens + 1 pad, 2 real steps + 1 pad
    # order: l0 l1 l2* | f0 f1 f2* | a0 a1 a2*   (a_t holds the action of step t-1)
    wide = action_attention == "all"
    expected = np.array([
        # l0 l1 l2 f0 f1 f2 a0 a1 a2
        [1, 1, 0, 0, 0, 0, 0, 0, 0],  # l0: language only
        [1, 1, 0, 0, 0, 0, 0, 0, 0],  # l1
        [0, 0, 1, 0, 0, 0, 0, 0, 0],  # l2 (pad): itself only (no NaN row)
        [1, 1, 0, 1, 0, 0, 1, 0, 0],  # f0: language, f0, a0 (= start token)
        [1, 1, 0, 1, 1, 0, wide, 1, 0],  # f1: language, f0-1, a1 (action 0) [and a0]
        [0, 0, 0, 0, 0, 1, 0, 0, 0],  # f2 (pad)
        [1, 1, 0, 1, 0, 0, 1, 0, 0],  # a0 mirrors f0
        [1, 1, 0, 1, 1, 0, wide, 1, 0],  # a1 mirrors f1
        [0, 0, 0, 0, 0, 0, 0, 0, 1],  # a2 (pad)
    ], bool)
    lang_mask = np.array([[1, 1, 0], [1, 1, 1]], bool)
    step_mask = np.array([[1, 1, 0], [1, 1, 1]], bool)
    masks = jit(lambda lm, sm, a: (attention_mask(lm, sm, action_attention), language_mask(lm),
                                   shift_actions(a, 13)))
    m, lm, shifted = jax.device_get(masks(lang_mask, step_mask, np.array([[4, 7, 12]])))
    assert m.shape == (2, 1, 9, 9) and m.dtype == bool
    np.testing.assert_array_equal(m[0, 0], expected)
    # the all-real row against the rules written out position by position
    kind = ["l"] * 3 + ["f"] * 3 + ["a"] * 3
    step = [-1] * 3 + [0, 1, 2] * 2
    for q in range(9):
        for k in range(9):
            if kind[q] == "l":
                rule = kind[k] == "l"
            elif kind[k] == "a" and not wide:
                rule = step[k] == step[q]
            else:
                rule = kind[k] == "l" or step[k] <= step[q]
            assert m[1, 0, q, k] == rule, (q, k)
    np.testing.assert_array_equal(lm[0, 0], expected[:3, :3])
    assert lm.shape == (2, 1, 3, 3) and lm[1, 0].all()
    np.testing.assert_array_equal(shifted, [[13, 4, 7]])


# ---------------------------------------------------------------------------- model
def test_dummy_batch_follows_contract(cfg, batch):
    b = batch
    assert b["lang"].dtype == np.int32 and b["rgb"].dtype == np.uint8
    assert b["depth"].dtype == np.float16 and b["seg"].dtype == np.uint8
    assert b["rgb"].shape == (B, T, 16, 16, 3) and b["instr_index"].shape == (B, S)
    for i in range(B):
        n, k = int(b["length"][i]), int(b["num_subgoals"][i])
        assert b["step_mask"][i].sum() == n and b["instr_mask"][i].sum() == k
        assert (b["lang"][i, b["instr_index"][i, :k]] == 3).all()  # <<instr>> markers
        assert b["actions"][i, n - 1] == 12 and b["ma_labels"][i, n - 1] == -1
        sub = b["subgoal"][i, :n]
        assert sub[0] == 0 and sub[-1] == k - 1 and (np.diff(sub) >= 0).all()
        np.testing.assert_array_equal(b["interact"][i], (b["actions"][i] >= 5)
                                      & (b["actions"][i] <= 11) & b["step_mask"][i])


def test_output_shapes(cfg, params, batch, outputs):
    with pytest.raises(ValueError, match="image_size"):  # checked before any tracing
        LacmaModel(cfg).apply({"params": params}, dict(batch, rgb=batch["rgb"][:, :, :8]),
                              train=False)
    p, c, m = cfg.contrastive_dim, cfg.num_classes, cfg.num_meta_actions
    shapes = {"action_logits": (B, T, 13), "object_logits": (B, T, c), "ma_logits": (B, T, m),
              "boundary_logits": (B, T), "progress": (B, T, 2), "z_v": (B, T, cfg.d_model),
              "frame_proj": (B, T, p), "instr_proj": (B, S, p), "log_temp": (),
              "ma_condition": (B, T, m)}
    assert {k: v.shape for k, v in outputs.items()} == shapes
    for k, v in outputs.items():  # padded steps/tokens included: no NaN from masked rows
        assert np.isfinite(v).all(), k
    assert float(outputs["log_temp"]) == 0.0  # temperature 1 at init
    np.testing.assert_allclose(np.linalg.norm(outputs["frame_proj"], axis=-1), 1, atol=1e-5)
    np.testing.assert_allclose(np.linalg.norm(outputs["instr_proj"], axis=-1), 1, atol=1e-5)
    assert ((outputs["progress"] > 0) & (outputs["progress"] < 1)).all()
    # evaluation conditions on the argmax of the model's own MA logits (no sampling)
    argmax = np.eye(m)[outputs["ma_logits"].argmax(-1)]
    np.testing.assert_array_equal(outputs["ma_condition"], argmax)


# float32 reassociation across sequence lengths moves values by ~1e-5; a leak moves them by
# more than 1e-3 (the changed step itself is checked to move that much)
def _close_before(a, b, k, atol=1e-4):
    for name in T_KEYS:
        np.testing.assert_allclose(a[name][:, :k], b[name][:, :k], atol=atol, err_msg=name)


@pytest.fixture(scope="module")
def wide_forward(cfg):
    """``forward`` with the wider action mask ("all"; same parameter tree)."""
    model = LacmaModel(dataclasses.replace(cfg, action_attention="all"))
    return jit(lambda p, b: model.apply({"params": p}, b, train=False))


@pytest.mark.parametrize("action_attention", ["previous", "all"])
def test_causality(cfg, forward, wide_forward, params, batch, outputs, action_attention):
    """Closed-loop evaluation runs the model on prefixes padded to a window: under either
    action mask, outputs at step t depend on nothing after t and on no padding."""
    assert cfg.action_attention == "previous" and cfg.mm_layers == 1
    if action_attention == "all":
        forward = wide_forward
        outputs = jax.device_get(forward(params, batch))
    rng = np.random.default_rng(1)
    k = 4
    assert batch["step_mask"][:, k].any()
    real = batch["step_mask"][:, k]
    # 1. change every frame and action from step k on
    changed = {n: v.copy() for n, v in batch.items()}
    changed["rgb"][:, k:] = rng.integers(0, 256, changed["rgb"][:, k:].shape)
    changed["depth"][:, k:] = rng.uniform(0, 6, changed["depth"][:, k:].shape)
    changed["seg"][:, k:] = rng.integers(0, cfg.num_classes, changed["seg"][:, k:].shape)
    changed["actions"][:, k:] = (changed["actions"][:, k:] + 1) % 13
    out = jax.device_get(forward(params, changed))
    _close_before(out, outputs, k)
    assert not np.allclose(out["z_v"][real, k], outputs["z_v"][real, k], atol=1e-3)
    # 2. change only a_{k-1}: action token k holds it, so step k sees it and step k-1 not
    changed = {n: v.copy() for n, v in batch.items()}
    changed["actions"][:, k - 1] = (changed["actions"][:, k - 1] + 5) % 13
    out = jax.device_get(forward(params, changed))
    _close_before(out, outputs, k)
    assert not np.allclose(out["z_v"][real, k], outputs["z_v"][real, k], atol=1e-3)
    # 3. change only a_{k-2} (action token k-1): step k-1 sees it; with one layer, E.T.'s
    # mask hides it from step k (and every other step), the wide mask shows it to steps >= k-1
    changed = {n: v.copy() for n, v in batch.items()}
    changed["actions"][:, k - 2] = (changed["actions"][:, k - 2] + 5) % 13
    out = jax.device_get(forward(params, changed))
    _close_before(out, outputs, k - 1)
    prev = batch["step_mask"][:, k - 1]
    assert not np.allclose(out["z_v"][prev, k - 1], outputs["z_v"][prev, k - 1], atol=1e-3)
    if action_attention == "previous":
        for name in T_KEYS:
            np.testing.assert_allclose(out[name][:, k:], outputs[name][:, k:], atol=1e-4,
                                       err_msg=name)
    else:
        assert not np.allclose(out["z_v"][real, k], outputs["z_v"][real, k], atol=1e-3)
    # 4. steps from k on turned into padding holding garbage: steps < k unchanged
    padded = {n: v.copy() for n, v in batch.items()}
    padded["step_mask"][:, k:] = False
    padded["rgb"][:, k:] = rng.integers(0, 256, padded["rgb"][:, k:].shape)
    padded["depth"][:, k:] = rng.uniform(0, 6, padded["depth"][:, k:].shape)
    padded["seg"][:, k:] = rng.integers(0, cfg.num_classes, padded["seg"][:, k:].shape)
    padded["actions"][:, k:] = rng.integers(0, 13, padded["actions"][:, k:].shape)
    out = jax.device_get(forward(params, padded))
    _close_before(out, outputs, k)
    # 5. remove the steps from k on and pad the language further (positions use the real
    # language length, so neither changes steps < k)
    cut = {n: (v[:, :k] if v.ndim >= 2 and v.shape[1] == T and n not in ("lang", "lang_mask")
               else v) for n, v in batch.items()}
    cut["lang"] = np.pad(batch["lang"], ((0, 0), (0, 8)))
    cut["lang_mask"] = np.pad(batch["lang_mask"], ((0, 0), (0, 8)))
    out = jax.device_get(forward(params, cut))
    assert out["action_logits"].shape == (B, k, 13)
    _close_before(out, outputs, k)
    np.testing.assert_allclose(out["instr_proj"], outputs["instr_proj"], atol=2e-5)


def test_gumbel_straight_through():
    rng = np.random.default_rng(0)
    logits = rng.standard_normal((6, 10)).astype(np.float32)
    w = rng.standard_normal((6, 10)).astype(np.float32)

    @jit
    def check(x, w, key, tau):
        g = jax.random.gumbel(key, x.shape)
        y = straight_through_gumbel(x, key, tau)
        st = jax.grad(lambda x: jnp.sum(w * straight_through_gumbel(x, key, tau)))(x)
        ref = jax.grad(lambda x: jnp.sum(w * jax.nn.softmax((x + g) / tau)))(x)
        return y, jnp.argmax(x + g, -1), st, ref

    for tau in (1.0, 0.5):
        y, want, st, ref = jax.device_get(check(logits, w, jax.random.PRNGKey(2), tau))
        assert set(np.unique(y)) == {0.0, 1.0} and (y.sum(-1) == 1).all()  # exact one-hot
        np.testing.assert_array_equal(y.argmax(-1), want)
        assert np.abs(st).max() > 1e-3
        np.testing.assert_allclose(st, ref, rtol=1e-5, atol=1e-6)  # = softmax's gradient


def test_labels_condition(cfg, params, batch):
    # same parameter tree as the shared model; dropout on, so the dropout path runs too
    lcfg = dataclasses.replace(cfg, ma_condition="labels", dropout=0.1, vis_dropout=0.3)
    model = LacmaModel(lcfg)
    train = jit(lambda p, b, r: model.apply({"params": p}, b, train=True, rngs=make_rngs(r)))
    evaluate = jit(lambda p, b: model.apply({"params": p}, b, train=False))
    m = lcfg.num_meta_actions
    other = dict(batch, ma_labels=np.where(batch["ma_labels"] >= 0,
                                           (batch["ma_labels"] + 3) % m, -1))
    a = jax.device_get(train(params, batch, key(5)))
    b = jax.device_get(train(params, other, key(5)))
    labels = batch["ma_labels"]
    onehot = np.eye(m)[np.clip(labels, 0, None)] * (labels >= 0)[..., None]
    np.testing.assert_array_equal(a["ma_condition"], onehot)  # zeros where the label is -1
    # MA enters the action head only: new labels change the action logits, nothing else
    np.testing.assert_allclose(a["z_v"], b["z_v"], atol=1e-6)
    np.testing.assert_allclose(a["ma_logits"], b["ma_logits"], atol=1e-6)
    lab = labels >= 0
    assert not np.allclose(a["action_logits"][lab], b["action_logits"][lab], atol=1e-4)
    # evaluation: the model's own argmax, labels ignored
    ea, eb = jax.device_get(evaluate(params, batch)), jax.device_get(evaluate(params, other))
    np.testing.assert_array_equal(ea["ma_condition"], np.eye(m)[ea["ma_logits"].argmax(-1)])
    np.testing.assert_allclose(ea["action_logits"], eb["action_logits"], atol=1e-6)


# ---------------------------------------------------------------------------- losses
def _contrastive_case():
    """2 episodes x 2 sub-goals in 2-D, plus a padded instruction and a padded frame."""
    e0, e1 = np.array([1.0, 0.0]), np.array([0.0, 1.0])
    instr = np.stack([[e0, e1, e0], [-e0, -e1, e0]]).astype(np.float32)  # slot 2: padding
    instr_mask = np.array([[1, 1, 0], [1, 1, 0]], bool)
    # ep0 frames match their instruction; ep1 frame 1 points at ep0's first instruction
    frames = np.stack([[e0, e1, e0], [-e0, e0, e1]]).astype(np.float32)
    subgoal = np.array([[0, 1, 0], [0, 1, 1]])
    step_mask = np.array([[1, 1, 0], [1, 1, 0]], bool)  # frame 2: padding
    return frames, instr, subgoal, step_mask, instr_mask


def test_contrastive_loss_hand_computed():
    frames, instr, subgoal, step_mask, instr_mask = _contrastive_case()
    e = math.e

    f = jit(contrastive_loss)

    def loss(log_temp, task_index):
        v, m = f(frames, instr, np.float32(log_temp), subgoal, step_mask, instr_mask,
                 np.array(task_index))
        return float(v), float(m["retrieval_acc"])

    # different tasks: every real instruction of the batch is in each denominator; per frame
    # the logits are a permutation of (1, 0, -1, 0) / temperature
    full = math.log(e + 2 + 1 / e)
    want = (3 * (full - 1) + (full - 0)) / 4  # three frames hit (logit 1), one misses (0)
    got, acc = loss(0.0, [0, 1])
    assert got == pytest.approx(want, abs=1e-5) and acc == pytest.approx(0.75)
    intra_only = (3 * (math.log(e + 1) - 1) + math.log(1 + 1 / e)) / 4
    inter_only = (3 * (math.log(e + 1 + 1 / e) - 1) + math.log(e + 1 + 1 / e)) / 4
    assert abs(got - intra_only) > 0.1 and abs(got - inter_only) > 0.1
    # temperature 0.5 doubles the logits
    full2 = math.log(e ** 2 + 2 + e ** -2)
    got, _ = loss(math.log(0.5), [0, 1])
    assert got == pytest.approx((3 * (full2 - 2) + full2) / 4, abs=1e-4)
    # two annotations of one task: the other row's instructions are not negatives
    got, acc = loss(0.0, [7, 7])
    assert got == pytest.approx(intra_only, abs=1e-5) and acc == pytest.approx(1.0)


def test_compute_losses_masks_and_guards(cfg, outputs, batch):
    losses = jit(compute_losses, static_argnames="weights")
    total, m = losses(outputs, batch)
    assert np.isfinite(float(total)) and float(total) == pytest.approx(float(m["loss"]))
    parts = ("action", "object", "ma", "boundary", "progress", "contrastive")
    w = LossWeights()
    want = sum(getattr(w, n) * float(m[f"{n}_loss"]) for n in parts)
    assert float(total) == pytest.approx(want, rel=1e-5)
    for k in ("action_acc", "object_acc", "ma_acc", "retrieval_acc"):
        assert 0.0 <= float(m[k]) <= 1.0
    # action CE by hand over the real steps only
    x = outputs["action_logits"].astype(np.float64)
    logp = x - x.max(-1, keepdims=True)
    logp -= np.log(np.exp(logp).sum(-1, keepdims=True))
    ce = -np.take_along_axis(logp, batch["actions"][..., None], -1)[..., 0]
    assert float(m["action_loss"]) == pytest.approx(ce[batch["step_mask"]].mean(), rel=1e-5)
    # nothing to count (no interaction, no MA label): finite zeros, not 0/0
    empty = dict(batch, interact=np.zeros_like(batch["interact"]),
                 ma_labels=np.full_like(batch["ma_labels"], -1))
    total, m = losses(outputs, empty, weights=LossWeights(object=0.0))
    assert np.isfinite(float(total))
    assert float(m["object_loss"]) == 0.0 and float(m["ma_loss"]) == 0.0
    # a positive weight on a missing output is an error; a zero weight is not
    no_ma = {k: v for k, v in outputs.items() if k not in ("ma_logits", "boundary_logits")}
    with pytest.raises(ValueError, match="ma"):
        compute_losses(no_ma, batch)
    _, m = losses(no_ma, batch, weights=LossWeights(ma=0.0, boundary=0.0))
    assert "ma_loss" not in m and np.isfinite(float(m["loss"]))
    # stage presets
    assert LossWeights.pretrain().action == 0.0 and LossWeights.finetune().ma == 0.0


def test_metric_counts_weigh_each_metric_by_its_items(outputs, batch):
    """Every metric of compute_losses has a count; hand-counted on a constructed batch."""
    from lacma_mjx.model.losses import metric_counts

    _, m = compute_losses(outputs, batch)
    counts = {k: int(v) for k, v in jax.device_get(metric_counts(batch)).items()}
    assert set(m) <= set(counts)
    b = dict(batch)
    step = np.zeros_like(b["step_mask"])
    step[0, :3] = True  # 3 real steps, in row 0
    inter = np.zeros_like(b["interact"])
    inter[0, 1] = inter[0, 5] = True  # one interaction on a real step, one past the end
    ma = np.full_like(b["ma_labels"], -1)
    ma[0, :2] = 0  # 2 labelled steps
    instr = np.zeros_like(b["instr_mask"])
    instr[0, 0] = True  # only instruction 0 of row 0 is real
    sub = np.zeros_like(b["subgoal"])
    sub[0, 2] = 1  # step 2 belongs to a padded instruction
    b.update(step_mask=step, interact=inter, ma_labels=ma, instr_mask=instr, subgoal=sub)
    c = {k: int(v) for k, v in jax.device_get(metric_counts(b)).items()}
    assert (c["action_loss"], c["object_acc"], c["ma_loss"], c["retrieval_acc"]) == (3, 1, 2, 2)


# ---------------------------------------------------------------------------- training
def test_overfit_one_batch(cfg, params, batch):
    step, opt = train_step(cfg, LossWeights())
    model = LacmaModel(cfg)
    evaluate = jit(lambda p, b: compute_losses(model.apply({"params": p}, b, train=False), b)[1])
    p, s = params, opt.init(params)
    for i in range(400):
        p, s, metrics = step(p, s, batch, key(i))
        if i % 25 == 24:
            m = jax.device_get(evaluate(p, batch))  # eval mode: argmax MA, no Gumbel noise
            if m["action_loss"] < 0.05:
                break
    assert m["action_loss"] < 0.05 and m["action_acc"] == 1.0, (i, m)
    print(f"overfit: action loss {m['action_loss']:.4f} after {i + 1} steps")


def _fake_params(cfg: ModelConfig, batch: dict) -> dict:
    """Random parameters of the right tree without compiling an init: LN scale 1, biases 0,
    log_temp 0, other arrays N(0, 1 / fan_in)."""
    shapes = jax.eval_shape(lambda r: LacmaModel(cfg).init({"params": r}, batch, train=False),
                            key(0))["params"]
    rng = np.random.default_rng(0)

    def fill(path, leaf):
        name = str(path[-1].key)
        if name == "scale":
            return np.ones(leaf.shape, np.float32)
        if name in ("bias", "log_temp"):
            return np.zeros(leaf.shape, np.float32)
        fan_in = int(np.prod(leaf.shape[:-1])) if len(leaf.shape) > 1 else 1
        return (rng.standard_normal(leaf.shape) / math.sqrt(fan_in)).astype(np.float32)

    return jax.tree_util.tree_map_with_path(fill, shapes)


@pytest.mark.parametrize("contrastive", [False, True])
@pytest.mark.parametrize("ma_condition", ["none", "gumbel", "labels"])
def test_ablation_train_step(cfg, params, batch, contrastive, ma_condition):
    ma = ma_condition != "none"
    acfg = dataclasses.replace(cfg, contrastive=contrastive, ma_head=ma, ma_condition=ma_condition)
    weights = LossWeights(ma=float(ma), boundary=float(ma), contrastive=float(contrastive))
    same_tree = contrastive and ma  # the shared model's tree (its own config when gumbel)
    p0 = params if same_tree else _fake_params(acfg, batch)
    step, opt = train_step(acfg, weights)
    p, _, metrics = step(p0, opt.init(p0), batch, key(1))
    metrics = jax.device_get(metrics)
    assert np.isfinite(metrics["loss"]) and np.isfinite(metrics["grad_norm"])
    assert metrics["grad_norm"] > 0
    assert ("ma_loss" in metrics) == ma and ("contrastive_loss" in metrics) == contrastive
    leaves = jax.tree_util.tree_leaves(jax.device_get(p))
    assert all(np.isfinite(x).all() for x in leaves)
