//! Everything the app shows, derived from a design: for each axle its bump, roll and steer
//! sweeps with every metric, and the pose at the current motion input. Pure and synchronous:
//! the app recomputes it whenever the design changes (every frame of a drag), so it must stay a
//! small part of a frame (see `benches/analysis.rs`).

use crate::kinematics::{
    AxleError, AxleModel, AxlePosition, Design, Motion, PoseError, SolveOptions, Sweep, SweepError,
    SweepRange, SweepSpec, SweepStep, TravelReference,
};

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
                from: -3f64.to_radians(),
                to: 3f64.to_radians(),
                step: 0.1f64.to_radians(),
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
    pub steer: Sweep,
    /// The pose the view shows, or why the mechanism cannot reach it.
    pub pose: Result<SweepStep, PoseError>,
}

impl AxleAnalysis {
    /// The sweep of a motion.
    pub fn sweep(&self, motion: Motion) -> &Sweep {
        match motion {
            Motion::Bump => &self.bump,
            Motion::Roll => &self.roll,
            Motion::Steer => &self.steer,
        }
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
                    for sweep in [&a.bump, &a.roll, &a.steer] {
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
    #[error(transparent)]
    Pose(#[from] PoseError),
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
            let step = model.solve_at(motion, value, TravelReference::WheelCentre, &options)?;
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
    let steer = sweep(Motion::Steer, settings.steer)?;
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
            assert_eq!(front.sweep(Motion::Roll).steps.len(), 61);
            assert!(front.pose.is_ok());
        }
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
