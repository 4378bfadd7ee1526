"""The LACMA transformer (E.T. backbone + contrastive alignment + meta-actions) in Flax linen.

``ModelConfig`` / ``model_preset`` size it, ``LacmaModel`` is the module, ``init_params`` /
``make_rngs`` set it up, ``compute_losses`` trains it, ``make_dummy_batch`` feeds it a
synthetic batch in the training-batch contract.
"""

from lacma_mjx.model.config import MA_CONDITIONS, ModelConfig, model_preset
from lacma_mjx.model.dummy import make_dummy_batch
from lacma_mjx.model.losses import (LossWeights, compute_losses, contrastive_logits,
                                    contrastive_loss, metrics_to_floats)
from lacma_mjx.model.masks import attention_mask, language_mask, shift_actions
from lacma_mjx.model.transformer import (LacmaModel, init_params, make_rngs,
                                         straight_through_gumbel)

__all__ = [
    "MA_CONDITIONS", "ModelConfig", "model_preset", "make_dummy_batch", "LossWeights",
    "compute_losses", "contrastive_logits", "contrastive_loss", "metrics_to_floats",
    "attention_mask", "language_mask", "shift_actions", "LacmaModel", "init_params",
    "make_rngs", "straight_through_gumbel",
]
