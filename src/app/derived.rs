//! Everything the app shows that is derived from a design, computed once per design revision
//! and kept until the design or a setting it depends on changes: the analysis (sweeps and
//! pose, whenever the design or the sweep settings change), and the ride figures and handling
//! report (while their windows are open, or when asked for).

use crate::analysis::ReportError;
use crate::analysis::{Analysis, AnalysisSettings, FiguresError};
use crate::compliance::modes::{SubframeError, SubframeReport, subframe_report};
use crate::compliance::{KcAxle, KcError, KcTest, gradients_between};
use crate::gradients::{GradientError, PointGradients, point_gradients};
use crate::handling::HandlingReport;
use crate::kinematics::Motion;
use crate::kinematics::{AxleDesign, BushingSpec, Design, SubframeSpec};
use crate::kinematics::{AxlePosition, PosedCorner};
use crate::metric::MetricId;
use crate::render::PointRef;
use crate::ride::{RidePreset, apply_preset, olley_checks, ride_report};
use crate::ui::{KcFigures, RideFigures, UiState};
use crate::units::kph_to_mps;
use glam::DVec3;

/// The derived figures of one design, with what they were computed from.
#[derive(Clone, Debug)]
pub struct Derived {
    pub analysis: Analysis,
    /// The design and settings `analysis` belongs to.
    analysed: Option<(Design, AnalysisSettings)>,
    /// Counts the analyses computed: what the ride and handling figures were computed from.
    revision: u64,
    /// The ride figures, the revision and the preset index they were computed for.
    ride: (Key, Result<RideFigures, FiguresError>),
    /// The handling report, the revision and the speed (km/h, as bits) it was computed at.
    handling: (Key, Result<HandlingReport, FiguresError>),
    /// The K&C figures, the revision and the axle and test they are for.
    kc: (Key, Result<KcFigures, FiguresError>),
    /// The deflected corners the view shows, and what they were computed for (revision, axle,
    /// test, load share, exaggeration).
    kc_pose: Option<(PoseKey, KcPose)>,
    /// Each axle's flexible subframe (front, rear): its frame, modes and condensed matrix, and
    /// what they were computed from; recomputed only when that changes (a drag of a point the
    /// subframe does not carry leaves it be).
    subframes: [Option<(SubframeKey, Result<SubframeReport, SubframeError>)>; 2],
    /// How many subframe reports have been computed.
    subframe_builds: u64,
    /// The selected point's gradients, and what they were computed for.
    gradients: Option<(GradientKey, Result<PointGradients, GradientError>)>,
    /// Each axle's rigs (front, rear) for the revision they were built at: built once when
    /// first asked for, then shared by the K&C window, its deflected pose and the handling
    /// report.
    rigs: [Option<(u64, Rigs)>; 2],
}

/// An axle on the K&C rig with its bushings and all-rigid, and with its flexible subframe
/// made rigid where it has one.
#[derive(Clone, Debug)]
struct Rigs {
    compliant: Result<KcAxle, KcError>,
    rigid: Result<KcAxle, KcError>,
    rigid_subframe: Option<Result<KcAxle, KcError>>,
}

/// The deflected corners the view draws, and a flexible subframe's frame nodes where the rig
/// moved them (exaggerated alike; empty for none).
type KcPose = (AxlePosition, [PosedCorner; 2], Vec<DVec3>);

/// What a subframe's report depends on: the subframe, the places of the points it carries and
/// of its mounts, and the mounts' bushings.
type SubframeKey = (SubframeSpec, Vec<Option<DVec3>>, Vec<Option<BushingSpec>>);

/// The key of `axle`'s subframe, where it is flexible.
fn subframe_key(axle: &AxleDesign) -> Option<SubframeKey> {
    let sf = axle.compliance.subframe.as_ref()?;
    sf.elastic.as_ref()?;
    let places = crate::compliance::frame::attachment_places(axle)
        .into_iter()
        .map(|(_, at)| at)
        .collect();
    let mounts = sf
        .mounts
        .iter()
        .map(|m| axle.compliance.bushing(*m).cloned())
        .collect();
    Some((sf.clone(), places, mounts))
}

/// What gradients were computed for: the revision, the point and the curves.
type GradientKey = (u64, PointRef, Vec<(MetricId, Motion)>);

/// What a deflected pose was computed for: the revision, the axle and test, the load share and
/// the exaggeration (as bits).
type PoseKey = (u64, u64, u64, u64);

/// What a ride or handling figure was computed from: the analysis revision and a setting.
type Key = (u64, u64);

/// The key of figures never computed (no revision is `u64::MAX`).
const NEVER: Key = (u64::MAX, u64::MAX);

impl Default for Derived {
    fn default() -> Self {
        Derived {
            analysis: Analysis {
                front: None,
                rear: None,
            },
            analysed: None,
            revision: 0,
            ride: (NEVER, Err(FiguresError::NotShown("Ride & roll"))),
            handling: (NEVER, Err(FiguresError::NotShown("Handling"))),
            kc: (NEVER, Err(FiguresError::NotShown("K&C rig"))),
            kc_pose: None,
            subframes: [None, None],
            subframe_builds: 0,
            gradients: None,
            rigs: [None, None],
        }
    }
}

impl Derived {
    /// Brings the figures up to date with `design` and the UI's settings; whether the
    /// analysis was recomputed.
    pub fn update(&mut self, design: &Design, ui: &UiState, presets: &[RidePreset]) -> bool {
        let settings = ui.analysis_settings();
        let fresh = match &self.analysed {
            Some((d, s)) => d == design && *s == settings,
            None => false,
        };
        if !fresh {
            self.analysis = Analysis::compute(design, &settings);
            self.analysed = Some((design.clone(), settings));
            // The ride and handling figures are now stale (kept until recomputed).
            self.revision += 1;
        }
        self.subframes(design);
        if ui.ride_window {
            self.ride(design, ui, presets);
        }
        if ui.handling_window {
            self.handling(design, ui);
        }
        if ui.kc_window {
            self.kc(design, ui);
            if ui.kc_pose_shown {
                self.kc_pose(design, ui);
            }
        }
        !fresh
    }

    /// The rigs of `position` for this revision, built now if stale.
    fn rigs(&mut self, design: &Design, position: AxlePosition) -> &Rigs {
        let revision = self.revision;
        let slot = &mut self.rigs[position as usize];
        if slot.as_ref().is_some_and(|(r, _)| *r != revision) {
            *slot = None;
        }
        let (_, rigs) = slot.get_or_insert_with(|| {
            (
                revision,
                Rigs {
                    compliant: KcAxle::from_design(design, position),
                    rigid: KcAxle::rigid(design, position),
                    rigid_subframe: design
                        .axle(position)
                        .is_some_and(AxleDesign::has_flexible_subframe)
                        .then(|| KcAxle::from_design(&design.with_rigid_subframes(), position)),
                },
            )
        });
        rigs
    }

    /// Each axle's flexible subframe report, recomputed where its key changed.
    fn subframes(&mut self, design: &Design) {
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let slot = &mut self.subframes[position as usize];
            let Some(key) = design.axle(position).and_then(subframe_key) else {
                *slot = None;
                continue;
            };
            if slot.as_ref().is_some_and(|(k, _)| *k == key) {
                continue;
            }
            let report = design
                .axle(position)
                .map_or(Err(SubframeError::NoAxle), subframe_report);
            *slot = Some((key, report));
            self.subframe_builds += 1;
        }
    }

    /// How many subframe reports have been computed.
    pub(crate) fn subframe_builds(&self) -> u64 {
        self.subframe_builds
    }

    /// An axle's flexible subframe report, where it has one.
    pub(crate) fn subframe_cached(
        &self,
        position: AxlePosition,
    ) -> Option<&Result<SubframeReport, SubframeError>> {
        self.subframes[position as usize].as_ref().map(|(_, r)| r)
    }

    /// The ride figures for the UI's choice among `presets`, computed now if stale.
    pub fn ride(
        &mut self,
        design: &Design,
        ui: &UiState,
        presets: &[RidePreset],
    ) -> &Result<RideFigures, FiguresError> {
        let key = (self.revision, ui.ride_preset as u64);
        if self.ride.0 != key {
            let preset = presets.get(ui.ride_preset).or(presets.first());
            self.ride = (key, ride_figures(design, &self.analysis, preset));
        }
        &self.ride.1
    }

    /// The handling report at the UI's speed, computed now if stale.
    pub fn handling(
        &mut self,
        design: &Design,
        ui: &UiState,
    ) -> &Result<HandlingReport, FiguresError> {
        let speed = ui.handling_speed_kph;
        let key = (self.revision, speed.to_bits());
        if self.handling.0 != key {
            // The rig's compliance from the shared rigs (one build per revision).
            let compliance = [AxlePosition::Front, AxlePosition::Rear].map(|p| {
                self.rigs(design, p)
                    .compliant
                    .as_ref()
                    .ok()
                    .and_then(crate::compliance::axle_compliance)
            });
            self.handling = (
                key,
                handling_report(design, &self.analysis, speed, compliance),
            );
        }
        &self.handling.1
    }

    /// The K&C figures of the table's axle and the window's test, computed now if stale.
    pub fn kc(&mut self, design: &Design, ui: &UiState) -> &Result<KcFigures, FiguresError> {
        let (position, test, which) = kc_choice(ui);
        let key = (self.revision, which);
        if self.kc.0 != key {
            let figures = kc_figures(self.rigs(design, position), position, test);
            self.kc = (key, figures);
        }
        &self.kc.1
    }

    /// The table's axle deflected on the rig at the window's load and exaggeration.
    fn kc_pose(&mut self, design: &Design, ui: &UiState) {
        let (position, test, which) = kc_choice(ui);
        let key = (
            self.revision,
            which,
            ui.kc_load.to_bits(),
            ui.kc_exaggeration.to_bits(),
        );
        if self.kc_pose.as_ref().is_some_and(|(k, _)| *k == key) {
            return;
        }
        let load = ui.kc_load.clamp(-1.0, 1.0) * test.default_range().to;
        let exaggeration = ui.kc_exaggeration.clamp(1.0, 100.0);
        self.kc_pose = self
            .rigs(design, position)
            .compliant
            .as_ref()
            .ok()
            .and_then(|rig| rig.posed_with_subframe_at(test, load, exaggeration).ok())
            .map(|(corners, attachments)| {
                // The frame's nodes follow its attachments (the condensation's recovery).
                let nodes = self.subframes[position as usize]
                    .as_ref()
                    .and_then(|(_, r)| r.as_ref().ok()?.frame.as_ref())
                    .filter(|_| !attachments.is_empty())
                    .map_or_else(Vec::new, |f| f.displaced_nodes(&attachments));
                (key, (position, corners, nodes))
            });
    }

    /// The gradients of `point` (its left twin for a right-side point) for every
    /// design-position metric and the RMS of the plotted curves, computed now if stale.
    pub fn gradients(&mut self, design: &Design, ui: &UiState, point: PointRef) {
        let motion = ui.motion.motion();
        let curves: Vec<(MetricId, Motion)> = ui
            .plots
            .iter()
            .filter(|m| crate::metric::exists_in(**m, motion))
            .map(|m| (*m, motion))
            .collect();
        let key = (self.revision, point, curves);
        if self.gradients.as_ref().is_some_and(|(k, _)| *k == key) {
            return;
        }
        let settings = ui.analysis_settings();
        let result = point_gradients(
            design,
            &self.analysis,
            &settings,
            point.axle,
            point.point,
            &key.2,
        );
        self.gradients = Some((key, result));
    }

    /// The gradients, if computed for the current design.
    pub(crate) fn gradients_cached(&self) -> Option<&Result<PointGradients, GradientError>> {
        self.gradients
            .as_ref()
            .filter(|((revision, ..), _)| *revision == self.revision)
            .map(|(_, g)| g)
    }

    /// The design revision everything here was computed for.
    pub(crate) fn revision(&self) -> u64 {
        self.revision
    }

    /// The deflected corners, if computed for the current design.
    pub(crate) fn kc_pose_cached(&self) -> Option<(AxlePosition, &[PosedCorner; 2])> {
        self.kc_pose
            .as_ref()
            .filter(|((revision, ..), _)| *revision == self.revision)
            .map(|(_, (position, corners, _))| (*position, corners))
    }

    /// The deflected subframe's frame nodes (exaggerated), if computed for the current design.
    pub(crate) fn kc_subframe_cached(&self) -> Option<&[DVec3]> {
        self.kc_pose
            .as_ref()
            .filter(|((revision, ..), _)| *revision == self.revision)
            .map(|(_, (_, _, subframe))| subframe.as_slice())
            .filter(|s| !s.is_empty())
    }

    /// The K&C figures, if computed for the current design.
    pub(crate) fn kc_cached(&self) -> Option<&Result<KcFigures, FiguresError>> {
        let ((revision, _), figures) = &self.kc;
        (*revision == self.revision).then_some(figures)
    }

    /// The ride figures, if computed for the current design.
    pub(crate) fn ride_cached(&self) -> Option<&Result<RideFigures, FiguresError>> {
        let ((revision, _), figures) = &self.ride;
        (*revision == self.revision).then_some(figures)
    }

    /// The handling report, if computed for the current design.
    pub(crate) fn handling_cached(&self) -> Option<&Result<HandlingReport, FiguresError>> {
        let ((revision, _), report) = &self.handling;
        (*revision == self.revision).then_some(report)
    }
}

/// The ride and roll figures of a design, the checks against `preset`, the mass data, and the
/// set-up the preset asks for; or what the design lacks.
fn ride_figures(
    design: &Design,
    analysis: &Analysis,
    preset: Option<&RidePreset>,
) -> Result<RideFigures, FiguresError> {
    let preset = preset.ok_or(FiguresError::NoRidePreset)?;
    let (mass, elastics, geometry) =
        crate::analysis::ride_inputs(design, analysis).map_err(ReportError::from)?;
    let elastics = [&elastics[0], &elastics[1]];
    let geometry = [&geometry[0], &geometry[1]];
    let report = ride_report(&mass, elastics, geometry).map_err(ReportError::from)?;
    Ok(RideFigures {
        checks: olley_checks(&report, &mass, preset),
        setup: apply_preset(&mass, elastics, geometry, preset),
        report,
        mass,
    })
}

/// The K&C window's axle and test, and a number for the pair (for the caches' keys).
fn kc_choice(ui: &UiState) -> (AxlePosition, KcTest, u64) {
    let position = ui.table_axle.position();
    let test = ui.kc_test.test();
    let index = KcTest::ALL.iter().position(|t| *t == test).unwrap_or(0) as u64;
    (
        position,
        test,
        index * 2 + u64::from(position == AxlePosition::Rear),
    )
}

/// A rig test of one axle with bushings and all-rigid, and its gradients.
fn kc_figures(
    rigs: &Rigs,
    position: AxlePosition,
    test: KcTest,
) -> Result<KcFigures, FiguresError> {
    let range = test.default_range();
    let run = |axle: &KcAxle| {
        axle.run(test, &range)
            .map_err(|e| FiguresError::Kc(KcError::Geometry(e.to_string())))
    };
    let compliant = rigs
        .compliant
        .as_ref()
        .map_err(|e| FiguresError::Kc(e.clone()))?;
    let rigid = rigs
        .rigid
        .as_ref()
        .map_err(|e| FiguresError::Kc(e.clone()))?;
    let rigid_subframe = match &rigs.rigid_subframe {
        Some(Ok(axle)) => Some((run(axle)?, gradients_between(axle, rigid))),
        Some(Err(e)) => return Err(FiguresError::Kc(e.clone())),
        None => None,
    };
    Ok(KcFigures {
        position,
        test,
        compliant: run(compliant)?,
        rigid: run(rigid)?,
        gradients: gradients_between(compliant, rigid),
        rigid_subframe,
    })
}

/// The handling report of a design at `speed_kph` (clamped to 1–500 km/h).
fn handling_report(
    design: &Design,
    analysis: &Analysis,
    speed_kph: f64,
    compliance: [Option<crate::compliance::AxleCompliance>; 2],
) -> Result<HandlingReport, FiguresError> {
    let speed = kph_to_mps(speed_kph.clamp(1.0, 500.0));
    let model = crate::analysis::handling_model_with(design, analysis, speed, compliance)
        .map_err(ReportError::from)?;
    Ok(model.report().map_err(ReportError::from)?)
}
