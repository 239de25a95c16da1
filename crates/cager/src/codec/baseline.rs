//! The PCA-of-frames baseline of the rate-distortion benchmark, coded with the same quantiser
//! and entropy coder as the `.cgz` residual layer so that only the representation differs.

use super::encode::Greedy;
use super::format::{push_section, TAG_MESH, TAG_RESI};
use super::payload::{decode_resi, encode_mesh, encode_resi, Component};
use super::ResidualFrame;
use crate::{Error, Point, Result, TriMesh};

/// Size and output of the PCA baseline.
#[derive(Clone, Debug)]
pub struct PcaBaseline {
    /// Coded bytes: the mean frame with the connectivity (as a `MESH` section) plus k components
    /// (as a `RESI` section), section headers included.
    pub bytes: usize,
    /// The decoded frames, F × n × 3.
    pub decoded: Vec<Vec<Point>>,
}

/// PCA of the frames keeping `k` components: x_k ≈ mean + Σ_j a_kj b_j.
///
/// * `frames`     F frames, n × 3 each
/// * `faces`      the shared connectivity (stored once, as in a `.cgz`)
/// * `k`          components kept (at most min(F, 3n))
/// * `bits`       quantisation of basis values and coefficients (as `residual_bits`)
/// * `mean_bits`  grid bits of the mean frame (as `rest_bits`)
/// * `level`      zstd level
pub fn pca_frames(
    frames: &[Vec<Point>],
    faces: &[[usize; 3]],
    k: usize,
    bits: u32,
    mean_bits: u32,
    level: i32,
) -> Result<PcaBaseline> {
    let f = frames.len();
    let n = frames.first().map_or(0, Vec::len);
    if f == 0 || n == 0 || frames.iter().any(|x| x.len() != n) {
        return Err(Error::Invalid(
            "PCA baseline: frames must be non-empty and of one size".into(),
        ));
    }
    let mut mean = vec![[0.0; 3]; n];
    for x in frames {
        for (m, p) in mean.iter_mut().zip(x) {
            for a in 0..3 {
                m[a] += p[a] / f as f64;
            }
        }
    }
    let (mesh_raw, mean_mesh) = encode_mesh(&TriMesh::new(mean, faces.to_vec()), mean_bits);
    let residuals: Vec<Vec<f64>> = frames
        .iter()
        .map(|x| {
            x.iter()
                .zip(&mean_mesh.vertices)
                .flat_map(|(p, q)| [p[0] - q[0], p[1] - q[1], p[2] - q[2]])
                .collect()
        })
        .collect();
    let mut greedy = Greedy::new(residuals, bits);
    let mut comps: Vec<Component> = Vec::new();
    while comps.len() < k.min(greedy.max_rank()) {
        match greedy.add()? {
            Some(c) => comps.push(c),
            None => break,
        }
    }
    let resi_raw = encode_resi(&comps, n, f, ResidualFrame::World, bits);
    let mut out = Vec::new();
    push_section(&mut out, TAG_MESH, &mesh_raw, level)
        .map_err(|e| Error::Invalid(e.to_string()))?;
    push_section(&mut out, TAG_RESI, &resi_raw, level)
        .map_err(|e| Error::Invalid(e.to_string()))?;
    let res = decode_resi(&resi_raw, n, f).map_err(|e| Error::Invalid(e.to_string()))?;
    let recon = &res.basis * res.coefs.transpose();
    let decoded = (0..f)
        .map(|kk| {
            (0..n)
                .map(|v| {
                    let q = mean_mesh.vertices[v];
                    std::array::from_fn(|a| q[a] + recon[(3 * v + a, kk)])
                })
                .collect()
        })
        .collect();
    Ok(PcaBaseline {
        bytes: out.len(),
        decoded,
    })
}
