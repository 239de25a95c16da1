//! Larger test captures from a shared one: midpoint (1 → 4) subdivision applied identically to
//! every frame, so vertex correspondence holds. For each level L in 0..=LEVELS it writes
//! `OUT_DIR/<name>_s<L>.pc2` (f32 point cache, fast to read) and `<name>_s<L>.rest.obj` (the
//! rest frame, whose faces the fit uses). LEVELS written `kK` (e.g. `k10`) instead cuts each
//! edge into K once (`<name>_k<K>.*`, K² faces per face: crane k10 has 1,000,002 vertices).
//! FRAMES beyond the capture's length play it back and forth (frame k of a 175-frame capture for
//! k = 175, 176, … is frame 173, 172, …), so a 200-frame test needs no longer capture.
//! Deterministic: the same input gives the same bytes.
//!
//! cargo run --release -p cager --example subdivide -- IN_SEQ OUT_DIR LEVELS|kK [FRAMES]

use cager::io::{write_mesh, FrameSource, PointCacheWriter};
use cager::subdivide::{EdgeSplit, Midpoint};
use cager::TriMesh;
use std::path::PathBuf;

fn main() {
    if let Err(e) = run() {
        eprintln!("subdivide: {e}");
        std::process::exit(1);
    }
}

fn run() -> cager::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if !(3..=4).contains(&args.len()) {
        return Err(cager::Error::Invalid(
            "usage: subdivide IN_SEQ OUT_DIR LEVELS|kK [FRAMES]".into(),
        ));
    }
    let number = |s: &str, what: &str| {
        s.parse::<usize>()
            .map_err(|_| cager::Error::Invalid(format!("{what} must be a count, got '{s}'")))
    };
    let input = PathBuf::from(&args[0]);
    let out_dir = PathBuf::from(&args[1]);
    let split = match args[2].strip_prefix('k') {
        Some(k) => Some(number(k, "K")?),
        None => None,
    };
    let levels = match split {
        Some(_) => 0,
        None => number(&args[2], "LEVELS")?,
    };
    let source = FrameSource::open(&input)?;
    let frames = match args.get(3) {
        Some(f) => number(f, "FRAMES")?,
        None => source.len(),
    };
    // Back and forth: k ↦ k mod 2(F − 1), folded at F − 1.
    let len = source.len();
    let period = 2 * len.saturating_sub(1);
    let frame_of = |k: usize| match period {
        0 => 0,
        p if k % p < len => k % p,
        p => p - k % p,
    };
    let rest = source.read_frame(0)?;
    let name = input
        .file_stem()
        .map_or("seq".into(), |s| s.to_string_lossy().into_owned());
    std::fs::create_dir_all(&out_dir).map_err(|e| cager::Error::io(&out_dir, e))?;
    let mut maps = Vec::new();
    let mut writers = Vec::new();
    for level in 0..=levels {
        let (map, stem) = match split {
            Some(k) => (
                Map::Split(EdgeSplit::new(rest.vertices.len(), &rest.faces, k)?),
                out_dir.join(format!("{name}_k{k}")),
            ),
            None => (
                Map::Mid(Midpoint::new(rest.vertices.len(), &rest.faces, level)?),
                out_dir.join(format!("{name}_s{level}")),
            ),
        };
        let rest_mesh = TriMesh::new(map.apply(&rest.vertices), map.faces().to_vec());
        write_mesh(&stem.with_extension("rest.obj"), &rest_mesh)?;
        writers.push(PointCacheWriter::create(
            &stem.with_extension("pc2"),
            map.len(),
            frames,
            30.0,
        )?);
        eprintln!(
            "level {level}: {} vertices, {} faces",
            map.len(),
            map.faces().len()
        );
        maps.push(map);
    }
    for k in (0..frames).map(frame_of) {
        let frame = source.read_frame(k)?;
        if frame.vertices.len() != rest.vertices.len() {
            return Err(cager::Error::Invalid(format!(
                "frame {k} ({}) has {} vertices, frame 0 has {}",
                source.frame_name(k),
                frame.vertices.len(),
                rest.vertices.len()
            )));
        }
        for (map, w) in maps.iter().zip(&mut writers) {
            w.push_frame(&map.apply(&frame.vertices))?;
        }
    }
    for w in writers {
        w.finish()?;
    }
    Ok(())
}

/// One of the two subdivisions.
enum Map {
    Mid(Midpoint),
    Split(EdgeSplit),
}

impl Map {
    fn apply(&self, points: &[cager::Point]) -> Vec<cager::Point> {
        match self {
            Map::Mid(m) => m.apply(points),
            Map::Split(m) => m.apply(points),
        }
    }
    fn len(&self) -> usize {
        match self {
            Map::Mid(m) => m.len(),
            Map::Split(m) => m.len(),
        }
    }
    fn faces(&self) -> &[[usize; 3]] {
        match self {
            Map::Mid(m) => &m.faces,
            Map::Split(m) => &m.faces,
        }
    }
}
