"""The actor-critic of PPO fine-tuning: the LACMA transformer on its history window, a value
head on its trunk, and the (action, class) factored categorical it acts with.

The actor is exactly the imitation model (``LacmaModel``, its parameters under
``params["model"]``, exported as they are for ``train.evaluate``), run as closed-loop
evaluation runs it with a window (``eval.rollout.ModelAgent``): the last K frames and previous
actions of the episode, left-aligned, ``step_mask`` = the steps so far, logits read at the
current step. Brax has no discrete distribution, so ``FactoredCategorical`` implements brax's
``ParametricDistribution`` for the pair: the action over the 13 ALFRED actions and, for an
interaction, the target class over classes 1.. (the env picks the instance, as ALFRED / E.T.
do with masks); navigation actions and Stop carry class 0. Log-probability, entropy and KL of
that factorisation are exact:

    log p(a, c) = log p(a) + [a interacts] log p(c)
    H = H(a) + P(interacts) H(c)
    KL(p || q) = KL(p_a || q_a) + P_p(interacts) KL(p_c || q_c)

The critic (``ValueHead``) is a fresh two-layer MLP on the transformer's state z^v_t at the
current step (optionally with its gradient stopped there, so the value loss leaves the
pre-trained trunk to the policy loss).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import flax.linen as nn
import jax
import jax.numpy as jnp
from brax.training.distribution import ParametricDistribution

from lacma_mjx.model.config import ModelConfig
from lacma_mjx.model.transformer import LacmaModel, VisualEncoder
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import Action, NUM_ACTIONS

FRAME_KEYS = ("rgb", "depth", "seg")


class _Identity:
    """The identity bijector (brax's postprocessor slot)."""

    def forward(self, x):
        return x

    def inverse(self, y):
        return y

    def forward_log_det_jacobian(self, x):
        return jnp.zeros(x.shape[:-1], jnp.float32)


def _is_interaction(a: jax.Array) -> jax.Array:
    return (a >= Action.PICKUP) & (a <= Action.SLICE)


class _Factored:
    """The distribution of one set of parameters (``FactoredCategorical.create_dist``)."""

    def __init__(self, logits: jax.Array, num_actions: int):
        self.action_logp = jax.nn.log_softmax(logits[..., :num_actions], axis=-1)
        self.class_logp = jax.nn.log_softmax(logits[..., num_actions:], axis=-1)
        self.p_interact = jnp.sum(jnp.exp(self.action_logp[..., Action.PICKUP:Action.SLICE + 1]),
                                  axis=-1)

    def sample(self, seed: jax.Array) -> jax.Array:
        k_a, k_c = jax.random.split(seed)
        a = jax.random.categorical(k_a, self.action_logp)
        c = jax.random.categorical(k_c, self.class_logp) + 1
        return jnp.stack([a, jnp.where(_is_interaction(a), c, 0)], -1).astype(jnp.int32)

    def mode(self) -> jax.Array:
        a = jnp.argmax(self.action_logp, -1)
        c = jnp.argmax(self.class_logp, -1) + 1
        return jnp.stack([a, jnp.where(_is_interaction(a), c, 0)], -1).astype(jnp.int32)

    def log_prob(self, x: jax.Array) -> jax.Array:
        a, c = x[..., 0], x[..., 1]
        la = jnp.take_along_axis(self.action_logp, a[..., None], -1)[..., 0]
        lc = jnp.take_along_axis(self.class_logp, jnp.clip(c - 1, 0, None)[..., None], -1)[..., 0]
        return la + jnp.where(_is_interaction(a), lc, 0.0)

    def entropy(self) -> jax.Array:
        ha = -jnp.sum(jnp.exp(self.action_logp) * self.action_logp, -1)
        hc = -jnp.sum(jnp.exp(self.class_logp) * self.class_logp, -1)
        return ha + self.p_interact * hc

    def kl_divergence(self, other: _Factored) -> jax.Array:
        """KL(self || other)."""
        pa = jnp.exp(self.action_logp)
        kla = jnp.sum(pa * (self.action_logp - other.action_logp), -1)
        klc = jnp.sum(jnp.exp(self.class_logp) * (self.class_logp - other.class_logp), -1)
        return kla + self.p_interact * klc


class FactoredCategorical(ParametricDistribution):
    """Brax ``ParametricDistribution`` of an (action, target class) pair: parameters are the
    action logits [..., A] then the class logits of classes 1.. [..., C - 1]."""

    def __init__(self, num_actions: int = NUM_ACTIONS, num_classes: int = catalog.NUM_CLASSES):
        super().__init__(param_size=num_actions + num_classes - 1, postprocessor=_Identity(),
                         event_ndims=1, reparametrizable=False)
        self.num_actions = num_actions

    def create_dist(self, parameters: jax.Array) -> _Factored:
        return _Factored(parameters, self.num_actions)

    def log_prob(self, parameters: jax.Array, actions: jax.Array) -> jax.Array:
        return self.create_dist(parameters).log_prob(actions)

    def entropy(self, parameters: jax.Array, seed: jax.Array | None = None) -> jax.Array:
        return self.create_dist(parameters).entropy()

    def kl_divergence(self, p_params: jax.Array, q_params: jax.Array) -> jax.Array:
        """KL(p || q) of two parameter sets."""
        return self.create_dist(p_params).kl_divergence(self.create_dist(q_params))


class ValueHead(nn.Module):
    """V(s) from z^v_t: Dense(hidden) -> ReLU -> Dense(1)."""

    hidden: int

    @nn.compact
    def __call__(self, z: jax.Array) -> jax.Array:
        h = nn.relu(nn.Dense(self.hidden, name="hidden")(z))
        return nn.Dense(1, kernel_init=nn.initializers.zeros, name="out")(h)[..., 0]


def window_positions(count: jax.Array, window: int) -> jax.Array:
    """The current step's slot in the left-aligned window: min(count, K - 1)."""
    return jnp.minimum(count, window - 1)


def left_align(x: jax.Array, count: jax.Array) -> jax.Array:
    """A right-aligned window [N, K, ...] (current step last) -> left-aligned (the episode's
    oldest kept step first, the current one at ``window_positions``; slots after it hold
    copies the step mask hides)."""
    k = x.shape[1]
    pos = window_positions(count, k)
    idx = jnp.clip(k - 1 - pos[:, None] + jnp.arange(k)[None], 0, k - 1)
    idx = idx.reshape(idx.shape + (1,) * (x.ndim - 2))
    return jnp.take_along_axis(x, idx, axis=1)


class ActorCritic:
    """``LacmaModel`` + ``ValueHead`` over window observations (``rl.env`` obs keys)."""

    def __init__(self, cfg: ModelConfig, value_hidden: int | None = None,
                 value_trunk_grad: bool = False, temperature: float = 1.0):
        self.cfg = cfg
        self.model = LacmaModel(cfg)
        self.vis = VisualEncoder(cfg)
        self.value = ValueHead(value_hidden or cfg.d_model)
        self.value_trunk_grad = bool(value_trunk_grad)
        self.temperature = float(temperature)
        self.dist = FactoredCategorical(cfg.num_actions, cfg.num_classes)

    def init_value(self, rng: jax.Array) -> Any:
        return self.value.init(rng, jnp.zeros((1, self.cfg.d_model)))["params"]

    def embed_frames(self, params: Mapping, frames: Mapping[str, jax.Array]) -> jax.Array:
        """Per-frame visual embeddings [..., d] (the model's own ``VisualEncoder``)."""
        return self.vis.apply({"params": params["model"]["vis_enc"]}, frames["rgb"],
                              frames["depth"], frames["seg"], False)

    def __call__(self, params: Mapping, obs: Mapping[str, jax.Array],
                 frame_emb: jax.Array | None = None) -> dict[str, jax.Array]:
        """Outputs at the current step of each obs [N]: ``logits`` (the distribution's
        parameters, / temperature), ``value``, ``z_v`` and, with the contrastive head,
        ``frame_proj`` [N, P], ``instr_proj`` [N, S, P], ``log_temp``.

        ``frame_emb`` [N, K, d] (right-aligned like the frames): the window's visual
        embeddings, computed elsewhere (once per frame of an unroll); else the CNN runs on
        the window's frames.
        """
        count = obs["count"]
        k = obs["actions"].shape[1]
        pos = window_positions(count, k)
        n = count.shape[0]
        batch = {name: obs[name] for name in ("lang", "lang_mask", "instr_index", "instr_mask")}
        batch["actions"] = left_align(obs["actions"], count)
        batch["step_mask"] = jnp.arange(k)[None] <= pos[:, None]
        if frame_emb is None:
            frame_emb = self.embed_frames(params, {f: obs[f] for f in FRAME_KEYS})
        emb = left_align(frame_emb, count)
        size = self.cfg.image_size
        # the frames' embeddings are given: the encoder is intercepted, its inputs unused
        batch.update(rgb=jnp.zeros((n, k, size, size, 3), jnp.uint8),
                     depth=jnp.zeros((n, k, size, size), jnp.float16),
                     seg=jnp.zeros((n, k, size, size), jnp.uint8))

        def intercept(next_fun, args, kwargs, context):
            if isinstance(context.module, VisualEncoder) and context.method_name == "__call__":
                return emb
            return next_fun(*args, **kwargs)

        with nn.intercept_methods(intercept):
            out = self.model.apply({"params": params["model"]}, batch, train=False)
        rows = jnp.arange(n)
        z = out["z_v"][rows, pos]
        logits = jnp.concatenate([out["action_logits"][rows, pos],
                                  out["object_logits"][rows, pos, 1:]], -1)
        zin = z if self.value_trunk_grad else jax.lax.stop_gradient(z)
        res = {"logits": logits / self.temperature, "z_v": z,
               "value": self.value.apply({"params": params["value"]}, zin)}
        if "frame_proj" in out:
            res.update(frame_proj=out["frame_proj"][rows, pos], instr_proj=out["instr_proj"],
                       log_temp=out["log_temp"])
        return res
