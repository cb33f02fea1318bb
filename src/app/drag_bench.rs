//! `hardpoint bench-drag`: the real window drags a point along a fixed path through the same
//! input path a mouse takes (egui pointer events injected before each frame), and the frame
//! times are printed. So the figure the README quotes can be measured on any machine.
//!
//! The path: press on the point, then for `frames` frames move the pointer around an ellipse
//! (60 px across, 40 px up and down, one lap every 60 frames, drifting up), then release. A frame's time is
//! the wall-clock time from the start of one frame to the start of the next (UI, analysis,
//! 3D view and egui's painting together); `solve` is the analysis of the frame's design alone.

use std::time::Instant;

use eframe::egui;

use crate::kinematics::{AxlePosition, PointId, Side};
use crate::render::PointRef;

/// Frames shown before the drag starts (layout settles, the view's rect is known).
const WARM_UP: usize = 5;

/// The state of a drag benchmark in progress.
pub struct DragBench {
    point: PointRef,
    frames: usize,
    /// Frames seen so far.
    frame: usize,
    /// Where the point was on screen when the button went down.
    press: Option<egui::Pos2>,
    last_frame: Option<Instant>,
    frame_ms: Vec<f64>,
    solve_ms: Vec<f64>,
    done: bool,
}

/// The figures of a finished run.
#[derive(Clone, Debug, PartialEq)]
pub struct DragFigures {
    pub frames: usize,
    pub p50_ms: f64,
    pub p95_ms: f64,
    pub max_ms: f64,
    pub solve_p50_ms: f64,
    /// How far the dragged point ended from where it started (mm): 0 means the press missed
    /// it (another point was nearer the pointer, or none was) and the drag orbited instead.
    pub moved_mm: f64,
}

impl DragFigures {
    /// One `name value` per line.
    pub fn to_text(&self) -> String {
        format!(
            "frames {}\np50_ms {:.2}\np95_ms {:.2}\nmax_ms {:.2}\nsolve_p50_ms {:.3}\nfps_p50 {:.1}\nmoved_mm {:.1}\n",
            self.frames,
            self.p50_ms,
            self.p95_ms,
            self.max_ms,
            self.solve_p50_ms,
            1000.0 / self.p50_ms.max(1e-9),
            self.moved_mm
        )
    }
}

/// The `q`-quantile (0..=1) of `values` by the nearest rank.
pub(crate) fn quantile(values: &[f64], q: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut sorted = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let rank = ((q * sorted.len() as f64).ceil() as usize).clamp(1, sorted.len());
    sorted[rank - 1]
}

impl DragBench {
    /// A run dragging the front-left `point` for `frames` frames.
    pub fn new(point: PointId, frames: usize) -> DragBench {
        DragBench {
            point: PointRef {
                axle: AxlePosition::Front,
                side: Side::Left,
                point,
            },
            frames,
            frame: 0,
            press: None,
            last_frame: None,
            frame_ms: Vec::with_capacity(frames),
            solve_ms: Vec::with_capacity(frames),
            done: false,
        }
    }

    /// The point dragged.
    pub fn point(&self) -> PointRef {
        self.point
    }

    /// The pointer's offset from the press point at drag frame `k`: round the ellipse, drifting
    /// up a fifth of a pixel a frame (so the drag ends away from where it began).
    fn offset(k: usize) -> egui::Vec2 {
        let phase = k as f32 / 60.0 * std::f32::consts::TAU;
        egui::vec2(
            30.0 * phase.sin(),
            -20.0 * (1.0 - phase.cos()) - 0.2 * k as f32,
        )
    }

    /// Before a frame: the events a mouse would send. `at` is where the point is on screen
    /// now (known once the view has been laid out).
    pub fn inject(&mut self, raw: &mut egui::RawInput, at: Option<egui::Pos2>) {
        let now = Instant::now();
        let dragging = self.frame > WARM_UP && self.frame <= WARM_UP + self.frames;
        if dragging && let Some(last) = self.last_frame {
            self.frame_ms.push(crate::units::s_to_ms(
                now.duration_since(last).as_secs_f64(),
            ));
        }
        self.last_frame = Some(now);
        let button = |pos, pressed| egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        };
        match self.frame {
            f if f == WARM_UP => {
                if let Some(at) = at {
                    self.press = Some(at);
                    raw.events.push(egui::Event::PointerMoved(at));
                    raw.events.push(button(at, true));
                } else {
                    // Not laid out yet: wait a frame.
                    return;
                }
            }
            f if f > WARM_UP && f <= WARM_UP + self.frames => {
                if let Some(press) = self.press {
                    let pos = press + Self::offset(f - WARM_UP);
                    raw.events.push(egui::Event::PointerMoved(pos));
                }
            }
            f if f == WARM_UP + self.frames + 1 => {
                if let Some(press) = self.press {
                    raw.events
                        .push(button(press + Self::offset(self.frames), false));
                }
                self.done = true;
            }
            _ => {}
        }
        self.frame += 1;
    }

    /// After a frame's analysis: how long it took (ms).
    pub fn record_solve(&mut self, ms: f64) {
        if self.frame > WARM_UP + 1 && self.frame <= WARM_UP + self.frames + 1 {
            self.solve_ms.push(ms);
        }
    }

    /// The figures, once the drag has been released; `moved_mm` as the caller measured it.
    pub fn finished(&self, moved_mm: f64) -> Option<DragFigures> {
        self.done.then(|| DragFigures {
            moved_mm,
            frames: self.frame_ms.len(),
            p50_ms: quantile(&self.frame_ms, 0.5),
            p95_ms: quantile(&self.frame_ms, 0.95),
            max_ms: quantile(&self.frame_ms, 1.0),
            solve_p50_ms: quantile(&self.solve_ms, 0.5),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quantiles_by_nearest_rank() {
        let v = [5.0, 1.0, 4.0, 2.0, 3.0];
        assert_eq!(quantile(&v, 0.5), 3.0);
        assert_eq!(quantile(&v, 0.95), 5.0);
        assert_eq!(quantile(&v, 1.0), 5.0);
        assert_eq!(quantile(&v, 0.0), 1.0);
        assert!(quantile(&[], 0.5).is_nan());
    }

    #[test]
    fn the_path_presses_moves_every_frame_and_releases() {
        let mut bench = DragBench::new(PointId::UcaOuter, 12);
        let at = egui::pos2(300.0, 200.0);
        let mut presses = 0;
        let mut releases = 0;
        let mut moves = 0;
        for _ in 0..(WARM_UP + 12 + 3) {
            let mut raw = egui::RawInput::default();
            bench.inject(&mut raw, Some(at));
            for e in &raw.events {
                match e {
                    egui::Event::PointerButton {
                        pressed: true, pos, ..
                    } => {
                        assert_eq!(*pos, at, "pressed on the point");
                        presses += 1;
                    }
                    egui::Event::PointerButton { pressed: false, .. } => releases += 1,
                    egui::Event::PointerMoved(_) => moves += 1,
                    _ => {}
                }
            }
        }
        assert_eq!((presses, releases), (1, 1));
        assert_eq!(moves, 13, "one move to the point, then one a frame");
        let figures = bench.finished(1.0).expect("released");
        assert_eq!(figures.frames, 12);
        assert!(figures.p50_ms >= 0.0 && figures.max_ms >= figures.p95_ms);
    }
}
