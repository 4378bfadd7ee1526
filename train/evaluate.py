"""Closed-loop evaluation of an agent on a split: ``python -m train.evaluate``.

    python -m train.evaluate --model runs/imitate/lacma_cpu --split valid_unseen
    python -m train.evaluate --model runs/imitate/lacma_cpu --split valid_unseen \\
        --obstruction-fix --language goal_only          # instruction removal
    python -m train.evaluate --agent expert --split valid_unseen     # sanity check, ~100% SR
    python -m train.evaluate --agent random --split valid_unseen     # floor, ~0% SR
    python -m train.evaluate --agent replay --split valid_unseen     # the stored demos
    python -m train.evaluate ... --resume                            # continue a killed run
    python -m train.evaluate ... --video 8                           # + videos of 8 episodes

Every episode of the split is reset to its stored start state and the agent acts until Stop,
``--max-steps`` (1000, ALFRED) or 10 failed actions; SR, GC, PLW-SR and PLW-GC come per task
type and overall (``lacma_mjx/eval/metrics.py``, ``docs/EVALUATION.md``).

Outputs in ``--out`` (default ``<model>/eval`` for a model, ``runs/eval`` otherwise), named
``<split>_<agent>[_<language>][_ofix][_sample]``:

- ``<name>.partial.jsonl``: the run's config, then one record per finished episode, appended
  as each chunk of ``--batch-size`` envs finishes; ``--resume`` continues from it (the same
  config only) and it is removed once the run completes;
- ``<name>.json``: config, summary (overall + per task type), skipped episodes, per-episode
  records (actions taken included), timing; ``<name>.md``: the table. Both written atomically.
- ``<name>_videos/`` with ``--video N``: the first N episodes replayed and rendered by MuJoCo's
  own renderer (MP4 + GIF each, ``index.html``, ``grid.png``; ``lacma_mjx/eval/video.py``).

Exit codes: 0 done, 2 bad input (unknown split, missing dataset or model export, vocabulary or
image size of the model differing from the dataset's, an output of another config), 130
interrupted by Ctrl-C or SIGTERM (finished chunks are saved: rerun with ``--resume``).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import pathlib
import sys
import time
from collections.abc import Sequence

from lacma_mjx.data.batches import BatchError, check_vocab
from lacma_mjx.data.store import EpisodeStore, StoreError, package_versions
from lacma_mjx.eval import metrics
from lacma_mjx.eval.rollout import (LANGUAGE_MODES, MAX_STEPS, Agent, EvalEnv, EvalError,
                                    ExpertAgent, ModelAgent, RandomAgent, ReplayAgent,
                                    evaluate_episodes)
from lacma_mjx.eval.video import VideoError, render_episode_videos
from lacma_mjx.sim.env import TARGET_RULES
from lacma_mjx.sim.native_render import renderer_unavailable
from lacma_mjx.utils import atomic_write_text, config_diff
from train.checkpoints import CheckpointError, LoadedModel, load_model
from train.runs import sigterm_as_interrupt

FORMAT = "lacma_mjx.eval"
FORMAT_VERSION = 1
AGENTS = ("model", "expert", "replay", "random")


class EvaluateError(RuntimeError):
    """An evaluation that must not run (bad input, another run's output); exit code 2."""


def write_results(json_path: pathlib.Path, md_path: pathlib.Path, doc: dict, md: str) -> dict:
    """Writes a result document (stamped with ``versions`` and ``created``) as JSON and its
    markdown table, each atomically; returns the stamped document."""
    doc = {**doc, "versions": package_versions(),
           "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")}
    atomic_write_text(json_path, json.dumps(doc, indent=1, sort_keys=True) + "\n")
    atomic_write_text(md_path, md)
    return doc


def build_eval_env(store: EpisodeStore, max_steps: int, target_rule: str = "pixels") -> EvalEnv:
    """The env of the store's generation config (tests replace this to share a compile)."""
    return EvalEnv.from_store(store, max_steps=max_steps, target_rule=target_rule)


def open_dataset(path: str | os.PathLike, split: str) -> tuple[EpisodeStore, list[dict]]:
    """The store and the split's episodes, or ``EvaluateError`` naming what is missing."""
    root = pathlib.Path(path)
    if not (root / "manifest.json").is_file():
        raise EvaluateError(f"no dataset at {root} (manifest.json missing); build one with "
                            f"python -m lacma_mjx.data.generate --out {root}")
    store = EpisodeStore.open(root)
    if split not in store.splits():
        raise EvaluateError(f"dataset {root} has no split {split!r}; it has "
                            f"{', '.join(store.splits()) or 'none'}")
    episodes = store.load_split(split)
    if not episodes:
        raise EvaluateError(f"dataset {root} split {split!r} has no episodes")
    return store, episodes


def load_checked_model(path: str | os.PathLike, store: EpisodeStore) -> tuple[LoadedModel, dict]:
    """The exported model at ``path`` (or a run's ``model_finetune/``) and what to record about
    it, checked against the dataset first: its vocabulary fingerprint and its image size (the
    dataset's camera); ``EvaluateError`` naming the mismatch otherwise."""
    loaded = load_model(path)
    try:
        check_vocab(store, loaded.vocab)
    except BatchError as e:
        raise EvaluateError(f"model {path} does not match the dataset's vocabulary: "
                            f"{e}") from None
    camera = store.config.get("camera")
    size = loaded.config.image_size
    if camera is not None and int(camera) != size:
        raise EvaluateError(f"model {path} takes {size}x{size} frames (image_size "
                            f"{size}) but dataset {store.root} renders {camera}x{camera}: "
                            f"use a dataset generated with --camera {size}")
    return loaded, {"model_path": str(pathlib.Path(path).absolute()), "model_info": loaded.info}


def build_agent(args: argparse.Namespace, store: EpisodeStore) -> tuple[Agent, dict]:
    """The agent of ``--agent`` and what to record about it; a model is checked against the
    dataset (vocabulary fingerprint, image size) before anything runs."""
    if args.agent == "expert":
        return ExpertAgent(), {}
    if args.agent == "replay":
        return ReplayAgent(), {}
    if args.agent == "random":
        return RandomAgent(args.seed), {}
    if not args.model:
        raise EvaluateError("--agent model needs --model (an exported model or a run "
                            "directory with model_finetune/)")
    loaded, info = load_checked_model(args.model, store)
    return ModelAgent(loaded, language=args.language, window=args.window,
                      obstruction_fix=args.obstruction_fix, sample=args.sample,
                      temperature=args.temperature, seed=args.seed), info


def output_name(args: argparse.Namespace) -> str:
    """``<split>_<agent>`` plus the options that change a model's behaviour (and the target
    rule when it is ALFRED's)."""
    name = f"{args.split}_{args.agent}"
    if args.agent == "model":
        if args.language != "first":
            name += f"_{args.language}"
        if args.obstruction_fix:
            name += "_ofix"
        if args.sample:
            name += "_sample"
    if args.target_rule != "pixels":
        name += f"_{args.target_rule}"
    return name


def read_partial(path: pathlib.Path) -> tuple[dict, list[dict]]:
    """(config, records) of a partial file; a torn last line (killed mid-write) is dropped."""
    lines = path.read_text(encoding="utf-8").splitlines()
    try:
        head = json.loads(lines[0])
        config = head["config"]
    except (IndexError, ValueError, KeyError, TypeError):
        raise EvaluateError(f"{path}: unreadable header; delete it or pass --overwrite") from None
    records = []
    for i, line in enumerate(lines[1:], 2):
        try:
            records.append(json.loads(line))
        except ValueError:
            if i == len(lines):
                break
            raise EvaluateError(f"{path}: bad JSON at line {i}; delete it or pass "
                                f"--overwrite") from None
    return config, records


def _append(path: pathlib.Path, rows: Sequence[dict]) -> None:
    with open(path, "a", encoding="utf-8") as f:
        f.writelines(json.dumps(r, sort_keys=True) + "\n" for r in rows)
        f.flush()
        os.fsync(f.fileno())


def evaluate(args: argparse.Namespace) -> dict:
    """Runs (or resumes) one evaluation; returns the output document (also written)."""
    store, episodes = open_dataset(args.data, args.split)
    if args.limit:
        episodes = episodes[:args.limit]
    agent, agent_info = build_agent(args, store)
    shards = [s["sha256"] for s in store.shards(args.split)]
    config = {"format": FORMAT, "format_version": FORMAT_VERSION, "split": args.split,
              "dataset_config_hash": store.manifest["config_hash"], "split_shards": shards,
              "max_steps": args.max_steps, "batch_size": args.batch_size,
              "target_rule": args.target_rule,
              "limit": args.limit or None, "agent": agent.config()}
    out_dir = pathlib.Path(args.out) if args.out else (
        pathlib.Path(args.model) / "eval" if args.agent == "model" else pathlib.Path("runs/eval"))
    name = output_name(args)
    final, table, partial = (out_dir / f"{name}.json", out_dir / f"{name}.md",
                             out_dir / f"{name}.partial.jsonl")
    done: list[dict] = []
    if args.overwrite:
        partial.unlink(missing_ok=True)
    elif partial.exists() or final.exists():
        if not args.resume:
            raise EvaluateError(f"{partial if partial.exists() else final} exists: pass "
                                f"--resume to continue it or --overwrite to start again")
        if partial.exists():
            old, done = read_partial(partial)
        else:
            doc = json.loads(final.read_text(encoding="utf-8"))
            old, done = doc.get("config", {}), doc.get("records", [])
        diff = config_diff(old, config, old_name="output has")
        if diff:
            raise EvaluateError(f"{out_dir / name}.*: another evaluation config; differs in "
                                f"{'; '.join(diff)} (use another --out or --overwrite)")
    ids = {ep["episode_id"] for ep in episodes}
    done = [r for r in done if r["episode_id"] in ids]
    done_ids = {r["episode_id"] for r in done}
    out_dir.mkdir(parents=True, exist_ok=True)
    # (re)written whole: a resumed file loses a torn last line before anything is appended
    atomic_write_text(partial, "".join(json.dumps(r, sort_keys=True) + "\n"
                                       for r in [{"config": config}, *done]))

    from tqdm import tqdm

    todo = len(episodes) - len(done_ids)
    ctx = build_eval_env(store, args.max_steps, args.target_rule) if todo else None
    bar = tqdm(total=len(episodes), initial=len(done_ids), desc=f"{args.split} {args.agent}",
               unit="ep", disable=args.no_progress)
    t0 = time.perf_counter()
    state = {"n": 0, "steps": 0, "succ": sum(r["success"] for r in done), "all": len(done),
             "chunks": []}

    def on_chunk(records: list[dict], seconds: float) -> None:
        _append(partial, records)
        state["n"] += len(records)
        state["steps"] += sum(r["steps"] for r in records)
        state["chunks"].append((len(records), seconds))
        state["succ"] += sum(r["success"] for r in records)
        state["all"] += len(records)
        rate = state["n"] / max(time.perf_counter() - t0, 1e-9)
        bar.set_postfix(eps=f"{rate:.2f}/s", SR=f"{100 * state['succ'] / state['all']:.1f}%")

    skipped: dict[str, str] = {}
    try:
        if todo:
            _, skipped = evaluate_episodes(ctx, agent, episodes, batch_size=args.batch_size,
                                           max_steps=args.max_steps, skip_ids=done_ids,
                                           on_chunk=on_chunk, progress=bar)
            bar.update(len(skipped))
    finally:
        bar.close()
    seconds = time.perf_counter() - t0
    later = state["chunks"][1:]
    _, records = read_partial(partial)
    by_id = {r["episode_id"]: r for r in records}
    records = [by_id[ep["episode_id"]] for ep in episodes if ep["episode_id"] in by_id]
    summary = metrics.summarize(records)
    doc = {"config": config, **agent_info, "dataset": str(pathlib.Path(args.data).absolute()),
           "summary": summary, "skipped": skipped,
           "timing": {"seconds_this_run": round(seconds, 3), "episodes_this_run": state["n"],
                      "episodes_per_s": round(state["n"] / seconds, 4) if state["n"] else None,
                      "agent_steps_per_s": round(state["steps"] / seconds, 2)
                      if state["n"] else None,
                      # without the first chunk (which pays the compiles), if there are more
                      "episodes_per_s_warm": round(sum(n for n, _ in later) / sum(
                          t for _, t in later), 4) if later else None},
           "records": records}
    title = f"{args.split}: {name} ({len(records)} episodes"
    title += f", {len(skipped)} skipped)" if skipped else ")"
    md = metrics.markdown_table(summary, title)
    if args.agent == "model":
        md += f"\nmodel: {agent_info['model_path']}\n"
    model = args.agent == "model"
    md += (f"\nmax_steps {args.max_steps}, language {args.language if model else '-'}, "
           f"obstruction fix {bool(args.obstruction_fix) if model else '-'}\n")
    doc = write_results(final, table, doc, md)
    partial.unlink(missing_ok=True)
    doc["_paths"] = {"json": str(final), "md": str(table)}
    doc["_markdown"] = md
    if getattr(args, "video", 0) and records:
        # after the results are saved: a failing render loses no evaluation
        video_dir = out_dir / f"{name}_videos"
        render_episode_videos(
            ctx if ctx is not None else build_eval_env(store, args.max_steps,
                                                       args.target_rule),
            {ep["episode_id"]: ep for ep in episodes}, records[:args.video], video_dir,
            fps=args.video_fps, size=args.video_size, ma_set=config["agent"].get("ma_set"),
            batch_size=args.batch_size, title=f"{args.split}: {name}")
        doc["_paths"]["videos"] = str(video_dir / "index.html")
    return doc


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m train.evaluate",
                                description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--model", help="exported model directory, or a run directory (its "
                   "model_finetune/)")
    p.add_argument("--data", default="data/episodes", help="episode store")
    p.add_argument("--split", default="valid_unseen")
    p.add_argument("--agent", choices=AGENTS, default="model")
    p.add_argument("--batch-size", type=int, default=8, help="envs stepped together")
    p.add_argument("--max-steps", type=int, default=MAX_STEPS)
    p.add_argument("--window", type=int, help="frames of history the model sees (default "
                   "--max-steps; smaller is faster per step)")
    p.add_argument("--obstruction-fix", action="store_true",
                   help="E.T.: after a failed MoveAhead, replace a predicted MoveAhead by the "
                   "rotation of higher logit")
    p.add_argument("--target-rule", choices=TARGET_RULES, default="pixels",
                   help="which instance of the predicted class an interaction acts on: the "
                   "one with most pixels (as the demonstrations) or ALFRED's rule (nearest to "
                   "the last interaction's entity when the class is the same)")
    p.add_argument("--language", choices=LANGUAGE_MODES, default="first",
                   help="annotation 0, the held-out-template one, or the goal only")
    p.add_argument("--sample", action="store_true", help="sample actions instead of argmax")
    p.add_argument("--temperature", type=float, default=1.0)
    p.add_argument("--seed", type=int, default=0, help="random agent / sampling seed")
    p.add_argument("--limit", type=int, default=0, help="only the first N episodes")
    p.add_argument("--out", help="output directory (default <model>/eval or runs/eval)")
    p.add_argument("--resume", action="store_true", help="continue an unfinished evaluation")
    p.add_argument("--overwrite", action="store_true", help="discard an earlier output")
    p.add_argument("--no-progress", action="store_true")
    p.add_argument("--video", type=int, default=0, metavar="N",
                   help="after the evaluation, render its first N episodes (MP4 + GIF, "
                   "index.html, grid.png) into <out>/<name>_videos/")
    p.add_argument("--video-fps", type=float, default=4.0, help="video frames (steps) per s")
    p.add_argument("--video-size", type=int, default=240,
                   help="pixels per side of the top-down and egocentric panels")
    return p


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)
    for flag, value, low in (("--batch-size", args.batch_size, 1),
                             ("--max-steps", args.max_steps, 1), ("--limit", args.limit, 0),
                             ("--video", args.video, 0), ("--video-size", args.video_size, 16)):
        if value < low:
            p.error(f"{flag} must be >= {low}, got {value}")
    if args.window is not None and args.window < 1:
        p.error(f"--window must be >= 1, got {args.window}")
    if not args.temperature > 0:
        p.error(f"--temperature must be > 0, got {args.temperature}")
    if not args.video_fps > 0:
        p.error(f"--video-fps must be > 0, got {args.video_fps}")
    if args.video and (why := renderer_unavailable()):
        p.error(f"--video: {why}")
    try:
        with sigterm_as_interrupt():
            doc = evaluate(args)
    except (EvaluateError, EvalError, StoreError, CheckpointError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except VideoError as e:
        print(f"error: videos: {e} (the evaluation results are written; rerun with --resume "
              f"to render again)", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted: finished chunks are saved; rerun the same command with --resume",
              file=sys.stderr)
        return 130
    print(doc["_markdown"])
    print(f"results: {doc['_paths']['json']}, {doc['_paths']['md']}")
    if "videos" in doc["_paths"]:
        print(f"videos: {doc['_paths']['videos']}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
