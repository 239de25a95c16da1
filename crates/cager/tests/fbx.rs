//! FBX input through ufbx, checked against Blender's own point-cache export of the same
//! animation (same vertex order) and against malformed files.
#![cfg(feature = "fbx")]

mod common;

use cager::io::{read_fbx, read_mesh, FrameOptions, FrameSource, GltfAnimation, PointCache};
use common::{diagonal as diag, dist, max_dist};

/// Triangles as sorted, rotation-normalised index triples (same set = same connectivity).
fn canonical(faces: &[[usize; 3]]) -> Vec<[usize; 3]> {
    let mut out: Vec<[usize; 3]> = faces
        .iter()
        .map(|f| {
            let r = (0..3).min_by_key(|&i| f[i]).unwrap_or(0);
            [f[r], f[(r + 1) % 3], f[(r + 2) % 3]]
        })
        .collect();
    out.sort_unstable();
    out
}

/// Blender 3.4's FBX of CesiumMan against the PC2 and OBJ Blender wrote of the same 49 frames:
/// same control points in the same order, same triangles, positions within 0.4 % of the
/// bounding-box diagonal.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn cesium_fbx_matches_blenders_point_cache_and_obj() {
    let Some(fbx) = common::data("thirdparty/blender/cesium.fbx") else {
        return;
    };
    let dir = fbx.parent().unwrap();
    let source = FrameSource::open(&fbx).unwrap();
    assert_eq!(source.len(), 49);
    let times = source.times().unwrap();
    assert!((times[1] - 1.0 / 24.0).abs() < 1e-9 && (times[48] - 2.0).abs() < 1e-9);
    assert_eq!(source.frame_name(3), "cesium_0003");

    let obj = read_mesh(&dir.join("cesium_bl_yup.obj")).unwrap();
    let first = source.read_frame(0).unwrap();
    assert_eq!(first.vertices.len(), 3273);
    assert_eq!(canonical(&first.faces), canonical(&obj.faces));
    let d = diag(&obj.vertices);
    assert!(max_dist(&first.vertices, &obj.vertices) < 2e-4 * d);

    let pc2 = PointCache::open(&dir.join("cesium_bl.pc2")).unwrap();
    assert_eq!((pc2.points, pc2.frames), (3273, 49));
    let errors: Vec<f64> = (0..49)
        .map(|k| {
            let e = max_dist(
                &source.read_frame(k).unwrap().vertices,
                &pc2.read_frame(k).unwrap(),
            );
            e / d
        })
        .collect();
    let worst = errors.iter().copied().fold(0.0, f64::max);
    let mean = errors.iter().sum::<f64>() / 49.0;
    eprintln!(
        "cesium.fbx vs cesium_bl.pc2: per-frame max error {:.4} % of the diagonal at worst, {:.4} % on average",
        100.0 * worst,
        100.0 * mean
    );
    // Blender's FBX exporter simplifies the baked keys by default, the PC2 exporter samples the rig: the
    // two differ by up to 0.27 % (frame 18), 0.08 % on average, and 0.004 % at the keyed ends.
    assert!(
        worst < 4e-3 && mean < 1.2e-3 && errors[0] < 1e-4,
        "{errors:?}"
    );
    // The walk moves: a reader that ignored the skin would match frame 0 only.
    let mid = source.read_frame(12).unwrap();
    assert!(max_dist(&mid.vertices, &first.vertices) > 0.05 * d);
}

/// `--fps` resamples the stack; an animation index past the stacks is refused.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fbx_options_resample_and_refuse_missing_stacks() {
    let Some(fbx) = common::data("thirdparty/blender/cesium.fbx") else {
        return;
    };
    let opts = FrameOptions {
        fps: Some(12.0),
        ..Default::default()
    };
    let s = FrameSource::open_with(&fbx, &opts).unwrap();
    assert_eq!(s.len(), 25);
    let full = read_fbx(&fbx, None, None).unwrap();
    // Frame 2 at 12 fps is frame 4 at 24 fps.
    assert!(max_dist(&s.read_frame(2).unwrap().vertices, &full.frames[4]) < 1e-9);
    let e = read_fbx(&fbx, Some(7), None).unwrap_err().to_string();
    assert!(e.contains("cesium.fbx") && e.contains("animation 7"), "{e}");
    let e = read_fbx(&fbx, None, Some(-1.0)).unwrap_err().to_string();
    assert!(e.contains("frame rate"), "{e}");
}

/// Truncated and corrupted copies of a real FBX give an error naming the file, never a panic.
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn damaged_fbx_files_give_errors_naming_the_file() {
    let Some(fbx) = common::data("thirdparty/blender/cesium.fbx") else {
        return;
    };
    let bytes = std::fs::read(&fbx).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("damaged.fbx");
    for cut in [10, 27, 1000, bytes.len() / 2, bytes.len() - 200] {
        std::fs::write(&p, &bytes[..cut]).unwrap();
        let e = read_fbx(&p, None, None).unwrap_err().to_string();
        assert!(
            e.contains("damaged.fbx") && e.contains("FBX"),
            "cut {cut}: {e}"
        );
    }
    // Overwrite a stretch in the middle of the node records: ufbx must notice or read something.
    let mut b = bytes.clone();
    for x in &mut b[bytes.len() / 3..bytes.len() / 3 + 4096] {
        *x = 0xff;
    }
    std::fs::write(&p, &b).unwrap();
    if let Err(e) = read_fbx(&p, None, None) {
        assert!(e.to_string().contains("damaged.fbx"), "{e}");
    }
}

/// The FBX and the GLB it was exported from agree in the same frame (Y up, metres) at the same
/// times, vertices matched by nearest rest position (Blender keeps the 3273 vertices).
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn cesium_fbx_matches_the_glb_it_came_from() {
    let (Some(fbx), Some(glb)) = (
        common::data("thirdparty/blender/cesium.fbx"),
        common::data("thirdparty/gltf/CesiumMan.glb"),
    ) else {
        return;
    };
    let a = read_fbx(&fbx, None, None).unwrap();
    let g = GltfAnimation::read(&glb, None).unwrap();
    let rest = g.evaluate(0.0).unwrap().vertices;
    assert_eq!(rest.len(), a.frames[0].len());
    let map: Vec<usize> = a.frames[0]
        .iter()
        .map(|&p| {
            (0..rest.len())
                .min_by(|&i, &j| dist(p, rest[i]).total_cmp(&dist(p, rest[j])))
                .unwrap()
        })
        .collect();
    let d = diag(&rest);
    let worst = a
        .times
        .iter()
        .zip(&a.frames)
        .map(|(&t, f)| {
            let v = g.evaluate(t).unwrap().vertices;
            let mapped: Vec<_> = map.iter().map(|&i| v[i]).collect();
            max_dist(f, &mapped) / d
        })
        .fold(0.0, f64::max);
    eprintln!(
        "cesium.fbx vs CesiumMan.glb: {:.4} % of the diagonal at worst",
        100.0 * worst
    );
    // As against the PC2: Blender's simplified FBX keys (0.27 % measured).
    assert!(worst < 4e-3, "{worst}");
}
