"""Episode store: round trips, determinism, manifest, resume rules, corruption, validation,
atomicity. Pure Python on tmp directories; no simulator."""

from __future__ import annotations

import copy
import gzip
import hashlib
import json
import os
import pathlib

import numpy as np
import pytest

from lacma_mjx import utils
from lacma_mjx.data import store as store_mod
from lacma_mjx.data.store import EpisodeStore, StoreError, config_hash, validate_episode
from lacma_mjx.scenes import catalog
from lacma_mjx.sim.actions import Action
from lacma_mjx.tasks.spec import Subgoal, TaskSpec

CONFIG = {"scenes": ["kitchen_000"], "episodes_per_shard": 2, "seed": 7, "camera": {"w": 64}}
APPLE, FRIDGE = catalog.class_id("Apple"), catalog.class_id("Fridge")


def make_episode(eid: str = "ep0", split: str = "train", **changes) -> dict:
    """A small valid pick-and-place episode: walk, pick the apple, walk, open, put."""
    task = TaskSpec(
        "pick_and_place_simple",
        "kitchen_000",
        "Apple",
        parent="Fridge",
        objects=(20,),
        parent_entity=3,
    )
    subgoals = [
        Subgoal("GotoLocation", "CounterTop", entity=0),
        Subgoal("PickupObject", "Apple", entity=20),
        Subgoal("GotoLocation", "Fridge", entity=3),
        Subgoal("PutObject", "Apple", receptacle="Fridge", entity=20, receptacle_entity=3),
    ]
    actions = [
        Action.MOVE_AHEAD,
        Action.ROTATE_LEFT,
        Action.PICKUP,
        Action.MOVE_AHEAD,
        Action.OPEN,
        Action.PUT,
        Action.STOP,
    ]
    ep = {
        "episode_id": eid,
        "split": split,
        "scene": "kitchen_000",
        "task": task.to_json(),
        "reset_seed": 123,
        "start_pose": [1.25, 2.5, 90.0],
        "actions": [int(a) for a in actions],
        "targets": [0, 0, APPLE, 0, FRIDGE, FRIDGE, 0],
        "subgoal_index": [0, 0, 1, 2, 3, 3, 3],
        "subgoals": [sg.to_json() for sg in subgoals],
        "meta_actions": {
            "lacma": {"labels": [0, 0, 1, 0, 2, 2, 3], "boundaries": [1, 0, 1, 1, 1, 0, 1]}
        },
        "annotations": [
            {
                "goal": "Put an apple in the fridge.",
                "instructions": [
                    "Go to the counter.",
                    "Pick up the apple.",
                    "Go to the fridge.",
                    "Put the apple in the fridge.",
                ],
                "template_ids": [3, 1, 4, 1, 5],
                "held_out": False,
            }
        ],
        "goal_conditions": [1, 1],
        "success": True,
        "extra_field": {"kept": "as is"},
    }
    ep.update(changes)
    return ep


def shard_eps(split: str, index: int, n: int = 2) -> list[dict]:
    return [
        make_episode(f"{split}-{index}-{i}", split, reset_seed=100 * index + i) for i in range(n)
    ]


def snapshot(root: pathlib.Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(root)): p.read_bytes() for p in sorted(root.rglob("*")) if p.is_file()
    }


@pytest.fixture
def filled(tmp_path) -> EpisodeStore:
    """A store with 2 splits x 2 shards x 2 episodes."""
    st = EpisodeStore.create(tmp_path / "ds", CONFIG, vocab_fingerprint="vocab-abc")
    for split in ("train", "valid_seen"):
        for index in (0, 1):
            st.write_shard(split, index, shard_eps(split, index))
    return st


# ---------------------------------------------------------------- round trip / manifest


def test_round_trip(filled):
    again = EpisodeStore.open(filled.root)
    assert again.splits() == ["train", "valid_seen"]
    for split in again.splits():
        expected = shard_eps(split, 0) + shard_eps(split, 1)
        assert again.load_split(split) == expected
        assert list(again.iter_episodes(split)) == expected
        assert again.num_episodes(split) == 4
        assert [s["index"] for s in again.shards(split)] == [0, 1]
        assert all(again.has_shard(split, i) for i in (0, 1))
        assert not again.has_shard(split, 2)
    assert again.verify() == {"train": 4, "valid_seen": 4}
    assert again.config == CONFIG
    # Episodes parse back into the dataclasses they came from.
    ep = again.load_split("train")[0]
    assert TaskSpec.from_json(ep["task"]).objects == (20,)
    assert Subgoal.from_json(ep["subgoals"][3]).receptacle == "Fridge"


def test_shard_bytes_are_deterministic(tmp_path):
    eps = shard_eps("train", 0)
    reordered = [dict(reversed(list(ep.items()))) for ep in eps]  # key order must not matter
    a = EpisodeStore.create(tmp_path / "a", CONFIG)
    b = EpisodeStore.create(tmp_path / "b", CONFIG)
    ea = a.write_shard("train", 0, eps)
    eb = b.write_shard("train", 0, reordered)
    fa, fb = (s.root / "train" / "shard_00000.jsonl.gz" for s in (a, b))
    assert fa.read_bytes() == fb.read_bytes()
    assert ea["sha256"] == eb["sha256"]
    assert store_mod.encode_shard(eps) == fa.read_bytes()
    assert gzip.decompress(fa.read_bytes()).decode().count("\n") == 2


def test_manifest_contents(filled):
    m = json.loads((filled.root / "manifest.json").read_text())
    assert m["format"] == "lacma_mjx.episodes" and m["format_version"] == 1
    assert m["config"] == CONFIG and m["config_hash"] == config_hash(CONFIG)
    canon = json.dumps(CONFIG, sort_keys=True, separators=(",", ":"))
    assert m["config_hash"] == hashlib.sha256(canon.encode()).hexdigest()
    assert set(m["versions"]) == {"lacma_mjx", "mujoco", "jax", "python"}
    assert all(isinstance(v, str) and v for v in m["versions"].values())
    assert m["vocab_fingerprint"] == "vocab-abc"
    assert m["created"] <= m["updated"]
    for split in ("train", "valid_seen"):
        info = m["splits"][split]
        assert info["episodes"] == 4
        for i, s in enumerate(info["shards"]):
            assert s["file"] == f"{split}/shard_{i:05d}.jsonl.gz"
            assert s["index"] == i and s["episodes"] == 2
            data = (filled.root / s["file"]).read_bytes()
            assert s["sha256"] == hashlib.sha256(data).hexdigest()


def test_new_store_writes_manifest_at_once(tmp_path):
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    assert EpisodeStore.open(st.root).splits() == []
    assert st.verify() == {}


def test_rewriting_an_index_replaces_it(filled):
    filled.write_shard("train", 1, shard_eps("train", 1, n=3))
    assert filled.num_episodes("train") == 5
    assert [s["episodes"] for s in filled.shards("train")] == [2, 3]
    assert EpisodeStore.open(filled.root).verify()["train"] == 5


def test_numpy_values_are_stored_as_plain_json(tmp_path):
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    ep = make_episode()
    ep["actions"] = np.asarray(ep["actions"], np.int32)
    ep["targets"] = [np.int64(t) for t in ep["targets"]]
    ep["start_pose"] = np.asarray(ep["start_pose"], np.float32)
    ep["reset_seed"] = np.int64(123)
    st.write_shard("train", 0, [ep])
    assert st.load_split("train") == [make_episode()]


def test_empty_shard_is_allowed(tmp_path):
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    st.write_shard("train", 0, [])
    assert st.has_shard("train", 0) and st.load_split("train") == []


# --------------------------------------------------------------------------- resume


def test_resume_with_same_config_keeps_shards(filled):
    before = snapshot(filled.root)
    again = EpisodeStore.create(filled.root, copy.deepcopy(CONFIG))
    assert all(again.has_shard(s, i) for s in ("train", "valid_seen") for i in (0, 1))
    after = snapshot(filled.root)
    assert {k: v for k, v in after.items() if k != "manifest.json"} == {
        k: v for k, v in before.items() if k != "manifest.json"
    }
    again.write_shard("train", 2, shard_eps("train", 2))
    assert again.num_episodes("train") == 6
    assert again.verify() == {"train": 6, "valid_seen": 4}


def test_resume_with_other_config_raises_and_touches_nothing(filled):
    before = snapshot(filled.root)
    other = dict(CONFIG, seed=8, new_key=1)
    del other["camera"]
    with pytest.raises(StoreError) as err:
        EpisodeStore.create(filled.root, other)
    msg = str(err.value)
    assert "seed: store has 7, now 8" in msg
    assert "new_key: store has <absent>, now 1" in msg
    assert "camera: store has {'w': 64}, now <absent>" in msg and "scenes" not in msg
    assert snapshot(filled.root) == before


def test_resume_with_other_vocab_raises(filled):
    before = snapshot(filled.root)
    with pytest.raises(StoreError, match="vocab_fingerprint"):
        EpisodeStore.create(filled.root, CONFIG, vocab_fingerprint="other")
    assert snapshot(filled.root) == before


def test_resume_adopts_a_first_vocab_fingerprint(tmp_path):
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    st.write_shard("train", 0, shard_eps("train", 0))
    EpisodeStore.create(st.root, CONFIG, vocab_fingerprint="v1")
    assert EpisodeStore.open(st.root).manifest["vocab_fingerprint"] == "v1"
    assert EpisodeStore.open(st.root).has_shard("train", 0)


def test_resume_with_other_package_versions_warns(filled):
    path = filled.root / "manifest.json"
    m = json.loads(path.read_text())
    m["versions"]["mujoco"] = "0.0.1"
    path.write_text(json.dumps(m))
    with pytest.warns(UserWarning, match="other package versions"):
        again = EpisodeStore.create(filled.root, CONFIG)
    assert again.manifest["versions"]["mujoco"] == "0.0.1"  # provenance of the old shards


def test_create_exist_ok_false(filled):
    with pytest.raises(StoreError, match="already exists"):
        EpisodeStore.create(filled.root, CONFIG, exist_ok=False)


def test_uniqueness_and_split_checked_on_write(filled):
    with pytest.raises(StoreError, match="already in train/shard_00000"):
        filled.write_shard("train", 5, [make_episode("train-0-1")])
    with pytest.raises(StoreError, match="within the shard"):
        filled.write_shard("train", 5, [make_episode("x"), make_episode("x")])
    with pytest.raises(StoreError, match="has split 'train', written to split 'valid_seen'"):
        filled.write_shard("valid_seen", 5, [make_episode("y", "train")])
    # Rewriting a shard may reuse its own ids; a reopened store knows the other shards' ids.
    filled.write_shard("train", 0, shard_eps("train", 0))
    with pytest.raises(StoreError, match="already in train/shard_00001"):
        EpisodeStore.open(filled.root).write_shard("train", 0, [make_episode("train-1-0")])


@pytest.mark.parametrize("split", ["", "../x", "a/b", ".hidden", 3])
def test_bad_split_names(tmp_path, split):
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    with pytest.raises(StoreError, match="split name"):
        st.write_shard(split, 0, [])


# ----------------------------------------------------------------------- corruption


def _flip(data: bytes) -> bytes:
    i = len(data) // 2
    return data[:i] + bytes([data[i] ^ 0xFF]) + data[i + 1 :]


def _bad_json_line(data: bytes) -> bytes:
    lines = gzip.decompress(data).decode().splitlines(keepends=True)
    lines[1] = lines[1][:-5] + "\n"
    return gzip.compress("".join(lines).encode(), mtime=0)


def _one_episode_less(data: bytes) -> bytes:
    lines = gzip.decompress(data).decode().splitlines(keepends=True)
    return gzip.compress("".join(lines[:1]).encode(), mtime=0)


def _invalid_episode(data: bytes) -> bytes:
    lines = gzip.decompress(data).decode().splitlines(keepends=True)
    ep = json.loads(lines[1])
    ep["actions"] = ep["actions"][:-1]
    lines[1] = json.dumps(ep) + "\n"
    return gzip.compress("".join(lines).encode(), mtime=0)


CORRUPTIONS = {
    "flip_byte": (_flip, "bad gzip"),
    "truncate": (lambda d: d[: len(d) // 2], "bad gzip"),
    "not_gzip": (lambda d: b'{"episode_id": "plain json, not gzip"}\n', "bad gzip"),
    "bad_json_line": (_bad_json_line, "bad JSON at line 2"),
    "count_differs": (_one_episode_less, "episode count differs (manifest 2, file 1)"),
    "invalid_episode": (_invalid_episode, "line 2: episode 'train-1-1': targets: length"),
}


@pytest.mark.parametrize("fix_checksum", [False, True], ids=["checksum", "content"])
@pytest.mark.parametrize("kind", list(CORRUPTIONS))
def test_corrupt_shard(filled, kind, fix_checksum):
    """Every corruption fails the checksum; with the manifest's checksum made to match (a
    buggy writer), the content check behind it names what is wrong."""
    corrupt, problem = CORRUPTIONS[kind]
    path = filled.root / "train" / "shard_00001.jsonl.gz"
    bad = corrupt(path.read_bytes())
    path.write_bytes(bad)
    if fix_checksum:
        m = json.loads((filled.root / "manifest.json").read_text())
        m["splits"]["train"]["shards"][1]["sha256"] = hashlib.sha256(bad).hexdigest()
        (filled.root / "manifest.json").write_text(json.dumps(m))
    st = EpisodeStore.open(filled.root)
    assert st.has_shard("train", 1) == fix_checksum
    expected = problem if fix_checksum else "checksum mismatch"
    for read in (st.load_split, lambda s: list(st.iter_episodes(s)), lambda s: st.verify()):
        with pytest.raises(StoreError) as err:
            read("train")
        assert str(path) in str(err.value) and expected in str(err.value)
    assert st.load_split("valid_seen")  # other splits still read


def test_missing_shard_file(filled):
    path = filled.root / "valid_seen" / "shard_00000.jsonl.gz"
    path.unlink()
    assert not filled.has_shard("valid_seen", 0) and filled.has_shard("valid_seen", 1)
    with pytest.raises(StoreError) as err:
        filled.load_split("valid_seen")
    assert str(path) in str(err.value) and "missing" in str(err.value)
    with pytest.raises(StoreError, match="missing"):
        filled.verify()


def test_check_shards_names_a_corrupt_or_missing_shard_of_any_split(filled):
    """The cheap check a job runs before any work: every shard of the splits it will read
    against its manifest sha256, naming the file; other splits are not looked at."""
    assert filled.check_shards() == {"train": 2, "valid_seen": 2}
    path = filled.root / "valid_seen" / "shard_00001.jsonl.gz"
    path.write_bytes(_flip(path.read_bytes()))
    st = EpisodeStore.open(filled.root)
    assert st.check_shards(["train"]) == {"train": 2}
    for splits in (None, ["train", "valid_seen"]):
        with pytest.raises(StoreError) as err:
            st.check_shards(splits)
        assert str(path) in str(err.value) and "checksum mismatch" in str(err.value)
    path.unlink()
    with pytest.raises(StoreError, match="shard_00001.jsonl.gz: shard file is missing"):
        st.check_shards(["valid_seen"])
    with pytest.raises(StoreError, match="unknown split 'nope'"):
        st.check_shards(["train", "nope"])


def test_duplicate_ids_across_shards_caught_on_read(filled):
    # Write the duplicate with a fresh store object that never read shard 0 (as a second
    # generator process might), bypassing the write-time check.
    st = EpisodeStore.open(filled.root)
    st._ids["train"] = {}
    st.write_shard("train", 1, [make_episode("train-0-0")])
    with pytest.raises(StoreError, match="duplicate episode_id 'train-0-0'"):
        st.verify()


# ----------------------------------------------------------------------------- open


def test_open_missing_dir(tmp_path):
    with pytest.raises(StoreError, match="no such store directory") as err:
        EpisodeStore.open(tmp_path / "nope")
    assert str(tmp_path / "nope") in str(err.value)


def test_open_without_manifest(tmp_path):
    with pytest.raises(StoreError, match="missing manifest") as err:
        EpisodeStore.open(tmp_path)
    assert str(tmp_path / "manifest.json") in str(err.value)


@pytest.mark.parametrize(
    "edit, problem",
    [
        (lambda m: m.update(format="something.else"), "unknown format"),
        (lambda m: m.update(format_version=2), "unsupported format_version 2"),
        (lambda m: m["config"].update(seed=9), "config_hash does not match"),
        (lambda m: m.pop("splits"), "missing key 'splits'"),
        (lambda m: m["splits"]["train"].update(episodes=99), "episode total"),
        (lambda m: m["splits"]["train"]["shards"][0].update(file="../x.gz"), "outside"),
    ],
)
def test_open_bad_manifest(filled, edit, problem):
    path = filled.root / "manifest.json"
    m = json.loads(path.read_text())
    edit(m)
    path.write_text(json.dumps(m))
    with pytest.raises(StoreError, match=problem) as err:
        EpisodeStore.open(filled.root)
    assert str(path) in str(err.value)


def test_open_unreadable_manifest(filled):
    (filled.root / "manifest.json").write_text("{not json")
    with pytest.raises(StoreError, match="unreadable manifest"):
        EpisodeStore.open(filled.root)


def test_unknown_split(filled):
    for call in (
        filled.shards,
        filled.num_episodes,
        filled.load_split,
        lambda s: next(filled.iter_episodes(s)),
    ):
        with pytest.raises(StoreError) as err:
            call("test")
        assert "unknown split 'test'" in str(err.value)
        assert "known splits: train, valid_seen" in str(err.value)
    assert not filled.has_shard("test", 0)  # a generator may ask before writing


# ----------------------------------------------------------------------- validation


def _set(path, value):
    """An edit of the episode at a (key, key, ...) path."""

    def edit(ep):
        *head, last = path
        d = ep
        for k in head:
            d = d[k]
        d[last] = value

    return edit


def _drop(key):
    return lambda ep: ep.pop(key)


INVALID = {
    "missing_key": (_drop("scene"), "scene: missing key"),
    "missing_annotations": (_drop("annotations"), "annotations: missing key"),
    "missing_id": (_drop("episode_id"), "'<no episode_id>': episode_id: missing key"),
    "id_not_str": (_set(["episode_id"], 5), "episode_id: must be a non-empty str"),
    "seed_not_int": (_set(["reset_seed"], 1.5), "reset_seed: must be an int"),
    "seed_bool": (_set(["reset_seed"], True), "reset_seed: must be an int"),
    "pose_len": (_set(["start_pose"], [1.0, 2.0]), "start_pose"),
    "pose_nan": (_set(["start_pose"], [1.0, float("nan"), 0.0]), "start_pose"),
    "task_unknown_type": (_set(["task", "task_type"], "fly"), "task: not a TaskSpec"),
    "task_extra_field": (_set(["task", "colour"], "red"), "task: not a TaskSpec"),
    "task_scene_differs": (_set(["task", "scene"], "bedroom_000"), "task scene 'bedroom_000'"),
    "subgoal_bad_kind": (_set(["subgoals", 0, "kind"], "Fly"), "subgoals[0]: not a Subgoal"),
    "no_subgoals": (_set(["subgoals"], []), "subgoals: must be a non-empty list"),
    "empty_actions": (
        lambda ep: ep.update(actions=[], targets=[], subgoal_index=[]),
        "actions: must have at least one step",
    ),
    "targets_length": (_set(["targets"], [0, 0, APPLE]), "targets: length 3 differs"),
    "subgoal_index_length": (_set(["subgoal_index"], [0] * 8), "subgoal_index: length 8"),
    "action_range": (_set(["actions", 1], 13), "actions: step 1: action id 13 out of range"),
    "action_negative": (_set(["actions", 0], -1), "actions: step 0: action id -1"),
    "action_not_int": (_set(["actions", 0], 0.0), "actions: must hold ints"),
    "target_range": (_set(["targets", 2], catalog.NUM_CLASSES), "targets: step 2: class id"),
    "target_on_move": (_set(["targets", 0], APPLE), "non-interaction action 0"),
    "subgoal_index_range": (_set(["subgoal_index", 6], 4), "subgoal_index: step 6: 4 out of"),
    "subgoal_index_decreasing": (
        _set(["subgoal_index", 4], 1),
        "subgoal_index: step 4: decreases from 2 to 1",
    ),
    "meta_not_dict": (_set(["meta_actions"], []), "meta_actions: must be a dict"),
    "meta_labels_length": (
        _set(["meta_actions", "lacma", "labels"], [0]),
        "meta_actions['lacma'].labels: length 1 differs",
    ),
    "meta_no_boundaries": (
        lambda ep: ep["meta_actions"]["lacma"].pop("boundaries"),
        "meta_actions['lacma'].boundaries: missing",
    ),
    "meta_boundary_value": (
        _set(["meta_actions", "lacma", "boundaries", 0], 2),
        "meta_actions['lacma'].boundaries: must hold 0/1",
    ),
    "annotations_empty": (_set(["annotations"], []), "annotations: must be a non-empty list"),
    "instruction_count": (
        _set(["annotations", 0, "instructions"], ["Do it."]),
        "annotations[0].instructions: 1 instructions for 4 subgoals",
    ),
    "annotation_missing_goal": (
        lambda ep: ep["annotations"][0].pop("goal"),
        "annotations[0].goal: missing key",
    ),
    "held_out_not_bool": (_set(["annotations", 0, "held_out"], 0), "held_out: must be a bool"),
    "goal_conditions": (_set(["goal_conditions"], [2, 1]), "goal_conditions"),
    "success_not_bool": (_set(["success"], "yes"), "success: must be a bool"),
    "frames_sha_not_str": (_set(["frames_sha256"], 1), "frames_sha256: must be a str"),
    "frames_sha_all_not_str": (_set(["frames_sha256_all"], ["ab"]),
                               "frames_sha256_all: must be a str"),
}


def test_valid_episode_passes():
    validate_episode(make_episode())
    minimal = make_episode()
    for key in ("goal_conditions", "success", "extra_field"):
        minimal.pop(key)
    minimal["meta_actions"] = {}
    validate_episode(minimal)


@pytest.mark.parametrize("kind", list(INVALID))
def test_validation_errors(tmp_path, kind):
    edit, problem = INVALID[kind]
    ep = make_episode("bad-ep")
    edit(ep)
    with pytest.raises(StoreError) as err:
        validate_episode(ep)
    assert problem in str(err.value)
    if kind != "missing_id" and kind != "id_not_str":
        assert "'bad-ep'" in str(err.value)
    # The writer refuses it too, naming the shard, and writes nothing.
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    with pytest.raises(StoreError) as err:
        st.write_shard("train", 0, [make_episode("fine"), ep])
    assert "train/shard_00000.jsonl.gz: episode #1" in str(err.value)
    assert not (tmp_path / "ds" / "train").exists() and st.splits() == []


def test_not_json_serialisable(tmp_path):
    st = EpisodeStore.create(tmp_path / "ds", CONFIG)
    with pytest.raises(StoreError, match="not JSON-serialisable"):
        st.write_shard("train", 0, [make_episode(extra=object())])
    with pytest.raises(StoreError, match="config is not JSON-serialisable"):
        EpisodeStore.create(tmp_path / "other", {"f": object()})


# ------------------------------------------------------------------------ atomicity


def test_crash_while_writing_shard_keeps_old_files(filled, monkeypatch):
    """The rename of the temp file fails (as a kill mid-write would leave it): the old shard
    and the manifest stay as they were and no temp file is left behind."""
    before = snapshot(filled.root)
    written = []

    def crash(src, dst):
        written.append(pathlib.Path(src).read_bytes())
        raise KeyboardInterrupt("killed")

    monkeypatch.setattr(utils.os, "replace", crash)
    with pytest.raises(KeyboardInterrupt):
        filled.write_shard("train", 1, shard_eps("train", 1, n=3))
    monkeypatch.undo()
    assert written and gzip.decompress(written[0]).count(b"\n") == 3  # the temp was complete
    assert snapshot(filled.root) == before
    assert filled.num_episodes("train") == 4
    assert EpisodeStore.open(filled.root).verify() == {"train": 4, "valid_seen": 4}


def test_crash_between_shard_and_manifest_is_redone(filled, monkeypatch):
    """The shard lands but the manifest write fails: the shard is not counted as done, and a
    resuming generator rewrites it."""
    manifest_before = (filled.root / "manifest.json").read_bytes()

    def crash(path, text):
        raise OSError("disk full")

    monkeypatch.setattr(store_mod, "atomic_write_text", crash)
    with pytest.raises(OSError):
        filled.write_shard("train", 2, shard_eps("train", 2))
    with pytest.raises(OSError):
        filled.write_shard("train", 1, shard_eps("train", 1, n=3))  # a rewrite
    monkeypatch.undo()
    assert (filled.root / "manifest.json").read_bytes() == manifest_before
    assert (filled.root / "train" / "shard_00002.jsonl.gz").exists()
    assert filled.num_episodes("train") == 4  # the in-memory manifest agrees with the file

    resumed = EpisodeStore.create(filled.root, CONFIG)
    assert not resumed.has_shard("train", 2)  # written but not in the manifest
    assert not resumed.has_shard("train", 1)  # replaced but the manifest has the old checksum
    assert resumed.has_shard("train", 0)
    with pytest.raises(StoreError, match="checksum mismatch"):
        resumed.load_split("train")
    for index, n in ((1, 3), (2, 2)):
        resumed.write_shard("train", index, shard_eps("train", index, n=n))
    assert resumed.verify() == {"train": 7, "valid_seen": 4}


def test_no_temp_files_left(filled):
    leftovers = [p for p in filled.root.rglob("*") if p.name.startswith(".")]
    assert leftovers == []
    assert sorted(os.listdir(filled.root / "train")) == [
        "shard_00000.jsonl.gz",
        "shard_00001.jsonl.gz",
    ]
