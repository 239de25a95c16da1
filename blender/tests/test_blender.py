"""The add-on headless (Blender as a Python module, `pip install bpy`): import a fit, scrub, move
one cage vertex at one frame, check the mesh is Φ · C′, export and read the edit back; and the
command-line round trip through Blender's own Alembic importer and exporter."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT.parent / "shared" / "data"
sys.path.insert(0, str(ROOT / "blender"))


def _skip(reason):
    print(f"skipping: {reason}", file=sys.stderr)
    pytest.skip(reason)


try:
    import bpy  # noqa: F401
except ImportError as e:  # bpy exists for one Python version at a time (3.11 for Blender 5)
    bpy = None
    _BPY_ERROR = str(e)

import cager


@pytest.fixture(scope="module")
def addon():
    if bpy is None:
        if os.environ.get("CI") and sys.version_info[:2] == (3, 11):
            pytest.fail(f"bpy cannot be imported ({_BPY_ERROR}): .ci/run installs it")
        _skip(f"bpy cannot be imported ({_BPY_ERROR}): pip install bpy (Python 3.11)")
    import cager_blender

    bpy.ops.wm.read_factory_settings(use_empty=True)
    cager_blender.register()
    yield cager_blender
    cager_blender.unregister()


@pytest.fixture(scope="module")
def small_fit(tmp_path_factory):
    frames = DATA / "sequences" / "crane"
    cage = DATA / "cages" / "crane_f0_nestedcage_500.obj"
    if not frames.exists() or not cage.exists():
        _skip(f"{frames} or {cage} not found")
    files = [str(f) for f in sorted(frames.glob("mesh_*.obj.gz"))[:4]]
    out = tmp_path_factory.mktemp("blender") / "crane.cager"
    cager.fit(files, str(cage)).save(str(out))
    return out


def _co(obj):
    co = np.empty(3 * len(obj.data.vertices), np.float32)
    obj.data.vertices.foreach_get("co", co)
    return co.reshape(-1, 3)


def test_scrub_edit_and_export(addon, small_fit, tmp_path):
    scene = bpy.context.scene
    mesh, cage = addon.import_cager(str(small_fit))
    fit = cager.read(small_fit)
    phi = fit.phi
    assert len(mesh.data.vertices) == phi.shape[0] and len(cage.data.vertices) == phi.shape[1]
    assert scene.frame_end - scene.frame_start + 1 == len(fit)

    # Scrubbing plays the reconstruction: frame k shows Φ · C_k.
    for k in (2, 0, 3):
        scene.frame_set(scene.frame_start + k)
        assert np.array_equal(_co(cage), fit.cages[k].astype(np.float32))
        assert np.allclose(_co(mesh), phi @ fit.cages[k], rtol=0, atol=1e-5)

    # Move one cage vertex at frame 1: the mesh follows, Φ · C′.
    scene.frame_set(scene.frame_start + 1)
    moved = fit.cages[1].copy()
    moved[17] += [0.05, -0.03, 0.02]
    cage.data.vertices[17].co = moved[17]
    bpy.context.view_layer.update()
    c_new = _co(cage).astype(np.float64)
    assert np.allclose(c_new, moved, atol=1e-6)
    expected = phi @ c_new
    assert np.allclose(_co(mesh), expected, rtol=0, atol=1e-5)
    assert not np.allclose(_co(mesh), phi @ fit.cages[1], rtol=0, atol=1e-4)

    # Another frame is untouched, and coming back shows the edit.
    scene.frame_set(scene.frame_start + 2)
    assert np.allclose(_co(mesh), phi @ fit.cages[2], rtol=0, atol=1e-5)
    scene.frame_set(scene.frame_start + 1)
    assert np.allclose(_co(mesh), expected, rtol=0, atol=1e-5)

    # Export: the edited frame only differs.
    out = tmp_path / "edited.cager"
    addon.export_cager(cage, str(out))
    back = cager.read(out)
    assert np.array_equal(back.cages[1], c_new.astype(np.float32).astype(np.float64))
    for k in (0, 2, 3):
        assert np.array_equal(back.cages[k], fit.cages[k])


def test_operators_are_registered(addon):
    assert hasattr(bpy.ops.import_scene, "cager") and hasattr(bpy.ops.export_scene, "cager")


def _cager_bin():
    env = os.environ.get("CAGER_BIN")
    for p in [Path(env)] if env else [ROOT / "target" / "debug" / "cager", ROOT / "target" / "release" / "cager"]:
        if p.exists():
            return p
    msg = "the cager binary is missing (cargo build -p cager-cli)"
    if os.environ.get("CI"):
        pytest.fail(msg)
    _skip(msg)


def _evaluated(obj):
    e = obj.evaluated_get(bpy.context.evaluated_depsgraph_get())
    co = np.empty(3 * len(e.data.vertices), np.float32)
    e.data.vertices.foreach_get("co", co)
    return co.reshape(-1, 3)


def test_cages_edited_in_blender_come_back(addon, small_fit, tmp_path):
    """export-cages → Blender's Alembic importer → one cage vertex hooked over frames 1-2 →
    Blender's Alembic exporter → import-cages: the mesh is Φ·C′ on those frames, as before elsewhere."""
    cli = _cager_bin()
    fit = cager.read(small_fit)
    cages = tmp_path / "cages.abc"
    subprocess.run([cli, "export-cages", small_fit, "-o", cages], check=True, capture_output=True)

    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    scene.render.fps = 30  # the rate export-cages keys a fit without stored times at
    bpy.ops.wm.alembic_import(filepath=str(cages), set_frame_range=True)
    (cage,) = [o for o in bpy.data.objects if o.type == "MESH"]
    assert (scene.frame_start, scene.frame_end) == (0, len(fit) - 1)
    scene.frame_set(2)
    # Blender is Z-up: cager's (x, y, z) shows as (x, -z, y).
    to_blender = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], np.float64)
    assert np.allclose(_evaluated(cage), fit.cages[2] @ to_blender.T, atol=1e-6)

    # The artist's edit: vertex 17 in a vertex group, hooked to an empty keyed over frames 1-2.
    vertex, edited, offset = 17, (1, 2), np.array([0.05, -0.02, 0.03])
    group = cage.vertex_groups.new(name="edit")
    group.add([vertex], 1.0, "REPLACE")
    handle = bpy.data.objects.new("handle", None)
    scene.collection.objects.link(handle)
    hook = cage.modifiers.new("edit", "HOOK")
    hook.object, hook.vertex_group, hook.falloff_type = handle, "edit", "NONE"
    for frame in range(len(fit)):
        handle.location = offset if frame in edited else (0, 0, 0)
        handle.keyframe_insert("location", frame=frame)
    edited_abc = tmp_path / "edited.abc"
    bpy.ops.wm.alembic_export(filepath=str(edited_abc), start=scene.frame_start, end=scene.frame_end)

    out = tmp_path / "crane.edited.cager"
    run = subprocess.run(
        [cli, "import-cages", small_fit, "--cages", edited_abc, "-o", out, "--json"],
        check=True, capture_output=True, text=True,
    )
    changed = json.loads(run.stdout)
    assert changed["edited_frames"] == list(edited) and changed["changed_cage_vertices"] == 1

    # The mesh, as `reconstruct` writes it, against Φ·C′ with C′ made here from the edit alone.
    recon = tmp_path / "recon.pc2"
    subprocess.run([cli, "reconstruct", out, "-o", recon], check=True, capture_output=True)
    meshes, _ = cager.read_frames(recon, mesh=tmp_path / "recon.rest.obj")
    phi = fit.phi
    for k in range(len(fit)):
        want = fit.cages[k].copy()
        if k in edited:
            want[vertex] += to_blender.T @ offset
        assert np.allclose(meshes[k], phi @ want, rtol=0, atol=2e-5), k
        moved = np.abs(meshes[k] - phi @ fit.cages[k]).max()
        assert (moved > 1e-3) == (k in edited), (k, moved)


def test_reconstruction_glb_plays_smooth_and_in_time(addon, small_fit, tmp_path):
    """Blender's glTF importer on `reconstruct -o .glb`: normals make it shade smooth (without
    them every face is flat), and the keys keep the fit's times (k / 30 s, shown at 24 fps)."""
    glb = tmp_path / "recon.glb"
    subprocess.run([_cager_bin(), "reconstruct", small_fit, "-o", glb], check=True, capture_output=True)
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    scene.render.fps = 24
    bpy.ops.import_scene.gltf(filepath=str(glb))
    (mesh,) = [o for o in bpy.data.objects if o.type == "MESH"]
    fit = cager.read(small_fit)
    assert len(mesh.data.vertices) == fit.phi.shape[0]
    assert all(p.use_smooth for p in mesh.data.polygons)
    start, end = mesh.data.shape_keys.animation_data.action.frame_range
    assert start == 0 and abs(end - (len(fit) - 1) / 30 * 24) < 1e-4, (start, end)


def test_reconstruction_usda_loads_in_blender_at_its_size(addon, small_fit, tmp_path):
    """Blender's USD importer on `reconstruct -o .usda`: every frame's world positions are Φ·C_k
    (Y-up converted to Z-up, metres kept: an unauthored metersPerUnit would mean centimetres)."""
    usda = tmp_path / "recon.usda"
    subprocess.run([_cager_bin(), "reconstruct", small_fit, "-o", usda], check=True, capture_output=True)
    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj)
    scene = bpy.context.scene
    bpy.ops.wm.usd_import(filepath=str(usda), set_frame_range=True)
    (mesh,) = [o for o in bpy.data.objects if o.type == "MESH"]
    fit = cager.read(small_fit)
    assert (scene.frame_start, scene.frame_end) == (0, len(fit) - 1)
    to_blender = np.array([[1, 0, 0], [0, 0, -1], [0, 1, 0]], np.float64)
    for k in range(len(fit)):
        scene.frame_set(k)
        world = np.array(mesh.matrix_world)
        x = _evaluated(mesh).astype(np.float64) @ world[:3, :3].T + world[:3, 3]
        assert np.allclose(x, (fit.phi @ fit.cages[k]) @ to_blender.T, atol=1e-5), k
