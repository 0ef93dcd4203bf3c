"""Keypoint names: the one place they are defined.

Templates, meshes, simulation, policies and the keypoint detector all refer to keypoints by these names.
Side convention: ``*_left`` keypoints lie at x < 0 in the template frame, i.e. on the viewer's left when the
garment lies front-up and is seen from above. Flipping a garment swaps left and right (:func:`mirror_name`).
"""

from __future__ import annotations

from enum import Enum
from types import MappingProxyType
from typing import Mapping


class Category(str, Enum):
    """Garment categories of the paper (t-shirts include short and long sleeves)."""

    TSHIRT = "tshirt"
    VEST = "vest"
    HOODIE = "hoodie"
    TROUSERS = "trousers"


_TSHIRT = (
    "neck_left", "neck_right",
    "shoulder_left", "shoulder_right",
    "sleeve_left_top", "sleeve_left_bottom",
    "sleeve_right_top", "sleeve_right_bottom",
    "armpit_left", "armpit_right",
    "waist_left", "waist_right",
    "neck_back", "neck_front",
)  # fmt: skip

# Detector channels per category, in channel order (the authors' counts: 14 / 10 / 14 / 8).
DETECTOR_CHANNELS: Mapping[Category, tuple[str, ...]] = MappingProxyType(
    {
        Category.TSHIRT: _TSHIRT,
        Category.VEST: tuple(n for n in _TSHIRT if not n.startswith("sleeve_")),
        # The hood lies over the back neckline, so a hoodie trades neck_back for the hood's top.
        Category.HOODIE: tuple(n for n in _TSHIRT if n != "neck_back") + ("hood_top",),
        Category.TROUSERS: (
            "waist_left",
            "waist_right",
            "leg_left_outer",
            "leg_left_inner",
            "leg_right_outer",
            "leg_right_inner",
            "crotch",
            "waist_front",
        ),  # fmt: skip
    }
)

# Every keypoint name a template may use: the detector channels of all categories.
KEYPOINT_NAMES: frozenset[str] = frozenset(n for names in DETECTOR_CHANNELS.values() for n in names)


def mirror_name(name: str) -> str:
    """The name of the keypoint on the other side (``sleeve_left_top`` <-> ``sleeve_right_top``)."""
    parts = name.split("_")
    swap = {"left": "right", "right": "left"}
    return "_".join(swap.get(p, p) for p in parts)
