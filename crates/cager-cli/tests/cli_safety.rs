//! What the `cager` binary refuses to do to its user's files, and how it ends when its stdout
//! goes away: an output is never an input (same path, hard or soft link, inside an input
//! folder, a point cache's rest-mesh side file), never a device; a closed stdout is a quiet
//! exit 0, a full one an error; a measured cage that fails its checks exits non-zero.

mod common;

use common::{cager, fails_with, ok, s};

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A temporary folder with the demo's fit `demo.cager`, its reconstruction `recon/` (198
/// frames), a fit of those frames `refit.cager` (whose source is `recon/`) with its cage
/// `cage.obj`.
struct Fixture {
    _tmp: tempfile::TempDir,
    dir: PathBuf,
}

impl Fixture {
    fn new() -> Fixture {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().to_path_buf();
        let demo = dir.join("demo.cager");
        ok(&cager(&["demo", "-o", s(&demo)]));
        let recon = dir.join("recon");
        ok(&cager(&[
            "export-cages",
            s(&demo),
            "-o",
            s(&dir.join("cages")),
        ]));
        ok(&cager(&["reconstruct", s(&demo), "-o", s(&recon)]));
        std::fs::copy(dir.join("cages/stand01.obj"), dir.join("cage.obj")).unwrap();
        ok(&cager(&[
            "fit",
            "--frames",
            s(&recon),
            "--cage",
            s(&dir.join("cage.obj")),
            "-o",
            s(&dir.join("refit.cager")),
        ]));
        Fixture { _tmp: tmp, dir }
    }

    fn p(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }
}

/// The bytes of every file under `p` (a file or a folder), sorted by path: to see that a
/// refused command changed nothing.
fn snapshot(p: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    if p.is_file() {
        return vec![(p.to_path_buf(), std::fs::read(p).unwrap())];
    }
    let mut out: Vec<_> = std::fs::read_dir(p)
        .unwrap()
        .flat_map(|e| snapshot(&e.unwrap().path()))
        .collect();
    out.sort();
    out
}

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// Runs `args`, expects a refusal naming `needle`, and `protected` unchanged.
fn refused(args: &[&str], protected: &Path, needle: &str) {
    let before = snapshot(protected);
    fails_with(&cager(args), &["refusing to write", needle]);
    assert!(
        snapshot(protected) == before,
        "{args:?} changed {protected:?}"
    );
}

#[test]
fn no_command_overwrites_its_inputs() {
    let f = Fixture::new();
    let (demo, refit, recon, cage) = (
        f.p("demo.cager"),
        f.p("refit.cager"),
        f.p("recon"),
        f.p("cage.obj"),
    );
    let frame = recon.join("stand01.obj");
    let is_input = "the output is the input";
    let inside = "inside the input folder";
    // fit -o a frame file, fit -o the cage.
    let fit = |out: &Path| {
        vec![
            "fit".to_string(),
            "--frames".into(),
            s(&recon).into(),
            "--cage".into(),
            s(&cage).into(),
            "-o".into(),
            s(out).into(),
        ]
    };
    let args = fit(&frame);
    refused(&strs(&args), &recon, inside);
    let args = fit(&cage);
    refused(&strs(&args), &cage, is_input);
    // compress X.cager -o X.cager.
    refused(&["compress", s(&demo), "-o", s(&demo)], &demo, is_input);
    // cage m.obj -o m.obj; coords -o the points file.
    refused(
        &["cage", s(&cage), "-o", s(&cage), "--vertices", "20"],
        &cage,
        is_input,
    );
    refused(
        &[
            "coords",
            "--cage",
            s(&cage),
            "--points",
            s(&frame),
            "-o",
            s(&frame),
        ],
        &frame,
        is_input,
    );
    // interp -o a frame of the sequence the fit names; reconstruct / export-cages into it.
    refused(
        &[
            "interp",
            s(&refit),
            "--keys",
            "0,1",
            "--weights",
            "0.5,0.5",
            "-o",
            s(&frame),
        ],
        &recon,
        inside,
    );
    refused(
        &["reconstruct", s(&refit), "-o", s(&recon)],
        &recon,
        is_input,
    );
    refused(
        &["export-cages", s(&refit), "-o", s(&recon)],
        &recon,
        is_input,
    );
    // decompress / transfer into the folder that holds their input.
    let cgz = recon.join("x.cgz");
    ok(&cager(&["compress", s(&demo), "-o", s(&f.p("x.cgz"))]));
    std::fs::rename(f.p("x.cgz"), &cgz).unwrap();
    refused(
        &["decompress", s(&cgz), "-o", s(&recon)],
        &recon,
        "would replace the input",
    );
    refused(
        &["decompress", s(&cgz), "-o", s(&f.dir), "--format", "obj"],
        &recon,
        "would replace the input",
    );
    refused(
        &["transfer", s(&demo), "--target", s(&frame), "-o", s(&recon)],
        &recon,
        "would replace the input",
    );
    // The point cache's side file NAME.rest.obj is an input (here the .cager file itself).
    let odd = f.p("anim.rest.obj");
    std::fs::copy(&demo, &odd).unwrap();
    refused(
        &["reconstruct", s(&odd), "-o", s(&f.p("anim.pc2"))],
        &odd,
        is_input,
    );
    // A hard link and a symbolic link to an input.
    let hard = f.p("hard.cager");
    std::fs::hard_link(&demo, &hard).unwrap();
    refused(&["compress", s(&demo), "-o", s(&hard)], &demo, is_input);
    let soft = f.p("soft.obj");
    std::os::unix::fs::symlink(&cage, &soft).unwrap();
    refused(
        &["cage", s(&cage), "-o", s(&soft), "--vertices", "20"],
        &cage,
        is_input,
    );
    // Refused outputs wrote nothing beside them either (no temporary files left).
    let leftovers: Vec<_> = std::fs::read_dir(&f.dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp."))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn a_device_is_never_replaced() {
    let f = Fixture::new();
    for dev in ["/dev/null", "/dev/full"] {
        if !Path::new(dev).exists() {
            eprintln!("skipping: {dev} not found");
            continue;
        }
        fails_with(
            &cager(&[
                "coords",
                "--cage",
                s(&f.p("cage.obj")),
                "--points",
                s(&f.p("recon/stand01.obj")),
                "-o",
                dev,
            ]),
            &["refusing to write here: it is a device"],
        );
        use std::os::unix::fs::FileTypeExt;
        assert!(std::fs::metadata(dev).unwrap().file_type().is_char_device());
    }
}

/// Runs `cager view` with `args`, which must exit (a refused start) within 60 s.
fn view_refuses(args: &[&str], needles: &[&str]) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_cager"))
        .arg("view")
        .args(args)
        .args(["--no-open", "--port", "0"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let t = Instant::now();
    while child.try_wait().unwrap().is_none() {
        if t.elapsed() > Duration::from_secs(60) {
            let _ = child.kill();
            panic!("cager view {args:?} started serving instead of refusing");
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    fails_with(&child.wait_with_output().unwrap(), needles);
}

#[test]
fn the_viewer_refuses_a_bad_save_path_at_start() {
    let f = Fixture::new();
    let refit = f.p("refit.cager");
    let hard = f.p("hard.cager");
    std::fs::hard_link(&refit, &hard).unwrap();
    view_refuses(
        &[s(&refit), "--save-to", s(&hard)],
        &["the output is the input"],
    );
    let frame = f.p("recon/stand01.obj");
    view_refuses(
        &[s(&refit), "--save-to", s(&frame)],
        &["inside the input folder"],
    );
    view_refuses(
        &[s(&refit), "--save-to", s(&f.p("missing/edited.cager"))],
        &["does not exist"],
    );
}

/// Runs `cager ARGS` with a stdout pipe whose reader has gone when it first writes.
/// Returns (exit status, stderr).
fn with_closed_stdout(dir: &Path, args: &[&str]) -> (i32, String) {
    let quoted: Vec<String> = args.iter().map(|a| format!("'{a}'")).collect();
    let script = format!(
        "(sleep 0.5; \"$0\" {} 2>'{d}/err'; echo $? >'{d}/status') | true",
        quoted.join(" "),
        d = dir.display()
    );
    let st = Command::new("sh")
        .args(["-c", &script, env!("CARGO_BIN_EXE_cager")])
        .status()
        .unwrap();
    assert!(st.success());
    let status = std::fs::read_to_string(dir.join("status")).unwrap();
    let err = std::fs::read_to_string(dir.join("err")).unwrap();
    (status.trim().parse().unwrap(), err)
}

#[test]
fn a_closed_stdout_is_a_quiet_exit_and_a_full_one_an_error() {
    let f = Fixture::new();
    let demo = f.p("demo.cager");
    let out = f.p("again.cager");
    let (recon, cage) = (f.p("recon"), f.p("cage.obj"));
    let fit: &[&str] = &[
        "fit",
        "--frames",
        s(&recon),
        "--cage",
        s(&cage),
        "-o",
        s(&out),
        "--json",
    ];
    for args in [&["info", s(&demo)][..], &["info", s(&demo), "--json"], fit] {
        let (status, err) = with_closed_stdout(&f.dir, args);
        assert_eq!(status, 0, "{args:?}: {err}");
        assert!(
            !err.contains("panicked") && !err.contains("error"),
            "{args:?}: {err}"
        );
    }
    assert!(out.is_file(), "the fit was written before its summary");
    if !Path::new("/dev/full").exists() {
        eprintln!("skipping: /dev/full not found");
        return;
    }
    for args in [&["info", s(&demo)][..], &["info", s(&demo), "--json"]] {
        let run = Command::new(env!("CARGO_BIN_EXE_cager"))
            .args(args)
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        assert_eq!(run.status.code(), Some(1), "{args:?}");
        assert_eq!(
            String::from_utf8_lossy(&run.stderr),
            "error: writing to stdout: No space left on device\n"
        );
    }
}

#[test]
fn a_measured_cage_that_fails_a_check_fails_the_command() {
    let f = Fixture::new();
    let rest = f.p("recon/stand01.obj");
    // The mesh as its own cage: not outside the mesh, so the enclosure checks fail.
    let run = cager(&["cage", s(&rest), "--measure", s(&rest)]);
    let stdout = String::from_utf8_lossy(&run.stdout).into_owned();
    fails_with(&run, &["fails", "cage checks"]);
    assert!(
        stdout.contains("FAILS:"),
        "the table and failures still print: {stdout}"
    );
    // A cage's status follows its failures, in text and JSON alike.
    let cage = f.p("cage.obj");
    let run = cager(&["cage", s(&rest), "--measure", s(&cage), "--json"]);
    let report: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let failures = report["failures"].as_array().unwrap();
    assert_eq!(run.status.success(), failures.is_empty(), "{failures:?}");
}

/// A folder output that fails mid-way: a new folder does not appear at all; an existing one
/// keeps the marker and the error says how to tell.
#[test]
fn a_failed_folder_output_is_absent_or_marked() {
    let f = Fixture::new();
    let demo = f.p("demo.cager");
    // In place: one frame's name is taken by a folder, so that frame cannot be written.
    let old = f.p("old");
    std::fs::create_dir(&old).unwrap();
    std::fs::create_dir(old.join("stand01.obj")).unwrap();
    fails_with(
        &cager(&["reconstruct", s(&demo), "-o", s(&old)]),
        &["now holds a mix of old and new files", ".cager-incomplete"],
    );
    assert!(old.join(".cager-incomplete").exists());
    // Rewritten whole, the marker goes.
    std::fs::remove_dir(old.join("stand01.obj")).unwrap();
    ok(&cager(&["reconstruct", s(&demo), "-o", s(&old)]));
    assert!(!old.join(".cager-incomplete").exists());
    assert_eq!(std::fs::read_dir(&old).unwrap().count(), 198);
    // A new folder whose parent is a file: nothing is created, no hidden sibling is left.
    let before = snapshot(&f.dir);
    fails_with(
        &cager(&["reconstruct", s(&demo), "-o", s(&demo.join("sub"))]),
        &["demo.cager"],
    );
    assert!(snapshot(&f.dir) == before);
}
