//! A run played back on the real linkages: at instants of the run, each axle solved with its
//! corners at the run's travels and the rack at the run's rack (a test schedule of
//! [`AxleInputs`], parallel travel and roll from the two travels), so the 3D view draws the car
//! as the simulation moved it. The road is where the tyres' contact points are: its slope
//! across and along the car in the body frame is the body's roll and pitch.

use super::run::Sample;
use crate::kinematics::{
    AxleInputs, AxleModel, AxlePosition, Design, SolveOptions, SweepStep, TravelReference,
};

/// The axles posed at the run's instants.
#[derive(Clone, Debug)]
pub struct Playback {
    /// The instants (s).
    pub times: Vec<f64>,
    /// Each axle's model and its steps, one per instant (fewer where the linkage could not
    /// follow: the last ones are then missing).
    pub axles: Vec<(AxleModel, Vec<SweepStep>)>,
}

impl Playback {
    /// Poses `design`'s axles at every `every`-th sample of a run.
    pub fn of(design: &Design, samples: &[Sample], every: usize) -> Playback {
        let picked: Vec<&Sample> = samples.iter().step_by(every.max(1)).collect();
        let times = picked.iter().map(|s| s.time).collect();
        let options = SolveOptions::default();
        let mut axles = Vec::new();
        for (k, position) in [AxlePosition::Front, AxlePosition::Rear]
            .into_iter()
            .enumerate()
        {
            let Some(axle) = design.axle(position) else {
                continue;
            };
            let Ok(model) = AxleModel::from_design(design, position, axle) else {
                continue;
            };
            let track = model.static_track();
            let rows: Vec<AxleInputs> = picked
                .iter()
                .map(|s| {
                    let (left, right) = (
                        s.reading.corners[2 * k].travel,
                        s.reading.corners[2 * k + 1].travel,
                    );
                    AxleInputs {
                        travel: 0.5 * (left + right),
                        roll: ((right - left) / track).atan(),
                        rack: if k == 0 { s.reading.rack } else { 0.0 },
                    }
                })
                .collect();
            let steps = model
                .sweep_schedule(&rows, TravelReference::WheelCentre, &options)
                .map(|s| s.steps)
                .unwrap_or_default();
            axles.push((model, steps));
        }
        Playback { times, axles }
    }

    /// The index of the instant nearest `time`.
    pub fn index_at(&self, time: f64) -> usize {
        self.times
            .iter()
            .enumerate()
            .min_by(|a, b| (a.1 - time).abs().total_cmp(&(b.1 - time).abs()))
            .map_or(0, |(i, _)| i)
    }
}
