//! The body parser of the viewer's `/api/save` on arbitrary bytes: the first byte picks the cage
//! size m (1 to 16); the frame count is the one the body's length implies (so most inputs reach
//! the coordinate checks), and once one more than that (a length mismatch, always refused).
#![no_main]

use cager_view::decode_cages;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let (sel, body) = cager_fuzz::split_selector(data);
    let m = usize::from(sel % 16) + 1;
    let frames = body.len() / (m * 12);
    if let Ok(cages) = decode_cages(body, frames, m) {
        assert_eq!(body.len(), frames * m * 12);
        assert_eq!(cages.len(), frames);
        for cage in &cages {
            assert_eq!(cage.len(), m);
            assert!(cage.iter().flatten().all(|x| x.is_finite()));
        }
    }
    assert!(decode_cages(body, frames + 1, m).is_err());
});
