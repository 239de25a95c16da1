//! Every glTF file in the shared third-party folder is read (or refused with a message saying how
//! to convert it), and the optimised variants agree with the files they were made from.

mod common;

use cager::io::{GltfAnimation, PointCache};
use cager::Point;
use common::{diagonal, dist, max_dist};

/// Reads `rel` below the shared data folder; `None` (skipping) when the data is missing.
fn read(rel: &str) -> Option<GltfAnimation> {
    let p = common::data(rel)?;
    Some(GltfAnimation::read(&p, None).unwrap_or_else(|e| panic!("{e}")))
}

/// Reads `rel` and checks its vertex count, frame count and that every frame evaluates to
/// finite positions that move (or not) as expected.
fn check(rel: &str, vertices: usize, frames: usize, moves: bool) {
    let Some(a) = read(rel) else { return };
    assert_eq!(a.vertex_count(), vertices, "{rel}");
    let t = a.sample_times(None).unwrap();
    assert_eq!(t.len(), frames, "{rel}");
    let first = a.evaluate(t[0]).unwrap().vertices;
    let d = diagonal(&first);
    let moved = t
        .iter()
        .map(|&x| max_dist(&a.evaluate(x).unwrap().vertices, &first))
        .fold(0.0, f64::max);
    assert!(first.iter().flatten().all(|x| x.is_finite()), "{rel}");
    assert_eq!(
        moved > 1e-3 * d,
        moves,
        "{rel}: moved {moved}, diagonal {d}"
    );
}

#[test]
fn animated_morph_cube_reads() {
    check("thirdparty/gltf/AnimatedMorphCube.glb", 24, 127, true);
}

#[test]
fn animated_morph_sphere_reads() {
    check("thirdparty/gltf/AnimatedMorphSphere.glb", 1876, 217, true);
}

#[test]
fn box_animated_reads() {
    check("thirdparty/gltf/BoxAnimated.glb", 320, 4, true);
}

#[test]
fn cesium_man_reads() {
    check("thirdparty/gltf/CesiumMan.glb", 3273, 49, true);
}

#[test]
fn fox_reads() {
    check("thirdparty/gltf/Fox.glb", 1728, 83, true);
}

#[test]
fn morph_stress_test_reads() {
    check("thirdparty/gltf/MorphStressTest.gltf", 1528, 225, true);
}

#[test]
fn rigged_figure_reads() {
    check("thirdparty/gltf/RiggedFigure.glb", 370, 2, true);
}

#[test]
fn rigged_simple_reads() {
    check("thirdparty/gltf/RiggedSimple.glb", 96, 3, true);
}

#[test]
fn fox_pack_reads() {
    check("thirdparty/gltf-optimised/fox_pack.glb", 434, 104, true);
}

#[test]
fn fox_pack_c_reads() {
    check("thirdparty/gltf-optimised/fox_pack_c.glb", 434, 104, true);
}

#[test]
fn morphsphere_pack_reads() {
    check(
        "thirdparty/gltf-optimised/morphsphere_pack.glb",
        1876,
        217,
        true,
    );
}

#[test]
fn morphsphere_sparse_reads() {
    check(
        "thirdparty/gltf-optimised/morphsphere_sparse.glb",
        1876,
        217,
        true,
    );
}

#[test]
fn fox_draco_is_refused_with_how_to_convert() {
    let Some(p) = common::data("thirdparty/gltf-optimised/fox_draco.glb") else {
        return;
    };
    let e = GltfAnimation::read(&p, None).unwrap_err().to_string();
    for needle in [
        "fox_draco.glb",
        "KHR_draco_mesh_compression",
        "gltf-transform cp",
    ] {
        assert!(e.contains(needle), "{e}");
    }
}

/// For each point of `a`, the index of the nearest point of `b` (brute force).
fn nearest(a: &[Point], b: &[Point]) -> Vec<usize> {
    a.iter()
        .map(|&p| {
            (0..b.len())
                .min_by(|&i, &j| dist(p, b[i]).total_cmp(&dist(p, b[j])))
                .unwrap()
        })
        .collect()
}

/// Largest distance, relative to the diagonal of `reference`'s rest pose, between `test` and
/// `reference` at each of `times`, vertices matched by their nearest rest positions.
fn agreement(test: &GltfAnimation, reference: &GltfAnimation, times: &[f64]) -> f64 {
    let rest_t = test.evaluate(times[0]).unwrap().vertices;
    let rest_r = reference.evaluate(times[0]).unwrap().vertices;
    let map = nearest(&rest_t, &rest_r);
    let d = diagonal(&rest_r);
    times
        .iter()
        .map(|&t| {
            let a = test.evaluate(t).unwrap().vertices;
            let b = reference.evaluate(t).unwrap().vertices;
            let mapped: Vec<Point> = map.iter().map(|&i| b[i]).collect();
            max_dist(&a, &mapped) / d
        })
        .fold(0.0, f64::max)
}

/// gltfpack's quantised (`KHR_mesh_quantization`) and meshopt-compressed Fox play the
/// original's animation: every vertex within the stated fraction of the diagonal at 20 times.
#[test]
fn quantized_and_meshopt_fox_agree_with_fox() {
    let (Some(fox), Some(pack), Some(packc)) = (
        read("thirdparty/gltf/Fox.glb"),
        read("thirdparty/gltf-optimised/fox_pack.glb"),
        read("thirdparty/gltf-optimised/fox_pack_c.glb"),
    ) else {
        return;
    };
    let keys = fox.sample_times(None).unwrap();
    let times: Vec<f64> = keys.iter().step_by(4).copied().collect();
    let e = agreement(&pack, &fox, &times);
    let ec = agreement(&packc, &fox, &times);
    eprintln!(
        "fox_pack vs Fox: {:.4} %, fox_pack_c: {:.4} % of the diagonal",
        100.0 * e,
        100.0 * ec
    );
    // Measured 0.0067 % for both (14-bit positions, animation resampled by gltfpack).
    assert!(e < 2e-4 && ec < 2e-4, "{e} {ec}");
    // The same decoded data: meshopt is lossless on top of the quantisation.
    for &t in &times {
        assert_eq!(
            pack.evaluate(t).unwrap().vertices,
            packc.evaluate(t).unwrap().vertices
        );
    }
}

/// Sparse morph targets without a buffer view and gltfpack's quantised morph targets play
/// AnimatedMorphSphere's animation.
#[test]
fn sparse_and_packed_morph_spheres_agree_with_the_original() {
    let (Some(orig), Some(sparse), Some(pack)) = (
        read("thirdparty/gltf/AnimatedMorphSphere.glb"),
        read("thirdparty/gltf-optimised/morphsphere_sparse.glb"),
        read("thirdparty/gltf-optimised/morphsphere_pack.glb"),
    ) else {
        return;
    };
    let keys = orig.sample_times(None).unwrap();
    let times: Vec<f64> = keys.iter().step_by(8).copied().collect();
    let es = agreement(&sparse, &orig, &times);
    let ep = agreement(&pack, &orig, &times);
    eprintln!(
        "morphsphere_sparse: {:.5} %, morphsphere_pack: {:.4} % of the diagonal",
        100.0 * es,
        100.0 * ep
    );
    assert!(es < 1e-6, "{es}");
    // Measured 0.21 %: gltfpack quantises the morph displacements too.
    assert!(ep < 5e-3, "{ep}");
}

/// CesiumMan (2018) has skin weights that do not sum to 1: normalised, with a warning, its
/// walk matches Blender's own PC2 export of the same file.
#[test]
fn cesium_man_weights_are_normalised_and_match_blender() {
    let (Some(glb), Some(pc2)) = (
        read("thirdparty/gltf/CesiumMan.glb"),
        common::data("thirdparty/blender/cesium_bl.pc2"),
    ) else {
        return;
    };
    assert_eq!(glb.warnings.len(), 1, "{:?}", glb.warnings);
    assert!(
        glb.warnings[0].contains("do not sum to 1"),
        "{:?}",
        glb.warnings
    );
    let pc2 = PointCache::open(&pc2).unwrap();
    let rest = glb.evaluate(0.0).unwrap().vertices;
    let map = nearest(&pc2.read_frame(0).unwrap(), &rest);
    let d = diagonal(&rest);
    let mut worst: f64 = 0.0;
    for k in 0..pc2.frames {
        let g = glb.evaluate(k as f64 / 24.0).unwrap().vertices;
        let mapped: Vec<Point> = map.iter().map(|&i| g[i]).collect();
        worst = worst.max(max_dist(&pc2.read_frame(k).unwrap(), &mapped) / d);
    }
    let identity = map.iter().enumerate().filter(|(i, &j)| *i == j).count();
    eprintln!("CesiumMan.glb vs cesium_bl.pc2: {:.4} % of the diagonal; {identity} of {} vertices in the same place", 100.0 * worst, map.len());
    // Measured 0.0005 % (it was 48 % with the weights as stored).
    assert!(worst < 5e-5, "{worst}");
    let figure = read("thirdparty/gltf/RiggedFigure.glb").unwrap();
    assert!(
        figure
            .warnings
            .iter()
            .any(|w| w.contains("do not sum to 1")),
        "{:?}",
        figure.warnings
    );
    let fox = read("thirdparty/gltf/Fox.glb").unwrap();
    assert!(fox.warnings.is_empty(), "{:?}", fox.warnings);
}
