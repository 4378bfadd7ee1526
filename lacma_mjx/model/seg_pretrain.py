"""Segmentation pre-training of the frame encoder's CNN trunk (E.T.'s frozen detector backbone).

E.T. and LACMA do not learn their visual features from the imitation loss: a ResNet-50
pre-trained inside a Mask R-CNN on ALFRED frames is frozen, and only a 1x1 squeeze and a
projection are learned on top. This module is that recipe at our scale: the trunk of
``VisualEncoder`` (``transformer.cnn_trunk``, the same parameter names) sees RGB-D only and
a light decoder predicts the class-segmentation map from it; the trained trunk is then
copied into ``LacmaModel``'s ``vis_enc`` and frozen (``train.imitate --set vision_init=DIR``).

Decoder: 1x1 conv (``DECODER_WIDTH``) -> bilinear upsampling x``UPSAMPLE`` -> 3x3 conv +
ReLU -> 1x1 conv to class logits. Targets are the class map sampled at the centres of the
output cells (nearest, no averaging of class ids); the loss is per-pixel cross-entropy.
"""

from __future__ import annotations

from typing import Any

import flax.linen as nn
import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.model.config import ModelConfig
from lacma_mjx.model.transformer import TRUNK_PARAMS, cnn_trunk, frame_input

Array = jnp.ndarray

DECODER_WIDTH = 64
UPSAMPLE = 4
# ModelConfig fields the trunk depends on: a pre-trained trunk fits a model iff they agree
TRUNK_FIELDS = ("image_size", "input_pool", "cnn_channels", "norm_groups", "max_depth_m",
                "num_classes")


def trunk_of(params: Any) -> dict:
    """The ``TRUNK_PARAMS`` of a ``SegPretrainNet`` parameter tree or of ``LacmaModel``'s
    ``vis_enc``: the part pre-training trains and imitation copies (and may freeze)."""
    return {k: params[k] for k in TRUNK_PARAMS}


def trunk_resolution(cfg: ModelConfig) -> int:
    """Side of the trunk's feature map: image_size / input_pool / 2^3."""
    return cfg.image_size // cfg.input_pool // 8


def output_resolution(cfg: ModelConfig) -> int:
    """Side of the predicted class map."""
    return trunk_resolution(cfg) * UPSAMPLE


class SegPretrainNet(nn.Module):
    """``cnn_trunk`` over RGB-D + the decoder: frames [..., H, W] -> logits [N, h, h, C]."""

    cfg: ModelConfig

    @nn.compact
    def __call__(self, rgb: Array, depth: Array) -> Array:
        c = self.cfg
        x = cnn_trunk(c, frame_input(c, rgb, depth))
        x = nn.relu(nn.Conv(DECODER_WIDTH, (1, 1), name="dec_in")(x))
        n, h, w, ch = x.shape
        x = jax.image.resize(x, (n, h * UPSAMPLE, w * UPSAMPLE, ch), "bilinear")
        x = nn.relu(nn.Conv(DECODER_WIDTH, (3, 3), padding="SAME", name="dec_mid")(x))
        return nn.Conv(c.num_classes, (1, 1), name="dec_out")(x)


def seg_targets(seg: np.ndarray | Array, side: int) -> Array:
    """Class ids [..., H, W] sampled at the centres of a ``side`` x ``side`` grid -> [N, s, s]."""
    h, w = seg.shape[-2:]
    if h % side or w % side:
        raise ValueError(f"frames of {h}x{w} do not divide into a {side}x{side} class map")
    rows = (np.arange(side) * (h // side) + h // side // 2)
    cols = (np.arange(side) * (w // side) + w // side // 2)
    seg = jnp.asarray(seg).reshape((-1, h, w))
    return seg[:, rows][:, :, cols].astype(jnp.int32)


def seg_loss(logits: Array, targets: Array) -> tuple[Array, dict[str, Array]]:
    """Mean per-pixel cross-entropy and pixel accuracy (overall and on non-background)."""
    ce = -jnp.take_along_axis(jax.nn.log_softmax(logits, -1), targets[..., None], -1)[..., 0]
    pred = jnp.argmax(logits, -1)
    correct = (pred == targets).astype(jnp.float32)
    fg = (targets > 0).astype(jnp.float32)
    return jnp.mean(ce), {"pixel_acc": jnp.mean(correct),
                          "object_pixel_acc": jnp.sum(correct * fg) / jnp.maximum(fg.sum(), 1.0)}


def confusion(logits: Array, targets: Array, num_classes: int,
              valid: Array | None = None) -> Array:
    """[C, C] pixel counts (int32), rows = true class, columns = predicted class; ``valid``
    [N] leaves out whole maps (the padding of a last batch)."""
    pred = jnp.argmax(logits, -1)
    idx = (targets * num_classes + pred).reshape(-1)
    weights = None
    if valid is not None:
        weights = jnp.broadcast_to(valid[:, None, None], targets.shape).reshape(-1)
        weights = weights.astype(jnp.int32)
    conf = jnp.bincount(idx, weights=weights, length=num_classes * num_classes)
    return conf.astype(jnp.int32).reshape(num_classes, num_classes)


def iou_metrics(conf: np.ndarray) -> dict[str, float]:
    """From a summed confusion matrix: pixel accuracy, mean IoU over the classes present in
    the targets, and the same mean over object classes only (class 0 = background)."""
    conf = np.asarray(conf, np.float64)
    tp = np.diag(conf)
    true, predicted = conf.sum(1), conf.sum(0)
    union = true + predicted - tp
    present = true > 0
    iou = np.where(union > 0, tp / np.maximum(union, 1), 0.0)
    objects = present.copy()
    objects[0] = False
    return {"pixel_acc": float(tp.sum() / max(conf.sum(), 1)),
            "miou": float(iou[present].mean()) if present.any() else float("nan"),
            "object_miou": float(iou[objects].mean()) if objects.any() else float("nan"),
            "classes_present": int(present.sum())}
