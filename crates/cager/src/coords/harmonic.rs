//! Harmonic coordinates (Joshi, Meyer, DeRose, Green, Sanocki, "Harmonic Coordinates for
//! Character Articulation", SIGGRAPH 2007): Φ_j is the solution of Laplace's equation inside the
//! cage whose boundary values are the piecewise-linear hat function of cage vertex j.
//!
//! Discretisation: a regular grid of cubic cells over the cage's bounding box (`resolution`
//! cells along its longest side, one cell of margin). A node is inside when the winding number
//! of the cage around it, counted exactly along its z column, is not zero. Nodes outside the
//! cage next to an inside node (26-neighbourhood) hold Dirichlet values: the hat functions at
//! their closest cage point. The 7-point Laplacian on the inside nodes is symmetric positive
//! definite (an M-matrix), factorised once by faer's sparse Cholesky; the m right-hand sides are
//! solved in blocks of fixed width and sampled trilinearly at the query points right away, so
//! memory holds the factor, one block of solutions per thread and Φ, never all m grid
//! solutions.
//!
//! Properties: Σ_j Φ_ij = 1 and Φ ≥ 0 exactly as in the continuous case (the discrete maximum
//! principle of the 7-point stencil, trilinear weights are convex); linear functions are
//! reproduced to O(h) (the Dirichlet value of a node outside the cage is taken at its closest
//! cage point, at most one cell away). Points on the cage surface get the hat functions exactly
//! (so Φ interpolates the cage vertices); points beyond the grid get the hat functions of their
//! closest cage point (harmonic coordinates are defined inside the cage only).

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::Llt;
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, Mat, Side};
use rayon::prelude::*;

use super::{check_cage, check_points, CageCoordinates};
use crate::cage::closest_on_triangle;
use crate::mesh::{dot, sub, Point};
use crate::{Error, Result};

/// The default number of grid cells along the longest side of the cage's bounding box, chosen by
/// the convergence study in BENCHMARKS.md: the fit error of crane changes by less than a percent
/// beyond it, while time and memory grow as resolution³ and faster.
pub const DEFAULT_RESOLUTION: usize = 64;

/// Smallest and largest accepted resolution: below 4 cells a cage has almost no inside nodes;
/// above 256 the sparse factor of the grid Laplacian needs tens of GB.
pub const MIN_RESOLUTION: usize = 4;
pub const MAX_RESOLUTION: usize = 256;

/// Right-hand sides solved together: fixed (not the thread count) so that Φ is the same bit for
/// bit whatever the number of threads.
const BLOCK: usize = 32;

/// A query point within `SURFACE_TOL` × (the grid's longest side) of the cage takes the hat
/// functions of its closest cage point exactly.
const SURFACE_TOL: f64 = 1e-12;

/// Harmonic coordinates on a grid of `resolution` cells along the cage's longest side.
///
/// Non-negative, interior-local (a cage vertex does not influence points across a concavity),
/// partition of unity; linear precision to the grid's accuracy only. Defined inside the cage:
/// points outside the grid take the hat functions of their closest cage point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Harmonic {
    /// Grid cells along the longest side of the cage's bounding box.
    pub resolution: usize,
}

impl Default for Harmonic {
    fn default() -> Self {
        Harmonic {
            resolution: DEFAULT_RESOLUTION,
        }
    }
}

impl CageCoordinates for Harmonic {
    fn name(&self) -> &'static str {
        "harmonic"
    }

    fn compute(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<Mat<f64>> {
        harmonic_coordinates(cage_vertices, cage_faces, points, self.resolution)
    }
}

/// Harmonic coordinates of many points.
///
/// Inputs:
/// * `cage_vertices`  #CV by 3 cage vertex positions
/// * `cage_faces`     #CF by 3 zero-based vertex indices of a closed cage (either orientation)
/// * `points`         #P by 3 query positions (inside the cage for true harmonic coordinates)
/// * `resolution`     grid cells along the longest side of the cage's bounding box
///
/// Output: Φ, #P by #CV (Σ_j Φ_ij = 1, Φ ≥ 0).
///
/// Errors for an empty or invalid cage, a non-finite point, a resolution outside
/// [`MIN_RESOLUTION`]..=[`MAX_RESOLUTION`], a cage with no grid node inside (flat, or thinner
/// than a cell everywhere), or a cage vertex that no grid node sees (a vertex whose faces are all
/// thinner than a cell: raise the resolution).
pub fn harmonic_coordinates(
    cage_vertices: &[Point],
    cage_faces: &[[usize; 3]],
    points: &[Point],
    resolution: usize,
) -> Result<Mat<f64>> {
    const WHAT: &str = "harmonic coordinates";
    check_cage(WHAT, cage_vertices, cage_faces)?;
    check_points(WHAT, points)?;
    if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&resolution) {
        return Err(Error::Invalid(format!(
            "{WHAT}: resolution {resolution} is outside {MIN_RESOLUTION}..={MAX_RESOLUTION} cells"
        )));
    }
    HarmonicGrid::new(cage_vertices, cage_faces, resolution)?.coordinates(points)
}

/// The grid of one cage, its inside nodes (the unknowns) and the Dirichlet nodes around them.
struct Domain<'a> {
    cv: &'a [Point],
    cf: &'a [[usize; 3]],
    grid: Grid,
    /// Per node: its unknown index if inside, else `NONE`.
    unknown: Vec<u32>,
    /// Node index of each unknown.
    nodes: Vec<usize>,
    /// Per node: its Dirichlet slot if it is an outside node whose value is needed, else `NONE`.
    slot: Vec<u32>,
    /// Hat function values of each Dirichlet slot (at the node's closest cage point).
    hats: Vec<Hat>,
}

/// The domain, its boundary links and the factorised Laplacian.
struct HarmonicGrid<'a> {
    dom: Domain<'a>,
    /// (unknown, Dirichlet slot) for every grid edge from an inside to an outside node.
    links: Vec<(u32, u32)>,
    llt: Llt<usize, f64>,
}

const NONE: u32 = u32::MAX;

/// The hat functions at a point of the cage: three vertices and their weights (sum 1).
#[derive(Clone, Copy, Debug)]
struct Hat {
    vertices: [usize; 3],
    weights: [f64; 3],
}

impl Hat {
    /// (column within the block, weight) of the vertices in `j0..j1`.
    fn in_block(&self, j0: usize, j1: usize) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.vertices
            .iter()
            .zip(self.weights)
            .filter(move |(v, _)| (j0..j1).contains(*v))
            .map(move |(v, w)| (v - j0, w))
    }
}

/// How Φ is read at one query point.
enum Sample {
    /// Trilinear: eight (node value, weight) pairs.
    Grid([(Value, f64); 8]),
    /// The hat functions of the closest cage point (on the surface, or beyond the grid).
    Exact(Hat),
}

#[derive(Clone, Copy)]
enum Value {
    Unknown(u32),
    Dirichlet(u32),
}

/// A regular grid of cubic cells: node (i, j, k) at `origin + h (i, j, k)`, stored at
/// `(i ny + j) nz + k` so that z columns are contiguous.
#[derive(Clone, Copy, Debug)]
struct Grid {
    origin: Point,
    h: f64,
    /// Nodes per axis.
    n: [usize; 3],
}

impl Grid {
    fn index(&self, i: usize, j: usize, k: usize) -> usize {
        (i * self.n[1] + j) * self.n[2] + k
    }
    fn ijk(&self, idx: usize) -> [usize; 3] {
        let k = idx % self.n[2];
        let ij = idx / self.n[2];
        [ij / self.n[1], ij % self.n[1], k]
    }
    fn position(&self, [i, j, k]: [usize; 3]) -> Point {
        [
            self.origin[0] + self.h * i as f64,
            self.origin[1] + self.h * j as f64,
            self.origin[2] + self.h * k as f64,
        ]
    }
    fn len(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }
    /// Calls `f` with the index of every node of the 3×3×3 block around `idx` but `idx`.
    fn for_neighbours26(&self, idx: usize, mut f: impl FnMut(usize)) {
        let [i, j, k] = self.ijk(idx);
        let n = self.n;
        for a in i.saturating_sub(1)..=(i + 1).min(n[0] - 1) {
            for b in j.saturating_sub(1)..=(j + 1).min(n[1] - 1) {
                for c in k.saturating_sub(1)..=(k + 1).min(n[2] - 1) {
                    let nb = self.index(a, b, c);
                    if nb != idx {
                        f(nb);
                    }
                }
            }
        }
    }
    /// The six axis neighbours of node `idx` that exist.
    fn neighbours6(&self, idx: usize) -> impl Iterator<Item = usize> + '_ {
        let ijk = self.ijk(idx);
        (0..6).filter_map(move |d| {
            let (axis, up) = (d / 2, d % 2 == 1);
            let mut q = ijk;
            if up {
                if q[axis] + 1 >= self.n[axis] {
                    return None;
                }
                q[axis] += 1;
            } else {
                q[axis] = q[axis].checked_sub(1)?;
            }
            Some(self.index(q[0], q[1], q[2]))
        })
    }
    /// The eight corner nodes of cell `cell` (bit a of the corner number: +1 along axis a).
    fn corners(&self, cell: [usize; 3]) -> [usize; 8] {
        std::array::from_fn(|c| {
            self.index(
                cell[0] + (c & 1),
                cell[1] + ((c >> 1) & 1),
                cell[2] + ((c >> 2) & 1),
            )
        })
    }
    /// The cell holding `p` and the local coordinates in it, or `None` beyond the grid.
    fn locate(&self, p: Point) -> Option<([usize; 3], [f64; 3])> {
        let mut cell = [0usize; 3];
        let mut frac = [0.0; 3];
        for a in 0..3 {
            let t = (p[a] - self.origin[a]) / self.h;
            if !(0.0..=(self.n[a] - 1) as f64).contains(&t) {
                return None;
            }
            let c = (t.floor() as usize).min(self.n[a] - 2);
            cell[a] = c;
            frac[a] = t - c as f64;
        }
        Some((cell, frac))
    }
}

impl<'a> Domain<'a> {
    fn new(cv: &'a [Point], cf: &'a [[usize; 3]], resolution: usize) -> Result<Self> {
        let grid = make_grid(cv, resolution)?;
        let inside = inside_nodes(&grid, cv, cf);
        let mut unknown = vec![NONE; grid.len()];
        let mut nodes = Vec::new();
        for (idx, _) in inside.iter().enumerate().filter(|(_, &b)| b) {
            unknown[idx] = nodes.len() as u32;
            nodes.push(idx);
        }
        if nodes.is_empty() {
            return Err(Error::Invalid(format!(
                "harmonic coordinates: no node of the {}x{}x{} grid lies inside the cage (flat or \
                 thinner than a cell of {:.3e}): raise the resolution",
                grid.n[0], grid.n[1], grid.n[2], grid.h
            )));
        }
        let mut dom = Domain {
            cv,
            cf,
            grid,
            unknown,
            nodes,
            slot: vec![NONE; grid.len()],
            hats: Vec::new(),
        };
        // Dirichlet nodes: outside nodes in the 26-neighbourhood of an inside node, i.e. every
        // outside corner of a cell that has an inside corner.
        let mut dirichlet = Vec::new();
        for &idx in &dom.nodes {
            grid.for_neighbours26(idx, |nb| {
                if dom.unknown[nb] == NONE {
                    dirichlet.push(nb);
                }
            });
        }
        dom.add_dirichlet(dirichlet);
        Ok(dom)
    }

    /// Gives the outside nodes `new` (any order, repeats allowed) Dirichlet slots and hat values.
    fn add_dirichlet(&mut self, mut new: Vec<usize>) {
        new.sort_unstable();
        new.dedup();
        new.retain(|&idx| self.slot[idx] == NONE && self.unknown[idx] == NONE);
        let (cv, cf, grid) = (self.cv, self.cf, self.grid);
        let hats: Vec<Hat> = new
            .par_iter()
            .with_min_len(64)
            .map(|&idx| closest_hat(cv, cf, grid.position(grid.ijk(idx))).1)
            .collect();
        for (&idx, hat) in new.iter().zip(hats) {
            self.slot[idx] = self.hats.len() as u32;
            self.hats.push(hat);
        }
    }

    fn value(&self, node: usize) -> Value {
        if self.unknown[node] != NONE {
            Value::Unknown(self.unknown[node])
        } else {
            Value::Dirichlet(self.slot[node])
        }
    }

    /// (unknown, Dirichlet slot) for every grid edge from an inside node to an outside one.
    fn boundary_links(&self) -> Vec<(u32, u32)> {
        let mut links = Vec::new();
        for (u, &idx) in self.nodes.iter().enumerate() {
            for nb in self.grid.neighbours6(idx) {
                if self.unknown[nb] == NONE {
                    links.push((u as u32, self.slot[nb]));
                }
            }
        }
        links
    }

    /// Lower triangle of the 7-point Laplacian on the inside nodes (6 on the diagonal, −1 per
    /// inside neighbour).
    fn laplacian(&self) -> Vec<Triplet<usize, usize, f64>> {
        let mut t = Vec::with_capacity(4 * self.nodes.len());
        for (u, &idx) in self.nodes.iter().enumerate() {
            t.push(Triplet::new(u, u, 6.0));
            for nb in self.grid.neighbours6(idx) {
                let v = self.unknown[nb];
                if v != NONE && (v as usize) < u {
                    t.push(Triplet::new(u, v as usize, -1.0));
                }
            }
        }
        t
    }

    /// How each query point reads Φ; gives the outside corners its cells need Dirichlet values.
    fn samples(&mut self, points: &[Point]) -> Vec<Sample> {
        let g = self.grid;
        let tol = SURFACE_TOL * g.h * (g.n.iter().copied().max().unwrap_or(1) as f64);
        let cells: Vec<Option<([usize; 3], [f64; 3])>> =
            points.iter().map(|&p| g.locate(p)).collect();
        // Points beyond the grid, or on the surface, take the exact hat functions.
        // Inside nodes next to an outside node: the surface may pass through their cells even
        // when all eight corners are inside (nodes exactly on a face count as inside).
        let mut near = vec![false; self.nodes.len()];
        for &idx in &self.nodes {
            if g.neighbours6(idx).any(|nb| self.unknown[nb] == NONE) {
                near[self.unknown[idx] as usize] = true;
            }
        }
        let (cv, cf, unknown) = (self.cv, self.cf, &self.unknown);
        let exact: Vec<Option<Hat>> = points
            .par_iter()
            .zip(&cells)
            .with_min_len(64)
            .map(|(&p, cell)| {
                if let Some((c, _)) = cell {
                    let interior = |n: &usize| unknown[*n] != NONE && !near[unknown[*n] as usize];
                    if g.corners(*c).iter().all(interior) {
                        return None;
                    }
                }
                let (d, hat) = closest_hat(cv, cf, p);
                (cell.is_none() || d <= tol).then_some(hat)
            })
            .collect();
        let mut extra = Vec::new();
        for (cell, ex) in cells.iter().zip(&exact) {
            if let (Some((c, _)), None) = (cell, ex) {
                extra.extend(g.corners(*c).into_iter().filter(|&n| unknown[n] == NONE));
            }
        }
        self.add_dirichlet(extra);
        cells
            .iter()
            .zip(exact)
            .zip(points)
            .map(|((cell, ex), &p)| match (cell, ex) {
                (Some((c, f)), None) => {
                    let nodes = g.corners(*c);
                    Sample::Grid(std::array::from_fn(|k| {
                        let w = (0..3)
                            .map(|a| if (k >> a) & 1 == 1 { f[a] } else { 1.0 - f[a] })
                            .product::<f64>();
                        (self.value(nodes[k]), w)
                    }))
                }
                (_, Some(hat)) => Sample::Exact(hat),
                (None, None) => Sample::Exact(closest_hat(cv, cf, p).1),
            })
            .collect()
    }
}

impl<'a> HarmonicGrid<'a> {
    fn new(cv: &'a [Point], cf: &'a [[usize; 3]], resolution: usize) -> Result<Self> {
        let dom = Domain::new(cv, cf, resolution)?;
        let links = dom.boundary_links();
        check_every_vertex_seen(&dom, &links)?;
        let llt = factorize(dom.nodes.len(), &dom.laplacian())?;
        Ok(HarmonicGrid { dom, links, llt })
    }

    fn coordinates(mut self, points: &[Point]) -> Result<Mat<f64>> {
        let m = self.dom.cv.len();
        let samples = self.dom.samples(points);
        let this = &self;
        let blocks: Vec<usize> = (0..m).step_by(BLOCK).collect();
        let parts: Vec<Mat<f64>> = blocks
            .par_iter()
            .map(|&j0| this.solve_block(j0, (j0 + BLOCK).min(m), &samples))
            .collect();
        let mut phi = Mat::<f64>::zeros(points.len(), m);
        for (&j0, part) in blocks.iter().zip(&parts) {
            phi.as_mut()
                .submatrix_mut(0, j0, points.len(), part.ncols())
                .copy_from(part);
        }
        Ok(phi)
    }

    /// Φ[:, j0..j1] at the samples: solves the Laplacian for the hat functions of cage vertices
    /// j0..j1 and reads the solution at each sample.
    fn solve_block(&self, j0: usize, j1: usize, samples: &[Sample]) -> Mat<f64> {
        let w = j1 - j0;
        let hats = &self.dom.hats;
        let mut x = Mat::<f64>::zeros(self.dom.nodes.len(), w);
        for &(u, s) in &self.links {
            for (c, wt) in hats[s as usize].in_block(j0, j1) {
                x[(u as usize, c)] += wt;
            }
        }
        self.llt.solve_in_place_with_conj(Conj::No, x.as_mut());
        let mut out = Mat::<f64>::zeros(samples.len(), w);
        for (i, s) in samples.iter().enumerate() {
            match s {
                Sample::Exact(hat) => {
                    for (c, wt) in hat.in_block(j0, j1) {
                        out[(i, c)] += wt;
                    }
                }
                Sample::Grid(corners) => {
                    for &(v, wt) in corners.iter().filter(|(_, wt)| *wt != 0.0) {
                        match v {
                            Value::Unknown(u) => {
                                for c in 0..w {
                                    out[(i, c)] += wt * x[(u as usize, c)];
                                }
                            }
                            Value::Dirichlet(s) => {
                                for (c, hw) in hats[s as usize].in_block(j0, j1) {
                                    out[(i, c)] += wt * hw;
                                }
                            }
                        }
                    }
                }
            }
        }
        out
    }
}

/// Errors if some cage vertex has no weight in any Dirichlet value next to an inside node: its
/// coordinate would be zero everywhere inside and the fit could not move it.
fn check_every_vertex_seen(dom: &Domain, links: &[(u32, u32)]) -> Result<()> {
    let m = dom.cv.len();
    let mut seen = vec![false; m];
    for &(_, s) in links {
        let hat = dom.hats[s as usize];
        for (&v, w) in hat.vertices.iter().zip(hat.weights) {
            seen[v] |= w > 0.0;
        }
    }
    // Vertices that no face uses have no hat function (MVC gives them 0 as well).
    let mut used = vec![false; m];
    for &v in dom.cf.iter().flatten() {
        used[v] = true;
    }
    if let Some(v) = (0..m).find(|&v| used[v] && !seen[v]) {
        return Err(Error::Numerical(format!(
            "harmonic coordinates: cage vertex {v} at {:?} reaches no inside grid node (its \
             faces are thinner than a cell of {:.3e}): raise the resolution",
            dom.cv[v], dom.grid.h
        )));
    }
    Ok(())
}

/// Sparse Cholesky of the n × n symmetric matrix whose lower triangle is `triplets`.
fn factorize(n: usize, triplets: &[Triplet<usize, usize, f64>]) -> Result<Llt<usize, f64>> {
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, triplets)
        .map_err(|e| Error::Numerical(format!("harmonic coordinates: grid Laplacian: {e:?}")))?;
    a.sp_cholesky(Side::Lower).map_err(|e| {
        Error::Numerical(format!(
            "harmonic coordinates: sparse Cholesky of the {n}-node grid Laplacian failed: {e:?}"
        ))
    })
}

/// The grid over the cage's bounding box: `resolution` cells along its longest side, cubic cells,
/// at least one cell of margin on every side, centred on the box.
fn make_grid(cv: &[Point], resolution: usize) -> Result<Grid> {
    let (lo, hi) = crate::mesh::bounding_box(cv)
        .ok_or_else(|| Error::Invalid("harmonic coordinates: the cage has no vertices".into()))?;
    let ext = sub(hi, lo);
    let longest = ext.iter().copied().fold(0.0, f64::max);
    if !(longest > 0.0 && longest.is_finite()) {
        return Err(Error::Invalid(format!(
            "harmonic coordinates: the cage's bounding box {lo:?}..{hi:?} has no extent"
        )));
    }
    let h = longest / resolution as f64;
    let mut n = [0usize; 3];
    let mut origin = [0.0; 3];
    for a in 0..3 {
        let cells = (ext[a] / h).ceil() as usize + 2;
        n[a] = cells + 1;
        origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * cells as f64 * h;
    }
    Ok(Grid { origin, h, n })
}

/// The hat functions at the cage point closest to `p`, and its distance (the first closest face
/// in face order on ties, so the result is deterministic).
fn closest_hat(cv: &[Point], cf: &[[usize; 3]], p: Point) -> (f64, Hat) {
    let mut best = f64::INFINITY;
    let mut hat = Hat {
        vertices: cf[0],
        weights: [1.0, 0.0, 0.0],
    };
    for t in cf {
        let (a, b, c) = (cv[t[0]], cv[t[1]], cv[t[2]]);
        // Cheap rejection: distance to the face's bounding box.
        let mut lb = 0.0;
        for ax in 0..3 {
            let lo = a[ax].min(b[ax]).min(c[ax]);
            let hi = a[ax].max(b[ax]).max(c[ax]);
            let d = (lo - p[ax]).max(p[ax] - hi).max(0.0);
            lb += d * d;
        }
        if lb >= best {
            continue;
        }
        let (q, w) = closest_on_triangle(p, a, b, c);
        let d = sub(p, q);
        let d2 = dot(d, d);
        if d2 < best {
            best = d2;
            hat = Hat {
                vertices: *t,
                weights: w,
            };
        }
    }
    (best.sqrt(), hat)
}

/// Inside flags of every grid node: the winding number of the cage around the node is not zero.
///
/// Each z column is a ray; the faces it crosses are found with 2D orientation tests in the xy
/// plane, each computed on the edge's canonical direction (lower vertex index first) and broken
/// by symbolic perturbation of the column's position on ties, so that the two faces of an edge
/// always agree and a ray through an edge or a vertex is counted exactly once.
fn inside_nodes(g: &Grid, cv: &[Point], cf: &[[usize; 3]]) -> Vec<bool> {
    let mut inside = vec![false; g.len()];
    let nz = g.n[2];
    inside
        .par_chunks_mut(nz)
        .enumerate()
        .with_min_len(8)
        .for_each(|(col, out)| {
            let (i, j) = (col / g.n[1], col % g.n[1]);
            let p = [g.origin[0] + g.h * i as f64, g.origin[1] + g.h * j as f64];
            // (z of the crossing, +1 or −1 by the face's orientation in xy)
            let mut crossings: Vec<(f64, i32)> = Vec::new();
            for t in cf {
                let (a, b, c) = (cv[t[0]], cv[t[1]], cv[t[2]]);
                if p[0] < a[0].min(b[0]).min(c[0])
                    || p[0] > a[0].max(b[0]).max(c[0])
                    || p[1] < a[1].min(b[1]).min(c[1])
                    || p[1] > a[1].max(b[1]).max(c[1])
                {
                    continue;
                }
                let s0 = left_of(cv, t[1], t[2], p);
                let s1 = left_of(cv, t[2], t[0], p);
                let s2 = left_of(cv, t[0], t[1], p);
                if s0.0 != s1.0 || s1.0 != s2.0 {
                    continue;
                }
                // Barycentric weights from the (unperturbed) orientations.
                let (w0, w1, w2) = (s0.1.abs(), s1.1.abs(), s2.1.abs());
                let sum = w0 + w1 + w2;
                let z = if sum > 0.0 {
                    (w0 * a[2] + w1 * b[2] + w2 * c[2]) / sum
                } else {
                    (a[2] + b[2] + c[2]) / 3.0
                };
                crossings.push((z, if s0.0 { 1 } else { -1 }));
            }
            crossings.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
            // Sweep from the top: winding(z) = Σ of the signs of the crossings above z.
            let mut w = 0i32;
            let mut next = crossings.len();
            for k in (0..nz).rev() {
                let z = g.origin[2] + g.h * k as f64;
                while next > 0 && crossings[next - 1].0 > z {
                    next -= 1;
                    w += crossings[next].1;
                }
                out[k] = w != 0;
            }
        });
    inside
}

/// Whether `p` lies left of the directed xy edge `ia → ib` (after a symbolic perturbation of `p`
/// by (ε, ε²), so never exactly on it), and the orientation determinant. The determinant is
/// computed on the canonical direction (lower index first) and negated for the other, so the two
/// faces of an edge get exactly opposite answers.
fn left_of(cv: &[Point], ia: usize, ib: usize, p: [f64; 2]) -> (bool, f64) {
    let (lo, hi, flip) = if ia < ib {
        (ia, ib, false)
    } else {
        (ib, ia, true)
    };
    let (a, b) = (cv[lo], cv[hi]);
    let d = (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let left = if d != 0.0 {
        d > 0.0
    } else if b[1] != a[1] {
        // d(p + (ε, ε²)) = d − (b_y − a_y) ε + (b_x − a_x) ε²
        a[1] > b[1]
    } else {
        b[0] > a[0]
    };
    if flip {
        (!left, -d)
    } else {
        (left, d)
    }
}
