//! The design report's line plots as SVG, drawn with plotters (its SVG backend): axes with
//! their names and units, the current design solid, the baseline dashed, the design position
//! marked, a legend.

use plotters::prelude::*;

/// One curve of a plot: `(x, y)` in the axes' units; undefined points are left out.
pub(crate) struct Curve<'a> {
    pub name: &'a str,
    pub points: Vec<(f64, f64)>,
    pub dashed: bool,
}

/// Colours of the current design and the baseline, as the app draws them.
const CURRENT: RGBColor = RGBColor(200, 40, 40);
const BASELINE: RGBColor = RGBColor(60, 110, 200);

/// A plot of `curves` against `x_name` (with `log_x`, x is drawn on a log10 scale and labelled
/// in its own units); `marker` draws a grey vertical line at that x, named in the legend (the
/// design position, 0.5 Hz).
///
/// # Errors
/// What plotters reports (an empty or degenerate range is widened, never an error).
pub(crate) fn line_plot_svg(
    title: &str,
    x_name: &str,
    y_name: &str,
    curves: &[Curve<'_>],
    marker: Option<(f64, &str)>,
    log_x: bool,
) -> Result<String, String> {
    let to_x = |x: f64| if log_x { x.log10() } else { x };
    let series: Vec<Vec<(f64, f64)>> = curves
        .iter()
        .map(|c| {
            c.points
                .iter()
                .filter(|(x, y)| x.is_finite() && y.is_finite() && (!log_x || *x > 0.0))
                .map(|(x, y)| (to_x(*x), *y))
                .collect()
        })
        .collect();
    let all = series.iter().flatten();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in all {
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
    let (y0, y1) = if y1 - y0 < 1e-12 {
        (y0 - 1.0, y1 + 1.0)
    } else {
        (y0 - pad, y1 + pad)
    };
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (600, 320)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 18))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        let x_label = |v: &f64| {
            let v = if log_x { 10f64.powf(*v) } else { *v };
            crate::units::tick_text(
                v,
                if log_x {
                    v.abs() / 4.0
                } else {
                    (x1 - x0) / 8.0
                },
            )
        };
        let y_label = |v: &f64| crate::units::tick_text(*v, (y1 - y0) / 8.0);
        chart
            .configure_mesh()
            .x_desc(x_name)
            .y_desc(y_name)
            .x_label_formatter(&x_label)
            .y_label_formatter(&y_label)
            .light_line_style(RGBColor(238, 238, 238))
            .x_max_light_lines(2)
            .y_max_light_lines(2)
            .draw()
            .map_err(|e| e.to_string())?;
        if let Some((m, name)) = marker.filter(|m| m.0.is_finite()) {
            let m = to_x(m);
            chart
                .draw_series(LineSeries::new([(m, y0), (m, y1)], RGBColor(150, 150, 150)))
                .map_err(|e| e.to_string())?
                .label(name)
                .legend(|(x, y)| PathElement::new([(x, y), (x + 20, y)], RGBColor(150, 150, 150)));
        }
        for (k, (curve, points)) in curves.iter().zip(&series).enumerate() {
            let colour = if curve.dashed {
                BASELINE
            } else if k == 0 {
                CURRENT
            } else {
                BLACK
            };
            let style = colour.stroke_width(2);
            let drawn = if curve.dashed {
                chart.draw_series(DashedLineSeries::new(points.iter().copied(), 6, 4, style))
            } else {
                chart.draw_series(LineSeries::new(points.iter().copied(), style))
            };
            drawn
                .map_err(|e| e.to_string())?
                .label(curve.name)
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], style));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(200, 200, 200))
            .draw()
            .map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}
