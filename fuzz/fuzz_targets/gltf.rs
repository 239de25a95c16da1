//! The glTF / GLB reader on arbitrary bytes (JSON, or the GLB container when the input starts
//! with "glTF"): an error, or an animation whose sample times are finite and sorted and whose
//! poses at the first, middle and last time are well-formed meshes of the same size.
#![no_main]

use std::path::Path;

use cager::io::GltfAnimation;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // A folder that does not exist: a buffer URI naming a file beside it cannot be read.
    let name = Path::new("/nonexistent-cager-fuzz/fuzz.glb");
    let Ok(anim) = GltfAnimation::parse(data, name, None) else {
        return;
    };
    let Ok(times) = anim.sample_times(None) else {
        return;
    };
    assert!(!times.is_empty());
    assert!(times.iter().all(|t| t.is_finite()));
    assert!(
        times.windows(2).all(|w| w[0] < w[1]),
        "times not increasing"
    );
    for t in [times[0], times[times.len() / 2], times[times.len() - 1]] {
        if let Ok(mesh) = anim.evaluate(t) {
            assert_eq!(mesh.vertices.len(), anim.vertex_count());
            cager_fuzz::check_mesh(&mesh);
        }
    }
});
