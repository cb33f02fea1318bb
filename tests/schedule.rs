//! Test schedules (`sweep --schedule`): rows of travel, roll and rack paired by index, each
//! reached by continuation from the row before. Checked against the single-motion sweeps and
//! the travel × rack grid at the same inputs (the pose at an input does not depend on the way
//! there on one branch), the pitch and heave arithmetic by hand, coarse rows against fine
//! ones, a lock, and damaged files.

mod common;

use common::{assert_near, axle, presets, sweep};
use hardpoint::io::schedule_csv::{ScheduleError, parse_schedule, write_schedule_csv};
use hardpoint::kinematics::{
    AxleInputs, AxlePosition, Design, Motion, PointId, Side, SolveOptions, SweepRange, SweepStep,
    TravelReference,
};

const WC: TravelReference = TravelReference::WheelCentre;

fn design(name: &str) -> Design {
    presets()
        .into_iter()
        .find(|(n, _)| n.contains(name))
        .expect("preset")
        .1
}

fn mm(v: f64) -> f64 {
    v * 1e-3
}

/// Camber, toe and the roll centre height of both wheels: what differs first if two poses do.
fn fingerprint(step: &SweepStep) -> Vec<f64> {
    let mut out = Vec::new();
    for side in [&step.metrics.left, &step.metrics.right] {
        out.extend([
            side.camber,
            side.toe,
            side.scrub_radius.expect("scrub radius"),
        ]);
        out.extend(side.wheel_center.to_array());
    }
    out
}

fn assert_same_pose(a: &SweepStep, b: &SweepStep, what: &str) {
    for (x, y) in fingerprint(a).into_iter().zip(fingerprint(b)) {
        assert_near(x, y, 1e-8, what);
    }
}

#[test]
fn rows_of_one_input_are_the_sweeps_at_those_inputs() {
    for name in ["saloon", "hatchback", "formula"] {
        let design = design(name);
        for position in [AxlePosition::Front, AxlePosition::Rear] {
            let model = axle(&design, position);
            let bump = sweep(&model, Motion::Bump, -40.0, 40.0, 10.0, WC);
            let roll = sweep(&model, Motion::Roll, -2.0, 2.0, 0.5, WC);
            // Out of order on purpose: each row is reached from the one before.
            let travels = [30.0, -40.0, 10.0, 40.0];
            let rows: Vec<AxleInputs> = travels
                .iter()
                .map(|t| AxleInputs {
                    travel: mm(*t),
                    ..AxleInputs::default()
                })
                .collect();
            let schedule = model
                .sweep_schedule(&rows, WC, &SolveOptions::default())
                .expect("schedule runs");
            assert!(schedule.failure.is_none(), "{name}: {:?}", schedule.failure);
            for (step, t) in schedule.steps.iter().zip(travels) {
                let at = bump
                    .steps
                    .iter()
                    .find(|s| (s.input - mm(t)).abs() < 1e-12)
                    .expect("sweep step");
                assert_same_pose(step, at, &format!("{name} {position:?} travel {t}"));
            }
            let rolls = [1.5, -2.0, 0.5];
            let rows: Vec<AxleInputs> = rolls
                .iter()
                .map(|r: &f64| AxleInputs {
                    roll: r.to_radians(),
                    ..AxleInputs::default()
                })
                .collect();
            let schedule = model
                .sweep_schedule(&rows, WC, &SolveOptions::default())
                .expect("schedule runs");
            for (step, r) in schedule.steps.iter().zip(rolls) {
                let at = roll
                    .steps
                    .iter()
                    .find(|s| (s.input - r.to_radians()).abs() < 1e-12)
                    .expect("roll step");
                assert_same_pose(step, at, &format!("{name} {position:?} roll {r}"));
            }
        }
    }
}

#[test]
fn travel_with_rack_rows_are_the_grid_at_those_inputs() {
    let design = design("saloon");
    let model = axle(&design, AxlePosition::Front);
    let range = |from: f64, to: f64, step: f64| SweepRange {
        from: mm(from),
        to: mm(to),
        step: mm(step),
    };
    let grid = model
        .sweep_grid(
            &range(-40.0, 40.0, 20.0),
            &range(-30.0, 30.0, 15.0),
            WC,
            &SolveOptions::default(),
        )
        .expect("grid");
    let pairs = [(40.0, -30.0), (-20.0, 15.0), (0.0, 30.0), (20.0, 0.0)];
    let rows: Vec<AxleInputs> = pairs
        .iter()
        .map(|(t, r)| AxleInputs {
            travel: mm(*t),
            rack: mm(*r),
            ..AxleInputs::default()
        })
        .collect();
    let schedule = model
        .sweep_schedule(&rows, WC, &SolveOptions::default())
        .expect("schedule");
    assert!(schedule.failure.is_none());
    for (step, (t, r)) in schedule.steps.iter().zip(pairs) {
        let (_, at_rack) = grid
            .iter()
            .find(|(rack, _)| (rack - mm(r)).abs() < 1e-12)
            .expect("rack row");
        let at = at_rack
            .steps
            .iter()
            .find(|s| (s.input - mm(t)).abs() < 1e-12)
            .expect("travel step");
        assert_same_pose(step, at, &format!("travel {t} rack {r}"));
    }
}

#[test]
fn one_coarse_row_reaches_the_pose_that_fine_rows_reach() {
    // 0 → (70 mm, 2°, 25 mm) in one row, or in 70 rows: continuation sub-steps as it must, so
    // the coarse schedule cannot jump to another assembly branch.
    let design = design("hatchback");
    for position in [AxlePosition::Front, AxlePosition::Rear] {
        let model = axle(&design, position);
        let target = AxleInputs {
            travel: mm(70.0),
            roll: 2f64.to_radians(),
            rack: if position == AxlePosition::Front {
                mm(25.0)
            } else {
                0.0
            },
        };
        let coarse = model
            .sweep_schedule(&[target], WC, &SolveOptions::default())
            .expect("coarse");
        let fine_rows: Vec<AxleInputs> = (1..=70)
            .map(|k| {
                let u = k as f64 / 70.0;
                AxleInputs {
                    travel: target.travel * u,
                    roll: target.roll * u,
                    rack: target.rack * u,
                }
            })
            .collect();
        let fine = model
            .sweep_schedule(&fine_rows, WC, &SolveOptions::default())
            .expect("fine");
        assert!(coarse.failure.is_none() && fine.failure.is_none());
        assert_same_pose(
            &coarse.steps[0],
            fine.steps.last().expect("rows"),
            &format!("{position:?}"),
        );
    }
}

#[test]
fn roll_rows_put_each_wheel_at_its_travel() {
    // z_L = travel − (t/2) tan φ, z_R = travel + (t/2) tan φ (CONVENTIONS.md "Motions"): read
    // back from the wheel-centre heights of the solved pose.
    let design = design("saloon");
    let model = axle(&design, AxlePosition::Front);
    let track = model.static_track();
    let row = AxleInputs {
        travel: mm(15.0),
        roll: 1.8f64.to_radians(),
        rack: mm(-12.0),
    };
    let schedule = model
        .sweep_schedule(&[row], WC, &SolveOptions::default())
        .expect("schedule");
    let step = &schedule.steps[0];
    let z = |side: Side| match side {
        Side::Left => step.metrics.left.wheel_center.z,
        Side::Right => step.metrics.right.wheel_center.z,
    };
    let z0 = design
        .front
        .as_ref()
        .expect("front")
        .hardpoints
        .get(PointId::WheelCenter)
        .expect("wc")
        .z;
    let half = 0.5 * track * row.roll.tan();
    assert_near(z(Side::Left) - z0, row.travel - half, 1e-9, "left travel");
    assert_near(z(Side::Right) - z0, row.travel + half, 1e-9, "right travel");
}

#[test]
fn pitch_and_heave_give_each_axle_its_travel() {
    // Pitch θ (+ nose down) about the wheelbase midpoint: the front axle (X = 0) moves into
    // bump by (L/2) tan θ, the rear (X = −L) into rebound by as much; heave adds to both.
    let text = "# heave and pitch\nheave_mm,pitch_deg\n10,0\n0,1\n-5,-2\n";
    let wheelbase = 2.7;
    let (front, lines) = parse_schedule(text, AxlePosition::Front, wheelbase).expect("front");
    let (rear, _) = parse_schedule(text, AxlePosition::Rear, wheelbase).expect("rear");
    assert_eq!(lines, vec![3, 4, 5]);
    let arm = |deg: f64| 0.5 * wheelbase * deg.to_radians().tan();
    for (k, (heave, pitch)) in [(10.0, 0.0), (0.0, 1.0), (-5.0, -2.0)]
        .into_iter()
        .enumerate()
    {
        assert_near(front[k].travel, mm(heave) + arm(pitch), 1e-15, "front");
        assert_near(rear[k].travel, mm(heave) - arm(pitch), 1e-15, "rear");
        assert_eq!((front[k].roll, front[k].rack), (0.0, 0.0));
    }
}

#[test]
fn a_row_past_the_lock_stops_the_schedule_and_says_where() {
    let design = design("saloon");
    let model = axle(&design, AxlePosition::Front);
    let bump = sweep(&model, Motion::Bump, 0.0, 2000.0, 50.0, WC);
    let lock = bump.failures.first().expect("bump locks").last_valid;
    let rows = [
        AxleInputs {
            travel: mm(20.0),
            ..AxleInputs::default()
        },
        AxleInputs {
            travel: lock + mm(100.0),
            ..AxleInputs::default()
        },
        AxleInputs::default(),
    ];
    let schedule = model
        .sweep_schedule(&rows, WC, &SolveOptions::default())
        .expect("schedule");
    assert_eq!(schedule.steps.len(), 1, "the row before the lock is kept");
    let failure = schedule.failure.expect("locks");
    assert_eq!(failure.row, 2);
    assert_near(failure.locked_at.travel, lock, 1e-6, "lock travel");
    assert!(failure.to_string().contains("schedule row 2"), "{failure}");
}

#[test]
fn a_schedule_writes_its_inputs_beside_the_metrics() {
    let design = design("saloon");
    let model = axle(&design, AxlePosition::Front);
    let (rows, _) = parse_schedule(
        "rack_mm,roll_deg\n-10,1\n10,-1\n",
        AxlePosition::Front,
        design.vehicle.wheelbase,
    )
    .expect("parses");
    let schedule = model
        .sweep_schedule(&rows, WC, &SolveOptions::default())
        .expect("runs");
    let csv = write_schedule_csv(
        &schedule,
        model.static_track(),
        hardpoint::io::convention::Convention::Iso,
    );
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    assert_eq!(
        &header[..5],
        ["row", "travel_mm", "roll_deg", "rack_mm", "camber_deg"]
    );
    assert_eq!(header.last(), Some(&"undefined"));
    let first: Vec<&str> = lines.next().expect("row").split(',').collect();
    assert_eq!(&first[..4], ["1", "0", "1", "-10"]);
    assert_eq!(first.len(), header.len());
    assert_eq!(lines.count(), 1);
}

#[test]
fn a_damaged_schedule_names_the_line_and_column() {
    let parse = |text: &str| parse_schedule(text, AxlePosition::Front, 2.7).map(|_| ());
    type Expect = fn(&ScheduleError) -> bool;
    let cases: [(&str, Expect); 8] = [
        ("", |e| matches!(e, ScheduleError::Empty)),
        ("travel_mm\n", |e| matches!(e, ScheduleError::NoRows)),
        (
            "travel_mm,camber_deg\n1,2\n",
            |e| matches!(e, ScheduleError::UnknownColumn { line: 1, name } if name == "camber_deg"),
        ),
        ("rack_mm,rack_mm\n1,2\n", |e| {
            matches!(e, ScheduleError::Duplicate { line: 1, .. })
        }),
        ("travel_mm,heave_mm\n1,2\n", |e| {
            matches!(e, ScheduleError::TravelAndHeave { line: 1 })
        }),
        ("# c\ntravel_mm,rack_mm\n1,2\n3\n", |e| {
            matches!(
                e,
                ScheduleError::FieldCount {
                    line: 4,
                    expected: 2,
                    found: 1
                }
            )
        }),
        ("travel_mm\n1\nNaN\n", |e| {
            matches!(
                e,
                ScheduleError::Number {
                    line: 3,
                    column: "travel_mm",
                    ..
                }
            )
        }),
        ("roll_deg\n95\n", |e| {
            matches!(
                e,
                ScheduleError::OutOfRange {
                    line: 2,
                    column: "roll_deg",
                    ..
                }
            )
        }),
    ];
    for (text, expected) in cases {
        let error = parse(text).expect_err(text);
        assert!(expected(&error), "{text:?}: {error}");
    }
    // Windows line ends read as any; a schedule longer than a sweep may be is refused.
    assert!(parse("travel_mm,rack_mm\r\n1,2\r\n").is_ok());
    let long = format!("travel_mm\n{}", "1\n".repeat(100_001));
    let error = parse(&long).expect_err("too long");
    assert!(
        matches!(error, ScheduleError::TooMany { line: 100_002 }),
        "{error}"
    );
}
