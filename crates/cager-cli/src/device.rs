//! `--device cpu|gpu|auto`: where the commands that compute Φ compute mean value coordinates.
//!
//! The GPU engine (the `cager-gpu` crate: wgpu compute, f32) exists only in a binary built with
//! the `gpu` feature; `cpu` (cager's f64 MVC) always works.

use anyhow::Result;
use cager::coords::MeanValueEngine;
use std::sync::Arc;

/// Where mean value coordinates are computed.
#[derive(clap::ValueEnum, Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Device {
    /// cager's f64 MVC on the CPU (the reference).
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

#[cfg(feature = "gpu")]
mod gpu {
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
        let gpu = cager_gpu::Gpu::new()?;
        if hardware_only && gpu.is_software() {
            anyhow::bail!("only a software GPU adapter: {}", gpu.name());
        }
        Ok(Arc::new(Engine(gpu)))
    }
}

#[cfg(not(feature = "gpu"))]
mod gpu {
    use anyhow::Result;
    use cager::coords::MeanValueEngine;
    use std::sync::Arc;

    pub fn open(_hardware_only: bool) -> Result<Arc<dyn MeanValueEngine>> {
        anyhow::bail!(
            "--device gpu: this cager was built without the gpu feature (cargo build -p \
             cager-cli --features gpu); use --device cpu"
        )
    }
}
