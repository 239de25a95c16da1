//! maxvol's swap loop on the GPU: B = A A\[I\]⁻¹ stays on the device, the host keeps the r × r
//! parts (the inverse of A\[I\] in f64) and reads back only the swaps.

use crate::{groups, Gpu};
use cager::maxvol::{MaxvolOptions, Selection};
use cager::{Error, Result};
use faer::linalg::solvers::DenseSolveCore;
use faer::{Mat, MatRef};

/// Workgroups of the max sweep (each 256 threads striding over B).
const PARTS: u32 = 512;

/// Swap iterations queued per submission before the host reads the state.
const BATCH: usize = 16;

/// The maxvol kernels, with their shared bind-group layout.
pub(crate) struct Pipelines {
    pub layout: wgpu::BindGroupLayout,
    pub partial: wgpu::ComputePipeline,
    pub finish: wgpu::ComputePipeline,
    pub prep: wgpu::ComputePipeline,
}

impl Pipelines {
    pub(crate) fn new(device: &wgpu::Device) -> Self {
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("maxvol"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shaders/maxvol.wgsl").into()),
        });
        let entry = |binding: u32, ty: wgpu::BufferBindingType| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::COMPUTE,
            ty: wgpu::BindingType::Buffer {
                ty,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let mut entries = vec![entry(0, wgpu::BufferBindingType::Uniform)];
        entries.extend(
            (1..7).map(|b| entry(b, wgpu::BufferBindingType::Storage { read_only: false })),
        );
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("maxvol"),
            entries: &entries,
        });
        let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("maxvol"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = |name: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(name),
                layout: Some(&pl),
                module: &module,
                entry_point: Some(name),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        Pipelines {
            partial: pipeline("reduce_partial"),
            finish: pipeline("reduce_final"),
            prep: pipeline("prep"),
            layout,
        }
    }
}

impl Gpu {
    /// Square maxvol from given starting rows, as `cager::maxvol::square_maxvol_from`, with the
    /// swap loop on the GPU in f32.
    ///
    /// Inputs:
    ///   a      n by r matrix, n >= r, finite
    ///   start  r distinct row indices in 0..n with A\[start\] nonsingular
    ///   opts   options (delta and max_iters as on the CPU; recompute_every: see below)
    /// Output: Selection (rows\[j\] the row in position j; max_coefficient = max |A A\[rows\]⁻¹|
    /// from a B recomputed from scratch, in f32).
    ///
    /// B is recomputed as A · A\[rows\]⁻¹ (the inverse in f64 on the host, the product on the GPU)
    /// at the start, every `recompute_every` swaps and before convergence is declared.
    pub fn square_maxvol_from(
        &self,
        a: MatRef<f64>,
        start: &[usize],
        opts: &MaxvolOptions,
    ) -> Result<Selection> {
        let (n, r) = a.shape();
        check(a, start, opts)?;
        if (n as u64) * (r as u64) >= u32::MAX as u64 {
            return Err(Error::Invalid(format!(
                "GPU maxvol: {n} × {r} entries exceed u32 indexing"
            )));
        }
        let a_dev = self.upload(a)?;
        if a_dev.tiles().len() != 1 {
            return Err(Error::Invalid(format!(
                "GPU maxvol: the {n} × {r} matrix exceeds one storage binding ({} bytes)",
                self.max_binding_bytes()
            )));
        }
        let max_iters = if opts.max_iters == 0 {
            100 * r
        } else {
            opts.max_iters
        };
        let per_round = if opts.recompute_every == 0 {
            max_iters
        } else {
            opts.recompute_every
        };
        let limit = (1.0 + opts.delta) as f32;
        let params = self.uniform(&[n as u32, r as u32, limit.to_bits(), PARTS]);
        let state = self.storage_zeroed("maxvol state", 32);
        let col = self.storage_zeroed("maxvol column", 4 * n as u64);
        let rowv = self.storage_zeroed("maxvol row", 4 * r as u64);
        let partial = self.storage_zeroed("maxvol partial", 8 * PARTS as u64);
        let history = self.storage_zeroed("maxvol history", 4 * (per_round as u64 + 1));

        let mut rows = start.to_vec();
        let mut iterations = 0;
        loop {
            let cap = per_round.min(max_iters - iterations);
            let b = a_dev.times_gpu(self, &self.upload(inverse_rows(a, &rows)?.as_ref())?)?;
            let bind = self.device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("maxvol"),
                layout: &self.maxvol.layout,
                entries: &[
                    &params,
                    &b.tiles()[0].0,
                    &state,
                    &col,
                    &rowv,
                    &partial,
                    &history,
                ]
                .iter()
                .enumerate()
                .map(|(i, buf)| wgpu::BindGroupEntry {
                    binding: i as u32,
                    resource: buf.as_entire_binding(),
                })
                .collect::<Vec<_>>(),
            });
            self.queue.write_buffer(
                &state,
                0,
                bytemuck::cast_slice(&[0u32, 0, 0, 0, cap as u32, 0, 0, 0]),
            );
            let st = loop {
                let mut enc = self.device.create_command_encoder(&Default::default());
                {
                    let mut pass = enc.begin_compute_pass(&Default::default());
                    for _ in 0..BATCH.min(cap + 1) {
                        for (p, g) in [
                            (&self.maxvol.partial, PARTS),
                            (&self.maxvol.finish, 1),
                            (&self.maxvol.prep, groups(n.max(r), 256)),
                        ] {
                            pass.set_pipeline(p);
                            pass.set_bind_group(0, &bind, &[]);
                            pass.dispatch_workgroups(g, 1, 1);
                        }
                    }
                }
                self.queue.submit([enc.finish()]);
                let st: Vec<u32> = bytemuck::pod_collect_to_vec(&self.read(&state, 0, 32)?);
                if st[2] != 0 {
                    break st;
                }
            };
            let swaps = st[3] as usize;
            if swaps > 0 {
                let keys: Vec<u32> =
                    bytemuck::pod_collect_to_vec(&self.read(&history, 0, 4 * swaps as u64)?);
                for k in keys {
                    let (i, j) = (k as usize % n, k as usize / n);
                    rows[j] = i;
                }
            }
            iterations += swaps;
            let val = f32::from_bits(st[1]) as f64;
            if swaps == 0 {
                return Ok(Selection {
                    rows,
                    iterations,
                    max_coefficient: val,
                    converged: val <= 1.0 + opts.delta,
                });
            }
        }
    }
}

/// A\[rows\]⁻¹ (r × r, f64), or a Numerical error when A\[rows\] is singular.
fn inverse_rows(a: MatRef<f64>, rows: &[usize]) -> Result<Mat<f64>> {
    let r = a.ncols();
    let sub = Mat::<f64>::from_fn(r, r, |i, j| a[(rows[i], j)]);
    let inv = sub.partial_piv_lu().inverse();
    if inv.col_iter().any(|c| c.iter().any(|v| !v.is_finite())) {
        return Err(Error::Numerical(
            "GPU maxvol: the selected rows form a singular submatrix".into(),
        ));
    }
    Ok(inv)
}

/// The argument checks of `cager::maxvol::square_maxvol_from`.
fn check(a: MatRef<f64>, start: &[usize], opts: &MaxvolOptions) -> Result<()> {
    let (n, r) = a.shape();
    if r == 0 || n < r {
        return Err(Error::Invalid(format!(
            "GPU maxvol: a {n} × {r} matrix (expected n >= r >= 1)"
        )));
    }
    if !(opts.delta.is_finite() && opts.delta >= 0.0) {
        return Err(Error::Invalid(format!(
            "GPU maxvol: delta {} (expected a finite value >= 0)",
            opts.delta
        )));
    }
    if let Some((i, j)) =
        (0..r).find_map(|j| (0..n).find(|&i| !a[(i, j)].is_finite()).map(|i| (i, j)))
    {
        return Err(Error::Invalid(format!(
            "GPU maxvol: entry ({i}, {j}) is not finite"
        )));
    }
    if start.len() != r {
        return Err(Error::Invalid(format!(
            "GPU maxvol: {} starting rows for a matrix with {r} columns",
            start.len()
        )));
    }
    let mut seen = vec![false; n];
    for &i in start {
        if i >= n || std::mem::replace(&mut seen[i], true) {
            return Err(Error::Invalid(format!(
                "GPU maxvol: starting row {i} out of range (n = {n}) or repeated"
            )));
        }
    }
    Ok(())
}
