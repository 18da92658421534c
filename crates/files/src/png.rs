//! Recurrence plots as PNG images.

use roadchaos_rqa::RecurrenceMatrix;

/// A greyscale PNG of a recurrence matrix, at most `size` pixels on a side (pixels that cover
/// several cells are black if any of them recurs), row 0 at the bottom as recurrence plots are
/// drawn.
pub fn recurrence_png(m: &RecurrenceMatrix, size: usize) -> Result<Vec<u8>, String> {
    let (rows, cols) = (m.rows(), m.cols());
    let f = rows.max(cols).div_ceil(size.max(1)).max(1);
    let (h, w) = (rows.div_ceil(f), cols.div_ceil(f));
    let mut pixels = vec![255u8; w * h];
    for j in 0..cols {
        for i in 0..rows {
            if m.get(i, j) {
                pixels[(h - 1 - i / f) * w + j / f] = 0;
            }
        }
    }
    let mut out = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut out, w as u32, h as u32);
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(|e| e.to_string())?;
        writer
            .write_image_data(&pixels)
            .map_err(|e| e.to_string())?;
    }
    Ok(out)
}
