//! Timings of the GPU kernels against cager's CPU code on the same inputs.
//!
//! `cargo run --release -p cager-gpu --example bench -- [POINTS] [CAGE_FACES] [FRAMES] [--cpu]
//! [--mesh FILE --cage FILE]`
//!
//! With `--mesh` and `--cage` the points are the mesh's vertices and the cage is read (POINTS
//! and CAGE_FACES are then ignored).
//!
//! Synthetic inputs, deterministic: POINTS points (default 1 000 000) uniform in a ball of
//! radius 0.9, a cage that is a latitude-longitude sphere of radius 1 with about CAGE_FACES
//! faces (default 2000: 1002 vertices), FRAMES frames (default 64) of cages moved by seeded
//! offsets. Measures the MVC of all points (kernel, excluding the readback), Φ · C per frame
//! (the FRAMES frames in one product, Φ resident on the GPU, divided by FRAMES) and, with
//! `--cpu`, the same on the CPU (cager's f64 MVC and faer's Φ · C, on a 1/100 sample of the
//! points, scaled, from 100 000 points up). Prints one line per measurement.

use std::time::Instant;

use cager::coords::MeanValueCage;
use cager::Point;
use cager_gpu::Gpu;
use faer::Mat;

/// A seeded uniform generator in [-1, 1) (splitmix64).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
}

/// A latitude-longitude sphere of radius 1 with about `faces` faces (2 · lon · rings exactly),
/// outward.
fn uv_sphere(faces: usize) -> (Vec<Point>, Vec<[usize; 3]>) {
    let lon = ((0.8 * faces as f64).sqrt().round() as usize).max(3);
    let rings = ((faces as f64 / (2.0 * lon as f64)).round() as usize).max(1);
    let mut v: Vec<Point> = vec![[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]];
    for r in 0..rings {
        let th = std::f64::consts::PI * (r + 1) as f64 / (rings + 1) as f64;
        for k in 0..lon {
            let ph = 2.0 * std::f64::consts::PI * k as f64 / lon as f64;
            v.push([th.sin() * ph.cos(), th.sin() * ph.sin(), th.cos()]);
        }
    }
    let at = |r: usize, k: usize| 2 + r * lon + k % lon;
    let mut f = Vec::with_capacity(2 * lon * rings);
    for k in 0..lon {
        f.push([0, at(0, k), at(0, k + 1)]);
        f.push([1, at(rings - 1, k + 1), at(rings - 1, k)]);
        for r in 0..rings - 1 {
            f.push([at(r, k), at(r + 1, k), at(r + 1, k + 1)]);
            f.push([at(r, k), at(r + 1, k + 1), at(r, k + 1)]);
        }
    }
    (v, f)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cpu = args.iter().any(|a| a == "--cpu");
    let file = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .cloned()
    };
    let (mesh_file, cage_file) = (file("--mesh"), file("--cage"));
    let nums: Vec<usize> = args
        .iter()
        .filter(|a| Some(*a) != mesh_file.as_ref() && Some(*a) != cage_file.as_ref())
        .filter_map(|a| a.parse().ok())
        .collect();
    let n = nums.first().copied().unwrap_or(1_000_000);
    let faces = nums.get(1).copied().unwrap_or(2000);
    let frames = nums.get(2).copied().unwrap_or(64);
    let mut rng = Rng(1);
    let (cv, cf, pts) = match (&mesh_file, &cage_file) {
        (Some(mf), Some(cfile)) => {
            let cage = cager::io::read_mesh(std::path::Path::new(cfile))?;
            let mesh = cager::io::read_mesh(std::path::Path::new(mf))?;
            (cage.vertices, cage.faces, mesh.vertices)
        }
        _ => {
            let (cv, cf) = uv_sphere(faces);
            let mut pts: Vec<Point> = Vec::with_capacity(n);
            while pts.len() < n {
                let p = [rng.next(), rng.next(), rng.next()];
                if p.iter().map(|c| c * c).sum::<f64>() < 0.81 {
                    pts.push(p);
                }
            }
            (cv, cf, pts)
        }
    };
    let n = pts.len();
    let m = cv.len();
    let gpu = Gpu::new()?;
    println!("device: {}", gpu.name());
    println!(
        "inputs: {n} points, cage {m} vertices / {} faces, {frames} frames",
        cf.len()
    );

    let cage = gpu.mvc_cage(&cv, &cf)?;
    // Warm-up on a few points (pipeline compilation), then the timed run.
    gpu.mvc_matrix(&cage, &pts[..n.min(1024)])?;
    gpu.wait()?;
    let t = Instant::now();
    let phi = gpu.mvc_matrix(&cage, &pts)?;
    gpu.wait()?;
    let t_mvc = t.elapsed().as_secs_f64();
    println!(
        "gpu mvc: {t_mvc:.4} s ({:.2} ns per point-face pair)",
        1e9 * t_mvc / (n as f64 * cf.len() as f64)
    );

    let c = Mat::<f64>::from_fn(m, 3 * frames, |_, _| rng.next());
    let c_dev = gpu.upload(c.as_ref())?;
    phi.times_gpu(&gpu, &c_dev)?;
    gpu.wait()?;
    let t = Instant::now();
    let x = phi.times_gpu(&gpu, &c_dev)?;
    gpu.wait()?;
    let t_mul = t.elapsed().as_secs_f64();
    println!(
        "gpu phi*c: {:.4} ms per frame ({frames} frames in {t_mul:.4} s)",
        1e3 * t_mul / frames as f64
    );
    drop(x);

    if cpu {
        let step = if n >= 100_000 { 100 } else { 1 };
        let sample: Vec<Point> = pts.iter().step_by(step).copied().collect();
        let mc = MeanValueCage::new(&cv, &cf)?;
        let t = Instant::now();
        let phi_cpu = mc.coordinates(&sample)?;
        let t_cpu = t.elapsed().as_secs_f64() * n as f64 / sample.len() as f64;
        println!(
            "cpu mvc ({} threads, scaled from {} points): {t_cpu:.4} s",
            rayon_threads(),
            sample.len()
        );
        let t = Instant::now();
        let x = &phi_cpu * &c;
        let t_mul = t.elapsed().as_secs_f64() * n as f64 / sample.len() as f64;
        println!(
            "cpu phi*c (faer f64, scaled): {:.4} ms per frame",
            1e3 * t_mul / frames as f64
        );
        drop(x);
    }
    Ok(())
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
