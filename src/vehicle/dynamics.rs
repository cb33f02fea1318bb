//! The equations of motion (docs/definitions.md "Full-vehicle simulation"), by Kane's method
//! in the sprung body's axes.
//!
//! Generalised speeds: the sprung CG's velocity V and the body's angular velocity Ω (body
//! axes), each corner's travel rate ṡ_i (along its own linkage's path, from the tables), each
//! wheel's spin Ω_w,i (a scalar: no gyroscopic couples). Each unsprung mass m_u is a point at
//! its wheel centre c_i(s_i, r) (body frame, ρ_i = c_i − g from the sprung CG), so
//!
//! ```text
//! v_i = V + Ω × ρ_i + c_s ṡ_i + c_r ṙ
//! a_i = V̇ + Ω̇ × ρ_i + c_s s̈_i + b_i,
//! b_i = Ω × (V + Ω × ρ_i) + 2 Ω × (c_s ṡ + c_r ṙ) + c_ss ṡ² + 2 c_sr ṡ ṙ + c_rr ṙ² + c_r r̈
//! ```
//! and the partial velocities of m_u are 1 (V), −\[ρ_i\]× (Ω) and c_s (ṡ_i). Kane's equations
//! give the symmetric mass matrix over (V̇, Ω̇, s̈):
//!
//! ```text
//! [ m I          −Σ m_u[ρ]×           m_u c_s,i     ] [V̇]   [F − m_s Ω×V − Σ m_u b_i       ]
//! [ Σ m_u[ρ]×    I_s − Σ m_u[ρ]×²     m_u ρ_i×c_s,i ] [Ω̇] = [M − Ω×I_sΩ − Σ m_u ρ_i × b_i  ]
//! [ m_u c_sᵀ     m_u (ρ_i×c_s)ᵀ       m_u |c_s|²    ] [s̈]   [Q_i − m_u c_s · b_i           ]
//! ```
//! F, M: gravity and the tyre forces (each at its contact point, with its aligning moment);
//! springs, dampers, bars and heave springs act between the body and the knuckles along their
//! own lines, so they cancel from F and M and reach only the travel equations, as Q_i =
//! (compression force) × ∂(length)/∂s_i. The tyre force reaches Q_i through the knuckle-fixed
//! contact point's velocity per travel, c_s + ω_s × (P − c), ω_s the knuckle's angular rate
//! per travel (a⁺ × ∂a⁺/∂s plus its turn about a⁺): so jacking, anti-dive and anti-squat come
//! from the linkage. Drive torque acts between the wheel and the body (an open differential,
//! inboard): on the spin and, through the knuckle's turn about a⁺ per travel, on the travel.

use glam::{DMat3, DVec3};
use nalgebra::{SMatrix, SVector};

use super::contact::{WheelMotion, contact};
use super::corner_table::{self, QUANTITIES};
use super::hermite::Sample;
use super::model::{BarLaw, Corner, SpringLaw, VehicleModel, radial_down};
use crate::kinematics::Side;
use crate::units::G;

/// Where each freedom sits in the state vector.
pub const POSITION: usize = 0;
pub const ATTITUDE: usize = 3;
pub const VELOCITY: usize = 6;
pub const RATE: usize = 9;
pub const TRAVEL: usize = 12;
pub const TRAVEL_RATE: usize = 16;
pub const SPIN: usize = 20;
pub const SLIP_ANGLE: usize = 24;
pub const SLIP_RATIO: usize = 28;
pub const SPEED_ERROR: usize = 32;
/// The driver's states (constant radius only): the steering-wheel angle, its rate and the
/// curvature error's integral.
pub const STEER: usize = 33;
pub const STEER_RATE: usize = 34;
pub const STEER_INTEGRAL: usize = 35;
/// Each corner's compliance toe and camber (rad), lagging the forces by [`COMPLIANCE_LAG`].
pub const COMPLIANCE: usize = 36;
pub const STATES: usize = 44;

/// The compliance offsets follow the forces through a first-order lag of this time constant
/// (s): the bushings' own damping stands in for the instant fixed point, so each tyre is read
/// once an evaluation; in a steady state the offsets are the K&C fixed point exactly. 2 ms is a
/// phase lag of 0.4° at 0.5 Hz.
pub const COMPLIANCE_LAG: f64 = 0.002;

/// The state: the sprung CG's world position, roll φ, pitch θ, yaw ψ (R = R_z(ψ) R_y(θ)
/// R_x(φ)), V and Ω in body axes, the four travels and their rates, the four spins, the tyres'
/// lagged slip angles and ratios, the speed controller's integral and the driver's states.
pub type State = [f64; STATES];

/// The steering-wheel angle (rad) and its first two derivatives.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Steering {
    pub angle: f64,
    pub rate: f64,
    pub acceleration: f64,
}

/// What holds the speed: a target forward speed (m/s), or none (coasting).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpeedControl {
    pub target: Option<f64>,
    /// Proportional (1/s) and integral (1/s²) gains on the speed error, as an acceleration.
    pub proportional: f64,
    pub integral: f64,
}

impl SpeedControl {
    /// Holds `speed` (m/s) with gains 4 /s and 4 /s²: the speed loop's poles at 2 rad/s,
    /// far below the tyres' and above a ramp steer's pace.
    pub fn holding(speed: f64) -> SpeedControl {
        SpeedControl {
            target: Some(speed),
            proportional: 4.0,
            integral: 4.0,
        }
    }
}

pub use super::contact::LOW_SPEED;

/// One corner's reading at a state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CornerReading {
    pub travel: f64,
    pub fz: f64,
    pub fx: f64,
    pub fy: f64,
    pub mz: f64,
    pub slip_angle: f64,
    pub slip_ratio: f64,
    /// Camber to the road (rad, + top outward) and toe to the body (rad, + in).
    pub camber_to_road: f64,
    pub toe: f64,
    /// The contact point (world).
    pub contact: DVec3,
}

/// What the state reads as: the figures a run records.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Reading {
    /// The sprung CG's horizontal accelerations (m/s²), ISO intermediate axes, no gravity.
    pub lateral_acceleration: f64,
    pub longitudinal_acceleration: f64,
    /// Forward speed u (m/s) and sideslip β (rad) at the sprung CG, intermediate axes.
    pub speed: f64,
    pub sideslip: f64,
    /// ψ̇ (rad/s).
    pub yaw_rate: f64,
    /// The rack's travel (m) and the total drive torque (N·m).
    pub rack: f64,
    pub drive_torque: f64,
    pub corners: [CornerReading; 4],
}

/// [ρ]×: the matrix of ρ × (·).
fn cross_matrix(v: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}

/// The body's rotation R = R_z(ψ) R_y(θ) R_x(φ) (body to world).
pub fn rotation(x: &State) -> DMat3 {
    DMat3::from_rotation_z(x[ATTITUDE + 2])
        * DMat3::from_rotation_y(x[ATTITUDE + 1])
        * DMat3::from_rotation_x(x[ATTITUDE])
}

fn vec3(x: &State, at: usize) -> DVec3 {
    DVec3::new(x[at], x[at + 1], x[at + 2])
}

/// The vertical velocity of corner `corner`'s knuckle-fixed contact point per metre of travel
/// at the design position, body at rest: how much of the static tyre force the travel
/// freedom feels (by virtual work).
pub fn design_contact_lift(corner: &Corner) -> f64 {
    let k = kinematics(corner, 0.0, 0.0);
    let [c, cs, ..] = k.centre;
    let down = radial_down(k.spin);
    let contact = down * (c.z / -down.z);
    (cs + k.omega_s.cross(contact)).z
}

/// Corner `i`'s bar lever angle (rad) and its rate per travel (rad/m): the given linkage's
/// straight line, or the tabulated lever.
fn bar_angle(bar: &BarLaw, x: &State, k: &Kinematics, i: usize) -> (f64, f64) {
    match bar.given_angle_per_travel {
        Some(per) => (per * x[TRAVEL + i], per),
        None => {
            let a = k.samples[corner_table::BAR_ANGLE];
            (a.value, a.ds)
        }
    }
}

/// A corner's kinematics at its travel and the rack, in body axes.
struct Kinematics {
    samples: [Sample; QUANTITIES],
    /// c, ∂c/∂s, ∂c/∂r, ∂²c/∂s², ∂²c/∂s∂r, ∂²c/∂r² (body frame).
    centre: [DVec3; 6],
    /// a⁺ (unit) and the knuckle's angular rates per travel and per rack.
    spin: DVec3,
    omega_s: DVec3,
    omega_r: DVec3,
}

fn kinematics(corner: &Corner, s: f64, r: f64) -> Kinematics {
    let samples = corner.table.sample_for_motion(s, r);
    let centre = corner_table::vector(&samples, corner_table::WHEEL_CENTRE);
    let [a, a_s, a_r, ..] = corner_table::vector(&samples, corner_table::SPIN_AXIS);
    let spin = a.normalize();
    let omega_s = spin.cross(a_s) + spin * samples[corner_table::TURN_PER_TRAVEL].value;
    let omega_r = spin.cross(a_r) + spin * samples[corner_table::TURN_PER_RACK].value;
    Kinematics {
        samples,
        centre,
        spin,
        omega_s,
        omega_r,
    }
}

/// Solves Kane's system M a = f by its structure: the travel block D is diagonal, so the
/// body's six accelerations solve the Schur complement (A − B D⁻¹ Bᵀ) x = f₁ − B D⁻¹ f₂ (6×6,
/// symmetric positive definite: Cholesky), then each travel's s̈ = (f₂ − Bᵀ x) / D. NaN where the
/// system is singular (a corner with no travel motion).
fn solve_kane(m: &SMatrix<f64, 10, 10>, f: &SVector<f64, 10>) -> SVector<f64, 10> {
    let mut schur = m.fixed_view::<6, 6>(0, 0).into_owned();
    let mut reduced = f.fixed_rows::<6>(0).into_owned();
    let mut d = [0.0; 4];
    for i in 0..4 {
        d[i] = m[(6 + i, 6 + i)];
        if d[i] <= 0.0 {
            return SVector::from_element(f64::NAN);
        }
        let b = m.fixed_view::<6, 1>(0, 6 + i).into_owned();
        schur -= b * b.transpose() / d[i];
        reduced -= b * (f[6 + i] / d[i]);
    }
    let Some(body) = schur.cholesky().map(|c| c.solve(&reduced)) else {
        return SVector::from_element(f64::NAN);
    };
    let mut out = SVector::<f64, 10>::zeros();
    out.fixed_rows_mut::<6>(0).copy_from(&body);
    for i in 0..4 {
        let b = m.fixed_view::<6, 1>(0, 6 + i);
        out[6 + i] = (f[6 + i] - b.dot(&body)) / d[i];
    }
    out
}

/// What Kane's equations are assembled from: each corner's unsprung point from the sprung CG
/// (ρ), its velocity per travel (c_s), its velocity-dependent acceleration (b) and its travel's
/// generalised force (Q); the external force and moment on the car (body axes); V and Ω.
/// The sprung body's motion a corner sees: its attitude, velocity and rate (body axes),
/// gravity in body axes, and the drive torque the axles share (N·m).
struct BodyMotion {
    rotation: DMat3,
    velocity: DVec3,
    rate: DVec3,
    gravity: DVec3,
    drive_torque: f64,
}

/// What one corner adds to the equations of motion.
struct CornerTerms {
    /// Tyre force and unsprung weight on the car (body axes).
    force: DVec3,
    /// Their moment about the sprung CG.
    moment: DVec3,
    /// The travel's generalised force Q_i.
    q: f64,
    /// The wheel centre's acceleration bias b_i.
    bias: DVec3,
    /// The wheel centre from the sprung CG.
    rho: DVec3,
    reading: CornerReading,
}

/// The Euler angles' rates (roll, pitch, yaw) from the body rates Ω (Z-Y-X angles):
/// φ̇ = p + (q sin φ + r cos φ) tan θ, θ̇ = q cos φ − r sin φ, ψ̇ = (q sin φ + r cos φ)/cos θ.
fn euler_rates(x: &State, w: DVec3) -> [f64; 3] {
    let (phi, theta) = (x[ATTITUDE], x[ATTITUDE + 1]);
    let (p, q, r) = (w.x, w.y, w.z);
    let turn = q * phi.sin() + r * phi.cos();
    [
        p + turn * theta.tan(),
        q * phi.cos() - r * phi.sin(),
        turn / theta.cos(),
    ]
}

struct KaneTerms {
    centres: [(DVec3, DVec3, DVec3, f64); 4],
    force: DVec3,
    moment: DVec3,
    velocity: DVec3,
    rate: DVec3,
}

impl VehicleModel {
    /// The rack (m) and its rates for a steering input (the rear axle's is 0).
    fn rack(&self, steer: &Steering) -> [f64; 3] {
        [
            self.rack_per_steer * steer.angle,
            self.rack_per_steer * steer.rate,
            self.rack_per_steer * steer.acceleration,
        ]
    }

    /// The state's time derivative and its reading.
    pub fn derivative(
        &self,
        x: &State,
        steer: &Steering,
        control: &SpeedControl,
    ) -> (State, Reading) {
        let mut dx = [0.0; STATES];
        let rot = rotation(x);
        let v = vec3(x, VELOCITY);
        let w = vec3(x, RATE);
        let gravity = rot.transpose() * DVec3::new(0.0, 0.0, -G);
        let [front_rack, front_rack_rate, front_rack_acc] = self.rack(steer);
        let heading = x[ATTITUDE + 2];
        let (x_h, y_h) = (
            DVec3::new(heading.cos(), heading.sin(), 0.0),
            DVec3::new(-heading.sin(), heading.cos(), 0.0),
        );
        let velocity_world = rot * v;
        let speed = velocity_world.dot(x_h);
        let total_mass =
            self.sprung_mass + self.corners.iter().map(|c| c.unsprung_mass).sum::<f64>();
        let speed_error = control.target.map_or(0.0, |u| u - speed);
        let drive_torque = self.drive_torque(control, total_mass, speed_error, x[SPEED_ERROR]);
        dx[SPEED_ERROR] = speed_error;

        let mut force = gravity * self.sprung_mass;
        let mut moment = DVec3::ZERO;
        let mut reading = Reading {
            speed,
            rack: front_rack,
            drive_torque,
            ..Reading::default()
        };
        let kin: [Kinematics; 4] = std::array::from_fn(|i| {
            let rack = if i < 2 { front_rack } else { 0.0 };
            kinematics(&self.corners[i], x[TRAVEL + i], rack)
        });
        let body = BodyMotion {
            rotation: rot,
            velocity: v,
            rate: w,
            gravity,
            drive_torque,
        };
        let mut q = [0.0; 4];
        let mut rho_all = [DVec3::ZERO; 4];
        let mut bias = [DVec3::ZERO; 4];
        for i in 0..4 {
            let rack_rates = if i < 2 {
                (front_rack_rate, front_rack_acc)
            } else {
                (0.0, 0.0)
            };
            let terms = self.corner_terms(i, x, &body, &kin[i], rack_rates, &mut dx);
            force += terms.force;
            moment += terms.moment;
            q[i] = terms.q;
            bias[i] = terms.bias;
            rho_all[i] = terms.rho;
            reading.corners[i] = terms.reading;
        }
        for (i, q_bar) in self.bar_and_heave(x, &kin).into_iter().enumerate() {
            q[i] += q_bar;
        }
        let accel = self.kane_accelerations(
            &KaneTerms {
                centres: [0, 1, 2, 3].map(|i| (rho_all[i], kin[i].centre[1], bias[i], q[i])),
                force,
                moment,
                velocity: v,
                rate: w,
            },
            total_mass,
        );
        let v_dot = DVec3::new(accel[0], accel[1], accel[2]);
        for a in 0..3 {
            dx[VELOCITY + a] = accel[a];
            dx[RATE + a] = accel[3 + a];
        }
        for i in 0..4 {
            dx[TRAVEL + i] = x[TRAVEL_RATE + i];
            dx[TRAVEL_RATE + i] = accel[6 + i];
        }
        let attitude_rates = euler_rates(x, w);
        for a in 0..3 {
            dx[POSITION + a] = velocity_world[a];
            dx[ATTITUDE + a] = attitude_rates[a];
        }
        let acceleration = rot * (v_dot + w.cross(v));
        reading.lateral_acceleration = acceleration.dot(y_h);
        reading.longitudinal_acceleration = acceleration.dot(x_h);
        reading.sideslip = velocity_world.dot(y_h).atan2(speed);
        reading.yaw_rate = dx[ATTITUDE + 2];
        (dx, reading)
    }

    /// The drive torque the speed controller asks of the driven wheels (N·m): the car's mass
    /// times the design radius times the PI law on the speed error (m/s) and its integral; none
    /// without a target speed.
    fn drive_torque(
        &self,
        control: &SpeedControl,
        total_mass: f64,
        speed_error: f64,
        integral: f64,
    ) -> f64 {
        match control.target {
            Some(_) => {
                total_mass
                    * self.corners[0].design_radial_length
                    * (control.proportional * speed_error + control.integral * integral)
            }
            None => 0.0,
        }
    }

    /// Corner `i`'s tyre, its share of the body's force and moment, its travel's generalised
    /// force and acceleration bias (module docs), and its reading; the rates of its tyre lags,
    /// spin and compliance offsets written into `dx`.
    fn corner_terms(
        &self,
        i: usize,
        x: &State,
        body: &BodyMotion,
        k: &Kinematics,
        (rd, rdd): (f64, f64),
        dx: &mut State,
    ) -> CornerTerms {
        let corner = &self.corners[i];
        let (rot, v, w, gravity) = (body.rotation, body.velocity, body.rate, body.gravity);
        let (s, sd) = (x[TRAVEL + i], x[TRAVEL_RATE + i]);
        let [c, cs, cr, css, csr, crr] = k.centre;
        let rho = c - self.cg;
        let relative = cs * sd + cr * rd;
        let motion = WheelMotion {
            rotation: rot,
            centre_world: vec3(x, POSITION) + rot * rho,
            rho,
            centre_velocity: v + w.cross(rho) + relative,
            knuckle_rate: w + k.omega_s * sd + k.omega_r * rd,
            spin: x[SPIN + i],
            lagged: (x[SLIP_ANGLE + i], x[SLIP_RATIO + i]),
        };
        let (tyre, spin_axis) = match &corner.compliance {
            Some(offsets) => {
                let now = (x[COMPLIANCE + 2 * i], x[COMPLIANCE + 2 * i + 1]);
                let axis = super::contact::ComplianceOffsets::turned(corner.side, k.spin, now);
                let tyre = contact(corner, axis, &motion);
                let (toe, camber) = offsets.offsets(corner.side, &tyre);
                dx[COMPLIANCE + 2 * i] = (toe - now.0) / COMPLIANCE_LAG;
                dx[COMPLIANCE + 2 * i + 1] = (camber - now.1) / COMPLIANCE_LAG;
                (tyre, axis)
            }
            None => (contact(corner, k.spin, &motion), k.spin),
        };
        dx[SLIP_ANGLE + i] = tyre.lag_rates.0;
        dx[SLIP_RATIO + i] = tyre.lag_rates.1;
        // The wheel's spin: drive torque, the tyre's torque about a⁺.
        let wheel_torque = corner.drive_share * body.drive_torque;
        dx[SPIN + i] = (wheel_torque + tyre.spin_torque) / corner.spin_inertia;
        // The travel's generalised force.
        let along_travel = cs + k.omega_s.cross(tyre.arm);
        let q = tyre.force.dot(along_travel)
            + tyre.moment.dot(k.omega_s)
            + corner.unsprung_mass * gravity.dot(cs)
            + wheel_torque * k.samples[corner_table::TURN_PER_TRAVEL].value
            + self.corner_elastic(i, k, (s, sd), rd);
        let bias = w.cross(v + w.cross(rho))
            + 2.0 * w.cross(relative)
            + css * sd * sd
            + 2.0 * csr * sd * rd
            + crr * rd * rd
            + cr * rdd;
        let camber = match corner.side {
            Side::Left => -tyre.inclination,
            Side::Right => tyre.inclination,
        };
        let h = spin_axis.cross(DVec3::Z);
        let steer = h.y.atan2(h.x);
        CornerTerms {
            force: tyre.force + gravity * corner.unsprung_mass,
            moment: tyre.point.cross(tyre.force)
                + tyre.moment
                + rho.cross(gravity * corner.unsprung_mass),
            q,
            bias,
            rho,
            reading: CornerReading {
                travel: s,
                fz: tyre.fz,
                fx: tyre.fx,
                fy: tyre.fy,
                mz: tyre.mz,
                slip_angle: tyre.slip_angle,
                slip_ratio: tyre.slip_ratio,
                camber_to_road: camber,
                toe: match corner.side {
                    Side::Left => -steer,
                    Side::Right => steer,
                },
                contact: tyre.point_world,
            },
        }
    }

    /// Kane's equations assembled (the module doc's mass matrix and right-hand side) and
    /// solved: (V̇, Ω̇, s̈).
    fn kane_accelerations(&self, terms: &KaneTerms, total_mass: f64) -> SVector<f64, 10> {
        let total = total_mass;
        let mut mass_matrix = SMatrix::<f64, 10, 10>::zeros();
        let mut rhs = SVector::<f64, 10>::zeros();
        let sprung_inertia = self.inertia;
        for a in 0..3 {
            mass_matrix[(a, a)] = total;
        }
        let mut rotational = sprung_inertia;
        let mut coupling = DMat3::ZERO;
        let (v, w) = (terms.velocity, terms.rate);
        let mut rhs_v = terms.force - self.sprung_mass * w.cross(v);
        let mut rhs_w = terms.moment - w.cross(sprung_inertia * w);
        for (i, &(rho, cs, bias, q)) in terms.centres.iter().enumerate() {
            let m = self.corners[i].unsprung_mass;
            let rx = cross_matrix(rho);
            coupling += rx * m;
            rotational -= rx * rx * m;
            rhs_v -= bias * m;
            rhs_w -= rho.cross(bias) * m;
            let rc = rho.cross(cs);
            for a in 0..3 {
                mass_matrix[(a, 6 + i)] = m * cs[a];
                mass_matrix[(6 + i, a)] = m * cs[a];
                mass_matrix[(3 + a, 6 + i)] = m * rc[a];
                mass_matrix[(6 + i, 3 + a)] = m * rc[a];
            }
            mass_matrix[(6 + i, 6 + i)] = m * cs.length_squared();
            rhs[6 + i] = q - m * cs.dot(bias);
        }
        for a in 0..3 {
            for b in 0..3 {
                mass_matrix[(a, 3 + b)] = -coupling.col(b)[a];
                mass_matrix[(3 + a, b)] = coupling.col(b)[a];
                mass_matrix[(3 + a, 3 + b)] = rotational.col(b)[a];
            }
            rhs[a] = rhs_v[a];
            rhs[3 + a] = rhs_w[a];
        }
        solve_kane(&mass_matrix, &rhs)
    }

    /// The mechanical energy (J) at a state with the steering held at `steer` (rad): kinetic
    /// (sprung body, unsprung points, spins), gravity, springs, bars, heave springs and the
    /// tyres' vertical springs while in contact. Conserved by the equations when nothing
    /// dissipates (no dampers, no tyre damping, at rest on the road: no slip forces, coasting).
    pub fn energy(&self, x: &State, steer: f64) -> f64 {
        let rot = rotation(x);
        let v = vec3(x, VELOCITY);
        let w = vec3(x, RATE);
        let r = self.rack_per_steer * steer;
        let mut energy = 0.5 * self.sprung_mass * v.length_squared()
            + 0.5 * w.dot(self.inertia * w)
            + self.sprung_mass * G * x[POSITION + 2];
        let mut kin = Vec::with_capacity(4);
        for (i, corner) in self.corners.iter().enumerate() {
            let rack = if i < 2 { r } else { 0.0 };
            let k = kinematics(corner, x[TRAVEL + i], rack);
            let rho = k.centre[0] - self.cg;
            let velocity = v + w.cross(rho) + k.centre[1] * x[TRAVEL_RATE + i];
            let centre_world = vec3(x, POSITION) + rot * rho;
            energy += 0.5 * corner.unsprung_mass * velocity.length_squared()
                + 0.5 * corner.spin_inertia * x[SPIN + i].powi(2)
                + corner.unsprung_mass * G * centre_world.z;
            let down = radial_down(rot * k.spin);
            let radial = centre_world.z / -down.z;
            let deflection = corner.static_load / corner.vertical_stiffness
                + (corner.design_radial_length - radial);
            if deflection > 0.0 {
                energy += 0.5 * corner.vertical_stiffness * deflection * deflection;
            }
            let s = &k.samples;
            energy += match corner.spring {
                SpringLaw::None => 0.0,
                SpringLaw::Coil { rate, free_length } => {
                    0.5 * rate * (free_length - s[corner_table::SPRING_LENGTH].value).powi(2)
                }
                SpringLaw::Torsion { rate, free_angle } => {
                    0.5 * rate * (s[corner_table::ROCKER_ANGLE].value - free_angle).powi(2)
                }
                SpringLaw::AtWheel { rate, free_travel } => {
                    0.5 * rate * (x[TRAVEL + i] - free_travel).powi(2)
                }
            };
            kin.push(k);
        }
        for axle in 0..2 {
            let (l, r) = (2 * axle, 2 * axle + 1);
            if let Some(bar) = self.bars[axle] {
                let angle = |i: usize| bar_angle(&bar, x, &kin[i], i).0;
                energy += 0.5 * bar.rate * (bar.share * (angle(l) - angle(r))).powi(2);
            }
            if let Some(heave) = self.heave[axle] {
                let end =
                    |i: usize| corner_table::vector(&kin[i].samples, corner_table::HEAVE_END)[0];
                energy +=
                    0.5 * heave.rate * (heave.free_length - (end(l) - end(r)).length()).powi(2);
            }
        }
        energy
    }

    /// Corner `i`'s spring and damper on its travel (N): compression force × ∂length/∂s.
    fn corner_elastic(
        &self,
        i: usize,
        k: &Kinematics,
        (travel, travel_rate): (f64, f64),
        rack_rate: f64,
    ) -> f64 {
        let corner = &self.corners[i];
        let s = k.samples;
        let spring = match corner.spring {
            SpringLaw::None => 0.0,
            SpringLaw::Coil { rate, free_length } => {
                let l = s[corner_table::SPRING_LENGTH];
                rate * (free_length - l.value) * l.ds
            }
            SpringLaw::Torsion { rate, free_angle } => {
                let a = s[corner_table::ROCKER_ANGLE];
                -rate * (a.value - free_angle) * a.ds
            }
            SpringLaw::AtWheel { rate, free_travel } => -rate * (travel - free_travel),
        };
        let damper = corner.damper.map_or(0.0, |d| {
            let (length_rate, along) = if corner.table.has_damper {
                let l = s[corner_table::DAMPER_LENGTH];
                (l.ds * travel_rate + l.dr * rack_rate, l.ds)
            } else {
                (-travel_rate, -1.0)
            };
            let c = if length_rate < 0.0 { d.bump } else { d.rebound };
            -c * length_rate * along
        });
        spring + damper
    }

    /// The bars' and heave springs' forces on each travel (N).
    fn bar_and_heave(&self, x: &State, kin: &[Kinematics]) -> [f64; 4] {
        let mut q = [0.0; 4];
        for axle in 0..2 {
            let (l, r) = (2 * axle, 2 * axle + 1);
            if let Some(bar) = self.bars[axle] {
                let ((tl, tl_s), (tr, tr_s)) = (
                    bar_angle(&bar, x, &kin[l], l),
                    bar_angle(&bar, x, &kin[r], r),
                );
                let torque = bar.rate * bar.share * (tl - tr);
                q[l] -= torque * bar.share * tl_s;
                q[r] += torque * bar.share * tr_s;
            }
            if let Some(heave) = self.heave[axle] {
                let end = |i: usize| corner_table::vector(&kin[i].samples, corner_table::HEAVE_END);
                let ([el, el_s, ..], [er, er_s, ..]) = (end(l), end(r));
                let line = el - er;
                let length = line.length();
                let unit = line / length;
                let compression = heave.rate * (heave.free_length - length);
                q[l] += compression * unit.dot(el_s);
                q[r] -= compression * unit.dot(er_s);
            }
        }
        q
    }
}
