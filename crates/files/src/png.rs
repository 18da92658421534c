//! Recurrence plots as PNG images.

use roadchaos_rqa::RecurrenceMatrix;

/// A greyscale PNG of a recurrence matrix, at most `size` pixels on a side, row 0 at the bottom
/// as recurrence plots are drawn. A pixel that covers several cells is as dark as the fraction of
/// them that recur (black all, white none, grey between, rounded to the nearest of 256 levels),
/// so that a plot of 10⁵ points shows its density rather than turning black; at one cell per
/// pixel it is black or white.
pub fn recurrence_png(m: &RecurrenceMatrix, size: usize) -> Result<Vec<u8>, String> {
    let (rows, cols) = (m.rows(), m.cols());
    let f = rows.max(cols).div_ceil(size.max(1)).max(1);
    let (h, w) = (rows.div_ceil(f), cols.div_ceil(f));
    // recurrent cells and all cells per pixel (edge pixels cover fewer)
    let mut hits = vec![0u64; w * h];
    for j in 0..cols {
        for i in 0..rows {
            if m.get(i, j) {
                hits[(h - 1 - i / f) * w + j / f] += 1;
            }
        }
    }
    let covered = |pixel: usize| -> u64 {
        let (py, px) = (h - 1 - pixel / w, pixel % w);
        let height = (rows - py * f).min(f) as u64;
        let width = (cols - px * f).min(f) as u64;
        height * width
    };
    let pixels: Vec<u8> = hits
        .iter()
        .enumerate()
        .map(|(k, &n)| {
            let dark = n as f64 / covered(k) as f64;
            (255.0 * (1.0 - dark)).round() as u8
        })
        .collect();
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

#[cfg(test)]
mod tests {
    use super::*;
    use roadchaos_rqa::{Norm, Points, Profile, Settings, recurrence_matrix};

    fn grey_levels(png: &[u8]) -> (u32, u32, Vec<u8>) {
        let mut reader = png::Decoder::new(std::io::Cursor::new(png))
            .read_info()
            .unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        buf.truncate(info.buffer_size());
        (info.width, info.height, buf)
    }

    #[test]
    fn pixels_show_the_fraction_of_recurrent_cells() {
        // points 0, 0, 10, 10 on a line, ε = 1: two 2 × 2 blocks of recurrences on the diagonal
        let p = Points::from_columns(vec![vec![0.0, 0.0, 10.0, 10.0]]).unwrap();
        let (m, _) =
            recurrence_matrix(&p, &Settings::new(Norm::Euclidean, 1.0, Profile::Paper)).unwrap();
        // one cell per pixel: black or white
        let (w, h, px) = grey_levels(&recurrence_png(&m, 4).unwrap());
        assert_eq!((w, h), (4, 4));
        assert!(px.iter().all(|&v| v == 0 || v == 255));
        assert_eq!(px.iter().filter(|&&v| v == 0).count(), 8);
        // 2 × 2 cells per pixel: the diagonal pixels are wholly recurrent, the others empty
        let (w, h, px) = grey_levels(&recurrence_png(&m, 2).unwrap());
        assert_eq!((w, h), (2, 2));
        // row 0 at the bottom: the bottom-left and top-right pixels are black
        assert_eq!(px, vec![255, 0, 0, 255]);
        // 4 × 4 cells in one pixel: half of them recur, a mid grey
        let (_, _, px) = grey_levels(&recurrence_png(&m, 1).unwrap());
        assert_eq!(px, vec![128]);
    }
}
