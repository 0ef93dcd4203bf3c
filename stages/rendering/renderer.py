"""Headless rasterizer for garments on a table: moderngl on an EGL context.

On a CPU-only machine EGL gives Mesa's llvmpipe; with an NVIDIA driver the same code runs on the GPU. One
:class:`Renderer` owns one GL context (create one per process, like the simulator). A garment is uploaded once
(:meth:`Renderer.set_garment`: topology, UVs, texture); each frame only its vertex positions and normals change.

Render vertices are the distinct (mesh vertex, uv) corners, so a seam vertex, which has one uv per layer, is
drawn twice with the same position: the welded simulation mesh stays welded on screen.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Sequence

import moderngl
import numpy as np
import scipy.sparse as sp
from PIL import Image
from scipy.spatial import cKDTree

from stages.garments.mesh import GarmentMesh

from .camera import PinholeCamera
from .scene import Scene

_FLIP_ROWS = np.diag([1.0, -1.0, 1.0, 1.0])  # renders the image upside down: framebuffer row 0 = image top
_MAX_MIP_LEVEL = 3  # coarser levels would blend the atlas' front and back halves across u = 0.5
_GARMENT_MASK = 1.0  # what garment fragments write to the alpha channel, the mask
_JAW_HALF_OPEN_M, _JAW_HALF_CLOSED_M = 0.04, 0.008  # gripper finger offsets from the tip centre

_VERTEX_SHADER = """
#version 330
uniform mat4 view_proj;
uniform vec3 light_dir;      // towards the light, unit, world frame
uniform float intensity;
uniform float ambient;
in vec3 in_position;
in vec3 in_normal;
in vec2 in_uv;
out vec2 v_uv;
out vec2 v_light;  // light reaching the outside (x) and the inside (y) of the surface
void main() {
    // Per-vertex (Gouraud) lighting: the meshes are dense, and every varying costs llvmpipe per triangle.
    float lambert = dot(normalize(in_normal), light_dir);
    v_light = ambient + intensity * vec2(max(lambert, 0.0), max(-lambert, 0.0));
    v_uv = in_uv;
    gl_Position = view_proj * vec4(in_position, 1.0);
}
"""

_FRAGMENT_SHADER = """
#version 330
uniform sampler2D albedo;
uniform float inside_shade;  // 1 for surfaces that look the same from both sides
uniform float mask_value;    // written to alpha, the mask: 1 for the garment
uniform vec3 tint;           // multiplies the texture (white for textured surfaces)
in vec2 v_uv;
in vec2 v_light;
out vec4 f_colour_mask;
void main() {
    float light = gl_FrontFacing ? v_light.x : v_light.y * inside_shade;
    f_colour_mask = vec4(texture(albedo, v_uv).rgb * tint * light, mask_value);
}
"""

_BACKGROUND_VS = """
#version 330
in vec2 in_xy;
out vec2 v_uv;
void main() { v_uv = vec2(in_xy.x * 0.5 + 0.5, 0.5 - in_xy.y * 0.5); gl_Position = vec4(in_xy, 1.0, 1.0); }
"""
_BACKGROUND_FS = """
#version 330
uniform sampler2D image;
in vec2 v_uv;
out vec4 f_colour_mask;
void main() { f_colour_mask = vec4(texture(image, v_uv).rgb, 0.0); }
"""


def rasterize_in_calling_thread() -> None:
    """Have llvmpipe rasterize in the calling thread (``LP_NUM_THREADS=0``) unless the user set a count.

    For a process per core (parallel workers): llvmpipe otherwise starts a raster thread per core in every
    process, which oversubscribes the CPU, and the hand-offs to its threads added about a third to a frame's CPU
    time here. It does nothing on a GPU driver. Call it before the process's first :class:`Renderer`.
    """
    os.environ.setdefault("LP_NUM_THREADS", "0")


class RendererUnavailable(RuntimeError):
    """No headless OpenGL: the message says which system packages provide it."""


@dataclass(frozen=True)
class GripperPose:
    position_m: tuple[float, float, float]  # the jaw centre (tip), world frame
    closed: bool = False


@dataclass(frozen=True)
class RenderResult:
    rgb: np.ndarray  # (H, W, 3) uint8, row 0 at the top; a view into the RGBA readback (not C-contiguous)
    depth_m: np.ndarray | None  # (H, W) float32 distance along the optical axis; inf where nothing was drawn
    mask: np.ndarray | None  # (H, W) bool, garment pixels


def corner_table(mesh: GarmentMesh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Distinct (vertex, uv) corners of ``mesh``: their vertex ids, uv ids and the faces re-indexed to them."""
    n_uv = len(mesh.uv)
    keys = mesh.faces.ravel().astype(np.int64) * n_uv + mesh.face_uv.ravel()  # one int per pair: a fast 1-D unique
    unique, inverse = np.unique(keys, return_inverse=True)
    return unique // n_uv, unique % n_uv, inverse.reshape(-1, 3).astype(np.int32)


class NormalGather:
    """Area-weighted vertex normals of a fixed topology at chosen vertices, float32 and not unit length (the
    vertex shader normalizes them).

    The vertex-face incidence is a sparse matrix built once, so a frame costs three gathers, a cross product on
    contiguous coordinate rows and one sparse product.
    """

    def __init__(self, faces: np.ndarray, n_vertices: int, at_vertices: np.ndarray | None = None):
        rows = faces.T.ravel()  # corner-major: every face once per corner
        cols = np.tile(np.arange(len(faces)), 3)
        incidence = sp.csr_matrix((np.ones(len(rows), np.float32), (rows, cols)), shape=(n_vertices, len(faces)))
        self._incidence = incidence if at_vertices is None else incidence[at_vertices]
        self._corners = [np.ascontiguousarray(faces[:, k]) for k in range(3)]
        self._face_normals = np.empty((len(faces), 3), np.float32)

    def __call__(self, vertices: np.ndarray) -> np.ndarray:
        xyz = np.ascontiguousarray(vertices.T, dtype=np.float32)  # (3, n): each coordinate one contiguous row
        a, b, c = (np.take(xyz, corner, axis=1) for corner in self._corners)  # take: faster than [:, corner]
        b -= a
        c -= a
        n = self._face_normals
        for k, (i, j) in enumerate(((1, 2), (2, 0), (0, 1))):
            np.multiply(b[i], c[j], out=n[:, k])
            n[:, k] -= b[j] * c[i]
        return np.asarray(self._incidence @ n, dtype=np.float32)


def _unit_box() -> np.ndarray:
    """36 vertices (position, normal) of the box [-1, 1]^3, two triangles per side."""
    rows = []
    for axis in range(3):
        for sign in (-1.0, 1.0):
            normal = np.zeros(3)
            normal[axis] = sign
            u, w = [a for a in range(3) if a != axis]
            quad = []
            for du, dw in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                p = np.zeros(3)
                p[axis], p[u], p[w] = sign, du, dw
                quad.append(p)
            rows += [np.concatenate([quad[i], normal]) for i in (0, 1, 2, 0, 2, 3)]
    return np.array(rows, dtype=np.float32)


_UNIT_BOX = _unit_box()
_PALM_OFFSET_M, _PALM_HALF_M = (0.0, 0.0, 0.07), (0.05, 0.02, 0.015)
_FINGER_OFFSET_Z_M, _FINGER_HALF_M = 0.03, (0.006, 0.015, 0.03)


def gripper_geometry(grippers: Sequence[GripperPose]) -> np.ndarray:
    """Palm and two fingers per gripper as boxes: (36 * 3 * len(grippers), 6) position + normal rows."""
    centres, halves = [], []
    for g in grippers:
        tip = np.asarray(g.position_m, dtype=np.float32)
        gap = _JAW_HALF_CLOSED_M if g.closed else _JAW_HALF_OPEN_M
        centres += [tip + _PALM_OFFSET_M, tip + (-gap, 0, _FINGER_OFFSET_Z_M), tip + (gap, 0, _FINGER_OFFSET_Z_M)]
        halves += [_PALM_HALF_M, _FINGER_HALF_M, _FINGER_HALF_M]
    if not centres:
        return np.zeros((0, 6), np.float32)
    centres, halves = np.float32(centres)[:, None], np.float32(halves)[:, None]
    positions = _UNIT_BOX[None, :, :3] * halves + centres
    normals = np.broadcast_to(_UNIT_BOX[None, :, 3:], positions.shape)
    return np.concatenate([positions, normals], axis=2).reshape(-1, 6)


def two_sided_faces(mesh: GarmentMesh, within_m: float) -> np.ndarray:
    """Per face, whether its inside can show: a corner within ``within_m`` of an opening (``mesh.open_edges``: the
    welded garment is closed elsewhere) in the flat rest layout, where what lies under an opening is near it, or
    a face of a part small enough to lie open, every point of it within twice that of an opening (a hood, a short
    sleeve)."""
    open_vertices = np.unique(mesh.open_edges)
    if len(open_vertices) == 0:
        return np.zeros(len(mesh.faces), bool)
    corner_m = cKDTree(mesh.vertices[open_vertices]).query(mesh.vertices)[0][mesh.faces]
    two_sided = (corner_m < within_m).any(axis=1)
    face_far_m = corner_m.max(axis=1)
    for part in np.unique(mesh.face_part):
        in_part = mesh.face_part == part
        if face_far_m[in_part].max() <= 2 * within_m:
            two_sided[in_part] = True
    return two_sided


def _area(points: np.ndarray, faces: np.ndarray) -> float:
    """Total area of the triangles ``faces`` over 2-D or 3-D ``points``."""
    p = np.asarray(points, np.float64)
    e1, e2 = p[faces[:, 1]] - p[faces[:, 0]], p[faces[:, 2]] - p[faces[:, 0]]
    if p.shape[1] == 2:
        return 0.5 * float(np.abs(e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0]).sum())
    return 0.5 * float(np.linalg.norm(np.cross(e1, e2), axis=1).sum())


def mip_level(mesh: GarmentMesh, atlas_size_px: tuple[int, int], camera: PinholeCamera) -> int:
    """The mip level of the atlas with texels closest to one per pixel for ``mesh`` at rest seen by ``camera``.

    A head camera sees the cloth on the table at nearly one scale, so one level chosen per garment and camera
    stands in for the per-pixel choice of trilinear filtering (about 15% of a frame in llvmpipe, measured).
    """
    world_m2, uv_area = _area(mesh.vertices, mesh.faces), _area(mesh.uv, mesh.face_uv)
    if world_m2 <= 0 or uv_area <= 0:
        return 0
    texels_per_m = np.sqrt(atlas_size_px[0] * atlas_size_px[1] * uv_area / world_m2)
    _, depth_m = camera.project(mesh.vertices.mean(axis=0, keepdims=True))
    pixels_per_m = camera.fx_px / max(float(depth_m[0]), camera.near_m)
    return int(np.clip(np.round(np.log2(max(texels_per_m / pixels_per_m, 1.0))), 0, _MAX_MIP_LEVEL))


class Renderer:
    """Renders RGB, depth and a garment mask for one camera size; the camera pose may change per frame.

    The table and background are drawn once per camera into a cached layer that each frame starts from (one
    copy), so a frame rasterizes only the garment and the grippers. The image is rasterized upside down
    (flipped projection, clockwise front faces) so that the framebuffer's first row is the image's top row, and
    the mask is the colour buffer's alpha: one readback gives RGB and mask.
    """

    def __init__(self, camera: PinholeCamera, scene: Scene | None = None):
        try:
            self.ctx = moderngl.create_context(standalone=True, backend="egl")
        except Exception as exc:  # moderngl raises plain Exceptions for a missing libEGL / driver
            raise RendererUnavailable(
                f"cannot create a headless OpenGL (EGL) context: {exc}. On Debian/Ubuntu install the packages "
                "libegl1 and libgl1-mesa-dri (the README's setup command does)."
            ) from exc
        self.camera = camera
        self.scene = scene or Scene()
        size = (camera.width_px, camera.height_px)
        self.fbo, self._static_fbo = (
            self.ctx.framebuffer([self.ctx.renderbuffer(size, components=4)], self.ctx.depth_renderbuffer(size))
            for _ in range(2)
        )
        self.ctx.front_face = "cw"  # the flipped projection mirrors the winding
        self.ctx.depth_func = "<="  # the background quad sits exactly on the far plane
        self._program = self.ctx.program(vertex_shader=_VERTEX_SHADER, fragment_shader=_FRAGMENT_SHADER)
        self._bg_program = self.ctx.program(vertex_shader=_BACKGROUND_VS, fragment_shader=_BACKGROUND_FS)
        light = np.asarray(self.scene.light.direction, np.float64)
        self._program["light_dir"].value = tuple(-light / np.linalg.norm(light))
        self._program["intensity"].value = self.scene.light.intensity
        self._program["ambient"].value = self.scene.light.ambient
        self._program["albedo"].value = 0
        self._uniforms = {name: self._program[name] for name in ("mask_value", "inside_shade", "tint")}
        self._white = self._texture(Image.new("RGB", (1, 1), "white"))
        self._init_static_scene()
        self._garment_vao = None
        self._garment_resources: list = []
        self._garment_texture = self._atlas = None
        self._atlas_level = -1
        self._view_proj_camera = None
        self._gripper_buffer = self.ctx.buffer(reserve=36 * 3 * 2 * 24 * 4, dynamic=True)
        self._gripper_vao = self.ctx.vertex_array(
            self._program, [(self._gripper_buffer, "3f 3f", "in_position", "in_normal")]
        )
        self._gripper_poses: tuple = ()

    # -- setup ---------------------------------------------------------------------------------------------
    def _texture(self, image: Image.Image, filter: int = moderngl.LINEAR) -> moderngl.Texture:
        img = image.convert("RGB").transpose(Image.Transpose.FLIP_TOP_BOTTOM)  # GL's row 0 is v = 0
        tex = self.ctx.texture(img.size, 3, img.tobytes())
        tex.filter = (filter, filter)
        return tex

    def _init_static_scene(self) -> None:
        quad = np.array([-1, -1, 1, -1, 1, 1, -1, -1, 1, 1, -1, 1], dtype=np.float32)
        self._bg_vao = self.ctx.vertex_array(self._bg_program, [(self.ctx.buffer(quad.tobytes()), "2f", "in_xy")])
        self._bg_texture = self._texture(self.scene.background.image())
        table = self.scene.table
        h = table.size_m / 2
        rows = [(x, y, 0.0, 0.0, 0.0, 1.0, u, v) for x, y, u, v in
                ((-h, -h, 0, 0), (h, -h, 1, 0), (h, h, 1, 1), (-h, -h, 0, 0), (h, h, 1, 1), (-h, h, 0, 1))]  # fmt: skip
        buf = self.ctx.buffer(np.array(rows, dtype=np.float32).tobytes())
        self._table_vao = self.ctx.vertex_array(self._program, [(buf, "3f 3f 2f", "in_position", "in_normal", "in_uv")])
        self._table_texture = self._texture(table.image(), moderngl.NEAREST)  # grain is noise: aliasing it is noise

    def set_garment(self, mesh: GarmentMesh, texture: Image.Image | None) -> None:
        """Upload a garment's topology, UVs and texture atlas (``None``: plain light grey), replacing the last."""
        with self.ctx:  # current: another renderer in this thread may have made its own context current
            self._set_garment(mesh, texture)

    def _set_garment(self, mesh: GarmentMesh, texture: Image.Image | None) -> None:
        for resource in self._garment_resources:
            resource.release()
        self._mesh = mesh
        self._corner_vertex, corner_uv, corner_faces = corner_table(mesh)
        self._normals = NormalGather(mesh.faces, len(mesh.vertices), self._corner_vertex)
        n = len(self._corner_vertex)
        self._garment_positions = self.ctx.buffer(reserve=n * 12, dynamic=True)
        self._garment_normals = self.ctx.buffer(reserve=n * 12, dynamic=True)
        uv = self.ctx.buffer(mesh.uv[corner_uv].astype(np.float32).tobytes())
        within = self.scene.inside_visible_within_m
        two_sided = np.ones(len(mesh.faces), bool) if within is None else two_sided_faces(mesh, within)
        order = np.argsort(two_sided, kind="stable")  # one-sided faces first, each group in the mesh's order
        self._one_sided_indices = 3 * int(np.count_nonzero(~two_sided))
        index = self.ctx.buffer(corner_faces[order].tobytes())
        self._garment_vao = self.ctx.vertex_array(
            self._program,
            [(self._garment_positions, "3f", "in_position"), (self._garment_normals, "3f", "in_normal"),
             (uv, "2f", "in_uv")],
            index_buffer=index, index_element_size=4,
        )  # fmt: skip
        self._garment_resources = [self._garment_vao, self._garment_positions, self._garment_normals, uv, index]
        self.set_texture(texture)

    def set_texture(self, texture: Image.Image | None) -> None:
        """Swap the current garment's texture atlas (``None``: plain light grey)."""
        if self._garment_vao is None:
            raise RuntimeError("set_texture: no garment yet; call set_garment(mesh, texture) first")
        self._atlas = texture.convert("RGB") if texture is not None else Image.new("RGB", (4, 4), "#ccc")
        self._atlas_level = -1
        with self.ctx:
            self._upload_atlas()

    def _upload_atlas(self) -> None:
        """Upload the atlas at the mip level that suits the current camera (again only when it changes)."""
        level = mip_level(self._mesh, self._atlas.size, self.camera)
        if level == self._atlas_level:
            return
        if self._garment_texture is not None:
            self._garment_texture.release()
        factor = min(2**level, *self._atlas.size)
        self._garment_texture = self._texture(self._atlas.reduce(factor) if factor > 1 else self._atlas)
        self._atlas_level = level

    def _render_static_layer(self) -> None:
        """The table, and the background where the table does not reach, into the cached layer."""
        self._static_fbo.use()
        self._static_fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        self.ctx.enable(moderngl.DEPTH_TEST)
        self._draw(self._table_vao, self._table_texture, mask_value=0.0, inside_shade=1.0)
        self._bg_texture.use(0)
        self._bg_program["image"].value = 0
        self._bg_vao.render(moderngl.TRIANGLES)

    # -- per frame -----------------------------------------------------------------------------------------
    def render(
        self,
        vertices_m: np.ndarray | None = None,
        grippers: Sequence[GripperPose] = (),
        camera: PinholeCamera | None = None,
        depth: bool = True,
        mask: bool = True,
    ) -> RenderResult:
        """One frame of the current garment at ``vertices_m`` (default: its rest shape)."""
        with self.ctx:
            return self._render(vertices_m, grippers, camera, depth, mask)

    def _render(self, vertices_m, grippers, camera, depth, mask) -> RenderResult:
        if camera is not None:
            if (camera.width_px, camera.height_px) != (self.camera.width_px, self.camera.height_px):
                raise ValueError("render: a per-frame camera must keep the renderer's image size")
            self.camera = camera
        cam = self.camera
        if cam is not self._view_proj_camera:  # a cached product: numpy's small matmuls wake BLAS threads
            flipped = _FLIP_ROWS @ cam.gl_projection() @ cam.gl_view()
            self._program["view_proj"].write(flipped.T.astype("f4").tobytes())
            self._view_proj_camera = cam
            self._render_static_layer()
            if self._garment_vao is not None:
                self._upload_atlas()

        self.ctx.copy_framebuffer(self.fbo, self._static_fbo)  # colour and depth
        self.fbo.use()
        self.ctx.enable(moderngl.DEPTH_TEST)
        if self._garment_vao is not None:
            verts = np.asarray(self._mesh.vertices if vertices_m is None else vertices_m, dtype=np.float32)
            if verts.shape != self._mesh.vertices.shape:
                raise ValueError(f"render: vertices_m has shape {verts.shape}, the garment {self._mesh.vertices.shape}")
            self._garment_positions.write(np.take(verts, self._corner_vertex, axis=0))
            self._garment_normals.write(self._normals(verts))
            indices = 3 * len(self._mesh.faces)
            split = indices if self.scene.cull_inside else self._one_sided_indices
            self.ctx.enable(moderngl.CULL_FACE)
            self._draw(self._garment_vao, self._garment_texture, _GARMENT_MASK, self.scene.inside_shade, count=split)
            self.ctx.disable(moderngl.CULL_FACE)
            if split < indices:
                self._draw(self._garment_vao, self._garment_texture, _GARMENT_MASK, self.scene.inside_shade,
                           count=indices - split, first=split)  # fmt: skip
        if grippers:
            poses = tuple(grippers)
            if poses != self._gripper_poses:
                geometry = gripper_geometry(poses)
                self._gripper_buffer.orphan(geometry.nbytes)
                self._gripper_buffer.write(geometry.tobytes())
                self._gripper_poses = poses
            count = 36 * 3 * len(poses)
            self._draw(self._gripper_vao, self._white, 0.0, 1.0, tint=self.scene.gripper_colour, count=count)

        h, w = cam.height_px, cam.width_px
        rgba = np.frombuffer(self.fbo.read(components=4), np.uint8).reshape(h, w, 4)
        depth_m = None
        if depth:  # read as the buffer's 32-bit integers: a quarter of the time of llvmpipe's float conversion
            window = np.frombuffer(self.fbo.read(components=1, attachment=-1, dtype="u4"), np.uint32).astype(np.float32)
            window *= np.float32(2.0**-32)
            depth_m = cam.linear_depth(window.reshape(h, w))
        return RenderResult(rgb=rgba[..., :3], depth_m=depth_m, mask=rgba[..., 3] > 127 if mask else None)

    def _draw(self, vao, texture, mask_value: float, inside_shade: float, tint=(1.0, 1.0, 1.0), count=-1,
              first=0) -> None:  # fmt: skip
        texture.use(0)
        self._uniforms["mask_value"].value = mask_value
        self._uniforms["inside_shade"].value = inside_shade
        self._uniforms["tint"].value = tuple(tint)
        vao.render(moderngl.TRIANGLES, vertices=count, first=first)

    def close(self) -> None:
        self.ctx.release()

    def __enter__(self) -> "Renderer":
        return self

    def __exit__(self, *exc) -> None:
        self.close()
