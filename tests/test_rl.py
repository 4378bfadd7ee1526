"""PPO fine-tuning: GAE, the factored categorical, ALFRED's reward on scripted episodes,
auto-reset, the contrastive term's gradient, exact resume and a learning test.

The RL env is built once per session on the tiny store's env (4 envs, 32x32 camera); the PPO
runs share their compiles through the persistent compilation cache (same shapes)."""

from __future__ import annotations

import itertools
import json
import math
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.data.vocab import Vocab
from lacma_mjx.rl import reward as R
from lacma_mjx.rl import tasks as T
from lacma_mjx.rl.env import TaskEnv, TaskEnvConfig
from lacma_mjx.rl.policy import FactoredCategorical, left_align
from lacma_mjx.rl.ppo import advantages
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import Action
from conftest import B, TINY_MODEL_SETS

N_CLASSES = 5  # classes of the categorical tests (0 = background)


# ------------------------------------------------------------------------ GAE, hand-worked


def _traj(rewards, values, bootstrap, done=None, trunc=None, valid=None):
    t = len(rewards)
    col = lambda x, fill: jnp.asarray(x if x is not None else [fill] * t, jnp.float32)[:, None]
    return {"reward": col(rewards, 0), "value": col(values, 0), "done": col(done, 0.0),
            "truncation": col(trunc, 0.0), "valid": col(valid, 1.0),
            "bootstrap": jnp.asarray([bootstrap], jnp.float32)}


def test_gae_hand_worked():
    # gamma 0.9, lambda 0.5; rewards 1, 0, 2; values 0.5, 0.2, 0.1; bootstrap 0.3
    vs, adv, mask = advantages(_traj([1, 0, 2], [0.5, 0.2, 0.1], 0.3), 0.5, 0.9)
    # lambda-returns: vs2 = 2 + .9*.3 = 2.27; vs1 = .2 + (-.11 + .45*2.17) = 1.0665;
    # vs0 = .5 + (.68 + .45*.8665) = 1.569925; brax's advantage r + g*vs_{t+1} - v
    np.testing.assert_allclose(vs[:, 0], [1.569925, 1.0665, 2.27], rtol=1e-6)
    np.testing.assert_allclose(adv[:, 0], [1 + .9 * 1.0665 - .5, .9 * 2.27 - .2, 2.17],
                               rtol=1e-6)
    np.testing.assert_array_equal(mask[:, 0], [1, 1, 1])


def test_gae_termination_and_waiting_steps():
    # the episode ends at t=1 (termination: no bootstrap through it); t=2 is an env waiting
    # for a reset slot (invalid): masked, and it does not leak into t=1
    vs, adv, mask = advantages(_traj([1, 3, 7], [0.5, 0.2, 0.1], 9.0, done=[0, 1, 1],
                                     valid=[1, 1, 0]), 0.5, 0.9)
    np.testing.assert_allclose(adv[1, 0], 3 - 0.2, rtol=1e-6)
    np.testing.assert_allclose(vs[1, 0], 3.0, rtol=1e-6)
    np.testing.assert_allclose(adv[0, 0], 1 + 0.9 * 3.0 - 0.5, rtol=1e-6)
    np.testing.assert_array_equal(mask[:, 0], [1, 1, 0])
    np.testing.assert_allclose(adv[2, 0], 0.0)
    # a time-limit truncation is masked too
    _, _, m = advantages(_traj([1, 3], [0, 0], 0.0, done=[0, 1], trunc=[0, 1]), 0.5, 0.9)
    np.testing.assert_array_equal(m[:, 0], [1, 0])


# ------------------------------------------------------------------ the factored categorical


def _joint(params: np.ndarray) -> dict[tuple[int, int], float]:
    """p(a, c) by enumeration from numpy softmaxes."""
    a_logits, c_logits = params[:13], params[13:]
    pa = np.exp(a_logits - a_logits.max()); pa /= pa.sum()
    pc = np.exp(c_logits - c_logits.max()); pc /= pc.sum()
    out = {}
    for a in range(13):
        if Action.PICKUP <= a <= Action.SLICE:
            for c in range(1, N_CLASSES):
                out[(a, c)] = pa[a] * pc[c - 1]
        else:
            out[(a, 0)] = pa[a]
    return out


def test_factored_categorical_against_numpy():
    rng = np.random.default_rng(0)
    dist = FactoredCategorical(13, N_CLASSES)
    p = rng.normal(size=(13 + N_CLASSES - 1,)) * 2
    q = rng.normal(size=(13 + N_CLASSES - 1,)) * 2
    jp, jq = _joint(p), _joint(q)
    assert math.isclose(sum(jp.values()), 1.0, rel_tol=1e-9)
    pairs = np.asarray(list(jp), np.int32)
    logp = np.asarray(dist.log_prob(jnp.asarray(np.tile(p, (len(pairs), 1)), jnp.float32),
                                    jnp.asarray(pairs)))
    np.testing.assert_allclose(logp, np.log([jp[tuple(x)] for x in pairs]), rtol=1e-5)
    ent = -sum(v * np.log(v) for v in jp.values())
    np.testing.assert_allclose(float(dist.entropy(jnp.asarray(p, jnp.float32))), ent, rtol=1e-5)
    kl = sum(v * np.log(v / jq[k]) for k, v in jp.items())
    np.testing.assert_allclose(float(dist.kl_divergence(jnp.asarray(p, jnp.float32),
                                                        jnp.asarray(q, jnp.float32))), kl,
                               rtol=1e-4)
    # samples: class 0 exactly for navigation / Stop, a real class for interactions
    s = np.asarray(dist.create_dist(jnp.asarray(np.tile(p, (2000, 1)), jnp.float32)).sample(
        jax.random.PRNGKey(0)))
    inter = (s[:, 0] >= Action.PICKUP) & (s[:, 0] <= Action.SLICE)
    assert np.all(s[~inter, 1] == 0) and np.all((s[inter, 1] >= 1) & (s[inter, 1] < N_CLASSES))
    freq = np.bincount(s[:, 0], minlength=13) / len(s)
    pa = np.exp(p[:13] - p[:13].max()); pa /= pa.sum()
    assert np.abs(freq - pa).max() < 0.05


def test_left_align_puts_the_current_step_at_min_count_k():
    k = 4
    win = jnp.asarray([[10, 11, 12, 13]] * 3)  # right-aligned: 13 is the current step
    out = np.asarray(left_align(win, jnp.asarray([0, 2, 9])))
    assert out[0, 0] == 13
    np.testing.assert_array_equal(out[1, :3], [11, 12, 13])
    np.testing.assert_array_equal(out[2], [10, 11, 12, 13])
    assert k == out.shape[1]


# ------------------------------------------------------------------------- the task env


@pytest.fixture(scope="session")
def rl_store(tiny_store):
    store = EpisodeStore.open(tiny_store)
    vocab = Vocab.from_json(json.loads((pathlib.Path(tiny_store) / "vocab.json").read_text()))
    return store, vocab, store.load_split("train")


@pytest.fixture(scope="session")
def task_env(rl_store, tiny_generator):
    """A TaskEnv of ``B`` envs over the tiny store's train tasks (one reset slot a step, the
    default cap), jitted reset / step."""
    _, vocab, episodes = rl_store
    pool = T.build_pool(episodes, tiny_generator.scenes, vocab)
    env = TaskEnv(tiny_generator.env, pool, TaskEnvConfig(num_envs=B, max_steps=150,
                                                          window=4))
    return env, jax.jit(env.reset), jax.jit(env.step), episodes


def test_pool_rows(rl_store, tiny_generator):
    _, vocab, episodes = rl_store
    pool = T.build_pool(episodes, tiny_generator.scenes, vocab)
    n_train = sum(sum(not a.get("held_out") for a in ep["annotations"]) for ep in episodes)
    assert pool.size == n_train and len(set(np.asarray(pool.task_index))) == len(episodes)
    for row in range(pool.size):
        ep = episodes[int(pool.task_index[row])]
        g = len(ep["subgoals"])
        assert int(pool.num_subgoals[row]) == g and int(pool.expert_length[row]) == len(
            ep["actions"])
        kinds = [T.SUBGOAL_CODES[s["kind"]] for s in ep["subgoals"]]
        np.testing.assert_array_equal(np.asarray(pool.sg_kind[row, :g]), kinds)
        assert np.all(np.asarray(pool.sg_kind[row, g:]) == T.NO_SUBGOAL)
        goto = np.asarray(pool.sg_field[row, :g]) >= 0
        np.testing.assert_array_equal(goto, np.asarray(kinds) == T.GOTO)
    # a distance field is 0 exactly at its goal pose and grows by one action a step
    f = np.asarray(pool.fields[0])
    assert (f == 0).sum() == 1 and f[f < T.FIELD_INF].max() > 0
    # each field's largest finite distance, the price of an unreachable pose, is stored
    for k, field in enumerate(np.asarray(pool.fields)):
        assert int(pool.field_max[k]) == field[field < T.FIELD_INF].max()
    # the expert's dead-reckoned poses start at the grid cell of its start pose
    ep = episodes[0]
    x, y, yaw = ep["start_pose"]
    first = T.expert_poses(np.asarray(pool.free[int(pool.scene[0])]), ep["start_pose"], [])[0]
    assert first == (round(x / 0.25) - 1, round(y / 0.25) - 1, round(yaw / 90.0) % 4)
    with pytest.raises(T.TaskPoolError, match="no episodes"):
        T.build_pool([], tiny_generator.scenes, vocab)
    bad = dict(episodes[0], scene="kitchen_999", episode_id="bad")
    with pytest.raises(T.TaskPoolError, match="bad.*kitchen_999"):
        T.build_pool([bad], tiny_generator.scenes, vocab)


def _interaction_values(cfg: R.RewardConfig, kinds: list[int]) -> float:
    values = np.asarray(cfg.subgoal_values())
    return float(sum(values[k] for k in kinds if k != T.GOTO))


def _replay(task_env, scripts: list[list[tuple[int, int]]]):
    """Steps each env with its script (padded with Stop) until every script is done;
    returns per env the terms summed up to its first done, the done step, the infos."""
    env, reset, step, _ = task_env
    state = reset(jax.random.PRNGKey(0))
    rows = np.asarray(state.info["task"])
    horizon = max(len(s) for s in scripts)
    totals = [{t: 0.0 for t in R.TERMS} for _ in range(B)]
    ended = [None] * B
    infos = []
    for t in range(horizon + 1):
        act = np.zeros((B, 2), np.int32)
        for b in range(B):
            act[b] = scripts[b][t] if t < len(scripts[b]) else (Action.STOP, 0)
        state = step(state, jnp.asarray(act))
        terms = jax.device_get(state.info["terms"])
        infos.append(jax.device_get({k: state.info[k] for k in (
            "task", "ep_success", "ep_return", "valid", "tracker", "draws", "waiting")}))
        done = np.asarray(state.done)
        for b in range(B):
            if ended[b] is None:
                for k in R.TERMS:
                    totals[b][k] += float(terms[k][b])
                if done[b]:
                    ended[b] = t
    return rows, totals, ended, infos, state


def test_expert_earns_the_documented_reward(task_env):
    env, _, _, episodes = task_env
    pool = env.pool
    _, reset, _, _ = task_env
    rows0 = np.asarray(reset(jax.random.PRNGKey(0)).info["task"])
    eps = [episodes[int(pool.task_index[r])] for r in rows0]
    scripts = [list(zip(ep["actions"], ep["targets"])) for ep in eps]
    rows, totals, ended, infos, _ = _replay(task_env, scripts)
    cfg = env.config.reward
    assert len(set(rows.tolist())) == B  # distinct tasks across the batch
    for b, ep in enumerate(eps):
        kinds = [T.SUBGOAL_CODES[s["kind"]] for s in ep["subgoals"]]
        tot = totals[b]
        assert ended[b] == len(ep["actions"]) - 1, "the episode ends at the expert's Stop"
        assert infos[ended[b]]["ep_success"][b] == 1.0
        assert tot["goal"] == pytest.approx(cfg.goal)
        assert tot["nav_reached"] == pytest.approx(cfg.nav_reached * kinds.count(T.GOTO))
        assert tot["subgoal"] == pytest.approx(_interaction_values(cfg, kinds))
        for k in ("interact_in_nav", "failed_interaction", "invalid", "step_cost"):
            assert tot[k] == 0.0, k
        assert 0 < tot["nav_progress"] <= cfg.nav_progress * sum(
            ep["actions"].count(a) for a in (0, 1, 2)) + 1e-6
        assert infos[ended[b]]["ep_return"][b] == pytest.approx(sum(tot.values()), abs=1e-4)
        # every sub-goal was tracked to its end before the Stop; at the Stop the env was reset
        # onto its next task (a fresh tracker) unless it waits for a reset slot
        assert infos[ended[b] - 1]["tracker"].subgoal[b] == len(kinds)
        after = infos[ended[b]]
        assert after["tracker"].subgoal[b] == (len(kinds) if after["waiting"][b] else 0)


def test_failed_pickup_step_cost_and_goal_once(task_env):
    env, reset, _, episodes = task_env
    pool = env.pool
    rows0 = np.asarray(reset(jax.random.PRNGKey(0)).info["task"])
    eps = [episodes[int(pool.task_index[r])] for r in rows0]
    cfg = env.config.reward
    scripts = []
    # env 0: the expert without its Stop, then 6 turns and a Stop: goal paid once, and every
    # step beyond the expert's length (the 6 turns and the Stop, less the Stop it dropped)
    # costs step_cost
    ep = eps[0]
    extra = [(Action.ROTATE_LEFT, 0), (Action.ROTATE_RIGHT, 0)] * 3
    scripts.append(list(zip(ep["actions"][:-1], ep["targets"][:-1])) + extra)
    # env 1: the expert's walk of sub-goal 0, then a PickupObject of a class not in the
    # scene (a failed interaction during the Pickup sub-goal)
    ep = eps[1]
    walk = [i for i, k in enumerate(ep["subgoal_index"]) if k == 0]
    absent = next(c for c in range(1, catalog.NUM_CLASSES)
                  if c not in np.asarray(env.ent_class[int(pool.scene[rows0[1]])]))
    scripts.append(list(zip([ep["actions"][i] for i in walk], [ep["targets"][i] for i in walk]))
                   + [(Action.PICKUP, absent)])
    scripts += [[(Action.STOP, 0)], [(Action.MOVE_AHEAD, 0)]]
    _, totals, ended, infos, _ = _replay(task_env, scripts)
    assert totals[0]["goal"] == pytest.approx(cfg.goal)
    assert totals[0]["step_cost"] == pytest.approx(cfg.step_cost * len(extra),
                                                   abs=1e-6)
    assert T.SUBGOAL_CODES[eps[1]["subgoals"][1]["kind"]] == T.PICKUP
    assert totals[1]["failed_interaction"] == pytest.approx(cfg.pickup[1])
    assert totals[1]["interact_in_nav"] == 0.0
    assert ended[2] == 0 and totals[2]["goal"] == 0.0


def test_auto_reset_draws_the_next_tasks_one_slot_a_step(task_env):
    """Every env stops at once; with one reset slot a step (the default cap for 4 envs) the
    envs reset one per step, lowest index first, onto the next tasks of the order, and the
    ones still waiting are frozen: their transitions are invalid and pay nothing."""
    env, reset, step, _ = task_env
    assert env.config.slots() == 1
    state = reset(jax.random.PRNGKey(3))
    order = np.asarray(state.info["order"])
    n = env.pool.size
    first = np.asarray(state.info["task"]).tolist()
    assert len(set(first)) == B and first == order[:B].tolist()
    stop = jnp.tile(jnp.asarray([[Action.STOP, 0]], jnp.int32), (B, 1))
    look = jnp.tile(jnp.asarray([[Action.ROTATE_LEFT, 0]], jnp.int32), (B, 1))
    state = step(state, stop)
    assert np.all(np.asarray(state.done) == 1)
    waiting = np.asarray(state.info["waiting"])
    np.testing.assert_array_equal(waiting, [False] + [True] * (B - 1))
    assert np.asarray(state.info["task"])[0] == order[B % n]
    assert int(state.obs["count"][0]) == 0
    for k in range(1, B):
        state = step(state, look)
        valid = np.asarray(state.info["valid"])
        np.testing.assert_array_equal(valid, (~waiting).astype(np.float32))
        assert np.all(np.asarray(state.reward)[waiting] == 0.0)
        assert np.all(np.asarray(state.done)[waiting] == 0.0)  # no second episode end
        waiting = np.asarray(state.info["waiting"])
        assert waiting.sum() == B - 1 - k
        assert np.asarray(state.info["task"])[k] == order[(B + k) % n]
    tasks = np.asarray(state.info["task"]).tolist()
    assert tasks == [int(order[(B + i) % n]) for i in range(B)] and len(set(tasks)) == B


# ---------------------------------------------------------------- the optimiser options


def _adam_step(cfg, steps_per_update: int, n_steps: int):
    """Updates of the two parameter groups at each of ``n_steps`` optimiser steps on constant
    gradients (model: 1.0, value: 1.0)."""
    from lacma_mjx.rl.ppo import make_optimizer

    tx = make_optimizer(cfg, steps_per_update)
    params = {"model": {"w": jnp.zeros(3)}, "value": {"w": jnp.zeros(2)}}
    grads = jax.tree_util.tree_map(lambda x: jnp.full_like(x, 1e-3), params)
    state = tx.init(params)
    out = []
    for _ in range(n_steps):
        upd, state = tx.update(grads, state, params)
        out.append((float(-upd["model"]["w"][0]), float(-upd["value"]["w"][0])))
    return out


def test_critic_warmup_then_actor_ramp():
    from lacma_mjx.rl.ppo import PPOConfig

    cfg = PPOConfig(lr=1e-4, value_lr=1e-3, critic_warmup=2, actor_ramp=2, grad_clip=1e9)
    steps = _adam_step(cfg, steps_per_update=3, n_steps=15)
    # updates 0-1 (optimiser steps 0-5): the trunk is frozen, the value head learns
    assert all(m == 0.0 and v == pytest.approx(1e-3, rel=1e-3) for m, v in steps[:6])
    # then the trunk's rate ramps over 2 updates (steps 6-11) to lr, and stays there
    ramp = [m for m, _ in steps[6:12]]
    np.testing.assert_allclose(ramp, [1e-4 * k / 6 for k in range(1, 7)], rtol=1e-3)
    assert all(m == pytest.approx(1e-4, rel=1e-3) for m, _ in steps[12:])


def test_separate_learning_rates():
    from lacma_mjx.rl.ppo import PPOConfig

    (m, v), = _adam_step(PPOConfig(lr=2e-5, value_lr=3e-3, grad_clip=1e9), 1, 1)
    # Adam's first step moves every parameter by its group's learning rate
    assert m == pytest.approx(2e-5, rel=1e-3) and v == pytest.approx(3e-3, rel=1e-3)


# ---------------------------------------------------------------- PPO: gradient, resume, learning


@pytest.fixture(scope="session")
def tiny_init(rl_store, tmp_path_factory):
    """An exported, freshly initialised tiny LACMA model for the tiny store (32x32 frames)."""
    from lacma_mjx.data import meta_actions
    from lacma_mjx.model import dummy
    from lacma_mjx.model.transformer import init_params
    from train.checkpoints import export_model
    from train.configs import make_config as make_train_config

    store, vocab, _ = rl_store
    sets = {k: v for k, v in TINY_MODEL_SETS.items() if k.startswith("model.")}
    model = make_train_config("cpu", "lacma", sets).model
    model = type(model)(**{**model.to_json(), "cnn_channels": model.cnn_channels,
                           "vocab_size": len(vocab), "image_size": 32,
                           "num_meta_actions": len(meta_actions.get_ma_set("paper").actions)})
    batch = dummy.make_dummy_batch(model, 2, 8, 16, 4, np.random.default_rng(0))
    params = init_params(model, jax.random.PRNGKey(0), batch)
    path = tmp_path_factory.mktemp("tiny_init") / "model_finetune"
    export_model(path, params, model, vocab, "paper", {"recipe": "lacma"})
    return path


PPO_SETS = {"env.num_envs": str(B), "env.window": "4", "env.max_steps": "40",
            "env.reset_slots": str(B), "ppo.unroll_length": "8", "ppo.epochs": "2",
            "ppo.minibatches": "2", "ppo.critic_warmup": "0", "ppo.actor_ramp": "0",
            "ppo.lr": "3e-3", "ppo.value_lr": "3e-3", "checkpoint_every": "100"}


def ppo_config(tiny_store, init, recipe="ppo", **over):
    from train.finetune_ppo import make_config

    sets = {**PPO_SETS, **{k: str(v) for k, v in over.items()}}
    return make_config("cpu", recipe, sets, data=str(tiny_store), init=str(init))


def test_contrastive_weight_zero_removes_its_gradient_exactly(task_env, tiny_init, rl_store):
    """With cl_coef 0 the contrastive projections get exactly no gradient; with 1 they do
    (the term is real and reaches them)."""
    from lacma_mjx.rl.policy import ActorCritic
    from lacma_mjx.rl.ppo import PPO, PPOConfig, init_train_state
    from train.checkpoints import load_model

    env, _, _, _ = task_env
    loaded = load_model(tiny_init)
    ac = ActorCritic(loaded.config)
    grads = {}
    for cl in (0.0, 1.0):
        ppo = PPO(env, ac, PPOConfig(unroll_length=4, epochs=1, minibatches=1, cl_coef=cl,
                                     kl_coef=cl))
        train = init_train_state(ppo, loaded.params, jax.random.PRNGKey(1))
        state = jax.jit(env.reset)(jax.random.PRNGKey(0))
        _, traj = ppo.rollout(train["params"], state, jax.random.PRNGKey(2))
        vs, adv, mask = advantages(traj, 0.95, 0.99)
        seq, acts = ppo.windows(traj)
        envs = jnp.arange(B)
        flat = lambda x: jnp.swapaxes(x, 0, 1).reshape((B * 4,) + x.shape[2:])
        obs = ppo.step_obs(traj, envs, acts)
        batch = {"action": flat(traj["action"]), "logp": flat(traj["logp"]), "adv": flat(adv),
                 "vs": flat(vs), "mask": flat(mask), "obs": obs,
                 "init_logits": ppo._forward(train["params"], seq, envs, obs)["logits"]}
        g, m = jax.jit(jax.grad(ppo.loss, has_aux=True))(train["params"], train["params"], seq,
                                                         envs, batch, jnp.float32(0))
        grads[cl] = g["model"]
        assert ("contrastive_loss" in m) == (cl > 0)
        np.testing.assert_allclose(float(m["ratio_first"]), 1.0, atol=1e-5)
        assert float(m["kl_init"]) == pytest.approx(0.0, abs=1e-6)  # the policy is the init
        if cl:
            # the KL term: KL(init || policy) against other initial logits enters the total
            # with exactly its weight
            far = dict(batch, init_logits=batch["init_logits"] + jax.random.normal(
                jax.random.PRNGKey(5), batch["init_logits"].shape))
            loss = jax.jit(ppo.loss)
            t0, m0 = loss(train["params"], train["params"], seq, envs, far, jnp.float32(0))
            t1, m1 = loss(train["params"], train["params"], seq, envs, far, jnp.float32(0.5))
            assert float(m1["kl_init"]) > 0.01
            assert float(t1 - t0) == pytest.approx(0.5 * float(m1["kl_init"]), rel=1e-4)
    for name in ("frame_proj", "instr_proj", "log_temp"):
        zero = jax.tree_util.tree_leaves(grads[0.0][name])
        one = jax.tree_util.tree_leaves(grads[1.0][name])
        assert all(np.all(np.asarray(x) == 0) for x in zero), name
        assert any(np.any(np.asarray(x) != 0) for x in one), name


def test_resume_reproduces_an_uninterrupted_run_and_ppo_learns(tiny_store, tiny_init, tmp_path,
                                                               tiny_generator):
    """One uninterrupted run; the same cut after 3 updates and resumed ends with identical
    parameters. The run itself is the learning test: from a fresh (near-uniform) policy, PPO
    raises the reward per step by more than 0.1 (it learns to stop paying -0.5 for
    interactions during walks and -0.1 for failed moves)."""
    from train.checkpoints import load_model
    from train.finetune_ppo import finetune
    from train.runs import Interrupted

    updates = 12
    cfg = ppo_config(tiny_store, tiny_init, updates=updates)
    full = finetune(cfg, tmp_path / "full", progress=False, house=tiny_generator.env,
                    evaluate=False)
    hist = full["history"]
    assert [h["update"] for h in hist] == list(range(1, updates + 1))
    before = np.mean([h["reward_per_step"] for h in hist[:2]])
    after = np.mean([h["reward_per_step"] for h in hist[-3:]])
    assert after - before > 0.1, (before, after)

    with pytest.raises(Interrupted):
        finetune(cfg, tmp_path / "cut", progress=False, stop_after_updates=3,
                 house=tiny_generator.env, evaluate=False)
    cut = json.loads((tmp_path / "cut" / "results.json").read_text())
    assert cut["train"]["updates_done"] == 3
    resumed = finetune(cfg, tmp_path / "cut", resume=True, progress=False,
                       house=tiny_generator.env, evaluate=False)
    a = load_model(tmp_path / "full").params
    b = load_model(tmp_path / "cut").params
    for x, y in zip(jax.tree_util.tree_leaves(a), jax.tree_util.tree_leaves(b)):
        np.testing.assert_array_equal(np.asarray(x), np.asarray(y))
    assert [h["reward_per_step"] for h in resumed["history"]] == [
        h["reward_per_step"] for h in hist]
    assert (tmp_path / "full" / "results.md").exists() and (tmp_path / "full" / "curve.png").exists()
    assert (tmp_path / "full" / "model_ppo" / "model.json").exists()


def test_cli_errors_are_named(tiny_store, tiny_init, tmp_path, capsys):
    from train.finetune_ppo import main

    base = ["--data", str(tiny_store), "--out", str(tmp_path), "--no-progress",
            "--compile-cache", ""]
    assert main(base) == 2
    assert "--init is required" in capsys.readouterr().err
    assert main(base + ["--init", str(tmp_path / "nowhere")]) == 2
    assert "no exported model" in capsys.readouterr().err
    assert main(base + ["--init", str(tiny_init), "--set", "ppo.bogus=1"]) == 2
    assert "ppo.bogus" in capsys.readouterr().err
    assert main(base + ["--init", str(tiny_init), "--set", "env.num_envs=3",
                        "--set", "ppo.minibatches=2"]) == 2
    assert "divisible" in capsys.readouterr().err


def test_bad_init_model_and_dataset_without_tasks(tiny_store, tiny_init, tmp_path, capsys):
    import shutil

    from train.checkpoints import export_model, load_model
    from train.finetune_ppo import main

    base = ["--out", str(tmp_path / "runs"), "--no-progress", "--compile-cache", ""]
    # an export whose arrays do not match its own model.json (another model's parameters)
    good = load_model(tiny_init)
    wide = dict(good.params)
    wide["value_of_another_model"] = {"w": np.zeros(3, np.float32)}
    bad = tmp_path / "bad_model"
    export_model(bad, wide, good.config, good.vocab, good.ma_set)
    assert main(base + ["--data", str(tiny_store), "--init", str(bad)]) == 2
    assert "another model structure" in capsys.readouterr().err
    # a store with no train split: no tasks to train on
    store = tmp_path / "store"
    shutil.copytree(tiny_store, store)
    manifest = json.loads((store / "manifest.json").read_text())
    del manifest["splits"]["train"]
    (store / "manifest.json").write_text(json.dumps(manifest))
    assert main(base + ["--data", str(store), "--init", str(tiny_init)]) == 2
    assert "no train episodes" in capsys.readouterr().err
