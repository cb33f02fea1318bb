//! One plot as SVG (a curve or several against the motion's input), as the app shows it: a
//! frame, 1-2-5 ticks labelled on both axes, axis names with units, the curves (dashed where
//! asked), vertical markers, and the legend outside the data, under the title. Self-contained
//! SVG 1.1 that browsers, Inkscape and office suites open.

use std::fmt::Write as _;

use crate::units::{step_125_at_least, tick_text};

/// A curve: its name in the legend, its (x, y) points (NaN breaks it), its colour and dash.
pub struct SvgSeries<'a> {
    pub name: &'a str,
    pub points: &'a [[f64; 2]],
    /// CSS colour.
    pub colour: &'a str,
    pub dashed: bool,
}

/// A plot to write.
pub struct SvgPlot<'a> {
    pub title: &'a str,
    pub x_name: &'a str,
    pub y_name: &'a str,
    pub series: &'a [SvgSeries<'a>],
    /// Vertical markers: x and colour.
    pub markers: &'a [(f64, &'a str)],
}

const WIDTH: f64 = 640.0;
const HEIGHT: f64 = 420.0;
/// The data area: left, top, right, bottom (px).
const AREA: [f64; 4] = [80.0, 60.0, 620.0, 360.0];

/// Ticks on 1-2-5 steps over `lo..=hi`, about `count` of them, and the step.
fn ticks(lo: f64, hi: f64, count: f64) -> (Vec<f64>, f64) {
    let step = step_125_at_least(((hi - lo) / count).max(1e-12));
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    ((first..=last).map(|k| k as f64 * step).collect(), step)
}

/// Escapes text for SVG.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The range of the finite values, padded 5 % (and widened where it is a single value).
fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9 + lo.abs().max(hi.abs()) * 1e-6);
    (lo - pad, hi + pad)
}

/// The SVG text of `plot`.
pub fn plot_svg(plot: &SvgPlot<'_>) -> String {
    let all = || plot.series.iter().flat_map(|s| s.points.iter());
    let (x0, x1) = range(all().map(|p| p[0]));
    let (y0, y1) = range(all().map(|p| p[1]));
    let [left, top, right, bottom] = AREA;
    let sx = |x: f64| left + (x - x0) / (x1 - x0) * (right - left);
    let sy = |y: f64| bottom - (y - y0) / (y1 - y0) * (bottom - top);
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(svg, r#"<rect width="100%" height="100%" fill="white"/>"#);
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="20" font-size="15" font-weight="bold" text-anchor="middle">{}</text>"#,
        WIDTH / 2.0,
        escape(plot.title)
    );
    // The legend, between the title and the data.
    let mut x = left;
    for s in plot.series {
        let dash = if s.dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        let _ = writeln!(
            svg,
            r#"<line x1="{x}" y1="40" x2="{}" y2="40" stroke="{}" stroke-width="2"{dash}/><text x="{}" y="44">{}</text>"#,
            x + 24.0,
            s.colour,
            x + 30.0,
            escape(s.name)
        );
        x += 40.0 + 7.0 * s.name.chars().count() as f64;
    }
    // Grid and ticks.
    let (xs, x_step) = ticks(x0, x1, 8.0);
    let (ys, y_step) = ticks(y0, y1, 6.0);
    for &t in &xs {
        let px = sx(t);
        let _ = writeln!(
            svg,
            r##"<line x1="{px:.2}" y1="{top}" x2="{px:.2}" y2="{bottom}" stroke="#ddd"/><text x="{px:.2}" y="{}" text-anchor="middle">{}</text>"##,
            bottom + 16.0,
            tick_text(t, x_step)
        );
    }
    for &t in &ys {
        let py = sy(t);
        let _ = writeln!(
            svg,
            r##"<line x1="{left}" y1="{py:.2}" x2="{right}" y2="{py:.2}" stroke="#ddd"/><text x="{}" y="{:.2}" text-anchor="end">{}</text>"##,
            left - 6.0,
            py + 4.0,
            tick_text(t, y_step)
        );
    }
    let _ = writeln!(
        svg,
        r#"<rect x="{left}" y="{top}" width="{}" height="{}" fill="none" stroke="black"/>"#,
        right - left,
        bottom - top
    );
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="{}" text-anchor="middle">{}</text>"#,
        (left + right) / 2.0,
        bottom + 36.0,
        escape(plot.x_name)
    );
    let _ = writeln!(
        svg,
        r#"<text x="20" y="{0}" text-anchor="middle" transform="rotate(-90 20 {0})">{1}</text>"#,
        (top + bottom) / 2.0,
        escape(plot.y_name)
    );
    for &(x, colour) in plot.markers {
        if x >= x0 && x <= x1 {
            let px = sx(x);
            let _ = writeln!(
                svg,
                r#"<line x1="{px:.2}" y1="{top}" x2="{px:.2}" y2="{bottom}" stroke="{colour}"/>"#
            );
        }
    }
    // The curves: one polyline per unbroken run of finite points.
    for s in plot.series {
        let dash = if s.dashed {
            r#" stroke-dasharray="6 4""#
        } else {
            ""
        };
        for run in s
            .points
            .split(|p| !(p[0].is_finite() && p[1].is_finite()))
            .filter(|run| run.len() >= 2)
        {
            let points: Vec<String> = run
                .iter()
                .map(|p| format!("{:.2},{:.2}", sx(p[0]), sy(p[1])))
                .collect();
            let _ = writeln!(
                svg,
                r#"<polyline points="{}" fill="none" stroke="{}" stroke-width="2"{dash}/>"#,
                points.join(" "),
                s.colour
            );
        }
    }
    svg.push_str("</svg>\n");
    svg
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plot_has_its_curves_ticks_names_and_legend_and_breaks_at_gaps() {
        let curve: Vec<[f64; 2]> = (-4..=4)
            .map(|k| [f64::from(k) * 10.0, f64::from(k * k) * 0.1])
            .chain([[50.0, f64::NAN], [60.0, 3.0], [70.0, 3.5]])
            .collect();
        let series = [SvgSeries {
            name: "current",
            points: &curve,
            colour: "#c33",
            dashed: false,
        }];
        let svg = plot_svg(&SvgPlot {
            title: "Camber (deg)",
            x_name: "Wheel travel (mm)",
            y_name: "deg",
            series: &series,
            markers: &[(0.0, "gray")],
        });
        assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(
            svg.matches("<polyline").count(),
            2,
            "the gap splits the curve"
        );
        let first = svg.split("<polyline points=\"").nth(1).expect("a curve");
        let points = first.split('"').next().expect("points").split(' ').count();
        assert_eq!(points, 9);
        for text in [
            "Camber (deg)",
            "Wheel travel (mm)",
            ">current<",
            ">-40<",
            ">0<",
            ">40<",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
        // Every tick label differs from its neighbours.
        let (ys, step) = ticks(-0.1, 1.7, 5.0);
        let labels: Vec<String> = ys.iter().map(|t| tick_text(*t, step)).collect();
        let mut unique = labels.clone();
        unique.dedup();
        assert_eq!(labels, unique);
        assert!(escape("a<b & c").contains("&lt;") && escape("a<b & c").contains("&amp;"));
    }
}
