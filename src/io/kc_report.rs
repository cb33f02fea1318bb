//! The `kc` command's output: a test as CSV (docs/definitions.md "Compliance and K&C": the load
//! column first, then the left wheel's readings at the deflected state; the roll test adds the
//! camber to the road after the camber) and the gradient table as text or JSON.

use std::fmt::Write as _;

use serde_json::{Map, Value, json};

use crate::compliance::{KcGradient, KcReading, KcSweep, KcTest};

/// The CSV header of a test: the load, then the test's readings ([`KcReading`]).
pub fn kc_columns(test: KcTest) -> Vec<&'static str> {
    std::iter::once(test.load_column())
        .chain(KcReading::of(test).map(KcReading::key))
        .collect()
}

/// A number in its shortest round-trip form (`-0` as `0`).
fn number(v: f64) -> String {
    if v.is_finite() {
        format!("{}", v + 0.0)
    } else {
        String::new()
    }
}

/// The test as CSV, left wheel, in edge units.
pub fn kc_csv(sweep: &KcSweep) -> String {
    let mut out = kc_columns(sweep.test).join(",");
    out.push('\n');
    for step in &sweep.steps {
        // The load as the range gave it, to nine decimals (`-100`, not `-99.99999999999997`).
        let mut fields = vec![super::number::format_decimal(
            sweep.test.unit().from_si(step.load),
        )];
        fields
            .extend(KcReading::of(sweep.test).map(|r| r.value(step).map_or(String::new(), number)));
        let _ = writeln!(out, "{}", fields.join(","));
    }
    out
}

/// The gradient table for people; with a flexible subframe, the rigid subframe's figures
/// (`rigid_subframe`, the same axle with its subframe one rigid body) in a column between.
pub fn gradients_text(
    axle: &str,
    gradients: &[KcGradient],
    rigid_subframe: Option<&[KcGradient]>,
) -> String {
    let mut out = format!("{axle} axle K&C gradients (left wheel, slope at zero added load)\n\n");
    match rigid_subframe {
        Some(_) => {
            let _ = writeln!(
                out,
                "  {:<32} {:>12} {:>15} {:>12}",
                "", "flexible", "rigid subframe", "all-rigid"
            );
        }
        None => {
            let _ = writeln!(out, "  {:<32} {:>12} {:>12}", "", "compliant", "all-rigid");
        }
    }
    // Rounded first, so that a rounding of zero reads 0.0000, not -0.0000.
    let show = |v: Option<f64>| {
        v.map_or("∞".to_owned(), |v| {
            format!("{:.4}", (v * 1e4).round() / 1e4 + 0.0)
        })
    };
    for (i, g) in gradients.iter().enumerate() {
        match rigid_subframe.and_then(|r| r.get(i)) {
            Some(r) => {
                let _ = writeln!(
                    out,
                    "  {:<32} {:>12} {:>15} {:>12}",
                    g.name(),
                    show(g.compliant),
                    show(r.compliant),
                    show(g.kinematic)
                );
            }
            None => {
                let _ = writeln!(
                    out,
                    "  {:<32} {:>12} {:>12}",
                    g.name(),
                    show(g.compliant),
                    show(g.kinematic)
                );
            }
        }
    }
    out
}

/// The gradient table as JSON: `{"axle": .., "gradients": {name: {"compliant": x,
/// "kinematic": y_or_null}}}` (null = infinite), and `"rigid_subframe": z` beside them where the
/// subframe is flexible.
pub fn gradients_json(
    axle: &str,
    gradients: &[KcGradient],
    rigid_subframe: Option<&[KcGradient]>,
) -> String {
    let mut table = Map::new();
    for (i, g) in gradients.iter().enumerate() {
        let mut entry = json!({"compliant": g.compliant, "kinematic": g.kinematic});
        if let (Some(r), Some(object)) =
            (rigid_subframe.and_then(|r| r.get(i)), entry.as_object_mut())
        {
            object.insert("rigid_subframe".into(), json!(r.compliant));
        }
        table.insert(g.name().to_owned(), entry);
    }
    super::json::pretty(&json!({"axle": axle, "gradients": Value::Object(table)}))
}
