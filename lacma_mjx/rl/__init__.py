"""On-policy fine-tuning in the batched simulator: the task pool (``tasks``), ALFRED's dense
reward (``reward``), the batched brax env with history windows and capped auto-reset
(``env``), the actor-critic and its factored categorical (``policy``) and PPO with the
contrastive auxiliary loss (``ppo``). ``train.finetune_ppo`` is the command."""
