//! GPU compute for cager through wgpu (Vulkan, Metal, DX12; WGSL kernels): mean value
//! coordinates Φ of many points ([`Gpu::mean_value_coordinates`]), the products Φ · C that
//! reconstruct or decode frames ([`GpuMatrix::times`]) and maxvol's swap loop
//! ([`Gpu::square_maxvol_from`]).
//!
//! Everything on the GPU is f32 (WGSL has no f64): on the crane against its 500-face cage, Φ
//! agrees with cager's f64 MVC within 1e-5 on 99.6 % of the rows and 2.6e-4 at worst (points
//! near the tight cage; `tests/kernels.rs`, docs/coordinates.md), products to f32 rounding of
//! their sums. Work is split into tiles of rows
//! so that every buffer fits the device's `max_storage_buffer_binding_size` and
//! `max_buffer_size`. The CPU code in `cager` stays the reference and the fallback.

mod matmul;
mod maxvol;
mod mvc;

pub use matmul::{GpuMatrix, GpuProduct};
pub use mvc::MvcCage;

use cager::{Error, Result};
use wgpu::util::DeviceExt;

/// Threads per workgroup of the one-dimensional kernels (MVC, maxvol).
const WORKGROUP: u32 = 64;

/// An open GPU: adapter, device and queue, with the compiled kernels.
pub struct Gpu {
    device: wgpu::Device,
    queue: wgpu::Queue,
    info: wgpu::AdapterInfo,
    limits: wgpu::Limits,
    mvc: wgpu::ComputePipeline,
    matmul: wgpu::ComputePipeline,
    maxvol: maxvol::Pipelines,
}

impl std::fmt::Debug for Gpu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Gpu")
            .field("adapter", &self.name())
            .finish()
    }
}

impl Gpu {
    /// Opens the best adapter (high performance preferred) on Vulkan, Metal or DX12, with the
    /// adapter's own limits (so large storage buffers are allowed where the device has them).
    ///
    /// Errors (`Error::Invalid`) when no adapter exists, naming what to install, or when the
    /// device cannot be opened.
    pub fn new() -> Result<Self> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
            backends: wgpu::Backends::PRIMARY,
            ..wgpu::InstanceDescriptor::new_without_display_handle()
        });
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            ..Default::default()
        }))
        .map_err(|e| {
            Error::Invalid(format!(
                "no GPU adapter ({e}): this machine has no Vulkan, Metal or DX12 device (on \
                 Linux without a GPU, Mesa's CPU driver lavapipe provides one: apt-get install \
                 mesa-vulkan-drivers); use --device cpu"
            ))
        })?;
        let info = adapter.get_info();
        let limits = adapter.limits();
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("cager"),
            required_limits: limits.clone(),
            ..Default::default()
        }))
        .map_err(|e| Error::Invalid(format!("GPU {}: cannot open the device: {e}", info.name)))?;
        let module = |label: &str, src: &str| {
            device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(src.into()),
            })
        };
        let pipeline = |m: &wgpu::ShaderModule, entry: &str| {
            device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(entry),
                layout: None,
                module: m,
                entry_point: Some(entry),
                compilation_options: Default::default(),
                cache: None,
            })
        };
        let mvc_module = module("mvc", include_str!("shaders/mvc.wgsl"));
        let matmul_module = module("matmul", include_str!("shaders/matmul.wgsl"));
        let maxvol = maxvol::Pipelines::new(&device);
        Ok(Gpu {
            mvc: pipeline(&mvc_module, "main"),
            matmul: pipeline(&matmul_module, "main"),
            maxvol,
            device,
            queue,
            info,
            limits,
        })
    }

    /// The adapter, as "name (backend, device type)", e.g. "llvmpipe (LLVM 15.0.6, 256 bits)
    /// (Vulkan, Cpu)".
    pub fn name(&self) -> String {
        format!(
            "{} ({:?}, {:?})",
            self.info.name, self.info.backend, self.info.device_type
        )
    }

    /// Whether the adapter is a software rasteriser on the CPU (lavapipe, WARP).
    pub fn is_software(&self) -> bool {
        self.info.device_type == wgpu::DeviceType::Cpu
    }

    /// Largest storage buffer one binding may hold, in bytes (the device's limit, capped by the
    /// largest buffer and by u32 indexing of f32 elements).
    pub fn max_binding_bytes(&self) -> u64 {
        self.limits
            .max_storage_buffer_binding_size
            .min(self.limits.max_buffer_size)
            .min(u32::MAX as u64)
    }

    /// Rows per tile for a row-major matrix of `cols` f32 columns: as many as fit one binding
    /// and one dispatch of `rows_per_group` rows per workgroup.
    fn tile_rows(&self, cols: usize, rows_per_group: u32) -> Result<usize> {
        let row_bytes = 4 * cols.max(1) as u64;
        let by_size = self.max_binding_bytes() / row_bytes;
        let by_dispatch =
            self.limits.max_compute_workgroups_per_dimension as u64 * rows_per_group as u64;
        let rows = by_size.min(by_dispatch);
        if rows == 0 {
            return Err(Error::Invalid(format!(
                "GPU {}: one row of {cols} f32 values exceeds the largest storage buffer ({} bytes)",
                self.info.name,
                self.max_binding_bytes()
            )));
        }
        Ok(rows as usize)
    }

    fn storage(&self, label: &str, data: &[u8]) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some(label),
                contents: data,
                usage: wgpu::BufferUsages::STORAGE
                    | wgpu::BufferUsages::COPY_SRC
                    | wgpu::BufferUsages::COPY_DST,
            })
    }

    fn storage_zeroed(&self, label: &str, bytes: u64) -> wgpu::Buffer {
        self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: bytes.max(16),
            usage: wgpu::BufferUsages::STORAGE
                | wgpu::BufferUsages::COPY_SRC
                | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    fn uniform(&self, data: &[u32]) -> wgpu::Buffer {
        self.device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("params"),
                contents: bytemuck::cast_slice(data),
                usage: wgpu::BufferUsages::UNIFORM,
            })
    }

    fn bind(&self, pipeline: &wgpu::ComputePipeline, buffers: &[&wgpu::Buffer]) -> wgpu::BindGroup {
        let entries: Vec<wgpu::BindGroupEntry> = buffers
            .iter()
            .enumerate()
            .map(|(i, b)| wgpu::BindGroupEntry {
                binding: i as u32,
                resource: b.as_entire_binding(),
            })
            .collect();
        self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        })
    }

    /// Waits for all submitted work (for timings).
    pub fn wait(&self) -> Result<()> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| Error::Numerical(format!("GPU {}: {e}", self.info.name)))
    }

    /// Copies `bytes` bytes of `src` from `offset` back to the host.
    fn read(&self, src: &wgpu::Buffer, offset: u64, bytes: u64) -> Result<Vec<u8>> {
        let staging = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: bytes.max(4),
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut enc = self.device.create_command_encoder(&Default::default());
        enc.copy_buffer_to_buffer(src, offset, &staging, 0, bytes);
        self.queue.submit([enc.finish()]);
        let (tx, rx) = std::sync::mpsc::channel();
        staging.map_async(wgpu::MapMode::Read, .., move |r| {
            let _ = tx.send(r);
        });
        self.wait()?;
        rx.recv()
            .map_err(|e| Error::Numerical(format!("GPU {}: readback lost: {e}", self.info.name)))?
            .map_err(|e| {
                Error::Numerical(format!("GPU {}: readback failed: {e}", self.info.name))
            })?;
        let out = staging
            .get_mapped_range(..)
            .map_err(|e| Error::Numerical(format!("GPU {}: readback failed: {e}", self.info.name)))?
            .to_vec();
        staging.unmap();
        Ok(out)
    }

    /// Copies `len` f32 values of `src` back to the host.
    fn read_f32(&self, src: &wgpu::Buffer, len: usize) -> Result<Vec<f32>> {
        let bytes = self.read(src, 0, 4 * len as u64)?;
        Ok(bytemuck::pod_collect_to_vec(&bytes[..4 * len]))
    }
}

/// Groups of `per` items covering `n` items.
fn groups(n: usize, per: u32) -> u32 {
    n.div_ceil(per as usize) as u32
}
