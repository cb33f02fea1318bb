//! What every plot in the app shares: 1-2-5 ticks, every major tick labelled with as many
//! decimals as its step needs, axis names as people read them with their units, explicit line
//! colours, and one legend row outside the plots (so no legend ever covers a curve).

use eframe::egui;
use egui_plot::{GridInput, GridMark, Plot};

use crate::units::{step_125_at_least as nice_up, tick_text};

pub(crate) use crate::units::{axis_name, capitalised};

/// The plots' minimum grid-line spacing (points): what egui_plot's `GridInput::base_step_size`
/// is worth of value, set on every plot by [`with_axes`] (egui_plot's own default is 8).
pub(crate) const GRID_MIN_PX: f32 = 8.0;

/// Grid marks on 1-2-5 steps at least `min_px` apart, every one labelled (egui_plot labels a
/// mark once its step spans its axis's label spacing), with unlabelled minor lines between;
/// where that leaves fewer than three labelled marks on a short axis, finer 1-2-5 steps down
/// to `floor_px` apart. `base_step_size` is [`GRID_MIN_PX`] points' worth of value.
pub(crate) fn nice_marks(input: &GridInput, min_px: f64, floor_px: f64) -> Vec<GridMark> {
    let per_px = input.base_step_size / f64::from(GRID_MIN_PX);
    let (lo, hi) = input.bounds;
    if !(per_px > 0.0 && per_px.is_finite() && lo.is_finite() && hi.is_finite()) {
        return Vec::new();
    }
    let majors = |step: f64| (hi / step).floor() - (lo / step).ceil() + 1.0;
    let mut step = nice_up(per_px * min_px);
    while majors(step) < 3.0 {
        let finer = step_125_below(step);
        if finer / per_px < floor_px - 1e-9 {
            break;
        }
        step = finer;
    }
    let mantissa = (step / 10f64.powf(step.log10().floor())).round();
    let minor = step / if mantissa == 2.0 { 2.0 } else { 5.0 };
    let mut marks = Vec::new();
    let mut k = (lo / minor).ceil();
    while k * minor <= hi && marks.len() < 400 {
        let value = k * minor;
        let major = ((value / step).round() * step - value).abs() < minor * 1e-6;
        marks.push(GridMark {
            value: if major {
                (value / step).round() * step
            } else {
                value
            },
            step_size: if major { step } else { minor },
        });
        k += 1.0;
    }
    marks
}

/// The 1-2-5 step below `step` (itself a 1-2-5 step): 5 → 2, 2 → 1, 1 → 0.5.
fn step_125_below(step: f64) -> f64 {
    let decade = 10f64.powf(step.log10().floor());
    let mantissa = (step / decade).round();
    decade
        * match mantissa as u32 {
            5 => 2.0,
            2 => 1.0,
            _ => 0.5,
        }
}

/// The y axis's least label spacing (points): a label for marks this far apart and more (egui_plot's
/// own default hides them below 20 points and fades them in to 30); a label is 14 high.
const Y_LABEL_MIN_PX: f32 = 15.0;

/// A tick's label with as many decimals as its step needs (0.05 → two), so that neighbouring
/// ticks never read the same.
pub(crate) fn tick_label(mark: GridMark) -> String {
    tick_text(mark.value, mark.step_size)
}

/// The least y span a metric's plot shows (docs/definitions.md "Plots": a curve that moves less is
/// drawn nearly flat, not blown up to the plot's height): 0.5° for angles, 5 mm for lengths, 5 %
/// for anti-geometry, 0.05 for ratios, 0.01 deg/mm for rates of change, a twentieth of the
/// values' size otherwise.
pub(crate) fn min_span(unit: crate::units::Unit, points: &[[f64; 2]]) -> f64 {
    use crate::units::Unit;
    match unit {
        Unit::Deg => 0.5,
        Unit::Mm => 5.0,
        Unit::Pct => 5.0,
        Unit::DegPerMm => 0.01,
        Unit::Si("") => 0.05,
        _ => {
            let size = points.iter().map(|p| p[1].abs()).fold(0.0, f64::max);
            (0.05 * size).max(1e-9)
        }
    }
}

/// `plot` showing at least `min_span` of y around the middle of `points`: a reading that is
/// constant but for solver rounding (1e-11 deg of toe on an all-rigid axle) draws flat, not as
/// noise blown up to the plot's height.
pub(crate) fn with_min_y_span<'a>(plot: Plot<'a>, points: &[[f64; 2]], min_span: f64) -> Plot<'a> {
    let (lo, hi) = points
        .iter()
        .map(|p| p[1])
        .filter(|y| y.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), y| {
            (lo.min(y), hi.max(y))
        });
    if lo > hi || hi - lo >= min_span {
        return plot;
    }
    let mid = 0.5 * (lo + hi);
    plot.include_y(mid - 0.5 * min_span)
        .include_y(mid + 0.5 * min_span)
}

/// A plot with the shared axes: 1-2-5 ticks on both (or on y only, for a log-frequency x
/// that keeps its own marks), labelled.
pub(crate) fn with_axes(plot: Plot<'_>, linear_x: bool) -> Plot<'_> {
    let plot = plot
        .grid_spacing(egui::Rangef::new(GRID_MIN_PX, 300.0))
        .custom_y_axes(vec![
            egui_plot::AxisHints::new_y().label_spacing(Y_LABEL_MIN_PX..=Y_LABEL_MIN_PX + 2.0),
        ])
        .y_grid_spacer(|input| nice_marks(&input, 30.0, f64::from(Y_LABEL_MIN_PX) + 1.0))
        .y_axis_formatter(|mark, _| tick_label(mark));
    if linear_x {
        plot.x_grid_spacer(|input| nice_marks(&input, 80.0, 80.0))
            .x_axis_formatter(|mark, _| tick_label(mark))
    } else {
        plot
    }
}

/// How a line is drawn, for the legend.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Stroke {
    Solid,
    Dashed,
    Dotted,
}

/// One legend row: a swatch and a name per line.
pub(crate) fn legend_row(ui: &mut egui::Ui, items: &[(egui::Color32, Stroke, &str)]) {
    for &(colour, kind, text) in items {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(26.0, 12.0), egui::Sense::hover());
        let y = rect.center().y;
        let stroke = egui::Stroke::new(2.0, colour);
        let (dash, gap) = match kind {
            Stroke::Solid => (26.0, 0.0),
            Stroke::Dashed => (5.0, 4.0),
            Stroke::Dotted => (1.5, 3.0),
        };
        let mut x = rect.left();
        while x < rect.right() {
            let end = (x + dash).min(rect.right());
            ui.painter()
                .line_segment([egui::pos2(x, y), egui::pos2(end, y)], stroke);
            x = end + gap;
        }
        ui.label(text);
    }
}

/// egui_plot's automatic colour for the `index`th item (golden-ratio hues), set explicitly so
/// the legend row matches the lines.
pub(crate) fn auto_colour(index: usize) -> egui::Color32 {
    let golden_ratio = std::f32::consts::GOLDEN_RATIO - 1.0;
    let h = index as f32 * golden_ratio;
    egui::epaint::Hsva::new(h, 0.85, 0.5, 1.0).into()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn marks(lo: f64, hi: f64, pixels: f64, min_px: f64) -> Vec<GridMark> {
        // What egui_plot hands the spacer: GRID_MIN_PX points' worth of value.
        let base_step_size = (hi - lo) / pixels * f64::from(GRID_MIN_PX);
        nice_marks(
            &GridInput {
                bounds: (lo, hi),
                base_step_size,
            },
            min_px,
            16.0,
        )
    }

    /// A short axis (a plot 70 points tall) still carries three labelled marks, on a finer
    /// 1-2-5 step no closer than the labels allow.
    #[test]
    fn a_short_axis_carries_three_labelled_marks() {
        for (lo, hi, px) in [(0.0, 45.0, 70.0), (-1.7, 1.9, 60.0), (9.8e3, 2.02e4, 75.0)] {
            let all = marks(lo, hi, px, 30.0);
            let step = all.iter().map(|m| m.step_size).fold(0.0, f64::max);
            let labelled = all.iter().filter(|m| m.step_size == step).count();
            assert!(
                labelled >= 3,
                "{lo}..{hi} over {px} px: {labelled} labelled"
            );
            assert!(step / (hi - lo) * px >= 16.0 - 1e-9, "at least 16 px apart");
        }
    }

    #[test]
    fn ticks_are_1_2_5_steps_labelled_with_distinct_text() {
        for (lo, hi, px) in [
            (-80.0, 80.0, 400.0),
            (12.35, 12.47, 150.0),
            (-3.1, 0.4, 150.0),
            (0.0, 2.0e4, 300.0),
        ] {
            let all = marks(lo, hi, px, 30.0);
            let step = all.iter().map(|m| m.step_size).fold(0.0, f64::max);
            let mantissa = step / 10f64.powf(step.log10().floor());
            assert!(
                [1.0, 2.0, 5.0].iter().any(|m| (mantissa - m).abs() < 1e-9),
                "{step}"
            );
            assert!(step / (hi - lo) * px >= 30.0 - 1e-9, "at least 30 px apart");
            // And no sparser than the next 1-2-5 step needs (so an axis carries its labels).
            assert!(
                step / (hi - lo) * px <= 2.5 * 30.0 + 1e-9,
                "at most 75 px apart"
            );
            let labels: Vec<String> = all
                .iter()
                .filter(|m| m.step_size == step)
                .map(|m| tick_label(*m))
                .collect();
            assert!(labels.len() >= 2, "{lo}..{hi}: {labels:?}");
            let mut unique = labels.clone();
            unique.dedup();
            assert_eq!(unique, labels, "neighbouring ticks read differently");
        }
        assert_eq!(
            tick_label(GridMark {
                value: 12.45,
                step_size: 0.05
            }),
            "12.45"
        );
        assert_eq!(
            tick_label(GridMark {
                value: -1e-17,
                step_size: 0.5
            }),
            "0.0"
        );
        assert_eq!(
            tick_label(GridMark {
                value: 50.0,
                step_size: 50.0
            }),
            "50"
        );
    }

    #[test]
    fn names_read_as_people_write_them() {
        use crate::units::Unit;
        assert_eq!(axis_name("camber", Unit::Deg), "Camber (deg)");
        assert_eq!(
            axis_name("spring motion ratio", Unit::Si("")),
            "Spring motion ratio"
        );
    }
}
