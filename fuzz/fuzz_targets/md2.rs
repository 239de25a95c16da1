//! The MD2 reader on arbitrary bytes: an error or frames of equal length with faces in range.
#![no_main]

use std::path::Path;

use cager::io::parse_md2;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(md2) = parse_md2(data, Path::new("fuzz.md2")) {
        assert_eq!(md2.frame_names.len(), md2.frames.len());
        let n = md2.frames.first().map_or(0, Vec::len);
        for frame in &md2.frames {
            assert_eq!(frame.len(), n, "frames differ in vertex count");
            cager_fuzz::check_points(frame);
        }
        for t in &md2.faces {
            assert!(
                t.iter().all(|&i| i < n),
                "face {t:?} indexes past {n} vertices"
            );
        }
    }
});
