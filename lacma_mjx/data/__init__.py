"""Meta-action labels, vocabulary and the episode store."""
