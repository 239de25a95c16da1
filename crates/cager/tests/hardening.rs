//! Hostile and extreme inputs: many frames, unsafe frame names, gzip bombs, glTF buffer URIs,
//! byte order marks, error messages, deterministic output.

mod common;

use std::path::{Path, PathBuf};

use cager::container::CagerFile;
use cager::fit::apply_cage;
use cager::{Error, Point, TriMesh};
use common::octahedron;

/// 100 000 frames reconstructed in parallel, as `cager reconstruct` does (each frame applies
/// Φ in its own rayon task), and written to a point cache: neither overflows a stack.
#[test]
fn hundred_thousand_frames_reconstruct_in_bounded_stack() {
    let f = 100_000;
    let file = common::translated_cager(f);
    let phi = file.header.rest_coordinates().unwrap();
    let frames: Vec<Vec<Point>> = cager::par_map_in_order(0..f, |k| {
        Ok::<_, Error>(apply_cage(phi.as_ref(), &file.cage_f64(k)))
    })
    .unwrap();
    assert_eq!(frames.len(), f);
    // Translation is reproduced exactly by MVC (linear precision).
    let last = &frames[f - 1];
    let dx = (f - 1) as f32 / f as f32;
    assert!(
        (last[0][0] - (0.1 + dx as f64)).abs() < 1e-5,
        "{:?}",
        last[0]
    );
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.pc2");
    cager::io::write_animation(
        &out,
        &file.header.rest_mesh,
        &file.header.frame_names,
        &cager::io::uniform_times(file.header.frame_names.len(), 30.0),
        &|k| Ok(apply_cage(phi.as_ref(), &file.cage_f64(k))),
        &|_, _| {},
    )
    .unwrap();
    let cache = cager::io::PointCache::open(&out).unwrap();
    assert_eq!(cache.frames, f);
}

// ---------------------------------------------------------------- frame names

/// The `.cager` bytes of `file` with META's frame names replaced by `names` (CRC recomputed),
/// as a hostile writer would make them.
fn with_frame_names(file: &CagerFile, names: &[&str]) -> Vec<u8> {
    let bytes = file.to_bytes().unwrap();
    let mut out = bytes[..20].to_vec();
    let mut pos = 20;
    while pos < bytes.len() {
        let tag = &bytes[pos..pos + 4];
        let len = u64::from_le_bytes(bytes[pos + 4..pos + 12].try_into().unwrap()) as usize;
        let mut payload = bytes[pos + 16..pos + 16 + len].to_vec();
        if tag == b"META" {
            let mut meta: serde_json::Value = serde_json::from_slice(&payload).unwrap();
            meta["frame_names"] = serde_json::json!(names);
            payload = serde_json::to_vec(&meta).unwrap();
        }
        out.extend_from_slice(tag);
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        out.extend_from_slice(&payload);
        pos += 16 + len;
    }
    out
}

const BAD_NAMES: [&str; 10] = [
    "../../../victim/x",
    "/abs/path",
    "a\\b",
    "",
    ".",
    "..",
    "a\0b",
    "c:x",
    "tab\there",
    "same", // with "SAME" below: equal ignoring case
];

#[test]
fn cager_frame_names_that_escape_the_folder_are_refused_on_read_and_write() {
    let file = common::translated_cager(2);
    let long = "x".repeat(300);
    let mut cases: Vec<[&str; 2]> = BAD_NAMES.iter().map(|n| [*n, "ok"]).collect();
    cases.pop();
    cases.push(["same", "SAME"]);
    cases.push(["ok", long.as_str()]);
    // The rewriting itself is sound: good names read back.
    let good = with_frame_names(&file, &["a", "b"]);
    assert_eq!(
        CagerFile::from_bytes(&good, Path::new("g.cager"))
            .unwrap()
            .header
            .frame_names,
        ["a", "b"]
    );
    let dir = tempfile::tempdir().unwrap();
    for names in cases {
        let bytes = with_frame_names(&file, &names);
        let e = CagerFile::from_bytes(&bytes, Path::new("hostile.cager"))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("hostile.cager") && e.contains("frame ") && e.contains("META"),
            "{names:?}: {e}"
        );
        let mut bad = file.clone();
        bad.header.frame_names = names.iter().map(|s| s.to_string()).collect();
        let out = dir.path().join("w.cager");
        let e = bad.write(&out).unwrap_err().to_string();
        assert!(
            e.contains("w.cager") && e.contains("frame "),
            "{names:?}: {e}"
        );
        assert!(!out.exists());
        let e = cager::container::CagerWriter::create(&out, &bad.header).unwrap_err();
        assert!(e.to_string().contains("frame "), "{e}");
    }
}

#[test]
fn cgz_encoder_refuses_repeated_and_unsafe_frame_names() {
    let file = common::translated_cager(2);
    let phi = file.header.rest_coordinates().unwrap();
    let cages: Vec<Vec<Point>> = (0..2).map(|k| file.cage_f64(k)).collect();
    let frames: Vec<Vec<Point>> = cages.iter().map(|c| apply_cage(phi.as_ref(), c)).collect();
    for names in [["x", "x"], ["x", "X"], ["..", "x"], ["x", "a/b"]] {
        let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        let input = cager::codec::CodecInput {
            rest_mesh: &file.header.rest_mesh,
            rest_cage: &file.header.rest_cage,
            cages: &cages,
            frames: &frames,
            frame_names: &names,
        };
        let e = cager::codec::compress(&input, &Default::default(), &|_, _, _| {})
            .map(|_| ())
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("frame 1") || e.contains("frame 0"),
            "{names:?}: {e}"
        );
    }
}

#[test]
fn file_lists_get_unique_safe_frame_names() {
    let mut files: Vec<PathBuf> = ["a/mesh.obj", "b/mesh.obj", "c/mesh.obj.gz", "d/MESH.ply"]
        .iter()
        .map(PathBuf::from)
        .collect();
    files.push(PathBuf::from("e/a:b.obj"));
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        files.push(PathBuf::from(std::ffi::OsStr::from_bytes(b"f/\xff.obj")));
        files.push(PathBuf::from(std::ffi::OsStr::from_bytes(b"f/\xfe.obj")));
    }
    let source = cager::io::FrameSource::from_files(files.clone()).unwrap();
    let names: Vec<String> = (0..source.len()).map(|k| source.frame_name(k)).collect();
    assert_eq!(names.len(), files.len());
    cager::io::check_frame_names(&names).unwrap_or_else(|e| panic!("{names:?}: {e}"));
    // Distinct names are kept as they are.
    let plain = cager::io::FrameSource::from_files(vec!["x/f1.obj".into(), "x/f2.obj".into()]);
    let plain = plain.unwrap();
    assert_eq!([plain.frame_name(0), plain.frame_name(1)], ["f1", "f2"]);
}

// ---------------------------------------------------------------- gzip bombs

fn gzip(data: &[u8]) -> Vec<u8> {
    use std::io::Write;
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    enc.write_all(data).unwrap();
    enc.finish().unwrap()
}

/// Every gzip reader (mesh, point cache, glTF) stops at the ratio limit, and the limits can be
/// raised or lowered through the environment. One test: it sets process-wide variables.
#[test]
fn gzip_bombs_are_refused_by_every_reader() {
    use std::io::Write;
    // 200 MB of zeros as a gzip stream of about 200 KB, written a chunk at a time.
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    let chunk = vec![0u8; 1 << 20];
    for _ in 0..200 {
        enc.write_all(&chunk).unwrap();
    }
    let bomb = enc.finish().unwrap();
    assert!(bomb.len() < 2 << 20, "{}", bomb.len());
    let dir = tempfile::tempdir().unwrap();
    let mesh = dir.path().join("bomb.obj.gz");
    let cache = dir.path().join("bomb.pc2.gz");
    let glb = dir.path().join("bomb.glb.gz");
    for p in [&mesh, &cache, &glb] {
        std::fs::write(p, &bomb).unwrap();
    }
    let errors = [
        cager::io::read_mesh(&mesh).map(|_| ()).unwrap_err(),
        cager::io::PointCache::open(&cache).map(|_| ()).unwrap_err(),
        cager::io::GltfAnimation::read(&glb, None)
            .map(|_| ())
            .unwrap_err(),
    ];
    for e in errors {
        let e = e.to_string();
        assert!(
            e.contains("bomb.") && e.contains("CAGER_MAX_GUNZIP_RATIO=100"),
            "{e}"
        );
    }

    // The absolute limit, lowered: a small honest file is refused, naming that variable.
    let obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n".repeat(100);
    let small = dir.path().join("small.obj.gz");
    std::fs::write(&small, gzip(obj.as_bytes())).unwrap();
    assert_eq!(cager::io::read_mesh(&small).unwrap().vertices.len(), 300);
    std::env::set_var("CAGER_MAX_GUNZIP_BYTES", "1000");
    let e = cager::io::read_mesh(&small).unwrap_err().to_string();
    assert!(e.contains("CAGER_MAX_GUNZIP_BYTES=1000"), "{e}");
    std::env::set_var("CAGER_MAX_GUNZIP_BYTES", "lots");
    let e = cager::io::read_mesh(&small).unwrap_err().to_string();
    assert!(e.contains("CAGER_MAX_GUNZIP_BYTES"), "{e}");
    std::env::remove_var("CAGER_MAX_GUNZIP_BYTES");
    // The ratio limit, raised: the bomb is decompressed and fails as a mesh instead.
    std::env::set_var("CAGER_MAX_GUNZIP_RATIO", "100000");
    let e = cager::io::read_mesh(&mesh).unwrap_err().to_string();
    std::env::remove_var("CAGER_MAX_GUNZIP_RATIO");
    assert!(!e.contains("CAGER_MAX_GUNZIP"), "{e}");
}

// ---------------------------------------------------------------- glTF

/// A `.gltf` with one triangle and a translation animation keyed at 0 s and `t_end` s, its
/// buffer at `uri` (`None`: embedded as a data: URI).
fn gltf_json(t_end: f32, uri: Option<&str>) -> (String, Vec<u8>) {
    use base64::Engine;
    let mut bin = Vec::new();
    for v in [0f32, 0., 0., 1., 0., 0., 0., 1., 0.] {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    for i in [0u32, 1, 2] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    for t in [0f32, t_end] {
        bin.extend_from_slice(&t.to_le_bytes());
    }
    for v in [0f32, 0., 0., 1., 0., 0.] {
        bin.extend_from_slice(&v.to_le_bytes());
    }
    let uri = uri.map_or_else(
        || {
            format!(
                "data:application/octet-stream;base64,{}",
                base64::engine::general_purpose::STANDARD.encode(&bin)
            )
        },
        str::to_string,
    );
    let json = serde_json::json!({
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "buffers": [{"byteLength": bin.len(), "uri": uri}],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": 36},
            {"buffer": 0, "byteOffset": 36, "byteLength": 12},
            {"buffer": 0, "byteOffset": 48, "byteLength": 8},
            {"buffer": 0, "byteOffset": 56, "byteLength": 24},
        ],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
             "min": [0, 0, 0], "max": [1, 1, 0]},
            {"bufferView": 1, "componentType": 5125, "count": 3, "type": "SCALAR"},
            {"bufferView": 2, "componentType": 5126, "count": 2, "type": "SCALAR",
             "min": [0], "max": [t_end]},
            {"bufferView": 3, "componentType": 5126, "count": 2, "type": "VEC3"},
        ],
        "animations": [{
            "samplers": [{"input": 2, "output": 3}],
            "channels": [{"sampler": 0, "target": {"node": 0, "path": "translation"}}],
        }],
    });
    (json.to_string(), bin)
}

#[test]
fn gltf_buffer_uris_stay_in_the_gltf_folder() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("model");
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let (_, bin) = gltf_json(1.0, None);
    std::fs::write(root.path().join("victim.bin"), &bin).unwrap();
    std::fs::write(dir.join("sub/ok%.bin"), &bin).unwrap();
    let outside = root.path().join("victim.bin");
    let mut uris = vec![
        "../victim.bin".to_string(),
        "sub/../../victim.bin".to_string(),
        outside.display().to_string(),
        "/dev/zero".to_string(),
        "file:///dev/zero".to_string(),
        "sub".to_string(),
    ];
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&outside, dir.join("link.bin")).unwrap();
        uris.push("link.bin".into());
        let fifo = dir.join("fifo.bin");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        if made.is_ok_and(|s| s.success()) {
            uris.push("fifo.bin".into());
        } else {
            eprintln!("skipping the FIFO case: mkfifo failed");
        }
    }
    for uri in &uris {
        let (json, _) = gltf_json(1.0, Some(uri));
        let path = dir.join("a.gltf");
        std::fs::write(&path, json).unwrap();
        let e = cager::io::GltfAnimation::read(&path, None)
            .map(|_| ())
            .unwrap_err()
            .to_string();
        assert!(e.contains("a.gltf") && e.contains("buffer 0"), "{uri}: {e}");
    }
    // A relative, percent-encoded path below the folder is read.
    let (json, _) = gltf_json(1.0, Some("sub/ok%25.bin"));
    let path = dir.join("b.gltf");
    std::fs::write(&path, json).unwrap();
    let anim = cager::io::GltfAnimation::read(&path, None).unwrap();
    assert_eq!(anim.vertex_count(), 3);
}

#[test]
fn gltf_frame_count_is_checked_before_sampling() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("long.gltf");
    std::fs::write(&path, gltf_json(3.0e5, None).0).unwrap();
    let anim = cager::io::GltfAnimation::read(&path, None).unwrap();
    assert_eq!(anim.sample_times(None).unwrap().len(), 2);
    let e = anim.sample_times(Some(30.0)).unwrap_err().to_string();
    assert!(
        e.contains("long.gltf") && e.contains("CAGER_MAX_FRAMES"),
        "{e}"
    );
    // A sane rate on the same keys is fine.
    assert_eq!(anim.sample_times(Some(1.0e-3)).unwrap().len(), 301);
}

// ---------------------------------------------------------------- text and messages

#[test]
fn a_utf8_byte_order_mark_does_not_drop_the_first_line() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("bom.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
        ("bom.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
        (
            "bom.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n\
             property float z\nelement face 1\nproperty list uchar int vertex_indices\n\
             end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
        ),
    ];
    for (name, text) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, format!("\u{feff}{text}")).unwrap();
        let m = cager::io::read_mesh(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.vertices.len(), 3, "{name}");
        assert_eq!(m.vertices[0], [0.0; 3], "{name}");
        assert_eq!(m.faces, [[0, 1, 2]], "{name}");
    }
}

/// The message with its whole `source()` chain, as anyhow's `{:#}` prints it.
fn chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut cur = e.source();
    while let Some(c) = cur {
        s.push_str(": ");
        s.push_str(&c.to_string());
        cur = c.source();
    }
    s
}

#[test]
fn a_missing_file_states_the_os_error_once() {
    let dir = tempfile::tempdir().unwrap();
    let e = cager::io::read_mesh(&dir.path().join("nope.obj")).unwrap_err();
    let text = chain(&e);
    assert!(text.contains("nope.obj"), "{text}");
    let os = std::io::Error::from(std::io::ErrorKind::NotFound).to_string();
    let once = std::io::Error::from_raw_os_error(2).to_string();
    assert_eq!(text.matches(&once).count(), 1, "{text} ({os})");
}

#[test]
fn coordinate_errors_name_the_cage() {
    let mut mesh = TriMesh::new(
        vec![[0.1, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, -0.1]],
        vec![[0, 1, 2]],
    );
    // Finite, but so far away that every mean value weight underflows.
    mesh.vertices[1] = [1e300, 0.0, 0.0];
    let e = cager::pipeline::prepare(
        mesh,
        octahedron(),
        "my_cage.obj",
        &Default::default(),
        &|_| {},
    )
    .map(|_| ())
    .unwrap_err()
    .to_string();
    assert!(e.contains("my_cage.obj") && e.contains("point 1"), "{e}");
}

// ---------------------------------------------------------------- determinism

/// 12 frames of a bending, breathing ellipsoid inside an octahedron cage, in memory.
fn bending_source() -> (cager::io::FrameSource, TriMesh) {
    let rest = common::ellipsoid(3, [0.5, 0.4, 0.3], [0.0; 3]);
    let frames: Vec<Vec<Point>> = (0..12)
        .map(|k| {
            let s = k as f64 / 11.0;
            rest.vertices
                .iter()
                .map(|p| {
                    let a = 0.4 * s * p[0];
                    let (c, d) = (a.cos(), a.sin());
                    [
                        p[0] * c - p[1] * d,
                        p[0] * d + p[1] * c,
                        p[2] * (1.0 + 0.2 * s),
                    ]
                })
                .collect()
        })
        .collect();
    let anim = cager::io::BakedAnimation {
        faces: rest.faces.clone(),
        times: (0..12).map(|k| k as f64 / 30.0).collect(),
        frames,
        name: "bend".into(),
    };
    let mut cage = octahedron();
    for p in &mut cage.vertices {
        *p = p.map(|c| 1.5 * c);
    }
    (cager::io::FrameSource::from_baked(anim).unwrap(), cage)
}

fn pool(threads: usize) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
}

/// With the compact factor (Φ turned into maxvol's B in place), the `.cager` bytes do not
/// depend on the thread count either.
#[test]
fn compact_factor_bytes_do_not_depend_on_threads() {
    let (source, cage) = bending_source();
    let dir = tempfile::tempdir().unwrap();
    let options = cager::pipeline::SequenceOptions {
        fit: cager::fit::FitOptions {
            factor: cager::fit::FitFactor::Compact,
            ..Default::default()
        },
        ..Default::default()
    };
    let bytes: Vec<Vec<u8>> = [1, 3, 2]
        .into_iter()
        .enumerate()
        .map(|(run, threads)| {
            let path = dir.path().join(format!("compact{run}.cager"));
            pool(threads)
                .install(|| {
                    cager::pipeline::fit_to_file(
                        &source,
                        cage.clone(),
                        "octahedron",
                        &options,
                        &path,
                        &Default::default(),
                    )
                })
                .unwrap();
            std::fs::read(&path).unwrap()
        })
        .collect();
    assert!(bytes[0] == bytes[1] && bytes[0] == bytes[2]);
    let file = CagerFile::from_bytes(&bytes[0], Path::new("compact0.cager")).unwrap();
    assert_eq!(file.header.params["fit"]["factor"], "compact");
}

/// Identical input gives byte-identical `.cager` and `.cgz` files with 1 and 3 threads (timings
/// stay in the returned report, out of the file).
#[test]
fn cager_and_cgz_bytes_do_not_depend_on_threads_or_time() {
    let (source, cage) = bending_source();
    let dir = tempfile::tempdir().unwrap();
    let mut cager_bytes = Vec::new();
    let mut cgz_bytes = Vec::new();
    for (run, threads) in [1, 3, 3].into_iter().enumerate() {
        let path = dir.path().join(format!("run{run}.cager"));
        let report = pool(threads)
            .install(|| {
                cager::pipeline::fit_to_file(
                    &source,
                    cage.clone(),
                    "octahedron",
                    &Default::default(),
                    &path,
                    &Default::default(),
                )
            })
            .unwrap();
        assert!(report.file.is_none(), "the content is kept only when asked");
        let report = report.report;
        assert!(report.times.total > 0.0);
        cager_bytes.push(std::fs::read(&path).unwrap());
        let file = CagerFile::read(&path).unwrap();
        let cages: Vec<Vec<Point>> = (0..file.frame_count()).map(|k| file.cage_f64(k)).collect();
        let frames: Vec<Vec<Point>> = (0..source.len())
            .map(|k| source.read_frame(k).unwrap().vertices)
            .collect();
        let input = cager::codec::CodecInput {
            rest_mesh: &file.header.rest_mesh,
            rest_cage: &file.header.rest_cage,
            cages: &cages,
            frames: &frames,
            frame_names: &file.header.frame_names,
        };
        let options = cager::codec::CompressOptions {
            max_error: Some(0.05),
            ..Default::default()
        };
        let (bytes, _) = pool(threads)
            .install(|| cager::codec::compress(&input, &options, &|_, _, _| {}))
            .unwrap();
        cgz_bytes.push(bytes);
    }
    for k in 1..3 {
        assert!(cager_bytes[0] == cager_bytes[k], ".cager run {k} differs");
        assert!(cgz_bytes[0] == cgz_bytes[k], ".cgz run {k} differs");
    }
    // The stored summary keeps everything but the timings, and reads back as a report.
    let file = CagerFile::from_bytes(&cager_bytes[0], Path::new("run0.cager")).unwrap();
    assert!(file.summary.get("times").is_none(), "{}", file.summary);
    let r: cager::pipeline::FitReport = serde_json::from_value(file.summary).unwrap();
    assert_eq!(r.frames, 12);
}

// ---------------------------------------------------------------- GLB size

/// Frame k of a 50-vertex strip: the rest strip raised by k / 1000 and waved.
fn strip_frame(k: usize) -> Vec<Point> {
    (0..50)
        .map(|i| {
            let x = i as f64 / 49.0;
            [
                x,
                (i % 2) as f64,
                0.001 * k as f64 + 0.1 * (x * 6.0 + k as f64 * 0.01).sin(),
            ]
        })
        .collect()
}

fn strip() -> TriMesh {
    TriMesh::new(strip_frame(0), (0..48).map(|i| [i, i + 1, i + 2]).collect())
}

fn write_strip_glb(path: &Path, f: usize) -> u64 {
    let names: Vec<String> = (0..f).map(|k| format!("f{k}")).collect();
    cager::io::write_glb_animation(
        path,
        &strip(),
        &names,
        &cager::io::uniform_times(f, 30.0),
        &|k| Ok(strip_frame(k)),
        &|_, _| {},
    )
    .unwrap();
    std::fs::metadata(path).unwrap().len()
}

/// A written GLB grows linearly with the frame count (one weight per target per key would be
/// F²: 1.6 GB at 20 000 frames), and the chunked layout plays every frame, blending across
/// the seams, and reads back as one mesh. Run with `--nocapture` for the sizes.
#[test]
fn glb_size_grows_linearly_and_every_frame_plays() {
    let dir = tempfile::tempdir().unwrap();
    let mut sizes = Vec::new();
    for f in [100, 1000, 20_000] {
        let size = write_strip_glb(&dir.path().join(format!("s{f}.glb")), f);
        eprintln!(
            "GLB of {f} frames x 50 vertices: {size} bytes ({} per frame)",
            size / f as u64
        );
        sizes.push(size);
    }
    // 20x the frames, at most 22x the bytes (F² would be 400x).
    assert!(sizes[2] < 22 * sizes[1], "{sizes:?}");
    assert!(sizes[2] < 60_000_000, "{sizes:?}");

    // 600 frames: three meshes of 256 frames that take turns; the reader gives the one shown.
    let path = dir.path().join("s600.glb");
    write_strip_glb(&path, 600);
    let anim = cager::io::GltfAnimation::read(&path, None).unwrap();
    let n = 50;
    assert_eq!(anim.vertex_count(), n);
    let times = anim.sample_times(None).unwrap();
    assert_eq!(times.len(), 600);
    let close = |a: &[Point], b: &[Point], what: &str| {
        assert_eq!(a.len(), b.len(), "{what}");
        for (p, q) in a.iter().zip(b) {
            assert!(
                (0..3).all(|c| (p[c] - q[c]).abs() < 1e-5),
                "{what}: {p:?} vs {q:?}"
            );
        }
    };
    for k in [0, 1, 255, 256, 300, 511, 512, 599] {
        let m = anim.evaluate(times[k]).unwrap();
        assert_eq!(m.faces, strip().faces, "frame {k}");
        close(&m.vertices, &strip_frame(k), &format!("frame {k}"));
    }
    // Across the seam between frames 255 and 256 the first mesh blends the two.
    let m = anim.evaluate((times[255] + times[256]) / 2.0).unwrap();
    let (a, b) = (strip_frame(255), strip_frame(256));
    let mid: Vec<Point> = a
        .iter()
        .zip(&b)
        .map(|(p, q)| std::array::from_fn(|c| (p[c] + q[c]) / 2.0))
        .collect();
    close(&m.vertices, &mid, "seam");
}
