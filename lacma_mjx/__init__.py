"""lacma_mjx: ALFRED-style embodied instruction following on GPU-batched MuJoCo-MJX.

Importing the package picks a headless OpenGL backend for MuJoCo's own renderer (OSMesa
unless ``MUJOCO_GL`` is set), so import ``lacma_mjx`` before ``mujoco``.
"""

import os as _os

if "MUJOCO_GL" not in _os.environ:
    _os.environ["MUJOCO_GL"] = "osmesa"
if _os.environ["MUJOCO_GL"] in ("osmesa", "egl"):
    _os.environ.setdefault("PYOPENGL_PLATFORM", _os.environ["MUJOCO_GL"])

__version__ = "0.1.0"
