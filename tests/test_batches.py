"""Training batches from an episode store: frame replay and cache, batch contents, errors.

Uses the session's tiny store (``conftest.tiny_store``: 12 scenes, 32x32 camera, batches of
4, 4 train episodes), copied once for the module because the frame cache is written beside
the store. The cache replays with the generator's own compiled functions
(``Replayer.from_generator``), always in batches of 4, so the env's reset and step compile
once.
"""

from __future__ import annotations

import copy
import json
import pathlib
import shutil
import warnings

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lacma_mjx.data import batches as bt
from lacma_mjx.data import frames as fr
from lacma_mjx.data import generate as gen_mod
from lacma_mjx.data.store import EpisodeStore
from lacma_mjx.data.vocab import GOAL, INSTR, STOP, Vocab, normalize
from lacma_mjx.sim.actions import INTERACTIONS

ROOT = pathlib.Path(__file__).resolve().parents[1]
BS = 4  # replay batch size everywhere (= the tiny generator's batch: one compile)


@pytest.fixture(scope="module")
def gen(tiny_generator):
    assert tiny_generator.cfg.batch == BS
    return tiny_generator


@pytest.fixture(scope="module")
def replayer(gen):
    return fr.Replayer.from_generator(gen)


@pytest.fixture(scope="module")
def store_dir(tmp_path_factory, tiny_store):
    return _copy_store(tiny_store, tmp_path_factory.mktemp("batches") / "ds")


@pytest.fixture(scope="module")
def cache(store_dir, replayer):
    return fr.ensure_frames(store_dir, "train", batch_size=BS, progress=False, replayer=replayer)


@pytest.fixture(scope="module")
def vocab():
    return Vocab.from_grammar()


@pytest.fixture(scope="module")
def ds(store_dir, vocab, cache):
    return bt.ImitationDataset(store_dir, "train", vocab, frames=cache)


def _copy_store(src: pathlib.Path, dst: pathlib.Path, frames: bool = True) -> pathlib.Path:
    shutil.copytree(src, dst, ignore=None if frames else shutil.ignore_patterns("frames"))
    return dst


def _ensure(path, replayer, **kw):
    return fr.ensure_frames(path, "train", batch_size=BS, progress=False, replayer=replayer, **kw)


def _env_frames(gen, ep):
    """Frames of ``ep`` straight from the env (lane 0 of a batch of copies): before every
    step, plus the digests the generator records over T + 1 frames, by hand:
    ``frames_sha256`` over the rgb bytes, ``frames_sha256_all`` over each frame's rgb,
    depth as float16 and class ids as uint8."""
    import hashlib

    n = BS
    key = jnp.stack([jax.random.PRNGKey(ep["reset_seed"])] * n)
    scene = jnp.full((n,), gen.names.index(ep["scene"]), jnp.int32)
    state = gen._reset(scene, key, jnp.asarray([ep["start_pose"]] * n, jnp.float32))
    out = {"rgb": [], "depth": [], "seg": []}
    h, h_all = hashlib.sha256(), hashlib.sha256()
    for a, c in zip(ep["actions"] + [None], ep["targets"] + [None]):
        rgb = np.asarray(state.obs["rgb"])[0]
        depth = np.asarray(state.obs["depth"])[0].astype(np.float16)
        seg = np.asarray(state.obs["class"])[0].astype(np.uint8)
        h.update(rgb.tobytes())
        for arr in (rgb, depth, seg):
            h_all.update(arr.tobytes())
        if a is None:
            break
        out["rgb"].append(rgb)
        out["depth"].append(depth)
        out["seg"].append(seg)
        state = gen._step(state, jnp.asarray([[a, c]] * n, jnp.int32))
    return ({k: np.stack(v) for k, v in out.items()},
            {"frames_sha256": h.hexdigest(), "frames_sha256_all": h_all.hexdigest()})


# ------------------------------------------------------------------------------ frames


def test_cache_layout_and_frames_equal_the_env(store_dir, cache, gen):
    store = EpisodeStore.open(store_dir)
    episodes = store.load_split("train")
    assert len(cache) == 4 and cache.episode_ids == [ep["episode_id"] for ep in episodes]
    total = sum(len(ep["actions"]) for ep in episodes)
    assert cache.rgb.shape == (total, 32, 32, 3) and cache.rgb.dtype == np.uint8
    assert cache.depth.shape == (total, 32, 32) and cache.depth.dtype == np.float16
    assert cache.seg.shape == (total, 32, 32) and cache.seg.dtype == np.uint8
    assert isinstance(cache.rgb, np.memmap)
    index = json.loads((store_dir / "frames" / "train" / "index.json").read_text())
    assert index["key"] == fr.cache_key(store, "train", (32, 32))
    assert index["replay_check"]["mismatched"] == []
    # the longest episode: frame t is what the env shows after t actions
    ep = max(episodes, key=lambda e: len(e["actions"]))
    want, digests = _env_frames(gen, ep)
    assert digests == {f: ep[f] for f in gen_mod.DIGEST_FIELDS}
    got = cache.episode(ep["episode_id"])
    for k in ("rgb", "depth", "seg"):
        np.testing.assert_array_equal(got[k], want[k], err_msg=k)
    assert got["seg"].max() > 0 and len(np.unique(got["rgb"][0].reshape(-1, 3), axis=0)) > 3
    assert not np.array_equal(got["rgb"][0], got["rgb"][-1])
    cache.verify()
    # in-memory render of a single episode (lane padding) agrees too
    rp = fr.Replayer.from_generator(gen)
    assert rp.camera == (32, 32)
    one = rp.render([ep], BS)[0]
    np.testing.assert_array_equal(one["rgb"], want["rgb"])


def test_stale_cache_is_rebuilt_or_refused(store_dir, cache, replayer, tmp_path):
    path = _copy_store(store_dir, tmp_path / "s")
    ipath = path / "frames" / "train" / "index.json"
    index = json.loads(ipath.read_text())
    index["key"]["shards"][0] = "0" * 64  # as if built from another version of the split
    ipath.write_text(json.dumps(index))
    store = EpisodeStore.open(path)
    with pytest.raises(fr.FrameCacheError, match="another store config") as err:
        fr.FrameCache.open(ipath.parent, fr.cache_key(store, "train", (32, 32)))
    assert err.value.reason == "stale" and "shards" in str(err.value)
    with pytest.raises(fr.FrameCacheError, match="another store config"):
        _ensure(path, replayer, on_stale="error")
    with pytest.warns(UserWarning, match="rebuilding"):
        new = _ensure(path, replayer)
    np.testing.assert_array_equal(new.rgb, cache.rgb)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _ensure(path, replayer)  # valid now: opened, not rebuilt


def test_corrupt_cache_is_detected(store_dir, cache, replayer, tmp_path):
    path = _copy_store(store_dir, tmp_path / "s")
    fdir = path / "frames" / "train"
    rgb = fdir / "rgb.npy"
    rgb.write_bytes(rgb.read_bytes()[:-100])  # truncated
    with pytest.raises(fr.FrameCacheError, match="rgb.npy.*truncated") as err:
        _ensure(path, replayer, on_stale="error")
    assert err.value.reason == "corrupt"
    with pytest.warns(UserWarning, match="truncated.*rebuilding"):
        new = _ensure(path, replayer)
    np.testing.assert_array_equal(new.rgb, cache.rgb)
    # a shape that does not fit the index, an unreadable index
    np.save(fdir / "seg.npy", np.zeros((3, 32, 32), np.uint8))
    with pytest.raises(fr.FrameCacheError, match="seg.npy"):
        _ensure(path, replayer, on_stale="error")
    (fdir / "index.json").write_text("{not json")
    with pytest.raises(fr.FrameCacheError, match="unreadable index.json"):
        _ensure(path, replayer, on_stale="error")
    # same-size bit rot: only the full checksum sees it
    with pytest.warns(UserWarning):
        new = _ensure(path, replayer)
    data = bytearray(rgb.read_bytes())
    data[-1] ^= 0xFF
    rgb.write_bytes(bytes(data))
    with pytest.raises(fr.FrameCacheError, match="checksum"):
        fr.FrameCache.open(fdir).verify()


def test_replay_hash_mismatch_names_the_episode(store_dir, replayer, tmp_path):
    path = _copy_store(store_dir, tmp_path / "s", frames=False)
    store = EpisodeStore.open(path)
    shard = store.shards("train")[0]
    eps = [e for e in store.load_split("train") if e["shard"] == shard["index"]]
    eps[0]["frames_sha256"] = "0" * 64
    store.write_shard("train", shard["index"], eps)
    eid = eps[0]["episode_id"]
    with pytest.raises(fr.ReplayMismatchError, match=f"{eid}.*generator's batch size 4") as err:
        _ensure(path, replayer)
    assert err.value.episode_ids == [eid]
    fdir = path / "frames" / "train"
    assert not (fdir / "index.json").exists() and not list(fdir.glob(".*.tmp"))
    with pytest.warns(UserWarning, match=eid):
        c = _ensure(path, replayer, check_hash="warn")
    assert c.index["replay_check"]["mismatched"] == [eid]


def _perturbing_replayer(gen, monkeypatch, episode_id: str, obs_key: str):
    """A replayer whose env renders ``obs_key`` (depth or class) differently for one episode
    from its first step on: +1 (a metre; the next class id) in the lane replaying it, the
    rest of the observation (rgb) untouched. The env steps on from the true state."""
    rp = fr.Replayer.from_generator(gen)
    real_replay, real_step = rp.replay, rp._step
    lane = {"i": -1}
    true_state = {}  # id of a perturbed state -> the env's own

    def replay(chunk, bs, write):
        ids = [ep["episode_id"] for ep in chunk]
        lane["i"] = ids.index(episode_id) if episode_id in ids else -1
        return real_replay(chunk, bs, write)

    def step(state, action):
        state = real_step(true_state.pop(id(state), state), action)
        if lane["i"] < 0:
            return state
        bumped = state.replace(obs={**state.obs, obs_key: state.obs[obs_key].at[
            lane["i"]].add(1)})
        true_state[id(bumped)] = state
        return bumped

    monkeypatch.setattr(rp, "replay", replay)
    monkeypatch.setattr(rp, "_step", step)
    return rp


@pytest.mark.parametrize("obs_key", ["depth", "class"])
def test_replay_with_other_depth_or_seg_but_the_same_rgb_is_refused(store_dir, gen, cache,
                                                                    tmp_path, monkeypatch,
                                                                    obs_key):
    """The model reads depth and segmentation too: a replay that renders the same rgb but
    other depth (or classes) for one episode is refused, naming that episode and saying that
    its rgb is the same; nothing is cached."""
    path = _copy_store(store_dir, tmp_path / "s", frames=False)
    episodes = EpisodeStore.open(path).load_split("train")
    ep = max(episodes, key=lambda e: len(e["actions"]))  # T >= 2: its frame 1 is bumped
    eid = ep["episode_id"]
    rp = _perturbing_replayer(gen, monkeypatch, eid, obs_key)
    with pytest.raises(fr.ReplayMismatchError, match=f"{eid}.*depth or seg differs, rgb is "
                                                     f"the same") as err:
        _ensure(path, rp)
    assert err.value.episode_ids == [eid]
    assert err.value.differs == {eid: ["frames_sha256_all"]}
    fdir = path / "frames" / "train"
    assert not (fdir / "index.json").exists()
    # kept with "warn": rgb as the generator saw it, the other array not
    with pytest.warns(UserWarning, match=eid):
        c = _ensure(path, rp, check_hash="warn")
    assert c.index["replay_check"]["mismatched"] == [eid]
    np.testing.assert_array_equal(c.rgb, cache.rgb)
    name = "depth" if obs_key == "depth" else "seg"
    assert not np.array_equal(getattr(c, name), getattr(cache, name))


def test_a_store_with_rgb_only_digests_is_checked_on_rgb_with_a_warning(store_dir, gen, cache,
                                                                         tmp_path,
                                                                         monkeypatch):
    """Stores made before depth and seg were hashed have ``frames_sha256`` (rgb) only: they
    still build, checked on rgb, with a warning that depth and seg are not checked; the
    index lists them. A replay with other rgb is still refused."""
    path = _copy_store(store_dir, tmp_path / "s", frames=False)
    store = EpisodeStore.open(path)
    for shard in store.shards("train"):
        eps = [e for e in store.load_split("train") if e["shard"] == shard["index"]]
        for e in eps:
            del e["frames_sha256_all"]
        store.write_shard("train", shard["index"], eps)
    ids = [e["episode_id"] for e in store.load_split("train")]
    rp = _perturbing_replayer(gen, monkeypatch, ids[0], "depth")
    with pytest.warns(UserWarning, match="only the rgb digest frames_sha256"):
        c = _ensure(path, rp)
    assert c.index["replay_check"]["rgb_only"] == ids
    assert c.index["replay_check"]["mismatched"] == []
    np.testing.assert_array_equal(c.rgb, cache.rgb)
    eps = store.load_split("train")
    shard = store.shards("train")[0]
    eps = [e for e in eps if e["shard"] == shard["index"]]
    eps[0]["frames_sha256"] = "0" * 64
    store.write_shard("train", shard["index"], eps)
    shutil.rmtree(path / "frames")
    with pytest.warns(UserWarning, match="only the rgb digest"), \
            pytest.raises(fr.ReplayMismatchError, match="rgb differs") as err:
        _ensure(path, rp)
    assert err.value.episode_ids == [eps[0]["episode_id"]]


def test_mismatch_is_retried_at_the_generator_batch(store_dir, cache, replayer, tmp_path,
                                                    monkeypatch):
    """A digest that differs at one batch size (XLA rounding) is replayed again at the
    generator's; the retry's frames are kept and the index says which were retried."""
    path = _copy_store(store_dir, tmp_path / "s", frames=False)
    real = replayer.replay

    def flaky(chunk, bs, write):
        digests = real(chunk, BS, write)  # same compiled shape; "bs" only tags the pass
        if bs != 2:
            return digests
        return [{k: "bad" + v[3:] for k, v in digests[0].items()}] + digests[1:]

    monkeypatch.setattr(replayer, "replay", flaky)
    c = fr.build_frames(EpisodeStore.open(path), "train", batch_size=2, retry_batch_size=BS,
                        progress=False, replayer=replayer)
    check = c.index["replay_check"]
    assert len(check["retried"]) == 2 and check["mismatched"] == []
    np.testing.assert_array_equal(c.rgb, cache.rgb)
    assert fr.generation_batch(EpisodeStore.open(path)) == BS


def test_interrupted_build_leaves_no_cache(store_dir, cache, replayer, tmp_path, monkeypatch):
    path = _copy_store(store_dir, tmp_path / "s")
    fdir = path / "frames" / "train"
    junk = fdir / ".rgb.npy.abc123.tmp"
    junk.write_bytes(b"half a file")
    assert len(_ensure(path, replayer, on_stale="error")) == 4  # leftovers are ignored

    def boom(*a, **k):
        raise KeyboardInterrupt

    monkeypatch.setattr(replayer, "replay", boom)
    with pytest.raises(KeyboardInterrupt):
        fr.build_frames(EpisodeStore.open(path), "train", batch_size=BS, progress=False,
                        replayer=replayer)
    monkeypatch.undo()
    assert not list(fdir.glob(".*.tmp"))  # its own temp files and the old leftover are gone
    with pytest.raises(fr.FrameCacheError, match="no index.json") as err:
        fr.FrameCache.open(fdir)
    assert err.value.reason == "missing"
    np.testing.assert_array_equal(_ensure(path, replayer, on_stale="error").rgb, cache.rgb)


# ------------------------------------------------------------------------------ batches


def test_batch_contents_match_a_hand_checked_episode(ds, vocab, gen, store_dir):
    episodes = EpisodeStore.open(store_dir).load_split("train")
    longest = max(range(4), key=lambda i: len(episodes[i]["actions"]))
    short = min(range(4), key=lambda i: len(episodes[i]["actions"]))
    i0 = ds.samples.index((short, 0))
    i1 = ds.samples.index((longest, 1))
    batch = ds.collate([i0, i1])
    assert set(batch) == set(bt.BATCH_KEYS)
    for k, (dtype, _) in bt.BATCH_KEYS.items():
        assert batch[k].dtype == dtype, k
    B, L = batch["lang"].shape
    T, S = batch["actions"].shape[1], batch["instr_index"].shape[1]
    assert B == 2 and L % 16 == 0 and T % 16 == 0 and S % 4 == 0
    assert batch["rgb"].shape == (2, T, 32, 32, 3) and batch["seg"].shape == (2, T, 32, 32)
    for b, (e, k) in enumerate([(short, 0), (longest, 1)]):
        ep, ann = episodes[e], episodes[e]["annotations"][k]
        n, s = len(ep["actions"]), len(ep["subgoals"])
        # language: goal, <<goal>>, each instruction then <<instr>>, <<stop>>; pad after
        m = int(batch["lang_mask"][b].sum())
        assert batch["lang_mask"][b, :m].all() and (batch["lang"][b, m:] == vocab.pad_id).all()
        text = " ".join(vocab.decode(batch["lang"][b, :m]))
        want = " ".join(normalize(ann["goal"]) + [GOAL]
                        + [w for ins in ann["instructions"] for w in normalize(ins) + [INSTR]]
                        + [STOP])
        assert text == want
        assert text.startswith(" ".join(normalize(ann["goal"])) + " <<goal>> ")
        assert "<<unk>>" not in text
        # <<instr>> of sub-goal j closes instruction j's words
        idx = batch["instr_index"][b]
        assert batch["instr_mask"][b].tolist() == [True] * s + [False] * (S - s)
        assert (idx[s:] == 0).all()
        prev = vocab.decode(batch["lang"][b, :m]).index(GOAL)
        for j in range(s):
            assert vocab.decode([batch["lang"][b, idx[j]]]) == [INSTR]
            seg = vocab.decode(batch["lang"][b, prev + 1: idx[j]])
            assert seg == normalize(ann["instructions"][j]), j
            prev = idx[j]
        assert vocab.decode([batch["lang"][b, m - 1]]) == [STOP] and idx[s - 1] == m - 2
        # per-step fields
        assert batch["length"][b] == n and batch["num_subgoals"][b] == s
        assert batch["task_index"][b] == e
        assert batch["step_mask"][b].tolist() == [True] * n + [False] * (T - n)
        assert batch["actions"][b, :n].tolist() == ep["actions"]
        assert batch["actions"][b, n - 1] == 12
        assert batch["targets"][b, :n].tolist() == ep["targets"]
        assert batch["interact"][b, :n].tolist() == [a in INTERACTIONS for a in ep["actions"]]
        assert batch["interact"][b].sum() == sum(5 <= a <= 11 for a in ep["actions"]) > 0
        lab = ep["meta_actions"]["paper"]
        assert batch["ma_labels"][b, :n].tolist() == lab["labels"]
        assert batch["ma_labels"][b, n - 1] == -1 and 0 <= batch["ma_labels"][b, :n - 1].min()
        assert batch["ma_labels"][b, :n - 1].max() < 10
        assert batch["ma_boundary"][b, :n].tolist() == [float(x) for x in lab["boundaries"]]
        assert batch["ma_boundary"][b, 0] == 1.0
        assert batch["subgoal"][b, :n].tolist() == ep["subgoal_index"]
        assert batch["subgoal"][b, n - 1] == s - 1  # the final Stop: the last sub-goal
        np.testing.assert_allclose(batch["progress"][b, :n], np.arange(1, n + 1) / n, rtol=1e-6)
        assert batch["progress"][b, n - 1] == 1.0
        assert batch["progress"][b, 0] == np.float32(1 / n)
        np.testing.assert_allclose(batch["subgoal_progress"][b, :n],
                                   (np.asarray(ep["subgoal_index"]) + 1) / s, rtol=1e-6)
        assert batch["subgoal_progress"][b, n - 1] == 1.0
        # padding
        for key, pad in [("actions", 0), ("targets", 0), ("interact", 0), ("ma_labels", -1),
                         ("ma_boundary", 0), ("subgoal", 0), ("progress", 0),
                         ("subgoal_progress", 0)]:
            assert (batch[key][b, n:] == pad).all(), key
        for key in ("rgb", "depth", "seg"):
            assert not batch[key][b, n:].any(), key
    # frames: frame t of the batch is the env's after replaying t actions
    want, _ = _env_frames(gen, episodes[longest])
    n = len(episodes[longest]["actions"])
    for key in ("rgb", "depth", "seg"):
        np.testing.assert_array_equal(batch[key][1, :n], want[key], err_msg=key)


def test_batches_are_deterministic_and_cover_each_sample_once(ds):
    assert len(ds) == 12  # 4 episodes x 3 training annotations
    assert ds.num_batches(5) == 3 and ds.num_batches(5, drop_last=True) == 2
    a = list(ds.iter_batches(5, seed=3, epoch=0))
    b = list(ds.iter_batches(5, seed=3, epoch=0))
    assert len(a) == 3 and [x["lang"].shape[0] for x in a] == [5, 5, 2]
    for x, y in zip(a, b):
        assert x.keys() == y.keys()
        for k in x:
            np.testing.assert_array_equal(x[k], y[k], err_msg=k)
    idx = ds.batch_indices(5, seed=3, epoch=0)
    assert sorted(np.concatenate(idx).tolist()) == list(range(12))
    assert [ds.samples[i][0] for i in idx[0]] == a[0]["task_index"].tolist()
    assert len(ds.batch_indices(5, seed=3, epoch=0, drop_last=True)) == 2
    e1 = np.concatenate(ds.batch_indices(5, seed=3, epoch=1))
    assert sorted(e1.tolist()) == list(range(12))
    assert e1.tolist() != np.concatenate(idx).tolist()
    seed4 = np.concatenate(ds.batch_indices(5, seed=4, epoch=0))
    assert seed4.tolist() != np.concatenate(idx).tolist()
    plain = np.concatenate(ds.batch_indices(5, seed=3, epoch=0, shuffle=False))
    assert plain.tolist() == list(range(12))
    # one shape for the whole epoch with fixed_shape
    shapes = {x["rgb"].shape[1:] + x["lang"].shape[1:] + x["instr_index"].shape[1:]
              for x in ds.iter_batches(5, seed=0, epoch=0, fixed_shape=True)}
    assert len(shapes) == 1
    with pytest.raises(ValueError, match="batch_size"):
        ds.num_batches(0)


# ------------------------------------------------------------------------ length buckets


def _ladders(ds):
    """The default ladder (T multiples of 16) and one rung per distinct episode length (the
    tiny store's episodes may share a T bucket; this one always has several rungs)."""
    lengths = sorted(set(ds.sample_sizes()["T"].tolist()))
    return {"default": bt.bucket_shapes([ds]), "per_length": bt.bucket_shapes([ds],
                                                                               t_sizes=lengths)}


def test_bucket_ladder_grows_and_tops_out_at_the_one_shape_size(ds):
    sizes = ds.sample_sizes()
    assert {k: v.shape for k, v in sizes.items()} == {k: (len(ds),) for k in "TLS"}
    for name, shapes in _ladders(ds).items():
        arr = np.asarray([[x["T"], x["L"], x["S"]] for x in shapes])
        assert (np.diff(arr, axis=0) >= 0).all() and (np.diff(arr[:, 0]) > 0).all(), name
        assert shapes[-1]["L"] == ds.max_sizes["L"] and shapes[-1]["S"] == ds.max_sizes["S"]
        assert shapes[-1]["T"] == (ds.max_sizes["T"] if name == "default" else sizes["T"].max())
        # every rung is some sample's smallest, and every sample fits its rung
        rungs = ds.sample_rungs(shapes)
        assert sorted(set(rungs.tolist())) == list(range(len(shapes)))
        for i, r in enumerate(rungs):
            assert all(shapes[r][k] >= sizes[k][i] for k in "TLS")
            assert r == 0 or shapes[r - 1]["T"] < sizes["T"][i]
    assert len(_ladders(ds)["per_length"]) == len(set(sizes["T"].tolist())) > 1
    assert [x["T"] for x in _ladders(ds)["default"]] == sorted(
        {bt.bucket(t, bt.T_BUCKET) for t in sizes["T"].tolist()})
    with pytest.raises(ValueError, match="below the longest episode"):
        bt.bucket_shapes([ds], t_sizes=[int(sizes["T"].max()) - 1])
    with pytest.raises(ValueError, match="grow in T, L and S"):
        ds.sample_rungs([{"T": 96, "L": 64, "S": 8}, {"T": 112, "L": 48, "S": 8}])
    with pytest.raises(bt.BatchError, match="fits no batch shape"):
        ds.sample_rungs([{"T": 16, "L": 16, "S": 4}])


def test_a_capped_ladder_keeps_the_sizes_that_pad_least(ds):
    """``max_shapes`` keeps the k candidate T sizes (the largest always) that pad the fewest
    steps in all: checked against every subset."""
    import itertools

    t = ds.sample_sizes()["T"]
    lengths = sorted(set(t.tolist()))
    full = bt.bucket_shapes([ds], t_sizes=lengths)
    assert bt.bucket_shapes([ds], t_sizes=lengths, max_shapes=len(lengths)) == full
    for k in range(1, len(lengths)):
        capped = bt.bucket_shapes([ds], t_sizes=lengths, max_shapes=k)
        assert len(capped) == k and capped[-1] == full[-1]
        sizes = [x["T"] for x in capped]

        def cost(ladder):
            return int(np.asarray(ladder)[np.searchsorted(ladder, t)].sum())

        best = min(cost(sorted(sub) + [lengths[-1]])
                   for sub in itertools.combinations(lengths[:-1], k - 1))
        assert cost(sizes) == best, (k, sizes)
        for i, r in enumerate(ds.sample_rungs(capped)):  # each sample: the smallest that fits
            assert capped[r]["T"] == min(x for x in sizes if x >= t[i])
    assert bt.bucket_shapes([ds], max_shapes=1) == [dict(ds.max_sizes)]  # one shape
    with pytest.raises(ValueError, match="max_shapes"):
        bt.bucket_shapes([ds], max_shapes=0)


@pytest.mark.parametrize("ladder", ["default", "per_length"])
@pytest.mark.parametrize("pool_batches", [bt.POOL_BATCHES, 1])
def test_length_buckets_visit_every_sample_once_in_a_seeded_order(ds, ladder, pool_batches):
    shapes = _ladders(ds)[ladder]
    kw = dict(pool_batches=pool_batches)

    def order(seed, epoch, **more):
        return ds.bucketed_batch_indices(5, shapes, seed=seed, epoch=epoch, **kw, **more)

    a = order(3, 0)
    assert len(a) == ds.num_batches(5) == 3 and sorted(len(x) for x in a) == [2, 5, 5]
    assert sorted(np.concatenate(a).tolist()) == list(range(len(ds)))
    assert [x.tolist() for x in order(3, 0)] == [x.tolist() for x in a]  # pure (seed, epoch)
    for other in (order(3, 1), order(4, 0)):
        assert sorted(np.concatenate(other).tolist()) == list(range(len(ds)))
        assert np.concatenate(other).tolist() != np.concatenate(a).tolist()
    plain = order(3, 0, shuffle=False)
    assert sorted(np.concatenate(plain).tolist()) == list(range(len(ds)))
    assert [x.tolist() for x in plain] == [x.tolist() for x in order(9, 5, shuffle=False)]
    rungs = ds.sample_rungs(shapes)
    if pool_batches == 1:
        # a pool of one batch: the batches are fixed_batches' (each sorted by rung), reordered
        fixed = ds.batch_indices(5, seed=3, epoch=0)
        assert sorted(sorted(x.tolist()) for x in a) == sorted(sorted(x.tolist()) for x in fixed)
    else:
        # one pool holds the epoch: sorted by rung, so at most (rungs - 1) batches straddle two
        # rungs, and the store-order epoch reads as a non-decreasing rung sequence
        mixed = sum(len(set(rungs[x].tolist())) > 1 for x in a)
        assert mixed <= len(shapes) - 1
        assert (np.diff(rungs[np.concatenate(plain)]) >= 0).all()
    # the batches over several epochs differ in composition, not only in order
    comps = {tuple(sorted(tuple(sorted(x.tolist())) for x in order(3, e))) for e in range(6)}
    assert len(comps) > 1


@pytest.mark.parametrize("ladder", ["default", "per_length"])
def test_each_bucketed_batch_has_the_smallest_shape_that_holds_it(ds, ladder):
    shapes = _ladders(ds)[ladder]
    sizes = ds.sample_sizes()
    idx = ds.bucketed_batch_indices(5, shapes, seed=1, epoch=2)
    batches = list(ds.bucketed_batches(5, shapes, seed=1, epoch=2))
    seen = set()
    for ix, batch in zip(idx, batches, strict=True):
        n = len(ix)
        B, T = batch["actions"].shape
        L, S = batch["lang"].shape[1], batch["instr_index"].shape[1]
        seen.add((T, L, S))
        assert B == 5 and batch["rgb"].shape[:2] == (5, T)
        assert {"T": T, "L": L, "S": S} in shapes
        longest = int(sizes["T"][ix].max())
        assert T == min(x["T"] for x in shapes if x["T"] >= longest)
        assert L >= sizes["L"][ix].max() and S >= sizes["S"][ix].max()
        # no real step, token or sub-goal is cut: each row is the sample's own batch, padded
        assert batch["step_mask"][:n].sum(1).tolist() == sizes["T"][ix].tolist()
        assert batch["lang_mask"][:n].sum(1).tolist() == sizes["L"][ix].tolist()
        assert batch["instr_mask"][:n].sum(1).tolist() == sizes["S"][ix].tolist()
        for b, i in enumerate(ix):
            one = ds.collate([i])
            t, ll, ss = int(sizes["T"][i]), int(sizes["L"][i]), int(sizes["S"][i])
            for k, (_, dims) in bt.BATCH_KEYS.items():
                cut = tuple(slice(None, {"T": t, "L": ll, "S": ss}.get(d)) for d in dims[1:])
                np.testing.assert_array_equal(batch[k][b][cut], one[k][0][cut], err_msg=k)
        assert not batch["step_mask"][n:].any() and not batch["instr_mask"][n:].any()
    if ladder == "per_length":
        assert len(seen) > 1  # the epoch really used several shapes
    # start= skips batches without changing the rest (what a resumed epoch reads)
    tail = list(ds.bucketed_batches(5, shapes, seed=1, epoch=2, start=1))
    assert len(tail) == 2
    for x, y in zip(tail, batches[1:]):
        for k in x:
            np.testing.assert_array_equal(x[k], y[k], err_msg=k)
    fixed = list(ds.fixed_batches(5, ds.max_sizes, seed=1, epoch=2))
    for x, y in zip(list(ds.fixed_batches(5, ds.max_sizes, seed=1, epoch=2, start=2)),
                    fixed[2:], strict=True):
        np.testing.assert_array_equal(x["rgb"], y["rgb"])


def _tiny_model(vocab):
    """A tiny LACMA model (contrastive + MA head + Gumbel conditioning) for the 32x32 store."""
    import dataclasses

    from conftest import TINY_MODEL_SETS
    from train.configs import make_config

    cfg = make_config("cpu", "lacma", dict(TINY_MODEL_SETS))
    return dataclasses.replace(cfg.model, vocab_size=len(vocab), image_size=32)


def test_a_sample_gives_the_same_outputs_loss_and_gradients_in_any_padding(ds, vocab):
    """The padding invariance length buckets rely on: a sample padded to its bucket and the
    same sample padded to the one-shape maximum give the same per-step outputs, loss, metrics
    and parameter gradients (float tolerance); so does a bucketed batch (with its masked
    filler rows) against the same rows padded to the maximum. Deterministic mode (no dropout,
    the argmax meta-action): at training the dropout and Gumbel draws take the padded shape,
    so they differ between paddings as they differ between steps."""
    from lacma_mjx.model import LacmaModel, LossWeights, compute_losses, init_params

    opts = {"xla_backend_optimization_level": 0, "xla_cpu_use_fusion_emitters": False}
    model = LacmaModel(_tiny_model(vocab))
    weights = LossWeights(action=1.0, object=1.0, ma=1.0, boundary=1.0, progress=0.1,
                          contrastive=1.0)

    @jax.jit
    def run(params, batch):
        def loss(p):
            out = model.apply({"params": p}, batch, train=False)
            total, metrics = compute_losses(out, batch, weights)
            return total, (out, metrics)
        return jax.value_and_grad(loss, has_aux=True)(params)

    sizes = ds.sample_sizes()
    short = int(np.argmin(sizes["T"]))
    own = ds.collate([short])  # padded to its own bucket
    big = ds.collate([short], sizes=ds.max_sizes)
    assert own["actions"].shape[1] < big["actions"].shape[1]
    params = init_params(model.cfg, jax.random.PRNGKey(0), own, compiler_options=opts)
    shapes = bt.bucket_shapes([ds])
    idx = ds.bucketed_batch_indices(4, shapes, seed=0, epoch=0)
    pick = min(range(len(idx)), key=lambda j: (sizes["T"][idx[j]].max(), len(idx[j])))
    bucketed = next(ds.bucketed_batches(4, shapes, seed=0, epoch=0, start=pick))
    padded = ds._full_batch(idx[pick], 4, ds.max_sizes)
    assert bucketed["actions"].shape[1] < padded["actions"].shape[1]
    for a, b in [(own, big), (bucketed, padded)]:
        (la, (oa, ma)), ga = jax.device_get(run(params, a))
        (lb, (ob, mb)), gb = jax.device_get(run(params, b))
        np.testing.assert_allclose(la, lb, rtol=1e-5)
        assert ma.keys() == mb.keys() and float(la) > 0
        for k in ma:
            np.testing.assert_allclose(ma[k], mb[k], rtol=1e-5, atol=1e-6, err_msg=k)
        mask = a["step_mask"]
        t = mask.shape[1]
        for k, v in oa.items():
            if k == "instr_proj":
                np.testing.assert_allclose(v[a["instr_mask"]], ob[k][:, :v.shape[1]][
                    a["instr_mask"]], rtol=1e-4, atol=1e-5, err_msg=k)
            elif np.ndim(v) >= 2 and v.shape[1] == t:  # per-step outputs, on real steps
                np.testing.assert_allclose(v[mask], ob[k][:, :t][mask], rtol=1e-4, atol=1e-5,
                                           err_msg=k)
            else:
                np.testing.assert_allclose(v, ob[k], rtol=1e-5, err_msg=k)
        flat_a = jax.tree_util.tree_leaves_with_path(ga)
        flat_b = jax.tree_util.tree_leaves(gb)
        # absolute slack relative to the largest gradient: leaves whose true gradient is 0
        # (attention key biases: softmax ignores them) hold float noise of either sign
        scale = max(float(np.abs(x).max()) for _, x in flat_a)
        assert scale > 0
        for (path, x), y in zip(flat_a, flat_b, strict=True):
            np.testing.assert_allclose(x, y, rtol=1e-4, atol=1e-6 * scale,
                                       err_msg=jax.tree_util.keystr(path))


def test_annotation_modes(store_dir, vocab, cache):
    episodes = EpisodeStore.open(store_dir).load_split("train")
    held = bt.ImitationDataset(store_dir, "train", vocab, annotations="held_out", frames=cache)
    assert len(held) == 4
    for e, k in held.samples:
        assert episodes[e]["annotations"][k]["held_out"]
    first = bt.ImitationDataset(store_dir, "train", None, annotations="first", frames=cache)
    assert first.samples == [(i, 0) for i in range(4)]
    train = bt.ImitationDataset(store_dir, "train", vocab, frames=cache)
    assert all(not episodes[e]["annotations"][k]["held_out"] for e, k in train.samples)
    with pytest.raises(ValueError, match="annotations must be one of"):
        bt.ImitationDataset(store_dir, "train", vocab, annotations="all", frames=cache)


def test_vocab_mismatch_is_refused(store_dir, cache):
    other = Vocab.from_words(["apple", "pick", "up"])
    with pytest.raises(bt.BatchError, match="vocabulary"):
        bt.ImitationDataset(store_dir, "train", other, frames=cache)


def test_bad_episodes_are_named(store_dir, vocab, cache):
    episodes = EpisodeStore.open(store_dir).load_split("train")
    eid = episodes[1]["episode_id"]

    def make(tamper=None, **kw):
        eps = copy.deepcopy(episodes)
        if tamper:
            tamper(eps[1])
        return bt.ImitationDataset.from_episodes(eps, cache, vocab, **kw)

    assert len(make()) == 12
    first_id = episodes[0]["episode_id"]
    with pytest.raises(bt.BatchError, match=f"{first_id}.*'nope'.*lacma_code"):
        make(ma_set="nope")
    assert len(make(ma_set="lacma_code")) == 12

    def drop_set(ep):
        del ep["meta_actions"]["paper"]

    with pytest.raises(bt.BatchError, match=f"{eid}.*no meta-action labels of set 'paper'"):
        make(drop_set)

    def bad_subgoal(ep):
        ep["subgoal_index"][-1] = len(ep["subgoals"])

    with pytest.raises(bt.BatchError, match=f"{eid}.*subgoal_index out of range"):
        make(bad_subgoal)

    def fewer_instructions(ep):
        ep["annotations"][2]["instructions"].pop()

    with pytest.raises(bt.BatchError, match=f"{eid}' annotation 2: .* instructions for"):
        make(fewer_instructions)

    def renamed(ep):
        ep["episode_id"] = "not-in-cache"

    with pytest.raises(bt.BatchError, match="not-in-cache.*no frames"):
        make(renamed)

    def longer(ep):
        for key in ("actions", "targets", "subgoal_index"):
            ep[key].insert(0, ep[key][0] if key == "subgoal_index" else 0)
        for lab in ep["meta_actions"].values():
            lab["labels"].insert(0, 0)
            lab["boundaries"].insert(0, 1)

    with pytest.raises(bt.BatchError, match=f"{eid}.*frame cache holds"):
        make(longer)

    def all_held_out(ep):
        for a in ep["annotations"]:
            a["held_out"] = True

    with pytest.raises(bt.BatchError, match=f"{eid}.*no training annotation"):
        make(all_held_out)


def test_docs_table_matches_the_code():
    """docs/TRAINING_DATA.md's batch table lists exactly BATCH_KEYS (dtype and shape)."""
    import re

    text = (ROOT / "docs" / "TRAINING_DATA.md").read_text()
    section = text.split("## Training batches", 1)[1]
    rows = re.findall(r"^\| `(\w+)` \| (\w+) \| \[([^\]]*)\] \|", section, re.M)
    doc = {k: (dt, tuple(d.strip() for d in dims.split(","))) for k, dt, dims in rows}
    code = {k: (dt.name, dims) for k, (dt, dims) in bt.BATCH_KEYS.items()}
    assert doc == code
