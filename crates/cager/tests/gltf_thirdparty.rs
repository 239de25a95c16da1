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
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn animated_morph_cube_reads() {
    check("thirdparty/gltf/AnimatedMorphCube.glb", 24, 127, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn animated_morph_sphere_reads() {
    check("thirdparty/gltf/AnimatedMorphSphere.glb", 1876, 217, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn box_animated_reads() {
    check("thirdparty/gltf/BoxAnimated.glb", 320, 4, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn cesium_man_reads() {
    check("thirdparty/gltf/CesiumMan.glb", 3273, 49, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_reads() {
    check("thirdparty/gltf/Fox.glb", 1728, 83, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn morph_stress_test_reads() {
    check("thirdparty/gltf/MorphStressTest.gltf", 1528, 225, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn rigged_figure_reads() {
    check("thirdparty/gltf/RiggedFigure.glb", 370, 2, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn rigged_simple_reads() {
    check("thirdparty/gltf/RiggedSimple.glb", 96, 3, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_pack_reads() {
    check("thirdparty/gltf-optimised/fox_pack.glb", 434, 104, true);
}

#[cfg(feature = "meshopt")]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_pack_c_reads() {
    check("thirdparty/gltf-optimised/fox_pack_c.glb", 434, 104, true);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn morphsphere_pack_reads() {
    check(
        "thirdparty/gltf-optimised/morphsphere_pack.glb",
        1876,
        217,
        true,
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn morphsphere_sparse_reads() {
    check(
        "thirdparty/gltf-optimised/morphsphere_sparse.glb",
        1876,
        217,
        true,
    );
}

/// Without the `draco` feature the Draco Fox is refused, saying how to convert it.
#[cfg(not(feature = "draco"))]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_draco_is_refused_with_how_to_convert() {
    let Some(p) = common::data("thirdparty/gltf-optimised/fox_draco.glb") else {
        return;
    };
    let e = GltfAnimation::read(&p, None).unwrap_err().to_string();
    for needle in [
        "fox_draco.glb",
        "KHR_draco_mesh_compression",
        "feature `draco`",
        "gltf-transform cp",
    ] {
        assert!(e.contains(needle), "{e}");
    }
}

/// Total area of the triangles `faces` of `v`.
#[cfg(feature = "draco")]
fn area(v: &[Point], faces: &[[usize; 3]]) -> f64 {
    faces
        .iter()
        .map(|t| {
            let (a, b, c) = (v[t[0]], v[t[1]], v[t[2]]);
            let (u, w) = (
                [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
                [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
            );
            let n = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
        })
        .sum()
}

/// gltf-transform's Draco Fox decodes to Fox: the 434 distinct corners gltfpack also finds, the
/// same 576 triangles (same area), and at every key time the same point set up to Draco's
/// quantisation, vertices matched by nearest rest position (both ways at rest).
#[cfg(feature = "draco")]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_draco_decodes_to_fox() {
    let (Some(fox), Some(draco)) = (
        read("thirdparty/gltf/Fox.glb"),
        read("thirdparty/gltf-optimised/fox_draco.glb"),
    ) else {
        return;
    };
    assert_eq!(draco.vertex_count(), 434);
    assert_eq!(draco.faces.len(), fox.faces.len());
    assert_eq!(draco.faces.len(), 576);
    let times = fox.sample_times(None).unwrap();
    assert_eq!(draco.sample_times(None).unwrap(), times);
    let e = agreement(&draco, &fox, &times);
    let (rd, rf) = (
        draco.evaluate(times[0]).unwrap().vertices,
        fox.evaluate(times[0]).unwrap().vertices,
    );
    let d = diagonal(&rf);
    let back = nearest(&rf, &rd)
        .iter()
        .enumerate()
        .map(|(i, &j)| dist(rf[i], rd[j]) / d)
        .fold(0.0, f64::max);
    let (ad, af) = (area(&rd, &draco.faces), area(&rf, &fox.faces));
    eprintln!(
        "fox_draco vs Fox: {:.4} % of the diagonal over {} frames, {:.4} % back at rest; area {ad} vs {af}",
        100.0 * e,
        times.len(),
        100.0 * back
    );
    // Measured 0.0043 % (0.0075 units of a 175-unit diagonal): gltf-transform's default 14-bit
    // positions, a step of 155 / 2^14 on the longest side, half a step per coordinate at most.
    assert!(e < 1e-4 && back < 1e-4, "{e} {back}");
    assert!((ad - af).abs() < 1e-3 * af, "{ad} {af}");
}

/// The bytes of the Draco Fox, or `None` (skipping) when the data is missing.
#[cfg(feature = "draco")]
fn fox_draco_bytes() -> Option<Vec<u8>> {
    let p = common::data("thirdparty/gltf-optimised/fox_draco.glb")?;
    Some(std::fs::read(p).unwrap())
}

/// The Draco Fox as a `.gltf` with its binary buffer embedded, `edit` applied to the JSON and
/// the buffer first: a way to corrupt the Draco stream without writing a GLB.
#[cfg(feature = "draco")]
fn fox_draco_variant(
    glb: &[u8],
    edit: impl FnOnce(&mut serde_json::Value, &mut Vec<u8>),
) -> Vec<u8> {
    use base64::Engine;
    let u32_at = |i: usize| u32::from_le_bytes(glb[i..i + 4].try_into().unwrap()) as usize;
    let json_len = u32_at(12);
    let mut doc: serde_json::Value = serde_json::from_slice(&glb[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    let mut bin = glb[bin_at + 8..bin_at + 8 + u32_at(bin_at)].to_vec();
    edit(&mut doc, &mut bin);
    doc["buffers"][0]["uri"] = format!(
        "data:application/octet-stream;base64,{}",
        base64::engine::general_purpose::STANDARD.encode(&bin)
    )
    .into();
    serde_json::to_vec(&doc).unwrap()
}

/// An accessor that disagrees with the Draco stream (count, type, componentType, attribute id,
/// buffer view) is an error naming the primitive, the accessor and both sides.
#[cfg(feature = "draco")]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_draco_accessors_must_match_the_stream() {
    let Some(glb) = fox_draco_bytes() else { return };
    type Edit = fn(&mut serde_json::Value);
    let cases: [(Edit, &[&str]); 7] = [
        (
            |d| d["accessors"][0]["count"] = 6.into(),
            &["576 faces", "more than its accessors declare"],
        ),
        (
            |d| d["accessors"][1]["count"] = 435.into(),
            &["accessor 1", "435 Vec3 F32", "434 elements of 3 Float32"],
        ),
        (
            |d| d["accessors"][0]["count"] = 1731.into(),
            &["indices accessor is 1731", "576 triangles"],
        ),
        (
            |d| d["accessors"][3]["componentType"] = 5121.into(),
            &["accessor 3", "Vec4 U8", "Uint16"],
        ),
        (
            |d| d["accessors"][4]["type"] = "VEC3".into(),
            &["accessor 4", "Vec3 F32", "of 4 Float32"],
        ),
        (
            |d| {
                d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
                    ["attributes"]["POSITION"] = 9.into()
            },
            &["Draco attribute id 9 is not in the stream"],
        ),
        (
            |d| {
                d["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
                    ["bufferView"] = 9.into()
            },
            &["bufferView is 9", "4 buffer views"],
        ),
    ];
    for (edit, needles) in cases {
        let bytes = fox_draco_variant(&glb, |doc, _| edit(doc));
        let e = GltfAnimation::parse(&bytes, std::path::Path::new("fox_draco.gltf"), None)
            .unwrap_err()
            .to_string();
        eprintln!("{e}");
        for needle in [
            "fox_draco.gltf",
            "mesh 0 primitive 0 (KHR_draco_mesh_compression)",
        ]
        .iter()
        .chain(needles)
        {
            assert!(e.contains(needle), "{needle:?} not in {e}");
        }
    }
}

/// Two primitives on one Draco stream: decoded once, both read (the mesh twice over); the same
/// accessor given two different Draco attributes is an error.
#[cfg(feature = "draco")]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_draco_primitives_sharing_a_stream() {
    let Some(glb) = fox_draco_bytes() else { return };
    let name = std::path::Path::new("fox_draco.gltf");
    let twice = |position_id: u64| {
        fox_draco_variant(&glb, |doc, _| {
            let prims = &mut doc["meshes"][0]["primitives"];
            let mut second = prims[0].clone();
            second["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] =
                position_id.into();
            prims.as_array_mut().unwrap().push(second);
        })
    };
    let a = GltfAnimation::parse(&twice(0), name, None).unwrap();
    assert_eq!(a.vertex_count(), 2 * 434);
    assert_eq!(a.faces.len(), 2 * 576);
    let v = a.evaluate(0.0).unwrap().vertices;
    assert_eq!(v[..434], v[434..]);
    assert!(a.faces[576..]
        .iter()
        .zip(&a.faces[..576])
        .all(|(f, g)| (0..3).all(|k| f[k] == g[k] + 434)));
    let e = GltfAnimation::parse(&twice(1), name, None)
        .unwrap_err()
        .to_string();
    for needle in [
        "mesh 0 primitive 1 (KHR_draco_mesh_compression)",
        "accessor 1 is decoded from Draco attribute 0 of buffer view 3 and from Draco attribute 1",
    ] {
        assert!(e.contains(needle), "{needle:?} not in {e}");
    }
}

/// Truncated Draco streams are errors naming the file and the primitive; byte flips in the
/// header and anywhere in the stream are errors or decode to a consistent mesh, never a panic,
/// a hang or a huge allocation.
#[cfg(feature = "draco")]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn fox_draco_corrupt_streams_are_errors_not_panics() {
    let Some(glb) = fox_draco_bytes() else { return };
    let name = std::path::Path::new("fox_draco.gltf");
    let parse = |bytes: &[u8]| GltfAnimation::parse(bytes, name, None);
    // The untouched variant reads: the corruptions below are what fails.
    let view = |doc: &serde_json::Value, key: &str| doc["bufferViews"][3][key].as_u64().unwrap();
    let mut span = (0, 0);
    let plain = fox_draco_variant(&glb, |doc, _| {
        span = (
            view(doc, "byteOffset") as usize,
            view(doc, "byteLength") as usize,
        );
    });
    assert_eq!(parse(&plain).unwrap().vertex_count(), 434);
    let (start, len) = span;
    let start_time = std::time::Instant::now();
    let mut cuts = 0;
    for keep in (0..len).step_by(97).chain([1, 2, 3, 8, len - 1]) {
        let bytes = fox_draco_variant(&glb, |doc, _| {
            doc["bufferViews"][3]["byteLength"] = keep.into();
        });
        let e = parse(&bytes)
            .expect_err("a truncated stream decodes")
            .to_string();
        for needle in [
            "fox_draco.gltf",
            "mesh 0 primitive 0",
            "KHR_draco_mesh_compression",
        ] {
            assert!(e.contains(needle), "{keep} bytes: {e}");
        }
        cuts += 1;
    }
    let (mut errors, mut decoded) = (0, 0);
    let mut rng = common::Rng(7);
    // Every header byte (the counts are varints there: 0x80 makes one run on, 0xff huge),
    // then 300 random flips spread over the whole stream.
    let header = (0..64).flat_map(|i| [(i, 0x80), (i, 0xff)]);
    let spread = (0..300).map(|k| ((k * len) / 300, 1 + (rng.next() * 255.0) as u8));
    let flips: Vec<(usize, u8)> = header.chain(spread).collect();
    for &(at, mask) in &flips {
        let at = start + at;
        let bytes = fox_draco_variant(&glb, |_, bin| bin[at] ^= mask);
        match parse(&bytes) {
            Err(e) => {
                assert!(e.to_string().contains("fox_draco.gltf"), "{e}");
                errors += 1;
            }
            Ok(a) => {
                // A flip the stream absorbs still gives a mesh of the declared counts.
                assert_eq!(a.vertex_count(), 434);
                assert_eq!(a.faces.len(), 576);
                let v = a.evaluate(0.0).unwrap().vertices;
                assert!(v.iter().flatten().all(|x| x.is_finite()));
                decoded += 1;
            }
        }
    }
    let secs = start_time.elapsed().as_secs_f64();
    eprintln!(
        "fox_draco: {cuts} truncations refused; {} byte flips: {errors} errors, {decoded} decoded; {secs:.1} s",
        flips.len()
    );
    assert!(errors > 0);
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
#[cfg(feature = "meshopt")]
#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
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
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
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
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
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
