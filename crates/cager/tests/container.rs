//! The `.cager` container: round trips, streaming, atomicity, and every validation rule.
//!
//! Corrupt files are made by editing a valid file's bytes with the helpers below, which follow
//! the layout of docs/format.md independently of the library's code.

mod common;

use std::path::{Path, PathBuf};

use cager::container::{CagerFile, CagerHeader, CagerWriter, FORMAT_VERSION};
use cager::{Point, TriMesh};
use serde_json::json;

// ----------------------------------------------------------------------------------------------
// Fixtures

/// A small but irregular result: a 9-vertex mesh, a tetrahedral cage, 3 handles, 4 frames.
fn sample() -> CagerFile {
    let vertices: Vec<Point> = (0..9)
        .map(|i| {
            let t = i as f64;
            [t.sin() * 0.7, (t * 1.3).cos() + 0.125, t * 0.1 - 0.3]
        })
        .collect();
    let faces = vec![[0, 1, 2], [2, 3, 4], [4, 5, 6], [6, 7, 8], [8, 0, 4]];
    let cage = TriMesh::new(
        vec![
            [-2.0, -2.0, -2.0],
            [3.0, -2.0, -2.0],
            [-2.0, 3.0, -2.0],
            [-2.0, -2.0, 3.0],
        ],
        vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
    );
    let frame_names: Vec<String> = (0..4).map(|k| format!("frame_{k:03}.obj")).collect();
    let cages = (0..4)
        .map(|k| {
            cage.vertices
                .iter()
                .map(|v| {
                    let s = 1.0 + 0.1 * k as f32;
                    [
                        v[0] as f32 * s + 0.3,
                        v[1] as f32 - 0.01 * k as f32,
                        v[2] as f32 / 3.0,
                    ]
                })
                .collect()
        })
        .collect();
    CagerFile {
        header: CagerHeader {
            rest_mesh: TriMesh::new(vertices, faces),
            rest_cage: cage,
            handles: vec![7, 0, 3],
            coordinates: "mean_value".to_string(),
            coordinate_params: serde_json::Value::Null,
            params: json!({"lambda": 0.25, "handles": 3, "solver": {"name": "tikhonov"}}),
            frame_names,
            source: None,
            frame_times: None,
        },
        cages,
        summary: json!({"rms": 1.5e-4, "max": 0.003, "frames": 4}),
    }
}

fn sample_bytes() -> Vec<u8> {
    sample().to_bytes().expect("sample encodes")
}

/// The cage of frame `k` of `file` as f64 points (exact: f32 → f64 is lossless).
fn cage_points(file: &CagerFile, k: usize) -> Vec<Point> {
    file.cages[k]
        .iter()
        .map(|p| [p[0] as f64, p[1] as f64, p[2] as f64])
        .collect()
}

fn names_in(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

// ----------------------------------------------------------------------------------------------
// An independent reading of the layout (docs/format.md), to corrupt files on purpose.

struct Sec {
    tag: [u8; 4],
    /// Offset of the section header.
    at: usize,
    payload: Vec<u8>,
}

fn split(bytes: &[u8]) -> (Vec<u8>, Vec<Sec>) {
    let head = bytes[..20].to_vec();
    let count = u32::from_le_bytes(bytes[16..20].try_into().unwrap());
    let mut pos = 20;
    let mut secs = Vec::new();
    for _ in 0..count {
        let tag: [u8; 4] = bytes[pos..pos + 4].try_into().unwrap();
        let len = u64::from_le_bytes(bytes[pos + 4..pos + 12].try_into().unwrap()) as usize;
        let crc = u32::from_le_bytes(bytes[pos + 12..pos + 16].try_into().unwrap());
        let payload = bytes[pos + 16..pos + 16 + len].to_vec();
        assert_eq!(
            crc,
            crc32fast::hash(&payload),
            "the writer stores the payload's CRC"
        );
        secs.push(Sec {
            tag,
            at: pos,
            payload,
        });
        pos += 16 + len;
    }
    assert_eq!(pos, bytes.len());
    (head, secs)
}

/// Reassembles a file with correct lengths, CRCs and section count.
fn join(head: &[u8], secs: &[Sec]) -> Vec<u8> {
    let mut out = head.to_vec();
    out[16..20].copy_from_slice(&(secs.len() as u32).to_le_bytes());
    for s in secs {
        out.extend_from_slice(&s.tag);
        out.extend_from_slice(&(s.payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&s.payload).to_le_bytes());
        out.extend_from_slice(&s.payload);
    }
    out
}

/// The sample with section `tag`'s payload edited, lengths and CRCs kept consistent.
fn edited(tag: &[u8; 4], edit: impl FnOnce(&mut Vec<u8>)) -> Vec<u8> {
    let (head, mut secs) = split(&sample_bytes());
    let s = secs.iter_mut().find(|s| &s.tag == tag).unwrap();
    edit(&mut s.payload);
    join(&head, &secs)
}

fn put_u32(p: &mut [u8], at: usize, v: u32) {
    p[at..at + 4].copy_from_slice(&v.to_le_bytes());
}

fn put_u64(p: &mut [u8], at: usize, v: u64) {
    p[at..at + 8].copy_from_slice(&v.to_le_bytes());
}

/// Reads `bytes` as the file `name` through the filesystem; returns the error message.
fn read_err(bytes: &[u8], name: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join(name);
    std::fs::write(&path, bytes).unwrap();
    let err = CagerFile::read(&path).expect_err("corrupt file must be refused");
    let msg = err.to_string();
    assert!(msg.contains(name), "message names the file: {msg}");
    msg
}

fn assert_has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "expected {p:?} in: {msg}");
    }
}

// ----------------------------------------------------------------------------------------------
// Round trips and the writers

#[test]
fn round_trip_is_exact() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("anim.cager");
    let original = sample();
    original.write(&path).unwrap();
    let back = CagerFile::read(&path).unwrap();
    // Field by field first (clearer failures), then the whole.
    assert_eq!(back.header.rest_mesh, original.header.rest_mesh);
    assert_eq!(back.header.rest_cage, original.header.rest_cage);
    assert_eq!(back.header.handles, original.header.handles);
    assert_eq!(back.header.coordinates, "mean_value");
    assert_eq!(back.header.params, original.header.params);
    assert_eq!(back.header.frame_names, original.header.frame_names);
    assert_eq!(back.summary, original.summary);
    assert_eq!(back.frame_count(), 4);
    for k in 0..4 {
        let (a, b) = (&back.cages[k], &original.cages[k]);
        assert_eq!(a.len(), b.len());
        for (p, q) in a.iter().zip(b) {
            for c in 0..3 {
                assert_eq!(
                    p[c].to_bits(),
                    q[c].to_bits(),
                    "frame {k}: f32 stored bit-exactly"
                );
            }
        }
        assert_eq!(back.cage_f64(k), cage_points(&original, k));
    }
    assert_eq!(back, original);
    // Only the destination remains: no temporary file.
    assert_eq!(names_in(dir.path()), vec!["anim.cager".to_string()]);
}

#[test]
fn layout_matches_the_documentation() {
    let bytes = sample_bytes();
    assert_eq!(&bytes[..8], b"CAGER\0\r\n");
    assert_eq!(
        u32::from_le_bytes(bytes[8..12].try_into().unwrap()),
        1,
        "a file without coordinate parameters is version 1"
    );
    assert_eq!(FORMAT_VERSION, 2);
    assert_eq!(
        u32::from_le_bytes(bytes[12..16].try_into().unwrap()),
        0,
        "flags"
    );
    let (_, secs) = split(&bytes);
    let tags: Vec<&[u8]> = secs.iter().map(|s| &s.tag[..]).collect();
    assert_eq!(tags, [&b"MESH"[..], b"CAGE", b"HNDL", b"FRMS", b"META"]);
    let f = sample();
    let mesh = &secs[0].payload;
    assert_eq!(mesh.len(), 16 + 9 * 24 + 5 * 12);
    assert_eq!(u64::from_le_bytes(mesh[0..8].try_into().unwrap()), 9);
    assert_eq!(u64::from_le_bytes(mesh[8..16].try_into().unwrap()), 5);
    let v1y = f64::from_le_bytes(mesh[16 + 24 + 8..16 + 24 + 16].try_into().unwrap());
    assert_eq!(v1y, f.header.rest_mesh.vertices[1][1]);
    let face4 = 16 + 9 * 24 + 4 * 12;
    assert_eq!(
        u32::from_le_bytes(mesh[face4..face4 + 4].try_into().unwrap()),
        8
    );
    let hndl = &secs[2].payload;
    assert_eq!(hndl.len(), 8 + 3 * 4);
    assert_eq!(u32::from_le_bytes(hndl[8..12].try_into().unwrap()), 7);
    let frms = &secs[3].payload;
    assert_eq!(frms.len(), 16 + 4 * 4 * 12);
    assert_eq!(u64::from_le_bytes(frms[0..8].try_into().unwrap()), 4, "F");
    assert_eq!(u64::from_le_bytes(frms[8..16].try_into().unwrap()), 4, "m");
    // Frame-major: frame 2, vertex 3, z.
    let at = 16 + (2 * 4 + 3) * 12 + 8;
    let z = f32::from_le_bytes(frms[at..at + 4].try_into().unwrap());
    assert_eq!(z, f.cages[2][3][2]);
    let meta: serde_json::Value = serde_json::from_slice(&secs[4].payload).unwrap();
    assert_eq!(meta["coordinates"], "mean_value");
    assert_eq!(meta["frame_names"][3], "frame_003.obj");
    assert_eq!(meta["params"]["lambda"], 0.25);
    assert_eq!(meta["summary"]["frames"], 4);
    assert_eq!(
        meta["created_by"],
        format!("cager {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn streaming_writer_writes_the_same_bytes() {
    let dir = tempfile::tempdir().unwrap();
    let f = sample();
    let whole = dir.path().join("whole.cager");
    let streamed = dir.path().join("streamed.cager");
    f.write(&whole).unwrap();
    let mut w = CagerWriter::create(&streamed, &f.header).unwrap();
    // Nothing at the destination until finish().
    assert!(!streamed.exists());
    for k in 0..f.frame_count() {
        w.push_cage(&cage_points(&f, k)).unwrap();
    }
    w.finish(&f.summary).unwrap();
    assert_eq!(
        std::fs::read(&streamed).unwrap(),
        std::fs::read(&whole).unwrap()
    );
    assert_eq!(
        names_in(dir.path()),
        vec!["streamed.cager".to_string(), "whole.cager".to_string()]
    );
}

#[test]
fn streaming_writer_rounds_to_f32() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.cager");
    let mut f = sample();
    f.header.frame_names.truncate(1);
    let cage: Vec<Point> = (0..4)
        .map(|i| [0.1 * i as f64, 1.0 / 3.0, -std::f64::consts::PI])
        .collect();
    let mut w = CagerWriter::create(&path, &f.header).unwrap();
    w.push_cage(&cage).unwrap();
    w.finish(&json!(null)).unwrap();
    let back = CagerFile::read(&path).unwrap();
    let want: Vec<[f32; 3]> = cage
        .iter()
        .map(|p| [p[0] as f32, p[1] as f32, p[2] as f32])
        .collect();
    assert_eq!(back.cages, vec![want]);
    assert_eq!(back.summary, json!(null));
}

#[test]
fn zero_frames_round_trip() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("empty.cager");
    let mut f = sample();
    f.header.frame_names.clear();
    f.cages.clear();
    CagerWriter::create(&path, &f.header)
        .unwrap()
        .finish(&f.summary)
        .unwrap();
    assert_eq!(CagerFile::read(&path).unwrap(), f);
    assert_eq!(std::fs::read(&path).unwrap(), f.to_bytes().unwrap());
}

#[test]
fn push_cage_refuses_bad_frames_without_writing_them() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("p.cager");
    let f = sample();
    let mut w = CagerWriter::create(&path, &f.header).unwrap();
    let good = cage_points(&f, 0);
    let msg = w.push_cage(&good[..3]).unwrap_err().to_string();
    assert_has(&msg, &["p.cager", "3 vertices", "4"]);
    let mut nan = good.clone();
    nan[2][1] = f64::NAN;
    let msg = w.push_cage(&nan).unwrap_err().to_string();
    assert_has(&msg, &["p.cager", "vertex 2", "finite"]);
    let mut big = good.clone();
    big[0][0] = 1e300; // finite f64, infinite f32
    let msg = w.push_cage(&big).unwrap_err().to_string();
    assert_has(&msg, &["vertex 0", "f32"]);
    // The refused frames left no trace: the file equals the clean one.
    for k in 0..4 {
        w.push_cage(&cage_points(&f, k)).unwrap();
    }
    let msg = w.push_cage(&good).unwrap_err().to_string();
    assert_has(&msg, &["p.cager", "all 4 frames"]);
    w.finish(&f.summary).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), f.to_bytes().unwrap());
}

#[test]
fn finish_with_missing_frames_errors_and_leaves_no_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("short.cager");
    let f = sample();
    let mut w = CagerWriter::create(&path, &f.header).unwrap();
    w.push_cage(&cage_points(&f, 0)).unwrap();
    w.push_cage(&cage_points(&f, 1)).unwrap();
    let msg = w.finish(&f.summary).unwrap_err().to_string();
    assert_has(&msg, &["short.cager", "2 of the 4 frames"]);
    assert_eq!(names_in(dir.path()), Vec::<String>::new());
}

#[test]
fn dropping_a_writer_leaves_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("dropped.cager");
    let f = sample();
    let mut w = CagerWriter::create(&path, &f.header).unwrap();
    w.push_cage(&cage_points(&f, 0)).unwrap();
    // While writing, exactly one hidden temporary file named after the destination exists.
    let during = names_in(dir.path());
    assert_eq!(during.len(), 1);
    let prefix = format!(".dropped.cager.tmp.{}.", std::process::id());
    assert!(during[0].starts_with(&prefix), "{during:?}");
    drop(w);
    assert_eq!(names_in(dir.path()), Vec::<String>::new());
}

#[test]
fn failing_writes_keep_the_existing_destination() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("keep.cager");
    let f = sample();
    f.write(&path).unwrap();
    let before = std::fs::read(&path).unwrap();
    let g = || {
        let mut g = sample();
        g.header.frame_names[0] = "other".into();
        g
    };

    // Whole-file write of invalid content.
    let mut bad = g();
    bad.cages[3][1][0] = f32::NAN;
    let msg = bad.write(&path).unwrap_err().to_string();
    assert_has(&msg, &["keep.cager", "frame 3", "vertex 1", "finite"]);
    let mut bad = g();
    bad.cages.pop();
    assert_has(
        &bad.write(&path).unwrap_err().to_string(),
        &["3 cages", "4 frame names"],
    );

    // Streaming writers that fail or are abandoned part-way.
    let mut w = CagerWriter::create(&path, &g().header).unwrap();
    w.push_cage(&cage_points(&f, 0)).unwrap();
    assert!(w.finish(&json!({})).is_err());
    let mut w = CagerWriter::create(&path, &g().header).unwrap();
    w.push_cage(&cage_points(&f, 0)).unwrap();
    drop(w);

    // Invalid headers are refused before anything is written.
    let mut h = g().header;
    h.handles = vec![1, 9];
    let msg = CagerWriter::create(&path, &h).unwrap_err().to_string();
    assert_has(&msg, &["keep.cager", "row 9", "9 rest mesh vertices"]);
    h.handles = vec![1, 4, 1];
    assert_has(
        &CagerWriter::create(&path, &h).unwrap_err().to_string(),
        &["repeats row 1"],
    );
    let mut h = g().header;
    h.rest_cage.faces[2] = [0, 4, 1];
    assert_has(
        &CagerWriter::create(&path, &h).unwrap_err().to_string(),
        &["rest cage", "face 2"],
    );
    let mut h = g().header;
    h.rest_mesh.vertices[5][2] = f64::INFINITY;
    assert_has(
        &CagerWriter::create(&path, &h).unwrap_err().to_string(),
        &["rest mesh", "vertex 5"],
    );

    assert_eq!(std::fs::read(&path).unwrap(), before);
    assert_eq!(names_in(dir.path()), vec!["keep.cager".to_string()]);

    // A successful write does replace it.
    g().write(&path).unwrap();
    assert_eq!(CagerFile::read(&path).unwrap(), g());
}

#[test]
fn write_into_a_missing_folder_is_an_io_error() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no_such_dir").join("x.cager");
    let msg = sample().write(&path).unwrap_err().to_string();
    assert_has(&msg, &["no_such_dir", "x.cager"]);
    assert!(CagerWriter::create(&path, &sample().header).is_err());
}

#[test]
fn write_to_a_relative_path() {
    // A bare file name writes into the current folder (the temp file goes there too).
    let name = PathBuf::from(format!("rel-{}.cager", std::process::id()));
    let abs = std::env::current_dir().unwrap().join(&name);
    let r = sample().write(&name);
    let back = CagerFile::read(&abs);
    let _ = std::fs::remove_file(&abs);
    r.unwrap();
    assert_eq!(back.unwrap(), sample());
}

// ----------------------------------------------------------------------------------------------
// Validation on read

#[test]
fn bad_magic() {
    let mut b = sample_bytes();
    b[0] = b'X';
    assert_has(
        &read_err(&b, "magic.cager"),
        &["not a .cager file", "magic"],
    );
    let msg = read_err(b"{\"not\": \"cager\"}", "json.cager");
    assert_has(&msg, &["not a .cager file"]);
}

#[test]
fn text_mode_mangling_is_recognised() {
    // A text-mode transfer turns "\r\n" into "\n".
    let b = sample_bytes();
    let mut mangled = b"CAGER\0\n".to_vec();
    mangled.extend_from_slice(&b[8..]);
    assert_has(
        &read_err(&mangled, "ascii.cager"),
        &["bad magic", "text mode"],
    );
}

#[test]
fn newer_version_is_refused() {
    let mut b = sample_bytes();
    b[8..12].copy_from_slice(&3u32.to_le_bytes());
    assert_has(
        &read_err(&b, "future.cager"),
        &["written by a newer cager: format version 3, this reader knows 2"],
    );
    b[8..12].copy_from_slice(&0u32.to_le_bytes());
    assert_has(&read_err(&b, "zero.cager"), &["format version 0"]);
}

#[test]
fn unknown_flags_are_refused() {
    let mut b = sample_bytes();
    b[12] = 1;
    assert_has(&read_err(&b, "flags.cager"), &["flags", "0x00000001"]);
}

#[test]
fn every_truncation_is_an_error() {
    let b = sample_bytes();
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cut.cager");
    let mut cuts: Vec<usize> = (0..b.len()).step_by(7).collect();
    // Also the exact section boundaries and one byte either side of them.
    let (_, secs) = split(&b);
    for s in &secs {
        cuts.extend([s.at - 1, s.at, s.at + 1, s.at + 16, s.at + 17]);
    }
    cuts.push(b.len() - 1);
    for cut in cuts {
        std::fs::write(&path, &b[..cut]).unwrap();
        let msg = CagerFile::read(&path)
            .expect_err(&format!("cut at {cut} of {}", b.len()))
            .to_string();
        assert_has(&msg, &["cut.cager", "truncated"]);
    }
}

#[test]
fn truncation_inside_a_payload_names_the_section_and_offset() {
    let b = sample_bytes();
    let (_, secs) = split(&b);
    let frms = secs.iter().find(|s| &s.tag == b"FRMS").unwrap();
    let msg = read_err(&b[..frms.at + 16 + 50], "cut.cager");
    assert_has(
        &msg,
        &[
            "truncated",
            "FRMS",
            &format!("byte offset {}", frms.at),
            &format!("{}-byte payload", frms.payload.len()),
            "only 50 bytes remain",
        ],
    );
}

#[test]
fn flipped_byte_in_each_payload_is_a_crc_error_naming_the_section() {
    let b = sample_bytes();
    let (_, secs) = split(&b);
    for s in &secs {
        for rel in [0, s.payload.len() / 2, s.payload.len() - 1] {
            let mut c = b.clone();
            c[s.at + 16 + rel] ^= 0x10;
            let tag = std::str::from_utf8(&s.tag).unwrap();
            let msg = read_err(&c, "flip.cager");
            assert_has(&msg, &["CRC", tag, &format!("byte offset {}", s.at)]);
        }
    }
    // A flipped stored CRC is caught the same way.
    let mut c = b.clone();
    c[secs[1].at + 13] ^= 1;
    assert_has(&read_err(&c, "flip.cager"), &["CRC", "CAGE"]);
}

#[test]
fn length_beyond_the_end() {
    let b = sample_bytes();
    let (_, secs) = split(&b);
    for (i, s) in secs.iter().enumerate() {
        for len in [u64::MAX, u64::MAX / 2, (b.len() - s.at - 16 + 1) as u64] {
            let mut c = b.clone();
            c[s.at + 4..s.at + 12].copy_from_slice(&len.to_le_bytes());
            let tag = std::str::from_utf8(&s.tag).unwrap();
            let msg = read_err(&c, "long.cager");
            assert_has(
                &msg,
                &[
                    tag,
                    &format!("byte offset {}", s.at),
                    &format!("{len}-byte"),
                    "truncated or corrupt",
                ],
            );
            assert!(msg.contains(&format!("({} of 5)", i + 1)), "{msg}");
        }
    }
}

#[test]
fn shorter_length_leaves_trailing_bytes_or_crc_errors() {
    // A length that is too short makes the next "section" garbage: refused, never misread.
    let b = sample_bytes();
    let (_, secs) = split(&b);
    let last = secs.last().unwrap();
    let mut c = b.clone();
    let len = (last.payload.len() - 3) as u64;
    c[last.at + 4..last.at + 12].copy_from_slice(&len.to_le_bytes());
    assert!(CagerFile::from_bytes(&c, Path::new("x")).is_err());
    // Bytes after the last section.
    let mut c = b.clone();
    c.extend_from_slice(b"junk");
    assert_has(
        &read_err(&c, "tail.cager"),
        &["4 unexpected bytes", &format!("byte offset {}", b.len())],
    );
}

#[test]
fn huge_counts_with_tiny_payloads_are_refused_without_allocating() {
    for (tag, at, name) in [
        (b"MESH", 0, "n = "),
        (b"MESH", 8, "f = "),
        (b"CAGE", 0, "n = "),
        (b"CAGE", 8, "f = "),
        (b"HNDL", 0, "k = "),
    ] {
        for v in [u64::MAX, 1 << 40, 1 << 61] {
            let c = edited(tag, |p| put_u64(p, at, v));
            let t = std::str::from_utf8(tag).unwrap();
            let msg = read_err(&c, "huge.cager");
            assert_has(&msg, &[t, &format!("{name}{v}"), "need"]);
        }
    }
    // FRMS: F agrees with META, m with CAGE, but the payload holds a different F × m.
    let (head, mut secs) = split(&sample_bytes());
    let m = secs.iter_mut().find(|s| &s.tag == b"META").unwrap();
    let mut meta: serde_json::Value = serde_json::from_slice(&m.payload).unwrap();
    meta["frame_names"] = json!(["a", "b", "c"]);
    m.payload = serde_json::to_vec(&meta).unwrap();
    let fr = secs.iter_mut().find(|s| &s.tag == b"FRMS").unwrap();
    put_u64(&mut fr.payload, 0, 3);
    let msg = read_err(&join(&head, &secs), "frms.cager");
    assert_has(&msg, &["FRMS", "F × m = 12", "need 160", "payload is 208"]);
    // A huge F is refused by the frame-name count before any length arithmetic.
    let c = edited(b"FRMS", |p| put_u64(p, 0, u64::MAX));
    assert_has(
        &read_err(&c, "frms.cager"),
        &["FRMS", "18446744073709551615 frames", "4 frame names"],
    );
    // A payload shorter than its count header.
    let c = edited(b"HNDL", |p| p.truncate(5));
    assert_has(
        &read_err(&c, "short.cager"),
        &["HNDL", "shorter than its 8-byte count header"],
    );
    let c = edited(b"MESH", |p| p.truncate(15));
    assert_has(&read_err(&c, "short.cager"), &["MESH", "16-byte"]);
}

#[test]
fn huge_section_count_is_a_truncation() {
    let mut b = sample_bytes();
    b[16..20].copy_from_slice(&u32::MAX.to_le_bytes());
    assert_has(
        &read_err(&b, "count.cager"),
        &["truncated", "section 6 of 4294967295"],
    );
}

#[test]
fn face_index_out_of_range() {
    let f_at = 16 + 9 * 24 + 3 * 12 + 4; // face 3, second corner
    let c = edited(b"MESH", |p| put_u32(p, f_at, 9));
    assert_has(
        &read_err(&c, "face.cager"),
        &["MESH", "rest mesh face 3", "index 9", "9 vertices"],
    );
    let c = edited(b"CAGE", |p| put_u32(p, 16 + 4 * 24 + 8, u32::MAX));
    assert_has(
        &read_err(&c, "face.cager"),
        &["CAGE", "rest cage face 0", "4294967295", "4 vertices"],
    );
}

#[test]
fn handle_out_of_range_or_repeated() {
    let c = edited(b"HNDL", |p| put_u32(p, 8 + 4, 9));
    assert_has(
        &read_err(&c, "handle.cager"),
        &["HNDL", "handle 1 is row 9", "9 rest mesh vertices"],
    );
    let c = edited(b"HNDL", |p| put_u32(p, 8 + 8, 7));
    assert_has(
        &read_err(&c, "handle.cager"),
        &["HNDL", "handle 2 repeats row 7"],
    );
}

#[test]
fn frame_names_count_mismatch() {
    let c = edited(b"META", |p| {
        let mut meta: serde_json::Value = serde_json::from_slice(p).unwrap();
        meta["frame_names"].as_array_mut().unwrap().pop();
        *p = serde_json::to_vec(&meta).unwrap();
    });
    assert_has(
        &read_err(&c, "names.cager"),
        &["FRMS", "4 frames", "3 frame names"],
    );
}

#[test]
fn cage_size_mismatch() {
    let c = edited(b"FRMS", |p| put_u64(p, 8, 5));
    assert_has(
        &read_err(&c, "m.cager"),
        &["FRMS", "5 vertices", "CAGE", "has 4"],
    );
}

#[test]
fn bad_metadata() {
    let c = edited(b"META", |p| {
        *p = b"{\"coordinates\": \"mean_value\"".to_vec()
    });
    assert_has(&read_err(&c, "meta.cager"), &["META", "JSON"]);
    let c = edited(b"META", |p| *p = vec![0xff, 0xfe, b'{', b'}']);
    assert_has(&read_err(&c, "meta.cager"), &["META", "JSON"]);
    let c = edited(b"META", |p| {
        *p = br#"{"coordinates": "mean_value"}"#.to_vec()
    });
    assert_has(&read_err(&c, "meta.cager"), &["META", "frame_names"]);
    let c = edited(b"META", |p| {
        *p = br#"{"coordinates": 3, "frame_names": []}"#.to_vec()
    });
    assert_has(&read_err(&c, "meta.cager"), &["META", "JSON"]);
    // serde would accept a struct written as an array: the format says object.
    let c = edited(b"META", |p| {
        *p = br#"["mean_value", null, [], null]"#.to_vec()
    });
    assert_has(&read_err(&c, "meta.cager"), &["META", "not a JSON object"]);
}

#[test]
fn metadata_extras_are_ignored_and_optional_fields_default() {
    let c = edited(b"META", |p| {
        let mut meta: serde_json::Value = serde_json::from_slice(p).unwrap();
        let o = meta.as_object_mut().unwrap();
        o.remove("params");
        o.remove("summary");
        o.remove("created_by");
        o.insert("added_in_a_later_version".into(), json!([1, 2]));
        *p = serde_json::to_vec(&meta).unwrap();
    });
    let back = CagerFile::from_bytes(&c, Path::new("x")).unwrap();
    assert_eq!(back.header.params, json!(null));
    assert_eq!(back.summary, json!(null));
    assert_eq!(back.cages, sample().cages);
}

#[test]
fn missing_required_section() {
    for tag in [b"MESH", b"CAGE", b"HNDL", b"FRMS", b"META"] {
        let (head, mut secs) = split(&sample_bytes());
        secs.retain(|s| &s.tag != tag);
        let t = std::str::from_utf8(tag).unwrap();
        let msg = read_err(&join(&head, &secs), "missing.cager");
        assert_has(&msg, &[&format!("missing required section {t}")]);
    }
    let (head, _) = split(&sample_bytes());
    assert_has(
        &read_err(&join(&head, &[]), "none.cager"),
        &["missing required section", "no sections"],
    );
}

#[test]
fn repeated_section_is_refused() {
    let (head, mut secs) = split(&sample_bytes());
    let again = Sec {
        tag: *b"HNDL",
        at: 0,
        payload: secs[2].payload.clone(),
    };
    secs.push(again);
    assert_has(
        &read_err(&join(&head, &secs), "twice.cager"),
        &["HNDL", "repeats"],
    );
}

#[test]
fn non_finite_values_are_refused() {
    for bits in [
        f32::NAN.to_bits(),
        f32::INFINITY.to_bits(),
        f32::NEG_INFINITY.to_bits(),
        0x7fc0_0001,
    ] {
        // Frame 1, vertex 2, y.
        let at = 16 + (4 + 2) * 12 + 4;
        let c = edited(b"FRMS", |p| put_u32(p, at, bits));
        assert_has(
            &read_err(&c, "nan.cager"),
            &["FRMS", "frame 1", "vertex 2", "non-finite"],
        );
    }
    let c = edited(b"MESH", |p| {
        p[16 + 6 * 24..16 + 6 * 24 + 8].copy_from_slice(&f64::NAN.to_le_bytes())
    });
    assert_has(
        &read_err(&c, "nan.cager"),
        &["MESH", "rest mesh vertex 6", "non-finite"],
    );
    let c = edited(b"CAGE", |p| {
        p[16 + 8..16 + 16].copy_from_slice(&f64::NEG_INFINITY.to_le_bytes())
    });
    assert_has(
        &read_err(&c, "nan.cager"),
        &["CAGE", "rest cage vertex 0", "non-finite"],
    );
}

#[test]
fn unknown_sections_are_skipped() {
    let (head, mut secs) = split(&sample_bytes());
    // Anywhere: first, in the middle, last; with any tag and payload (even empty).
    secs.insert(
        0,
        Sec {
            tag: *b"XTRA",
            at: 0,
            payload: b"future data".to_vec(),
        },
    );
    secs.insert(
        3,
        Sec {
            tag: [0, 1, 2, 0xff],
            at: 0,
            payload: vec![],
        },
    );
    secs.push(Sec {
        tag: *b"mesh",
        at: 0,
        payload: vec![7; 1000],
    });
    let c = join(&head, &secs);
    assert_eq!(CagerFile::from_bytes(&c, Path::new("x")).unwrap(), sample());
    // Their checksums are still verified: a corrupt file is reported as corrupt.
    let (_, parsed) = split(&c);
    let mut d = c.clone();
    d[parsed[0].at + 16] ^= 1;
    assert_has(&read_err(&d, "xtra.cager"), &["XTRA", "CRC"]);
    let mut d = c.clone();
    d[parsed[3].at + 12] ^= 1; // the stored CRC of the empty section with a binary tag
    assert_has(&read_err(&d, "bin.cager"), &["0x000102ff", "CRC"]);
}

#[test]
fn section_order_does_not_matter() {
    let (head, mut secs) = split(&sample_bytes());
    secs.reverse();
    let c = join(&head, &secs);
    assert_eq!(CagerFile::from_bytes(&c, Path::new("x")).unwrap(), sample());
}

#[test]
fn random_corruption_never_panics() {
    // A small deterministic fuzzer: random byte edits, with the CRCs then repaired where the
    // section table still parses, so that the payload decoders see the garbage too.
    let good = sample_bytes();
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut rand = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let (mut ok, mut refused) = (0, 0);
    for round in 0..4000 {
        let mut b = good.clone();
        for _ in 0..1 + rand() % 4 {
            let at = (rand() as usize) % b.len();
            b[at] = match rand() % 4 {
                0 => 0,
                1 => 0xff,
                _ => rand() as u8,
            };
        }
        if round % 5 == 0 {
            b.truncate((rand() as usize) % b.len());
        }
        if round % 2 == 0 {
            repair_crcs(&mut b);
        }
        match CagerFile::from_bytes(&b, Path::new("fuzz.cager")) {
            Ok(f) => {
                ok += 1;
                // Whatever is accepted is consistent: it writes and reads back identically.
                let again = f.to_bytes().expect("accepted content re-encodes");
                assert_eq!(CagerFile::from_bytes(&again, Path::new("y")).unwrap(), f);
            }
            Err(e) => {
                refused += 1;
                assert!(e.to_string().contains("fuzz.cager"));
            }
        }
    }
    eprintln!("fuzz: {ok} accepted, {refused} refused");
    assert!(refused > 1000 && ok > 10, "ok {ok}, refused {refused}");
}

/// Recomputes each section's CRC where its header and payload lie inside the file.
fn repair_crcs(b: &mut [u8]) {
    if b.len() < 20 {
        return;
    }
    let count = u32::from_le_bytes(b[16..20].try_into().unwrap()).min(64);
    let mut pos = 20usize;
    for _ in 0..count {
        if b.len() < pos + 16 {
            return;
        }
        let len = u64::from_le_bytes(b[pos + 4..pos + 12].try_into().unwrap());
        if len > (b.len() - pos - 16) as u64 {
            return;
        }
        let end = pos + 16 + len as usize;
        let crc = crc32fast::hash(&b[pos + 16..end]);
        b[pos + 12..pos + 16].copy_from_slice(&crc.to_le_bytes());
        pos = end;
    }
}

#[test]
fn unknown_coordinates_are_refused_not_misread() {
    let mut f = sample();
    f.header.coordinates = "mvc".into();
    let phi = f.header.rest_coordinates().unwrap();
    assert_eq!((phi.nrows(), phi.ncols()), (9, 4));
    f.header.coordinates = "green".into();
    let e = f.header.rest_coordinates().unwrap_err().to_string();
    assert!(
        e.contains("'green'") && e.contains("mvc") && e.contains("harmonic"),
        "{e}"
    );
}

#[test]
fn source_is_optional_and_round_trips() {
    // Without a source, META has no "source" key: files stay byte-identical to older writers.
    let plain = sample_bytes();
    let (_, secs) = split(&plain);
    let meta = &secs
        .iter()
        .find(|s| &s.tag == b"META")
        .expect("META")
        .payload;
    let meta: serde_json::Value = serde_json::from_slice(meta).expect("META is JSON");
    assert!(meta.get("source").is_none(), "{meta}");
    let back = CagerFile::from_bytes(&plain, Path::new("plain.cager")).expect("reads");
    assert_eq!(back.header.source, None);

    let mut with = sample();
    with.header.source = Some("/captures/crane".to_string());
    let bytes = with.to_bytes().expect("encodes");
    let back = CagerFile::from_bytes(&bytes, Path::new("with.cager")).expect("reads");
    assert_eq!(back.header.source.as_deref(), Some("/captures/crane"));
    assert_eq!(back, with);

    // The streaming writer stores it too, with the same bytes.
    let dir = tempfile::tempdir().expect("tempdir");
    let path = dir.path().join("s.cager");
    let mut w = CagerWriter::create(&path, &with.header).expect("create");
    for k in 0..with.frame_count() {
        w.push_cage(&cage_points(&with, k)).expect("push");
    }
    w.finish(&with.summary).expect("finish");
    assert_eq!(std::fs::read(&path).expect("read"), bytes);
}

#[test]
fn coordinates_choice_round_trips_as_version_2_and_mvc_stays_version_1() {
    use cager::coords::{CageCoordinates, Coordinates};
    let version = |b: &[u8]| u32::from_le_bytes(b[8..12].try_into().unwrap());
    let dir = tempfile::tempdir().unwrap();
    let mut f = sample();
    f.header
        .set_coords(Coordinates::Harmonic { resolution: 48 });
    assert_eq!(f.header.coordinates, "harmonic");
    let bytes = f.to_bytes().unwrap();
    assert_eq!(version(&bytes), 2);
    let back = CagerFile::from_bytes(&bytes, Path::new("h.cager")).unwrap();
    assert_eq!(back, f);
    assert_eq!(
        back.header.coords().unwrap(),
        Coordinates::Harmonic { resolution: 48 }
    );
    // The streaming writer stores the same bytes.
    let path = dir.path().join("h.cager");
    let mut w = CagerWriter::create(&path, &f.header).unwrap();
    for k in 0..f.frame_count() {
        w.push_cage(&cage_points(&f, k)).unwrap();
    }
    w.finish(&f.summary).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), bytes);
    // Φ is rebuilt with the stored choice: harmonic differs from MVC on this mesh.
    let harm = back.header.rest_coordinates().unwrap();
    let expect = Coordinates::Harmonic { resolution: 48 }
        .compute(
            &f.header.rest_cage.vertices,
            &f.header.rest_cage.faces,
            &f.header.rest_mesh.vertices,
        )
        .unwrap();
    assert_eq!(harm, expect);

    // MVC has no parameters: version 1, as older writers made it, and no new META key.
    f.header.set_coords(Coordinates::MeanValue);
    let v1 = f.to_bytes().unwrap();
    assert_eq!(version(&v1), 1);
    assert!(!String::from_utf8_lossy(&v1).contains("coordinate_params"));
    let old = CagerFile::from_bytes(&v1, Path::new("old.cager")).unwrap();
    assert_eq!(old.header.coords().unwrap(), Coordinates::MeanValue);
    let mvc = old.header.rest_coordinates().unwrap();
    assert!(
        (0..mvc.nrows())
            .any(|i| (0..mvc.ncols()).any(|j| (mvc[(i, j)] - harm[(i, j)]).abs() > 1e-3)),
        "MVC and harmonic Φ should differ"
    );
    // A name this build does not know is refused when Φ is needed, naming it.
    let mut unknown = sample();
    unknown.header.coordinates = "green".into();
    let e = unknown.header.rest_coordinates().unwrap_err().to_string();
    assert!(e.contains("'green'"), "{e}");
}

/// A `.cager` whose rest cage is closed and oriented but degenerate opens (the container checks
/// structure, not geometry); its Φ is then refused, naming the mesh vertex, never NaN.
#[test]
fn a_degenerate_rest_cage_gives_an_error_not_nan_coordinates() {
    let mut file = sample();
    file.header.rest_cage = common::overflowing_tetrahedron();
    file.header
        .set_coords(cager::coords::Coordinates::MeanValue);
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("degenerate.cager");
    file.write(&path).unwrap();
    let back = CagerFile::read(&path).unwrap();
    match back.header.rest_coordinates() {
        Err(cager::Error::DegenerateCage { vertex, .. }) => assert!(vertex < 9, "{vertex}"),
        other => panic!("expected a degenerate-cage error, got {other:?}"),
    }
}

/// A refused file is `Error::Container` with a typed cause carrying the element at fault, and
/// the message is the cause's, after the path.
#[test]
fn refusals_are_typed_and_name_the_element() {
    use cager::container::ContainerError;
    let c = edited(b"HNDL", |p| put_u32(p, 8 + 8, 7));
    let path = Path::new("typed.cager");
    match CagerFile::from_bytes(&c, path) {
        Err(cager::Error::Container { path: p, error }) => {
            assert_eq!(p, path);
            match *error {
                ContainerError::HandleRepeats { handle, row, .. } => {
                    assert_eq!((handle, row), (2, 7))
                }
                ref e => panic!("expected a repeated handle, got {e:?}"),
            }
        }
        other => panic!("expected a container error, got {other:?}"),
    }
    let mut bad = sample_bytes();
    bad[..5].copy_from_slice(b"XXXXX");
    match CagerFile::from_bytes(&bad, path) {
        Err(cager::Error::Container { error, .. }) => {
            assert_eq!(*error, ContainerError::BadMagic { text_mode: false })
        }
        other => panic!("expected bad magic, got {other:?}"),
    }
}
