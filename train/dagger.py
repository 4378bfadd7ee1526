"""DAgger with the batched in-env expert: ``python -m train.dagger``.

Continues from ``python -m train.imitate`` (or an exported model) with rounds of:

1. roll the current policy out on train tasks in the batched simulator, executing the
   expert's action with probability beta_k = ``beta`` x ``beta_decay``^k and the learner's
   otherwise (``lacma_mjx.rl.dagger``);
2. label every visited state with the expert's action and target class, planned from that
   state (states it cannot recover from are cut and counted per reason);
3. store the round's episodes as split ``dagger_<k>`` of the run's own episode store
   (``<run>/store``: the demonstrations' generation config, so they replay as those do);
4. fine-tune on the demonstrations + every round so far (action + object + contrastive loss
   of the model's recipe, the stored labels as targets);
5. evaluate closed-loop on valid_seen and valid_unseen (SR / GC / PLW).

    python -m train.dagger --init runs/imitate/lacma_cpu            # cpu preset, minutes
    python -m train.dagger --init ... --set beta=1 --set beta_decay=0.5   # beta_0 = 1
    python -m train.dagger --preset gpu --data data/alfred --init runs/imitate/lacma_gpu
    python -m train.dagger --init runs/imitate/lacma_cpu --resume   # continue exactly

A run directory (``--out``/``--name``, default ``runs/dagger/<preset>``) holds
``config.json``, ``checkpoints/`` (orbax: train state and where in which round),
``store/`` (the aggregated episodes and their frame caches), ``model_dagger/`` (the model
after the last finished round: ``train.evaluate --model`` takes it), ``tb/``,
``metrics.jsonl``, ``eval/`` and ``results.json`` / ``results.md`` (per round: beta, what was
collected, SR / GC / PLW on each validation split, the initial model's first).

Exit codes: 0 done, 2 bad input (config, data, init model), 3 the loss became NaN/inf, 130
interrupted (a checkpoint was saved; ``--resume`` continues).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import pathlib
import sys
import time
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.utils import atomic_write_text, enable_compile_cache
from train.configs import ConfigError, parse_like
from train.runs import (Diverged, Interrupted, InterruptFlag, RunError, RunLogger,
                        check_run_dir, init_fields, parse_sets, run_job, run_paths,
                        trainer_parser)

DEFAULT_OUT = "runs/dagger"
SPLIT = "dagger_{:03d}"


@dataclasses.dataclass(frozen=True)
class DaggerConfig:
    """Everything a DAgger run depends on (saved as ``config.json``; ``--set key=value``
    keys are its fields and ``env.<field>`` of ``TaskEnvConfig``). ``plan_chunk``: envs the
    expert plans together (0: its default, an eighth of the batch); ``sample``: the learner
    samples its action (else argmax); ``hash_frames``: frame digests for the replay check."""

    preset: str = "cpu"
    init: str = ""
    data: str = "data/episodes"
    rounds: int = 3
    episodes_per_round: int = 24
    beta: float = 0.5
    beta_decay: float = 0.5
    sample: bool = True
    unroll: int = 8
    hash_frames: bool = True
    plan_chunk: int = 0
    env: dict = dataclasses.field(default_factory=dict)
    epochs: int = 2
    batch_size: int = 8
    lr: float = 3e-4
    warmup_steps: int = 10
    log_every: int = 10
    annotations: str = "train"
    eval_splits: tuple[str, ...] = ("valid_seen", "valid_unseen")
    eval_max_steps: int = 100
    eval_batch: int = 8
    eval_limit: int = 0
    seed: int = 0

    def __post_init__(self):
        if min(self.rounds, self.episodes_per_round, self.unroll, self.epochs,
               self.batch_size, self.log_every, self.eval_batch, self.eval_max_steps) < 1:
            raise ConfigError("rounds, episodes_per_round, unroll, epochs, batch_size, "
                              "log_every, eval_batch and eval_max_steps must be >= 1")
        if not 0.0 <= self.beta <= 1.0 or not 0.0 <= self.beta_decay <= 1.0:
            raise ConfigError(f"beta ({self.beta}) and beta_decay ({self.beta_decay}) must be "
                              "in [0, 1]")
        if self.lr <= 0 or min(self.warmup_steps, self.eval_limit, self.plan_chunk) < 0:
            raise ConfigError("lr must be > 0, warmup_steps, eval_limit and plan_chunk >= 0")
        if self.annotations not in ("train", "first"):
            raise ConfigError(f"annotations must be train or first, got {self.annotations!r}")
        try:
            self.env_config()
        except (TypeError, ValueError) as e:
            raise ConfigError(str(e)) from e

    def env_config(self) -> Any:
        from lacma_mjx.rl.env import TaskEnvConfig

        return TaskEnvConfig(**self.env)

    def betas(self) -> list[float]:
        from lacma_mjx.rl.dagger import beta_schedule

        return beta_schedule(self.beta, self.beta_decay, self.rounds)

    def to_json(self) -> dict:
        return json.loads(json.dumps(dataclasses.asdict(self)))


# cpu: 3 rounds of 16 learner episodes in 8 envs and 2 short fine-tuning epochs each, minutes
# on 2 cores; gpu: rounds of 10,000 learner episodes in 1024 envs, the paper-size model (frame
# digests off: 64 MB of frames a step would cross to the host).
PRESETS: dict[str, dict[str, Any]] = {
    "cpu": dict(rounds=3, episodes_per_round=16, epochs=2, batch_size=8, lr=3e-4,
                warmup_steps=10, eval_max_steps=100, eval_batch=8, unroll=8,
                env=dict(num_envs=8, max_steps=64, window=16, reset_slots=8)),
    "gpu": dict(data="data/alfred", rounds=5, episodes_per_round=10000, epochs=2,
                batch_size=32, lr=5e-5, warmup_steps=200, log_every=50,
                eval_max_steps=1000, eval_batch=256, unroll=32, hash_frames=False,
                env=dict(num_envs=1024, max_steps=300, window=32, reset_slots=128)),
}


def make_config(preset: str = "cpu", overrides: dict[str, str] | None = None,
                **fields: Any) -> DaggerConfig:
    """A config from a preset, typed ``fields`` and ``--set`` string overrides."""
    from lacma_mjx.rl.env import TaskEnvConfig

    if preset not in PRESETS:
        raise ConfigError(f"unknown preset {preset!r}; choose from {sorted(PRESETS)}")
    p = PRESETS[preset]
    flat = {k: v for k, v in p.items() if k != "env"}
    env = dict(p["env"])
    flat.update(fields)
    defaults = {f.name: f.default for f in dataclasses.fields(DaggerConfig)
                if f.default is not dataclasses.MISSING}
    env_fields = {f.name for f in dataclasses.fields(TaskEnvConfig)} - {"reward"}
    for key, text in (overrides or {}).items():
        head, _, name = key.partition(".")
        if head == "env" and name:
            if name not in env_fields:
                raise ConfigError(f"unknown key {key!r} (in --set {key}={text}); env. keys "
                                  f"are {sorted(env_fields)}")
            env[name] = parse_like(env.get(name, getattr(TaskEnvConfig(), name)), text, key)
        elif key in defaults and key not in ("preset", "env"):
            flat[key] = parse_like(flat.get(key, defaults[key]), text, key)
        else:
            raise ConfigError(f"unknown config key {key!r} (in --set {key}={text}); keys are "
                              f"{sorted(set(defaults) - {'preset', 'env'})} and env.<field>")
    return DaggerConfig(preset=preset, env=env, **flat)


# ----------------------------------------------------------------------------- pieces


@dataclasses.dataclass
class Parts:
    """What a run builds once: the source store, the model, the env, the collector, the
    evaluation env (tests hand in prebuilt ones to share compiles)."""

    store: Any
    vocab: Any
    loaded: Any
    replayer: Any
    collector: Any
    eval_ctx: Any = None


def build_parts(cfg: DaggerConfig, *, collector: Any = None, replayer: Any = None,
                eval_ctx: Any = None) -> Parts:
    """Opens the data and the initial model (checked against each other) and builds the
    collector over the train split's tasks (``collector``: a prebuilt one to use)."""
    from lacma_mjx.data.frames import Replayer
    from lacma_mjx.data.store import EpisodeStore
    from lacma_mjx.rl.dagger import DaggerCollector, DaggerError
    from lacma_mjx.rl.env import TaskEnv
    from lacma_mjx.rl.policy import ActorCritic
    from lacma_mjx.rl.tasks import TaskPoolError, build_pool
    from train.evaluate import EvaluateError, load_checked_model
    from train.finetune_ppo import check_model_shapes

    root = pathlib.Path(cfg.data)
    if not (root / "manifest.json").exists():
        raise RunError(f"no dataset at {root} (manifest.json missing); python -m train.imitate "
                       "generates the small one, python -m lacma_mjx.data.generate others")
    if not cfg.init:
        raise RunError("--init is required: an exported model or a train.imitate run "
                       "directory (python -m train.imitate writes runs/imitate/lacma_cpu)")
    store = EpisodeStore.open(root)
    if "train" not in store.splits() or store.num_episodes("train") == 0:
        raise RunError(f"dataset {root} has no train episodes: no tasks to collect on")
    try:
        loaded, _ = load_checked_model(cfg.init, store)
    except EvaluateError as e:
        raise RunError(str(e)) from None
    check_model_shapes(loaded, cfg.init)
    if replayer is None:
        replayer = Replayer(store.config, store_root=store.root)
    if collector is None:
        episodes = store.load_split("train")
        try:
            pool = build_pool(episodes, replayer.env.scenes, loaded.vocab,
                              annotations=cfg.annotations)
        except TaskPoolError as e:
            raise RunError(f"dataset {root}: {e}") from None
        env = TaskEnv(replayer.env, pool, cfg.env_config())
        try:
            collector = DaggerCollector(env, ActorCritic(loaded.config), episodes,
                                        sample=cfg.sample, unroll=cfg.unroll,
                                        hash_frames=cfg.hash_frames,
                                        plan_chunk=cfg.plan_chunk or None)
        except DaggerError as e:
            raise RunError(f"dataset {root}: {e}") from None
    return Parts(store, loaded.vocab, loaded, replayer, collector, eval_ctx)


def round_order(seed: int, round_index: int, size: int) -> np.ndarray:
    """The pool order of a round's task draws (a seeded permutation of the pool rows)."""
    return np.random.default_rng([seed, round_index, 17]).permutation(size).astype(np.int32)


def collect_round(cfg: DaggerConfig, parts: Parts, run_store: Any, r: int, params: Any,
                  progress: bool, interrupt: Any) -> dict:
    """Rolls out, labels and stores round ``r``; returns its summary. An interrupt stops it
    before anything is stored (a resume collects the round again: the same episodes)."""
    from tqdm import tqdm

    from lacma_mjx.rl.dagger import episode_record, round_summary

    col = parts.collector
    beta = cfg.betas()[r]
    split = SPLIT.format(r)
    bar = tqdm(total=cfg.episodes_per_round, desc=f"round {r + 1} collect (beta {beta:.3g})",
               unit="episode", disable=not progress)
    last = [0]

    def advance(n: int) -> None:
        bar.update(n - last[0])
        last[0] = n

    ac_params = {"model": params, "value": col.ac.init_value(jax.random.PRNGKey(0))}
    t0 = time.time()
    raws, counts = col.collect(ac_params, round_order(cfg.seed, r, col.env.pool.size),
                               cfg.episodes_per_round, beta,
                               jax.random.fold_in(jax.random.PRNGKey(cfg.seed), 1000 + r),
                               on_unroll=advance, should_stop=lambda: interrupt.set)
    bar.close()
    if interrupt.set:
        raise Interrupted(f"interrupted while collecting round {r + 1} (nothing of it stored)")
    t1 = time.time()
    pool = col.env.pool
    records = [episode_record(raw, col.episodes[int(pool.task_index[raw["row"]])], split, r,
                              beta) for raw in raws]
    kept = [ep for ep in records if ep is not None]
    if not kept:
        raise RunError(f"round {r + 1}: no episode has a labelled state")
    run_store.write_shard(split, 0, kept)
    t2 = time.time()
    summary = round_summary(raws, records, counts, beta)
    summary.update(split=split, rollout_s=round(t1 - t0, 2), store_s=round(t2 - t1, 2))
    return summary


def round_datasets(cfg: DaggerConfig, parts: Parts, run_store: Any, r: int,
                   demos: Any) -> list[Any]:
    """The datasets round ``r`` fine-tunes on: the demonstrations and rounds 0..r, each
    round's frames rendered once by replaying its executed actions."""
    from lacma_mjx.data.batches import ImitationDataset
    from lacma_mjx.data.frames import ensure_frames
    from lacma_mjx.rl.dagger import training_view

    out = [demos]
    for k in range(r + 1):
        split = SPLIT.format(k)
        frames = ensure_frames(run_store, split, progress=False, replayer=parts.replayer,
                               batch_size=cfg.env_config().num_envs)
        views = [training_view(ep) for ep in run_store.load_split(split)]
        out.append(ImitationDataset.from_episodes(views, frames, parts.vocab,
                                                  ma_set=parts.loaded.ma_set,
                                                  annotations=cfg.annotations, name=split))
    return out


def epoch_schedule(seed: int, r: int, epoch: int, counts: list[int]) -> np.ndarray:
    """Which dataset each batch of an epoch comes from: every dataset's batches once, in a
    seeded order (a pure function of (seed, round, epoch))."""
    labels = np.concatenate([np.full(n, d, np.int32) for d, n in enumerate(counts)])
    return np.random.default_rng([seed, r, epoch, 29]).permutation(labels)


def fine_tune_weights(loaded: Any) -> Any:
    """The loss weights of the model's own recipe's fine-tuning stage (action + object +
    contrastive where it has the head, L_MA where its recipe keeps it)."""
    from train.configs import RECIPES, recipe_stages

    recipe = loaded.info.get("recipe", "lacma")
    if recipe not in RECIPES:
        raise RunError(f"init model's recipe {recipe!r} is unknown ({sorted(RECIPES)})")
    return recipe_stages(recipe, 1, 1)[-1].weights


# ----------------------------------------------------------------------------- the run


def dagger(cfg: DaggerConfig, run_dir: str | pathlib.Path, *, resume: bool = False,
           progress: bool = True, stop_after_steps: int | None = None,
           evaluate: bool = True, parts: Parts | None = None) -> dict:
    """Runs (or resumes) DAgger in ``run_dir``; returns the results dict.

    ``stop_after_steps`` behaves like an interrupt after that many optimizer steps of this
    call (checkpoint, then ``Interrupted``); ``evaluate=False`` skips the closed-loop
    evaluations; ``parts``: prebuilt pieces (``build_parts``).
    """
    from lacma_mjx.data.batches import ImitationDataset, bucket
    from lacma_mjx.data.frames import ensure_frames
    from lacma_mjx.data.store import EpisodeStore
    from lacma_mjx.model.transformer import LacmaModel
    from train.checkpoints import RunCheckpoints, export_model
    from train.configs import StageConfig
    from train.configs import make_config as make_train_config
    from train.imitate import build_train_step, make_optimizer, stage_key

    run_dir = pathlib.Path(run_dir)
    resuming = check_run_dir(run_dir, cfg.to_json(), resume)
    parts = parts or build_parts(cfg)
    loaded = parts.loaded
    run_dir.mkdir(parents=True, exist_ok=True)
    if not resuming:
        atomic_write_text(run_dir / "config.json", json.dumps(cfg.to_json(), indent=1))
    run_store = EpisodeStore.create(run_dir / "store", parts.store.config,
                                    vocab_fingerprint=parts.vocab.fingerprint)
    results: dict[str, Any] = {"run_dir": str(run_dir), "preset": cfg.preset,
                               "init": str(cfg.init), "betas": cfg.betas(), "rounds": {}}
    if resuming and (run_dir / "results.json").exists():
        results = json.loads((run_dir / "results.json").read_text())

    def save_results() -> None:
        atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))

    demo_frames = ensure_frames(parts.store, "train", progress=progress,
                                replayer=parts.replayer)
    demos = ImitationDataset(parts.store, "train", parts.vocab, frames=demo_frames,
                             ma_set=loaded.ma_set, annotations=cfg.annotations)
    t_len = max(demos.max_sizes["T"], bucket(cfg.env_config().max_steps, 16))
    model = LacmaModel(loaded.config)
    weights = fine_tune_weights(loaded)
    tcfg = make_train_config(cfg.preset, loaded.info.get("recipe", "lacma"),
                             lr=cfg.lr, warmup_steps=cfg.warmup_steps,
                             batch_size=cfg.batch_size, decay_factor=1.0, seed=cfg.seed)
    # one optimizer over the whole run (AdamW, warm-up, no decay): rounds continue training
    tx = make_optimizer(tcfg, StageConfig("dagger", cfg.rounds * cfg.epochs, weights), 1)
    train_step = build_train_step(model, tx, weights)
    key = stage_key(cfg.seed, 0)
    state = {"params": loaded.params, "opt_state": tx.init(loaded.params),
             "step": jnp.zeros((), jnp.int32)}
    ckpts = RunCheckpoints(run_dir)
    pos = {"round": 0, "epoch": 0, "batch": 0}
    if resuming and ckpts.latest_step() is not None:
        state, meta = ckpts.restore(ckpts.latest_step(), state)
        pos = meta["position"]
        print(f"resumed {run_dir} at round {pos['round'] + 1}, epoch {pos['epoch'] + 1}, "
              f"batch {pos['batch']}")
    logger = RunLogger(run_dir)
    ctx_holder = {"ctx": parts.eval_ctx} if parts.eval_ctx is not None else {}
    calls = 0
    try:
        with InterruptFlag() as interrupt:
            if evaluate:
                _evaluate(cfg, parts, state["params"], "init", run_dir, results, ctx_holder,
                          progress)
                save_results()
            for r in range(cfg.rounds):
                entry = results["rounds"].setdefault(str(r), {"beta": cfg.betas()[r]})
                trained = r < pos["round"] or (r == pos["round"] and pos["epoch"] >= cfg.epochs)
                if trained and (not evaluate or "eval" in entry):
                    continue
                split = SPLIT.format(r)
                if split not in run_store.splits():
                    entry["collect"] = collect_round(cfg, parts, run_store, r, state["params"],
                                                     progress, interrupt)
                    save_results()
                    logger.log("collect", r + 1, _scalars(entry["collect"]))
                if not trained:
                    state, calls = _train_round(cfg, parts, run_store, r, demos, t_len, state,
                                                pos, train_step, key, ckpts, logger, progress,
                                                interrupt, stop_after_steps, calls)
                    pos = {"round": r, "epoch": cfg.epochs, "batch": 0}
                    entry["train"] = {"optimizer_steps": int(state["step"])}
                    export_model(run_dir / "model_dagger", jax.device_get(state["params"]),
                                 loaded.config, parts.vocab, loaded.ma_set,
                                 {**loaded.info, "stage": "dagger", "round": r + 1,
                                  "init": str(cfg.init)})
                    save_results()
                if evaluate:
                    _evaluate(cfg, parts, state["params"], f"round_{r + 1}", run_dir, results,
                              ctx_holder, progress)
                    entry["eval"] = {s: v[f"round_{r + 1}"] for s, v in results["eval"].items()
                                     if f"round_{r + 1}" in v}
                    logger.log("eval", r + 1, {f"{s}/{m}": v[m] for s, v in
                                               entry["eval"].items() for m in ("sr", "gc")})
                    save_results()
    except KeyboardInterrupt:
        raise Interrupted("interrupted twice; the last checkpoint is kept") from None
    finally:
        logger.close()
        ckpts.close()
    results["done"] = True
    save_results()
    atomic_write_text(run_dir / "results.md", results_table(results))
    return results


def _scalars(summary: dict) -> dict[str, float]:
    out = {k: float(v) for k, v in summary.items()
           if isinstance(v, (int, float)) and not isinstance(v, bool)}
    out.update({f"unlabelled/{k}": float(v) for k, v in summary.get("unlabelled", {}).items()})
    return out


def _train_round(cfg, parts, run_store, r, demos, t_len, state, pos, train_step, key, ckpts,
                 logger, progress, interrupt, stop_after_steps, calls):
    """Fine-tunes round ``r`` (from ``pos`` when resuming inside it): epochs over the
    demonstrations + rounds 0..r, checkpoints at every epoch end and on interrupt."""
    from tqdm import tqdm

    datasets = round_datasets(cfg, parts, run_store, r, demos)
    sizes = {"T": t_len, **{k: max(ds.max_sizes[k] for ds in datasets) for k in ("L", "S")}}
    counts = [ds.num_batches(cfg.batch_size) for ds in datasets]
    first_epoch = pos["epoch"] if pos["round"] == r else 0
    for epoch in range(first_epoch, cfg.epochs):
        start = pos["batch"] if (pos["round"] == r and epoch == pos["epoch"]) else 0
        schedule = epoch_schedule(cfg.seed, r, epoch, counts)
        skip = [int(np.sum(schedule[:start] == d)) for d in range(len(datasets))]
        iters = [ds.fixed_batches(cfg.batch_size, sizes, seed=cfg.seed * 1009 + 31 * r + d,
                                  epoch=epoch, start=skip[d]) for d, ds in enumerate(datasets)]
        bar = tqdm(total=len(schedule), initial=start, unit="batch", disable=not progress,
                   desc=f"round {r + 1} train {epoch + 1}/{cfg.epochs}")
        for bi in range(start, len(schedule)):
            batch = {k: jnp.asarray(v) for k, v in next(iters[schedule[bi]]).items()}
            state, metrics = train_step(state, batch, key)
            calls += 1
            step = int(state["step"])
            if step % cfg.log_every == 0 or bi == len(schedule) - 1:
                m = jax.device_get(metrics)
                if not np.isfinite(m["loss"]):
                    raise Diverged(f"loss is {m['loss']} in round {r + 1}, epoch {epoch + 1}; "
                                   f"the last checkpoint in {ckpts.dir} is kept (lower --set "
                                   "lr=?)")
                logger.log("train", step, m, round=r + 1)
                bar.set_postfix(loss=f"{float(m['loss']):.3f}")
            bar.update(1)
            cut = interrupt.set or (stop_after_steps is not None and calls >= stop_after_steps)
            if cut and bi + 1 < len(schedule):
                ckpts.save(int(state["step"]), state,
                           {"position": {"round": r, "epoch": epoch, "batch": bi + 1}})
                bar.close()
                raise Interrupted(f"stopped in round {r + 1}, epoch {epoch + 1}, batch {bi + 1}")
        bar.close()
        ckpts.save(int(state["step"]), state,
                   {"position": {"round": r, "epoch": epoch + 1, "batch": 0}})
        if interrupt.set and epoch + 1 < cfg.epochs:
            raise Interrupted(f"stopped in round {r + 1} after epoch {epoch + 1}")
    return state, calls


def _evaluate(cfg: DaggerConfig, parts: Parts, params: Any, name: str, run_dir: pathlib.Path,
              results: dict, ctx_holder: dict, progress: bool) -> None:
    """Closed-loop SR / GC / PLW of ``params`` on every validation split into
    ``results["eval"][split][name]`` and ``eval/<split>_<name>.json`` (skipped where already
    there: a resumed run)."""
    from lacma_mjx.eval.rollout import EvalEnv, EvalError
    from train.finetune_ppo import evaluate_model

    store = parts.store
    for split in cfg.eval_splits:
        if split not in store.splits() or store.num_episodes(split) == 0:
            continue
        if name in results.setdefault("eval", {}).get(split, {}):
            continue
        episodes = store.load_split(split)
        if cfg.eval_limit:
            episodes = episodes[:cfg.eval_limit]
        if "ctx" not in ctx_holder:
            rep = parts.replayer
            ctx_holder["ctx"] = EvalEnv(rep.env, rep._reset, rep._step)
        t0 = time.time()
        try:
            summary, records = evaluate_model(ctx_holder["ctx"], jax.device_get(params),
                                              parts.loaded, episodes, cfg)
        except EvalError as e:
            raise RunError(f"evaluation on {split}: {e}") from None
        doc = {"split": split, "model": name, "max_steps": cfg.eval_max_steps,
               "window": cfg.env_config().window, "summary": summary, "records": records,
               "seconds": round(time.time() - t0, 2)}
        atomic_write_text(run_dir / "eval" / f"{split}_{name}.json", json.dumps(doc, indent=1))
        results["eval"].setdefault(split, {})[name] = summary["overall"]
        if progress:
            o = summary["overall"]
            print(f"[{name}] {split}: SR {100 * o['sr']:.1f}%  GC {100 * o['gc']:.1f}%  "
                  f"({o['episodes']} episodes, {time.time() - t0:.0f} s)")


# ----------------------------------------------------------------------------- outputs


def results_table(results: dict) -> str:
    """Markdown: per round what was collected, and SR / GC / PLW per split and model."""
    lines = [f"# DAgger run `{results['run_dir']}` ({results['preset']} preset)", "",
             f"initial model: `{results['init']}`", "",
             "| round | beta | episodes | labelled steps | learner steps | learner = expert "
             "| unlabelled | SR of the mixed rollouts |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r, entry in sorted(results.get("rounds", {}).items(), key=lambda x: int(x[0])):
        c = entry.get("collect")
        if not c:
            continue
        agree = c["learner_agreement"]
        lines.append(f"| {int(r) + 1} | {c['beta']:.3g} | {c['stored']} | "
                     f"{c['labelled_steps']} | {c['learner_acted']} | "
                     f"{'-' if agree is None else f'{100 * agree:.1f}%'} | "
                     f"{sum(c['unlabelled'].values())} | {100 * c['success']:.1f}% |")
    reasons = {}
    for entry in results.get("rounds", {}).values():
        for k, v in entry.get("collect", {}).get("unlabelled", {}).items():
            reasons[k] = reasons.get(k, 0) + v
    if any(reasons.values()):
        lines += ["", "unlabelled (cut) episodes by reason: " + ", ".join(
            f"{k}: {v}" for k, v in reasons.items() if v)]
    ev = results.get("eval", {})
    if ev:
        lines += ["", "| split | model | episodes | SR | GC | PLW-SR | PLW-GC |",
                  "|---|---|---:|---:|---:|---:|---:|"]
        for split, by in ev.items():
            for name, o in by.items():
                lines.append(f"| {split} | {name} | {o['episodes']} | " + " | ".join(
                    f"{100 * o[m]:.1f}" for m in ("sr", "gc", "plw_sr", "plw_gc")) + " |")
    return "\n".join(lines) + "\n"


# ----------------------------------------------------------------------------- CLI


def build_parser() -> argparse.ArgumentParser:
    p = trainer_parser("python -m train.dagger", __doc__, DEFAULT_OUT, "<preset>",
                       "rounds=4, beta=1, episodes_per_round=48, env.num_envs=16")
    p.add_argument("--preset", choices=sorted(PRESETS), default="cpu",
                   help="sizes and schedule: cpu (small, minutes) or gpu (1024 envs)")
    p.add_argument("--init", help="exported model or train.imitate run directory to start "
                   "from (required)")
    return p


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)
    try:
        fields = init_fields(args)
        cfg = make_config(args.preset, parse_sets(args.set, p), **fields)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    run_dir = pathlib.Path(args.out) / (args.name or cfg.preset)
    enable_compile_cache(args.compile_cache)
    code, results = run_job(lambda: dagger(cfg, run_dir, resume=args.resume,
                                           progress=not args.no_progress),
                            "train.dagger", run_dir, argv, args.resume)
    if code:
        return code
    print(results_table(results))
    print(run_paths(run_dir, "model_dagger")
          + f"\n  store       {run_dir / 'store'} (splits dagger_000 ...)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
