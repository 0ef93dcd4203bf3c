import pytest

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.keypoints import DETECTOR_CHANNELS, KEYPOINT_NAMES, Category, mirror_name
from stages.garments.template import TemplateError, load_template
from tests.conftest import TEMPLATE_NAMES, edited_template


def test_five_templates_in_four_categories():
    assert TEMPLATE_NAMES == ["hoodie", "trousers", "tshirt_long", "tshirt_short", "vest"]
    categories = {load_template(DEFAULT_TEMPLATES_DIR / f"{n}.yaml").category for n in TEMPLATE_NAMES}
    assert categories == set(Category)


def test_detector_channel_counts_match_the_authors():
    counts = {c: len(names) for c, names in DETECTOR_CHANNELS.items()}
    assert counts == {Category.TSHIRT: 14, Category.TROUSERS: 8, Category.VEST: 10, Category.HOODIE: 14}
    for names in DETECTOR_CHANNELS.values():
        assert len(set(names)) == len(names)
        assert set(names) <= KEYPOINT_NAMES


@pytest.mark.parametrize("name", TEMPLATE_NAMES)
def test_each_template_has_its_category_keypoints(name):
    t = load_template(DEFAULT_TEMPLATES_DIR / f"{name}.yaml")
    assert set(DETECTOR_CHANNELS[t.category]) <= set(t.spec.keypoints)
    assert len(t.sha256) == 64


def test_mirror_name_swaps_sides_only():
    assert mirror_name("sleeve_left_top") == "sleeve_right_top"
    assert mirror_name("leg_right_inner") == "leg_left_inner"
    assert mirror_name("neck_front") == "neck_front"


def test_mirrored_keypoints_are_symmetric_in_samples():
    import numpy as np

    t = load_template(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml")
    points = t.sample_keypoints(np.random.default_rng(3))
    assert points["waist_right"][0] == pytest.approx(-points["waist_left"][0])
    assert points["waist_right"][1] == pytest.approx(points["waist_left"][1])


def _error(tmp_path, edit, name="tshirt_short") -> TemplateError:
    path = edited_template(tmp_path, name, edit)
    with pytest.raises(TemplateError) as info:
        load_template(path)
    assert str(path) in str(info.value), "the message names the file"
    return info.value


def test_unknown_keypoint_in_an_edge(tmp_path):
    err = _error(tmp_path, lambda d: d["edges"][2].__setitem__("from", "nek_left"))
    assert err.field == "edges.2.from" and "nek_left" in err.message


def test_unknown_keypoint_name(tmp_path):
    err = _error(tmp_path, lambda d: d["keypoints"].__setitem__("elbow_left", {"xy": [0.1, 0.1]}))
    assert err.field == "keypoints.elbow_left"


def test_self_intersecting_outline(tmp_path):
    # Drag the left waist corner far to the right: the left side seam crosses the right one.
    err = _error(tmp_path, lambda d: d["keypoints"]["waist_left"].__setitem__("xy", [0.6, -0.36]))
    assert err.field == "layers.front" and "self-intersects" in err.message


def test_missing_field(tmp_path):
    err = _error(tmp_path, lambda d: d.pop("edges"))
    assert err.field == "edges" and "required" in err.message.lower()


def test_range_min_greater_than_max(tmp_path):
    err = _error(tmp_path, lambda d: d["keypoints"]["neck_left"]["range_m"].__setitem__("x", [0.02, 0.01]))
    assert err.field == "keypoints.neck_left.range_m.x" and "min 0.02 > max 0.01" in err.message


def test_outline_step_without_an_edge(tmp_path):
    err = _error(tmp_path, lambda d: d["layers"]["front"].remove("neck_front"))
    assert err.field.startswith("layers.front.") and "no edge between" in err.message


def test_seam_missing_from_a_layer(tmp_path):
    def edit(d):  # mark the front-only neckline as a seam
        d["edges"][0]["seam"] = True

    err = _error(tmp_path, edit)
    assert "both layers" in err.message


def test_missing_category_keypoint(tmp_path):
    def edit(d):
        del d["keypoints"]["neck_back"]

    err = _error(tmp_path, edit)
    assert err.field == "keypoints" and "'neck_back', a tshirt keypoint" in err.message


def test_unreadable_yaml(tmp_path):
    path = tmp_path / "broken.yaml"
    path.write_text("name: [unclosed\n")
    with pytest.raises(TemplateError) as info:
        load_template(path)
    assert info.value.field == "<yaml>"


def test_name_must_match_file_name(tmp_path):
    err = _error(tmp_path, lambda d: d.__setitem__("name", "tshirt_other"))
    assert err.field == "name"
