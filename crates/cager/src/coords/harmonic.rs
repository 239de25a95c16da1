//! Harmonic coordinates (Joshi, Meyer, DeRose, Green, Sanocki, "Harmonic Coordinates for
//! Character Articulation", SIGGRAPH 2007): Φ_j is the solution of Laplace's equation inside the
//! cage whose boundary values are the piecewise-linear hat function of cage vertex j.
//!
//! Discretisation: a regular grid of cubic cells over the cage's bounding box (`resolution`
//! cells along its longest side, one cell of margin). A node is inside when the winding number
//! of the cage around it, counted exactly along its z column, is not zero. The 7-point
//! Laplacian on the inside nodes meets the cage where each grid edge from an inside node to an
//! outside one crosses it, at θ h from the inside node, with the hat functions of that crossing
//! point as boundary value: the symmetric ghost-node treatment of Gibou, Fedkiw, Cheng, Kang
//! ("A second-order-accurate symmetric discretization of the Poisson equation on irregular
//! domains", JCP 2002) only adds 1/θ − 1 to the diagonal, so the matrix stays symmetric positive
//! definite (an M-matrix). It is factorised once by faer's sparse Cholesky; the m right-hand
//! sides are solved in blocks of fixed width and sampled trilinearly at the query points right
//! away, so memory holds the factor, one block of solutions per thread and Φ, never all m grid
//! solutions. Outside corners of the cells that hold query points take the hat functions of
//! their closest cage point.
//!
//! Properties: Σ_j Φ_ij = 1 and Φ ≥ 0 exactly as in the continuous case (the discrete maximum
//! principle of an M-matrix with non-negative right-hand sides, trilinear weights are convex);
//! linear functions are reproduced exactly at the inside nodes and to O(h) in the cells that
//! straddle the cage (their outside corners). Points on the cage surface get the hat functions
//! exactly (so Φ interpolates the cage vertices); points beyond the grid get the hat functions
//! of their closest cage point (harmonic coordinates are defined inside the cage only).

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::llt::factor::LltRegularization;
use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, LltRef, SymbolicCholesky};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Conj, Mat, Side};
use rayon::prelude::*;

use super::{check_cage, check_finite, check_points, CageCoordinates};
use crate::cage::closest_on_triangle;
use crate::geom::{dot, sub};
use crate::mesh::Point;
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
    let phi = HarmonicGrid::new(cage_vertices, cage_faces, resolution)?.coordinates(points)?;
    check_finite(WHAT, phi.as_ref())?;
    Ok(phi)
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
    /// Every grid edge from an inside to an outside node.
    links: Vec<Link>,
    factor: Factor,
}

/// The sparse Cholesky factor L of the grid Laplacian: its structure and its values.
struct Factor {
    symbolic: SymbolicCholesky<usize>,
    values: Vec<f64>,
}

/// The largest Cholesky factor accepted, in bytes: finer grids are refused before the numeric
/// factorisation allocates (the factor's fill grows faster than resolution³).
pub const MAX_FACTOR_BYTES: usize = 4 << 30;

const NONE: u32 = u32::MAX;

/// Smallest fraction of a cell between an inside node and the cage crossing of its edge: a node
/// nearer to the cage becomes a boundary node with the crossing's hat values (an error below
/// MIN_THETA h), so the diagonal of the Laplacian stays below 6 + 6 / MIN_THETA.
const MIN_THETA: f64 = 1e-3;

/// A grid edge from inside node `u` to an outside node that crosses the cage at `theta` h from
/// `u`, where the hat functions are `hat`.
#[derive(Clone, Copy, Debug)]
struct Link {
    u: u32,
    theta: f64,
    hat: Hat,
}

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
        let mut dom = Domain {
            cv,
            cf,
            grid,
            unknown,
            nodes,
            slot: vec![NONE; grid.len()],
            hats: Vec::new(),
        };
        dom.check_not_empty()?;
        dom.add_neighbour_dirichlet();
        Ok(dom)
    }

    fn check_not_empty(&self) -> Result<()> {
        if self.nodes.is_empty() {
            let g = self.grid;
            return Err(Error::Invalid(format!(
                "harmonic coordinates: no node of the {}x{}x{} grid lies inside the cage (flat or \
                 thinner than a cell of {:.3e}): raise the resolution",
                g.n[0], g.n[1], g.n[2], g.h
            )));
        }
        Ok(())
    }

    /// Dirichlet nodes: outside nodes in the 26-neighbourhood of an inside node, i.e. every
    /// outside corner of a cell that has an inside corner.
    fn add_neighbour_dirichlet(&mut self) {
        let mut dirichlet = Vec::new();
        for &idx in &self.nodes {
            self.grid.for_neighbours26(idx, |nb| {
                if self.unknown[nb] == NONE {
                    dirichlet.push(nb);
                }
            });
        }
        self.add_dirichlet(dirichlet);
    }

    /// Turns the inside nodes `on_surface` (unknown indices, within MIN_THETA h of the cage)
    /// into Dirichlet nodes with their hat values at the crossing, and renumbers the unknowns.
    fn demote(&mut self, on_surface: &[(u32, Hat)]) -> Result<()> {
        for &(u, hat) in on_surface {
            let idx = self.nodes[u as usize];
            if self.unknown[idx] == NONE {
                continue;
            }
            self.unknown[idx] = NONE;
            self.slot[idx] = self.hats.len() as u32;
            self.hats.push(hat);
        }
        self.nodes.retain(|&idx| self.unknown[idx] != NONE);
        for (u, &idx) in self.nodes.iter().enumerate() {
            self.unknown[idx] = u as u32;
        }
        self.check_not_empty()?;
        self.add_neighbour_dirichlet();
        Ok(())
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

    /// Every grid edge from an inside node to an outside one, with where it crosses the cage.
    ///
    /// The crossing is looked up on the grid line of the edge ([`line_crossings`]); when the
    /// line's crossings disagree with the inside flags (rounding at a nearly tangent face) the
    /// outside node's closest cage point stands in, at the full edge length.
    fn boundary_links(&self) -> Vec<Link> {
        let g = self.grid;
        // Edges grouped by grid line: (axis, line id, unknown, outside node).
        let mut edges: Vec<(usize, usize, u32, usize)> = Vec::new();
        for (u, &idx) in self.nodes.iter().enumerate() {
            let ijk = g.ijk(idx);
            for nb in g.neighbours6(idx) {
                if self.unknown[nb] == NONE {
                    let nijk = g.ijk(nb);
                    let axis = (0..3).find(|&a| ijk[a] != nijk[a]).unwrap_or(0);
                    let mut key = ijk;
                    key[axis] = 0;
                    edges.push((axis, g.index(key[0], key[1], key[2]), u as u32, nb));
                }
            }
        }
        edges.sort_unstable();
        let mut lines: Vec<(usize, usize)> = edges.iter().map(|e| (e.0, e.1)).collect();
        lines.dedup();
        let crossings: Vec<Vec<Crossing>> = lines
            .par_iter()
            .map(|&(axis, key)| {
                line_crossings(self.cv, self.cf, axis, line_point(&g, axis, g.ijk(key)))
            })
            .collect();
        let mut links = Vec::with_capacity(edges.len());
        let mut line = 0;
        for &(axis, key, u, nb) in &edges {
            while lines[line] != (axis, key) {
                line += 1;
            }
            let tu = g.position(g.ijk(self.nodes[u as usize]))[axis];
            let tn = g.position(g.ijk(nb))[axis];
            let (lo, hi) = (tu.min(tn), tu.max(tn));
            let nearest = crossings[line]
                .iter()
                .filter(|c| (lo..=hi).contains(&c.t))
                .min_by(|a, b| (a.t - tu).abs().total_cmp(&(b.t - tu).abs()));
            links.push(match nearest {
                Some(c) => Link {
                    u,
                    theta: ((c.t - tu).abs() / g.h).clamp(MIN_THETA, 1.0),
                    hat: c.hat,
                },
                None => Link {
                    u,
                    theta: 1.0,
                    hat: self.hats[self.slot[nb] as usize],
                },
            });
        }
        links.sort_by_key(|l| l.u);
        links
    }

    /// Lower triangle of the 7-point Laplacian on the inside nodes: −1 per inside neighbour,
    /// 6 + Σ (1/θ − 1) on the diagonal over the node's boundary links (Gibou et al. 2002: the
    /// outside neighbour's value is extrapolated linearly from the node and the crossing at
    /// θ h, which keeps the matrix symmetric).
    fn laplacian(&self, links: &[Link]) -> Vec<Triplet<usize, usize, f64>> {
        let mut diag = vec![6.0; self.nodes.len()];
        for l in links {
            diag[l.u as usize] += 1.0 / l.theta - 1.0;
        }
        let mut t = Vec::with_capacity(4 * self.nodes.len());
        for (u, &idx) in self.nodes.iter().enumerate() {
            t.push(Triplet::new(u, u, diag[u]));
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
        let mut dom = Domain::new(cv, cf, resolution)?;
        let mut links = dom.boundary_links();
        // Inside nodes on the cage (to MIN_THETA h) take its hat values: the ghost-node stencil
        // would divide by θ ≈ 0 there.
        let on_surface: Vec<(u32, Hat)> = links
            .iter()
            .filter(|l| l.theta <= MIN_THETA)
            .map(|l| (l.u, l.hat))
            .collect();
        if !on_surface.is_empty() {
            dom.demote(&on_surface)?;
            links = dom.boundary_links();
        }
        check_every_vertex_seen(&dom, &links)?;
        let factor = factorize(dom.nodes.len(), &dom.laplacian(&links), resolution)?;
        Ok(HarmonicGrid { dom, links, factor })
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
        for l in &self.links {
            for (c, wt) in l.hat.in_block(j0, j1) {
                x[(l.u as usize, c)] += wt / l.theta;
            }
        }
        let par = faer::get_global_parallelism();
        let f = &self.factor;
        let mut buf = MemBuffer::new(f.symbolic.solve_in_place_scratch::<f64>(w, par));
        LltRef::new(&f.symbolic, &f.values).solve_in_place_with_conj(
            Conj::No,
            x.as_mut(),
            par,
            MemStack::new(&mut buf),
        );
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
fn check_every_vertex_seen(dom: &Domain, links: &[Link]) -> Result<()> {
    let m = dom.cv.len();
    let mut seen = vec![false; m];
    for l in links {
        for (&v, w) in l.hat.vertices.iter().zip(l.hat.weights) {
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

/// Sparse Cholesky of the n × n symmetric matrix whose lower triangle is `triplets` (AMD
/// ordering, supernodal). Errors, before allocating the factor, when it would exceed
/// [`MAX_FACTOR_BYTES`].
fn factorize(
    n: usize,
    triplets: &[Triplet<usize, usize, f64>],
    resolution: usize,
) -> Result<Factor> {
    let what = format!("harmonic coordinates: the {n}-node grid Laplacian");
    let a = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, triplets)
        .map_err(|e| Error::Numerical(format!("{what}: {e:?}")))?;
    let symbolic = factorize_symbolic_cholesky(
        a.symbolic(),
        Side::Lower,
        Default::default(),
        Default::default(),
    )
    .map_err(|e| Error::Numerical(format!("{what}: symbolic Cholesky failed: {e:?}")))?;
    let len = symbolic.len_val();
    let bytes = len.saturating_mul(std::mem::size_of::<f64>());
    if bytes > MAX_FACTOR_BYTES {
        return Err(Error::Invalid(format!(
            "{what} at resolution {resolution} needs a Cholesky factor of {:.1} GiB, more than \
             the {} GiB allowed: lower the resolution",
            bytes as f64 / (1u64 << 30) as f64,
            MAX_FACTOR_BYTES >> 30
        )));
    }
    let mut values = Vec::new();
    values
        .try_reserve_exact(len)
        .map_err(|_| Error::Numerical(format!("{what}: out of memory for {len} factor values")))?;
    values.resize(len, 0.0);
    let par = faer::get_global_parallelism();
    let mut buf =
        MemBuffer::try_new(symbolic.factorize_numeric_llt_scratch::<f64>(par, Default::default()))
            .map_err(|_| {
                Error::Numerical(format!("{what}: out of memory for the factorisation"))
            })?;
    symbolic
        .factorize_numeric_llt::<f64>(
            &mut values,
            a.as_ref(),
            Side::Lower,
            LltRegularization::default(),
            par,
            MemStack::new(&mut buf),
            Default::default(),
        )
        .map_err(|e| Error::Numerical(format!("{what}: sparse Cholesky failed: {e:?}")))?;
    Ok(Factor { symbolic, values })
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

/// Where a grid line crosses the cage: coordinate along the line, +1 or −1 by the face's
/// orientation seen along the line, and the hat functions at the crossing.
#[derive(Clone, Copy, Debug)]
struct Crossing {
    t: f64,
    sign: i32,
    hat: Hat,
}

/// The crossings of the line along `axis` through the point whose other two coordinates are `p`
/// (in the order of `axes`, the axes other than `axis`, cyclically), sorted by `t`.
///
/// Faces are found with 2D orientation tests in the plane of `axes`, each computed on the edge's
/// canonical direction (lower vertex index first) and broken by symbolic perturbation of `p` on
/// ties, so that the two faces of an edge always agree and a line through an edge or a vertex
/// crosses it exactly once.
fn line_crossings(cv: &[Point], cf: &[[usize; 3]], axis: usize, p: [f64; 2]) -> Vec<Crossing> {
    let axes = [(axis + 1) % 3, (axis + 2) % 3];
    let mut out = Vec::new();
    for t in cf {
        let (a, b, c) = (cv[t[0]], cv[t[1]], cv[t[2]]);
        if (0..2).any(|k| {
            let x = axes[k];
            p[k] < a[x].min(b[x]).min(c[x]) || p[k] > a[x].max(b[x]).max(c[x])
        }) {
            continue;
        }
        let s0 = left_of(cv, t[1], t[2], p, axes);
        let s1 = left_of(cv, t[2], t[0], p, axes);
        let s2 = left_of(cv, t[0], t[1], p, axes);
        if s0.0 != s1.0 || s1.0 != s2.0 {
            continue;
        }
        // Barycentric weights from the (unperturbed) orientations.
        let w = [s0.1.abs(), s1.1.abs(), s2.1.abs()];
        let sum = w[0] + w[1] + w[2];
        let weights = if sum > 0.0 {
            [w[0] / sum, w[1] / sum, w[2] / sum]
        } else {
            [1.0 / 3.0; 3]
        };
        let t_at = weights[0] * a[axis] + weights[1] * b[axis] + weights[2] * c[axis];
        out.push(Crossing {
            t: t_at,
            sign: if s0.0 { 1 } else { -1 },
            hat: Hat {
                vertices: *t,
                weights,
            },
        });
    }
    out.sort_by(|x, y| x.t.total_cmp(&y.t).then(x.sign.cmp(&y.sign)));
    out
}

/// The two coordinates other than `axis` (cyclically) of the grid line through node `ijk`.
fn line_point(g: &Grid, axis: usize, ijk: [usize; 3]) -> [f64; 2] {
    let q = g.position(ijk);
    [q[(axis + 1) % 3], q[(axis + 2) % 3]]
}

/// Inside flags of every grid node: the winding number of the cage around the node, counted
/// along its z column ([`line_crossings`]), is not zero. Either orientation of the cage works.
fn inside_nodes(g: &Grid, cv: &[Point], cf: &[[usize; 3]]) -> Vec<bool> {
    let mut inside = vec![false; g.len()];
    let nz = g.n[2];
    inside
        .par_chunks_mut(nz)
        .enumerate()
        .with_min_len(8)
        .for_each(|(col, out)| {
            let (i, j) = (col / g.n[1], col % g.n[1]);
            let crossings = line_crossings(cv, cf, 2, line_point(g, 2, [i, j, 0]));
            // Sweep from the top: winding(z) = Σ of the signs of the crossings above z.
            let mut w = 0i32;
            let mut next = crossings.len();
            for k in (0..nz).rev() {
                let z = g.origin[2] + g.h * k as f64;
                while next > 0 && crossings[next - 1].t > z {
                    next -= 1;
                    w += crossings[next].sign;
                }
                out[k] = w != 0;
            }
        });
    inside
}

/// Whether `p` lies left of the directed edge `ia → ib` projected on the plane of `axes` (after
/// a symbolic perturbation of `p` by (ε, ε²), so never exactly on it), and the orientation
/// determinant. The determinant is computed on the canonical direction (lower index first) and
/// negated for the other, so the two faces of an edge get exactly opposite answers.
fn left_of(cv: &[Point], ia: usize, ib: usize, p: [f64; 2], axes: [usize; 2]) -> (bool, f64) {
    let (lo, hi, flip) = if ia < ib {
        (ia, ib, false)
    } else {
        (ib, ia, true)
    };
    let (u, v) = (axes[0], axes[1]);
    let (a, b) = (cv[lo], cv[hi]);
    let d = (b[u] - a[u]) * (p[1] - a[v]) - (b[v] - a[v]) * (p[0] - a[u]);
    let left = if d != 0.0 {
        d > 0.0
    } else if b[v] != a[v] {
        // d(p + (ε, ε²)) = d − (b_v − a_v) ε + (b_u − a_u) ε²
        a[v] > b[v]
    } else {
        b[u] > a[u]
    };
    if flip {
        (!left, -d)
    } else {
        (left, d)
    }
}
