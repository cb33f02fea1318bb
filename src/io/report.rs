//! The design report (`hardpoint report`, File ▸ Export report): one self-contained HTML file a
//! reviewer opens in any browser, no network: the design (name, file, hash), the 3D views
//! (PNG, embedded), the hardpoint tables, the bump, roll and steer curves (SVG through
//! plotters, the design position marked, a baseline dashed), the design-position metrics, ride
//! and roll with the Olley checks, the handling figures with Bode plots, the K&C gradients
//! where an axle has bushings; beside each, the baseline when one is given.
//!
//! Sections carry ids (`design`, `views`, `hardpoints`, `curves`, `metrics`, `ride`, `handling`,
//! `kc`) so a reader (or a test) finds them.

use std::fmt::Write as _;

use base64::Engine as _;

use super::report_plot::{Curve, LinePlot, line_plot_svg};
use crate::analysis::Analysis;
use crate::kinematics::{AxlePosition, Design, Motion, Side, Sweep};
use crate::metric::{DEFAULT_PLOTS_BUMP, DEFAULT_PLOTS_ROLL, DEFAULT_PLOTS_STEER, MetricId, Scope};
use crate::units::{Unit, axis_name, capitalised, m_to_mm, rad_to_deg};

/// A rendered view: its title and the PNG, or why there is none.
pub struct ReportView {
    pub title: String,
    pub png: Result<Vec<u8>, String>,
}

/// A design to compare with: its name, the design and its analysis.
pub struct Baseline<'a> {
    pub name: &'a str,
    pub design: &'a Design,
    pub analysis: &'a Analysis,
}

/// What the report is made of.
pub struct ReportInput<'a> {
    pub design: &'a Design,
    /// The file it was read from, as the reader should see it.
    pub file: Option<String>,
    /// The design file's text (for the hash).
    pub text: &'a str,
    pub analysis: &'a Analysis,
    pub baseline: Option<Baseline<'a>>,
    pub views: Vec<ReportView>,
}

/// FNV-1a, 64 bits (Fowler, Noll, Vo): a stable fingerprint of the design text, so two reports
/// can be told to be of the same file.
pub fn fnv1a64(text: &str) -> u64 {
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// Text for HTML: `&`, `<`, `>`, `"` escaped.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            c => out.push(c),
        }
    }
    out
}

const STYLE: &str = "body{font-family:sans-serif;margin:2em;color:#222;max-width:1300px}\
h1{margin-bottom:0}h2{border-bottom:1px solid #ccc;margin-top:2em}\
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ddd;padding:2px 8px;\
text-align:right}th{background:#f3f3f3}td:first-child,th:first-child{text-align:left}\
.pass{color:#1a7a30}.fail{color:#b02020}figure{display:inline-block;margin:0.5em}\
.plots{display:flex;flex-wrap:wrap}.note{color:#666}";

/// The whole report.
pub fn write_report(input: &ReportInput<'_>) -> String {
    let d = input.design;
    let mut h = String::new();
    let _ = write!(
        h,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{} — Hardpoint design report</title>\n<style>{STYLE}</style>\n</head>\n<body>\n",
        escape(&d.name)
    );
    section_design(&mut h, input);
    section_views(&mut h, &input.views);
    section_hardpoints(&mut h, input);
    section_curves(&mut h, input);
    section_metrics(&mut h, input);
    section_ride(&mut h, input);
    section_handling(&mut h, input);
    section_kc(&mut h, input);
    h.push_str("</body>\n</html>\n");
    h
}

fn section_design(h: &mut String, input: &ReportInput<'_>) {
    let d = input.design;
    let _ = write!(
        h,
        "<section id=\"design\">\n<h1>{}</h1>\n<table>\n<tr><th>file</th><td>{}</td></tr>\n<tr><th>FNV-1a 64 of its text</th><td><code>{:016x}</code></td></tr>\n<tr><th>wheelbase</th><td>{:.1} mm</td></tr>\n<tr><th>CG height</th><td>{:.1} mm</td></tr>\n",
        escape(&d.name),
        escape(input.file.as_deref().unwrap_or("(not saved)")),
        fnv1a64(input.text),
        m_to_mm(d.vehicle.wheelbase),
        m_to_mm(d.vehicle.cg_height),
    );
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        if let Some(axle) = d.axle(position) {
            let _ = writeln!(
                h,
                "<tr><th>{} axle</th><td>{}</td></tr>",
                position.name(),
                axle.topology.file_name()
            );
        }
    }
    if let Some(b) = &input.baseline {
        let _ = writeln!(
            h,
            "<tr><th>baseline</th><td>{} ({}): dashed in the plots, Δ in the tables</td></tr>",
            escape(b.name),
            escape(&b.design.name)
        );
    }
    h.push_str("</table>\n<p class=\"note\">Vehicle frame ISO 8855 (X forward, Y left, Z up), mm and degrees, left wheel unless named; definitions in docs/definitions.md.</p>\n</section>\n");
}

fn section_views(h: &mut String, views: &[ReportView]) {
    h.push_str("<section id=\"views\">\n<h2>Views</h2>\n<div class=\"plots\">\n");
    for view in views {
        match &view.png {
            Ok(png) => {
                let data = base64::engine::general_purpose::STANDARD.encode(png);
                let _ = writeln!(
                    h,
                    "<figure><img alt=\"{0}\" width=\"640\" src=\"data:image/png;base64,{data}\"><figcaption>{0}</figcaption></figure>",
                    escape(&view.title)
                );
            }
            Err(why) => {
                let _ = writeln!(
                    h,
                    "<p class=\"note\">{}: not rendered ({})</p>",
                    escape(&view.title),
                    escape(why)
                );
            }
        }
    }
    h.push_str("</div>\n</section>\n");
}

fn section_hardpoints(h: &mut String, input: &ReportInput<'_>) {
    h.push_str("<section id=\"hardpoints\">\n<h2>Hardpoints</h2>\n");
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = input.design.axle(position) else {
            continue;
        };
        let base = input
            .baseline
            .as_ref()
            .and_then(|b| b.design.axle(position));
        let _ = write!(
            h,
            "<h3>{} axle ({}), left corner</h3>\n<table>\n<tr><th>point</th><th>moves with</th><th>x (mm)</th><th>y (mm)</th><th>z (mm)</th>{}</tr>\n",
            capitalised(position.name()),
            axle.topology.file_name(),
            if base.is_some() {
                "<th>Δx</th><th>Δy</th><th>Δz</th>"
            } else {
                ""
            }
        );
        let mut ids: Vec<_> = axle.hardpoints.iter().collect();
        ids.sort_by_key(|(id, _)| id.part().table_order());
        for (id, p) in ids {
            let _ = write!(
                h,
                "<tr><td>{id}</td><td>{}</td><td>{:.3}</td><td>{:.3}</td><td>{:.3}</td>",
                axle.moves_with(id),
                m_to_mm(p.x),
                m_to_mm(p.y),
                m_to_mm(p.z)
            );
            if let Some(base) = base {
                match base.hardpoints.get(id) {
                    Some(b) => {
                        let d = p - b;
                        let _ = write!(
                            h,
                            "<td>{:+.3}</td><td>{:+.3}</td><td>{:+.3}</td>",
                            m_to_mm(d.x),
                            m_to_mm(d.y),
                            m_to_mm(d.z)
                        );
                    }
                    None => h.push_str("<td colspan=\"3\">not in the baseline</td>"),
                }
            }
            h.push_str("</tr>\n");
        }
        h.push_str("</table>\n");
    }
    h.push_str("</section>\n");
}

/// A metric's curve over a sweep (x in the motion's unit, y in the metric's), left wheel.
/// A metric's curve over a sweep (left wheel, edge units), a metric that runs to infinity
/// clamped to its plot window as the app draws it ([`MetricId::plot_window_mm`]).
fn curve(sweep: &Sweep, metric: MetricId, track: f64) -> Vec<(f64, f64)> {
    sweep
        .steps
        .iter()
        .filter_map(|s| {
            let y = metric.value(s, Side::Left, track).ok()?;
            Some((
                sweep.motion.input_unit().from_si(s.input),
                metric.drawn_value(y),
            ))
        })
        .collect()
}

fn section_curves(h: &mut String, input: &ReportInput<'_>) {
    h.push_str("<section id=\"curves\">\n<h2>Curves</h2>\n");
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(solved) = input.analysis.axle(position) else {
            continue;
        };
        let track = solved.model.static_track();
        let base = input
            .baseline
            .as_ref()
            .and_then(|b| b.analysis.axle(position));
        for (motion, metrics) in [
            (Motion::Bump, DEFAULT_PLOTS_BUMP),
            (Motion::Roll, DEFAULT_PLOTS_ROLL),
            (Motion::Steer, DEFAULT_PLOTS_STEER),
        ] {
            let Some(sweep) = solved.sweep(motion) else {
                continue;
            };
            let _ = writeln!(
                h,
                "<h3>{} axle, {}</h3>\n<div class=\"plots\">",
                capitalised(position.name()),
                motion.input_label()
            );
            for &metric in metrics {
                let points = curve(sweep, metric, track);
                if points.is_empty() {
                    continue;
                }
                let mut curves = vec![Curve {
                    name: "current",
                    points,
                    dashed: false,
                }];
                if let Some(b) = base.and_then(|b| Some((b.sweep(motion)?, b.model.static_track())))
                {
                    curves.push(Curve {
                        name: "baseline",
                        points: curve(b.0, metric, b.1),
                        dashed: true,
                    });
                }
                let title = axis_name(metric.label(), metric.unit());
                let x = axis_name(motion.input_label(), motion.input_unit());
                let y = metric.unit().symbol();
                embed_plot(
                    h,
                    &LinePlot {
                        title: &title,
                        x_name: &x,
                        y_name: y,
                        curves: &curves,
                        marker: Some((0.0, "design position")),
                        log_x: false,
                    },
                );
            }
            h.push_str("</div>\n");
        }
    }
    h.push_str("</section>\n");
}

/// An SVG document as an element to inline in HTML (without an XML declaration).
fn strip_xml_prolog(svg: &str) -> &str {
    match svg.find("<svg") {
        Some(i) => &svg[i..],
        None => svg,
    }
}

/// A number in a metric's unit with the decimals the readout uses.
fn shown(v: f64, unit: Unit) -> String {
    let decimals = match unit.symbol() {
        "deg/mm" => 5,
        "deg" | "deg/deg" | "" => 3,
        _ => 1,
    };
    format!("{v:.decimals$}")
}

fn section_metrics(h: &mut String, input: &ReportInput<'_>) {
    h.push_str("<section id=\"metrics\">\n<h2>Metrics at the design position</h2>\n<table>\n<tr><th>metric</th><th>unit</th>");
    let axles: Vec<AxlePosition> = [AxlePosition::Front, AxlePosition::Rear]
        .into_iter()
        .filter(|p| input.analysis.axle(*p).is_some())
        .collect();
    for p in &axles {
        let _ = write!(h, "<th>{}</th>", p.name());
        if input.baseline.is_some() {
            let _ = write!(h, "<th>Δ {}</th>", p.name());
        }
    }
    h.push_str("</tr>\n");
    // Roll rates (roll camber to the road, roll steer) from the roll sweep's design step.
    let value = |analysis: &Analysis, p: AxlePosition, m: MetricId| {
        let a = analysis.axle(p)?;
        let step = if m.scope() == Scope::Roll {
            a.roll.design_step()?
        } else {
            a.bump.design_step()?
        };
        Some(m.value(step, Side::Left, a.model.static_track()))
    };
    let lacking = |p: &AxlePosition, m: MetricId| {
        let step = input.analysis.axle(*p).and_then(|a| a.bump.design_step());
        step.is_some_and(|s| m.lacks_mechanism(s))
    };
    for metric in MetricId::ALL.iter().copied().filter(|m| {
        matches!(m.scope(), Scope::Wheel | Scope::Axle)
            || matches!(m, MetricId::RollCamber | MetricId::RollSteer)
    }) {
        let values: Vec<_> = axles
            .iter()
            .map(|p| value(input.analysis, *p, metric))
            .collect();
        if axles.iter().all(|p| lacking(p, metric)) {
            continue;
        }
        let _ = write!(
            h,
            "<tr><td>{}</td><td>{}</td>",
            escape(metric.label()),
            metric.unit().symbol()
        );
        for (p, v) in axles.iter().zip(&values) {
            match v {
                Some(Ok(v)) => {
                    let _ = write!(h, "<td>{}</td>", shown(*v, metric.unit()));
                }
                Some(Err(u)) => {
                    let symbol = if u.at_infinity() { "∞" } else { "—" };
                    let _ = write!(h, "<td title=\"{}\">{symbol}</td>", escape(u.reason()));
                }
                None => h.push_str("<td></td>"),
            }
            if let Some(b) = &input.baseline {
                match (v, value(b.analysis, *p, metric)) {
                    (Some(Ok(c)), Some(Ok(b))) => {
                        let _ = write!(h, "<td>{:+}</td>", shown(c - b, metric.unit()));
                    }
                    _ => h.push_str("<td></td>"),
                }
            }
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n</section>\n");
}

fn section_ride(h: &mut String, input: &ReportInput<'_>) {
    h.push_str("<section id=\"ride\">\n<h2>Ride and roll</h2>\n");
    let report = super::report_values::ride_report(input.design, input.analysis);
    let base = input
        .baseline
        .as_ref()
        .and_then(|b| super::report_values::ride_report(b.design, b.analysis).ok());
    match report {
        Err(why) => {
            let _ = writeln!(
                h,
                "<p class=\"note\">Not computed: {}</p>",
                escape(&why.to_string())
            );
        }
        Ok((report, checks, preset)) => {
            let _ = writeln!(
                h,
                "<p>Bounce {:.2} Hz, pitch {:.2} Hz; roll gradient {:.2} deg/g; front share of lateral load transfer {:.3}.</p>",
                report.bounce.frequency,
                report.pitch.frequency,
                rad_to_deg(report.roll_gradient),
                report.front_load_transfer_share
            );
            h.push_str("<table>\n<tr><th></th><th>front</th><th>rear</th>");
            if base.is_some() {
                h.push_str("<th>baseline front</th><th>baseline rear</th>");
            }
            h.push_str("</tr>\n");
            for (label, figure) in crate::ride::axle_figures(&report) {
                let cell = |v: Option<f64>| v.map_or("—".to_owned(), |v| format!("{v:.3}"));
                let _ = write!(
                    h,
                    "<tr><td>{}</td><td>{}</td><td>{}</td>",
                    escape(&label),
                    cell(figure.value(&report.front)),
                    cell(figure.value(&report.rear))
                );
                if let Some((b, _, _)) = &base {
                    let _ = write!(
                        h,
                        "<td>{}</td><td>{}</td>",
                        cell(figure.value(&b.front)),
                        cell(figure.value(&b.rear))
                    );
                }
                h.push_str("</tr>\n");
            }
            let _ = writeln!(
                h,
                "</table>\n<h3>Checks against {}</h3>\n<table>\n<tr><th>check</th><th>value</th><th>bound</th><th></th></tr>",
                escape(&preset)
            );
            for c in &checks {
                let (class, word) = if c.pass {
                    ("pass", "pass")
                } else {
                    ("fail", "FAIL")
                };
                let _ = writeln!(
                    h,
                    "<tr><td>{}</td><td>{:.3}</td><td>{}</td><td class=\"{class}\">{word}</td></tr>",
                    escape(&c.name),
                    c.value,
                    escape(&c.bound_text())
                );
            }
            h.push_str("</table>\n");
        }
    }
    h.push_str("</section>\n");
}

fn section_handling(h: &mut String, input: &ReportInput<'_>) {
    h.push_str("<section id=\"handling\">\n<h2>Handling</h2>\n");
    let base = input
        .baseline
        .as_ref()
        .and_then(|b| crate::analysis::handling_report(b.design, b.analysis).ok());
    match crate::analysis::handling_report(input.design, input.analysis) {
        Err(why) => {
            let _ = writeln!(
                h,
                "<p class=\"note\">Not computed: {}</p>",
                escape(&why.to_string())
            );
        }
        Ok(report) => {
            handling_table(h, input, &report, base.as_ref());
            h.push_str("<div class=\"plots\">\n");
            response_plots(h, &report, base.as_ref());
            h.push_str("</div>\n<p class=\"note\">The grey line marks 0.5 Hz.</p>\n");
        }
    }
    h.push_str("</section>\n");
}

/// The handling figures the table lists, each with its label and unit.
fn handling_figures(r: &crate::handling::HandlingReport) -> [(&'static str, Option<f64>); 7] {
    [
        ("speed (km/h)", Some(crate::units::mps_to_kph(r.speed))),
        (
            "understeer gradient (deg/g)",
            Some(rad_to_deg(r.understeer_gradient) * crate::ride::G),
        ),
        ("yaw-rate gain, steady (1/s)", Some(r.yaw_rate_gain)),
        ("yaw-rate resonance (Hz)", r.yaw_rate_resonance),
        (
            "yaw-rate gain at 0.5 Hz (1/s)",
            Some(r.at_half_hz.yaw_rate_gain),
        ),
        (
            "roll-angle gain at 0.5 Hz (deg/g)",
            Some(crate::handling::roll_per_g(&r.at_half_hz)),
        ),
        (
            "lateral-acceleration delay at 0.5 Hz (s)",
            Some(crate::handling::ResponsePoint::delay(
                r.at_half_hz.lateral_acceleration_phase,
                r.at_half_hz.frequency,
            )),
        ),
    ]
}

/// The handling figures' table: the design's, beside it the same car's with its flexible
/// subframe rigid, and the baseline's.
fn handling_table(
    h: &mut String,
    input: &ReportInput<'_>,
    report: &crate::handling::HandlingReport,
    base: Option<&crate::handling::HandlingReport>,
) {
    let figures = handling_figures;
    // A flexible subframe's figures beside the same car's with the subframe rigid.
    let rigid_subframe = input
        .design
        .has_flexible_subframe()
        .then(|| {
            crate::analysis::handling_report(&input.design.with_rigid_subframes(), input.analysis)
                .ok()
        })
        .flatten();
    h.push_str("<table>\n<tr><th>figure</th><th>value</th>");
    if rigid_subframe.is_some() {
        h.push_str("<th>rigid subframe</th>");
    }
    if base.is_some() {
        h.push_str("<th>baseline</th>");
    }
    h.push_str("</tr>\n");
    let base_figures = base.map(figures);
    let rigid_figures = rigid_subframe.as_ref().map(figures);
    for (k, (label, v)) in figures(report).into_iter().enumerate() {
        let cell = |v: Option<f64>| v.map_or("—".to_owned(), |v| format!("{v:.4}"));
        let _ = write!(h, "<tr><td>{label}</td><td>{}</td>", cell(v));
        if let Some(r) = &rigid_figures {
            let _ = write!(h, "<td>{}</td>", cell(r[k].1));
        }
        if let Some(b) = &base_figures {
            let _ = write!(h, "<td>{}</td>", cell(b[k].1));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</table>\n");
}

/// The yaw-rate, lateral-acceleration and roll gains against frequency (log), the baseline
/// dashed.
fn response_plots(
    h: &mut String,
    report: &crate::handling::HandlingReport,
    base: Option<&crate::handling::HandlingReport>,
) {
    type Gain = fn(&crate::handling::ResponsePoint) -> f64;
    let gains: [(&str, &str, Gain); 3] = [
        ("Yaw-rate gain", "1/s", |p| p.yaw_rate_gain),
        ("Lateral acceleration gain", "(m/s²)/rad", |p| {
            p.lateral_acceleration_gain
        }),
        ("Roll angle gain", "deg/deg", |p| p.roll_angle_gain),
    ];
    for (title, unit, gain) in gains {
        let points = |r: &crate::handling::HandlingReport| {
            r.response
                .iter()
                .map(|p| (p.frequency, gain(p)))
                .collect::<Vec<_>>()
        };
        let mut curves = vec![Curve {
            name: "current",
            points: points(report),
            dashed: false,
        }];
        if let Some(b) = base {
            curves.push(Curve {
                name: "baseline",
                points: points(b),
                dashed: true,
            });
        }
        let name = format!("{title} ({unit})");
        embed_plot(
            h,
            &LinePlot {
                title: &name,
                x_name: "Frequency (Hz)",
                y_name: unit,
                curves: &curves,
                marker: Some((0.5, "0.5 Hz")),
                log_x: true,
            },
        );
    }
}

/// `plot` as an inline SVG figure, or a note naming it and why it could not be drawn.
fn embed_plot(h: &mut String, plot: &LinePlot<'_>) {
    match line_plot_svg(plot) {
        Ok(svg) => {
            let _ = writeln!(h, "<figure>{}</figure>", strip_xml_prolog(&svg));
        }
        Err(e) => {
            let _ = writeln!(
                h,
                "<p class=\"note\">{}: {}</p>",
                escape(plot.title),
                escape(&e.to_string())
            );
        }
    }
}

fn section_kc(h: &mut String, input: &ReportInput<'_>) {
    h.push_str("<section id=\"kc\">\n<h2>Compliance (K&amp;C)</h2>\n");
    let mut any = false;
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let Some(axle) = input.design.axle(position) else {
            continue;
        };
        if axle.compliance.is_rigid() {
            continue;
        }
        any = true;
        let _ = writeln!(h, "<h3>{} axle</h3>", capitalised(position.name()));
        let flexible = axle.has_flexible_subframe();
        let rigid_subframe = flexible
            .then(|| {
                crate::compliance::gradients(&input.design.with_rigid_subframes(), position).ok()
            })
            .flatten();
        match crate::compliance::gradients(input.design, position) {
            Ok(table) => {
                let middle = if rigid_subframe.is_some() {
                    "<th>flexible subframe</th><th>rigid subframe</th>"
                } else {
                    "<th>with bushings</th>"
                };
                let _ = writeln!(
                    h,
                    "<table>\n<tr><th>gradient</th>{middle}<th>all-rigid</th></tr>"
                );
                for (i, g) in table.iter().enumerate() {
                    let cell = |v: Option<f64>| v.map_or("∞".to_owned(), |v| format!("{v:.4}"));
                    let rigid = rigid_subframe
                        .as_ref()
                        .and_then(|r| r.get(i))
                        .map_or(String::new(), |r| format!("<td>{}</td>", cell(r.compliant)));
                    let _ = writeln!(
                        h,
                        "<tr><td>{}</td><td>{}</td>{rigid}<td>{}</td></tr>",
                        g.name(),
                        cell(g.compliant),
                        cell(g.kinematic)
                    );
                }
                h.push_str("</table>\n");
            }
            Err(e) => {
                let _ = writeln!(h, "<p class=\"note\">{}</p>", escape(&e.to_string()));
            }
        }
    }
    if !any {
        h.push_str(
            "<p class=\"note\">Every joint is ideal: no bushings, no K&amp;C gradients.</p>\n",
        );
    }
    h.push_str("</section>\n");
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fnv1a_matches_its_published_test_vectors() {
        assert_eq!(fnv1a64(""), 0xcbf29ce484222325);
        assert_eq!(fnv1a64("a"), 0xaf63dc4c8601ec8c);
        assert_eq!(fnv1a64("foobar"), 0x85944171f73967e8);
    }

    #[test]
    fn html_text_is_escaped() {
        assert_eq!(escape("a<b>&\"c\""), "a&lt;b&gt;&amp;&quot;c&quot;");
    }
}
