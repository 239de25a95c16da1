//! The checks a cage must pass before coordinates are computed, and its orientation.

use std::collections::HashMap;

use serde::{Deserialize, Serialize};

use crate::geom::{cross, dot, norm, sub};
use crate::mesh::bounding_box_diagonal;
use crate::{Error, Point, Result, TriMesh};

/// What [`prepare_cage`] found out about a cage that passed every check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CageReport {
    /// Number of cage vertices #C.
    pub vertices: usize,
    /// Number of cage triangles.
    pub faces: usize,
    /// True if the faces pointed inward and were flipped (the caller should warn).
    pub flipped: bool,
    /// Vertices merged into an earlier vertex at exactly the same position (an unwelded seam,
    /// which leaves the cage open); the caller should warn if nonzero.
    pub welded: usize,
    /// Smallest interior angle over all triangles, in degrees (small angles hurt Φ's conditioning).
    pub min_angle_deg: f64,
    /// Enclosed volume, positive (after flipping).
    pub volume: f64,
}

/// Relative area below which a triangle counts as degenerate (times the squared diagonal).
const DEGENERATE_AREA: f64 = 1e-12;

/// Checks that `cage` is usable as a cage and orients it outward.
///
/// Inputs:
///   cage  #C by 3 vertices and #F by 3 triangles (quads must already be triangulated)
///   name  how error messages name the cage (e.g. its file)
/// Outputs:
///   the cage, with every face flipped if it enclosed a negative volume
///   a [`CageReport`]
///
/// Vertices at exactly the same position are merged into the first of them (counted in
/// [`CageReport::welded`]; the later ones are removed from the returned cage): such seams would
/// otherwise open the cage, and two coincident cage vertices would give Φ two equal columns.
/// Error messages number vertices as in the input.
///
/// Checks, in order, each failure an [`Error::Invalid`] naming `name`, the element and what was
/// expected: at least 4 vertices; finite coordinates; indices in range; no degenerate face
/// (a repeated index, or area < 1e-12 · diag²); every vertex used by a face (an unused cage
/// vertex would influence nothing); every undirected edge in exactly two faces (non-manifold
/// edges, then boundary edges), used once in each direction (consistent orientation); the
/// faces around each vertex form a single fan; one connected component; nonzero volume.
pub fn prepare_cage(mut cage: TriMesh, name: &str) -> Result<(TriMesh, CageReport)> {
    let bad = |msg: String| Error::Invalid(format!("cage {name}: {msg}"));
    let nv = cage.vertices.len();
    if nv < 4 {
        return Err(bad(format!(
            "{nv} vertices; a closed cage needs at least 4"
        )));
    }
    cage.validate_indices(&format!("cage {name}"))?;
    // Faces move onto the first of coincident vertices; the others are dropped at the end, so
    // that every message uses the input's numbering.
    let first = coincident_first(&cage.vertices);
    let duplicate: Vec<bool> = first.iter().enumerate().map(|(i, &f)| f != i).collect();
    let welded = duplicate.iter().filter(|&&d| d).count();
    for t in &mut cage.faces {
        *t = t.map(|v| first[v]);
    }
    if nv - welded < 4 {
        return Err(bad(format!(
            "{} distinct vertex positions; a closed cage needs at least 4",
            nv - welded
        )));
    }
    let diag = bounding_box_diagonal(&cage.vertices);
    if diag <= 0.0 {
        return Err(bad("all vertices coincide".into()));
    }

    // Degenerate faces.
    let min_area = DEGENERATE_AREA * diag * diag;
    for (f, t) in cage.faces.iter().enumerate() {
        if t[0] == t[1] || t[1] == t[2] || t[2] == t[0] {
            return Err(bad(format!(
                "face {f} {t:?} repeats a vertex; expected three distinct vertices"
            )));
        }
        let area = triangle_area(
            cage.vertices[t[0]],
            cage.vertices[t[1]],
            cage.vertices[t[2]],
        );
        if area < min_area {
            return Err(bad(format!(
                "face {f} {t:?} is degenerate: area {area:.3e} < 1e-12 · diag² = {min_area:.3e}"
            )));
        }
    }

    // Unused vertices.
    let mut used = vec![false; nv];
    for t in &cage.faces {
        for &i in t {
            used[i] = true;
        }
    }
    if let Some(i) = (0..nv).find(|&i| !used[i] && !duplicate[i]) {
        return Err(bad(format!(
            "vertex {i} is used by no face (an unused cage vertex would influence nothing)"
        )));
    }

    check_edges(&cage.faces, &bad)?;
    check_vertex_fans(nv, &cage.faces, &bad)?;

    // Connected components (over vertices, every kept vertex being used by a face).
    let comps = components(&duplicate, &cage.faces);
    if comps.len() > 1 {
        let sizes: Vec<usize> = comps.iter().map(|c| c.1).collect();
        let firsts: Vec<usize> = comps.iter().map(|c| c.0).collect();
        return Err(bad(format!(
            "{} connected components (vertex counts {sizes:?}, containing vertices {firsts:?}); \
             expected one closed surface",
            comps.len()
        )));
    }

    let mut volume = signed_volume(&cage.vertices, &cage.faces);
    if volume.abs() <= 1e-12 * diag * diag * diag {
        return Err(bad(format!(
            "encloses no volume (signed volume {volume:.3e}); expected a solid"
        )));
    }
    let flipped = volume < 0.0;
    if flipped {
        for t in &mut cage.faces {
            t.swap(1, 2);
        }
        volume = -volume;
    }
    let min_angle_deg = smallest_angle_deg(&cage);
    if welded > 0 {
        let mut index = vec![usize::MAX; nv];
        let mut kept = Vec::with_capacity(nv - welded);
        for (i, p) in cage.vertices.iter().enumerate() {
            if !duplicate[i] {
                index[i] = kept.len();
                kept.push(*p);
            }
        }
        cage.vertices = kept;
        for t in &mut cage.faces {
            *t = t.map(|v| index[v]);
        }
    }
    let report = CageReport {
        vertices: cage.vertices.len(),
        faces: cage.faces.len(),
        flipped,
        welded,
        min_angle_deg,
        volume,
    };
    Ok((cage, report))
}

/// Signed volume enclosed by a closed triangle surface (divergence theorem), positive when the
/// faces are counter-clockwise seen from outside.
///
/// Inputs:
///   vertices  #V by 3
///   faces     #F by 3
pub fn signed_volume(vertices: &[Point], faces: &[[usize; 3]]) -> f64 {
    // Relative to the first vertex, which cancels most of the rounding for far-off meshes.
    let o = vertices.first().copied().unwrap_or([0.0; 3]);
    faces
        .iter()
        .map(|t| {
            let a = sub(vertices[t[0]], o);
            let b = sub(vertices[t[1]], o);
            let c = sub(vertices[t[2]], o);
            dot(a, cross(b, c))
        })
        .sum::<f64>()
        / 6.0
}

/// For each vertex, the first vertex with bitwise-equal coordinates (−0 = +0): itself if none.
fn coincident_first(vertices: &[Point]) -> Vec<usize> {
    let mut first: HashMap<[u64; 3], usize> = HashMap::with_capacity(vertices.len());
    vertices
        .iter()
        .enumerate()
        .map(|(i, p)| *first.entry(p.map(|x| (x + 0.0).to_bits())).or_insert(i))
        .collect()
}

pub(crate) fn triangle_area(a: Point, b: Point, c: Point) -> f64 {
    0.5 * norm(cross(sub(b, a), sub(c, a)))
}

/// Smallest interior angle over all triangles of `m`, in degrees (infinity when it has no faces).
pub(crate) fn smallest_angle_deg(m: &TriMesh) -> f64 {
    m.faces
        .iter()
        .map(|t| min_angle(m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]))
        .fold(f64::INFINITY, f64::min)
        .to_degrees()
}

/// Smallest interior angle of a triangle, in radians.
pub(crate) fn min_angle(a: Point, b: Point, c: Point) -> f64 {
    let angle = |p: Point, q: Point, r: Point| {
        let u = sub(q, p);
        let v = sub(r, p);
        norm(cross(u, v)).atan2(dot(u, v))
    };
    angle(a, b, c).min(angle(b, c, a)).min(angle(c, a, b))
}

/// Every undirected edge in exactly two faces, once in each direction.
fn check_edges(faces: &[[usize; 3]], bad: &dyn Fn(String) -> Error) -> Result<()> {
    // Undirected edge -> faces using it, with whether they go from the smaller index up.
    let mut uses: HashMap<(usize, usize), Vec<(usize, bool)>> =
        HashMap::with_capacity(faces.len() * 2);
    for (f, t) in faces.iter().enumerate() {
        for k in 0..3 {
            let (a, b) = (t[k], t[(k + 1) % 3]);
            uses.entry((a.min(b), a.max(b)))
                .or_default()
                .push((f, a < b));
        }
    }
    // Scan in face order so that the edge named does not depend on the hash order.
    let uses = &uses;
    let edges_in_order = || {
        faces.iter().flat_map(move |t| {
            (0..3).map(move |k| {
                let (a, b) = (t[k], t[(k + 1) % 3]);
                (a, b, &uses[&(a.min(b), a.max(b))])
            })
        })
    };
    for (a, b, u) in edges_in_order() {
        if u.len() > 2 {
            let fs: Vec<usize> = u.iter().map(|x| x.0).collect();
            return Err(bad(format!(
                "edge ({a}, {b}) is non-manifold: it lies in {} faces {fs:?}; expected exactly two",
                u.len()
            )));
        }
    }
    for (a, b, u) in edges_in_order() {
        if u.len() == 1 {
            return Err(bad(format!(
                "edge ({a}, {b}) is a boundary edge: it lies only in face {}; a cage must be \
                 closed (every edge in exactly two faces)",
                u[0].0
            )));
        }
    }
    for (a, b, u) in edges_in_order() {
        if u[0].1 == u[1].1 {
            return Err(bad(format!(
                "edge ({a}, {b}) is used in the same direction by faces {} and {}: inconsistent \
                 orientation; expected once in each direction",
                u[0].0, u[1].0
            )));
        }
    }
    Ok(())
}

/// The faces around each vertex form one fan (given manifold, consistently oriented edges).
fn check_vertex_fans(nv: usize, faces: &[[usize; 3]], bad: &dyn Fn(String) -> Error) -> Result<()> {
    // Link edges a -> b of each vertex v, from the faces (v, a, b).
    let mut link: Vec<Vec<(usize, usize)>> = vec![Vec::new(); nv];
    for t in faces {
        for k in 0..3 {
            link[t[k]].push((t[(k + 1) % 3], t[(k + 2) % 3]));
        }
    }
    for (v, l) in link.iter().enumerate() {
        // Each link vertex starts exactly one link edge (edges are manifold and consistent).
        let mut seen = vec![false; l.len()];
        let mut fans = 0;
        for s in 0..l.len() {
            if seen[s] {
                continue;
            }
            fans += 1;
            let mut e = s;
            while !seen[e] {
                seen[e] = true;
                let next = l[e].1;
                match l.iter().position(|x| x.0 == next) {
                    Some(n) => e = n,
                    None => break,
                }
            }
        }
        if fans > 1 {
            return Err(bad(format!(
                "vertex {v} is non-manifold: its {} faces form {fans} separate fans; expected one",
                l.len()
            )));
        }
    }
    Ok(())
}

/// Connected components over the vertices not `skip`ped: (smallest vertex, vertex count) each.
fn components(skip: &[bool], faces: &[[usize; 3]]) -> Vec<(usize, usize)> {
    let nv = skip.len();
    let mut parent: Vec<usize> = (0..nv).collect();
    fn find(p: &mut [usize], mut x: usize) -> usize {
        while p[x] != x {
            p[x] = p[p[x]];
            x = p[x];
        }
        x
    }
    for t in faces {
        for k in 0..2 {
            let a = find(&mut parent, t[k]);
            let b = find(&mut parent, t[k + 1]);
            if a != b {
                parent[a.max(b)] = a.min(b);
            }
        }
    }
    let mut comps: Vec<(usize, usize)> = Vec::new();
    let mut slot = vec![usize::MAX; nv];
    for v in (0..nv).filter(|&v| !skip[v]) {
        let r = find(&mut parent, v);
        if slot[r] == usize::MAX {
            slot[r] = comps.len();
            comps.push((v, 0));
        }
        comps[slot[r]].1 += 1;
    }
    comps
}
