"""Entry points (``python -m train.<name>``): imitation, PPO fine-tuning and evaluation land here."""
