"""Garment templates: the typed schema of a template file, loading with located errors, and keypoint sampling.

A template is a YAML file a user edits (see ``templates/*.yaml``): named 2D keypoints in metres with
randomization ranges, border edges between keypoints (Bezier control points in the edge's own frame, so they
follow the keypoints), the outline of each layer as a keypoint loop, the parts, and which edges are seams.
"""

from __future__ import annotations

import hashlib
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Literal

import numpy as np
import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from .curves import control_polygon, sample_curve
from .keypoints import DETECTOR_CHANNELS, KEYPOINT_NAMES, Category, mirror_name

LAYERS = ("front", "back")
BODY_PART = "body"  # the part every triangle belongs to unless a listed part claims it


class TemplateError(ValueError):
    """A template file is invalid; the message names the file and the field."""

    def __init__(self, source: str, field: str, message: str):
        self.source, self.field, self.message = source, field, message
        super().__init__(f"{source}: {field}: {message}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)


class Range(_Strict):
    """Uniform offsets in metres added to a keypoint's nominal position."""

    x: tuple[float, float] = (0.0, 0.0)
    y: tuple[float, float] = (0.0, 0.0)

    @field_validator("x", "y")
    @classmethod
    def _ordered(cls, value: tuple[float, float]) -> tuple[float, float]:
        if value[0] > value[1]:
            raise ValueError(f"min {value[0]} > max {value[1]}")
        return value


class KeypointSpec(_Strict):
    """Either a nominal position ``xy`` (metres) with a ``range_m``, or ``mirror``: the x-mirror of another."""

    xy: tuple[float, float] | None = None
    range_m: Range = Range()
    mirror: str | None = None

    @model_validator(mode="after")
    def _xy_or_mirror(self) -> KeypointSpec:
        if (self.xy is None) == (self.mirror is None):
            raise ValueError("give exactly one of 'xy' or 'mirror'")
        if self.mirror is not None and self.range_m != Range():
            raise ValueError("a mirrored keypoint takes its range from the keypoint it mirrors")
        return self


class EdgeSpec(_Strict):
    """A border curve from one keypoint to another.

    ``controls`` are Bezier control points as ``[t, n]``: ``t`` along the chord (0 at ``from``, 1 at ``to``),
    ``n`` the offset to the left of the chord direction, as a fraction of the chord length. ``seam`` edges are
    sewn: front and back share their vertices. ``mirrored`` also declares the x-mirror of the edge.
    """

    start: str = Field(alias="from")
    end: str = Field(alias="to")
    controls: tuple[tuple[float, float], ...] = ()
    seam: bool = False
    mirrored: bool = False


class ProfileSpec(_Strict):
    """The heuristic z profile: a quarter ellipse of the distance to the nearest seam."""

    thickness_m: float = Field(0.05, gt=0, le=0.3, description="total front-to-back thickness, metres")
    width_m: float = Field(0.09, gt=0, le=0.5, description="distance from a seam at which z is full, metres")


class TemplateSpec(_Strict):
    """The schema of a template file."""

    name: str = Field(pattern=r"^[a-z][a-z0-9_]*$")
    category: Category
    description: str = ""
    keypoints: dict[str, KeypointSpec]
    edges: tuple[EdgeSpec, ...]
    layers: dict[Literal["front", "back"], tuple[str, ...]]
    parts: dict[str, tuple[str, ...]] = {}
    profile: ProfileSpec = ProfileSpec()


@dataclass(frozen=True)
class Edge:
    """A resolved border edge (mirrors expanded)."""

    start: str
    end: str
    controls: tuple[tuple[float, float], ...]
    seam: bool

    @property
    def key(self) -> frozenset[str]:
        return frozenset((self.start, self.end))


def sample_edge(edge: Edge, points: Mapping[str, np.ndarray], start: str, end: str, spacing_m: float) -> np.ndarray:
    """Points along the edge from keypoint ``start`` to ``end`` (its two ends, in either order), evenly spaced by
    arc length.

    Both keypoints are included exactly; the number of segments is the smallest that keeps each one no longer
    than ``spacing_m``.
    """
    control = control_polygon(points[edge.start], points[edge.end], edge.controls)
    if (edge.start, edge.end) != (start, end):
        control = control[::-1]
    return sample_curve(control, spacing_m)


@dataclass(frozen=True)
class GarmentTemplate:
    """A validated template: what mesh synthesis consumes."""

    spec: TemplateSpec
    edges: tuple[Edge, ...]
    source: str  # file path, for messages
    sha256: str  # of the file bytes: the template's content id

    @property
    def name(self) -> str:
        return self.spec.name

    @property
    def category(self) -> Category:
        return self.spec.category

    def edge_between(self, a: str, b: str) -> Edge | None:
        return self._edge_index.get(frozenset((a, b)))

    @cached_property
    def _edge_index(self) -> dict[frozenset[str], Edge]:
        return {e.key: e for e in self.edges}

    def central_keypoints(self) -> dict[str, np.ndarray]:
        """Keypoints at the centre of their ranges: the typical garment, checked when a template loads."""
        return _resolve_keypoints(self.spec, lambda lo, hi: (lo + hi) / 2)

    def sample_keypoints(self, rng: np.random.Generator) -> dict[str, np.ndarray]:
        """Keypoints drawn uniformly within their ranges; mirrored keypoints follow their source."""
        return _resolve_keypoints(self.spec, lambda lo, hi: rng.uniform(lo, hi) if hi > lo else lo)


def _resolve_keypoints(spec: TemplateSpec, draw) -> dict[str, np.ndarray]:
    points: dict[str, np.ndarray] = {}
    for name in sorted(spec.keypoints):  # sorted: the draw order, hence the shape, is independent of file order
        kp = spec.keypoints[name]
        if kp.xy is not None:
            points[name] = np.array(kp.xy, dtype=np.float64) + (draw(*kp.range_m.x), draw(*kp.range_m.y))
    for name, kp in spec.keypoints.items():
        if kp.mirror is not None:
            points[name] = points[kp.mirror] * (-1.0, 1.0)
    return points


def load_template(path: str | Path) -> GarmentTemplate:
    """Load and validate a template file; raise :class:`TemplateError` naming the file and field."""
    path = Path(path)
    source = str(path)
    try:
        raw_bytes = path.read_bytes()
    except OSError as exc:
        raise TemplateError(source, "<file>", f"cannot read: {exc.strerror}") from exc
    try:
        raw = yaml.safe_load(raw_bytes)
    except yaml.YAMLError as exc:
        raise TemplateError(source, "<yaml>", str(exc)) from exc
    if not isinstance(raw, dict):
        raise TemplateError(source, "<root>", "expected a mapping of template fields")
    try:
        spec = TemplateSpec.model_validate(raw)
    except ValidationError as exc:
        first = exc.errors()[0]
        field = ".".join(str(p) for p in first["loc"]) or "<root>"
        message = first["msg"].removeprefix("Value error, ")
        raise TemplateError(source, field, message) from None
    if spec.name != path.stem:
        raise TemplateError(source, "name", f"{spec.name!r} differs from the file name {path.stem!r}")
    edges = _check_references(spec, source)
    template = GarmentTemplate(spec, edges, source, hashlib.sha256(raw_bytes).hexdigest())
    _check_outlines(template)
    return template


def _check_references(spec: TemplateSpec, source: str) -> tuple[Edge, ...]:
    """Names exist, loops are closed by edges, the category's detector keypoints are all there."""
    for name, kp in spec.keypoints.items():
        if name not in KEYPOINT_NAMES:
            raise TemplateError(source, f"keypoints.{name}", f"unknown keypoint {name!r}")
        if kp.mirror is not None:
            target = spec.keypoints.get(kp.mirror)
            if target is None:
                raise TemplateError(source, f"keypoints.{name}.mirror", f"unknown keypoint {kp.mirror!r}")
            if target.mirror is not None:
                raise TemplateError(source, f"keypoints.{name}.mirror", "cannot mirror a mirrored keypoint")
    for name in DETECTOR_CHANNELS[spec.category]:
        if name not in spec.keypoints:
            raise TemplateError(source, "keypoints", f"missing {name!r}, a {spec.category.value} keypoint")

    edges: list[Edge] = []
    for i, e in enumerate(spec.edges):
        for field, kp in (("from", e.start), ("to", e.end)):
            if kp not in spec.keypoints:
                raise TemplateError(source, f"edges.{i}.{field}", f"unknown keypoint {kp!r}")
        if e.start == e.end:
            raise TemplateError(source, f"edges.{i}", "an edge needs two different keypoints")
        edges.append(Edge(e.start, e.end, e.controls, e.seam))
        if e.mirrored:
            a, b = mirror_name(e.start), mirror_name(e.end)
            for kp in (a, b):
                if kp not in spec.keypoints:
                    raise TemplateError(source, f"edges.{i}.mirrored", f"mirror keypoint {kp!r} is not defined")
            edges.append(Edge(a, b, tuple((t, -n) for t, n in e.controls), e.seam))
    seen: set[frozenset[str]] = set()
    for e in edges:
        if e.key in seen:
            raise TemplateError(source, "edges", f"two edges between {e.start} and {e.end}")
        seen.add(e.key)

    for layer in LAYERS:
        if layer not in spec.layers:
            raise TemplateError(source, "layers", f"missing layer {layer!r}")
    loops = {f"layers.{k}": v for k, v in spec.layers.items()} | {f"parts.{k}": v for k, v in spec.parts.items()}
    for field, loop in loops.items():
        if len(loop) < 3:
            raise TemplateError(source, field, "a loop needs at least three keypoints")
        for j, kp in enumerate(loop):
            if kp not in spec.keypoints:
                raise TemplateError(source, f"{field}.{j}", f"unknown keypoint {kp!r}")
    for layer in LAYERS:
        loop = spec.layers[layer]
        for j, a in enumerate(loop):
            b = loop[(j + 1) % len(loop)]
            if frozenset((a, b)) not in seen:
                raise TemplateError(source, f"layers.{layer}.{j}", f"no edge between {a} and {b}")
    layer_edges = {
        layer: {frozenset((a, loop[(j + 1) % len(loop)])) for j, a in enumerate(loop)}
        for layer, loop in spec.layers.items()
    }
    for e in edges:
        if e.seam and not all(e.key in layer_edges[layer] for layer in LAYERS):
            raise TemplateError(source, "edges", f"seam {e.start}-{e.end} must be on the outline of both layers")
    for part in spec.parts:
        if part == BODY_PART:
            raise TemplateError(source, f"parts.{part}", f"{BODY_PART!r} is implicit: the rest of each layer")
    used = {kp for e in edges for kp in (e.start, e.end)}
    for name in spec.keypoints:
        if name not in used:
            raise TemplateError(source, f"keypoints.{name}", "not on any edge (keypoints lie on the border)")
    return tuple(edges)


def _check_outlines(template: GarmentTemplate) -> None:
    """The central outline of each layer must be a simple closed curve."""
    from shapely.geometry import LineString

    points = template.central_keypoints()
    for layer in LAYERS:
        loop = template.spec.layers[layer]
        curves = []
        for j, a in enumerate(loop):
            b = loop[(j + 1) % len(loop)]
            curves.append(((a, b), LineString(sample_edge(template.edge_between(a, b), points, a, b, 0.005))))
        for i, (ab, ci) in enumerate(curves):
            for k in range(i + 1, len(curves)):
                cd, ck = curves[k]
                adjacent = k == i + 1 or (i == 0 and k == len(curves) - 1)
                shared = ci.intersection(ck)
                touches_only_at_end = adjacent and shared.geom_type == "Point"
                if not shared.is_empty and not touches_only_at_end:
                    raise TemplateError(
                        template.source,
                        f"layers.{layer}",
                        f"outline self-intersects: edge {ab[0]}-{ab[1]} crosses edge {cd[0]}-{cd[1]}",
                    )
