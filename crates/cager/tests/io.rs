//! Tests of cager::io: round trips, hand-made files of every supported flavour, real data, and
//! every kind of bad input (which must give an error naming the file and line, never a panic).

mod common;

use std::io::Write;
use std::path::{Path, PathBuf};

use cager::io::{
    atomic_write, atomic_write_bytes, list_frame_files, natural_cmp, parse_md2, parse_mesh,
    read_md2, read_mesh, read_npy, write_mesh, write_npy, write_obj, CoordPrecision, FrameSource,
    MeshFormat, ObjFrameWriter,
};
use cager::TriMesh;
use common::data_dir;

fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

fn write_file(dir: &Path, name: &str, bytes: &[u8]) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

/// Reads `bytes` saved as `name` and returns the error message (the read must fail).
fn err_of(name: &str, bytes: &[u8]) -> String {
    let d = tmp();
    let p = write_file(d.path(), name, bytes);
    match read_mesh(&p) {
        Ok(m) => panic!(
            "{name}: expected an error, got {} vertices",
            m.vertices.len()
        ),
        Err(e) => e.to_string(),
    }
}

/// The read fails with a message naming the file and `file:line:`.
fn assert_line_err(name: &str, bytes: &[u8], line: usize, words: &[&str]) {
    let msg = err_of(name, bytes);
    assert!(
        msg.contains(&format!("{name}:{line}:")),
        "{name}: no line {line} in: {msg}"
    );
    for w in words {
        assert!(msg.contains(w), "{name}: '{w}' missing in: {msg}");
    }
}

/// The read fails with a message naming the file and containing `words`.
fn assert_file_err(name: &str, bytes: &[u8], words: &[&str]) {
    let msg = err_of(name, bytes);
    assert!(msg.contains(name), "{name}: file name missing in: {msg}");
    for w in words {
        assert!(msg.contains(w), "{name}: '{w}' missing in: {msg}");
    }
}

/// A mesh whose coordinates need all 17 significant digits, with an unused vertex.
fn awkward_mesh() -> TriMesh {
    let vertices = vec![
        [0.1, 1.0 / 3.0, -2.0 / 7.0],
        [std::f64::consts::PI, -1e-300, 2.5e17],
        [123456789.0 + 1.0 / 7.0, -0.0, 5e-324],
        [1.0, 2.0, 3.0],
        [-7.75, 0.30000000000000004, 1e300],
    ];
    let faces = vec![[0, 1, 2], [2, 1, 4], [4, 0, 2]];
    TriMesh { vertices, faces }
}

fn bits(m: &TriMesh) -> Vec<[u64; 3]> {
    m.vertices.iter().map(|p| p.map(f64::to_bits)).collect()
}

#[test]
fn round_trips_are_bit_exact_for_every_format() {
    let d = tmp();
    let mesh = awkward_mesh();
    for name in [
        "m.obj", "m.off", "m.ply", "m.obj.gz", "m.off.gz", "m.ply.gz", "M.OBJ",
    ] {
        let p = d.path().join(name);
        write_mesh(&p, &mesh).unwrap();
        let bytes = std::fs::read(&p).unwrap();
        assert_eq!(
            name.ends_with(".gz"),
            bytes.starts_with(&[0x1f, 0x8b]),
            "{name}"
        );
        let back = read_mesh(&p).unwrap();
        assert_eq!(bits(&back), bits(&mesh), "{name}");
        assert_eq!(back.faces, mesh.faces, "{name}");
    }
    // Rewriting replaces the file.
    let p = d.path().join("m.obj");
    let small = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2]],
    );
    write_mesh(&p, &small).unwrap();
    assert_eq!(read_mesh(&p).unwrap(), small);
    // No temporary files are left behind.
    let names: Vec<String> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(names.iter().all(|n| !n.contains(".tmp.")), "{names:?}");
}

#[test]
fn obj_frame_writer_round_trips_at_its_precision() {
    // Awkward values: tiny, huge, negative zero, integers, and ones with 17 significant digits.
    let v: Vec<[f64; 3]> = vec![
        [0.1, -0.0, 1e-300],
        [123456789.12345679, -2.0, 3.0e21],
        [std::f64::consts::PI, -std::f64::consts::E, 7.0 / 3.0],
    ];
    let faces = vec![[0, 1, 2], [2, 1, 0]];
    let d = tmp();
    for precision in [CoordPrecision::F64, CoordPrecision::F32] {
        let w = ObjFrameWriter::new(3, &faces, precision).unwrap();
        let mut buf = Vec::new();
        w.write(&mut buf, &v).unwrap();
        let path = write_file(d.path(), "p.obj", &buf);
        let back = read_mesh(&path).unwrap();
        assert_eq!(back.faces, faces);
        for (a, b) in v.iter().zip(&back.vertices) {
            for c in 0..3 {
                match precision {
                    // Lossless: the very same double.
                    CoordPrecision::F64 => assert_eq!(a[c].to_bits(), b[c].to_bits()),
                    // The f32 nearest to the value, nothing coarser.
                    CoordPrecision::F32 => assert_eq!(b[c] as f32, a[c] as f32, "{a:?} {b:?}"),
                }
            }
        }
        // The same writer serves any number of frames, and refuses a frame of another size.
        let mut again = Vec::new();
        w.write(&mut again, &v).unwrap();
        assert_eq!(again, buf);
        assert!(w.write(&mut Vec::new(), &v[..2]).is_err());
    }
    // f32 text is shorter than f64 text for values that are not f32-exact.
    let long = |p| {
        let mut b = Vec::new();
        ObjFrameWriter::new(3, &faces, p)
            .unwrap()
            .write(&mut b, &v)
            .unwrap();
        b.len()
    };
    assert!(long(CoordPrecision::F32) < long(CoordPrecision::F64));
    assert!(ObjFrameWriter::new(2, &faces, CoordPrecision::F64).is_err());
}

#[test]
fn write_mesh_rejects_bad_meshes_and_extensions() {
    let d = tmp();
    let bad = TriMesh::new(vec![[0.0; 3]; 3], vec![[0, 1, 3]]);
    assert!(write_mesh(&d.path().join("a.obj"), &bad).is_err());
    let nan = TriMesh::new(vec![[f64::NAN, 0.0, 0.0]; 3], vec![[0, 1, 2]]);
    assert!(write_mesh(&d.path().join("a.off"), &nan).is_err());
    let ok = TriMesh::new(vec![[0.0; 3]; 3], vec![[0, 1, 2]]);
    let e = write_mesh(&d.path().join("a.stl"), &ok)
        .unwrap_err()
        .to_string();
    assert!(e.contains("a.stl") && e.contains("extension"), "{e}");
    assert!(!d.path().join("a.obj").exists() && !d.path().join("a.off").exists());
    // write_obj itself refuses out-of-range faces.
    let mut buf = Vec::new();
    assert!(write_obj(&mut buf, &bad.vertices, &bad.faces).is_err());
    write_obj(&mut buf, &ok.vertices, &ok.faces).unwrap();
    assert_eq!(
        String::from_utf8(buf).unwrap(),
        "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n"
    );
}

#[test]
fn obj_keeps_unused_vertices_in_file_order() {
    let d = tmp();
    let src = "# header\nv 9 9 9\nv 0 0 0\nv 1 0 0\nv 7 7 7\nv 0 1 0\nv 8 8 8\nf 3 5 2\n";
    let m = read_mesh(&write_file(d.path(), "u.obj", src.as_bytes())).unwrap();
    assert_eq!(
        m.vertices,
        vec![
            [9.0; 3],
            [0.0; 3],
            [1.0, 0.0, 0.0],
            [7.0; 3],
            [0.0, 1.0, 0.0],
            [8.0; 3]
        ]
    );
    assert_eq!(m.faces, vec![[2, 4, 1]]);
}

#[test]
fn obj_index_forms_negative_indices_and_ignored_lines() {
    let d = tmp();
    let src =
        "mtllib a.mtl\r\no thing\r\nv 0 0 0 1.0\r\nv 1 0 0 0.5 0.5 0.5\r\nv 1 1 0\r\nv 0 1 0\r\n\
               vn 0 0 1\r\nvt 0 0\r\ng grp\r\ns off\r\nusemtl m\r\n\
               f 1/1/1 2/1/1 3//1\r\nf -4 -2 -1   # relative\r\nf 2/1 3 4\r\n\tf  1 2 4  \r\n";
    let m = read_mesh(&write_file(d.path(), "n.obj", src.as_bytes())).unwrap();
    assert_eq!(m.vertices.len(), 4);
    assert_eq!(m.vertices[1], [1.0, 0.0, 0.0]);
    assert_eq!(m.faces, vec![[0, 1, 2], [0, 2, 3], [1, 2, 3], [0, 1, 3]]);
    // Relative indices count back from the vertices defined so far.
    let src = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -1 -3 -4\n";
    let m = read_mesh(&write_file(d.path(), "r.obj", src.as_bytes())).unwrap();
    assert_eq!(m.faces, vec![[0, 1, 2], [3, 1, 0]]);
    // Faces may refer to vertices defined further down.
    let src = "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    let m = read_mesh(&write_file(d.path(), "fwd.obj", src.as_bytes())).unwrap();
    assert_eq!(m.faces, vec![[0, 1, 2]]);
}

#[test]
fn polygons_are_fan_triangulated() {
    let d = tmp();
    let obj = "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4\nf 1 2 3 4 5\n";
    let m = read_mesh(&write_file(d.path(), "q.obj", obj.as_bytes())).unwrap();
    assert_eq!(
        m.faces,
        vec![[0, 1, 2], [0, 2, 3], [0, 1, 2], [0, 2, 3], [0, 3, 4]]
    );
    let off = "OFF\n5 1 0\n0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 4 3 2 1 0\n";
    let m = read_mesh(&write_file(d.path(), "q.off", off.as_bytes())).unwrap();
    assert_eq!(m.faces, vec![[4, 3, 2], [4, 2, 1], [4, 1, 0]]);
}

#[test]
fn off_variants() {
    let d = tmp();
    let expect = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.5]],
        vec![[0, 1, 2], [0, 2, 3]],
    );
    let variants = [
        "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1.5\n3 0 1 2\n3 0 2 3\n",
        "# comment\n\nOFF 4 2 5 # counts on the header line\n0 0 0\n1 0 0\n0 1 0\n0 0 1.5\n3 0 1 2\n3 0 2 3",
        "COFF\r\n4 2 0\r\n0 0 0 255 0 0 255\r\n1 0 0 0 255 0 255\r\n0 1 0 1 1 1 1\r\n0 0 1.5 0 0 0 1\r\n\
         3 0 1 2 0.5 0.5 0.5\r\n3 0 2 3\r\n",
        "NOFF\n# counts next\n4 2 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n# mid\n0 1 0 0 0 1\n0 0 1.5 0 0 1\n3 0 1 2\n\n3 0 2 3\n",
    ];
    for (i, v) in variants.iter().enumerate() {
        let m = read_mesh(&write_file(d.path(), &format!("v{i}.off"), v.as_bytes()))
            .unwrap_or_else(|e| panic!("variant {i}: {e}"));
        assert_eq!(m, expect, "variant {i}");
    }
}

// ---------------------------------------------------------------------------------------------
// PLY from hand-made bytes

const QUAD_VERTS: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [1.0, 2.0, 0.0],
    [0.0, 2.0, 3.0],
];

fn quad_mesh() -> TriMesh {
    TriMesh::new(QUAD_VERTS.to_vec(), vec![[0, 1, 2], [0, 2, 3], [3, 2, 1]])
}

/// A binary PLY with an extra element, mixed coordinate types, extra properties and lists.
fn binary_ply(big: bool) -> Vec<u8> {
    let fmt = if big {
        "binary_big_endian"
    } else {
        "binary_little_endian"
    };
    let mut b = format!(
        "ply\nformat {fmt} 1.0\ncomment hand made\nobj_info x\n\
         element material 2\nproperty uchar r\nproperty list uchar float weights\n\
         element vertex 4\nproperty float x\nproperty double y\nproperty uchar flags\nproperty short z\n\
         property list ushort int extra\n\
         element face 2\nproperty uchar kind\nproperty list int uint vertex_index\n\
         element edge 1\nproperty int a\nproperty int b\nend_header\n"
    )
    .into_bytes();
    macro_rules! put {
        ($v:expr) => {
            if big {
                b.extend_from_slice(&$v.to_be_bytes())
            } else {
                b.extend_from_slice(&$v.to_le_bytes())
            }
        };
    }
    // material: r, weights (0 and 2 floats)
    put!(7u8);
    put!(0u8);
    put!(1u8);
    put!(2u8);
    put!(0.5f32);
    put!(0.25f32);
    for (k, v) in QUAD_VERTS.iter().enumerate() {
        put!(v[0] as f32);
        put!(v[1]);
        put!(0xffu8);
        put!(v[2] as i16);
        put!(k as u16); // k extra ints
        for j in 0..k {
            put!(j as i32);
        }
    }
    put!(1u8);
    put!(4i32);
    for i in [0u32, 1, 2, 3] {
        put!(i);
    }
    put!(2u8);
    put!(3i32);
    for i in [3u32, 2, 1] {
        put!(i);
    }
    put!(0i32);
    put!(1i32);
    b
}

#[test]
fn ply_binary_little_and_big_endian() {
    let d = tmp();
    for big in [false, true] {
        let p = write_file(d.path(), &format!("b{big}.ply"), &binary_ply(big));
        let m = read_mesh(&p).unwrap_or_else(|e| panic!("big={big}: {e}"));
        assert_eq!(m, quad_mesh(), "big={big}");
    }
}

#[test]
fn ply_ascii() {
    let d = tmp();
    let src = "ply\r\nformat ascii 1.0\r\nelement vertex 4\r\nproperty double x\r\nproperty float y\r\n\
               property int z\r\nproperty uchar red\r\nelement face 2\r\nproperty list uchar int vertex_indices\r\n\
               property float quality\r\nend_header\r\n\
               0 0 0 255\r\n1.0 0 0 1\r\n1 2e0 0 3\r\n0 2 3 4\r\n4 0 1 2 3 0.5\r\n3 3 2 1 1.5\r\n";
    let m = read_mesh(&write_file(d.path(), "a.ply", src.as_bytes())).unwrap();
    assert_eq!(m, quad_mesh());
    // Point clouds (no face element) are fine.
    let src = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n\
               end_header\n1 2 3\n4 5 6\n";
    let m = read_mesh(&write_file(d.path(), "pc.ply", src.as_bytes())).unwrap();
    assert_eq!(m.vertices, vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
    assert!(m.faces.is_empty());
}

#[test]
fn gzip_is_detected_by_magic_bytes() {
    let d = tmp();
    let obj = b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    let mut enc = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    enc.write_all(obj).unwrap();
    let gz = enc.finish().unwrap();
    let a = read_mesh(&write_file(d.path(), "a.obj.gz", &gz)).unwrap();
    // A `.gz` name holding plain text still reads.
    let b = read_mesh(&write_file(d.path(), "b.obj.gz", obj)).unwrap();
    assert_eq!(a, b);
    assert_eq!(a.faces, vec![[0, 1, 2]]);
    let mut bad = gz.clone();
    bad.truncate(gz.len() / 2);
    assert_file_err("c.obj.gz", &bad, &["gzip"]);
}

// ---------------------------------------------------------------------------------------------
// Bad input

#[test]
fn obj_errors_name_file_and_line() {
    assert_line_err("e1.obj", b"v 0 0 0\nv 1 x 0\n", 2, &["'x'"]);
    assert_line_err("e2.obj", b"v 0 0 0\nv 1 0\n", 2, &["coordinates"]);
    assert_line_err(
        "e3.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\n\nf 1 2 4\n",
        5,
        &["face 0", "4", "3 vertices"],
    );
    assert_line_err(
        "e4.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n",
        4,
        &["face 0", "2 vertices"],
    );
    assert_line_err("e5.obj", b"v 0 0 0\nv nan 0 0\n", 2, &["non-finite"]);
    assert_line_err("e6.obj", b"v 0 0 0\nv 0 inf 0\n", 2, &["non-finite"]);
    assert_line_err("e7.obj", b"v 0 0 0\nv 0 0 1e999\n", 2, &["non-finite"]);
    assert_line_err("e8.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4, &["0"]);
    assert_line_err(
        "e9.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",
        4,
        &["-4", "3 vertices"],
    );
    assert_line_err(
        "e10.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 z/1\n",
        4,
        &["'z/1'"],
    );
    assert_line_err(
        "e11.obj",
        b"f 1 2 9\nv 0 0 0\nv 1 0 0\nv 0 1 0\n",
        1,
        &["9", "3 vertices"],
    );
    assert_line_err(
        "e12.obj",
        b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n",
        4,
        &["index"],
    );
    assert_file_err("empty.obj", b"# nothing\nvn 0 0 1\n", &["empty mesh"]);
    assert_file_err("zero.obj", b"", &["empty mesh"]);
}

#[test]
fn off_errors_name_file_and_line() {
    assert_line_err(
        "e1.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 zz\n0 1 0\n3 0 1 2\n",
        4,
        &["'zz'", "vertex 1"],
    );
    assert_line_err(
        "e2.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n",
        6,
        &["face 0", "3", "3 vertices"],
    );
    assert_line_err(
        "e3.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
        6,
        &["face 0", "2 vertices"],
    );
    assert_line_err(
        "e4.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\nNaN 1 0\n3 0 1 2\n",
        5,
        &["non-finite"],
    );
    assert_line_err(
        "e5.off",
        b"OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n                  \n",
        7,
        &["1 of the 2 faces"],
    );
    assert_line_err(
        "e6.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n",
        6,
        &["4 vertices", "lists 3"],
    );
    assert_line_err(
        "e7.off",
        b"OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
        6,
        &["-1"],
    );
    assert_line_err("e8.off", b"OFF\nthree 1 0\n", 2, &["'three'"]);
    assert_line_err("e9.off", b"PLY\n3 1 0\n", 1, &["OFF"]);
    assert_line_err("e10.off", b"OFF\n0 0 0\n", 2, &["empty mesh"]);
    assert_line_err(
        "e11.off",
        b"OFF\n3\n0 0 0\n1 0 0\n0 1 0\n",
        2,
        &["face count"],
    );
    assert_file_err("e12.off", b"# only a comment\n", &["OFF"]);
}

#[test]
fn ply_errors_name_file_and_element_or_line() {
    let head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
                element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    let ply = |body: &str| format!("{head}{body}").into_bytes();
    assert_line_err(
        "e1.ply",
        &ply("0 0 0\n1 0 0\n0 q 0\n3 0 1 2\n"),
        12,
        &["'q'", "vertex 2"],
    );
    assert_line_err(
        "e2.ply",
        &ply("0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
        13,
        &["face 0", "3 vertices"],
    );
    assert_line_err(
        "e3.ply",
        &ply("0 0 0\n1 0 0\n0 1 0\n2 0 1\n"),
        13,
        &["face 0", "2 vertices"],
    );
    assert_line_err(
        "e4.ply",
        &ply("0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n"),
        12,
        &["non-finite"],
    );
    assert_line_err(
        "e5.ply",
        &ply("0 0 0\n1 0 0\n0 1 0\n3 0 1\n"),
        13,
        &["face 0", "incomplete"],
    );
    assert_line_err(
        "e6.ply",
        &ply("0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
        13,
        &["-1"],
    );
    assert_line_err(
        "e7.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n0\n",
        4,
        &["flaot"],
    );
    assert_line_err(
        "e8.ply",
        b"ply\nformat utf16 1.0\nend_header\n",
        2,
        &["utf16"],
    );
    assert_line_err("e9.ply", b"off\n", 1, &["ply"]);
    assert_file_err(
        "e10.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\n",
        &["end_header"],
    );
    assert_file_err(
        "e11.ply",
        b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n",
        &["'z'"],
    );
    assert_file_err(
        "e12.ply",
        b"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        &["empty mesh"],
    );

    // Binary: truncation anywhere names the element; a NaN names the vertex.
    let full = binary_ply(false);
    let body = full.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
    for cut in [body, body + 5, full.len() - 9, full.len() - 1] {
        let msg = err_of("t.ply", &full[..cut]);
        assert!(
            msg.contains("t.ply") && (msg.contains("need at least") || msg.contains("truncated")),
            "{msg}"
        );
    }
    let msg = err_of("t2.ply", &full[..full.len() - 9]);
    assert!(msg.contains("t2.ply") && msg.contains("face 1"), "{msg}");
    let mut nan = b"ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n\
                    property float z\nend_header\n"
        .to_vec();
    for x in [0.0f32, f32::NAN, 1.0] {
        nan.extend_from_slice(&x.to_le_bytes());
    }
    assert_file_err("nan.ply", &nan, &["vertex 0", "non-finite"]);
}

#[test]
fn huge_header_counts_error_without_allocating() {
    let n = 1u64 << 40;
    let ply_bin = format!(
        "ply\nformat binary_little_endian 1.0\nelement vertex {n}\nproperty float x\nproperty float y\n\
         property float z\nend_header\n\0\0\0\0\0\0\0\0\0\0\0\0"
    );
    assert_file_err(
        "h1.ply",
        ply_bin.as_bytes(),
        &["1099511627776", "cannot hold"],
    );
    let ply_ascii = format!(
        "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
         element face {n}\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"
    );
    assert_file_err(
        "h2.ply",
        ply_ascii.as_bytes(),
        &["1099511627776", "cannot hold"],
    );
    // A list count of 2^32-1 in a face must not be trusted either.
    let mut b = b"ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\n\
                  property uchar z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n"
        .to_vec();
    b.extend_from_slice(&[0, 0, 0, 1, 0, 0, 0, 1, 0]);
    b.extend_from_slice(&u32::MAX.to_le_bytes());
    b.extend_from_slice(&[0; 12]);
    assert_file_err("h3.ply", &b, &["truncated", "face 0"]);
    let off = format!("OFF\n{n} 1 0\n0 0 0\n3 0 0 0\n");
    assert_line_err(
        "h1.off",
        off.as_bytes(),
        2,
        &["1099511627776", "cannot hold"],
    );
    let off = format!("OFF {n} {n} 0\n0 0 0\n");
    assert_line_err("h2.off", off.as_bytes(), 1, &["cannot hold"]);
    let off = "OFF 18446744073709551615 18446744073709551615 0\n0 0 0\n";
    assert_line_err("h3.off", off.as_bytes(), 1, &["vertex count"]);
}

#[test]
fn missing_file_and_unknown_extension() {
    let d = tmp();
    let missing = d.path().join("nope.obj");
    let e = read_mesh(&missing).unwrap_err().to_string();
    assert!(e.contains("nope.obj"), "{e}");
    let p = write_file(d.path(), "mesh.stl", b"solid x\n");
    let e = read_mesh(&p).unwrap_err().to_string();
    assert!(e.contains("mesh.stl") && e.contains("extension"), "{e}");
    let p = write_file(d.path(), "mesh.gz", b"v 0 0 0\n");
    assert!(read_mesh(&p).is_err());
}

/// Truncations and byte flips of valid files: errors or meshes, never a panic, always in range.
#[test]
fn mangled_files_never_panic() {
    let mut seeds: Vec<(MeshFormat, Vec<u8>)> = vec![
        (MeshFormat::Ply, binary_ply(false)),
        (MeshFormat::Ply, binary_ply(true)),
        (
            MeshFormat::Obj,
            b"v 0 0 0\nv 1 0 0\nv 0 1 0 1\nv 1 1 1\nf 1/1 2//3 -1\nf 1 2 3 4\n".to_vec(),
        ),
        (
            MeshFormat::Off,
            b"OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 1\n3 0 1 2\n4 0 1 2 3\n".to_vec(),
        ),
    ];
    let ascii = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n\
                 element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
    seeds.push((MeshFormat::Ply, ascii.as_bytes().to_vec()));
    let name = Path::new("fuzz");
    let mut state = 0x2545F4914F6CDD1Du64;
    let mut rand = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    for (fmt, bytes) in &seeds {
        assert!(
            parse_mesh(bytes, *fmt, name).is_ok(),
            "{fmt:?} seed must parse"
        );
        let check = |b: &[u8]| {
            if let Ok(m) = parse_mesh(b, *fmt, name) {
                assert!(!m.vertices.is_empty());
                assert!(m.faces.iter().flatten().all(|&i| i < m.vertices.len()));
                assert!(m.vertices.iter().flatten().all(|x| x.is_finite()));
            }
        };
        for cut in 0..bytes.len() {
            check(&bytes[..cut]);
        }
        for _ in 0..2000 {
            let mut b = bytes.clone();
            for _ in 0..1 + rand() % 3 {
                let i = (rand() as usize) % b.len();
                b[i] = match rand() % 4 {
                    0 => 0xff,
                    1 => b'9',
                    2 => b'-',
                    _ => rand() as u8,
                };
            }
            check(&b);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Frames

#[test]
fn natural_order() {
    use std::cmp::Ordering::*;
    assert_eq!(natural_cmp("frame2", "frame10"), Less);
    assert_eq!(natural_cmp("mesh_0000", "mesh_0001"), Less);
    assert_eq!(natural_cmp("mesh_0009.obj", "mesh_0010.obj"), Less);
    assert_eq!(natural_cmp("10", "9"), Greater);
    assert_eq!(natural_cmp("a", "a"), Equal);
    assert_eq!(natural_cmp("a1b2", "a1b10"), Less);
    assert_eq!(natural_cmp("a", "a1"), Less);
    assert_eq!(
        natural_cmp("x99999999999999999999999", "x100000000000000000000000"),
        Less
    );
    // Numerically equal names still have a fixed order.
    assert_ne!(natural_cmp("01", "1"), Equal);
    assert_eq!(natural_cmp("01", "1"), natural_cmp("01", "1"));
    assert_eq!(natural_cmp("01", "1"), natural_cmp("1", "01").reverse());
    let mut v: Vec<String> = (0..=12).rev().map(|i| format!("f{i}.obj")).collect();
    v.push("f.obj".into());
    v.sort_by(|a, b| natural_cmp(a, b));
    let want: Vec<String> = std::iter::once("f.obj".to_string())
        .chain((0..=12).map(|i| format!("f{i}.obj")))
        .collect();
    assert_eq!(v, want);
    // Total order: sorting any permutation gives the same result, and cmp is antisymmetric.
    let names = [
        "a01", "a1", "a001", "a1b", "a10", "a2", "A2", "a_2", "a", "", "1", "01",
    ];
    for x in names {
        for y in names {
            assert_eq!(natural_cmp(x, y), natural_cmp(y, x).reverse(), "{x} {y}");
            assert_eq!(natural_cmp(x, y) == Equal, x == y, "{x} {y}");
            for z in names {
                if natural_cmp(x, y) == Less && natural_cmp(y, z) == Less {
                    assert_eq!(natural_cmp(x, z), Less, "{x} {y} {z}");
                }
            }
        }
    }
}

#[test]
fn list_frame_files_filters_and_sorts() {
    let d = tmp();
    for n in [
        "f10.obj",
        "f2.OBJ.GZ",
        "f1.ply",
        "f3.off.gz",
        "notes.txt",
        ".f0.obj",
        "f4.obj.bak",
    ] {
        write_file(d.path(), n, b"v 0 0 0\n");
    }
    std::fs::create_dir(d.path().join("f5.obj")).unwrap();
    let names: Vec<String> = list_frame_files(d.path())
        .unwrap()
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["f1.ply", "f2.OBJ.GZ", "f3.off.gz", "f10.obj"]);
    let src = FrameSource::open(d.path()).unwrap();
    let stems: Vec<String> = (0..src.len()).map(|k| src.frame_name(k)).collect();
    assert_eq!(stems, ["f1", "f2", "f3", "f10"]);

    let e = list_frame_files(&d.path().join("missing"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("missing"), "{e}");
    let e = list_frame_files(&d.path().join("notes.txt"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("notes.txt") && e.contains("not a folder"), "{e}");
    let empty = d.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let e = list_frame_files(&empty).unwrap_err().to_string();
    assert!(e.contains("empty") && e.contains("no mesh files"), "{e}");
    assert!(FrameSource::from_files(vec![]).is_err());
    assert!(FrameSource::from_files(vec![d.path().join("notes.txt")]).is_err());
    assert!(FrameSource::open(&d.path().join("notes.txt")).is_err());
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn crane_sequence() {
    let Some(data) = data_dir() else { return };
    let dir = data.join("sequences/crane");
    let files = list_frame_files(&dir).unwrap();
    assert_eq!(files.len(), 175);
    assert_eq!(files[0].file_name().unwrap(), "mesh_0000.obj.gz");
    assert_eq!(files[174].file_name().unwrap(), "mesh_0174.obj.gz");
    let src = FrameSource::open(&dir).unwrap();
    assert_eq!(src.len(), 175);
    assert_eq!(src.frame_name(3), "mesh_0003");
    let m0 = src.read_frame(0).unwrap();
    assert_eq!(m0.vertices.len(), 10002);
    assert_eq!(m0.faces.len(), 20000);
    assert!(
        signed_volume(&m0.vertices, &m0.faces) > 0.0,
        "OBJ winding must be kept"
    );
    assert!(src.read_frame(175).is_err());

    // All frames, in parallel threads through a shared &FrameSource: same connectivity everywhere.
    let t = std::time::Instant::now();
    let ok = std::thread::scope(|s| {
        let handles: Vec<_> = (0..2)
            .map(|part| {
                let (src, m0) = (&src, &m0);
                s.spawn(move || {
                    (part..src.len()).step_by(2).all(|k| {
                        let m = src.read_frame(k).unwrap();
                        m.vertices.len() == 10002 && m.faces == m0.faces
                    })
                })
            })
            .collect();
        handles.into_iter().all(|h| h.join().unwrap())
    });
    assert!(ok);
    eprintln!(
        "read all 175 crane frames (2 threads) in {:.2?}",
        t.elapsed()
    );
    let t = std::time::Instant::now();
    let mut nv = 0;
    for k in 0..src.len() {
        nv += src.read_frame(k).unwrap().vertices.len();
    }
    assert_eq!(nv, 175 * 10002);
    eprintln!(
        "read all 175 crane frames (1 thread) in {:.2?}",
        t.elapsed()
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn real_meshes_read() {
    let Some(data) = data_dir() else { return };
    let m = read_mesh(&data.join("meshes/armadillo.off")).unwrap();
    assert_eq!(m.vertices.len(), 26002);
    let cage = read_mesh(&data.join("cages/crane_f0_nestedcage_500.obj")).unwrap();
    assert_eq!((cage.vertices.len(), cage.faces.len()), (252, 500));
    // Quad cage: every quad becomes two triangles, vertices stay as they are.
    let q = read_mesh(&data.join("pairs/wiresphere/cage.obj")).unwrap();
    assert!(!q.faces.is_empty() && q.faces.iter().flatten().all(|&i| i < q.vertices.len()));
}

fn assert_sync<T: Sync + Send>() {}

/// Volume enclosed by the triangles (positive when they face outwards), about the centroid.
fn signed_volume(v: &[[f64; 3]], faces: &[[usize; 3]]) -> f64 {
    let n = v.len() as f64;
    let c = v.iter().fold([0.0; 3], |a, p| {
        [a[0] + p[0] / n, a[1] + p[1] / n, a[2] + p[2] / n]
    });
    let rel = |i: usize| [v[i][0] - c[0], v[i][1] - c[1], v[i][2] - c[2]];
    faces
        .iter()
        .map(|t| {
            let (a, b, d) = (rel(t[0]), rel(t[1]), rel(t[2]));
            a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
                + a[2] * (b[0] * d[1] - b[1] * d[0])
        })
        .sum::<f64>()
        / 6.0
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn md2_files() {
    assert_sync::<FrameSource>();
    let Some(data) = data_dir() else { return };
    for (name, nv) in [("faerie", 366), ("sydney", 342)] {
        let path = data.join(format!("md2/{name}.md2"));
        let md2 = read_md2(&path).unwrap();
        assert_eq!(md2.frames.len(), 198, "{name}");
        assert_eq!(md2.frame_names.len(), 198, "{name}");
        assert!(md2.frames.iter().all(|f| f.len() == nv), "{name}");
        assert!(!md2.faces.is_empty());
        for t in &md2.faces {
            assert!(t.iter().all(|&i| i < nv));
            assert!(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
        }
        // Frames move.
        assert_ne!(md2.frames[0], md2.frames[100]);
        // Faces come out counter-clockwise seen from outside: positive enclosed volume.
        assert!(
            signed_volume(&md2.frames[0], &md2.faces) > 0.0,
            "{name}: inward faces"
        );

        let src = FrameSource::open(&path).unwrap();
        assert_eq!(src.len(), 198);
        let names: std::collections::HashSet<String> =
            (0..198).map(|k| src.frame_name(k)).collect();
        assert_eq!(names.len(), 198, "{name}: frame names must be unique");
        assert_eq!(src.read_frame(5).unwrap().vertices, md2.frames[5]);
        assert!(src.read_frame(198).is_err());

        // Every truncation and a few corrupted header fields give errors, not panics.
        let bytes = std::fs::read(&path).unwrap();
        let fake = Path::new("x.md2");
        for cut in (0..bytes.len())
            .step_by(97)
            .chain([67, 68, bytes.len() - 1])
        {
            let e = parse_md2(&bytes[..cut], fake);
            assert!(e.is_err(), "{name}: cut at {cut} must fail");
            assert!(e.unwrap_err().to_string().contains("x.md2"));
        }
        for field in 0..17 {
            for v in [-1i32, i32::MAX, 0, 1 << 20] {
                let mut b = bytes.clone();
                b[4 * field..4 * field + 4].copy_from_slice(&v.to_le_bytes());
                if let Ok(m) = parse_md2(&b, fake) {
                    let n = m.frames[0].len();
                    assert!(m.faces.iter().flatten().all(|&i| i < n));
                }
            }
        }
    }
}

#[test]
fn md2_from_hand_made_bytes() {
    // 4 vertices, 2 triangles (one degenerate), 2 frames with the same name.
    let (nv, ntris, nframes) = (4usize, 2usize, 2usize);
    let framesize = 40 + 4 * nv;
    let ofs_tris = 68;
    let ofs_frames = ofs_tris + 12 * ntris;
    let ofs_end = ofs_frames + framesize * nframes;
    let mut b = b"IDP2".to_vec();
    let h = [
        8, 0, 0, framesize, 0, nv, 0, ntris, 0, nframes, 68, 68, ofs_tris, ofs_frames, ofs_end,
        ofs_end,
    ];
    for v in h {
        b.extend_from_slice(&(v as i32).to_le_bytes());
    }
    for t in [[0u16, 1, 2], [3, 3, 1]] {
        for i in t {
            b.extend_from_slice(&i.to_le_bytes());
        }
        b.extend_from_slice(&[0; 6]);
    }
    for f in 0..nframes {
        for x in [1.0f32, 2.0, 0.5, 10.0, 0.0, -1.0] {
            b.extend_from_slice(&x.to_le_bytes());
        }
        let mut name = [0u8; 16];
        name[..3].copy_from_slice(b"run");
        b.extend_from_slice(&name);
        for v in 0..nv as u8 {
            b.extend_from_slice(&[v, v + f as u8, 2 * v, 0]);
        }
    }
    let m = parse_md2(&b, Path::new("h.md2")).unwrap();
    assert_eq!(m.faces, vec![[0, 2, 1]], "clockwise MD2 triangle, reversed");
    assert_eq!(m.frames[1][3], [10.0 + 3.0, 2.0 * 4.0, 0.5 * 6.0 - 1.0]);
    assert_eq!(m.frame_names, ["run", "run"]);
    let src = FrameSource::from_md2(m, "h");
    assert_ne!(src.frame_name(0), src.frame_name(1));
    assert_eq!(
        src.read_frame(1).unwrap().vertices.len(),
        4,
        "unused vertex 3 is kept"
    );
    // An out-of-range triangle index is an error.
    let mut bad = b.clone();
    bad[ofs_tris..ofs_tris + 2].copy_from_slice(&4u16.to_le_bytes());
    let e = parse_md2(&bad, Path::new("h.md2")).unwrap_err().to_string();
    assert!(
        e.contains("h.md2") && e.contains("triangle 0") && e.contains("4 vertices"),
        "{e}"
    );
}

// ---------------------------------------------------------------------------------------------
// Atomic writes and npy

#[test]
fn failed_atomic_write_keeps_old_file_and_leaves_no_temp() {
    let d = tmp();
    let p = d.path().join("out.bin");
    atomic_write_bytes(&p, b"old content").unwrap();
    let r = atomic_write(&p, |w| {
        w.write_all(&vec![b'x'; 300_000])?; // beyond the buffer: really on disk
        Err(std::io::Error::other("disk on fire"))
    });
    let e = r.unwrap_err().to_string();
    assert!(e.contains("out.bin") && e.contains("disk on fire"), "{e}");
    assert_eq!(std::fs::read(&p).unwrap(), b"old content");
    let entries: Vec<_> = std::fs::read_dir(d.path()).unwrap().collect();
    assert_eq!(entries.len(), 1, "temporary file left behind");
    // A panicking writer leaves no temporary file either.
    let caught = std::panic::catch_unwind(|| {
        let _ = atomic_write(&p, |w| {
            w.write_all(b"partial")?;
            panic!("writer panics")
        });
    });
    assert!(caught.is_err());
    assert_eq!(std::fs::read(&p).unwrap(), b"old content");
    assert_eq!(std::fs::read_dir(d.path()).unwrap().count(), 1);
    // Success replaces the content; a missing folder is an error naming the path.
    atomic_write_bytes(&p, b"new").unwrap();
    assert_eq!(std::fs::read(&p).unwrap(), b"new");
    let e = atomic_write_bytes(&d.path().join("no/such/dir/f"), b"x")
        .unwrap_err()
        .to_string();
    assert!(e.contains("no/such/dir/f"), "{e}");
}

#[test]
fn npy_round_trip_and_header() {
    let d = tmp();
    let p = d.path().join("a.npy");
    let data: Vec<f64> = (0..21)
        .map(|i| (i as f64).sqrt() - 1e-300 * i as f64)
        .collect();
    write_npy(&p, 7, 3, &data).unwrap();
    let bytes = std::fs::read(&p).unwrap();
    assert!(bytes.starts_with(b"\x93NUMPY\x01\x00"));
    let hlen = u16::from_le_bytes([bytes[8], bytes[9]]) as usize;
    assert_eq!((10 + hlen) % 64, 0);
    assert_eq!(bytes[10 + hlen - 1], b'\n');
    let header = std::str::from_utf8(&bytes[10..10 + hlen]).unwrap();
    assert!(
        header.starts_with("{'descr': '<f8', 'fortran_order': False, 'shape': (7, 3), }"),
        "{header}"
    );
    assert_eq!(bytes.len(), 10 + hlen + 21 * 8);
    let (r, c, back) = read_npy(&p).unwrap();
    assert_eq!((r, c), (7, 3));
    assert_eq!(
        back.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        data.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // Empty arrays and wrong lengths.
    write_npy(&p, 0, 3, &[]).unwrap();
    assert_eq!(read_npy(&p).unwrap(), (0, 3, vec![]));
    assert!(write_npy(&p, 2, 2, &[1.0; 3]).is_err());

    // Bad files.
    let npy = |header: &str, data: &[u8]| {
        let mut b = b"\x93NUMPY\x01\x00".to_vec();
        b.extend_from_slice(&(header.len() as u16).to_le_bytes());
        b.extend_from_slice(header.as_bytes());
        b.extend_from_slice(data);
        b
    };
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        (
            "f4.npy",
            npy(
                "{'descr': '<f4', 'fortran_order': False, 'shape': (1, 1), }\n",
                &[0; 4],
            ),
            "<f4",
        ),
        (
            "fo.npy",
            npy(
                "{'descr': '<f8', 'fortran_order': True, 'shape': (1, 1), }\n",
                &[0; 8],
            ),
            "Fortran",
        ),
        (
            "3d.npy",
            npy(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (1, 1, 1), }\n",
                &[0; 8],
            ),
            "2-D",
        ),
        (
            "short.npy",
            npy(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 2), }\n",
                &[0; 24],
            ),
            "needs 32",
        ),
        (
            "huge.npy",
            npy(
                "{'descr': '<f8', 'fortran_order': False, 'shape': (4294967296, 4294967296), }\n",
                &[0; 8],
            ),
            "needs",
        ),
        ("magic.npy", b"NUMPY".to_vec(), "NUMPY"),
        (
            "hdr.npy",
            b"\x93NUMPY\x01\x00\xff\x00{".to_vec(),
            "truncated",
        ),
    ];
    for (name, bytes, word) in cases {
        let p = write_file(d.path(), name, &bytes);
        let e = read_npy(&p).unwrap_err().to_string();
        assert!(e.contains(name) && e.contains(word), "{name}: {e}");
    }
}
