//! Midpoint subdivision: counts, shared edges split once, positions, determinism.

use cager::subdivide::Midpoint;
use cager::Point;
use std::collections::HashSet;

/// A closed tetrahedron, outward.
fn tetra() -> (Vec<Point>, Vec<[usize; 3]>) {
    let v = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let f = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
    (v, f)
}

fn edges(faces: &[[usize; 3]]) -> HashSet<[usize; 2]> {
    faces
        .iter()
        .flat_map(|t| (0..3).map(move |c| [t[c].min(t[(c + 1) % 3]), t[c].max(t[(c + 1) % 3])]))
        .collect()
}

#[test]
fn counts_follow_euler_on_a_closed_mesh() {
    let (v, f) = tetra();
    let (mut nv, mut nf) = (v.len(), f.len());
    for level in 0..4 {
        let map = Midpoint::new(v.len(), &f, level).unwrap();
        assert_eq!(map.faces.len(), nf, "level {level} faces");
        assert_eq!(map.len(), nv, "level {level} vertices");
        // Closed: every edge shared by two faces, so E = 3F/2 and V − E + F = 2.
        let e = edges(&map.faces).len();
        assert_eq!(2 * e, 3 * map.faces.len());
        assert_eq!(map.len() + map.faces.len(), e + 2);
        nv += 3 * nf / 2;
        nf *= 4;
    }
}

#[test]
fn each_shared_edge_is_split_once_at_its_midpoint() {
    let (v, f) = tetra();
    let map = Midpoint::new(v.len(), &f, 1).unwrap();
    // One new vertex per input edge, no duplicates.
    let parents: HashSet<[usize; 2]> = map.parents.iter().copied().collect();
    assert_eq!(parents.len(), map.parents.len());
    assert_eq!(parents, edges(&f));
    let p = map.apply(&v);
    assert_eq!(&p[..4], &v[..]);
    for (k, &[a, b]) in map.parents.iter().enumerate() {
        for c in 0..3 {
            assert_eq!(p[4 + k][c], 0.5 * (v[a][c] + v[b][c]));
        }
    }
    // Orientation kept: the corner triangles of input face 0 keep its corner order.
    let [a, b, c] = f[0];
    assert_eq!(map.faces[0][0], a);
    assert_eq!(map.faces[1][1], b);
    assert_eq!(map.faces[2][2], c);
    // No point repeated: positions of distinct vertices differ.
    let keys: HashSet<[u64; 3]> = p.iter().map(|q| q.map(f64::to_bits)).collect();
    assert_eq!(keys.len(), p.len());
}

#[test]
fn same_input_gives_the_same_map_and_bytes() {
    let (v, f) = tetra();
    let a = Midpoint::new(v.len(), &f, 3).unwrap();
    let b = Midpoint::new(v.len(), &f, 3).unwrap();
    assert_eq!(a, b);
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, map: &Midpoint| {
        let path = dir.path().join(name);
        let frames = vec![
            map.apply(&v),
            map.apply(&v.iter().map(|p| p.map(|x| 2.0 * x)).collect::<Vec<_>>()),
        ];
        cager::io::write_point_cache(&path, &frames, 30.0).unwrap();
        std::fs::read(path).unwrap()
    };
    assert_eq!(write("a.pc2", &a), write("b.pc2", &b));
    // A level's vertices are a prefix of the next level's (the parents are appended in order).
    let c = Midpoint::new(v.len(), &f, 2).unwrap();
    assert_eq!(&a.parents[..c.parents.len()], &c.parents[..]);
}

#[test]
fn bad_faces_and_huge_requests_are_refused() {
    let (v, mut f) = tetra();
    let err = Midpoint::new(v.len(), &[[0, 1, 9]], 1)
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("face 0") && err.contains("beyond the 4 vertices"),
        "{err}"
    );
    f.truncate(1);
    let err = Midpoint::new(v.len(), &f, 40).unwrap_err().to_string();
    assert!(err.contains("would exceed"), "{err}");
}

#[test]
fn an_edge_split_in_k_has_k_squared_faces_and_shares_its_edge_points() {
    use cager::subdivide::EdgeSplit;
    let (v, f) = tetra();
    for k in 1..6 {
        let map = EdgeSplit::new(v.len(), &f, k).unwrap();
        assert_eq!(map.faces.len(), f.len() * k * k, "k = {k}");
        // 6 edges with k − 1 points each, 4 faces with (k − 1)(k − 2)/2 inside.
        assert_eq!(
            map.len(),
            4 + 6 * (k - 1) + 4 * (k - 1) * (k.max(2) - 2) / 2
        );
        // Closed and manifold: each edge in two faces, Euler characteristic 2.
        let e = edges(&map.faces).len();
        assert_eq!(2 * e, 3 * map.faces.len());
        assert_eq!(map.len() + map.faces.len(), e + 2);
        // Every face keeps its parent's orientation: the split surface's volume is the input's.
        let p = map.apply(&v);
        let vol = |p: &[Point], f: &[[usize; 3]]| {
            f.iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| p[i]);
                    (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                        + a[2] * (b[0] * c[1] - b[1] * c[0]))
                        / 6.0
                })
                .sum::<f64>()
        };
        assert!((vol(&p, &map.faces) - vol(&v, &f)).abs() < 1e-12, "k = {k}");
        // No two vertices at the same place: edge points were made once.
        let mut keys: Vec<[i64; 3]> = p
            .iter()
            .map(|q| q.map(|x| (x * 1e6).round() as i64))
            .collect();
        keys.sort_unstable();
        keys.dedup();
        assert_eq!(keys.len(), map.len(), "k = {k}");
    }
    // k = 2 places the vertices where one midpoint level does.
    let (a, b) = (
        EdgeSplit::new(v.len(), &f, 2).unwrap().apply(&v),
        Midpoint::new(v.len(), &f, 1).unwrap().apply(&v),
    );
    let sorted = |mut p: Vec<Point>| {
        p.sort_by(|x, y| x.partial_cmp(y).unwrap());
        p
    };
    assert_eq!(sorted(a), sorted(b));
    assert!(EdgeSplit::new(v.len(), &f, 0).is_err());
    assert!(EdgeSplit::new(v.len(), &[[0, 1, 9]], 3).is_err());
    assert!(EdgeSplit::new(1 << 20, &vec![[0, 1, 2]; 1 << 20], 200).is_err());
}
