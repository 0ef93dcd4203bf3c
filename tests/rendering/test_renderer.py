"""The renderer against scenes whose images are known analytically."""

import os

import numpy as np
import pytest
from PIL import Image

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.mesh import BACK, FRONT, GarmentMesh, MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.rendering import Background, GripperPose, PinholeCamera, Renderer, Scene, project_points

W, H, HEIGHT_M = 200, 160, 1.0


def top_camera(width=W, height=H) -> PinholeCamera:
    """Straight down from 1 m, image x along world +x, image y along world -y."""
    return PinholeCamera.look_at((0, 0, HEIGHT_M), (0, 0, 0), width, height, hfov_deg=60.0, up=(0, 1, 0))


def square(half_m: float, z_m: float, two_layers: bool = False, uv_half: str = "front") -> GarmentMesh:
    """A flat square (one or two layers) covering the front half of the atlas, as a GarmentMesh."""
    xy = np.array([[-half_m, -half_m], [half_m, -half_m], [half_m, half_m], [-half_m, half_m]])
    layers = [(z_m, FRONT)] + ([(z_m - 0.02, BACK)] if two_layers else [])
    vertices, faces, face_layer = [], [], []
    for i, (z, layer) in enumerate(layers):
        vertices += [(x, y, z) for x, y in xy]
        quad = np.array([[0, 1, 2], [0, 2, 3]]) + 4 * i
        faces += (quad if layer == FRONT else quad[:, ::-1]).tolist()
        face_layer += [layer, layer]
    open_edges = [(4 * i + a, 4 * i + (a + 1) % 4) for i in range(len(layers)) for a in range(4)]  # open all round
    u0 = 0.0 if uv_half == "front" else 0.5
    uv = np.array([[u0, 0], [u0 + 0.5, 0], [u0 + 0.5, 1], [u0, 1]] * len(layers), np.float32)
    n = len(vertices)
    return GarmentMesh(
        template="square", category="tshirt", vertices=np.array(vertices, float), faces=np.array(faces, np.int32),
        face_layer=np.array(face_layer, np.int8), face_part=np.zeros(len(faces), np.int16),
        vertex_layer=np.ones(n, np.int8), vertex_part=np.zeros(n, np.int16), uv=uv,
        face_uv=np.array(faces, np.int32), part_names=("body",), keypoints_xy={}, keypoint_vertices={},
        seam_edges=np.zeros((0, 2), np.int32), open_edges=np.array(open_edges, np.int32),
    )  # fmt: skip


def split_atlas(size=64) -> Image.Image:
    """Front half: red on top (v > 0.5), green below; back half: blue."""
    atlas = np.zeros((size, size, 3), np.uint8)
    atlas[: size // 2, : size // 2] = (255, 0, 0)
    atlas[size // 2 :, : size // 2] = (0, 255, 0)
    atlas[:, size // 2 :] = (0, 0, 255)
    return Image.fromarray(atlas)


@pytest.fixture(scope="module")
def renderer():
    with Renderer(top_camera(), Scene(background=Background(colour=(0, 0, 0)))) as r:
        yield r


def test_projection_matches_the_intrinsics():
    cam = top_camera()
    px, depth = cam.project(np.array([[0.0, 0.0, 0.0], [0.1, 0.2, 0.3], [0, 0, 2.0]]))
    np.testing.assert_allclose(px[0], (cam.cx_px, cam.cy_px))
    np.testing.assert_allclose(depth[:2], (1.0, 0.7))
    # x right is world +x, y down is world -y (look_at with up = +y)
    np.testing.assert_allclose(px[1], (cam.cx_px + cam.fx_px * 0.1 / 0.7, cam.cy_px - cam.fy_px * 0.2 / 0.7))
    assert np.isnan(px[2]).all()  # behind the camera
    small = cam.resized(W // 2, H // 2)
    np.testing.assert_allclose(small.project(np.array([[0.1, 0.2, 0.3]]))[0][0], px[1] / 2)


def test_depth_of_the_table_and_the_empty_mask(renderer):
    out = renderer.render()
    assert out.rgb.shape == (H, W, 3) and out.rgb.dtype == np.uint8
    assert not out.mask.any()
    # the table plane z = 0 seen straight down from 1 m: depth along the axis is 1 m everywhere
    np.testing.assert_allclose(out.depth_m, HEIGHT_M, atol=2e-3)


def test_square_mask_depth_and_texture_orientation(renderer):
    half, z = 0.15, 0.2
    renderer.set_garment(square(half, z), split_atlas())
    out = renderer.render()
    cam = renderer.camera
    side_px = 2 * half * cam.fx_px / (HEIGHT_M - z)
    assert out.mask.sum() == pytest.approx(side_px**2, rel=0.03)
    np.testing.assert_allclose(out.depth_m[out.mask], HEIGHT_M - z, atol=2e-3)
    ys, xs = np.nonzero(out.mask)
    assert abs(xs.mean() + 0.5 - cam.cx_px) < 1 and abs(ys.mean() + 0.5 - cam.cy_px) < 1
    top = out.rgb[int(ys.min()) + 3, int(cam.cx_px)].astype(int)  # image top = world +y = atlas v = 1
    bottom = out.rgb[int(ys.max()) - 3, int(cam.cx_px)].astype(int)
    assert top[0] > 100 and top[1] < 30 and top[2] < 30, top  # red
    assert bottom[1] > 100 and bottom[0] < 30, bottom  # green
    assert not (out.rgb[out.mask][:, 2] > 100).any()  # the back half of the atlas (blue) is not on the front


def test_visibility_by_depth_test(renderer):
    renderer.set_garment(square(0.15, 0.1, two_layers=True), split_atlas())
    out = renderer.render()
    points = np.array([
        [0.05, 0.05, 0.1],  # on the top layer: visible
        [0.05, 0.05, 0.08],  # on the bottom layer, under the top one: hidden
        [0.05, 0.05, 0.0],  # table under the square: hidden
        [0.3, 0.2, 0.0],  # table beside it: visible
        [5.0, 0.0, 0.0],  # outside the image
    ])  # fmt: skip
    proj = project_points(renderer.camera, points, out.depth_m)
    assert proj.in_frame.tolist() == [True, True, True, True, False]
    assert proj.visible.tolist() == [True, False, False, True, False]


def test_inside_is_shaded_darker_and_culling_drops_it():
    camera = top_camera()
    flipped = square(0.15, 0.1)
    flipped = GarmentMesh(**{**flipped.__dict__, "faces": flipped.faces[:, ::-1].copy()})  # outside faces down
    outs = []
    for cull in (False, True):
        with Renderer(camera, Scene(cull_inside=cull)) as r:
            r.set_garment(flipped, Image.new("RGB", (8, 8), "white"))
            outs.append(r.render())
    two_sided, culled = outs
    assert two_sided.mask.sum() > 1000 and not culled.mask.any()
    with Renderer(camera) as r:
        r.set_garment(square(0.15, 0.1), Image.new("RGB", (8, 8), "white"))
        outside = r.render()
    assert two_sided.rgb[two_sided.mask].mean() < outside.rgb[outside.mask].mean()


def test_grippers_are_drawn_outside_the_mask(renderer):
    renderer.set_garment(square(0.1, 0.01), split_atlas())
    without = renderer.render()
    with_grippers = renderer.render(grippers=[GripperPose((0.25, 0.0, 0.2)), GripperPose((-0.25, 0.0, 0.2), True)])
    changed = np.abs(with_grippers.rgb.astype(int) - without.rgb.astype(int)).sum(axis=2) > 30
    assert changed.sum() > 100
    assert not (changed & with_grippers.mask).any()
    assert (with_grippers.depth_m[changed] < HEIGHT_M - 0.1).all()  # the boxes stand above the table


def test_garment_render_and_keypoint_visibility():
    mesh = synthesize_mesh(
        load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml"), 3, MeshConfig(edge_length_m=0.04)
    )
    with Renderer(top_camera(320, 240)) as r:
        r.set_garment(mesh, split_atlas(256))
        lifted = mesh.vertices + (0, 0, 0.05)
        out = r.render(lifted)
        front = [ids[0] for ids in mesh.keypoint_vertices.values()]
        proj = project_points(r.camera, lifted[front], out.depth_m)
    assert 0.1 < out.mask.mean() < 0.9
    assert proj.visible.all()  # a flat garment front up: every keypoint's front copy is seen
    # front-atlas colours (red/green), except the inside of the back panel seen through the lower front neckline
    rgb = out.rgb.astype(int)
    blue = out.mask & (rgb[..., 2] > rgb[..., :2].max(axis=2))
    assert 0 < blue.sum() < 0.05 * out.mask.sum()
    neck_y = proj.pixels[[list(mesh.keypoint_vertices).index(k) for k in ("neck_left", "neck_right")], 1].max()
    assert np.nonzero(blue)[0].max() < neck_y + 30  # the blue is at the neck


def test_the_background_shows_only_where_the_table_does_not_reach():
    with Renderer(top_camera(), Scene(background=Background(colour=(1.0, 0.0, 0.0)))) as r:
        assert not (r.render().rgb[..., 0] > 200).any()  # 1 m up, 60 degrees: the 3 m table covers the view
        side = r.render(camera=PinholeCamera.look_at((0, -2.0, 0.3), (0, 0, 0.2), W, H, 60.0)).rgb
        assert ((side[..., 0] > 200) & (side[..., 1] < 50)).mean() > 0.2  # the red background above the horizon


def test_each_frame_starts_from_the_bare_table(renderer):
    """The cached table layer is copied under every frame: nothing of an earlier frame's garment remains."""
    renderer.set_garment(square(0.1, 0.01), split_atlas())
    bare = renderer.render(np.full((4, 3), 10.0))  # every vertex far outside the view
    first = renderer.render(renderer._mesh.vertices + (0.2, 0, 0))
    second = renderer.render(renderer._mesh.vertices - (0.2, 0, 0))
    assert first.mask.sum() == pytest.approx(second.mask.sum(), rel=0.05) and first.mask.sum() > 500
    assert not (first.mask & second.mask).any()
    away = ~second.mask
    np.testing.assert_array_equal(second.rgb[away], bare.rgb[away])
    np.testing.assert_array_equal(second.depth_m[away], bare.depth_m[away])


def test_the_atlas_level_follows_texels_per_pixel():
    from stages.rendering.renderer import mip_level

    mesh = square(0.25, 0.0)  # 0.5 m across on half the atlas' width and all its height
    near = top_camera(500, 500)  # 60 degrees from 1 m: fx = 433 px, so 433 px per metre on the table
    # a 1000 x 1000 atlas: 1000 texels/m along u, 2000 along v, 1414 on average: 3.3 texels per pixel
    assert mip_level(mesh, (1000, 1000), near) == 2  # log2(3.3) = 1.7, the nearest level
    assert mip_level(mesh, (250, 250), near) == 0  # 0.8 texels per pixel (magnified): the full atlas
    far = PinholeCamera.look_at((0, 0, 4.0), (0, 0, 0), 500, 500, hfov_deg=60.0, up=(0, 1, 0))
    assert mip_level(mesh, (1000, 1000), far) == 3  # 13 texels per pixel, capped at the coarsest level used


def test_bad_inputs_are_named():
    with pytest.raises(ValueError, match="image size"):
        PinholeCamera(0, 10, 1, 1, 0, 0, np.eye(4))
    with pytest.raises(ValueError, match="rigid"):
        PinholeCamera(10, 10, 1, 1, 0, 0, np.ones((4, 4)))
    with pytest.raises(ValueError, match="image_path"):
        Background(kind="image")
    with Renderer(top_camera()) as r:
        with pytest.raises(ValueError, match="image size"):
            r.render(camera=top_camera(64, 64))
        with pytest.raises(RuntimeError, match="set_garment"):
            r.set_texture(split_atlas())
        r.set_garment(square(0.1, 0.0), split_atlas())
        with pytest.raises(ValueError, match=r"vertices_m has shape \(3, 3\), the garment \(4, 3\)"):
            r.render(np.zeros((3, 3)))


def test_rasterize_in_calling_thread_keeps_a_chosen_thread_count(monkeypatch):
    from stages.rendering import rasterize_in_calling_thread

    monkeypatch.delenv("LP_NUM_THREADS", raising=False)
    rasterize_in_calling_thread()
    assert os.environ["LP_NUM_THREADS"] == "0"
    monkeypatch.setenv("LP_NUM_THREADS", "3")
    rasterize_in_calling_thread()
    assert os.environ["LP_NUM_THREADS"] == "3"


def test_two_sided_faces_are_those_whose_inside_can_show():
    from stages.rendering.renderer import two_sided_faces

    hoodie = synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / "hoodie.yaml"), 0, MeshConfig())
    two_sided = two_sided_faces(hoodie, 0.1)
    part = np.asarray(hoodie.part_names)[hoodie.face_part]
    assert two_sided[part == "hood"].all()  # a small part that lies open: its inside shows anywhere
    body = part == "body"
    assert 0.1 < two_sided[body].mean() < 0.6  # the body only near the neck and the hem
    centre = hoodie.vertices[hoodie.faces].mean(axis=1)
    middle = (np.abs(centre[:, 1] - np.median(centre[body, 1])) < 0.03) & (np.abs(centre[:, 0]) < 0.05)
    assert not two_sided[body & middle].any()  # the middle of the body is far from every opening
    assert two_sided_faces(square(0.3, 0.0), 0.1).all()  # one layer: every edge open, one small part


@pytest.mark.parametrize("template", ["tshirt_short", "hoodie"])
def test_one_sided_faces_change_nothing_on_a_flat_garment(template):
    """Under a hoodie's hood the body's inside shows through the neck, 10+ cm from the hood's opening along the
    cloth but near it in the flat layout: it stays two-sided (measured along the cloth, 50 pixels went missing)."""
    from stages.rendering import head_camera

    mesh = synthesize_mesh(load_template(DEFAULT_TEMPLATES_DIR / f"{template}.yaml"), 0, MeshConfig())
    resting = mesh.vertices + (0, 0, 0.003 - mesh.vertices[:, 2].min())
    outs = []
    for within in (0.1, None):
        with Renderer(head_camera(320, 240), Scene(inside_visible_within_m=within)) as r:
            r.set_garment(mesh, split_atlas(256))
            outs.append(r.render(resting))
    assert (outs[0].mask != outs[1].mask).sum() <= 3
    assert (np.abs(outs[0].rgb.astype(int) - outs[1].rgb.astype(int)).max(axis=2) > 8).sum() <= 3
    with pytest.raises(ValueError, match="inside_visible_within_m"):
        Scene(inside_visible_within_m=0.0)
