//! Midpoint (1 → 4) subdivision as a fixed map from a mesh's vertices to the subdivided ones,
//! so that the same subdivision applied to every frame of a capture keeps its correspondence:
//! the larger test captures of the scale benchmarks are made this way.

use crate::{Error, Point, Result};
use std::collections::HashMap;

/// The most vertices a subdivision may produce (each costs 24 bytes per frame): a small file
/// must not ask for unbounded memory.
pub const MAX_VERTICES: usize = 1 << 27;

/// Midpoint subdivision of a triangle mesh's connectivity, `levels` times.
///
/// Vertex `base + k` is the midpoint of vertices `parents[k]`, both of lower index, so that one
/// pass in order evaluates every level. New vertices are numbered by first appearance of their
/// edge, walking the faces in order and each face's edges (0,1), (1,2), (2,0): the result is a
/// function of the input alone.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Midpoint {
    /// Vertices of the input mesh.
    pub base: usize,
    /// #new by 2: the two vertices each new vertex is the midpoint of.
    pub parents: Vec<[usize; 2]>,
    /// #F·4^levels by 3: the subdivided faces, same orientation as the input's.
    pub faces: Vec<[usize; 3]>,
}

impl Midpoint {
    /// The subdivision map of a mesh with `vertices` vertices and `faces` (#F by 3), `levels`
    /// times 1 → 4. Errors if a face index is out of range or the result would have more than
    /// [`MAX_VERTICES`] vertices or faces.
    pub fn new(vertices: usize, faces: &[[usize; 3]], levels: usize) -> Result<Midpoint> {
        if let Some((f, t)) = faces
            .iter()
            .enumerate()
            .find(|(_, t)| t.iter().any(|&i| i >= vertices))
        {
            return Err(Error::Invalid(format!(
                "subdivision: face {f} {t:?} refers to a vertex beyond the {vertices} vertices"
            )));
        }
        // Each level at most adds 3 vertices per face and multiplies the faces by 4.
        let (mut nv, mut nf) = (vertices as u128, faces.len() as u128);
        for _ in 0..levels {
            nv += 3 * nf;
            nf *= 4;
            if nv.max(nf) > MAX_VERTICES as u128 {
                return Err(Error::Invalid(format!(
                    "subdivision: {levels} levels of a mesh of {vertices} vertices and {} faces \
                     would exceed {MAX_VERTICES} vertices or faces",
                    faces.len()
                )));
            }
        }
        let mut parents = Vec::new();
        let mut faces = faces.to_vec();
        for _ in 0..levels {
            let mut next = vertices + parents.len();
            let mut edge: HashMap<[usize; 2], usize> = HashMap::with_capacity(faces.len() * 2);
            let mut mid = |a: usize, b: usize, parents: &mut Vec<[usize; 2]>| {
                let key = [a.min(b), a.max(b)];
                *edge.entry(key).or_insert_with(|| {
                    parents.push(key);
                    next += 1;
                    next - 1
                })
            };
            let mut out = Vec::with_capacity(faces.len() * 4);
            for &[a, b, c] in &faces {
                let ab = mid(a, b, &mut parents);
                let bc = mid(b, c, &mut parents);
                let ca = mid(c, a, &mut parents);
                out.extend_from_slice(&[[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]);
            }
            faces = out;
        }
        Ok(Midpoint {
            base: vertices,
            parents,
            faces,
        })
    }

    /// Vertices after subdivision.
    pub fn len(&self) -> usize {
        self.base + self.parents.len()
    }

    /// True when the subdivided mesh has no vertices.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The subdivided positions of one frame (`points`: the input mesh's #V by 3).
    ///
    /// # Panics
    /// If `points` does not have the input mesh's vertex count (a caller's bug).
    pub fn apply(&self, points: &[Point]) -> Vec<Point> {
        check_frame("Midpoint", points.len(), self.base);
        let mut out = Vec::with_capacity(self.len());
        out.extend_from_slice(points);
        for &[a, b] in &self.parents {
            let (p, q) = (out[a], out[b]);
            out.push(std::array::from_fn(|c| 0.5 * (p[c] + q[c])));
        }
        out
    }
}

/// Each edge cut into `k` equal segments and each triangle into k² (a regular grid on it), as
/// a fixed map like [`Midpoint`]: crane's 10,002 vertices become 1,000,002 at k = 10, sizes
/// that midpoint levels (×4 each) step over.
#[derive(Clone, Debug, PartialEq)]
pub struct EdgeSplit {
    /// Vertices of the input mesh.
    pub base: usize,
    /// #new: vertex `base + i` is Σ w_c · (input vertex p_c), with `points[i] = (p, w)`.
    pub points: Vec<([usize; 3], [f64; 3])>,
    /// #F·k² by 3: the split faces, same orientation as the input's.
    pub faces: Vec<[usize; 3]>,
}

/// The largest `k` [`EdgeSplit::new`] accepts.
pub const MAX_SPLIT: usize = 256;

impl EdgeSplit {
    /// The map for a mesh with `vertices` vertices and `faces` (#F by 3), each edge cut into
    /// `k` (1..=[`MAX_SPLIT`]). New vertices are numbered by first appearance walking the faces
    /// in order: edges (0,1), (0,2), (1,2) of each face, then its interior. Errors as
    /// [`Midpoint::new`].
    pub fn new(vertices: usize, faces: &[[usize; 3]], k: usize) -> Result<EdgeSplit> {
        if !(1..=MAX_SPLIT).contains(&k) {
            return Err(Error::Invalid(format!(
                "subdivision: each edge must be cut into 1 to {MAX_SPLIT} segments, got {k}"
            )));
        }
        Midpoint::new(vertices, faces, 0)?;
        // At most 3(k − 1) edge points and (k − 1)(k − 2)/2 interior points per face.
        let per_face = (3 * (k - 1) + (k - 1) * k.saturating_sub(2) / 2) as u128;
        let nv = vertices as u128 + per_face * faces.len() as u128;
        let nf = (k * k) as u128 * faces.len() as u128;
        if nv.max(nf) > MAX_VERTICES as u128 {
            return Err(Error::Invalid(format!(
                "subdivision: cutting each edge of a mesh of {vertices} vertices and {} faces \
                 into {k} would exceed {MAX_VERTICES} vertices or faces",
                faces.len()
            )));
        }
        let kf = k as f64;
        let mut points: Vec<([usize; 3], [f64; 3])> = Vec::new();
        let mut edge: HashMap<[usize; 2], usize> = HashMap::with_capacity(faces.len() * 2);
        let mut out = Vec::with_capacity(faces.len() * k * k);
        let mut grid = vec![0usize; (k + 1) * (k + 1)];
        for &[a, b, c] in faces {
            // The k − 1 points of edge (u, v), from the lower index to the higher, numbered
            // from `first`; `s` of them (1..k) counted from u.
            let mut on_edge = |u: usize, v: usize, points: &mut Vec<_>| {
                let key = [u.min(v), u.max(v)];
                let first = *edge.entry(key).or_insert_with(|| {
                    let first = vertices + points.len();
                    for s in 1..k {
                        let t = s as f64 / kf;
                        points.push(([key[0], key[1], key[1]], [1.0 - t, t, 0.0]));
                    }
                    first
                });
                move |s: usize| {
                    if u < v {
                        first + s - 1
                    } else {
                        first + k - s - 1
                    }
                }
            };
            // Grid point (i, j) = a (1 − (i + j)/k) + b i/k + c j/k.
            let at = |i: usize, j: usize| i * (k + 1) + j;
            grid[at(0, 0)] = a;
            grid[at(k, 0)] = b;
            grid[at(0, k)] = c;
            let ab = on_edge(a, b, &mut points);
            for i in 1..k {
                grid[at(i, 0)] = ab(i);
            }
            let ac = on_edge(a, c, &mut points);
            for j in 1..k {
                grid[at(0, j)] = ac(j);
            }
            let bc = on_edge(b, c, &mut points);
            for j in 1..k {
                grid[at(k - j, j)] = bc(j);
            }
            for i in 1..k {
                for j in 1..k - i {
                    grid[at(i, j)] = vertices + points.len();
                    let (u, v) = (i as f64 / kf, j as f64 / kf);
                    points.push(([a, b, c], [1.0 - u - v, u, v]));
                }
            }
            for i in 0..k {
                for j in 0..k - i {
                    out.push([grid[at(i, j)], grid[at(i + 1, j)], grid[at(i, j + 1)]]);
                    if i + j + 1 < k {
                        out.push([
                            grid[at(i + 1, j)],
                            grid[at(i + 1, j + 1)],
                            grid[at(i, j + 1)],
                        ]);
                    }
                }
            }
        }
        Ok(EdgeSplit {
            base: vertices,
            points,
            faces: out,
        })
    }

    /// Vertices after the split.
    pub fn len(&self) -> usize {
        self.base + self.points.len()
    }

    /// True when the split mesh has no vertices.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The split positions of one frame (`points`: the input mesh's #V by 3).
    ///
    /// # Panics
    /// If `points` does not have the input mesh's vertex count (a caller's bug).
    pub fn apply(&self, points: &[Point]) -> Vec<Point> {
        check_frame("EdgeSplit", points.len(), self.base);
        let mut out = Vec::with_capacity(self.len());
        out.extend_from_slice(points);
        for &(p, w) in &self.points {
            out.push(std::array::from_fn(|c| {
                w[0] * points[p[0]][c] + w[1] * points[p[1]][c] + w[2] * points[p[2]][c]
            }));
        }
        out
    }
}

/// Panics unless a frame handed to `what`'s `apply` has the `base` vertices its map was built for.
fn check_frame(what: &str, len: usize, base: usize) {
    assert_eq!(
        len, base,
        "{what}::apply: {len} points, the map was built for {base}"
    );
}
