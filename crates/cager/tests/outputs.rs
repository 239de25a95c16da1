//! `io::check_output`: an output never replaces an input (by path, hard or soft link, or folder)
//! nor a non-regular file.

use cager::io::{check_output, OutputKind};
use std::path::Path;

fn refused(output: &Path, kind: OutputKind, inputs: &[&Path], needle: &str) {
    let err = check_output(output, kind, inputs)
        .err()
        .unwrap_or_else(|| panic!("{} should be refused", output.display()));
    let msg = err.to_string();
    assert!(msg.contains(needle), "{msg}");
    assert!(msg.contains(&output.display().to_string()), "{msg}");
}

#[test]
fn an_input_is_refused_by_path_link_and_folder() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let frames = t.join("frames");
    std::fs::create_dir(&frames).unwrap();
    let f0 = frames.join("f0.obj");
    std::fs::write(&f0, "v 0 0 0\n").unwrap();
    let cage = t.join("cage.obj");
    std::fs::write(&cage, "v 0 0 0\n").unwrap();
    let inputs = [frames.as_path(), cage.as_path()];
    use OutputKind::{File, Folder};
    // The same path, spelt differently.
    refused(&cage, File, &inputs, "the output is the input");
    refused(&t.join(".").join("cage.obj"), File, &inputs, "is the input");
    refused(&t.join("frames/../cage.obj"), File, &inputs, "is the input");
    // A hard link and a symbolic link to an input.
    let hard = t.join("hard.obj");
    std::fs::hard_link(&cage, &hard).unwrap();
    refused(&hard, File, &inputs, "is the input");
    #[cfg(unix)]
    {
        let soft = t.join("soft.obj");
        std::os::unix::fs::symlink(&cage, &soft).unwrap();
        refused(&soft, File, &inputs, "is the input");
        let soft_dir = t.join("frames-link");
        std::os::unix::fs::symlink(&frames, &soft_dir).unwrap();
        refused(&soft_dir, Folder, &inputs, "is the input");
    }
    // Inside an input folder, a folder equal to or holding an input.
    let inside = "inside the input folder";
    for (out, kind) in [
        (&f0, File),
        (&frames.join("new.cager"), File),
        (&frames.join("sub"), Folder),
    ] {
        refused(out, kind, &inputs, inside);
    }
    refused(&frames, Folder, &inputs, "is the input");
    refused(t, Folder, &inputs, "would replace the input");
    // A file where a folder is written and the reverse.
    refused(&cage, Folder, &[], "a regular file");
    refused(&frames, File, &[], "a folder");
    // What is fine: a new file beside the inputs, an existing unrelated file, a new folder.
    check_output(&t.join("out.cager"), File, &inputs).unwrap();
    std::fs::write(t.join("old.cager"), "x").unwrap();
    check_output(&t.join("old.cager"), File, &inputs).unwrap();
    check_output(&t.join("recon"), Folder, &inputs).unwrap();
    check_output(&t.join("recon/deeper"), Folder, &inputs).unwrap();
}

#[cfg(unix)]
#[test]
fn a_device_is_never_an_output() {
    let null = Path::new("/dev/null");
    if !null.exists() {
        eprintln!("skipping: /dev/null not found");
        return;
    }
    refused(null, OutputKind::File, &[], "a device");
}

/// Temporary files of killed writers go at the next write into their folder; those of running
/// processes and names of another shape stay.
#[cfg(target_os = "linux")]
#[test]
fn stale_temporary_files_of_dead_writers_are_removed() {
    let tmp = tempfile::tempdir().unwrap();
    let t = tmp.path();
    let mut child = std::process::Command::new("true").spawn().unwrap();
    let dead = child.id();
    child.wait().unwrap();
    assert!(!Path::new(&format!("/proc/{dead}")).exists());
    let stale = t.join(format!(".out.bin.tmp.{dead}.3"));
    let live = t.join(".out.bin.tmp.1.0"); // init runs
    let other = t.join(format!(".other.bin.tmp.{dead}.0"));
    let not_ours = t.join(format!(".out.bin.tmp.{dead}.x"));
    for p in [&stale, &live, &other, &not_ours] {
        std::fs::write(p, b"partial").unwrap();
    }
    cager::io::atomic_write_bytes(&t.join("out.bin"), b"whole").unwrap();
    assert_eq!(std::fs::read(t.join("out.bin")).unwrap(), b"whole");
    assert!(
        !stale.exists() && !other.exists(),
        "dead writers' temporary files are gone"
    );
    assert!(live.exists() && not_ours.exists());
}

/// A new folder output appears whole or not at all; an existing one rewritten in place holds
/// the marker until it is complete.
#[test]
fn folder_outputs_are_all_or_nothing_or_marked() {
    use cager::io::{FolderOutput, INCOMPLETE_MARKER};
    let tmp = tempfile::tempdir().unwrap();
    let dest = tmp.path().join("out");
    let names = |p: &Path| -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(p)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    // A failure mid-way (the output dropped unfinished): nothing appears, nothing is left.
    {
        let out = FolderOutput::begin(&dest).unwrap();
        assert!(!out.in_place());
        cager::io::atomic_write_bytes(&out.path().join("a.obj"), b"new a").unwrap();
        assert!(!dest.exists(), "not visible while being written");
    }
    assert!(!dest.exists());
    assert!(names(tmp.path()).is_empty(), "{:?}", names(tmp.path()));
    // Finished: the folder appears with every file.
    let out = FolderOutput::begin(&dest).unwrap();
    for n in ["a.obj", "b.obj"] {
        cager::io::atomic_write_bytes(&out.path().join(n), b"old").unwrap();
    }
    out.finish().unwrap();
    assert_eq!(names(&dest), ["a.obj", "b.obj"]);
    assert_eq!(names(tmp.path()), ["out"]);
    // Rewritten in place and interrupted: the marker tells the mix.
    {
        let out = FolderOutput::begin(&dest).unwrap();
        assert!(out.in_place());
        cager::io::atomic_write_bytes(&out.path().join("a.obj"), b"new").unwrap();
    }
    assert_eq!(names(&dest), [INCOMPLETE_MARKER, "a.obj", "b.obj"]);
    let out = FolderOutput::begin(&dest).unwrap();
    cager::io::atomic_write_bytes(&out.path().join("b.obj"), b"new").unwrap();
    out.finish().unwrap();
    assert_eq!(names(&dest), ["a.obj", "b.obj"]);
    assert_eq!(std::fs::read(dest.join("b.obj")).unwrap(), b"new");
}
