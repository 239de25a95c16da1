//! Reading a `.cgz` file and decoding its frames, a block at a time.

use super::format::{
    parse_file_header, parse_section, tag_str, FILE_HEADER_LEN, REQUIRED, TAG_CAGE, TAG_MESH,
    TAG_META, TAG_RESI, TAG_TRAJ,
};
use super::payload::{decode_cage, decode_mesh, decode_resi, decode_traj, Residual};
use super::{local, CgzMeta, CodecError, ResidualFrame};
use crate::coords::{CageCoordinates, Coordinates};
use crate::pipeline::CageProduct;
use crate::{Error, Point, Result, TriMesh};
use faer::Mat;
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// Frames decoded together: one matrix product Φ · [C_k …] per block. Encoder and decoder use the
/// same block boundaries (multiples of `BLOCK`), so both compute bit-identical base meshes.
pub const BLOCK: usize = 16;

/// Everything in a `.cgz` file, decoded, except Φ.
pub(crate) struct Parsed {
    pub rest_mesh: TriMesh,
    pub rest_cage: TriMesh,
    pub cages: Vec<Vec<Point>>,
    pub residual: Residual,
    pub meta: CgzMeta,
}

/// What [`Decoder::open_with`] asks for the base meshes Φ C_k: given the file's coordinates, rest
/// cage, rest-mesh vertices (n by 3) and decoded cages (F, m by 3 each), a product that holds
/// its own Φ, or `None` for the host's f64 Φ.
pub type ProductMaker<'a> = &'a mut dyn FnMut(
    Coordinates,
    &TriMesh,
    &[Point],
    &[Vec<Point>],
) -> Result<Option<Box<dyn CageProduct>>>;

/// [`parse`], its error naming the file.
fn parse_named(data: &[u8], name: &Path) -> Result<Parsed> {
    parse(data).map_err(|error| Error::Cgz {
        path: name.to_path_buf(),
        error: Box::new(error),
    })
}

/// Errors when `product` holds Φ for another vertex count than the rest mesh of `parsed`.
fn check_product(product: &dyn CageProduct, parsed: &Parsed, name: &Path) -> Result<()> {
    let n = parsed.rest_mesh.vertices.len();
    if product.vertex_count() != n {
        return Err(Error::Invalid(format!(
            "{}: the product ({}) holds Φ for {} vertices, the mesh has {n}",
            name.display(),
            product.name(),
            product.vertex_count(),
        )));
    }
    Ok(())
}

/// A `.cgz` file ready to decode frames.
///
/// Holds the rest mesh, Φ (n × m; or a product that holds its own, see [`Decoder::open_with`]),
/// the F decoded cages (m × 3 each) and the residual layer (3n × r basis, F × r coefficients);
/// frames are produced on demand, [`BLOCK`] at a time.
pub struct Decoder {
    name: PathBuf,
    parsed: Parsed,
    base: Base,
    neighbours: Vec<u32>,
}

/// Where a [`Decoder`]'s base meshes Φ C_k are computed.
enum Base {
    /// From the host's f64 Φ.
    Host(Mat<f64>),
    /// By a product holding its own Φ (e.g. a GPU's), with the host's Φ when one was computed.
    Product(Box<dyn CageProduct>, Option<Mat<f64>>),
}

impl std::fmt::Debug for Decoder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Decoder")
            .field("name", &self.name)
            .field("vertices", &self.vertex_count())
            .field("frames", &self.frame_count())
            .field("rank", &self.residual_rank())
            .finish()
    }
}

/// Parses and validates all sections of `data` (see `docs/codec.md`).
pub(crate) fn parse(data: &[u8]) -> std::result::Result<Parsed, CodecError> {
    let count = parse_file_header(data)?;
    let mut payloads: [Option<Vec<u8>>; 5] = Default::default();
    let mut offset = FILE_HEADER_LEN;
    for s in 0..count {
        if offset >= data.len() {
            return Err(CodecError::SectionCount { count, found: s });
        }
        let sec = parse_section(&data[offset..], offset)?;
        if let Some(i) = REQUIRED.iter().position(|t| *t == sec.tag) {
            if payloads[i].is_some() {
                return Err(CodecError::RepeatedSection {
                    section: tag_str(&sec.tag),
                });
            }
            payloads[i] = Some(sec.payload()?);
        }
        offset += sec.stored_total;
    }
    if offset != data.len() {
        return Err(CodecError::TrailingBytes {
            extra: data.len() - offset,
            count,
        });
    }
    let take = |i: usize| {
        payloads[i]
            .as_deref()
            .ok_or_else(|| CodecError::MissingSection {
                section: tag_str(&REQUIRED[i]),
            })
    };
    debug_assert_eq!(REQUIRED, [TAG_MESH, TAG_CAGE, TAG_TRAJ, TAG_RESI, TAG_META]);
    let rest_mesh = decode_mesh(take(0)?)?;
    let rest_cage = decode_cage(take(1)?)?;
    let cages = decode_traj(take(2)?, rest_cage.vertices.len())?;
    let residual = decode_resi(take(3)?, rest_mesh.vertices.len(), cages.len())?;
    let meta: CgzMeta = serde_json::from_slice(take(4)?).map_err(|e| CodecError::MetaJson {
        error: e.to_string(),
    })?;
    if meta.frame_names.len() != cages.len() {
        return Err(CodecError::MetaFrameCount {
            names: meta.frame_names.len(),
            frames: cages.len(),
        });
    }
    crate::io::check_frame_names(&meta.frame_names)
        .map_err(|error| CodecError::MetaFrameNames { error })?;
    if !(meta.diagonal.is_finite() && meta.diagonal > 0.0) {
        return Err(CodecError::MetaDiagonal {
            diagonal: meta.diagonal,
        });
    }
    Ok(Parsed {
        rest_mesh,
        rest_cage,
        cages,
        residual,
        meta,
    })
}

impl Decoder {
    /// Reads and fully validates the `.cgz` file at `path`, then computes Φ.
    pub fn open(path: &Path) -> Result<Decoder> {
        let data = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        Decoder::from_bytes(&data, path)
    }

    /// As [`Decoder::open`], but first offers `product` the file's coordinates, rest cage,
    /// rest-mesh vertices and cages: a product it returns holds its own Φ (e.g. mean value Φ on
    /// a GPU, or a [`crate::coords::TopK`]) and the host never computes or holds the dense Φ;
    /// `None` takes the host's f64 Φ as `open` does.
    pub fn open_with(path: &Path, product: ProductMaker<'_>) -> Result<Decoder> {
        let data = std::fs::read(path).map_err(|e| Error::io(path, e))?;
        let parsed = parse_named(&data, path)?;
        let coords = parsed
            .meta
            .coords()
            .map_err(|e| Error::file(path, e.to_string()))?;
        match product(
            coords,
            &parsed.rest_cage,
            &parsed.rest_mesh.vertices,
            &parsed.cages,
        )? {
            Some(p) => {
                check_product(p.as_ref(), &parsed, path)?;
                Ok(Decoder::new(parsed, Base::Product(p, None), path))
            }
            None => Decoder::with_host_phi(parsed, path),
        }
    }

    /// As [`Decoder::open`] on bytes held in memory; `name` only names them in errors.
    pub fn from_bytes(data: &[u8], name: &Path) -> Result<Decoder> {
        Decoder::with_host_phi(parse_named(data, name)?, name)
    }

    /// Computes the host's f64 Φ of `parsed`.
    fn with_host_phi(parsed: Parsed, name: &Path) -> Result<Decoder> {
        let coords = parsed
            .meta
            .coords()
            .map_err(|e| Error::file(name, e.to_string()))?;
        // A mutated rest cage can be closed and oriented yet so degenerate that Φ is not finite
        // (every frame would decode to NaN): `coords` refuses it, naming the mesh vertex.
        let phi = coords
            .compute(
                &parsed.rest_cage.vertices,
                &parsed.rest_cage.faces,
                &parsed.rest_mesh.vertices,
            )
            .map_err(|e| match e {
                Error::DegenerateCage { vertex, .. } => Error::file(
                    name,
                    format!(
                        "the rest cage gives non-finite coordinates at mesh vertex {vertex} \
                         (a degenerate cage)"
                    ),
                ),
                e => Error::file(name, format!("cannot compute the coordinates: {e}")),
            })?;
        Ok(Decoder::with_phi(parsed, phi, name))
    }

    /// A decoder over parsed content and its (already computed) Φ.
    pub(crate) fn with_phi(parsed: Parsed, phi: Mat<f64>, name: &Path) -> Decoder {
        Decoder::new(parsed, Base::Host(phi), name)
    }

    fn new(parsed: Parsed, base: Base, name: &Path) -> Decoder {
        crate::parallel::fix_linear_algebra_parallelism();
        let neighbours =
            local::tangent_neighbours(parsed.rest_mesh.vertices.len(), &parsed.rest_mesh.faces);
        Decoder {
            name: name.to_path_buf(),
            parsed,
            base,
            neighbours,
        }
    }

    /// Computes the base meshes Φ C_k with `product` (which must hold this file's Φ, e.g. a
    /// GPU's f32 copy of [`Decoder::phi`]) instead of the CPU's f64 Φ; the residual layer is
    /// still added on the CPU. Errors when its vertex count is not the mesh's.
    pub fn set_product(&mut self, product: Box<dyn CageProduct>) -> Result<()> {
        check_product(product.as_ref(), &self.parsed, &self.name)?;
        let host = match std::mem::replace(&mut self.base, Base::Product(product, None)) {
            Base::Host(phi) => Some(phi),
            Base::Product(_, phi) => phi,
        };
        if let Base::Product(_, slot) = &mut self.base {
            *slot = host;
        }
        Ok(())
    }

    /// Φ, n × m: the coordinates of the rest mesh in the rest cage; `None` when a product
    /// given to [`Decoder::open_with`] holds its own.
    pub fn phi(&self) -> Option<faer::MatRef<'_, f64>> {
        match &self.base {
            Base::Host(phi) | Base::Product(_, Some(phi)) => Some(phi.as_ref()),
            Base::Product(_, None) => None,
        }
    }

    /// Gives Φ back (the encoder reuses it across verification rounds).
    pub(crate) fn into_phi(self) -> Option<Mat<f64>> {
        match self.base {
            Base::Host(phi) => Some(phi),
            Base::Product(_, phi) => phi,
        }
    }

    /// Number of frames F.
    pub fn frame_count(&self) -> usize {
        self.parsed.cages.len()
    }
    /// Number of mesh vertices n.
    pub fn vertex_count(&self) -> usize {
        self.parsed.rest_mesh.vertices.len()
    }
    /// Triangles of every frame (indices < n).
    pub fn faces(&self) -> &[[usize; 3]] {
        &self.parsed.rest_mesh.faces
    }
    /// The decoded rest mesh (positions on the stored grid).
    pub fn rest_mesh(&self) -> &TriMesh {
        &self.parsed.rest_mesh
    }
    /// The rest cage (exact).
    pub fn rest_cage(&self) -> &TriMesh {
        &self.parsed.rest_cage
    }
    /// The decoded cage of every frame: F × m × 3.
    pub fn cages(&self) -> &[Vec<Point>] {
        &self.parsed.cages
    }
    /// The residual layer (rank 0 when the cage alone met the bound).
    pub fn residual(&self) -> &Residual {
        &self.parsed.residual
    }
    /// Residual rank r.
    pub fn residual_rank(&self) -> usize {
        self.parsed.residual.rank()
    }
    /// The `META` section.
    pub fn meta(&self) -> &CgzMeta {
        &self.parsed.meta
    }
    /// Name of frame `k` (a plain file name stem).
    pub fn frame_name(&self, k: usize) -> &str {
        &self.parsed.meta.frame_names[k]
    }
    /// Number of blocks, ceil(F / [`BLOCK`]).
    pub fn block_count(&self) -> usize {
        self.frame_count().div_ceil(BLOCK)
    }

    /// Frames `BLOCK·b ..` (at most [`BLOCK`] of them), n × 3 each. Panics if `b >= block_count()`;
    /// errors only when a product set with [`Decoder::set_product`] fails.
    pub fn decode_block(&self, b: usize) -> Result<Vec<Vec<Point>>> {
        let start = b * BLOCK;
        let end = (start + BLOCK).min(self.frame_count());
        assert!(
            start < end,
            "block {b} is beyond the {} frames",
            self.frame_count()
        );
        let cages = &self.parsed.cages[start..end];
        let mut meshes = match &self.base {
            Base::Product(p, _) => p
                .reconstruct(cages)
                .map_err(|e| Error::file(&self.name, format!("cannot decode block {b}: {e}")))?,
            Base::Host(phi) => crate::pipeline::reconstruct_block(phi, cages),
        };
        let res = &self.parsed.residual;
        let r = res.rank();
        if r == 0 {
            return Ok(meshes);
        }
        let coefs = Mat::<f64>::from_fn(r, end - start, |j, i| res.coefs[(start + i, j)]);
        let d = &res.basis * &coefs;
        let faces = &self.parsed.rest_mesh.faces;
        meshes.par_iter_mut().enumerate().for_each(|(i, x)| {
            let col = d.col(i);
            match res.frame {
                ResidualFrame::World => {
                    for (v, p) in x.iter_mut().enumerate() {
                        for a in 0..3 {
                            p[a] += col[3 * v + a];
                        }
                    }
                }
                ResidualFrame::Local => {
                    let frames = local::frames(x, faces, &self.neighbours);
                    for (v, p) in x.iter_mut().enumerate() {
                        let w = local::to_world(
                            &frames[v],
                            &[col[3 * v], col[3 * v + 1], col[3 * v + 2]],
                        );
                        for a in 0..3 {
                            p[a] += w[a];
                        }
                    }
                }
            }
        });
        Ok(meshes)
    }

    /// Frame `k` alone (decodes its block). Errors if `k >= frame_count()`.
    pub fn frame(&self, k: usize) -> Result<Vec<Point>> {
        if k >= self.frame_count() {
            return Err(Error::Invalid(format!(
                "{}: frame {k} is beyond the {} frames",
                self.name.display(),
                self.frame_count()
            )));
        }
        Ok(self.decode_block(k / BLOCK)?.swap_remove(k % BLOCK))
    }

    /// Every frame in order, decoded a block at a time: (frame index, n × 3 positions), or the
    /// error of a failing product (see [`Decoder::decode_block`]).
    pub fn frames(&self) -> impl Iterator<Item = Result<(usize, Vec<Point>)>> + '_ {
        (0..self.block_count()).flat_map(move |b| {
            let block: Vec<Result<(usize, Vec<Point>)>> = match self.decode_block(b) {
                Ok(meshes) => meshes
                    .into_iter()
                    .enumerate()
                    .map(|(i, x)| Ok((b * BLOCK + i, x)))
                    .collect(),
                Err(e) => vec![Err(e)],
            };
            block
        })
    }
}
