//! Dense f32 matrices on the GPU, stored as row-major tiles of rows, and their products with
//! small matrices: Φ · C for reconstruction and decoding, A · M for maxvol's coefficients.

use crate::Gpu;
use cager::{Error, Point, Result};
use faer::{Mat, MatRef};

/// Rows and columns of C computed by one matmul workgroup.
const BLOCK: u32 = 64;

/// A rows × cols f32 matrix on the GPU, row-major, split into tiles of whole rows that each fit
/// one storage binding.
#[derive(Debug)]
pub struct GpuMatrix {
    tiles: Vec<(wgpu::Buffer, usize)>,
    rows: usize,
    cols: usize,
}

impl GpuMatrix {
    pub(crate) fn from_tiles(tiles: Vec<(wgpu::Buffer, usize)>, rows: usize, cols: usize) -> Self {
        GpuMatrix { tiles, rows, cols }
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.rows
    }

    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.cols
    }

    pub(crate) fn tiles(&self) -> &[(wgpu::Buffer, usize)] {
        &self.tiles
    }

    /// The matrix on the host, widened to f64.
    pub fn to_host(&self, gpu: &Gpu) -> Result<Mat<f64>> {
        let mut out = Mat::<f64>::zeros(self.rows, self.cols);
        let mut r0 = 0;
        for (buf, rows) in &self.tiles {
            let v = gpu.read_f32(buf, rows * self.cols)?;
            for j in 0..self.cols {
                for r in 0..*rows {
                    out[(r0 + r, j)] = v[r * self.cols + j] as f64;
                }
            }
            r0 += rows;
        }
        Ok(out)
    }

    /// The product `self · b` on the GPU, kept there.
    ///
    /// Input: `b` #cols by k, a single tile (a small matrix such as the cages of a block of
    /// frames). Output: #rows by k, tiled as `self`. Errors when the shapes differ or when a
    /// tile of the product would exceed the device's largest storage binding.
    pub fn times_gpu(&self, gpu: &Gpu, b: &GpuMatrix) -> Result<GpuMatrix> {
        if b.rows != self.cols || b.tiles.len() != 1 {
            return Err(Error::Invalid(format!(
                "GPU product: a {} × {} matrix times a {} × {} one in {} tiles (expected {} rows, \
                 one tile)",
                self.rows,
                self.cols,
                b.rows,
                b.cols,
                b.tiles.len(),
                self.cols
            )));
        }
        let k = b.cols;
        let mut tiles = Vec::with_capacity(self.tiles.len());
        let mut enc = gpu.device.create_command_encoder(&Default::default());
        for (a, rows) in &self.tiles {
            let bytes = 4 * (*rows as u64) * k as u64;
            if bytes > gpu.max_binding_bytes() {
                return Err(Error::Invalid(format!(
                    "GPU product: a tile of {rows} × {k} results ({bytes} bytes) exceeds the \
                     device's largest storage binding ({} bytes): multiply fewer columns at a \
                     time",
                    gpu.max_binding_bytes()
                )));
            }
            let c = gpu.storage_zeroed("product", bytes);
            let params = gpu.uniform(&[*rows as u32, self.cols as u32, k as u32, 0]);
            let bg = gpu.bind(&gpu.matmul, &[&params, a, &b.tiles[0].0, &c]);
            {
                let mut pass = enc.begin_compute_pass(&Default::default());
                pass.set_pipeline(&gpu.matmul);
                pass.set_bind_group(0, &bg, &[]);
                pass.dispatch_workgroups(crate::groups(k, BLOCK), crate::groups(*rows, BLOCK), 1);
            }
            tiles.push((c, *rows));
        }
        gpu.queue.submit([enc.finish()]);
        Ok(GpuMatrix::from_tiles(tiles, self.rows, k))
    }

    /// The product `self · b` on the host (f32 on the GPU, widened to f64).
    ///
    /// Input: `b` #cols by k. Output: #rows by k.
    pub fn times(&self, gpu: &Gpu, b: MatRef<f64>) -> Result<Mat<f64>> {
        self.times_gpu(gpu, &gpu.upload(b)?)?.to_host(gpu)
    }
}

impl Gpu {
    /// Uploads a matrix as f32 (row-major tiles that each fit one storage binding).
    ///
    /// Input: `a` any shape. Output: the same matrix on the GPU.
    pub fn upload(&self, a: MatRef<f64>) -> Result<GpuMatrix> {
        let (rows, cols) = a.shape();
        let per = self.tile_rows(cols, BLOCK)?;
        let mut tiles = Vec::new();
        let mut r0 = 0;
        while r0 < rows || (rows == 0 && tiles.is_empty()) {
            let n = per.min(rows - r0);
            let mut v = Vec::with_capacity(n * cols);
            for r in r0..r0 + n {
                v.extend((0..cols).map(|j| a[(r, j)] as f32));
            }
            if v.is_empty() {
                v.push(0.0);
            }
            tiles.push((self.storage("matrix", bytemuck::cast_slice(&v)), n));
            r0 += n;
        }
        Ok(GpuMatrix::from_tiles(tiles, rows, cols))
    }

    /// Reconstructs frames from their cages: frame f is Φ · C_f.
    ///
    /// Inputs: `phi` #P by #CV on the GPU, `cages` F cages of #CV by 3 each.
    /// Output: F frames of #P by 3. Frames are multiplied in blocks whose products fit one
    /// storage binding per tile. Errors when a cage has another size than Φ's columns.
    pub fn reconstruct(&self, phi: &GpuMatrix, cages: &[Vec<Point>]) -> Result<Vec<Vec<Point>>> {
        let m = phi.ncols();
        if let Some((f, c)) = cages.iter().enumerate().find(|(_, c)| c.len() != m) {
            return Err(Error::Invalid(format!(
                "GPU reconstruction: cage {f} has {} vertices, Φ has {m} columns",
                c.len()
            )));
        }
        let tile_rows = phi.tiles().iter().map(|t| t.1).max().unwrap_or(1).max(1) as u64;
        let per_block = (self.max_binding_bytes() / (12 * tile_rows)).max(1) as usize;
        let mut frames = Vec::with_capacity(cages.len());
        for block in cages.chunks(per_block) {
            let k = 3 * block.len();
            let c = Mat::<f64>::from_fn(m, k, |j, col| block[col / 3][j][col % 3]);
            let x = phi.times(self, c.as_ref())?;
            for f in 0..block.len() {
                frames.push(
                    (0..phi.nrows())
                        .map(|i| std::array::from_fn(|d| x[(i, 3 * f + d)]))
                        .collect(),
                );
            }
        }
        Ok(frames)
    }
}

/// Φ held on the GPU for [`cager::pipeline::CageProduct`]: `reconstruct` and `decompress`
/// compute their meshes Φ C_k there (f32, widened to f64).
#[derive(Debug)]
pub struct GpuProduct {
    gpu: Gpu,
    phi: GpuMatrix,
}

impl GpuProduct {
    /// Uploads Φ (n by m, computed elsewhere) as f32.
    pub fn new(gpu: Gpu, phi: MatRef<f64>) -> Result<Self> {
        let phi = gpu.upload(phi)?;
        Ok(GpuProduct { gpu, phi })
    }

    /// Mean value coordinates of `points` (n by 3) in the cage (`cage_vertices` m by 3,
    /// `cage_faces` by 3), computed on the GPU and kept there: Φ never visits the host.
    pub fn mean_value(
        gpu: Gpu,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<Self> {
        let cage = gpu.mvc_cage(cage_vertices, cage_faces)?;
        let phi = gpu.mvc_matrix(&cage, points)?;
        Ok(GpuProduct { gpu, phi })
    }
}

impl cager::pipeline::CageProduct for GpuProduct {
    fn name(&self) -> String {
        self.gpu.name()
    }

    fn vertex_count(&self) -> usize {
        self.phi.nrows()
    }

    /// Errors also when a mesh vertex comes out non-finite (a Φ row the GPU could not compute:
    /// a degenerate cage, or a point far outside it), naming the vertex.
    fn reconstruct(&self, cages: &[Vec<Point>]) -> Result<Vec<Vec<Point>>> {
        let meshes = self.gpu.reconstruct(&self.phi, cages)?;
        for (k, x) in meshes.iter().enumerate() {
            if let Some(i) = x.iter().position(|p| p.iter().any(|c| !c.is_finite())) {
                return Err(Error::Numerical(format!(
                    "GPU reconstruction: mesh vertex {i} of cage {k} is not finite (its \
                     coordinates are not: a degenerate cage, or a point far outside it)"
                )));
            }
        }
        Ok(meshes)
    }
}
