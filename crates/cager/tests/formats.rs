//! Interchange formats: PC2 / MDD point caches and glTF / GLB animations. Round trips (plain and
//! `.gz`), glTF evaluation against analytic poses (skinning, morph targets, node hierarchy,
//! interpolation modes), and malformed files, each giving an error that names the problem.

use std::path::{Path, PathBuf};

use cager::io::{
    write_glb_animation, write_point_cache, FrameOptions, FrameSource, GltfAnimation, PointCache,
    PointCacheWriter,
};
use cager::{Point, TriMesh};
use serde_json::json;

/// F frames of n points: a deterministic, non-trivial motion.
fn frames(n: usize, f: usize) -> Vec<Vec<Point>> {
    (0..f)
        .map(|k| {
            (0..n)
                .map(|i| {
                    let (a, t) = (i as f64 * 0.37, k as f64 * 0.21);
                    [
                        a.sin() + t,
                        (a * 1.3).cos() * (1.0 + t),
                        0.01 * i as f64 - t * t,
                    ]
                })
                .collect()
        })
        .collect()
}

fn assert_close(a: &[Point], b: &[Point], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (p, q)) in a.iter().zip(b).enumerate() {
        for c in 0..3 {
            assert!(
                (p[c] - q[c]).abs() <= tol * (1.0 + q[c].abs()),
                "{what}: point {i}: {p:?} vs {q:?}"
            );
        }
    }
}

fn err_of<T>(r: cager::Result<T>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => e.to_string(),
    }
}

fn assert_err<T>(r: cager::Result<T>, needles: &[&str]) {
    let e = err_of(r);
    for n in needles {
        assert!(e.contains(n), "error lacks {n:?}: {e}");
    }
}

#[test]
fn point_caches_round_trip_plain_and_gz() {
    let dir = tempfile::tempdir().unwrap();
    let seq = frames(37, 9);
    for name in ["a.pc2", "a.mdd", "a.pc2.gz", "a.MDD.gz"] {
        let path = dir.path().join(name);
        write_point_cache(&path, &seq, 24.0).unwrap();
        let raw = std::fs::read(&path).unwrap();
        assert_eq!(
            raw.starts_with(&[0x1f, 0x8b]),
            name.ends_with(".gz"),
            "{name}"
        );
        let c = PointCache::open(&path).unwrap();
        assert_eq!((c.points, c.frames), (37, 9), "{name}");
        let mdd = name.to_lowercase().contains(".mdd");
        for (k, t) in c.times.iter().enumerate() {
            let expect = if mdd {
                (k as f64 / 24.0) as f32 as f64
            } else {
                k as f64
            };
            assert_eq!(*t, expect, "{name} time {k}");
        }
        for (k, f) in seq.iter().enumerate() {
            let r = c.read_frame(k).unwrap();
            let f32ed: Vec<Point> = f.iter().map(|p| p.map(|x| x as f32 as f64)).collect();
            assert_eq!(r, f32ed, "{name} frame {k}");
        }
        assert_err(c.read_frame(9), &["frame 9 out of range", "9 frames"]);
    }
    // The byte layouts: PC2 little endian with its magic, MDD big endian.
    let pc2 = std::fs::read(dir.path().join("a.pc2")).unwrap();
    assert_eq!(&pc2[..12], b"POINTCACHE2\0");
    assert_eq!(pc2.len(), 32 + 9 * 37 * 12);
    let mdd = std::fs::read(dir.path().join("a.mdd")).unwrap();
    assert_eq!(i32::from_be_bytes(mdd[0..4].try_into().unwrap()), 9);
    assert_eq!(i32::from_be_bytes(mdd[4..8].try_into().unwrap()), 37);
    let x0 = f32::from_be_bytes(mdd[8 + 36..8 + 40].try_into().unwrap());
    assert_eq!(x0, seq[0][0][0] as f32);
}

/// A valid PC2 file with `n` points and `f` frames of zeros, header fields overridable.
fn pc2_bytes(n: i32, f: i32, data_frames: usize, data_points: usize) -> Vec<u8> {
    let mut b = b"POINTCACHE2\0".to_vec();
    b.extend_from_slice(&1i32.to_le_bytes());
    b.extend_from_slice(&n.to_le_bytes());
    b.extend_from_slice(&0f32.to_le_bytes());
    b.extend_from_slice(&1f32.to_le_bytes());
    b.extend_from_slice(&f.to_le_bytes());
    b.resize(32 + data_frames * data_points * 12, 0);
    b
}

#[test]
fn point_cache_bad_files_give_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let put = |name: &str, bytes: &[u8]| -> PathBuf {
        let p = dir.path().join(name);
        std::fs::write(&p, bytes).unwrap();
        p
    };
    // Truncated: one byte short of the declared samples.
    let mut b = pc2_bytes(10, 4, 4, 10);
    b.pop();
    assert_err(
        PointCache::open(&put("t.pc2", &b)),
        &["truncated", "4 frames", "10 points"],
    );
    assert_err(
        PointCache::open(&put("h.pc2", &b[..20])),
        &["truncated", "header"],
    );
    // Wrong counts: more data than the header says.
    let b = pc2_bytes(10, 3, 4, 10);
    assert_err(
        PointCache::open(&put("w.pc2", &b)),
        &["wrong counts", "3 frames"],
    );
    // Huge counts in a tiny file: an error from the size check, no allocation of ~ 2^31 × 2^31.
    let b = pc2_bytes(i32::MAX, i32::MAX, 1, 1);
    assert_err(
        PointCache::open(&put("huge.pc2", &b)),
        &["truncated", "2147483647 frames"],
    );
    let mut m = (i32::MAX).to_be_bytes().to_vec();
    m.extend_from_slice(&(1i32 << 30).to_be_bytes());
    assert_err(
        PointCache::open(&put("huge.mdd", &m)),
        &["truncated", "2147483647 frames"],
    );
    assert_err(
        PointCache::open(&put("neg.pc2", &pc2_bytes(-5, 2, 0, 0))),
        &["-5 points"],
    );
    let mut b = pc2_bytes(10, 1, 1, 10);
    b[0] = b'X';
    assert_err(PointCache::open(&put("magic.pc2", &b)), &["not a PC2 file"]);
    let mut b = pc2_bytes(10, 1, 1, 10);
    b[12] = 2;
    assert_err(PointCache::open(&put("v.pc2", &b)), &["version 2"]);
    // NaN at frame 2, point 3: the header is fine, reading that frame names it.
    let mut b = pc2_bytes(5, 4, 4, 5);
    let at = 32 + (2 * 5 + 3) * 12 + 4;
    b[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
    let c = PointCache::open(&put("nan.pc2", &b)).unwrap();
    assert!(c.read_frame(1).is_ok());
    assert_err(c.read_frame(2), &["frame 2, point 3", "non-finite"]);
    // Non-finite MDD time.
    let mut m = 1i32.to_be_bytes().to_vec();
    m.extend_from_slice(&1i32.to_be_bytes());
    m.extend_from_slice(&f32::INFINITY.to_be_bytes());
    m.extend_from_slice(&[0; 12]);
    assert_err(
        PointCache::open(&put("inf.mdd", &m)),
        &["time of frame 0", "not finite"],
    );
    // Not gzip after all: a .gz name with garbage is a gzip error, not a panic.
    assert_err(
        PointCache::open(&put("bad.pc2.gz", &[0x1f, 0x8b, 1, 2, 3])),
        &["gzip"],
    );
}

#[test]
fn mdd_with_an_uncounted_rest_frame_skips_it() {
    // Blender's pre-2.8 exporter: header F, then a rest frame, then F frames.
    let (n, f) = (3usize, 2usize);
    let mut m = (f as i32).to_be_bytes().to_vec();
    m.extend_from_slice(&(n as i32).to_be_bytes());
    for k in 0..f {
        m.extend_from_slice(&(k as f32 / 25.0).to_be_bytes());
    }
    for frame in 0..=f {
        for i in 0..n * 3 {
            m.extend_from_slice(&((100 * frame + i) as f32).to_be_bytes());
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("legacy.mdd");
    std::fs::write(&p, &m).unwrap();
    let c = PointCache::open(&p).unwrap();
    assert_eq!((c.frames, c.points), (2, 3));
    assert_eq!(c.read_frame(0).unwrap()[0], [100.0, 101.0, 102.0]);
    assert_eq!(c.read_frame(1).unwrap()[2], [206.0, 207.0, 208.0]);
    // Two extra frames is a wrong count, not a legacy file.
    m.extend_from_slice(&[0; 36]);
    std::fs::write(&p, &m).unwrap();
    assert_err(PointCache::open(&p), &["wrong counts"]);
}

#[test]
fn point_cache_writer_refuses_bad_frames_and_leaves_no_partial_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("w.mdd");
    let mut w = PointCacheWriter::create(&path, 3, 2, 30.0).unwrap();
    assert_err(w.push_frame(&[[0.0; 3]; 2]), &["frame 0 has 2 points", "3"]);
    assert_err(
        w.push_frame(&[[0.0, f64::NAN, 0.0]; 3]),
        &["frame 0, point 0"],
    );
    w.push_frame(&[[1.0; 3]; 3]).unwrap();
    assert_err(w.finish(), &["only 1 of the 2 frames"]);
    assert!(!path.exists());
    let left: Vec<_> = std::fs::read_dir(dir.path()).unwrap().collect();
    assert!(left.is_empty(), "temporary file left behind: {left:?}");
    assert_err(
        PointCacheWriter::create(&dir.path().join("x.txt"), 3, 2, 30.0),
        &[".pc2 or .mdd"],
    );
}

#[test]
fn frame_source_reads_point_caches_with_a_rest_mesh() {
    let dir = tempfile::tempdir().unwrap();
    let seq = frames(4, 3);
    let cache = dir.path().join("anim.pc2");
    write_point_cache(&cache, &seq, 30.0).unwrap();
    let rest = dir.path().join("rest.obj");
    let faces = vec![[0, 1, 2], [0, 2, 3]];
    cager::io::write_mesh(&rest, &TriMesh::new(seq[0].clone(), faces.clone())).unwrap();
    let opts = FrameOptions {
        mesh: Some(rest.clone()),
        ..Default::default()
    };
    let src = FrameSource::open_with(&cache, &opts).unwrap();
    assert_eq!(src.len(), 3);
    assert_eq!(src.frame_name(2), "anim_0002");
    let f2 = src.read_frame(2).unwrap();
    assert_eq!(f2.faces, faces);
    assert_close(&f2.vertices, &seq[2], 1e-6, "frame 2");
    assert_err(FrameSource::open(&cache), &["--mesh"]);
    let small = dir.path().join("small.obj");
    cager::io::write_mesh(&small, &TriMesh::new(seq[0][..3].to_vec(), vec![[0, 1, 2]])).unwrap();
    let opts = FrameOptions {
        mesh: Some(small),
        ..Default::default()
    };
    assert_err(
        FrameSource::open_with(&cache, &opts),
        &["3 vertices", "4 points"],
    );
}

#[test]
fn glb_writer_round_trips_through_the_reader() {
    let dir = tempfile::tempdir().unwrap();
    let seq = frames(30, 7);
    let faces: Vec<[usize; 3]> = (0..28).map(|i| [i, i + 1, i + 2]).collect();
    let rest = TriMesh::new(seq[3].clone(), faces.clone());
    let names: Vec<String> = (0..7).map(|k| format!("f{k}")).collect();
    for name in ["seq.glb", "seq.glb.gz"] {
        let path = dir.path().join(name);
        write_glb_animation(
            &path,
            &rest,
            &names,
            &cager::io::uniform_times(7, 12.0),
            &|k| Ok(seq[k].clone()),
            &|_, _| {},
        )
        .unwrap();
        let anim = GltfAnimation::read(&path, None).unwrap();
        assert_eq!(anim.faces, faces);
        assert_eq!(anim.vertex_count(), 30);
        let times = anim.sample_times(None).unwrap();
        assert_eq!(times.len(), 7, "{name}");
        for (k, &t) in times.iter().enumerate() {
            assert!((t - k as f64 / 12.0).abs() < 1e-6, "{name} time {k}: {t}");
            let m = anim.evaluate(t).unwrap();
            assert_close(&m.vertices, &seq[k], 1e-6, &format!("{name} frame {k}"));
        }
        // Half-way between keys the LINEAR weights blend the two frames.
        let mid = anim.evaluate((times[1] + times[2]) / 2.0).unwrap();
        let expect: Vec<Point> = seq[1]
            .iter()
            .zip(&seq[2])
            .map(|(a, b)| std::array::from_fn(|c| (a[c] + b[c]) / 2.0))
            .collect();
        assert_close(&mid.vertices, &expect, 1e-5, "midpoint");
        // --fps resamples: 0.5 s at 4 fps = 3 frames.
        assert_eq!(anim.sample_times(Some(4.0)).unwrap(), vec![0.0, 0.25, 0.5]);
    }
    let bad = dir.path().join("bad.glb");
    let r = write_glb_animation(
        &bad,
        &rest,
        &names,
        &cager::io::uniform_times(7, 12.0),
        &|_| Ok(vec![[0.0; 3]; 3]),
        &|_, _| {},
    );
    assert_err(r, &["frame 0 has 3 vertices", "30"]);
    assert!(!bad.exists());
}

/// A GLB from a JSON document and its binary chunk.
fn glb(doc: &serde_json::Value, bin: &[u8]) -> Vec<u8> {
    let mut j = serde_json::to_vec(doc).unwrap();
    j.resize(j.len().next_multiple_of(4), b' ');
    let mut b = bin.to_vec();
    b.resize(b.len().next_multiple_of(4), 0);
    let total = 12 + 8 + j.len() + 8 + b.len();
    let mut out = b"glTF".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    out.extend_from_slice(&(b.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&b);
    out
}

/// Appends accessor data to a binary chunk and returns (bufferView JSON, accessor JSON).
struct Bin {
    bytes: Vec<u8>,
    views: Vec<serde_json::Value>,
    accessors: Vec<serde_json::Value>,
}

impl Bin {
    fn new() -> Bin {
        Bin {
            bytes: Vec::new(),
            views: Vec::new(),
            accessors: Vec::new(),
        }
    }
    /// f32 data of `ty` (SCALAR, VEC3, ...), returns the accessor index.
    fn f32s(&mut self, v: &[f32], ty: &str, comps: usize) -> usize {
        let off = self.bytes.len();
        for x in v {
            self.bytes.extend_from_slice(&x.to_le_bytes());
        }
        self.view_and_accessor(off, v.len() * 4, 5126, v.len() / comps, ty)
    }
    fn u16s(&mut self, v: &[u16], ty: &str, comps: usize) -> usize {
        let off = self.bytes.len();
        for x in v {
            self.bytes.extend_from_slice(&x.to_le_bytes());
        }
        self.bytes.resize(self.bytes.len().next_multiple_of(4), 0);
        self.view_and_accessor(off, v.len() * 2, 5123, v.len() / comps, ty)
    }
    fn view_and_accessor(
        &mut self,
        off: usize,
        len: usize,
        ct: u32,
        count: usize,
        ty: &str,
    ) -> usize {
        self.views
            .push(json!({"buffer": 0, "byteOffset": off, "byteLength": len}));
        self.accessors.push(
            json!({"bufferView": self.views.len() - 1, "componentType": ct, "count": count, "type": ty}),
        );
        self.accessors.len() - 1
    }
    fn doc(&self, mut d: serde_json::Value) -> Vec<u8> {
        d["asset"] = json!({"version": "2.0"});
        d["buffers"] = json!([{"byteLength": self.bytes.len()}]);
        d["bufferViews"] = json!(self.views);
        d["accessors"] = json!(self.accessors);
        glb(&d, &self.bytes)
    }
}

/// Cylinder of radius 0.2 along y from 0 to 2: `rings` rings of 8 vertices.
fn cylinder(rings: usize) -> (Vec<[f32; 3]>, Vec<u16>) {
    let mut v = Vec::new();
    for r in 0..rings {
        let y = 2.0 * r as f32 / (rings - 1) as f32;
        for s in 0..8 {
            let a = s as f32 * std::f32::consts::TAU / 8.0;
            v.push([0.2 * a.cos(), y, 0.2 * a.sin()]);
        }
    }
    let mut idx = Vec::new();
    for r in 0..rings - 1 {
        for s in 0..8 {
            let (a, b) = ((r * 8 + s) as u16, (r * 8 + (s + 1) % 8) as u16);
            idx.extend_from_slice(&[a, b, a + 8, b, b + 8, a + 8]);
        }
    }
    (v, idx)
}

/// Weight of the upper bone at height y: 0 below 0.75, 1 above 1.25, linear between.
fn upper_weight(y: f64) -> f64 {
    ((y - 0.75) / 0.5).clamp(0.0, 1.0)
}

fn skinned_cylinder_glb() -> (Vec<u8>, Vec<[f32; 3]>) {
    let (v, idx) = cylinder(9);
    let mut bin = Bin::new();
    let flat: Vec<f32> = v.iter().flatten().copied().collect();
    let pos = bin.f32s(&flat, "VEC3", 3);
    let ind = bin.u16s(&idx, "SCALAR", 1);
    let joints: Vec<u16> = v.iter().flat_map(|_| [0u16, 1, 0, 0]).collect();
    let jnt = bin.u16s(&joints, "VEC4", 4);
    let weights: Vec<f32> = v
        .iter()
        .flat_map(|p| {
            let w = upper_weight(p[1] as f64) as f32;
            [1.0 - w, w, 0.0, 0.0]
        })
        .collect();
    let wts = bin.f32s(&weights, "VEC4", 4);
    // Bind pose: joint 0 at the origin, joint 1 at y = 1.
    #[rustfmt::skip]
    let ibm: Vec<f32> = vec![
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
        1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -1.0, 0.0, 1.0,
    ];
    let ibm = bin.f32s(&ibm, "MAT4", 16);
    // Joint 1 turns 0 → 90° about z over t in [0, 1]; joint 0 moves x by 0 → 2 (linear).
    let times = bin.f32s(&[0.0, 1.0], "SCALAR", 1);
    let h = std::f32::consts::FRAC_1_SQRT_2;
    let rot = bin.f32s(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, h, h], "VEC4", 4);
    let tr = bin.f32s(&[0.0, 0.0, 0.0, 2.0, 0.0, 0.0], "VEC3", 3);
    let doc = json!({
        "scene": 0,
        "scenes": [{"nodes": [0, 2]}],
        "nodes": [
            {"name": "bone0", "children": [1]},
            {"name": "bone1", "translation": [0.0, 1.0, 0.0]},
            // The skinned mesh node's own transform is ignored by glTF skinning.
            {"mesh": 0, "skin": 0, "translation": [5.0, 5.0, 5.0]},
        ],
        "skins": [{"joints": [0, 1], "inverseBindMatrices": ibm}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": pos, "JOINTS_0": jnt, "WEIGHTS_0": wts}, "indices": ind}]}],
        "animations": [{
            "samplers": [
                {"input": times, "output": rot, "interpolation": "LINEAR"},
                {"input": times, "output": tr, "interpolation": "LINEAR"},
            ],
            "channels": [
                {"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                {"sampler": 1, "target": {"node": 0, "path": "translation"}},
            ],
        }],
    });
    (bin.doc(doc), v)
}

#[test]
fn skinned_two_bone_cylinder_matches_the_analytic_pose() {
    let (bytes, rest) = skinned_cylinder_glb();
    let anim = GltfAnimation::parse(&bytes, Path::new("cyl.glb"), None).unwrap();
    assert_eq!(anim.vertex_count(), rest.len());
    assert_eq!(anim.sample_times(None).unwrap(), vec![0.0, 1.0]);
    assert_eq!(anim.sample_times(Some(10.0)).unwrap().len(), 11);
    for t in [0.0, 0.25, 0.5, 1.0] {
        let m = anim.evaluate(t).unwrap();
        // Analytic: bone 0 = translation (2t, 0, 0); bone 1 = bone 0 · T(0,1,0) · Rz(θ), θ = t·90°
        // (slerp of a single-axis rotation is linear in the angle); linear blend skinning.
        let theta = t * std::f64::consts::FRAC_PI_2;
        let (c, s) = (theta.cos(), theta.sin());
        let expect: Vec<Point> = rest
            .iter()
            .map(|p| {
                let p = p.map(f64::from);
                let w = upper_weight(p[1]);
                let lower = [p[0] + 2.0 * t, p[1], p[2]];
                let (x, y) = (p[0], p[1] - 1.0);
                let upper = [c * x - s * y + 2.0 * t, s * x + c * y + 1.0, p[2]];
                std::array::from_fn(|k| (1.0 - w) * lower[k] + w * upper[k])
            })
            .collect();
        assert_close(&m.vertices, &expect, 1e-6, &format!("t = {t}"));
    }
    // The top ring at t = 1 points along -x from the elbow: x = 2 - 1 = 1 (plus the radius).
    let top = anim.evaluate(1.0).unwrap().vertices[8 * 8];
    assert!(
        (top[0] - 1.0).abs() < 1e-6 && (top[1] - 1.2).abs() < 1e-6,
        "{top:?}"
    );
}

/// One quad with two morph targets under a translated, scaled parent; weights animated.
fn morph_glb(interpolation: &str) -> Vec<u8> {
    let mut bin = Bin::new();
    let pos = bin.f32s(&[0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.], "VEC3", 3);
    let ind = bin.u16s(&[0, 1, 2, 0, 2, 3], "SCALAR", 1);
    let t0 = bin.f32s(&[0., 0., 1., 0., 0., 1., 0., 0., 1., 0., 0., 1.], "VEC3", 3);
    let t1 = bin.f32s(&[1., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.], "VEC3", 3);
    let times = bin.f32s(&[0.0, 2.0], "SCALAR", 1);
    let w = if interpolation == "CUBICSPLINE" {
        // (in-tangent, value, out-tangent) per key, 2 weights each; zero tangents.
        vec![0., 0., 0., 0., 0., 0., 0., 0., 1., 1., 0., 0.]
    } else {
        vec![0., 0., 1., 1.]
    };
    let weights = bin.f32s(&w, "SCALAR", 1);
    bin.doc(json!({
        "nodes": [
            {"children": [1], "translation": [10.0, 0.0, 0.0]},
            {"mesh": 0, "scale": [2.0, 2.0, 2.0]},
        ],
        "meshes": [{"primitives": [{"attributes": {"POSITION": pos}, "indices": ind,
            "targets": [{"POSITION": t0}, {"POSITION": t1}]}], "weights": [0.0, 0.0]}],
        "animations": [{"samplers": [{"input": times, "output": weights, "interpolation": interpolation}],
            "channels": [{"sampler": 0, "target": {"node": 1, "path": "weights"}}]}],
    }))
}

#[test]
fn morph_targets_and_hierarchy_evaluate_per_interpolation() {
    // World = T(10,0,0) · S(2); vertex 0 = (w1, 0, w0) before the transform.
    let world0 = |w0: f64, w1: f64| [10.0 + 2.0 * w1, 0.0, 2.0 * w0];
    for (interp, half) in [("LINEAR", 0.5), ("STEP", 0.0), ("CUBICSPLINE", 0.5)] {
        let anim = GltfAnimation::parse(&morph_glb(interp), Path::new("m.glb"), None).unwrap();
        assert_eq!(anim.faces, vec![[0, 1, 2], [0, 2, 3]]);
        for (t, w) in [(0.0, 0.0), (1.0, half), (2.0, 1.0), (5.0, 1.0)] {
            let v = anim.evaluate(t).unwrap().vertices;
            assert_close(&v[..1], &[world0(w, w)], 1e-9, &format!("{interp} t = {t}"));
            assert_close(
                &v[2..3],
                &[[12.0, 2.0, 2.0 * w]],
                1e-9,
                &format!("{interp} v2 t = {t}"),
            );
        }
    }
    // Cubic spline with zero tangents is smoothstep: at s = 1/4, 3s² - 2s³ = 0.15625.
    let anim = GltfAnimation::parse(&morph_glb("CUBICSPLINE"), Path::new("m.glb"), None).unwrap();
    let v = anim.evaluate(0.5).unwrap().vertices;
    assert_close(&v[..1], &[world0(0.15625, 0.15625)], 1e-9, "cubic s = 1/4");
}

#[test]
fn frame_source_reads_glb_at_keyframes_or_fps() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cyl.glb");
    std::fs::write(&path, skinned_cylinder_glb().0).unwrap();
    let src = FrameSource::open(&path).unwrap();
    assert_eq!(src.len(), 2);
    assert_eq!(src.frame_name(1), "cyl_0001");
    let opts = FrameOptions {
        fps: Some(4.0),
        ..Default::default()
    };
    let src = FrameSource::open_with(&path, &opts).unwrap();
    assert_eq!(src.len(), 5);
    let direct = GltfAnimation::read(&path, None)
        .unwrap()
        .evaluate(0.5)
        .unwrap();
    assert_eq!(src.read_frame(2).unwrap(), direct);
    let opts = FrameOptions {
        animation: Some(3),
        ..Default::default()
    };
    assert_err(
        FrameSource::open_with(&path, &opts),
        &["animation 3", "has 1"],
    );
}

/// The skinned GLB with its JSON edited by `edit`.
fn edited(edit: impl Fn(&mut serde_json::Value)) -> Vec<u8> {
    let bytes = skinned_cylinder_glb().0;
    let jlen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let mut doc: serde_json::Value = serde_json::from_slice(&bytes[20..20 + jlen]).unwrap();
    let bin_start = 20 + jlen + 8;
    edit(&mut doc);
    glb(&doc, &bytes[bin_start..])
}

#[test]
fn malformed_gltf_gives_clear_errors() {
    let p = Path::new("bad.glb");
    let parse = |b: &[u8]| GltfAnimation::parse(b, p, None);
    let good = skinned_cylinder_glb().0;
    assert!(parse(&good).is_ok());
    // Truncated file: the GLB header's length is checked.
    assert_err(parse(&good[..good.len() - 10]), &["truncated"]);
    assert_err(parse(&good[..7]), &["truncated GLB"]);
    // A header length too small to hold a chunk (would underflow a naive reader).
    let mut b = good.clone();
    b[8..12].copy_from_slice(&3u32.to_le_bytes());
    assert_err(parse(&b), &["length of 3 bytes"]);
    // A chunk longer than the file.
    let mut b = good.clone();
    b[12..16].copy_from_slice(&u32::MAX.to_le_bytes());
    assert_err(parse(&b), &["JSON", "declares 4294967295 bytes"]);
    // An accessor with a huge count: bounded by its buffer view, no allocation.
    let b = edited(|d| d["accessors"][0]["count"] = json!(1u64 << 31));
    assert_err(
        parse(&b),
        &["accessor 0", "run past the end of buffer view"],
    );
    // A buffer view outside its buffer.
    let b = edited(|d| d["bufferViews"][0]["byteOffset"] = json!(1 << 20));
    assert_err(parse(&b), &["buffer view 0", "outside buffer 0"]);
    // The buffer declares more bytes than the BIN chunk has.
    let b = edited(|d| d["buffers"][0]["byteLength"] = json!(1 << 30));
    assert_err(parse(&b), &["buffer 0 declares 1073741824 bytes"]);
    // Index out of range: fewer positions than the indices refer to.
    let b = edited(|d| d["accessors"][0]["count"] = json!(16));
    assert_err(parse(&b), &["indices", "but the primitive has 16 vertices"]);
    // Joint index beyond the skin.
    let b = edited(|d| d["skins"][0]["joints"] = json!([0]));
    assert_err(parse(&b), &["JOINTS_0", "refers to joint 1", "1 joints"]);
    // Keyframe count mismatch between input and output.
    let b = edited(|d| d["animations"][0]["samplers"][0]["interpolation"] = json!("CUBICSPLINE"));
    assert_err(
        parse(&b),
        &["animation 0 channel 0", "output values for 2 keyframes"],
    );
    // A reference to a missing accessor: the gltf crate's validation, named.
    let b = edited(|d| d["meshes"][0]["primitives"][0]["indices"] = json!(99));
    assert_err(parse(&b), &["invalid glTF"]);
    // A cycle in the node graph.
    let b = edited(|d| d["nodes"][1]["children"] = json!([0]));
    assert_err(parse(&b), &["reached twice"]);
    // Not JSON at all.
    assert_err(parse(b"{ not json"), &["invalid glTF"]);
}

#[test]
fn non_finite_gltf_positions_are_named() {
    let (v, idx) = cylinder(2);
    let mut bin = Bin::new();
    let mut flat: Vec<f32> = v.iter().flatten().copied().collect();
    flat[7] = f32::NAN;
    let pos = bin.f32s(&flat, "VEC3", 3);
    let ind = bin.u16s(&idx, "SCALAR", 1);
    let b = bin.doc(json!({"nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": pos}, "indices": ind}]}]}));
    assert_err(
        GltfAnimation::parse(&b, Path::new("nan.glb"), None),
        &[
            "nan.glb",
            "POSITION",
            "accessor 0",
            "element 2 is not finite",
        ],
    );
}

#[test]
fn gltf_json_reads_data_uri_and_external_buffers() {
    use base64::Engine;
    let bytes = morph_glb("LINEAR");
    let jlen = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    let doc: serde_json::Value = serde_json::from_slice(&bytes[20..20 + jlen]).unwrap();
    let bin = &bytes[20 + jlen + 8..];
    let want = GltfAnimation::parse(&bytes, Path::new("m.glb"), None)
        .unwrap()
        .evaluate(1.0)
        .unwrap();
    let dir = tempfile::tempdir().unwrap();
    // Buffer in a data: URI.
    let mut d = doc.clone();
    let b64 = base64::engine::general_purpose::STANDARD.encode(bin);
    d["buffers"][0]["uri"] = json!(format!("data:application/octet-stream;base64,{b64}"));
    let p = dir.path().join("inline.gltf");
    std::fs::write(&p, serde_json::to_vec(&d).unwrap()).unwrap();
    assert_eq!(
        GltfAnimation::read(&p, None)
            .unwrap()
            .evaluate(1.0)
            .unwrap(),
        want
    );
    // Buffer in a file beside the .gltf.
    let mut d = doc.clone();
    d["buffers"][0]["uri"] = json!("m.bin");
    let p = dir.path().join("external.gltf");
    std::fs::write(&p, serde_json::to_vec(&d).unwrap()).unwrap();
    std::fs::write(dir.path().join("m.bin"), bin).unwrap();
    assert_eq!(
        GltfAnimation::read(&p, None)
            .unwrap()
            .evaluate(1.0)
            .unwrap(),
        want
    );
    // The external file is shorter than the buffer says.
    std::fs::write(dir.path().join("m.bin"), &bin[..bin.len() / 2]).unwrap();
    assert_err(
        GltfAnimation::read(&p, None),
        &["buffer 0", "m.bin", "the buffer declares", "truncated"],
    );
    // A GLB buffer without the BIN chunk.
    assert_err(
        GltfAnimation::parse(&glb_json_only(&doc), Path::new("x.glb"), None),
        &["binary chunk that is missing"],
    );
}

/// A GLB with only its JSON chunk.
fn glb_json_only(doc: &serde_json::Value) -> Vec<u8> {
    let mut j = serde_json::to_vec(doc).unwrap();
    j.resize(j.len().next_multiple_of(4), b' ');
    let mut out = b"glTF".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&((20 + j.len()) as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    out
}
