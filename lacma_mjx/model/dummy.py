"""Synthetic batches in the training-batch contract (``/tmp/notes/contract.md``).

For tests and smoke runs of the model before (or without) the real loader: every key of the
contract with its dtype and shape, and internally consistent values (``<<instr>>`` tokens at
``instr_index``, a monotone sub-goal index covering every sub-goal, Stop as the last real
action, masks/progress/labels following ``length`` and ``num_subgoals``).
"""

from __future__ import annotations

import numpy as np

from lacma_mjx.model.config import ModelConfig

# lacma_mjx.data.vocab special ids
PAD_ID, GOAL_ID, INSTR_ID, STOP_ID = 0, 2, 3, 4
FIRST_WORD_ID = 5
STOP_ACTION = 12
INTERACT_IDS = range(5, 12)


def make_dummy_batch(cfg: ModelConfig, B: int, T: int, L: int, S: int,
                     rng: np.random.Generator, *, full: bool = False,
                     task_index: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """A random batch of B episodes padded to T steps, L tokens and S sub-goals.

    ``full=True`` makes every episode use all T steps and S sub-goals (no step/sub-goal
    padding); otherwise lengths are random in [S, T] and sub-goal counts in [1, S].
    ``task_index`` defaults to ``arange(B)`` (every row a different task).
    """
    if T < S:
        raise ValueError(f"T ({T}) must be >= S ({S}): every sub-goal needs a step")
    if L < 2 * S + 3:
        raise ValueError(f"L ({L}) must be >= 2 * S + 3 ({2 * S + 3}) to hold the goal, "
                         "one word per instruction and the markers")
    m = max(cfg.num_meta_actions, 1)
    h = w = cfg.image_size
    out = {
        "lang": np.zeros((B, L), np.int32), "lang_mask": np.zeros((B, L), bool),
        "instr_index": np.zeros((B, S), np.int32), "instr_mask": np.zeros((B, S), bool),
        "actions": np.zeros((B, T), np.int32), "step_mask": np.zeros((B, T), bool),
        "targets": np.zeros((B, T), np.int32), "interact": np.zeros((B, T), bool),
        "ma_labels": np.full((B, T), -1, np.int32),
        "ma_boundary": np.zeros((B, T), np.float32),
        "subgoal": np.zeros((B, T), np.int32), "progress": np.zeros((B, T), np.float32),
        "subgoal_progress": np.zeros((B, T), np.float32),
        "length": np.zeros((B,), np.int32), "num_subgoals": np.zeros((B,), np.int32),
    }
    out["rgb"] = rng.integers(0, 256, (B, T, h, w, 3), dtype=np.uint8)
    out["depth"] = rng.uniform(0.0, 6.0, (B, T, h, w)).astype(np.float16)
    out["seg"] = rng.integers(0, cfg.num_classes, (B, T, h, w)).astype(np.uint8)
    for b in range(B):
        n_sub = S if full else int(rng.integers(1, S + 1))
        length = T if full else int(rng.integers(max(n_sub, 2 if T >= 2 else 1), T + 1))
        # language: goal words, <<goal>>, per instruction words + <<instr>>, <<stop>>
        budget = L - (2 * n_sub + 3)  # extra words beyond one per goal / instruction
        words = [1 + int(rng.integers(0, 2)) if budget else 1 for _ in range(n_sub + 1)]
        while sum(words) - (n_sub + 1) > budget:
            words[int(np.argmax(words))] -= 1
        ids = list(rng.integers(FIRST_WORD_ID, cfg.vocab_size, words[0])) + [GOAL_ID]
        for k in range(n_sub):
            ids += list(rng.integers(FIRST_WORD_ID, cfg.vocab_size, words[k + 1]))
            out["instr_index"][b, k] = len(ids)
            ids.append(INSTR_ID)
        ids.append(STOP_ID)
        out["lang"][b, :len(ids)] = ids
        out["lang_mask"][b, :len(ids)] = True
        out["instr_mask"][b, :n_sub] = True
        # steps: random actions, Stop last; sub-goals cover [0, length) in order
        acts = rng.integers(0, STOP_ACTION, length)
        acts[-1] = STOP_ACTION
        cuts = np.sort(rng.choice(np.arange(1, length), n_sub - 1, replace=False)) \
            if n_sub > 1 else np.zeros(0, int)
        sub = np.searchsorted(cuts, np.arange(length), side="right")
        inter = np.isin(acts, list(INTERACT_IDS))
        labels = rng.integers(0, m, length)
        labels[-1] = -1
        bound = np.ones(length, np.float32)
        bound[1:] = (labels[1:] != labels[:-1]).astype(np.float32)
        bound[-1] = 0.0
        out["actions"][b, :length] = acts
        out["step_mask"][b, :length] = True
        out["interact"][b, :length] = inter
        out["targets"][b, :length] = np.where(inter, rng.integers(1, cfg.num_classes, length), 0)
        out["ma_labels"][b, :length] = labels
        out["ma_boundary"][b, :length] = bound
        out["subgoal"][b, :length] = sub
        out["progress"][b, :length] = (np.arange(length) + 1) / length
        out["subgoal_progress"][b, :length] = (sub + 1) / n_sub
        out["length"][b] = length
        out["num_subgoals"][b] = n_sub
    out["task_index"] = (np.arange(B, dtype=np.int32) if task_index is None
                         else np.asarray(task_index, np.int32))
    return out
