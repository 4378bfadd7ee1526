"""lacma_mjx: ALFRED-style embodied instruction following on GPU-batched MuJoCo-MJX.

Importing the package picks a headless OpenGL backend for MuJoCo's own renderer, unless
``MUJOCO_GL`` is set: OSMesa where its library is installed, else EGL, else none (MuJoCo's
renderer is then unavailable, but simulation, the JAX camera and training all work: GPU
machines often have neither library, and ``import mujoco`` fails on a missing one). Import
``lacma_mjx`` before ``mujoco``.
"""

import os as _os


def _default_gl() -> str:
    from ctypes.util import find_library

    if find_library("OSMesa"):
        return "osmesa"
    if find_library("EGL"):
        return "egl"
    return "disable"


if "MUJOCO_GL" not in _os.environ:
    _os.environ["MUJOCO_GL"] = _default_gl()
if _os.environ["MUJOCO_GL"] in ("osmesa", "egl"):
    _os.environ.setdefault("PYOPENGL_PLATFORM", _os.environ["MUJOCO_GL"])

__version__ = "0.1.0"
