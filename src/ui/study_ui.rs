//! The Study window: the variables (a coordinate of the selected point, or any number of the
//! design from the list), objectives and constraints (from the metric list), a design of
//! experiments or NSGA-II run in the background (progress, cancel), the tornado chart of the
//! main effects, and the scatter of any two objectives, filling in as generations arrive.
//! Hovering a point overlays its curves on the plots (baseline style); Apply replaces the design
//! (one undo step). Studies save and open as TOML (README "Studies").

use eframe::egui;
use egui_plot::{Bar, BarChart, MarkerShape, Plot, PlotPoint, Points};

use super::{Command, MotionChoice, Shown, ViewState};
use crate::design_path::DesignPath;
use crate::kinematics::Motion;
use crate::metric::MetricId;
use crate::study::{Goal, Sensitivity};

/// How a curve is reduced, as the window offers it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReduceChoice {
    ValueAt,
    Rms,
    MaxAbs,
    Slope,
    Span,
}

impl ReduceChoice {
    pub const ALL: [ReduceChoice; 5] = [
        ReduceChoice::ValueAt,
        ReduceChoice::Rms,
        ReduceChoice::MaxAbs,
        ReduceChoice::Slope,
        ReduceChoice::Span,
    ];

    /// Its name in study files.
    pub fn name(self) -> &'static str {
        match self {
            ReduceChoice::ValueAt => "value_at",
            ReduceChoice::Rms => "rms",
            ReduceChoice::MaxAbs => "max_abs",
            ReduceChoice::Slope => "slope",
            ReduceChoice::Span => "span",
        }
    }
}

/// Which way an objective is better, as the window offers it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GoalChoice {
    Minimise,
    Maximise,
    Target,
}

/// What is measured: a metric name (`front.bump_steer_deg_per_mm`, `handling.…`), and for a
/// sweep column its motion, range (edge units) and reduction.
#[derive(Clone, Debug, PartialEq)]
pub struct QuantityDraft {
    pub metric: String,
    pub motion: MotionChoice,
    pub from: f64,
    pub to: f64,
    pub reduce: ReduceChoice,
    /// The input of `value_at`.
    pub at: f64,
}

impl QuantityDraft {
    /// Whether the metric is a sweep column (and so has a motion and range).
    pub fn is_sweep(&self) -> bool {
        self.metric.starts_with("front.") || self.metric.starts_with("rear.")
    }
}

/// An objective being edited.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectiveDraft {
    pub quantity: QuantityDraft,
    pub goal: GoalChoice,
    pub target: f64,
}

/// A constraint being edited (`None`: that side open).
#[derive(Clone, Debug, PartialEq)]
pub struct ConstraintDraft {
    pub quantity: QuantityDraft,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// A variable being edited: a design path, its bounds and, for a case study, the values it
/// takes one by one (path units; as typed, comma-separated; empty: none).
#[derive(Clone, Debug, PartialEq)]
pub struct VariableDraft {
    pub path: String,
    pub min: f64,
    pub max: f64,
    pub values: String,
}

/// A DOE plan as the window offers it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DoeChoice {
    LatinHypercube,
    FullFactorial,
    OneAtATime,
    CentralComposite,
    /// One run per listed value of each variable, the others as designed.
    Cases,
}

impl DoeChoice {
    pub const ALL: [DoeChoice; 5] = [
        DoeChoice::LatinHypercube,
        DoeChoice::FullFactorial,
        DoeChoice::OneAtATime,
        DoeChoice::CentralComposite,
        DoeChoice::Cases,
    ];

    pub fn method(self) -> crate::study::doe::Method {
        use crate::study::doe::Method;
        match self {
            DoeChoice::LatinHypercube => Method::LatinHypercube,
            DoeChoice::FullFactorial => Method::FullFactorial,
            DoeChoice::OneAtATime => Method::OneAtATime,
            DoeChoice::CentralComposite => Method::CentralComposite,
            DoeChoice::Cases => Method::Cases,
        }
    }
}

/// The study the window edits, and how it is run.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyDraft {
    pub variables: Vec<VariableDraft>,
    pub objectives: Vec<ObjectiveDraft>,
    pub constraints: Vec<ConstraintDraft>,
    pub doe: DoeChoice,
    pub samples: u32,
    pub population: u32,
    pub generations: u32,
    pub seed: u64,
    /// The axis (0 x, 1 y, 2 z) "Add the selected point" varies.
    pub axis: usize,
    /// The path the "Add a number" list has chosen.
    pub number: String,
    /// The objectives on the scatter's axes, and the objective of the tornado chart.
    pub scatter: (usize, usize),
    pub tornado: usize,
}

impl Default for StudyDraft {
    fn default() -> Self {
        StudyDraft {
            variables: Vec::new(),
            objectives: Vec::new(),
            constraints: Vec::new(),
            doe: DoeChoice::LatinHypercube,
            samples: 50,
            population: 40,
            generations: 40,
            seed: 1,
            axis: 2,
            number: String::new(),
            scatter: (0, 1),
            tornado: 0,
        }
    }
}

/// What a run asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StudyRun {
    Doe,
    Optimise,
}

/// One point of the results: its variables, its objectives (measured values; for a target
/// goal, the distance from the target) and whether it meets the constraints.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyPoint {
    pub x: Vec<f64>,
    pub objectives: Vec<f64>,
    pub feasible: bool,
}

/// What the app reports of the study run: progress, and the results so far.
#[derive(Clone, Debug, Default)]
pub struct StudyStatus {
    pub running: bool,
    /// 0 to 1, and what it counts ("generation 12 of 40").
    pub progress: f32,
    pub progress_text: String,
    /// Why the study could not start, or how the last run ended.
    pub message: String,
    /// The run's variable and objective columns.
    pub variables: Vec<String>,
    pub objectives: Vec<String>,
    /// Every DOE sample, or the current first front of NSGA-II.
    pub points: Vec<StudyPoint>,
    /// A DOE's sensitivity per objective and constraint.
    pub sensitivity: Vec<Sensitivity>,
    /// The point whose curves the plots overlay, and the one Apply would use.
    pub preview: Option<usize>,
    /// A case study's runs of its `[simulation]`, overlaid (empty otherwise).
    pub case_curves: Option<CaseCurves>,
}

/// A case study's runs as one plot: each case's curve named by its variable's value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CaseCurves {
    pub x_label: String,
    pub y_label: String,
    /// Each case's name (`front.arb.diameter_mm = 18`) and curve, or why it has none.
    pub cases: Vec<(String, CaseCurve)>,
}

/// One case's curve (x, y), or why its run failed.
pub type CaseCurve = Result<Vec<[f64; 2]>, String>;

/// The metric names the list offers: each axle's sweep columns, then the report figures.
fn metric_names(shown: &Shown<'_>) -> Vec<String> {
    let mut out = Vec::new();
    for position in [
        crate::kinematics::AxlePosition::Front,
        crate::kinematics::AxlePosition::Rear,
    ] {
        if shown.design.axle(position).is_none() {
            continue;
        }
        for m in MetricId::ALL {
            out.push(format!("{}.{}", position.name(), m.column()));
        }
    }
    out.extend(REPORT_METRICS.iter().map(|s| (*s).to_owned()));
    out
}

/// The report figures the list offers (any other key of those reports may be typed).
const REPORT_METRICS: [&str; 12] = [
    "handling.at_0_5_hz.yaw_rate_gain_per_s",
    "handling.at_0_5_hz.roll_angle_gain_deg_per_g",
    "handling.at_0_5_hz.yaw_rate_delay_s",
    "handling.at_0_5_hz.lateral_acceleration_delay_s",
    "handling.yaw_rate_resonance_hz",
    "handling.understeer_gradient_deg_per_g",
    "ride.bounce_frequency_hz",
    "ride.pitch_frequency_hz",
    "ride.roll_gradient_deg_per_g",
    "ride.front.ride_frequency_hz",
    "kc.front.compliance_steer_deg_per_kn",
    "kc.front.roll_stiffness_nm_per_deg",
];

/// The window, when View ▸ Study is on.
pub fn study_ui(
    ctx: &egui::Context,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let mut open = view.ui.study_window;
    egui::Window::new("Study")
        .open(&mut open)
        .default_pos(egui::pos2(660.0, 40.0))
        .default_width(760.0)
        .default_height(640.0)
        .show(ctx, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                file_row_ui(ui, commands);
                ui.separator();
                variables_ui(ui, view, shown);
                ui.separator();
                objectives_ui(ui, view, shown);
                ui.separator();
                constraints_ui(ui, view, shown);
                ui.separator();
                run_ui(ui, view, shown, commands);
                if let Some(status) = shown.study {
                    results_ui(ui, view, status, commands);
                }
            });
        });
    view.ui.study_window = open;
}

fn file_row_ui(ui: &mut egui::Ui, commands: &mut Vec<Command>) {
    ui.horizontal(|ui| {
        if ui.button("Open study…").clicked() {
            commands.push(Command::StudyOpenDialog);
        }
        if ui.button("Save study…").clicked() {
            commands.push(Command::StudySaveDialog);
        }
    });
}

fn variables_ui(ui: &mut egui::Ui, view: &mut ViewState, shown: &Shown<'_>) {
    ui.strong("Variables");
    let draft = &mut view.study;
    let cases = draft.doe == DoeChoice::Cases;
    let mut remove = None;
    egui::Grid::new("study variables")
        .striped(true)
        .show(ui, |ui| {
            for (i, v) in draft.variables.iter_mut().enumerate() {
                ui.monospace(&v.path);
                let unit = DesignPath::resolve(&v.path, shown.design)
                    .map(|p| p.unit().symbol())
                    .unwrap_or("");
                ui.add(egui::DragValue::new(&mut v.min).speed(0.1).prefix("min "));
                ui.add(egui::DragValue::new(&mut v.max).speed(0.1).prefix("max "));
                ui.label(unit);
                if cases {
                    ui.add_sized(
                        [170.0, 20.0],
                        egui::TextEdit::singleline(&mut v.values)
                            .hint_text("values, e.g. 18, 24, 30"),
                    );
                }
                if ui.small_button("remove").clicked() {
                    remove = Some(i);
                }
                ui.end_row();
            }
        });
    if let Some(i) = remove {
        draft.variables.remove(i);
    }
    ui.horizontal(|ui| {
        egui::ComboBox::new("study axis", "axis")
            .selected_text(["x", "y", "z"][draft.axis.min(2)])
            .show_ui(ui, |ui| {
                for (i, a) in ["x", "y", "z"].iter().enumerate() {
                    ui.selectable_value(&mut draft.axis, i, *a);
                }
            });
        let selected = view.selected;
        let add = ui.add_enabled(
            selected.is_some(),
            egui::Button::new("Add the selected point"),
        );
        if add.clicked()
            && let Some(point) = selected
        {
            let path = format!(
                "{}.hardpoints.{}.{}",
                point.axle.name(),
                point.point.name(),
                ["x", "y", "z"][draft.axis.min(2)]
            );
            add_variable(draft, shown, path, 10.0);
        }
    });
    ui.horizontal(|ui| {
        let numbers: Vec<String> = DesignPath::all(shown.design)
            .into_iter()
            .filter(|p| !p.contains("hardpoints."))
            .collect();
        egui::ComboBox::new("study number", "number")
            .width(360.0)
            .selected_text(if draft.number.is_empty() {
                "a number of the design…"
            } else {
                &draft.number
            })
            .show_ui(ui, |ui| {
                for n in numbers {
                    let label = n.clone();
                    ui.selectable_value(&mut draft.number, n, label);
                }
            });
        if ui
            .add_enabled(!draft.number.is_empty(), egui::Button::new("Add ±20 %"))
            .clicked()
        {
            let path = draft.number.clone();
            add_variable(draft, shown, path, 0.0);
        }
    });
}

/// Adds a variable around the design's value: ± `half_range` (path units), or ±20 % where
/// that is 0.
fn add_variable(draft: &mut StudyDraft, shown: &Shown<'_>, path: String, half_range: f64) {
    let Ok(resolved) = DesignPath::resolve(&path, shown.design) else {
        return;
    };
    let value = resolved.get(shown.design).unwrap_or(0.0);
    let half = if half_range > 0.0 {
        half_range
    } else {
        (0.2 * value).abs().max(1e-6)
    };
    if !draft.variables.iter().any(|v| v.path == path) {
        draft.variables.push(VariableDraft {
            path,
            min: value - half,
            max: value + half,
            values: String::new(),
        });
    }
}

/// The metric, motion, range and reduction of a quantity.
fn quantity_ui(
    ui: &mut egui::Ui,
    id: impl std::hash::Hash + std::fmt::Debug + Copy,
    q: &mut QuantityDraft,
    names: &[String],
) {
    egui::ComboBox::new(("metric", id), "metric")
        .width(300.0)
        .selected_text(q.metric.clone())
        .show_ui(ui, |ui| {
            for n in names {
                ui.selectable_value(&mut q.metric, n.clone(), n);
            }
        });
    if q.is_sweep() {
        egui::ComboBox::new(("motion", id), "motion")
            .selected_text(q.motion.motion().name())
            .show_ui(ui, |ui| {
                for m in [MotionChoice::Bump, MotionChoice::Roll, MotionChoice::Steer] {
                    ui.selectable_value(&mut q.motion, m, m.motion().name());
                }
            });
        let unit = q.motion.motion().input_unit().symbol();
        ui.add(egui::DragValue::new(&mut q.from).speed(0.5).prefix("from "));
        ui.add(
            egui::DragValue::new(&mut q.to)
                .speed(0.5)
                .prefix("to ")
                .suffix(format!(" {unit}")),
        );
        egui::ComboBox::new(("reduce", id), "reduce")
            .selected_text(q.reduce.name())
            .show_ui(ui, |ui| {
                for r in ReduceChoice::ALL {
                    ui.selectable_value(&mut q.reduce, r, r.name());
                }
            });
        if q.reduce == ReduceChoice::ValueAt {
            ui.add(egui::DragValue::new(&mut q.at).speed(0.5).prefix("at "));
        }
    }
}

/// A new quantity: the first plotted metric of the table's axle over the current sweep.
fn new_quantity(view: &ViewState) -> QuantityDraft {
    let metric = view
        .ui
        .plots
        .first()
        .copied()
        .unwrap_or(MetricId::BumpSteer);
    let (from, to) = match view.ui.motion.motion() {
        Motion::Bump => (-view.ui.bump_range_mm, view.ui.bump_range_mm),
        Motion::Roll => (-view.ui.roll_range_deg, view.ui.roll_range_deg),
        Motion::Steer => (-view.ui.rack_range_mm, view.ui.rack_range_mm),
    };
    QuantityDraft {
        metric: format!(
            "{}.{}",
            view.ui.table_axle.position().name(),
            metric.column()
        ),
        motion: view.ui.motion,
        from,
        to,
        reduce: ReduceChoice::Rms,
        at: 0.0,
    }
}

fn objectives_ui(ui: &mut egui::Ui, view: &mut ViewState, shown: &Shown<'_>) {
    ui.strong("Objectives");
    let names = metric_names(shown);
    let fresh = new_quantity(view);
    let draft = &mut view.study;
    let mut remove = None;
    for (i, o) in draft.objectives.iter_mut().enumerate() {
        ui.horizontal_wrapped(|ui| {
            quantity_ui(ui, ("objective", i), &mut o.quantity, &names);
            egui::ComboBox::new(("goal", i), "goal")
                .selected_text(match o.goal {
                    GoalChoice::Minimise => "minimise",
                    GoalChoice::Maximise => "maximise",
                    GoalChoice::Target => "target",
                })
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut o.goal, GoalChoice::Minimise, "minimise");
                    ui.selectable_value(&mut o.goal, GoalChoice::Maximise, "maximise");
                    ui.selectable_value(&mut o.goal, GoalChoice::Target, "target");
                });
            if o.goal == GoalChoice::Target {
                ui.add(egui::DragValue::new(&mut o.target).speed(0.01));
            }
            if ui.small_button("remove").clicked() {
                remove = Some(i);
            }
        });
    }
    if let Some(i) = remove {
        draft.objectives.remove(i);
    }
    if ui.button("Add an objective").clicked() {
        draft.objectives.push(ObjectiveDraft {
            quantity: fresh,
            goal: GoalChoice::Minimise,
            target: 0.0,
        });
    }
}

fn constraints_ui(ui: &mut egui::Ui, view: &mut ViewState, shown: &Shown<'_>) {
    ui.strong("Constraints");
    let names = metric_names(shown);
    let fresh = new_quantity(view);
    let draft = &mut view.study;
    let mut remove = None;
    for (i, c) in draft.constraints.iter_mut().enumerate() {
        ui.horizontal_wrapped(|ui| {
            quantity_ui(ui, ("constraint", i), &mut c.quantity, &names);
            for (label, bound) in [("min", &mut c.min), ("max", &mut c.max)] {
                let mut on = bound.is_some();
                ui.checkbox(&mut on, label);
                match (on, bound.as_mut()) {
                    (true, Some(v)) => {
                        ui.add(egui::DragValue::new(v).speed(0.1));
                    }
                    (true, None) => *bound = Some(0.0),
                    (false, _) => *bound = None,
                }
            }
            if ui.small_button("remove").clicked() {
                remove = Some(i);
            }
        });
    }
    if let Some(i) = remove {
        draft.constraints.remove(i);
    }
    if ui.button("Add a constraint").clicked() {
        draft.constraints.push(ConstraintDraft {
            quantity: QuantityDraft {
                reduce: ReduceChoice::ValueAt,
                ..fresh
            },
            min: Some(0.0),
            max: None,
        });
    }
}

fn run_ui(ui: &mut egui::Ui, view: &mut ViewState, shown: &Shown<'_>, commands: &mut Vec<Command>) {
    let running = shown.study.is_some_and(|s| s.running);
    let draft = &mut view.study;
    ui.horizontal(|ui| {
        egui::ComboBox::new("doe method", "plan")
            .selected_text(draft.doe.method().name())
            .show_ui(ui, |ui| {
                for d in DoeChoice::ALL {
                    ui.selectable_value(&mut draft.doe, d, d.method().name());
                }
            });
        if draft.doe == DoeChoice::LatinHypercube {
            ui.add(
                egui::DragValue::new(&mut draft.samples)
                    .range(2..=100_000)
                    .prefix("samples "),
            );
        }
        if ui
            .add_enabled(!running, egui::Button::new("Run DOE"))
            .clicked()
        {
            commands.push(Command::StudyRun(StudyRun::Doe));
        }
    });
    ui.horizontal(|ui| {
        ui.add(
            egui::DragValue::new(&mut draft.population)
                .range(4..=crate::study::nsga2::MAX_POPULATION as u32)
                .prefix("population "),
        );
        ui.add(
            egui::DragValue::new(&mut draft.generations)
                .range(1..=100_000)
                .prefix("generations "),
        );
        ui.add(egui::DragValue::new(&mut draft.seed).prefix("seed "));
        if ui
            .add_enabled(!running, egui::Button::new("Run NSGA-II"))
            .clicked()
        {
            commands.push(Command::StudyRun(StudyRun::Optimise));
        }
        if ui
            .add_enabled(running, egui::Button::new("Cancel"))
            .clicked()
        {
            commands.push(Command::StudyCancel);
        }
    });
    if let Some(status) = shown.study {
        if running {
            ui.add(egui::ProgressBar::new(status.progress).text(&status.progress_text));
        }
        if !status.message.is_empty() {
            ui.label(&status.message);
        }
    }
}

/// A case study's runs overlaid, one colour per case, the legend (above the plot, off the
/// data) naming each by its value; a case whose run failed is listed with why.
fn case_curves_ui(ui: &mut egui::Ui, curves: &CaseCurves) {
    use super::plot_axes::{Stroke, auto_colour, legend_row, with_axes};
    ui.strong(format!(
        "Case runs: {} against {}",
        curves.y_label, curves.x_label
    ));
    let items: Vec<(egui::Color32, Stroke, &str)> = curves
        .cases
        .iter()
        .enumerate()
        .filter(|(_, (_, curve))| curve.is_ok())
        .map(|(i, (name, _))| (auto_colour(i), Stroke::Solid, name.as_str()))
        .collect();
    ui.horizontal_wrapped(|ui| legend_row(ui, &items));
    for (name, curve) in &curves.cases {
        if let Err(e) = curve {
            ui.label(format!("{name}: no run ({e})"));
        }
    }
    with_axes(Plot::new("study case runs"), true)
        .height(220.0)
        .x_axis_label(curves.x_label.clone())
        .y_axis_label(curves.y_label.clone())
        .allow_scroll(false)
        .show(ui, |plot| {
            for (i, (name, curve)) in curves.cases.iter().enumerate() {
                if let Ok(points) = curve {
                    plot.line(
                        egui_plot::Line::new(
                            name.clone(),
                            egui_plot::PlotPoints::from(points.clone()),
                        )
                        .color(auto_colour(i))
                        .width(2.0),
                    );
                }
            }
        });
}

fn results_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    status: &StudyStatus,
    commands: &mut Vec<Command>,
) {
    if !status.sensitivity.is_empty() {
        tornado_ui(ui, view, status);
    }
    if let Some(curves) = &status.case_curves {
        case_curves_ui(ui, curves);
    }
    if status.points.is_empty() || status.objectives.is_empty() {
        return;
    }
    let n = status.objectives.len();
    let draft = &mut view.study;
    let (mut a, mut b) = (draft.scatter.0.min(n - 1), draft.scatter.1.min(n - 1));
    ui.horizontal(|ui| {
        ui.label("scatter:");
        for (id, axis) in [("scatter x", &mut a), ("scatter y", &mut b)] {
            egui::ComboBox::new(id, "objective")
                .width(280.0)
                .selected_text(status.objectives[*axis].clone())
                .show_ui(ui, |ui| {
                    for (i, name) in status.objectives.iter().enumerate() {
                        ui.selectable_value(axis, i, name);
                    }
                });
        }
    });
    draft.scatter = (a, b);
    // One objective: against the first variable.
    let coords = |p: &StudyPoint| {
        if n > 1 {
            [p.objectives[a], p.objectives[b]]
        } else {
            [p.x.first().copied().unwrap_or(0.0), p.objectives[0]]
        }
    };
    let (x_label, y_label) = if n > 1 {
        (status.objectives[a].clone(), status.objectives[b].clone())
    } else {
        (
            status.variables.first().cloned().unwrap_or_default(),
            status.objectives[0].clone(),
        )
    };
    let feasible: Vec<[f64; 2]> = status
        .points
        .iter()
        .filter(|p| p.feasible)
        .map(coords)
        .collect();
    let infeasible: Vec<[f64; 2]> = status
        .points
        .iter()
        .filter(|p| !p.feasible)
        .map(coords)
        .collect();
    let preview = status
        .preview
        .and_then(|i| status.points.get(i))
        .map(coords);
    let response = scatter_plot(ui, (x_label, y_label), feasible, infeasible, preview);
    let hovered = nearest_point(&response, status, coords);
    if let Some(i) = hovered
        && status.preview != Some(i)
    {
        commands.push(Command::StudyPreview(Some(i)));
    }
    preview_row(ui, status, commands);
}

/// The scatter of the study's points (those that violate a constraint as crosses, the one
/// shown as a diamond), its legend above it.
fn scatter_plot(
    ui: &mut egui::Ui,
    (x_label, y_label): (String, String),
    feasible: Vec<[f64; 2]>,
    infeasible: Vec<[f64; 2]>,
    preview: Option<[f64; 2]>,
) -> egui_plot::PlotResponse<()> {
    // The legend above the plot, off the data (egui_plot's sits in a corner over it).
    use super::plot_axes::{Stroke, auto_colour, legend_row};
    let (meets, violates, shown_colour) = (auto_colour(0), auto_colour(1), auto_colour(2));
    let mut items = vec![(meets, Stroke::Dotted, "meets the constraints")];
    if !infeasible.is_empty() {
        items.push((violates, Stroke::Dotted, "violates a constraint (crosses)"));
    }
    if preview.is_some() {
        items.push((shown_colour, Stroke::Solid, "shown (diamond)"));
    }
    ui.horizontal_wrapped(|ui| legend_row(ui, &items));
    Plot::new("study scatter")
        .height(260.0)
        .x_axis_label(x_label)
        .y_axis_label(y_label)
        .show(ui, |plot| {
            plot.points(
                Points::new("meets the constraints", feasible)
                    .radius(3.0)
                    .color(meets),
            );
            if !infeasible.is_empty() {
                plot.points(
                    Points::new("violates a constraint", infeasible)
                        .radius(2.0)
                        .shape(MarkerShape::Cross)
                        .color(violates),
                );
            }
            if let Some(p) = preview {
                plot.points(
                    Points::new("shown", vec![p])
                        .radius(6.0)
                        .shape(MarkerShape::Diamond)
                        .color(shown_colour),
                );
            }
        })
}

/// The study point nearest the pointer on the scatter, within 12 px (it is previewed; a click
/// keeps it).
fn nearest_point(
    response: &egui_plot::PlotResponse<()>,
    status: &StudyStatus,
    coords: impl Fn(&StudyPoint) -> [f64; 2],
) -> Option<usize> {
    response.response.hover_pos().and_then(|pointer| {
        status
            .points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let [x, y] = coords(p);
                (
                    i,
                    response
                        .transform
                        .position_from_point(&PlotPoint::new(x, y))
                        .distance(pointer),
                )
            })
            .filter(|(_, d)| *d < 12.0)
            .min_by(|p, q| p.1.total_cmp(&q.1))
            .map(|(i, _)| i)
    })
}

/// The previewed point's variables, with Apply and Clear.
fn preview_row(ui: &mut egui::Ui, status: &StudyStatus, commands: &mut Vec<Command>) {
    ui.horizontal(|ui| {
        if let Some(i) = status.preview.filter(|i| *i < status.points.len()) {
            let p = &status.points[i];
            let x: Vec<String> = status
                .variables
                .iter()
                .zip(&p.x)
                .map(|(name, v)| format!("{name} = {v:.4}"))
                .collect();
            ui.label(format!("point {i}: {}", x.join(", ")));
            if ui
                .button("Apply")
                .on_hover_text("replace the design's variables by this point's (one undo step)")
                .clicked()
            {
                commands.push(Command::StudyApply(i));
            }
            if ui.button("Clear").clicked() {
                commands.push(Command::StudyPreview(None));
            }
        } else {
            ui.label("hover a point to overlay its curves on the plots");
        }
    });
}

/// Horizontal bars of each variable's main effect on one objective, largest at the top,
/// signed by its linear coefficient (to the right: increasing the variable increases it).
fn tornado_ui(ui: &mut egui::Ui, view: &mut ViewState, status: &StudyStatus) {
    let n = status.sensitivity.len();
    let k = view.study.tornado.min(n - 1);
    ui.horizontal(|ui| {
        ui.label("main effects on");
        egui::ComboBox::new("tornado", "objective")
            .width(320.0)
            .selected_text(status.sensitivity[k].column.clone())
            .show_ui(ui, |ui| {
                for (i, s) in status.sensitivity.iter().enumerate() {
                    ui.selectable_value(&mut view.study.tornado, i, &s.column);
                }
            });
    });
    let s = &status.sensitivity[k];
    let fit = match &s.fit {
        Ok(fit) => fit,
        Err(e) => {
            ui.label(format!("no fit: {e}"));
            return;
        }
    };
    use crate::study::doe::Terms;
    let (terms, coefficients) = match fit.terms {
        Terms::Linear => ("linear", 1 + fit.linear.len()),
        Terms::Quadratic => ("quadratic", 1 + 2 * fit.linear.len()),
        Terms::Full => (
            "full quadratic",
            1 + 2 * fit.linear.len() + fit.interactions.len(),
        ),
    };
    let exact = if fit.points == coefficients {
        " (as many points as coefficients: R² says nothing)"
    } else {
        ""
    };
    ui.label(format!(
        "{terms} response surface over {} points, R² = {:.4}{exact}",
        fit.points, fit.r_squared
    ));
    let count = s.ranking.len();
    let bars: Vec<Bar> = s
        .ranking
        .iter()
        .enumerate()
        .map(|(rank, &i)| {
            let sign = if fit.linear[i] < 0.0 { -1.0 } else { 1.0 };
            Bar::new((count - rank) as f64, sign * s.effects[i])
                .name(status.variables.get(i).cloned().unwrap_or_default())
                .width(0.7)
        })
        .collect();
    // The variables name the bars on the y axis (bar k at y = count − rank).
    let names: Vec<String> = s
        .ranking
        .iter()
        .map(|&i| status.variables.get(i).cloned().unwrap_or_default())
        .collect();
    Plot::new("tornado")
        .height(50.0 + 26.0 * count as f32)
        .x_axis_label(format!("main effect on {}", s.column))
        .y_axis_min_width(250.0)
        .y_grid_spacer(move |_| {
            (1..=count)
                .map(|k| egui_plot::GridMark {
                    value: k as f64,
                    step_size: 1.0,
                })
                .collect()
        })
        .y_axis_formatter(move |mark, _| {
            let k = mark.value.round();
            if (mark.value - k).abs() > 1e-6 || k < 1.0 {
                return String::new();
            }
            names.get(count - k as usize).cloned().unwrap_or_default()
        })
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .show(ui, |plot| {
            plot.bar_chart(BarChart::new("main effect", bars).horizontal());
        });
}

/// The study's goal as the window shows it.
pub(crate) fn goal_of(choice: GoalChoice, target: f64) -> Goal {
    match choice {
        GoalChoice::Minimise => Goal::Minimise,
        GoalChoice::Maximise => Goal::Maximise,
        GoalChoice::Target => Goal::Target(target),
    }
}
