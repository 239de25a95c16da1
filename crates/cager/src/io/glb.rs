//! Writing a frame sequence as a GLB morph-target animation whose size grows linearly with the
//! number of frames.

use std::io::Write;
use std::path::Path;

use super::atomic::OutFile;
use crate::{Error, Point, Result, TriMesh};

/// Morph targets per mesh of a written GLB. A glTF weights animation stores one weight per
/// target at every key, so one mesh holding all F frames costs F² floats (20 000 frames:
/// 1.6 GB). Longer sequences are split into meshes of this many frames, shown one at a time:
/// F × 257 floats in all. Sequences up to this length are one mesh, as every viewer expects.
pub const GLB_FRAMES_PER_MESH: usize = 256;

/// One mesh of the written GLB: frames `first .. first + keys`; all but the last chunk also
/// hold the next chunk's first frame, so that the motion blends across the seam.
struct Chunk {
    first: usize,
    keys: usize,
}

/// Writes a sequence as a GLB that any glTF viewer plays: the rest mesh (positions + indices)
/// with one morph target per frame (its displacement from rest) and a weights animation keyed
/// per frame (LINEAR: frame k has weight 1 on target k at time `times[k]`).
///
/// * `path`    `.glb`, optionally `.glb.gz`; written atomically
/// * `rest`    #V by 3 rest positions and #F by 3 faces
/// * `names`   F frame names (stored as the meshes' `extras.targetNames`)
/// * `times`   F frame times in seconds, increasing
/// * `frame`   frame k → #V by 3 positions; called twice per frame (bounds, then data), so
///   memory stays at one frame's size whatever F is
/// * `progress`  called with (frames written, F)
///
/// Positions are stored as f32, with the rest mesh's area-weighted vertex normals (so viewers
/// shade it smooth). Up to [`GLB_FRAMES_PER_MESH`] frames: one node and one mesh.
/// Longer sequences: one node per run of [`GLB_FRAMES_PER_MESH`] frames, all sharing the rest
/// positions and indices, each shown (scale 1, STEP) only during its run and hidden (scale 0)
/// otherwise; the file then grows as F (#V + 257) and glTF readers see one mesh per run.
pub fn write_glb_animation(
    path: &Path,
    rest: &TriMesh,
    names: &[String],
    times: &[f64],
    frame: &(dyn Fn(usize) -> Result<Vec<Point>> + Sync),
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<()> {
    let invalid = |m: String| Error::file(path, format!("cannot write: {m}"));
    let (n, f) = (rest.vertices.len(), names.len());
    super::check_sequence_output(path, rest, f, times)?;
    let rest32: Vec<[f32; 3]> = rest.vertices.iter().map(|p| p.map(|c| c as f32)).collect();
    let displacement = |k: usize| -> Result<Vec<[f32; 3]>> {
        let x = frame(k)?;
        if x.len() != n {
            return Err(invalid(format!(
                "frame {k} has {} vertices, the rest mesh has {n}",
                x.len()
            )));
        }
        x.iter()
            .zip(&rest32)
            .enumerate()
            .map(|(i, (p, r))| {
                let d = [0, 1, 2].map(|c| p[c] as f32 - r[c]);
                if d.iter().all(|v| v.is_finite()) {
                    Ok(d)
                } else {
                    Err(invalid(format!(
                        "frame {k}, vertex {i}: non-finite position {p:?}"
                    )))
                }
            })
            .collect()
    };
    let bounds = |v: &[[f32; 3]]| -> ([f32; 3], [f32; 3]) {
        v.iter()
            .fold(([f32::MAX; 3], [f32::MIN; 3]), |(lo, hi), p| {
                (
                    std::array::from_fn(|c| lo[c].min(p[c])),
                    std::array::from_fn(|c| hi[c].max(p[c])),
                )
            })
    };
    let target_bounds: Vec<([f32; 3], [f32; 3])> =
        crate::par_map_in_order(0..f, |k| displacement(k).map(|d| bounds(&d)))?;

    let time = |k: usize| times[k] as f32;
    let chunks: Vec<Chunk> = (0..f)
        .step_by(GLB_FRAMES_PER_MESH)
        .map(|first| {
            let end = (first + GLB_FRAMES_PER_MESH).min(f);
            Chunk {
                first,
                keys: end - first + usize::from(end < f),
            }
        })
        .collect();
    let chunked = chunks.len() > 1;
    // Visibility keys (time, scale) of each chunk's node; none for a single mesh.
    let visibility: Vec<Vec<(f32, f32)>> = chunks
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let mut keys = Vec::with_capacity(3);
            if i > 0 {
                keys.push((time(0), 0.0));
            }
            keys.push((time(c.first), 1.0));
            if i + 1 < chunks.len() {
                keys.push((time(c.first + c.keys - 1), 0.0));
            }
            keys
        })
        .collect();
    let vis_keys: usize = visibility.iter().map(Vec::len).sum();

    let pos_len = n * 12;
    let idx_len = rest.faces.len() * 12;
    let tgt_len = f * n * 12;
    let times_len = f * 4;
    let weights_len: usize = chunks.iter().map(|c| c.keys * c.keys * 4).sum();
    let (vis_times_len, vis_scale_len) = if chunked {
        (vis_keys * 4, vis_keys * 12)
    } else {
        (0, 0)
    };
    let normals = vertex_normals(rest);
    let lens = [
        pos_len,
        idx_len,
        tgt_len,
        times_len,
        weights_len,
        vis_times_len,
        vis_scale_len,
        n * 12,
    ];
    let offsets: Vec<usize> = lens
        .iter()
        .scan(0, |at, &l| {
            let o = *at;
            *at += l;
            Some(o)
        })
        .collect();
    let bin_len: usize = lens.iter().sum();

    let (lo, hi) = bounds(&rest32);
    let mut accessors = vec![
        serde_json::json!({"bufferView": 0, "componentType": 5126, "count": n, "type": "VEC3", "min": lo, "max": hi}),
        serde_json::json!({"bufferView": 1, "componentType": 5125, "count": rest.faces.len() * 3, "type": "SCALAR"}),
    ];
    for (k, (lo, hi)) in target_bounds.iter().enumerate() {
        accessors.push(
            serde_json::json!({"bufferView": 2, "byteOffset": k * n * 12, "componentType": 5126,
            "count": n, "type": "VEC3", "min": lo, "max": hi}),
        );
    }
    // The rest normals (smooth shading in viewers), after the visibility views when chunked.
    let normals_acc = accessors.len();
    let normals_view = if chunked { 7 } else { 5 };
    accessors.push(
        serde_json::json!({"bufferView": normals_view, "componentType": 5126,
        "count": n, "type": "VEC3"}),
    );
    let mut samplers = Vec::new();
    let mut channels = Vec::new();
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    let mut weights_at = 0;
    let mut vis_at = 0;
    let name = path
        .file_name()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    for (i, c) in chunks.iter().enumerate() {
        let times_acc = accessors.len();
        let mut times = serde_json::json!({"bufferView": 3, "componentType": 5126,
            "count": c.keys, "type": "SCALAR",
            "min": [time(c.first)], "max": [time(c.first + c.keys - 1)]});
        if c.first > 0 {
            times["byteOffset"] = (c.first * 4).into();
        }
        accessors.push(times);
        let mut weights = serde_json::json!({"bufferView": 4, "componentType": 5126,
            "count": c.keys * c.keys, "type": "SCALAR"});
        if weights_at > 0 {
            weights["byteOffset"] = weights_at.into();
        }
        weights_at += c.keys * c.keys * 4;
        accessors.push(weights);
        channels.push(serde_json::json!({"sampler": samplers.len(), "target": {"node": i, "path": "weights"}}));
        samplers.push(serde_json::json!({"input": times_acc, "output": times_acc + 1, "interpolation": "LINEAR"}));
        let targets: Vec<serde_json::Value> = (c.first..c.first + c.keys)
            .map(|k| serde_json::json!({"POSITION": 2 + k}))
            .collect();
        meshes.push(serde_json::json!({
            "primitives": [{"attributes": {"POSITION": 0, "NORMAL": normals_acc}, "indices": 1, "mode": 4, "targets": targets}],
            "weights": vec![0.0; c.keys],
            "extras": {"targetNames": &names[c.first..c.first + c.keys]},
        }));
        if !chunked {
            nodes.push(serde_json::json!({"mesh": 0, "name": name}));
            continue;
        }
        let keys = visibility[i].len();
        let vis_acc = accessors.len();
        accessors.push(
            serde_json::json!({"bufferView": 5, "byteOffset": vis_at * 4,
            "componentType": 5126, "count": keys, "type": "SCALAR",
            "min": [visibility[i][0].0], "max": [visibility[i][keys - 1].0]}),
        );
        accessors.push(
            serde_json::json!({"bufferView": 6, "byteOffset": vis_at * 12,
            "componentType": 5126, "count": keys, "type": "VEC3"}),
        );
        vis_at += keys;
        channels.push(
            serde_json::json!({"sampler": samplers.len(), "target": {"node": i, "path": "scale"}}),
        );
        samplers.push(
            serde_json::json!({"input": vis_acc, "output": vis_acc + 1, "interpolation": "STEP"}),
        );
        let last = c.first + c.keys - 1 - usize::from(i + 1 < chunks.len());
        let mut node =
            serde_json::json!({"mesh": i, "name": format!("{name} frames {}-{last}", c.first)});
        if i > 0 {
            node["scale"] = serde_json::json!([0.0, 0.0, 0.0]);
        }
        nodes.push(node);
    }
    let mut views = vec![
        serde_json::json!({"buffer": 0, "byteOffset": offsets[0], "byteLength": pos_len, "target": 34962}),
        serde_json::json!({"buffer": 0, "byteOffset": offsets[1], "byteLength": idx_len, "target": 34963}),
        serde_json::json!({"buffer": 0, "byteOffset": offsets[2], "byteLength": tgt_len, "byteStride": 12, "target": 34962}),
        serde_json::json!({"buffer": 0, "byteOffset": offsets[3], "byteLength": times_len}),
        serde_json::json!({"buffer": 0, "byteOffset": offsets[4], "byteLength": weights_len}),
    ];
    if chunked {
        views.push(
            serde_json::json!({"buffer": 0, "byteOffset": offsets[5], "byteLength": vis_times_len}),
        );
        views.push(
            serde_json::json!({"buffer": 0, "byteOffset": offsets[6], "byteLength": vis_scale_len}),
        );
    }
    views.push(
        serde_json::json!({"buffer": 0, "byteOffset": offsets[7], "byteLength": n * 12, "target": 34962}),
    );
    let json = serde_json::json!({
        "asset": {"version": "2.0", "generator": concat!("cager ", env!("CARGO_PKG_VERSION"))},
        "scene": 0,
        "scenes": [{"nodes": (0..nodes.len()).collect::<Vec<_>>()}],
        "nodes": nodes,
        "meshes": meshes,
        "buffers": [{"byteLength": bin_len}],
        "bufferViews": views,
        "accessors": accessors,
        "animations": [{"name": "cager", "samplers": samplers, "channels": channels}],
    });
    let mut json =
        serde_json::to_vec(&json).map_err(|e| invalid(format!("cannot encode JSON: {e}")))?;
    json.resize(json.len().next_multiple_of(4), b' ');
    let total = 12 + 8 + json.len() + 8 + bin_len;
    let total32 = u32::try_from(total).map_err(|_| {
        invalid(format!(
            "{total} bytes exceed the 4 GiB limit of a GLB file"
        ))
    })?;

    let gz = path.to_string_lossy().to_ascii_lowercase().ends_with(".gz");
    let mut out = OutFile::create(path, gz)?;
    let io = |e| Error::io(path, e);
    let mut head = Vec::with_capacity(28 + json.len());
    head.extend_from_slice(b"glTF");
    head.extend_from_slice(&2u32.to_le_bytes());
    head.extend_from_slice(&total32.to_le_bytes());
    head.extend_from_slice(&(json.len() as u32).to_le_bytes());
    head.extend_from_slice(b"JSON");
    head.extend_from_slice(&json);
    head.extend_from_slice(&(bin_len as u32).to_le_bytes());
    head.extend_from_slice(b"BIN\0");
    out.write_all(&head).map_err(io)?;
    let f32s = |v: &mut Vec<u8>, x: &[[f32; 3]]| {
        v.clear();
        for p in x {
            for c in p {
                v.extend_from_slice(&c.to_le_bytes());
            }
        }
    };
    let mut buf = Vec::with_capacity(n * 12);
    f32s(&mut buf, &rest32);
    out.write_all(&buf).map_err(io)?;
    buf.clear();
    for t in &rest.faces {
        for &i in t {
            buf.extend_from_slice(&(i as u32).to_le_bytes());
        }
    }
    out.write_all(&buf).map_err(io)?;
    for k in 0..f {
        f32s(&mut buf, &displacement(k)?);
        out.write_all(&buf).map_err(io)?;
        progress(k + 1, f);
    }
    buf.clear();
    for k in 0..f {
        buf.extend_from_slice(&time(k).to_le_bytes());
    }
    out.write_all(&buf).map_err(io)?;
    // Each chunk's weights: an identity matrix, key j showing target j.
    for c in &chunks {
        for k in 0..c.keys {
            buf.clear();
            for j in 0..c.keys {
                buf.extend_from_slice(&(if j == k { 1f32 } else { 0f32 }).to_le_bytes());
            }
            out.write_all(&buf).map_err(io)?;
        }
    }
    if chunked {
        buf.clear();
        for (t, _) in visibility.iter().flatten() {
            buf.extend_from_slice(&t.to_le_bytes());
        }
        for (_, s) in visibility.iter().flatten() {
            for _ in 0..3 {
                buf.extend_from_slice(&s.to_le_bytes());
            }
        }
        out.write_all(&buf).map_err(io)?;
    }
    f32s(&mut buf, &normals);
    out.write_all(&buf).map_err(io)?;
    out.commit()
}

/// #V by 3 unit normals of the rest mesh: the area-weighted sum of the faces around each vertex
/// (so viewers shade it smooth, not flat); +Z where that sum vanishes (unused vertices).
fn vertex_normals(mesh: &TriMesh) -> Vec<[f32; 3]> {
    let mut acc = vec![[0.0f64; 3]; mesh.vertices.len()];
    for t in &mesh.faces {
        let [a, b, c] = t.map(|i| mesh.vertices[i]);
        let (u, v) = (
            [0, 1, 2].map(|k| b[k] - a[k]),
            [0, 1, 2].map(|k| c[k] - a[k]),
        );
        // The cross product's length is twice the area: the sum is area-weighted.
        let cross = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        for &i in t {
            for k in 0..3 {
                acc[i][k] += cross[k];
            }
        }
    }
    acc.iter()
        .map(|s| {
            let len = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
            if len > 0.0 && len.is_finite() {
                s.map(|x| (x / len) as f32)
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An open box (the unit cube without its top, outward winding) and an unused vertex.
    fn open_box() -> TriMesh {
        let mut v: Vec<Point> = (0..8)
            .map(|i| [f64::from(i & 1), f64::from((i >> 1) & 1), f64::from(i >> 2)])
            .collect();
        v.push([5.0, 5.0, 5.0]);
        let faces = vec![
            [0, 2, 1],
            [1, 2, 3],
            [0, 1, 5],
            [0, 5, 4],
            [1, 3, 7],
            [1, 7, 5],
            [3, 2, 6],
            [3, 6, 7],
            [2, 0, 4],
            [2, 4, 6],
        ];
        TriMesh::new(v, faces)
    }

    #[test]
    fn written_glb_has_unit_area_weighted_rest_normals() {
        let mesh = open_box();
        let n = vertex_normals(&mesh);
        // Corner 4 (top, open) is in two triangles of the x = 0 side and one of the y = 0 side.
        let expect = [-2.0 / 5f32.sqrt(), -1.0 / 5f32.sqrt(), 0.0];
        assert!(
            (0..3).all(|c| (n[4][c] - expect[c]).abs() < 1e-6),
            "{:?}",
            n[4]
        );
        assert!(n[0].iter().all(|&c| c < -0.3), "{:?}", n[0]);
        assert_eq!(n[8], [0.0, 0.0, 1.0]);
        for f in [2, GLB_FRAMES_PER_MESH + 3] {
            let dir = tempfile::tempdir().unwrap();
            let path = dir.path().join("box.glb");
            let names: Vec<String> = (0..f).map(|k| format!("f{k}")).collect();
            let times = super::super::uniform_times(f, 24.0);
            write_glb_animation(
                &path,
                &mesh,
                &names,
                &times,
                &|_| Ok(mesh.vertices.clone()),
                &|_, _| {},
            )
            .unwrap();
            let glb = gltf::Gltf::open(&path).unwrap();
            let blob = glb.blob.clone().unwrap();
            for m in glb.meshes() {
                let prim = m.primitives().next().unwrap();
                let read: Vec<[f32; 3]> = prim
                    .reader(|_| Some(&blob))
                    .read_normals()
                    .expect("a NORMAL attribute")
                    .collect();
                assert_eq!(read, n, "{f} frames");
            }
        }
    }
}
