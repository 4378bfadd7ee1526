"""On-policy fine-tuning of an imitation-trained model: ``python -m train.finetune_ppo``.

Continues from ``python -m train.imitate`` with one command: the exported model (or the run
directory, whose ``model_finetune/`` is taken) acts in the batched simulator on the train
split's tasks, ALFRED's dense reward scores every step, and PPO updates the transformer with
LACMA's contrastive loss as an auxiliary term (``lacma_mjx/rl/``, ``docs/RL.md``). The same
closed-loop evaluation as ``train.evaluate`` scores the model before and after.

    python -m train.finetune_ppo --init runs/imitate/lacma_cpu          # cpu preset, ~15 min
    python -m train.finetune_ppo --init runs/imitate/et_cpu --recipe ppo # E.T.: no L_CL head
    python -m train.finetune_ppo --preset gpu --data data/alfred --init runs/imitate/lacma_gpu
    python -m train.finetune_ppo --init ... --set updates=200 --set ppo.lr=3e-5
    python -m train.finetune_ppo --init ... --resume                    # continue exactly

Recipes: ``ppo`` (PPO alone), ``ppo_cl`` (default: + the contrastive loss), ``ppo_bc`` and
``ppo_cl_bc`` (the same + a KL pull toward the initial policy with a decaying weight).

A run directory (``--out``/``--name``, default ``runs/ppo/<recipe>_<preset>``) holds
``config.json``, ``checkpoints/`` (orbax: train state, env state, every ``checkpoint_every``
updates and on interrupt), ``model_ppo/`` (the exported model: ``train.evaluate --model``
takes it), ``tb/`` (TensorBoard), ``metrics.jsonl``, ``eval/`` (the before / after records)
and ``results.json`` / ``results.md`` (SR / GC / PLW before and after on each validation
split, and the training curve ``curve.png``).

Exit codes: 0 done, 2 bad input (config, data, init model), 3 the loss became NaN/inf, 130
interrupted (a checkpoint was saved; ``--resume`` continues).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import pathlib
import sys
import time
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from lacma_mjx.parallel import (check_divisible, data_mesh, initialize_distributed,
                                replicate, shard_leading)
from lacma_mjx.utils import atomic_write_text, enable_compile_cache
from train.configs import ConfigError, parse_like
from train.runs import (Diverged, Interrupted, InterruptFlag, RunError, RunLogger,
                        check_run_dir, init_fields, parse_sets, run_job, run_paths,
                        trainer_parser)

DEFAULT_OUT = "runs/ppo"
EVAL_NAMES = ("before", "after")


@dataclasses.dataclass(frozen=True)
class FinetuneConfig:
    """Everything a PPO run depends on (saved as ``config.json``; ``--set key=value`` keys are
    its fields, ``ppo.<field>`` of ``PPOConfig`` and ``env.<field>`` of ``TaskEnvConfig``)."""

    preset: str = "cpu"
    recipe: str = "ppo_cl"
    init: str = ""
    data: str = "data/episodes"
    updates: int = 40
    env: dict = dataclasses.field(default_factory=dict)
    ppo: dict = dataclasses.field(default_factory=dict)
    annotations: str = "train"
    eval_splits: tuple[str, ...] = ("valid_seen", "valid_unseen")
    eval_max_steps: int = 1000
    eval_batch: int = 8
    eval_limit: int = 0
    checkpoint_every: int = 10
    seed: int = 0

    def __post_init__(self):
        if self.updates < 0 or self.checkpoint_every < 1 or self.eval_batch < 1 \
                or self.eval_max_steps < 1 or self.eval_limit < 0:
            raise ConfigError("updates, eval_limit must be >= 0 and checkpoint_every, "
                              "eval_batch, eval_max_steps >= 1")
        if self.annotations not in ("train", "first"):
            raise ConfigError(f"annotations must be train or first, got {self.annotations!r}")
        try:
            self.env_config()
            self.ppo_config()
        except (TypeError, ValueError) as e:
            raise ConfigError(str(e)) from e

    def env_config(self) -> Any:
        from lacma_mjx.rl.env import TaskEnvConfig

        return TaskEnvConfig(**self.env)

    def ppo_config(self) -> Any:
        from lacma_mjx.rl.ppo import PPOConfig

        return PPOConfig(**self.ppo)

    def to_json(self) -> dict:
        return json.loads(json.dumps(dataclasses.asdict(self)))


# Sizes and schedule per machine. cpu: 16 envs x 16 steps an update (256 env steps), about
# 15 minutes on 2 cores with the before / after evaluations; gpu: 1024 envs, the paper-size
# model, PIRLNav-style critic warm-up and a small trunk learning rate.
PRESETS: dict[str, dict[str, Any]] = {
    "cpu": dict(updates=30, eval_max_steps=100, eval_batch=8, checkpoint_every=10,
                env=dict(num_envs=16, max_steps=100, window=16),
                ppo=dict(unroll_length=16, epochs=2, minibatches=2, lr=1e-4, value_lr=1e-3,
                         critic_warmup=3, actor_ramp=3)),
    "gpu": dict(data="data/alfred", updates=300, eval_max_steps=1000, eval_batch=256,
                checkpoint_every=25,
                env=dict(num_envs=1024, max_steps=300, window=32),
                ppo=dict(unroll_length=16, epochs=2, minibatches=8, lr=2e-5, value_lr=2.5e-4,
                         critic_warmup=10, actor_ramp=20)),
}
RECIPES: dict[str, dict[str, float]] = {
    "ppo": dict(cl_coef=0.0, kl_coef=0.0),
    "ppo_cl": dict(cl_coef=1.0, kl_coef=0.0),
    "ppo_bc": dict(cl_coef=0.0, kl_coef=0.1),
    "ppo_cl_bc": dict(cl_coef=1.0, kl_coef=0.1),
}


def make_config(preset: str = "cpu", recipe: str = "ppo_cl",
                overrides: dict[str, str] | None = None, **fields: Any) -> FinetuneConfig:
    """A config from a preset, a recipe, typed ``fields`` and ``--set`` string overrides."""
    from lacma_mjx.rl.env import TaskEnvConfig
    from lacma_mjx.rl.ppo import PPOConfig

    if preset not in PRESETS:
        raise ConfigError(f"unknown preset {preset!r}; choose from {sorted(PRESETS)}")
    if recipe not in RECIPES:
        raise ConfigError(f"unknown recipe {recipe!r}; choose from {sorted(RECIPES)}")
    p = PRESETS[preset]
    flat = {k: v for k, v in p.items() if k not in ("env", "ppo")}
    env = dict(p["env"])
    ppo = {**p["ppo"], **RECIPES[recipe]}
    flat.update(fields)
    defaults = {f.name: f.default for f in dataclasses.fields(FinetuneConfig)
                if f.default is not dataclasses.MISSING}
    sub = {"env": (env, TaskEnvConfig()), "ppo": (ppo, PPOConfig())}
    for key, text in (overrides or {}).items():
        head, _, name = key.partition(".")
        if head in sub and name:
            target, example = sub[head]
            if name not in {f.name for f in dataclasses.fields(example)} or name == "reward":
                raise ConfigError(f"unknown key {key!r} (in --set {key}={text}); {head}. keys "
                                  f"are {sorted(f.name for f in dataclasses.fields(example))}")
            target[name] = parse_like(target.get(name, getattr(example, name)), text, key)
        elif key in defaults and key not in ("preset", "recipe", "env", "ppo"):
            flat[key] = parse_like(flat.get(key, defaults[key]), text, key)
        else:
            raise ConfigError(f"unknown config key {key!r} (in --set {key}={text}); keys are "
                              f"{sorted(set(defaults) - {'preset', 'recipe', 'env', 'ppo'})} "
                              "and env.<field>, ppo.<field>")
    return FinetuneConfig(preset=preset, recipe=recipe, env=env, ppo=ppo, **flat)


# ----------------------------------------------------------------------------- the run


def _rollout_key(seed: int, update: int) -> tuple[jax.Array, jax.Array]:
    key = jax.random.fold_in(jax.random.PRNGKey(seed), update)
    return tuple(jax.random.split(key))


def pack_state(tree: Any) -> dict[str, Any]:
    """A pytree as ``{index: leaf}`` without its zero-size leaves (orbax refuses those, and
    MJX's data has some: e.g. ``act`` of a model without actuator activations)."""
    return {f"{i:06d}": x for i, x in enumerate(jax.tree_util.tree_leaves(tree))
            if np.size(x)}


def unpack_state(like: Any, packed: dict[str, Any]) -> Any:
    """Inverts ``pack_state`` into the structure of ``like`` (zero-size leaves from it)."""
    leaves, treedef = jax.tree_util.tree_flatten(like)
    return jax.tree_util.tree_unflatten(
        treedef, [packed.get(f"{i:06d}", x) for i, x in enumerate(leaves)])


def load_init(cfg: FinetuneConfig, store: Any) -> Any:
    """The initial model, checked against the dataset (vocabulary, image size) and the
    recipe (the contrastive term needs the contrastive head)."""
    from train.checkpoints import CheckpointError
    from train.evaluate import EvaluateError, load_checked_model

    if not cfg.init:
        raise RunError("--init is required: an exported model or a train.imitate run "
                       "directory (python -m train.imitate writes runs/imitate/lacma_cpu)")
    try:
        loaded, _ = load_checked_model(cfg.init, store)
    except EvaluateError as e:
        raise RunError(str(e)) from None
    except CheckpointError:
        raise
    check_model_shapes(loaded, cfg.init)
    if cfg.ppo_config().cl_coef > 0 and not loaded.config.contrastive:
        raise RunError(f"recipe {cfg.recipe} keeps the contrastive loss, but the model at "
                       f"{cfg.init} has no contrastive head (trained with recipe "
                       f"{loaded.info.get('recipe', '?')}): use --recipe ppo or ppo_bc")
    return loaded


def check_model_shapes(loaded: Any, path: str) -> None:
    """``CheckpointError`` naming the first array of the exported parameters whose shape is
    not what the export's own model config builds (a corrupt or mixed-up export)."""
    from lacma_mjx.model import dummy
    from lacma_mjx.model.transformer import init_params
    from train.checkpoints import check_same_shapes, tree_shapes

    cfg = loaded.config
    batch = dummy.make_dummy_batch(cfg, 1, 4, 16, 4, np.random.default_rng(0))
    like = jax.eval_shape(lambda k: init_params(cfg, k, batch), jax.random.PRNGKey(0))
    check_same_shapes(like, tree_shapes(loaded.params), f"init model {path}")


def build(cfg: FinetuneConfig, store: Any, loaded: Any, house: Any = None) -> tuple[Any, Any]:
    """(PPO, TaskPool) for ``cfg``: the pool of the train split in the store's env."""
    from lacma_mjx.data.frames import Replayer
    from lacma_mjx.rl.env import TaskEnv
    from lacma_mjx.rl.policy import ActorCritic
    from lacma_mjx.rl.ppo import PPO
    from lacma_mjx.rl.tasks import TaskPoolError, build_pool

    if house is None:
        house = Replayer(store.config, store_root=store.root).env
    if "train" not in store.splits() or store.num_episodes("train") == 0:
        raise RunError(f"dataset {store.root} has no train episodes: no tasks to train on")
    try:
        pool = build_pool(store.load_split("train"), house.scenes, loaded.vocab,
                          annotations=cfg.annotations)
    except TaskPoolError as e:
        raise RunError(f"dataset {store.root}: {e}") from None
    pc = cfg.ppo_config()
    ac = ActorCritic(loaded.config, value_trunk_grad=pc.value_trunk_grad,
                     temperature=pc.temperature)
    env = TaskEnv(house, pool, cfg.env_config())
    try:
        return PPO(env, ac, pc), pool
    except ValueError as e:
        raise ConfigError(str(e)) from None


def evaluate_model(ctx: Any, params: Any, loaded: Any, episodes: list[dict], cfg: FinetuneConfig
                   ) -> tuple[dict, list[dict]]:
    """(summary, records) of the model with ``params`` on ``episodes``, closed-loop
    (``eval.rollout.ModelAgent``, argmax actions, the training window)."""
    from lacma_mjx.eval import metrics
    from lacma_mjx.eval.rollout import ModelAgent, evaluate_episodes

    model = dataclasses.replace(loaded, params=params)
    agent = ModelAgent(model, window=cfg.env_config().window)
    records, _ = evaluate_episodes(ctx, agent, episodes, batch_size=cfg.eval_batch,
                                   max_steps=cfg.eval_max_steps)
    return metrics.summarize(records), records


def run_evaluations(cfg: FinetuneConfig, store: Any, loaded: Any, params: Any, name: str,
                    run_dir: pathlib.Path, results: dict, ctx_holder: dict,
                    progress: bool) -> None:
    """Evaluates ``params`` on every validation split into ``results["eval"][split][name]``
    and ``eval/<split>_<name>.json`` (skipped where already there: a resumed run)."""
    from lacma_mjx.eval.rollout import EvalEnv, EvalError

    for split in cfg.eval_splits:
        if split not in store.splits() or store.num_episodes(split) == 0:
            continue
        if name in results.setdefault("eval", {}).get(split, {}):
            continue
        episodes = store.load_split(split)
        if cfg.eval_limit:
            episodes = episodes[:cfg.eval_limit]
        if "ctx" not in ctx_holder:
            ctx_holder["ctx"] = EvalEnv.from_store(store, max_steps=cfg.eval_max_steps)
        t0 = time.time()
        try:
            summary, records = evaluate_model(ctx_holder["ctx"], params, loaded, episodes, cfg)
        except EvalError as e:
            raise RunError(f"evaluation on {split}: {e}") from None
        doc = {"split": split, "model": name, "max_steps": cfg.eval_max_steps,
               "window": cfg.env_config().window, "summary": summary, "records": records,
               "seconds": round(time.time() - t0, 2)}
        atomic_write_text(run_dir / "eval" / f"{split}_{name}.json", json.dumps(doc, indent=1))
        results["eval"].setdefault(split, {})[name] = summary["overall"]
        atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
        if progress:
            o = summary["overall"]
            print(f"[{name}] {split}: SR {100 * o['sr']:.1f}%  GC {100 * o['gc']:.1f}%  "
                  f"({o['episodes']} episodes, {time.time() - t0:.0f} s)")


def finetune(cfg: FinetuneConfig, run_dir: str | pathlib.Path, *, resume: bool = False,
             progress: bool = True, stop_after_updates: int | None = None,
             house: Any = None, evaluate: bool = True) -> dict:
    """Runs (or resumes) PPO fine-tuning in ``run_dir``; returns the results dict.

    ``stop_after_updates`` behaves like an interrupt after that many updates of this call
    (checkpoint, then ``Interrupted``). ``house``: the env to train in (default the store's,
    as generated); ``evaluate=False`` skips the before / after evaluations (tests).
    """
    from tqdm import tqdm

    from lacma_mjx.data.store import EpisodeStore
    from lacma_mjx.rl.ppo import init_train_state, rollout_stats
    from lacma_mjx.rl.tasks import pool_summary
    from train.checkpoints import RunCheckpoints, export_model

    run_dir = pathlib.Path(run_dir)
    root = pathlib.Path(cfg.data)
    if not (root / "manifest.json").exists():
        raise RunError(f"no dataset at {root} (manifest.json missing); python -m train.imitate "
                       "generates the small one, python -m lacma_mjx.data.generate others")
    store = EpisodeStore.open(root)
    loaded = load_init(cfg, store)
    resuming = check_run_dir(run_dir, cfg.to_json(), resume)
    ppo, pool = build(cfg, store, loaded, house)
    run_dir.mkdir(parents=True, exist_ok=True)
    if not resuming:
        atomic_write_text(run_dir / "config.json", json.dumps(cfg.to_json(), indent=1))
    results: dict[str, Any] = {"run_dir": str(run_dir), "recipe": cfg.recipe,
                               "preset": cfg.preset, "init": str(cfg.init),
                               "pool": pool_summary(pool), "train": {}}
    if resuming and (run_dir / "results.json").exists():
        results = json.loads((run_dir / "results.json").read_text())
    ctx_holder: dict = {}
    if evaluate:
        run_evaluations(cfg, store, loaded, loaded.params, "before", run_dir, results,
                        ctx_holder, progress)

    # every input of the jitted rollout / update as a jit output (committed device arrays
    # of the dtypes the update returns), so the second call reuses the first call's program
    committed = jax.jit(lambda tree: tree)
    # several devices: env slots split over them, parameters replicated (lacma_mjx.parallel)
    mesh = data_mesh()
    n_envs = ppo.env.config.num_envs
    check_divisible(n_envs, mesh, "env.num_envs")
    if progress and mesh is not None:
        print(f"data parallel over {mesh.size} devices: {n_envs // mesh.size} env slots each")
    train = replicate(committed(init_train_state(ppo, loaded.params,
                                                 jax.random.PRNGKey(cfg.seed + 1))), mesh)
    init_params = replicate(committed({"model": loaded.params,
                                       "value": train["params"]["value"]}), mesh)
    env_state = shard_leading(jax.jit(ppo.env.reset)(jax.random.PRNGKey(cfg.seed)), mesh,
                              n_envs, "env.num_envs")
    ckpts = RunCheckpoints(run_dir)
    start = 0
    if resuming and ckpts.latest_step() is not None:
        like = {"train": train, "env": env_state}
        restored, meta = ckpts.restore(ckpts.latest_step(), pack_state(like))
        restored = committed(unpack_state(like, restored))
        train = replicate(restored["train"], mesh)
        env_state = shard_leading(restored["env"], mesh, n_envs, "env.num_envs")
        start = int(meta["update"])
        print(f"resumed {run_dir} at update {start}")
    logger = RunLogger(run_dir)
    env_steps = ppo.env.config.num_envs * ppo.cfg.unroll_length
    done_this_call = 0
    history = results.setdefault("history", [])
    try:
        with InterruptFlag() as interrupt:
            bar = tqdm(total=cfg.updates, initial=start, desc=f"ppo {cfg.recipe}",
                       unit="update", disable=not progress)
            for update in range(start, cfg.updates):
                k_roll, k_upd = _rollout_key(cfg.seed, update)
                t0 = time.time()
                env_state, traj = ppo.rollout(train["params"], env_state, k_roll)
                stats = jax.device_get(rollout_stats(traj))
                t1 = time.time()
                train, metrics = ppo.update(train, init_params, traj, k_upd)
                metrics = jax.device_get(metrics)
                t2 = time.time()
                if not np.isfinite(metrics["loss"]):
                    raise Diverged(f"loss is {metrics['loss']} at update {update}; the last "
                                   f"checkpoint in {ckpts.dir} is kept (lower --set ppo.lr=?)")
                rates = {"env_steps_per_s": env_steps / max(t2 - t0, 1e-9),
                         "rollout_s": t1 - t0, "update_s": t2 - t1}
                scalars = {**{f"rollout/{k}": v for k, v in stats.items()},
                           **{f"ppo/{k}": v for k, v in metrics.items()},
                           **{f"speed/{k}": v for k, v in rates.items()}}
                logger.log("train", update + 1, scalars, env_steps=(update + 1) * env_steps)
                history.append({"update": update + 1, "env_steps": (update + 1) * env_steps,
                                "reward_per_step": float(stats["reward_per_step"]),
                                "episodes": int(stats["episodes"]),
                                "ep_return": float(stats["ep_return"]),
                                "ep_success": float(stats["ep_success"])})
                bar.set_postfix(r=f"{stats['reward_per_step']:.3f}",
                                ret=f"{stats['ep_return']:.2f}",
                                SR=f"{100 * stats['ep_success']:.0f}%",
                                sps=f"{rates['env_steps_per_s']:.0f}")
                bar.update(1)
                done_this_call += 1
                last = update + 1 == cfg.updates
                cut = interrupt.set or (stop_after_updates is not None
                                        and done_this_call >= stop_after_updates)
                if last or cut or (update + 1) % cfg.checkpoint_every == 0:
                    ckpts.save(update + 1, pack_state({"train": train, "env": env_state}),
                               {"update": update + 1})
                    results["train"] = {"updates_done": update + 1,
                                        "env_steps": (update + 1) * env_steps}
                    atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
                if cut and not last:
                    bar.close()
                    raise Interrupted(f"stopped after update {update + 1}")
            bar.close()
    except KeyboardInterrupt:
        raise Interrupted("interrupted twice; the last checkpoint is kept") from None
    finally:
        logger.close()
        ckpts.close()
    export_model(run_dir / "model_ppo", train["params"]["model"], loaded.config, loaded.vocab,
                 loaded.ma_set, {**loaded.info, "stage": "ppo", "ppo_recipe": cfg.recipe,
                                 "init": str(cfg.init), "updates": cfg.updates})
    if evaluate:
        run_evaluations(cfg, store, loaded, jax.device_get(train["params"]["model"]), "after",
                        run_dir, results, ctx_holder, progress)
    results["done"] = True
    atomic_write_text(run_dir / "results.json", json.dumps(results, indent=1))
    atomic_write_text(run_dir / "results.md", results_table(results))
    write_curve(results.get("history", []), run_dir / "curve.png")
    return results


# ----------------------------------------------------------------------------- outputs


def results_table(results: dict) -> str:
    """Markdown: SR / GC / PLW before and after on each split, and the training summary."""
    lines = [f"# PPO run `{results['run_dir']}` ({results['recipe']}, {results['preset']} "
             f"preset)", "", f"initial model: `{results['init']}`", ""]
    tr = results.get("train", {})
    hist = results.get("history", [])
    if hist:
        first, last = hist[0], hist[-1]
        lines += [f"{tr.get('updates_done', len(hist))} updates, {tr.get('env_steps', 0)} env "
                  f"steps; reward per step {first['reward_per_step']:.3f} (update 1) -> "
                  f"{last['reward_per_step']:.3f} (update {last['update']})", ""]
    ev = results.get("eval", {})
    if ev:
        lines += ["| split | model | episodes | SR | GC | PLW-SR | PLW-GC |",
                  "|---|---|---:|---:|---:|---:|---:|"]
        for split, by in ev.items():
            for name in EVAL_NAMES:
                if name in by:
                    o = by[name]
                    lines.append(f"| {split} | {name} | {o['episodes']} | "
                                 + " | ".join(f"{100 * o[m]:.1f}" for m in
                                              ("sr", "gc", "plw_sr", "plw_gc")) + " |")
        lines.append("")
    return "\n".join(lines)


def write_curve(history: list[dict], path: pathlib.Path) -> None:
    """A PNG of reward per step and the finished episodes' success rate over env steps
    (PIL only: no plotting dependency)."""
    from PIL import Image, ImageDraw

    if not history:
        return
    w, h, pad = 640, 360, 48
    im = Image.new("RGB", (w, h), "white")
    d = ImageDraw.Draw(im)
    xs = [r["env_steps"] for r in history]
    series = [("reward / step", [r["reward_per_step"] for r in history], (31, 119, 180)),
              ("success of ended episodes", [r["ep_success"] for r in history], (214, 39, 40))]
    x0, x1 = min(xs), max(max(xs), min(xs) + 1)
    d.rectangle([pad, pad // 2, w - pad // 2, h - pad], outline="black")
    for k, (name, ys, colour) in enumerate(series):
        lo, top = min(ys), max(ys)
        hi = top if top > lo else lo + 1.0  # a flat series is drawn at the bottom
        pts = [(pad + (x - x0) / (x1 - x0) * (w - 1.5 * pad),
                h - pad - (y - lo) / (hi - lo) * (h - 1.5 * pad)) for x, y in zip(xs, ys)]
        if len(pts) > 1:
            d.line(pts, fill=colour, width=2)
        d.text((pad + 4, pad // 2 + 4 + 14 * k), f"{name}: {lo:.3f} .. {top:.3f}", fill=colour)
    d.text((pad, h - pad + 6), f"env steps {x0} .. {x1}", fill="black")
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    im.save(tmp, format="PNG")
    tmp.replace(path)


# ----------------------------------------------------------------------------- CLI


def build_parser() -> argparse.ArgumentParser:
    p = trainer_parser("python -m train.finetune_ppo", __doc__, DEFAULT_OUT,
                       "<recipe>_<preset>", "updates=100, ppo.lr=3e-5, env.num_envs=32")
    p.add_argument("--preset", choices=sorted(PRESETS), default="cpu",
                   help="sizes and schedule: cpu (small, ~15 min) or gpu (1024 envs)")
    p.add_argument("--recipe", choices=sorted(RECIPES), default="ppo_cl",
                   help="ppo, ppo_cl (+ contrastive loss), ppo_bc / ppo_cl_bc (+ KL to init)")
    p.add_argument("--init", help="exported model or train.imitate run directory to start "
                   "from (required)")
    return p


def main(argv: list[str] | None = None) -> int:
    p = build_parser()
    args = p.parse_args(argv)
    try:
        fields = init_fields(args)
        cfg = make_config(args.preset, args.recipe, parse_sets(args.set, p), **fields)
    except ConfigError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    run_dir = pathlib.Path(args.out) / (args.name or f"{cfg.recipe}_{cfg.preset}")
    initialize_distributed()  # a multi-host job: JAX_COORDINATOR_ADDRESS etc. (parallel.py)
    enable_compile_cache(args.compile_cache)
    code, results = run_job(lambda: finetune(cfg, run_dir, resume=args.resume,
                                             progress=not args.no_progress),
                            "train.finetune_ppo", run_dir, argv, args.resume)
    if code:
        return code
    print(results_table(results))
    print(run_paths(run_dir, "model_ppo", ["curve.png"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
