//! The OFF reader on arbitrary bytes: an error or a well-formed mesh, never a panic.
#![no_main]

use std::path::Path;

use cager::io::{parse_mesh, MeshFormat};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = parse_mesh(data, MeshFormat::Off, Path::new("fuzz.off")) {
        cager_fuzz::check_mesh(&mesh);
    }
});
