//! The MDD point-cache reader on arbitrary bytes: an error, or a cache whose every frame is
//! n finite points or an error naming it.
#![no_main]

use std::path::Path;

use cager::io::PointCacheFormat;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    cager_fuzz::check_point_cache(data, PointCacheFormat::Mdd, Path::new("fuzz.mdd"));
});
