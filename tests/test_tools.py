"""The command-line tools a newcomer runs: the scene renderer and the quick-start demo."""

from __future__ import annotations

import json
import pathlib

import lacma_mjx  # noqa: F401  (headless GL before mujoco loads)
import numpy as np
from PIL import Image

from lacma_mjx import demo
from lacma_mjx.tools import render_scene

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_render_scene_writes_topdown_and_agent_view(tmp_path):
    out = tmp_path / "kitchen.png"
    assert render_scene.main([str(ROOT / "scenes_xml" / "kitchen_000.xml"), "--size", "160x120",
                              "--pose", "1.5,1.5,90", "--pitch", "15", "--out", str(out)]) == 0
    image = np.asarray(Image.open(out))
    assert image.shape == (120, 320, 3)
    top, ego = image[:, :160], image[:, 160:]
    assert top.std() > 10 and ego.std() > 10, "pictures should show a room, not a blank"
    assert not np.array_equal(top, ego)


def test_render_scene_reports_a_bad_scene_file(tmp_path, capsys):
    bad = tmp_path / "broken.xml"
    bad.write_text("<mujoco><worldbody>")
    assert render_scene.main([str(bad), "--out", str(tmp_path / "x.png")]) == 2
    assert "broken.xml" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_demo_runs_a_small_batch_and_writes_its_outputs(tmp_path):
    summary = demo.main(["--scenes", "2", "--envs", "2", "--steps", "3", "--resolution", "16",
                         "--out", str(tmp_path)])
    for name in ("ego_frames.png", "ego_env0.gif", "native_view.png", "summary.json",
                 "summary.md"):
        assert (tmp_path / name).stat().st_size > 0, name
    assert any((tmp_path / "tb").iterdir())
    saved = json.loads((tmp_path / "summary.json").read_text())
    assert saved == summary
    assert sum(sum(v.values()) for v in summary["outcomes"].values()) == 2 * 3
    # the agent view shows the env whose last frame has the most object classes
    counts = summary["classes_in_view_per_env"]
    assert counts[summary["native_view_env"]] == max(counts)
    assert len(summary["classes_in_view"]) == max(counts)
    frames = np.asarray(Image.open(tmp_path / "ego_frames.png"))
    assert frames.shape[:2] == (2 * 2 * 16, 3 * 16)  # rgb + instance rows of 2 envs, 3 steps
