//! The PAC2002 Magic Formula on a real property file (Project Chrono's HMMWV tyre,
//! `tests/data/tyre/`): forces and moment at a few points against the formulas of
//! docs/definitions.md "Tyres" evaluated by hand (an independent evaluation, in double
//! precision, of the same equations), the side mirror, the relaxation lengths, the linear tyre,
//! and the `tyre` command's curves.

use hardpoint::io::tir::parse_tir;
use hardpoint::kinematics::Side;
use hardpoint::tyre::{LinearTyre, Pac2002, SlipState};

fn hmmwv() -> Pac2002 {
    let text = std::fs::read_to_string("tests/data/tyre/HMMWV_Pac02Tire.tir").expect("data");
    parse_tir(&text).expect("a PAC2002 file")
}

fn state(fz: f64, alpha_deg: f64, kappa: f64, gamma_deg: f64, side: Side) -> SlipState {
    SlipState {
        fz,
        slip_angle: alpha_deg.to_radians(),
        slip_ratio: kappa,
        inclination: gamma_deg.to_radians(),
        side,
    }
}

#[test]
fn forces_at_a_few_points_are_the_formulas_by_hand() {
    let tyre = hmmwv();
    // (F_z, α°, κ, γ°) → (F_x, F_y, M_z), by hand.
    let cases = [
        (
            (30000.0, 4.0, 0.0, 0.0),
            (-304.4552649469768, -10228.642691654906, 431.00450654802916),
        ),
        (
            (20000.0, -6.0, 0.05, 2.0),
            (8261.384493147485, 7440.347643564175, -136.12370972200458),
        ),
        (
            (35000.0, 0.0, -0.1, 0.0),
            (-18686.001285891667, -892.928385131565, 187.03642018495614),
        ),
        (
            (12000.0, 10.0, 0.2, -3.0),
            (7954.920884967509, -3589.405597392743, -219.55160716986268),
        ),
    ];
    for ((fz, alpha, kappa, gamma), (fx, fy, mz)) in cases {
        let f = tyre.forces(&state(fz, alpha, kappa, gamma, Side::Left));
        for (got, want, what) in [(f.fx, fx, "fx"), (f.fy, fy, "fy"), (f.mz, mz, "mz")] {
            assert!(
                (got - want).abs() <= 1e-9 * want.abs().max(1.0),
                "{what} at {fz} N, α {alpha}°, κ {kappa}, γ {gamma}°: {got} vs {want}"
            );
        }
    }
    // The file's tyre (TYRESIDE = LEFT) mounted on the right: its mirror, by hand too.
    let right = tyre.forces(&state(20000.0, -6.0, 0.05, 2.0, Side::Right));
    for (got, want) in [
        (right.fx, 7880.875264685288),
        (right.fy, 7741.972491749834),
        (right.mz, 26.019375943694712),
    ] {
        assert!(
            (got - want).abs() <= 1e-9 * want.abs().max(1.0),
            "{got} vs {want}"
        );
    }
}

#[test]
fn mirror_identities_hold_on_both_sides() {
    let tyre = hmmwv();
    for (alpha, kappa, gamma) in [(3.0, 0.0, 1.0), (-8.0, 0.1, -2.0), (12.0, -0.3, 4.0)] {
        let left = tyre.forces(&state(25000.0, alpha, kappa, gamma, Side::Left));
        let right = tyre.forces(&state(25000.0, -alpha, kappa, -gamma, Side::Right));
        assert!((left.fx - right.fx).abs() < 1e-9 * left.fx.abs().max(1.0));
        assert!((left.fy + right.fy).abs() < 1e-9 * left.fy.abs().max(1.0));
        assert!((left.mz + right.mz).abs() < 1e-9 * left.mz.abs().max(1.0));
    }
    // No load, no force.
    let none = tyre.forces(&state(0.0, 5.0, 0.1, 0.0, Side::Left));
    assert_eq!((none.fx, none.fy, none.mz), (0.0, 0.0, 0.0));
}

#[test]
fn relaxation_lengths_and_rolling_radius_are_the_formulas() {
    let tyre = hmmwv();
    let fz = 30000.0;
    let (fz0, r0) = (0.580904846 * 35000.0, 0.4699);
    let dfz = (fz - fz0) / fz0;
    let (sigma_alpha, sigma_kappa) = tyre.relaxation_lengths(fz, 0.0);
    let expected_alpha = 1.2 * (2.0 * (fz / (2.5 * fz0)).atan()).sin() * r0 * 0.580904846;
    let expected_kappa = fz * (1.5 + 1.4 * dfz) * (-dfz).exp() * (r0 / fz0);
    assert!(
        (sigma_alpha - expected_alpha).abs() < 1e-12,
        "{sigma_alpha}"
    );
    assert!(
        (sigma_kappa - expected_kappa).abs() < 1e-12,
        "{sigma_kappa}"
    );
    // R_e at a 20 mm deflection: R_0 − (F'_z0/C_z)(DREFF atan(BREFF ρ_d) + FREFF ρ_d).
    let rho_d = 0.02 * 1e6 / fz0;
    let expected = r0 - fz0 / 1e6 * (0.5 * (3.5 * rho_d).atan() - 0.005 * rho_d);
    assert!((tyre.effective_rolling_radius(0.02) - expected).abs() < 1e-12);
}

#[test]
fn the_linear_tyre_is_linear_and_odd() {
    let linear = LinearTyre {
        cornering_stiffness: 80000.0,
        camber_stiffness: 4000.0,
        static_load: 4000.0,
    };
    let f = linear.forces(&state(4000.0, 2.0, 0.01, 1.0, Side::Left));
    let expected = -(80000.0 * 2.0_f64.to_radians().tan() + 4000.0 * 1.0_f64.to_radians());
    assert!((f.fy - expected).abs() < 1e-9);
    assert!((f.fx - 15.0 * 4000.0 * 0.01).abs() < 1e-9);
    assert_eq!(f.mz, 0.0);
}

#[test]
fn the_tyre_command_writes_the_documented_curves() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args([
            "tyre",
            "tests/data/tyre/HMMWV_Pac02Tire.tir",
            "--fz-n",
            "30000",
            "--sweep",
            "slip-angle",
            "--from",
            "-10",
            "--to",
            "10",
            "--step",
            "1",
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let csv = String::from_utf8_lossy(&out.stdout).into_owned();
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("slip_angle_deg,slip_ratio,camber_deg,fz_n,fx_n,fy_n,mz_nm")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("a number")).collect())
        .collect();
    assert_eq!(rows.len(), 21);
    let at_four = rows.iter().find(|r| r[0] == 4.0).expect("the 4° row");
    assert!(
        (at_four[5] - -10228.642691654906).abs() < 1e-6,
        "{at_four:?}"
    );
    // A bad file names its line and key; another format is refused by name.
    let dir = std::env::temp_dir().join(format!("hardpoint-tyre-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("dir");
    let bad = dir.join("mf61.tir");
    std::fs::write(
        &bad,
        std::fs::read_to_string("tests/data/tyre/HMMWV_Pac02Tire.tir")
            .unwrap()
            .replace("'PAC2002'", "'MF_61'"),
    )
    .expect("writes");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args([
            "tyre",
            bad.to_str().unwrap(),
            "--fz-n",
            "1000",
            "--sweep",
            "slip-ratio",
            "--from",
            "0",
            "--to",
            "0.1",
            "--step",
            "0.01",
        ])
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("line 15") && err.contains("PROPERTY_FILE_FORMAT") && err.contains("MF_61"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
