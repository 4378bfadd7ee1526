"""Closed-loop evaluation: batched rollouts of agents in the env, ALFRED metrics."""
