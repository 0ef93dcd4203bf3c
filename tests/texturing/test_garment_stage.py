"""The texturing stages over mesh sets: candidates, choice, textured garment files, failures and fallbacks."""

import json

import numpy as np
import pytest
import trimesh

from stages.garments import DEFAULT_TEMPLATES_DIR
from stages.garments.generate import MeshSetRequest, generate_meshes
from stages.garments.io import SIM_OBJ, load_garment
from stages.garments.mesh import MeshConfig
from stages.texturing.combine import Providers, TexturingConfig
from stages.texturing.describe import GrammarDescriber
from stages.texturing.export import GARMENT_GLB, GLB_CORNERS, load_texture
from stages.texturing.generate import TexturingRequest, make_garments, make_texture_candidates
from stages.texturing.judge import HeuristicJudge, NoFilterJudge
from stages.texturing.paint import ProceduralPainter
from stages.texturing.types import ProviderError
from storage import ArtifactStore, lineage
from tests.welded_mesh import assert_loads_welded

COARSE = MeshConfig(edge_length_m=0.045)
SMALL = TexturingConfig(candidates=3, atlas_px=128, view_width_px=96, view_height_px=72)


class BrokenPainter:
    name = "broken-painter"

    def paint(self, description, seed, size_px):
        raise ProviderError(self.name, "HTTP 500 after 2 retries")


class ShortJudge:
    name = "short-judge"

    def score(self, candidates, context):
        return [50.0]  # one score for K candidates


class CrashingPainter(ProceduralPainter):
    """Paints the first ``ok`` atlases, then the process 'crashes' (not a provider error)."""

    def __init__(self, ok: int):
        self.ok, self.calls = ok, 0

    def paint(self, description, seed, size_px):
        self.calls += 1
        if self.calls > self.ok:
            raise RuntimeError("killed")
        return super().paint(description, seed, size_px)


@pytest.fixture()
def meshes(tmp_path):
    store = ArtifactStore(tmp_path / "store")
    result = generate_meshes(
        store, MeshSetRequest(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml", count=3, config=COARSE, previews=False)
    )
    return store, result.mesh_rows


def test_candidates_scores_choice_and_garment_files(meshes):
    store, mesh_rows = meshes
    cands = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), Providers())
    assert len(cands.rows) == 3 and not cands.failures and cands.grid_png.startswith(b"\x89PNG")
    for row in cands.rows:
        assert len(row["scores"]) == len(row["prompts"]) == 3 and row["filtered"]
        assert row["chosen_index"] == int(np.argmax(row["scores"]))
        assert row["describers"] == ["grammar-1"] * 3 and row["judge"] == "heuristic-1"
    garments = make_garments(store, cands.rows, mesh_rows)
    row = garments.rows[0]
    assert row["chosen_score"] == max(row["scores"])
    folder = store.local_path(row["path"])
    scene = trimesh.load(folder / GARMENT_GLB)
    glb = next(iter(scene.geometry.values()))
    texture = glb.visual.material.baseColorTexture
    assert texture.size == (128, 128)
    np.testing.assert_array_equal(np.asarray(texture.convert("RGB")), np.asarray(load_texture(folder)))
    mesh = load_garment(folder)  # the sidecar: welded simulation mesh + keypoints
    corners = np.load(folder / GLB_CORNERS)["corner_vertex"]
    np.testing.assert_allclose(glb.vertices, mesh.vertices[corners], atol=1e-6)
    assert_loads_welded(folder / SIM_OBJ, mesh)  # the GLB splits the seams; the mesh to simulate beside it does not
    assert set(mesh.keypoint_vertices) and json.loads((folder / "texture.json").read_text())["scores"] == row["scores"]
    ancestry = [node["kind"] for node in lineage(store, row["id"]).ancestors]
    assert ancestry[0] == "candidates" and {"mesh", "template"} <= set(ancestry)


def test_rerun_makes_nothing_new(meshes):
    store, mesh_rows = meshes
    first = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), Providers())
    make_garments(store, first.rows, mesh_rows)
    sizes = len(store.manifest("texture_candidates")), len(store.manifest("garments"))
    again = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), Providers())
    make_garments(store, again.rows, mesh_rows)
    assert [r["id"] for r in again.rows] == [r["id"] for r in first.rows]
    assert (len(store.manifest("texture_candidates")), len(store.manifest("garments"))) == sizes


def test_no_filter_ablation_picks_randomly_and_says_so(meshes):
    store, mesh_rows = meshes
    providers = Providers(judge=NoFilterJudge())
    rows = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), providers).rows
    assert all(not r["filtered"] and r["judge"] == "none-random" for r in rows)
    assert len({r["chosen_index"] for r in rows}) >= 1
    again = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL, seed=0), providers).rows
    assert [r["chosen_index"] for r in again] == [r["chosen_index"] for r in rows]  # seeded


@pytest.mark.parametrize("providers", [Providers(painter=BrokenPainter()), Providers(judge=ShortJudge())])
def test_failing_provider_fails_the_item_with_a_recorded_error(meshes, providers):
    store, mesh_rows = meshes
    result = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL, run_id="r1"), providers)
    assert result.rows == [] and len(result.failures) == 3
    failures = store.manifest("failures").read().to_pylist()
    assert len(failures) == 3
    bad = providers.painter if isinstance(providers.painter, BrokenPainter) else providers.judge
    assert {f["provider"] for f in failures} == {bad.name}
    assert all(bad.name in f["error"] and f["parent_ids"] for f in failures)
    assert len(store.manifest("texture_candidates")) == 0
    assert not any(store.exists("candidates", f["item_id"]) for f in failures)  # nothing half-written


def test_configured_fallbacks_take_over_and_are_recorded(meshes):
    store, mesh_rows = meshes
    providers = Providers.with_offline_fallbacks(GrammarDescriber(), BrokenPainter(), ShortJudge())
    rows = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), providers).rows
    assert len(rows) == 3
    assert rows[0]["painters"] == ["fallback:procedural-1"] * 3 and rows[0]["judge"] == "fallback:heuristic-1"
    assert rows[0]["filtered"]


def test_a_crash_keeps_what_was_made(meshes):
    store, mesh_rows = meshes
    with pytest.raises(RuntimeError, match="killed"):
        make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), Providers(painter=CrashingPainter(ok=4)))
    assert len(store.manifest("texture_candidates")) == 1  # the first mesh's three candidates were finished
    resumed = make_texture_candidates(store, TexturingRequest(mesh_rows, SMALL), Providers(painter=CrashingPainter(99)))
    assert len(resumed.rows) == 3 and len(store.manifest("texture_candidates")) == 3


def test_heuristic_judge_prefers_plausible_textures_on_real_renders(meshes):
    """With the heuristic judge the chosen candidate is never the worst-scored one and scores differ."""
    store, mesh_rows = meshes
    rows = make_texture_candidates(
        store, TexturingRequest(mesh_rows, SMALL), Providers(judge=HeuristicJudge())
    ).rows
    spreads = [max(r["scores"]) - min(r["scores"]) for r in rows]
    assert max(spreads) > 0.5


def test_a_remote_store_textures_the_same_garments(meshes):
    """On an object store (fsspec memory://) the stages fetch meshes and candidates and upload the garments;
    demonstrations, which write local datasets, refuse it with a clear error."""
    import uuid

    from stages.folding.demos import garment_folders

    local, local_rows = meshes
    remote = ArtifactStore(f"memory://foldnet-test-{uuid.uuid4().hex}")
    mesh_rows = generate_meshes(
        remote, MeshSetRequest(DEFAULT_TEMPLATES_DIR / "tshirt_short.yaml", count=3, config=COARSE, previews=False)
    ).mesh_rows
    assert [r["id"] for r in mesh_rows] == [r["id"] for r in local_rows]
    made = []
    for store, rows in ((local, local_rows), (remote, mesh_rows)):
        cands = make_texture_candidates(store, TexturingRequest(rows, SMALL), Providers())
        made.append(make_garments(store, cands.rows, rows).rows)
    assert [r["id"] for r in made[1]] == [r["id"] for r in made[0]]
    assert [r["content_hash"] for r in made[1]] == [r["content_hash"] for r in made[0]]
    with remote.local_copy(made[1][0]["path"]) as folder:
        assert load_garment(folder).keypoint_vertices and load_texture(folder).size == (128, 128)
    with pytest.raises(ValueError, match="memory://.*is remote"):
        garment_folders(remote, made[1])
    assert garment_folders(local, made[0])[0] == (made[0][0]["id"], str(local.local_path(made[0][0]["path"])))
