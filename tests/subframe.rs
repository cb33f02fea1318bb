//! The flexible subframe (docs/definitions.md "Flexible subframe"): the frame element against
//! closed forms, the condensation's identities, the modes against the Euler–Bernoulli beam,
//! the Lanczos modes against a dense eigen-solve, and the K&C rig with the superelement.

mod common;

use glam::DVec3;
use hardpoint::compliance::frame::{Attachment, FrameError, FrameModel};
use hardpoint::compliance::modes::{NodeSpring, modes};
use hardpoint::kinematics::{FrameSpec, MemberEnd, MemberSpec, PointId, STEEL, Section, Side};
use nalgebra::DMatrix;

fn end(name: &str) -> MemberEnd {
    match name.strip_suffix(".right") {
        Some(stem) => MemberEnd {
            name: stem.into(),
            right: true,
        },
        None => MemberEnd {
            name: name.into(),
            right: false,
        },
    }
}

fn member(from: &str, to: &str, section: Section, orientation: Option<DVec3>) -> MemberSpec {
    MemberSpec {
        from: end(from),
        to: end(to),
        section,
        orientation,
        e: STEEL.0,
        g: STEEL.1,
        density: STEEL.2,
    }
}

const TUBE: Section = Section::Tube {
    outer: 0.04,
    wall: 0.003,
};

/// An unequal section, so the two bending planes differ.
const BAR: Section = Section::General {
    area: 4e-4,
    iy: 3e-8,
    iz: 8e-8,
    j: 5e-8,
};

fn attachment(point: PointId) -> Attachment {
    Attachment {
        point,
        side: Side::Left,
    }
}

/// A cantilever from `lca_front` to `lca_rear` along a skew direction, with an interior node
/// (so the condensation has something to eliminate).
fn cantilever() -> (FrameModel, DVec3, DVec3, f64) {
    let a = DVec3::new(0.1, 0.3, 0.2);
    let b = a + DVec3::new(0.5, 0.2, -0.1);
    let spec = FrameSpec {
        nodes: vec![("mid".into(), a.lerp(b, 0.4))],
        members: vec![
            member("lca_front", "mid", BAR, Some(DVec3::Z)),
            member("mid", "lca_rear", BAR, Some(DVec3::Z)),
        ],
    };
    // A node off y = 0 is mirrored; its twin on no member is an error.
    let frame = FrameModel::build(
        &spec,
        &[
            (attachment(PointId::LcaFront), a),
            (attachment(PointId::LcaRear), b),
        ],
    );
    match frame {
        Err(FrameError::Unused(name)) => assert_eq!(name, "mid.right"),
        other => panic!("expected the unused twin named, got {other:?}"),
    }
    let spec = FrameSpec {
        nodes: vec![],
        members: vec![member("lca_front", "lca_rear", BAR, Some(DVec3::Z))],
    };
    let frame = FrameModel::build(
        &spec,
        &[
            (attachment(PointId::LcaFront), a),
            (attachment(PointId::LcaRear), b),
        ],
    )
    .expect("builds");
    (frame, a, b, (b - a).length())
}

#[test]
fn a_cantilever_has_the_closed_form_tip_compliance() {
    let (frame, a, b, l) = cantilever();
    let kc = frame.condensed().matrix;
    assert_eq!(kc.nrows(), 12);
    // Held at the root: the tip block's inverse is the tip compliance.
    let tip = kc.view((6, 6), (6, 6)).into_owned();
    let compliance = tip.try_inverse().expect("a held cantilever is stiff");
    let x = (b - a).normalize();
    let y = (DVec3::Z - x * x.z).normalize();
    let z = x.cross(y);
    let along = |m: &DMatrix<f64>, d: DVec3, offset: usize| {
        let v = nalgebra::DVector::from_fn(6, |i, _| {
            if i >= offset && i < offset + 3 {
                d[i - offset]
            } else {
                0.0
            }
        });
        (v.transpose() * m * v)[0]
    };
    let (area, iy, iz, j) = BAR.properties();
    let (e, g) = (STEEL.0, STEEL.1);
    let close = |got: f64, want: f64, what: &str| {
        assert!(
            (got - want).abs() < 1e-9 * want,
            "{what}: {got:e} against {want:e}"
        );
    };
    close(along(&compliance, x, 0), l / (e * area), "axial L/EA");
    close(
        along(&compliance, y, 0),
        l.powi(3) / (3.0 * e * iz),
        "L³/3EI_z",
    );
    close(
        along(&compliance, z, 0),
        l.powi(3) / (3.0 * e * iy),
        "L³/3EI_y",
    );
    close(along(&compliance, x, 3), l / (g * j), "torsion L/GJ");
}

/// A ladder: two side rails of three nodes each, cross members, a diagonal; the attachments at
/// its corners.
fn ladder() -> FrameModel {
    let p = |x: f64, y: f64, z: f64| DVec3::new(x, y, z);
    let attachments = [
        (PointId::LcaFront, p(0.25, 0.36, 0.12)),
        (PointId::LcaRear, p(-0.17, 0.36, 0.15)),
        (PointId::SubframeFront, p(0.30, 0.42, 0.15)),
        (PointId::SubframeRear, p(-0.26, 0.44, 0.17)),
    ];
    let mut placed = Vec::new();
    for (point, at) in attachments {
        for side in [Side::Left, Side::Right] {
            let at = if side == Side::Right {
                DVec3::new(at.x, -at.y, at.z)
            } else {
                at
            };
            placed.push((Attachment { point, side }, at));
        }
    }
    let spec = FrameSpec {
        nodes: vec![
            ("rail_front".into(), p(0.30, 0.30, 0.14)),
            ("rail_mid".into(), p(0.0, 0.32, 0.14)),
            ("rail_rear".into(), p(-0.26, 0.34, 0.16)),
        ],
        members: vec![
            member("rail_front", "rail_mid", TUBE, None),
            member("rail_mid", "rail_rear", TUBE, None),
            member("rail_front", "rail_front.right", TUBE, None),
            member("rail_rear", "rail_rear.right", TUBE, None),
            member("rail_mid", "rail_rear.right", TUBE, None),
            member("rail_front", "lca_front", TUBE, None),
            member("rail_rear", "lca_rear", TUBE, None),
            member("rail_front", "subframe_front", TUBE, None),
            member("rail_rear", "subframe_rear", TUBE, None),
        ],
    };
    FrameModel::build(&spec, &placed).expect("the ladder builds")
}

#[test]
fn the_condensed_matrix_is_symmetric_with_six_rigid_modes() {
    let frame = ladder();
    assert_eq!(frame.members.len(), 2 * 2 + 2 + 1 + 2 * 4);
    let kc = frame.condensed().matrix;
    assert_eq!(kc.nrows(), 6 * 8);
    assert!((&kc - kc.transpose()).amax() <= 1e-12 * kc.amax());
    let mut eigenvalues: Vec<f64> = kc.symmetric_eigen().eigenvalues.iter().copied().collect();
    eigenvalues.sort_by(f64::total_cmp);
    let largest = eigenvalues[eigenvalues.len() - 1];
    for (i, lambda) in eigenvalues.iter().enumerate() {
        if i < 6 {
            assert!(lambda.abs() < 1e-9 * largest, "rigid mode {i}: {lambda:e}");
        } else {
            assert!(*lambda > 1e-7 * largest, "elastic mode {i}: {lambda:e}");
        }
    }
}

#[test]
fn condensed_and_full_models_give_the_same_attachment_displacements() {
    let frame = ladder();
    let kc = frame.condensed().matrix;
    let (k, _) = frame.stiffness(1);
    let na = kc.nrows();
    let n = k.nrows();
    // Loads at the attachments (any, self-equilibrated or not: the first attachment is held).
    let loads = nalgebra::DVector::from_fn(na, |i, _| ((i * 7 + 3) % 11) as f64 * 100.0 - 500.0);
    let held = |m: &DMatrix<f64>| m.view((6, 6), (m.nrows() - 6, m.ncols() - 6)).into_owned();
    let condensed = held(&kc)
        .lu()
        .solve(&loads.rows(6, na - 6).into_owned())
        .expect("held, the condensed matrix is regular");
    let mut full_loads = nalgebra::DVector::zeros(n - 6);
    full_loads
        .rows_mut(0, na - 6)
        .copy_from(&loads.rows(6, na - 6));
    let full = held(&k)
        .lu()
        .solve(&full_loads)
        .expect("held, the frame is stiff");
    let diff = (&condensed - full.rows(0, na - 6)).amax();
    assert!(diff < 1e-9 * condensed.amax(), "{diff:e}");
}

#[test]
fn a_free_free_beam_has_the_euler_bernoulli_first_bending_frequency() {
    let l = 0.8;
    let spec = FrameSpec {
        nodes: vec![
            ("a".into(), DVec3::new(0.0, 0.0, 0.2)),
            ("b".into(), DVec3::new(l, 0.0, 0.2)),
        ],
        members: vec![member("a", "b", TUBE, None)],
    };
    let frame = FrameModel::build(&spec, &[]).expect("builds");
    let (found, _) = modes(&frame, &[], 6).expect("modes");
    let (area, i, _, _) = TUBE.properties();
    let expected = 4.730_040_7_f64.powi(2) / (std::f64::consts::TAU * l * l)
        * (STEEL.0 * i / (STEEL.2 * area)).sqrt();
    // A round tube bends alike in both planes: the first two modes are that frequency.
    for mode in &found[..2] {
        let error = (mode.frequency_hz - expected).abs() / expected;
        assert!(
            error < 2e-4,
            "{} Hz against {expected} Hz",
            mode.frequency_hz
        );
    }
    assert!(found[2].frequency_hz > 2.0 * expected);
}

#[test]
fn lanczos_finds_the_dense_solution_free_and_mounted() {
    let frame = ladder();
    let (k, m) = frame.stiffness(hardpoint::compliance::modes::MODE_SPLIT);
    let mount = |node: usize| NodeSpring {
        node,
        translational: glam::DMat3::from_diagonal(DVec3::new(2e6, 3e6, 4e6)),
        rotational: glam::DMat3::from_diagonal(DVec3::splat(500.0)),
    };
    let springs: Vec<NodeSpring> = [4, 5, 6, 7].map(mount).to_vec();
    for (springs, skip) in [(&[][..], 6), (&springs[..], 0)] {
        let mut k = k.clone();
        for s in springs {
            for r in 0..3 {
                for c in 0..3 {
                    k[(6 * s.node + r, 6 * s.node + c)] += s.translational.col(c)[r];
                    k[(6 * s.node + 3 + r, 6 * s.node + 3 + c)] += s.rotational.col(c)[r];
                }
            }
        }
        // Dense: L⁻¹ K L⁻ᵀ with M = L Lᵀ.
        let chol = m.clone().cholesky().expect("the mass is positive definite");
        let l_inv = chol.l().try_inverse().expect("regular");
        let reduced = &l_inv * &k * l_inv.transpose();
        let mut dense: Vec<f64> = reduced
            .symmetric_eigen()
            .eigenvalues
            .iter()
            .copied()
            .collect();
        dense.sort_by(f64::total_cmp);
        let (found, _) = modes(&frame, springs, 8).expect("modes");
        for (mode, lambda) in found.iter().zip(&dense[skip..]) {
            let f = lambda.max(0.0).sqrt() / std::f64::consts::TAU;
            assert!(
                (mode.frequency_hz - f).abs() < 1e-6 * f,
                "{} Hz against {f} Hz",
                mode.frequency_hz
            );
        }
    }
}

#[test]
fn bad_frames_name_what_is_wrong() {
    let a = DVec3::new(0.1, 0.3, 0.2);
    let at = [(attachment(PointId::LcaFront), a)];
    let spec = |members| FrameSpec {
        nodes: vec![("n1".into(), DVec3::new(0.3, 0.3, 0.2))],
        members,
    };
    let err = FrameModel::build(&spec(vec![member("lca_front", "nowhere", TUBE, None)]), &at)
        .unwrap_err();
    assert!(err.to_string().contains("member 1: `nowhere`"), "{err}");
    let err =
        FrameModel::build(&spec(vec![member("n1", "n1.right", TUBE, None)]), &at).unwrap_err();
    assert_eq!(
        err,
        FrameError::Disconnected("lca_front.left".into()),
        "{err}"
    );
    let zero = FrameSpec {
        nodes: vec![("n1".into(), a)],
        members: vec![member("lca_front", "n1", TUBE, None)],
    };
    let err = FrameModel::build(&zero, &at).unwrap_err();
    assert!(
        matches!(err, FrameError::ZeroLength { member: 1, .. }),
        "{err}"
    );
    // A truss member (no bending or torsion to speak of) leaves its free end a mechanism.
    let truss = Section::General {
        area: 1e-4,
        iy: 1e-30,
        iz: 1e-30,
        j: 1e-30,
    };
    let err = FrameModel::build(
        &FrameSpec {
            nodes: vec![("n1".into(), DVec3::new(0.3, 0.0, 0.2))],
            members: vec![member("lca_front", "n1", truss, None)],
        },
        &at,
    )
    .unwrap_err();
    assert_eq!(err, FrameError::Mechanism("n1".into()), "{err}");
}

fn flexible_saloon() -> hardpoint::kinematics::Design {
    hardpoint::io::presets::preset("saloon_flexible_subframe")
        .expect("shipped")
        .expect("parses")
}

/// The figures a K&C summary gives, by name.
fn kc_figures(design: &hardpoint::kinematics::Design) -> Vec<(&'static str, Option<f64>)> {
    hardpoint::compliance::gradients(design, hardpoint::kinematics::AxlePosition::Front)
        .expect("the rig runs")
        .iter()
        .map(|g| (g.name(), g.compliant))
        .collect()
}

#[test]
fn stiff_members_give_the_rigid_subframes_kc_results() {
    let design = flexible_saloon();
    let mut stiff = design.clone();
    if let Some(hardpoint::kinematics::SubframeElastic::Frame(frame)) = stiff
        .front
        .as_mut()
        .and_then(|a| a.compliance.subframe.as_mut())
        .and_then(|s| s.elastic.as_mut())
    {
        for m in &mut frame.members {
            m.e *= 1e6;
            m.g *= 1e6;
        }
    } else {
        panic!("the preset's front subframe is a frame");
    }
    let rigid = kc_figures(&design.with_rigid_subframes());
    let stiff = kc_figures(&stiff);
    let flexible = kc_figures(&design);
    // A million times stiffer members leave a millionth of the frame's share of the compliance:
    // the rigid subframe's figures to 1e-5 relative.
    for ((name, r), (_, s)) in rigid.iter().zip(&stiff) {
        let (r, s) = (r.expect("finite"), s.expect("finite"));
        assert!(
            (r - s).abs() <= 1e-5 * r.abs().max(1e-3),
            "{name}: rigid {r}, stiff members {s}"
        );
    }
    // And the real tubes are softer, laterally and in roll, the compliance camber larger.
    let get = |table: &[(&str, Option<f64>)], name: &str| {
        table
            .iter()
            .find(|(n, _)| *n == name)
            .and_then(|(_, v)| *v)
            .expect("figure")
    };
    for name in ["lateral_stiffness_n_per_mm", "roll_stiffness_nm_per_deg"] {
        assert!(get(&flexible, name) < get(&rigid, name), "{name}");
    }
    let camber = "compliance_camber_deg_per_kn";
    assert!(get(&flexible, camber).abs() > get(&rigid, camber).abs());
}

/// The preset with its frame replaced by `file` (in `folder`), read as the CLI reads a design.
fn imported(
    design: &hardpoint::kinematics::Design,
    folder: &std::path::Path,
    file: &str,
    grids: Vec<(String, String)>,
) -> Result<hardpoint::kinematics::Design, String> {
    let mut design = design.clone();
    let sf = design
        .front
        .as_mut()
        .and_then(|a| a.compliance.subframe.as_mut())
        .expect("a front subframe");
    sf.elastic = Some(hardpoint::kinematics::SubframeElastic::Condensed(
        hardpoint::kinematics::CondensedSpec {
            file: file.into(),
            matrix_name: None,
            grids,
            length_to_m: 1.0,
            force_to_n: 1.0,
            matrix: None,
        },
    ));
    let text = hardpoint::io::design_file::write_design(&design);
    let mut back = hardpoint::io::parse_design(&text).map_err(|e| e.to_string())?;
    hardpoint::io::stiffness_file::read_stiffness_files(&mut back, folder)
        .map_err(|e| e.to_string())?;
    Ok(back)
}

#[test]
fn a_dmig_punch_and_a_csv_written_from_the_matrix_read_back_to_it() {
    use hardpoint::io::stiffness_file::{read_dmig, write_dmig};
    let design = flexible_saloon();
    let axle = design.front.as_ref().expect("front");
    let condensed = hardpoint::compliance::frame::condensed_of_axle(axle)
        .expect("builds")
        .expect("flexible");
    let names: Vec<String> = condensed.attachments.iter().map(|a| a.name()).collect();
    let punch = write_dmig("KAAX", &names, &condensed.matrix, 101);
    let folder = std::env::temp_dir().join(format!("hardpoint-dmig-{}", std::process::id()));
    std::fs::create_dir_all(&folder).expect("temp folder");
    std::fs::write(folder.join("subframe.pch"), &punch).expect("written");
    let grids: Vec<(String, String)> = names
        .iter()
        .enumerate()
        .map(|(i, n)| ((101 + i).to_string(), n.clone()))
        .collect();
    let back = imported(&design, &folder, "subframe.pch", grids.clone()).expect("reads");
    let read = hardpoint::compliance::frame::condensed_of_axle(back.front.as_ref().expect("front"))
        .expect("reads")
        .expect("flexible");
    let scale = condensed.matrix.amax();
    assert!((&read.matrix - &condensed.matrix).amax() < 1e-9 * scale);
    // The same K&C figures as the frame it came from.
    for ((name, a), (_, b)) in kc_figures(&design).iter().zip(&kc_figures(&back)) {
        let (a, b) = (a.expect("finite"), b.expect("finite"));
        assert!(
            (a - b).abs() <= 1e-7 * a.abs().max(1e-3),
            "{name}: {a} vs {b}"
        );
    }
    // A CSV labelled by attachment, no grid map.
    let mut csv = String::from("dof");
    let label = |i: usize| format!("{}:{}", names[i / 6], i % 6 + 1);
    for c in 0..condensed.matrix.ncols() {
        csv.push_str(&format!(",{}", label(c)));
    }
    csv.push('\n');
    for r in 0..condensed.matrix.nrows() {
        csv.push_str(&label(r));
        for c in 0..condensed.matrix.ncols() {
            csv.push_str(&format!(",{:e}", condensed.matrix[(r, c)]));
        }
        csv.push('\n');
    }
    std::fs::write(folder.join("subframe.csv"), &csv).expect("written");
    let back = imported(&design, &folder, "subframe.csv", Vec::new()).expect("reads");
    let read = hardpoint::compliance::frame::condensed_of_axle(back.front.as_ref().expect("front"))
        .expect("reads")
        .expect("flexible");
    assert!((&read.matrix - &condensed.matrix).amax() < 1e-12 * scale);
    // Small field and free field say the same as large field.
    let small = "DMIG    KAAX    0       6       2\nDMIG    KAAX    7       2               7       2       1.5+6\n        8       2       -2.5+5\n";
    let free = "DMIG,KAAX,0,6,2\nDMIG,KAAX,7,2,,7,2,1.5+6\n+,8,2,-2.5+5\n";
    for text in [small, free] {
        let terms = read_dmig(text, Some("KAAX")).expect("reads");
        assert_eq!(terms.len(), 3, "{text}");
        assert!(
            terms
                .iter()
                .any(|t| t.0 == ("8".into(), 2) && t.1 == ("7".into(), 2) && t.2 == -2.5e5)
        );
        assert!(
            terms
                .iter()
                .any(|t| t.0 == ("7".into(), 2) && t.1 == ("8".into(), 2) && t.2 == -2.5e5)
        );
    }
    // Damaged files name the line.
    let bad_number = punch.replacen("D+08", "Q+08", 1);
    std::fs::write(folder.join("bad.pch"), &bad_number).expect("written");
    let err = imported(&design, &folder, "bad.pch", grids.clone()).unwrap_err();
    assert!(
        err.contains("bad.pch: line 14") && err.contains("is not a number"),
        "{err}"
    );
    let truncated: String = punch.lines().take(11).collect::<Vec<_>>().join("\n");
    std::fs::write(folder.join("short.pch"), truncated).expect("written");
    let err = imported(&design, &folder, "short.pch", grids.clone()).unwrap_err();
    assert!(err.contains("no DMIG card"), "{err}");
    // Cut short mid-matrix: what is left is no stiffness, and says so.
    let half: String = punch.lines().take(900).collect::<Vec<_>>().join("\n");
    std::fs::write(folder.join("half.pch"), half).expect("written");
    let design_half = imported(&design, &folder, "half.pch", grids.clone()).expect("reads");
    let err =
        hardpoint::compliance::frame::condensed_of_axle(design_half.front.as_ref().expect("front"))
            .unwrap_err()
            .to_string();
    assert!(
        err.contains("not a stiffness") && err.contains("is the file complete?"),
        "{err}"
    );
    let err = imported(&design, &folder, "subframe.pch", grids[1..].to_vec()).unwrap_err();
    assert!(
        err.contains("grid 101 is not in the subframe's grids"),
        "{err}"
    );
    // A grid mapped to a point the subframe does not carry.
    let mut strange = grids.clone();
    strange[0].1 = "uca_front.left".into();
    let odd = imported(&design, &folder, "subframe.pch", strange).expect("reads");
    let err = hardpoint::compliance::frame::condensed_of_axle(odd.front.as_ref().expect("front"))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("`uca_front.left`, which the subframe neither carries"),
        "{err}"
    );
    // The file's units are required.
    let text = hardpoint::io::design_file::write_design(&back);
    let without: String = text
        .lines()
        .filter(|l| !l.starts_with("length_unit"))
        .map(|l| format!("{l}\n"))
        .collect();
    let err = hardpoint::io::parse_design(&without).unwrap_err();
    assert_eq!(
        err.key.as_deref(),
        Some("front.subframe.length_unit"),
        "{err}"
    );
    let err = imported(&design, &folder, "missing.pch", grids).unwrap_err();
    assert!(
        err.contains("missing.pch") && err.contains("cannot read"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&folder);
}

/// The program's standard output for `args`, and whether it succeeded.
fn hardpoint_run(args: &[&str]) -> (Vec<u8>, bool, String) {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    (out.stdout, out.status.success(), stderr)
}

/// The program's output for `args`, which must succeed.
fn hardpoint(args: &[&str]) -> Vec<u8> {
    let (out, ok, stderr) = hardpoint_run(args);
    assert!(ok, "{args:?}: {stderr}");
    out
}

fn hardpoint_json(args: &[&str]) -> serde_json::Value {
    serde_json::from_slice(&hardpoint(args)).expect("JSON")
}

#[test]
fn the_subframe_command_reports_attachments_matrix_mass_and_modes() {
    let v = hardpoint_json(&[
        "subframe",
        "presets/saloon_flexible_subframe.toml",
        "--axle",
        "front",
        "--json",
    ]);
    let attachments = v["attachments"].as_array().expect("attachments");
    assert_eq!(attachments.len(), 10);
    assert_eq!(attachments[0], "lca_front.left");
    assert_eq!(attachments[1], "lca_front.right");
    assert_eq!(
        v["dof"],
        serde_json::json!(["x", "y", "z", "rx", "ry", "rz"])
    );
    let matrix = v["matrix_si"].as_array().expect("matrix");
    assert_eq!(matrix.len(), 60);
    assert!(
        matrix
            .iter()
            .all(|row| row.as_array().is_some_and(|r| r.len() == 60))
    );
    for key in ["modes_free_hz", "modes_mounted_hz"] {
        let modes = v[key].as_array().expect(key);
        assert!(modes.len() >= 6, "{key}");
        let hz: Vec<f64> = modes.iter().filter_map(|m| m.as_f64()).collect();
        assert!(
            hz.windows(2).all(|w| w[0] <= w[1] && w[0] > 1.0),
            "{key}: {hz:?}"
        );
    }
    // The mass by hand: ρ A L of each tube, the mirrored members twice.
    let design = flexible_saloon();
    let axle = design.front.as_ref().expect("front");
    let point = |name: &str, right: bool| -> DVec3 {
        let nodes = [
            ("rail_front", DVec3::new(0.300, 0.390, 0.140)),
            ("rail_mid", DVec3::new(0.040, 0.385, 0.138)),
            ("rail_rear", DVec3::new(-0.200, 0.392, 0.160)),
        ];
        let p = nodes
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, p)| *p)
            .or_else(|| PointId::from_name(name).and_then(|id| axle.hardpoints.get(id)))
            .expect("a node or point");
        if right { DVec3::new(p.x, -p.y, p.z) } else { p }
    };
    let tube = |d: f64, t: f64| std::f64::consts::PI * (d * d - (d - 2.0 * t).powi(2)) / 4.0;
    let rail = tube(0.050, 0.0025);
    let cross = tube(0.060, 0.003);
    let bracket = tube(0.040, 0.003);
    let length = |a: &str, b: &str, right: bool| (point(a, false) - point(b, right)).length();
    let mass = STEEL.2
        * (2.0
            * rail
            * (length("rail_front", "rail_mid", false) + length("rail_mid", "rail_rear", false))
            + cross
                * (length("rail_front", "rail_front", true)
                    + length("rail_rear", "rail_rear", true))
            + 2.0
                * bracket
                * (length("rail_front", "subframe_front", false)
                    + length("rail_rear", "subframe_rear", false)
                    + length("rail_front", "lca_front", false)
                    + length("rail_rear", "lca_rear", false)
                    + length("rail_rear", "tierod_inner", false)));
    let reported = v["mass_kg"].as_f64().expect("mass");
    assert!(
        (reported - mass).abs() < 1e-9 * mass,
        "{reported} vs {mass}"
    );
    // A rigid subframe has nothing to report, and says so.
    let (_, ok, stderr) = hardpoint_run(&["subframe", "presets/saloon_subframe.toml"]);
    assert!(!ok);
    assert!(stderr.contains("the subframe is rigid"), "{stderr}");
}

#[test]
fn kc_handling_and_the_shipped_study_set_the_flexible_subframe_beside_the_rigid_one() {
    let design = "presets/saloon_flexible_subframe.toml";
    let kc = hardpoint_json(&["kc", design, "--json"]);
    let lateral = &kc["gradients"]["lateral_stiffness_n_per_mm"];
    let (flexible, rigid) = (
        lateral["compliant"].as_f64().expect("flexible"),
        lateral["rigid_subframe"].as_f64().expect("rigid subframe"),
    );
    assert!(flexible < rigid, "{flexible} vs {rigid}");
    let handling = hardpoint_json(&["handling", design, "--json"]);
    let effect = &handling["subframe_effect"];
    let f1 = |k: &str| effect[k]["f1_yaw_rate_gain_per_s"].as_f64().expect("f1");
    assert!(f1("flexible") != f1("rigid_subframe"));
    // The rigid preset has no subframe effect to report.
    let rigid = hardpoint_json(&["handling", "presets/saloon_subframe.toml", "--json"]);
    assert!(rigid.get("subframe_effect").is_none());
    // The shipped NSGA-II study of the flexible subframe's bushings runs.
    let out = hardpoint(&[
        "study",
        "presets/studies/flexible_subframe_bushings.toml",
        "optimise",
        "--population",
        "8",
        "--generations",
        "2",
    ]);
    let front = String::from_utf8_lossy(&out);
    assert!(
        front
            .lines()
            .next()
            .is_some_and(|h| h.contains("handling.at_0_5_hz.lateral_acceleration_delay_s"))
    );
    assert!(front.lines().count() > 1);
}

#[test]
fn member_sections_are_design_paths() {
    use hardpoint::design_path::DesignPath;
    let mut design = flexible_saloon();
    let path =
        DesignPath::resolve("front.subframe.members.1.tube_wall_mm", &design).expect("resolves");
    assert_eq!(path.get(&design), Some(2.5));
    path.set(&mut design, 3.0).expect("sets");
    let member = |d: &hardpoint::kinematics::Design| match d
        .front
        .as_ref()
        .and_then(|a| a.compliance.subframe.as_ref())
        .and_then(|s| s.elastic.as_ref())
    {
        Some(hardpoint::kinematics::SubframeElastic::Frame(f)) => f.members[0].section,
        _ => panic!("a frame"),
    };
    assert_eq!(
        member(&design),
        Section::Tube {
            outer: 0.05,
            wall: 0.003
        }
    );
    assert!(
        DesignPath::all(&design).contains(&"front.subframe.members.9.density_kg_m3".to_owned())
    );
    let err = DesignPath::resolve("front.subframe.members.10.tube_od_mm", &design).unwrap_err();
    assert!(err.to_string().contains("no such member"), "{err}");
    let err = DesignPath::resolve("front.subframe.members.1.iy_mm4", &design).unwrap_err();
    assert!(
        err.to_string().contains("tube_od_mm, tube_wall_mm"),
        "{err}"
    );
}

#[test]
fn the_full_vehicle_ramp_steer_feels_the_flexible_subframe() {
    let gradient = |design: &str| {
        // A run that ends with a wheel lifted exits 1, its figures written all the same.
        let (out, _, _) = hardpoint_run(&[
            "simulate",
            design,
            "--manoeuvre",
            "ramp-steer",
            "--linear-tyres",
            "--json",
        ]);
        let v: serde_json::Value = serde_json::from_slice(&out).expect("JSON");
        v["understeer_gradient_deg_per_g"]
            .as_f64()
            .expect("understeer gradient")
    };
    let rigid = gradient("presets/saloon_subframe.toml");
    let flexible = gradient("presets/saloon_flexible_subframe.toml");
    // The flexible subframe's larger compliance camber at the front: more understeer.
    assert!(flexible > rigid + 0.005, "{rigid} -> {flexible} deg/g");
}

#[test]
fn a_bad_member_in_a_design_file_is_an_error_naming_its_line() {
    let text = include_str!("../presets/saloon_flexible_subframe.toml");
    let broken = text.replacen("to = \"lca_front\"", "to = \"lca_frnt\"", 1);
    let err = hardpoint::io::parse_design(&broken).unwrap_err();
    let line = common::line_of(&broken, "lca_frnt");
    assert!(
        err.message.contains("`lca_frnt` is not a subframe node"),
        "{err}"
    );
    assert_eq!(err.key.as_deref(), Some("front.subframe.members[7]"));
    assert!(
        (line - 2..=line).contains(&err.line),
        "{err} (the member is at line {line})"
    );
    let unjoined = text.replacen(
        "[[front.subframe.members]]      # to the rack's end\nfrom = \"rail_rear\"\nto = \"tierod_inner\"\ntube = [40, 3]\n",
        "",
        1,
    );
    assert_ne!(unjoined, text);
    let err = hardpoint::io::parse_design(&unjoined).unwrap_err();
    assert!(
        err.message.contains("does not reach `tierod_inner.left`"),
        "{err}"
    );
    let thick = text.replacen("tube = [40, 3]", "tube = [40, 30]", 1);
    let err = hardpoint::io::parse_design(&thick).unwrap_err();
    assert!(err.message.contains("thicker than half"), "{err}");
}

/// The rig's answer does not depend on its path: a test walked in steps of 500 N and one in
/// steps of 125 N (four times the continuation's predictions, from other equilibria) give the
/// same equilibria where their loads meet, and the roll test's stiffness (the state's tangent
/// solved by refinement on older factors) the same at every shared step. Both sides of zero
/// come back in load order.
#[test]
fn the_rig_with_a_flexible_subframe_gives_the_same_equilibria_at_any_step() {
    use hardpoint::compliance::{KcAxle, KcTest};
    use hardpoint::kinematics::{AxlePosition, SweepRange};
    let rig = KcAxle::from_design(&flexible_saloon(), AxlePosition::Front).expect("rig");
    for (test, half, coarse) in [(KcTest::Lateral, 3000.0, 500.0), (KcTest::Roll, 0.06, 0.01)] {
        let run = |step: f64| {
            rig.run(
                test,
                &SweepRange {
                    from: -half,
                    to: half,
                    step,
                },
            )
            .expect("runs")
        };
        let (a, b) = (run(coarse), run(coarse / 4.0));
        assert!(a.failures.is_empty() && b.failures.is_empty());
        assert!(a.steps.windows(2).all(|w| w[0].load < w[1].load));
        assert_eq!(a.steps.len(), 13);
        for step in &a.steps {
            let fine = b
                .steps
                .iter()
                .find(|s| (s.load - step.load).abs() < 1e-9 * half)
                .expect("a shared load");
            for (x, y) in [(step.left, fine.left), (step.right, fine.right)] {
                assert!((x.toe - y.toe).abs() < 1e-9, "{test:?} at {}", step.load);
                assert!((x.camber - y.camber).abs() < 1e-9);
                assert!((x.wheel_center_delta - y.wheel_center_delta).length() < 1e-9);
                assert!((x.vertical_force - y.vertical_force).abs() < 1e-5);
            }
            if let (Some(k), Some(kf)) = (step.roll_stiffness, fine.roll_stiffness) {
                assert!((k - kf).abs() < 1e-7 * k.abs(), "{k} vs {kf}");
            }
        }
    }
}
