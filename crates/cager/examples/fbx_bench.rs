//! FBX read speed on a real export, next to reading the same frames from an OBJ folder (the
//! baseline, written by this program from the FBX's frames) and from the GLB the FBX came from.
//!
//! `cargo run -p cager --example fbx_bench` (needs `../shared/data/thirdparty`); best of 5 runs.

use std::path::{Path, PathBuf};
use std::time::Instant;

use cager::io::{write_mesh, FrameOptions, FrameSource};
use cager::{Result, TriMesh};

/// Seconds to open `path` and read every frame, best of `runs`; and the frame count.
fn time_read(path: &Path, options: &FrameOptions, runs: usize) -> Result<(f64, usize)> {
    let mut best = f64::INFINITY;
    let mut frames = 0;
    for _ in 0..runs {
        let t = Instant::now();
        let src = FrameSource::open_with(path, options)?;
        for k in 0..src.len() {
            std::hint::black_box(src.read_frame(k)?);
        }
        best = best.min(t.elapsed().as_secs_f64());
        frames = src.len();
    }
    Ok((best, frames))
}

fn main() -> Result<()> {
    let data = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/thirdparty"
    ));
    let fbx = data.join("blender/cesium.fbx");
    let glb = data.join("gltf/CesiumMan.glb");
    let src = FrameSource::open(&fbx)?;
    let dir = std::env::temp_dir().join(format!("cager_fbx_bench_{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| cager::Error::io(&dir, e))?;
    for k in 0..src.len() {
        let m: TriMesh = src.read_frame(k)?;
        write_mesh(&dir.join(format!("{}.obj", src.frame_name(k))), &m)?;
    }
    let runs = 5;
    let none = FrameOptions::default();
    let (t_obj, f) = time_read(&dir, &none, runs)?;
    let (t_fbx, _) = time_read(&fbx, &none, runs)?;
    let at24 = FrameOptions {
        fps: Some(24.0),
        ..Default::default()
    };
    let (t_glb, fg) = time_read(&glb, &at24, runs)?;
    let v = src.read_frame(0)?.vertices.len();
    println!(
        "CesiumMan, {f} frames × {v} vertices, best of {runs}, rayon threads {}",
        rayon::current_num_threads()
    );
    println!("| source | read (frames/s) | vs OBJ folder |");
    println!("|---|---|---|");
    println!("| OBJ folder (baseline) | {:.0} | 1× |", f as f64 / t_obj);
    println!(
        "| cesium.fbx | {:.0} | {:.1}× |",
        f as f64 / t_fbx,
        t_obj / t_fbx
    );
    println!(
        "| CesiumMan.glb at 24 fps ({fg} frames) | {:.0} | {:.1}× |",
        fg as f64 / t_glb,
        (t_obj / f as f64) / (t_glb / fg as f64)
    );
    std::fs::remove_dir_all(&dir).map_err(|e| cager::Error::io(&dir, e))?;
    Ok(())
}
