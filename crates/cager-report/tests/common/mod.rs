//! Helpers shared by the report tests.

use std::path::Path;

/// RGB pixels of a PNG, with its width.
pub fn pixels(path: &Path) -> (Vec<[u8; 3]>, usize) {
    let bytes = std::fs::read(path).unwrap();
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    let info = reader.next_frame(&mut buf).unwrap();
    let px = buf[..info.buffer_size()]
        .chunks_exact(3)
        .map(|p| [p[0], p[1], p[2]])
        .collect();
    (px, info.width as usize)
}
