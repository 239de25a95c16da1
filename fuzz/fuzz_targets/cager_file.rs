//! The `.cager` reader on arbitrary bytes: an error, or a well-formed file that writes out and
//! reads back to the same header and frame count (not the same bytes: unknown sections are
//! skipped on reading).
#![no_main]

use std::path::Path;

use cager::container::CagerFile;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    cager_fuzz::with_and_without_crcs(data, cager_fuzz::Sections(20, 16, 4, 12), check);
});

fn check(data: &[u8]) {
    let Ok(file) = CagerFile::from_bytes(data, Path::new("fuzz.cager")) else {
        return;
    };
    cager_fuzz::check_mesh(&file.header.rest_mesh);
    cager_fuzz::check_mesh(&file.header.rest_cage);
    let m = file.header.rest_cage.vertices.len();
    assert!(
        file.cages.iter().all(|c| c.len() == m),
        "a cage is not m points"
    );
    let bytes = file.to_bytes().expect("a file that was read writes back");
    let again = CagerFile::from_bytes(&bytes, Path::new("fuzz.cager")).expect("reads back");
    assert_eq!(again.header, file.header);
    assert_eq!(again.cages.len(), file.cages.len());
}
