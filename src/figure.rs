//! The one registry of figures: every single number the ride, handling and K&C analyses
//! report, named as `ride.front.ride_frequency_hz`, `handling.at_0_5_hz.yaw_rate_gain_per_s`
//! or `kc.rear.compliance_steer_deg_per_kn`. Each family's table lives beside the typed result
//! it reads ([`RideFigure`] and [`AxleRideFigure`] in `ride`, [`HandlingFigure`] in
//! `handling`, [`KcFigure`] in `compliance`), with its key, edge unit, label and accessor; a
//! [`Figure`] joins them under one dotted path. The JSON writers, the K&C table, the workbook,
//! the report and the studies index it; a path is parsed only where it comes from outside (a
//! study file).

use crate::analysis::ReportError;
use crate::compliance::{KcError, KcFigure, KcGradient};
use crate::handling::{HandlingFigure, HandlingReport};
use crate::kinematics::AxlePosition;
use crate::ride::{AxleRideFigure, RideFigure, RideReport};
use crate::units::Unit;
use crate::vehicle::{ModelError, SimulationFigure, SimulationReport, StopReason};

/// A figure of a design's reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Figure {
    /// `ride.KEY`: the car's ride and roll.
    Ride(RideFigure),
    /// `ride.front.KEY`, `ride.rear.KEY`: an axle's.
    RideAxle(AxlePosition, AxleRideFigure),
    /// `handling.KEY` (the 0.5 Hz indices `handling.at_0_5_hz.KEY`).
    Handling(HandlingFigure),
    /// `kc.front.KEY`, `kc.rear.KEY`: an axle's K&C gradient (the compliant value).
    Kc(AxlePosition, KcFigure),
    /// `simulation.KEY` (`simulation.at_0_5_hz.KEY`, …): a full-vehicle manoeuvre's, the one
    /// the study's `[simulation]` table (or the app's Manoeuvre window) sets.
    Simulation(SimulationFigure),
}

/// The reports a figure is read from, each computed once where it is first asked for (or why
/// it could not be); `None` where it was not computed.
pub struct Reports<'a> {
    pub ride: Option<&'a Result<RideReport, ReportError>>,
    pub handling: Option<&'a Result<HandlingReport, ReportError>>,
    /// Each axle's K&C summary (front, rear).
    pub kc: [Option<&'a Result<Vec<KcGradient>, KcError>>; 2],
    /// The manoeuvre's run: `Err(None)` where nothing says which manoeuvre.
    pub simulation: Option<&'a Result<SimulationReport, Option<ModelError>>>,
}

/// A figure path that names none, or why a figure has no value for a design. The messages
/// list what exists where a path went wrong.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FigureError {
    #[error("no `{key}` here; there are {known}")]
    NoSuchKey { key: String, known: String },
    #[error("kc.{rest}: write kc.front.<gradient> or kc.rear.<gradient>")]
    NoKcAxle { rest: String },
    #[error("kc.{rest}: no such gradient; there are {known}")]
    NoSuchGradient { rest: String, known: String },
    #[error("`{0}` is not a ride., handling., kc. or simulation. figure")]
    NoSuchGroup(String),
    #[error(transparent)]
    Report(#[from] ReportError),
    #[error(transparent)]
    Kc(#[from] KcError),
    #[error(transparent)]
    Simulation(#[from] ModelError),
    #[error("the study has no [simulation] table to say which manoeuvre")]
    NoManoeuvre,
    #[error("not computed")]
    NotComputed,
    #[error("undefined for this design (infinite or absent)")]
    Undefined,
    #[error("infinite for this design")]
    Infinite,
    #[error("the run stopped at {time:.2} s: {reason}")]
    Stopped { time: f64, reason: StopReason },
    #[error("not a figure of this manoeuvre")]
    NotOfManoeuvre,
}

/// The report behind an `Option<&Result<R, E>>` of [`Reports`], or why there is none.
fn report<R, E: Clone + Into<FigureError>>(slot: Option<&Result<R, E>>) -> Result<&R, FigureError> {
    match slot {
        Some(Ok(report)) => Ok(report),
        Some(Err(e)) => Err(e.clone().into()),
        None => Err(FigureError::NotComputed),
    }
}

impl Figure {
    /// Every figure of a design with the axles in `axles`, in report order.
    pub fn all(axles: &[AxlePosition]) -> Vec<Figure> {
        let mut out: Vec<Figure> = RideFigure::ALL.iter().map(|f| Figure::Ride(*f)).collect();
        for &a in axles {
            out.extend(AxleRideFigure::ALL.iter().map(|f| Figure::RideAxle(a, *f)));
        }
        out.extend(HandlingFigure::ALL.iter().map(|f| Figure::Handling(*f)));
        for &a in axles {
            out.extend(KcFigure::ALL.iter().map(|f| Figure::Kc(a, *f)));
        }
        out
    }

    /// Every simulation figure, in report order (what a study with a `[simulation]` reads).
    pub fn simulation() -> Vec<Figure> {
        SimulationFigure::ALL
            .iter()
            .map(|f| Figure::Simulation(*f))
            .collect()
    }

    /// The dotted path (`ride.front.ride_frequency_hz`).
    pub fn path(self) -> String {
        match self {
            Figure::Ride(f) => format!("ride.{}", f.key()),
            Figure::RideAxle(a, f) => format!("ride.{}.{}", a.name(), f.key()),
            Figure::Handling(f) => format!("handling.{}", f.key()),
            Figure::Kc(a, f) => format!("kc.{}.{}", a.name(), f.key()),
            Figure::Simulation(f) => format!("simulation.{}", f.key()),
        }
    }

    /// The edge unit.
    pub fn unit(self) -> Unit {
        match self {
            Figure::Ride(f) => f.unit(),
            Figure::RideAxle(_, f) => f.unit(),
            Figure::Handling(f) => f.unit(),
            Figure::Kc(_, f) => f.unit(),
            Figure::Simulation(f) => f.unit(),
        }
    }

    /// The name people read (`front ride frequency`).
    pub fn label(self) -> String {
        match self {
            Figure::Ride(f) => f.label().to_owned(),
            Figure::RideAxle(a, f) => format!("{} {}", a.name(), f.label()),
            Figure::Handling(f) => f.label().to_owned(),
            Figure::Kc(a, f) => format!("{} {}", a.name(), f.label()),
            Figure::Simulation(f) => f.label().to_owned(),
        }
    }

    /// The figure a dotted path names.
    ///
    /// # Errors
    /// A path that names none, with what there is at the level where it went wrong.
    pub fn parse(path: &str) -> Result<Figure, FigureError> {
        let axle = |name: &str| match name {
            "front" => Some(AxlePosition::Front),
            "rear" => Some(AxlePosition::Rear),
            _ => None,
        };
        let (root, rest) = path.split_once('.').unwrap_or((path, ""));
        let listing =
            |keys: &mut dyn Iterator<Item = &'static str>| keys.collect::<Vec<_>>().join(", ");
        match root {
            "ride" => {
                if let Some(f) = RideFigure::from_key(rest) {
                    return Ok(Figure::Ride(f));
                }
                let axle_figure = rest.split_once('.').and_then(|(a, k)| Some((axle(a)?, k)));
                match axle_figure {
                    Some((a, key)) => AxleRideFigure::from_key(key)
                        .map(|f| Figure::RideAxle(a, f))
                        .ok_or_else(|| FigureError::NoSuchKey {
                            key: key.to_owned(),
                            known: listing(&mut AxleRideFigure::ALL.iter().map(|f| f.key())),
                        }),
                    None => Err(FigureError::NoSuchKey {
                        key: rest.to_owned(),
                        known: listing(
                            &mut RideFigure::ALL
                                .iter()
                                .map(|f| f.key())
                                .chain(["front", "rear"]),
                        ),
                    }),
                }
            }
            "handling" => HandlingFigure::from_key(rest)
                .map(Figure::Handling)
                .ok_or_else(|| FigureError::NoSuchKey {
                    key: rest.to_owned(),
                    known: listing(&mut HandlingFigure::ALL.iter().map(|f| f.key())),
                }),
            "kc" => {
                let Some((a, key)) = rest.split_once('.').and_then(|(a, k)| Some((axle(a)?, k)))
                else {
                    return Err(FigureError::NoKcAxle {
                        rest: rest.to_owned(),
                    });
                };
                KcFigure::from_key(key)
                    .map(|f| Figure::Kc(a, f))
                    .ok_or_else(|| FigureError::NoSuchGradient {
                        rest: rest.to_owned(),
                        known: listing(&mut KcFigure::ALL.iter().map(|f| f.key())),
                    })
            }
            "simulation" => SimulationFigure::from_key(rest)
                .map(Figure::Simulation)
                .ok_or_else(|| FigureError::NoSuchKey {
                    key: rest.to_owned(),
                    known: listing(&mut SimulationFigure::ALL.iter().map(|f| f.key())),
                }),
            _ => Err(FigureError::NoSuchGroup(path.to_owned())),
        }
    }

    /// Which report the figure is read from.
    pub fn source(self) -> Source {
        match self {
            Figure::Ride(_) | Figure::RideAxle(..) => Source::Ride,
            Figure::Handling(_) => Source::Handling,
            Figure::Kc(a, _) => Source::Kc(a),
            Figure::Simulation(_) => Source::Simulation,
        }
    }

    /// The value (edge unit) from the reports.
    ///
    /// # Errors
    /// Why the report is missing, or that the figure is undefined for this design (infinite
    /// or absent).
    pub fn value(self, reports: &Reports<'_>) -> Result<f64, FigureError> {
        let undefined = || FigureError::Undefined;
        match self {
            Figure::Ride(f) => f.value(report(reports.ride)?).ok_or_else(undefined),
            Figure::RideAxle(a, f) => {
                let report = report(reports.ride)?;
                let axle = match a {
                    AxlePosition::Front => &report.front,
                    AxlePosition::Rear => &report.rear,
                };
                f.value(axle).ok_or_else(undefined)
            }
            Figure::Handling(f) => f.value(report(reports.handling)?).ok_or_else(undefined),
            Figure::Kc(a, f) => report(reports.kc[a as usize])?
                .iter()
                .find(|g| g.figure == f)
                .and_then(|g| g.compliant)
                .ok_or(FigureError::Infinite),
            Figure::Simulation(f) => {
                let report = match reports.simulation {
                    Some(Ok(report)) => report,
                    Some(Err(Some(e))) => return Err(e.clone().into()),
                    Some(Err(None)) => return Err(FigureError::NoManoeuvre),
                    None => return Err(FigureError::NotComputed),
                };
                if let Some((time, reason)) = &report.stopped {
                    return Err(FigureError::Stopped {
                        time: *time,
                        reason: reason.clone(),
                    });
                }
                f.value(report).ok_or(FigureError::NotOfManoeuvre)
            }
        }
    }
}

/// The report a figure comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    Ride,
    Handling,
    Kc(AxlePosition),
    Simulation,
}

impl std::fmt::Display for Figure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.path())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_path_parses_back_to_its_figure_and_paths_are_unique() {
        let all = Figure::all(&[AxlePosition::Front, AxlePosition::Rear]);
        for f in &all {
            assert_eq!(Figure::parse(&f.path()), Ok(*f), "{f}");
            assert_eq!(
                all.iter().filter(|g| g.path() == f.path()).count(),
                1,
                "{f}"
            );
            let key = f.path();
            let last = key.rsplit('.').next().unwrap_or("");
            let suffix = f.unit().key_suffix();
            assert!(suffix.is_empty() || last.ends_with(suffix), "{f}");
        }
    }

    #[test]
    fn a_wrong_path_says_what_there_is() {
        let e = Figure::parse("handling.at_0_5_hz.nothing")
            .unwrap_err()
            .to_string();
        assert!(e.contains("at_0_5_hz.yaw_rate_gain_per_s"), "{e}");
        let e = Figure::parse("kc.front.nothing").unwrap_err().to_string();
        assert!(e.contains("compliance_steer_deg_per_kn"), "{e}");
        let e = Figure::parse("ride.front.nothing").unwrap_err().to_string();
        assert!(e.contains("ride_frequency_hz"), "{e}");
    }
}
