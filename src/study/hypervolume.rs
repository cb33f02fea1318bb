//! Hypervolume (Zitzler & Thiele 1998): the measure of the objective space, minimised, that a
//! set of points dominates and that dominates a reference point. Exact for two objectives (a
//! sweep along the first) and three (slices along the third, each a two-objective sweep:
//! O(n² log n), ample for a population); `None` for more.

/// The hypervolume of `points` (each `objectives.len()` long) up to `reference`.
pub fn hypervolume(points: &[Vec<f64>], reference: &[f64]) -> Option<f64> {
    let inside: Vec<&Vec<f64>> = points
        .iter()
        .filter(|p| p.len() == reference.len() && p.iter().zip(reference).all(|(v, r)| v < r))
        .collect();
    match reference.len() {
        1 => Some(
            inside
                .iter()
                .map(|p| reference[0] - p[0])
                .fold(0.0, f64::max),
        ),
        2 => Some(area(
            inside.iter().map(|p| (p[0], p[1])).collect(),
            reference,
        )),
        3 => {
            let mut by_z: Vec<&Vec<f64>> = inside;
            by_z.sort_by(|a, b| a[2].total_cmp(&b[2]));
            let mut volume = 0.0;
            for (i, p) in by_z.iter().enumerate() {
                let top = by_z.get(i + 1).map_or(reference[2], |q| q[2]);
                if top > p[2] {
                    let slice = by_z[..=i].iter().map(|q| (q[0], q[1])).collect();
                    volume += area(slice, reference) * (top - p[2]);
                }
            }
            Some(volume)
        }
        _ => None,
    }
}

/// The area two-objective points dominate up to `reference`: sorted by the first objective,
/// each point adds the strip from its first objective to the reference, between its second
/// objective and the lowest second objective seen so far.
fn area(mut points: Vec<(f64, f64)>, reference: &[f64]) -> f64 {
    points.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut lowest = reference[1];
    let mut total = 0.0;
    for (x, y) in points {
        if y < lowest {
            total += (reference[0] - x) * (lowest - y);
            lowest = y;
        }
    }
    total
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_by_hand() {
        // One point: its box. Two in a staircase: two boxes less their overlap.
        assert_eq!(hypervolume(&[vec![0.5, 0.5]], &[1.0, 1.0]), Some(0.25));
        let two = [vec![0.0, 0.5], vec![0.5, 0.0]];
        assert_eq!(hypervolume(&two, &[1.0, 1.0]), Some(0.5 + 0.5 - 0.25));
        // A dominated point and one outside the reference add nothing.
        let more = [
            two[0].clone(),
            two[1].clone(),
            vec![0.6, 0.6],
            vec![2.0, -1.0],
        ];
        assert_eq!(hypervolume(&more, &[1.0, 1.0]), Some(0.75));
        // Three objectives: the unit cube's corner boxes of two points.
        let cube = [vec![0.0, 0.0, 0.5], vec![0.5, 0.5, 0.0]];
        let v = hypervolume(&cube, &[1.0, 1.0, 1.0]).expect("3-D");
        assert!((v - (0.5 + 0.25 - 0.125)).abs() < 1e-15, "{v}");
    }
}
