//! Edited cage sequences: a `.cager` file whose cages were moved by hand (in the viewer, or in
//! another tool and brought back by `cager import-cages`), with what changed.

use std::path::Path;

use crate::container::CagerFile;
use crate::{Error, Point, Result, TriMesh};

/// How much an edit changed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EditStats {
    /// Frames with at least one moved cage vertex.
    pub frames: usize,
    /// Distinct cage vertices moved in at least one frame.
    pub vertices: usize,
}

/// Sorted indices as ranges, for messages: `0-3, 7, 9-10` ("none" when empty).
pub fn index_ranges(indices: &[usize]) -> String {
    let mut parts = Vec::new();
    let mut i = 0;
    while i < indices.len() {
        let mut j = i;
        while j + 1 < indices.len() && indices[j + 1] == indices[j] + 1 {
            j += 1;
        }
        parts.push(if i == j {
            indices[i].to_string()
        } else {
            format!("{}-{}", indices[i], indices[j])
        });
        i = j + 1;
    }
    if parts.is_empty() {
        "none".into()
    } else {
        parts.join(", ")
    }
}

/// The frames an edited file's summary lists as changed (`edited_frames`), or `None` when the
/// summary is not an edit's.
pub fn edited_frames(summary: &serde_json::Value) -> Option<Vec<usize>> {
    summary.get("edited_from")?;
    Some(
        summary["edited_frames"]
            .as_array()
            .map(|a| {
                a.iter()
                    .filter_map(|v| v.as_u64())
                    .map(|k| k as usize)
                    .collect()
            })
            .unwrap_or_default(),
    )
}

/// `original` with its cages replaced by `cages` (same shape: F cages of m points).
///
/// Everything else is kept bit for bit (rest mesh, rest cage, handles, coordinates, parameters,
/// frame names, frame times). The summary becomes `{"edited_from", "edited_frames",
/// "edited_cage_vertices", "fit_summary"}`: the fit's error metrics describe the original
/// cages, not the edited ones. A vertex counts as moved when any of its f32 bits changed.
pub fn edited_file(
    original: &CagerFile,
    cages: Vec<Vec<[f32; 3]>>,
    input: &Path,
) -> (CagerFile, EditStats) {
    let m = original.header.rest_cage.vertices.len();
    let mut moved = vec![false; m];
    let mut frames = Vec::new();
    for (k, (a, b)) in original.cages.iter().zip(&cages).enumerate() {
        let mut any = false;
        for (i, (p, q)) in a.iter().zip(b).enumerate() {
            if p.map(f32::to_bits) != q.map(f32::to_bits) {
                moved[i] = true;
                any = true;
            }
        }
        if any {
            frames.push(k);
        }
    }
    let stats = EditStats {
        frames: frames.len(),
        vertices: moved.iter().filter(|&&b| b).count(),
    };
    let summary = serde_json::json!({
        "edited_from": input.display().to_string(),
        "edited_frames": frames,
        "edited_cage_vertices": stats.vertices,
        "fit_summary": original.summary,
    });
    let file = CagerFile {
        header: original.header.clone(),
        cages,
        summary,
    };
    (file, stats)
}

/// Cages read back from another tool, as f32 cages for [`edited_file`]: a coordinate within
/// `8 ε_f32 · max(|x|, d)` of the original (d: the rest cage's bounding-box diagonal) keeps the
/// original's exact bits, so the round trip through a format's f32 arithmetic (GLB stores
/// displacements from the rest cage) marks nothing as moved that the artist did not move.
///
/// * `original`  the fit the cages were exported from (F cages of m vertices)
/// * `imported`  F by m by 3 positions in the same vertex order
/// * `faces`     the imported cage's triangles when the format carries them: they must be the
///   rest cage's (same triangles, same order, each possibly rotated)
/// * `source`    names the imported file in errors
///
/// Errors name the file and what differs: frame count, vertex count, a non-finite coordinate,
/// or the triangles.
pub fn imported_cages(
    original: &CagerFile,
    imported: &[Vec<Point>],
    faces: Option<&[[usize; 3]]>,
    source: &Path,
) -> Result<Vec<Vec<[f32; 3]>>> {
    let rest = &original.header.rest_cage;
    let (f, m) = (original.cages.len(), rest.vertices.len());
    if imported.len() != f {
        return Err(Error::file(
            source,
            format!(
                "{} frames, but the fit has {f}: export every frame of the cage animation (same range, no retiming)",
                imported.len()
            ),
        ));
    }
    if let Some(faces) = faces {
        check_same_triangles(rest, faces).map_err(|msg| Error::file(source, msg))?;
    }
    let d = crate::mesh::bounding_box_diagonal(&rest.vertices);
    let tol = |x: f32| 8.0 * f64::from(f32::EPSILON) * f64::from(x.abs()).max(d);
    imported
        .iter()
        .zip(&original.cages)
        .enumerate()
        .map(|(k, (cage, old))| {
            if cage.len() != m {
                return Err(Error::file(
                    source,
                    format!(
                        "frame {k} has {} vertices, but the fit's cage has {m}: the cage's topology must not change",
                        cage.len()
                    ),
                ));
            }
            cage.iter()
                .zip(old)
                .enumerate()
                .map(|(i, (p, o))| {
                    let mut q = [0f32; 3];
                    for c in 0..3 {
                        let x = p[c] as f32;
                        if !x.is_finite() {
                            return Err(Error::file(
                                source,
                                format!("frame {k}, cage vertex {i}: coordinate {} is not a finite f32", p[c]),
                            ));
                        }
                        q[c] = if (p[c] - f64::from(o[c])).abs() <= tol(o[c]) { o[c] } else { x };
                    }
                    Ok(q)
                })
                .collect()
        })
        .collect()
}

/// Ok if `faces` are `cage`'s triangles in the same order, each possibly rotated (as exporters
/// may start a triangle at another corner).
fn check_same_triangles(cage: &TriMesh, faces: &[[usize; 3]]) -> std::result::Result<(), String> {
    if faces.len() != cage.faces.len() {
        return Err(format!(
            "{} triangles, but the fit's cage has {}: the cage's topology must not change",
            faces.len(),
            cage.faces.len()
        ));
    }
    let canon = |t: &[usize; 3]| {
        let r = (0..3).min_by_key(|&i| t[i]).unwrap_or(0);
        [t[r], t[(r + 1) % 3], t[(r + 2) % 3]]
    };
    match faces
        .iter()
        .zip(&cage.faces)
        .position(|(a, b)| canon(a) != canon(b))
    {
        Some(j) => Err(format!(
            "triangle {j} is {:?}, the fit's cage has {:?}: the cage's topology must not change",
            faces[j], cage.faces[j]
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::container::CagerHeader;

    fn fit() -> CagerFile {
        let cage = TriMesh::new(
            vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [0.0, 0.0, 1.0],
            ],
            vec![[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]],
        );
        CagerFile {
            header: CagerHeader {
                rest_mesh: TriMesh::new(vec![[0.1, 0.1, 0.1]], vec![]),
                rest_cage: cage.clone(),
                handles: vec![0],
                coordinates: "mvc".into(),
                coordinate_params: serde_json::Value::Null,
                params: serde_json::Value::Null,
                frame_names: vec!["a".into(), "b".into()],
                source: None,
                frame_times: None,
            },
            cages: vec![
                cage.vertices.iter().map(|p| p.map(|c| c as f32)).collect(),
                cage.vertices
                    .iter()
                    .map(|p| p.map(|c| c as f32 + 0.3))
                    .collect(),
            ],
            summary: serde_json::json!({"rms": 1}),
        }
    }

    #[test]
    fn round_trip_noise_is_not_an_edit_and_a_move_is() {
        let f = fit();
        let mut back: Vec<Vec<Point>> = f
            .cages
            .iter()
            .map(|c| {
                c.iter()
                    .map(|p| p.map(|x| f64::from(x) * (1.0 + 1e-7)))
                    .collect()
            })
            .collect();
        back[1][2][0] += 0.01;
        let cages =
            imported_cages(&f, &back, Some(&f.header.rest_cage.faces), Path::new("x")).unwrap();
        let (e, stats) = edited_file(&f, cages, Path::new("fit.cager"));
        assert_eq!(
            stats,
            EditStats {
                frames: 1,
                vertices: 1
            }
        );
        assert_eq!(e.cages[0], f.cages[0]);
        assert!(
            (e.cages[1][2][0] - 0.31).abs() < 1e-6,
            "{}",
            e.cages[1][2][0]
        );
        assert_eq!(e.cages[1][2][1..], f.cages[1][2][1..]);
        assert_eq!(e.summary["edited_frames"], serde_json::json!([1]));
    }

    #[test]
    fn wrong_shapes_are_refused_with_the_reason() {
        let f = fit();
        let good: Vec<Vec<Point>> = f
            .cages
            .iter()
            .map(|c| c.iter().map(|p| p.map(f64::from)).collect())
            .collect();
        let err = |r: Result<Vec<Vec<[f32; 3]>>>| r.unwrap_err().to_string();
        assert!(err(imported_cages(&f, &good[..1], None, Path::new("x")))
            .contains("1 frames, but the fit has 2"));
        let mut short = good.clone();
        short[1].pop();
        assert!(err(imported_cages(&f, &short, None, Path::new("x")))
            .contains("frame 1 has 3 vertices"));
        let mut flipped = f.header.rest_cage.faces.clone();
        flipped[2] = [0, 2, 3];
        assert!(
            err(imported_cages(&f, &good, Some(&flipped), Path::new("x"))).contains("triangle 2")
        );
        let rotated: Vec<[usize; 3]> = f
            .header
            .rest_cage
            .faces
            .iter()
            .map(|t| [t[1], t[2], t[0]])
            .collect();
        assert!(imported_cages(&f, &good, Some(&rotated), Path::new("x")).is_ok());
        let mut nan = good;
        nan[0][0][1] = f64::NAN;
        assert!(err(imported_cages(&f, &nan, None, Path::new("x"))).contains("not a finite"));
    }

    #[test]
    fn index_ranges_join_runs() {
        assert_eq!(super::index_ranges(&[0, 1, 2, 3, 7, 9, 10]), "0-3, 7, 9-10");
        assert_eq!(super::index_ranges(&[4]), "4");
        assert_eq!(super::index_ranges(&[]), "none");
    }
}
