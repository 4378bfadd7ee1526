"""Shared helpers: atomic writes (content, permissions, no debris on failure) and the config
differences a refused resume prints."""

from __future__ import annotations

import os
import stat

import pytest

from lacma_mjx.utils import atomic_write_bytes, atomic_write_text, config_diff


def test_atomic_write_replaces_whole_file_with_open_permissions(tmp_path):
    path = tmp_path / "sub" / "a.txt"
    atomic_write_text(path, "first")
    atomic_write_bytes(path, b"second")
    assert path.read_bytes() == b"second"
    mask = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "b.txt", "x")
    finally:
        os.umask(mask)
    assert stat.S_IMODE((tmp_path / "b.txt").stat().st_mode) == 0o644  # not mkstemp's 0600
    assert sorted(p.name for p in path.parent.iterdir()) == ["a.txt"]  # no temporary left


def test_atomic_write_failure_keeps_the_old_file(tmp_path):
    path = tmp_path / "a.bin"
    atomic_write_bytes(path, b"good")
    with pytest.raises(TypeError):
        atomic_write_bytes(path, "not bytes")  # type: ignore[arg-type]
    assert path.read_bytes() == b"good" and [p.name for p in tmp_path.iterdir()] == ["a.bin"]


def test_config_diff_names_every_differing_leaf():
    old = {"lr": 0.001, "model": {"d": 64, "heads": [1, 2]}, "gone": 1}
    new = {"lr": 0.5, "model": {"d": 64, "heads": [1, 3]}, "added": True}
    assert config_diff(old, new, old_name="run has") == [
        "added: run has <absent>, now True", "gone: run has 1, now <absent>",
        "lr: run has 0.001, now 0.5", "model.heads.1: run has 2, now 3"]
    assert config_diff(old, old) == []
    assert config_diff({"a": [1, 2]}, {"a": [1]}) == ["a: had [1, 2], now [1]"]


def test_enable_compile_cache_keeps_a_configured_cache(tmp_path):
    """A cache already configured (here the suite's own, conftest.py) is not redirected, and
    '' changes nothing."""
    import jax

    from lacma_mjx.utils import enable_compile_cache

    before = jax.config.jax_compilation_cache_dir
    assert before
    enable_compile_cache(str(tmp_path / "other"))
    enable_compile_cache("")
    assert jax.config.jax_compilation_cache_dir == before
    assert not (tmp_path / "other").exists()
