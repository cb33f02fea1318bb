//! Point labels stamped into an offscreen image with a built-in 5×7 bitmap font (the HD44780
//! character-LCD glyphs), so headless PNGs can carry labels without a font library. The
//! interactive view draws labels with egui's fonts instead.

use glam::Vec2;

use super::camera::Camera;
use super::gpu::RgbaImage;
use super::scene::Label;

/// Glyph rows, top to bottom, five bits each (bit 4 = leftmost column).
fn glyph(c: char) -> [u8; 7] {
    match c.to_ascii_uppercase() {
        'A' => [0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11],
        'B' => [0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E],
        'C' => [0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E],
        'D' => [0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C],
        'E' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F],
        'F' => [0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10],
        'G' => [0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F],
        'H' => [0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11],
        'I' => [0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E],
        'J' => [0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C],
        'K' => [0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11],
        'L' => [0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F],
        'M' => [0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11],
        'N' => [0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11],
        'O' => [0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'P' => [0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10],
        'Q' => [0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D],
        'R' => [0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11],
        'S' => [0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E],
        'T' => [0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04],
        'U' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E],
        'V' => [0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04],
        'W' => [0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A],
        'X' => [0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11],
        'Y' => [0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04],
        'Z' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F],
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '_' => [0, 0, 0, 0, 0, 0, 0x1F],
        '-' => [0, 0, 0, 0x1F, 0, 0, 0],
        '.' => [0, 0, 0, 0, 0, 0x0C, 0x0C],
        _ => [0; 7],
    }
}

/// Pixels per font dot.
const SCALE: i32 = 1;
/// Advance per character (5 columns and a gap), in dots.
const ADVANCE: i32 = 6;

/// Stamps `text` with its top-left corner at `at` (pixels), dark on a white halo.
pub(crate) fn stamp_text(image: &mut RgbaImage, at: Vec2, text: &str) {
    let (w, h) = (image.width as i32, image.height as i32);
    let mut put = |x: i32, y: i32, value: u8| {
        if (0..w).contains(&x) && (0..h).contains(&y) {
            let i = ((y * w + x) * 4) as usize;
            image.pixels[i..i + 3].copy_from_slice(&[value, value, value]);
        }
    };
    let origin = (at.x.round() as i32, at.y.round() as i32);
    for pass in [255u8, 20] {
        for (k, c) in text.chars().enumerate() {
            let rows = glyph(c);
            for (row, bits) in rows.iter().enumerate() {
                for col in 0..5 {
                    if bits & (0x10 >> col) == 0 {
                        continue;
                    }
                    let x = origin.0 + (k as i32 * ADVANCE + col) * SCALE;
                    let y = origin.1 + row as i32 * SCALE;
                    if pass == 255 {
                        // The halo: the dot's neighbours in white, so text reads over anything.
                        for (dx, dy) in [(-1, 0), (1, 0), (0, -1), (0, 1)] {
                            put(x + dx, y + dy, pass);
                        }
                    } else {
                        put(x, y, pass);
                    }
                }
            }
        }
    }
}

/// Stamps every label next to where its point projects.
pub(crate) fn stamp_labels(image: &mut RgbaImage, labels: &[Label], camera: &Camera) {
    let size = Vec2::new(image.width as f32, image.height as f32);
    for label in labels {
        if let Some((pixel, _)) = camera.project(label.position, size) {
            stamp_text(image, pixel + Vec2::new(6.0, -10.0), &label.text);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_dark_glyph_dots_inside_the_image_only() {
        let mut image = RgbaImage {
            width: 40,
            height: 12,
            pixels: vec![128; 40 * 12 * 4],
        };
        stamp_text(&mut image, Vec2::new(2.0, 2.0), "L1");
        let dark = image.pixels.chunks(4).filter(|p| p[0] == 20).count();
        assert_eq!(dark, 11 + 10, "L has 11 dots, 1 has 10");
        // Clipped at the edge: at (35, 8) in a 40×12 image the first W shows its five columns
        // and its top four rows, nothing of the rest; far outside nothing is drawn.
        let visible_w: u32 = glyph('W')[..4].iter().map(|row| row.count_ones()).sum();
        stamp_text(&mut image, Vec2::new(35.0, 8.0), "WWW");
        let dark_after = image.pixels.chunks(4).filter(|p| p[0] == 20).count();
        assert_eq!(
            dark_after,
            dark + visible_w as usize,
            "only the visible part is drawn"
        );
        stamp_text(&mut image, Vec2::new(-100.0, -100.0), "X");
        let dark_outside = image.pixels.chunks(4).filter(|p| p[0] == 20).count();
        assert_eq!(
            dark_outside, dark_after,
            "nothing drawn from outside the image"
        );
    }
}
