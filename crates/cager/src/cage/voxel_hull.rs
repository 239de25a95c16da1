//! A simple, correct cage generator: the boundary of a filled, dilated voxelisation of the mesh,
//! made 2-manifold, then decimated under constraints that keep every mesh point inside.

use std::collections::VecDeque;
use std::sync::OnceLock;

use rayon::prelude::*;

use super::aabb::TriangleTree;
use super::check::prepare_cage;
use super::decimate::{collapse_vertices, decimate_and_tighten, PointGrid, Tighten};
use super::quality::column_ratio;
use super::winding::winding_numbers;
use crate::coords::{CageCoordinates, Coordinates};
use crate::geom::{cross, dot, norm, sub};
use crate::mesh::bounding_box;
use crate::{Error, Point, Result, TriMesh};

const HALF_CELL_DIAGONAL: f64 = 0.866_025_403_784_438_6; // √3 / 2

/// Cells of empty space kept around the dilated mesh (the outside flood fill starts there).
const PAD: usize = 2;

/// Finest grid tried (cells along the longest axis of the bounding box dilated by the offset).
const MAX_CELLS: usize = 96;

/// Finest starting grid of a fine hull (cells along the longest side): coarser grids merge
/// parts at tight offsets (an arm and the body become a handle) and fit worse.
pub(crate) const FINE_START_CELLS: usize = 120;

/// A closed, outward, 2-manifold cage around `mesh` with about `target_vertices` vertices.
///
/// Inputs:
///   mesh             #V by 3 vertices, #F by 3 triangles; may be open, have holes, several pieces
///                    or unused vertices
///   target_vertices  cage vertices to aim for (>= 4)
///   offset           clearance between mesh and cage, as a fraction of the mesh's bounding-box
///                    diagonal (> 0)
/// Output: cage with #C by 3 vertices and triangles, one connected component, that passes
///   [`super::prepare_cage`] unflipped, and encloses every mesh vertex (and the mesh surface,
///   sampled at spacing max(offset · diag, extent / 128)) with clearance >= `offset · diag`.
///   Deterministic. The vertex count is the target unless the constraints stop the decimation
///   first (very small targets, or shapes whose voxel hull has handles: collapses keep the genus).
/// Errors: [`Error::Invalid`] for a non-positive or non-finite offset, a target below 4, an empty
///   mesh or bad indices; [`Error::Numerical`] if the final self-check (closed, outward, every
///   vertex inside with the clearance) fails, which would be a bug.
///
/// Method: (a) every voxel whose centre is within r = offset·diag + h·√3/2 of the mesh is solid
/// (h the voxel size), so each empty voxel's closed cube keeps clearance > offset·diag;
/// (b) the outside is flood-filled from the grid border and everything else is solid (cavities,
/// holes of open meshes); (c) separate solid components are bridged by shortest voxel paths;
/// (d) voxels are added until each 2×2×2 block's solid and empty cells are each 6-connected,
/// which makes the boundary a 2-manifold; (b)–(d) repeat until nothing changes; (e) the boundary
/// quads are extracted outward and split into triangles; (f) edge collapses with quadric error,
/// each accepted only if no mesh point changes side or comes closer than the offset, no face
/// flips, gets thinner than a minimum angle, or intersects another face, reduce the cage towards
/// `target_vertices`; (g) a few grid resolutions are tried, keeping the result whose vertex count
/// is nearest the target. Only solid voxels are ever added and every collapse is checked, so
/// the result is correct whether or not the target is reached.
pub fn voxel_hull(mesh: &TriMesh, target_vertices: usize, offset: f64) -> Result<TriMesh> {
    match hull(mesh, target_vertices, offset, &HullParams::default(), &[])? {
        HullOutcome::Cage(cage) => Ok(cage),
        HullOutcome::Handles | HullOutcome::NotSeparated => {
            unreachable!("no genus limit was given, no separation asked for")
        }
    }
}

/// The refinements [`hull`] adds to the plain [`voxel_hull`].
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct HullParams {
    /// Move the decimated cage's vertices towards the mesh, down to the offset.
    pub tighten: bool,
    /// Where the voxel margin (half a cell diagonal) is above the offset, decimate towards the
    /// offset surface (quadrics of its tangent planes, [`offset_surface_planes`]) instead of
    /// the voxel staircase, which lies up to √3 voxels farther out: the planes lie this many
    /// voxels beyond the offset (`None`: the staircase's own faces; [`PLANE_LIFT_CELLS`] for a
    /// cage near the mesh).
    pub follow_offset_surface: Option<f64>,
    /// The caller measures the generalized winding number of every mesh vertex itself (the
    /// generator's checks do): the final self-check then keeps to the topology, orientation and
    /// clearance, and leaves out the winding numbers (0.09-0.14 s of a 1.5 s build at 500 cage
    /// vertices and 10k mesh vertices).
    pub measured_after: bool,
    /// The voxels, and whether facing parts are separated.
    pub voxels: Voxels,
    /// The morphological closing of the voxel offset.
    pub closing: Closing,
    /// Stop before decimating when the voxel offset has more handles than this (decimation
    /// keeps the genus, so the cage would be refused anyway).
    pub max_genus: Option<usize>,
}

/// The voxels [`hull`] builds the offset from.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) enum Voxels {
    /// About the offset (down to 1/40 of the extent at first, 1/[`MAX_CELLS`] when refining).
    #[default]
    Coarse,
    /// About half the offset (down to 1/`start_cells` of the extent at first, twice as fine as
    /// [`Voxels::Coarse`] when refining): the shape's parts are resolved finer. Only tight
    /// offsets (under about 1.5 % of the diagonal) reach `start_cells` ([`FINE_START_CELLS`]
    /// by default).
    Fine { start_cells: usize },
    /// A third of the offset (down to 1/`start_cells`), on that grid only, with facing parts
    /// separated: a cage with separated parts, or [`HullOutcome::NotSeparated`] (the caller
    /// builds the plain offset beside it).
    Separating {
        start_cells: usize,
        separation: Separation,
    },
}

/// How [`Voxels::Separating`] separates facing parts (legs) where the offset would merge them.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Separation {
    /// Fraction of the offset kept from the mesh between separated parts.
    pub floor: f64,
    /// Cage vertices whose column of Φ has less than this ratio of the median column norm are
    /// collapsed away after the decimation, a few at most (the narrow gaps between separated
    /// parts are where a vertex can end up barely seen). A plain cage is repaired after it is
    /// measured, and only if it needs it ([`remove_unseen_vertices`]).
    pub min_column_ratio: f64,
    /// The cage coordinates of that column check.
    pub coords: Coordinates,
}

/// The morphological closing of a voxel offset: the solid is dilated by a radius (in multiples
/// of the offset) and eroded back, which fills gaps narrower than about twice the radius
/// (between an arm and the body, say) that would otherwise become handles of the cage.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) enum Closing {
    /// No closing.
    #[default]
    None,
    /// Only the plugs of the handles are kept; every other gap it filled is opened again
    /// ([`reopen_closing`]).
    Reopened(f64),
    /// Kept whole (for when the opened closing keeps a handle that the whole one fills).
    Whole(f64),
}

impl Closing {
    /// The closing of `radius` offsets (0: none), kept `whole` or opened again.
    pub(crate) fn of(radius: f64, whole: bool) -> Closing {
        if radius == 0.0 {
            Closing::None
        } else if whole {
            Closing::Whole(radius)
        } else {
            Closing::Reopened(radius)
        }
    }

    /// The radius in offsets (0 for none).
    pub(crate) fn radius(self) -> f64 {
        match self {
            Closing::None => 0.0,
            Closing::Reopened(r) | Closing::Whole(r) => r,
        }
    }
}

/// What [`hull`] made.
#[derive(Debug)]
pub(crate) enum HullOutcome {
    /// The cage (with separated parts when [`Voxels::Separating`] was asked for).
    Cage(TriMesh),
    /// The voxel offset's genus is above [`HullParams::max_genus`]: nothing was decimated.
    Handles,
    /// Asked to separate facing parts, none could be: the voxels are too coarse, nothing lies
    /// between parts, the cut would need a handle, or the decimation of the branches stopped
    /// short of the target (they need more vertices than asked for). The plain offset is the
    /// cage then.
    NotSeparated,
}

/// [`voxel_hull`] with the refinements of `params`: the same guarantees, with clearance
/// `offset · diag` (with [`Voxels::Separating`], at least [`Separation::floor`] of it between
/// the parts it separates).
/// `weight` gives each mesh vertex an importance (>= 1; empty: all 1): the decimation keeps
/// more cage vertices near heavy mesh vertices (each voxel-surface vertex takes the largest
/// weight of its nearest mesh face).
pub(crate) fn hull(
    mesh: &TriMesh,
    target_vertices: usize,
    offset: f64,
    params: &HullParams,
    weight: &[f64],
) -> Result<HullOutcome> {
    if !(offset.is_finite() && offset > 0.0) {
        return Err(Error::Invalid(format!(
            "voxel_hull: offset {offset} must be a positive fraction of the bounding-box diagonal"
        )));
    }
    if target_vertices < 4 {
        return Err(Error::Invalid(format!(
            "voxel_hull: target of {target_vertices} cage vertices; a closed cage needs at least 4"
        )));
    }
    mesh.validate_indices("voxel_hull input mesh")?;
    if !weight.is_empty() && weight.len() != mesh.vertices.len() {
        return Err(Error::Invalid(format!(
            "voxel_hull: {} vertex weights for a mesh of {} vertices",
            weight.len(),
            mesh.vertices.len()
        )));
    }
    let (bmin, bmax) = bounding_box(&mesh.vertices)
        .ok_or_else(|| Error::Invalid("voxel_hull: the mesh has no vertices".into()))?;
    let diag = norm(sub(bmax, bmin));
    if diag <= 0.0 {
        return Err(Error::Invalid(
            "voxel_hull: all mesh vertices coincide; the offset (a fraction of the diagonal) \
             would be 0"
                .into(),
        ));
    }
    let clearance = offset * diag;
    let longest = extent(bmin, bmax, clearance);

    // What the voxels are built from: the faces, and unused vertices as point "triangles".
    let mut prims = mesh.faces.clone();
    let mut used = vec![false; mesh.vertices.len()];
    mesh.faces.iter().flatten().for_each(|&i| used[i] = true);
    prims.extend(
        (0..mesh.vertices.len())
            .filter(|&i| !used[i])
            .map(|i| [i, i, i]),
    );

    let guards = guard_points(mesh, clearance, longest);
    // One tree answers both "is a cell near the mesh" and the tightening's distances.
    let prim_tree = TriangleTree::new(&TriMesh {
        vertices: mesh.vertices.clone(),
        faces: prims.clone(),
    });

    // Face normals of the primitives (0 for points), for telling the outside of a face.
    let normals: Vec<Point> = prims
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| mesh.vertices[v]);
            cross(sub(b, a), sub(c, a))
        })
        .collect();
    let build = HullBuild {
        mesh,
        target_vertices,
        params,
        weight,
        prims,
        prim_tree,
        normals,
        guards,
        bmin,
        bmax,
        clearance,
        longest,
    };
    match &params.voxels {
        Voxels::Separating { separation, .. } => build.separated(separation),
        Voxels::Coarse | Voxels::Fine { .. } => build.plain(),
    }
}

/// What [`hull`] builds from: the mesh and its primitives (faces, unused vertices as points)
/// with their tree and normals, the guard points, the clearance and the extent the voxel sizes
/// are fractions of.
struct HullBuild<'a> {
    mesh: &'a TriMesh,
    target_vertices: usize,
    params: &'a HullParams,
    weight: &'a [f64],
    prims: Vec<[usize; 3]>,
    prim_tree: TriangleTree,
    normals: Vec<Point>,
    guards: Vec<Point>,
    bmin: Point,
    bmax: Point,
    clearance: f64,
    longest: f64,
}

/// Genus of a voxel surface: one closed component (the voxel solid is connected, no
/// cavities), so χ = V − F/2.
fn voxel_genus(raw: &TriMesh) -> usize {
    ((2 - (raw.vertices.len() as i64 - raw.faces.len() as i64 / 2)) / 2).max(0) as usize
}

impl HullBuild<'_> {
    /// Whether `genus` is above [`HullParams::max_genus`].
    fn refused(&self, genus: usize) -> bool {
        self.params.max_genus.is_some_and(|g| genus > g)
    }

    /// The voxel surface for voxel size `h` (parts separated down to `separate` × clearance),
    /// and the centres of the cells emptied between parts.
    fn surface(&self, h: f64, separate: Option<f64>) -> (TriMesh, Vec<Point>) {
        voxel_surface(
            &self.prim_tree,
            &self.normals,
            self.bmin,
            self.bmax,
            h,
            self.clearance,
            self.params.closing.radius() * self.clearance,
            !matches!(self.params.closing, Closing::Whole(_)),
            separate.map(|f| f * self.clearance),
        )
    }

    /// The guards, each kept at its clearance `clear`.
    fn guard_grid(&self, clear: Vec<f64>) -> PointGrid {
        guard_grid(self.guards.clone(), clear, self.clearance, self.longest)
    }

    /// The voxel surface `raw` (voxel size `h`) decimated with each guard of `guard_grid` kept
    /// at its clearance.
    fn decimate(&self, raw: TriMesh, guard_grid: &PointGrid, h: f64) -> TriMesh {
        let distance = |p: Point| self.prim_tree.distance(p);
        let tighten = Tighten {
            distance: &distance,
            goal: self.clearance,
            rounds: 4,
        };
        let raw_weight: Vec<f64> = if self.weight.is_empty() {
            Vec::new()
        } else {
            raw.vertices
                .par_iter()
                .map(|&p| {
                    self.prim_tree.nearest(p).map_or(1.0, |(f, _)| {
                        self.prims[f]
                            .iter()
                            .map(|&v| self.weight[v])
                            .fold(1.0, f64::max)
                    })
                })
                .collect()
        };
        // Where the voxel margin (half a cell diagonal) is above the offset, the staircase lies
        // far outside the offset surface, and quadrics of its own faces would keep the cage there.
        let planes = self
            .params
            .follow_offset_surface
            .filter(|_| margin_above_offset(h, self.clearance))
            .map(|lift| offset_surface_planes(&raw, &self.prim_tree, self.clearance + lift * h));
        decimate_and_tighten(
            raw,
            self.target_vertices,
            guard_grid,
            self.clearance,
            self.params.tighten.then_some(&tighten),
            raw_weight,
            planes.as_deref(),
        )
    }

    /// Whether the decimation stopped more than 10 % above the target.
    fn stuck(&self, cage: &TriMesh) -> bool {
        cage.vertices.len() as f64 > 1.1 * self.target_vertices as f64
    }

    /// The cage with facing parts separated as `separation` asks, on one grid, all or
    /// nothing: the plain offset is built beside this one.
    fn separated(&self, separation: &Separation) -> Result<HullOutcome> {
        let floor = separation.floor;
        let (clearance, params) = (self.clearance, self.params);
        let h = self.longest / starting_cells(self.longest, clearance, params) as f64;
        if !room_to_separate(floor, clearance, h) {
            return Ok(HullOutcome::NotSeparated);
        }
        let (raw, carved) = self.surface(h, Some(floor));
        if carved.is_empty() {
            return Ok(HullOutcome::NotSeparated);
        }
        if self.refused(voxel_genus(&raw)) {
            // The manifold repair after the cut made a handle, or the plain offset has it too.
            let plain_genus = voxel_genus(&self.surface(h, None).0);
            return Ok(if self.refused(plain_genus) {
                HullOutcome::Handles
            } else {
                HullOutcome::NotSeparated
            });
        }
        if raw.vertices.len() < self.target_vertices {
            return Ok(HullOutcome::NotSeparated);
        }
        // Each guard keeps the offset, or its distance to the cells emptied between parts.
        let cut = TriangleTree::new(&TriMesh {
            faces: (0..carved.len()).map(|i| [i, i, i]).collect(),
            vertices: carved,
        });
        let clear: Vec<f64> = self
            .guards
            .par_iter()
            .map(|&p| clearance.min(cut.distance(p) - HALF_CELL_DIAGONAL * h))
            .collect();
        let vertex_clear = clear[..self.mesh.vertices.len()].to_vec();
        let grid = self.guard_grid(clear);
        let mut cage = self.decimate(raw, &grid, h);
        if self.stuck(&cage) {
            // The separate branches need more vertices than asked for.
            return Ok(HullOutcome::NotSeparated);
        }
        cage = drop_unseen_vertices(
            self.mesh,
            cage,
            separation.min_column_ratio,
            separation.coords,
            &grid,
            clearance,
        )?;
        verify(self.mesh, &cage, &vertex_clear, !params.measured_after)?;
        Ok(HullOutcome::Cage(cage))
    }

    /// The voxel surface on a grid of `cells` decimated (`None` when `stop_for_handles` and its
    /// genus is refused), and the surface's vertex count.
    fn attempt(&self, cells: usize, stop_for_handles: bool) -> (usize, Option<TriMesh>) {
        let h = self.longest / cells as f64;
        let (raw, _) = self.surface(h, None);
        let raw_count = raw.vertices.len();
        if stop_for_handles && self.refused(voxel_genus(&raw)) {
            return (raw_count, None);
        }
        let grid = self.guard_grid(vec![self.clearance; self.guards.len()]);
        (raw_count, Some(self.decimate(raw, &grid, h)))
    }

    /// [`Self::attempt`] that decimates whatever the genus.
    fn built(&self, cells: usize) -> (usize, TriMesh) {
        let (raw_count, cage) = self.attempt(cells, false);
        (raw_count, cage.expect("not stopped"))
    }

    /// The cage at the full offset: the first grid, then finer grids while the voxel surface
    /// has fewer vertices than the target, or coarser ones while the decimation is stuck; the
    /// result nearest the target (in log ratio) is kept.
    fn plain(&self) -> Result<HullOutcome> {
        let target = self.target_vertices;
        let mut cells = starting_cells(self.longest, self.clearance, self.params);
        let max_cells = match self.params.voxels {
            Voxels::Coarse => MAX_CELLS,
            Voxels::Fine { .. } | Voxels::Separating { .. } => 2 * MAX_CELLS,
        };
        let mut best: Option<TriMesh> = None;
        let score = |c: &TriMesh| (c.vertices.len() as f64 / target as f64).ln().abs();
        let mut keep = |c: TriMesh| {
            if best.as_ref().is_none_or(|b| score(&c) < score(b)) {
                best = Some(c);
            }
        };
        let (raw_count, cage) = self.attempt(cells, true);
        let Some(cage) = cage else {
            return Ok(HullOutcome::Handles);
        };
        let was_stuck = self.stuck(&cage);
        keep(cage);
        if raw_count < target {
            // Too coarse even before decimation: refine.
            while cells < max_cells {
                cells = (cells * 3 / 2).min(max_cells);
                let (raw_count, cage) = self.built(cells);
                keep(cage);
                if raw_count >= target {
                    break;
                }
            }
        } else if was_stuck {
            // Decimation got stuck (constraints): coarser voxels leave it more room.
            for _ in 0..3 {
                cells = cells * 2 / 3;
                if cells < 3 {
                    break;
                }
                let (_, cage) = self.built(cells);
                let n = cage.vertices.len();
                keep(cage);
                if n as f64 <= 1.1 * target as f64 {
                    break;
                }
            }
        }
        let cage = best.expect("at least one attempt");
        verify(
            self.mesh,
            &cage,
            &vec![self.clearance; self.mesh.vertices.len()],
            !self.params.measured_after,
        )?;
        Ok(HullOutcome::Cage(cage))
    }
}

/// How far beyond the offset, in voxels, [`offset_surface_planes`] puts the planes of a cage for
/// one mesh, when the voxel margin is above the offset: planes at the offset itself place
/// vertices whose chords come within the offset, so that collapses are refused. The cages built
/// for an animation sit a little farther out ([`super::generate`]'s `ANIMATION_PLANE_LIFT_CELLS`).
pub(crate) const PLANE_LIFT_CELLS: f64 = 0.75;

/// For each face of `surface`, the plane tangent to the mesh's level set at distance `level`
/// nearest the face's centroid: its quadric asks the decimation to follow the offset surface,
/// not the voxel staircase.
///
/// Inputs:
///   surface  #S vertices, #F triangles, outward (the voxel surface)
///   tree     the mesh's triangles (and points)
///   level    distance from the mesh (absolute length)
/// Output: #F planes (n, d): unit normal n and n·x + d = 0, n pointing away from the mesh (the
///   face's own normal where the centroid lies on the mesh or behind its nearest point).
fn offset_surface_planes(surface: &TriMesh, tree: &TriangleTree, level: f64) -> Vec<(Point, f64)> {
    surface
        .faces
        .par_iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| surface.vertices[v]);
            let centroid: Point = std::array::from_fn(|k| (a[k] + b[k] + c[k]) / 3.0);
            let face_normal = cross(sub(b, a), sub(c, a));
            let q = tree.nearest(centroid).map_or(centroid, |(_, q)| q);
            let away = sub(centroid, q);
            let u = if norm(away) > 0.0 && dot(away, face_normal) > 0.0 {
                away
            } else {
                face_normal
            };
            let u = u.map(|x| x / norm(u));
            (u, -(dot(u, q) + level))
        })
        .collect()
}

/// The cage vertices of `cage` (built by [`hull`] around `mesh` at `offset`, full clearance)
/// whose column of Φ has less than `ratio` × the median column norm, collapsed away as
/// [`drop_unseen_vertices`] does, with the guards and clearance [`hull`] used. The cage is
/// repaired where it is, not built again.
pub(crate) fn remove_unseen_vertices(
    mesh: &TriMesh,
    cage: TriMesh,
    offset: f64,
    ratio: f64,
    coords: Coordinates,
) -> Result<TriMesh> {
    let (bmin, bmax) = bounding_box(&mesh.vertices)
        .ok_or_else(|| Error::Invalid("voxel_hull: the mesh has no vertices".into()))?;
    let clearance = offset * norm(sub(bmax, bmin));
    let longest = extent(bmin, bmax, clearance);
    let guards = guard_points(mesh, clearance, longest);
    let n = guards.len();
    let grid = guard_grid(guards, vec![clearance; n], clearance, longest);
    let cage = drop_unseen_vertices(mesh, cage, ratio, coords, &grid, clearance)?;
    // The caller measures the winding numbers.
    verify(mesh, &cage, &vec![clearance; mesh.vertices.len()], false)?;
    Ok(cage)
}

/// Most cage vertices [`drop_unseen_vertices`] removes.
const MAX_UNSEEN_DROPPED: usize = 8;

/// Mesh vertices [`drop_unseen_vertices`] measures Φ on (evenly strided): enough to see a
/// barely seen cage vertex, few enough to measure again after each removal.
const UNSEEN_SAMPLES: usize = 2000;

/// Collapses away, one at a time, the cage vertex whose column of Φ (`coords` of the mesh's
/// vertices) is smallest while it is below `ratio` × the median column norm, each
/// under every check of the decimation; stops after [`MAX_UNSEEN_DROPPED`] or at a vertex no
/// collapse can remove. Φ is measured on at most [`UNSEEN_SAMPLES`] mesh vertices (the caller
/// measures the result on all of them).
fn drop_unseen_vertices(
    mesh: &TriMesh,
    mut cage: TriMesh,
    ratio: f64,
    coords: Coordinates,
    guards: &PointGrid,
    clearance: f64,
) -> Result<TriMesh> {
    let stride = mesh.vertices.len().div_ceil(UNSEEN_SAMPLES);
    let samples: Vec<Point> = mesh.vertices.iter().step_by(stride).copied().collect();
    for _ in 0..MAX_UNSEEN_DROPPED {
        let phi = coords.compute(&cage.vertices, &cage.faces, &samples)?;
        let (smallest, v) = column_ratio(&phi);
        if smallest >= ratio {
            break;
        }
        let (next, removed) = collapse_vertices(cage, &[v], guards, clearance);
        cage = next;
        if removed == 0 {
            break;
        }
    }
    Ok(cage)
}

/// Voxels per offset when separating parts: 3 rather than 4 separates legs nearly as far, in
/// less time.
const SEPARATING_CELLS_PER_OFFSET: f64 = 3.0;

/// Cells along the longest side of the first grid [`hull`] tries: voxels about as large as the
/// offset (half of it if fine, a third when separating parts), within bounds.
fn starting_cells(longest: f64, clearance: f64, params: &HullParams) -> usize {
    let (per_offset, max_start) = match params.voxels {
        Voxels::Coarse => (1.0, 40),
        Voxels::Fine { start_cells } => (2.0, start_cells),
        Voxels::Separating { start_cells, .. } => (SEPARATING_CELLS_PER_OFFSET, start_cells),
    };
    ((per_offset * longest / clearance).round() as usize).clamp(8, max_start)
}

/// The first grid that [`hull`] of `mesh` at `offset` with `params` tries: the clearance and
/// the voxel size (absolute lengths) and the cells along the longest side; `None` for a mesh
/// without vertices.
fn first_grid(mesh: &TriMesh, offset: f64, params: &HullParams) -> Option<(f64, f64, usize)> {
    let (bmin, bmax) = bounding_box(&mesh.vertices)?;
    let clearance = offset * norm(sub(bmax, bmin));
    let longest = extent(bmin, bmax, clearance);
    let cells = starting_cells(longest, clearance, params);
    Some((clearance, longest / cells as f64, cells))
}

/// Whether [`hull`] with `params` would separate facing parts of `mesh` at `offset` on its
/// first grid: only where that grid leaves a layer of voxels between the separation's floor and
/// the offset (not at tight offsets, whose voxels are larger than the offset).
pub(crate) fn separates(mesh: &TriMesh, offset: f64, params: &HullParams) -> bool {
    match (&params.voxels, first_grid(mesh, offset, params)) {
        (Voxels::Separating { separation, .. }, Some((clearance, h, _))) => {
            room_to_separate(separation.floor, clearance, h)
        }
        _ => false,
    }
}

/// Whether a fine [`hull`] of `mesh` at `offset` starts from [`FINE_START_CELLS`] rather than
/// from voxels half the offset: the offset is tight, and a finer grid resolves parts that this
/// one merges.
pub(crate) fn starts_at_finest_grid(mesh: &TriMesh, offset: f64) -> bool {
    let fine = HullParams {
        voxels: Voxels::Fine {
            start_cells: FINE_START_CELLS,
        },
        ..HullParams::default()
    };
    first_grid(mesh, offset, &fine).is_some_and(|(_, _, cells)| cells == FINE_START_CELLS)
}

/// Whether a fine [`hull`] of `mesh` at `offset` follows the offset surface on its first grid
/// (its voxel margin, half a cell diagonal, is above the offset): where the planes' lift
/// ([`HullParams::follow_offset_surface`]) changes the cage.
pub(crate) fn follows_offset_surface(mesh: &TriMesh, offset: f64) -> bool {
    let fine = HullParams {
        voxels: Voxels::Fine {
            start_cells: FINE_START_CELLS,
        },
        ..HullParams::default()
    };
    first_grid(mesh, offset, &fine)
        .is_some_and(|(clearance, h, _)| margin_above_offset(h, clearance))
}

/// Whether voxels of size `h` leave a margin (half a cell diagonal, what every empty voxel's
/// centre keeps from the mesh) above `clearance`: then the voxel surface lies well outside the
/// offset surface, and the decimation follows the offset surface instead.
fn margin_above_offset(h: f64, clearance: f64) -> bool {
    HALF_CELL_DIAGONAL * h > clearance
}

/// The closing of [`hull`] of `mesh` at `offset` with `params` on its first grid, in voxels:
/// closings whose radii round to the same voxel count build the same solid there (on tight
/// offsets, whose voxels are several offsets wide, 1, 2 and 4 offsets are all one voxel).
pub(crate) fn first_grid_closing_cells(mesh: &TriMesh, offset: f64, params: &HullParams) -> usize {
    first_grid(mesh, offset, params).map_or(0, |(clearance, h, _)| {
        closing_cells(params.closing.radius() * clearance, h)
    })
}

/// Voxels of size `h` that a closing of radius `closing` (a length) dilates and erodes by.
fn closing_cells(closing: f64, h: f64) -> usize {
    (closing / h).ceil() as usize
}

/// The longest side of the bounding box dilated by the clearance: voxel sizes are fractions of
/// it (so that huge offsets stay cheap).
fn extent(bmin: Point, bmax: Point, clearance: f64) -> f64 {
    (0..3).map(|k| bmax[k] - bmin[k]).fold(0.0, f64::max) + 2.0 * clearance
}

/// Separating needs room for a layer of voxels of size `h` between the floor and the offset.
fn room_to_separate(floor: f64, clearance: f64, h: f64) -> bool {
    (1.0 - floor) * clearance >= h
}

/// The guarantees, checked on the result (cheap next to building it): `clear` is each mesh
/// vertex's clearance.
fn verify(mesh: &TriMesh, cage: &TriMesh, clear: &[f64], winding: bool) -> Result<()> {
    let (checked, report) = prepare_cage(cage.clone(), "generated by voxel_hull")
        .map_err(|e| Error::Numerical(format!("voxel_hull produced an invalid cage: {e}")))?;
    if report.flipped || checked != *cage {
        return Err(Error::Numerical(
            "voxel_hull produced an inward cage".into(),
        ));
    }
    if winding {
        let w = winding_numbers(&cage.vertices, &cage.faces, &mesh.vertices);
        if let Some(i) = w.iter().position(|&w| w < 0.5) {
            return Err(Error::Numerical(format!(
                "voxel_hull left mesh vertex {i} outside (winding number {})",
                w[i]
            )));
        }
    }
    // The same closest-point arithmetic as a scan of every face, through a tree.
    let cage_tree = TriangleTree::new(cage);
    let worst = mesh
        .vertices
        .par_iter()
        .zip(clear)
        .enumerate()
        .map(|(i, (&p, &c))| (cage_tree.distance(p) / c, i))
        .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    if let Some((ratio, i)) = worst.filter(|w| w.0 < 0.999) {
        return Err(Error::Numerical(format!(
            "voxel_hull left mesh vertex {i} {:.3e} from the cage, less than its clearance {:.3e}",
            ratio * clear[i],
            clear[i]
        )));
    }
    Ok(())
}

/// What the decimation keeps inside the cage, at `clearance` from it: the mesh's vertices and
/// samples of its faces, about the clearance apart but not closer than 1/128 of `longest` (the
/// extent the voxels are fractions of).
fn guard_points(mesh: &TriMesh, clearance: f64, longest: f64) -> Vec<Point> {
    surface_samples(mesh, clearance.max(longest / 128.0))
}

/// `guards`, each with its clearance `clear`, sorted into cells for the decimation's box
/// queries; `clearance` is the largest clearance and `longest` as for [`guard_points`].
fn guard_grid(guards: Vec<Point>, clear: Vec<f64>, clearance: f64, longest: f64) -> PointGrid {
    PointGrid::new(guards, clear, (longest / 24.0).max(clearance))
}

/// The mesh vertices plus points on each face at spacing <= `spacing` (barycentric grid).
fn surface_samples(mesh: &TriMesh, spacing: f64) -> Vec<Point> {
    let mut pts = mesh.vertices.clone();
    for t in &mesh.faces {
        let [a, b, c] = t.map(|i| mesh.vertices[i]);
        let longest = norm(sub(b, a)).max(norm(sub(c, b))).max(norm(sub(a, c)));
        let k = ((longest / spacing).ceil() as usize).min(64);
        for i in 0..=k {
            for j in 0..=(k - i) {
                if i == k || j == k || i + j == 0 {
                    continue; // a corner: already a vertex
                }
                let (u, v) = (i as f64 / k as f64, j as f64 / k as f64);
                let w = 1.0 - u - v;
                pts.push(std::array::from_fn(|d| w * a[d] + u * b[d] + v * c[d]));
            }
        }
    }
    pts
}

/// The centre of cell `i` of a grid of `n` cells of size `h` from corner `lo` (a free function,
/// for closures that run while the grid is borrowed mutably).
fn cell_centre(n: [usize; 3], lo: Point, h: f64, i: usize) -> Point {
    let c = [i % n[0], (i / n[0]) % n[1], i / (n[0] * n[1])];
    std::array::from_fn(|k| lo[k] + (c[k] as f64 + 0.5) * h)
}

/// A regular grid of cubic cells, solid or empty; cells outside the grid are empty.
struct Grid {
    n: [usize; 3],
    lo: Point,
    h: f64,
    solid: Vec<bool>,
}

impl Grid {
    #[inline]
    fn idx(&self, c: [usize; 3]) -> usize {
        c[0] + self.n[0] * (c[1] + self.n[1] * c[2])
    }
    #[inline]
    fn cell(&self, i: usize) -> [usize; 3] {
        [
            i % self.n[0],
            (i / self.n[0]) % self.n[1],
            i / (self.n[0] * self.n[1]),
        ]
    }
    #[inline]
    fn get(&self, c: [isize; 3]) -> bool {
        (0..3).all(|k| c[k] >= 0 && (c[k] as usize) < self.n[k])
            && self.solid[self.idx(c.map(|x| x as usize))]
    }
    fn len(&self) -> usize {
        self.n[0] * self.n[1] * self.n[2]
    }
    /// The 6-neighbours of cell i inside the grid.
    fn neighbours(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        let c = self.cell(i);
        (0..6).filter_map(move |d| {
            let k = d / 2;
            let mut c = c;
            if d % 2 == 0 {
                c[k] = c[k].checked_sub(1)?;
            } else {
                c[k] += 1;
                if c[k] >= self.n[k] {
                    return None;
                }
            }
            Some(self.idx(c))
        })
    }
    /// True if a solid cell lies on the grid's outer layer (the outside would not surround it).
    fn touches_border(&self) -> bool {
        (0..self.len()).any(|i| {
            self.solid[i] && {
                let c = self.cell(i);
                (0..3).any(|k| c[k] == 0 || c[k] + 1 == self.n[k])
            }
        })
    }
}

/// The triangulated boundary of the solid voxels around `prims`, for voxel size `h`: cells whose
/// centre is within `clearance` + h·√3/2 of the mesh, closed by `closing` (a length; 0 for
/// none) where that plugs a handle ([`reopen_closing`]; everywhere unless `reopen`), with the
/// gaps between facing parts
/// emptied down to `separate` from the mesh (a length; `None`: not), and what (b)–(d) of
/// [`voxel_hull`] add. Also returns the centres of the cells emptied between parts (their cubes
/// keep at least `separate` from the mesh).
#[allow(clippy::too_many_arguments)]
fn voxel_surface(
    prims: &TriangleTree,
    normals: &[Point],
    bmin: Point,
    bmax: Point,
    h: f64,
    clearance: f64,
    closing: f64,
    reopen: bool,
    separate: Option<f64>,
) -> (TriMesh, Vec<Point>) {
    let r = clearance + HALF_CELL_DIAGONAL * h;
    let close_cells = closing_cells(closing, h);
    let mut pad = PAD + close_cells;
    loop {
        let lo: Point = std::array::from_fn(|k| bmin[k] - r - pad as f64 * h);
        let n: [usize; 3] = std::array::from_fn(|k| {
            ((bmax[k] - bmin[k] + 2.0 * r) / h).ceil() as usize + 1 + 2 * pad
        });
        let mut grid = Grid::near(prims, n, lo, h, r);
        if close_cells > 0 {
            let plain = grid.close(prims, r, close_cells);
            if reopen {
                grid.reopen(&plain, prims);
            }
        }
        let carved = match separate {
            Some(floor) => grid.separate(prims, normals, floor),
            None => Vec::new(),
        };
        grid.repair();
        if !grid.touches_border() {
            return (grid.surface(), carved);
        }
        pad *= 2; // the fixes grew to the border: rebuild with more room
    }
}

/// The operations of [`voxel_surface`] on the voxel solid, in the order it applies them.
impl Grid {
    /// Build: the cells of the grid (`n` cells from `lo`, size `h`) whose centre lies within
    /// `r` of the mesh.
    fn near(prims: &TriangleTree, n: [usize; 3], lo: Point, h: f64, r: f64) -> Grid {
        let solid = near_cells(prims, n, lo, h, r);
        Grid { n, lo, h, solid }
    }

    /// Close: adds the cells within `cells` voxels more of the mesh, eroded back by as many,
    /// and returns the solid before. This contains the solid; the union only guards the
    /// discrete stencil. (A dilation of the voxels themselves is a little smaller and no longer
    /// plugged some handles: camel at offset 0.005 then needed 8 offsets instead of 4.)
    fn close(&mut self, prims: &TriangleTree, r: f64, cells: usize) -> Vec<bool> {
        let dilated = near_cells(prims, self.n, self.lo, self.h, r + cells as f64 * self.h);
        let closed = erode(&dilated, self.n, cells);
        let plain = self.solid.clone();
        self.solid
            .iter_mut()
            .zip(&closed)
            .for_each(|(s, &c)| *s |= c);
        plain
    }

    /// Reopen: gives back every cell the closing added to `plain` but the plugs of handles
    /// ([`reopen_closing`]); the inside of closed parts is solid from here on (the flood fill
    /// would make it so).
    fn reopen(&mut self, plain: &[bool], prims: &TriangleTree) {
        fill_outside(self);
        reopen_closing(self, plain, prims);
    }

    /// Separate: empties the cells between facing parts down to `floor` from the mesh
    /// ([`separate_parts`]) and returns their centres.
    fn separate(&mut self, prims: &TriangleTree, normals: &[Point], floor: f64) -> Vec<Point> {
        separate_parts(self, prims, normals, floor)
    }

    /// Repair: fills the outside's complement, bridges components and makes the boundary a
    /// 2-manifold, until nothing changes or the solid reaches the grid's border.
    fn repair(&mut self) {
        loop {
            let mut changed = fill_outside(self);
            changed |= connect_components(self);
            changed |= fix_manifold(self);
            if !changed || self.touches_border() {
                break;
            }
        }
    }

    /// Surface: the boundary quads, outward, split into triangles ([`extract`]).
    fn surface(&self) -> TriMesh {
        extract(self)
    }
}

/// Cosine below which the directions from their nearest mesh points of two neighbouring cells
/// count as facing each other (about 73°): the cells lie between two parts, or deep in a
/// concave fold.
const FACING_COS: f64 = 0.3;

/// Empties solid cells that lie between two facing parts of the mesh, at least `floor` + h·√3/2
/// from it (so each emptied cube keeps `floor`), without changing the solid's topology, and
/// returns their centres.
///
/// Why: where two parts (legs, the legs and a dress) are nearer than twice the offset, the
/// offset merges them and the cage bridges them. The gap's middle is where the nearest mesh
/// points of neighbouring cells jump from one part to the other, so that the directions from
/// those points face each other. Only cells in front of their nearest face count (its normal;
/// not the middle of a thick part's inside). The cells are emptied from the outside inwards,
/// deepest first, and only while each is a simple cell (emptying it changes no component,
/// tunnel or cavity of the solid or of the empty space), so the separation never opens a handle
/// (a cut between an arm and the body its hand touches stops short).
fn separate_parts(
    grid: &mut Grid,
    prims: &TriangleTree,
    normals: &[Point],
    floor: f64,
) -> Vec<Point> {
    let (n, lo, h) = (grid.n, grid.lo, grid.h);
    // The inside of closed parts is solid from here on (the flood fill would make it so).
    fill_outside(grid);
    let deep = near_cells(prims, n, lo, h, floor + HALF_CELL_DIAGONAL * h);
    let centre = |i: usize| cell_centre(n, lo, h, i);
    // Distance and unit direction from the nearest mesh point, for solid cells far enough out
    // and in front of their nearest face.
    let direction: Vec<Option<(f64, Point)>> = (0..grid.len())
        .into_par_iter()
        .map(|i| {
            if !grid.solid[i] || deep[i] {
                return None;
            }
            let p = centre(i);
            let (f, q) = prims.nearest(p)?;
            let d = sub(p, q);
            let len = norm(d);
            (len > 0.0 && dot(d, normals[f]) > 0.0).then(|| (len, d.map(|x| x / len)))
        })
        .collect();
    let candidate: Vec<bool> = (0..grid.len())
        .into_par_iter()
        .map(|i| {
            direction[i].is_some_and(|(_, u)| {
                grid.neighbours(i)
                    .any(|j| direction[j].is_some_and(|(_, v)| dot(u, v) < FACING_COS))
            })
        })
        .collect();
    let depth = |i: usize| direction[i].map_or(0.0, |d| d.0);
    carve_simple(grid, |i| candidate[i], depth)
        .into_iter()
        .map(centre)
        .collect()
}

/// Empties the solid `candidate` cells from the outside inwards, deepest (largest `depth`, a
/// positive distance) first with ties by index, each only while it is next to empty space and
/// simple ([`is_simple`]), so the solid keeps its topology. Returns the emptied cells in order.
fn carve_simple(
    grid: &mut Grid,
    candidate: impl Fn(usize) -> bool,
    mut depth: impl FnMut(usize) -> f64,
) -> Vec<usize> {
    let n = grid.n;
    // The depths are positive, so their bit patterns order like them.
    let mut key = |i: usize| (depth(i).to_bits(), usize::MAX - i);
    let touches_empty = |grid: &Grid, i: usize| grid.neighbours(i).any(|j| !grid.solid[j]);
    let mut heap: std::collections::BinaryHeap<(u64, usize)> = (0..grid.len())
        .filter(|&i| grid.solid[i] && candidate(i) && touches_empty(grid, i))
        .map(&mut key)
        .collect();
    let mut cut = Vec::new();
    while let Some((_, rev)) = heap.pop() {
        let i = usize::MAX - rev;
        if !grid.solid[i] || !is_simple(grid, i) {
            continue;
        }
        grid.solid[i] = false;
        cut.push(i);
        let c = grid.cell(i).map(|x| x as isize);
        for d in 0..27 {
            let q = [c[0] + d % 3 - 1, c[1] + (d / 3) % 3 - 1, c[2] + d / 9 - 1];
            if (0..3).all(|a| q[a] >= 0 && q[a] < n[a] as isize) {
                let j = grid.idx(q.map(|x| x as usize));
                if grid.solid[j] && candidate(j) && touches_empty(grid, j) {
                    heap.push(key(j));
                }
            }
        }
    }
    cut
}

/// Empties again the cells that a closing added to `plain` (the solid before it), except those
/// that keep a handle closed: the closing plugs each handle where its tunnel is narrowest and
/// gives every other place back the plain offset.
///
/// Why: a closing wide enough for the handle between an arm and the body also fills every
/// concavity and gap of that width (between the legs, under a dress), and the cage bridges them.
/// The cells are emptied farthest from the mesh first, and only while simple, so the tunnel stays
/// plugged by a layer of the cells nearest the mesh.
fn reopen_closing(grid: &mut Grid, plain: &[bool], prims: &TriangleTree) {
    let (n, lo, h) = (grid.n, grid.lo, grid.h);
    let centre = |i: usize| cell_centre(n, lo, h, i);
    // Each cell is queued again by each emptied neighbour: its distance is looked up once.
    let mut distance = vec![f64::NAN; grid.len()];
    carve_simple(
        grid,
        |i| !plain[i],
        |i| {
            if distance[i].is_nan() {
                distance[i] = prims.distance(centre(i));
            }
            distance[i]
        },
    );
}

/// Neighbour masks of the 27 cells of a 3×3×3 block (bit dx + 3dy + 9dz, d ∈ {0, 1, 2}):
/// 6-adjacent, 26-adjacent, and the masks of the 18-neighbourhood and the 6 face neighbours of
/// the centre (bit 13).
struct Block {
    adj6: [u32; 27],
    adj26: [u32; 27],
    n18: u32,
    n6: u32,
}

fn block() -> &'static Block {
    static BLOCK: OnceLock<Block> = OnceLock::new();
    BLOCK.get_or_init(|| {
        let pos = |b: usize| [b % 3, (b / 3) % 3, b / 9].map(|x| x as i32);
        let mut adj6 = [0u32; 27];
        let mut adj26 = [0u32; 27];
        let (mut n18, mut n6) = (0u32, 0u32);
        for a in 0..27 {
            let pa = pos(a);
            for b in 0..27 {
                let pb = pos(b);
                let d: Vec<i32> = (0..3).map(|k| (pa[k] - pb[k]).abs()).collect();
                if a == b || d.iter().any(|&x| x > 1) {
                    continue;
                }
                adj26[a] |= 1 << b;
                if d.iter().sum::<i32>() == 1 {
                    adj6[a] |= 1 << b;
                }
            }
            let off = (0..3).filter(|&k| pa[k] != 1).count();
            if off == 1 {
                n6 |= 1 << a;
            }
            if off == 1 || off == 2 {
                n18 |= 1 << a;
            }
        }
        Block {
            adj6,
            adj26,
            n18,
            n6,
        }
    })
}

/// Components of the cells `set` (a 27-bit mask) under `adj`, counting only those that meet
/// `seeds`.
fn components(set: u32, adj: &[u32; 27], seeds: u32) -> usize {
    let mut left = set;
    let mut count = 0;
    while left != 0 {
        let mut reached = 1u32 << left.trailing_zeros();
        let mut frontier = reached;
        while frontier != 0 {
            let b = frontier.trailing_zeros() as usize;
            frontier &= frontier - 1;
            let new = adj[b] & set & !reached;
            reached |= new;
            frontier |= new;
        }
        left &= !reached;
        if reached & seeds != 0 {
            count += 1;
        }
    }
    count
}

/// Whether emptying solid cell `i` keeps the topology of the solid and of the empty space, both
/// for 26-connected solid with 6-connected space and for 6-connected solid with 26-connected
/// space (the extracted surface is made manifold later, where the two agree).
fn is_simple(grid: &Grid, i: usize) -> bool {
    let b = block();
    let c = grid.cell(i).map(|x| x as isize);
    let mut solid = 0u32;
    for d in 0..27 {
        let q = [c[0] + d % 3 - 1, c[1] + (d / 3) % 3 - 1, c[2] + d / 9 - 1];
        if grid.get(q) {
            solid |= 1 << d;
        }
    }
    let all = (1u32 << 27) - 1;
    let ring = all & !(1 << 13);
    let x = solid & ring;
    let empty = !solid & ring;
    // (26, 6): one 26-component of solid around; one 6-component of space in N18 touching x.
    let simple_26_6 =
        components(x, &b.adj26, ring) == 1 && components(empty & b.n18, &b.adj6, b.n6) == 1;
    // (6, 26): one 6-component of solid in N18 touching x; one 26-component of space around.
    let simple_6_26 =
        components(x & b.n18, &b.adj6, b.n6) == 1 && components(empty, &b.adj26, ring) == 1;
    simple_26_6 && simple_6_26
}

/// Whether each cell centre lies within r of a primitive; parallel over z-slices of cells.
fn near_cells(prims: &TriangleTree, n: [usize; 3], lo: Point, h: f64, r: f64) -> Vec<bool> {
    let mut solid = vec![false; n[0] * n[1] * n[2]];
    solid
        .par_chunks_mut(n[0] * n[1])
        .enumerate()
        .for_each(|(z, slice)| {
            for y in 0..n[1] {
                for x in 0..n[0] {
                    let centre = [
                        lo[0] + (x as f64 + 0.5) * h,
                        lo[1] + (y as f64 + 0.5) * h,
                        lo[2] + (z as f64 + 0.5) * h,
                    ];
                    slice[x + n[0] * y] = prims.within(centre, r);
                }
            }
        });
    solid
}

/// Cells of `solid` whose every cell within `radius` cells (Euclidean ball) is solid; cells
/// beyond the grid count as empty.
///
/// Through the exact squared distance transform of the empty cells (a cell survives when the
/// nearest empty cell is farther than `radius`), so the cost does not grow with the radius: a
/// scan of the ball took most of the time of wide closings.
fn erode(solid: &[bool], n: [usize; 3], radius: usize) -> Vec<bool> {
    let r2 = (radius * radius) as i64;
    squared_distance_to_empty(solid, n)
        .into_iter()
        .map(|d| d > r2)
        .collect()
}

/// For each cell, the squared Euclidean distance (in cells) to the nearest empty cell, the cells
/// beyond the grid counting as empty: the separable transform of Felzenszwalb and Huttenlocher,
/// one axis after the other, each line padded with an empty cell at both ends.
fn squared_distance_to_empty(solid: &[bool], n: [usize; 3]) -> Vec<i64> {
    // Larger than any squared distance in the grid, small enough not to overflow when added.
    let far = 3 * (n.iter().max().copied().unwrap_or(0) as i64 + 2).pow(2);
    let mut d: Vec<i64> = solid.iter().map(|&s| if s { far } else { 0 }).collect();
    let stride = [1, n[0], n[0] * n[1]];
    for axis in 0..3 {
        let len = n[axis];
        // The lines along `axis`: the index of their first cell.
        let starts: Vec<usize> = (0..d.len())
            .filter(|&i| (i / stride[axis]).is_multiple_of(len))
            .collect();
        let lines: Vec<Vec<i64>> = starts
            .par_iter()
            .map(|&s| {
                let mut f = Vec::with_capacity(len + 2);
                f.push(0);
                f.extend((0..len).map(|k| d[s + k * stride[axis]]));
                f.push(0);
                lower_envelope(&f)[1..=len].to_vec()
            })
            .collect();
        for (&s, line) in starts.iter().zip(&lines) {
            for (k, &v) in line.iter().enumerate() {
                d[s + k * stride[axis]] = v;
            }
        }
    }
    d
}

/// min over j of f[j] + (i − j)² for every i (the lower envelope of parabolas rooted at the
/// samples; `f` has a 0 somewhere, so every parabola that matters is finite).
fn lower_envelope(f: &[i64]) -> Vec<i64> {
    let n = f.len();
    let mut v = vec![0usize; n]; // roots of the envelope's parabolas
    let mut z = vec![0f64; n + 1]; // where each takes over
    let mut k = 0;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    let meet = |q: usize, p: usize| -> f64 {
        let (q2, p2) = ((q * q) as i64, (p * p) as i64);
        ((f[q] + q2) - (f[p] + p2)) as f64 / (2 * q as i64 - 2 * p as i64) as f64
    };
    for q in 1..n {
        let mut s = meet(q, v[k]);
        while s <= z[k] {
            k -= 1;
            s = meet(q, v[k]);
        }
        k += 1;
        v[k] = q;
        z[k] = s;
        z[k + 1] = f64::INFINITY;
    }
    let mut out = vec![0i64; n];
    k = 0;
    for (q, o) in out.iter_mut().enumerate() {
        while z[k + 1] < q as f64 {
            k += 1;
        }
        let dq = q as i64 - v[k] as i64;
        *o = dq * dq + f[v[k]];
    }
    out
}

/// Makes solid every cell not 6-connected to the grid border through empty cells.
fn fill_outside(grid: &mut Grid) -> bool {
    let mut outside = vec![false; grid.len()];
    let mut queue = VecDeque::new();
    for (i, o) in outside.iter_mut().enumerate() {
        let c = grid.cell(i);
        if !grid.solid[i] && (0..3).any(|k| c[k] == 0 || c[k] + 1 == grid.n[k]) {
            *o = true;
            queue.push_back(i);
        }
    }
    while let Some(i) = queue.pop_front() {
        for j in grid.neighbours(i) {
            if !grid.solid[j] && !outside[j] {
                outside[j] = true;
                queue.push_back(j);
            }
        }
    }
    let mut changed = false;
    for (s, o) in grid.solid.iter_mut().zip(outside) {
        if !*s && !o {
            *s = true;
            changed = true;
        }
    }
    changed
}

/// 6-connected components of the solid cells: label per cell (usize::MAX for empty) and sizes.
fn solid_components(grid: &Grid) -> (Vec<usize>, Vec<usize>) {
    let mut label = vec![usize::MAX; grid.len()];
    let mut sizes = Vec::new();
    let mut stack = Vec::new();
    for s in 0..grid.len() {
        if !grid.solid[s] || label[s] != usize::MAX {
            continue;
        }
        let l = sizes.len();
        let mut size = 0;
        label[s] = l;
        stack.push(s);
        while let Some(i) = stack.pop() {
            size += 1;
            for j in grid.neighbours(i) {
                if grid.solid[j] && label[j] == usize::MAX {
                    label[j] = l;
                    stack.push(j);
                }
            }
        }
        sizes.push(size);
    }
    (label, sizes)
}

/// Joins every solid component to the largest by shortest paths of cells; true if any added.
fn connect_components(grid: &mut Grid) -> bool {
    let mut changed = false;
    loop {
        let (label, sizes) = solid_components(grid);
        if sizes.len() <= 1 {
            return changed;
        }
        // Largest component (first on ties), grown by breadth-first search through empty cells
        // until another component is reached; the path found becomes solid.
        let main = (0..sizes.len())
            .max_by_key(|&l| (sizes[l], usize::MAX - l))
            .unwrap();
        let mut parent = vec![usize::MAX; grid.len()];
        let mut queue = VecDeque::new();
        for i in 0..grid.len() {
            if label[i] == main {
                parent[i] = i;
                queue.push_back(i);
            }
        }
        let mut hit = None;
        'bfs: while let Some(i) = queue.pop_front() {
            for j in grid.neighbours(i) {
                if parent[j] != usize::MAX {
                    continue;
                }
                parent[j] = i;
                if grid.solid[j] {
                    hit = Some(j);
                    break 'bfs;
                }
                queue.push_back(j);
            }
        }
        let Some(mut i) = hit else {
            return changed; // unreachable: the grid is connected
        };
        while label[i] != main {
            grid.solid[i] = true;
            i = parent[i];
        }
        changed = true;
    }
}

/// For each of the 256 solid patterns of a 2×2×2 block (bit dx + 2dy + 4dz): the smallest
/// superset whose solid cells and whose empty cells are each 6-connected within the block.
fn manifold_fix_table() -> &'static [u8; 256] {
    static TABLE: OnceLock<[u8; 256]> = OnceLock::new();
    TABLE.get_or_init(|| {
        let connected = |set: u32| {
            if set == 0 {
                return true;
            }
            let mut reached = 1u32 << set.trailing_zeros();
            loop {
                let mut grown = reached;
                for b in 0..8 {
                    if reached & (1 << b) != 0 {
                        for axis in [1, 2, 4] {
                            grown |= (1 << (b ^ axis)) & set;
                        }
                    }
                }
                if grown == reached {
                    return reached == set;
                }
                reached = grown;
            }
        };
        let valid = |p: u32| connected(p) && connected(!p & 0xff);
        std::array::from_fn(|p| {
            let p = p as u32;
            (p..256)
                .filter(|&q| q & p == p && valid(q))
                .min_by_key(|&q| (q.count_ones(), q))
                .unwrap() as u8
        })
    })
}

/// Adds cells until every 2×2×2 block is manifold (see [`manifold_fix_table`]); true if any.
fn fix_manifold(grid: &mut Grid) -> bool {
    let table = manifold_fix_table();
    let mut changed = false;
    loop {
        let mut swept_change = false;
        for z in 0..=grid.n[2] as isize {
            for y in 0..=grid.n[1] as isize {
                for x in 0..=grid.n[0] as isize {
                    let mut p = 0u8;
                    for b in 0..8 {
                        let c = [x - 1 + (b & 1), y - 1 + ((b >> 1) & 1), z - 1 + (b >> 2)];
                        if grid.get(c) {
                            p |= 1 << b;
                        }
                    }
                    let q = table[p as usize];
                    if q == p {
                        continue;
                    }
                    for b in 0..8 {
                        if (q ^ p) & (1 << b) != 0 {
                            let c = [x - 1 + (b & 1), y - 1 + ((b >> 1) & 1), z - 1 + (b >> 2)];
                            // Blocks with a solid cell lie PAD cells inside the grid, at first;
                            // voxel_surface rebuilds with more room if the fixes reach the border.
                            if (0..3).all(|k| c[k] >= 0 && (c[k] as usize) < grid.n[k]) {
                                let i = grid.idx(c.map(|v| v as usize));
                                grid.solid[i] = true;
                            }
                        }
                    }
                    swept_change = true;
                }
            }
        }
        if !swept_change {
            return changed;
        }
        changed = true;
        if grid.touches_border() {
            return changed; // let voxel_surface rebuild larger
        }
    }
}

/// The boundary quads between solid and empty cells, outward, each split into two triangles
/// (diagonals alternating with the parity of the corner), sharing grid vertices.
fn extract(grid: &Grid) -> TriMesh {
    let nv = [grid.n[0] + 1, grid.n[1] + 1, grid.n[2] + 1];
    let mut vid = vec![u32::MAX; nv[0] * nv[1] * nv[2]];
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    let mut vertex = |c: [usize; 3], vertices: &mut Vec<Point>| {
        let i = c[0] + nv[0] * (c[1] + nv[1] * c[2]);
        if vid[i] == u32::MAX {
            vid[i] = vertices.len() as u32;
            vertices.push(std::array::from_fn(|k| grid.lo[k] + c[k] as f64 * grid.h));
        }
        vid[i] as usize
    };
    for i in 0..grid.len() {
        if !grid.solid[i] {
            continue;
        }
        let c = grid.cell(i);
        for axis in 0..3 {
            for positive in [false, true] {
                let mut nb = c.map(|x| x as isize);
                nb[axis] += if positive { 1 } else { -1 };
                if grid.get(nb) {
                    continue;
                }
                // Quad corners c0, c0+u, c0+u+v, c0+v with e_u × e_v = e_axis: normal +axis.
                let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
                let mut c0 = c;
                if positive {
                    c0[axis] += 1;
                }
                let mut c1 = c0;
                c1[u] += 1;
                let mut c2 = c1;
                c2[v] += 1;
                let mut c3 = c0;
                c3[v] += 1;
                let mut q = [c0, c1, c2, c3].map(|x| vertex(x, &mut vertices));
                if !positive {
                    q.swap(1, 3);
                }
                if (c0[0] + c0[1] + c0[2]) & 1 == 0 {
                    faces.push([q[0], q[1], q[2]]);
                    faces.push([q[0], q[2], q[3]]);
                } else {
                    faces.push([q[0], q[1], q[3]]);
                    faces.push([q[1], q[2], q[3]]);
                }
            }
        }
    }
    TriMesh { vertices, faces }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cage::winding::point_mesh_distance;

    /// A UV sphere of radius 1 (closed, outward).
    fn sphere(rings: usize, segments: usize) -> TriMesh {
        let mut v = vec![[0.0, 0.0, 1.0]];
        for i in 1..rings {
            let t = std::f64::consts::PI * i as f64 / rings as f64;
            for j in 0..segments {
                let p = std::f64::consts::TAU * j as f64 / segments as f64;
                v.push([t.sin() * p.cos(), t.sin() * p.sin(), t.cos()]);
            }
        }
        v.push([0.0, 0.0, -1.0]);
        let id = |i: usize, j: usize| 1 + (i - 1) * segments + j % segments;
        let south = v.len() - 1;
        let mut f = Vec::new();
        for j in 0..segments {
            f.push([0, id(1, j), id(1, j + 1)]);
            f.push([south, id(rings - 1, j + 1), id(rings - 1, j)]);
        }
        for i in 1..rings - 1 {
            for j in 0..segments {
                f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
        TriMesh::new(v, f)
    }

    /// A 7×7×7 grid with the cells `solid` says solid.
    fn grid_of(solid: impl Fn([usize; 3]) -> bool) -> Grid {
        let n = [7, 7, 7];
        let mut g = Grid {
            n,
            lo: [0.0; 3],
            h: 1.0,
            solid: vec![false; 343],
        };
        for i in 0..g.len() {
            g.solid[i] = solid(g.cell(i));
        }
        g
    }

    #[test]
    fn simple_cells_are_those_whose_removal_keeps_the_topology() {
        let inside = |c: [usize; 3], lo: usize, hi: usize| (0..3).all(|k| c[k] >= lo && c[k] <= hi);
        // A solid 3×3×3 block: its centre is not simple (a cavity), a face centre and a corner
        // are (a dent).
        let block = grid_of(|c| inside(c, 2, 4));
        assert!(!is_simple(&block, block.idx([3, 3, 3])));
        assert!(is_simple(&block, block.idx([3, 3, 2])));
        assert!(is_simple(&block, block.idx([2, 2, 2])));
        // A bar: its middle cell would cut it in two, its end is simple.
        let bar = grid_of(|c| c[1] == 3 && c[2] == 3 && (1..=5).contains(&c[0]));
        assert!(!is_simple(&bar, bar.idx([3, 3, 3])));
        assert!(is_simple(&bar, bar.idx([1, 3, 3])));
        // A plate one cell thick: its centre would open a tunnel through it.
        let plate = grid_of(|c| c[2] == 3 && (1..=5).contains(&c[0]) && (1..=5).contains(&c[1]));
        assert!(!is_simple(&plate, plate.idx([3, 3, 3])));
        assert!(is_simple(&plate, plate.idx([1, 1, 3])));
        // A ring (a handle): removing any of its cells cuts the loop.
        let ring =
            grid_of(|c| c[2] == 3 && inside([c[0], c[1], 3], 2, 4) && !(c[0] == 3 && c[1] == 3));
        assert!(!is_simple(&ring, ring.idx([2, 3, 3])));
        assert!(!is_simple(&ring, ring.idx([2, 2, 3])));
        // Two cubes touching only along an edge: which connectivity counts would change the
        // answer, so a cell that joins them only in one reading is not simple.
        let cells = [[2, 2, 3], [3, 3, 3], [3, 2, 3]];
        let edge = grid_of(|c| cells.contains(&c));
        assert!(!is_simple(&edge, edge.idx([3, 2, 3])));
    }

    #[test]
    fn erosion_through_the_distance_transform_is_the_ball_scan() {
        // A deterministic pseudo-random grid, mostly solid, and the erosion by a scan of the
        // Euclidean ball it replaced.
        let n = [13, 9, 11];
        let mut x = 12345u64;
        let solid: Vec<bool> = (0..n[0] * n[1] * n[2])
            .map(|_| {
                x = x
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                !(x >> 33).is_multiple_of(10)
            })
            .collect();
        let scan = |radius: usize| -> Vec<bool> {
            let r = radius as isize;
            (0..solid.len())
                .map(|i| {
                    let c = [i % n[0], (i / n[0]) % n[1], i / (n[0] * n[1])].map(|v| v as isize);
                    (-r..=r).all(|dz| {
                        (-r..=r).all(|dy| {
                            (-r..=r).all(|dx| {
                                let q = [c[0] + dx, c[1] + dy, c[2] + dz];
                                dx * dx + dy * dy + dz * dz > r * r
                                    || ((0..3).all(|k| q[k] >= 0 && q[k] < n[k] as isize)
                                        && solid[q[0] as usize
                                            + n[0] * (q[1] as usize + n[1] * q[2] as usize)])
                            })
                        })
                    })
                })
                .collect()
        };
        for radius in 0..4 {
            let fast = erode(&solid, n, radius);
            assert_eq!(fast, scan(radius), "radius {radius}");
            if radius == 1 {
                assert!(fast.iter().any(|&s| s), "the test grid erodes to nothing");
            }
        }
        // A solid block loses exactly its outer `radius` layers (the grid's outside is empty).
        let block = vec![true; 7 * 7 * 7];
        let eroded = erode(&block, [7, 7, 7], 2);
        assert_eq!(eroded.iter().filter(|&&s| s).count(), 27);
    }

    #[test]
    fn a_reopened_closing_plugs_the_handle_and_gives_back_the_rest() {
        // A 9×9×5 grid: a square ring around a 3×3 hole through z (a handle), and a notch cut
        // into the ring's outer side. A closing fills both; reopened, only a plug of the hole
        // stays, one cell thick where the hole is narrowest.
        let n = [9, 9, 5];
        let ring = |c: [usize; 3]| {
            (1..=7).contains(&c[0]) && (1..=7).contains(&c[1]) && (1..=3).contains(&c[2])
        };
        let hole = |c: [usize; 3]| (3..=5).contains(&c[0]) && (3..=5).contains(&c[1]);
        let notch = |c: [usize; 3]| c[0] == 4 && c[1] == 1 && c[2] == 2;
        let idx = |c: [usize; 3]| c[0] + n[0] * (c[1] + n[1] * c[2]);
        let cell = |i: usize| [i % n[0], (i / n[0]) % n[1], i / (n[0] * n[1])];
        let len = n[0] * n[1] * n[2];
        let plain: Vec<bool> = (0..len)
            .map(|i| ring(cell(i)) && !hole(cell(i)) && !notch(cell(i)))
            .collect();
        let mut grid = Grid {
            n,
            lo: [0.0; 3],
            h: 1.0,
            solid: (0..len).map(|i| ring(cell(i))).collect(),
        };
        // The hole narrows in its middle layer: the depth is largest at the ends.
        let depth = |i: usize| 1.0 + (cell(i)[2] as f64 - 2.0).abs();
        let cut = carve_simple(&mut grid, |i| !plain[i], depth);
        let left: Vec<[usize; 3]> = (0..len)
            .filter(|&i| grid.solid[i] && !plain[i])
            .map(cell)
            .collect();
        assert!(left.iter().all(|&c| hole(c) && c[2] == 2), "{left:?}");
        assert_eq!(left.len(), 9, "{left:?}");
        assert!(!grid.solid[idx([4, 1, 2])], "the notch is open again");
        assert_eq!(cut.len(), 9 + 9 + 1);
        // The closed solid had genus 0, and so has the reopened one.
        let surface = extract(&grid);
        let euler = surface.vertices.len() as i64 - surface.faces.len() as i64 / 2;
        assert_eq!(euler, 2, "genus 0");
    }

    #[test]
    fn a_vertex_collapsed_away_leaves_a_cage_that_keeps_every_guarantee() {
        // Untightened and fine, so that the cage has room to give up vertices.
        let m = sphere(16, 32);
        let params = HullParams {
            voxels: Voxels::Fine {
                start_cells: FINE_START_CELLS,
            },
            ..HullParams::default()
        };
        let HullOutcome::Cage(cage) = hull(&m, 150, 0.05, &params, &[]).unwrap() else {
            panic!("no genus limit, no separation");
        };
        let clearance = 0.05 * 2.0 * 3f64.sqrt();
        let guards = surface_samples(&m, clearance);
        let grid = PointGrid::new(guards.clone(), vec![clearance; guards.len()], clearance);
        let (out, removed) = collapse_vertices(cage.clone(), &[0, 7], &grid, clearance);
        assert_eq!(removed, 2);
        assert_eq!(out.vertices.len(), cage.vertices.len() - 2);
        assert_eq!(out.faces.len(), cage.faces.len() - 4);
        verify(&m, &out, &vec![clearance; m.vertices.len()], true).unwrap();
        // Nothing asked, nothing changed (but the rounding of the shift to the cage's centre).
        let (same, none) = collapse_vertices(cage.clone(), &[], &grid, clearance);
        assert_eq!(none, 0);
        assert_eq!(same.faces, cage.faces);
        let moved = (same.vertices.iter().zip(&cage.vertices))
            .map(|(a, b)| norm(sub(*a, *b)))
            .fold(0.0, f64::max);
        assert!(moved < 1e-12, "{moved}");
    }

    #[test]
    fn closings_that_round_to_the_same_voxels_build_the_same_cage() {
        // Two spheres 0.5 apart at offset 0.004 on the coarse grid: the voxels (about 0.1) are
        // five offsets (0.02) wide, so closings of 1, 2 and 4 offsets are all one voxel and
        // leave the gap open, while 8 offsets are two voxels and fill it.
        let one = sphere(12, 24);
        let shift = |dx: f64| one.vertices.iter().map(move |p| [p[0] + dx, p[1], p[2]]);
        let n = one.vertices.len();
        let m = TriMesh::new(
            shift(-1.25).chain(shift(1.25)).collect(),
            one.faces
                .iter()
                .copied()
                .chain(one.faces.iter().map(|t| t.map(|v| v + n)))
                .collect(),
        );
        let params = |closing: f64| HullParams {
            tighten: true,
            closing: Closing::of(closing, false),
            max_genus: Some(0),
            ..HullParams::default()
        };
        let offset = 0.004;
        let built: Vec<(usize, TriMesh)> = [1.0, 2.0, 4.0, 8.0]
            .iter()
            .map(|&r| {
                let cells = first_grid_closing_cells(&m, offset, &params(r));
                match hull(&m, 100, offset, &params(r), &[]).unwrap() {
                    HullOutcome::Cage(cage) => (cells, cage),
                    other => panic!("closing {r}: {other:?}"),
                }
            })
            .collect();
        let cells: Vec<usize> = built.iter().map(|b| b.0).collect();
        assert_eq!(cells, [1, 1, 1, 2]);
        for b in &built[1..3] {
            assert_eq!(b.1.vertices, built[0].1.vertices);
            assert_eq!(b.1.faces, built[0].1.faces);
        }
        assert_ne!(built[3].1.vertices, built[0].1.vertices);
    }

    #[test]
    fn offset_surface_planes_are_tangent_to_the_level_set() {
        let m = sphere(24, 48);
        let tree = TriangleTree::new(&m);
        let scaled = |s: f64| {
            let c = sphere(6, 12);
            TriMesh::new(
                c.vertices.iter().map(|p| p.map(|x| s * x)).collect(),
                c.faces,
            )
        };
        // Outside the mesh: the normal is radial and the plane lies `level` beyond the sphere
        // (whose facets are within 1 - cos(π/24) = 0.0086 of the unit sphere).
        let outside = scaled(1.3);
        let planes = offset_surface_planes(&outside, &tree, 0.05);
        assert_eq!(planes.len(), outside.faces.len());
        for (t, (n, d)) in outside.faces.iter().zip(&planes) {
            let c: Point = std::array::from_fn(|k| {
                t.iter().map(|&v| outside.vertices[v][k]).sum::<f64>() / 3.0
            });
            assert!((norm(*n) - 1.0).abs() < 1e-12);
            assert!(dot(*n, c) / norm(c) > 0.995, "normal {n:?} at {c:?}");
            assert!(-d > 1.05 - 0.01 && -d < 1.05 + 1e-9, "plane at {}", -d);
        }
        // Inside the mesh (nearest point ahead of the face): the face's own normal, `level`
        // beyond the nearest point.
        let inside = scaled(0.5);
        for (t, (n, d)) in inside
            .faces
            .iter()
            .zip(offset_surface_planes(&inside, &tree, 0.05))
        {
            let [a, b, c] = t.map(|v| inside.vertices[v]);
            let f = cross(sub(b, a), sub(c, a));
            assert!(dot(n, f) / norm(f) > 1.0 - 1e-12);
            let centroid: Point = std::array::from_fn(|k| (a[k] + b[k] + c[k]) / 3.0);
            let (_, q) = tree.nearest(centroid).unwrap();
            assert!((-d - dot(n, q) - 0.05).abs() < 1e-12);
        }
    }

    #[test]
    fn following_the_offset_surface_brings_a_tight_cage_nearer_the_mesh() {
        // Offset 0.002 of the diagonal (0.0069) on a 60-cell grid: voxels of 0.034, whose
        // margin (0.029) is four offsets. The staircase's own quadrics keep the cage out there
        // (measured: cage vertices 0.0214 from the mesh on average, against 0.0168).
        let m = sphere(24, 48);
        let params = |follow: bool| HullParams {
            tighten: true,
            follow_offset_surface: follow.then_some(PLANE_LIFT_CELLS),
            voxels: Voxels::Fine { start_cells: 60 },
            ..HullParams::default()
        };
        let offset = 0.002;
        let clearance = offset * 2.0 * 3f64.sqrt();
        let (_, h, _) = first_grid(&m, offset, &params(true)).unwrap();
        assert!(HALF_CELL_DIAGONAL * h > 3.0 * clearance, "h {h}");
        let mean_distance = |c: &TriMesh| {
            c.vertices
                .iter()
                .map(|&p| point_mesh_distance(&m.vertices, &m.faces, p))
                .sum::<f64>()
                / c.vertices.len() as f64
        };
        let [staircase, follows] = [false, true].map(|follow| {
            match hull(&m, 400, offset, &params(follow), &[]).unwrap() {
                HullOutcome::Cage(cage) => cage,
                other => panic!("{other:?}"),
            }
        });
        let (a, b) = (mean_distance(&staircase), mean_distance(&follows));
        eprintln!("cage vertices from the mesh: {a:.4} on the staircase, {b:.4} following");
        assert_eq!(follows.vertices.len(), 400);
        assert!(b < 0.8 * a, "{b} vs {a}");
        assert!(b >= clearance);
        verify(&m, &follows, &vec![clearance; m.vertices.len()], true).unwrap();
    }

    #[test]
    fn weights_keep_cage_vertices_where_they_are_heavy() {
        let m = sphere(24, 48);
        let params = HullParams {
            tighten: true,
            follow_offset_surface: None,
            measured_after: false,
            voxels: Voxels::Fine {
                start_cells: FINE_START_CELLS,
            },
            closing: Closing::None,
            max_genus: None,
        };
        let unwrap = |o: HullOutcome| match o {
            HullOutcome::Cage(cage) => cage,
            _ => panic!("no genus limit was given, no separation asked for"),
        };
        let side = |c: &TriMesh| {
            let east = c.vertices.iter().filter(|p| p[0] > 0.1).count();
            let west = c.vertices.iter().filter(|p| p[0] < -0.1).count();
            (east, west)
        };
        let plain = unwrap(hull(&m, 60, 0.05, &params, &[]).unwrap());
        let weight: Vec<f64> = m
            .vertices
            .iter()
            .map(|p| if p[0] > 0.0 { 50.0 } else { 1.0 })
            .collect();
        let heavy = unwrap(hull(&m, 60, 0.05, &params, &weight).unwrap());
        let (pe, pw) = side(&plain);
        let (he, hw) = side(&heavy);
        assert!(
            (pe as f64) < 1.1 * pw as f64 && (pw as f64) < 1.1 * pe as f64,
            "unweighted: {pe} east, {pw} west"
        );
        eprintln!("unweighted: {pe} east, {pw} west; weighted: {he} east, {hw} west");
        assert!(
            he as f64 > 1.25 * hw as f64,
            "weighted: {he} east, {hw} west"
        );
        // Same guarantees: every mesh vertex inside with the clearance.
        let diag = 2.0 * 3f64.sqrt();
        let w = winding_numbers(&heavy.vertices, &heavy.faces, &m.vertices);
        assert!(w.iter().all(|&w| w > 0.99));
        assert!(
            m.vertices
                .iter()
                .all(|&p| point_mesh_distance(&heavy.vertices, &heavy.faces, p)
                    >= 0.05 * diag * 0.999)
        );
    }
}
