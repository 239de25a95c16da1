//! Checks shared by the fuzz targets: what every reader promises about a value it returns.
//! A reader may refuse any input with an `Error`; it must never panic, and what it accepts must
//! satisfy these properties (a failed assertion is a finding, like a crash).

use std::path::Path;

use cager::io::{PointCache, PointCacheFormat};
use cager::{Point, TriMesh};

/// Every coordinate is finite.
pub fn check_points(points: &[Point]) {
    for (i, p) in points.iter().enumerate() {
        assert!(
            p.iter().all(|x| x.is_finite()),
            "vertex {i} is not finite: {p:?}"
        );
    }
}

/// Finite vertices #V by 3 and faces #F by 3 that all index them.
pub fn check_mesh(mesh: &TriMesh) {
    check_points(&mesh.vertices);
    let n = mesh.vertices.len();
    for (f, t) in mesh.faces.iter().enumerate() {
        assert!(
            t.iter().all(|&i| i < n),
            "face {f} {t:?} indexes past {n} vertices"
        );
    }
}

/// The first byte of a fuzz input as a small selector, and the rest.
pub fn split_selector(data: &[u8]) -> (u8, &[u8]) {
    match data.split_first() {
        Some((&b, rest)) => (b, rest),
        None => (0, data),
    }
}

/// A point cache read from `data`: if the header is accepted, every frame is n finite points
/// (or an error naming it) and there are as many times as frames.
pub fn check_point_cache(data: &[u8], format: PointCacheFormat, name: &Path) {
    let Ok(cache) = PointCache::from_bytes(data.to_vec(), format, name) else {
        return;
    };
    assert!(cache.points > 0 && cache.frames > 0);
    assert_eq!(cache.times.len(), cache.frames);
    assert!(cache.times.iter().all(|t| t.is_finite()));
    for k in 0..cache.frames {
        if let Ok(frame) = cache.read_frame(k) {
            assert_eq!(frame.len(), cache.points);
            check_points(&frame);
        }
    }
    assert!(cache.read_frame(cache.frames).is_err());
}

/// `data` with the CRC-32 of every section that fits recomputed, so that mutations reach the
/// parser behind the checksums instead of stopping at them.
///
/// * `header`  bytes of the file header before the first section
/// * `head`    bytes of a section header; the payload follows it
/// * `len_at`  offset in the section header of the u64 LE payload length
/// * `crc_at`  offset in the section header of the u32 LE CRC-32 of the payload
pub fn fix_crcs(data: &[u8], header: usize, head: usize, len_at: usize, crc_at: usize) -> Vec<u8> {
    let mut out = data.to_vec();
    let mut at = header;
    while let Some(h) = out.get(at..at + head) {
        let len = u64::from_le_bytes(h[len_at..len_at + 8].try_into().expect("8 bytes"));
        let Some(end) = usize::try_from(len)
            .ok()
            .and_then(|l| (at + head).checked_add(l))
        else {
            break;
        };
        let Some(payload) = out.get(at + head..end) else {
            break;
        };
        let crc = crc32fast::hash(payload).to_le_bytes();
        out[at + crc_at..at + crc_at + 4].copy_from_slice(&crc);
        at = end;
    }
    out
}

/// Section layout of a checksummed container, for [`fix_crcs`]: file header bytes, section header
/// bytes, offset of the u64 payload length, offset of the u32 CRC-32.
pub struct Sections(pub usize, pub usize, pub usize, pub usize);

/// Runs `check` on `data` as given (its checksums mostly wrong), then with every CRC-32 made right.
pub fn with_and_without_crcs(data: &[u8], layout: Sections, check: impl Fn(&[u8])) {
    check(data);
    let Sections(header, head, len_at, crc_at) = layout;
    check(&fix_crcs(data, header, head, len_at, crc_at));
}
