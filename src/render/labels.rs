//! Where labels go ([`place`]: never over each other, never for a point that is off screen
//! or hidden behind a tyre; a value whose point is off screen pinned to the frame's edge with
//! the way to it), and stamping them into an offscreen image with a built-in 5×7 bitmap font
//! (the HD44780 character-LCD glyphs), so headless PNGs carry labels without a font library.
//! The interactive view draws the same placement with egui's fonts.

use glam::{Vec2, Vec3};

use super::camera::{Camera, Projection};
use super::gpu::RgbaImage;
use super::scene::{Label, LabelKind, PointRef, Wheel};

/// A label placed in the frame (pixels, origin top-left, y down).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed<'a> {
    pub label: &'a Label,
    /// Where its point projects, or for an off-screen value the nearest spot on the frame.
    pub anchor: Vec2,
    /// The text box's top-left corner and size.
    pub at: Vec2,
    pub size: Vec2,
    /// For an off-screen value: the unit direction on screen toward its point.
    pub toward: Option<Vec2>,
}

impl Placed<'_> {
    /// Whether two text boxes overlap.
    pub fn overlaps(&self, other: &Placed<'_>) -> bool {
        let (a0, a1) = (self.at, self.at + self.size);
        let (b0, b1) = (other.at, other.at + other.size);
        a0.x < b1.x && b0.x < a1.x && a0.y < b1.y && b0.y < a1.y
    }
}

/// How big a text is: (width, height) in pixels.
pub type Measure<'m> = &'m dyn Fn(&str) -> Vec2;

/// The bitmap font's measure (with its one-pixel halo).
pub fn bitmap_measure(text: &str) -> Vec2 {
    Vec2::new((text.chars().count() as f32 * ADVANCE as f32) + 2.0, 9.0)
}

/// Inset of a pinned value from the frame's edge (px).
const EDGE: f32 = 12.0;

/// Places `labels` in a `size` frame seen by `camera`: `first` (the selected and hovered
/// points) before values, values before other points; each at the first of four spots
/// around its anchor (right above, right below, left above, left below) that overlaps no
/// label already placed and lies inside the frame, or not at all. A point off screen, or
/// hidden behind one of `wheels`, is not labelled.
pub fn place<'a>(
    labels: &'a [Label],
    camera: &Camera,
    size: Vec2,
    wheels: &[Wheel],
    first: &[PointRef],
    measure: Measure<'_>,
) -> Vec<Placed<'a>> {
    let rank = |l: &Label| match l.kind {
        LabelKind::Point(id) if first.contains(&id) => 0,
        LabelKind::Value => 1,
        LabelKind::Point(_) => 2,
    };
    let mut order: Vec<&Label> = labels.iter().collect();
    order.sort_by_key(|l| rank(l));
    let inside = |p: Vec2| p.x >= 0.0 && p.y >= 0.0 && p.x <= size.x && p.y <= size.y;
    let mut placed: Vec<Placed<'a>> = Vec::new();
    for label in order {
        let projected = camera.project(label.position, size).map(|(p, _)| p);
        let (anchor, toward) = match (label.kind, projected) {
            (LabelKind::Point(_), Some(p)) if inside(p) => {
                if hidden(camera, label.position, wheels) {
                    continue;
                }
                (p, None)
            }
            (LabelKind::Point(_), _) => continue,
            (LabelKind::Value, Some(p)) if inside(p) => (p, None),
            (LabelKind::Value, projected) => {
                let centre = size * 0.5;
                let Some(way) = projected
                    .map(|p| (p - centre).normalize_or_zero())
                    .filter(|w| *w != Vec2::ZERO)
                else {
                    continue;
                };
                // Where the ray from the centre toward the point leaves the inset frame.
                let half = centre - Vec2::splat(EDGE);
                let t = (half.x / way.x.abs().max(1e-6)).min(half.y / way.y.abs().max(1e-6));
                (centre + way * t, Some(way))
            }
        };
        let text_size = measure(&label.text);
        let spots = [
            anchor + Vec2::new(6.0, -text_size.y - 2.0),
            anchor + Vec2::new(6.0, 2.0),
            anchor + Vec2::new(-6.0 - text_size.x, -text_size.y - 2.0),
            anchor + Vec2::new(-6.0 - text_size.x, 2.0),
        ];
        let chosen = spots.into_iter().map(|at| Placed {
            label,
            anchor,
            at,
            size: text_size,
            toward,
        });
        let fits = |c: &Placed<'_>| {
            inside(c.at) && inside(c.at + c.size) && !placed.iter().any(|p| p.overlaps(c))
        };
        if let Some(c) = chosen.into_iter().find(|c| fits(c)) {
            placed.push(c);
        }
    }
    placed
}

/// Whether a tyre stands between the eye and `point` (along the line of sight: from the eye
/// in perspective, parallel to the view direction in an orthographic view).
fn hidden(camera: &Camera, point: Vec3, wheels: &[Wheel]) -> bool {
    let eye = match camera.projection {
        Projection::Perspective { .. } => camera.eye(),
        Projection::Orthographic { .. } => point + camera.backward() * (camera.distance + 10.0),
    };
    wheels.iter().any(|w| w.blocks(eye, point))
}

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
        '%' => [0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03],
        ':' => [0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0],
        ',' => [0, 0, 0, 0, 0x0C, 0x04, 0x08],
        '(' => [0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02],
        ')' => [0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08],
        '<' => [0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02],
        '>' => [0x08, 0x04, 0x02, 0x01, 0x02, 0x04, 0x08],
        '^' => [0x04, 0x0A, 0x11, 0, 0, 0, 0],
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

/// Stamps the labels where [`place`] puts them (a pinned value with its way marked `<`, `>`,
/// `^` or `v`).
pub(crate) fn stamp_labels(
    image: &mut RgbaImage,
    labels: &[Label],
    wheels: &[Wheel],
    camera: &Camera,
) {
    let size = Vec2::new(image.width as f32, image.height as f32);
    for placed in place(labels, camera, size, wheels, &[], &bitmap_measure) {
        let text = match placed.toward {
            Some(w) if w.x.abs() >= w.y.abs() && w.x > 0.0 => format!("{} >", placed.label.text),
            Some(w) if w.x.abs() >= w.y.abs() => format!("< {}", placed.label.text),
            Some(w) if w.y > 0.0 => format!("{} v", placed.label.text),
            Some(_) => format!("{} ^", placed.label.text),
            None => placed.label.text.clone(),
        };
        stamp_text(image, placed.at + Vec2::ONE, &text);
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
