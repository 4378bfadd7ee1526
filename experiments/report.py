"""``python -m experiments.report --scale S``: the scale's section of ``docs/RESULTS.md``.

Every table has the shape of one of the paper's (LACMA, EMNLP 2023; the LaTeX label is
named), our mean ± sample std over seeds with n beside the paper's ALFRED number. A cell
whose runs are missing carries a mark ``[Mk]``; the list under the section gives each mark's
state and the exact command that fills it. Only the scale's own section (between its
markers) is rewritten; the other scale's stays as it is.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import sys
from collections.abc import Callable, Sequence
from typing import Any

from experiments.plan import (EVAL_SPLITS, PAPER_MODELS, PPO_RUNS, RECIPES, ROOT, SCALES,
                              STAGES, VALID_SPLITS, ExperimentError, Paths, Run, build_plan,
                              get_scale)
from experiments.results import Stat, load_errors, load_results, mean_std

RESULTS_MD = pathlib.Path("docs/RESULTS.md")
NAMES = {"et": "E.T.", "et_cl": "E.T. + L_CL", "gumbel_ma": "Gumbel MA", "cl_dp_ma":
         "L_CL + DP MA", "lacma": "LACMA"}
SPLIT_NAMES = {"valid_seen": "seen val", "valid_unseen": "unseen val",
               "test_unseen": "unseen test"}

# The paper's ALFRED numbers, from the LaTeX source (../shared/seed/000_142169713430b6cc.txt)
# by table label; main / remove / retrieval R@1 at 5k also in ../shared/REFERENCE.md.
# main, plw: (seen val SR, GC, seen test SR, GC, unseen val SR, GC, unseen test SR, GC)
PAPER_MAIN = {"et": (34.7, 42.0, 28.9, 36.3, 3.5, 13.6, 4.7, 14.9),
              "lacma": (36.9, 42.8, 32.4, 40.5, 8.2, 18.0, 9.2, 20.1)}
PAPER_PLW = {"et": (24.6, 31.0, 20.1, 27.8, 1.8, 8.0, 2.6, 8.3),
             "lacma": (27.5, 33.8, 24.1, 31.7, 5.1, 12.2, 5.8, 13.5)}
# ablation: (L_CL, DP, Gumbel, seen SR, GC, unseen SR, GC)
PAPER_ABLATION = {"et": ("", "", "", 34.7, 42.0, 3.5, 13.6),
                  "et_cl": ("✓", "", "", 35.4, 42.4, 5.0, 15.2),
                  "gumbel_ma": ("", "", "✓", 31.5, 38.9, 2.7, 12.0),
                  "cl_dp_ma": ("✓", "✓", "", 24.7, 35.2, 1.6, 11.2),
                  "lacma": ("✓", "", "✓", 36.9, 42.8, 8.2, 18.0)}
# remove: (seen SR, seen SR w/o instructions, unseen SR, unseen SR w/o instructions)
PAPER_REMOVE = {"et": (34.7, 22.0, 3.5, 0.8), "lacma": (36.9, 0.0, 8.2, 0.0)}
PAPER_DROP = {"et": (48.2, 47.7), "lacma": (79.7, 79.1)}  # % outputs changed, seen / unseen
# retrieval: pool -> recipe -> (seen R@1, R@5, unseen R@1, R@5)
PAPER_RETRIEVAL = {100: {"et": (91.5, 99.9, 87.9, 99.8), "lacma": (96.8, 100.0, 91.2, 99.9)},
                   1000: {"et": (62.3, 97.8, 48.0, 94.6), "lacma": (81.3, 99.7, 60.0, 98.1)},
                   5000: {"et": (33.0, 81.8, 28.2, 77.3), "lacma": (53.9, 97.3, 46.4, 94.3)}}
PAPER_FIDELITY = {"et": (90.1, 66.7, 60.0, 82.4, 50.1, 41.3),
                  "lacma": (92.3, 70.8, 65.4, 85.4, 52.3, 45.3)}  # seen PC LS CLS, unseen


class Cells:
    """Formats aggregated cells and numbers the missing runs behind them."""

    def __init__(self, plan: Sequence[Run], results: dict[str, dict], errors: dict[str, dict]):
        self.plan, self.results, self.errors = plan, results, errors
        self.marks: dict[str, str] = {}

    def runs(self, stage: str | None = None, kind: str | None = None, **group: Any) -> list[Run]:
        return [r for r in self.plan if (stage is None or r.stage == stage)
                and (kind is None or r.kind == kind)
                and all(r.group.get(k) == v for k, v in group.items())]

    def mark(self, run: Run) -> str:
        if run.run_id not in self.marks:
            self.marks[run.run_id] = f"M{len(self.marks) + 1}"
        return self.marks[run.run_id]

    def values(self, runs: Sequence[Run], fn: Callable[[dict], float | None]
               ) -> tuple[list[float], list[Run]]:
        vals, missing = [], []
        for r in runs:
            doc = self.results.get(r.run_id)
            if doc is None:
                missing.append(r)
                continue
            v = fn(doc["data"])
            if v is not None:
                vals.append(v)
        return vals, missing

    def fmt(self, stat: Stat, missing: Sequence[Run], scale: float = 100.0,
            digits: int = 1) -> str:
        marks = "[" + ", ".join(self.mark(r) for r in missing) + "]" if missing else ""
        if stat.n == 0:
            return f"— {marks}".strip() if marks else "—"
        s = f"{scale * stat.mean:.{digits}f}"
        s += f" ± {scale * stat.std:.{digits}f}" if stat.std is not None else ""
        s += f" (n={stat.n})"
        return f"{s} {marks}".strip()

    def cell(self, runs: Sequence[Run], fn: Callable[[dict], float | None], **kw: Any) -> str:
        vals, missing = self.values(runs, fn)
        return self.fmt(mean_std(vals), missing, **kw)

    def paired(self, a: Sequence[Run], b: Sequence[Run], fn: Callable[[dict], float | None]
               ) -> str:
        """mean ± std over seeds of fn(b) - fn(a), runs matched by seed."""
        by_seed = {r.group.get("seed"): r for r in b}
        diffs, missing = [], []
        for r in a:
            other = by_seed.get(r.group.get("seed"))
            da, db = self.results.get(r.run_id), other and self.results.get(other.run_id)
            if da is None:
                missing.append(r)
            if other is not None and db is None:
                missing.append(other)
            if da is not None and db is not None:
                x, y = fn(da["data"]), fn(db["data"])
                if x is not None and y is not None:
                    diffs.append(y - x)
        return self.fmt(mean_std(diffs), missing)


def _overall(metric: str) -> Callable[[dict], float | None]:
    return lambda d: d["summary"]["overall"].get(metric)


def _table(cols: Sequence[str], rows: Sequence[Sequence[Any]]) -> list[str]:
    return (["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
            + ["| " + " | ".join(str(x) for x in r) + " |" for r in rows] + [""])


def _f(x: float | None) -> str:
    return "—" if x is None else f"{x:.1f}"


def _eval_runs(c: Cells, recipe: str, split: str, language: str = "first",
               ppo: str | None = None) -> list[Run]:
    return c.runs("evaluate", "evaluate", recipe=recipe, split=split, language=language,
                  ppo=ppo)


def section(scale_name: str, paths: Paths | None = None) -> str:
    """The markdown of one scale's results (between its markers)."""
    scale = get_scale(scale_name)
    paths = paths or Paths.of(scale_name)
    plan = build_plan(scale_name, paths)
    c = Cells(plan, load_results(paths.results), load_errors(paths.results))
    L: list[str] = [f"## Scale `{scale_name}`", "",
                    f"{scale.note}. Seeds: " + ", ".join(
                        f"`{r}` {len(scale.seeds.get(r, ()))}" for r in RECIPES) + ".", "",
                    "Closed loop (`train.evaluate`): ALFRED's episode end (Stop, "
                    f"{scale.max_steps} steps, 10 failed actions), argmax actions, "
                    "annotation 0, E.T.'s obstruction fix, the target rule the "
                    "demonstrations were made with (most pixels), history window "
                    f"{scale.window or scale.max_steps} frames. Cells: mean ± sample std "
                    "over seeds (n = seeds behind the cell), in percent; `[Mk]`: a missing "
                    "run, listed with its command at the end of this section.", ""]

    def main_like(title: str, label: str, paper: dict, sr: str, gc: str) -> None:
        nonlocal L
        L += [f"### {title} (paper's Table `{label}`)", ""]
        cols = ["method", *(f"{SPLIT_NAMES[s]} {m}" for s in EVAL_SPLITS for m in ("SR", "GC"))]
        rows = []
        for recipe in PAPER_MODELS:
            rows.append([f"{NAMES[recipe]} (ours)", *(
                c.cell(_eval_runs(c, recipe, s), _overall(m)) for s in EVAL_SPLITS
                for m in (sr, gc))])
            p = paper[recipe]
            rows.append([f"{NAMES[recipe]} (paper, ALFRED)", p[0], p[1], p[4], p[5], p[6], p[7]])
        L += _table(cols, rows)
        L += ["The store has no seen test split; the paper's seen test (E.T. "
              f"{paper['et'][2]} / {paper['et'][3]}, LACMA {paper['lacma'][2]} / "
              f"{paper['lacma'][3]}) has no counterpart here.", ""]

    main_like("Main: SR / GC", "table:main", PAPER_MAIN, "sr", "gc")
    main_like("Path-length weighted: PLW-SR / PLW-GC", "table:plw", PAPER_PLW, "plw_sr",
              "plw_gc")

    # ablation
    L += ["### Ablation (paper's Table `table:ablation`)", ""]
    rows = []
    for recipe in RECIPES:
        p = PAPER_ABLATION[recipe]
        rows.append([f"`{recipe}`", p[0], p[1], p[2], *(
            c.cell(_eval_runs(c, recipe, s), _overall(m)) for s in VALID_SPLITS
            for m in ("sr", "gc")), *p[3:]])
    L += _table(["recipe", "L_CL", "DP MA", "Gumbel MA", "seen SR", "seen GC", "unseen SR",
                 "unseen GC", "paper seen SR", "paper seen GC", "paper unseen SR",
                 "paper unseen GC"], rows)

    # teacher-forced validation of the trained models
    L += ["### Teacher-forced validation after training (no paper counterpart)", "",
          "`train.imitate`'s last validation: accuracy of the argmax action and of the "
          "interaction object against the expert's, on the demonstrations.", ""]

    def tf(split: str, key: str) -> Callable[[dict], float | None]:
        def get(d: dict) -> float | None:
            last = d.get("stages", {}).get("finetune", {})  # every recipe's last stage
            return last.get("validation", {}).get(split, {}).get(key)
        return get

    L += _table(["recipe", "seen action acc", "seen object acc", "unseen action acc",
                 "unseen object acc"],
                [[f"`{recipe}`", *(c.cell(c.runs("train", recipe=recipe), tf(s, k))
                                   for s in VALID_SPLITS for k in ("action_acc", "object_acc"))]
                 for recipe in RECIPES])

    # PPO
    L += ["### PPO fine-tuning from the best imitation seed (no paper counterpart)", "",
          "The best seed has the highest teacher-forced valid_seen action accuracy; PPO's "
          "schedule is the preset's (`train.finetune_ppo`, docs/RL.md).", ""]
    rows = []
    for base, recipe in (*PPO_RUNS, ("et", "ppo_cl")):
        if (base, recipe) not in PPO_RUNS:
            rows.append([f"{NAMES[base]} + `{recipe}`: not run, E.T. has no contrastive head",
                         *["n/a"] * len(EVAL_SPLITS) * 2])
            continue
        ppo_run = c.runs("ppo", "ppo", recipe=base, ppo=recipe)
        seed = ppo_run[0].group.get("seed") if ppo_run else None
        row = [f"{NAMES[base]} + `{recipe}` (from seed {seed if seed is not None else '?'})"]
        for s in EVAL_SPLITS:
            for m in ("sr", "gc"):
                row.append(c.cell(_eval_runs(c, base, s, ppo=recipe), _overall(m)))
        rows.append(row)
    L += _table(["model", *(f"{SPLIT_NAMES[s]} {m}" for s in EVAL_SPLITS for m in ("SR", "GC"))],
                rows)

    # instruction removal
    L += ["### Instruction removal (paper's Table `table:remove`)", "",
          "`train.evaluate --language goal_only`: the goal only, no step instructions. Δ = SR "
          "without minus SR with instructions, paired by seed.", ""]
    rows = []
    for recipe in PAPER_MODELS:
        p = PAPER_REMOVE[recipe]
        full = [_eval_runs(c, recipe, s) for s in VALID_SPLITS]
        goal = [_eval_runs(c, recipe, s, "goal_only") for s in VALID_SPLITS]
        rows.append([f"{NAMES[recipe]} (ours)", c.cell(full[0], _overall("sr")), "-",
                     c.cell(full[1], _overall("sr")), "-"])
        rows.append(["  w/o instructions (ours)", c.cell(goal[0], _overall("sr")),
                     c.paired(full[0], goal[0], _overall("sr")),
                     c.cell(goal[1], _overall("sr")), c.paired(full[1], goal[1], _overall("sr"))])
        rows.append([f"{NAMES[recipe]} (paper)", p[0], "-", p[2], "-"])
        rows.append(["  w/o instructions (paper)", p[1], _f(p[1] - p[0]), p[3], _f(p[3] - p[2])])
    L += _table(["method", "seen SR", "Δ", "unseen SR", "Δ"], rows)

    # perturbation
    L += ["### Instruction perturbation (paper's Table `table:drop`)", "",
          "`train.analyze perturb`, teacher-forced: % of steps whose argmax action changes "
          "(and % of interaction steps whose object class changes). The paper's protocol is "
          "not stated; `drop` is the nearest (docs/ANALYSES.md).", ""]
    rows = []
    for recipe in PAPER_MODELS:
        runs = c.runs("analyze", "perturb", recipe=recipe)
        for pert in ("swap", "drop", "shuffle"):
            row = [f"{NAMES[recipe]} `{pert}`"]
            for s in VALID_SPLITS:
                for key in ("action_changed_rate", "object_changed_rate"):
                    row.append(c.cell(runs, lambda d, s=s, p=pert, k=key:
                                      d["results"].get(s, {}).get(p, {}).get("overall", {})
                                      .get(k)))
            rows.append(row)
        p = PAPER_DROP[recipe]
        rows.append([f"{NAMES[recipe]} (paper)", p[0], "", p[1], ""])
    L += _table(["model / perturbation", "seen action", "seen object", "unseen action",
                 "unseen object"], rows)

    # retrieval
    L += ["### Retrieval probe R@1 / R@5 (paper's Table `table:retrieval`)", "",
          "`train.analyze probe` on z^v_t (hidden features): a linear probe trained on the "
          "train split, tested on each validation split. 'pool' is the number of "
          "instructions asked for; a small split has fewer, and the effective pool is shown.",
          ""]
    rows = []
    for pool in (100, 1000, 5000):
        for recipe in PAPER_MODELS:
            runs = c.runs("analyze", "probe", recipe=recipe)
            row = [f"{pool}", f"{NAMES[recipe]} (ours)"]
            for s in VALID_SPLITS:
                for k in ("r@1", "r@5"):
                    row.append(c.cell(runs, lambda d, s=s, k=k, pool=pool:
                                      d["recall"].get(s, {}).get(str(pool), {}).get(k)))
            eff = c.values(runs, lambda d, pool=pool: d["recall"].get("valid_unseen", {})
                           .get(str(pool), {}).get("effective_mean"))[0]
            row.append(f"{min(eff):.0f}" if eff else "—")
            rows.append(row)
            p = PAPER_RETRIEVAL[pool][recipe]
            rows.append([f"{pool}", f"{NAMES[recipe]} (paper)", *p, pool])
    L += _table(["pool", "method", "seen R@1", "seen R@5", "unseen R@1", "unseen R@5",
                 "effective pool (unseen)"], rows)

    # fidelity
    L += ["### Instruction fidelity PC / LS / CLS (paper's Table `table:fidelity`)", "",
          "`train.analyze fidelity` of the closed-loop paths against the replayed "
          "demonstrations (d_th 0.375 m).", ""]
    rows = []
    for recipe in PAPER_MODELS:
        row = [f"{NAMES[recipe]} (ours)"]
        for s in VALID_SPLITS:
            runs = c.runs("analyze", "fidelity", recipe=recipe, split=s)
            for k in ("pc", "ls", "cls"):
                row.append(c.cell(runs, lambda d, k=k: d["summary"]["overall"].get(k)))
        rows.append(row)
        rows.append([f"{NAMES[recipe]} (paper)", *PAPER_FIDELITY[recipe]])
    L += _table(["method", "seen PC", "seen LS", "seen CLS", "unseen PC", "unseen LS",
                 "unseen CLS"], rows)

    # sanity row
    L += ["### Sanity: the stored demonstrations replayed (`--agent replay`)", ""]
    L += _table(["split", "SR", "GC", "episodes"],
                [[s, c.cell(c.runs("evaluate", "evaluate", recipe="replay", split=s),
                            _overall("sr")),
                  c.cell(c.runs("evaluate", "evaluate", recipe="replay", split=s),
                         _overall("gc")),
                  c.cell(c.runs("evaluate", "evaluate", recipe="replay", split=s),
                         _overall("episodes"), scale=1.0, digits=0)] for s in EVAL_SPLITS])

    # videos
    L += ["### Evaluation videos (outcome frames, `train.evaluate --video N` grid.png)", ""]
    for r in c.runs("evaluate", "video"):
        png = r.result.with_suffix(".png")
        if r.run_id in c.results and png.is_file():
            rel = pathlib.Path("..") / png if not png.is_absolute() else png
            L += [f"{r.run_id}:", "", f"![{r.run_id}]({rel.as_posix()})", ""]
        else:
            L += [f"{r.run_id}: missing [{c.mark(r)}]", ""]

    # stages: machine and wall-clock
    L += ["### Stages: machine and wall-clock", ""]
    rows = []
    for stage in STAGES:
        runs = [r for r in plan if r.stage == stage]
        done = [c.results[r.run_id] for r in runs if r.run_id in c.results]
        machines = sorted({d.get("machine_label", "?") for d in done})
        wall = sum(float(d.get("wall_s", 0.0)) for d in done)
        rows.append([stage, f"{len(done)} / {len(runs)}", f"{wall / 60:.1f} min",
                     "; ".join(machines) or "—",
                     f"`python -m experiments.run --scale {scale_name} --stage {stage}`"])
    L += _table(["stage", "runs done", "wall-clock (done runs, summed)", "machine",
                 "command (one job; rerun until done)"], rows)

    done = [r for r in plan if r.run_id in c.results]
    if done:
        L += ["<details><summary>The command behind each present result "
              f"({len(done)} runs)</summary>", "", "```"]
        L += [f"{c.results[r.run_id].get('command', r.command())}   # {r.run_id}, "
              f"{float(c.results[r.run_id].get('wall_s', 0.0)):.0f} s" for r in done]
        L += ["```", "", "</details>", ""]

    L += ["### Reading", "", *reading(c, scale_name), ""]

    # missing runs
    L += ["### Missing runs", ""]
    if not c.marks:
        L += ["None: every cell above has all its runs.", ""]
    else:
        by_id = {r.run_id: r for r in plan}
        rows = []
        for rid, m in c.marks.items():
            r = by_id[rid]
            st = r.status()
            why = ("failed last time: " + c.errors[rid].get("error", "?")) if rid in c.errors \
                else st + (f" (needs {'; '.join(r.missing_needs())})" if st == "blocked" else "")
            rows.append([m, f"`{rid}`", why, f"`{r.fill_command(scale_name)}`",
                         f"`{r.command(st == 'resume')}`"])
        L += _table(["mark", "run", "state", "fills it", "which runs"], rows)
    return "\n".join(L)


def reading(c: Cells, scale: str) -> list[str]:
    """Plain statements the numbers support, computed (regenerated with the tables)."""
    out = []
    srs = [(r.run_id, c.results[r.run_id]["data"]["summary"]["overall"]["sr"])
           for r in c.runs("evaluate", "evaluate") if r.run_id in c.results
           and r.group.get("recipe") != "replay"]
    if not srs:
        out.append("- Nothing of this scale has been evaluated yet, so every model cell is "
                   "missing: the stage commands above (one 30-minute GPU job at a time, "
                   "rerun until done; also under 'Pending GPU figures' in docs/BENCHMARKS.md) "
                   "fill them.")
    elif max(s for _, s in srs) == 0:
        gcs = [c.results[rid]["data"]["summary"]["overall"]["gc"] for rid, _ in srs]
        out.append(f"- No model completed a task: SR is 0 in all {len(srs)} model evaluations "
                   f"(GC at most {100 * max(gcs):.1f}%). At this scale the comparisons with "
                   "the paper's SR / GC say nothing about the method.")
    ends: dict[str, int] = {}
    for r in c.runs("evaluate", "evaluate"):
        if r.run_id in c.results and r.group.get("recipe") != "replay":
            for k, n in c.results[r.run_id]["data"].get("ends", {}).items():
                ends[k] = ends.get(k, 0) + n
    if ends:
        total = sum(ends.values())
        out.append("- How the models' episodes ended: " + ", ".join(
            f"{k} {n} ({100 * n / total:.0f}%)" for k, n in sorted(ends.items(),
                                                                key=lambda kv: -kv[1]))
                   + f" of {total} (`max_failures`: 10 failed actions).")
    for s in VALID_SPLITS:
        a = c.values(_eval_runs(c, "et", s), _overall("sr"))[0]
        b = c.values(_eval_runs(c, "lacma", s), _overall("sr"))[0]
        if a and b:
            sa, sb = mean_std(a), mean_std(b)
            d = 100 * (sb.mean - sa.mean)
            noise = [x for x in (sa.std, sb.std) if x is not None]
            verdict = ("both are 0 on every seed" if sa.mean == sb.mean == 0 else
                       "fewer than 2 seeds on a side: no spread to judge the gap by"
                       if len(noise) < 2 else
                       ("within the seeds' spread" if abs(d) <= 100 * max(noise)
                        else "larger than either recipe's seed spread"))
            col = 0 if s == "valid_seen" else 4
            out.append(f"- {SPLIT_NAMES[s]}: LACMA − E.T. SR = {d:+.1f} points "
                       f"(n={sb.n} / {sa.n}); {verdict}. Paper: "
                       f"{PAPER_MAIN['lacma'][col] - PAPER_MAIN['et'][col]:+.1f}.")
    for recipe in PAPER_MODELS:
        runs = c.runs("analyze", "probe", recipe=recipe)
        v = c.values(runs, lambda d: d["recall"].get("valid_unseen", {}).get("5000", {})
                     .get("r@1"))[0]
        e = c.values(runs, lambda d: d["recall"].get("valid_unseen", {}).get("5000", {})
                     .get("effective_mean"))[0]
        if v and e:
            out.append(f"- {NAMES[recipe]} retrieval R@1 (unseen, pool of {min(e):.0f} "
                       f"instructions, chance {100 / min(e):.1f}%): "
                       f"{100 * mean_std(v).mean:.1f}% (n={len(v)}).")
    drop: dict[str, dict[str, Stat]] = {}
    for recipe in PAPER_MODELS:
        for key in ("action_changed_rate", "object_changed_rate"):
            v = c.values(c.runs("analyze", "perturb", recipe=recipe),
                         lambda d, key=key: d["results"].get("valid_unseen", {}).get(
                             "drop", {}).get("overall", {}).get(key))[0]
            if v:
                drop.setdefault(recipe, {})[key] = mean_std(v)
    if len(drop) == 2 and all(len(v) == 2 for v in drop.values()):
        a, o = "action_changed_rate", "object_changed_rate"
        out.append(f"- Dropping the step instructions (teacher-forced, unseen houses) changes "
                   f"{100 * drop['et'][a].mean:.1f}% of E.T.'s actions and "
                   f"{100 * drop['et'][o].mean:.1f}% of its interaction objects "
                   f"(n={drop['et'][a].n}), {100 * drop['lacma'][a].mean:.1f}% and "
                   f"{100 * drop['lacma'][o].mean:.1f}% of LACMA's (n={drop['lacma'][a].n}); "
                   f"the paper's perturbation changes {PAPER_DROP['et'][1]}% and "
                   f"{PAPER_DROP['lacma'][1]}% of the outputs.")
    if scale == "small":
        out.append("- The small scale exists to exercise every stage end to end in minutes; "
                   "8 episodes per split give a standard error of up to ~18 points on an SR, "
                   "so no difference here is evidence for or against the paper.")
    return out


def write(scale_name: str, path: pathlib.Path = RESULTS_MD, paths: Paths | None = None) -> str:
    """Replaces the scale's section of ``path`` (creating the file with its header)."""
    begin, end = f"<!-- scale:{scale_name} -->", f"<!-- /scale:{scale_name} -->"
    body = f"{begin}\n{section(scale_name, paths)}\n{end}"
    text = path.read_text(encoding="utf-8") if path.is_file() else HEADER
    if begin in text and end in text:
        head, rest = text.split(begin, 1)
        text = head + body + rest.split(end, 1)[1]
    else:
        text = text.rstrip("\n") + "\n\n" + body + "\n"
    from lacma_mjx.utils import atomic_write_text

    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(path, text)
    return text


HEADER = """# Results: the paper's tables on this benchmark

LACMA (EMNLP 2023) against E.T. on the generated ALFRED-style benchmark, with the paper's
ablation rows, instruction removal, perturbation, retrieval probe, instruction fidelity and
PPO fine-tuning rows. Every number below is generated by `python -m experiments.report
--scale S` from the small result files in `experiments/results/<scale>/`, which
`python -m experiments.run --scale S --stage STAGE` writes as each run ends (docs/ARCHITECTURE.md,
`experiments/`). The paper's numbers are ALFRED's, from the paper's LaTeX tables (named by
label); ALFRED's houses, language and expert differ from this benchmark's, so compare trends,
not digits.

How the numbers are made:

- **Seeds.** A seed is `train.imitate --seed`: it sets the model's initialisation, the order
  of the training batches and the Gumbel / dropout noise. Closed-loop evaluation is
  deterministic (argmax), so the spread of a cell is the spread between trained models.
  PPO runs once (seed 0) from the best imitation seed (highest teacher-forced valid_seen
  action accuracy, never an unseen split).
- **Stages.** `data` (the episode store), `train` (every recipe x seed), `ppo`, `evaluate`
  (the replayed demonstrations, every model on valid_seen / valid_unseen / test_unseen, the
  instruction-removal runs) and `analyze` (probe, perturbation, fidelity of E.T. and LACMA).
  `python -m experiments.run --scale S --stage all --dry-run` lists every run with its
  state and command.
- **Jobs.** Each stage command stops cleanly within `--budget-minutes` (default 28): the run
  in flight checkpoints (trainers) or keeps its finished chunks (evaluation), and the same
  command resumes it. Wall-clock per run is summed over jobs.
"""


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.report",
                                description=__doc__.split("\n\n")[0])
    p.add_argument("--scale", required=True, choices=sorted(SCALES))
    p.add_argument("--out", default=str(RESULTS_MD), help="markdown file (default %(default)s)")
    args = p.parse_args(argv)
    os.chdir(ROOT)  # the plan's paths are relative to the repository root
    try:
        write(args.scale, pathlib.Path(args.out))
    except ExperimentError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(f"wrote the {args.scale} section of {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
