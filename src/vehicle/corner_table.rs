//! One corner's kinematics tabulated for the simulation: over a grid of wheel travel s and
//! rack travel r, the wheel centre, the spin axis, the knuckle's turn about the spin axis per
//! unit input, the spring's and damper's lengths, the bar lever's and the rocker's angles and
//! the heave-spring end, each from the real linkage solved at the node (the same core as the
//! sweeps, [`crate::kinematics`]) with its exact derivative in s from the constraint Jacobian's
//! twist (in r too for the wheel centre and spin axis). Between nodes a bicubic Hermite
//! interpolant ([`super::hermite`]); the cross derivatives, and the r-derivatives of the
//! levers, are central differences of the exact node values (docs/definitions.md "Full-vehicle
//! simulation": tables reproduce the linkage to 1e-4 deg and 1e-3 mm, tested).
//!
//! Frame: the vehicle frame at the design position (the body's frame as it moves), ISO 8855,
//! SI. A right corner is solved in its own (left) frame and mirrored back (Y → −Y); its rack
//! input is −r. The spin axis is stored pointing to +Y on both sides (`a⁺`: outboard on the
//! left, inboard on the right), so the TYDEX inclination is asin(a⁺ · z) on either.

use glam::DVec3;

use super::hermite::{Axis, Node, Sample, Table};
use crate::kinematics::{
    AxleModel, CornerInput, CornerModel, CornerState, Side, SolveError, SolveOptions,
    TravelReference,
};

/// The quantities a corner table holds, in order.
pub const WHEEL_CENTRE: usize = 0;
pub const SPIN_AXIS: usize = 3;
/// The knuckle's angular rate about a⁺ per unit travel and per unit rack (rad/m).
pub const TURN_PER_TRAVEL: usize = 6;
pub const TURN_PER_RACK: usize = 7;
pub const SPRING_LENGTH: usize = 8;
pub const DAMPER_LENGTH: usize = 9;
pub const BAR_ANGLE: usize = 10;
pub const ROCKER_ANGLE: usize = 11;
pub const HEAVE_END: usize = 12;
pub const QUANTITIES: usize = 15;

/// A corner's table and what it is of.
#[derive(Clone, Debug, PartialEq)]
pub struct CornerTable {
    pub side: Side,
    pub table: Table,
    /// Whether the corner has each mechanism (else its rows are zero).
    pub has_spring: bool,
    pub has_damper: bool,
    pub has_bar: bool,
    pub has_rocker: bool,
    pub has_heave: bool,
}

/// Why a table could not be built: the linkage does not reach a node.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the {side} corner cannot reach travel {travel_mm:.1} mm with the rack at {rack_mm:.1} mm: {source}"
)]
pub struct TableError {
    pub side: &'static str,
    pub travel_mm: f64,
    pub rack_mm: f64,
    pub source: SolveError,
}

/// Reflects a vehicle-frame point or velocity through the XZ plane.
fn mirror(v: DVec3) -> DVec3 {
    DVec3::new(v.x, -v.y, v.z)
}

/// The exact values and s-derivatives (and r-derivatives of the wheel centre and spin axis) at
/// one solved state of `corner`, in the vehicle frame.
fn node_values(
    corner: &CornerModel,
    state: &CornerState,
    side: Side,
) -> [(f64, f64, f64); QUANTITIES] {
    let flip = |v: DVec3| if side == Side::Left { v } else { mirror(v) };
    // The rack input of a right corner is −r.
    let rack_sign = if side == Side::Left { 1.0 } else { -1.0 };
    let mut out = [(0.0, 0.0, 0.0); QUANTITIES];
    let centre = state.pose.point(corner.wheel_center());
    let (c, cs, cr) = (
        flip(centre),
        flip(state.per_travel.velocity_of(centre)),
        flip(state.per_rack.velocity_of(centre)) * rack_sign,
    );
    let outboard = state.pose.vector(corner.spin_axis());
    let (a, as_, ar) = (
        outboard,
        state.per_travel.omega.cross(outboard),
        state.per_rack.omega.cross(outboard) * rack_sign,
    );
    // a⁺: the left's outboard axis; the right's outboard axis mirrored and reversed.
    let plus = |v: DVec3| if side == Side::Left { v } else { -mirror(v) };
    for k in 0..3 {
        out[WHEEL_CENTRE + k] = (c[k], cs[k], cr[k]);
        out[SPIN_AXIS + k] = (plus(a)[k], plus(as_)[k], plus(ar)[k]);
    }
    // ω · a⁺ is the same number in either frame (a reflection turns both alike).
    out[TURN_PER_TRAVEL].0 = state.per_travel.omega.dot(outboard);
    out[TURN_PER_RACK].0 = state.per_rack.omega.dot(outboard) * rack_sign;
    let levers = corner.levers(state);
    let strut_length = |strut: Option<&crate::kinematics::links::Strut>| {
        strut.and_then(|strut| {
            let (end, velocity) = levers.carried(&strut.mount, strut.lower).ok()?;
            let line = end - strut.upper;
            let length = line.length();
            Some((length, line.dot(velocity) / length))
        })
    };
    if let Some((l, ls)) = strut_length(corner.spring()) {
        out[SPRING_LENGTH] = (l, ls, 0.0);
    }
    if let Some((l, ls)) = strut_length(corner.damper()) {
        out[DAMPER_LENGTH] = (l, ls, 0.0);
    }
    if let Ok(bar) = levers.bar {
        out[BAR_ANGLE] = (bar.angle, bar.rate, 0.0);
    }
    if let Ok(rocker) = levers.rocker {
        out[ROCKER_ANGLE] = (rocker.angle, rocker.rate, 0.0);
    }
    if let Ok((end, velocity)) = levers.heave_end() {
        let (e, es) = (flip(end), flip(velocity));
        for k in 0..3 {
            out[HEAVE_END + k] = (e[k], es[k], 0.0);
        }
    }
    out
}

/// The quantities whose r-derivative the solver gives exactly (the rest are differenced).
fn exact_in_r(k: usize) -> bool {
    k < TURN_PER_TRAVEL
}

/// A central difference over a uniform grid (one-sided at the ends).
fn difference(values: &[f64], i: usize, step: f64) -> f64 {
    let n = values.len();
    match i {
        0 => (values[1] - values[0]) / step,
        _ if i == n - 1 => (values[n - 1] - values[n - 2]) / step,
        _ => (values[i + 1] - values[i - 1]) / (2.0 * step),
    }
}

/// The bicubic table's nodes from the values solved at each node, `values[i·r.count + j][k]` =
/// (value, exact ∂/∂s, exact ∂/∂r) of quantity k at (s_i, r_j): the r-derivatives exact where
/// the solver gives them, else central differences; ∂²/∂s∂r the r-derivatives differenced along
/// s; the turn rates' s-derivatives differenced.
fn hermite_nodes(values: &[[(f64, f64, f64); QUANTITIES]], s: Axis, r: Axis) -> Vec<Node> {
    let mut nodes = vec![Node::default(); s.count * r.count * QUANTITIES];
    for k in 0..QUANTITIES {
        for i in 0..s.count {
            let row: Vec<f64> = (0..r.count).map(|j| values[i * r.count + j][k].0).collect();
            for j in 0..r.count {
                let (value, ds, exact_dr) = values[i * r.count + j][k];
                let dr = if exact_in_r(k) {
                    exact_dr
                } else {
                    difference(&row, j, r.step)
                };
                let n = &mut nodes[Table::index(r.count, QUANTITIES, i, j, k)];
                n.value = value;
                n.ds = ds;
                n.dr = dr;
            }
        }
        // Quantity k's field `from`, differenced along s into its field `to`.
        let along_s =
            |nodes: &mut [Node], from: fn(&Node) -> f64, to: fn(&mut Node) -> &mut f64| {
                for j in 0..r.count {
                    let column: Vec<f64> = (0..s.count)
                        .map(|i| from(&nodes[Table::index(r.count, QUANTITIES, i, j, k)]))
                        .collect();
                    for i in 0..s.count {
                        *to(&mut nodes[Table::index(r.count, QUANTITIES, i, j, k)]) =
                            difference(&column, i, s.step);
                    }
                }
            };
        // ∂²/∂s∂r: the r-derivatives differenced along s.
        along_s(&mut nodes, |n| n.dr, |n| &mut n.dsdr);
        // The turn rates carry no exact s-derivative: differenced too.
        if k == TURN_PER_TRAVEL || k == TURN_PER_RACK {
            along_s(&mut nodes, |n| n.value, |n| &mut n.ds);
        }
    }
    nodes
}

impl CornerTable {
    /// Tabulates `side` of `axle` over `s` × `r` (vehicle rack travel), every node reached by
    /// continuation from the design position along s at zero rack, then along r.
    ///
    /// # Errors
    /// [`TableError`] at the first node the linkage cannot reach.
    pub fn build(
        axle: &AxleModel,
        side: Side,
        s: Axis,
        r: Axis,
    ) -> Result<CornerTable, TableError> {
        let corner = match side {
            Side::Left => axle.left(),
            Side::Right => axle.right(),
        };
        let reference = TravelReference::WheelCentre;
        let options = SolveOptions::default();
        let z0 = corner.design_reference_height(reference);
        let rack_sign = if side == Side::Left { 1.0 } else { -1.0 };
        let fail = |travel: f64, rack: f64| {
            move |source| TableError {
                side: side.name(),
                travel_mm: crate::units::m_to_mm(travel),
                rack_mm: crate::units::m_to_mm(rack),
                source,
            }
        };
        let design = corner
            .solve_design(reference, &options)
            .map_err(fail(0.0, 0.0))?;
        // Walks from `from` to `to` in sub-steps of at most 2 mm of either input.
        let walk = |from: &CornerState, to: CornerInput| -> Result<CornerState, TableError> {
            let span = (to.travel - from.input.travel)
                .abs()
                .max((to.rack - from.input.rack).abs());
            let steps = (span / 0.002).ceil().max(1.0) as usize;
            let mut state = *from;
            let start = from.input;
            for k in 1..=steps {
                let f = k as f64 / steps as f64;
                let input = CornerInput {
                    travel: start.travel + (to.travel - start.travel) * f,
                    rack: start.rack + (to.rack - start.rack) * f,
                };
                state = corner
                    .solve_from(&state, input, reference, z0, &options)
                    .map_err(fail(input.travel, input.rack * rack_sign))?;
            }
            Ok(state)
        };
        // The design column first (r = 0 need not be a node: walk to each node's r from it).
        let mut values = vec![[(0.0, 0.0, 0.0); QUANTITIES]; s.count * r.count];
        let mut along_s: Vec<Option<CornerState>> = vec![None; s.count];
        let mut order: Vec<usize> = (0..s.count).collect();
        order.sort_by(|a, b| s.at(*a).abs().total_cmp(&s.at(*b).abs()));
        for &i in &order {
            let target = CornerInput {
                travel: s.at(i),
                rack: 0.0,
            };
            // From the nearer neighbour already solved (toward the design position).
            let from = if s.at(i) >= 0.0 {
                i.checked_sub(1)
            } else {
                Some(i + 1)
            }
            .and_then(|n| along_s.get(n).copied().flatten())
            .unwrap_or(design);
            along_s[i] = Some(walk(&from, target)?);
        }
        for i in 0..s.count {
            // Every travel node was solved above (walked from its neighbour or the design).
            let base = along_s[i].unwrap_or(design);
            let mut state = base;
            for j in 0..r.count {
                let target = CornerInput {
                    travel: s.at(i),
                    rack: r.at(j) * rack_sign,
                };
                state = walk(if j == 0 { &base } else { &state }, target)?;
                values[i * r.count + j] = node_values(corner, &state, side);
            }
        }
        let nodes = hermite_nodes(&values, s, r);
        let levers = corner.levers(&design);
        Ok(CornerTable {
            side,
            table: Table::new(s, r, QUANTITIES, nodes),
            has_spring: corner.spring().is_some(),
            has_damper: corner.damper().is_some(),
            has_bar: levers.bar.is_ok(),
            has_rocker: levers.rocker.is_ok(),
            has_heave: levers.heave_end().is_ok(),
        })
    }

    /// Every quantity at travel `s` and rack `r` (clamped to the grid).
    pub fn sample(&self, s: f64, r: f64) -> [Sample; QUANTITIES] {
        let mut out = [Sample::default(); QUANTITIES];
        self.table.sample(s, r, &mut out);
        out
    }

    /// What the equations of motion read at (s, r): the wheel centre to second order, the spin
    /// axis, the turn rates and the mechanisms this corner has to first order; the rest zero.
    pub fn sample_for_motion(&self, s: f64, r: f64) -> [Sample; QUANTITIES] {
        let mut out = [Sample::default(); QUANTITIES];
        let mut wanted: u32 = ((1 << WHEEL_CENTRE) * 0b111) | ((1 << SPIN_AXIS) * 0b111);
        wanted |= (1 << TURN_PER_TRAVEL) | (1 << TURN_PER_RACK);
        for (has, k) in [
            (self.has_spring, SPRING_LENGTH),
            (self.has_damper, DAMPER_LENGTH),
            (self.has_bar, BAR_ANGLE),
            (self.has_rocker, ROCKER_ANGLE),
        ] {
            if has {
                wanted |= 1 << k;
            }
        }
        if self.has_heave {
            wanted |= (1 << HEAVE_END) * 0b111;
        }
        self.table
            .sample_some(s, r, &mut out, wanted, (1 << WHEEL_CENTRE) * 0b111);
        out
    }
}

/// A vector quantity's three samples at `k`: value, ∂/∂s, ∂/∂r, ∂²/∂s², ∂²/∂s∂r, ∂²/∂r².
pub fn vector(samples: &[Sample], k: usize) -> [DVec3; 6] {
    let pick =
        |f: fn(&Sample) -> f64| DVec3::new(f(&samples[k]), f(&samples[k + 1]), f(&samples[k + 2]));
    [
        pick(|s| s.value),
        pick(|s| s.ds),
        pick(|s| s.dr),
        pick(|s| s.dss),
        pick(|s| s.dsr),
        pick(|s| s.drr),
    ]
}
