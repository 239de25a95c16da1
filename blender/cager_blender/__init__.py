"""cager for Blender: import a .cager as its rest mesh driven by an animated cage, edit the cage,
export the edited cage animation.

The mesh is Φ · C at every frame: Φ (#V by #CV, mean value coordinates of the rest mesh) comes
from cager's Python module, C (#CV by 3) is the cage object's vertices. Scrubbing the timeline
puts the fitted cage of that frame on the cage object (frame-change handler); moving cage
vertices (object or edit mode) stores the edit for that frame and moves the mesh live
(depsgraph handler). File > Export > CageR writes the edited cages back into a .cager.
"""

bl_info = {
    "name": "CageR (cager)",
    "author": "cager contributors",
    "version": (0, 1, 0),
    "blender": (4, 2, 0),
    "location": "File > Import/Export > CageR (.cager)",
    "description": "Cage-based animation from cager fits: play, edit and export the cage",
    "category": "Import-Export",
}

import time

import bmesh
import bpy
import numpy as np
from bpy.props import StringProperty
from bpy_extras.io_utils import ExportHelper, ImportHelper

import cager

#: Per cage object name: its live state (the Fit, Φ, the cages with their edits, the mesh).
_STATE = {}
#: Seconds spent in the last deformations (for playback measurements).
TIMINGS = []


class _Rig:
    """A cage object, the mesh it drives and the per-frame cages (F by #CV by 3 float64)."""

    def __init__(self, fit, cage_name, mesh_name, frame_start):
        self.fit = fit
        self.phi = np.ascontiguousarray(fit.phi)
        self.cages = np.array(fit.cages)
        self.cage_name = cage_name
        self.mesh_name = mesh_name
        self.frame_start = frame_start
        # The cage last put on the object or read from it (float32, as Blender stores it).
        self.shown = None
        self.shown_index = None

    def index(self, frame):
        return int(min(max(frame - self.frame_start, 0), len(self.cages) - 1))


def _mesh_data(name, vertices, faces):
    me = bpy.data.meshes.new(name)
    me.vertices.add(len(vertices))
    me.vertices.foreach_set("co", np.asarray(vertices, np.float32).ravel())
    n = len(faces)
    me.loops.add(3 * n)
    me.loops.foreach_set("vertex_index", np.asarray(faces, np.int32).ravel())
    me.polygons.add(n)
    me.polygons.foreach_set("loop_start", np.arange(0, 3 * n, 3, dtype=np.int32))
    me.polygons.foreach_set("loop_total", np.full(n, 3, np.int32))
    me.update()
    me.validate()
    return me


def _read_cage(obj):
    """The cage object's vertices (#CV by 3 float64), from the edit mesh in edit mode."""
    if obj.mode == "EDIT":
        bm = bmesh.from_edit_mesh(obj.data)
        return np.array([v.co[:] for v in bm.verts], np.float64)
    co = np.empty(3 * len(obj.data.vertices), np.float32)
    obj.data.vertices.foreach_get("co", co)
    return co.reshape(-1, 3).astype(np.float64)


def _write_cage(obj, cage):
    if obj.mode == "EDIT":
        bm = bmesh.from_edit_mesh(obj.data)
        for v, p in zip(bm.verts, cage):
            v.co = p
        bmesh.update_edit_mesh(obj.data)
    else:
        obj.data.vertices.foreach_set("co", np.asarray(cage, np.float32).ravel())
        obj.data.update()


def _deform(rig, cage):
    """Sets the driven mesh to Φ · cage."""
    mesh = bpy.data.objects.get(rig.mesh_name)
    if mesh is None:
        return
    t0 = time.perf_counter()
    x = rig.fit.deform(cage)
    mesh.data.vertices.foreach_set("co", x.astype(np.float32).ravel())
    mesh.data.update()
    TIMINGS.append(time.perf_counter() - t0)
    del TIMINGS[:-1000]


def show_frame(rig, frame):
    """Puts the cage of `frame` on the cage object and deforms the mesh with it."""
    obj = bpy.data.objects.get(rig.cage_name)
    if obj is None:
        return
    k = rig.index(frame)
    cage = rig.cages[k]
    _write_cage(obj, cage)
    rig.shown = cage.astype(np.float32)
    rig.shown_index = k
    _deform(rig, cage)


def follow_edits(rig, frame):
    """Stores the cage object's vertices as the cage of `frame` when they were moved, and
    deforms the mesh with them."""
    obj = bpy.data.objects.get(rig.cage_name)
    if obj is None or len(obj.data.vertices) != rig.cages.shape[1]:
        return
    k = rig.index(frame)
    cage = _read_cage(obj)
    if rig.shown is not None and rig.shown_index == k and np.array_equal(cage.astype(np.float32), rig.shown):
        return
    rig.cages[k] = cage
    rig.shown = cage.astype(np.float32)
    rig.shown_index = k
    _deform(rig, cage)


@bpy.app.handlers.persistent
def _on_frame(scene, depsgraph=None):
    for rig in _STATE.values():
        show_frame(rig, scene.frame_current)


@bpy.app.handlers.persistent
def _on_depsgraph(scene, depsgraph):
    # Reading #CV vertices and comparing them with the cage shown is cheap, and the handler's
    # own writes to the mesh come back here as unchanged cages: no loop.
    for rig in list(_STATE.values()):
        follow_edits(rig, scene.frame_current)


@bpy.app.handlers.persistent
def _on_load(*_):
    """Rebuilds the rigs of a reopened .blend from the .cager files their cages name."""
    _STATE.clear()
    for obj in bpy.data.objects:
        path = obj.get("cager_path")
        if path and obj.get("cager_mesh"):
            try:
                fit = cager.read(bpy.path.abspath(path))
            except (OSError, cager.CagerError) as e:
                print(f"cager: {obj.name}: cannot read {path}: {e}")
                continue
            rig = _Rig(fit, obj.name, obj["cager_mesh"], obj.get("cager_frame_start", 1))
            edits = obj.get("cager_cages")
            if edits is not None and len(edits) == rig.cages.size:
                rig.cages = np.asarray(edits, np.float64).reshape(rig.cages.shape)
            _STATE[obj.name] = rig


@bpy.app.handlers.persistent
def _on_save(*_):
    """Keeps the edited cages in the .blend (a float array on the cage object)."""
    for rig in _STATE.values():
        obj = bpy.data.objects.get(rig.cage_name)
        if obj is not None:
            obj["cager_cages"] = rig.cages.ravel().tolist()


def import_cager(filepath, context=None):
    """Imports a .cager: the rest mesh (driven) and the cage (animated, editable).

    Returns (mesh object, cage object). The scene's frame range becomes the fit's frames.
    """
    context = context or bpy.context
    fit = cager.read(filepath)
    if not isinstance(fit, cager.Fit):
        raise ValueError(f"{filepath}: a .cgz holds decoded frames, not a cage fit: import a .cager")
    name = bpy.path.display_name_from_filepath(filepath)
    scene = context.scene
    mesh = bpy.data.objects.new(name, _mesh_data(name, fit.rest_vertices, fit.rest_faces))
    cage = bpy.data.objects.new(f"{name}_cage", _mesh_data(f"{name}_cage", fit.cage_vertices, fit.cage_faces))
    cage.display_type = "WIRE"
    cage.show_in_front = True
    for obj in (mesh, cage):
        scene.collection.objects.link(obj)
    start = scene.frame_start
    scene.frame_end = start + len(fit) - 1
    cage["cager_path"] = filepath
    cage["cager_mesh"] = mesh.name
    cage["cager_frame_start"] = start
    _STATE[cage.name] = _Rig(fit, cage.name, mesh.name, start)
    show_frame(_STATE[cage.name], scene.frame_current)
    return mesh, cage


def export_cager(cage_obj, filepath):
    """Writes the cage animation of `cage_obj` (with its edits) into a .cager at `filepath`."""
    rig = _STATE.get(cage_obj.name)
    if rig is None:
        raise ValueError(f"{cage_obj.name} is not a cage imported from a .cager")
    follow_edits(rig, bpy.context.scene.frame_current)
    rig.fit.with_cages(rig.cages).save(filepath)


class IMPORT_SCENE_OT_cager(bpy.types.Operator, ImportHelper):
    """Import a CageR fit: the rest mesh driven by its animated cage"""

    bl_idname = "import_scene.cager"
    bl_label = "Import CageR"
    filename_ext = ".cager"
    filter_glob: StringProperty(default="*.cager", options={"HIDDEN"})

    def execute(self, context):
        try:
            import_cager(self.filepath, context)
        except (OSError, ValueError, cager.CagerError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


class EXPORT_SCENE_OT_cager(bpy.types.Operator, ExportHelper):
    """Export the active cage's animation (with its edits) as a CageR fit"""

    bl_idname = "export_scene.cager"
    bl_label = "Export CageR"
    filename_ext = ".cager"
    filter_glob: StringProperty(default="*.cager", options={"HIDDEN"})

    @classmethod
    def poll(cls, context):
        return context.active_object is not None and context.active_object.name in _STATE

    def execute(self, context):
        try:
            export_cager(context.active_object, self.filepath)
        except (OSError, ValueError, cager.CagerError) as e:
            self.report({"ERROR"}, str(e))
            return {"CANCELLED"}
        return {"FINISHED"}


def _menu_import(self, context):
    self.layout.operator(IMPORT_SCENE_OT_cager.bl_idname, text="CageR (.cager)")


def _menu_export(self, context):
    self.layout.operator(EXPORT_SCENE_OT_cager.bl_idname, text="CageR (.cager)")


_HANDLERS = (
    (bpy.app.handlers.frame_change_post, _on_frame),
    (bpy.app.handlers.depsgraph_update_post, _on_depsgraph),
    (bpy.app.handlers.load_post, _on_load),
    (bpy.app.handlers.save_pre, _on_save),
)


def register():
    bpy.utils.register_class(IMPORT_SCENE_OT_cager)
    bpy.utils.register_class(EXPORT_SCENE_OT_cager)
    bpy.types.TOPBAR_MT_file_import.append(_menu_import)
    bpy.types.TOPBAR_MT_file_export.append(_menu_export)
    for handlers, fn in _HANDLERS:
        if fn not in handlers:
            handlers.append(fn)


def unregister():
    for handlers, fn in _HANDLERS:
        if fn in handlers:
            handlers.remove(fn)
    bpy.types.TOPBAR_MT_file_export.remove(_menu_export)
    bpy.types.TOPBAR_MT_file_import.remove(_menu_import)
    bpy.utils.unregister_class(EXPORT_SCENE_OT_cager)
    bpy.utils.unregister_class(IMPORT_SCENE_OT_cager)
    _STATE.clear()
