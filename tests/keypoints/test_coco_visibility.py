"""COCO files read back by pycocotools, and visibility labels decided by the depth test against the render: a
keypoint under a folded part or under a gripper is hidden, one outside the image unlabelled."""

import json

import numpy as np
import pytest

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.keypoints import DETECTOR_CHANNELS, Category
from stages.garments.mesh import MeshConfig, synthesize_mesh
from stages.garments.template import load_template
from stages.keypoints.capture import keypoint_flags
from stages.keypoints.coco import (
    HIDDEN,
    UNLABELLED,
    VISIBLE,
    annotation,
    coco_category,
    decode_mask,
    read_coco,
    template_skeleton,
    write_coco,
)
from stages.rendering import GripperPose, PinholeCamera, Renderer


def test_coco_file_loads_in_pycocotools_and_reads_back(tmp_path):
    from pycocotools.coco import COCO

    template = load_template(DEFAULT_TEMPLATES_DIR / "vest.yaml")
    names = DETECTOR_CHANNELS[Category.VEST]
    mask = np.zeros((40, 60), bool)
    mask[5:30, 10:50] = True
    pixels = np.column_stack([np.linspace(12, 48, len(names)), np.full(len(names), 20.0)])
    flags = np.array([VISIBLE, HIDDEN, UNLABELLED] + [VISIBLE] * (len(names) - 3))
    images = [{"id": 7, "file_name": "images/0000007.jpg", "width": 60, "height": 40}]
    write_coco(tmp_path / "annotations.json", images, [annotation(1, 7, "vest", pixels, flags, mask)],
               [coco_category("vest", template_skeleton(template))], {"description": "test"})
    coco = COCO(str(tmp_path / "annotations.json"))
    category = coco.loadCats(coco.getCatIds())[0]
    assert category["keypoints"] == list(names) and category["skeleton"]
    assert all(1 <= i <= len(names) for pair in category["skeleton"] for i in pair)
    ann = coco.loadAnns(coco.getAnnIds(imgIds=[7]))[0]
    assert len(ann["keypoints"]) == 3 * len(names) and ann["num_keypoints"] == len(names) - 2
    assert (coco.annToMask(ann) == mask).all()
    label = read_coco(tmp_path / "annotations.json")[0]
    assert label.names == list(names) and (label.flags == flags).all()
    assert np.allclose(label.points[0], pixels[0]) and (label.points[2] == 0).all()  # unlabelled: 0, 0
    assert (decode_mask(label, tmp_path) == mask).all()  # no mask file: the RLE


def test_reading_refuses_unknown_keypoint_names(tmp_path):
    data = {"images": [], "annotations": [], "categories": [{"id": 1, "name": "vest", "keypoints": ["elbow"]}]}
    (tmp_path / "a.json").write_text(json.dumps(data))
    with pytest.raises(ValueError, match="elbow"):
        read_coco(tmp_path / "a.json")


@pytest.fixture(scope="module")
def shirt():
    template = load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml")
    mesh = synthesize_mesh(template, 0, MeshConfig(edge_length_m=0.03))
    flat = mesh.vertices - mesh.vertices.mean(axis=0) * (1, 1, 0)
    flat[:, 2] = np.clip(flat[:, 2], -0.002, 0.002) + 0.003  # two layers 4 mm apart, on the table
    return mesh, flat


def _labels(renderer, camera, mesh, vertices, grippers=()):
    frame = renderer.render(vertices, grippers, camera=camera)
    names = list(DETECTOR_CHANNELS[Category.TSHIRT])
    points = np.array([vertices[list(mesh.keypoint_vertices[n])].mean(axis=0) for n in names])
    _, flags = keypoint_flags(camera, points, frame.depth_m, 0.006)
    return dict(zip(names, flags))


def test_a_keypoint_under_a_fold_or_a_gripper_is_hidden_and_one_out_of_frame_unlabelled(shirt):
    mesh, flat = shirt
    camera = PinholeCamera.look_at((0.0, 0.0, 1.4), (0.0, 0.0, 0.0), 360, 360, 60.0, up=(0.0, 1.0, 0.0))
    with Renderer(camera) as renderer:
        renderer.set_garment(mesh, None)
        lying = _labels(renderer, camera, mesh, flat)
        assert lying["neck_front"] == VISIBLE and lying["waist_left"] == VISIBLE
        folded = flat.copy()  # the bottom half folded up over the top, 2 cm above it
        below = folded[:, 1] < 0
        folded[below, 1] *= -1
        folded[below, 2] = 0.02 - folded[below, 2]
        after = _labels(renderer, camera, mesh, folded)
        assert after["neck_front"] == HIDDEN and after["neck_back"] == HIDDEN  # under the folded half
        assert after["waist_left"] == VISIBLE and after["waist_right"] == VISIBLE  # on top of it
        assert after["sleeve_left_top"] == VISIBLE
        tip = flat[list(mesh.keypoint_vertices["sleeve_left_top"])].mean(axis=0)
        gripped = _labels(renderer, camera, mesh, flat, [GripperPose(tuple(tip + (0.0, 0.0, 0.02)), closed=True)])
        assert gripped["sleeve_left_top"] == HIDDEN and gripped["sleeve_right_top"] == VISIBLE
        aside = PinholeCamera.look_at((0.45, 0.0, 0.8), (0.45, 0.0, 0.0), 360, 360, 40.0, up=(0.0, 1.0, 0.0))
        seen = _labels(renderer, aside, mesh, flat)
        assert seen["sleeve_left_top"] == UNLABELLED and seen["sleeve_right_top"] == VISIBLE
