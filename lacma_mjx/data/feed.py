"""Feeding the accelerator: frame caches resident in device memory, batches prefetched.

A training step on a GPU consumes batches faster than the host can copy 64x64 rgb / depth /
seg frames out of memory-mapped files into padded arrays and send them over. Two parts take
that work off the step's critical path:

* ``DeviceFrames``: a split's whole frame cache (``FrameCache``) uploaded once into device
  memory (ALFRED size at 64x64 is about 20 GB: it fits an 80 GB H100). Batches are then
  collated with ``frames="index"`` (``ImitationDataset.collate``): each step carries its
  row in the cache, and ``gather_frames`` builds the frames inside the jitted step, exactly
  the arrays the host path copies (padded steps are zero).
* ``prefetch``: a background thread that collates the next batches and starts their transfer
  while the device runs the current step; the order is the iterator's, so a run is the
  same with or without it.

``frame_source`` decides per run: ``"device"`` on an accelerator when the caches fit in
``DEVICE_FRACTION`` of its free memory, else ``"host"`` (the CPU path, unchanged, and every
multi-host run).
"""

from __future__ import annotations

import functools
import queue
import threading
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.data.batches import FRAME_KEYS
from lacma_mjx.data.frames import FrameCache

FRAME_SOURCES = ("auto", "host", "device")
DEVICE_FRACTION = 0.6  # "auto" keeps the caches within this share of the device's free memory
UPLOAD_CHUNK_BYTES = 256 << 20  # rows sent per transfer while uploading a cache


class FeedError(ValueError):
    """A frame source that cannot be used (a bad name, caches too big for the device)."""


@functools.partial(jax.jit, donate_argnums=0)
def _put_rows(full: jax.Array, part: jax.Array, start: jax.Array) -> jax.Array:
    return jax.lax.dynamic_update_slice_in_dim(full, part, start, axis=0)


class DeviceFrames:
    """One split's frame cache in device memory: ``arrays`` = {rgb, depth, seg} with the
    cache's rows, dtypes and shapes (pass it to a jitted step as an argument, not a closure
    constant, so it is not copied into the compiled program)."""

    def __init__(self, arrays: Mapping[str, jax.Array]):
        self.arrays = dict(arrays)

    @classmethod
    def upload(cls, cache: FrameCache, chunk_bytes: int = UPLOAD_CHUNK_BYTES
               ) -> DeviceFrames:
        """Copies ``cache`` to the default device in chunks of about ``chunk_bytes`` (a
        memory-mapped cache is never read whole into host memory)."""
        arrays = {}
        for k in FRAME_KEYS:
            src = getattr(cache, k)
            if src.shape[0] == 0:
                raise FeedError(f"frame cache {cache.path}: no frames to upload")
            rows = max(1, chunk_bytes // max(1, src[0].nbytes))
            full = jnp.zeros(src.shape, src.dtype)
            for start in range(0, src.shape[0], rows):
                part = jnp.asarray(np.ascontiguousarray(src[start: start + rows]))
                full = _put_rows(full, part, jnp.int32(start))
            arrays[k] = full
        return cls(arrays)

    @property
    def nbytes(self) -> int:
        return sum(int(a.nbytes) for a in self.arrays.values())


def cache_bytes(caches: Sequence[FrameCache]) -> int:
    """Bytes the rgb / depth / seg arrays of ``caches`` take (on disk, and on a device)."""
    return sum(int(getattr(c, k).nbytes) for c in caches for k in FRAME_KEYS)


def gather_frames(frames: Mapping[str, jax.Array], batch: Mapping[str, Any]) -> dict:
    """``batch`` with ``frame_index`` replaced by rgb / depth / seg gathered from
    ``frames`` (``DeviceFrames.arrays``): row ``frame_index[b, t]`` of the cache, zeros where
    it is -1 (padding), as ``collate(frames="host")`` pads. Traceable: call it inside jit."""
    out = {k: v for k, v in batch.items() if k != "frame_index"}
    idx = batch["frame_index"]
    valid = idx >= 0
    safe = jnp.where(valid, idx, 0)
    for k in FRAME_KEYS:
        rows = frames[k][safe]
        keep = valid.reshape(valid.shape + (1,) * (rows.ndim - valid.ndim))
        out[k] = jnp.where(keep, rows, jnp.zeros((), rows.dtype))
    return out


def device_memory_free(device: Any = None) -> int | None:
    """Free bytes of ``device`` (default: the first) as its allocator reports them; None
    where the backend reports nothing (the CPU)."""
    device = device or jax.devices()[0]
    try:
        stats = device.memory_stats()
    except Exception:  # noqa: BLE001 - backends without memory stats raise various errors
        return None
    if not stats or "bytes_limit" not in stats:
        return None
    return int(stats["bytes_limit"]) - int(stats.get("bytes_in_use", 0))


def frame_source(requested: str, caches: Sequence[FrameCache]) -> str:
    """The frame source a run uses: ``requested`` ("auto" | "host" | "device") resolved.
    "auto" is "device" on an accelerator whose free memory holds ``caches`` within
    ``DEVICE_FRACTION``, else "host"; "device" is honoured on any backend (on the CPU the
    cache is copied into host memory) but refused, with the sizes, if it cannot fit."""
    if requested not in FRAME_SOURCES:
        raise FeedError(f"frame source must be one of {FRAME_SOURCES}, got {requested!r}")
    if requested == "host":
        return "host"
    if jax.process_count() > 1:  # each process would upload to devices it cannot address
        if requested == "device":
            raise FeedError("frames=device is for one host; a multi-host run takes its "
                            "frames from the host (frames=host or auto)")
        return "host"
    need = cache_bytes(caches)
    free = device_memory_free()
    if requested == "device":
        if free is not None and need > free:
            raise FeedError(f"the frame caches take {need / 2**30:.1f} GiB, the device has "
                            f"{free / 2**30:.1f} GiB free: use frames=host")
        return "device"
    if jax.default_backend() == "cpu" or free is None:
        return "host"
    return "device" if need <= DEVICE_FRACTION * free else "host"


def prefetch(batches: Iterator[Any], depth: int = 2,
             transfer: Callable[[Any], Any] = jax.device_put) -> Iterator[Any]:
    """``batches``, each passed through ``transfer`` on a background thread that runs up to
    ``depth`` batches ahead, in the same order. An error in the thread is raised here at the
    batch where it happened; closing the generator (a ``break``, an exception in the loop)
    stops the thread."""
    if depth < 1:
        yield from (transfer(b) for b in batches)
        return
    q: queue.Queue = queue.Queue(maxsize=depth)
    stop = threading.Event()
    done = object()

    def put(item: Any) -> bool:
        while not stop.is_set():
            try:
                q.put(item, timeout=0.1)
                return True
            except queue.Full:
                continue
        return False

    def work() -> None:
        try:
            for b in batches:
                if not put((None, transfer(b))):
                    return
        except BaseException as e:  # noqa: BLE001 - handed to the consumer
            put((e, None))
            return
        put((None, done))

    thread = threading.Thread(target=work, name="prefetch", daemon=True)
    thread.start()
    try:
        while True:
            err, item = q.get()
            if err is not None:
                raise err
            if item is done:
                return
            yield item
    finally:
        stop.set()
        thread.join(timeout=5.0)
