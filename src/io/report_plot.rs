//! Line plots as SVG, drawn with plotters (its SVG backend): the one SVG plotting path, for the
//! design report and the app's File ▸ Export plot. Axes with their names and units, the current
//! design solid, the baseline dashed, a marked position (the design position, the pose, 0.5 Hz),
//! a legend.

use plotters::prelude::*;

/// One curve of a plot: `(x, y)` in the axes' units; a non-finite point breaks the line there
/// (a gap, as the app draws it: the turning radius straight ahead).
pub(crate) struct Curve<'a> {
    pub name: &'a str,
    pub points: Vec<(f64, f64)>,
    pub dashed: bool,
}

/// A plot to draw.
pub(crate) struct LinePlot<'a> {
    pub title: &'a str,
    pub x_name: &'a str,
    pub y_name: &'a str,
    pub curves: &'a [Curve<'a>],
    /// A grey vertical line at this x, named in the legend.
    pub marker: Option<(f64, &'a str)>,
    /// x drawn on a log10 scale and labelled in its own units.
    pub log_x: bool,
}

/// What plotters reported while drawing (an empty or degenerate range is widened, never an
/// error).
#[derive(Debug, thiserror::Error)]
#[error("the plot could not be drawn: {0}")]
pub(crate) struct PlotError(String);

fn failed(e: impl std::fmt::Display) -> PlotError {
    PlotError(e.to_string())
}

/// Colours of the current design and the baseline, as the app draws them.
const CURRENT: RGBColor = RGBColor(200, 40, 40);
const BASELINE: RGBColor = RGBColor(60, 110, 200);
const MARKER: RGBColor = RGBColor(150, 150, 150);

/// `points` cut into runs of finite points (on a log axis x positive too, and mapped to log10).
fn finite_runs(points: &[(f64, f64)], log_x: bool) -> Vec<Vec<(f64, f64)>> {
    let mut runs = vec![Vec::new()];
    for &(x, y) in points {
        if x.is_finite() && y.is_finite() && (!log_x || x > 0.0) {
            let x = if log_x { x.log10() } else { x };
            if let Some(run) = runs.last_mut() {
                run.push((x, y));
            }
        } else if runs.last().is_some_and(|run| !run.is_empty()) {
            runs.push(Vec::new());
        }
    }
    runs.retain(|run| !run.is_empty());
    runs
}

/// The drawn ranges of x and y: x to the data, y padded 8 %; a single value is widened by one
/// unit either way, no data gives −1..1 (y padded as ever).
fn ranges<'a>(points: impl Iterator<Item = &'a (f64, f64)>) -> ([f64; 2], [f64; 2]) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in points {
        x0 = x0.min(*x);
        x1 = x1.max(*x);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (-1.0, 1.0, -1.0, 1.0);
    }
    if x1 - x0 < 1e-12 {
        (x0, x1) = (x0 - 1.0, x1 + 1.0);
    }
    let pad = ((y1 - y0) * 0.08).max(1e-9 * y1.abs().max(1.0));
    let y = if y1 - y0 < 1e-12 {
        [y0 - 1.0, y1 + 1.0]
    } else {
        [y0 - pad, y1 + pad]
    };
    ([x0, x1], y)
}

/// The legend as one row above the chart: a sample of each line (dashed for the baseline)
/// and its name, left to right.
fn draw_legend<DB: DrawingBackend>(
    row: &DrawingArea<DB, plotters::coord::Shift>,
    entries: &[(&str, RGBColor, bool)],
) -> Result<(), PlotError> {
    let mut x = 70;
    let y = 12;
    for &(name, colour, dashed) in entries {
        let style = colour.stroke_width(2);
        if dashed {
            for start in [x, x + 10] {
                row.draw(&PathElement::new([(start, y), (start + 6, y)], style))
                    .map_err(failed)?;
            }
        } else {
            row.draw(&PathElement::new([(x, y), (x + 20, y)], style))
                .map_err(failed)?;
        }
        row.draw(&Text::new(
            name.to_owned(),
            (x + 26, y - 7),
            ("sans-serif", 13).into_font().color(&BLACK),
        ))
        .map_err(failed)?;
        // About 7 px a character at 13 px, and a gap.
        x += 26 + 7 * name.chars().count() as i32 + 18;
    }
    Ok(())
}

/// The SVG text of `plot`.
///
/// # Errors
/// What plotters reports.
pub(crate) fn line_plot_svg(plot: &LinePlot<'_>) -> Result<String, PlotError> {
    let series: Vec<Vec<Vec<(f64, f64)>>> = plot
        .curves
        .iter()
        .map(|c| finite_runs(&c.points, plot.log_x))
        .collect();
    let ([x0, x1], [y0, y1]) = ranges(series.iter().flatten().flatten());
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (600, 320)).into_drawing_area();
        root.fill(&WHITE).map_err(failed)?;
        // The title, then the legend's row, then the chart: the legend never covers the data.
        let below_title = root
            .titled(plot.title, ("sans-serif", 18))
            .map_err(failed)?;
        let (legend_row, chart_area) = below_title.split_vertically(24);
        let mut chart = ChartBuilder::on(&chart_area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(failed)?;
        let log_x = plot.log_x;
        let x_label = |v: &f64| {
            let v = if log_x { 10f64.powf(*v) } else { *v };
            let step = if log_x {
                v.abs() / 4.0
            } else {
                (x1 - x0) / 8.0
            };
            crate::units::tick_text(v, step)
        };
        let y_label = |v: &f64| crate::units::tick_text(*v, (y1 - y0) / 8.0);
        chart
            .configure_mesh()
            .x_desc(plot.x_name)
            .y_desc(plot.y_name)
            .x_label_formatter(&x_label)
            .y_label_formatter(&y_label)
            .light_line_style(RGBColor(238, 238, 238))
            .x_max_light_lines(2)
            .y_max_light_lines(2)
            .draw()
            .map_err(failed)?;
        // (name, colour, dashed) of each legend entry, in drawing order.
        let mut legend: Vec<(&str, RGBColor, bool)> = Vec::new();
        if let Some((m, name)) = plot.marker.filter(|m| m.0.is_finite()) {
            let m = if log_x { m.log10() } else { m };
            chart
                .draw_series(LineSeries::new([(m, y0), (m, y1)], MARKER))
                .map_err(failed)?;
            legend.push((name, MARKER, false));
        }
        for (k, (curve, runs)) in plot.curves.iter().zip(&series).enumerate() {
            let colour = match (curve.dashed, k) {
                (true, _) => BASELINE,
                (false, 0) => CURRENT,
                (false, _) => BLACK,
            };
            let style = colour.stroke_width(2);
            for run in runs {
                if curve.dashed {
                    chart.draw_series(DashedLineSeries::new(run.iter().copied(), 6, 4, style))
                } else {
                    chart.draw_series(LineSeries::new(run.iter().copied(), style))
                }
                .map_err(failed)?;
            }
            legend.push((curve.name, colour, curve.dashed));
        }
        draw_legend(&legend_row, &legend)?;
        root.present().map_err(failed)?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gap_breaks_the_line_and_a_log_axis_drops_what_it_cannot_draw() {
        let nan = f64::NAN;
        let points = [(1.0, 1.0), (2.0, 2.0), (3.0, nan), (4.0, 4.0), (5.0, 5.0)];
        assert_eq!(
            finite_runs(&points, false),
            vec![vec![(1.0, 1.0), (2.0, 2.0)], vec![(4.0, 4.0), (5.0, 5.0)]]
        );
        let runs = finite_runs(&[(0.0, 1.0), (10.0, 2.0), (100.0, 3.0)], true);
        assert_eq!(runs, vec![vec![(1.0, 2.0), (2.0, 3.0)]]);
    }

    #[test]
    fn a_single_value_is_widened_and_no_data_draws_a_unit_frame() {
        let (x, y) = ranges([(2.0, 3.0)].iter());
        assert_eq!((x, y), ([1.0, 3.0], [2.0, 4.0]));
        let (x, y) = ranges([].iter());
        assert_eq!(x, [-1.0, 1.0]);
        assert!(
            (y[0] + 1.16).abs() < 1e-12 && (y[1] - 1.16).abs() < 1e-12,
            "{y:?}"
        );
    }

    #[test]
    fn each_curve_is_named_once_in_the_legend_however_many_runs_it_has() {
        let curves = [Curve {
            name: "current",
            points: vec![
                (0.0, 0.0),
                (1.0, 1.0),
                (2.0, f64::NAN),
                (3.0, 1.0),
                (4.0, 0.0),
            ],
            dashed: false,
        }];
        let svg = line_plot_svg(&LinePlot {
            title: "t",
            x_name: "x",
            y_name: "y",
            curves: &curves,
            marker: None,
            log_x: false,
        })
        .expect("draws");
        let named = svg.lines().filter(|l| l.trim() == "current").count();
        assert_eq!(named, 1, "{svg}");
    }

    /// The legend is a row between the title and the chart: every name's text ends above the
    /// chart's top (it never covers a curve's end, as a legend in the plot's corner did).
    #[test]
    fn the_legend_sits_above_the_data() {
        let curves = [
            Curve {
                name: "current",
                points: vec![(0.0, 0.0), (1.0, 5.0), (2.0, 10.0)],
                dashed: false,
            },
            Curve {
                name: "baseline",
                points: vec![(0.0, 1.0), (2.0, 9.0)],
                dashed: true,
            },
        ];
        let svg = line_plot_svg(&LinePlot {
            title: "t",
            x_name: "x",
            y_name: "y",
            curves: &curves,
            marker: Some((1.0, "design")),
            log_x: false,
        })
        .expect("draws");
        let lines: Vec<&str> = svg.lines().collect();
        let attribute = |line: &str, name: &str| -> Option<f64> {
            let start = line.find(&format!(" {name}=\""))? + name.len() + 3;
            let end = start + line[start..].find('"')?;
            line[start..end].parse().ok()
        };
        // Each legend name's text element, and its y.
        let text_y = |name: &str| {
            let at = lines
                .iter()
                .position(|l| l.trim() == name)
                .unwrap_or_else(|| panic!("no legend text {name}: {svg}"));
            lines[..at]
                .iter()
                .rev()
                .find_map(|l| l.contains("<text").then(|| attribute(l, "y")).flatten())
                .expect("the text's y")
        };
        // The chart's top: where the y axis (the tall vertical line) starts.
        let chart_top = lines
            .iter()
            .filter(|l| l.contains("<polyline") && l.contains("points=\""))
            .filter_map(|l| {
                let start = l.find("points=\"")? + 8;
                let end = start + l[start..].find('"')?;
                let points: Vec<(f64, f64)> = l[start..end]
                    .split_whitespace()
                    .filter_map(|p| {
                        let (x, y) = p.split_once(',')?;
                        Some((x.parse().ok()?, y.parse().ok()?))
                    })
                    .collect();
                match points.as_slice() {
                    [(x0, y0), (x1, y1)] if x0 == x1 && (y1 - y0).abs() > 100.0 => {
                        Some(y0.min(*y1))
                    }
                    _ => None,
                }
            })
            .fold(f64::INFINITY, f64::min);
        assert!(chart_top.is_finite(), "no y axis: {svg}");
        // Each name's text (about 11 px tall from its y) ends above the chart.
        for name in ["current", "baseline", "design"] {
            let y = text_y(name);
            assert!(
                y + 11.0 < chart_top,
                "{name} at y {y}, the chart from {chart_top}: {svg}"
            );
        }
    }
}
