"""ALFRED tasks: specs, goal conditions, sampler, expert planner, language."""
