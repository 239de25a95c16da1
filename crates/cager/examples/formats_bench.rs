//! Read / write speed of the interchange formats on a real capture, in frames per second, next to
//! reading the gzipped OBJ folder in the same run (the baseline). Alembic (`.abc`) is read whole
//! when opened, so its read time includes the decoding of every frame.
//!
//! `cargo run --release -p cager --example formats_bench [-- <frames folder>]`
//! (default: `../shared/data/sequences/crane`, 175 frames × 10 002 vertices).

use std::path::{Path, PathBuf};
use std::time::Instant;

use cager::io::{write_animation, FrameOptions, FrameSource};
use cager::Result;

fn read_all(src: &FrameSource) -> Result<Vec<Vec<cager::Point>>> {
    (0..src.len())
        .map(|k| src.read_frame(k).map(|m| m.vertices))
        .collect()
}

fn main() -> Result<()> {
    let dir = std::env::args().nth(1).map_or_else(
        || {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/data/sequences/crane"
            ))
        },
        PathBuf::from,
    );
    let out = tempfile_dir()?;
    let t = Instant::now();
    let obj = FrameSource::open(&dir)?;
    let frames = read_all(&obj)?;
    let obj_s = t.elapsed().as_secs_f64();
    let f = frames.len();
    let rest = obj.read_frame(0)?;
    let names: Vec<String> = (0..f).map(|k| obj.frame_name(k)).collect();
    println!(
        "{}: {f} frames × {} vertices",
        dir.display(),
        rest.vertices.len()
    );
    println!("| format | write (frames/s) | read (frames/s) | read vs OBJ.gz | size (MB) |");
    println!("|---|---|---|---|---|");
    println!(
        "| OBJ.gz folder (baseline) | – | {:.0} | 1.0× | {:.1} |",
        f as f64 / obj_s,
        folder_size(&dir)? as f64 / 1e6
    );
    for name in [
        "anim.pc2",
        "anim.mdd",
        "anim.glb",
        "anim.pc2.gz",
        "anim.abc",
        "anim.usda",
    ] {
        let path = out.join(name);
        let t = Instant::now();
        write_animation(
            &path,
            &rest,
            &names,
            &cager::io::uniform_times(names.len(), 30.0),
            &|k| Ok(frames[k].clone()),
            &|_, _| {},
        )?;
        let w = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let opts = FrameOptions {
            mesh: Some(cager::io::rest_mesh_path(&path)),
            ..Default::default()
        };
        let src = FrameSource::open_with(&path, &opts)?;
        let back = read_all(&src)?;
        let r = t.elapsed().as_secs_f64();
        assert_eq!(back.len(), f);
        let size = std::fs::metadata(&path)
            .map_err(|e| cager::Error::io(&path, e))?
            .len();
        println!(
            "| {name} | {:.0} | {:.0} | {:.1}× | {:.1} |",
            f as f64 / w,
            f as f64 / r,
            obj_s / r,
            size as f64 / 1e6
        );
    }
    std::fs::remove_dir_all(&out).map_err(|e| cager::Error::io(&out, e))?;
    Ok(())
}

/// A fresh scratch folder under the system temporary folder.
fn tempfile_dir() -> Result<PathBuf> {
    let d = std::env::temp_dir().join(format!("cager-formats-bench-{}", std::process::id()));
    std::fs::create_dir_all(&d).map_err(|e| cager::Error::io(&d, e))?;
    Ok(d)
}

fn folder_size(dir: &Path) -> Result<u64> {
    let mut total = 0;
    for e in std::fs::read_dir(dir).map_err(|e| cager::Error::io(dir, e))? {
        let e = e.map_err(|e| cager::Error::io(dir, e))?;
        total += e
            .metadata()
            .map_err(|err| cager::Error::io(e.path(), err))?
            .len();
    }
    Ok(total)
}
