"""MuJoCo's own OpenGL renderer, headless: top-down pictures, agent views, episode videos.

Headless backends: OSMesa on CPU machines (``apt-get install libosmesa6``), EGL on GPUs. The
backend is chosen by ``MUJOCO_GL`` before mujoco is first imported; importing ``lacma_mjx``
sets a default when nothing was chosen.
"""

from __future__ import annotations

import math
import os

import mujoco
import numpy as np

from lacma_mjx.scenes import topology as topo
from lacma_mjx.scenes.mjcf import AGENT_VISUAL_GROUP, CEILING_GROUP, COLLIDER_GROUP


def renderer_unavailable() -> str | None:
    """Why MuJoCo's renderer cannot run in this process (GL switched off), or None."""
    backend = os.environ.get("MUJOCO_GL", "")
    if backend.lower() in ("disable", "disabled", "off", "false", "0"):
        return (f"MuJoCo's renderer is off (MUJOCO_GL={backend}): no OSMesa or EGL library "
                "was found when lacma_mjx was imported. Install one (apt-get install "
                "libosmesa6) or set MUJOCO_GL=egl / osmesa before importing lacma_mjx")
    return None


def _option(show_ceiling: bool, show_agent: bool) -> mujoco.MjvOption:
    opt = mujoco.MjvOption()
    opt.geomgroup[:] = 1
    opt.geomgroup[COLLIDER_GROUP] = 0
    opt.geomgroup[CEILING_GROUP] = int(show_ceiling)
    opt.geomgroup[AGENT_VISUAL_GROUP] = int(show_agent)
    return opt


def ego_camera(x: float, y: float, yaw: float, pitch_deg: float) -> mujoco.MjvCamera:
    """A free camera at the agent's eye: ``yaw`` in radians (0 looks along +x), ``pitch_deg``
    positive looking down, as ALFRED's horizon."""
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    d = 1.0  # mjvCamera orbits a look-at point; put it 1 m in front of the eye
    fwd = np.array([math.cos(yaw) * math.cos(math.radians(pitch_deg)),
                    math.sin(yaw) * math.cos(math.radians(pitch_deg)),
                    -math.sin(math.radians(pitch_deg))])
    eye = np.array([x, y, topo.CAMERA_HEIGHT])
    cam.lookat[:] = eye + d * fwd
    cam.distance = d
    cam.azimuth = math.degrees(yaw)
    cam.elevation = -pitch_deg
    return cam


def topdown_camera(model: mujoco.MjModel, width_m: float, depth_m: float) -> mujoco.MjvCamera:
    """A camera straight above the room centre that frames the whole room."""
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = (width_m / 2, depth_m / 2, 0.0)
    fovy = model.vis.global_.fovy
    cam.distance = 0.6 * max(width_m, depth_m) / math.tan(math.radians(fovy / 2)) + 0.5
    cam.azimuth = 90.0
    cam.elevation = -90.0
    return cam


class NativeRenderer:
    """Wraps ``mujoco.Renderer`` with the project's camera conventions.

    Args:
      model: the scene's MjModel.
      width, height: image size in pixels.
    """

    def __init__(self, model: mujoco.MjModel, width: int = 320, height: int = 240):
        self.model = model
        reason = renderer_unavailable()
        if reason:
            raise RuntimeError(reason)
        self._renderer = mujoco.Renderer(model, height, width)

    def close(self) -> None:
        self._renderer.close()

    def render(self, data: mujoco.MjData, camera: mujoco.MjvCamera, *, depth: bool = False,
               segmentation: bool = False, show_ceiling: bool = False,
               show_agent: bool = False) -> np.ndarray:
        """RGB (H,W,3) uint8, or depth (H,W) metres, or segmentation (H,W,2) [geom id, type]."""
        r = self._renderer
        r.disable_depth_rendering()
        r.disable_segmentation_rendering()
        if depth:
            r.enable_depth_rendering()
        elif segmentation:
            r.enable_segmentation_rendering()
        r.update_scene(data, camera=camera, scene_option=_option(show_ceiling, show_agent))
        return r.render()

    def topdown(self, data: mujoco.MjData, width_m: float, depth_m: float) -> np.ndarray:
        """Top-down RGB picture of the room (ceiling hidden, agent shown)."""
        return self.render(data, topdown_camera(self.model, width_m, depth_m), show_agent=True)

    def ego(self, data: mujoco.MjData, pitch_deg: float, **kw) -> np.ndarray:
        """The agent's view from its current pose in ``data`` (qpos x, y, yaw)."""
        x, y, yaw = (float(v) for v in data.qpos[:3])
        return self.render(data, ego_camera(x, y, yaw, pitch_deg), show_ceiling=True, **kw)


def mjdata_from_state(model: mujoco.MjModel, qpos, mocap_pos, mocap_quat) -> mujoco.MjData:
    """An MjData at one env's pose (from an MJX state's arrays), ready to render."""
    data = mujoco.MjData(model)
    data.qpos[:] = np.asarray(qpos)
    data.mocap_pos[:] = np.asarray(mocap_pos)
    data.mocap_quat[:] = np.asarray(mocap_quat)
    mujoco.mj_forward(model, data)
    return data
