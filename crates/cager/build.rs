//! Tests on real data need the shared data folder (`../shared/data` beside the project, or the
//! folder `CAGER_SHARED_DATA` names): with it they run (`cfg(shared_data)`), without it
//! `cargo test` lists them as ignored with the reason. The tests find it at
//! `env!("CAGER_SHARED_DATA_DIR")`. cager-cli and cager-report build with this same script.
use std::path::PathBuf;

fn main() {
    println!("cargo::rustc-check-cfg=cfg(shared_data)");
    println!("cargo::rerun-if-env-changed=CAGER_SHARED_DATA");
    let here = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let dir = match std::env::var_os("CAGER_SHARED_DATA") {
        Some(p) => here.join(p), // an absolute path replaces `here`
        None => here.join("../../../shared/data"),
    };
    println!("cargo::rustc-env=CAGER_SHARED_DATA_DIR={}", dir.display());
    if dir.is_dir() {
        // Its README, not the whole folder: a file added to the data rebuilds nothing.
        let readme = dir.join("README.md");
        println!(
            "cargo::rerun-if-changed={}",
            if readme.exists() { readme } else { dir }.display()
        );
        println!("cargo::rustc-cfg=shared_data");
    }
}
