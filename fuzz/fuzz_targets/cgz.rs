//! The `.cgz` decoder on arbitrary bytes: an error, or a decoder whose every frame decodes to n
//! finite points.
#![no_main]

use std::path::Path;

use cager::codec::Decoder;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    cager_fuzz::with_and_without_crcs(data, cager_fuzz::Sections(20, 28, 8, 24), check);
});

fn check(data: &[u8]) {
    let Ok(dec) = Decoder::from_bytes(data, Path::new("fuzz.cgz")) else {
        return;
    };
    let n = dec.vertex_count();
    cager_fuzz::check_mesh(dec.rest_mesh());
    cager_fuzz::check_mesh(dec.rest_cage());
    for f in dec.frames() {
        let (_, frame) = f.expect("a decoder that opened decodes every frame on the CPU");
        assert_eq!(frame.len(), n);
        cager_fuzz::check_points(&frame);
    }
}
