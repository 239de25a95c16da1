//! `--device cpu|gpu|auto` (`coords`, `reconstruct`, `decompress`): the CPU always works, `auto`
//! falls back to it, `gpu` without the feature or without an adapter is a clear error, and with
//! one its results are the CPU's to f32 accuracy.

mod common;
use common::{cager, fails_with, ok, s};
use std::process::Output;

/// An octahedron cage and a small mesh inside it, as OBJ files in `dir`.
fn inputs(dir: &std::path::Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let cage = dir.join("cage.obj");
    std::fs::write(
        &cage,
        "v 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n\
         f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n",
    )
    .unwrap();
    let points = dir.join("points.obj");
    std::fs::write(
        &points,
        "v 0.1 0.2 0.3\nv -0.3 0.1 0.2\nv 0.2 -0.4 -0.1\nv 0 1 0\nf 1 2 3\n",
    )
    .unwrap();
    (cage, points)
}

fn coords(
    cage: &std::path::Path,
    points: &std::path::Path,
    out: &std::path::Path,
    extra: &[&str],
) -> std::process::Output {
    let mut args = vec![
        "coords",
        "--cage",
        s(cage),
        "--points",
        s(points),
        "-o",
        s(out),
    ];
    args.extend_from_slice(extra);
    cager(&args)
}

#[test]
fn cpu_and_auto_give_the_cpu_result() {
    let dir = tempfile::tempdir().unwrap();
    let (cage, points) = inputs(dir.path());
    let (a, b, c) = (
        dir.path().join("a.npy"),
        dir.path().join("b.npy"),
        dir.path().join("c.npy"),
    );
    ok(&coords(&cage, &points, &a, &[]));
    ok(&coords(&cage, &points, &b, &["--device", "cpu"]));
    let auto = coords(&cage, &points, &c, &["--device", "auto"]);
    assert_eq!(
        std::fs::read(&a).unwrap(),
        std::fs::read(b).unwrap(),
        "--device cpu is the default"
    );
    auto_is_the_cpu_without_a_gpu(&auto, &a, &c, "coords");
}

/// `--device auto` succeeded and takes a hardware GPU only: unless it says it did (then the
/// result is f32 and may differ), `auto_out` holds the bytes of `cpu_out`.
fn auto_is_the_cpu_without_a_gpu(
    auto: &Output,
    cpu_out: &std::path::Path,
    auto_out: &std::path::Path,
    what: &str,
) {
    ok(auto);
    if !String::from_utf8_lossy(&auto.stderr).contains("on the GPU") {
        assert_eq!(
            std::fs::read(cpu_out).unwrap(),
            std::fs::read(auto_out).unwrap(),
            "{what}: auto without a GPU is the CPU"
        );
    }
}

/// Whether a `--device gpu` run found an adapter: false (after `skipping: no GPU adapter`)
/// when it failed for want of one outside CI; any other failure fails the test.
#[cfg(feature = "gpu")]
fn gpu_ran(out: &Output) -> bool {
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    if !out.status.success() {
        assert!(err.contains("no GPU adapter"), "{err}");
        assert!(std::env::var_os("CI").is_none(), "CI is set but {err}");
        eprintln!("skipping: no GPU adapter");
        return false;
    }
    assert!(err.contains("on the GPU"), "{err}");
    true
}

#[test]
fn gpu_is_refused_with_harmonic_coordinates_and_bad_names() {
    let dir = tempfile::tempdir().unwrap();
    let (cage, points) = inputs(dir.path());
    let out = dir.path().join("h.npy");
    fails_with(
        &coords(
            &cage,
            &points,
            &out,
            &["--device", "gpu", "--coords", "harmonic"],
        ),
        &["--device gpu computes mean value coordinates only"],
    );
    assert!(!out.exists());
    fails_with(
        &coords(&cage, &points, &out, &["--device", "tpu"]),
        &["tpu", "cpu", "gpu", "auto"],
    );
}

#[cfg(not(feature = "gpu"))]
#[test]
fn gpu_without_the_feature_is_a_clear_error() {
    let dir = tempfile::tempdir().unwrap();
    let (cage, points) = inputs(dir.path());
    let out = dir.path().join("g.npy");
    fails_with(
        &coords(&cage, &points, &out, &["--device", "gpu"]),
        &[
            "built without the gpu feature",
            "--features gpu",
            "--device cpu",
        ],
    );
    assert!(!out.exists(), "no output on failure");
}

#[cfg(feature = "gpu")]
#[test]
fn gpu_computes_the_coordinates_when_an_adapter_exists() {
    let dir = tempfile::tempdir().unwrap();
    let (cage, points) = inputs(dir.path());
    let (c, g) = (dir.path().join("c.npy"), dir.path().join("g.npy"));
    ok(&coords(&cage, &points, &c, &[]));
    if !gpu_ran(&coords(&cage, &points, &g, &["--device", "gpu"])) {
        return;
    }
    let (c, g) = (std::fs::read(c).unwrap(), std::fs::read(g).unwrap());
    assert_eq!(c.len(), g.len());
    // Same .npy header, entries within f32 accuracy.
    let h = 10 + u16::from_le_bytes([c[8], c[9]]) as usize;
    assert_eq!(c[..h], g[..h]);
    for (x, y) in c[h..].chunks(8).zip(g[h..].chunks(8)) {
        let (x, y) = (
            f64::from_le_bytes(x.try_into().unwrap()),
            f64::from_le_bytes(y.try_into().unwrap()),
        );
        assert!((x - y).abs() < 1e-5, "{x} vs {y}");
    }
}

/// The demo's `.cager` file and a `.cgz` compressed from it, in `dir`.
fn demo_files(dir: &std::path::Path) -> (std::path::PathBuf, std::path::PathBuf) {
    let demo = dir.join("demo.cager");
    ok(&cager(&["demo", "-o", s(&demo)]));
    let cgz = dir.join("demo.cgz");
    ok(&cager(&["compress", s(&demo), "-o", s(&cgz)]));
    (demo, cgz)
}

/// `reconstruct FILE -o OUT.pc2` or `decompress FILE -o OUT.pc2 --format pc2`, with `extra`.
fn meshes(cmd: &str, file: &std::path::Path, out: &std::path::Path, extra: &[&str]) -> Output {
    let mut args = vec![cmd, s(file), "-o", s(out)];
    if cmd == "decompress" {
        args.extend_from_slice(&["--format", "pc2"]);
    }
    args.extend_from_slice(extra);
    cager(&args)
}

#[test]
fn reconstruct_and_decompress_default_to_the_cpu_and_auto_falls_back_to_it() {
    let dir = tempfile::tempdir().unwrap();
    let (demo, cgz) = demo_files(dir.path());
    for (cmd, file) in [("reconstruct", &demo), ("decompress", &cgz)] {
        let out = |name: &str| dir.path().join(format!("{cmd}-{name}.pc2"));
        ok(&meshes(cmd, file, &out("a"), &[]));
        ok(&meshes(cmd, file, &out("b"), &["--device", "cpu"]));
        let auto = meshes(cmd, file, &out("c"), &["--device", "auto"]);
        assert_eq!(
            std::fs::read(out("a")).unwrap(),
            std::fs::read(out("b")).unwrap(),
            "{cmd}: cpu is the default"
        );
        auto_is_the_cpu_without_a_gpu(&auto, &out("a"), &out("c"), cmd);
    }
}

#[cfg(not(feature = "gpu"))]
#[test]
fn reconstruct_and_decompress_on_the_gpu_without_the_feature_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let (demo, cgz) = demo_files(dir.path());
    for (cmd, file) in [("reconstruct", &demo), ("decompress", &cgz)] {
        let out = dir.path().join(format!("{cmd}-g.pc2"));
        fails_with(
            &meshes(cmd, file, &out, &["--device", "gpu"]),
            &["built without the gpu feature", "--device cpu"],
        );
        assert!(!out.exists(), "{cmd}: no output on failure");
    }
}

/// The frames of a PC2 file (header: magic, version, points, start, rate, samples; f32 xyz).
#[cfg(feature = "gpu")]
fn pc2_frames(path: &std::path::Path) -> Vec<Vec<[f32; 3]>> {
    let b = std::fs::read(path).unwrap();
    assert_eq!(&b[..12], b"POINTCACHE2\0");
    let int = |o: usize| u32::from_le_bytes(b[o..o + 4].try_into().unwrap()) as usize;
    let (n, f) = (int(16), int(28));
    let v: Vec<f32> = b[32..]
        .chunks(4)
        .map(|c| f32::from_le_bytes(c.try_into().unwrap()))
        .collect();
    assert_eq!(v.len(), 3 * n * f);
    v.chunks(3 * n)
        .map(|x| x.chunks(3).map(|p| [p[0], p[1], p[2]]).collect())
        .collect()
}

#[cfg(feature = "gpu")]
#[test]
fn gpu_reconstructs_and_decodes_within_f32_accuracy_of_the_cpu() {
    let dir = tempfile::tempdir().unwrap();
    let (demo, cgz) = demo_files(dir.path());
    for (cmd, file) in [("reconstruct", &demo), ("decompress", &cgz)] {
        let (c, g) = (
            dir.path().join(format!("{cmd}-c.pc2")),
            dir.path().join(format!("{cmd}-g.pc2")),
        );
        ok(&meshes(cmd, file, &c, &[]));
        let run = meshes(cmd, file, &g, &["--device", "gpu"]);
        if !gpu_ran(&run) {
            return;
        }
        // Both compute mean value Φ on the GPU: the host never holds it.
        let err = String::from_utf8_lossy(&run.stderr);
        assert!(err.contains("mean value Φ computed there"), "{cmd}: {err}");
        let (c, g) = (pc2_frames(&c), pc2_frames(&g));
        assert_eq!((c.len(), c[0].len()), (g.len(), g[0].len()));
        let (lo, hi) = c[0]
            .iter()
            .fold(([f32::MAX; 3], [f32::MIN; 3]), |(lo, hi), p| {
                (
                    std::array::from_fn(|k| lo[k].min(p[k])),
                    std::array::from_fn(|k| hi[k].max(p[k])),
                )
            });
        let diag = (0..3).map(|k| (hi[k] - lo[k]).powi(2)).sum::<f32>().sqrt();
        let d = c
            .iter()
            .flatten()
            .zip(g.iter().flatten())
            .flat_map(|(x, y)| (0..3).map(move |k| (x[k] - y[k]).abs()))
            .fold(0.0f32, f32::max);
        eprintln!(
            "{cmd}: GPU within {:.2e} of the diagonal of the CPU",
            d / diag
        );
        assert!(d <= 1e-4 * diag, "{cmd}: {:.2e} of the diagonal", d / diag);
    }
}
