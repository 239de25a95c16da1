//! Cage coordinates Φ: each point of a mesh as a fixed linear combination of cage vertices,
//! `x_i = Σ_j Φ_ij CV_j`, so that moving the cage moves the mesh by `Φ · CV'`.
//!
//! [`CageCoordinates`] is the interface every kind of linear cage coordinates implements:
//! [`MeanValue`] (Ju, Schaefer, Warren 2005), the one CageR uses by default, and [`Harmonic`]
//! (Joshi et al. 2007), non-negative and interior-local, solved on a grid. [`Coordinates`] names
//! one of them with its parameters, as stored in `.cager` and `.cgz` files.

mod dd;
mod harmonic;
mod mvc;
mod top_k;

pub use harmonic::{
    harmonic_coordinates, Harmonic, DEFAULT_RESOLUTION, MAX_RESOLUTION, MIN_RESOLUTION,
};
pub use mvc::{mean_value_coordinates, mean_value_coordinates_row, MeanValue, MeanValueCage};
pub use top_k::{affine_departure, TopK, TopKReport, Weights};

use crate::{Error, Point, Result};

/// Linear cage coordinates of points with respect to a closed triangle cage.
pub trait CageCoordinates: Sync {
    /// Short name for reports and file headers (e.g. `"mvc"`).
    fn name(&self) -> &'static str;

    /// Coordinates of `points` with respect to the cage.
    ///
    /// Inputs:
    /// * `cage_vertices`  #CV by 3 cage vertex positions
    /// * `cage_faces`     #CF by 3 zero-based indices into `cage_vertices`, consistently oriented
    /// * `points`         #P by 3 query positions
    ///
    /// Output: Φ, #P by #CV; row i holds the coordinates of point i
    /// (Σ_j Φ_ij = 1 and Φ · CV = points for linearly precise coordinates).
    fn compute(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<faer::Mat<f64>>;
}

/// Mean value coordinates computed by another engine (a GPU, through the optional `cager-gpu`
/// crate), for the commands that choose where Φ is computed; [`MeanValue`] is the reference.
pub trait MeanValueEngine: Send + Sync + std::fmt::Debug {
    /// The engine, for messages (e.g. the GPU adapter's name).
    fn name(&self) -> String;

    /// Φ as [`mean_value_coordinates`] defines it, to the engine's accuracy.
    ///
    /// Inputs: `cage_vertices` #CV by 3, `cage_faces` #CF by 3, `points` #P by 3.
    /// Output: Φ, #P by #CV.
    fn mean_value_coordinates(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<faer::Mat<f64>>;
}

/// Which cage coordinates define Φ, with their parameters: what `--coords` selects and what
/// `.cager` and `.cgz` files store (name and parameters), so that every reader rebuilds the
/// same Φ.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "name", rename_all = "lowercase")]
pub enum Coordinates {
    /// Mean value coordinates ([`MeanValue`]), no parameters.
    #[default]
    #[serde(rename = "mvc")]
    MeanValue,
    /// Harmonic coordinates ([`Harmonic`]) on a grid of `resolution` cells along the cage's
    /// longest side.
    Harmonic { resolution: usize },
}

impl Coordinates {
    /// Harmonic coordinates at the default resolution.
    pub fn harmonic() -> Self {
        Coordinates::Harmonic {
            resolution: DEFAULT_RESOLUTION,
        }
    }

    /// The parameters as stored in files: `{}` for MVC, `{"resolution": r}` for harmonic.
    pub fn params(&self) -> serde_json::Value {
        match self {
            Coordinates::MeanValue => serde_json::json!({}),
            Coordinates::Harmonic { resolution } => serde_json::json!({ "resolution": resolution }),
        }
    }

    /// The coordinates a file names: `name` as [`CageCoordinates::name`] writes it and the
    /// stored `params` (null or absent in files older than the choice: MVC has none, harmonic
    /// then takes the default resolution). Errors name what is unknown or invalid.
    pub fn from_stored(name: &str, params: &serde_json::Value) -> Result<Self> {
        match name {
            "mvc" => Ok(Coordinates::MeanValue),
            "harmonic" => {
                let resolution = match params.get("resolution") {
                    None => DEFAULT_RESOLUTION,
                    Some(r) => r
                        .as_u64()
                        .and_then(|r| usize::try_from(r).ok())
                        .filter(|r| (MIN_RESOLUTION..=MAX_RESOLUTION).contains(r))
                        .ok_or_else(|| {
                            Error::Invalid(format!(
                                "harmonic coordinates: stored resolution {r} is not an integer in \
                                 {MIN_RESOLUTION}..={MAX_RESOLUTION}"
                            ))
                        })?,
                };
                Ok(Coordinates::Harmonic { resolution })
            }
            other => Err(Error::Invalid(format!(
                "cage coordinates '{other}' are unknown to this cager (it computes 'mvc' and \
                 'harmonic')"
            ))),
        }
    }

    /// The coordinates a command line names: `mvc` or `harmonic`, with `resolution` (harmonic
    /// only; `None` for the default).
    pub fn from_option(name: &str, resolution: Option<usize>) -> Result<Self> {
        let c = match (name, resolution) {
            ("mvc", None) => Coordinates::MeanValue,
            ("mvc", Some(_)) => {
                return Err(Error::Invalid(
                    "a coordinates resolution applies to harmonic coordinates only".into(),
                ))
            }
            ("harmonic", r) => Coordinates::Harmonic {
                resolution: r.unwrap_or(DEFAULT_RESOLUTION),
            },
            (other, _) => {
                return Err(Error::Invalid(format!(
                    "unknown cage coordinates '{other}': expected mvc or harmonic"
                )))
            }
        };
        if let Coordinates::Harmonic { resolution } = c {
            if !(MIN_RESOLUTION..=MAX_RESOLUTION).contains(&resolution) {
                return Err(Error::Invalid(format!(
                    "coordinates resolution {resolution} is outside \
                     {MIN_RESOLUTION}..={MAX_RESOLUTION}"
                )));
            }
        }
        Ok(c)
    }
}

impl Coordinates {
    /// Φ as [`CageCoordinates::compute`], with mean value coordinates on `engine` when one is
    /// given (harmonic coordinates are always computed here).
    pub fn compute_with(
        &self,
        engine: Option<&dyn MeanValueEngine>,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<faer::Mat<f64>> {
        match (self, engine) {
            (Coordinates::MeanValue, Some(e)) => {
                e.mean_value_coordinates(cage_vertices, cage_faces, points)
            }
            _ => self.compute(cage_vertices, cage_faces, points),
        }
    }
}

impl CageCoordinates for Coordinates {
    fn name(&self) -> &'static str {
        match self {
            Coordinates::MeanValue => MeanValue.name(),
            Coordinates::Harmonic { resolution } => Harmonic {
                resolution: *resolution,
            }
            .name(),
        }
    }

    fn compute(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<faer::Mat<f64>> {
        match self {
            Coordinates::MeanValue => MeanValue.compute(cage_vertices, cage_faces, points),
            Coordinates::Harmonic { resolution } => {
                harmonic_coordinates(cage_vertices, cage_faces, points, *resolution)
            }
        }
    }
}

/// Errors (naming the element, prefixed by `what`) for an empty cage, a face index out of range
/// or a non-finite vertex coordinate.
pub(crate) fn check_cage(
    what: &str,
    cage_vertices: &[Point],
    cage_faces: &[[usize; 3]],
) -> Result<()> {
    let m = cage_vertices.len();
    if m == 0 {
        return Err(Error::Invalid(format!("{what}: the cage has no vertices")));
    }
    if cage_faces.is_empty() {
        return Err(Error::Invalid(format!("{what}: the cage has no faces")));
    }
    if let Some((i, v)) = cage_vertices
        .iter()
        .enumerate()
        .find(|(_, v)| !v.iter().all(|c| c.is_finite()))
    {
        return Err(Error::Invalid(format!(
            "{what}: cage vertex {i} has a non-finite coordinate {v:?}"
        )));
    }
    if let Some((f, t)) = cage_faces
        .iter()
        .enumerate()
        .find(|(_, t)| t.iter().any(|&i| i >= m))
    {
        return Err(Error::Invalid(format!(
            "{what}: cage face {f} {t:?} refers to a vertex beyond the {m} cage vertices"
        )));
    }
    Ok(())
}

/// [`Error::DegenerateCage`] naming the first row (mesh vertex) of Φ, #P by #CV, with a
/// non-finite entry: a closed, oriented cage can still be so degenerate (coordinates whose
/// products overflow, faces of no area) that the formulas divide by zero or overflow. Reading
/// every entry costs far less than computing them (see BENCHMARKS.md).
pub(crate) fn check_finite(what: &str, phi: faer::MatRef<'_, f64>) -> Result<()> {
    let bad = (0..phi.ncols())
        .filter_map(|j| phi.col(j).iter().position(|v| !v.is_finite()))
        .min();
    match bad {
        None => Ok(()),
        Some(vertex) => Err(Error::DegenerateCage {
            what: what.to_string(),
            vertex,
        }),
    }
}

/// Errors (naming the point, prefixed by `what`) for a non-finite query coordinate.
pub(crate) fn check_points(what: &str, points: &[Point]) -> Result<()> {
    if let Some((i, p)) = points
        .iter()
        .enumerate()
        .find(|(_, p)| !p.iter().all(|c| c.is_finite()))
    {
        return Err(Error::Invalid(format!(
            "{what}: point {i} has a non-finite coordinate {p:?}"
        )));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The cost of [`check_finite`] against computing Φ, on the crane's rest frame and its
    /// 98-vertex cage: `cargo test -p cager --lib finite_scan_cost -- --ignored --nocapture`.
    #[test]
    #[ignore = "a timing on the shared data; run with --ignored --nocapture"]
    fn finite_scan_cost_on_crane() {
        let data = std::path::Path::new(env!("CAGER_SHARED_DATA_DIR"));
        if !data.is_dir() {
            eprintln!("skipping: no shared data folder at {}", data.display());
            return;
        }
        let mesh = crate::io::read_mesh(&data.join("sequences/crane/mesh_0000.obj.gz")).unwrap();
        let cage = crate::io::read_mesh(&data.join("cages/crane_f0_loose_98.obj")).unwrap();
        let time = |f: &mut dyn FnMut()| {
            let reps = 5;
            let t = std::time::Instant::now();
            for _ in 0..reps {
                f();
            }
            t.elapsed().as_secs_f64() / reps as f64
        };
        let mut phi = faer::Mat::<f64>::zeros(0, 0);
        let compute = time(&mut || {
            phi = mean_value_coordinates(&cage.vertices, &cage.faces, &mesh.vertices).unwrap()
        });
        let scan = time(&mut || check_finite("scan", phi.as_ref()).unwrap());
        eprintln!(
            "crane Φ {} × {}: compute {:.3} ms, scan {:.3} ms, ratio {:.1e}",
            phi.nrows(),
            phi.ncols(),
            compute * 1e3,
            scan * 1e3,
            scan / compute
        );
        assert!(scan < compute);
    }
}
