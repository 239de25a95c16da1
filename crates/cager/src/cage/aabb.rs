//! A bounding-box tree over a mesh's triangles, for nearest-distance queries.
//!
//! The cage checks and the tightening flow ask "how far is this point from the mesh" for points
//! that sit an offset away from it; a uniform grid must then scan every cell within the offset
//! (thousands of triangles per query at 50k vertices), where the tree prunes by box distance and
//! visits a few dozen.

use super::decimate::bbox_of;
use super::winding::closest_point_on_triangle;
use crate::geom::{dot, sub};
use crate::{Point, TriMesh};

/// Triangles per leaf: small leaves prune best, the closest-point test is cheap.
const LEAF_SIZE: usize = 4;

#[derive(Clone, Debug)]
struct Node {
    lo: Point,
    hi: Point,
    /// Leaf: range `first..first + count` of `TriangleTree::order`. Inner: `count == 0` and the
    /// children are `first` and `first + 1`.
    first: usize,
    count: usize,
}

/// Bounding-box hierarchy of triangles (median split on the longest axis of the centroids).
#[derive(Clone, Debug)]
pub(crate) struct TriangleTree {
    nodes: Vec<Node>,
    /// Triangle corners, in leaf order.
    tris: Vec<[Point; 3]>,
    /// The face index of each triangle in leaf order.
    ids: Vec<usize>,
}

impl TriangleTree {
    /// Builds the tree over the faces of `mesh` (O(F log F)); an empty mesh gives an empty tree.
    pub(crate) fn new(mesh: &TriMesh) -> TriangleTree {
        let tris: Vec<[Point; 3]> = mesh
            .faces
            .iter()
            .map(|t| t.map(|v| mesh.vertices[v]))
            .collect();
        let centroid = |t: &[Point; 3]| -> Point {
            std::array::from_fn(|d| (t[0][d] + t[1][d] + t[2][d]) / 3.0)
        };
        let mut order: Vec<usize> = (0..tris.len()).collect();
        let cents: Vec<Point> = tris.iter().map(centroid).collect();
        let mut nodes = Vec::with_capacity(2 * tris.len() / LEAF_SIZE + 1);
        if !tris.is_empty() {
            nodes.push(Node {
                lo: [0.0; 3],
                hi: [0.0; 3],
                first: 0,
                count: tris.len(),
            });
            // (node, range start, range end) still to split.
            let mut todo = vec![(0usize, 0usize, tris.len())];
            while let Some((node, a, b)) = todo.pop() {
                let (lo, hi) = bbox_of(order[a..b].iter().flat_map(|&f| tris[f]));
                nodes[node].lo = lo;
                nodes[node].hi = hi;
                if b - a <= LEAF_SIZE {
                    nodes[node].first = a;
                    nodes[node].count = b - a;
                    continue;
                }
                let (clo, chi) = bbox_of(order[a..b].iter().map(|&f| cents[f]));
                let axis = (0..3)
                    .max_by(|&i, &j| (chi[i] - clo[i]).total_cmp(&(chi[j] - clo[j])))
                    .unwrap_or(0);
                let mid = (a + b) / 2;
                order[a..b].select_nth_unstable_by(mid - a, |&i, &j| {
                    cents[i][axis].total_cmp(&cents[j][axis]).then(i.cmp(&j))
                });
                let left = nodes.len();
                for _ in 0..2 {
                    nodes.push(Node {
                        lo: [0.0; 3],
                        hi: [0.0; 3],
                        first: 0,
                        count: 0,
                    });
                }
                nodes[node].first = left;
                nodes[node].count = 0;
                todo.push((left, a, mid));
                todo.push((left + 1, mid, b));
            }
        }
        let tris = order.iter().map(|&f| tris[f]).collect();
        TriangleTree {
            nodes,
            tris,
            ids: order,
        }
    }

    /// Distance from `p` to the nearest triangle (∞ for an empty tree).
    pub(crate) fn distance(&self, p: Point) -> f64 {
        self.nearest(p).map_or(f64::INFINITY, |(_, q)| {
            let d = sub(p, q);
            dot(d, d).sqrt()
        })
    }

    /// The nearest triangle to `p` (its face index in the mesh the tree was built from) and the
    /// closest point on it; `None` for an empty tree. Ties go to the triangle met first.
    pub(crate) fn nearest(&self, p: Point) -> Option<(usize, Point)> {
        let root = self.nodes.first()?;
        let mut best2 = f64::INFINITY;
        let mut best = (0, p);
        let mut stack: Vec<(f64, usize)> = Vec::with_capacity(64);
        stack.push((box_distance2(p, root), 0));
        while let Some((d2, i)) = stack.pop() {
            if d2 >= best2 {
                continue;
            }
            let node = &self.nodes[i];
            if node.count > 0 {
                for (t, &id) in self.tris[node.first..node.first + node.count]
                    .iter()
                    .zip(&self.ids[node.first..node.first + node.count])
                {
                    let c = closest_point_on_triangle(p, t[0], t[1], t[2]);
                    let q = sub(p, c);
                    if dot(q, q) < best2 {
                        best2 = dot(q, q);
                        best = (id, c);
                    }
                }
                continue;
            }
            let (l, r) = (node.first, node.first + 1);
            let (dl, dr) = (
                box_distance2(p, &self.nodes[l]),
                box_distance2(p, &self.nodes[r]),
            );
            // The nearer child is popped first.
            if dl <= dr {
                stack.push((dr, r));
                stack.push((dl, l));
            } else {
                stack.push((dl, l));
                stack.push((dr, r));
            }
        }
        Some(best)
    }
}

impl TriangleTree {
    /// Whether some triangle lies within distance `r` of `p` (stops at the first one found).
    pub(crate) fn within(&self, p: Point, r: f64) -> bool {
        let Some(root) = self.nodes.first() else {
            return false;
        };
        let r2 = r * r;
        let mut stack: Vec<usize> = Vec::with_capacity(64);
        if box_distance2(p, root) <= r2 {
            stack.push(0);
        }
        while let Some(i) = stack.pop() {
            let node = &self.nodes[i];
            if node.count > 0 {
                for t in &self.tris[node.first..node.first + node.count] {
                    let q = sub(p, closest_point_on_triangle(p, t[0], t[1], t[2]));
                    if dot(q, q) <= r2 {
                        return true;
                    }
                }
                continue;
            }
            for c in [node.first, node.first + 1] {
                if box_distance2(p, &self.nodes[c]) <= r2 {
                    stack.push(c);
                }
            }
        }
        false
    }
}

/// Squared distance from `p` to the node's box (0 inside).
fn box_distance2(p: Point, node: &Node) -> f64 {
    (0..3)
        .map(|d| {
            let e = (node.lo[d] - p[d]).max(p[d] - node.hi[d]).max(0.0);
            e * e
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A bumpy open grid surface: many triangles, not convex, so pruning matters.
    fn surface(k: usize) -> TriMesh {
        let mut v = Vec::new();
        for i in 0..=k {
            for j in 0..=k {
                let (x, y) = (i as f64 / k as f64, j as f64 / k as f64);
                v.push([x, y, 0.1 * (7.0 * x).sin() * (5.0 * y).cos()]);
            }
        }
        let mut f = Vec::new();
        for i in 0..k {
            for j in 0..k {
                let a = i * (k + 1) + j;
                f.push([a, a + 1, a + k + 2]);
                f.push([a, a + k + 2, a + k + 1]);
            }
        }
        TriMesh::new(v, f)
    }

    #[test]
    fn matches_brute_force_distance() {
        let mesh = surface(30);
        let tree = TriangleTree::new(&mesh);
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..500 {
            let p = [
                2.0 * rnd() - 0.5,
                2.0 * rnd() - 0.5,
                rnd() - 0.5, // near the surface and far from it
            ];
            let brute = mesh
                .faces
                .iter()
                .map(|t| {
                    let [a, b, c] = t.map(|i| mesh.vertices[i]);
                    let q = sub(p, closest_point_on_triangle(p, a, b, c));
                    dot(q, q).sqrt()
                })
                .fold(f64::INFINITY, f64::min);
            // The same closest-point routine on the same triangle: bit-identical minimum.
            let d = tree.distance(p);
            assert_eq!(d, brute, "at {p:?}");
            // The nearest face is named by its index in the mesh, with the closest point on it.
            let (f, c) = tree.nearest(p).unwrap();
            let [a, b, cc] = mesh.faces[f].map(|i| mesh.vertices[i]);
            assert_eq!(c, closest_point_on_triangle(p, a, b, cc), "at {p:?}");
            assert_eq!(dot(sub(p, c), sub(p, c)).sqrt(), brute, "at {p:?}");
            assert!(tree.within(p, d * (1.0 + 1e-12) + 1e-300) && !tree.within(p, d * 0.999));
        }
    }

    #[test]
    fn empty_and_single_triangle() {
        let empty = TriangleTree::new(&TriMesh::new(vec![], vec![]));
        assert_eq!(empty.distance([0.0; 3]), f64::INFINITY);
        assert!(empty.nearest([0.0; 3]).is_none());
        let one = TriMesh::new(
            vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            vec![[0, 1, 2]],
        );
        let t = TriangleTree::new(&one);
        assert_eq!(t.distance([0.25, 0.25, 2.0]), 2.0);
        assert_eq!(t.distance([-3.0, 0.0, 4.0]), 5.0);
    }
}
