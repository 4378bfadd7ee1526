"""Demonstration statistics beside ALFRED's: ``python -m lacma_mjx.data.stats --dataset DIR``.

Prints a markdown table (length, low-level action mix, sub-goal mix, meta-actions per
trajectory, expert success per task type from ``failures.jsonl``) for a generated dataset and,
with ``--alfred``, for ALFRED's real expert trajectories in the same format.
"""

from __future__ import annotations

import argparse
import collections
import gzip
import json
import pathlib
import re
import sys

from lacma_mjx.data import meta_actions as ma
from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.sim.actions import ACTION_NAMES

ALFRED_FILE = pathlib.Path(__file__).resolve().parents[2].parent / "shared" / "alfred" / (
    "trajectories.jsonl.gz")


def _summary(lengths, actions: collections.Counter, subgoals: collections.Counter,
             mas: list[int]) -> dict:
    n_act = sum(actions.values())
    n_sg = sum(subgoals.values())
    return {"trajectories": len(lengths), "mean_length": sum(lengths) / max(len(lengths), 1),
            "max_length": max(lengths, default=0),
            "mean_mas": sum(mas) / max(len(mas), 1),
            "action_mix": {k: v / n_act for k, v in actions.most_common()},
            "subgoal_mix": {k: v / n_sg for k, v in subgoals.most_common()}}


def dataset_stats(root: str | pathlib.Path, split: str = "train") -> dict:
    """Statistics of one split of a generated dataset (Stop counted as an action)."""
    store = EpisodeStore.open(root)
    lengths, mas = [], []
    actions, subgoals = collections.Counter(), collections.Counter()
    attempts = collections.Counter()  # stored (successful) episodes per task type
    for ep in store.iter_episodes(split):
        lengths.append(len(ep["actions"]))
        actions.update(ACTION_NAMES[a] for a in ep["actions"])
        subgoals.update(s["kind"] for s in ep["subgoals"])
        mas.append(ep.get("meta_action_counts", {}).get("paper", 0))
        attempts[ep["task"]["task_type"]] += 1
    out = _summary(lengths, actions, subgoals, mas)
    fails = pathlib.Path(root) / "failures.jsonl"
    failed = collections.Counter()
    reasons = collections.Counter()
    if fails.exists():
        for line in fails.read_text().splitlines():
            f = json.loads(line)
            if f["split"] == split:
                failed[f["task"]["task_type"]] += 1
                reasons[f["reason"]] += 1
    out["expert_success"] = {t: attempts[t] / max(attempts[t] + failed[t], 1)
                             for t in sorted(set(attempts) | set(failed))}
    out["failure_reasons"] = dict(reasons)
    return out


def alfred_stats(path: str | pathlib.Path = ALFRED_FILE, split: str = "train") -> dict:
    """The same statistics for ALFRED's expert trajectories (no Stop in their actions)."""
    lengths, mas = [], []
    actions, subgoals = collections.Counter(), collections.Counter()
    with gzip.open(path, "rt") as f:
        for line in f:
            r = json.loads(line)
            if r["split"] != split:
                continue
            lengths.append(len(r["low_actions"]))
            actions.update(a.split("_")[0] for a in r["low_actions"])
            subgoals.update(re.match(r"(\w+)\(", h).group(1) for h in r["high_pddl"]
                            if not h.startswith("NoOp"))
            mas.append(ma.label_trajectory(r["low_actions"], r["high_idx"], "paper").count)
    return _summary(lengths, actions, subgoals, mas)


def table(columns: dict[str, dict]) -> str:
    """Markdown table, one column per statistics dict."""
    names = list(columns)
    rows = [("trajectories", lambda s: f"{s['trajectories']}"),
            ("mean / max length", lambda s: f"{s['mean_length']:.1f} / {s['max_length']}"),
            ("meta-actions per trajectory (paper set)", lambda s: f"{s['mean_mas']:.1f}")]
    keys_a = sorted({k for c in columns.values() for k in c["action_mix"]},
                    key=lambda k: -max(c["action_mix"].get(k, 0) for c in columns.values()))
    keys_s = sorted({k for c in columns.values() for k in c["subgoal_mix"]},
                    key=lambda k: -max(c["subgoal_mix"].get(k, 0) for c in columns.values()))
    rows += [(f"action {k}", lambda s, k=k: f"{100 * s['action_mix'].get(k, 0):.1f}%")
             for k in keys_a]
    rows += [(f"sub-goal {k}", lambda s, k=k: f"{100 * s['subgoal_mix'].get(k, 0):.1f}%")
             for k in keys_s]
    out = ["| | " + " | ".join(names) + " |", "|---|" + "---:|" * len(names)]
    for label, fmt in rows:
        out.append(f"| {label} | " + " | ".join(fmt(columns[n]) for n in names) + " |")
    return "\n".join(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--dataset", required=True)
    p.add_argument("--split", default="train")
    p.add_argument("--alfred", nargs="?", const=str(ALFRED_FILE), default=None,
                   help="also ALFRED's trajectories (path; default ../shared/alfred)")
    p.add_argument("--json", help="write the statistics here too")
    args = p.parse_args(argv)
    cols = {f"lacma_mjx {args.split}": dataset_stats(args.dataset, args.split)}
    if args.alfred:
        cols[f"ALFRED {args.split}"] = alfred_stats(args.alfred, args.split)
    print(table(cols))
    ours = cols[f"lacma_mjx {args.split}"]
    print("\nexpert success per task type:", json.dumps(ours["expert_success"], indent=1))
    print("failure reasons:", json.dumps(ours["failure_reasons"]))
    if args.json:
        from lacma_mjx.utils import atomic_write_text

        atomic_write_text(args.json, json.dumps(cols, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
