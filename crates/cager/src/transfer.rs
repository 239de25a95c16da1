//! Motion transfer: any mesh placed inside the rest cage follows the fitted cage sequence.
//!
//! The target gets its own coordinates Φ_T w.r.t. the rest cage, once; frame k is then the one
//! product Φ_T C_k. The target needs no correspondence with the rest mesh: any connectivity, open
//! or closed, several pieces, even a point cloud. Points outside the rest cage still get
//! (extrapolated) mean value coordinates, so they are reported rather than refused unless asked.

use std::path::Path;
use std::time::Instant;

use faer::Mat;
use serde::{Deserialize, Serialize};

use crate::cage::{vertices_outside, OutsideReport};
use crate::container::CagerFile;
use crate::coords::{CageCoordinates, Coordinates};
use crate::fit::apply_cage;
use crate::geom::{norm, sub};
use crate::io::write_mesh;
use crate::mesh::{bounding_box, bounding_box_diagonal};
use crate::{Error, Point, Result, TriMesh};

/// How the target is placed and checked.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct TransferOptions {
    /// Move and scale the target so that its bounding box fits the rest mesh's (see
    /// [`fit_bounding_box`]) before computing its coordinates.
    pub align: bool,
    /// Refuse a target with vertices outside the rest cage instead of reporting them.
    pub strict: bool,
}

/// A similarity without rotation: p ↦ scale · p + translation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Similarity {
    pub scale: f64,
    pub translation: Point,
}

impl Similarity {
    /// The identity map.
    pub const IDENTITY: Similarity = Similarity {
        scale: 1.0,
        translation: [0.0; 3],
    };

    /// The image of `p`.
    pub fn apply(&self, p: Point) -> Point {
        [
            self.scale * p[0] + self.translation[0],
            self.scale * p[1] + self.translation[1],
            self.scale * p[2] + self.translation[2],
        ]
    }
}

/// The similarity that puts the bounding box of `source` inside that of `reference`: centres
/// coincide and the uniform scale is the smallest ratio of extents over the axes, so the scaled
/// box touches the reference box on its tightest axis and stays inside it on the others.
///
/// * `source`     #S by 3 points (e.g. the target mesh vertices)
/// * `reference`  #R by 3 points (e.g. the rest mesh vertices)
///
/// Axes where the source is flat are ignored. Errors if either set is empty or `source` is a
/// single point (no scale can be fitted).
pub fn fit_bounding_box(source: &[Point], reference: &[Point]) -> Result<Similarity> {
    let (slo, shi) = bounding_box(source)
        .ok_or_else(|| Error::Invalid("cannot align a target without vertices".into()))?;
    let (rlo, rhi) = bounding_box(reference)
        .ok_or_else(|| Error::Invalid("cannot align to a rest mesh without vertices".into()))?;
    let s_ext = sub(shi, slo);
    let r_ext = sub(rhi, rlo);
    let tol = 1e-12 * norm(s_ext).max(f64::MIN_POSITIVE);
    let scale = (0..3)
        .filter(|&k| s_ext[k] > tol)
        .map(|k| r_ext[k] / s_ext[k])
        .fold(f64::INFINITY, f64::min);
    if !scale.is_finite() || scale <= 0.0 {
        return Err(Error::Invalid(
            "cannot align the target: its bounding box (or the rest mesh's) has no extent".into(),
        ));
    }
    let centre = |lo: Point, hi: Point| {
        [
            0.5 * (lo[0] + hi[0]),
            0.5 * (lo[1] + hi[1]),
            0.5 * (lo[2] + hi[2]),
        ]
    };
    let (sc, rc) = (centre(slo, shi), centre(rlo, rhi));
    Ok(Similarity {
        scale,
        translation: [
            rc[0] - scale * sc[0],
            rc[1] - scale * sc[1],
            rc[2] - scale * sc[2],
        ],
    })
}

/// A target mesh bound to a rest cage: its placed positions and its coordinates.
#[derive(Clone, Debug)]
pub struct Transfer {
    /// The target as driven: #T vertices (after alignment, if any) and its own faces.
    pub mesh: TriMesh,
    /// Φ_T, #T by m cage coordinates w.r.t. the rest cage (Φ_T · C_rest = `mesh.vertices` for
    /// linearly precise coordinates).
    pub phi: Mat<f64>,
    /// The similarity applied to the target's file positions (`None` without `align`).
    pub alignment: Option<Similarity>,
    /// Target vertices outside the rest cage (winding number < ½), distance in model units.
    pub outside: OutsideReport,
}

impl Transfer {
    /// Places `target` in the rest cage and computes its mean value coordinates.
    ///
    /// * `rest_mesh`  the rest mesh of the sequence (only its bounding box is used, for `align`)
    /// * `rest_cage`  closed, outward rest cage, m vertices
    /// * `target`     #T ≥ 1 vertices, any faces (indices checked)
    ///
    /// Errors on a target without vertices, a bad face index, a non-finite coordinate, and, with
    /// `strict`, on any target vertex outside the rest cage (the message gives count and distance).
    pub fn new(
        rest_mesh: &TriMesh,
        rest_cage: &TriMesh,
        target: TriMesh,
        options: &TransferOptions,
    ) -> Result<Transfer> {
        Transfer::with_coords(
            rest_mesh,
            rest_cage,
            target,
            options,
            Coordinates::MeanValue,
        )
    }

    /// As [`Transfer::new`] with the cage coordinates `coords` (those of the `.cager` file whose
    /// cages will drive the target).
    pub fn with_coords(
        rest_mesh: &TriMesh,
        rest_cage: &TriMesh,
        mut target: TriMesh,
        options: &TransferOptions,
        coords: Coordinates,
    ) -> Result<Transfer> {
        if target.vertices.is_empty() {
            return Err(Error::Invalid(
                "the target mesh has no vertices: nothing to transfer the motion to".into(),
            ));
        }
        target.validate_indices("target mesh")?;
        let alignment = if options.align {
            let s = fit_bounding_box(&target.vertices, &rest_mesh.vertices)?;
            for p in &mut target.vertices {
                *p = s.apply(*p);
            }
            Some(s)
        } else {
            None
        };
        let outside = vertices_outside(rest_cage, &target.vertices);
        if options.strict && outside.count > 0 {
            let diag = bounding_box_diagonal(&rest_mesh.vertices).max(f64::MIN_POSITIVE);
            return Err(Error::Invalid(format!(
                "{} of the {} target vertices lie outside the rest cage (worst: vertex {}, {:.4} \
                 from the cage = {:.3} % of the rest diagonal); drop --strict to transfer anyway{}",
                outside.count,
                target.vertices.len(),
                outside.worst_vertex.unwrap_or(0),
                outside.worst_distance,
                100.0 * outside.worst_distance / diag,
                if options.align {
                    ""
                } else {
                    ", or try --align"
                }
            )));
        }
        let phi = coords.compute(&rest_cage.vertices, &rest_cage.faces, &target.vertices)?;
        Ok(Transfer {
            mesh: target,
            phi,
            alignment,
            outside,
        })
    }

    /// The target driven by one cage: Φ_T · `cage` (#T by 3). Errors if `cage` does not have the
    /// rest cage's m vertices.
    pub fn frame(&self, cage: &[Point]) -> Result<Vec<Point>> {
        if cage.len() != self.phi.ncols() {
            return Err(Error::Invalid(format!(
                "a cage of {} vertices cannot drive coordinates of a {}-vertex cage",
                cage.len(),
                self.phi.ncols()
            )));
        }
        Ok(apply_cage(self.phi.as_ref(), cage))
    }
}

/// Edge-length ratios |e_deformed| / |e_rest| over the unique edges of `faces` (edges of zero
/// rest length skipped): how much a deformation stretches (> 1) or squashes (< 1).
///
/// * `rest`      #V by 3 rest positions
/// * `deformed`  #V by 3 deformed positions
/// * `faces`     #F by 3 triangles
///
/// Returns the extremes and the 1st / 99th percentiles (which ignore the few sliver edges that
/// dominate the extremes), or `None` if there is no edge of positive rest length. A NaN position
/// makes every field NaN.
pub fn edge_stretch(rest: &[Point], deformed: &[Point], faces: &[[usize; 3]]) -> Option<Stretch> {
    let mut r: Vec<f64> = unique_edges(faces)
        .into_iter()
        .filter_map(|(i, j)| {
            let l0 = norm(sub(rest[i], rest[j]));
            (l0 > 0.0).then(|| norm(sub(deformed[i], deformed[j])) / l0)
        })
        .collect();
    if r.is_empty() {
        return None;
    }
    if r.iter().any(|x| x.is_nan()) {
        let nan = f64::NAN;
        return Some(Stretch {
            min: nan,
            p01: nan,
            p99: nan,
            max: nan,
        });
    }
    r.sort_unstable_by(f64::total_cmp);
    let at = |q: f64| r[((r.len() - 1) as f64 * q).round() as usize];
    Some(Stretch {
        min: r[0],
        p01: at(0.01),
        p99: at(0.99),
        max: r[r.len() - 1],
    })
}

/// Edge-length ratios (see [`edge_stretch`]); over several frames, the extremes of each field
/// (`p01` the smallest 1st percentile of any frame, `p99` the largest 99th percentile).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stretch {
    pub min: f64,
    pub p01: f64,
    pub p99: f64,
    pub max: f64,
}

impl Stretch {
    /// The range covering both (NaN-propagating).
    pub fn merge(self, o: Stretch) -> Stretch {
        let lo = |a: f64, b: f64| {
            if a.is_nan() || b.is_nan() {
                f64::NAN
            } else {
                a.min(b)
            }
        };
        let hi = |a: f64, b: f64| {
            if a.is_nan() || b.is_nan() {
                f64::NAN
            } else {
                a.max(b)
            }
        };
        Stretch {
            min: lo(self.min, o.min),
            p01: lo(self.p01, o.p01),
            p99: hi(self.p99, o.p99),
            max: hi(self.max, o.max),
        }
    }
}

/// Unique undirected edges (i < j) of a triangle list, sorted.
pub(crate) fn unique_edges(faces: &[[usize; 3]]) -> Vec<(usize, usize)> {
    let mut e: Vec<(usize, usize)> = faces
        .iter()
        .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
        .filter(|(a, b)| a != b)
        .map(|(a, b)| (a.min(b), a.max(b)))
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

/// What [`transfer_to_dir`] did.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct TransferReport {
    pub target_vertices: usize,
    pub target_faces: usize,
    pub frames: usize,
    /// The similarity applied with `align`.
    pub alignment: Option<Similarity>,
    /// Target vertices outside the rest cage; `worst_distance` in model units.
    pub outside: OutsideReport,
    /// `outside.worst_distance` as a percentage of the rest mesh's bounding-box diagonal.
    pub outside_distance_percent: f64,
    /// Edge-length ratios frame / placed target over all frames (`None` without edges).
    pub stretch: Option<Stretch>,
    /// Seconds spent computing the coordinates, and producing and writing the frames.
    pub seconds_coordinates: f64,
    pub seconds_frames: f64,
}

/// Drives `target` with every cage of `file` and writes one mesh per frame, named
/// `<frame name>.<ext>` in `out_dir` (created if missing), each file atomically.
///
/// * `file`      a `.cager` sequence (rest mesh, rest cage, F cages of m vertices)
/// * `target`    the mesh to animate, #T ≥ 1 vertices, any faces
/// * `ext`       `obj`, `off`, `ply` (optionally with `.gz`)
/// * `progress`  called with (frames done, F) as frames are written
///
/// Frames are streamed: a few at a time are computed and written, so memory does not grow with F.
/// Errors as [`Transfer::new`] does, on an unknown extension, on a frame with a non-finite
/// position (a broken cage sequence), and on any write failure.
pub fn transfer_to_dir(
    file: &CagerFile,
    target: TriMesh,
    options: &TransferOptions,
    out_dir: &Path,
    ext: &str,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<TransferReport> {
    check_extension(ext)?;
    let h = &file.header;
    let t0 = Instant::now();
    let coords = h.coords()?;
    let transfer = Transfer::with_coords(&h.rest_mesh, &h.rest_cage, target, options, coords)?;
    let seconds_coordinates = t0.elapsed().as_secs_f64();
    let t1 = Instant::now();
    std::fs::create_dir_all(out_dir).map_err(|e| Error::io(out_dir, e))?;
    let frames = file.frame_count();
    let rest = &transfer.mesh.vertices;
    let faces = &transfer.mesh.faces;
    let mut stretch: Option<Stretch> = None;
    let chunk = 2 * rayon::current_num_threads().max(1);
    let mut done = 0;
    for start in (0..frames).step_by(chunk) {
        let end = (start + chunk).min(frames);
        let results = crate::par_map_in_order(start..end, |k| {
            let x = transfer.frame(&file.cage_f64(k))?;
            let bad = x
                .iter()
                .filter(|p| !p.iter().all(|c| c.is_finite()))
                .count();
            if bad > 0 {
                return Err(Error::Numerical(format!(
                    "frame {k} ({}): {bad} transferred vertices are not finite: the cage \
                         sequence is broken",
                    h.frame_names[k]
                )));
            }
            let s = edge_stretch(rest, &x, faces);
            let name = format!("{}.{ext}", h.frame_names[k]);
            write_mesh(&out_dir.join(name), &TriMesh::new(x, faces.clone()))?;
            Ok(s)
        })?;
        for s in results {
            stretch = match (stretch, s) {
                (Some(a), Some(b)) => Some(a.merge(b)),
                (a, b) => a.or(b),
            };
        }
        done = end;
        progress(done, frames);
    }
    debug_assert_eq!(done, frames);
    let diag = bounding_box_diagonal(&h.rest_mesh.vertices).max(f64::MIN_POSITIVE);
    Ok(TransferReport {
        target_vertices: transfer.mesh.vertices.len(),
        target_faces: transfer.mesh.faces.len(),
        frames,
        alignment: transfer.alignment,
        outside_distance_percent: 100.0 * transfer.outside.worst_distance / diag,
        outside: transfer.outside,
        stretch,
        seconds_coordinates,
        seconds_frames: t1.elapsed().as_secs_f64(),
    })
}

/// Errors unless `ext` is a mesh extension [`write_mesh`] knows.
pub(crate) fn check_extension(ext: &str) -> Result<()> {
    let base = ext.strip_suffix(".gz").unwrap_or(ext);
    match base {
        "obj" | "off" | "ply" => Ok(()),
        _ => Err(Error::Invalid(format!(
            "unknown mesh format '{ext}': expected obj, off or ply, optionally followed by .gz"
        ))),
    }
}
