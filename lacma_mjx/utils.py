"""Small shared helpers: atomic file writes, config differences."""

from __future__ import annotations

import os
import pathlib
import tempfile


def atomic_write_bytes(path: str | os.PathLike, data: bytes) -> None:
    """Writes ``data`` to ``path`` through a temporary file and a rename, so that a crash
    never leaves a half-written file where a good one was. The file gets the permissions a
    plain ``open`` would give it (0666 less the umask; ``mkstemp`` alone makes it 0600)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def atomic_write_text(path: str | os.PathLike, text: str) -> None:
    """``atomic_write_bytes`` for UTF-8 text."""
    atomic_write_bytes(path, text.encode("utf-8"))


class _Absent:
    def __repr__(self) -> str:
        return "<absent>"


_ABSENT = _Absent()


def config_diff(old: object, new: object, *, old_name: str = "had", new_name: str = "now",
                prefix: str = "") -> list[str]:
    """Human-readable differences between two JSON-like configs, one entry per differing
    leaf (``"lr: had 0.001, now 0.5"``; a key only one side has shows ``<absent>`` on the
    other): what a refused resume tells the user."""
    if isinstance(old, dict) and isinstance(new, dict):
        out: list[str] = []
        for k in sorted(set(old) | set(new), key=str):
            out += config_diff(old.get(k, _ABSENT), new.get(k, _ABSENT), old_name=old_name,
                               new_name=new_name, prefix=f"{prefix}{k}.")
        return out
    if isinstance(old, (list, tuple)) and isinstance(new, (list, tuple)) and len(old) == len(new):
        out = []
        for i, (x, y) in enumerate(zip(old, new)):
            out += config_diff(x, y, old_name=old_name, new_name=new_name, prefix=f"{prefix}{i}.")
        return out
    return [] if old == new else [f"{prefix[:-1]}: {old_name} {old!r}, {new_name} {new!r}"]


def enable_compile_cache(path: str) -> None:
    """Persists compiled programs across processes under ``path`` ('' : off; a cache already
    configured is kept): compiling is most of a short CPU run, and about 80 s of a GPU
    generation run. (jax keys entries by program and backend, so a stale one is never used.)"""
    import jax

    if path and not jax.config.jax_compilation_cache_dir:
        jax.config.update("jax_compilation_cache_dir", str(pathlib.Path(path).expanduser()))
        jax.config.update("jax_persistent_cache_min_compile_time_secs", 1.0)
