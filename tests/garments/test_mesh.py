import numpy as np
import pytest
import trimesh
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.io import MESH_OBJ, SIM_OBJ, load_garment, write_garment
from stages.garments.mesh import BACK, FRONT, SEAM, MeshConfig, synthesize_mesh
from stages.garments.preview import preview_grid, render_preview
from stages.garments.template import load_template
from stages.garments.validity import check_mesh
from tests.conftest import TEMPLATE_NAMES
from tests.welded_mesh import assert_loads_welded

TEMPLATES = {n: load_template(DEFAULT_TEMPLATES_DIR / f"{n}.yaml") for n in TEMPLATE_NAMES}


@pytest.mark.parametrize("name", TEMPLATE_NAMES)
@settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(min_value=0, max_value=2**32 - 1))
def test_random_garments_are_valid_at_simulation_scale(name, seed):
    mesh = synthesize_mesh(TEMPLATES[name], seed)
    validity = check_mesh(mesh)
    assert validity.valid, validity.problems
    assert 1500 <= validity.n_vertices <= 4500
    assert validity.max_keypoint_error_m <= 1e-9
    assert validity.min_angle_deg >= 10.0
    assert validity.self_intersecting_pairs == 0


@pytest.mark.parametrize("name", TEMPLATE_NAMES)
def test_same_seed_same_mesh_other_seed_other_mesh(name):
    a, b, c = (synthesize_mesh(TEMPLATES[name], s) for s in (7, 7, 8))
    assert np.array_equal(a.vertices, b.vertices) and np.array_equal(a.faces, b.faces)
    assert a.keypoints_xy == b.keypoints_xy
    assert a.keypoints_xy != c.keypoints_xy


def test_edge_length_is_the_resolution_knob():
    t = TEMPLATES["tshirt_short"]
    coarse, fine = (synthesize_mesh(t, 1, MeshConfig(edge_length_m=h)) for h in (0.03, 0.015))
    ratio = len(fine.vertices) / len(coarse.vertices)
    assert 3.0 < ratio < 5.0  # vertex count scales with 1 / edge length squared
    mean_coarse = check_mesh(coarse).edge_length_mean_m
    assert 0.5 * 0.03 < mean_coarse < 1.05 * 0.03


@pytest.mark.parametrize("bad", [{"edge_length_m": 0.0}, {"edge_length_m": 1.0}, {"min_angle_deg": 40}])
def test_config_rejects_out_of_range_values(bad):
    with pytest.raises(ValueError, match=next(iter(bad))):
        MeshConfig(**bad)


@pytest.mark.parametrize("name", TEMPLATE_NAMES)
def test_two_layers_welded_along_seams_with_z_profile(name):
    t = TEMPLATES[name]
    mesh = synthesize_mesh(t, 5)
    z = mesh.vertices[:, 2]
    seam = mesh.vertex_layer == SEAM
    assert seam.any() and np.all(z[seam] == 0)
    assert np.all(z[mesh.vertex_layer == FRONT] > 0) and np.all(z[mesh.vertex_layer == BACK] < 0)
    assert np.abs(z).max() <= t.spec.profile.thickness_m / 2 + 1e-12
    # every seam vertex belongs to faces of both layers
    in_front = np.zeros(len(z), bool)
    in_back = np.zeros(len(z), bool)
    in_front[mesh.faces[mesh.face_layer == FRONT].ravel()] = True
    in_back[mesh.faces[mesh.face_layer == BACK].ravel()] = True
    assert np.all(in_front[seam] & in_back[seam])
    # outward normals: +z on the front, -z on the back
    normals = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False).face_normals
    assert np.all(normals[mesh.face_layer == FRONT, 2] > 0) and np.all(normals[mesh.face_layer == BACK, 2] < 0)


def test_keypoints_map_to_vertices_on_both_layers_off_the_seam():
    mesh = synthesize_mesh(TEMPLATES["tshirt_short"], 2)
    assert len(mesh.keypoint_vertices["armpit_left"]) == 1  # on a seam: one shared vertex
    assert len(mesh.keypoint_vertices["neck_front"]) == 1  # on the front neckline only
    hem = mesh.keypoint_vertices["waist_left"]
    assert len(hem) == 1  # the hem corner is on the side seam
    xy = mesh.vertices[list(mesh.keypoint_vertices["neck_back"]), :2]
    assert np.allclose(xy, mesh.keypoints_xy["neck_back"])
    trousers = synthesize_mesh(TEMPLATES["trousers"], 2)
    front, back = trousers.keypoint_vertices["waist_front"]  # open waist: a copy per layer
    assert trousers.vertex_layer[front] == FRONT and trousers.vertex_layer[back] == BACK


def test_parts_and_uv_atlas():
    mesh = synthesize_mesh(TEMPLATES["hoodie"], 4)
    assert mesh.part_names == ("body", "sleeve_left", "sleeve_right", "hood")
    hood = mesh.part_names.index("hood")
    assert np.all(mesh.face_layer[mesh.face_part == hood] == BACK)  # the hood flap is in the back layer
    for part in range(len(mesh.part_names)):
        assert (mesh.face_part == part).sum() > 100
    left = mesh.vertices[mesh.vertex_part == mesh.part_names.index("sleeve_left"), 0]
    assert left.max() < 0  # left sleeve on the left
    uv = mesh.uv[mesh.face_uv]
    assert uv.min() >= 0 and uv.max() <= 1
    assert np.all(uv[mesh.face_layer == FRONT][..., 0] <= 0.5) and np.all(uv[mesh.face_layer == BACK][..., 0] >= 0.5)


def _broken(mesh, **arrays):
    from dataclasses import replace

    return check_mesh(replace(mesh, **arrays))


def test_validity_detects_broken_meshes():
    mesh = synthesize_mesh(TEMPLATES["vest"], 1)
    assert check_mesh(mesh).valid

    flipped = mesh.faces.copy()
    flipped[0] = flipped[0, ::-1]
    assert any("inverted" in p for p in _broken(mesh, faces=flipped).problems)

    doubled = np.vstack([mesh.faces, mesh.faces[:1]])
    layers = np.concatenate([mesh.face_layer, mesh.face_layer[:1]])
    assert any("non-manifold" in p for p in _broken(mesh, faces=doubled, face_layer=layers).problems)

    lifted = mesh.vertices.copy()
    lifted[np.flatnonzero(mesh.vertex_layer == BACK)[0], 2] = 0.01
    assert any("crosses" in p for p in _broken(mesh, vertices=lifted).problems)

    inner = np.flatnonzero(mesh.vertex_layer == BACK)
    pierced = mesh.vertices.copy()
    pierced[inner[len(inner) // 2], 2] = 0.2  # a spike of the back layer through the front one
    broken = _broken(mesh, vertices=pierced)
    assert broken.self_intersecting_pairs > 0
    assert any("self-intersecting triangle pairs (open3d)" in p for p in broken.problems)

    moved = mesh.vertices.copy()
    moved[mesh.keypoint_vertices["neck_front"][0], 0] += 0.001
    assert any("keypoint" in p for p in _broken(mesh, vertices=moved).problems)

    collapsed = mesh.vertices.copy()
    a, b, c = mesh.faces[10]
    collapsed[c] = (collapsed[a] + collapsed[b]) / 2
    assert not _broken(mesh, vertices=collapsed).valid


def test_files_round_trip_and_load_in_trimesh(tmp_path):
    mesh = synthesize_mesh(TEMPLATES["tshirt_long"], 9)
    write_garment(mesh, tmp_path, check_mesh(mesh).metrics())
    loaded = load_garment(tmp_path)
    for key in ("vertices", "faces", "uv", "face_uv", "vertex_layer", "face_part", "seam_edges", "open_edges"):
        assert np.array_equal(getattr(loaded, key), getattr(mesh, key)), key
    assert loaded.keypoint_vertices == mesh.keypoint_vertices and loaded.part_names == mesh.part_names

    other = trimesh.load(tmp_path / MESH_OBJ, process=False, force="mesh")
    assert len(other.faces) == len(mesh.faces)
    assert other.visual.kind == "texture" and other.visual.uv.shape[1] == 2
    assert np.allclose(other.bounds, [mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)], atol=1e-6)


def test_blocked_self_intersection_search_finds_what_open3d_finds_over_all_pairs():
    import open3d as o3d

    from stages.garments.open3d_checks import self_intersecting_pairs

    mesh = synthesize_mesh(TEMPLATES["vest"], 2)
    crumpled = mesh.vertices.copy()  # the lower half folded over the upper one and shaken: hundreds of crossings
    y0 = np.median(crumpled[:, 1])
    low = crumpled[:, 1] < y0
    crumpled[low, 1] = 2 * y0 - crumpled[low, 1]
    crumpled[low, 2] = 0.01 - crumpled[low, 2]
    crumpled += np.random.default_rng(0).normal(0, 0.004, crumpled.shape)
    whole = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(crumpled), o3d.utility.Vector3iVector(mesh.faces))
    expected = np.unique(np.sort(np.asarray(whole.get_self_intersecting_triangles()), axis=1), axis=0)
    assert len(expected) > 100
    np.testing.assert_array_equal(self_intersecting_pairs(crumpled, mesh.faces), expected)


@pytest.mark.parametrize("name", TEMPLATE_NAMES)
def test_welded_sim_obj_keeps_the_layers_sewn_in_trimesh_and_open3d(tmp_path, name):
    mesh = synthesize_mesh(TEMPLATES[name], 3)
    write_garment(mesh, tmp_path)
    assert_loads_welded(tmp_path / SIM_OBJ, mesh)


def test_preview_and_grid_show_the_garment():
    images = [render_preview(synthesize_mesh(TEMPLATES[n], 0), panel_px=200) for n in ("vest", "trousers")]
    assert images[0].size == (400, 212)
    pixels = np.asarray(images[0])
    assert (pixels[..., 0] > 200).mean() < 0.99 and (pixels == [210, 40, 40]).all(axis=2).any()  # drawn, seams red
    grid = preview_grid(images, columns=2, tile_px=100)
    assert grid.size[0] == 200


def test_a_sample_whose_outline_crosses_itself_is_refused(tmp_path):
    from stages.garments.mesh import MeshSynthesisError
    from tests.conftest import edited_template

    def edit(d):  # the central shape is fine, but the left waist corner may be dragged past the right one
        d["keypoints"]["waist_left"]["range_m"]["x"] = [-0.5, 0.5]

    template = load_template(edited_template(tmp_path, "tshirt_short", edit))
    refused = 0
    for seed in range(12):
        try:
            assert check_mesh(synthesize_mesh(template, seed)).valid
        except MeshSynthesisError as exc:
            assert "tshirt_short.yaml: layers.front: the sampled outline crosses itself" in str(exc)
            refused += 1
    assert 0 < refused < 12
