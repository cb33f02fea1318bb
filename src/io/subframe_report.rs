//! The `subframe` command's output (README "Flexible subframe"): the attachments, the condensed
//! matrix in SI, the mass and the free-free and mounted modes, as text or JSON.

use crate::units::m_to_mm;
use std::fmt::Write as _;

use serde_json::{Value, json};

use crate::compliance::modes::{Mode, SubframeReport};

/// The dof of each attachment, in the matrix's order.
pub const DOF: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

/// The report as JSON (keys in README "Flexible subframe").
pub fn subframe_json(design: &str, axle: &str, report: &SubframeReport) -> String {
    let c = &report.condensed;
    let matrix: Vec<Vec<f64>> = (0..c.matrix.nrows())
        .map(|r| c.matrix.row(r).iter().copied().collect())
        .collect();
    let shapes = |modes: &[Mode]| -> Vec<Value> {
        modes
            .iter()
            .map(|m| {
                let mut at = serde_json::Map::new();
                if let Some(frame) = &report.frame {
                    for (node, (t, r)) in frame.nodes.iter().zip(&m.shape) {
                        at.insert(node.name.clone(), json!([t.x, t.y, t.z, r.x, r.y, r.z]));
                    }
                }
                json!({
                    "frequency_hz": m.frequency_hz,
                    "largest_at": report.largest_at(m),
                    "shape": at,
                })
            })
            .collect()
    };
    let value = json!({
        "design": design,
        "axle": axle,
        "attachments": c.attachments.iter().map(|a| a.name()).collect::<Vec<_>>(),
        "dof": DOF,
        "matrix_si": matrix,
        "mass_kg": report.mass,
        "modes_free_hz": report.free.iter().map(|m| m.frequency_hz).collect::<Vec<_>>(),
        "modes_mounted_hz": report.mounted.iter().map(|m| m.frequency_hz).collect::<Vec<_>>(),
        "modes_free": shapes(&report.free),
        "modes_mounted": shapes(&report.mounted),
    });
    super::json::pretty(&value)
}

/// The report as text: attachments, mass, modes (each with the node it moves most), and the
/// condensed matrix's diagonal.
pub fn subframe_text(design: &str, axle: &str, report: &SubframeReport) -> String {
    let c = &report.condensed;
    let mut out = format!("{design}: the {axle} subframe\n\n");
    match (&report.frame, report.mass) {
        (Some(frame), Some(mass)) => {
            let _ = writeln!(
                out,
                "  a frame of {} members, {} nodes, {:.2} kg (steel unless given)",
                frame.members.len(),
                frame.nodes.len(),
                mass
            );
        }
        _ => {
            let _ = writeln!(out, "  an imported condensed matrix (no mass, so no modes)");
        }
    }
    let _ = writeln!(out, "\n  attachments ({}):", c.attachments.len());
    for (i, (a, at)) in c.attachments.iter().zip(&c.positions).enumerate() {
        let d = |k: usize| c.matrix[(6 * i + k, 6 * i + k)];
        let _ = writeln!(
            out,
            "    {:<24} at [{:.1}, {:.1}, {:.1}] mm   diagonal {:.3e} {:.3e} {:.3e} N/m, {:.3e} {:.3e} {:.3e} N·m/rad",
            a.name(),
            m_to_mm(at.x),
            m_to_mm(at.y),
            m_to_mm(at.z),
            d(0),
            d(1),
            d(2),
            d(3),
            d(4),
            d(5)
        );
    }
    for (title, modes) in [
        ("free-free (the six rigid modes left out)", &report.free),
        ("mounted on its bushings, the body fixed", &report.mounted),
    ] {
        if modes.is_empty() {
            continue;
        }
        let _ = writeln!(out, "\n  modes, {title}:");
        for (i, m) in modes.iter().enumerate() {
            let _ = writeln!(
                out,
                "    {:>2}  {:>9.2} Hz   largest at {}",
                i + 1,
                m.frequency_hz,
                report.largest_at(m)
            );
        }
    }
    out
}
