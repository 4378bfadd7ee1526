"""The headless OpenGL backend that importing lacma_mjx picks, and the error without one."""

from __future__ import annotations

import ctypes.util
import os
import subprocess
import sys
import textwrap

import lacma_mjx


def _without_gl() -> dict[str, str]:
    """A child process environment as on a machine with neither OSMesa nor EGL."""
    env = dict(os.environ, MUJOCO_GL="disable")
    env.pop("PYOPENGL_PLATFORM", None)
    return env


def test_default_gl_prefers_osmesa_then_egl_then_none(monkeypatch):
    libs: set[str] = set()
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: name if name in libs else None)
    assert lacma_mjx._default_gl() == "disable"
    libs.add("EGL")
    assert lacma_mjx._default_gl() == "egl"
    libs.add("OSMesa")
    assert lacma_mjx._default_gl() == "osmesa"


def test_without_gl_the_package_imports_and_the_renderer_names_the_problem():
    # A GPU machine without OSMesa / EGL: simulation imports, MuJoCo's renderer says why not.
    code = textwrap.dedent("""
        import lacma_mjx, mujoco
        from lacma_mjx.sim.native_render import NativeRenderer
        m = mujoco.MjModel.from_xml_string("<mujoco><worldbody/></mujoco>")
        try:
            NativeRenderer(m, 8, 8)
        except RuntimeError as e:
            print("ERR", e)
    """)
    out = subprocess.run([sys.executable, "-c", code], env=_without_gl(), capture_output=True,
                         text=True, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "ERR MuJoCo's renderer is off (MUJOCO_GL=disable)" in out.stdout
    assert "libosmesa6" in out.stdout


def test_evaluate_video_without_gl_is_refused_before_evaluating(tmp_path):
    out = subprocess.run([sys.executable, "-m", "train.evaluate", "--agent", "random",
                          "--data", str(tmp_path / "none"), "--video", "2"],
                         env=_without_gl(), capture_output=True, text=True, timeout=120)
    assert out.returncode == 2
    assert "--video: MuJoCo's renderer is off (MUJOCO_GL=disable)" in out.stderr
    assert not any(tmp_path.iterdir())  # refused before touching anything
