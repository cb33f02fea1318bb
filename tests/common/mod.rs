//! Shared helpers for the integration tests: designs built in code, sweeps, checks.
#![allow(dead_code)]

use glam::DVec3;
use hardpoint::kinematics::{
    AxleDesign, AxleModel, AxlePosition, Brakes, CornerModel, CornerState, Design, Drive,
    Hardpoints, LowerMount, Motion, PointId, SolveOptions, Sweep, SweepRange, SweepSpec, Topology,
    TravelReference, Vehicle, WheelSetup,
};

/// The line (1-based) where `needle` first appears in `text`.
pub fn line_of(text: &str, needle: &str) -> usize {
    text.lines()
        .position(|l| l.contains(needle))
        .expect("needle in text")
        + 1
}

/// A front double-wishbone axle from points in metres, zero camber and toe, R = 0.3 m.
pub fn double_wishbone(points: &[(&str, [f64; 3])]) -> Design {
    let mut hardpoints = Hardpoints::default();
    for (name, p) in points {
        let id = PointId::from_name(name).expect("a hardpoint name");
        hardpoints.set(id, DVec3::from_array(*p));
    }
    Design {
        name: "test".into(),
        vehicle: Vehicle {
            wheelbase: 2.6,
            cg_height: 0.5,
            front_brake_fraction: 0.7,
            front_drive_fraction: 0.0,
            mass: None,
            handling: None,
        },
        front: Some(AxleDesign {
            topology: Topology::DoubleWishbone,
            brakes: Brakes::Outboard,
            drive: Drive::None,
            steer_link: None,
            spring_lower_on: LowerMount::Lca,
            damper_lower_on: LowerMount::Lca,
            actuation: Default::default(),
            hardpoints,
            right_overrides: Hardpoints::default(),
            wheel: WheelSetup {
                static_camber: 0.0,
                static_toe: 0.0,
                tyre_loaded_radius: 0.3,
                tyre: None,
                spin_inertia: None,
            },
            elastics: None,
            setup: Default::default(),
            compliance: Default::default(),
            chrono_origin: None,
            tyre_file: None,
        }),
        rear: None,
    }
}

/// A planar double wishbone: both pivot axes parallel to X, every knuckle point of the arms in
/// the plane X = 0, and a tie rod that is the lower arm moved 0.15 m back, so the knuckle moves
/// in the front-view plane only (no yaw, no pitch).
pub fn planar_double_wishbone(lower: ([f64; 2], [f64; 2]), upper: ([f64; 2], [f64; 2])) -> Design {
    let ((li_y, li_z), (lo_y, lo_z)) = ((lower.0[0], lower.0[1]), (lower.1[0], lower.1[1]));
    let ((ui_y, ui_z), (uo_y, uo_z)) = ((upper.0[0], upper.0[1]), (upper.1[0], upper.1[1]));
    double_wishbone(&[
        ("lca_front", [0.2, li_y, li_z]),
        ("lca_rear", [-0.2, li_y, li_z]),
        ("lca_outer", [0.0, lo_y, lo_z]),
        ("uca_front", [0.15, ui_y, ui_z]),
        ("uca_rear", [-0.15, ui_y, ui_z]),
        ("uca_outer", [0.0, uo_y, uo_z]),
        ("tierod_inner", [-0.15, li_y, li_z]),
        ("tierod_outer", [-0.15, lo_y, lo_z]),
        ("wheel_center", [0.0, 0.78, 0.3]),
        ("spring_lower", [0.0, 0.6, 0.14]),
        ("spring_upper", [0.02, 0.55, 0.6]),
    ])
}

/// The axle model of `position`.
pub fn axle(design: &Design, position: AxlePosition) -> AxleModel {
    let axle = design.axle(position).expect("axle present");
    AxleModel::from_design(design, position, axle).expect("axle builds")
}

/// Sweeps with the default options; range in mm (bump, steer) or deg (roll).
pub fn sweep(
    model: &AxleModel,
    motion: Motion,
    from: f64,
    to: f64,
    step: f64,
    reference: TravelReference,
) -> Sweep {
    try_sweep(model, motion, from, to, step, reference).expect("sweep starts")
}

/// The design-position step (a sweep of no travel) with travel measured at `reference`.
pub fn design_step(
    model: &AxleModel,
    reference: TravelReference,
) -> hardpoint::kinematics::SweepStep {
    *sweep(model, Motion::Bump, 0.0, 0.0, 1.0, reference)
        .design_step()
        .expect("the design position")
}

/// [`sweep`], or why it could not start (a design position that is singular).
pub fn try_sweep(
    model: &AxleModel,
    motion: Motion,
    from: f64,
    to: f64,
    step: f64,
    reference: TravelReference,
) -> Result<Sweep, hardpoint::kinematics::SweepError> {
    let scale = match motion {
        Motion::Roll => 1f64.to_radians(),
        Motion::Bump | Motion::Steer => 1e-3,
    };
    let spec = SweepSpec {
        motion,
        range: SweepRange {
            from: from * scale,
            to: to * scale,
            step: step * scale,
        },
        reference,
    };
    model.sweep(&spec, &SolveOptions::default())
}

/// The largest violation (m) of any kinematic constraint, computed from the public geometry
/// alone: rod lengths, and the strut axis passing through the top mount.
pub fn max_constraint_error(model: &CornerModel, state: &CornerState) -> f64 {
    let mut worst: f64 = 0.0;
    for rod in model.rods() {
        let body = if rod.rack_driven {
            rod.body + DVec3::Y * state.input.rack
        } else {
            rod.body
        };
        let length = (state.pose.point(rod.knuckle) - body).length();
        worst = worst.max((length - rod.length).abs());
    }
    if let Some(strut) = model.strut_axis() {
        let lower = state.pose.point(strut.lower);
        let axis = state.pose.vector(strut.top - strut.lower).normalize();
        let off = (strut.top - lower) - axis * axis.dot(strut.top - lower);
        worst = worst.max(off.length());
    }
    worst
}

/// Asserts |a − b| ≤ tol, printing both.
#[track_caller]
pub fn assert_near(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol,
        "{what}: {a} vs {b} (difference {:e}, tolerance {tol:e})",
        (a - b).abs()
    );
}

/// Every shipped preset, parsed.
pub fn presets() -> Vec<(&'static str, Design)> {
    hardpoint::io::presets::PRESETS
        .iter()
        .map(|(name, text)| {
            (
                *name,
                hardpoint::io::parse_design(text).expect("preset parses"),
            )
        })
        .collect()
}

/// SplitMix64 (Steele, Lea, Flood 2014): a tiny, fixed-seed generator for property tests.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [−1, 1).
    pub fn symmetric(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }

    /// `design` with every hardpoint of the axle at `position` moved by up to ±`amplitude` (m)
    /// in each axis.
    pub fn perturbed(&mut self, design: &Design, position: AxlePosition, amplitude: f64) -> Design {
        let mut perturbed = design.clone();
        let axle = match position {
            AxlePosition::Front => perturbed.front.as_mut(),
            AxlePosition::Rear => perturbed.rear.as_mut(),
        }
        .expect("axle");
        for point in axle.hardpoints.values_mut() {
            *point += DVec3::new(self.symmetric(), self.symmetric(), self.symmetric()) * amplitude;
        }
        perturbed
    }
}

/// A bar's torsional rate by hand (N·m/rad): given, or a round bar's K = G π (D⁴ − d⁴) / 32 ℓ.
pub fn torsional_rate(bar: &hardpoint::kinematics::BarSpec) -> f64 {
    match *bar {
        hardpoint::kinematics::BarSpec::Rate(k) => k,
        hardpoint::kinematics::BarSpec::Round {
            diameter,
            inner_diameter,
            active_length,
            shear_modulus,
        } => {
            shear_modulus * std::f64::consts::PI * (diameter.powi(4) - inner_diameter.powi(4))
                / 32.0
                / active_length
        }
    }
}

/// The `hardpoint` binary run with `args` in the repository root, no standard input.
pub fn hardpoint(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(std::process::Stdio::null())
        .output()
        .expect("runs")
}

/// A fresh temporary folder of this test process's own, named `prefix-name`.
pub fn fresh_folder(prefix: &str, name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}
