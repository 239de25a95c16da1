//! The encoder: cage trajectories, rest geometry, and a residual layer grown until the bound holds.

use super::decode::{parse, Decoder, BLOCK};
use super::format::{file_header, push_section, TAG_CAGE, TAG_MESH, TAG_META, TAG_RESI, TAG_TRAJ};
use super::payload::{encode_cage, encode_mesh, encode_resi, encode_traj, Component};
use super::{local, CgzMeta, CompressOptions, ErrorKind, ResidualFrame};
use crate::coords::{CageCoordinates, Coordinates};
use crate::io::atomic_write_bytes;
use crate::mesh::bounding_box_diagonal;
use crate::metrics::{compression, Compression, ErrorAccumulator, FrameError, SequenceError};
use crate::pipeline::reconstruct_block;
use crate::{Error, Point, Result, TriMesh};
use faer::Mat;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::time::Instant;

/// What [`compress`] encodes.
#[derive(Clone, Copy, Debug)]
pub struct CodecInput<'a> {
    /// The rest mesh: n vertices (the unit of errors is its bounding-box diagonal), triangles.
    pub rest_mesh: &'a TriMesh,
    /// The rest cage (closed, outward; as stored in a `.cager` file): m vertices.
    pub rest_cage: &'a TriMesh,
    /// F cages, m × 3 each.
    pub cages: &'a [Vec<Point>],
    /// The F reference frames the bound is measured against, n × 3 each (the captured frames, or
    /// the `.cager` reconstruction when those are not at hand).
    pub frames: &'a [Vec<Point>],
    /// F frame names (plain file names; used to name decompressed files).
    pub frame_names: &'a [String],
}

impl CodecInput<'_> {
    fn validate(&self) -> Result<()> {
        let n = self.rest_mesh.vertices.len();
        let m = self.rest_cage.vertices.len();
        let f = self.cages.len();
        let bad = |msg: String| Err(Error::Invalid(msg));
        if n == 0 {
            return bad("the rest mesh has no vertices".into());
        }
        self.rest_mesh.validate_indices("rest mesh")?;
        self.rest_cage.validate_indices("rest cage")?;
        if f == 0 {
            return bad("there are no frames to compress".into());
        }
        if self.frames.len() != f || self.frame_names.len() != f {
            return bad(format!(
                "{f} cages, {} reference frames and {} frame names: they must agree",
                self.frames.len(),
                self.frame_names.len()
            ));
        }
        crate::io::check_frame_names(self.frame_names).map_err(Error::Invalid)?;
        let finite = |p: &Point| p.iter().all(|c| c.is_finite());
        for (k, c) in self.cages.iter().enumerate() {
            if c.len() != m {
                return bad(format!(
                    "cage {k} has {} vertices, the rest cage {m}",
                    c.len()
                ));
            }
            if !c.iter().all(finite) {
                return bad(format!("cage {k} has a non-finite coordinate"));
            }
        }
        for (k, x) in self.frames.iter().enumerate() {
            if x.len() != n {
                return bad(format!(
                    "frame {k} ({}) has {} vertices, the rest mesh {n}",
                    self.frame_names[k],
                    x.len()
                ));
            }
            if !x.iter().all(finite) {
                return bad(format!("frame {k} has a non-finite coordinate"));
            }
        }
        if !self.rest_mesh.vertices.iter().all(finite)
            || !self.rest_cage.vertices.iter().all(finite)
        {
            return bad("the rest mesh or rest cage has a non-finite coordinate".into());
        }
        Ok(())
    }
}

/// Bytes of each part of a `.cgz` file (each section with its 28-byte header).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SectionBytes {
    pub total: usize,
    pub mesh: usize,
    pub cage: usize,
    pub traj: usize,
    pub resi: usize,
    pub meta: usize,
}

/// Seconds spent in each stage of [`compress`].
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct CodecTimes {
    /// Φ of the decoded rest mesh (the decoder pays this once too).
    pub coordinates: f64,
    /// Quantisation, transforms, residual search, entropy coding.
    pub encode: f64,
    /// Decoding every frame of the output and measuring it.
    pub verify: f64,
    pub total: f64,
}

/// What [`compress`] produced and measured.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CompressReport {
    pub mesh_vertices: usize,
    pub cage_vertices: usize,
    pub frames: usize,
    pub options: CompressOptions,
    /// Residual components needed for the bound (0: the cage alone met it).
    pub residual_rank: usize,
    pub bytes: SectionBytes,
    /// File bits per mesh vertex per frame: 8 · bytes.total / (n F).
    pub bits_per_vertex_per_frame: f64,
    /// The same for the cage trajectories (`TRAJ`) and the residual layer (`RESI`) alone.
    pub bpvf_cages: f64,
    pub bpvf_residual: f64,
    /// Raw float32 frames (12 n F bytes) over the file size.
    pub ratio_to_float32: f64,
    /// The paper's measure, before entropy coding: 1 − (cage floats + rest floats) / frame floats.
    pub paper_compression: Compression,
    /// Error of the decoded cages alone (Φ · C̃_k) against the reference.
    pub cage_only: SequenceError,
    /// Error of the decoded output against the reference.
    pub error: SequenceError,
    /// Worst per-frame error of the kind the bound measures.
    pub worst_frame_error: f64,
    pub per_frame: Vec<FrameError>,
    /// Frames per second of the verification decode (Φ already computed; decoding to memory).
    pub decode_fps: f64,
    pub times: CodecTimes,
}

fn kind_value(e: &FrameError, kind: ErrorKind) -> f64 {
    match kind {
        ErrorKind::Rms => e.rms,
        ErrorKind::Max => e.max,
    }
}

/// The residual of every frame (3n values, in world or local coordinates) and the greedy
/// construction of its quantised low-rank approximation.
pub(crate) struct Greedy {
    /// F residual vectors, updated as components are added.
    pub e: Vec<Vec<f64>>,
    /// Left singular vectors of the initial residual (3n × K), computed on first use.
    u: Option<Mat<f64>>,
    next: usize,
    bits: u32,
}

impl Greedy {
    pub(crate) fn new(e: Vec<Vec<f64>>, bits: u32) -> Self {
        Greedy {
            e,
            u: None,
            next: 0,
            bits,
        }
    }

    /// Largest rank this residual can take.
    pub(crate) fn max_rank(&self) -> usize {
        self.e.len().min(self.e.first().map_or(0, Vec::len))
    }

    /// Adds the next singular direction: its basis vector is quantised first, then each frame's
    /// coefficient is the projection of that frame's current residual on the quantised vector
    /// (which absorbs the basis quantisation), quantised in turn and subtracted.
    /// `None` once every direction is used.
    pub(crate) fn add(&mut self) -> Result<Option<Component>> {
        let len = self.e.first().map_or(0, Vec::len);
        if self.u.is_none() {
            let a = Mat::<f64>::from_fn(len, self.e.len(), |i, k| self.e[k][i]);
            let svd = a.thin_svd().map_err(|e| {
                Error::Numerical(format!("SVD of the residual did not converge: {e:?}"))
            })?;
            self.u = Some(svd.U().to_owned());
        }
        let u = self.u.as_ref().expect("just set");
        while self.next < u.ncols() {
            let j = self.next;
            self.next += 1;
            let col: Vec<f64> = (0..len).map(|i| u[(i, j)]).collect();
            let (basis_step, basis_q) = Component::quantise(&col, self.bits);
            let ub: Vec<f64> = basis_q.iter().map(|&q| q as f64 * basis_step).collect();
            let uu: f64 = ub.iter().map(|v| v * v).sum();
            if uu == 0.0 {
                continue;
            }
            let c: Vec<f64> = self
                .e
                .par_iter()
                .map(|ek| ek.iter().zip(&ub).map(|(a, b)| a * b).sum::<f64>() / uu)
                .collect();
            let (coef_step, coef_q) = Component::quantise(&c, self.bits);
            self.e.par_iter_mut().zip(&coef_q).for_each(|(ek, &q)| {
                let ck = q as f64 * coef_step;
                if ck != 0.0 {
                    for (x, b) in ek.iter_mut().zip(&ub) {
                        *x -= ck * b;
                    }
                }
            });
            return Ok(Some(Component {
                basis_step,
                basis_q,
                coef_step,
                coef_q,
            }));
        }
        Ok(None)
    }

    /// Worst current per-frame error of `kind`, % of `diag` (vertex = 3 consecutive values).
    pub(crate) fn worst(&self, diag: f64, kind: ErrorKind) -> f64 {
        self.e
            .par_iter()
            .map(|ek| {
                let n = (ek.len() / 3).max(1) as f64;
                let (mut s, mut mx) = (0.0f64, 0.0f64);
                for v in ek.chunks_exact(3) {
                    let d2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                    s += d2;
                    mx = mx.max(d2);
                }
                100.0
                    * match kind {
                        ErrorKind::Rms => (s / n).sqrt(),
                        ErrorKind::Max => mx.sqrt(),
                    }
                    / diag
            })
            .reduce(|| 0.0, f64::max)
    }
}

/// Compresses a CageR result to `.cgz` bytes.
///
/// * `input`     rest mesh (n vertices), rest cage (m), F cages, F reference frames, F names
/// * `options`   bit depths, the error bound and its kind, residual settings (validated here)
/// * `progress`  called with (stage, done, total)
///
/// Returns the file's bytes and the report. With a bound, every frame of the decoded output is
/// within it (measured on the decoder's output before returning); if the residual rank allowed
/// cannot reach it, errors naming the worst frame instead.
pub fn compress(
    input: &CodecInput<'_>,
    options: &CompressOptions,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<(Vec<u8>, CompressReport)> {
    crate::parallel::fix_linear_algebra_parallelism();
    options.validate()?;
    input.validate()?;
    let t0 = Instant::now();
    let n = input.rest_mesh.vertices.len();
    let m = input.rest_cage.vertices.len();
    let frames = input.cages.len();
    let diag = bounding_box_diagonal(&input.rest_mesh.vertices);
    if !(diag > 0.0 && diag.is_finite()) {
        return Err(Error::Invalid(
            "the rest mesh has a zero bounding box: errors have no unit".into(),
        ));
    }
    let (mesh_raw, rest_decoded) = encode_mesh(input.rest_mesh, options.rest_bits);
    let cage_raw = encode_cage(input.rest_cage);
    let t1 = Instant::now();
    let mut phi = options.coords.compute(
        &input.rest_cage.vertices,
        &input.rest_cage.faces,
        &rest_decoded.vertices,
    )?;
    let coordinates = t1.elapsed().as_secs_f64();
    let t2 = Instant::now();
    let (traj_raw, cages_decoded) = encode_traj(input.cages, options.bits);

    // Base meshes Φ·C̃_k (block by block, exactly as the decoder) and their residuals.
    let neighbours = local::tangent_neighbours(n, &rest_decoded.faces);
    let mut cage_only = ErrorAccumulator::new(diag);
    let mut residuals = Vec::with_capacity(frames);
    for start in (0..frames).step_by(BLOCK) {
        let end = (start + BLOCK).min(frames);
        let base = reconstruct_block(&phi, &cages_decoded[start..end]);
        let res: Vec<Vec<f64>> = base
            .par_iter()
            .zip(&input.frames[start..end])
            .map(|(b, x)| {
                let fr = match options.residual_frame {
                    ResidualFrame::Local => {
                        Some(local::frames(b, &rest_decoded.faces, &neighbours))
                    }
                    ResidualFrame::World => None,
                };
                let mut r = Vec::with_capacity(3 * n);
                for v in 0..n {
                    let d = [x[v][0] - b[v][0], x[v][1] - b[v][1], x[v][2] - b[v][2]];
                    let l = fr.as_ref().map_or(d, |f| local::to_local(&f[v], &d));
                    r.extend_from_slice(&l);
                }
                r
            })
            .collect();
        for (i, k) in (start..end).enumerate() {
            cage_only.push(&input.frames[k], &base[i]);
        }
        residuals.extend(res);
        progress("base", end, frames);
    }

    let mut greedy = Greedy::new(residuals, options.residual_bits);
    let max_rank = options
        .max_rank
        .unwrap_or(usize::MAX)
        .min(greedy.max_rank());
    let mut comps: Vec<Component> = Vec::new();
    let unreachable = |worst: f64, rank: usize| {
        Error::Invalid(format!(
            "cannot reach the bound of {:.4} % ({}) with residual rank {rank} at {} residual bits: the worst frame stays at {worst:.4} %; raise --residual-bits or --bits, or allow a larger rank",
            options.max_error.unwrap_or(0.0),
            options.error_kind,
            options.residual_bits
        ))
    };
    if let Some(bound) = options.max_error {
        // A hair of margin for the decoder's different summation order; the output is measured.
        let target = bound * (1.0 - 1e-9);
        let mut worst = greedy.worst(diag, options.error_kind);
        while worst > target {
            if comps.len() >= max_rank {
                return Err(unreachable(worst, comps.len()));
            }
            match greedy.add()? {
                Some(c) => comps.push(c),
                None => return Err(unreachable(worst, comps.len())),
            }
            worst = greedy.worst(diag, options.error_kind);
            progress("residual", comps.len(), max_rank);
        }
    }
    let mut encode = t2.elapsed().as_secs_f64();

    // Assemble, decode, measure; one more component if the decoder's rounding crossed the bound.
    let mut verify = 0.0;
    loop {
        let t3 = Instant::now();
        let resi_raw = encode_resi(
            &comps,
            n,
            frames,
            options.residual_frame,
            options.residual_bits,
        );
        let mut meta = CgzMeta {
            created_by: concat!("cager ", env!("CARGO_PKG_VERSION")).to_string(),
            frame_names: input.frame_names.to_vec(),
            diagonal: diag,
            max_error: options.max_error,
            max_error_kind: options.error_kind,
            bits: options.bits,
            rest_bits: options.rest_bits,
            residual_bits: options.residual_bits,
            worst_rms: 0.0,
            worst_max: 0.0,
            coordinates: (options.coords != Coordinates::MeanValue)
                .then(|| options.coords.name().to_string()),
            coordinate_params: (options.coords != Coordinates::MeanValue)
                .then(|| options.coords.params()),
        };
        let assemble = |meta: &CgzMeta| -> Result<(Vec<u8>, SectionBytes)> {
            let meta_raw = serde_json::to_vec(meta)
                .map_err(|e| Error::Invalid(format!("cannot encode META: {e}")))?;
            let version = if meta.coordinates.is_some() { 2 } else { 1 };
            let mut out = file_header(version, 5);
            let mut sizes = SectionBytes::default();
            for (tag, raw, slot) in [
                (TAG_MESH, &mesh_raw, &mut sizes.mesh),
                (TAG_CAGE, &cage_raw, &mut sizes.cage),
                (TAG_TRAJ, &traj_raw, &mut sizes.traj),
                (TAG_RESI, &resi_raw, &mut sizes.resi),
                (TAG_META, &meta_raw, &mut sizes.meta),
            ] {
                let before = out.len();
                push_section(&mut out, tag, raw, options.level)
                    .map_err(|e| Error::Invalid(e.to_string()))?;
                *slot = out.len() - before;
            }
            sizes.total = out.len();
            Ok((out, sizes))
        };
        let (bytes, _) = assemble(&meta)?;
        encode += t3.elapsed().as_secs_f64();

        let t4 = Instant::now();
        let parsed = parse(&bytes).map_err(|e| {
            Error::Invalid(format!(
                "internal: the encoder's output does not read back: {e}"
            ))
        })?;
        let decoder = Decoder::with_phi(parsed, phi, Path::new("<encoder output>"));
        let mut acc = ErrorAccumulator::new(diag);
        for b in 0..decoder.block_count() {
            for (i, x) in decoder.decode_block(b)?.iter().enumerate() {
                acc.push(&input.frames[b * BLOCK + i], x);
            }
            progress("verify", ((b + 1) * BLOCK).min(frames), frames);
        }
        let decode_time = t4.elapsed().as_secs_f64();
        verify += decode_time;
        phi = decoder
            .into_phi()
            .ok_or_else(|| Error::Invalid("internal: the encoder's decoder holds no Φ".into()))?;
        let per_frame = acc.frames().to_vec();
        let worst = per_frame
            .iter()
            .map(|e| kind_value(e, options.error_kind))
            .fold(0.0, f64::max);
        if let Some(bound) = options.max_error {
            if worst > bound {
                if comps.len() >= max_rank {
                    return Err(unreachable(worst, comps.len()));
                }
                match greedy.add()? {
                    Some(c) => comps.push(c),
                    None => return Err(unreachable(worst, comps.len())),
                }
                continue;
            }
        }
        meta.worst_rms = per_frame.iter().map(|e| e.rms).fold(0.0, f64::max);
        meta.worst_max = per_frame.iter().map(|e| e.max).fold(0.0, f64::max);
        // META changes only in the two figures: the other sections are byte-identical.
        let (bytes, sizes) = assemble(&meta)?;
        let nf = (n * frames) as f64;
        let report = CompressReport {
            mesh_vertices: n,
            cage_vertices: m,
            frames,
            options: options.clone(),
            residual_rank: comps.len(),
            bits_per_vertex_per_frame: 8.0 * sizes.total as f64 / nf,
            bpvf_cages: 8.0 * sizes.traj as f64 / nf,
            bpvf_residual: 8.0 * sizes.resi as f64 / nf,
            ratio_to_float32: 12.0 * nf / sizes.total as f64,
            bytes: sizes,
            paper_compression: compression(n, m, frames),
            cage_only: cage_only.total(),
            error: acc.total(),
            worst_frame_error: worst,
            per_frame,
            decode_fps: frames as f64 / decode_time.max(1e-9),
            times: CodecTimes {
                coordinates,
                encode,
                verify,
                total: t0.elapsed().as_secs_f64(),
            },
        };
        return Ok((bytes, report));
    }
}

/// [`compress`], then writes the bytes to `path` atomically (nothing is written on error).
pub fn compress_to_file(
    input: &CodecInput<'_>,
    options: &CompressOptions,
    path: &Path,
    progress: &(dyn Fn(&str, usize, usize) + Sync),
) -> Result<CompressReport> {
    let (bytes, report) = compress(input, options, progress)?;
    atomic_write_bytes(path, &bytes)?;
    Ok(report)
}
