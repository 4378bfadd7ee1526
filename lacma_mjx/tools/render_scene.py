"""Renders a scene headless to PNG: a top-down view and the agent's view.

Examples::

    python -m lacma_mjx.tools.render_scene scenes_xml/kitchen_000.xml --out kitchen.png
    python -m lacma_mjx.tools.render_scene scenes_xml/bedroom_003.xml --pose 1.5,2.0,90 \\
        --pitch 15 --raycast --out bedroom.png

Without ``--pose`` the agent stands at the scene's start keyframe. ``--raycast`` adds the
in-graph ray caster's RGB and instance views at the env's resolution, for comparison.
"""

from __future__ import annotations

import argparse
import math
import pathlib
import sys

import lacma_mjx  # noqa: F401  (selects the headless GL backend before mujoco loads)
import mujoco
import numpy as np
from PIL import Image

from lacma_mjx.scenes.loader import SceneError, load_scene
from lacma_mjx.sim.native_render import NativeRenderer
from lacma_mjx.utils import atomic_write_bytes


def _parse_pose(text: str) -> tuple[float, float, float]:
    try:
        x, y, yaw = (float(v) for v in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--pose wants x,y,yaw_deg, got {text!r}") from None
    return x, y, yaw


def _parse_size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError(f"--size wants WIDTHxHEIGHT, got {text!r}") from None
    if w <= 0 or h <= 0:
        raise argparse.ArgumentTypeError(f"--size must be positive, got {text!r}")
    return w, h


def instance_palette(ids: np.ndarray) -> np.ndarray:
    """A fixed colour per instance id for viewing segmentation maps (0 stays black)."""
    rng = np.random.default_rng(7)
    table = rng.integers(40, 255, size=(256, 3), dtype=np.uint8)
    table[0] = 0
    return table[np.clip(ids, 0, 255)]


def render_pictures(path: str, pose=None, pitch: float = 30.0, size=(480, 360),
                    raycast: bool = False) -> np.ndarray:
    """Top-down and agent views of one scene side by side, as one RGB image."""
    scene = load_scene(path)
    model = scene.model
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    if pose is not None:
        data.qpos[0], data.qpos[1], data.qpos[2] = pose[0], pose[1], math.radians(pose[2])
    mujoco.mj_forward(model, data)
    renderer = NativeRenderer(model, *size)
    try:
        top = renderer.topdown(data, scene.spec.width, scene.spec.depth)
        ego = renderer.ego(data, pitch)
    finally:
        renderer.close()
    panels = [top, ego]
    if raycast:
        panels += _raycast_panels(path, data.qpos[:3], pitch, size)
    return np.concatenate(panels, axis=1)


def _raycast_panels(path: str, qpos, pitch: float, size) -> list[np.ndarray]:
    import jax.numpy as jnp

    import jax

    from lacma_mjx.scenes.loader import SceneBatch
    from lacma_mjx.sim.env import HouseEnv

    env = HouseEnv(SceneBatch.from_files([path]))
    pose = jnp.asarray([qpos[0], qpos[1], math.degrees(float(qpos[2]))], jnp.float32)
    state = env.reset_to(0, jax.random.PRNGKey(0), pose=pose)
    world = state.pipeline_state.world
    if pitch != world.pitch:  # re-render at the requested pitch
        state = state.replace(pipeline_state=state.pipeline_state.replace(
            world=world.replace(pitch=jnp.float32(pitch))))
        obs, _ = env._observe(env.scenes.model_for(0), state.pipeline_state.data,
                              state.pipeline_state.world, env.scenes.tables.take(0))
    else:
        obs = state.obs
    _, h = size
    cam = env.config.camera
    w = round(h * cam.width / cam.height)  # keep the env camera's aspect ratio
    rgb = np.asarray(Image.fromarray(np.asarray(obs["rgb"])).resize((w, h), Image.NEAREST))
    inst = instance_palette(np.asarray(obs["instance"]))
    inst = np.asarray(Image.fromarray(inst).resize((w, h), Image.NEAREST))
    return [rgb, inst]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Render a scene headless to PNG.")
    parser.add_argument("scene", help="scene MJCF file")
    parser.add_argument("--out", default=None, help="PNG path (default: <scene name>.png)")
    parser.add_argument("--pose", type=_parse_pose, default=None, help="agent pose x,y,yaw_deg")
    parser.add_argument("--pitch", type=float, default=30.0, help="camera pitch, deg down")
    parser.add_argument("--size", type=_parse_size, default=(480, 360), help="panel WxH")
    parser.add_argument("--raycast", action="store_true", help="add the ray caster's views")
    args = parser.parse_args(argv)
    try:
        image = render_pictures(args.scene, args.pose, args.pitch, args.size, args.raycast)
    except SceneError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    out = pathlib.Path(args.out or pathlib.Path(args.scene).with_suffix(".png").name)
    import io

    buf = io.BytesIO()
    Image.fromarray(image).save(buf, format="PNG")
    atomic_write_bytes(out, buf.getvalue())
    print(f"wrote {out} ({image.shape[1]}x{image.shape[0]})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
