"""Simulation: scenes, physics stepping and in-graph rendering."""
