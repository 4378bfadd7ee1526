"""Attention masks of the E.T./LACMA encoders.

The multimodal sequence is ``[language_0..L-1, frame_0..T-1, action_0..T-1]`` (N = L + 2T),
where action token t embeds the action taken at step t-1 (a learned start token at t=0;
``shift_actions``). With that shift, action token t is a_{t-1}: frame t never sees a_t, the
action it has to predict.

Rules (True = may attend):
  * a language token attends to the real language tokens only (never to frames/actions);
  * frame t attends to all real language tokens, frames 0..t and, by ``action_attention``:
    "previous" (E.T., ``num_input_actions=1``; the default) action token t only, i.e. the
    previous action a_{t-1}; "all" action tokens 0..t, i.e. every previous action
    a_0..a_{t-1} (``ModelConfig.action_attention``);
  * action token t has the same row as frame t;
  * padded keys (language padding, steps t >= length) are never attended to;
  * a padded query row attends to itself only, so no row is fully masked (a fully masked row
    would give a uniform softmax over garbage, or NaN with -inf logits); padded outputs are
    never read.
"""

from __future__ import annotations

import jax.numpy as jnp

from lacma_mjx.model.config import ACTION_ATTENTIONS

Array = jnp.ndarray


def shift_actions(actions: Array, start_id: int) -> Array:
    """Previous-action tokens: ``[start, a_0, ..., a_{T-2}]`` for ``actions`` [B, T]."""
    start = jnp.full(actions.shape[:-1] + (1,), start_id, actions.dtype)
    return jnp.concatenate([start, actions[..., :-1]], axis=-1)


def _with_self(allowed: Array, valid: Array) -> Array:
    """``allowed`` [B, N, N] restricted to valid keys/queries, plus the diagonal on padded
    query rows (so every row has at least one key)."""
    n = allowed.shape[-1]
    eye = jnp.eye(n, dtype=bool)[None]
    real = allowed & valid[:, None, :] & valid[:, :, None]
    return real | (eye & ~valid[:, :, None])


def language_mask(lang_mask: Array) -> Array:
    """Mask of the language-only encoder: bool [B, 1, L, L]."""
    lang_mask = jnp.asarray(lang_mask, bool)
    b, n = lang_mask.shape
    allowed = jnp.ones((b, n, n), bool)
    return _with_self(allowed, lang_mask)[:, None]


def attention_mask(lang_mask: Array, step_mask: Array,
                   action_attention: str = "previous") -> Array:
    """Mask of the multimodal encoder: bool [B, 1, N, N], N = L + 2T (module docstring).

    ``action_attention``: which action tokens a step's rows see -- "previous" (E.T.: action
    token t only, a_{t-1}) or "all" (action tokens 0..t, a_0..a_{t-1}).
    """
    if action_attention not in ACTION_ATTENTIONS:
        raise ValueError(f"action_attention must be one of {ACTION_ATTENTIONS}, got "
                         f"{action_attention!r}")
    lang_mask = jnp.asarray(lang_mask, bool)
    step_mask = jnp.asarray(step_mask, bool)
    n_lang, n_steps = lang_mask.shape[1], step_mask.shape[1]
    is_lang = jnp.concatenate([jnp.ones(n_lang, bool), jnp.zeros(2 * n_steps, bool)])
    steps = jnp.arange(n_steps)
    step = jnp.concatenate([jnp.full(n_lang, -1), steps, steps])  # step index, -1 for language
    is_action = jnp.concatenate([jnp.zeros(n_lang + n_steps, bool), jnp.ones(n_steps, bool)])
    q_lang, k_lang = is_lang[:, None], is_lang[None, :]
    causal = step[None, :] <= step[:, None]
    if action_attention == "previous":  # action keys: only the query's own step
        causal = jnp.where(is_action[None, :], step[None, :] == step[:, None], causal)
    allowed = jnp.where(q_lang, k_lang, k_lang | causal)  # [N, N]
    valid = jnp.concatenate([lang_mask, step_mask, step_mask], axis=1)
    allowed = jnp.broadcast_to(allowed[None], (lang_mask.shape[0],) + allowed.shape)
    return _with_self(allowed, valid)[:, None]
