"""Command-line tools (scene rendering)."""
