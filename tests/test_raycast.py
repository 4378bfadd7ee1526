"""Tests for the dense in-graph ray caster (lacma_mjx.sim.raycast).

Hand-worked geometry first, then parity against MuJoCo's own OpenGL renderer
(OSMesa, headless), then jit/vmap consistency.
"""

import os

# Must be set before mujoco is imported anywhere in this process.
os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import math

import jax
import mujoco
import numpy as np
import pytest

from lacma_mjx.sim import raycast

P, B, E = raycast.GEOM_PLANE, raycast.GEOM_BOX, raycast.GEOM_ELLIPSOID

# ---------------------------------------------------------------------------
# Hand-worked scene: camera at (0, 0, 1) looking along world +y.
# Odd, non-square image so there is an exact centre pixel and the horizontal
# field of view differs from the vertical one.
# ---------------------------------------------------------------------------
HAND_CFG = raycast.CameraConfig(width=81, height=61, fovy_deg=60.0, max_depth=20.0)
CI, CJ = 30, 40  # centre pixel: its ray is exactly the viewing axis
TAN = math.tan(math.radians(30.0))
# Camera frame columns: x = world +x, y = world +z (up), z = world -y, so the
# camera looks along world +y.
CAM_MAT = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], np.float32)
CAM_POS = np.array([0.0, 0.0, 1.0], np.float32)
# Fixed kinds: floor, box, sphere, rotated box. Tests move/hide geoms.
HAND_KIND = (P, B, E, B)
FAR = np.array([0.0, 100.0, -50.0], np.float32)  # parking spot, out of view


def _rotz(deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]], np.float32)


def _hand_scene(box=None, sphere=None, rbox=None):
    """Geom arrays for HAND_KIND; each of box/sphere/rbox is (pos, size) or None."""
    pos = np.stack([np.zeros(3, np.float32), FAR, FAR, FAR])
    mat = np.stack([np.eye(3, dtype=np.float32)] * 4)
    size = np.full((4, 3), 0.1, np.float32)
    size[0] = 0.0  # plane: ignored
    visible = np.array([True, False, False, False])
    for i, spec in ((1, box), (2, sphere), (3, rbox)):
        if spec is not None:
            pos[i], size[i] = spec[0], spec[1]
            visible[i] = True
    mat[3] = _rotz(30.0)
    rgb = np.array([[0.5, 0.5, 0.5], [1.0, 0.2, 0.1], [0.1, 1.0, 0.2], [0.2, 0.3, 1.0]], np.float32)
    inst = np.array([1, 2, 3, 4], np.int32)
    cls = np.array([10, 20, 30, 40], np.int32)
    return dict(
        geom_pos=pos,
        geom_mat=mat,
        geom_size=size,
        geom_rgb=rgb,
        geom_instance=inst,
        geom_class=cls,
        geom_visible=visible,
    )


ARG_ORDER = (
    "geom_pos",
    "geom_mat",
    "geom_size",
    "geom_rgb",
    "geom_instance",
    "geom_class",
    "geom_visible",
)


@pytest.fixture(scope="module")
def hand_render():
    """Single jitted renderer for every hand-scene test (compiled once)."""
    fn = raycast.make_renderer(HAND_KIND, HAND_CFG, batched=False)

    def call(scene, cam_pos=CAM_POS, cam_mat=CAM_MAT, visible=None):
        args = [scene[k] for k in ARG_ORDER]
        if visible is not None:
            args[-1] = np.asarray(visible)
        out = fn(*args, cam_pos, cam_mat)
        return jax.tree.map(np.asarray, out)

    return call


def _cam_xy(i, j, cfg):
    """Camera-frame (x, y) of the ray with z = -1 through pixel (row i, col j).

    Written out independently of raycast.camera_rays: pixel centres, fovy
    spans the height, rows go down, horizontal scaled by width / height.
    """
    tan = math.tan(math.radians(cfg.fovy_deg) / 2)
    y = (1.0 - 2.0 * (i + 0.5) / cfg.height) * tan
    x = (2.0 * (j + 0.5) / cfg.width - 1.0) * tan * cfg.width / cfg.height
    return x, y


def test_camera_rays_convention():
    rays = raycast.camera_rays(HAND_CFG)
    assert rays.shape == (HAND_CFG.height * HAND_CFG.width, 3)
    assert rays.dtype == np.float32
    np.testing.assert_allclose(np.linalg.norm(rays, axis=-1), 1.0, atol=1e-6)
    grid = rays.reshape(HAND_CFG.height, HAND_CFG.width, 3)
    np.testing.assert_allclose(grid[CI, CJ], [0, 0, -1], atol=1e-7)
    top_left = grid[0, 0] / -grid[0, 0, 2]
    x, y = _cam_xy(0, 0, HAND_CFG)
    np.testing.assert_allclose(top_left[:2], [x, y], rtol=1e-6)
    assert x < 0 and y > 0  # top-left is up and to the left


def test_box_floor_sky_hand_worked(hand_render):
    # Axis-aligned cube, half-extent 0.5, centred 4 m ahead at camera height:
    # its front face (y = 3.5) is perpendicular to the viewing axis.
    scene = _hand_scene(box=((0.0, 4.0, 1.0), (0.5, 0.5, 0.5)))
    out = hand_render(scene)
    depth, inst, cls, rgb = out["depth"], out["instance"], out["class"], out["rgb"]
    assert depth.shape == (61, 81) and depth.dtype == np.float32
    assert inst.dtype == np.int32 and cls.dtype == np.int32
    assert rgb.shape == (61, 81, 3) and rgb.dtype == np.uint8

    assert abs(depth[CI, CJ] - 3.5) < 1e-4
    assert inst[CI, CJ] == 2 and cls[CI, CJ] == 20
    # Any pixel on the front face has depth 3.5 (depth is along the view axis,
    # not the Euclidean distance).
    assert abs(depth[CI - 3, CJ + 4] - 3.5) < 1e-4

    # Horizontal extent (checks the aspect ratio): the face edge x = 0.5 at
    # y = 3.5 is at camera x/(-z) = 0.5 / 3.5. Find the first column right of
    # centre whose ray passes it.
    edge = 0.5 / 3.5
    cols = [j for j in range(CJ, HAND_CFG.width) if _cam_xy(CI, j, HAND_CFG)[0] > edge]
    j_out = cols[0]
    assert inst[CI, j_out - 1] == 2
    assert inst[CI, j_out] != 2

    # Floor pixel (bottom-left region): ray (x, y, -1) in camera frame is
    # (x, 1, y) in world; from height 1 it meets z = 0 at t = 1 / -y, and with
    # a unit component along the view axis that t is the depth.
    i, j = 55, 7
    _, y = _cam_xy(i, j, HAND_CFG)
    assert y < 0
    expected = 1.0 / -y
    assert abs(depth[i, j] - expected) < 1e-4 * expected
    assert inst[i, j] == 1 and cls[i, j] == 10

    # Sky: top row looks up, misses the box.
    assert depth[0, 0] == HAND_CFG.max_depth
    assert inst[0, 0] == 0 and cls[0, 0] == 0
    sky = np.round(np.asarray(raycast.SKY_RGB) * 255).astype(np.uint8)
    np.testing.assert_array_equal(rgb[0, 0], sky)

    # Shading of the front face at the centre pixel: normal (0, -1, 0) faces
    # the camera; the sun (0.3, 0.2, 1) is behind it so only the headlight
    # (cosine 1 on the axis) contributes.
    cfg = HAND_CFG
    shade = cfg.ambient + (1 - cfg.ambient) * min(cfg.headlight, 1.0)
    expected_rgb = np.round(np.array([1.0, 0.2, 0.1]) * shade * 255)
    np.testing.assert_allclose(rgb[CI, CJ], expected_rgb, atol=1)


def test_ellipsoid_sphere_depth(hand_render):
    r, dist = 0.4, 5.0
    scene = _hand_scene(sphere=((0.0, dist, 1.0), (r, r, r)))
    out = hand_render(scene)
    assert abs(out["depth"][CI, CJ] - (dist - r)) < 1e-4
    assert out["instance"][CI, CJ] == 3 and out["class"][CI, CJ] == 30
    # Off-axis pixel: exact ray/sphere quadratic with ray (x, 1, y) in world.
    i, j = CI - 2, CJ + 1
    x, y = _cam_xy(i, j, HAND_CFG)
    a = x * x + 1 + y * y
    t = (dist - math.sqrt(dist * dist - a * (dist * dist - r * r))) / a
    assert abs(out["depth"][i, j] - t) < 1e-4
    # A non-spherical ellipsoid: semi-axis 0.8 along y faces the camera.
    scene = _hand_scene(sphere=((0.0, dist, 1.0), (0.3, 0.8, 0.2)))
    assert abs(hand_render(scene)["depth"][CI, CJ] - (dist - 0.8)) < 1e-4


def test_invisible_and_occlusion(hand_render):
    scene = _hand_scene(
        box=((0.0, 4.0, 1.0), (0.5, 0.5, 0.5)), sphere=((0.0, 2.0, 1.0), (0.3, 0.3, 0.3))
    )
    out = hand_render(scene)  # sphere in front of the box
    assert out["instance"][CI, CJ] == 3
    assert abs(out["depth"][CI, CJ] - 1.7) < 1e-4
    vis = scene["geom_visible"].copy()
    vis[2] = False  # hide the sphere: the box shows
    out = hand_render(scene, visible=vis)
    assert out["instance"][CI, CJ] == 2
    assert abs(out["depth"][CI, CJ] - 3.5) < 1e-4
    vis[1] = False  # hide the box too: the horizontal axis ray sees sky
    out = hand_render(scene, visible=vis)
    assert out["instance"][CI, CJ] == 0
    assert out["depth"][CI, CJ] == HAND_CFG.max_depth
    vis[0] = False  # hidden floor: nothing anywhere
    out = hand_render(scene, visible=vis)
    assert (out["instance"] == 0).all()
    assert (out["depth"] == HAND_CFG.max_depth).all()


def test_plane_one_sided_and_camera_inside_box(hand_render):
    # Camera below the floor looking up (camera frame rotated so -z = +z).
    cam_up = np.array([[1, 0, 0], [0, -1, 0], [0, 0, -1]], np.float32)
    out = hand_render(_hand_scene(), cam_pos=np.array([0, 0, -1], np.float32), cam_mat=cam_up)
    assert (out["instance"] == 0).all()
    # Camera inside a closed box sees out of it (back faces are culled), here
    # the box behind sits around the camera and a sphere is ahead.
    scene = _hand_scene(
        box=((0.0, 0.0, 1.0), (0.5, 0.5, 0.5)), sphere=((0.0, 3.0, 1.0), (0.5, 0.5, 0.5))
    )
    out = hand_render(scene)
    assert (out["instance"] != 2).all()
    assert out["instance"][CI, CJ] == 3
    assert abs(out["depth"][CI, CJ] - 2.5) < 1e-4


def test_rotated_box(hand_render):
    # Box half-extents (0.5, 1.0, 0.5) centred 4 m ahead, yawed 30 degrees.
    # Its local -x face has world normal -(cos30, sin30, 0) and lies 0.5 from
    # the centre; the axis ray p = (0, t, 0) (relative to the camera) meets it
    # where sin30 * (t - 4) = -0.5, i.e. t = 4 - 0.5 / sin30 = 3.
    scene = _hand_scene(rbox=((0.0, 4.0, 1.0), (0.5, 1.0, 0.5)))
    out = hand_render(scene)
    t = 4.0 - 0.5 / math.sin(math.radians(30))
    # The hit lies on the face: local y = -4 cos30 + t cos30 = -0.866, |.| < 1.
    assert abs((t - 4.0) * math.cos(math.radians(30))) < 1.0
    assert abs(out["depth"][CI, CJ] - t) < 1e-4
    assert out["instance"][CI, CJ] == 4 and out["class"][CI, CJ] == 40


# ---------------------------------------------------------------------------
# Parity with mujoco.Renderer.
# ---------------------------------------------------------------------------
_KIND_FROM_MJ = {
    int(mujoco.mjtGeom.mjGEOM_PLANE): P,
    int(mujoco.mjtGeom.mjGEOM_BOX): B,
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): E,
}


def _lookat_camera(name, pos, target):
    """MJCF camera at pos looking at target (camera -z towards it, +y up)."""
    fwd = np.subtract(target, pos, dtype=np.float64)
    fwd /= np.linalg.norm(fwd)
    x = np.cross(fwd, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(x, fwd)
    axes = " ".join(f"{v:.6f}" for v in (*x, *y))
    pos = " ".join(f"{v:.6f}" for v in pos)
    return f'<camera name="{name}" pos="{pos}" xyaxes="{axes}" fovy="60"/>'


def _parity_xml():
    rng = np.random.default_rng(0)
    geoms = []
    for _ in range(12):
        x, y = rng.uniform(-3, 3), rng.uniform(0.5, 6)
        sx, sy, sz = rng.uniform(0.1, 0.6, 3)
        yaw = rng.uniform(0, 180)
        geoms.append(
            f'<geom type="box" pos="{x:.3f} {y:.3f} {sz:.3f}" '
            f'size="{sx:.3f} {sy:.3f} {sz:.3f}" euler="0 0 {yaw:.1f}" '
            f'rgba="{rng.uniform():.2f} .5 .5 1"/>'
        )
    for _ in range(3):
        x, y = rng.uniform(-2, 2), rng.uniform(1, 5)
        s = rng.uniform(0.15, 0.5, 3)
        geoms.append(
            f'<geom type="ellipsoid" pos="{x:.3f} {y:.3f} {s[2] + 0.3:.3f}" '
            f'size="{s[0]:.3f} {s[1]:.3f} {s[2]:.3f}" '
            f'euler="10 20 {rng.uniform(0, 90):.1f}"/>'
        )
    # A box enclosing the "inside" camera: MuJoCo culls its back faces.
    geoms.append('<geom type="box" pos="4 -2 1" size=".4 .4 .4"/>')
    # offsamples=0: no MSAA, so segmentation ids are not blended at edges and
    # both renderers sample exactly at pixel centres. Finer sphere tessellation
    # so the reference silhouette/depth of ellipsoids is close to analytic
    # (the default 28x16 facets already give > 99.9 % agreement).
    # znear/zfar are multiples of model.stat.extent.
    return f"""
<mujoco>
  <visual>
    <global fovy="60" offwidth="640" offheight="480"/>
    <map znear="0.01" zfar="50"/>
    <quality offsamples="0" numslices="100" numstacks="60"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="64" height="64"
             rgb1=".2 .3 .4" rgb2=".3 .4 .5"/>
    <material name="grid" texture="grid" texrepeat="4 4"/>
  </asset>
  <worldbody>
    <light pos="0 0 5"/>
    <geom name="floor" type="plane" size="0 0 1" material="grid"/>
    {"".join(geoms)}
    <camera name="pitched" pos="0 -2 2" euler="60 0 0" fovy="60"/>
    {_lookat_camera("yawed", (-3.5, -1.5, 1.2), (0.5, 3.0, 0.3))}
    {_lookat_camera("inside", (4.0, -2.0, 1.0), (0.0, 2.5, 0.5))}
  </worldbody>
</mujoco>"""


@pytest.fixture(scope="module")
def parity_model():
    model = mujoco.MjModel.from_xml_string(_parity_xml())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data


def _mujoco_render(model, data, camera, width, height):
    """Depth (H, W) and instance map (geom id + 1, 0 = none) from MuJoCo."""
    try:
        renderer = mujoco.Renderer(model, height, width)
    except Exception as e:  # pragma: no cover - environment dependent
        pytest.skip(f"mujoco.Renderer unavailable (MUJOCO_GL={os.environ.get('MUJOCO_GL')}): {e}")
    # Close explicitly: a second live OSMesa context in the process otherwise
    # corrupts segmentation reads.
    with renderer:
        renderer.enable_depth_rendering()
        renderer.update_scene(data, camera=camera)
        depth = renderer.render().copy()
        renderer.disable_depth_rendering()
        renderer.enable_segmentation_rendering()
        renderer.update_scene(data, camera=camera)
        seg = renderer.render().copy()
        renderer.disable_segmentation_rendering()
    is_geom = (seg[..., 0] >= 0) & (seg[..., 1] == mujoco.mjtObj.mjOBJ_GEOM)
    return depth, np.where(is_geom, seg[..., 0] + 1, 0)


@pytest.mark.parametrize(
    "camera,width,height",
    [
        ("pitched", 64, 64),
        ("pitched", 128, 96),
        ("yawed", 96, 64),
        ("inside", 64, 64),
    ],
)
def test_parity_with_mujoco_renderer(parity_model, camera, width, height):
    model, data = parity_model
    mj_depth, mj_inst = _mujoco_render(model, data, camera, width, height)
    far = float(model.vis.map.zfar * model.stat.extent)
    cfg = raycast.CameraConfig(width=width, height=height, fovy_deg=60.0, max_depth=far)
    assert model.cam_fovy[model.camera(camera).id] == 60.0
    g = model.ngeom
    kind = np.array([_KIND_FROM_MJ[int(t)] for t in model.geom_type])
    cam = model.camera(camera).id
    fn = raycast.make_renderer(kind, cfg, batched=False)
    out = fn(
        data.geom_xpos,
        data.geom_xmat.reshape(g, 3, 3),
        model.geom_size,
        model.geom_rgba[:, :3],
        np.arange(1, g + 1),
        np.arange(1, g + 1),
        np.ones(g, bool),
        data.cam_xpos[cam],
        data.cam_xmat[cam].reshape(3, 3),
    )
    inst = np.asarray(out["instance"])
    depth = np.asarray(out["depth"])

    seg_agree = (inst == mj_inst).mean()
    both = (inst > 0) & (mj_inst > 0)
    diff = np.abs(depth - mj_depth)
    depth_ok = ((diff < 0.02) | (diff < 0.01 * mj_depth))[both]
    # Scenes must actually exercise geometry (not all sky, not all floor).
    assert both.mean() > 0.5
    assert len(np.unique(mj_inst)) >= 4
    # The contract is 95 %; measured is 100 % on all four views (max depth
    # difference ~3 mm). Assert 99 % so that a half-pixel or aspect-ratio slip
    # (which can still agree on ~97 % of pixels) fails.
    assert seg_agree >= 0.99, seg_agree
    assert depth_ok.mean() >= 0.99, depth_ok.mean()
    if camera == "inside":
        enclosing = g  # the last geom (id g - 1) encloses this camera
        assert not (mj_inst == enclosing).any()
        assert not (inst == enclosing).any()


# ---------------------------------------------------------------------------
# jit + vmap.
# ---------------------------------------------------------------------------
@pytest.fixture(scope="module")
def batch_render():
    return raycast.make_renderer(HAND_KIND, HAND_CFG, batched=True)


def test_vmap_matches_single_calls(hand_render, batch_render):
    scene = _hand_scene(
        box=((0.0, 4.0, 1.0), (0.5, 0.5, 0.5)),
        sphere=((1.0, 3.0, 0.8), (0.3, 0.4, 0.5)),
        rbox=((-1.5, 5.0, 0.5), (0.5, 1.0, 0.5)),
    )
    cam_pos = np.array([[0, 0, 1], [0.3, -0.5, 1.4], [-1, 1, 0.7]], np.float32)
    cam_mat = np.stack([CAM_MAT, _rotz(20) @ CAM_MAT, _rotz(-35) @ CAM_MAT])
    # Geom tables shared across the batch (rank detection in render_batch).
    out = batch_render(*[scene[k] for k in ARG_ORDER], cam_pos, cam_mat)
    out = jax.tree.map(np.asarray, out)
    assert out["rgb"].shape == (3, 61, 81, 3)
    for b in range(3):
        single = hand_render(scene, cam_pos=cam_pos[b], cam_mat=cam_mat[b])
        assert len(np.unique(single["instance"])) >= 3  # non-trivial view
        np.testing.assert_allclose(out["depth"][b], single["depth"], rtol=1e-5, atol=1e-5)
        np.testing.assert_array_equal(out["instance"][b], single["instance"])
        np.testing.assert_array_equal(out["class"][b], single["class"])
        np.testing.assert_allclose(out["rgb"][b].astype(int), single["rgb"].astype(int), atol=1)

    # Fully batched arguments (per-env geoms) give the same answer too.
    tiled = [np.broadcast_to(scene[k], (3,) + scene[k].shape) for k in ARG_ORDER]
    out_full = batch_render(*tiled, cam_pos, cam_mat)  # retraces: new shapes
    np.testing.assert_array_equal(np.asarray(out_full["instance"]), out["instance"])
