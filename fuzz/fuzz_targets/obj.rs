//! The OBJ reader on arbitrary bytes: an error or a well-formed mesh, never a panic.
#![no_main]

use std::path::Path;

use cager::io::{parse_mesh, MeshFormat};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(mesh) = parse_mesh(data, MeshFormat::Obj, Path::new("fuzz.obj")) {
        cager_fuzz::check_mesh(&mesh);
    }
});
