//! The UI's own state: what is shown and how (persisted between runs), the camera, the
//! selection and a drag in progress. The UI edits it directly; the design it never edits, it
//! asks for changes with [`super::Command`]s.

use std::path::PathBuf;

use serde::{Deserialize, Deserializer, Serialize, Serializer};

use crate::analysis::AnalysisSettings;
use crate::compliance::KcTest;
use crate::kinematics::{AxlePosition, Motion, SweepRange};
use crate::metric::MetricId;
use crate::render::{Camera, Construction, PointRef, Projection, StandardView};
use crate::units::Unit;

/// The motion the plots and the pose slider use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum MotionChoice {
    #[default]
    Bump,
    Roll,
    Steer,
}

impl MotionChoice {
    pub fn motion(self) -> Motion {
        match self {
            MotionChoice::Bump => Motion::Bump,
            MotionChoice::Roll => Motion::Roll,
            MotionChoice::Steer => Motion::Steer,
        }
    }

    /// The input in SI from the edge unit (mm or deg).
    pub(crate) fn to_si(self, value: f64) -> f64 {
        self.motion().input_unit().to_si(value)
    }
}

/// The K&C test the window shows, persisted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum KcTestChoice {
    Vertical,
    Roll,
    #[default]
    Lateral,
    Braking,
    Traction,
    Aligning,
}

impl KcTestChoice {
    pub const ALL: [KcTestChoice; 6] = [
        KcTestChoice::Vertical,
        KcTestChoice::Roll,
        KcTestChoice::Lateral,
        KcTestChoice::Braking,
        KcTestChoice::Traction,
        KcTestChoice::Aligning,
    ];

    pub fn test(self) -> KcTest {
        match self {
            KcTestChoice::Vertical => KcTest::Vertical,
            KcTestChoice::Roll => KcTest::Roll,
            KcTestChoice::Lateral => KcTest::Lateral,
            KcTestChoice::Braking => KcTest::Braking,
            KcTestChoice::Traction => KcTest::Traction,
            KcTestChoice::Aligning => KcTest::Aligning,
        }
    }
}

/// Front or rear, persisted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AxleChoice {
    #[default]
    Front,
    Rear,
}

impl AxleChoice {
    pub fn position(self) -> AxlePosition {
        match self {
            AxleChoice::Front => AxlePosition::Front,
            AxleChoice::Rear => AxlePosition::Rear,
        }
    }
}

/// The manoeuvre the Manoeuvre window runs, persisted.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum ManoeuvreChoice {
    #[default]
    RampSteer,
    StepSteer,
    Sine,
    SineSweep,
    ConstantRadius,
}

impl ManoeuvreChoice {
    pub const ALL: [ManoeuvreChoice; 5] = [
        ManoeuvreChoice::RampSteer,
        ManoeuvreChoice::StepSteer,
        ManoeuvreChoice::Sine,
        ManoeuvreChoice::SineSweep,
        ManoeuvreChoice::ConstantRadius,
    ];

    pub fn label(self) -> &'static str {
        match self {
            ManoeuvreChoice::RampSteer => "ramp steer (ISO 4138)",
            ManoeuvreChoice::StepSteer => "step steer (ISO 7401)",
            ManoeuvreChoice::Sine => "sine",
            ManoeuvreChoice::SineSweep => "sine sweep",
            ManoeuvreChoice::ConstantRadius => "constant radius",
        }
    }
}

/// The Manoeuvre window's settings (edge units: km/h, s, deg, Hz), persisted leniently.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ManoeuvreSettings {
    pub choice: ManoeuvreChoice,
    pub speed_kph: f64,
    pub linear_tyres: bool,
    pub start_s: f64,
    pub steer_rate_deg_s: f64,
    pub end_s: f64,
    pub steer_deg: f64,
    pub hold_s: f64,
    pub frequency_hz: f64,
    pub cycles: f64,
    pub freq_from_hz: f64,
    pub freq_to_hz: f64,
    pub sweep_s: f64,
    pub radius_m: f64,
    pub to_speed_kph: f64,
    pub duration_s: f64,
}

impl Default for ManoeuvreSettings {
    /// The CLI's defaults at 70 km/h (the ramp ISO 4138's: from 4 s at 10°/s to 13 s).
    fn default() -> Self {
        ManoeuvreSettings {
            choice: ManoeuvreChoice::RampSteer,
            speed_kph: 70.0,
            linear_tyres: true,
            start_s: 1.0,
            steer_rate_deg_s: 10.0,
            end_s: 13.0,
            steer_deg: 20.0,
            hold_s: 4.0,
            frequency_hz: 0.5,
            cycles: 5.0,
            freq_from_hz: 0.1,
            freq_to_hz: 1.5,
            sweep_s: 30.0,
            radius_m: 40.0,
            to_speed_kph: 60.0,
            duration_s: 60.0,
        }
    }
}

impl ManoeuvreSettings {
    /// The manoeuvre, each setting clamped to what `simulate` accepts.
    pub fn manoeuvre(&self) -> crate::vehicle::Manoeuvre {
        use crate::units::deg_to_rad;
        use crate::vehicle::Manoeuvre;
        let finite =
            |v: f64, lo: f64, hi: f64, or: f64| if v.is_finite() { v.clamp(lo, hi) } else { or };
        let start = finite(self.start_s, 0.0, 60.0, 1.0);
        let steer = deg_to_rad(finite(self.steer_deg, -720.0, 720.0, 20.0));
        match self.choice {
            ManoeuvreChoice::RampSteer => Manoeuvre::RampSteer {
                start,
                rate: deg_to_rad(finite(self.steer_rate_deg_s, -1000.0, 1000.0, 10.0)),
                end: finite(self.end_s, start + 0.5, 120.0, 13.0),
            },
            ManoeuvreChoice::StepSteer => Manoeuvre::StepSteer {
                start,
                steer,
                hold: finite(self.hold_s, 1.0, 60.0, 4.0),
            },
            ManoeuvreChoice::Sine => Manoeuvre::Sine {
                start,
                frequency: finite(self.frequency_hz, 0.05, 5.0, 0.5),
                cycles: finite(self.cycles, 3.0, 50.0, 5.0),
                steer,
            },
            ManoeuvreChoice::ConstantRadius => Manoeuvre::ConstantRadius {
                radius: {
                    let r = finite(self.radius_m, -1000.0, 1000.0, 40.0);
                    if r.abs() < 5.0 {
                        5.0_f64.copysign(r)
                    } else {
                        r
                    }
                },
                from_speed: self.speed(),
                to_speed: crate::units::kph_to_mps(finite(self.to_speed_kph, 1.0, 300.0, 60.0)),
                duration: finite(self.duration_s, 10.0, 600.0, 60.0),
            },
            ManoeuvreChoice::SineSweep => {
                let from = finite(self.freq_from_hz, 0.05, 4.0, 0.1);
                Manoeuvre::SineSweep {
                    start,
                    from,
                    to: finite(self.freq_to_hz, from + 0.1, 5.0, 1.5),
                    sweep: finite(self.sweep_s, 10.0, 120.0, 30.0),
                    steer,
                }
            }
        }
    }

    /// The speed held (m/s), clamped to 1–300 km/h.
    pub fn speed(&self) -> f64 {
        let v = if self.speed_kph.is_finite() {
            self.speed_kph.clamp(1.0, 300.0)
        } else {
            70.0
        };
        crate::units::kph_to_mps(v)
    }
}

/// What the 3D view shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum AxlesShown {
    Front,
    Rear,
    #[default]
    Both,
}

/// The half-ranges "Ranges…" offers (bump ± mm, roll ± deg, rack ± mm).
pub(crate) const BUMP_RANGE_MM: (f64, f64) = (1.0, 300.0);
pub(crate) const ROLL_RANGE_DEG: (f64, f64) = (0.1, 10.0);
pub(crate) const RACK_RANGE_MM: (f64, f64) = (1.0, 200.0);

/// UI state that persists between runs (leniently: unknown or missing fields take defaults).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UiState {
    /// Metrics plotted (persisted by CSV column name; names this version lacks are dropped).
    #[serde(serialize_with = "columns_out", deserialize_with = "columns_in")]
    pub plots: Vec<MetricId>,
    /// The same for the roll and the steer sweeps.
    #[serde(serialize_with = "columns_out", deserialize_with = "columns_in")]
    pub roll_plots: Vec<MetricId>,
    #[serde(serialize_with = "columns_out", deserialize_with = "columns_in")]
    pub steer_plots: Vec<MetricId>,
    pub motion: MotionChoice,
    /// Pose input in mm (bump, steer) or deg (roll).
    pub pose_value: f64,
    /// The axle the table and readout show.
    pub table_axle: AxleChoice,
    pub shown: AxlesShown,
    pub steer_axis: bool,
    pub front_view: bool,
    pub side_view: bool,
    pub roll_axis: bool,
    /// The top-view Ackermann construction (in steer).
    pub ackermann: bool,
    pub labels: bool,
    pub hide_wheels: bool,
    /// Tyres drawn as outlines (see-through).
    pub outline_wheels: bool,
    /// Tyres drawn translucent (see-through).
    pub translucent_wheels: bool,
    /// Tyres drawn as outlines whenever the view is orthographic (front, rear, side, top),
    /// where a solid tyre hides the linkage behind it, unless a style above is chosen.
    pub see_through_orthographic: bool,
    /// The step (mm) a Ctrl-drag snaps dragged coordinates to (0 = off).
    pub snap_mm: f64,
    /// Edit left and right together (the right corner mirrors the left).
    pub symmetric: bool,
    pub recent: Vec<PathBuf>,
    /// The Ride & roll window is open.
    pub ride_window: bool,
    /// The Handling window is open, and its speed (km/h).
    pub handling_window: bool,
    pub handling_speed_kph: f64,
    /// The K&C window is open, and the test it shows.
    pub kc_window: bool,
    pub kc_test: KcTestChoice,
    /// The K&C window's third plot (an index into its readings).
    pub kc_reading: usize,
    /// The view shows the table's axle deflected on the rig: at this share of the test's
    /// range (−1 to 1), its displacements multiplied by `kc_exaggeration`.
    pub kc_pose_shown: bool,
    pub kc_load: f64,
    pub kc_exaggeration: f64,
    /// The Subframe window is open; the mode it animates in the view (mounted or free-free,
    /// its index), and the animation's largest displacement (mm).
    pub subframe_window: bool,
    pub subframe_mode: Option<(bool, usize)>,
    pub subframe_amplitude_mm: f64,
    /// The Gradients window is open, and the metric (CSV column) its arrow shows.
    pub gradient_window: bool,
    #[serde(serialize_with = "column_out", deserialize_with = "column_in")]
    pub gradient_metric: MetricId,
    /// The arrow's length (m) per unit of the metric's rate per mm; 0 = fit it to 150 mm the
    /// next time it is drawn.
    pub gradient_arrow_scale: f64,
    /// The Study window is open.
    pub study_window: bool,
    /// The Manoeuvre window is open, its settings, whether a short manoeuvre re-runs as the
    /// design changes ("Live"), and the plot it shows.
    pub manoeuvre_window: bool,
    pub manoeuvre: ManoeuvreSettings,
    pub manoeuvre_live: bool,
    pub manoeuvre_plot: usize,
    /// The ride preset chosen (index into the shipped ones).
    pub ride_preset: usize,
    /// Sweep ranges: bump ± mm, roll ± deg, rack ± mm.
    pub bump_range_mm: f64,
    pub roll_range_deg: f64,
    pub rack_range_mm: f64,
    /// Camera: target (m), distance (m), yaw, pitch (rad).
    pub camera: Option<([f32; 3], f32, f32, f32)>,
    /// The camera's orthographic height (m), if it is orthographic.
    pub camera_ortho_height: Option<f32>,
    /// The standard view last chosen (persisted by its name); `None` once the camera moved.
    #[serde(serialize_with = "view_out", deserialize_with = "view_in")]
    pub standard_view: Option<StandardView>,
    /// View ▸ Frame time: the frame-time read-out in the view.
    pub frame_time: bool,
}

impl Default for UiState {
    fn default() -> Self {
        UiState {
            plots: crate::metric::DEFAULT_PLOTS_BUMP.to_vec(),
            roll_plots: crate::metric::DEFAULT_PLOTS_ROLL.to_vec(),
            steer_plots: crate::metric::DEFAULT_PLOTS_STEER.to_vec(),
            motion: MotionChoice::Bump,
            pose_value: 0.0,
            table_axle: AxleChoice::Front,
            shown: AxlesShown::Both,
            steer_axis: false,
            front_view: false,
            side_view: false,
            roll_axis: false,
            ackermann: true,
            labels: false,
            hide_wheels: false,
            outline_wheels: false,
            translucent_wheels: false,
            see_through_orthographic: true,
            snap_mm: 1.0,
            symmetric: true,
            recent: Vec::new(),
            ride_window: false,
            handling_window: false,
            handling_speed_kph: 100.0,
            kc_window: false,
            kc_test: KcTestChoice::Lateral,
            kc_reading: 4,
            kc_pose_shown: false,
            kc_load: 1.0,
            kc_exaggeration: 10.0,
            subframe_window: false,
            subframe_mode: None,
            subframe_amplitude_mm: 20.0,
            gradient_window: false,
            gradient_metric: MetricId::BumpSteer,
            gradient_arrow_scale: 0.0,
            study_window: false,
            manoeuvre_window: false,
            manoeuvre: ManoeuvreSettings::default(),
            manoeuvre_live: false,
            manoeuvre_plot: 0,
            ride_preset: 0,
            bump_range_mm: 80.0,
            roll_range_deg: 3.0,
            rack_range_mm: 40.0,
            camera: None,
            camera_ortho_height: None,
            standard_view: None,
            frame_time: false,
        }
    }
}

impl UiState {
    /// The construction geometry switched on.
    pub fn construction(&self) -> Construction {
        Construction {
            steer_axis: self.steer_axis,
            front_view: self.front_view,
            side_view: self.side_view,
            roll_axis: self.roll_axis,
            ackermann: self.ackermann && self.motion == MotionChoice::Steer,
        }
    }
}

/// A drag of a hardpoint in the 3D view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragState {
    pub point: PointRef,
    /// World position where the drag started (or where fine mode was last switched).
    pub start_world: glam::Vec3,
    /// Where the pointer was then, on the drag's plane or axis: the point moves by the
    /// pointer's motion from here, so it keeps its offset from the pointer (never jumps to it).
    pub grab: glam::Vec3,
    /// The design coordinate (m) of the point then.
    pub start_design: glam::DVec3,
    /// The axis of the gizmo handle the drag started on, if any (else the view plane, or the
    /// axis of a held X, Y or Z key).
    pub axis: Option<glam::Vec3>,
    /// Fine mode (Shift): the point moves a tenth of the pointer's motion.
    pub fine: bool,
    /// The coordinate last asked for.
    pub last: glam::DVec3,
}

/// The camera on its way to a standard view.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraFlight {
    pub from: Camera,
    pub to: Camera,
    /// Seconds since it set off.
    pub elapsed: f32,
}

/// What the View menu or a key asks of the camera.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ViewRequest {
    /// Fly to a standard view, fitted to the car.
    Standard(StandardView),
    /// Fit the current standard view (or the iso view) to the car again.
    Reset,
    /// The same at once, without the flight: the first frame of a session with no camera
    /// persisted, which until then looks at a typical car's box.
    Fit,
}

/// How long the camera takes to reach a standard view (s).
pub const FLIGHT_SECONDS: f32 = 0.35;

fn columns_out<S: Serializer>(plots: &[MetricId], s: S) -> Result<S::Ok, S::Error> {
    s.collect_seq(plots.iter().map(|m| m.column()))
}

fn columns_in<'de, D: Deserializer<'de>>(d: D) -> Result<Vec<MetricId>, D::Error> {
    let names = Vec::<String>::deserialize(d)?;
    Ok(names
        .iter()
        .filter_map(|n| MetricId::from_column(n))
        .collect())
}

fn column_out<S: Serializer>(metric: &MetricId, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(metric.column())
}

/// A column this version lacks falls back to the default (bump steer).
fn column_in<'de, D: Deserializer<'de>>(d: D) -> Result<MetricId, D::Error> {
    let name = String::deserialize(d)?;
    Ok(MetricId::from_column(&name).unwrap_or(MetricId::BumpSteer))
}

fn view_out<S: Serializer>(view: &Option<StandardView>, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(view.map_or("", StandardView::name))
}

/// An empty or unknown name is no standard view.
fn view_in<'de, D: Deserializer<'de>>(d: D) -> Result<Option<StandardView>, D::Error> {
    let name = String::deserialize(d)?;
    Ok(StandardView::from_name(&name))
}

impl UiState {
    /// The analysis settings the UI state asks for: the sweep ranges of "Ranges…" (±, with 40
    /// steps a side for bump and rack, 30 for roll: the defaults' 2 mm, 1 mm and 0.1°) and
    /// the pose.
    pub fn analysis_settings(&self) -> AnalysisSettings {
        // A persisted state is read leniently: a range outside what the menu offers is clamped.
        let symmetric = |half: f64, (lo, hi): (f64, f64), steps: f64, unit: Unit| {
            let half = unit.to_si(if half.is_finite() {
                half.clamp(lo, hi)
            } else {
                lo
            });
            SweepRange {
                from: -half,
                to: half,
                step: half / steps,
            }
        };
        AnalysisSettings {
            bump: symmetric(self.bump_range_mm, BUMP_RANGE_MM, 40.0, Unit::Mm),
            roll: symmetric(self.roll_range_deg, ROLL_RANGE_DEG, 30.0, Unit::Deg),
            steer: symmetric(self.rack_range_mm, RACK_RANGE_MM, 40.0, Unit::Mm),
            pose: (self.motion.motion(), self.motion.to_si(self.pose_value)),
            ..AnalysisSettings::default()
        }
    }

    /// The camera the state was left with, or the standard iso view.
    pub fn camera(&self) -> Camera {
        match self.camera {
            Some((target, distance, yaw, pitch)) => Camera {
                target: glam::Vec3::from_array(target),
                distance,
                yaw,
                pitch,
                projection: match self.camera_ortho_height {
                    Some(height) if height.is_finite() && height > 0.0 => {
                        Projection::Orthographic { height }
                    }
                    _ => Projection::Perspective { fov_y: 0.6 },
                },
                road_roll: 0.0,
            },
            // A typical car's box before the first frame measures the real one, fitted for a
            // square view: any wider viewport (the window's is about 5:4) shows all of it.
            None => Camera::standard(
                StandardView::Iso,
                glam::Vec3::new(-3.2, -1.0, 0.0),
                glam::Vec3::new(0.4, 1.0, 0.8),
                1.0,
            ),
        }
    }
}

/// Everything the UI owns: its persisted state, the camera, the selection, a drag.
pub struct ViewState {
    pub ui: UiState,
    pub camera: Camera,
    pub selected: Option<PointRef>,
    pub hovered: Option<PointRef>,
    pub drag: Option<DragState>,
    /// A standard view asked for (menu or key), taken up by the viewport, which knows the
    /// scene's box and the frame's shape.
    pub view_request: Option<ViewRequest>,
    pub flight: Option<CameraFlight>,
    /// Where the 3D view was laid out last frame (for scripted input: `bench-drag`).
    pub view_rect: Option<eframe::egui::Rect>,
    /// The study the Study window edits.
    pub study: super::study_ui::StudyDraft,
    /// The set-up targets typed under the table (deg): static toe, static camber.
    /// The set-up section's targets: toe, camber (deg), ride height (mm).
    pub setup_targets: (f64, f64, f64),
    /// The Manoeuvre window's time slider (s), and whether the 3D view plays the run back at
    /// it (the car posed as the simulation moved it).
    pub playback_time: f64,
    pub playback_shown: bool,
    /// The animated subframe mode's phase (rad), advanced by the Subframe window each frame.
    pub subframe_phase: f64,
}

impl ViewState {
    /// The view of a persisted state.
    pub fn new(ui: UiState) -> ViewState {
        ViewState {
            camera: ui.camera(),
            view_request: ui.camera.is_none().then_some(ViewRequest::Fit),
            ui,
            selected: None,
            hovered: None,
            drag: None,
            flight: None,
            view_rect: None,
            playback_time: 0.0,
            playback_shown: false,
            subframe_phase: 0.0,
            study: super::study_ui::StudyDraft::default(),
            setup_targets: (0.0, -1.0, 0.0),
        }
    }

    /// The state to persist (with the camera as it is now).
    pub fn to_persist(&self) -> UiState {
        let c = self.flight.map_or(self.camera, |f| f.to);
        UiState {
            camera: Some((c.target.to_array(), c.distance, c.yaw, c.pitch)),
            camera_ortho_height: match c.projection {
                Projection::Orthographic { height } => Some(height),
                Projection::Perspective { .. } => None,
            },
            ..self.ui.clone()
        }
    }
}
