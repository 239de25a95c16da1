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
        assert_eq!(
            points.len(),
            self.base,
            "Midpoint::apply: {} points, the map was built for {}",
            points.len(),
            self.base
        );
        let mut out = Vec::with_capacity(self.len());
        out.extend_from_slice(points);
        for &[a, b] in &self.parents {
            let (p, q) = (out[a], out[b]);
            out.push(std::array::from_fn(|c| 0.5 * (p[c] + q[c])));
        }
        out
    }
}
