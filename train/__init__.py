"""Entry points (``python -m train.<name>``): imitate, evaluate (PPO fine-tuning lands here)."""
