//! Mean value coordinates on random closed cages: random star-shaped polyhedra (a subdivided
//! octahedron with a random radius per vertex, then a random affine map), from a seeded
//! generator. Inside, the coordinates sum to one and reproduce the point (linear precision);
//! everywhere (inside, outside, near and on faces, edges and vertices) they are finite.

mod common;

use cager::coords::mean_value_coordinates;
use cager::{Point, TriMesh};
use common::{octahedron, subdivide, vadd, vcross, vdot, vnorm, vscale, vsub, Rng};

/// A random star-shaped cage about the origin, mapped by a random well-conditioned affine map;
/// also returns the map's centre (the image of the origin).
fn random_cage(rng: &mut Rng, levels: usize) -> (TriMesh, Point) {
    let mut m = octahedron();
    for _ in 0..levels {
        m = subdivide(&m).0;
    }
    for p in &mut m.vertices {
        let r = 0.5 + rng.next();
        *p = vscale(*p, r / vnorm(*p));
    }
    // x ↦ A x + t with A = a random rotation-ish shear with positive determinant.
    let mut a = [[0.0; 3]; 3];
    for (i, row) in a.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = if i == j {
                1.0 + rng.next()
            } else {
                0.6 * (rng.next() - 0.5)
            };
        }
    }
    let t = [
        rng.next() * 10.0 - 5.0,
        rng.next() * 10.0 - 5.0,
        rng.next() - 0.5,
    ];
    let map = |p: Point| -> Point { std::array::from_fn(|i| vdot(a[i], p) + t[i]) };
    for p in &mut m.vertices {
        *p = map(*p);
    }
    (m, t)
}

fn centroid(m: &TriMesh, f: usize) -> Point {
    let [a, b, c] = m.faces[f].map(|i| m.vertices[i]);
    vscale(vadd(vadd(a, b), c), 1.0 / 3.0)
}

/// `p` moved by `s` times its offset from `centre` (s < 0: towards the centre).
fn along(centre: Point, p: Point, s: f64) -> Point {
    vadd(p, vscale(vsub(p, centre), s))
}

#[test]
fn mvc_on_random_star_shaped_cages() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for trial in 0..12 {
        let (cage, centre) = random_cage(&mut rng, 1 + trial % 2);
        let scale = cage
            .vertices
            .iter()
            .map(|p| vnorm(vsub(*p, centre)))
            .fold(0.0, f64::max);
        // Distance from the centre to the nearest face plane: a ball surely inside.
        let inner = cage
            .faces
            .iter()
            .map(|t| {
                let [a, b, c] = t.map(|i| cage.vertices[i]);
                let nrm = vcross(vsub(b, a), vsub(c, a));
                vdot(nrm, vsub(a, centre)).abs() / vnorm(nrm)
            })
            .fold(f64::INFINITY, f64::min);
        assert!(inner > 0.0);

        let mut inside: Vec<Point> = (0..40)
            .map(|_| {
                let d = [rng.next() - 0.5, rng.next() - 0.5, rng.next() - 0.5];
                vadd(centre, vscale(d, 0.95 * inner * rng.next() / vnorm(d)))
            })
            .collect();
        inside.push(centre);
        // Just inside faces and vertices (the cage is star-shaped about the centre).
        for f in (0..cage.faces.len()).step_by(3) {
            for eps in [1e-3, 1e-7, 1e-11] {
                inside.push(along(centre, centroid(&cage, f), -eps));
            }
        }
        for v in (0..cage.vertices.len()).step_by(2) {
            inside.push(along(centre, cage.vertices[v], -1e-9));
        }

        let mut elsewhere: Vec<Point> = Vec::new();
        for f in (0..cage.faces.len()).step_by(3) {
            let c = centroid(&cage, f);
            elsewhere.push(c); // on the face
            elsewhere.push(along(centre, c, 1e-9)); // just outside
            elsewhere.push(along(centre, c, 2.0)); // well outside
            let [a, b, _] = cage.faces[f].map(|i| cage.vertices[i]);
            elsewhere.push(vscale(vadd(a, b), 0.5)); // on an edge
        }
        elsewhere.extend(cage.vertices.iter().copied()); // on vertices
        elsewhere.push(vadd(centre, [100.0 * scale, -50.0 * scale, 10.0 * scale]));

        let check = |points: &[Point], precise: bool| {
            let phi = mean_value_coordinates(&cage.vertices, &cage.faces, points)
                .unwrap_or_else(|e| panic!("trial {trial}: {e}"));
            for (i, p) in points.iter().enumerate() {
                let row: Vec<f64> = (0..phi.ncols()).map(|j| phi[(i, j)]).collect();
                assert!(
                    row.iter().all(|w| w.is_finite()),
                    "trial {trial}, point {i} {p:?}: non-finite coordinates"
                );
                let sum: f64 = row.iter().sum();
                assert!(
                    (sum - 1.0).abs() < 1e-9,
                    "trial {trial}, point {i}: sum {sum}"
                );
                if precise {
                    let mut x = [0.0; 3];
                    for (w, v) in row.iter().zip(&cage.vertices) {
                        x = vadd(x, vscale(*v, *w));
                    }
                    let err = vnorm(vsub(x, *p));
                    assert!(
                        err < 1e-9 * scale,
                        "trial {trial}, point {i} {p:?}: reproduced at {x:?} ({err:e})"
                    );
                }
            }
        };
        check(&inside, true);
        check(&elsewhere, false);
        // Linear precision holds on the cage and outside it too (MVC extend to all of space).
        let phi = mean_value_coordinates(&cage.vertices, &cage.faces, &elsewhere).unwrap();
        for (i, p) in elsewhere.iter().enumerate() {
            let mut x = [0.0; 3];
            for (j, v) in cage.vertices.iter().enumerate() {
                x = vadd(x, vscale(*v, phi[(i, j)]));
            }
            let err = vnorm(vsub(x, *p));
            assert!(
                err < 1e-6 * scale,
                "trial {trial}, point {i} {p:?}: {err:e}"
            );
        }
    }
}
