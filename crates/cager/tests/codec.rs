//! The `.cgz` codec: exact wavelet, error bounds held on every decoded frame, corrupt and
//! truncated files refused with clear errors, argument checks, determinism, output writers, and
//! the bound on real captured data.

mod common;

use cager::codec::{
    compress, compress_to_file, parse_percent, pca_frames, wavelet, write_obj_frames, write_pc2,
    CodecInput, CompressOptions, CompressReport, Decoder, ErrorKind, ResidualFrame, CGZ_MAGIC,
};
use cager::coords::mean_value_coordinates;
use cager::fit::apply_cage;
use cager::metrics::frame_error;
use cager::{Error, Point, TriMesh};
use std::path::Path;

fn no_progress(_: &str, _: usize, _: usize) {}

/// Deterministic pseudo-random numbers in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Unit sphere: an octahedron subdivided `levels` times (closed, 4^levels · 8 triangles), each
/// new midpoint pushed onto the sphere.
fn sphere(levels: usize) -> TriMesh {
    let mut m = common::octahedron();
    for _ in 0..levels {
        let old = m.vertices.len();
        m = common::subdivide(&m).0;
        for p in &mut m.vertices[old..] {
            let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            *p = [p[0] / l, p[1] / l, p[2] / l];
        }
    }
    m
}

/// A synthetic capture: a sphere inside a box cage; the cage bends and moves, and the surface
/// carries a travelling ripple the cage cannot express (so a residual layer is needed).
struct Fixture {
    mesh: TriMesh,
    cage: TriMesh,
    cages: Vec<Vec<Point>>,
    frames: Vec<Vec<Point>>,
    names: Vec<String>,
}

fn fixture(frames: usize) -> Fixture {
    let mesh = sphere(3);
    let s = 1.6;
    let cage_v: Vec<Point> = (0..8)
        .map(|i| {
            [
                if i & 1 == 0 { -s } else { s },
                if i & 2 == 0 { -s } else { s },
                if i & 4 == 0 { -s } else { s },
            ]
        })
        .collect();
    // Outward-facing box triangles.
    let cage_f = vec![
        [0, 2, 1],
        [1, 2, 3],
        [4, 5, 6],
        [5, 7, 6],
        [0, 1, 4],
        [1, 5, 4],
        [2, 6, 3],
        [3, 6, 7],
        [0, 4, 2],
        [2, 4, 6],
        [1, 3, 5],
        [3, 7, 5],
    ];
    let cage = TriMesh::new(cage_v, cage_f);
    let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap();
    let mut cages = Vec::new();
    let mut out = Vec::new();
    for k in 0..frames {
        let t = k as f64 / frames as f64;
        let a = 0.8 * (std::f64::consts::TAU * t).sin();
        let c: Vec<Point> = cage
            .vertices
            .iter()
            .map(|p| {
                let bend = 0.3 * a * p[2] / s;
                let (sn, cs) = (a * 0.5 * p[2] / s).sin_cos();
                [
                    cs * p[0] - sn * p[1] + bend + 0.2 * t,
                    sn * p[0] + cs * p[1],
                    p[2] * (1.0 + 0.1 * a),
                ]
            })
            .collect();
        let base = apply_cage(phi.as_ref(), &c);
        let x: Vec<Point> = base
            .iter()
            .zip(&mesh.vertices)
            .map(|(b, r)| {
                let w = 0.01 * (6.0 * r[0] + 4.0 * r[1] + std::f64::consts::TAU * t).sin();
                [b[0] + w * r[0], b[1] + w * r[1], b[2] + w * r[2]]
            })
            .collect();
        cages.push(c);
        out.push(x);
    }
    Fixture {
        mesh,
        cage,
        cages,
        frames: out,
        names: (0..frames).map(|k| format!("frame_{k:03}")).collect(),
    }
}

impl Fixture {
    fn input(&self) -> CodecInput<'_> {
        CodecInput {
            rest_mesh: &self.mesh,
            rest_cage: &self.cage,
            cages: &self.cages,
            frames: &self.frames,
            frame_names: &self.names,
        }
    }
    fn diag(&self) -> f64 {
        cager::mesh::bounding_box_diagonal(&self.mesh.vertices)
    }
}

fn bounded(bound: f64, kind: ErrorKind) -> CompressOptions {
    CompressOptions {
        max_error: Some(bound),
        error_kind: kind,
        ..CompressOptions::default()
    }
}

/// Decodes `bytes` and returns each frame's error against `reference`.
fn decoded_errors(
    bytes: &[u8],
    reference: &[Vec<Point>],
    diag: f64,
) -> Vec<cager::metrics::FrameError> {
    let dec = Decoder::from_bytes(bytes, Path::new("test.cgz")).unwrap();
    assert_eq!(dec.frame_count(), reference.len());
    dec.frames()
        .map(|f| {
            let (k, x) = f.unwrap();
            frame_error(&reference[k], &x, diag)
        })
        .collect()
}

#[test]
fn wavelet_is_exactly_invertible_and_kills_linear_motion() {
    let mut rng = Lcg(7);
    for len in 1..70 {
        for levels in [wavelet::levels_for(len), 10] {
            let x: Vec<i64> = (0..len)
                .map(|_| (rng.next() * 2e6) as i64 - 1_000_000)
                .collect();
            let mut y = x.clone();
            wavelet::forward(&mut y, levels);
            wavelet::inverse(&mut y, levels);
            assert_eq!(x, y, "length {len}, {levels} levels");
        }
    }
    // A ramp is predicted exactly: every level-1 detail coefficient is 0.
    let mut ramp: Vec<i64> = (0..33).map(|t| 2 * t + 7).collect();
    wavelet::forward(&mut ramp, 1);
    assert!(ramp[17..].iter().all(|&d| d == 0), "{:?}", &ramp[17..]);
}

#[test]
fn rms_bound_holds_on_every_decoded_frame_and_needs_a_residual() {
    let fx = fixture(40);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.cgz");
    let bound = 0.1;
    let report = compress_to_file(
        &fx.input(),
        &bounded(bound, ErrorKind::Rms),
        &path,
        &no_progress,
    )
    .unwrap();
    assert!(
        report.cage_only.worst_frame_rms > bound,
        "the fixture must need a residual: cage alone {}",
        report.cage_only.worst_frame_rms
    );
    assert!(report.residual_rank >= 1);
    let bytes = std::fs::read(&path).unwrap();
    let errs = decoded_errors(&bytes, &fx.frames, fx.diag());
    for (k, e) in errs.iter().enumerate() {
        assert!(e.rms <= bound, "frame {k}: RMS {} > {bound}", e.rms);
    }
    let worst = errs.iter().map(|e| e.rms).fold(0.0, f64::max);
    assert!((worst - report.worst_frame_error).abs() < 1e-9);
    // One component fewer would break the bound (the rank is the smallest that works).
    let fewer = CompressOptions {
        max_rank: Some(report.residual_rank - 1),
        ..bounded(bound, ErrorKind::Rms)
    };
    assert!(compress(&fx.input(), &fewer, &no_progress).is_err());
}

#[test]
fn max_bound_holds_on_every_decoded_frame() {
    let fx = fixture(24);
    for frame in [ResidualFrame::Local, ResidualFrame::World] {
        let options = CompressOptions {
            residual_frame: frame,
            ..bounded(0.2, ErrorKind::Max)
        };
        let (bytes, report) = compress(&fx.input(), &options, &no_progress).unwrap();
        assert!(report.cage_only.max > 0.2);
        for (k, e) in decoded_errors(&bytes, &fx.frames, fx.diag())
            .iter()
            .enumerate()
        {
            assert!(e.max <= 0.2, "{frame:?} frame {k}: max {} > 0.2", e.max);
        }
    }
}

#[test]
fn cage_only_error_is_the_fit_plus_quantisation_and_falls_with_bits() {
    let fx = fixture(20);
    // Reference = the cages' own reconstruction: only quantisation remains.
    let phi = mean_value_coordinates(&fx.cage.vertices, &fx.cage.faces, &fx.mesh.vertices).unwrap();
    let exact: Vec<Vec<Point>> = fx
        .cages
        .iter()
        .map(|c| apply_cage(phi.as_ref(), c))
        .collect();
    let input = CodecInput {
        frames: &exact,
        ..fx.input()
    };
    let run = |bits: u32| -> CompressReport {
        let o = CompressOptions {
            bits,
            ..CompressOptions::default()
        };
        compress(&input, &o, &no_progress).unwrap().1
    };
    let (r8, r16) = (run(8), run(16));
    assert_eq!(r8.residual_rank, 0);
    // A cage coordinate moves at most step/2; the mesh (a convex combination) no more than that.
    let extent = 2.0 * 1.6 * 1.3;
    for (r, bits) in [(&r8, 8), (&r16, 16)] {
        let step = extent / ((1u64 << bits) - 1) as f64;
        let bound = 100.0 * (3f64.sqrt() * step / 2.0) / fx.diag();
        assert!(
            r.error.max <= bound * 1.01,
            "{bits} bits: {} > {bound}",
            r.error.max
        );
    }
    assert!(r16.error.rms < r8.error.rms / 50.0);
    assert!(r16.bytes.traj > r8.bytes.traj);
}

#[test]
fn compression_is_deterministic() {
    let fx = fixture(30);
    let o = bounded(0.1, ErrorKind::Rms);
    let (a, ra) = compress(&fx.input(), &o, &no_progress).unwrap();
    let (b, _) = compress(&fx.input(), &o, &no_progress).unwrap();
    assert!(ra.residual_rank > 0);
    assert_eq!(a, b);
    let da = Decoder::from_bytes(&a, Path::new("a")).unwrap();
    let db = Decoder::from_bytes(&b, Path::new("b")).unwrap();
    assert_eq!(da.frame(29).unwrap(), db.frame(29).unwrap());
}

fn sections(bytes: &[u8]) -> Vec<(String, usize, usize)> {
    // (tag, offset of the section, stored length)
    let count = u32::from_le_bytes(bytes[16..20].try_into().unwrap());
    let mut at = 20;
    let mut out = Vec::new();
    for _ in 0..count {
        let tag = String::from_utf8_lossy(&bytes[at..at + 4]).into_owned();
        let len = u64::from_le_bytes(bytes[at + 8..at + 16].try_into().unwrap()) as usize;
        out.push((tag, at, len));
        at += 28 + len;
    }
    assert_eq!(at, bytes.len());
    out
}

fn open_err(bytes: &[u8]) -> String {
    match Decoder::from_bytes(bytes, Path::new("bad.cgz")) {
        Ok(_) => panic!("a damaged file was accepted"),
        Err(e) => {
            let s = e.to_string();
            assert!(
                s.starts_with("bad.cgz: "),
                "error does not name the file: {s}"
            );
            s
        }
    }
}

#[test]
fn corrupt_and_truncated_files_give_clear_errors() {
    let fx = fixture(12);
    let (bytes, _) = compress(&fx.input(), &bounded(0.1, ErrorKind::Rms), &no_progress).unwrap();
    assert_eq!(&bytes[..8], &CGZ_MAGIC);
    let secs = sections(&bytes);
    let tags: Vec<&str> = secs.iter().map(|s| s.0.as_str()).collect();
    assert_eq!(tags, ["MESH", "CAGE", "TRAJ", "RESI", "META"]);
    // A flipped bit in any payload is a checksum error naming the section.
    for (tag, at, len) in &secs {
        let mut bad = bytes.clone();
        bad[at + 28 + len / 2] ^= 0x10;
        let e = open_err(&bad);
        assert!(e.contains("checksum") && e.contains(tag.as_str()), "{e}");
    }
    // Every truncation is refused (never a panic), with "truncated" where a length runs past the end.
    for cut in (0..bytes.len()).step_by(7).chain([bytes.len() - 1]) {
        let e = open_err(&bytes[..cut]);
        if cut >= 20 {
            assert!(e.contains("truncated"), "cut at {cut}: {e}");
        }
    }
    let mut magic = bytes.clone();
    magic[0] = b'X';
    assert!(open_err(&magic).contains("not a .cgz file"));
    let mut version = bytes.clone();
    version[8] = 3;
    assert!(open_err(&version).contains("unsupported .cgz version 3"));
    let mut trailing = bytes.clone();
    trailing.push(0);
    assert!(open_err(&trailing).contains("unexpected bytes"));
    let mut enc = bytes.clone();
    enc[20 + 4] = 9;
    assert!(open_err(&enc).contains("unknown encoding"));
}

/// A one-section file with a hand-made, correctly checksummed stored payload.
fn handmade(tag: &[u8; 4], payload: &[u8]) -> Vec<u8> {
    let mut out = CGZ_MAGIC.to_vec();
    out.extend_from_slice(&1u32.to_le_bytes());
    out.extend_from_slice(&0u32.to_le_bytes());
    out.extend_from_slice(&1u32.to_le_bytes());
    out.extend_from_slice(tag);
    out.extend_from_slice(&[0, 0, 0, 0]);
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(payload).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

#[test]
fn huge_counts_in_valid_sections_are_refused_before_allocating() {
    // MESH claiming 2^60 vertices, checksum correct: refused by the count check.
    let mut p = Vec::new();
    p.extend_from_slice(&(1u64 << 60).to_le_bytes());
    p.extend_from_slice(&0u64.to_le_bytes());
    p.extend_from_slice(&16u32.to_le_bytes());
    for v in [0.0f64, 0.0, 0.0, 1.0] {
        p.extend_from_slice(&v.to_le_bytes());
    }
    p.extend_from_slice(&[0u8; 64]);
    let e = open_err(&handmade(b"MESH", &p));
    assert!(e.contains("MESH") && e.contains("cannot fit in"), "{e}");
    // A section declaring an absurd decompressed size.
    let mut f = handmade(b"MESH", &p);
    f[20 + 4] = 1; // zstd
    f[20 + 16..20 + 24].copy_from_slice(&(1u64 << 50).to_le_bytes());
    assert!(open_err(&f).contains("beyond the format's limit"));
    // Missing sections are named.
    let mesh = {
        let fx = fixture(3);
        let (bytes, _) = compress(&fx.input(), &CompressOptions::default(), &no_progress).unwrap();
        let s = &sections(&bytes)[0];
        let mut one = bytes[..20].to_vec();
        one[16..20].copy_from_slice(&1u32.to_le_bytes());
        one.extend_from_slice(&bytes[s.1..s.1 + 28 + s.2]);
        one
    };
    assert!(open_err(&mesh).contains("section CAGE is missing"));
}

#[test]
fn bad_arguments_are_refused_with_the_option_named() {
    let fx = fixture(4);
    let err = |o: CompressOptions| match compress(&fx.input(), &o, &no_progress) {
        Err(Error::Invalid(m)) => m,
        other => panic!("expected Invalid, got {:?}", other.map(|r| r.1.frames)),
    };
    for bound in [0.0, -0.2, f64::NAN, f64::INFINITY] {
        assert!(err(bounded(bound, ErrorKind::Rms)).contains("positive, finite"));
    }
    for bits in [0, 3, 25] {
        let m = err(CompressOptions {
            bits,
            ..CompressOptions::default()
        });
        assert!(m.contains("bits") && m.contains("4 to 24"), "{m}");
    }
    let m = err(CompressOptions {
        residual_bits: 2,
        ..CompressOptions::default()
    });
    assert!(m.contains("residual bits"), "{m}");
    assert_eq!(parse_percent("0.2%").unwrap(), 0.2);
    assert_eq!(parse_percent(" 1.5 ").unwrap(), 1.5);
    for bad in ["abc", "0%", "-0.1%", "nan", ""] {
        assert!(parse_percent(bad).is_err(), "{bad:?} accepted");
    }
    // An unreachable bound is an error naming the worst frame's error, not a file.
    let m = err(CompressOptions {
        max_rank: Some(0),
        ..bounded(0.01, ErrorKind::Rms)
    });
    assert!(m.contains("cannot reach the bound"), "{m}");
    // Inconsistent input.
    let short = &fx.frames[..3];
    let input = CodecInput {
        frames: short,
        ..fx.input()
    };
    assert!(compress(&input, &CompressOptions::default(), &no_progress).is_err());
    // Missing file.
    let e = Decoder::open(Path::new("/nonexistent/crane.cgz")).unwrap_err();
    assert!(matches!(e, Error::Io { .. }));
    assert!(e.to_string().contains("/nonexistent/crane.cgz"));
}

#[test]
fn obj_and_pc2_writers_hold_the_decoded_frames() {
    let fx = fixture(18);
    let (bytes, _) = compress(&fx.input(), &bounded(0.1, ErrorKind::Rms), &no_progress).unwrap();
    let dec = Decoder::from_bytes(&bytes, Path::new("x.cgz")).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let pc2 = dir.path().join("x.pc2");
    write_pc2(&dec, &pc2, &|_, _| {}).unwrap();
    let b = std::fs::read(&pc2).unwrap();
    let n = fx.mesh.vertices.len();
    assert_eq!(&b[..12], b"POINTCACHE2\0");
    let i32_at = |o: usize| i32::from_le_bytes(b[o..o + 4].try_into().unwrap());
    let f32_at = |o: usize| f32::from_le_bytes(b[o..o + 4].try_into().unwrap());
    assert_eq!((i32_at(12), i32_at(16), i32_at(28)), (1, n as i32, 18));
    assert_eq!((f32_at(20), f32_at(24)), (0.0, 1.0));
    assert_eq!(b.len(), 32 + 12 * n * 18);
    let f17 = dec.frame(17).unwrap();
    let at = 32 + 12 * (17 * n + 5);
    assert_eq!(f32_at(at + 4), f17[5][1] as f32);

    let objs = dir.path().join("frames");
    assert_eq!(write_obj_frames(&dec, &objs, &|_, _| {}).unwrap(), 18);
    let m = cager::io::read_mesh(&objs.join("frame_017.obj")).unwrap();
    assert_eq!(m.faces, fx.mesh.faces);
    // OBJ frames hold the decoded positions at f32 round-trip precision: read as f32, the text
    // gives back the nearest f32 to each decoded value exactly.
    for (p, q) in m.vertices.iter().zip(&f17) {
        assert!((0..3).all(|a| p[a] as f32 == q[a] as f32), "{p:?} {q:?}");
    }
}

#[test]
fn pca_baseline_error_falls_with_k() {
    let fx = fixture(20);
    let e = |k: usize| {
        let b = pca_frames(&fx.frames, &fx.mesh.faces, k, 12, 20, 19).unwrap();
        let worst = b
            .decoded
            .iter()
            .zip(&fx.frames)
            .map(|(d, x)| frame_error(x, d, fx.diag()).rms)
            .fold(0.0, f64::max);
        (worst, b.bytes)
    };
    let ((e1, b1), (e8, b8)) = (e(1), e(8));
    assert!(e8 < e1 / 4.0 && b8 > b1, "{e1} {b1} / {e8} {b8}");
}

// ---------------------------------------------------------------------------------------------
// Real data.

/// Rest mesh, rest cage, F cages, F frames, F names.
type Real = (
    TriMesh,
    TriMesh,
    Vec<Vec<Point>>,
    Vec<Vec<Point>>,
    Vec<String>,
);

/// Fits `seq` with `cage` (the shared Nested Cages cage) and reads its frames; `None` (skipped)
/// without the shared crane sequence.
fn fit_real(seq: &str, cage: &str) -> Option<Real> {
    common::data("sequences/crane")?;
    let source =
        cager::io::FrameSource::open(&common::required_data(&format!("sequences/{seq}"))).unwrap();
    let cage = common::mesh(&format!("cages/{cage}"));
    let mut cages = Vec::new();
    let (fitted, _) = cager::pipeline::fit_sequence(
        &source,
        cage,
        "cage",
        &cager::pipeline::SequenceOptions::default(),
        &|_, _| {},
        &mut |_, c| {
            cages.push(c.to_vec());
            Ok(())
        },
    )
    .unwrap();
    let frames: Vec<Vec<Point>> = (0..source.len())
        .map(|k| source.read_frame(k).unwrap().vertices)
        .collect();
    let names = (0..source.len()).map(|k| source.frame_name(k)).collect();
    Some((fitted.rest_mesh, fitted.rest_cage, cages, frames, names))
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn crane_bounds_hold_on_every_frame() {
    let Some((mesh, cage, cages, frames, names)) = fit_real("crane", "crane_f0_nestedcage_500.obj")
    else {
        return;
    };
    let input = CodecInput {
        rest_mesh: &mesh,
        rest_cage: &cage,
        cages: &cages,
        frames: &frames,
        frame_names: &names,
    };
    let diag = cager::mesh::bounding_box_diagonal(&mesh.vertices);
    for (bound, kind) in [(0.2, ErrorKind::Rms), (1.0, ErrorKind::Max)] {
        let (bytes, r) = compress(&input, &bounded(bound, kind), &no_progress).unwrap();
        eprintln!(
            "crane {kind} ≤ {bound} %: cage alone worst RMS {:.4} % / max {:.4} %, residual rank {}, {:.3} bpvf, worst {kind} {:.4} %",
            r.cage_only.worst_frame_rms, r.cage_only.max, r.residual_rank, r.bits_per_vertex_per_frame, r.worst_frame_error
        );
        let errs = decoded_errors(&bytes, &frames, diag);
        assert_eq!(errs.len(), 175);
        for (k, e) in errs.iter().enumerate() {
            let v = if kind == ErrorKind::Rms { e.rms } else { e.max };
            assert!(v <= bound, "crane frame {k}: {kind} {v} > {bound}");
        }
    }
}

/// The rate-distortion table of `benchmarks/codec.md` (prints Markdown). Run with
/// `cargo test --release -p cager --test codec rate_distortion -- --ignored --nocapture`.
#[test]
#[ignore]
fn rate_distortion() {
    use cager::metrics::ErrorAccumulator;
    use std::time::Instant;
    for (seq, cage) in [
        ("crane", "crane_f0_nestedcage_500.obj"),
        ("samba", "samba_f0_nestedcage_1000.obj"),
    ] {
        let t = Instant::now();
        let Some((mesh, cage_mesh, cages, frames, names)) = fit_real(seq, cage) else {
            return;
        };
        let (n, m, f) = (mesh.vertices.len(), cage_mesh.vertices.len(), frames.len());
        let diag = cager::mesh::bounding_box_diagonal(&mesh.vertices);
        println!(
            "\n### {seq}: n = {n}, m = {m} ({cage}), F = {f} (fit + read {:.1} s)\n",
            t.elapsed().as_secs_f64()
        );
        println!("| method | setting | rank | bpvf | RMS % | worst-frame RMS % | max % | KG |");
        println!("|---|---|---:|---:|---:|---:|---:|---:|");
        println!("| raw float32 | | | 96.000 | 0 | 0 | 0 | 0 |");
        let input = CodecInput {
            rest_mesh: &mesh,
            rest_cage: &cage_mesh,
            cages: &cages,
            frames: &frames,
            frame_names: &names,
        };
        let row = |method: &str, setting: String, r: &CompressReport| {
            println!(
                "| {method} | {setting} | {} | {:.3} | {:.4} | {:.4} | {:.4} | {:.4} |",
                r.residual_rank,
                r.bits_per_vertex_per_frame,
                r.error.rms,
                r.error.worst_frame_rms,
                r.error.max,
                r.error.kg
            );
        };
        let mut last = None;
        for bits in [8, 10, 12, 14, 16] {
            let o = CompressOptions {
                bits,
                ..CompressOptions::default()
            };
            let (bytes, r) = compress(&input, &o, &no_progress).unwrap();
            row("cage alone", format!("{bits} bits"), &r);
            if bits == 14 {
                last = Some((bytes, r));
            }
        }
        for frame in [ResidualFrame::Local, ResidualFrame::World] {
            for bound in [0.2, 0.15, 0.1, 0.05] {
                let o = CompressOptions {
                    residual_frame: frame,
                    ..bounded(bound, ErrorKind::Rms)
                };
                match compress(&input, &o, &no_progress) {
                    Ok((_, r)) => row(
                        &format!("cage 14 bits + residual ({frame:?})"),
                        format!("RMS ≤ {bound} % every frame"),
                        &r,
                    ),
                    Err(e) => {
                        println!("| cage + residual ({frame:?}) | RMS ≤ {bound} % | failed: {e} |")
                    }
                }
            }
        }
        for bound in [1.0, 0.5] {
            match compress(&input, &bounded(bound, ErrorKind::Max), &no_progress) {
                Ok((_, r)) => row(
                    "cage 14 bits + residual (Local)",
                    format!("max ≤ {bound} % every frame"),
                    &r,
                ),
                Err(e) => println!("| cage + residual | max ≤ {bound} % | failed: {e} |"),
            }
        }
        let faces = &mesh.faces;
        for k in [1, 2, 4, 8, 16, 32, 64] {
            let b = pca_frames(&frames, faces, k, 10, 20, 19).unwrap();
            let mut acc = ErrorAccumulator::new(diag);
            for (x, d) in frames.iter().zip(&b.decoded) {
                acc.push(x, d);
            }
            let e = acc.total();
            println!(
                "| PCA of frames | k = {k}, 10 bits | {k} | {:.3} | {:.4} | {:.4} | {:.4} | {:.4} |",
                8.0 * b.bytes as f64 / (n * f) as f64,
                e.rms,
                e.worst_frame_rms,
                e.max,
                e.kg
            );
        }
        let (bytes, r) = last.unwrap();
        println!(
            "\npaper's compression ratio (cage + rest floats vs frame floats, before entropy coding): {:.2} %; 14-bit .cgz: {} bytes = {:.1}x smaller than float32 frames ({:.0} bytes)",
            100.0 * r.paper_compression.ratio,
            r.bytes.total,
            r.ratio_to_float32,
            12.0 * (n * f) as f64
        );
        // Decoding speed: open (parse + Φ), then frames to memory, to PC2 and to OBJ files.
        let t0 = Instant::now();
        let dec = Decoder::from_bytes(&bytes, Path::new("bench.cgz")).unwrap();
        let open = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let mut sink = 0.0f64;
        for f in dec.frames() {
            let (_, x) = f.unwrap();
            sink += x[0][0];
        }
        let mem = t1.elapsed().as_secs_f64();
        assert!(sink.is_finite());
        let (_, r02) = compress(&input, &bounded(0.1, ErrorKind::Rms), &no_progress).unwrap();
        let (b02, _) = compress(&input, &bounded(0.1, ErrorKind::Rms), &no_progress).unwrap();
        let dec_r = Decoder::from_bytes(&b02, Path::new("bench.cgz")).unwrap();
        let t2 = Instant::now();
        for f in dec_r.frames() {
            let (_, x) = f.unwrap();
            sink += x[0][0];
        }
        let mem_r = t2.elapsed().as_secs_f64();
        assert!(sink.is_finite());
        let dir = tempfile::tempdir().unwrap();
        let t3 = Instant::now();
        write_pc2(&dec, &dir.path().join("x.pc2"), &|_, _| {}).unwrap();
        let pc2 = t3.elapsed().as_secs_f64();
        let t4 = Instant::now();
        write_obj_frames(&dec, &dir.path().join("obj"), &|_, _| {}).unwrap();
        let obj = t4.elapsed().as_secs_f64();
        let fps = |s: f64| f as f64 / s;
        println!(
            "\ndecoding ({f} frames): open + Φ {open:.3} s; to memory {:.0} fps (cage alone), {:.0} fps (rank {} residual, RMS ≤ 0.1 %); to PC2 {:.0} fps; to OBJ files {:.0} fps; 30 fps real time = 1x: {:.1}x / {:.1}x / {:.1}x / {:.1}x; including open: {:.1}x (memory)",
            fps(mem),
            fps(mem_r),
            r02.residual_rank,
            fps(pc2),
            fps(obj),
            fps(mem) / 30.0,
            fps(mem_r) / 30.0,
            fps(pc2) / 30.0,
            fps(obj) / 30.0,
            fps(mem + open) / 30.0
        );
    }
}

/// A refused `.cgz` is `Error::Cgz` with a typed cause naming the section and offset.
#[test]
fn refusals_are_typed_and_name_the_section() {
    use cager::codec::CodecError;
    let fx = fixture(12);
    let (bytes, _) = compress(&fx.input(), &bounded(0.1, ErrorKind::Rms), &no_progress).unwrap();
    let (tag, at, len) = sections(&bytes)[2].clone();
    let mut bad = bytes.clone();
    bad[at + 28 + len / 2] ^= 0x10;
    match Decoder::from_bytes(&bad, Path::new("bad.cgz")) {
        Err(cager::Error::Cgz { path, error }) => {
            assert_eq!(path, Path::new("bad.cgz"));
            match *error {
                CodecError::Checksum {
                    ref section,
                    offset,
                    stored,
                    computed,
                } => {
                    assert_eq!((section.as_str(), offset), (tag.as_str(), at));
                    assert_ne!(stored, computed);
                }
                ref e => panic!("expected a checksum error, got {e:?}"),
            }
        }
        other => panic!("expected a .cgz error, got {:?}", other.map(|_| ())),
    }
    match Decoder::from_bytes(&bytes[..10], Path::new("bad.cgz")) {
        Err(cager::Error::Cgz { error, .. }) => {
            assert_eq!(*error, CodecError::TruncatedHeader { len: 10 })
        }
        other => panic!("expected a truncation, got {:?}", other.map(|_| ())),
    }
}
