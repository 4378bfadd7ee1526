"""The env's in-graph camera against MuJoCo's own renderer, on generated household scenes.

Same scene, same agent pose and pitch: MuJoCo's OpenGL renderer (headless OSMesa) draws depth
and segmentation, the env's ray caster its observation; instance ids and depth must agree on
the large majority of pixels. This checks the whole chain (slot layout, geom poses after
physics and object placement, camera pose convention, field of view) rather than the ray
caster alone (tests/test_raycast.py does that on hand-built scenes).
"""

from __future__ import annotations

import lacma_mjx  # noqa: F401  (headless GL before mujoco loads)
import numpy as np
import pytest
from conftest import B, CAMERA, lane

from lacma_mjx.sim.actions import Action
from lacma_mjx.sim.native_render import NativeRenderer, ego_camera, mjdata_from_state


def _native(scene, state, i: int) -> tuple[np.ndarray, np.ndarray]:
    """(instance ids, depth) from MuJoCo's renderer for env ``i`` of a batched state."""
    d = lane(state.pipeline_state.data, i)
    pitch = float(np.asarray(state.pipeline_state.world.pitch)[i])
    model = scene.model
    model.vis.quality.offsamples = 0  # no multisampling: it blends segmentation ids at edges
    data = mjdata_from_state(model, d.qpos, d.mocap_pos, d.mocap_quat)
    cam = ego_camera(float(d.qpos[0]), float(d.qpos[1]), float(d.qpos[2]), pitch)
    renderer = NativeRenderer(model, CAMERA.width, CAMERA.height)
    try:
        seg = renderer.render(data, cam, segmentation=True, show_ceiling=True)
        depth = renderer.render(data, cam, depth=True, show_ceiling=True)
    finally:
        renderer.close()
    return seg[..., 0], depth


@pytest.fixture(scope="module")
def views(sim):
    """States of the 4 test scenes at random start poses, looking straight and down."""
    start = sim.reset(range(B), range(B))
    down = sim.step(start, (int(Action.LOOK_DOWN), 0))
    up, _ = sim.run(start, [(int(Action.LOOK_UP), 0)] * 2)
    turned = sim.step(start, (int(Action.ROTATE_LEFT), 0))
    return [start, down, up, turned]


def test_instance_and_depth_agree_with_mujoco_renderer(sim, views):
    layout = sim.env.scenes.layout
    scenes = sim.env.scenes.scenes
    geom_to_instance = np.zeros(scenes[0].model.ngeom + 1, np.int64)  # index -1: background
    ent = layout.render_entity
    geom_to_instance[layout.render_ids] = np.where(ent >= 0, ent + 1, 0)
    seg_agree, depth_agree, n_objects_seen = [], [], 0
    for state in views:
        for i in range(B):
            geom, depth_ref = _native(scenes[i], state, i)
            inst_ref = geom_to_instance[geom]
            inst = np.asarray(state.obs["instance"])[i].astype(np.int64)
            depth = np.asarray(state.obs["depth"])[i]
            seg_agree.append(np.mean(inst == inst_ref))
            hit = (inst_ref > 0) | (geom >= 0)
            close = np.abs(depth - depth_ref) <= np.maximum(0.02, 0.01 * depth_ref)
            depth_agree.append(np.mean(close[hit]))
            n_objects_seen += len(np.unique(inst_ref[inst_ref > 0]))
    seg_agree, depth_agree = np.array(seg_agree), np.array(depth_agree)
    assert n_objects_seen > 10, "the views should show furniture and objects, not bare walls"
    assert seg_agree.mean() >= 0.97 and seg_agree.min() >= 0.9, seg_agree
    assert depth_agree.mean() >= 0.97 and depth_agree.min() >= 0.9, depth_agree
