//! Time to read the Fox and its optimised variants (plain, quantised, meshopt, Draco): what each
//! compression costs the glTF reader. Prints a Markdown table.
//!
//! cargo bench -p cager --bench gltf_read        (release)
//! cargo test -p cager --bench gltf_read         (the tests' dev profile)

use std::path::PathBuf;
use std::time::Instant;

use cager::io::GltfAnimation;

fn main() {
    let dir = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/data/thirdparty"
    ));
    if !dir.exists() {
        eprintln!("skipping: {} not found", dir.display());
        return;
    }
    println!("| file | bytes | vertices | parse, median of 7 × 20 (min-max) |");
    println!("|---|---|---|---|");
    for f in [
        "gltf/Fox.glb",
        "gltf-optimised/fox_pack.glb",
        "gltf-optimised/fox_pack_c.glb",
        "gltf-optimised/fox_draco.glb",
    ] {
        let path = dir.join(f);
        let Ok(bytes) = std::fs::read(&path) else {
            eprintln!("skipping: {} not found", path.display());
            continue;
        };
        let parse = || GltfAnimation::parse(&bytes, &path, None);
        let vertices = match parse() {
            Ok(a) => a.vertex_count(),
            Err(e) => {
                println!("| {f} | {} | refused: {e} | |", bytes.len());
                continue;
            }
        };
        let mut ms: Vec<f64> = (0..7)
            .map(|_| {
                let t = Instant::now();
                for _ in 0..20 {
                    parse().expect("parsed once already");
                }
                t.elapsed().as_secs_f64() / 20.0 * 1e3
            })
            .collect();
        ms.sort_by(f64::total_cmp);
        println!(
            "| {f} | {} | {vertices} | {:.2} ms ({:.2}-{:.2}) |",
            bytes.len(),
            ms[3],
            ms[0],
            ms[6]
        );
    }
}
