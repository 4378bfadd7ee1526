"""Data parallelism over every visible device with ``jax.sharding``: no hand-written
communication.

A ``Mesh`` with one axis, ``"data"``, over the devices; batches are sharded along their
leading axis, parameters and optimizer state replicated, and XLA inserts the reduction of
the gradients when a jitted step takes the mean loss over a sharded batch. With one device
nothing is sharded and every function here is the identity, so the same commands run
unchanged on a laptop.

Across hosts: call ``initialize_distributed()`` first (it reads ``JAX_COORDINATOR_ADDRESS``,
``JAX_NUM_PROCESSES`` and ``JAX_PROCESS_ID``, the variables ``jax.distributed.initialize``
documents); every process then builds the same batches in the same order and
``shard_batch`` keeps only the rows of its own devices (``process_rows``), assembled into one
global array with ``jax.make_array_from_process_local_data``.
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from typing import Any

import jax
import numpy as np
from jax.sharding import Mesh, NamedSharding, PartitionSpec

DATA_AXIS = "data"
ENV_VARS = ("JAX_COORDINATOR_ADDRESS", "JAX_NUM_PROCESSES", "JAX_PROCESS_ID")


class ParallelError(ValueError):
    """A batch that cannot be split over the devices (the message gives both sizes)."""


def initialize_distributed() -> bool:
    """``jax.distributed.initialize()`` when the coordinator variables are set (a multi-host
    job); returns whether it ran. Call it before any other JAX work."""
    if not os.environ.get("JAX_COORDINATOR_ADDRESS"):
        return False
    missing = [v for v in ENV_VARS if not os.environ.get(v)]
    if missing:
        raise ParallelError(f"multi-host run: {', '.join(missing)} not set (all of "
                            f"{', '.join(ENV_VARS)} are needed)")
    jax.distributed.initialize(
        coordinator_address=os.environ["JAX_COORDINATOR_ADDRESS"],
        num_processes=int(os.environ["JAX_NUM_PROCESSES"]),
        process_id=int(os.environ["JAX_PROCESS_ID"]))
    return True


def data_mesh(devices: Any = None) -> Mesh | None:
    """The one-axis mesh over ``devices`` (default: every device of every process); None
    for a single device (nothing to shard)."""
    devices = list(jax.devices() if devices is None else devices)
    if len(devices) < 2:
        return None
    return Mesh(np.asarray(devices), (DATA_AXIS,))


def check_divisible(batch_size: int, mesh: Mesh | None, what: str = "batch_size") -> None:
    """``ParallelError`` unless ``batch_size`` splits evenly over the mesh's devices."""
    if mesh is not None and batch_size % mesh.size:
        raise ParallelError(f"{what} {batch_size} does not split over {mesh.size} devices: "
                            f"use a multiple of {mesh.size}")


def replicated(mesh: Mesh | None) -> NamedSharding | None:
    return None if mesh is None else NamedSharding(mesh, PartitionSpec())


def batch_sharding(mesh: Mesh | None) -> NamedSharding | None:
    return None if mesh is None else NamedSharding(mesh, PartitionSpec(DATA_AXIS))


def replicate(tree: Any, mesh: Mesh | None) -> Any:
    """``tree`` on every device of the mesh (parameters, optimizer state, frame caches);
    unchanged without a mesh."""
    if mesh is None:
        return tree
    return jax.device_put(tree, replicated(mesh))


def process_rows(batch_size: int, mesh: Mesh | None) -> slice:
    """The rows of a global batch that this process's devices hold (all of them on one
    host)."""
    if mesh is None or jax.process_count() == 1:
        return slice(0, batch_size)
    per = batch_size // jax.process_count()
    return slice(jax.process_index() * per, (jax.process_index() + 1) * per)


def shard_batch(batch: Mapping[str, Any], mesh: Mesh | None) -> dict[str, jax.Array]:
    """A host batch (numpy, leading axis B) as device arrays split along B over the mesh
    (``jax.device_put`` of each array without one). On several hosts ``batch`` holds this
    process's rows (``process_rows``) and the result is the global array."""
    if mesh is None:
        return {k: jax.device_put(v) for k, v in batch.items()}
    sharding = batch_sharding(mesh)
    if jax.process_count() > 1:
        return {k: jax.make_array_from_process_local_data(sharding, np.asarray(v))
                for k, v in batch.items()}
    for k, v in batch.items():
        check_divisible(int(np.shape(v)[0]), mesh, f"batch key {k!r} with leading size")
    return {k: jax.device_put(v, sharding) for k, v in batch.items()}


def shard_leading(tree: Any, mesh: Mesh | None, n: int, what: str = "env slots") -> Any:
    """``tree`` with every array whose leading axis has ``n`` rows (a batched env state:
    one row per env slot) split along it over the mesh, and every other array replicated.
    Sharding decides only where rows live: a jitted function of the tree computes the same
    values either way (to float reordering). ``what`` names ``n`` in the error when it does
    not split."""
    if mesh is None:
        return tree
    check_divisible(n, mesh, what)
    split, whole = batch_sharding(mesh), replicated(mesh)

    def put(x: Any) -> Any:
        if getattr(x, "ndim", 0) >= 1 and x.shape[0] == n:
            return jax.device_put(x, split)
        return jax.device_put(x, whole)

    return jax.tree_util.tree_map(put, tree)
