"""experiments/: the plan of runs, their states on disk, budgeted execution, aggregation over
seeds and the report. No model is trained: result files are written by hand."""

from __future__ import annotations

import json
import pathlib
import sys

import pytest

from experiments import execute as ex
from experiments import report
from experiments.plan import (ExperimentError, Paths, Run, best_seed, build_plan, get_scale,
                              select)
from experiments.results import load_results, mean_std


@pytest.fixture
def paths(tmp_path, monkeypatch) -> Paths:
    """A scratch repository root: results and runs under tmp, a store manifest at the
    scales' data paths (relative to the working directory, as in the repository)."""
    monkeypatch.chdir(tmp_path)
    for data in ("data/episodes", "data/alfred"):
        (tmp_path / data).mkdir(parents=True)
        (tmp_path / data / "manifest.json").write_text(json.dumps({
            "config": {"episodes": {"train": 4}}, "config_hash": "x",
            "splits": {"train": {"episodes": 4}}}))
    return Paths(tmp_path / "results", tmp_path / "runs")


def _result(paths: Paths, run: Run, data: dict, wall_s: float = 60.0) -> None:
    run.result.parent.mkdir(parents=True, exist_ok=True)
    run.result.write_text(json.dumps({"run_id": run.run_id, "stage": run.stage,
                                      "kind": run.kind, "group": run.group, "data": data,
                                      "wall_s": wall_s, "machine_label": "test box"}))


def _eval_data(sr: float, gc: float = 0.5) -> dict:
    return {"summary": {"overall": {"sr": sr, "gc": gc, "plw_sr": sr / 2, "plw_gc": gc / 2,
                                    "episodes": 8}}}


def _by_id(plan: list[Run]) -> dict[str, Run]:
    return {r.run_id: r for r in plan}


def test_plan_runs_per_recipe_seed_and_stage(paths):
    plan = build_plan("alfred", paths)
    ids = [r.run_id for r in plan]
    assert len(ids) == len(set(ids))
    count = {s: sum(r.stage == s for r in plan) for s in ("data", "train", "ppo", "evaluate",
                                                          "analyze")}
    # 3 + 1 + 1 + 1 + 3 seeds; ppo: et/ppo, lacma/ppo, lacma/ppo_cl; evaluate: replay x 3
    # splits + 12 models x 3 splits + 6 E.T./LACMA models x 2 goal-only + 2 videos;
    # analyze: 6 models x (probe, perturb, fidelity x 2)
    assert count == {"data": 1, "train": 9, "ppo": 3, "evaluate": 3 + 36 + 12 + 2,
                     "analyze": 24}
    train = [r for r in plan if r.stage == "train"]
    assert sorted((r.group["recipe"], r.group["seed"]) for r in train if
                  r.group["recipe"] in ("et", "lacma")) == [
        ("et", 0), ("et", 1), ("et", 2), ("lacma", 0), ("lacma", 1), ("lacma", 2)]
    r = _by_id(plan)["lacma_s2"]
    assert r.argv[:2] == ("-m", "train.imitate")
    assert ["--preset", "gpu"] == list(r.argv[2:4]) and "--seed" in r.argv
    assert r.argv[r.argv.index("--seed") + 1] == "2"
    assert r.argv[r.argv.index("--data") + 1] == "data/alfred"
    ev = _by_id(plan)["et_s1__valid_unseen__goal_only"]
    assert ev.argv[ev.argv.index("--max-steps") + 1] == "1000"
    assert ev.argv[ev.argv.index("--language") + 1] == "goal_only"
    assert not any(r.group.get("ppo") == "ppo_cl" and r.group["recipe"] == "et" for r in plan)
    small = build_plan("small", paths)
    assert sum(r.stage == "train" for r in small) == 7
    assert "finetune_epochs=2" in _by_id(small)["et_s0"].argv
    # the pilot: E.T. and LACMA only, the paper's model on a fifth of ALFRED's size
    pilot = _by_id(build_plan("pilot", paths))
    assert sorted(r.run_id for r in pilot.values() if r.stage == "train") == ["et_s0",
                                                                             "lacma_s0"]
    argv = pilot["lacma_s0"].argv
    assert argv[argv.index("--preset") + 1] == "gpu" and "finetune_epochs=10" in argv
    gen = pilot["store"].argv
    assert gen[gen.index("--train") + 1] == "4000" and gen[gen.index("--eval") + 1] == "200"
    ev = pilot["lacma_s0__valid_unseen"].argv
    assert ev[ev.index("--batch-size") + 1] == "200" and ev[ev.index("--window") + 1] == "256"


def test_states_skip_resume_block_from_files(paths):
    plan = _by_id(build_plan("small", paths))
    et0, ev = plan["et_s0"], plan["et_s0__valid_seen"]
    assert et0.status() == "todo" and "--resume" not in et0.command()
    assert ev.status() == "blocked" and any("model.json" in n for n in ev.missing_needs())
    assert plan["ppo_et_ppo"].status() == "blocked"
    assert "et_s0, et_s1" in plan["ppo_et_ppo"].missing_needs()[0]

    run_dir = paths.runs / "imitate" / "et_s0"
    run_dir.mkdir(parents=True)
    (run_dir / "config.json").write_text("{}")
    assert et0.status() == "resume" and et0.command(resume=True).endswith("--resume")
    _result(paths, et0, {"stages": {}})
    assert et0.status() == "done"

    (run_dir / "model_finetune").mkdir()
    (run_dir / "model_finetune" / "model.json").write_text("{}")
    assert ev.status() == "todo"
    partial = pathlib.Path(ev.resume_marks[0])
    partial.parent.mkdir(parents=True)
    partial.write_text('{"config": {}}\n')
    assert ev.status() == "resume" and "--resume" in ev.command(resume=True)

    assert [r.run_id for r in select(list(plan.values()), "train", ["lacma_*"])] == [
        "lacma_s0", "lacma_s1"]
    assert {r.stage for r in select(list(plan.values()), "all", ["et_s0*"])} == {
        "train", "evaluate", "analyze"}


def test_ppo_starts_from_the_best_seed(paths):
    plan = _by_id(build_plan("small", paths))
    for seed, acc in ((0, 0.5), (1, 0.7)):
        # result files are written with sorted keys: pretrain after finetune, so "the
        # last stage" must be named, not taken by position; its accuracy must not count
        _result(paths, plan[f"et_s{seed}"], {"stages": {
            "finetune": {"validation": {"valid_seen": {"action_acc": acc}}},
            "pretrain": {"validation": {"valid_seen": {"action_acc": 1.0 - acc}}}}})
    assert best_seed("et", (0, 1), paths) == (1, "")
    ppo = _by_id(build_plan("small", paths))["ppo_et_ppo"]
    assert ppo.argv[ppo.argv.index("--init") + 1].endswith("imitate/et_s1")
    assert ppo.status() == "blocked" and ppo.needs[0].parts[-3:] == (
        "et_s1", "model_finetune", "model.json")


def test_bad_input_is_named(paths):
    with pytest.raises(ExperimentError, match="unknown scale 'huge'"):
        get_scale("huge")
    with pytest.raises(ExperimentError, match="unknown stage 'deploy'"):
        select(build_plan("small", paths), "deploy")
    plan = _by_id(build_plan("small", paths))
    bad = plan["et_s0"].result
    bad.parent.mkdir(parents=True)
    bad.write_text('{"run_id": "et_s0", "stage"')  # torn
    with pytest.raises(ExperimentError, match=str(bad)):
        load_results(paths.results)
    _result(paths, plan["et_s1"], {"stages": {}})
    with pytest.raises(ExperimentError, match=str(bad)):
        best_seed("et", (0, 1), paths)
    with pytest.raises(ExperimentError, match=str(bad)):
        report.section("small", paths)
    bad.write_text('{"run_id": "et_s0"}')  # valid JSON, not a result
    with pytest.raises(ExperimentError, match="not a result file"):
        load_results(paths.results)
    from experiments import run as cli

    with pytest.raises(SystemExit) as e:
        cli.main(["--scale", "huge", "--stage", "train"])
    assert e.value.code == 2
    with pytest.raises(SystemExit):
        cli.main(["--scale", "small", "--stage", "deploy"])
    assert cli.main(["--scale", "small", "--stage", "train", "--only", "nothing*",
                     "--dry-run"]) == 2
    assert cli.main(["--scale", "small", "--stage", "train", "--budget-minutes", "0"]) == 2
    assert cli.main(["--scale", "small", "--stage", "train", "--budget-minutes", "1",
                     "--grace-seconds", "60"]) == 2


def test_mean_std_hand_worked():
    s = mean_std([0.1, 0.2, 0.3])
    assert s.n == 3 and s.mean == pytest.approx(0.2) and s.std == pytest.approx(0.1)
    s = mean_std([2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0])  # sum sq dev 32, ddof 1: 32/7
    assert s.mean == pytest.approx(5.0) and s.std == pytest.approx((32 / 7) ** 0.5)
    assert mean_std([0.25]).std is None and mean_std([0.25]).n == 1
    assert mean_std([]).n == 0 and mean_std([]).mean is None


def test_report_cells_paper_numbers_and_missing_commands(paths):
    plan = _by_id(build_plan("alfred", paths))
    _result(paths, plan["et_s0__valid_seen"], {**_eval_data(0.1), "ends": {
        "max_failures": 6, "stop": 2}})
    _result(paths, plan["et_s1__valid_seen"], {**_eval_data(0.3), "ends": {
        "max_failures": 8}})
    _result(paths, plan["et_s0__valid_seen__goal_only"], _eval_data(0.0))
    _result(paths, plan["lacma_s0__probe"], {"recall": {"valid_unseen": {"5000": {
        "r@1": 0.25, "r@5": 0.5, "effective_mean": 40}}}})
    md = report.section("alfred", paths)
    # E.T. seen SR: 10 and 30 -> 20.0 +- 14.1 over 2 seeds, seed 2 missing and marked
    line = next(x for x in md.splitlines() if x.startswith("| E.T. (ours)"))
    cell = line.split(" | ")[1]
    assert cell.startswith("20.0 ± 14.1 (n=2) [M") and "," not in cell
    mark = cell.split("[")[1].rstrip("]")
    row = next(x for x in md.splitlines() if x.startswith(f"| {mark} |"))
    assert "`et_s2__valid_seen`" in row
    assert ("python -m experiments.run --scale alfred --stage evaluate --only "
            "et_s2__valid_seen") in row and "python -m train.evaluate" in row
    assert "— [M" in md  # cells with no run yet
    # instruction removal: paired by seed, 0 - 10 = -10 (n=1)
    assert "-10.0 (n=1)" in md
    # retrieval: one seed, effective pool shown
    assert "25.0 (n=1)" in md and "| 40 |" in md
    for paper in ("34.7", "36.9", "8.2", "18.0", "46.4", "97.3", "79.7", "48.2", "65.4",
                  "24.7", "5.1", "table:main", "table:ablation", "table:retrieval"):
        assert paper in md
    assert "max_failures 14 (88%), stop 2 (12%) of 16" in md
    # stages: wall-clock summed from the result files
    assert "| evaluate | 3 / 53 | 3.0 min | test box |" in md


def test_report_writes_its_scale_section_only(paths):
    out = paths.results.parent / "RESULTS.md"
    report.write("small", out, Paths(paths.results, paths.runs))
    report.write("alfred", out, Paths(paths.results, paths.runs))
    text = out.read_text()
    assert text.count("<!-- scale:small -->") == 1 and text.count("<!-- scale:alfred -->") == 1
    out.write_text(text.replace("## Scale `alfred`", "## Scale `alfred` EDITED"))
    report.write("small", out, Paths(paths.results, paths.runs))
    assert "EDITED" in out.read_text() and out.read_text().startswith("# Results")


def _fake_eval_run(paths: Paths, rid: str, code: str) -> Run:
    out = paths.runs / "eval" / f"{rid}.json"
    return Run("evaluate", rid, "evaluate", ("-c", code.replace("OUT", str(out))),
               paths.results / "evaluate" / f"{rid}.json",
               {"recipe": "et", "seed": 0, "split": "valid_seen", "language": "first"},
               outputs={"json": str(out)})


def test_execute_skips_finishes_and_stops_within_budget(paths):
    ok = _fake_eval_run(paths, "ok", (
        "import json, pathlib; p = pathlib.Path('OUT'); p.parent.mkdir(parents=True, "
        "exist_ok=True); p.write_text(json.dumps({'config': {'split': 'valid_seen', "
        "'agent': {'agent': 'model'}}, 'summary': {'overall': {'sr': 0.5}}, "
        "'records': [{'end': 'stop'}, {'end': 'max_failures'}]}))"))
    slow = _fake_eval_run(paths, "slow", "import time; time.sleep(60)")
    never = _fake_eval_run(paths, "never", "raise SystemExit(0)")
    logs: list[str] = []
    out = ex.execute([ok, slow, never], paths, budget_s=4.0, grace_s=1.0, min_start_s=0.5,
                     log=logs.append)
    assert out["done"] == ["ok"] and out["stopped"] == ["slow"]
    assert not never.result.exists()  # nothing starts after a stop
    doc = json.loads(ok.result.read_text())
    assert doc["data"]["summary"]["overall"]["sr"] == 0.5
    assert doc["data"]["ends"] == {"stop": 1, "max_failures": 1}
    assert doc["wall_s"] > 0 and doc["calls"] == 1 and doc["machine"]["cpu_cores"]
    assert doc["command"].startswith("python -c")
    assert not slow.result.exists()
    timing = json.loads((paths.runs / "timing" / "slow.json").read_text())
    assert timing["calls"][0]["rc"] != 0
    # again: the finished run is skipped; a failing one leaves an error record, not a result
    fail = _fake_eval_run(paths, "fail", "raise SystemExit(3)")
    silent = _fake_eval_run(paths, "silent", "pass")  # exits 0 without its output
    out = ex.execute([ok, fail, silent], paths, budget_s=30.0, grace_s=1.0, min_start_s=0.5,
                     log=logs.append)
    assert out["skipped"] == ["ok"] and out["failed"] == ["fail", "silent"]
    assert not fail.result.exists() and not silent.result.exists()
    assert "exit code 3" in fail.result.with_suffix(".error.json").read_text()
    assert "silent.json" in silent.result.with_suffix(".error.json").read_text()
    assert "fail" in report.load_errors(paths.results)
    assert sys.executable  # the child ran under this interpreter


def test_the_planner_leaves_the_accelerator_to_the_runs():
    """``experiments.run`` imports jax (through the plan) on the CPU backend, so it holds no
    accelerator memory, while its runs get the platforms the job was started with."""
    import os
    import subprocess

    from experiments import plan

    code = ("import json, sys\n"
            "from experiments import run, execute\n"
            "rc = run.main(['--scale', 'small', '--stage', 'evaluate', '--dry-run'])\n"
            "import jax\n"
            "print(json.dumps([rc, jax.config.jax_platforms, 'jax' in sys.modules,\n"
            "                  execute.child_env().get('JAX_PLATFORMS')]))\n")
    for started_with in (None, "cuda,cpu"):
        env = {k: v for k, v in os.environ.items() if k != "JAX_PLATFORMS"}
        if started_with:
            env["JAX_PLATFORMS"] = started_with
        out = subprocess.run([sys.executable, "-c", code], cwd=plan.ROOT, env=env, text=True,
                             capture_output=True, timeout=300)
        assert out.returncode == 0, out.stderr[-2000:]
        rc, planner, imported, child = json.loads(out.stdout.strip().splitlines()[-1])
        assert (rc, planner, imported, child) == (0, "cpu", True, started_with)
