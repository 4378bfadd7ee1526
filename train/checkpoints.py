"""Checkpoints of training runs (orbax) and exported models.

A run directory holds:

- ``checkpoints/<step>/``: orbax checkpoints of the whole training state (params, optimizer
  state, step) plus a JSON ``meta`` item (stage, epoch, next batch, global step), written every
  epoch and on interrupt; orbax writes each into a temporary directory and renames it, so a
  killed save never replaces a good checkpoint.
- ``model_<stage>/``: the parameters at the end of a stage (``params/``, orbax) with
  ``model.json`` (model config, vocabulary fingerprint, meta-action set): what evaluation and
  PPO load (``load_model``).

Restoring into a state of another shape raises ``CheckpointError`` naming the first
differing array, instead of orbax's generic message.
"""

from __future__ import annotations

import dataclasses
import json
import pathlib
import re
import shutil
from typing import Any

import jax
import numpy as np
import orbax.checkpoint as ocp

from lacma_mjx.data.vocab import Vocab
from lacma_mjx.model.config import ModelConfig
from lacma_mjx.utils import atomic_write_text


class CheckpointError(RuntimeError):
    """A checkpoint that is missing, unreadable or of another config / shape."""


def _path(keys: Any) -> str:
    """``opt_state/1/0/mu/w``: the same string for a live pytree and for orbax's stored
    metadata tree (which turns tuples and namedtuples into dicts and lists)."""
    return "/".join(re.findall(r"\w+", jax.tree_util.keystr(keys)))


def tree_shapes(tree: Any) -> dict[str, tuple]:
    flat = jax.tree_util.tree_flatten_with_path(tree)[0]
    return {_path(k): tuple(np.shape(v)) for k, v in flat}


def check_same_shapes(expected: Any, found: dict[str, tuple], what: str) -> None:
    """Raises ``CheckpointError`` if ``found`` (path -> shape) does not match ``expected``."""
    want = tree_shapes(expected)
    missing = sorted(set(want) - set(found))
    extra = sorted(set(found) - set(want))
    if missing or extra:
        raise CheckpointError(
            f"{what} holds another model structure: missing {missing[:3]}, unexpected "
            f"{extra[:3]} (was it written with another config or recipe?)")
    for k in want:
        if tuple(want[k]) != tuple(found[k]):
            raise CheckpointError(
                f"{what}: array {k} has shape {tuple(found[k])} in the checkpoint but "
                f"{tuple(want[k])} in this model (another model size or vocabulary?)")


def _stored_shapes(metadata: Any) -> dict[str, tuple]:
    metadata = getattr(metadata, "item_metadata", metadata)  # StandardCheckpointer's StepMetadata
    tree = getattr(metadata, "tree", metadata)
    flat = jax.tree_util.tree_flatten_with_path(
        tree, is_leaf=lambda x: hasattr(x, "shape") and not isinstance(x, dict))[0]
    return {_path(k): tuple(v.shape) for k, v in flat}


class RunCheckpoints:
    """orbax ``CheckpointManager`` over ``<run>/checkpoints`` keeping the last ``keep``."""

    def __init__(self, run_dir: str | pathlib.Path, keep: int = 2):
        self.dir = pathlib.Path(run_dir).absolute() / "checkpoints"
        self.manager = ocp.CheckpointManager(
            self.dir, options=ocp.CheckpointManagerOptions(
                max_to_keep=keep, enable_async_checkpointing=False, create=True),
            # named handlers: a fresh manager (a resumed run) can read metadata before restoring
            item_handlers={"state": ocp.StandardCheckpointHandler(),
                           "meta": ocp.JsonCheckpointHandler()})

    def latest_step(self) -> int | None:
        return self.manager.latest_step()

    def save(self, step: int, state: Any, meta: dict) -> None:
        self.manager.save(step, args=ocp.args.Composite(
            state=ocp.args.StandardSave(state), meta=ocp.args.JsonSave(meta)), force=True)
        self.manager.wait_until_finished()

    def meta(self, step: int) -> dict:
        return self.manager.restore(step, args=ocp.args.Composite(
            meta=ocp.args.JsonRestore()))["meta"]

    def restore(self, step: int, like: Any) -> tuple[Any, dict]:
        """Restores checkpoint ``step`` into the structure and shapes of ``like``."""
        what = f"checkpoint {self.dir / str(step)}"
        try:
            md = self.manager.item_metadata(step)["state"]
            if md is None:
                raise ValueError("no metadata for item 'state'")
        except Exception as e:  # noqa: BLE001 - orbax raises many types for unreadable dirs
            raise CheckpointError(f"{what} cannot be read: {e}") from e
        check_same_shapes(like, _stored_shapes(md), what)
        abstract = jax.tree_util.tree_map(ocp.utils.to_shape_dtype_struct, like)
        out = self.manager.restore(step, args=ocp.args.Composite(
            state=ocp.args.StandardRestore(abstract), meta=ocp.args.JsonRestore()))
        return out["state"], out["meta"]

    def close(self) -> None:
        self.manager.close()


@dataclasses.dataclass
class LoadedModel:
    """An exported model: config, parameters and what its inputs were encoded with."""

    config: ModelConfig
    params: Any
    vocab: Vocab
    ma_set: str
    info: dict


def save_params_dir(path: str | pathlib.Path, params: Any, meta_name: str,
                    meta: dict) -> pathlib.Path:
    """Writes ``path/params`` (orbax) and ``path/<meta_name>`` (JSON); replaces an older
    directory only once the new one is complete."""
    path = pathlib.Path(path).absolute()
    tmp = path.with_name(f".{path.name}.tmp")
    shutil.rmtree(tmp, ignore_errors=True)
    tmp.mkdir(parents=True)
    ckptr = ocp.StandardCheckpointer()
    ckptr.save(tmp / "params", params)
    ckptr.wait_until_finished()
    ckptr.close()
    atomic_write_text(tmp / meta_name, json.dumps(meta, indent=1))
    old = path.with_name(f".{path.name}.old")
    shutil.rmtree(old, ignore_errors=True)
    if path.exists():
        path.rename(old)
    tmp.rename(path)
    shutil.rmtree(old, ignore_errors=True)
    return path


def restore_params_dir(path: pathlib.Path, like_params: Any = None) -> Any:
    """The ``params`` of a ``save_params_dir`` directory; with ``like_params`` the stored
    arrays must have its structure and shapes (``CheckpointError`` names the first that
    differs)."""
    ckptr = ocp.StandardCheckpointer()
    try:
        if like_params is not None:
            check_same_shapes(like_params, _stored_shapes(ckptr.metadata(path / "params")),
                              f"{path}")
            abstract = jax.tree_util.tree_map(ocp.utils.to_shape_dtype_struct, like_params)
            return ckptr.restore(path / "params", abstract)
        return ckptr.restore(path / "params")
    except CheckpointError:
        raise
    except Exception as e:  # noqa: BLE001
        raise CheckpointError(f"{path / 'params'} cannot be restored: {e}") from e
    finally:
        ckptr.close()


def export_model(path: str | pathlib.Path, params: Any, config: ModelConfig, vocab: Vocab,
                 ma_set: str, info: dict | None = None) -> pathlib.Path:
    """Writes ``path/params`` (orbax) and ``path/model.json``; replaces an older export
    only once the new one is complete."""
    return save_params_dir(path, params, "model.json", {
        "model": config.to_json(), "vocab": vocab.to_json(),
        "vocab_fingerprint": vocab.fingerprint, "ma_set": ma_set, "info": info or {}})


def load_model(path: str | pathlib.Path, like_params: Any = None) -> LoadedModel:
    """Loads an ``export_model`` directory (or a run directory: its ``model_ppo`` of a PPO
    run, else ``model_finetune`` / ``model_pretrain`` of an imitation run).

    ``like_params``: if given, the stored arrays must have its structure and shapes.
    """
    path = pathlib.Path(path).absolute()
    if not (path / "model.json").exists():
        for name in ("model_ppo", "model_finetune", "model_pretrain"):
            if (path / name / "model.json").exists():
                path = path / name
                break
        else:
            raise CheckpointError(f"{path}: no exported model (model.json) here, nor a "
                                  f"model_ppo/, model_finetune/ or model_pretrain/ of a run")
    try:
        meta = json.loads((path / "model.json").read_text())
        config = ModelConfig.from_json(meta["model"])
        vocab = Vocab.from_json(meta["vocab"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise CheckpointError(f"{path / 'model.json'} is unreadable or incomplete: {e}") from e
    params = restore_params_dir(path, like_params)
    return LoadedModel(config, params, vocab, meta["ma_set"], meta.get("info", {}))


@dataclasses.dataclass
class LoadedVision:
    """A pre-trained CNN trunk (``train.pretrain_vision``): its parameters (the
    ``TRUNK_PARAMS`` of ``vis_enc``), the model config it was trained in, its metrics."""

    params: Any
    config: ModelConfig
    info: dict


def export_vision(path: str | pathlib.Path, trunk_params: Any, config: ModelConfig,
                  info: dict | None = None) -> pathlib.Path:
    """Writes a pre-trained trunk: ``path/params`` (orbax) + ``path/vision.json``."""
    return save_params_dir(path, trunk_params, "vision.json",
                           {"model": config.to_json(), "info": info or {}})


def load_vision(path: str | pathlib.Path, like_params: Any = None) -> LoadedVision:
    """Loads an ``export_vision`` directory, or a ``train.pretrain_vision`` run directory
    (its ``vision/``)."""
    path = pathlib.Path(path).absolute()
    if not (path / "vision.json").exists() and (path / "vision" / "vision.json").exists():
        path = path / "vision"
    if not (path / "vision.json").exists():
        raise CheckpointError(f"{path}: no pre-trained vision trunk (vision.json) here, nor a "
                              f"vision/ of a train.pretrain_vision run")
    try:
        meta = json.loads((path / "vision.json").read_text())
        config = ModelConfig.from_json(meta["model"])
    except (OSError, ValueError, KeyError, TypeError) as e:
        raise CheckpointError(f"{path / 'vision.json'} is unreadable or incomplete: {e}") from e
    return LoadedVision(restore_params_dir(path, like_params), config, meta.get("info", {}))
