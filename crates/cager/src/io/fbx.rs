//! FBX animations (binary or ASCII, FBX 6.x-7.x) read through the ufbx library: one deformed
//! mesh, evaluated (blend shapes, then skinning) at every frame of one animation stack.
//!
//! The frame is glTF's: right-handed, Y up, metres (ufbx converts axes and units at load), so
//! an FBX and the GLB it was exported from give the same coordinates.

use std::path::Path;

use super::frames::BakedAnimation;
use crate::{Error, Point, Result};

/// Most frames one FBX may bake into memory (a 10 000 s stack at 100 fps).
const MAX_FRAMES: usize = 1_000_000;
/// Most positions (frames × vertices) one FBX may bake into memory: 6 GiB of f64 triples.
const MAX_POSITIONS: usize = 1 << 28;

/// Reads the animation of an FBX file as baked frames.
///
/// * `path`       `.fbx` (binary or ASCII)
/// * `animation`  index of the animation stack to play (default 0); a file without stacks is
///   one frame, the rest pose (then only `None` or `Some(0)` is accepted)
/// * `fps`        sample rate; default the scene's own frame rate (`settings.frames_per_second`)
///
/// Frames: every 1 / fps from the stack's start to its end inclusive (times in seconds from the
/// file's time zero). The mesh is the first mesh node (in the file's node order) with a skin or
/// blend-shape deformer, else the first mesh node; its vertices are the FBX control points in
/// file order (UV / normal seams do not split them), world transform applied. Polygons are
/// triangulated by ufbx (ear clipping, the same as a fan on convex polygons); faces with fewer
/// than three corners are dropped.
///
/// Errors name the file: ufbx's own message (with its context) for malformed files, and a
/// missing mesh, a stack index out of range, a bad frame rate or too many frames × vertices.
pub fn read_fbx(path: &Path, animation: Option<usize>, fps: Option<f64>) -> Result<BakedAnimation> {
    let data = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let limit = memory_limit(data.len());
    let opts = ufbx::LoadOpts {
        temp_allocator: allocator(limit),
        result_allocator: allocator(limit),
        target_axes: ufbx::CoordinateAxes::right_handed_y_up(),
        target_unit_meters: 1.0,
        ignore_embedded: true,
        // Limits the node hierarchy's depth (ufbx recurses over it).
        node_depth_limit: 1024,
        ..Default::default()
    };
    let scene = ufbx::load_memory(&data, opts).map_err(|e| ufbx_error(path, "reading", &e))?;
    drop(data);

    let node = pick_mesh_node(&scene)
        .ok_or_else(|| Error::file(path, "no mesh with vertices in this FBX file"))?;
    let mesh = node
        .mesh
        .as_ref()
        .ok_or_else(|| Error::file(path, "the chosen node has no mesh"))?;
    let faces = triangles(mesh, path)?;
    let n = mesh.num_vertices;

    let stacks = &scene.anim_stacks;
    if stacks.is_empty() {
        if animation.is_some_and(|a| a > 0) {
            return Err(Error::file(
                path,
                format!(
                    "animation {} requested but this FBX file has no animation stack",
                    animation.unwrap_or_default()
                ),
            ));
        }
        let frame = positions(&scene, node.element.typed_id, path, 0.0)?;
        return Ok(BakedAnimation {
            faces,
            frames: vec![frame],
            times: vec![0.0],
            name: super::frames::stem_of(path),
        });
    }
    let index = animation.unwrap_or(0);
    let stack = stacks.get(index).ok_or_else(|| {
        Error::file(
            path,
            format!(
                "animation {index} requested but this FBX file has {} animation stack(s) (0 to {})",
                stacks.len(),
                stacks.len() - 1
            ),
        )
    })?;
    let rate = fps.unwrap_or(scene.settings.frames_per_second);
    if !(rate.is_finite() && rate > 0.0) {
        return Err(Error::file(
            path,
            format!(
                "frame rate {rate}: expected a positive number of frames per second (give --fps)"
            ),
        ));
    }
    let times = frame_times(stack.time_begin, stack.time_end, rate).map_err(|m| {
        Error::file(
            path,
            format!("animation stack {index} ('{}'): {m}", stack.element.name),
        )
    })?;
    if times.len().saturating_mul(n.max(1)) > MAX_POSITIONS {
        return Err(Error::file(
            path,
            format!(
                "{} frames × {n} vertices is more than the {MAX_POSITIONS} positions cager bakes into memory: give a lower --fps",
                times.len()
            ),
        ));
    }
    let typed_id = node.element.typed_id;
    let scene = &scene;
    let times_ref = &times;
    let frame = |k: usize| {
        let anim = &scene.anim_stacks[index].anim;
        let opts = ufbx::EvaluateOpts {
            temp_allocator: allocator(limit),
            result_allocator: allocator(limit),
            evaluate_skinning: true,
            ..Default::default()
        };
        let t = times_ref[k];
        let evaluated = ufbx::evaluate_scene(scene, anim, t, opts)
            .map_err(|e| ufbx_error(path, &format!("evaluating the animation at {t} s"), &e))?;
        positions(&evaluated, typed_id, path, t)
    };
    // Evaluation only reads the loaded scene: frames are independent when ufbx was built with
    // atomic reference counts (it says so at run time).
    let frames = if ufbx::is_thread_safe() {
        crate::par_map_in_order(0..times.len(), frame)?
    } else {
        (0..times.len()).map(frame).collect::<Result<Vec<_>>>()?
    };
    Ok(BakedAnimation {
        faces,
        frames,
        times,
        name: super::frames::stem_of(path),
    })
}

/// Memory ufbx may use for one load or evaluation: 256 MiB plus 64 bytes per byte of file.
fn memory_limit(file_len: usize) -> usize {
    (256usize << 20).saturating_add(file_len.saturating_mul(64))
}

fn allocator(limit: usize) -> ufbx::AllocatorOpts {
    ufbx::AllocatorOpts {
        memory_limit: limit,
        ..Default::default()
    }
}

/// `Error::file` with ufbx's description and context.
fn ufbx_error(path: &Path, doing: &str, e: &ufbx::Error) -> Error {
    let mut buf = [0u8; 1024];
    let len = ufbx::format_error(&mut buf, e).min(buf.len());
    let text = String::from_utf8_lossy(&buf[..len]);
    let text = text.trim();
    let msg = if text.is_empty() {
        format!("{:?}", e.type_)
    } else {
        text.replace('\n', "; ")
    };
    Error::file(path, format!("FBX error while {doing}: {msg}"))
}

/// The first mesh node with a skin or blend deformer, else the first mesh node with vertices.
fn pick_mesh_node(scene: &ufbx::Scene) -> Option<&ufbx::Node> {
    let meshes = || {
        scene.nodes.iter().map(|node| &**node).filter(|node| {
            node.mesh
                .as_ref()
                .is_some_and(|m| m.num_vertices > 0 && m.num_faces > 0)
        })
    };
    let deformed = |node: &&ufbx::Node| {
        node.mesh
            .as_ref()
            .is_some_and(|m| !m.skin_deformers.is_empty() || !m.blend_deformers.is_empty())
    };
    meshes().find(deformed).or_else(|| meshes().next())
}

/// #F by 3 triangles of `mesh` as control-point indices.
fn triangles(mesh: &ufbx::Mesh, path: &Path) -> Result<Vec<[usize; 3]>> {
    let n = mesh.num_vertices;
    let mut out = Vec::with_capacity(mesh.num_triangles);
    let mut corners: Vec<u32> = Vec::new();
    for (f, &face) in mesh.faces.iter().enumerate() {
        if face.num_indices < 3 {
            continue;
        }
        let count = ufbx::triangulate_face_vec(&mut corners, mesh, face) as usize;
        for tri in corners.chunks_exact(3).take(count) {
            let mut t = [0usize; 3];
            for (slot, &corner) in t.iter_mut().zip(tri) {
                let v = mesh
                    .vertex_indices
                    .get(corner as usize)
                    .map(|&v| v as usize)
                    .filter(|&v| v < n)
                    .ok_or_else(|| {
                        Error::file(
                            path,
                            format!(
                                "face {f} of mesh '{}' indexes no control point",
                                mesh.element.name
                            ),
                        )
                    })?;
                *slot = v;
            }
            out.push(t);
        }
    }
    if out.is_empty() {
        return Err(Error::file(
            path,
            format!(
                "mesh '{}' has no polygon with three or more corners",
                mesh.element.name
            ),
        ));
    }
    Ok(out)
}

/// #V by 3 world positions of the mesh of node `typed_id` in an (evaluated) scene.
fn positions(scene: &ufbx::Scene, typed_id: u32, path: &Path, t: f64) -> Result<Vec<Point>> {
    let bad = |what: &str| Error::file(path, format!("at {t} s: {what}"));
    let node = scene
        .nodes
        .get(typed_id as usize)
        .ok_or_else(|| bad("the mesh node is missing from the evaluated scene"))?;
    let mesh = node
        .mesh
        .as_ref()
        .ok_or_else(|| bad("the mesh node lost its mesh in the evaluated scene"))?;
    let n = mesh.num_vertices;
    let deformed = &mesh.skinned_position.values;
    let (src, local): (&[ufbx::Vec3], bool) = if deformed.len() >= n {
        (&deformed.as_ref()[..n], mesh.skinned_is_local)
    } else {
        (&mesh.vertices.as_ref()[..n.min(mesh.vertices.len())], true)
    };
    if src.len() != n {
        return Err(bad("the mesh has fewer positions than vertices"));
    }
    let m = &node.geometry_to_world;
    let mut out = Vec::with_capacity(n);
    for (i, p) in src.iter().enumerate() {
        let p = if local {
            ufbx::transform_position(m, *p)
        } else {
            *p
        };
        let q = [p.x, p.y, p.z];
        if !q.iter().all(|c| c.is_finite()) {
            return Err(bad(&format!("vertex {i} is not finite: {q:?}")));
        }
        out.push(q);
    }
    Ok(out)
}

/// Times `begin`, `begin + 1/fps`, … up to `end` (inclusive, to a millionth of a frame).
fn frame_times(begin: f64, end: f64, fps: f64) -> std::result::Result<Vec<f64>, String> {
    if !(begin.is_finite() && end.is_finite()) {
        return Err(format!("time range {begin} to {end} s is not finite"));
    }
    let span = ((end - begin).max(0.0) * fps + 1e-6).floor();
    if span >= MAX_FRAMES as f64 {
        return Err(format!(
            "{begin} to {end} s at {fps} fps is more than {MAX_FRAMES} frames: give a lower --fps"
        ));
    }
    Ok((0..=span as usize)
        .map(|k| begin + k as f64 / fps)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_times_cover_the_stack_inclusive() {
        let t = frame_times(0.0, 2.0, 24.0).unwrap();
        assert_eq!(t.len(), 49);
        assert!((t[48] - 2.0).abs() < 1e-12);
        assert_eq!(frame_times(1.0, 1.0, 30.0).unwrap(), vec![1.0]);
        assert!(frame_times(0.0, 1e9, 30.0).is_err());
        assert!(frame_times(0.0, f64::NAN, 30.0).is_err());
    }

    #[test]
    fn garbage_is_an_error_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.fbx");
        let mut bytes = b"Kaydara FBX Binary  \x00\x1a\x00".to_vec();
        bytes.extend_from_slice(&7400u32.to_le_bytes());
        bytes.extend_from_slice(&[0xff; 64]);
        std::fs::write(&p, &bytes).unwrap();
        let e = read_fbx(&p, None, None).unwrap_err().to_string();
        assert!(e.contains("bad.fbx") && e.contains("FBX error"), "{e}");
        std::fs::write(&p, b"").unwrap();
        let e = read_fbx(&p, None, None).unwrap_err().to_string();
        assert!(e.contains("bad.fbx"), "{e}");
    }
}
