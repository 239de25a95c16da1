//! Mean value coordinates on the GPU: the cage uploaded once, points in tiles.

use crate::{groups, Gpu, GpuMatrix, WORKGROUP};
use cager::coords::MeanValueCage;
use cager::mesh::bounding_box_diagonal;
use cager::{Error, Point, Result};
use faer::Mat;

/// Distance tolerance of the limit cases (vertex, edge, face), in units of f32 ε times the
/// cage's size.
const TOL_ULPS: f64 = 16.0;

/// A cage on the GPU for mean value coordinates: vertices relative to the cage's bounding-box
/// centre (so that f32 keeps the digits of the differences CV_j − x), faces, tolerance.
#[derive(Debug)]
pub struct MvcCage {
    centre: Point,
    vertices: wgpu::Buffer,
    faces: wgpu::Buffer,
    m: usize,
    nf: usize,
    tol2: f32,
}

impl MvcCage {
    /// Number of cage vertices (#CV, the columns of Φ).
    pub fn num_vertices(&self) -> usize {
        self.m
    }
}

impl Gpu {
    /// Uploads a cage for [`Gpu::mvc_matrix`] and [`Gpu::mean_value_coordinates`].
    ///
    /// Inputs: `cage_vertices` #CV by 3, `cage_faces` #CF by 3 zero-based indices, consistently
    /// oriented. Errors as `cager::coords::MeanValueCage::new` (empty cage, index out of range,
    /// non-finite coordinate).
    pub fn mvc_cage(&self, cage_vertices: &[Point], cage_faces: &[[usize; 3]]) -> Result<MvcCage> {
        MeanValueCage::new(cage_vertices, cage_faces)?;
        let (lo, hi) = cage_vertices.iter().fold(
            ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
            |(lo, hi), v| {
                (
                    std::array::from_fn(|k| lo[k].min(v[k])),
                    std::array::from_fn(|k| hi[k].max(v[k])),
                )
            },
        );
        let centre: Point = std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]));
        let cv: Vec<f32> = cage_vertices
            .iter()
            .flat_map(|v| {
                [
                    (v[0] - centre[0]) as f32,
                    (v[1] - centre[1]) as f32,
                    (v[2] - centre[2]) as f32,
                    0.0,
                ]
            })
            .collect();
        let f: Vec<u32> = cage_faces
            .iter()
            .flat_map(|t| [t[0] as u32, t[1] as u32, t[2] as u32, 0])
            .collect();
        let tol = TOL_ULPS * f32::EPSILON as f64 * bounding_box_diagonal(cage_vertices);
        Ok(MvcCage {
            centre,
            vertices: self.storage("cage vertices", bytemuck::cast_slice(&cv)),
            faces: self.storage("cage faces", bytemuck::cast_slice(&f)),
            m: cage_vertices.len(),
            nf: cage_faces.len(),
            tol2: (tol * tol) as f32,
        })
    }

    /// Φ of `points` against `cage`, kept on the GPU (row-major f32 tiles): the input of
    /// [`GpuMatrix::times`] without a round trip through the host.
    ///
    /// Input: `points` #P by 3. Output: Φ, #P by #CV. Errors for a non-finite point.
    pub fn mvc_matrix(&self, cage: &MvcCage, points: &[Point]) -> Result<GpuMatrix> {
        if let Some((i, p)) = points
            .iter()
            .enumerate()
            .find(|(_, p)| p.iter().any(|c| !c.is_finite()))
        {
            return Err(Error::Invalid(format!(
                "mean value coordinates (GPU): point {i} is not finite ({p:?})"
            )));
        }
        let rows_per_tile = self.tile_rows(cage.m, WORKGROUP)?;
        let mut tiles = Vec::new();
        for chunk in points.chunks(rows_per_tile.max(1)) {
            let pts: Vec<f32> = chunk
                .iter()
                .flat_map(|p| {
                    [
                        (p[0] - cage.centre[0]) as f32,
                        (p[1] - cage.centre[1]) as f32,
                        (p[2] - cage.centre[2]) as f32,
                        0.0,
                    ]
                })
                .collect();
            let pts = self.storage("points", bytemuck::cast_slice(&pts));
            let phi = self.storage_zeroed("phi", 4 * (chunk.len() * cage.m) as u64);
            let params = self.uniform(&[
                chunk.len() as u32,
                cage.m as u32,
                cage.nf as u32,
                0,
                cage.tol2.to_bits(),
                0,
                0,
                0,
            ]);
            let bg = self.bind(
                &self.mvc,
                &[&params, &cage.vertices, &cage.faces, &pts, &phi],
            );
            let mut enc = self.device.create_command_encoder(&Default::default());
            {
                let mut pass = enc.begin_compute_pass(&Default::default());
                pass.set_pipeline(&self.mvc);
                pass.set_bind_group(0, &bg, &[]);
                pass.dispatch_workgroups(groups(chunk.len(), WORKGROUP), 1, 1);
            }
            self.queue.submit([enc.finish()]);
            tiles.push((phi, chunk.len()));
        }
        Ok(GpuMatrix::from_tiles(tiles, points.len(), cage.m))
    }

    /// Mean value coordinates of many points on the GPU, as cager's
    /// `coords::mean_value_coordinates` (f32 accuracy, widened to f64).
    ///
    /// Inputs: `cage_vertices` #CV by 3, `cage_faces` #CF by 3, `points` #P by 3.
    /// Output: Φ, #P by #CV (rows sum to 1 and reproduce the point, to f32 rounding).
    pub fn mean_value_coordinates(
        &self,
        cage_vertices: &[Point],
        cage_faces: &[[usize; 3]],
        points: &[Point],
    ) -> Result<Mat<f64>> {
        let cage = self.mvc_cage(cage_vertices, cage_faces)?;
        let phi = self.mvc_matrix(&cage, points)?.to_host(self)?;
        if let Some(i) =
            (0..phi.nrows()).find(|&i| (0..phi.ncols()).any(|j| !phi[(i, j)].is_finite()))
        {
            return Err(Error::Numerical(format!(
                "mean value coordinates (GPU): point {i} gets non-finite coordinates (a \
                 degenerate cage, or a point far outside it)"
            )));
        }
        Ok(phi)
    }
}
