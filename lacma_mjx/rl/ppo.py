"""PPO fine-tuning of the LACMA transformer in ``TaskEnv``, with the contrastive loss kept.

What is brax's and what is ours: brax 0.14's ``ppo.train`` builds its loss inside (no hook for
an auxiliary term), feeds the policy ``obs`` only (no history window across an unroll it
could rebuild) and trains policy and value with one ``optax.adam``. So the loop is assembled
here from brax's pieces: ``brax.training.agents.ppo.losses.compute_gae`` (advantages and value
targets), brax's ``ParametricDistribution`` interface (``policy.FactoredCategorical``) and its
``Env`` / ``State`` API (``rl.env.TaskEnv``). Ours: the unroll (a ``lax.scan`` that stores one
frame per step, not the K-frame window), the loss and the update.

**Rollout** (``rollout``): ``unroll_length`` steps of every env with actions sampled from the
policy; per step it keeps the current frame, the action, its log-probability, the value, the
reward, done / truncation / valid flags and the language, plus the windows at the unroll's
start. **Update** (``update``): GAE over the unroll (invalid steps -- an env waiting for a reset
slot -- and time-limit truncations are masked, as brax masks truncation), then ``epochs`` passes
over ``minibatches`` groups of envs. A group's windows are rebuilt from the stored frames (the
window at step t is frames [t, t + K) of the start window followed by the unroll), the CNN runs
once per frame of the group and the transformer once per step: the same numbers as at acting
(tested: the first epoch's ratio is 1).

**Loss** = clipped surrogate + ``value_coef`` x value MSE - ``entropy_coef`` x entropy
+ ``cl_coef`` x LACMA's contrastive loss (``model.losses.contrastive_loss``: each step's z^v_t
against the tracked sub-goal's instruction, other tasks' instructions of the minibatch as
negatives) + ``kl_coef`` x ``kl_decay``^update x KL(initial policy || policy) on the visited
states (a behaviour-cloning pull toward the imitation policy, DAPG-style decaying). Options
from the literature on fine-tuning a pre-trained policy: ``critic_warmup`` updates where only
the value head learns (PIRLNav), then the trunk's learning rate ramps up over ``actor_ramp``
updates; separate learning rates ``lr`` (trunk) and ``value_lr`` (value head).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Mapping
from typing import Any

import jax
import jax.numpy as jnp
import optax
from brax.training.agents.ppo.losses import compute_gae

from lacma_mjx.model.losses import contrastive_loss
from lacma_mjx.rl.env import TaskEnv
from lacma_mjx.rl.policy import FRAME_KEYS, ActorCritic

LANG_KEYS = ("lang", "lang_mask", "instr_index", "instr_mask", "task_index")


@dataclasses.dataclass(frozen=True)
class PPOConfig:
    """PPO hyper-parameters (the cpu / gpu presets are in ``train.finetune_ppo``)."""

    unroll_length: int = 16
    epochs: int = 2
    minibatches: int = 2
    discount: float = 0.99
    gae_lambda: float = 0.95
    clip: float = 0.2
    entropy_coef: float = 0.01
    value_coef: float = 0.5
    cl_coef: float = 1.0
    kl_coef: float = 0.0
    kl_decay: float = 0.95
    lr: float = 1e-4
    value_lr: float = 1e-3
    critic_warmup: int = 0
    actor_ramp: int = 0
    grad_clip: float = 0.5
    normalize_advantage: bool = True
    value_trunk_grad: bool = False
    temperature: float = 1.0

    def __post_init__(self):
        for name in ("unroll_length", "epochs", "minibatches"):
            if getattr(self, name) < 1:
                raise ValueError(f"PPOConfig.{name} must be >= 1, got {getattr(self, name)}")
        for name in ("cl_coef", "kl_coef", "entropy_coef", "value_coef", "critic_warmup",
                     "actor_ramp"):
            if getattr(self, name) < 0:
                raise ValueError(f"PPOConfig.{name} must be >= 0, got {getattr(self, name)}")
        if not 0 < self.discount <= 1 or not 0 <= self.gae_lambda <= 1:
            raise ValueError("PPOConfig.discount must be in (0, 1] and gae_lambda in [0, 1]")
        if not self.temperature > 0 or not self.lr > 0 or not self.value_lr > 0:
            raise ValueError("PPOConfig.temperature, lr and value_lr must be > 0")


def trunk_lr_schedule(cfg: PPOConfig, steps_per_update: int) -> optax.Schedule:
    """0 for the critic warm-up, then linear to ``lr`` over ``actor_ramp`` updates."""
    warm = cfg.critic_warmup * steps_per_update
    ramp = max(cfg.actor_ramp * steps_per_update, 1)
    return lambda step: cfg.lr * jnp.clip((step - warm + 1) / ramp, 0.0, 1.0) * (step >= warm)


def make_optimizer(cfg: PPOConfig, steps_per_update: int) -> optax.GradientTransformation:
    """Adam with its own learning rate per group (``model``: the trunk, ``value``: the head),
    after global-norm clipping of the whole gradient."""
    trunk = trunk_lr_schedule(cfg, steps_per_update) if (cfg.critic_warmup or cfg.actor_ramp) \
        else cfg.lr
    return optax.chain(
        optax.clip_by_global_norm(cfg.grad_clip),
        optax.multi_transform({"model": optax.adam(trunk), "value": optax.adam(cfg.value_lr)},
                              {"model": "model", "value": "value"}))


def _masked_mean(x: jax.Array, w: jax.Array) -> jax.Array:
    w = w.astype(jnp.float32)
    return jnp.sum(x * w) / jnp.maximum(jnp.sum(w), 1.0)


def advantages(traj: Mapping, gae_lambda: float, discount: float
               ) -> tuple[jax.Array, jax.Array, jax.Array]:
    """(value targets, advantages, loss mask) [T, B] of an unroll by brax's ``compute_gae``.

    Steps of envs waiting for a reset slot (``valid`` 0) count as truncated, as time-limit
    truncations do: brax zeroes their advantage and stops the recursion there; the mask
    leaves both out of the loss."""
    valid = traj["valid"]
    trunc = jnp.maximum(traj["truncation"], 1.0 - valid)
    term = traj["done"] * (1.0 - trunc)
    vs, adv = compute_gae(truncation=trunc, termination=term, rewards=traj["reward"],
                          values=traj["value"], bootstrap_value=traj["bootstrap"],
                          lambda_=gae_lambda, discount=discount)
    return vs, adv, valid * (1.0 - traj["truncation"])


class PPO:
    """The jitted rollout and update of one env, actor-critic and config."""

    def __init__(self, env: TaskEnv, ac: ActorCritic, cfg: PPOConfig):
        self.env, self.ac, self.cfg = env, ac, cfg
        b = env.config.num_envs
        if b % cfg.minibatches:
            raise ValueError(f"num_envs ({b}) must be divisible by minibatches "
                             f"({cfg.minibatches})")
        self.steps_per_update = cfg.epochs * cfg.minibatches
        self.tx = make_optimizer(cfg, self.steps_per_update)
        self.rollout = jax.jit(self._rollout)
        self.update = jax.jit(self._update)

    # ------------------------------------------------------------------ rollout
    def _rollout(self, params: Any, state: Any, key: jax.Array) -> tuple[Any, dict]:
        """``unroll_length`` steps of every env: (new env state, trajectory)."""
        ac, env = self.ac, self.env
        start = {k: state.obs[k] for k in (*FRAME_KEYS, "actions")}

        def step(carry, _):
            st, key = carry
            key, k = jax.random.split(key)
            out = ac(params, st.obs)
            action = ac.dist.create_dist(out["logits"]).sample(k)
            logp = ac.dist.log_prob(out["logits"], action)
            nst = env.step(st, action)
            info = nst.info
            rec = {"frame": {f: st.obs[f][:, -1] for f in FRAME_KEYS},
                   "count": st.obs["count"], "subgoal": st.obs["subgoal"],
                   **{k: st.obs[k] for k in LANG_KEYS},
                   "action": action, "logp": logp, "value": out["value"],
                   "reward": nst.reward, "done": nst.done, "truncation": info["truncation"],
                   "valid": info["valid"], "terms": info["terms"],
                   "ep_return": info["ep_return"], "ep_length": info["ep_length"],
                   "ep_success": info["ep_success"], "ep_gc": info["ep_gc"],
                   "ep_terms": info["ep_terms"]}
            return (nst, key), rec

        (state, _), traj = jax.lax.scan(step, (state, key), None,
                                        length=self.cfg.unroll_length)
        traj["start"] = start
        traj["bootstrap"] = ac(params, state.obs)["value"]
        return state, traj

    # ------------------------------------------------------------------ update
    def windows(self, traj: Mapping) -> tuple[dict, jax.Array]:
        """Each env's frames of the unroll as one sequence [B, K + T - 1, ...] (the start
        window, then the frames of steps 1..T-1) and the action sequence [B, K - 1 + T]; the
        window at step t is ``[t, t + K)`` of both."""
        seq = {f: jnp.concatenate([traj["start"][f], jnp.swapaxes(traj["frame"][f], 0, 1)[:, 1:]],
                                  axis=1) for f in FRAME_KEYS}
        acts = jnp.concatenate([traj["start"]["actions"][:, :-1],
                                jnp.swapaxes(traj["action"][..., 0], 0, 1)], axis=1)
        return seq, acts

    def step_obs(self, traj: Mapping, envs: jax.Array, acts: jax.Array) -> dict:
        """The policy's obs of every step of ``envs`` flattened [len(envs) * T] (frames
        left out: their embeddings are gathered by ``_forward``)."""
        t = self.cfg.unroll_length
        k = self.env.config.window
        idx = jnp.arange(t)[:, None] + jnp.arange(k)[None]  # [T, K]
        obs = {"actions": acts[envs][:, idx].reshape(-1, k)}
        for name in ("count", "subgoal", *LANG_KEYS):
            x = jnp.swapaxes(traj[name], 0, 1)[envs]
            obs[name] = x.reshape((-1,) + x.shape[2:])
        return obs

    def _forward(self, params: Any, seq: Mapping, envs: jax.Array, obs: Mapping) -> dict:
        """The actor-critic on every step of ``envs``: the CNN once per frame of their
        sequences, the transformer once per step."""
        t, k = self.cfg.unroll_length, self.env.config.window
        emb = self.ac.embed_frames(params, {f: seq[f][envs] for f in FRAME_KEYS})  # [b, K+T-1, d]
        idx = jnp.arange(t)[:, None] + jnp.arange(k)[None]
        win = emb[:, idx].reshape((-1, k, emb.shape[-1]))
        return self.ac(params, obs, frame_emb=win)

    def loss(self, params: Any, init_params: Any, seq: Mapping, envs: jax.Array,
             batch: Mapping, kl_weight: jax.Array) -> tuple[jax.Array, dict]:
        """PPO loss + auxiliary terms on the steps of ``envs`` (see the module docstring)."""
        cfg, dist = self.cfg, self.ac.dist
        out = self._forward(params, seq, envs, batch["obs"])
        mask = batch["mask"]
        logp = dist.log_prob(out["logits"], batch["action"])
        ratio = jnp.exp(logp - batch["logp"])
        adv = batch["adv"]
        if cfg.normalize_advantage:
            mean = _masked_mean(adv, mask)
            std = jnp.sqrt(_masked_mean((adv - mean) ** 2, mask))
            adv = (adv - mean) / (std + 1e-8)
        surrogate = jnp.minimum(ratio * adv, jnp.clip(ratio, 1 - cfg.clip, 1 + cfg.clip) * adv)
        policy_loss = -_masked_mean(surrogate, mask)
        value_loss = 0.5 * _masked_mean((out["value"] - batch["vs"]) ** 2, mask)
        entropy = _masked_mean(dist.entropy(out["logits"]), mask)
        total = policy_loss + cfg.value_coef * value_loss - cfg.entropy_coef * entropy
        metrics = {"policy_loss": policy_loss, "value_loss": value_loss, "entropy": entropy,
                   "approx_kl": _masked_mean(batch["logp"] - logp, mask),
                   "clip_fraction": _masked_mean((jnp.abs(ratio - 1) > cfg.clip)
                                                 .astype(jnp.float32), mask),
                   "ratio_first": _masked_mean(ratio, mask)}
        if cfg.cl_coef > 0 and "frame_proj" in out:
            cl, _ = contrastive_loss(out["frame_proj"][:, None], out["instr_proj"],
                                     out["log_temp"], batch["obs"]["subgoal"][:, None],
                                     mask[:, None] > 0, batch["obs"]["instr_mask"],
                                     batch["obs"]["task_index"])
            total = total + cfg.cl_coef * cl
            metrics["contrastive_loss"] = cl
        kl = _masked_mean(dist.kl_divergence(batch["init_logits"], out["logits"]), mask)
        metrics["kl_init"] = kl
        if cfg.kl_coef > 0:
            total = total + kl_weight * kl
        metrics["loss"] = total
        return total, metrics

    def _update(self, train: Mapping, init_params: Any, traj: Mapping, key: jax.Array
                ) -> tuple[dict, dict]:
        """One PPO update on an unroll: (new train state, metrics)."""
        cfg = self.cfg
        b = self.env.config.num_envs
        t = cfg.unroll_length
        vs, adv, mask = advantages(traj, cfg.gae_lambda, cfg.discount)
        seq, acts = self.windows(traj)
        all_envs = jnp.arange(b)

        def flat(x):  # [T, B, ...] -> [B * T, ...] in env-major order (as step_obs)
            return jnp.swapaxes(x, 0, 1).reshape((b * t,) + x.shape[2:])

        init_logits = jax.lax.stop_gradient(
            self._forward(init_params, seq, all_envs, self.step_obs(traj, all_envs, acts))
            ["logits"])
        data = {"action": flat(traj["action"]), "logp": flat(traj["logp"]), "adv": flat(adv),
                "vs": flat(vs), "mask": flat(mask), "init_logits": init_logits}
        kl_weight = cfg.kl_coef * cfg.kl_decay ** train["update"].astype(jnp.float32)
        grad_fn = jax.value_and_grad(self.loss, has_aux=True)
        per = b // cfg.minibatches

        def minibatch(carry, envs):
            params, opt_state = carry
            rows = (envs[:, None] * t + jnp.arange(t)[None]).reshape(-1)
            batch = {k: v[rows] for k, v in data.items()}
            batch["obs"] = self.step_obs(traj, envs, acts)
            (_, m), grads = grad_fn(params, init_params, seq, envs, batch, kl_weight)
            updates, opt_state = self.tx.update(grads, opt_state, params)
            params = optax.apply_updates(params, updates)
            m["grad_norm"] = optax.tree.norm(grads)
            return (params, opt_state), m

        def epoch(carry, k):
            order = jax.random.permutation(k, b).reshape(cfg.minibatches, per)
            return jax.lax.scan(minibatch, carry, order)

        (params, opt_state), metrics = jax.lax.scan(
            epoch, (train["params"], train["opt_state"]), jax.random.split(key, cfg.epochs))
        out = {k: jnp.mean(v) for k, v in metrics.items()}
        out["ratio_first"] = metrics["ratio_first"][0, 0]
        out["approx_kl_first"] = metrics["approx_kl"][0, 0]
        m = mask > 0
        var = _masked_mean((vs - _masked_mean(vs, m)) ** 2, m)
        out["explained_variance"] = 1.0 - _masked_mean((vs - traj["value"]) ** 2, m) / \
            jnp.maximum(var, 1e-8)
        new = {"params": params, "opt_state": opt_state, "update": train["update"] + 1}
        return new, out


def rollout_stats(traj: Mapping) -> dict[str, jax.Array]:
    """Scalars of an unroll: reward per valid step (and per term), and over the episodes that
    ended in it: mean return, length, success rate, goal-condition rate and return terms."""
    valid = traj["valid"]
    done = traj["done"]
    n_done = jnp.sum(done)
    out = {"reward_per_step": _masked_mean(traj["reward"], valid),
           "episodes": n_done, "valid_steps": jnp.sum(valid)}
    for k, v in traj["terms"].items():
        out[f"reward/{k}"] = _masked_mean(v, valid)
    for name in ("ep_return", "ep_length", "ep_success", "ep_gc"):
        out[name] = jnp.sum(traj[name] * done) / jnp.maximum(n_done, 1.0)
    for k, v in traj["ep_terms"].items():
        out[f"ep_return/{k}"] = jnp.sum(v * done) / jnp.maximum(n_done, 1.0)
    return out


def init_train_state(ppo: PPO, model_params: Any, rng: jax.Array) -> dict:
    """The train state at update 0: the imitation model's parameters, a fresh value head, the
    optimizer state."""
    params = {"model": model_params, "value": ppo.ac.init_value(rng)}
    return {"params": params, "opt_state": ppo.tx.init(params),
            "update": jnp.zeros((), jnp.int32)}


Callback = Callable[[int, dict], None]
