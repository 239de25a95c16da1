//! Mean value coordinates against an independent high-precision evaluation.
//!
//! The reference is the textbook formula of Ju, Schaefer & Warren 2005 (θ_i = 2 asin(l_i / 2),
//! h, c_i, s_i, w_i), evaluated with 256-bit floats (astro-float) from the very same f64 inputs
//! (converted exactly). The production code uses a different formulation (mean vectors, atan2,
//! double-double for faces seen edge-on), so agreement checks both.
//!
//! Points: at distances 1e-9 .. 1e-4 of the cage diagonal from face interiors, edges and vertices
//! (on both sides), from the plane of a face far from the face itself (inside the cage), and well
//! inside, for non-convex cages: an L-shaped prism, a star-shaped polyhedron, and real cages.
//! Bars: 1e-8 (max |ΔΦ|) near the surface and near a face's plane, 1e-10 well inside (and, not
//! required, well outside); far away (10 and 1e3 diagonals) 1e-12 relative to max |Φ|.
//! `cargo test --test coords_precision -- --nocapture` prints the table.

mod common;

use astro_float::{BigFloat, Consts, RoundingMode, Sign};
use cager::coords::mean_value_coordinates;
use cager::Point;
use common::{bbox, diagonal, mesh_arrays, unit, vadd, vcross, vdot, vnorm, vscale, vsub, Rng};
use rayon::prelude::*;

const P: usize = 256;
const RM: RoundingMode = RoundingMode::ToEven;
const DISTANCES: [f64; 6] = [1e-9, 1e-8, 1e-7, 1e-6, 1e-5, 1e-4];
const BAR_NEAR: f64 = 1e-8;
const BAR_INSIDE: f64 = 1e-10;

// ---------------------------------------------------------------- 256-bit reference (Ju et al.)

fn bf(x: f64) -> BigFloat {
    BigFloat::from_f64(x, P)
}
fn add(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.add(b, P, RM)
}
fn sub(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.sub(b, P, RM)
}
fn mul(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.mul(b, P, RM)
}
fn div(a: &BigFloat, b: &BigFloat) -> BigFloat {
    a.div(b, P, RM)
}
fn sqrt(a: &BigFloat) -> BigFloat {
    a.sqrt(P, RM)
}

/// Nearest f64 of a BigFloat (via the top mantissa word; one rounding).
fn to_f64(x: &BigFloat) -> f64 {
    if x.is_zero() {
        return 0.0;
    }
    let (m, _, s, e, _) = x.as_raw_parts().expect("finite reference value");
    let top = *m.last().unwrap() as f64; // most significant word, leading bit set
    let v = top * 2f64.powi(-64) * 2f64.powi(e);
    if s == Sign::Neg {
        -v
    } else {
        v
    }
}

type BigPoint = [BigFloat; 3];

fn bdot(a: &BigPoint, b: &BigPoint) -> BigFloat {
    add(
        &add(&mul(&a[0], &b[0]), &mul(&a[1], &b[1])),
        &mul(&a[2], &b[2]),
    )
}
fn bcross(a: &BigPoint, b: &BigPoint) -> BigPoint {
    [
        sub(&mul(&a[1], &b[2]), &mul(&a[2], &b[1])),
        sub(&mul(&a[2], &b[0]), &mul(&a[0], &b[2])),
        sub(&mul(&a[0], &b[1]), &mul(&a[1], &b[0])),
    ]
}

/// Reference mean value weights (Ju et al. 2005, Figure 4 pseudocode), normalised; also returns
/// the linear-precision residual |Σ Φ_j CV_j − x| computed in 256 bits (a self-check).
fn reference_row(
    cv: &[Point],
    cf: &[[usize; 3]],
    x: Point,
    cc: &mut Consts,
) -> (Vec<BigFloat>, f64) {
    let eps = BigFloat::from_f64(1e-60, P);
    let pi = cc.pi(P, RM);
    let two = bf(2.0);
    let one = bf(1.0);
    let xb: BigPoint = [bf(x[0]), bf(x[1]), bf(x[2])];
    let mut d = Vec::with_capacity(cv.len());
    let mut u: Vec<BigPoint> = Vec::with_capacity(cv.len());
    for p in cv {
        let a: BigPoint = [
            sub(&bf(p[0]), &xb[0]),
            sub(&bf(p[1]), &xb[1]),
            sub(&bf(p[2]), &xb[2]),
        ];
        let dj = sqrt(&bdot(&a, &a));
        u.push([div(&a[0], &dj), div(&a[1], &dj), div(&a[2], &dj)]);
        d.push(dj);
    }
    let mut w: Vec<BigFloat> = vec![bf(0.0); cv.len()];
    for t in cf {
        let mut theta: Vec<BigFloat> = Vec::with_capacity(3);
        for i in 0..3 {
            let (a, b) = (&u[t[(i + 1) % 3]], &u[t[(i + 2) % 3]]);
            let diff: BigPoint = [sub(&a[0], &b[0]), sub(&a[1], &b[1]), sub(&a[2], &b[2])];
            let l = sqrt(&bdot(&diff, &diff));
            theta.push(mul(&two, &div(&l, &two).asin(P, RM, cc)));
        }
        let h = div(&add(&add(&theta[0], &theta[1]), &theta[2]), &two);
        if sub(&pi, &h).abs().cmp(&eps) == Some(-1) {
            panic!("reference: point {x:?} lies on a face");
        }
        let sin_t: Vec<BigFloat> = theta.iter().map(|th| th.sin(P, RM, cc)).collect();
        let sin_h = h.sin(P, RM, cc);
        let det = bdot(&u[t[0]], &bcross(&u[t[1]], &u[t[2]]));
        let sgn = if det.is_negative() { -1.0 } else { 1.0 };
        let mut c = Vec::with_capacity(3);
        let mut s = Vec::with_capacity(3);
        for i in 0..3 {
            let num = mul(&mul(&two, &sin_h), &sub(&h, &theta[i]).sin(P, RM, cc));
            let ci = sub(
                &div(&num, &mul(&sin_t[(i + 1) % 3], &sin_t[(i + 2) % 3])),
                &one,
            );
            let r = sub(&one, &mul(&ci, &ci));
            let r = if r.is_negative() { bf(0.0) } else { r };
            s.push(mul(&bf(sgn), &sqrt(&r)));
            c.push(ci);
        }
        if s.iter().any(|si| si.abs().cmp(&eps) != Some(1)) {
            continue; // x in the plane of the face, outside it: no contribution
        }
        for i in 0..3 {
            let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
            let num = sub(
                &sub(&theta[i], &mul(&c[i1], &theta[i2])),
                &mul(&c[i2], &theta[i1]),
            );
            let den = mul(&mul(&d[t[i]], &sin_t[i1]), &s[i2]);
            w[t[i]] = add(&w[t[i]], &div(&num, &den));
        }
    }
    let total = w.iter().fold(bf(0.0), |acc, v| add(&acc, v));
    let phi: Vec<BigFloat> = w.iter().map(|v| div(v, &total)).collect();
    let mut res = 0.0f64;
    for k in 0..3 {
        let mut s = bf(0.0);
        for (j, p) in cv.iter().enumerate() {
            s = add(&s, &mul(&phi[j], &bf(p[k])));
        }
        res = res.max(to_f64(&sub(&s, &xb[k])).abs());
    }
    (phi, res)
}

// ---------------------------------------------------------------- geometry helpers (f64)

fn face_normal(cv: &[Point], t: [usize; 3]) -> Point {
    vcross(vsub(cv[t[1]], cv[t[0]]), vsub(cv[t[2]], cv[t[0]]))
}

fn signed_volume(cv: &[Point], cf: &[[usize; 3]]) -> f64 {
    cf.iter()
        .map(|t| vdot(cv[t[0]], vcross(cv[t[1]], cv[t[2]])) / 6.0)
        .sum()
}

/// Generalised winding number (solid angles, Van Oosterom–Strackee): ~1 inside, ~0 outside.
fn winding(cv: &[Point], cf: &[[usize; 3]], x: Point) -> f64 {
    let mut s = 0.0;
    for t in cf {
        let a = vsub(cv[t[0]], x);
        let b = vsub(cv[t[1]], x);
        let c = vsub(cv[t[2]], x);
        let (la, lb, lc) = (vnorm(a), vnorm(b), vnorm(c));
        let num = vdot(a, vcross(b, c));
        let den = la * lb * lc + vdot(a, b) * lc + vdot(b, c) * la + vdot(c, a) * lb;
        s += 2.0 * num.atan2(den);
    }
    s / (4.0 * std::f64::consts::PI)
}

/// Distance from x to triangle (a, b, c) (Ericson, Real-Time Collision Detection 5.1.5).
fn point_triangle_distance(x: Point, a: Point, b: Point, c: Point) -> f64 {
    let ab = vsub(b, a);
    let ac = vsub(c, a);
    let ap = vsub(x, a);
    let d1 = vdot(ab, ap);
    let d2 = vdot(ac, ap);
    let q = if d1 <= 0.0 && d2 <= 0.0 {
        a
    } else {
        let bp = vsub(x, b);
        let d3 = vdot(ab, bp);
        let d4 = vdot(ac, bp);
        let cp = vsub(x, c);
        let d5 = vdot(ab, cp);
        let d6 = vdot(ac, cp);
        let vc = d1 * d4 - d3 * d2;
        let vb = d5 * d2 - d1 * d6;
        let va = d3 * d6 - d5 * d4;
        if d3 >= 0.0 && d4 <= d3 {
            b
        } else if d6 >= 0.0 && d5 <= d6 {
            c
        } else if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
            vadd(a, vscale(ab, d1 / (d1 - d3)))
        } else if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
            vadd(a, vscale(ac, d2 / (d2 - d6)))
        } else if va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0 {
            vadd(b, vscale(vsub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6))))
        } else {
            let den = 1.0 / (va + vb + vc);
            vadd(a, vadd(vscale(ab, vb * den), vscale(ac, vc * den)))
        }
    };
    vnorm(vsub(x, q))
}

fn surface_distance(cv: &[Point], cf: &[[usize; 3]], x: Point) -> f64 {
    cf.iter()
        .map(|t| point_triangle_distance(x, cv[t[0]], cv[t[1]], cv[t[2]]))
        .fold(f64::INFINITY, f64::min)
}

// ---------------------------------------------------------------- cages

/// L-shaped prism (non-convex: one reflex edge), rotated and shifted so that no coordinate is
/// dyadic and the split quads are only nearly coplanar.
fn l_prism() -> (Vec<Point>, Vec<[usize; 3]>) {
    let (mut v, f) = common::l_prism();
    transform(&mut v, 0.3, 0.7, 1.1, [0.31, -0.17, 0.123], 0.77);
    (v, f)
}

/// Perturbed UV sphere: every vertex moved along its own ray (star-shaped, non-convex).
fn star() -> (Vec<Point>, Vec<[usize; 3]>) {
    let (nlat, nlon) = (6usize, 8usize);
    let mut v: Vec<Point> = vec![[0.0, 0.0, 1.0]];
    for i in 1..nlat {
        let th = std::f64::consts::PI * i as f64 / nlat as f64;
        for j in 0..nlon {
            let ph = 2.0 * std::f64::consts::PI * (j as f64 + 0.5 * (i % 2) as f64) / nlon as f64;
            v.push([th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]);
        }
    }
    v.push([0.0, 0.0, -1.0]);
    let ring = |i: usize, j: usize| 1 + (i - 1) * nlon + (j % nlon);
    let south = v.len() - 1;
    let mut f: Vec<[usize; 3]> = Vec::new();
    for j in 0..nlon {
        f.push([0, ring(1, j), ring(1, j + 1)]);
        f.push([south, ring(nlat - 1, j + 1), ring(nlat - 1, j)]);
    }
    for i in 1..nlat - 1 {
        for j in 0..nlon {
            let (a, b) = (ring(i, j), ring(i, j + 1));
            let (c, d) = (ring(i + 1, j), ring(i + 1, j + 1));
            if i % 2 == 1 {
                f.push([a, c, d]);
                f.push([a, d, b]);
            } else {
                f.push([a, c, b]);
                f.push([b, c, d]);
            }
        }
    }
    for (k, p) in v.iter_mut().enumerate() {
        let r = 1.0 + 0.45 * (7.3 * k as f64).sin();
        *p = vscale(*p, r);
    }
    transform(&mut v, 0.5, -0.4, 0.2, [0.05, 0.11, -0.07], 1.0);
    orient_outward(&v, &mut f);
    (v, f)
}

fn transform(v: &mut [Point], a: f64, b: f64, c: f64, t: Point, s: f64) {
    let rx = |p: Point| {
        [
            p[0],
            a.cos() * p[1] - a.sin() * p[2],
            a.sin() * p[1] + a.cos() * p[2],
        ]
    };
    let ry = |p: Point| {
        [
            b.cos() * p[0] + b.sin() * p[2],
            p[1],
            -b.sin() * p[0] + b.cos() * p[2],
        ]
    };
    let rz = |p: Point| {
        [
            c.cos() * p[0] - c.sin() * p[1],
            c.sin() * p[0] + c.cos() * p[1],
            p[2],
        ]
    };
    for p in v.iter_mut() {
        *p = vadd(vscale(rz(ry(rx(*p))), s), t);
    }
}

fn orient_outward(v: &[Point], f: &mut [[usize; 3]]) {
    if signed_volume(v, f) < 0.0 {
        for t in f.iter_mut() {
            t.swap(1, 2);
        }
    }
}

// ---------------------------------------------------------------- test points

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum Case {
    Face,
    Edge,
    Vertex,
    /// In (near) the plane of a face, far from the face, inside the cage.
    Plane,
}

struct Sample {
    case: Case,
    /// Offset along the chosen direction, in cage diagonals (signed), or 0 for well-inside points.
    dist: f64,
    x: Point,
}

fn edges_with_faces(cf: &[[usize; 3]]) -> Vec<([usize; 2], Vec<usize>)> {
    let mut map: std::collections::BTreeMap<[usize; 2], Vec<usize>> = Default::default();
    for (fi, t) in cf.iter().enumerate() {
        for s in 0..3 {
            let (a, b) = (t[s], t[(s + 1) % 3]);
            map.entry([a.min(b), a.max(b)]).or_default().push(fi);
        }
    }
    map.into_iter().collect()
}

/// Picks `k` indices out of `n`: spread by a hash, plus the extreme one given first.
fn picks(n: usize, k: usize, first: usize, seed: u64) -> Vec<usize> {
    let mut out = vec![first];
    let mut r = Rng(seed);
    while out.len() < k.min(n) {
        let i = (r.next() * n as f64) as usize % n;
        if !out.contains(&i) {
            out.push(i);
        }
    }
    out
}

/// Samples at `DISTANCES` (in diagonals `diag`) from `q` along `dir` and against it, in that order.
fn offsets(case: Case, q: Point, dir: Point, diag: f64) -> impl Iterator<Item = Sample> {
    DISTANCES.iter().flat_map(move |&dd| {
        [1.0, -1.0].map(|sgn| Sample {
            case,
            dist: sgn * dd,
            x: vadd(q, vscale(dir, sgn * dd * diag)),
        })
    })
}

fn samples(cv: &[Point], cf: &[[usize; 3]], per_case: usize, seed: u64) -> Vec<Sample> {
    let diag = diagonal(cv);
    let mut out = Vec::new();
    let normals: Vec<Point> = cf.iter().map(|&t| unit(face_normal(cv, t))).collect();
    let areas: Vec<f64> = cf.iter().map(|&t| vnorm(face_normal(cv, t))).collect();
    // Faces: the smallest one plus spread ones.
    let smallest = (0..cf.len())
        .min_by(|&a, &b| areas[a].total_cmp(&areas[b]))
        .unwrap();
    for fi in picks(cf.len(), per_case, smallest, seed) {
        let t = cf[fi];
        let q = vadd(
            vadd(vscale(cv[t[0]], 0.31), vscale(cv[t[1]], 0.33)),
            vscale(cv[t[2]], 0.36),
        );
        out.extend(offsets(Case::Face, q, normals[fi], diag));
    }
    // Edges (the shortest plus spread ones), along the bisector of the two face normals.
    let edges = edges_with_faces(cf);
    let shortest = (0..edges.len())
        .min_by(|&a, &b| {
            let la = vnorm(vsub(cv[edges[a].0[1]], cv[edges[a].0[0]]));
            let lb = vnorm(vsub(cv[edges[b].0[1]], cv[edges[b].0[0]]));
            la.total_cmp(&lb)
        })
        .unwrap();
    for ei in picks(edges.len(), per_case, shortest, seed ^ 0x55) {
        let ([a, b], ref fs) = edges[ei];
        let dir = unit(fs.iter().fold([0.0; 3], |s, &f| vadd(s, normals[f])));
        let q = vadd(cv[a], vscale(vsub(cv[b], cv[a]), 0.43));
        out.extend(offsets(Case::Edge, q, dir, diag));
    }
    // Vertices, along the angle-weighted normal.
    let mut vn = vec![[0.0; 3]; cv.len()];
    for (fi, t) in cf.iter().enumerate() {
        for s in 0..3 {
            let e1 = unit(vsub(cv[t[(s + 1) % 3]], cv[t[s]]));
            let e2 = unit(vsub(cv[t[(s + 2) % 3]], cv[t[s]]));
            let ang = vnorm(vcross(e1, e2)).atan2(vdot(e1, e2));
            vn[t[s]] = vadd(vn[t[s]], vscale(normals[fi], ang));
        }
    }
    for vi in picks(cv.len(), per_case, cf[smallest][0], seed ^ 0xaa) {
        let dir = unit(vn[vi]);
        out.extend(offsets(Case::Vertex, cv[vi], dir, diag));
    }
    // Near the plane of a face, far (>= 0.05 diag) from the surface, inside the cage.
    let mut r = Rng(seed ^ 0x1234);
    let mut found = 0;
    let mut tries = 0;
    while found < per_case && tries < 20_000 {
        tries += 1;
        let fi = (r.next() * cf.len() as f64) as usize % cf.len();
        let t = cf[fi];
        let nrm = normals[fi];
        let e1 = unit(vsub(cv[t[1]], cv[t[0]]));
        let e2 = vcross(nrm, e1);
        let (s1, s2) = ((r.next() - 0.5) * diag, (r.next() - 0.5) * diag);
        let q = vadd(cv[t[0]], vadd(vscale(e1, s1), vscale(e2, s2)));
        if winding(cv, cf, q) < 0.5 || surface_distance(cv, cf, q) < 0.05 * diag {
            continue;
        }
        found += 1;
        out.extend(offsets(Case::Plane, q, nrm, diag));
    }
    out
}

/// Random points at least 0.05 diagonals from the surface, inside (or outside: within the
/// bounding box grown by half its size on each side).
fn well_away(cv: &[Point], cf: &[[usize; 3]], count: usize, seed: u64, inside: bool) -> Vec<Point> {
    let diag = diagonal(cv);
    let (lo, hi) = bbox(cv);
    let mut r = Rng(seed);
    let mut out = Vec::new();
    let grow = if inside { 0.0 } else { 0.5 };
    while out.len() < count {
        let x: Point = std::array::from_fn(|k| {
            lo[k] + ((1.0 + 2.0 * grow) * r.next() - grow) * (hi[k] - lo[k])
        });
        if (winding(cv, cf, x) > 0.5) == inside && surface_distance(cv, cf, x) > 0.05 * diag {
            out.push(x);
        }
    }
    out
}

/// Points `dist` diagonals from the cage's bounding-box centre, in spread directions.
fn far_points(cv: &[Point], count: usize, dist: f64, seed: u64) -> Vec<Point> {
    let diag = diagonal(cv);
    let (lo, hi) = bbox(cv);
    let c = vscale(vadd(lo, hi), 0.5);
    let mut r = Rng(seed);
    (0..count)
        .map(|_| {
            let d = unit([r.next() - 0.5, r.next() - 0.5, r.next() - 0.5]);
            vadd(c, vscale(d, dist * diag))
        })
        .collect()
}

// ---------------------------------------------------------------- the comparison

struct Outcome {
    table: Vec<String>,
    worst_near: f64,
    worst_inside: f64,
    worst_outside: f64,
    /// Far field: max |ΔΦ| / max |Φ_ref| per row.
    worst_far_rel: f64,
    worst_ref_residual: f64,
}

fn compare(name: &str, cv: &[Point], cf: &[[usize; 3]], per_case: usize, inside: usize) -> Outcome {
    assert!(signed_volume(cv, cf) > 0.0, "{name}: cage not outward");
    let diag = diagonal(cv);
    let smp = samples(cv, cf, per_case, 0x2545_f491_4f6c_dd1d);
    let ins = well_away(cv, cf, inside, 0x9e37_79b9, true);
    let outs = well_away(cv, cf, inside, 0x7f4a_7c15, false);
    let mut far = far_points(cv, 4, 10.0, 0xabcd);
    far.extend(far_points(cv, 4, 1e3, 0xef01));
    let mut pts: Vec<Point> = smp.iter().map(|s| s.x).collect();
    let (i0, o0, f0) = (
        pts.len(),
        pts.len() + ins.len(),
        pts.len() + ins.len() + outs.len(),
    );
    pts.extend_from_slice(&ins);
    pts.extend_from_slice(&outs);
    pts.extend_from_slice(&far);
    let phi = mean_value_coordinates(cv, cf, &pts).unwrap();
    let m = cv.len();
    // Reference rows in parallel (each worker with its own constant cache).
    let refs: Vec<(Vec<f64>, f64)> = pts
        .par_iter()
        .map_init(
            || Consts::new().unwrap(),
            |cc, &x| {
                let (row, res) = reference_row(cv, cf, x, cc);
                (row.iter().map(to_f64).collect(), res)
            },
        )
        .collect();
    let err = |i: usize| -> f64 {
        (0..m)
            .map(|j| (phi[(i, j)] - refs[i].0[j]).abs())
            .fold(0.0, f64::max)
    };
    let worst_ref_residual = refs.iter().map(|r| r.1).fold(0.0, f64::max) / diag;
    let winds: Vec<f64> = smp.iter().map(|s| winding(cv, cf, s.x)).collect();

    let mut table = Vec::new();
    let mut worst_near = 0.0f64;
    for case in [Case::Face, Case::Edge, Case::Vertex, Case::Plane] {
        for side_inside in [true, false] {
            let mut cells = Vec::new();
            let mut any = false;
            for &dd in &DISTANCES {
                let mut e = -1.0f64;
                for (i, s) in smp.iter().enumerate() {
                    let inside_pt = winds[i] > 0.5;
                    if s.case == case && s.dist.abs() == dd && inside_pt == side_inside {
                        e = e.max(err(i));
                    }
                }
                if e >= 0.0 {
                    any = true;
                    worst_near = worst_near.max(e);
                    cells.push(format!("{e:9.1e}"));
                } else {
                    cells.push(format!("{:>9}", "-"));
                }
            }
            if any {
                let side = if side_inside { "inside" } else { "outside" };
                table.push(format!(
                    "{name:<22} {:<7} {side:<8}{}",
                    format!("{case:?}").to_lowercase(),
                    cells.join("")
                ));
            }
        }
    }
    let worst_inside = (i0..o0).map(err).fold(0.0, f64::max);
    let worst_outside = (o0..f0).map(err).fold(0.0, f64::max);
    let rel = |i: usize| err(i) / refs[i].0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let far10 = (f0..f0 + 4).map(rel).fold(0.0, f64::max);
    let far1000 = (f0 + 4..pts.len()).map(rel).fold(0.0, f64::max);
    table.push(format!(
        "{name:<22} well inside {worst_inside:7.1e}, well outside {worst_outside:7.1e} ({} pts each); \
         far, |ΔΦ|/max|Φ|: 10 diag {far10:7.1e}, 1e3 diag {far1000:7.1e}  [reference LP residual {worst_ref_residual:.0e}]",
        ins.len()
    ));
    Outcome {
        table,
        worst_near,
        worst_inside,
        worst_outside,
        worst_far_rel: far10.max(far1000),
        worst_ref_residual,
    }
}

#[test]
#[cfg_attr(not(shared_data), ignore = "needs ../shared/data (see README)")]
fn mean_value_coordinates_match_256_bit_reference() {
    let (lv, lf) = l_prism();
    let (sv, sf) = star();
    let (rv, rf) = mesh_arrays("cages/crane_f0_loose_raw_49.obj");
    let (hv, hf) = mesh_arrays("cages/cgal_hand_nestedcage_200.obj");
    let runs = [
        ("L prism", lv, lf, 4, 20),
        ("star", sv, sf, 4, 20),
        ("crane_f0_loose_raw_49", rv, rf, 3, 10),
        ("cgal_hand_nested_200", hv, hf, 2, 6),
    ];
    let mut lines = vec![format!(
        "{:<22} {:<7} {:<8}{}",
        "cage",
        "case",
        "side",
        DISTANCES
            .iter()
            .map(|d| format!("{d:>9.0e}"))
            .collect::<String>()
    )];
    let mut failures = Vec::new();
    for (name, cv, cf, per_case, inside) in runs.iter() {
        let o = compare(name, cv, cf, *per_case, *inside);
        lines.extend(o.table);
        assert!(
            o.worst_ref_residual < 1e-40,
            "{name}: reference is not linearly precise ({:e}): reference bug",
            o.worst_ref_residual
        );
        if o.worst_near > BAR_NEAR {
            failures.push(format!(
                "{name}: near-surface error {:e} > {BAR_NEAR:e}",
                o.worst_near
            ));
        }
        if o.worst_inside > BAR_INSIDE {
            failures.push(format!(
                "{name}: well-inside error {:e} > {BAR_INSIDE:e}",
                o.worst_inside
            ));
        }
        if o.worst_outside > BAR_INSIDE {
            failures.push(format!(
                "{name}: well-outside error {:e} > {BAR_INSIDE:e}",
                o.worst_outside
            ));
        }
        if o.worst_far_rel > 1e-12 {
            failures.push(format!(
                "{name}: far-field relative error {:e} > 1e-12",
                o.worst_far_rel
            ));
        }
    }
    println!("max |Φ − Φ_ref| (256-bit Ju et al.), distance in cage diagonals:");
    for l in &lines {
        println!("{l}");
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn reference_conversion_and_formula_sanity() {
    for v in [1.0, -3.5, 1e-300, 0.1, -7.25e12, 2f64.powi(-60) * 3.0] {
        assert_eq!(to_f64(&bf(v)), v, "{v}");
    }
    // Reference against the f64 code at a generic interior point of a tetrahedron.
    let cv = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    let cf = vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
    let x = [0.2, 0.25, 0.3];
    let mut cc = Consts::new().unwrap();
    let (r, res) = reference_row(&cv, &cf, x, &mut cc);
    assert!(res < 1e-60, "{res}");
    // For a tetrahedron MVC equal the barycentric coordinates.
    let bary = [1.0 - 0.75, 0.2, 0.25, 0.3];
    for j in 0..4 {
        assert!((to_f64(&r[j]) - bary[j]).abs() < 1e-15);
    }
}
