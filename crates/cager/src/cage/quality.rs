//! Cage quality: every measurement of a cage around a mesh ([`cage_quality`]), the checks a
//! generated cage must pass ([`CageQuality::failures`]) and the refusal that names them. The
//! generator ranks its candidates with these same measurements.

use std::time::Instant;

use faer::Mat;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::aabb::TriangleTree;
use super::check::{prepare_cage, signed_volume, smallest_angle_deg, triangle_area};
use super::decimate::triangles_clash;
use super::options::CageOptions;
use super::winding::winding_numbers;
use crate::coords::{CageCoordinates, Coordinates};
use crate::geom::{norm, sub};
use crate::mesh::bounding_box;
use crate::{Error, Point, Result, TriMesh};

/// Every measurement of a cage around a mesh. Lengths are fractions of the mesh's bounding-box
/// diagonal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CageQuality {
    /// Cage vertices #C.
    pub vertices: usize,
    /// Vertices asked for (0 when an existing cage is measured).
    pub requested_vertices: usize,
    /// Cage triangles.
    pub faces: usize,
    /// Closed, 2-manifold, one component, consistently oriented ([`prepare_cage`] passed).
    pub closed_manifold: bool,
    /// The faces point outward (positive enclosed volume as given).
    pub outward: bool,
    /// Genus from the Euler characteristic, 1 − χ/2.
    pub genus: usize,
    /// Pairs of faces that intersect other than at shared vertices or edges.
    pub self_intersections: usize,
    /// Smallest interior angle of any face, in degrees.
    pub min_angle_deg: f64,
    /// Smallest generalized winding number of a mesh vertex (≈ 1 when all are inside).
    pub min_winding_number: f64,
    /// Mesh vertices with winding number below ½ (outside).
    pub vertices_outside: usize,
    /// Smallest distance from a mesh vertex to the cage surface.
    pub clearance: f64,
    /// Offset asked for (0 when an existing cage is measured).
    pub offset: f64,
    /// Mean distance from the cage surface to the mesh surface (area-weighted samples).
    pub mean_distance: f64,
    /// Largest such distance (over the samples).
    pub max_distance: f64,
    /// Cage volume over mesh volume, for closed meshes (1 would be a perfect fit); `None` when
    /// the mesh encloses no volume of its own.
    pub volume_ratio: Option<f64>,
    /// Smallest column norm of Φ (mesh vertices × cage vertices) over the median column norm.
    pub min_column_ratio: f64,
    /// The cage vertex with that column.
    pub min_column_vertex: usize,
    /// How the cage was made: `"voxel offset + checked decimation"`, `"offset box"`, or
    /// `"measured"` for an existing cage.
    #[serde(default)]
    pub method: String,
    /// For a cage built for an animation ([`super::generate_cage_for_animation`]): the RMS error of its
    /// trial fit over the frames given, in % of the diagonal.
    #[serde(default)]
    pub trial_fit_rms: Option<f64>,
    /// Seconds spent building the cage (0 when measured only).
    pub seconds_build: f64,
    /// Seconds spent measuring it.
    pub seconds_check: f64,
}

impl CageQuality {
    /// The checks of `options` this cage fails, one sentence each (empty if it passes).
    pub fn failures(&self, options: &CageOptions) -> Vec<String> {
        let mut f = Vec::new();
        if !self.closed_manifold {
            f.push("not a closed, connected, consistently oriented 2-manifold".into());
        }
        if !self.outward {
            f.push("faces point inward".into());
        }
        if self.genus > options.max_genus {
            f.push(format!(
                "genus {} > {} allowed (the shape has handles wider than the offset: allow them \
                 with a larger genus, or close them with a larger offset)",
                self.genus, options.max_genus
            ));
        }
        if self.self_intersections > 0 {
            f.push(format!(
                "{} pairs of intersecting faces",
                self.self_intersections
            ));
        }
        if self.min_angle_deg < options.min_angle_deg {
            f.push(format!(
                "smallest angle {:.2}° < {}°",
                self.min_angle_deg, options.min_angle_deg
            ));
        }
        if self.vertices_outside > 0 || self.min_winding_number < 0.99 {
            f.push(format!(
                "{} mesh vertices outside (smallest winding number {:.4}, expected about 1)",
                self.vertices_outside, self.min_winding_number
            ));
        }
        if self.offset > 0.0 && self.clearance < options.min_clearance * self.offset {
            f.push(format!(
                "clearance {:.5} of the diagonal < {} × offset {}",
                self.clearance, options.min_clearance, self.offset
            ));
        }
        if self.requested_vertices > 0 {
            let rel = (self.vertices as f64 / self.requested_vertices as f64 - 1.0).abs();
            if rel > options.vertex_tolerance {
                f.push(format!(
                    "{} vertices for {} asked (more than {:.0} % off: the enclosure constraints \
                     stopped the decimation; try more vertices or a larger offset)",
                    self.vertices,
                    self.requested_vertices,
                    100.0 * options.vertex_tolerance
                ));
            }
        }
        if self.min_column_ratio < options.min_column_ratio {
            f.push(format!(
                "cage vertex {} is barely seen by the mesh: its column of Φ has {:.2e} of the \
                 median norm (< {}), which makes Φ ill-conditioned (such a vertex sits in a \
                 narrow gap between parts or a cluster: a larger offset or fewer cage vertices \
                 usually avoids it)",
                self.min_column_vertex, self.min_column_ratio, options.min_column_ratio
            ));
        }
        f
    }
}

/// The cage, or an error naming every check of `options` it fails.
pub(crate) fn accept(
    cage: TriMesh,
    quality: CageQuality,
    options: &CageOptions,
) -> Result<(TriMesh, CageQuality)> {
    let failures = quality.failures(options);
    if !failures.is_empty() {
        return Err(Error::CageRefused {
            quality: Box::new(quality),
            offset: options.offset,
            failures,
        });
    }
    Ok((cage, quality))
}

/// Measures a cage around a mesh: topology, orientation, self-intersections, angles, enclosure,
/// clearance, distance to the mesh, volume and Φ's smallest column.
///
/// Inputs:
///   mesh  #V by 3 vertices, #F by 3 triangles (open or closed)
///   cage  #C by 3 vertices, #CF by 3 triangles, as it will be used (not flipped here)
/// Output: a [`CageQuality`] with `requested_vertices`, `offset` and `seconds_build` 0.
/// Errors: [`Error::Invalid`] if the mesh is empty or either has bad indices or coordinates.
///   A cage that is not a closed manifold is measured as far as that makes sense (its Φ column
///   ratio is then 0).
pub fn cage_quality(mesh: &TriMesh, cage: &TriMesh) -> Result<CageQuality> {
    cage_quality_with(mesh, cage, Coordinates::MeanValue)
}

/// [`cage_quality`] with Φ's smallest column measured for the cage coordinates `coords`.
pub fn cage_quality_with(
    mesh: &TriMesh,
    cage: &TriMesh,
    coords: Coordinates,
) -> Result<CageQuality> {
    Ok(measure_cage(mesh, cage, coords)?.0)
}

/// [`cage_quality`], and Φ of the mesh's vertices when the cage is a closed manifold (the
/// column check computes it; the generator's trial fits use it again).
pub(crate) fn measure_cage(
    mesh: &TriMesh,
    cage: &TriMesh,
    coords: Coordinates,
) -> Result<(CageQuality, Option<Mat<f64>>)> {
    let t0 = Instant::now();
    mesh.validate_indices("mesh")?;
    cage.validate_indices("cage")?;
    let (lo, hi) = bounding_box(&mesh.vertices)
        .ok_or_else(|| Error::Invalid("cage quality: the mesh has no vertices".into()))?;
    let diag = norm(sub(hi, lo));
    let prepared = prepare_cage(cage.clone(), "measured");
    let (closed_manifold, outward) = match &prepared {
        Ok((_, r)) => (true, !r.flipped),
        Err(_) => (false, signed_volume(&cage.vertices, &cage.faces) > 0.0),
    };
    let euler =
        cage.vertices.len() as i64 - (3 * cage.faces.len() as i64) / 2 + cage.faces.len() as i64;
    let genus = ((2 - euler) / 2).max(0) as usize;
    let min_angle_deg = smallest_angle_deg(cage);
    let self_intersections = self_intersections(cage);

    // Enclosure, with the faces as given (an inward cage gives winding numbers ≈ −1).
    let w = winding_numbers(&cage.vertices, &cage.faces, &mesh.vertices);
    let min_winding_number = w.iter().copied().fold(f64::INFINITY, f64::min);
    let vertices_outside = w.iter().filter(|&&w| w < 0.5).count();
    // The same closest-point arithmetic as a scan of every face, through a tree.
    let cage_tree = TriangleTree::new(cage);
    let clearance = mesh
        .vertices
        .par_iter()
        .map(|&p| cage_tree.distance(p))
        .reduce(|| f64::INFINITY, f64::min)
        / diag;

    // Cage → mesh distance on area-weighted samples of the cage (about diag/64 apart).
    let tree = TriangleTree::new(mesh);
    let samples = area_samples(cage, diag / 64.0);
    let dist: Vec<(f64, f64)> = samples
        .par_iter()
        .map(|&(p, a)| (tree.distance(p), a))
        .collect();
    let area: f64 = dist.iter().map(|d| d.1).sum();
    let mean_distance =
        dist.iter().map(|d| d.0 * d.1).sum::<f64>() / area.max(f64::MIN_POSITIVE) / diag;
    let max_distance = dist.iter().map(|d| d.0).fold(0.0, f64::max) / diag;

    let mesh_volume = signed_volume(&mesh.vertices, &mesh.faces);
    let cage_volume = signed_volume(&cage.vertices, &cage.faces).abs();
    let volume_ratio =
        (is_closed(mesh) && mesh_volume > 1e-9 * diag.powi(3)).then(|| cage_volume / mesh_volume);

    let phi = if closed_manifold {
        Some(coords.compute(&cage.vertices, &cage.faces, &mesh.vertices)?)
    } else {
        None
    };
    let (min_column_ratio, min_column_vertex) = phi.as_ref().map_or((0.0, 0), column_ratio);
    let quality = CageQuality {
        vertices: cage.vertices.len(),
        requested_vertices: 0,
        faces: cage.faces.len(),
        closed_manifold,
        outward,
        genus,
        self_intersections,
        min_angle_deg,
        min_winding_number,
        vertices_outside,
        clearance,
        offset: 0.0,
        mean_distance,
        max_distance,
        volume_ratio,
        min_column_ratio,
        min_column_vertex,
        method: "measured".into(),
        trial_fit_rms: None,
        seconds_build: 0.0,
        seconds_check: t0.elapsed().as_secs_f64(),
    };
    Ok((quality, phi))
}

/// Smallest column norm of Φ over the median one, and its column.
pub(crate) fn column_ratio(phi: &Mat<f64>) -> (f64, usize) {
    let m = phi.ncols();
    let norms: Vec<f64> = (0..m)
        .into_par_iter()
        .map(|j| {
            (0..phi.nrows())
                .map(|i| phi[(i, j)] * phi[(i, j)])
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    let mut sorted = norms.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[m / 2];
    let (j, &min) = norms
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("a cage has vertices");
    (if median > 0.0 { min / median } else { 0.0 }, j)
}

/// True if every edge of the mesh lies in exactly two faces.
fn is_closed(mesh: &TriMesh) -> bool {
    let mut edges: Vec<(usize, usize)> = mesh
        .faces
        .iter()
        .flat_map(|t| (0..3).map(move |k| (t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3]))))
        .collect();
    edges.sort_unstable();
    let mut i = 0;
    while i < edges.len() {
        let mut j = i;
        while j < edges.len() && edges[j] == edges[i] {
            j += 1;
        }
        if j - i != 2 {
            return false;
        }
        i = j;
    }
    !edges.is_empty()
}

/// Pairs of faces that intersect other than at what they share (sweep over x-sorted boxes).
pub(crate) fn self_intersections(cage: &TriMesh) -> usize {
    let tris: Vec<[Point; 3]> = cage
        .faces
        .iter()
        .map(|t| t.map(|v| cage.vertices[v]))
        .collect();
    let boxes: Vec<(Point, Point)> = tris
        .iter()
        .map(|t| bounding_box(t).expect("three points"))
        .collect();
    let mut order: Vec<usize> = (0..tris.len()).collect();
    order.sort_by(|&a, &b| boxes[a].0[0].total_cmp(&boxes[b].0[0]));
    (0..order.len())
        .into_par_iter()
        .map(|oi| {
            let i = order[oi];
            let mut n = 0;
            for &j in &order[oi + 1..] {
                if boxes[j].0[0] > boxes[i].1[0] {
                    break;
                }
                let overlap = (1..3)
                    .all(|k| boxes[i].0[k] <= boxes[j].1[k] && boxes[j].0[k] <= boxes[i].1[k]);
                if overlap && triangles_clash(&cage.faces[i], &tris[i], &cage.faces[j], &tris[j]) {
                    n += 1;
                }
            }
            n
        })
        .sum()
}

/// Points on each face at spacing about `spacing` (centroids of a regular subdivision), with the
/// area each stands for.
fn area_samples(cage: &TriMesh, spacing: f64) -> Vec<(Point, f64)> {
    let mut out = Vec::new();
    for t in &cage.faces {
        let [a, b, c] = t.map(|v| cage.vertices[v]);
        let longest = norm(sub(b, a)).max(norm(sub(c, b))).max(norm(sub(a, c)));
        let k = ((longest / spacing).ceil() as usize).clamp(1, 64);
        let w = triangle_area(a, b, c) / (k * k) as f64;
        let at = |u: f64, v: f64| -> Point {
            std::array::from_fn(|d| a[d] + u * (b[d] - a[d]) + v * (c[d] - a[d]))
        };
        let kf = k as f64;
        for i in 0..k {
            for j in 0..k - i {
                out.push((
                    at((i as f64 + 1.0 / 3.0) / kf, (j as f64 + 1.0 / 3.0) / kf),
                    w,
                ));
                if i + j + 2 <= k {
                    out.push((
                        at((i as f64 + 2.0 / 3.0) / kf, (j as f64 + 2.0 / 3.0) / kf),
                        w,
                    ));
                }
            }
        }
    }
    out
}
