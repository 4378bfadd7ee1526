"""Run-directory plumbing shared by the trainers (``train.imitate``, ``train.pretrain_vision``).

A run directory holds ``config.json`` (the resolved config), ``checkpoints/`` (orbax),
``tb/`` (TensorBoard) and ``metrics.jsonl``. ``check_run_dir`` refuses to touch a directory
of another run, ``InterruptFlag`` turns the first SIGINT / SIGTERM into a clean stop after
the current step (the trainer then checkpoints), ``RunLogger`` writes the scalars.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import pathlib
import signal
import sys
from collections.abc import Callable, Sequence
from typing import Any

from lacma_mjx.utils import config_diff


class RunError(RuntimeError):
    """A run that must not start: its directory belongs to another config, data missing."""


class Interrupted(RuntimeError):
    """SIGINT / SIGTERM during training; a checkpoint was saved."""


class Diverged(RuntimeError):
    """The training loss became NaN or infinite."""


def init_fields(args: argparse.Namespace) -> dict[str, Any]:
    """The config fields of a trainer that starts from a model (``--init``): seed, init, and
    the store, which the gpu preset takes from its own default unless ``--data`` names
    another (the parser's default is the cpu preset's store)."""
    fields: dict[str, Any] = {"seed": args.seed, "init": args.init or ""}
    if args.data != "data/episodes" or args.preset == "cpu":
        fields["data"] = args.data
    return fields


def run_paths(run_dir: pathlib.Path, model: str, more_results: Sequence[str] = ()) -> str:
    """What a finished trainer prints: where its config, checkpoints, exported ``model``,
    TensorBoard logs and results (``results.json`` / ``.md`` and ``more_results``) are."""
    results = ", ".join(str(run_dir / f) for f in ("results.json", "results.md",
                                                   *more_results))
    return (f"run: {run_dir}\n  config      {run_dir / 'config.json'}\n"
            f"  checkpoints {run_dir / 'checkpoints'}\n  model       {run_dir / model}\n"
            f"  tensorboard {run_dir / 'tb'} (tensorboard --logdir {run_dir / 'tb'})\n"
            f"  results     {results}")


def run_job(job: Callable[[], Any], prog: str, run_dir: pathlib.Path,
            argv: list[str] | None, resume: bool) -> tuple[int, Any]:
    """Runs a trainer's ``job`` for its CLI: (0, results), or the exit code after printing
    the problem -- 2 bad input (config, data, checkpoint), 3 NaN / inf loss, 130 interrupted
    (with the command that resumes)."""
    from lacma_mjx.data.batches import BatchError
    from lacma_mjx.data.feed import FeedError
    from lacma_mjx.data.frames import FrameError
    from lacma_mjx.data.store import StoreError
    from lacma_mjx.parallel import ParallelError
    from train.checkpoints import CheckpointError
    from train.configs import ConfigError

    try:
        return 0, job()
    except (RunError, StoreError, CheckpointError, ConfigError, FrameError, BatchError,
            FeedError, ParallelError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2, None
    except Diverged as e:
        print(f"error: {e}", file=sys.stderr)
        return 3, None
    except Interrupted as e:
        args = " ".join(argv if argv is not None else sys.argv[1:])
        print(f"{e}; checkpoint in {run_dir / 'checkpoints'}. Continue with: python -m {prog} "
              f"{args}{'' if resume else ' --resume'}", file=sys.stderr)
        return 130, None


class RunLogger:
    """TensorBoard scalars + ``metrics.jsonl``."""

    def __init__(self, run_dir: pathlib.Path):
        from tensorboardX import SummaryWriter

        self.tb = SummaryWriter(str(run_dir / "tb"))
        self.jsonl = open(run_dir / "metrics.jsonl", "a")

    def log(self, tag: str, step: int, values: dict[str, float], **extra: Any) -> None:
        for k, v in values.items():
            self.tb.add_scalar(f"{tag}/{k}", float(v), step)
        self.jsonl.write(json.dumps({"tag": tag, "step": step, **extra,
                                     **{k: float(v) for k, v in values.items()}}) + "\n")
        self.jsonl.flush()

    def close(self) -> None:
        self.tb.close()
        self.jsonl.close()


class InterruptFlag:
    """First SIGINT/SIGTERM asks for a clean stop after the current step; a second one
    interrupts at once."""

    def __init__(self):
        self.set = False
        self._old: dict = {}

    def __enter__(self):
        for sig in (signal.SIGINT, signal.SIGTERM):
            try:
                self._old[sig] = signal.signal(sig, self._handler)
            except ValueError:  # not the main thread
                pass
        return self

    def _handler(self, signum, frame):
        if self.set:
            raise KeyboardInterrupt
        self.set = True

    def __exit__(self, *exc):
        for sig, old in self._old.items():
            signal.signal(sig, old)
        return False


@contextlib.contextmanager
def sigterm_as_interrupt():
    """SIGTERM (a scheduler stopping a job) raises ``KeyboardInterrupt`` as Ctrl-C does, so a
    CLI that keeps its finished work on Ctrl-C keeps it when it is stopped, too."""
    try:
        old = signal.signal(signal.SIGTERM, signal.default_int_handler)
    except ValueError:  # not the main thread: leave the handlers alone
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, old)


def check_run_dir(run_dir: pathlib.Path, config_json: dict, resume: bool,
                  legacy: dict | None = None) -> bool:
    """Returns whether to resume; refuses a directory that holds another run (or, with
    ``resume``, a run of another config: the differing keys are named). ``legacy``: top-level
    keys a saved config may lack because it predates them, with the value such a run had
    (compared as if the saved config held it)."""
    cfg_path = run_dir / "config.json"
    if not cfg_path.exists():
        if (run_dir / "checkpoints").exists() and any((run_dir / "checkpoints").iterdir()):
            raise RunError(f"{run_dir} holds checkpoints but no config.json; refusing to touch it")
        return False
    if not resume:
        raise RunError(f"{run_dir} already holds a run; pass --resume to continue it, or "
                       f"--name / --out for a new one (nothing was changed)")
    saved = json.loads(cfg_path.read_text())
    if legacy and isinstance(saved, dict):
        saved = {**legacy, **saved}
    diff = config_diff(saved, config_json, old_name="run has")
    if diff:
        raise RunError(f"--resume with another config than the run at {run_dir}: "
                       + "; ".join(diff) + " (nothing was changed)")
    return True


def trainer_parser(prog: str, doc: str, default_out: str, name_help: str,
                   set_help: str) -> argparse.ArgumentParser:
    """The arguments every trainer CLI shares (data, run directory, resume, ``--set``,
    compile cache, progress); the trainer adds its own (``--preset`` first)."""
    p = argparse.ArgumentParser(prog=prog, description=doc.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--data", default="data/episodes",
                   help="episode store (the small set is generated here if missing)")
    p.add_argument("--out", default=default_out, help="parent directory of runs")
    p.add_argument("--name", help=f"run directory name (default {name_help})")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--resume", action="store_true", help="continue the run in the directory")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help=f"override a config key, e.g. {set_help}")
    p.add_argument("--no-generate", action="store_true",
                   help="fail instead of generating the dataset when it is missing")
    p.add_argument("--compile-cache", default="~/.cache/lacma_mjx/jax",
                   help="JAX persistent compilation cache ('' = off): a rerun skips compiling")
    p.add_argument("--no-progress", action="store_true")
    return p


def parse_sets(items: list[str], p: argparse.ArgumentParser) -> dict[str, str]:
    """``--set key=value`` items -> {key: value} (a parser error for an item without '=')."""
    out = {}
    for item in items:
        if "=" not in item:
            p.error(f"--set {item!r}: expected key=value")
        k, v = item.split("=", 1)
        out[k.strip()] = v.strip()
    return out


