//! A corner's levers (the rocker, this side's bar lever) solved once at a knuckle state, and the
//! points they carry: each closure is solved in closed form from the knuckle's pose and
//! differentiated implicitly from its twist. Left frame, SI, rates per metre of wheel travel.

use glam::DVec3;

use super::actuation::{DriveShaft, Lever, LeverState};
use super::corner::CornerModel;
use super::corner_state::CornerState;
use super::links::{Carrier, Moving, carried_by_linkage};
use super::undefined::Undefined;

/// The corner's levers solved once at a state: every point a lever carries is read from here,
/// so a step solves each closure once however many points ride on it.
pub(crate) struct Levers<'a> {
    model: &'a CornerModel,
    state: &'a CornerState,
    /// The rocker's angle and rate, or why there is none.
    pub rocker: Result<LeverState, Undefined>,
    /// This side's bar lever's angle and rate, or why there is none.
    pub bar: Result<LeverState, Undefined>,
}

impl Levers<'_> {
    /// A point fixed to `carrier` (design position `point`): where it is and its velocity per
    /// metre of travel. Undefined only on a rocker that cannot be assembled.
    pub(crate) fn carried(&self, carrier: &Carrier, point: DVec3) -> Result<Moving, Undefined> {
        match (carrier, &self.model.rocker) {
            (Carrier::Rocker, Some(rocker)) => Ok(rocker.carry(point, &self.rocker?)),
            (Carrier::Rocker, None) => Err(Undefined::NoRocker),
            (linkage, _) => Ok(carried_by_linkage(linkage, point, self.state)),
        }
    }

    /// The pushrod's shortening per metre of wheel travel: its outer end's velocity along the
    /// rod toward its inner end (the rocker end's velocity along the rod is the same, the rod
    /// being rigid).
    pub(crate) fn pushrod_travel(&self) -> Result<f64, Undefined> {
        let rocker = self.model.rocker.as_ref().ok_or(Undefined::NoRocker)?;
        let (outer, velocity) = carried_by_linkage(&rocker.driver_on, rocker.driver, self.state);
        let (inner, _) = rocker.carry(rocker.tip, &self.rocker?);
        Ok((inner - outer).normalize().dot(velocity))
    }

    /// This corner's heave-spring end (on its rocker).
    pub(crate) fn heave_end(&self) -> Result<Moving, Undefined> {
        let end = self.model.heave_end.ok_or(Undefined::NoHeaveSpring)?;
        self.carried(&Carrier::Rocker, end)
    }
}

impl CornerModel {
    /// The rocker and this side's bar lever solved at `state` (the bar after the rocker, which
    /// may carry its drop link).
    pub(crate) fn levers<'a>(&'a self, state: &'a CornerState) -> Levers<'a> {
        let rocker = self
            .rocker
            .as_ref()
            .ok_or(Undefined::NoRocker)
            .and_then(|rocker| {
                let driven = carried_by_linkage(&rocker.driver_on, rocker.driver, state);
                rocker.solve(driven).map_err(|u| match u {
                    Undefined::RodCannotReach => Undefined::PushrodCannotReach,
                    other => other,
                })
            });
        let mut levers = Levers {
            model: self,
            state,
            rocker,
            bar: Err(Undefined::NoBarLinks),
        };
        if let Some(bar) = &self.bar {
            levers.bar = levers
                .carried(&bar.driver_on, bar.driver)
                .and_then(|driven| bar.solve(driven));
        }
        levers
    }

    /// The rocker, if the design has one.
    pub fn rocker(&self) -> Option<&Lever> {
        self.rocker.as_ref()
    }

    /// This side's bar lever, if the design gives the bar's points.
    pub fn bar(&self) -> Option<&Lever> {
        self.bar.as_ref()
    }

    /// The half shaft, if the design gives its points.
    pub fn shaft(&self) -> Option<&DriveShaft> {
        self.shaft.as_ref()
    }
}
