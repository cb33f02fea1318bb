//! The Manoeuvre window: a full-vehicle manoeuvre ([`crate::vehicle`]) chosen and set, run in
//! the background with its progress and a cancel, its figures beside the baseline's, and its
//! plots: time histories, roll and front camber against lateral acceleration, steer against
//! lateral acceleration, the path from above with the car's outline every second, the Bode
//! plots of a sweep; the baseline's run dashed. A time slider plays the run back in the 3D view.

use eframe::egui;
use egui_plot::{Line, LineStyle, Plot, PlotPoints, Polygon};

use super::plot_axes::{Stroke, auto_colour, legend_row, with_axes};
use super::state::{ManoeuvreChoice, ManoeuvreSettings};
use super::{Command, Shown, ViewState};
use crate::units::{G, rad_to_deg};
use crate::vehicle::playback::Playback;
use crate::vehicle::run::Sample;
use crate::vehicle::{SimulationFigure, SimulationReport};

/// A finished run as the window shows it.
#[derive(Clone, Debug)]
pub struct ManoeuvreResult {
    /// The settings it ran with.
    pub settings: ManoeuvreSettings,
    pub report: SimulationReport,
    /// The run's samples, every 10 ms.
    pub samples: Vec<Sample>,
    /// The car posed at instants of the run (every 50 ms), for the 3D view.
    pub playback: Playback,
    /// The car's outline from above, from its CG: the front tyres' leading edge, the rear
    /// tyres' trailing edge (m along x) and half its width at the wheels (m).
    pub outline: [f64; 3],
    /// Which tyres it ran on, in words.
    pub tyres: String,
}

/// The window's run: in progress (done share), its result or why there is none, and the
/// baseline's result (run beside it).
#[derive(Clone, Debug, Default)]
pub struct ManoeuvreStatus {
    pub progress: Option<f32>,
    pub current: Option<Result<ManoeuvreResult, String>>,
    pub baseline: Option<ManoeuvreResult>,
    /// The design changed since the result was computed.
    pub stale: bool,
}

/// The plots the window offers.
const PLOTS: [&str; 5] = [
    "time histories",
    "against lateral acceleration",
    "path from above",
    "frequency response",
    "step response",
];

/// The window, when View ▸ Manoeuvre is on.
pub(crate) fn manoeuvre_ui(
    ctx: &egui::Context,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let mut open = view.ui.manoeuvre_window;
    egui::Window::new("Manoeuvre")
        .open(&mut open)
        .default_width(760.0)
        .show(ctx, |ui| {
            settings_ui(ui, &mut view.ui.manoeuvre);
            let Some(status) = shown.manoeuvre else {
                return;
            };
            ui.horizontal(|ui| {
                match status.progress {
                    Some(done) => {
                        ui.add(
                            egui::ProgressBar::new(done)
                                .desired_width(200.0)
                                .show_percentage(),
                        );
                        if ui.button("Cancel").clicked() {
                            commands.push(Command::ManoeuvreCancel);
                        }
                    }
                    None => {
                        if ui.button("Run").clicked() {
                            commands.push(Command::ManoeuvreRun);
                        }
                    }
                }
                ui.checkbox(&mut view.ui.manoeuvre_live, "Live")
                    .on_hover_text("re-run a manoeuvre of up to 8 s as the design changes");
                if status.stale {
                    ui.label("(the design changed since this run)");
                }
            });
            let current = match &status.current {
                Some(Ok(r)) => r,
                Some(Err(message)) => {
                    ui.colored_label(egui::Color32::from_rgb(190, 30, 30), message);
                    return;
                }
                None => {
                    ui.label("Run the manoeuvre to see the car's response.");
                    return;
                }
            };
            let baseline = status.baseline.as_ref();
            ui.label(format!(
                "{} at {:.0} km/h on {}",
                current.settings.choice.label(),
                crate::units::mps_to_kph(current.settings.speed().max(0.0)),
                current.tyres
            ));
            if let Some((time, reason)) = &current.report.stopped {
                ui.colored_label(
                    egui::Color32::from_rgb(190, 30, 30),
                    format!("stopped at {time:.2} s: {reason}"),
                );
            }
            figures_ui(ui, &current.report, baseline.map(|b| &b.report));
            playback_ui(ui, view, current);
            ui.horizontal(|ui| {
                for (k, name) in PLOTS.iter().enumerate() {
                    ui.selectable_value(&mut view.ui.manoeuvre_plot, k, *name);
                }
            });
            let mut items = vec![(auto_colour(0), Stroke::Solid, "current")];
            if baseline.is_some() {
                items.push((auto_colour(1), Stroke::Dashed, "baseline"));
            }
            ui.horizontal(|ui| legend_row(ui, &items));
            let runs: Vec<(&ManoeuvreResult, bool)> = std::iter::once((current, false))
                .chain(baseline.map(|b| (b, true)))
                .collect();
            match view.ui.manoeuvre_plot {
                0 => time_plots(ui, &runs, view.playback_time),
                1 => lateral_plots(ui, &runs),
                2 => path_plot(ui, &runs),
                3 => bode_plots(ui, &runs),
                _ => step_plots(ui, &runs),
            }
        });
    view.ui.manoeuvre_window = open;
    if !open {
        view.playback_shown = false;
    }
}

fn number(ui: &mut egui::Ui, value: &mut f64, range: std::ops::RangeInclusive<f64>, suffix: &str) {
    ui.add(
        egui::DragValue::new(value)
            .range(range)
            .speed(0.1)
            .suffix(suffix),
    );
}

/// The manoeuvre and its settings.
fn settings_ui(ui: &mut egui::Ui, s: &mut ManoeuvreSettings) {
    ui.horizontal(|ui| {
        let label = ui.label("Manoeuvre");
        egui::ComboBox::from_id_salt("manoeuvre")
            .selected_text(s.choice.label())
            .show_ui(ui, |ui| {
                for c in ManoeuvreChoice::ALL {
                    ui.selectable_value(&mut s.choice, c, c.label());
                }
            })
            .response
            .labelled_by(label.id);
        ui.label("speed");
        number(ui, &mut s.speed_kph, 1.0..=300.0, " km/h");
        ui.checkbox(&mut s.linear_tyres, "linear tyres")
            .on_hover_text("the [handling] stiffnesses; off: each axle's tyre_file (PAC2002)");
    });
    ui.horizontal(|ui| {
        ui.label("steering from");
        number(ui, &mut s.start_s, 0.0..=60.0, " s");
        match s.choice {
            ManoeuvreChoice::RampSteer => {
                ui.label("at");
                number(ui, &mut s.steer_rate_deg_s, -1000.0..=1000.0, " °/s");
                ui.label("to");
                number(ui, &mut s.end_s, 0.5..=120.0, " s");
            }
            ManoeuvreChoice::StepSteer => {
                ui.label("step");
                number(ui, &mut s.steer_deg, -720.0..=720.0, "°");
                ui.label("held");
                number(ui, &mut s.hold_s, 1.0..=60.0, " s");
            }
            ManoeuvreChoice::Sine => {
                ui.label("amplitude");
                number(ui, &mut s.steer_deg, -720.0..=720.0, "°");
                number(ui, &mut s.frequency_hz, 0.05..=5.0, " Hz");
                number(ui, &mut s.cycles, 3.0..=50.0, " cycles");
            }
            ManoeuvreChoice::ConstantRadius => {
                ui.label("radius");
                number(ui, &mut s.radius_m, -1000.0..=1000.0, " m");
                ui.label("speed rising to");
                number(ui, &mut s.to_speed_kph, 1.0..=300.0, " km/h");
                ui.label("over");
                number(ui, &mut s.duration_s, 10.0..=600.0, " s");
            }
            ManoeuvreChoice::SineSweep => {
                ui.label("amplitude");
                number(ui, &mut s.steer_deg, -720.0..=720.0, "°");
                number(ui, &mut s.freq_from_hz, 0.05..=4.0, " Hz");
                ui.label("to");
                number(ui, &mut s.freq_to_hz, 0.15..=5.0, " Hz");
                ui.label("over");
                number(ui, &mut s.sweep_s, 10.0..=120.0, " s");
            }
        }
    });
}

/// The run's figures (those it has), with the change from the baseline's.
fn figures_ui(ui: &mut egui::Ui, r: &SimulationReport, baseline: Option<&SimulationReport>) {
    egui::Grid::new("manoeuvre figures")
        .striped(true)
        .num_columns(3)
        .show(ui, |ui| {
            for f in SimulationFigure::ALL {
                let Some(now) = f.value(r) else {
                    continue;
                };
                ui.label(format!("{} ({})", f.label(), f.unit().symbol()));
                ui.monospace(crate::units::shown(now, 4));
                match baseline.and_then(|b| f.value(b)) {
                    Some(then) if (now - then).abs() > 1e-9 => {
                        ui.monospace(format!("Δ {}", crate::units::shown_signed(now - then, 3)));
                    }
                    _ => {
                        ui.label("");
                    }
                }
                ui.end_row();
            }
        });
}

/// The time slider, and whether the 3D view shows the car at it.
fn playback_ui(ui: &mut egui::Ui, view: &mut ViewState, r: &ManoeuvreResult) {
    let end = r.samples.last().map_or(0.0, |s| s.time);
    ui.horizontal(|ui| {
        ui.checkbox(&mut view.playback_shown, "show in the 3D view")
            .on_hover_text("the car posed as the run moved it: body roll and pitch, each wheel's travel and steer");
        ui.add(
            egui::Slider::new(&mut view.playback_time, 0.0..=end.max(0.01))
                .suffix(" s")
                .text("time"),
        );
    });
}

type Series = fn(&Sample) -> f64;

/// One plot of `y` against `x` for each run (the baseline dashed).
fn xy_plot(
    ui: &mut egui::Ui,
    id: &str,
    runs: &[(&ManoeuvreResult, bool)],
    (x_label, x): (&str, Series),
    (y_label, y): (&str, Series),
    (width, marker): (f32, Option<f64>),
) {
    with_axes(Plot::new(("manoeuvre", id)), true)
        .width(width)
        .height(170.0)
        .x_axis_label(x_label)
        .y_axis_label(y_label)
        .allow_scroll(false)
        .show(ui, |plot| {
            for (run, dashed) in runs {
                let points: Vec<[f64; 2]> = run.samples.iter().map(|s| [x(s), y(s)]).collect();
                let mut line = Line::new(
                    if *dashed { "baseline" } else { "current" },
                    PlotPoints::from(points),
                )
                .color(auto_colour(usize::from(*dashed)))
                .width(if *dashed { 1.5 } else { 2.0 });
                if *dashed {
                    line = line.style(LineStyle::dashed_loose());
                }
                plot.line(line);
            }
            if let Some(t) = marker {
                plot.vline(egui_plot::VLine::new("now", t).color(egui::Color32::GRAY));
            }
        });
}

fn time_plots(ui: &mut egui::Ui, runs: &[(&ManoeuvreResult, bool)], now: f64) {
    let width = (ui.available_width() / 2.0 - 8.0).max(200.0);
    let time: (&str, Series) = ("Time (s)", |s| s.time);
    let plots: [(&str, Series); 6] = [
        ("Steering wheel (deg)", |s| rad_to_deg(s.steer)),
        ("Lateral acceleration (g)", |s| {
            s.reading.lateral_acceleration / G
        }),
        ("Yaw rate (deg/s)", |s| rad_to_deg(s.reading.yaw_rate)),
        ("Roll (deg)", |s| rad_to_deg(s.roll)),
        ("Sideslip (deg)", |s| rad_to_deg(s.reading.sideslip)),
        ("Speed (km/h)", |s| {
            crate::units::mps_to_kph(s.reading.speed)
        }),
    ];
    for pair in plots.chunks(2) {
        ui.horizontal(|ui| {
            for (label, y) in pair {
                xy_plot(ui, label, runs, time, (label, *y), (width, Some(now)));
            }
        });
    }
}

fn lateral_plots(ui: &mut egui::Ui, runs: &[(&ManoeuvreResult, bool)]) {
    let width = (ui.available_width() / 3.0 - 8.0).max(160.0);
    let ay: (&str, Series) = ("Lateral acceleration (g)", |s| {
        s.reading.lateral_acceleration / G
    });
    ui.horizontal(|ui| {
        xy_plot(
            ui,
            "roll-ay",
            runs,
            ay,
            ("Roll (deg)", |s| rad_to_deg(s.roll)),
            (width, None),
        );
        xy_plot(
            ui,
            "camber-ay",
            runs,
            ay,
            ("Front outer camber to road (deg)", |s| {
                // The outer front wheel: the right one in a left turn.
                let outer = if s.reading.lateral_acceleration >= 0.0 {
                    1
                } else {
                    0
                };
                rad_to_deg(s.reading.corners[outer].camber_to_road)
            }),
            (width, None),
        );
        xy_plot(
            ui,
            "steer-ay",
            runs,
            ay,
            ("Steering wheel (deg)", |s| rad_to_deg(s.steer)),
            (width, None),
        );
    });
}

/// The path from above, x forward and y left, with the car's outline every second.
fn path_plot(ui: &mut egui::Ui, runs: &[(&ManoeuvreResult, bool)]) {
    Plot::new(("manoeuvre", "path"))
        .height(320.0)
        .data_aspect(1.0)
        .x_axis_label("x (m)")
        .y_axis_label("y (m)")
        .allow_scroll(false)
        .show(ui, |plot| {
            for (run, dashed) in runs {
                let colour = auto_colour(usize::from(*dashed));
                let points: Vec<[f64; 2]> = run.samples.iter().map(|s| [s.x, s.y]).collect();
                let mut line = Line::new(
                    if *dashed { "baseline" } else { "current" },
                    PlotPoints::from(points),
                )
                .color(colour);
                if *dashed {
                    line = line.style(LineStyle::dashed_loose());
                }
                plot.line(line);
                let [front, rear, half] = run.outline;
                let mut next = 0.0;
                for s in &run.samples {
                    if s.time + 1e-9 < next {
                        continue;
                    }
                    next += 1.0;
                    let (c, sn) = (s.heading.cos(), s.heading.sin());
                    let corners: Vec<[f64; 2]> =
                        [(front, half), (rear, half), (rear, -half), (front, -half)]
                            .iter()
                            .map(|(a, b)| [s.x + a * c - b * sn, s.y + a * sn + b * c])
                            .collect();
                    plot.polygon(
                        Polygon::new("outline", PlotPoints::from(corners))
                            .stroke(egui::Stroke::new(1.0, colour))
                            .fill_color(egui::Color32::TRANSPARENT),
                    );
                }
            }
        });
}

fn bode_plots(ui: &mut egui::Ui, runs: &[(&ManoeuvreResult, bool)]) {
    if runs[0].0.report.frequency_response.is_empty() {
        ui.label("A sine sweep gives the frequency response.");
        return;
    }
    let width = (ui.available_width() / 3.0 - 8.0).max(160.0);
    type Pick = fn(&crate::handling::ResponsePoint) -> f64;
    let plots: [(&str, Pick, Pick); 3] = [
        ("Yaw rate (1/s)", |p| p.yaw_rate_gain, |p| p.yaw_rate_phase),
        (
            "Lateral acceleration (g/100°)",
            |p| crate::units::mps2_per_rad_to_g_per_100deg(p.lateral_acceleration_gain),
            |p| p.lateral_acceleration_phase,
        ),
        (
            "Roll (deg/deg)",
            |p| p.roll_angle_gain,
            |p| p.roll_angle_phase,
        ),
    ];
    for row in 0..2 {
        ui.horizontal(|ui| {
            for (name, gain, phase) in plots {
                let pick = if row == 0 { gain } else { phase };
                with_axes(Plot::new(("manoeuvre bode", name, row)), true)
                    .width(width)
                    .height(150.0)
                    .x_axis_label("Frequency (Hz)")
                    .y_axis_label(if row == 0 {
                        name.to_owned()
                    } else {
                        "Phase (deg)".to_owned()
                    })
                    .allow_scroll(false)
                    .show(ui, |plot| {
                        for (run, dashed) in runs {
                            let points: Vec<[f64; 2]> = run
                                .report
                                .frequency_response
                                .iter()
                                .map(|p| [p.frequency, pick(p)])
                                .collect();
                            let mut line = Line::new("run", PlotPoints::from(points))
                                .color(auto_colour(usize::from(*dashed)))
                                .width(2.0);
                            if *dashed {
                                line = line.style(LineStyle::dashed_loose());
                            }
                            plot.line(line);
                        }
                    });
            }
        });
    }
}

fn step_plots(ui: &mut egui::Ui, runs: &[(&ManoeuvreResult, bool)]) {
    let width = (ui.available_width() / 2.0 - 8.0).max(200.0);
    let time: (&str, Series) = ("Time (s)", |s| s.time);
    ui.horizontal(|ui| {
        xy_plot(
            ui,
            "step-yaw",
            runs,
            time,
            ("Yaw rate (deg/s)", |s| rad_to_deg(s.reading.yaw_rate)),
            (width, None),
        );
        xy_plot(
            ui,
            "step-ay",
            runs,
            time,
            ("Lateral acceleration (g)", |s| {
                s.reading.lateral_acceleration / G
            }),
            (width, None),
        );
    });
}
