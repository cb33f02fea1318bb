//! Everything the app shows, derived from a design: for each axle its bump, roll and steer
//! sweeps with every metric, and the pose at the current motion input. Pure and synchronous:
//! the app recomputes it whenever the design changes (every frame of a drag), so it must stay a
//! small part of a frame (see `benches/sweep.rs`, `full_update`).

use crate::kinematics::{
    AxleError, AxleModel, AxlePosition, Design, Motion, PoseError, SolveOptions, Sweep, SweepError,
    SweepRange, SweepSpec, SweepStep, TravelReference,
};
use crate::units::deg_to_rad;

/// The ranges swept (SI: m, rad) and the pose shown.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalysisSettings {
    pub bump: SweepRange,
    pub roll: SweepRange,
    pub steer: SweepRange,
    pub reference: TravelReference,
    /// The motion and input the 3D view is posed at.
    pub pose: (Motion, f64),
}

impl Default for AnalysisSettings {
    fn default() -> Self {
        AnalysisSettings {
            bump: SweepRange {
                from: -0.08,
                to: 0.08,
                step: 0.002,
            },
            roll: SweepRange {
                from: deg_to_rad(-3.0),
                to: deg_to_rad(3.0),
                step: deg_to_rad(0.1),
            },
            steer: SweepRange {
                from: -0.04,
                to: 0.04,
                step: 0.001,
            },
            reference: TravelReference::WheelCentre,
            pose: (Motion::Bump, 0.0),
        }
    }
}

/// One axle's results.
#[derive(Clone, Debug, PartialEq)]
pub struct AxleAnalysis {
    pub model: AxleModel,
    pub bump: Sweep,
    pub roll: Sweep,
    /// The rack sweep; `None` for a rear axle, which has no steering (its toe links are held).
    pub steer: Option<Sweep>,
    /// The pose the view shows, or why the mechanism cannot reach it.
    pub pose: Result<SweepStep, PoseError>,
}

impl AxleAnalysis {
    /// The sweep of a motion; `None` for a steer sweep of an axle that does not steer.
    pub fn sweep(&self, motion: Motion) -> Option<&Sweep> {
        match motion {
            Motion::Bump => Some(&self.bump),
            Motion::Roll => Some(&self.roll),
            Motion::Steer => self.steer.as_ref(),
        }
    }

    /// The sweeps that were computed.
    pub fn sweeps(&self) -> impl Iterator<Item = &Sweep> {
        [Some(&self.bump), Some(&self.roll), self.steer.as_ref()]
            .into_iter()
            .flatten()
    }
}

/// Why an axle has no results at all.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    #[error(transparent)]
    Axle(#[from] AxleError),
    #[error("{axle} axle: {source}")]
    Sweep {
        axle: &'static str,
        #[source]
        source: SweepError,
    },
}

/// Results for every axle of a design.
#[derive(Clone, Debug, PartialEq)]
pub struct Analysis {
    pub front: Option<Result<AxleAnalysis, AnalysisError>>,
    pub rear: Option<Result<AxleAnalysis, AnalysisError>>,
}

impl Analysis {
    /// Solves every axle of `design` (rack travel poses the front axle only).
    pub fn compute(design: &Design, settings: &AnalysisSettings) -> Analysis {
        let axle = |position| {
            design
                .axle(position)
                .map(|a| analyse(design, position, a, settings))
        };
        Analysis {
            front: axle(AxlePosition::Front),
            rear: axle(AxlePosition::Rear),
        }
    }

    /// The results of one axle, if it exists and could be solved.
    pub fn axle(&self, position: AxlePosition) -> Option<&AxleAnalysis> {
        match position {
            AxlePosition::Front => self.front.as_ref(),
            AxlePosition::Rear => self.rear.as_ref(),
        }
        .and_then(|r| r.as_ref().ok())
    }

    /// Every problem, as messages for the status line: axles that cannot be built, sweeps that
    /// stop short, a pose that cannot be reached.
    pub fn problems(&self) -> Vec<String> {
        let mut out = Vec::new();
        for (name, axle) in [("front", &self.front), ("rear", &self.rear)] {
            match axle {
                None => {}
                Some(Err(e)) => out.push(e.to_string()),
                Some(Ok(a)) => {
                    for sweep in a.sweeps() {
                        for f in &sweep.failures {
                            out.push(format!("{name} axle: {f}"));
                        }
                    }
                    if let Err(e) = &a.pose {
                        out.push(format!("{name} axle pose: {e}"));
                    }
                }
            }
        }
        out
    }
}

/// Why axles could not be posed for a picture.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PoseAxlesError {
    #[error("the design has no {0} axle")]
    NoAxle(&'static str),
    #[error(transparent)]
    Axle(#[from] AxleError),
    #[error("{axle} axle: {source}")]
    Pose {
        axle: &'static str,
        #[source]
        source: PoseError,
    },
}

/// Builds and poses each requested axle: travel and roll move every axle, rack travel only the
/// front one (the rear stays at its design position). What `render` and the image tests draw.
///
/// # Errors
/// [`PoseAxlesError`] when an axle is missing, cannot be built or cannot reach the pose.
pub fn pose_axles(
    design: &Design,
    positions: &[AxlePosition],
    motion: Motion,
    value: f64,
) -> Result<Vec<(AxleModel, SweepStep)>, PoseAxlesError> {
    let options = SolveOptions::default();
    positions
        .iter()
        .map(|&position| {
            let axle = design
                .axle(position)
                .ok_or(PoseAxlesError::NoAxle(position.name()))?;
            let model = AxleModel::from_design(design, position, axle)?;
            let value = if motion == Motion::Steer && position == AxlePosition::Rear {
                0.0
            } else {
                value
            };
            let step = model
                .solve_at(motion, value, TravelReference::WheelCentre, &options)
                .map_err(|source| PoseAxlesError::Pose {
                    axle: position.name(),
                    source,
                })?;
            Ok((model, step))
        })
        .collect()
}

fn analyse(
    design: &Design,
    position: AxlePosition,
    axle: &crate::kinematics::AxleDesign,
    settings: &AnalysisSettings,
) -> Result<AxleAnalysis, AnalysisError> {
    let options = SolveOptions::default();
    let model = AxleModel::from_design(design, position, axle)?;
    let sweep = |motion, range| {
        model
            .sweep(
                &SweepSpec {
                    motion,
                    range,
                    reference: settings.reference,
                },
                &options,
            )
            .map_err(|source| AnalysisError::Sweep {
                axle: position.name(),
                source,
            })
    };
    let bump = sweep(Motion::Bump, settings.bump)?;
    let roll = sweep(Motion::Roll, settings.roll)?;
    let steer = match position {
        AxlePosition::Front => Some(sweep(Motion::Steer, settings.steer)?),
        AxlePosition::Rear => None,
    };
    let (motion, value) = settings.pose;
    let value = if motion == Motion::Steer && position == AxlePosition::Rear {
        0.0
    } else {
        value
    };
    let pose = model.solve_at(motion, value, settings.reference, &options);
    Ok(AxleAnalysis {
        model,
        bump,
        roll,
        steer,
        pose,
    })
}

/// The ride report of a design (its springs, bars and dampers through the kinematics; no
/// preset's checks): what `ride.*` figures read.
///
/// # Errors
/// Why the ride model cannot be built (no mass, no springs…).
pub fn ride_report(
    design: &Design,
    analysis: &Analysis,
) -> Result<crate::ride::RideReport, ReportError> {
    ride_report_and_mass(design, analysis).map(|(report, _)| report)
}

/// [`ride_report`] and the mass data it was computed from (what a preset's checks take).
///
/// # Errors
/// As [`ride_report`].
pub fn ride_report_and_mass(
    design: &Design,
    analysis: &Analysis,
) -> Result<(crate::ride::RideReport, crate::ride::MassData), ReportError> {
    let (mass, elastics, geometry) = ride_inputs(design, analysis)?;
    let report = crate::ride::ride_report(
        &mass,
        [&elastics[0], &elastics[1]],
        [&geometry[0], &geometry[1]],
    )?;
    Ok((report, mass))
}

/// The handling report at the design's speed (100 km/h when it gives none): what
/// `handling.*` figures read.
///
/// # Errors
/// Why the handling model cannot be built.
pub fn handling_report(
    design: &Design,
    analysis: &Analysis,
) -> Result<crate::handling::HandlingReport, ReportError> {
    let speed = design
        .vehicle
        .handling
        .map_or(crate::units::kph_to_mps(100.0), |h| h.speed);
    Ok(handling_model(design, analysis, speed)?.report()?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_axle_of_every_preset_is_analysed_without_problems() {
        for (name, text) in crate::io::presets::PRESETS {
            let design = crate::io::parse_design(text).expect("preset");
            let analysis = Analysis::compute(&design, &AnalysisSettings::default());
            assert!(
                analysis.problems().is_empty(),
                "{name}: {:?}",
                analysis.problems()
            );
            let front = analysis.axle(AxlePosition::Front).expect("front");
            assert_eq!(front.bump.steps.len(), 81);
            assert_eq!(front.roll.steps.len(), 61);
            assert!(front.pose.is_ok());
        }
    }

    #[test]
    fn the_handling_model_uses_the_whole_cars_mass_and_cg() {
        // The saloon: 1400 kg sprung at X = −1260 mm, 2 × 45 kg unsprung at the front axle
        // (X = 0), 2 × 50 kg at the rear (X = −2800 mm): the car's CG by moments, by hand.
        let design = crate::io::presets::default_design().expect("default");
        let analysis = Analysis::compute(&design, &AnalysisSettings::default());
        let model = handling_model(&design, &analysis, 100.0 / 3.6).expect("model");
        let mass = 1400.0 + 2.0 * 45.0 + 2.0 * 50.0;
        let x_cg = (1400.0 * -1.260 + 90.0 * 0.0 + 100.0 * -2.800) / mass;
        assert!((model.mass - mass).abs() < 1e-9, "mass {}", model.mass);
        assert!(
            (model.a - -x_cg).abs() < 1e-12,
            "a {} vs {}",
            model.a,
            -x_cg
        );
        assert!(
            (model.a + model.b - 2.8).abs() < 1e-12,
            "a + b is the wheelbase"
        );
        assert!((model.sprung_mass - 1400.0).abs() < 1e-9);
    }

    #[test]
    fn an_unreachable_pose_is_reported_and_the_sweeps_are_kept() {
        let design = crate::io::presets::default_design().expect("default");
        let settings = AnalysisSettings {
            pose: (Motion::Steer, 0.2),
            ..AnalysisSettings::default()
        };
        let analysis = Analysis::compute(&design, &settings);
        let front = analysis.axle(AxlePosition::Front).expect("front");
        assert!(front.pose.is_err());
        assert_eq!(front.bump.steps.len(), 81);
        let problems = analysis.problems();
        assert!(
            problems
                .iter()
                .any(|p| p.contains("front axle pose") && p.contains("tie rod")),
            "{problems:?}"
        );
    }
}

/// Why a design's ride or handling report cannot be computed: what the design lacks, or why
/// the model built from it has no answer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ReportError {
    #[error(transparent)]
    RideInputs(#[from] RideInputError),
    #[error(transparent)]
    Ride(#[from] crate::ride::RideError),
    #[error(transparent)]
    HandlingInputs(#[from] HandlingInputError),
    #[error(transparent)]
    Handling(#[from] crate::handling::HandlingError),
}

/// Why the ride and roll figures cannot be computed for a design.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RideInputError {
    #[error(
        "the design has no mass data: add mass_kg, cg_x_mm and pitch_gyradius_mm (or pitch_inertia_kg_m2) to [vehicle]"
    )]
    NoMass,
    #[error("the design needs both a front and a rear axle for ride and roll")]
    OneAxle,
    #[error("the {0} axle has no elastic data: add unsprung_mass_kg and a [{0}.spring] table")]
    NoElastics(&'static str),
    #[error("the {0} axle has no spring: add a [{0}.spring] table")]
    NoSpring(&'static str),
    #[error("the {axle} axle could not be solved at its design position: {message}")]
    Geometry { axle: &'static str, message: String },
    #[error(
        "the {0} axle has no spring points, so no motion ratio: add spring_lower and spring_upper, or give wheel_rate_n_per_mm"
    )]
    NoMotionRatio(&'static str),
}

/// The inputs of [`crate::ride::ride_report`] for a design: its mass and elastic data, and its
/// geometry at the design position (motion ratios, kinematic roll-centre heights, tracks, wheel
/// centre heights) from the analysis.
///
/// # Errors
/// [`RideInputError`] naming what the design lacks.
pub fn ride_inputs(
    design: &Design,
    analysis: &Analysis,
) -> Result<
    (
        crate::ride::MassData,
        [crate::ride::AxleElastics; 2],
        [crate::ride::AxleGeometry; 2],
    ),
    RideInputError,
> {
    use crate::ride::MassData;
    let mass = design.vehicle.mass.ok_or(RideInputError::NoMass)?;
    let mass_data = MassData {
        mass: mass.mass,
        cg_x: mass.cg_x,
        cg_height: design.vehicle.cg_height,
        pitch_inertia: mass.pitch_inertia(),
        wheelbase: design.vehicle.wheelbase,
    };
    let [front, rear] =
        [AxlePosition::Front, AxlePosition::Rear].map(|p| axle_ride_inputs(design, analysis, p));
    let ((fe, fg), (re, rg)) = (front?, rear?);
    Ok((mass_data, [fe, re], [fg, rg]))
}

/// One axle's ride inputs (see [`ride_inputs`]): its elastics and its geometry at the design
/// position.
fn axle_ride_inputs(
    design: &Design,
    analysis: &Analysis,
    position: AxlePosition,
) -> Result<(crate::ride::AxleElastics, crate::ride::AxleGeometry), RideInputError> {
    use crate::kinematics::SpringSpec;
    use crate::kinematics::{Undefined, corner_metrics::bar_linkage};
    use crate::ride::{AntiRollBar, AxleElastics, AxleGeometry, HeaveSpring, SpringRate};
    let name = position.name();
    let axle = design.axle(position).ok_or(RideInputError::OneAxle)?;
    let e = axle.elastics.ok_or(RideInputError::NoElastics(name))?;
    let spring = match e.spring.ok_or(RideInputError::NoSpring(name))? {
        SpringSpec::AtSpring(k) => SpringRate::AtSpring(k),
        SpringSpec::AtWheel(k) => SpringRate::AtWheel(k),
        SpringSpec::TorsionBar(k) => SpringRate::TorsionBar(k),
    };
    let solved = analysis
        .axle(position)
        .ok_or_else(|| RideInputError::Geometry {
            axle: name,
            message: analysis.problems().first().cloned().unwrap_or_default(),
        })?;
    let step = solved
        .bump
        .design_step()
        .ok_or_else(|| RideInputError::Geometry {
            axle: name,
            message: "no design-position step".into(),
        })?;
    let m = &step.metrics;
    let geometry_error = |what: &str, u: Undefined| RideInputError::Geometry {
        axle: name,
        message: format!("{what}: {u}"),
    };
    // The bar's lever and motion ratio: as given, or from its points' kinematics.
    let arb = e
        .arb
        .map(|arb| -> Result<AntiRollBar, RideInputError> {
            let linkage = bar_linkage(&arb, solved.model.left(), &m.left)
                .map_err(|u| geometry_error("anti-roll bar", u))?;
            Ok(AntiRollBar {
                torsional_rate: arb.bar.torsional_rate(),
                lever_arm: linkage.lever_arm,
                motion_ratio: linkage.motion_ratio,
            })
        })
        .transpose()?;
    let heave = e
        .heave_rate
        .map(|rate| -> Result<HeaveSpring, RideInputError> {
            Ok(HeaveSpring {
                rate,
                motion_ratio: m
                    .axle
                    .heave_motion_ratio
                    .map_err(|u| geometry_error("heave spring", u))?,
            })
        })
        .transpose()?;
    let elastics = AxleElastics {
        unsprung_mass: e.unsprung_mass,
        tyre_rate: e.tyre_rate,
        spring,
        arb,
        heave,
        damper_rate: e.damper.map(|d| d.rate),
    };
    let spring_mr = match (m.left.spring_motion_ratio, spring) {
        // The bar twists with the rocker: its ratio is the rocker's rate (rad/m).
        (_, SpringRate::TorsionBar(_)) => m
            .left
            .actuation
            .rocker
            .map_err(|u| geometry_error("torsion bar", u))?
            .rate
            .abs(),
        (Ok(mr), _) => mr,
        (Err(_), SpringRate::AtWheel(_)) => 1.0,
        (Err(_), SpringRate::AtSpring(_)) => return Err(RideInputError::NoMotionRatio(name)),
    };
    let geometry = AxleGeometry {
        spring_motion_ratio: spring_mr,
        damper_motion_ratio: m.left.damper_motion_ratio.ok(),
        roll_centre_height: m.axle.roll_centre_z.map_err(|u| RideInputError::Geometry {
            axle: name,
            message: format!("roll centre: {u}"),
        })?,
        track: solved.model.static_track(),
        wheel_centre_height: m.left.wheel_center.z - m.left.contact_patch.z,
    };
    Ok((elastics, geometry))
}

/// Why the handling model cannot be built for a design.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HandlingInputError {
    #[error(
        "the design has no [handling] table: add speed_kph, steering_ratio, yaw_inertia_kg_m2 and the tyres' cornering stiffnesses"
    )]
    NoHandling,
    #[error(transparent)]
    Ride(#[from] RideInputError),
    #[error("{0}")]
    RideReport(#[from] crate::ride::RideError),
    #[error("the {0} axle's roll sweep has no design-position step")]
    NoRollStep(&'static str),
}

/// The handling model of a design at `speed` (m/s): roll steer and roll camber from the roll
/// sweep's twist at the design position, roll stiffness, damping and roll arm from the ride
/// module, tyre data from `[handling]`.
///
/// Roll steer of an axle (rad per rad of roll): with z_L = −(t/2)φ, z_R = +(t/2)φ and steer
/// angles −Δtoe_L, +Δtoe_R, ε = (t/4)(bump steer_L + bump steer_R). Camber force per rad of roll:
/// each tyre's inclination to the ground is its body camber change plus the body roll, so
/// G = C_γ (dγ_L/dφ − dγ_R/dφ − 2) = C_γ (−(t/2)(camber gain_L + camber gain_R) − 2).
/// Load sensitivity: C = C_0 (1 − s (ΔF_z / F_z)²) with ΔF_z the axle's lateral load transfer at
/// 0.4 g and F_z the static wheel load; steer compliance D: C / (1 + C D).
///
/// # Errors
/// [`HandlingInputError`] naming what the design lacks.
pub fn handling_model(
    design: &Design,
    analysis: &Analysis,
    speed: f64,
) -> Result<crate::handling::HandlingModel, HandlingInputError> {
    let compliance = [AxlePosition::Front, AxlePosition::Rear].map(|p| {
        crate::compliance::handling_compliance(design, p)
            .ok()
            .flatten()
    });
    handling_model_with(design, analysis, speed, compliance)
}

/// The handling model with every axle's joints ideal: the kinematic figures only (the
/// `[handling]` steer compliance, the ride module's roll rates).
///
/// # Errors
/// As [`handling_model`].
pub fn rigid_handling_model(
    design: &Design,
    analysis: &Analysis,
    speed: f64,
) -> Result<crate::handling::HandlingModel, HandlingInputError> {
    handling_model_with(design, analysis, speed, [None, None])
}

/// An axle's effective cornering stiffness (both tyres, N/rad): the tyres' own, reduced by
/// load sensitivity at 0.4 g of the axle's load transfer, in series with its steer compliance
/// (the design's `[handling]` value where given, else the K&C rig's) and, with the rig, its
/// compliance camber through the camber stiffness.
fn axle_cornering_stiffness(
    h: &crate::kinematics::HandlingSetup,
    position: AxlePosition,
    ride: &crate::ride::AxleRide,
    unsprung_mass: f64,
    kc: Option<crate::compliance::AxleCompliance>,
) -> f64 {
    let static_load = (ride.corner_sprung_mass + unsprung_mass) * crate::ride::G;
    let transfer = 0.4 * ride.load_transfer();
    let (c0, compliance) = match position {
        AxlePosition::Front => (2.0 * h.front_cornering_stiffness, h.front_steer_compliance),
        AxlePosition::Rear => (2.0 * h.rear_cornering_stiffness, h.rear_steer_compliance),
    };
    let loaded = c0 * (1.0 - h.load_sensitivity * (transfer / static_load).powi(2)).max(0.05);
    match kc {
        Some(kc) => {
            let steer = if compliance != 0.0 {
                compliance
            } else {
                kc.steer
            };
            loaded / (1.0 + loaded * steer - 2.0 * h.camber_stiffness * kc.camber)
        }
        None => loaded / (1.0 + loaded * compliance),
    }
}

/// The handling model with each axle's K&C figures where given. A compliant axle's effective
/// cornering stiffness, from F = C₀(α − e F) + C_γ γ with γ = k F per tyre pair,
///
/// ```text
/// C = C₀ / (1 + C₀ e − 2 C_γ k)
/// ```
/// (C₀ both tyres, C_γ per tyre, e the steer and k the camber per axle force); the design's
/// `[handling]` steer compliance, when not zero, overrides the rig's e. Its roll stiffness
/// replaces the ride module's springs and bar.
pub fn handling_model_with(
    design: &Design,
    analysis: &Analysis,
    speed: f64,
    compliance: [Option<crate::compliance::AxleCompliance>; 2],
) -> Result<crate::handling::HandlingModel, HandlingInputError> {
    use crate::handling::{AxleHandling, HandlingModel};
    let h = design
        .vehicle
        .handling
        .ok_or(HandlingInputError::NoHandling)?;
    let (mass, elastics, geometry) = ride_inputs(design, analysis)?;
    let report = crate::ride::ride_report(
        &mass,
        [&elastics[0], &elastics[1]],
        [&geometry[0], &geometry[1]],
    )?;
    let sprung = mass.mass;
    let (unsprung_front, unsprung_rear) = (
        2.0 * elastics[0].unsprung_mass,
        2.0 * elastics[1].unsprung_mass,
    );
    let total = sprung + unsprung_front + unsprung_rear;
    // a, b from the whole car's CG, as the total mass in the lateral and yaw equations needs:
    // x_cg = (m_s x_s + m_u,f · 0 + m_u,r · (−L)) / m (vehicle frame, front axle at X = 0).
    let a = -(sprung * mass.cg_x - unsprung_rear * mass.wheelbase) / total;
    let b = mass.wheelbase - a;
    let roll_inertia = design
        .vehicle
        .mass
        .and_then(|m| m.roll_inertia)
        .unwrap_or(0.0)
        + sprung * report.roll_arm.powi(2);
    let compliance_of = compliance;
    let mut damping = 0.0;
    let mut axles = Vec::with_capacity(2);
    for (k, position) in [AxlePosition::Front, AxlePosition::Rear]
        .into_iter()
        .enumerate()
    {
        let solved = analysis
            .axle(position)
            .ok_or(HandlingInputError::NoRollStep(position.name()))?;
        let step = solved
            .roll
            .design_step()
            .ok_or(HandlingInputError::NoRollStep(position.name()))?;
        let t = geometry[k].track;
        let (l, r) = (&step.metrics.left, &step.metrics.right);
        let roll_steer = t / 4.0 * (l.bump_steer + r.bump_steer);
        let roll_camber_force =
            h.camber_stiffness * (-(t / 2.0) * (l.camber_gain + r.camber_gain) - 2.0);
        let ride = if k == 0 { &report.front } else { &report.rear };
        let cornering_stiffness = axle_cornering_stiffness(
            &h,
            position,
            ride,
            elastics[k].unsprung_mass,
            compliance_of[k],
        );
        if let (Some(c), Some(mr)) = (elastics[k].damper_rate, geometry[k].damper_motion_ratio) {
            damping += c * mr * mr * t * t / 2.0;
        }
        axles.push(AxleHandling {
            cornering_stiffness,
            roll_steer,
            roll_camber_force,
        });
    }
    Ok(HandlingModel {
        speed,
        mass: total,
        sprung_mass: sprung,
        roll_arm: report.roll_arm,
        a,
        b,
        yaw_inertia: h.yaw_inertia,
        roll_inertia,
        product_inertia: h.roll_yaw_product,
        roll_stiffness: [&report.front, &report.rear]
            .iter()
            .zip(compliance_of)
            .map(|(ride, kc)| kc.map_or(ride.roll_rate(), |kc| kc.roll_stiffness))
            .sum(),
        roll_damping: damping,
        steering_ratio: h.steering_ratio,
        front: axles[0],
        rear: axles[1],
    })
}

/// Why the ride figures or the handling report of a design are not there.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FiguresError {
    #[error(transparent)]
    Report(#[from] ReportError),
    #[error("no ride preset is available")]
    NoRidePreset,
    #[error(transparent)]
    Kc(#[from] crate::compliance::KcError),
    /// Not computed: the window that shows them is closed.
    #[error("the {0} window is closed")]
    NotShown(&'static str),
    #[error("no baseline is set")]
    NoBaseline,
}

/// The subframes of `design`'s axles at `positions` as tubes (ends, diameter; vehicle frame,
/// m) at the design position, for a drawing ([`crate::compliance::frame::drawn_frame`]).
pub fn subframe_tubes(
    design: &Design,
    positions: &[AxlePosition],
) -> Vec<(glam::DVec3, glam::DVec3, f64)> {
    positions
        .iter()
        .filter_map(|p| design.axle(*p))
        .flat_map(crate::compliance::frame::drawn_frame)
        .collect()
}

/// The bushings of `design`'s axles at `positions` (where, and their local x axes), for a
/// drawing ([`crate::compliance::bushing_marks`]).
pub fn bushing_marks(
    design: &Design,
    positions: &[AxlePosition],
) -> Vec<(glam::DVec3, glam::DVec3)> {
    positions
        .iter()
        .filter_map(|p| design.axle(*p))
        .flat_map(crate::compliance::bushing_marks)
        .collect()
}
