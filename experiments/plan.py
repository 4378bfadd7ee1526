"""Every run behind the paper's tables, per scale: recipe x seed x stage, as commands of the
project's own CLIs (``train.imitate``, ``train.finetune_ppo``, ``train.evaluate``,
``train.analyze``, ``lacma_mjx.data.generate``).

A run's state is read from the disk, never kept elsewhere: ``done`` when its small result
file exists under ``experiments/results/<scale>/``, ``resume`` when its run directory holds a
checkpoint or a partial output, ``blocked`` while an input (a model, an evaluation) is
missing, else ``todo``. So the same command, run again after a pre-empted job, picks up where
the last one stopped.
"""

from __future__ import annotations

import dataclasses
import fnmatch
import json
import pathlib
import shlex
from collections.abc import Sequence
from typing import Any

ROOT = pathlib.Path(__file__).resolve().parents[1]
RESULTS_ROOT = pathlib.Path("experiments/results")
RUNS_ROOT = pathlib.Path("runs/experiments")

STAGES = ("data", "train", "ppo", "evaluate", "analyze")
RECIPES = ("et", "et_cl", "gumbel_ma", "cl_dp_ma", "lacma")
PAPER_MODELS = ("et", "lacma")  # the recipes the paper analyses (instruction removal, probes)
EVAL_SPLITS = ("valid_seen", "valid_unseen", "test_unseen")
VALID_SPLITS = ("valid_seen", "valid_unseen")
# PPO runs from the best seed of a recipe: E.T. has no contrastive head, so no ppo_cl on it
PPO_RUNS = (("et", "ppo"), ("lacma", "ppo"), ("lacma", "ppo_cl"))
ANALYSES = ("probe", "perturb", "fidelity")


REDO = "; a result file: delete it to redo its run"


class ExperimentError(ValueError):
    """Bad input to the experiments: an unknown scale or stage, an unreadable result file."""


@dataclasses.dataclass(frozen=True)
class Scale:
    """Where the data is, which presets, seeds and schedules a scale runs."""

    name: str
    data: str
    preset: str                       # train.imitate preset
    seeds: dict[str, tuple[int, ...]]  # recipe -> seeds
    imitate_sets: tuple[str, ...]     # --set overrides of train.imitate
    ppo_preset: str
    ppo_sets: tuple[str, ...]
    max_steps: int                    # closed-loop episode limit (ALFRED: 1000)
    eval_batch: int
    window: int | None                # model history window at evaluation (None: max_steps)
    video_episodes: int
    probe_args: tuple[str, ...] = ()
    generate_args: tuple[str, ...] = ()
    note: str = ""


SCALES: dict[str, Scale] = {
    "alfred": Scale(
        name="alfred", data="data/alfred", preset="gpu",
        seeds={"et": (0, 1, 2), "et_cl": (0,), "gumbel_ma": (0,), "cl_dp_ma": (0,),
               "lacma": (0, 1, 2)},
        imitate_sets=(), ppo_preset="gpu",
        # the evaluate stage scores model_ppo on every split with ALFRED's protocol, so the
        # PPO run's own before / after evaluation would only repeat it
        ppo_sets=("eval_splits=[]",),
        max_steps=1000, eval_batch=128, window=256, video_episodes=8,
        generate_args=("--preset", "alfred"),
        note="The gpu presets (the paper's model and schedule), the ALFRED-size store "
             "(21,000 train episodes; 820 / 821 / 800 valid_seen / valid_unseen / test_unseen)"),
    # a fifth of ALFRED: the paper's model and a short schedule, about an hour of one GPU
    # for its two models (trainer setup alone is minutes there: docs/BENCHMARKS.md)
    "pilot": Scale(
        name="pilot", data="data/pilot", preset="gpu",
        seeds={"et": (0,), "lacma": (0,)},
        imitate_sets=("pretrain_epochs=10", "finetune_epochs=10", "warmup_steps=300"),
        ppo_preset="gpu", ppo_sets=("eval_splits=[]", "updates=20"),
        max_steps=1000, eval_batch=200, window=256, video_episodes=8,
        generate_args=("--preset", "alfred", "--train", "4000", "--eval", "200"),
        note="The paper's model (gpu preset) on a fifth of ALFRED's train size (4,000 "
             "episodes over the 160 training floorplans, 200 per evaluation split), 10 + 10 "
             "epochs with 300 warm-up steps: a first look at the method at scale before "
             "the paper's schedule, not the paper's numbers"),
    "small": Scale(
        name="small", data="data/episodes", preset="cpu",
        seeds={"et": (0, 1), "et_cl": (0,), "gumbel_ma": (0,), "cl_dp_ma": (0,),
               "lacma": (0, 1)},
        imitate_sets=("pretrain_epochs=1", "finetune_epochs=2"), ppo_preset="cpu",
        ppo_sets=("eval_splits=[]", "updates=4", "env.num_envs=8", "ppo.critic_warmup=1",
                  "ppo.actor_ramp=1"),
        max_steps=100, eval_batch=8, window=None, video_episodes=4,
        note="The CPU default store (48 train episodes, 8 per evaluation split), cpu presets "
             "with short schedules: a smoke test of the pipeline, not of the method"),
}


def get_scale(name: str) -> Scale:
    if name not in SCALES:
        raise ExperimentError(f"unknown scale {name!r}; choose from {sorted(SCALES)}")
    return SCALES[name]


def check_stage(stage: str) -> str:
    if stage not in (*STAGES, "all"):
        raise ExperimentError(f"unknown stage {stage!r}; choose from {', '.join(STAGES)}, all")
    return stage


@dataclasses.dataclass(frozen=True)
class Run:
    """One command of the plan and where its outcome lives.

    ``kind`` says how its outputs become a result file (``experiments.execute.collect``);
    ``group`` is what the report aggregates by (recipe, seed, split, language, ...);
    ``outputs`` are the CLI's own output files the result is collected from; ``resume_marks``
    are files whose presence means the run stopped part-way; ``needs`` must all exist before
    it can start."""

    stage: str
    run_id: str
    kind: str
    argv: tuple[str, ...]
    result: pathlib.Path
    group: dict[str, Any]
    outputs: dict[str, str] = dataclasses.field(default_factory=dict)
    resume_marks: tuple[pathlib.Path, ...] = ()
    resume_flag: bool = False  # add --resume when resuming
    needs: tuple[pathlib.Path, ...] = ()
    blocked_by: str = ""       # why, when a need cannot even be named yet

    def status(self) -> str:
        if self.result.is_file():
            return "done"
        if self.blocked_by or any(not p.exists() for p in self.needs):
            return "blocked"
        if any(_nonempty(p) for p in self.resume_marks):
            return "resume"
        return "todo"

    def command(self, resume: bool = False) -> str:
        """The CLI command of this run (``python -m ...``)."""
        argv = list(self.argv) + (["--resume"] if resume and self.resume_flag else [])
        return "python " + " ".join(shlex.quote(a) for a in argv)

    def fill_command(self, scale: str) -> str:
        """The experiments command that fills this run's cells."""
        return (f"python -m experiments.run --scale {scale} --stage {self.stage} "
                f"--only {self.run_id}")

    def missing_needs(self) -> list[str]:
        return ([self.blocked_by] if self.blocked_by else []) + [
            str(p) for p in self.needs if not p.exists()]


def _nonempty(p: pathlib.Path) -> bool:
    return p.is_file() or (p.is_dir() and any(p.iterdir()))


@dataclasses.dataclass(frozen=True)
class Paths:
    """Result and run roots of a scale (tests point them at a temporary directory)."""

    results: pathlib.Path
    runs: pathlib.Path

    @classmethod
    def of(cls, scale: str, results_root: str | pathlib.Path = RESULTS_ROOT,
           runs_root: str | pathlib.Path = RUNS_ROOT) -> Paths:
        return cls(pathlib.Path(results_root) / scale, pathlib.Path(runs_root) / scale)


def model_id(recipe: str, seed: int) -> str:
    return f"{recipe}_s{seed}"


def read_json(path: pathlib.Path, hint: str = "") -> Any:
    """A JSON file, or ``ExperimentError`` naming the file (and ``hint``)."""
    try:
        return json.loads(pathlib.Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise ExperimentError(f"{path}: cannot read it as JSON ({e}){hint}") from None


def best_seed(recipe: str, seeds: Sequence[int], paths: Paths) -> tuple[int | None, str]:
    """The seed whose model the PPO stage starts from: the highest teacher-forced action
    accuracy on valid_seen after the last stage (never an unseen split, which the tables
    report), ties to the lower seed; ``(None, why)`` while a seed is still training."""
    missing = [s for s in seeds if not (paths.results / "train" / f"{model_id(recipe, s)}.json")
               .is_file()]
    if missing:
        return None, (f"all {recipe} seeds trained (missing: "
                      + ", ".join(model_id(recipe, s) for s in missing) + ")")
    scores = []
    for s in seeds:
        doc = read_json(paths.results / "train" / f"{model_id(recipe, s)}.json", REDO)
        try:
            last = doc["data"]["stages"]["finetune"]  # every recipe's last stage
            scores.append((float(last["validation"]["valid_seen"]["action_acc"]), -s))
        except (KeyError, TypeError, IndexError, ValueError):
            raise ExperimentError(f"{paths.results / 'train' / (model_id(recipe, s) + '.json')}"
                                  f": no valid_seen action_acc of the finetune stage") from None
    return -max(scores)[1], ""


def eval_output_name(argv: Sequence[str]) -> str:
    """The file stem ``train.evaluate`` writes for ``argv`` (its own naming rule)."""
    from train import evaluate

    return evaluate.output_name(evaluate.build_parser().parse_args(list(argv[2:])))


def build_plan(scale_name: str, paths: Paths | None = None) -> list[Run]:
    """Every run of a scale, in the order the stages run."""
    scale = get_scale(scale_name)
    paths = paths or Paths.of(scale_name)
    res, runs = paths.results, paths.runs
    plan: list[Run] = []

    # data: the episode store (resumable generation; recorded, never regenerated when whole)
    plan.append(Run("data", "store", "generate",
                    ("-m", "lacma_mjx.data.generate", "--out", scale.data, "--no-progress",
                     *scale.generate_args),
                    res / "data" / "store.json", {"data": scale.data},
                    outputs={"manifest": f"{scale.data}/manifest.json"}))
    manifest = pathlib.Path(scale.data) / "manifest.json"

    # train: every recipe x seed
    models: dict[str, tuple[pathlib.Path, dict]] = {}
    for recipe in RECIPES:
        for seed in scale.seeds.get(recipe, ()):
            mid = model_id(recipe, seed)
            run_dir = runs / "imitate" / mid
            argv = ("-m", "train.imitate", "--preset", scale.preset, "--recipe", recipe,
                    "--seed", str(seed), "--data", scale.data, "--out", str(runs / "imitate"),
                    "--name", mid, "--no-generate", "--no-progress",
                    *(x for s in scale.imitate_sets for x in ("--set", s)))
            plan.append(Run("train", mid, "imitate", argv, res / "train" / f"{mid}.json",
                            {"recipe": recipe, "seed": seed, "model": mid},
                            outputs={"results": str(run_dir / "results.json")},
                            resume_marks=(run_dir / "config.json",), resume_flag=True,
                            needs=(manifest,)))
            models[mid] = (run_dir / "model_finetune",
                           {"recipe": recipe, "seed": seed, "model": mid, "ppo": None})

    # ppo: from the best seed of E.T. and LACMA
    for base, recipe in PPO_RUNS:
        seeds = scale.seeds.get(base, ())
        if not seeds:
            continue
        seed, why = best_seed(base, seeds, paths)
        init = (str(runs / "imitate" / model_id(base, seed)) if seed is not None
                else str(runs / "imitate" / f"<best {base} seed>"))
        mid = f"ppo_{base}_{recipe}"
        run_dir = runs / "ppo" / mid
        argv = ("-m", "train.finetune_ppo", "--preset", scale.ppo_preset, "--recipe", recipe,
                "--init", init, "--data", scale.data, "--out", str(runs / "ppo"),
                "--name", mid, "--no-generate", "--no-progress",
                *(x for s in scale.ppo_sets for x in ("--set", s)))
        plan.append(Run("ppo", mid, "ppo", argv, res / "ppo" / f"{mid}.json",
                        {"recipe": base, "ppo": recipe, "seed": seed, "model": mid},
                        outputs={"results": str(run_dir / "results.json"),
                                 "curve": str(run_dir / "curve.png")},
                        resume_marks=(run_dir / "config.json",), resume_flag=True,
                        needs=(pathlib.Path(init) / "model_finetune" / "model.json",)
                        if seed is not None else (), blocked_by=why))
        models[mid] = (run_dir / "model_ppo", {"recipe": base, "seed": seed, "model": mid,
                                               "ppo": recipe})

    # evaluate: the expert's demonstrations (sanity row, fidelity's reference paths), every
    # model on every split, instruction removal (goal only) of E.T. / LACMA on validation
    evals: dict[tuple[str, str, str], pathlib.Path] = {}

    def add_eval(mid: str, model: pathlib.Path | None, group: dict, split: str,
                 language: str) -> None:
        out = runs / "eval" / mid
        argv = ["-m", "train.evaluate", "--data", scale.data, "--split", split,
                "--batch-size", str(scale.eval_batch), "--out", str(out), "--no-progress"]
        if model is None:
            argv += ["--agent", "replay", "--max-steps", str(max(scale.max_steps, 1000))]
            needs = (manifest,)
        else:
            argv += ["--model", str(model), "--max-steps", str(scale.max_steps),
                     "--obstruction-fix"]
            argv += ["--window", str(scale.window)] if scale.window else []
            argv += ["--language", language] if language != "first" else []
            needs = (model / "model.json",)
        name = eval_output_name(argv)
        rid = f"{mid}__{split}" + (f"__{language}" if language != "first" else "")
        plan.append(Run("evaluate", rid, "evaluate", tuple(argv),
                        res / "evaluate" / f"{rid}.json",
                        {**group, "split": split, "language": language},
                        outputs={"json": str(out / f"{name}.json")},
                        resume_marks=(out / f"{name}.partial.jsonl",), resume_flag=True,
                        needs=needs))
        evals[(mid, split, language)] = out / f"{name}.json"

    for split in EVAL_SPLITS:
        add_eval("replay", None, {"model": "replay", "recipe": "replay", "seed": None,
                                  "ppo": None}, split, "first")
    for mid, (model, group) in models.items():
        for split in EVAL_SPLITS:
            add_eval(mid, model, group, split, "first")
        if group["recipe"] in PAPER_MODELS and group["ppo"] is None:
            for split in VALID_SPLITS:
                add_eval(mid, model, group, split, "goal_only")
    # videos of the first seed of E.T. and LACMA in unseen houses (grid.png)
    for recipe in PAPER_MODELS:
        seeds = scale.seeds.get(recipe, ())
        if not seeds or not scale.video_episodes:
            continue
        mid = model_id(recipe, seeds[0])
        ev = next(r for r in plan if r.run_id == f"{mid}__valid_unseen")
        name = pathlib.Path(ev.outputs["json"]).stem
        vdir = pathlib.Path(ev.outputs["json"]).parent / f"{name}_videos"
        plan.append(Run("evaluate", f"{mid}__valid_unseen__video", "video",
                        (*ev.argv, "--resume", "--video", str(scale.video_episodes)),
                        res / "evaluate" / f"{mid}__valid_unseen__video.json",
                        {**ev.group, "video": scale.video_episodes},
                        outputs={"index": str(vdir / "index.json"),
                                 "grid": str(vdir / "grid.png")},
                        needs=(pathlib.Path(ev.outputs["json"]),)))

    # analyze: probe, perturbation and fidelity of every E.T. / LACMA model
    for mid, (model, group) in models.items():
        if group["recipe"] not in PAPER_MODELS or group["ppo"] is not None:
            continue
        out = runs / "analysis" / mid
        common = ("--out", str(out), "--no-progress")
        for analysis in ("probe", "perturb"):
            plan.append(Run("analyze", f"{mid}__{analysis}", analysis,
                            ("-m", "train.analyze", analysis, "--model", str(model.parent),
                             "--data", scale.data, *common,
                             *(scale.probe_args if analysis == "probe" else ())),
                            res / "analyze" / f"{mid}__{analysis}.json",
                            {**group, "analysis": analysis},
                            outputs={"json": str(out / f"{analysis}.json")},
                            needs=(model / "model.json",)))
        for split in VALID_SPLITS:
            ev, ref = evals[(mid, split, "first")], evals[("replay", split, "first")]
            plan.append(Run("analyze", f"{mid}__fidelity__{split}", "fidelity",
                            ("-m", "train.analyze", "fidelity", "--eval", str(ev),
                             "--reference", str(ref), *common),
                            res / "analyze" / f"{mid}__fidelity__{split}.json",
                            {**group, "analysis": "fidelity", "split": split},
                            outputs={"json": str(out / f"fidelity_{ev.stem}.json")},
                            needs=(ev, ref)))
    return plan


def select(plan: Sequence[Run], stage: str, only: Sequence[str] = ()) -> list[Run]:
    """The runs of ``stage`` (or all) whose id matches one of the ``only`` patterns (fnmatch;
    none = every run)."""
    check_stage(stage)
    return [r for r in plan if (stage == "all" or r.stage == stage)
            and (not only or any(fnmatch.fnmatchcase(r.run_id, p) for p in only))]
