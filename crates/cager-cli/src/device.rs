//! `--device cpu|gpu|auto`: where the commands that compute Φ compute mean value coordinates,
//! and where `reconstruct` and `decompress` compute their meshes Φ C.
//!
//! The GPU engine (the `cager-gpu` crate: wgpu compute, f32) exists only in a binary built with
//! the `gpu` feature; `cpu` (cager's f64 MVC) always works.

use anyhow::Result;
use cager::coords::MeanValueEngine;
use cager::pipeline::CageProduct;
use cager::{Point, TriMesh};
use faer::MatRef;
use std::sync::Arc;

/// Where mean value coordinates, or the meshes Φ C, are computed.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Device {
    /// The CPU, in f64 (the reference).
    #[default]
    Cpu,
    /// The GPU (f32, wgpu: Vulkan, Metal or DX12); an error when none exists or the binary was
    /// built without the `gpu` feature.
    Gpu,
    /// A hardware GPU when the binary has the `gpu` feature and one exists, else the CPU
    /// (software adapters such as lavapipe are slower than the CPU code and are not chosen).
    Auto,
}

impl Device {
    /// The engine for `SequenceOptions::mvc_engine`: `None` for the CPU. Says on stderr which
    /// GPU computes Φ when one does.
    pub fn mvc_engine(self) -> Result<Option<Arc<dyn MeanValueEngine>>> {
        let engine = match self {
            Device::Cpu => None,
            Device::Gpu => Some(gpu::open(false)?),
            Device::Auto => gpu::open(true).ok(),
        };
        if let Some(e) = &engine {
            eprintln!("mean value coordinates on the GPU: {}", e.name());
        }
        Ok(engine)
    }
}

/// No (suitable) GPU, or none in this build: `--device auto` then takes the CPU.
#[derive(Debug)]
struct NoGpu(String);

impl std::fmt::Display for NoGpu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NoGpu {}

/// What the GPU's Φ for [`Device::cage_product`] is made from.
// Read by the GPU engine only: a build without the feature refuses before looking.
#[cfg_attr(not(feature = "gpu"), allow(dead_code))]
#[derive(Clone, Copy)]
pub enum PhiFrom<'a> {
    /// The mean value coordinates of these points in this cage, computed on the GPU (so the
    /// host never holds Φ).
    MeanValue(&'a TriMesh, &'a [Point]),
    /// Φ computed on the host, uploaded.
    Host(MatRef<'a, f64>),
}

impl Device {
    /// Where `reconstruct` and `decompress` compute Φ C_k: `None` for the CPU's f64 Φ. Says on
    /// stderr which GPU computes.
    pub fn cage_product(self, phi: PhiFrom<'_>) -> Result<Option<Box<dyn CageProduct>>> {
        let product = match self {
            Device::Cpu => return Ok(None),
            Device::Gpu => gpu::product(false, phi)?,
            Device::Auto => match gpu::product(true, phi) {
                Ok(p) => p,
                Err(e) => {
                    if !e.is::<NoGpu>() {
                        eprintln!("note: the GPU cannot compute the meshes ({e:#}): on the CPU");
                    }
                    return Ok(None);
                }
            },
        };
        eprintln!(
            "meshes Φ · C on the GPU (f32): {}{}",
            product.name(),
            match phi {
                PhiFrom::MeanValue(..) => ", mean value Φ computed there",
                PhiFrom::Host(_) => "",
            }
        );
        Ok(Some(product))
    }
}

#[cfg(feature = "gpu")]
mod gpu {
    use super::NoGpu;
    use anyhow::Result;
    use cager::coords::MeanValueEngine;
    use cager::Point;
    use std::sync::Arc;

    /// The GPU as a [`MeanValueEngine`].
    #[derive(Debug)]
    struct Engine(cager_gpu::Gpu);

    impl MeanValueEngine for Engine {
        fn name(&self) -> String {
            self.0.name()
        }
        fn mean_value_coordinates(
            &self,
            cage_vertices: &[Point],
            cage_faces: &[[usize; 3]],
            points: &[Point],
        ) -> cager::Result<faer::Mat<f64>> {
            self.0
                .mean_value_coordinates(cage_vertices, cage_faces, points)
        }
    }

    /// Opens the GPU; with `hardware_only` a software adapter counts as none.
    pub fn open(hardware_only: bool) -> Result<Arc<dyn MeanValueEngine>> {
        Ok(Arc::new(Engine(device(hardware_only)?)))
    }

    /// The GPU, or [`NoGpu`] when there is none (or only a software one and `hardware_only`).
    fn device(hardware_only: bool) -> Result<cager_gpu::Gpu> {
        let gpu = cager_gpu::Gpu::new().map_err(|e| anyhow::Error::new(NoGpu(e.to_string())))?;
        if hardware_only && gpu.is_software() {
            return Err(NoGpu(format!("only a software GPU adapter: {}", gpu.name())).into());
        }
        Ok(gpu)
    }

    /// Φ on the GPU (see [`super::Device::cage_product`]).
    pub fn product(
        hardware_only: bool,
        phi: super::PhiFrom<'_>,
    ) -> Result<Box<dyn cager::pipeline::CageProduct>> {
        let gpu = device(hardware_only)?;
        Ok(Box::new(match phi {
            super::PhiFrom::MeanValue(cage, points) => {
                cager_gpu::GpuProduct::mean_value(gpu, &cage.vertices, &cage.faces, points)?
            }
            super::PhiFrom::Host(phi) => cager_gpu::GpuProduct::new(gpu, phi)?,
        }))
    }
}

#[cfg(not(feature = "gpu"))]
mod gpu {
    use super::NoGpu;
    use anyhow::Result;
    use cager::coords::MeanValueEngine;
    use std::sync::Arc;

    fn no_gpu() -> anyhow::Error {
        NoGpu(
            "--device gpu: this cager was built without the gpu feature (cargo build -p \
             cager-cli --features gpu); use --device cpu"
                .into(),
        )
        .into()
    }

    pub fn open(_hardware_only: bool) -> Result<Arc<dyn MeanValueEngine>> {
        Err(no_gpu())
    }

    pub fn product(
        _hardware_only: bool,
        _phi: super::PhiFrom<'_>,
    ) -> Result<Box<dyn cager::pipeline::CageProduct>> {
        Err(no_gpu())
    }
}
