"""Executes a plan's runs within a time budget and turns each finished run's outputs into its
small result file.

Each run is its CLI in a child process (its own JAX, its own exit code). At the budget's end,
or when this process gets SIGTERM / SIGINT (a pre-empted job), the child gets SIGINT: the
trainers then checkpoint and exit 130, ``train.evaluate`` keeps its finished chunks; the next
call of the same command resumes it. Wall-clock per run is summed over calls in
``<runs>/timing/<run_id>.json`` and lands in the result file with the machine it ran on.
"""

from __future__ import annotations

import datetime
import json
import os
import pathlib
import platform
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Sequence
from typing import Any

from experiments.plan import ROOT, ExperimentError, Paths, Run, read_json

GRACE_S = 180.0      # time a stopped child gets to checkpoint before it is killed
MIN_START_S = 120.0  # no new run starts with less budget left than this
_CHILD_JAX_PLATFORMS = os.environ.get("JAX_PLATFORMS")  # as the job was started


def planner_on_cpu() -> None:
    """Keeps this process's jax off the accelerator; the runs (child processes) get the
    platforms the job was started with (``child_env``).

    Why: building the plan imports the CLIs, whose modules make jax arrays, and on a GPU the
    first process to touch it preallocates most of its memory (XLA). Held by this process for
    the whole job, that left each run a few GiB: a paper-size train step ran out of memory at
    its first convolution on an H100. Call it before jax is imported."""
    os.environ["JAX_PLATFORMS"] = "cpu"


def child_env() -> dict[str, str]:
    """This process's environment with ``JAX_PLATFORMS`` as the job was started."""
    env = dict(os.environ)
    if _CHILD_JAX_PLATFORMS is None:
        env.pop("JAX_PLATFORMS", None)
    else:
        env["JAX_PLATFORMS"] = _CHILD_JAX_PLATFORMS
    return env


def machine() -> dict[str, Any]:
    """What ran a run: host, CPU model and cores, GPUs (from nvidia-smi; jax is not imported
    here, it would take the accelerator from the child)."""
    cpu = platform.processor() or ""
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    gpus: list[str] = []
    if shutil.which("nvidia-smi"):
        try:
            out = subprocess.run(["nvidia-smi", "--query-gpu=name", "--format=csv,noheader"],
                                 capture_output=True, text=True, timeout=30).stdout
            gpus = [g.strip() for g in out.splitlines() if g.strip()]
        except (OSError, subprocess.SubprocessError):
            pass
    return {"host": platform.node(), "cpu": cpu, "cpu_cores": os.cpu_count(), "gpus": gpus}


def machine_label(m: dict[str, Any]) -> str:
    if m.get("gpus"):
        g = m["gpus"]
        return f"{len(g)}x {g[0]}"
    return f"CPU {m.get('cpu') or '?'} ({m.get('cpu_cores')} cores)"


def _now() -> str:
    return datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")


def _write_json(path: pathlib.Path, doc: Any) -> None:
    from lacma_mjx.utils import atomic_write_text

    atomic_write_text(path, json.dumps(doc, indent=1, sort_keys=True) + "\n")


# ------------------------------------------------------------------------- collecting


def _strip_eval(doc: dict) -> dict:
    cfg = doc.get("config", {})
    agent = {k: v for k, v in cfg.get("agent", {}).items()
             if k not in ("params_sha256", "vocab_fingerprint", "model_fingerprint")}
    return {"summary": doc["summary"], "skipped": len(doc.get("skipped", {})),
            "timing": doc.get("timing"),
            "config": {k: cfg.get(k) for k in ("split", "max_steps", "batch_size",
                                               "target_rule", "limit")} | {"agent": agent},
            "ends": _ends(doc.get("records", []))}


def _ends(records: Sequence[dict]) -> dict[str, int]:
    out: dict[str, int] = {}
    for r in records:
        out[r.get("end", "?")] = out.get(r.get("end", "?"), 0) + 1
    return out


def collect(run: Run) -> tuple[dict, list[tuple[pathlib.Path, pathlib.Path]]]:
    """(the run's small result data, files to copy beside its result: (source, target))."""
    out = {k: pathlib.Path(v) for k, v in run.outputs.items()}
    copies: list[tuple[pathlib.Path, pathlib.Path]] = []
    if run.kind == "generate":
        m = read_json(out["manifest"])
        return {"episodes": {s: v["episodes"] for s, v in m["splits"].items()},
                "config": m["config"], "config_hash": m["config_hash"]}, copies
    if run.kind == "imitate":
        doc = read_json(out["results"])
        if not doc.get("done"):
            raise ExperimentError(f"{out['results']}: the run exited 0 but is not done")
        return {"stages": doc["stages"]}, copies
    if run.kind == "ppo":
        doc = read_json(out["results"])
        if out["curve"].is_file():
            copies.append((out["curve"], run.result.with_suffix(".png")))
        return {k: doc.get(k) for k in ("init", "pool", "train", "eval", "history")}, copies
    if run.kind == "evaluate":
        return _strip_eval(read_json(out["json"])), copies
    if run.kind == "video":
        index = read_json(out["index"])
        copies.append((out["grid"], run.result.with_suffix(".png")))
        return {"episodes": [{k: e.get(k) for k in ("episode_id", "success", "end", "steps")}
                             for e in index.get("episodes", [])]}, copies
    doc = read_json(out["json"])
    if run.kind == "probe":
        hist = doc["train"].get("history", [])
        return {"config": doc["config"], "recall": doc["recall"],
                "train": {**{k: v for k, v in doc["train"].items() if k != "history"},
                          "last": hist[-1] if hist else None}}, copies
    if run.kind == "perturb":
        return {"config": doc["config"], "results": doc["results"]}, copies
    if run.kind == "fidelity":
        return {"config": doc["config"], "summary": doc["summary"],
                "reference_success": doc["reference_success"]}, copies
    raise ExperimentError(f"run {run.run_id}: unknown kind {run.kind!r}")


# ------------------------------------------------------------------------- executing


def _timing_path(paths: Paths, run: Run) -> pathlib.Path:
    return paths.runs / "timing" / f"{run.run_id}.json"


def _add_time(paths: Paths, run: Run, seconds: float, rc: int, mach: dict) -> dict:
    p = _timing_path(paths, run)
    t = read_json(p) if p.is_file() else {"wall_s": 0.0, "calls": []}
    t["wall_s"] = round(t["wall_s"] + seconds, 1)
    t["calls"].append({"seconds": round(seconds, 1), "rc": rc, "machine": machine_label(mach),
                       "ended": _now()})
    _write_json(p, t)
    return t


def finish(run: Run, paths: Paths, mach: dict, timing: dict | None, note: str = "") -> dict:
    """Writes the run's result file from its outputs (and the files copied beside it)."""
    data, copies = collect(run)
    for src, dst in copies:
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src, dst)
    timing = timing or {"wall_s": 0.0, "calls": []}
    doc = {"run_id": run.run_id, "stage": run.stage, "kind": run.kind, "group": run.group,
           "command": run.command(), "machine": mach, "machine_label": machine_label(mach),
           "wall_s": timing["wall_s"], "calls": len(timing["calls"]), "finished": _now(),
           "note": note, "data": data}
    _write_json(run.result, doc)
    return doc


class Stopper:
    """SIGTERM / SIGINT of this process: stop the child cleanly, start nothing new."""

    def __init__(self):
        self.stop = False
        self.child: subprocess.Popen | None = None

    def __enter__(self) -> Stopper:
        self._old = {s: signal.signal(s, self._handle) for s in (signal.SIGTERM, signal.SIGINT)}
        return self

    def _handle(self, signum, frame) -> None:
        # a Ctrl-C reaches the child itself (same process group); a second SIGINT would make
        # the trainers stop at once instead of checkpointing, so only SIGTERM is forwarded
        self.stop = True
        if (signum == signal.SIGTERM and self.child is not None
                and self.child.poll() is None):
            self.child.send_signal(signal.SIGINT)

    def __exit__(self, *exc) -> bool:
        for s, old in self._old.items():
            signal.signal(s, old)
        return False


def run_child(argv: Sequence[str], deadline: float, stopper: Stopper,
              grace_s: float = GRACE_S) -> tuple[int, bool]:
    """Runs ``python <argv>`` from the repository root until it exits; at ``deadline`` it is
    sent SIGINT, and killed ``grace_s`` later. Returns (exit code, whether it was stopped)."""
    child = subprocess.Popen([sys.executable, *argv], cwd=ROOT, env=child_env())
    stopper.child = child
    stopped, kill_at = False, None
    try:
        while child.poll() is None:
            now = time.time()
            if not stopped and (stopper.stop or now >= deadline):
                stopped = True
                child.send_signal(signal.SIGINT)
                kill_at = now + grace_s
            if kill_at is not None and now >= kill_at:
                child.kill()
            time.sleep(0.5)
    finally:
        stopper.child = None
    return child.returncode, stopped or stopper.stop


def execute(runs: Sequence[Run], paths: Paths, budget_s: float, *,
            log: Callable[[str], None] = print, grace_s: float = GRACE_S,
            min_start_s: float = MIN_START_S) -> dict[str, list[str]]:
    """Runs what is left of ``runs`` in order within ``budget_s``; returns run ids by outcome
    (done, skipped, blocked, failed, stopped)."""
    t_end = time.time() + budget_s
    mach = machine()
    out: dict[str, list[str]] = {k: [] for k in ("done", "skipped", "blocked", "failed",
                                                 "stopped")}
    with Stopper() as stopper:
        for run in runs:
            status = run.status()
            if status == "done":
                out["skipped"].append(run.run_id)
                continue
            if status == "blocked":
                log(f"[blocked] {run.run_id}: needs {'; '.join(run.missing_needs())}")
                out["blocked"].append(run.run_id)
                continue
            if run.kind == "generate" and _store_complete(run):
                finish(run, paths, mach, None, note="the store existed; not generated here")
                log(f"[done] {run.run_id}: store recorded")
                out["done"].append(run.run_id)
                continue
            left = t_end - time.time()
            if stopper.stop or left < min_start_s:
                log(f"[budget] {left / 60:.1f} min left: stopping before {run.run_id}; "
                    f"the same command continues")
                break
            resume = status == "resume"
            log(f"[{'resume' if resume else 'start'}] {run.run_id}: {run.command(resume)}")
            argv = list(run.argv) + (["--resume"] if resume and run.resume_flag else [])
            t0 = time.time()
            rc, stopped = run_child(argv, t_end - grace_s, stopper, grace_s)
            timing = _add_time(paths, run, time.time() - t0, rc, mach)
            err = run.result.with_suffix(".error.json")
            if rc == 0:
                try:
                    finish(run, paths, mach, timing)
                except (ExperimentError, KeyError, TypeError, OSError) as e:
                    _write_json(err, {"run_id": run.run_id, "rc": rc,
                                      "error": f"collecting its outputs: {e!r}",
                                      "command": run.command(), "when": _now()})
                    log(f"[failed] {run.run_id}: {e}")
                    out["failed"].append(run.run_id)
                    continue
                err.unlink(missing_ok=True)
                log(f"[done] {run.run_id} ({time.time() - t0:.0f} s) -> {run.result}")
                out["done"].append(run.run_id)
                continue
            if stopped:
                log(f"[stopped] {run.run_id} (exit {rc}); the same command resumes it")
                out["stopped"].append(run.run_id)
                break
            _write_json(err, {"run_id": run.run_id, "rc": rc, "command": run.command(resume),
                              "error": f"exit code {rc}", "when": _now()})
            log(f"[failed] {run.run_id}: exit code {rc} (see its output above)")
            out["failed"].append(run.run_id)
    return out


def _store_complete(run: Run) -> bool:
    """Whether the store's manifest holds every episode its config asks for."""
    p = pathlib.Path(run.outputs["manifest"])
    if not p.is_file():
        return False
    m = read_json(p)
    want = m.get("config", {}).get("episodes", {})
    have = {s: v.get("episodes", 0) for s, v in m.get("splits", {}).items()}
    return bool(want) and all(have.get(s, 0) >= n for s, n in want.items())
