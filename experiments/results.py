"""Reading the result files back and aggregating over seeds (mean, sample std, n)."""

from __future__ import annotations

import dataclasses
import math
import pathlib
from collections.abc import Iterable

from experiments.plan import REDO, ExperimentError, read_json

REQUIRED = ("run_id", "stage", "kind", "group", "data")


@dataclasses.dataclass(frozen=True)
class Stat:
    """Mean and sample standard deviation (ddof 1; None for n < 2) of n values."""

    mean: float | None
    std: float | None
    n: int


def mean_std(values: Iterable[float]) -> Stat:
    xs = [float(v) for v in values]
    n = len(xs)
    if not n:
        return Stat(None, None, 0)
    m = sum(xs) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1)) if n > 1 else None
    return Stat(m, sd, n)


def load_results(results_dir: pathlib.Path) -> dict[str, dict]:
    """Every result file of a scale, by run id; an unreadable or malformed file is an
    ``ExperimentError`` naming it (error records ``*.error.json`` are not results)."""
    out: dict[str, dict] = {}
    if not results_dir.is_dir():
        return out
    for p in sorted(results_dir.rglob("*.json")):
        if p.name.endswith(".error.json"):
            continue
        doc = read_json(p, REDO)
        if not isinstance(doc, dict) or any(k not in doc for k in REQUIRED):
            raise ExperimentError(f"{p}: not a result file (needs keys {', '.join(REQUIRED)}); "
                                  f"delete it to redo the run")
        out[doc["run_id"]] = doc
    return out


def load_errors(results_dir: pathlib.Path) -> dict[str, dict]:
    """The failure records of runs that failed last time (``<run>.error.json``)."""
    out = {}
    if results_dir.is_dir():
        for p in sorted(results_dir.rglob("*.error.json")):
            doc = read_json(p)
            out[doc.get("run_id", p.name[:-len(".error.json")])] = doc
    return out
