//! Tests of cager::cage: cage checks, winding numbers, distances, and the voxel-hull generator.
//! Real data is read from ../shared/data (relative to the project root) with `cager::io`.

mod common;

use common::{dist_to_mesh, merged, self_intersecting_pairs};

/// Subdivided octahedron on the ellipsoid with radii (1, 0.8, 0.6).
fn ellipsoid(levels: usize) -> TriMesh {
    common::ellipsoid(levels, [1.0, 0.8, 0.6], [0.0; 3])
}

use std::path::PathBuf;
use std::time::Instant;

use cager::cage::{
    point_triangle_distance, prepare_cage, signed_volume, vertices_outside, voxel_hull,
    winding_number, winding_numbers,
};
use cager::io::read_md2;
use cager::mesh::bounding_box_diagonal;
use cager::{Error, Point, TriMesh};

// ---------------------------------------------------------------- helpers

fn crane0() -> TriMesh {
    common::mesh("sequences/crane/mesh_0000.obj.gz")
}

/// Frame 0 of a Quake II MD2 model, as `cager::io::read_md2` gives it: triangles
/// counter-clockwise (the file's reversed), those repeating a vertex dropped.
fn md2_frame0(rel: &str) -> TriMesh {
    let path = common::required_data(rel);
    let md2 = read_md2(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    TriMesh::new(md2.frames[0].clone(), md2.faces)
}

fn tetra() -> TriMesh {
    TriMesh::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        vec![[0, 2, 1], [0, 1, 3], [1, 2, 3], [2, 0, 3]],
    )
}

/// The cube [-1, 1]³, outward, two triangles per side (faces 2s and 2s+1 are side s).
fn cube() -> TriMesh {
    let v: Vec<Point> = (0..8)
        .map(|i| {
            [
                if i & 1 != 0 { 1.0 } else { -1.0 },
                if i & 2 != 0 { 1.0 } else { -1.0 },
                if i & 4 != 0 { 1.0 } else { -1.0 },
            ]
        })
        .collect();
    let quads = [
        [0, 2, 3, 1], // z = -1
        [4, 5, 7, 6], // z = +1
        [0, 1, 5, 4], // y = -1
        [2, 6, 7, 3], // y = +1
        [0, 4, 6, 2], // x = -1
        [1, 3, 7, 5], // x = +1
    ];
    let faces = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    TriMesh::new(v, faces)
}

fn translated(m: &TriMesh, t: Point) -> TriMesh {
    TriMesh::new(
        m.vertices
            .iter()
            .map(|p| [p[0] + t[0], p[1] + t[1], p[2] + t[2]])
            .collect(),
        m.faces.clone(),
    )
}

fn invalid_msg(r: cager::Result<(TriMesh, cager::cage::CageReport)>) -> String {
    match r {
        Err(Error::Invalid(m)) => m,
        Err(e) => panic!("expected Error::Invalid, got {e:?}"),
        Ok(_) => panic!("expected an error, the cage passed"),
    }
}

fn assert_contains(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
}

// ---------------------------------------------------------------- prepare_cage

#[test]
fn valid_tetrahedron_and_cube_pass() {
    let (t, r) = prepare_cage(tetra(), "tetra").unwrap();
    assert_eq!(t, tetra());
    assert!(!r.flipped);
    assert_eq!((r.vertices, r.faces), (4, 4));
    assert!((r.volume - 1.0 / 6.0).abs() < 1e-15, "{}", r.volume);
    assert!((r.min_angle_deg - 45.0).abs() < 1e-9, "{}", r.min_angle_deg);

    let (c, r) = prepare_cage(cube(), "cube").unwrap();
    assert_eq!(c, cube());
    assert!(!r.flipped);
    assert_eq!((r.vertices, r.faces), (8, 12));
    assert!((r.volume - 8.0).abs() < 1e-12);
}

#[test]
fn inward_cube_is_flipped() {
    let mut inward = cube();
    for t in &mut inward.faces {
        t.swap(0, 1);
    }
    assert!(signed_volume(&inward.vertices, &inward.faces) < 0.0);
    let (c, r) = prepare_cage(inward.clone(), "inward").unwrap();
    assert!(r.flipped);
    assert!((r.volume - 8.0).abs() < 1e-12);
    assert!((signed_volume(&c.vertices, &c.faces) - 8.0).abs() < 1e-12);
    // Still the same triangles, each reversed.
    for (a, b) in c.faces.iter().zip(&inward.faces) {
        let mut x = *a;
        let mut y = *b;
        x.sort();
        y.sort();
        assert_eq!(x, y);
        assert_ne!(a, b);
    }
    // Flipping makes the winding number inside +1.
    assert!((winding_number(&c.vertices, &c.faces, [0.1, 0.2, 0.3]) - 1.0).abs() < 1e-12);
}

#[test]
fn coincident_vertices_are_welded() {
    // The cube with side x = +1 on its own copies of vertices 1 and 3 (8 and 9): an open seam.
    let mut m = cube();
    m.vertices.push(m.vertices[1]);
    m.vertices.push(m.vertices[3]);
    for t in &mut m.faces[10..12] {
        *t = t.map(|v| match v {
            1 => 8,
            3 => 9,
            x => x,
        });
    }
    m.vertices[1][0] += 0.0; // same bits
    let (c, r) = prepare_cage(m, "seam").unwrap();
    assert_eq!(r.welded, 2);
    assert_eq!(c, cube());
    // Merging that collapses a face is reported as a repeated index.
    let mut m = tetra();
    m.vertices[3] = m.vertices[2];
    m.vertices.push([1.0, 1.0, 1.0]);
    m.faces = vec![[0, 2, 1], [0, 1, 4], [1, 2, 4], [2, 0, 4], [2, 3, 4]];
    assert_contains(
        &invalid_msg(prepare_cage(m, "dup")),
        &["face 4", "repeats a vertex"],
    );
}

#[test]
fn open_cube_names_a_boundary_edge() {
    let mut open = cube();
    open.faces.drain(2..4); // side z = +1: quad 4 5 7 6
    let msg = invalid_msg(prepare_cage(open, "open.obj"));
    assert_contains(&msg, &["open.obj", "boundary edge"]);
    let boundary = [(4, 5), (5, 7), (7, 6), (6, 4)];
    assert!(
        boundary
            .iter()
            .any(|(a, b)| msg.contains(&format!("edge ({a}, {b})"))
                || msg.contains(&format!("edge ({b}, {a})"))),
        "{msg}"
    );
}

#[test]
fn non_manifold_edge_is_named() {
    // A fin on the cube's edge (0, 2): that edge then lies in three faces.
    let mut m = cube();
    m.vertices.push([-2.0, 0.0, -2.0]);
    m.faces.push([0, 2, 8]);
    let msg = invalid_msg(prepare_cage(m, "fin"));
    assert_contains(&msg, &["fin", "non-manifold", "3 faces"]);
    assert!(msg.contains("(0, 2)") || msg.contains("(2, 0)"), "{msg}");

    // Two tetrahedra sharing the edge (0, 1), the second the first turned 180° about the x
    // axis: every edge in at least two faces, no boundary at all.
    let mut book = tetra();
    book.vertices.extend([[0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
    book.faces
        .extend([[0, 4, 1], [0, 1, 5], [1, 4, 5], [4, 0, 5]]);
    let msg = invalid_msg(prepare_cage(book, "book"));
    assert_contains(&msg, &["non-manifold", "4 faces"]);
    assert!(msg.contains("(0, 1)") || msg.contains("(1, 0)"), "{msg}");
}

#[test]
fn inconsistent_orientation_is_named() {
    let mut m = cube();
    m.faces[5].swap(0, 1);
    let msg = invalid_msg(prepare_cage(m.clone(), "twisted"));
    assert_contains(
        &msg,
        &["twisted", "inconsistent orientation", "same direction", "5"],
    );
    let t = m.faces[5];
    let named = (0..3).any(|k| {
        let (a, b) = (t[k], t[(k + 1) % 3]);
        msg.contains(&format!("edge ({a}, {b})")) || msg.contains(&format!("edge ({b}, {a})"))
    });
    assert!(named, "{msg}");
}

#[test]
fn degenerate_face_is_named() {
    // Vertices 0, 1, 2 on a line: face 2 (0 1 2) has zero area, the others are fine.
    let m = TriMesh::new(
        vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 0.0, 1.0],
        ],
        vec![[0, 1, 3], [1, 2, 3], [0, 2, 1], [2, 0, 3]],
    );
    let msg = invalid_msg(prepare_cage(m, "flat"));
    assert_contains(&msg, &["flat", "face 2", "degenerate", "area"]);

    let mut m = tetra();
    m.faces[3] = [2, 2, 3];
    let msg = invalid_msg(prepare_cage(m, "rep"));
    assert_contains(&msg, &["face 3", "repeats a vertex"]);

    // Slightly above the threshold passes the area test (the cage is then only thin).
    let mut m = tetra();
    m.vertices[3] = [0.0, 0.0, 1e-5];
    assert!(prepare_cage(m, "thin").is_ok());
}

#[test]
fn too_few_unused_nan_and_out_of_range() {
    let tri = TriMesh::new(
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2], [0, 2, 1]],
    );
    assert_contains(
        &invalid_msg(prepare_cage(tri, "tri")),
        &["tri", "3 vertices", "at least 4"],
    );

    let mut m = tetra();
    m.vertices.push([5.0, 5.0, 5.0]);
    assert_contains(
        &invalid_msg(prepare_cage(m, "extra")),
        &["vertex 4", "used by no face"],
    );

    let mut m = tetra();
    m.vertices[2][1] = f64::NAN;
    assert_contains(
        &invalid_msg(prepare_cage(m, "nan")),
        &["nan", "vertex 2", "non-finite"],
    );

    let mut m = tetra();
    m.faces[1][2] = 9;
    assert_contains(
        &invalid_msg(prepare_cage(m, "range")),
        &["face 1", "beyond"],
    );
}

#[test]
fn two_components_and_non_manifold_vertex() {
    let t = tetra();
    let two = merged(&t, &translated(&t, [3.0, 0.0, 0.0]));
    assert_contains(
        &invalid_msg(prepare_cage(two, "pair")),
        &["pair", "2 connected components", "one closed surface"],
    );

    // Two tetrahedra sharing only vertex 0 (a bow tie; the second the first mirrored through
    // the origin, faces reversed to stay outward): edges fine, vertex 0 has two fans.
    let mut bow = tetra();
    bow.vertices
        .extend([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]]);
    let map = |v: usize| if v == 0 { 0 } else { v + 3 };
    let second: Vec<[usize; 3]> = t
        .faces
        .iter()
        .map(|f| [map(f[0]), map(f[2]), map(f[1])])
        .collect();
    bow.faces.extend(second);
    assert!((signed_volume(&bow.vertices, &bow.faces) - 2.0 / 6.0).abs() < 1e-15);
    assert_contains(
        &invalid_msg(prepare_cage(bow, "bow")),
        &["vertex 0", "non-manifold", "2 separate fans"],
    );
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn all_shared_cages_pass() {
    let dir = common::required_data("");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir.join("cages"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "obj"))
        .collect();
    for e in std::fs::read_dir(dir.join("pairs")).unwrap() {
        paths.push(e.unwrap().path().join("cage.obj"));
    }
    paths.sort();
    assert!(paths.len() >= 30, "{}", paths.len());
    for p in &paths {
        let m = common::read(p);
        let (c, r) = prepare_cage(m.clone(), &p.display().to_string())
            .unwrap_or_else(|e| panic!("{}: {e}", p.display()));
        assert!(r.volume > 0.0 && signed_volume(&c.vertices, &c.faces) > 0.0);
        // Two hand-made cages have unwelded seams (exactly coincident vertices, open otherwise).
        let seams = match p.parent().unwrap().file_name().unwrap().to_str().unwrap() {
            "elephant" => 2,
            "giraffe" => 1,
            _ => 0,
        };
        assert_eq!(r.welded, seams, "{}", p.display());
        assert_eq!(r.vertices, m.vertices.len() - seams);
        assert_eq!(c.vertices.len(), r.vertices);
        assert!(r.min_angle_deg > 0.0 && r.min_angle_deg <= 60.0);
        // Outward: far points 0, the cage's own face centroids pushed inward by a hair ~1.
        let diag = bounding_box_diagonal(&c.vertices);
        let far = [1e3 * diag, 0.0, 0.0];
        assert!(winding_number(&c.vertices, &c.faces, far).abs() < 1e-9);
    }
}

// ---------------------------------------------------------------- winding numbers, distances

#[test]
fn winding_number_of_a_cube() {
    let c = cube();
    let w = |x: Point| winding_number(&c.vertices, &c.faces, x);
    assert!((w([0.0, 0.0, 0.0]) - 1.0).abs() < 1e-12);
    assert!((w([0.9, -0.7, 0.95]) - 1.0).abs() < 1e-12);
    assert!(w([3.0, 0.0, 0.0]).abs() < 1e-12);
    assert!(w([1.01, 0.0, 0.0]).abs() < 1e-12);
    assert!(w([-5.0, 7.0, 2.0]).abs() < 1e-12);
    // On a face (inside a triangle and on the quad's diagonal): one half.
    assert!(
        (w([1.0, 0.2, -0.3]) - 0.5).abs() < 1e-12,
        "{}",
        w([1.0, 0.2, -0.3])
    );
    assert!((w([0.3, 0.4, -1.0]) - 0.5).abs() < 1e-12);
    // One side seen from the centre subtends a sixth of the sphere.
    let side = TriMesh::new(c.vertices.clone(), c.faces[10..12].to_vec());
    let w6 = winding_number(&side.vertices, &side.faces, [0.0, 0.0, 0.0]);
    assert!((w6 - 1.0 / 6.0).abs() < 1e-14, "{w6}");
    // Reversed faces: negative.
    let mut rev = c.clone();
    rev.faces.iter_mut().for_each(|t| t.swap(1, 2));
    assert!((winding_number(&rev.vertices, &rev.faces, [0.0; 3]) + 1.0).abs() < 1e-12);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn winding_number_of_a_real_cage() {
    let cage = common::mesh("cages/crane_f0_nestedcage_500.obj");
    let mesh = crane0();
    let w = winding_numbers(&cage.vertices, &cage.faces, &mesh.vertices);
    assert_eq!(w.len(), mesh.vertices.len());
    let worst = w.iter().map(|w| (w - 1.0).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-6, "{worst}");
    // The tree (winding_numbers) agrees with the brute-force sum (winding_number) to rounding,
    // and a point's value does not depend on the other points.
    let some: Vec<Point> = mesh.vertices.iter().copied().step_by(997).collect();
    let w_some = winding_numbers(&cage.vertices, &cage.faces, &some);
    for (k, i) in (0..mesh.vertices.len()).step_by(997).enumerate() {
        assert_eq!(w[i], w_some[k]);
        let brute = winding_number(&cage.vertices, &cage.faces, mesh.vertices[i]);
        assert!((w[i] - brute).abs() < 1e-12, "{} {brute}", w[i]);
    }
    let diag = bounding_box_diagonal(&cage.vertices);
    let outside: Vec<Point> = mesh
        .vertices
        .iter()
        .step_by(50)
        .map(|p| [p[0] + diag, p[1], p[2]])
        .collect();
    for w in winding_numbers(&cage.vertices, &cage.faces, &outside) {
        assert!(w.abs() < 1e-6, "{w}");
    }
    // A cage vertex's face centroid is on the surface: ½.
    let t = cage.faces[17];
    let g: Point = std::array::from_fn(|k| {
        (cage.vertices[t[0]][k] + cage.vertices[t[1]][k] + cage.vertices[t[2]][k]) / 3.0
    });
    assert!((winding_number(&cage.vertices, &cage.faces, g) - 0.5).abs() < 1e-9);
}

#[test]
fn point_triangle_distance_regions() {
    let (a, b, c) = ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0], [0.0, 2.0, 0.0]);
    let d = |p: Point| point_triangle_distance(p, a, b, c);
    assert!((d([0.5, 0.5, 3.0]) - 3.0).abs() < 1e-15); // face
    assert!((d([-1.0, -1.0, 0.0]) - 2f64.sqrt()).abs() < 1e-15); // vertex a
    assert!((d([3.0, -1.0, 1.0]) - 3f64.sqrt()).abs() < 1e-15); // vertex b
    assert!((d([1.0, -2.0, 0.0]) - 2.0).abs() < 1e-15); // edge ab
    assert!((d([2.0, 2.0, 0.0]) - 2f64.sqrt()).abs() < 1e-15); // edge bc
    assert!((d([-3.0, 1.0, 4.0]) - 5.0).abs() < 1e-15); // edge ca
    assert_eq!(d([0.5, 0.5, 0.0]), 0.0);
    // Against dense sampling, at random-ish points.
    let tri = [[0.3, -0.2, 0.1], [1.7, 0.4, -0.5], [0.2, 1.1, 0.9]];
    let mut s = 12345u64;
    let mut rnd = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
    };
    for _ in 0..50 {
        let p = [rnd(), rnd(), rnd()];
        let exact = point_triangle_distance(p, tri[0], tri[1], tri[2]);
        let n = 200;
        let mut best = f64::INFINITY;
        for i in 0..=n {
            for j in 0..=(n - i) {
                let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                let q: Point = std::array::from_fn(|k| {
                    (1.0 - u - v) * tri[0][k] + u * tri[1][k] + v * tri[2][k]
                });
                let e =
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                best = best.min(e);
            }
        }
        assert!(
            exact <= best + 1e-12 && best - exact < 1e-2,
            "{exact} vs {best}"
        );
    }
    // Degenerate triangles: a segment and a point.
    assert!((point_triangle_distance([1.0, 1.0, 0.0], a, b, [1.0, 0.0, 0.0]) - 1.0).abs() < 1e-15);
    assert!((point_triangle_distance([3.0, 4.0, 0.0], a, a, a) - 5.0).abs() < 1e-15);
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn vertices_outside_of_the_crane_cage() {
    let cage = common::mesh("cages/crane_f0_nestedcage_500.obj");
    let (cage, _) = prepare_cage(cage, "nestedcage_500").unwrap();
    let mesh = crane0();
    assert_eq!(mesh.vertices.len(), 10002);
    let r = vertices_outside(&cage, &mesh.vertices);
    assert_eq!(r.count, 0);
    assert_eq!(r.worst_vertex, None);
    assert_eq!(r.worst_distance, 0.0);

    // Translated by twice the diagonal: everything outside, the worst is the farthest.
    let diag = bounding_box_diagonal(&mesh.vertices);
    let moved = translated(&mesh, [2.0 * diag, 0.0, 0.0]);
    let step: Vec<Point> = moved.vertices.iter().step_by(25).copied().collect();
    let r = vertices_outside(&cage, &step);
    assert_eq!(r.count, step.len());
    let i = r.worst_vertex.unwrap();
    let brute: Vec<f64> = step.iter().map(|&p| dist_to_mesh(&cage, p)).collect();
    let max = brute.iter().copied().fold(0.0, f64::max);
    assert_eq!(r.worst_distance, max);
    assert_eq!(brute[i], max);
    assert!(max > diag);
}

#[test]
fn vertices_outside_small_example() {
    let cage = cube(); // [-1, 1]^3
    let pts = [
        [0.0, 0.0, 0.0],    // inside
        [3.0, 0.0, 0.0],    // 2 away (face)
        [0.0, 0.5, -5.5],   // 4.5 away (face)
        [2.0, 2.0, 2.0],    // √3 away (corner)
        [0.5, -0.5, 0.999], // inside
        [1.0, 2.0, -3.0],   // √(1 + 4) away (edge)
    ];
    let r = vertices_outside(&cage, &pts);
    assert_eq!(r.count, 4);
    assert_eq!(r.worst_vertex, Some(2));
    assert!((r.worst_distance - 4.5).abs() < 1e-14);
    let moved: Vec<Point> = cube()
        .vertices
        .iter()
        .map(|p| [p[0] + 2.5, p[1], p[2]])
        .collect();
    let r = vertices_outside(&cage, &moved);
    assert_eq!(r.count, 8);
    assert!((r.worst_distance - 2.5).abs() < 1e-14);
    assert_eq!(r.worst_vertex, Some(1)); // x = +1 + 2.5, the first of the four at 2.5
}

// ---------------------------------------------------------------- voxel_hull

#[test]
fn self_intersection_checker_works() {
    let c = cube();
    assert_eq!(self_intersecting_pairs(&c), 0);
    assert_eq!(self_intersecting_pairs(&ellipsoid(2)), 0);
    // Two interpenetrating cubes.
    let two = merged(&c, &translated(&c, [1.0, 0.5, 0.25]));
    assert!(self_intersecting_pairs(&two) > 0);
}

/// Everything voxel_hull promises, checked independently; returns the cage and the seconds.
fn check_hull(mesh: &TriMesh, target: usize, offset: f64, what: &str) -> (TriMesh, f64) {
    let t0 = Instant::now();
    let cage = voxel_hull(mesh, target, offset).unwrap();
    let secs = t0.elapsed().as_secs_f64();
    let (checked, r) = prepare_cage(cage.clone(), what).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(!r.flipped, "{what}: inward");
    assert_eq!(checked, cage);
    let n = cage.vertices.len();
    eprintln!(
        "{what}: {n} cage vertices for target {target} ({} faces, min angle {:.1}°), {:.3} s",
        cage.faces.len(),
        r.min_angle_deg,
        secs
    );
    assert!(
        n * 2 >= target && n <= 2 * target,
        "{what}: {n} vertices, target {target}"
    );
    let w = winding_numbers(&cage.vertices, &cage.faces, &mesh.vertices);
    let wmin = w.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(wmin > 0.99, "{what}: winding number {wmin}");
    let diag = bounding_box_diagonal(&mesh.vertices);
    let clearance = mesh
        .vertices
        .iter()
        .map(|&p| dist_to_mesh(&cage, p))
        .fold(f64::INFINITY, f64::min);
    eprintln!(
        "{what}: clearance {:.4} diag (offset {offset})",
        clearance / diag
    );
    assert!(
        clearance >= 0.5 * offset * diag,
        "{what}: clearance {clearance}"
    );
    assert_eq!(
        self_intersecting_pairs(&cage),
        0,
        "{what}: self-intersections"
    );
    (cage, secs)
}

#[test]
fn voxel_hull_of_an_ellipsoid() {
    let m = ellipsoid(3);
    let (cage, _) = check_hull(&m, 60, 0.05, "ellipsoid");
    assert_eq!(voxel_hull(&m, 60, 0.05).unwrap(), cage, "not deterministic");
    check_hull(&m, 150, 0.03, "ellipsoid");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn voxel_hull_of_md2_characters() {
    for name in ["faerie", "sydney"] {
        let m = md2_frame0(&format!("md2/{name}.md2"));
        assert!(m.vertices.len() > 300);
        let (cage, _) = check_hull(&m, 80, 0.04, name);
        assert_eq!(
            voxel_hull(&m, 80, 0.04).unwrap(),
            cage,
            "{name}: not deterministic"
        );
        check_hull(&m, 150, 0.02, name);
        check_hull(&m, 60, 0.08, name);
    }
}

#[test]
fn voxel_hull_joins_separate_pieces() {
    let e = ellipsoid(2);
    let two = merged(&e, &translated(&e, [4.0, 1.0, 0.0]));
    let (cage, _) = check_hull(&two, 100, 0.03, "two pieces");
    // One component (prepare_cage checked) that reaches both pieces.
    assert!(cage.vertices.iter().any(|p| p[0] > 4.5) && cage.vertices.iter().any(|p| p[0] < -0.5));
    // An unused vertex far away is enclosed too.
    let mut lone = e.clone();
    lone.vertices.push([0.0, 0.0, 2.0]);
    check_hull(&lone, 80, 0.05, "stray vertex");
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn voxel_hull_of_crane_frame_0() {
    let m = crane0();
    check_hull(&m, 100, 0.03, "crane");
}

#[test]
fn voxel_hull_rejects_bad_arguments() {
    let m = ellipsoid(1);
    for off in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(voxel_hull(&m, 60, off), Err(Error::Invalid(_))),
            "{off}"
        );
    }
    assert!(matches!(voxel_hull(&m, 3, 0.05), Err(Error::Invalid(_))));
    assert!(matches!(
        voxel_hull(&TriMesh::default(), 60, 0.05),
        Err(Error::Invalid(_))
    ));
    let mut bad = m.clone();
    bad.faces[0][0] = 1000;
    assert!(matches!(voxel_hull(&bad, 60, 0.05), Err(Error::Invalid(_))));
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn voxel_hull_of_shared_static_meshes() {
    // Thin parts, handles (trap has genus 4 at this size), large flat areas.
    for n in ["trap", "spring", "umbrella"] {
        let m = common::mesh(&format!("pairs/{n}/{n}.obj"));
        check_hull(&m, 100, 0.03, n);
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn voxel_hull_extreme_arguments() {
    let m = md2_frame0("md2/faerie.md2");
    let diag = bounding_box_diagonal(&m.vertices);
    for (target, offset) in [(4, 0.05), (2000, 0.01), (80, 0.001), (80, 2.0)] {
        let c = voxel_hull(&m, target, offset).unwrap();
        let (_, r) = prepare_cage(c.clone(), "extreme").unwrap();
        assert!(!r.flipped);
        let n = c.vertices.len();
        assert!(n <= 2 * target.max(8), "target {target}: {n}");
        assert!(n * 2 >= target, "target {target}: {n}");
        let w = winding_numbers(&c.vertices, &c.faces, &m.vertices);
        assert!(
            w.iter().all(|&w| w > 0.99),
            "target {target}, offset {offset}"
        );
        let clearance = m
            .vertices
            .iter()
            .map(|&p| dist_to_mesh(&c, p))
            .fold(f64::INFINITY, f64::min);
        assert!(
            clearance >= offset * diag * 0.999,
            "offset {offset}: {clearance}"
        );
    }
    // A single triangle (flat, open) is enclosed too.
    let tri = TriMesh::new(
        vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        vec![[0, 1, 2]],
    );
    check_hull(&tri, 30, 0.05, "triangle");
}

// ---------------------------------------------------------------- hierarchical winding numbers

/// Query points for a mesh: `random` uniform points in its bounding box scaled 1.5× about the
/// centre, then its vertices, edge midpoints and face centroids (on the surface), and each
/// centroid pushed off its face by ±1e-9, ±1e-6, ±1e-3 of the diagonal (near the surface).
fn probe_points(m: &TriMesh, random: usize, seed: u64) -> Vec<Point> {
    let (lo, hi) = common::bbox(&m.vertices);
    let diag = common::diagonal(&m.vertices);
    let mut rng = common::Rng(seed);
    let mut pts: Vec<Point> = (0..random)
        .map(|_| {
            std::array::from_fn(|k| {
                let c = 0.5 * (lo[k] + hi[k]);
                c + 1.5 * (hi[k] - lo[k]) * (rng.next() - 0.5)
            })
        })
        .collect();
    pts.extend(&m.vertices);
    for t in &m.faces {
        let [a, b, c] = t.map(|v| m.vertices[v]);
        pts.extend([a, b, c].iter().zip([b, c, a]).map(|(p, q)| {
            let mid: Point = std::array::from_fn(|k| 0.5 * (p[k] + q[k]));
            mid
        }));
        let g: Point = std::array::from_fn(|k| (a[k] + b[k] + c[k]) / 3.0);
        pts.push(g);
        let n = common::vcross(common::vsub(b, a), common::vsub(c, a));
        if common::vnorm(n) > 0.0 {
            let n = common::unit(n);
            for s in [1e-9, 1e-6, 1e-3, -1e-9, -1e-6, -1e-3] {
                pts.push(common::vadd(g, common::vscale(n, s * diag)));
            }
        }
    }
    pts
}

/// The tree (`winding_numbers`) against the brute-force sum (`winding_number`) at every point:
/// returns the largest difference, asserting it is below `tol`.
fn tree_vs_brute(m: &TriMesh, pts: &[Point], tol: f64, what: &str) -> f64 {
    let tree = winding_numbers(&m.vertices, &m.faces, pts);
    assert_eq!(tree.len(), pts.len());
    let mut worst = 0.0f64;
    for (p, &w) in pts.iter().zip(&tree) {
        let brute = winding_number(&m.vertices, &m.faces, *p);
        let d = (w - brute).abs();
        assert!(d < tol, "{what}: at {p:?} tree {w} brute {brute}");
        worst = worst.max(d);
    }
    worst
}

/// `m` with its `k`th face repeated, plus a zero-area face (collinear corners), a face with a
/// repeated corner, and a face with its reverse (which cancel).
fn with_bad_faces(m: &TriMesh, k: usize) -> TriMesh {
    let mut bad = m.clone();
    let [a, b, c] = m.faces[k];
    let (pa, pb) = (m.vertices[a], m.vertices[b]);
    let mid: Point = std::array::from_fn(|d| 0.5 * (pa[d] + pb[d]));
    bad.vertices.push(mid);
    let mid = bad.vertices.len() - 1;
    bad.faces
        .extend([[a, b, c], [a, mid, b], [a, a, c], [b, c, mid], [b, mid, c]]);
    bad
}

#[test]
fn tree_winding_numbers_of_small_meshes() {
    let c = cube();
    let pts = probe_points(&c, 4000, 7);
    tree_vs_brute(&c, &pts, 1e-12, "cube");
    let w = winding_numbers(
        &c.vertices,
        &c.faces,
        &[[0.0; 3], [3.0, 0.0, 0.0], [1.0, 0.2, -0.3]],
    );
    assert!((w[0] - 1.0).abs() < 1e-12 && w[1].abs() < 1e-12 && (w[2] - 0.5).abs() < 1e-12);

    // Meshes of many nodes: a closed ellipsoid, the same opened (its faces above z = 0.3
    // removed: fractional values), and both with repeated, degenerate and cancelling faces.
    let e = ellipsoid(3);
    let mut open = e.clone();
    open.faces
        .retain(|t| t.iter().any(|&v| e.vertices[v][2] < 0.3));
    assert!(open.faces.len() < e.faces.len());
    for (m, what) in [
        (e.clone(), "ellipsoid"),
        (open.clone(), "open ellipsoid"),
        (with_bad_faces(&e, 100), "ellipsoid with bad faces"),
        (with_bad_faces(&open, 7), "open ellipsoid with bad faces"),
    ] {
        let pts = probe_points(&m, 4000, 11);
        tree_vs_brute(&m, &pts, 1e-12, what);
    }
    // The open values are really fractional (so a cap of the wrong sign would show), and the
    // centroids of a closed mesh are on the surface: ½.
    let w = winding_numbers(&open.vertices, &open.faces, &[[0.0; 3], [0.0, 0.0, 0.9]]);
    assert!(w[0] > 0.2 && w[0] < 0.9 && w[1].abs() > 0.01, "{w:?}");
    let g: Vec<Point> = e
        .faces
        .iter()
        .map(|t| std::array::from_fn(|k| t.iter().map(|&v| e.vertices[v][k]).sum::<f64>() / 3.0))
        .collect();
    for w in winding_numbers(&e.vertices, &e.faces, &g) {
        assert!((w - 0.5).abs() < 1e-12, "{w}");
    }

    // The open cube (one side removed) and a non-manifold pair of cubes sharing an edge.
    let mut oc = c.clone();
    oc.faces.drain(2..4);
    tree_vs_brute(&oc, &probe_points(&oc, 4000, 13), 1e-12, "open cube");
    let two = merged(&c, &translated(&c, [2.0, 2.0, 0.0]));
    tree_vs_brute(&two, &probe_points(&two, 4000, 17), 1e-12, "two cubes");
    let bad = with_bad_faces(&c, 3);
    tree_vs_brute(
        &bad,
        &probe_points(&bad, 4000, 19),
        1e-12,
        "cube with bad faces",
    );
}

#[test]
fn tree_winding_numbers_of_degenerate_input() {
    let c = cube();
    let pts = [[0.0; 3], [5.0, 0.0, 0.0]];
    // No faces: 0.
    assert_eq!(winding_numbers(&c.vertices, &[], &pts), vec![0.0, 0.0]);
    assert!(winding_numbers(&[], &[], &pts).iter().all(|&w| w == 0.0));
    assert!(winding_numbers(&c.vertices, &c.faces, &[]).is_empty());
    // A face index out of range: NaN, not a panic (brute force too).
    let mut oob = c.faces.clone();
    oob.push([0, 1, 99]);
    assert!(winding_numbers(&c.vertices, &oob, &pts)
        .iter()
        .all(|w| w.is_nan()));
    assert!(winding_number(&c.vertices, &oob, pts[0]).is_nan());
    let report = vertices_outside(&TriMesh::new(c.vertices.clone(), oob), &pts);
    assert_eq!(report.count, 0);
    // A NaN vertex or a NaN point gives NaN, as the brute-force sum does.
    let e = ellipsoid(3);
    let mut nan = e.clone();
    nan.vertices[5] = [f64::NAN, 0.0, 0.0];
    for w in winding_numbers(&nan.vertices, &nan.faces, &pts) {
        assert!(w.is_nan());
    }
    assert!(winding_number(&nan.vertices, &nan.faces, pts[1]).is_nan());
    assert!(winding_numbers(&e.vertices, &e.faces, &[[f64::NAN, 0.0, 0.0]])[0].is_nan());
    // Only degenerate faces (all corners at one point, or collinear): 0 everywhere.
    let flat = TriMesh::new(
        vec![[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]],
        [[0, 0, 0], [0, 1, 2], [1, 1, 2]].repeat(5),
    );
    for w in winding_numbers(
        &flat.vertices,
        &flat.faces,
        &[[0.5, 1.0, 0.0], [0.5, 0.0, 0.0]],
    ) {
        assert!(w.abs() < 1e-15, "{w}");
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn tree_winding_numbers_of_shared_cages() {
    let Some(dir) = common::data("cages") else {
        return;
    };
    let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "obj"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 10, "{}", paths.len());
    let mut worst = 0.0f64;
    for (i, p) in paths.iter().enumerate() {
        // The faces as the file gives them (no welding or flipping).
        let m = common::read(p);
        let pts = probe_points(&m, 3000, 1 + i as u64);
        worst = worst.max(tree_vs_brute(&m, &pts, 1e-12, &p.display().to_string()));
        // Face centroids of a closed cage: ½.
        if prepare_cage(m.clone(), "cage").is_ok_and(|(c, _)| c == m) {
            let g: Vec<Point> = m
                .faces
                .iter()
                .map(|t| {
                    std::array::from_fn(|k| t.iter().map(|&v| m.vertices[v][k]).sum::<f64>() / 3.0)
                })
                .collect();
            for w in winding_numbers(&m.vertices, &m.faces, &g) {
                assert!((w - 0.5).abs() < 1e-9, "{}: {w}", p.display());
            }
        }
    }
    eprintln!("largest |tree - brute| on the shared cages: {worst:e}");
    // The crane's rest mesh in its 500-face cage: all inside, as brute force says.
    let cage = common::mesh("cages/crane_f0_nestedcage_500.obj");
    let mesh = crane0();
    tree_vs_brute(&cage, &mesh.vertices, 1e-12, "crane in its cage");
}
