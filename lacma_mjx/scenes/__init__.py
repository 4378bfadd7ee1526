"""Scenes: the ALFRED category catalog, the fixed slot topology, the floorplan generator and the loader that batches scenes."""
