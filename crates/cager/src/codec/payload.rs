//! Encoders and decoders of the section payloads (`docs/codec.md` has the byte layout).
//! Every decoder validates counts against the bytes actually present before allocating, index
//! ranges, magnitudes (so integer arithmetic cannot overflow) and finiteness.

use super::bits::{put_f64, put_ivarint, put_u32, put_u64, scalar_step, Grid, Msg, Reader};
use super::wavelet;
use super::CodecError;
use super::ResidualFrame;
use crate::{Point, TriMesh};
use faer::Mat;

/// Largest magnitude of a stored quantised integer or wavelet coefficient (keeps every sum in
/// the decoders far from i64 overflow and every dequantised value finite).
const MAX_Q: i64 = 1 << 40;

fn check_q(section: &'static str, v: i64, field: &'static str) -> Msg<i64> {
    if v.abs() > MAX_Q {
        return Err(CodecError::OutOfRange {
            section,
            field,
            value: v,
        });
    }
    Ok(v)
}

fn check_bits(section: &'static str, bits: u32, lo: u32, hi: u32, field: &'static str) -> Msg<u32> {
    if !(lo..=hi).contains(&bits) {
        return Err(CodecError::Bits {
            section,
            field,
            value: bits,
            lo,
            hi,
        });
    }
    Ok(bits)
}

fn put_faces(out: &mut Vec<u8>, faces: &[[usize; 3]]) {
    let mut prev = 0i64;
    for f in faces {
        for &i in f {
            put_ivarint(out, i as i64 - prev);
            prev = i as i64;
        }
    }
}

fn read_faces(r: &mut Reader<'_>, count: usize, vertices: usize) -> Msg<Vec<[usize; 3]>> {
    let mut faces = Vec::with_capacity(count);
    let mut prev = 0i64;
    for t in 0..count {
        let mut f = [0usize; 3];
        for c in &mut f {
            let d = check_q(r.what(), r.ivarint()?, "index delta")?;
            prev += d;
            if prev < 0 || prev as u64 >= vertices as u64 {
                return Err(CodecError::TriangleIndex {
                    section: r.what(),
                    triangle: t,
                    index: prev,
                    vertices,
                });
            }
            *c = prev as usize;
        }
        faces.push(f);
    }
    Ok(faces)
}

fn put_grid(out: &mut Vec<u8>, g: &Grid) {
    for c in g.origin {
        put_f64(out, c);
    }
    put_f64(out, g.step);
}

fn read_grid(r: &mut Reader<'_>) -> Msg<Grid> {
    let origin = [r.f64("origin x")?, r.f64("origin y")?, r.f64("origin z")?];
    let step = r.f64("step")?;
    if step <= 0.0 {
        return Err(CodecError::Step {
            section: r.what(),
            step,
        });
    }
    Ok(Grid { origin, step })
}

fn dequantise_checked(r: &Reader<'_>, g: &Grid, q: [i64; 3], vertex: usize) -> Msg<Point> {
    let p = g.dequantise(q);
    if !p.iter().all(|c| c.is_finite()) {
        return Err(CodecError::NonFiniteVertex {
            section: r.what(),
            vertex,
        });
    }
    Ok(p)
}

/// `MESH`: the rest mesh, positions on a grid of `bits` bits, delta-coded in vertex order,
/// faces as index deltas. Returns the payload and the mesh exactly as a reader decodes it.
pub(crate) fn encode_mesh(mesh: &TriMesh, bits: u32) -> (Vec<u8>, TriMesh) {
    let grid = Grid::fit(mesh.vertices.iter(), bits);
    let mut out = Vec::new();
    put_u64(&mut out, mesh.vertices.len() as u64);
    put_u64(&mut out, mesh.faces.len() as u64);
    put_u32(&mut out, bits);
    put_grid(&mut out, &grid);
    let mut prev = [0i64; 3];
    let mut decoded = Vec::with_capacity(mesh.vertices.len());
    for p in &mesh.vertices {
        let q = grid.quantise(p);
        for k in 0..3 {
            put_ivarint(&mut out, q[k] - prev[k]);
        }
        prev = q;
        decoded.push(grid.dequantise(q));
    }
    put_faces(&mut out, &mesh.faces);
    (out, TriMesh::new(decoded, mesh.faces.clone()))
}

pub(crate) fn decode_mesh(raw: &[u8]) -> Msg<TriMesh> {
    let mut r = Reader::new(raw, "MESH");
    let n = r.count("vertex count", 0)?;
    let f = r.count("triangle count", 0)?;
    check_bits(r.what(), r.u32()?, 1, 31, "bits")?;
    let grid = read_grid(&mut r)?;
    // Each vertex takes at least 3 bytes, each triangle at least 3.
    if n == 0 || n.saturating_add(f).saturating_mul(3) > r.remaining() {
        return Err(CodecError::MeshCounts {
            vertices: n,
            triangles: f,
            left: r.remaining(),
        });
    }
    let mut vertices = Vec::with_capacity(n);
    let mut q = [0i64; 3];
    for i in 0..n {
        for c in &mut q {
            *c = check_q(
                r.what(),
                *c + check_q(r.what(), r.ivarint()?, "delta")?,
                "position",
            )?;
        }
        vertices.push(dequantise_checked(&r, &grid, q, i)?);
    }
    let faces = read_faces(&mut r, f, n)?;
    r.finish()?;
    Ok(TriMesh::new(vertices, faces))
}

/// `CAGE`: the rest cage, positions as exact f64, faces as index deltas.
pub(crate) fn encode_cage(cage: &TriMesh) -> Vec<u8> {
    let mut out = Vec::new();
    put_u64(&mut out, cage.vertices.len() as u64);
    put_u64(&mut out, cage.faces.len() as u64);
    for p in &cage.vertices {
        for &c in p {
            put_f64(&mut out, c);
        }
    }
    put_faces(&mut out, &cage.faces);
    out
}

pub(crate) fn decode_cage(raw: &[u8]) -> Msg<TriMesh> {
    let mut r = Reader::new(raw, "CAGE");
    let m = r.count("vertex count", 0)?;
    let g = r.count("triangle count", 0)?;
    if m < 4 || g < 4 || m.saturating_mul(24).saturating_add(g.saturating_mul(3)) > r.remaining() {
        return Err(CodecError::CageCounts {
            vertices: m,
            triangles: g,
            left: r.remaining(),
        });
    }
    let mut vertices = Vec::with_capacity(m);
    for _ in 0..m {
        vertices.push([r.f64("x")?, r.f64("y")?, r.f64("z")?]);
    }
    let faces = read_faces(&mut r, g, m)?;
    r.finish()?;
    Ok(TriMesh::new(vertices, faces))
}

/// `TRAJ`: the F cages on one grid of `bits` bits, each of the 3m coordinate trajectories
/// wavelet-transformed along time, written position by position across trajectories (so each
/// band's coefficients are contiguous). Returns the payload and the cages as a reader decodes them.
pub(crate) fn encode_traj(cages: &[Vec<Point>], bits: u32) -> (Vec<u8>, Vec<Vec<Point>>) {
    let frames = cages.len();
    let m = cages.first().map_or(0, Vec::len);
    let grid = Grid::fit(cages.iter().flatten(), bits);
    let levels = wavelet::levels_for(frames);
    let q: Vec<Vec<[i64; 3]>> = cages
        .iter()
        .map(|c| c.iter().map(|p| grid.quantise(p)).collect())
        .collect();
    let decoded = q
        .iter()
        .map(|c| c.iter().map(|&v| grid.dequantise(v)).collect())
        .collect();
    let mut coef = vec![0i64; frames * 3 * m]; // trajectory-major: [t * F + k]
    let mut traj = vec![0i64; frames];
    for t in 0..3 * m {
        for (k, c) in q.iter().enumerate() {
            traj[k] = c[t / 3][t % 3];
        }
        wavelet::forward(&mut traj, levels);
        coef[t * frames..(t + 1) * frames].copy_from_slice(&traj);
    }
    let mut out = Vec::new();
    put_u64(&mut out, frames as u64);
    put_u64(&mut out, m as u64);
    put_u32(&mut out, bits);
    put_u32(&mut out, levels);
    put_grid(&mut out, &grid);
    for k in 0..frames {
        for t in 0..3 * m {
            put_ivarint(&mut out, coef[t * frames + k]);
        }
    }
    (out, decoded)
}

pub(crate) fn decode_traj(raw: &[u8], m_expected: usize) -> Msg<Vec<Vec<Point>>> {
    let mut r = Reader::new(raw, "TRAJ");
    let frames = r.count("frame count", 0)?;
    let m = r.count("cage vertex count", 0)?;
    if m != m_expected {
        return Err(CodecError::TrajCageSize {
            found: m,
            expected: m_expected,
        });
    }
    check_bits(r.what(), r.u32()?, 1, 31, "bits")?;
    let levels = check_bits(r.what(), r.u32()?, 0, 10, "wavelet levels")?;
    let grid = read_grid(&mut r)?;
    if frames == 0 || frames.saturating_mul(3 * m) > r.remaining() {
        return Err(CodecError::TrajCounts {
            frames,
            vertices: m,
            left: r.remaining(),
        });
    }
    let mut coef = vec![0i64; frames * 3 * m];
    for k in 0..frames {
        for t in 0..3 * m {
            coef[t * frames + k] = check_q(r.what(), r.ivarint()?, "wavelet coefficient")?;
        }
    }
    r.finish()?;
    let mut cages = vec![vec![[0.0; 3]; m]; frames];
    for t in 0..3 * m {
        let traj = &mut coef[t * frames..(t + 1) * frames];
        wavelet::inverse(traj, levels);
        for (k, &v) in traj.iter().enumerate() {
            let v = check_q(r.what(), v, "cage coordinate")?;
            let c = grid.origin[t % 3] + v as f64 * grid.step;
            if !c.is_finite() {
                return Err(CodecError::TrajNonFinite {
                    frame: k,
                    vertex: t / 3,
                    axis: t % 3,
                });
            }
            cages[k][t / 3][t % 3] = c;
        }
    }
    Ok(cages)
}

/// One quantised residual component: basis vector (3n) and per-frame coefficients (F).
#[derive(Clone, Debug)]
pub(crate) struct Component {
    pub basis_step: f64,
    pub basis_q: Vec<i64>,
    pub coef_step: f64,
    pub coef_q: Vec<i64>,
}

impl Component {
    /// Quantises `values` with a symmetric `bits`-bit quantiser scaled to their largest magnitude.
    pub(crate) fn quantise(values: &[f64], bits: u32) -> (f64, Vec<i64>) {
        let max_abs = values.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let step = scalar_step(max_abs, bits);
        (
            step,
            values.iter().map(|v| (v / step).round() as i64).collect(),
        )
    }
}

/// The decoded residual layer: `basis` 3n × r, `coefs` F × r (dequantised).
#[derive(Clone, Debug)]
pub struct Residual {
    /// Coordinates the basis is expressed in.
    pub frame: ResidualFrame,
    /// 3n × r: column j is component j, entries (vertex i, axis a) at row 3i + a.
    pub basis: Mat<f64>,
    /// F × r: row k holds the coefficients of frame k.
    pub coefs: Mat<f64>,
}

impl Residual {
    /// The residual rank r.
    pub fn rank(&self) -> usize {
        self.basis.ncols()
    }
}

/// `RESI`: r components (r may be 0).
pub(crate) fn encode_resi(
    comps: &[Component],
    n: usize,
    frames: usize,
    frame: ResidualFrame,
    bits: u32,
) -> Vec<u8> {
    let mut out = Vec::new();
    put_u64(&mut out, comps.len() as u64);
    put_u64(&mut out, n as u64);
    put_u64(&mut out, frames as u64);
    out.push(frame as u8);
    put_u32(&mut out, bits);
    for c in comps {
        put_f64(&mut out, c.basis_step);
        put_f64(&mut out, c.coef_step);
    }
    for c in comps {
        for &q in &c.basis_q {
            put_ivarint(&mut out, q);
        }
    }
    for k in 0..frames {
        for c in comps {
            put_ivarint(&mut out, c.coef_q[k]);
        }
    }
    out
}

pub(crate) fn decode_resi(raw: &[u8], n_expected: usize, f_expected: usize) -> Msg<Residual> {
    let mut r = Reader::new(raw, "RESI");
    let rank = r.count("rank", 16)?;
    let n = r.count("vertex count", 0)?;
    let frames = r.count("frame count", 0)?;
    if n != n_expected || frames != f_expected {
        return Err(CodecError::ResiSize {
            vertices: n,
            frames,
            expected_vertices: n_expected,
            expected_frames: f_expected,
        });
    }
    let frame = match r.u8()? {
        0 => ResidualFrame::World,
        1 => ResidualFrame::Local,
        value => return Err(CodecError::ResiFrame { value }),
    };
    check_bits(r.what(), r.u32()?, 2, 31, "bits")?;
    let needed = rank
        .saturating_mul(16)
        .saturating_add(rank.saturating_mul(3 * n))
        .saturating_add(rank.saturating_mul(frames));
    if needed > r.remaining() {
        return Err(CodecError::ResiCounts {
            rank,
            vertices: n,
            frames,
            left: r.remaining(),
        });
    }
    let mut steps = Vec::with_capacity(rank);
    for component in 0..rank {
        let b = r.f64("basis step")?;
        let c = r.f64("coefficient step")?;
        // With |q| ≤ 2^40 a step below 2^900 keeps every dequantised value finite.
        if !(b > 0.0 && c > 0.0 && b < 1e270 && c < 1e270) {
            return Err(CodecError::ResiSteps {
                component,
                basis: b,
                coefficient: c,
            });
        }
        steps.push((b, c));
    }
    let mut basis = Mat::<f64>::zeros(3 * n, rank);
    for j in 0..rank {
        for i in 0..3 * n {
            basis[(i, j)] = check_q(r.what(), r.ivarint()?, "basis value")? as f64 * steps[j].0;
        }
    }
    let mut coefs = Mat::<f64>::zeros(frames, rank);
    for k in 0..frames {
        for j in 0..rank {
            coefs[(k, j)] = check_q(r.what(), r.ivarint()?, "coefficient")? as f64 * steps[j].1;
        }
    }
    r.finish()?;
    Ok(Residual {
        frame,
        basis,
        coefs,
    })
}
