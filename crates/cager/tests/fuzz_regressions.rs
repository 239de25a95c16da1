//! Inputs found by fuzzing the readers (fuzz/, docs/security.md), each kept as a small byte
//! string: every one must give a clear error or a well-formed value, never a panic, a hang or an
//! unbounded allocation. Also the bytes entry points the fuzz targets use.

use std::path::Path;

use cager::io::{write_point_cache, GltfAnimation, PointCache, PointCacheFormat};

/// The error message of `r`, which must be an error.
fn err_text<T: std::fmt::Debug>(r: cager::Result<T>) -> String {
    r.expect_err("expected an error").to_string()
}

#[test]
fn point_cache_from_bytes_reads_what_open_reads() {
    let dir = tempfile::tempdir().unwrap();
    let frames: Vec<Vec<[f64; 3]>> = (0..3)
        .map(|k| (0..5).map(|i| [i as f64, k as f64, 0.5]).collect())
        .collect();
    for (name, format) in [
        ("a.pc2", PointCacheFormat::Pc2),
        ("a.mdd", PointCacheFormat::Mdd),
    ] {
        let path = dir.path().join(name);
        write_point_cache(&path, &frames, 24.0).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let file = PointCache::open(&path).unwrap();
        let mem = PointCache::from_bytes(bytes.clone(), format, Path::new(name)).unwrap();
        assert_eq!((mem.points, mem.frames), (5, 3));
        assert_eq!(mem.times, file.times);
        for k in 0..3 {
            assert_eq!(mem.read_frame(k).unwrap(), file.read_frame(k).unwrap());
        }
        assert!(err_text(mem.read_frame(3)).contains("frame 3 out of range"));
        // One byte short: refused from the header, naming the file.
        let short = bytes[..bytes.len() - 1].to_vec();
        let e = err_text(PointCache::from_bytes(short, format, Path::new(name)));
        assert!(e.contains(name) && e.contains("truncated"), "{e}");
    }
}

/// A buffer URI naming a device was read to its (absent) end: `/dev/zero` grew without bound.
/// It is refused before anything is read (an absolute path leaves the glTF's folder).
#[cfg(unix)]
#[test]
fn gltf_buffer_naming_a_device_is_refused() {
    let doc = br#"{"asset":{"version":"2.0"},"buffers":[{"uri":"/dev/zero","byteLength":12}]}"#;
    let e = err_text(GltfAnimation::parse(doc, Path::new("dev.gltf"), None));
    assert!(
        e.contains("/dev/zero") && (e.contains("absolute") || e.contains("not a regular file")),
        "{e}"
    );
}

/// A POSITION attribute naming an accessor that does not exist panicked inside gltf-json's
/// validation (found by the gltf target; minimised by hand to this document).
#[test]
fn gltf_position_naming_a_missing_accessor_is_an_error() {
    let doc =
        br#"{"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]}"#;
    let e = err_text(GltfAnimation::parse(doc, Path::new("pos.gltf"), None));
    assert!(
        e.contains("pos.gltf") && e.contains("POSITION") && e.contains("accessor 0"),
        "{e}"
    );
    // The same as a GLB (JSON chunk only).
    let mut glb = b"glTF".to_vec();
    let padded = doc.len().div_ceil(4) * 4;
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&(20 + padded as u32).to_le_bytes());
    glb.extend_from_slice(&(padded as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(doc);
    glb.resize(20 + padded, b' ');
    let e = err_text(GltfAnimation::parse(&glb, Path::new("pos.glb"), None));
    assert!(
        e.contains("POSITION") && e.contains("does not exist"),
        "{e}"
    );
}

/// A one-triangle glTF (zero positions, one keyframe at t = 0 in the same buffer) whose single
/// animation channel targets `target`.
fn gltf_with_channel_target(target: &str) -> String {
    let zeros = format!("{}AA==", "A".repeat(52)); // 40 zero bytes
    format!(
        r#"{{"asset":{{"version":"2.0"}},
        "buffers":[{{"byteLength":40,"uri":"data:application/octet-stream;base64,{zeros}"}}],
        "bufferViews":[{{"buffer":0,"byteLength":36}},{{"buffer":0,"byteOffset":36,"byteLength":4}}],
        "accessors":[{{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}},
                     {{"bufferView":1,"componentType":5126,"count":1,"type":"SCALAR"}}],
        "meshes":[{{"primitives":[{{"attributes":{{"POSITION":0}}}}]}}],
        "nodes":[{{"mesh":0}}],
        "animations":[{{"samplers":[{{"input":1,"output":1}}],
                        "channels":[{{"sampler":0,"target":{target}}}]}}]}}"#
    )
}

/// An animation channel whose target path is unknown, or whose node does not exist, panicked
/// in the gltf crate (gltf-json does not validate channel targets; found by the gltf target on
/// a mutated RiggedSimple.glb, minimised by hand to this document).
#[test]
fn gltf_channel_target_is_validated() {
    let p = Path::new("target.gltf");
    // The document is otherwise valid: a known path on node 0 reads.
    let ok = gltf_with_channel_target(r#"{"node":0,"path":"translation"}"#);
    assert!(GltfAnimation::parse(ok.as_bytes(), p, None)
        .is_err_and(|e| e.to_string().contains("output values")));
    let bad_path = gltf_with_channel_target(r#"{"node":0,"path":"bogus"}"#);
    let e = err_text(GltfAnimation::parse(bad_path.as_bytes(), p, None));
    assert!(e.contains("animations[0].channels[0].target.path"), "{e}");
    let bad_node = gltf_with_channel_target(r#"{"node":7,"path":"translation"}"#);
    let e = err_text(GltfAnimation::parse(bad_node.as_bytes(), p, None));
    assert!(e.contains("animations[0].channels[0].target.node"), "{e}");
}

/// A `.cgz` mutated by the `cgz` fuzz target (one bit, CRCs recomputed) that decoded to
/// non-finite vertices: its rest cage (2.3e77 wide) makes Φ overflow, which `coords` refuses,
/// naming the mesh vertex.
#[test]
fn a_cgz_that_decoded_to_nan_is_refused() {
    let data = std::fs::read(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/fuzz_cgz_nan.cgz"),
    )
    .unwrap();
    let e = cager::codec::Decoder::from_bytes(&data, Path::new("x.cgz")).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.starts_with("x.cgz: the rest cage gives non-finite coordinates at mesh vertex ")
            && msg.ends_with(" (a degenerate cage)"),
        "{msg}"
    );
}
