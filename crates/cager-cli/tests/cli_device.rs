//! `--device cpu|gpu|auto`: the CPU always works, `auto` falls back to it, `gpu` without the
//! feature or without an adapter is a clear error.

mod common;
use common::{cager, fails_with, ok, s};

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
    ok(&auto);
    let (a, b) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
    assert_eq!(a, b, "--device cpu is the default");
    // auto takes a hardware GPU only: where it did (it says so), Φ is f32 and may differ.
    if !String::from_utf8_lossy(&auto.stderr).contains("on the GPU") {
        assert_eq!(
            a,
            std::fs::read(c).unwrap(),
            "auto without a GPU is the CPU"
        );
    }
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
    let out = coords(&cage, &points, &g, &["--device", "gpu"]);
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    if !out.status.success() {
        assert!(err.contains("no GPU adapter"), "{err}");
        assert!(std::env::var_os("CI").is_none(), "CI is set but {err}");
        eprintln!("skipping: no GPU adapter");
        return;
    }
    assert!(err.contains("on the GPU"), "{err}");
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
