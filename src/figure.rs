//! The one registry of figures: every single number the ride, handling and K&C analyses
//! report, named as `ride.front.ride_frequency_hz`, `handling.at_0_5_hz.yaw_rate_gain_per_s`
//! or `kc.rear.compliance_steer_deg_per_kn`. Each family's table lives beside the typed result
//! it reads ([`RideFigure`] and [`AxleRideFigure`] in `ride`, [`HandlingFigure`] in
//! `handling`, [`KcFigure`] in `compliance`), with its key, edge unit, label and accessor; a
//! [`Figure`] joins them under one dotted path. The JSON writers, the K&C table, the workbook,
//! the report and the studies index it; a path is parsed only where it comes from outside (a
//! study file).

use crate::compliance::{KcFigure, KcGradient};
use crate::handling::{HandlingFigure, HandlingReport};
use crate::kinematics::AxlePosition;
use crate::ride::{AxleRideFigure, RideFigure, RideReport};
use crate::units::Unit;
use crate::vehicle::{SimulationFigure, SimulationReport};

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
/// it could not be).
pub struct Reports<'a> {
    pub ride: &'a Result<RideReport, String>,
    pub handling: &'a Result<HandlingReport, String>,
    /// Each axle's K&C summary (front, rear).
    pub kc: [&'a Result<Vec<KcGradient>, String>; 2],
    pub simulation: &'a Result<SimulationReport, String>,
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
    pub fn parse(path: &str) -> Result<Figure, String> {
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
                        .ok_or_else(|| {
                            format!(
                                "no `{key}` here; there are {}",
                                listing(&mut AxleRideFigure::ALL.iter().map(|f| f.key()))
                            )
                        }),
                    None => Err(format!(
                        "no `{rest}` here; there are {}, front, rear",
                        listing(&mut RideFigure::ALL.iter().map(|f| f.key()))
                    )),
                }
            }
            "handling" => HandlingFigure::from_key(rest)
                .map(Figure::Handling)
                .ok_or_else(|| {
                    format!(
                        "no `{rest}` here; there are {}",
                        listing(&mut HandlingFigure::ALL.iter().map(|f| f.key()))
                    )
                }),
            "kc" => {
                let Some((a, key)) = rest.split_once('.').and_then(|(a, k)| Some((axle(a)?, k)))
                else {
                    return Err(format!(
                        "kc.{rest}: write kc.front.<gradient> or kc.rear.<gradient>"
                    ));
                };
                KcFigure::from_key(key)
                    .map(|f| Figure::Kc(a, f))
                    .ok_or_else(|| {
                        format!(
                            "kc.{rest}: no such gradient; there are {}",
                            listing(&mut KcFigure::ALL.iter().map(|f| f.key()))
                        )
                    })
            }
            "simulation" => SimulationFigure::from_key(rest)
                .map(Figure::Simulation)
                .ok_or_else(|| {
                    format!(
                        "no `{rest}` here; there are {}",
                        listing(&mut SimulationFigure::ALL.iter().map(|f| f.key()))
                    )
                }),
            _ => Err(format!(
                "`{path}` is not a ride., handling., kc. or simulation. figure"
            )),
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
    pub fn value(self, reports: &Reports<'_>) -> Result<f64, String> {
        let undefined = || "undefined for this design (infinite or absent)".to_owned();
        match self {
            Figure::Ride(f) => f.value(reports.ride.as_ref()?).ok_or_else(undefined),
            Figure::RideAxle(a, f) => {
                let report = reports.ride.as_ref()?;
                let axle = match a {
                    AxlePosition::Front => &report.front,
                    AxlePosition::Rear => &report.rear,
                };
                f.value(axle).ok_or_else(undefined)
            }
            Figure::Handling(f) => f.value(reports.handling.as_ref()?).ok_or_else(undefined),
            Figure::Kc(a, f) => {
                let table = reports.kc[a as usize].as_ref()?;
                table
                    .iter()
                    .find(|g| g.figure == f)
                    .and_then(|g| g.compliant)
                    .ok_or_else(|| "infinite for this design".to_owned())
            }
            Figure::Simulation(f) => {
                let report = reports.simulation.as_ref()?;
                if let Some((time, reason)) = &report.stopped {
                    return Err(format!("the run stopped at {time:.2} s: {reason}"));
                }
                f.value(report)
                    .ok_or_else(|| "not a figure of this manoeuvre".to_owned())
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
        let e = Figure::parse("handling.at_0_5_hz.nothing").unwrap_err();
        assert!(e.contains("at_0_5_hz.yaw_rate_gain_per_s"), "{e}");
        let e = Figure::parse("kc.front.nothing").unwrap_err();
        assert!(e.contains("compliance_steer_deg_per_kn"), "{e}");
        let e = Figure::parse("ride.front.nothing").unwrap_err();
        assert!(e.contains("ride_frequency_hz"), "{e}");
    }
}
