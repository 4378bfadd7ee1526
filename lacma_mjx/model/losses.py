"""Training losses of E.T./LACMA on ``LacmaModel`` outputs and a contract batch.

Every average is over the entries that count (real steps, interaction steps, labelled steps,
real frames) with the count clamped to >= 1, so an empty selection gives 0, never NaN.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping

import jax
import jax.numpy as jnp
import optax

Array = jnp.ndarray

# Large finite instead of -inf: identical softmax, and a row with no valid key stays finite.
_NEG = -1e9
# log-temperature clip: temperature in [0.01, 100] (as CLIP bounds its logit scale)
_LOG_TEMP_MIN, _LOG_TEMP_MAX = math.log(0.01), math.log(100.0)


def _masked_mean(x: Array, w: Array) -> Array:
    w = w.astype(jnp.float32)
    return jnp.sum(x * w) / jnp.maximum(jnp.sum(w), 1.0)


def contrastive_logits(frame_proj: Array, instr_proj: Array, log_temp: Array,
                       instr_mask: Array, task_index: Array | None = None) -> Array:
    """Logits [B, T, B*S] of every frame against every instruction of the batch.

    Column b'*S + s is instruction s of row b'. Masked out (-1e9, i.e. -inf): padded
    instructions, and -- when ``task_index`` is given -- instructions of OTHER rows with the
    same ``task_index`` as the frame's row: they are another annotation of the same task,
    so their sub-goal instructions describe the same steps and would be false negatives.
    The frame's own row is never masked, so the positive always stays.
    """
    b, s, p = instr_proj.shape
    scale = jnp.exp(-jnp.clip(log_temp, _LOG_TEMP_MIN, _LOG_TEMP_MAX))
    logits = jnp.einsum("btp,np->btn", frame_proj, instr_proj.reshape(b * s, p)) * scale
    valid = jnp.broadcast_to(jnp.asarray(instr_mask, bool).reshape(1, b * s), (b, b * s))
    if task_index is not None:
        ti = jnp.asarray(task_index)
        same_task = ti[:, None] == ti[None, :]  # [B, B']
        other_row = ~jnp.eye(b, dtype=bool)
        valid = valid & ~jnp.repeat(same_task & other_row, s, axis=1)
    return jnp.where(valid[:, None, :], logits, _NEG)


def contrastive_loss(frame_proj: Array, instr_proj: Array, log_temp: Array, subgoal: Array,
                     step_mask: Array, instr_mask: Array,
                     task_index: Array | None = None) -> tuple[Array, dict[str, Array]]:
    """LACMA's L_CL: cross-entropy of each real frame (b, t) over all real instructions of
    the batch (``contrastive_logits``), target = instruction ``subgoal[b, t]`` of row b.

    The denominator thus holds the positive, the other instructions of the same episode
    (intra-task negatives) and those of the other episodes (inter-task negatives), minus
    same-task rows (see ``contrastive_logits``). Averaged over real frames whose target
    instruction is real. Metrics: ``contrastive_loss``, ``retrieval_acc`` (argmax == target),
    ``temperature``.
    """
    b, t = subgoal.shape
    s = instr_proj.shape[1]
    logits = contrastive_logits(frame_proj, instr_proj, log_temp, instr_mask, task_index)
    sub = jnp.clip(jnp.asarray(subgoal, jnp.int32), 0, s - 1)
    target = jnp.arange(b)[:, None] * s + sub  # [B, T]
    own_real = jnp.take_along_axis(jnp.asarray(instr_mask, bool), sub, axis=1)
    w = jnp.asarray(step_mask, bool) & own_real
    ce = optax.softmax_cross_entropy_with_integer_labels(logits, target)
    loss = _masked_mean(ce, w)
    acc = _masked_mean((jnp.argmax(logits, -1) == target).astype(jnp.float32), w)
    temp = jnp.exp(jnp.clip(log_temp, _LOG_TEMP_MIN, _LOG_TEMP_MAX))
    return loss, {"contrastive_loss": loss, "retrieval_acc": acc, "temperature": temp}


@dataclasses.dataclass(frozen=True)
class LossWeights:
    """Weights of the loss terms; a 0 weight leaves the term out of the total (its metric is
    still reported when the model has the output). Defaults: every term, progress 0.1 (E.T.).
    """

    action: float = 1.0
    object: float = 1.0
    ma: float = 1.0
    boundary: float = 1.0
    progress: float = 0.1
    contrastive: float = 1.0

    @classmethod
    def pretrain(cls) -> LossWeights:
        """LACMA stage 1: L_MA + L_CL (+ object, boundary, progress); no action loss."""
        return cls(action=0.0)

    @classmethod
    def finetune(cls) -> LossWeights:
        """LACMA stage 2: L_A + L_CL (+ object, progress); the MA head learns only through
        the Gumbel-conditioned action loss."""
        return cls(ma=0.0, boundary=0.0)


def compute_losses(outputs: Mapping[str, Array], batch: Mapping[str, Array],
                   weights: LossWeights = LossWeights(),
                   scale: Mapping[str, Array] | None = None) -> tuple[Array, dict[str, Array]]:
    """Weighted total loss and metrics (scalar arrays; ``float()`` them on the host).

    ``scale``: per-term weights as arrays (``LossWeights`` field -> scalar), traced where
    ``weights`` is static: ``weights`` then says which terms may enter the total (a positive
    weight) and ``scale`` what each weighs in this call, so one compiled step serves stages
    with different weights (a term whose scale is 0 adds exactly 0).

    Terms: action CE over real steps; object CE over real interaction steps; MA CE over
    steps with ``ma_labels >= 0``; boundary BCE and progress MSE (mean of progress and
    subgoal_progress) over real steps; contrastive (``contrastive_loss``). A term with a
    positive weight whose output the model lacks (e.g. ``ma`` without ``ma_head``) is a
    ValueError. ``metrics["loss"]`` is the total; check it with ``jnp.isfinite``.
    """
    step = jnp.asarray(batch["step_mask"], bool)
    metrics: dict[str, Array] = {}
    total = jnp.zeros((), jnp.float32)

    def need(key: str, weight: float, term: str) -> bool:
        if key in outputs:
            return True
        if weight > 0:
            raise ValueError(f"LossWeights.{term}={weight} but the model has no {key!r} "
                             "output (check ModelConfig.ma_head / contrastive)")
        return False

    def add(name: str, weight: float, value: Array) -> None:
        nonlocal total
        metrics[f"{name}_loss"] = value
        if weight > 0:  # a 0-weight term never enters the total (no NaN * 0)
            if scale is None:
                total = total + weight * value
            else:
                w = jnp.asarray(scale[name], jnp.float32)
                total = total + jnp.where(w > 0, w * value, 0.0)

    def acc(logits: Array, labels: Array, w: Array) -> Array:
        return _masked_mean((jnp.argmax(logits, -1) == labels).astype(jnp.float32), w)

    actions = jnp.asarray(batch["actions"], jnp.int32)
    ce = optax.softmax_cross_entropy_with_integer_labels(outputs["action_logits"], actions)
    add("action", weights.action, _masked_mean(ce, step))
    metrics["action_acc"] = acc(outputs["action_logits"], actions, step)

    w_obj = step & jnp.asarray(batch["interact"], bool)
    targets = jnp.asarray(batch["targets"], jnp.int32)
    ce = optax.softmax_cross_entropy_with_integer_labels(outputs["object_logits"], targets)
    add("object", weights.object, _masked_mean(ce, w_obj))
    metrics["object_acc"] = acc(outputs["object_logits"], targets, w_obj)

    if need("ma_logits", weights.ma, "ma"):
        labels = jnp.asarray(batch["ma_labels"], jnp.int32)
        w_ma = step & (labels >= 0)
        safe = jnp.clip(labels, 0, outputs["ma_logits"].shape[-1] - 1)
        ce = optax.softmax_cross_entropy_with_integer_labels(outputs["ma_logits"], safe)
        add("ma", weights.ma, _masked_mean(ce, w_ma))
        metrics["ma_acc"] = acc(outputs["ma_logits"], safe, w_ma)

    if need("boundary_logits", weights.boundary, "boundary"):
        bce = optax.sigmoid_binary_cross_entropy(
            outputs["boundary_logits"], jnp.asarray(batch["ma_boundary"], jnp.float32))
        add("boundary", weights.boundary, _masked_mean(bce, step))

    target = jnp.stack([jnp.asarray(batch["progress"], jnp.float32),
                        jnp.asarray(batch["subgoal_progress"], jnp.float32)], axis=-1)
    mse = jnp.mean((outputs["progress"] - target) ** 2, axis=-1)
    add("progress", weights.progress, _masked_mean(mse, step))

    if need("frame_proj", weights.contrastive, "contrastive"):
        value, cl = contrastive_loss(
            outputs["frame_proj"], outputs["instr_proj"], outputs["log_temp"],
            batch["subgoal"], step, batch["instr_mask"], batch["task_index"])
        add("contrastive", weights.contrastive, value)
        metrics.update(retrieval_acc=cl["retrieval_acc"], temperature=cl["temperature"])

    metrics["loss"] = total
    return total, metrics


# which items each metric of ``compute_losses`` is a mean over (``metric_counts``)
METRIC_ITEMS = {"action_loss": "steps", "action_acc": "steps", "object_loss": "interact",
                "object_acc": "interact", "ma_loss": "ma", "ma_acc": "ma",
                "boundary_loss": "steps", "progress_loss": "steps",
                "contrastive_loss": "contrastive", "retrieval_acc": "contrastive",
                "temperature": "steps", "loss": "steps"}


def metric_counts(batch: Mapping[str, Array]) -> dict[str, Array]:
    """How many items each metric of ``compute_losses`` averages over in ``batch`` (real
    steps; real interaction steps; steps with a meta-action label; real steps whose sub-goal
    instruction is real), so means over several batches weigh each batch by what it holds."""
    step = jnp.asarray(batch["step_mask"], bool)
    sub = jnp.clip(jnp.asarray(batch["subgoal"], jnp.int32), 0, batch["instr_mask"].shape[1] - 1)
    items = {"steps": step, "interact": step & jnp.asarray(batch["interact"], bool),
             "ma": step & (jnp.asarray(batch["ma_labels"], jnp.int32) >= 0),
             "contrastive": step & jnp.take_along_axis(jnp.asarray(batch["instr_mask"], bool),
                                                       sub, axis=1)}
    sums = {k: v.sum() for k, v in items.items()}
    return {name: sums[kind] for name, kind in METRIC_ITEMS.items()}


def metrics_to_floats(metrics: Mapping[str, Array]) -> dict[str, float]:
    """Host-side ``{name: float}`` of ``compute_losses``' metrics (one device transfer)."""
    return {k: float(v) for k, v in jax.device_get(dict(metrics)).items()}
