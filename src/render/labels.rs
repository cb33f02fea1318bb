//! Where labels go ([`place`]: never over each other, never for a point that is off screen
//! or hidden behind a tyre; a value whose point is off screen pinned to the frame's edge with
//! the way to it), and stamping them into an offscreen image in the app's own monospace face
//! (Hack, rasterised with ab_glyph), so `render`'s PNGs read like the window. The interactive
//! view draws the same placement with egui.

use std::sync::OnceLock;

use ab_glyph::{Font, FontRef, PxScale, ScaleFont};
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

/// The label font: Hack, the monospace face egui draws the app's labels with, so the view and
/// `render`'s images read alike.
fn font() -> Option<&'static FontRef<'static>> {
    static FONT: OnceLock<Option<FontRef<'static>>> = OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(epaint_default_fonts::HACK_REGULAR).ok())
        .as_ref()
}

/// Label text size (px).
const TEXT_PX: f32 = 13.0;

/// A text's box in `render`'s images (with its one-pixel halo on each side).
pub fn font_measure(text: &str) -> Vec2 {
    let Some(font) = font() else {
        return Vec2::ZERO;
    };
    let scaled = font.as_scaled(PxScale::from(TEXT_PX));
    let width: f32 = text
        .chars()
        .map(|c| scaled.h_advance(font.glyph_id(c)))
        .sum();
    Vec2::new(
        width.ceil() + 2.0,
        (scaled.ascent() - scaled.descent()).ceil() + 2.0,
    )
}

/// Stamps `text` with its box's top-left corner at `at` (pixels): dark anti-aliased glyphs
/// on the box filled 85 % white, as the app draws its labels, so text reads over anything.
pub(crate) fn stamp_text(image: &mut RgbaImage, at: Vec2, text: &str) {
    let Some(font) = font() else {
        return;
    };
    let size = font_measure(text);
    let (w, h) = (size.x as usize, size.y as usize);
    let scaled = font.as_scaled(PxScale::from(TEXT_PX));
    // The glyphs' coverage over the text box (0..1).
    let mut alpha = vec![0.0f32; w * h];
    let mut x = 1.0;
    for c in text.chars() {
        let id = font.glyph_id(c);
        let glyph = id.with_scale_and_position(TEXT_PX, ab_glyph::point(x, 1.0 + scaled.ascent()));
        x += scaled.h_advance(id);
        if let Some(outlined) = font.outline_glyph(glyph) {
            let bounds = outlined.px_bounds();
            outlined.draw(|gx, gy, coverage| {
                let px = bounds.min.x as i64 + i64::from(gx);
                let py = bounds.min.y as i64 + i64::from(gy);
                if (0..w as i64).contains(&px) && (0..h as i64).contains(&py) {
                    let a = &mut alpha[py as usize * w + px as usize];
                    *a = a.max(coverage.clamp(0.0, 1.0));
                }
            });
        }
    }
    let coverage = |x: i64, y: i64| -> f32 {
        if (0..w as i64).contains(&x) && (0..h as i64).contains(&y) {
            alpha[y as usize * w + x as usize]
        } else {
            0.0
        }
    };
    let (iw, ih) = (i64::from(image.width), i64::from(image.height));
    let origin = (at.x.round() as i64, at.y.round() as i64);
    for y in 0..h as i64 {
        for x in 0..w as i64 {
            let (px, py) = (origin.0 + x, origin.1 + y);
            if !((0..iw).contains(&px) && (0..ih).contains(&py)) {
                continue;
            }
            let (halo, ink) = (0.85, coverage(x, y));
            let i = ((py * iw + px) * 4) as usize;
            for channel in &mut image.pixels[i..i + 3] {
                let under = f32::from(*channel);
                let lit = under + (255.0 - under) * halo;
                *channel = (lit + (20.0 - lit) * ink).round().clamp(0.0, 255.0) as u8;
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
    for placed in place(labels, camera, size, wheels, &[], &font_measure) {
        let text = match placed.toward {
            Some(w) if w.x.abs() >= w.y.abs() && w.x > 0.0 => format!("{} >", placed.label.text),
            Some(w) if w.x.abs() >= w.y.abs() => format!("< {}", placed.label.text),
            Some(w) if w.y > 0.0 => format!("{} v", placed.label.text),
            Some(_) => format!("{} ^", placed.label.text),
            None => placed.label.text.clone(),
        };
        stamp_text(image, placed.at, &text);
    }
}

/// A render's annotations: in an orthographic view a scale bar where the app draws it
/// ([`Camera::scale_bar_in`]: a 1-2-5 length about 120 px long at the bottom right, ticked at
/// both ends, its length above it), and each corner's side, `L` or `R` (vehicle left is +Y), under its
/// contact patch; where patches overlap on screen (front and rear in the front view, left and
/// right in the side view) only the nearest is marked.
pub(crate) fn stamp_annotations(image: &mut RgbaImage, patches: &[Vec3], camera: &Camera) {
    let size = Vec2::new(image.width as f32, image.height as f32);
    let mut marked: Vec<Vec2> = Vec::new();
    let mut by_depth: Vec<(Vec2, f32, Vec3)> = patches
        .iter()
        .filter_map(|p| {
            let (at, depth) = camera.project(*p, size)?;
            Some((at, depth, *p))
        })
        .collect();
    by_depth.sort_by(|a, b| a.1.total_cmp(&b.1));
    for (at, _, patch) in by_depth {
        if marked.iter().any(|m| m.distance(at) < 12.0) {
            continue;
        }
        marked.push(at);
        let text = if patch.y >= 0.0 { "L" } else { "R" };
        let box_size = font_measure(text);
        stamp_text(image, at + Vec2::new(-0.5 * box_size.x, 4.0), text);
    }
    if let Some(bar) = camera.scale_bar_in(size) {
        let (x0, x1, y) = (bar.left, bar.right, bar.y);
        fill_rect(image, Vec2::new(x0, y - 1.0), Vec2::new(x1, y + 1.0));
        for x in [x0, x1] {
            fill_rect(
                image,
                Vec2::new(x - 1.0, y - 5.0),
                Vec2::new(x + 1.0, y + 5.0),
            );
        }
        let box_size = font_measure(&bar.text);
        stamp_text(
            image,
            Vec2::new(0.5 * (x0 + x1 - box_size.x), y - 6.0 - box_size.y),
            &bar.text,
        );
    }
}

/// Fills the pixels from `min` to `max` (inclusive, clipped to the image) dark grey.
fn fill_rect(image: &mut RgbaImage, min: Vec2, max: Vec2) {
    let (w, h) = (image.width as i64, image.height as i64);
    let (x0, y0) = ((min.x.round() as i64).max(0), (min.y.round() as i64).max(0));
    let (x1, y1) = (
        (max.x.round() as i64).min(w - 1),
        (max.y.round() as i64).min(h - 1),
    );
    for y in y0..=y1 {
        for x in x0..=x1 {
            let i = ((y * w + x) * 4) as usize;
            image.pixels[i..i + 3].fill(40);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grey(width: u32, height: u32) -> RgbaImage {
        RgbaImage {
            width,
            height,
            pixels: vec![128; (width * height * 4) as usize],
        }
    }

    #[test]
    fn stamps_dark_glyphs_on_a_halo_inside_their_box_and_the_image_only() {
        let mut image = grey(120, 30);
        let at = Vec2::new(4.0, 4.0);
        stamp_text(&mut image, at, "RC 65 mm");
        let size = font_measure("RC 65 mm");
        assert!(size.x > 40.0 && size.y >= TEXT_PX, "{size}");
        let (mut dark, mut light) = (0, 0);
        for y in 0..30u32 {
            for x in 0..120u32 {
                let v = image.pixels[((y * 120 + x) * 4) as usize];
                let inside = (x as f32) >= at.x - 0.5
                    && (x as f32) < at.x + size.x + 0.5
                    && (y as f32) >= at.y - 0.5
                    && (y as f32) < at.y + size.y + 0.5;
                if v != 128 {
                    assert!(inside, "({x}, {y}) changed outside the text's box");
                }
                if v < 60 {
                    dark += 1;
                }
                if v > 200 {
                    light += 1;
                }
            }
        }
        assert!(dark > 40, "glyph ink: {dark} pixels");
        assert!(light > dark, "on a light box: {light} light pixels");
        // Clipped at the edges, nothing drawn from outside.
        let mut edge = grey(20, 10);
        stamp_text(&mut edge, Vec2::new(12.0, 4.0), "WWW");
        stamp_text(&mut edge, Vec2::new(-500.0, -500.0), "X");
        assert!(edge.pixels.chunks(4).any(|p| p[0] != 128));
    }

    /// The front view (from ahead: vehicle left on the image's right) marks each patch with its
    /// side, the nearer of two that coincide on screen only, and draws a scale bar in the
    /// bottom-right corner; the iso view (perspective) draws no scale bar.
    #[test]
    fn renders_mark_each_side_under_its_patch_and_carry_a_scale_bar_when_orthographic() {
        use super::super::camera::StandardView;
        let (w, h) = (400u32, 400u32);
        let white = || RgbaImage {
            width: w,
            height: h,
            pixels: vec![255; (w * h * 4) as usize],
        };
        let left = Vec3::new(0.0, 0.75, 0.0);
        let right = Vec3::new(0.0, -0.75, 0.0);
        let rear_left = Vec3::new(-2.8, 0.75, 0.0);
        let (min, max) = (Vec3::new(-2.8, -0.9, 0.0), Vec3::new(0.3, 0.9, 0.7));
        let camera = Camera::standard(StandardView::Front, min, max, w as f32 / h as f32);
        let mut image = white();
        stamp_annotations(&mut image, &[left, right, rear_left], &camera);
        let size = Vec2::new(w as f32, h as f32);
        let box_of = |patch: Vec3, text: &str| {
            let (at, _) = camera.project(patch, size).expect("in view");
            at + Vec2::new(-0.5 * font_measure(text).x, 4.0)
        };
        let region = |image: &RgbaImage, at: Vec2, text: &str| {
            let size = font_measure(text);
            let mut out = Vec::new();
            for y in 0..size.y as i64 {
                for x in 0..size.x as i64 {
                    let (px, py) = (at.x.round() as i64 + x, at.y.round() as i64 + y);
                    out.push(image.pixels[((py * i64::from(w) + px) * 4) as usize]);
                }
            }
            out
        };
        for (patch, text, other) in [(left, "L", "R"), (right, "R", "L")] {
            let at = box_of(patch, text);
            let mut alone = white();
            stamp_text(&mut alone, at, text);
            let mut wrong = white();
            stamp_text(&mut wrong, at, other);
            assert_eq!(region(&image, at, text), region(&alone, at, text), "{text}");
            assert_ne!(region(&image, at, text), region(&wrong, at, text), "{text}");
        }
        assert!(
            box_of(left, "L").x > box_of(right, "R").x,
            "left on the right from ahead"
        );
        let dark_corner = |image: &RgbaImage| {
            (h - 40..h - 20)
                .flat_map(|y| (w - 150..w - 10).map(move |x| (x, y)))
                .filter(|(x, y)| image.pixels[((y * w + x) * 4) as usize] < 100)
                .count()
        };
        assert!(dark_corner(&image) > 100, "a scale bar");
        let iso = Camera::standard(StandardView::Iso, min, max, w as f32 / h as f32);
        let mut image = white();
        stamp_annotations(&mut image, &[], &iso);
        assert_eq!(dark_corner(&image), 0);
    }

    #[test]
    fn wider_text_measures_wider_and_every_label_character_has_a_glyph() {
        assert!(font_measure("lca_outer").x > font_measure("lca").x);
        let font = font().expect("the bundled face parses");
        for c in "abcdefghijklmnopqrstuvwxyz0123456789_-.:%(),<>^ ".chars() {
            assert_ne!(font.glyph_id(c).0, 0, "{c:?} has a glyph");
        }
    }
}
