//! The real app, driven headless with egui_kittest on the software renderer: the table, the
//! viewport drag, undo, failure handling, and snapshots of the window.

use eframe::egui;
use egui::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use hardpoint::app::{Command, HardpointApp};
use hardpoint::kinematics::PointId;
use hardpoint::kinematics::{AxlePosition, Side};
use hardpoint::metric::MetricId;
use hardpoint::render::{PointRef, StandardView};

fn harness() -> Harness<'static, HardpointApp> {
    let mut harness = Harness::builder()
        .with_size([1440.0, 900.0])
        .wgpu()
        .build_eframe(|cc| {
            let mut app = HardpointApp::new(cc, None);
            // Dialogs are never opened from tests.
            app.picker = Box::new(|_| None);
            app
        });
    harness.run_steps(3);
    harness
}

fn uca_outer_z(app: &HardpointApp) -> f64 {
    app.design
        .front
        .as_ref()
        .expect("front")
        .hardpoints
        .get(PointId::UcaOuter)
        .expect("point")
        .z
}

fn camber_at_full_bump(app: &HardpointApp) -> f64 {
    let front = app
        .analysis()
        .axle(AxlePosition::Front)
        .expect("front solved");
    front.bump.steps.last().expect("steps").metrics.left.camber
}

/// Types a value into the table cell `column` (0 = x, 1 = y, 2 = z) of `point`.
fn type_into_table(
    harness: &mut Harness<'_, HardpointApp>,
    point: &str,
    column: usize,
    text: &str,
) {
    harness.get_by_role_and_label(Role::Button, point).click();
    harness.run();
    let cells = harness
        .get_all_by_role_and_label(Role::SpinButton, point)
        .collect::<Vec<_>>();
    assert_eq!(cells.len(), 3, "three coordinate cells for {point}");
    cells[column].focus();
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.run();
    // The focused cell edits as text in place (the spin button holds the text run).
    let cells = harness
        .get_all_by_role_and_label(Role::SpinButton, point)
        .collect::<Vec<_>>();
    cells[column].type_text(text);
    harness.run();
    harness.key_press(egui::Key::Enter);
    harness.run();
}

#[test]
fn typing_a_coordinate_in_the_table_moves_the_point_and_the_curves() {
    let mut harness = harness();
    let camber_before = camber_at_full_bump(harness.state());
    type_into_table(&mut harness, "uca_outer", 2, "470");
    let app = harness.state();
    assert!(
        (uca_outer_z(app) - 0.470).abs() < 1e-12,
        "z is now {} m",
        uca_outer_z(app)
    );
    assert_eq!(
        app.view.selected,
        Some(PointRef {
            axle: AxlePosition::Front,
            side: Side::Left,
            point: PointId::UcaOuter,
        })
    );
    let camber_after = camber_at_full_bump(app);
    assert!(
        (camber_after - camber_before).abs() > 1e-4,
        "camber at full bump changed: {camber_before} -> {camber_after}"
    );
    assert!(app.title().ends_with('*'), "unsaved mark: {}", app.title());
}

#[test]
fn undo_restores_the_design_exactly_and_redo_reapplies_it() {
    let mut harness = harness();
    let original = harness.state().design.clone();
    type_into_table(&mut harness, "uca_outer", 2, "470");
    let edited = harness.state().design.clone();
    assert_ne!(edited, original);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(
        harness.state().design,
        original,
        "one undo restores the design"
    );
    harness.key_press_modifiers(
        egui::Modifiers::COMMAND | egui::Modifiers::SHIFT,
        egui::Key::Z,
    );
    harness.run();
    assert_eq!(harness.state().design, edited, "redo reapplies it");
}

#[test]
fn dragging_a_point_with_z_held_moves_it_along_z_only_and_is_one_undo_step() {
    let mut harness = harness();
    let original = harness.state().design.clone();
    let id = PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point: PointId::UcaOuter,
    };
    let start = on_screen(&harness, id);
    let rect = harness.get_by_label("3D view").rect();
    assert!(rect.contains(start));
    harness.hover_at(start);
    harness.run();
    harness.key_down(egui::Key::Z);
    harness.drag_at(start);
    harness.run();
    for k in 1..=10 {
        harness.hover_at(start + egui::vec2(0.0, -4.0 * k as f32));
        harness.run();
    }
    // Mid-drag the frame is drawn cheaply: coarse meshes, no anti-aliasing feather.
    assert!(harness.state().scene().low_detail);
    assert!(!harness.ctx.tessellation_options(|t| t.feathering));
    harness.drop_at(start + egui::vec2(0.0, -40.0));
    harness.key_up(egui::Key::Z);
    harness.run();
    // Released: full detail again.
    assert!(!harness.state().scene().low_detail);
    assert!(harness.ctx.tessellation_options(|t| t.feathering));
    let app = harness.state();
    let before = original
        .front
        .as_ref()
        .expect("front")
        .hardpoints
        .get(PointId::UcaOuter)
        .expect("p");
    let after = app
        .design
        .front
        .as_ref()
        .expect("front")
        .hardpoints
        .get(PointId::UcaOuter)
        .expect("p");
    assert!(
        (after.x - before.x).abs() < 1e-12 && (after.y - before.y).abs() < 1e-12,
        "{before} -> {after}"
    );
    assert!(
        after.z > before.z + 0.005,
        "dragging up raised the point: {before} -> {after}"
    );
    // Rounded to 0.1 mm (Ctrl would snap to the step, Shift gear down to a tenth).
    let mm = after.z * 1000.0;
    assert!((mm * 10.0 - (mm * 10.0).round()).abs() < 1e-6, "{mm} mm");
    assert_eq!(app.view.selected, Some(id));
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(
        harness.state().design,
        original,
        "the whole drag is one undo step"
    );
}

#[test]
fn an_edit_that_locks_the_mechanism_is_kept_and_explained() {
    let mut harness = harness();
    // The tie rod's inner end moved out to 45 mm from its outer end: too short a tie rod, it
    // locks part-way through bump and rebound.
    type_into_table(&mut harness, "tierod_inner", 1, "690");
    let app = harness.state();
    let y = app
        .design
        .front
        .as_ref()
        .expect("front")
        .hardpoints
        .get(PointId::TierodInner)
        .expect("p")
        .y;
    assert!((y - 0.690).abs() < 1e-12, "the edit is kept: {y}");
    let problems = app.analysis().problems();
    assert!(!problems.is_empty(), "the failure is reported");
    assert!(
        problems.iter().any(|p| p.contains("locks at")),
        "{problems:?}"
    );
    let bump = &app
        .analysis()
        .axle(AxlePosition::Front)
        .expect("front")
        .bump;
    assert!(
        !bump.steps.is_empty() && !bump.failures.is_empty(),
        "the valid part of the curve is kept"
    );
    let flagged = app.scene();
    let red = flagged
        .spheres
        .iter()
        .filter(|s| s.color[0] > 0.7 && s.color[1] < 0.05)
        .count();
    assert_eq!(red, 2, "the tie rod's two points are highlighted");
    let status = harness.get_by_label_contains("locks at");
    assert!(
        format!("{status:?}").contains("tie rod"),
        "the status line names the tie rod"
    );
}

#[test]
fn snapshot_main_window_on_the_default_design() {
    let mut harness = harness();
    harness.run_steps(2);
    harness.snapshot("app_main_window");
}

#[test]
fn snapshot_main_window_with_a_baseline_overlay() {
    let mut harness = harness();
    harness.state_mut().commands.push(Command::SetBaseline);
    harness.run();
    type_into_table(&mut harness, "uca_outer", 2, "470");
    harness.run_steps(2);
    assert!(harness.state().baseline.is_some());
    harness.snapshot("app_baseline_overlay");
}

#[test]
fn the_symbols_the_readout_uses_are_in_the_bundled_font() {
    // A glyph missing from egui's bundled font shows as tofu in the app.
    let symbols = "∞—Δ°·…±×²–";
    let mut harness = Harness::new_ui(|ui| {
        ui.label("x");
    });
    harness.run();
    for family in [
        egui::FontId::proportional(14.0),
        egui::FontId::monospace(14.0),
    ] {
        let missing: String = symbols
            .chars()
            .filter(|c| !harness.ctx.fonts_mut(|f| f.has_glyph(&family, *c)))
            .collect();
        assert!(missing.is_empty(), "{family:?} lacks {missing:?}");
    }
    // And the check can fail: a glyph no bundled font has.
    assert!(
        !harness
            .ctx
            .fonts_mut(|f| f.has_glyph(&egui::FontId::proportional(14.0), '\u{10FFFD}'))
    );
}

#[test]
fn the_ride_window_shows_live_figures_and_applies_a_preset_as_one_undo_step() {
    let mut harness = harness();
    harness.state_mut().view.ui.ride_window = true;
    harness.run();
    harness.get_by_label_contains("front share of lateral load transfer");
    let original = harness.state().design.clone();
    let frequency = |app: &HardpointApp| app.ride().expect("ride").report.front.ride_frequency;
    let before = frequency(harness.state());
    harness
        .get_by_label("Apply the preset's springs, bars and dampers to the design")
        .click();
    harness.run();
    assert_ne!(harness.state().design, original, "the set-up changed");
    let after = frequency(harness.state());
    assert!(
        (after - 1.15).abs() < 1e-9,
        "Olley comfort's front frequency: {before} -> {after}"
    );
    let checks = &harness.state().ride().expect("ride").checks;
    assert!(checks.iter().all(|c| c.pass), "{checks:?}");
    // Moving a hardpoint changes the ride figures live (the spring motion ratio changes).
    type_into_table(&mut harness, "spring_lower", 1, "600");
    let moved = frequency(harness.state());
    assert!((moved - after).abs() > 1e-3, "{after} -> {moved}");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(
        harness.state().design,
        original,
        "two undo steps: the edit, then the preset"
    );
    harness.snapshot("app_ride_window");
}

#[test]
fn the_handling_window_updates_with_the_geometry_and_shows_the_baseline() {
    let mut harness = harness();
    harness.state_mut().view.ui.handling_window = true;
    harness.run();
    harness.get_by_label("0.5 Hz yaw-rate gain (1/s)");
    let before = harness
        .state()
        .handling(false)
        .expect("handling")
        .at_half_hz
        .yaw_rate_gain;
    harness.state_mut().commands.push(Command::SetBaseline);
    harness.run();
    type_into_table(&mut harness, "tierod_inner", 2, "170");
    let after = harness
        .state()
        .handling(false)
        .expect("handling")
        .at_half_hz
        .yaw_rate_gain;
    assert!((after - before).abs() > 1e-6, "{before} -> {after}");
    let baseline = harness
        .state()
        .handling(true)
        .expect("baseline")
        .at_half_hz
        .yaw_rate_gain;
    assert!(
        (baseline - before).abs() < 1e-12,
        "the baseline keeps the old figures"
    );
    harness
        .get_all_by_label_contains("Δ")
        .next()
        .expect("deltas shown");
    harness.snapshot("app_handling_window");
}

#[test]
fn a_cancelled_or_failed_open_after_discard_keeps_the_edits_unsaved_and_quit_still_asks() {
    let mut harness = harness();
    type_into_table(&mut harness, "uca_outer", 2, "470");
    let edited = harness.state().design.clone();
    // File > Open, "Discard", then the dialog is cancelled (the test picker returns None).
    harness.state_mut().commands.push(Command::OpenDialog);
    harness.run();
    assert_eq!(harness.state().pending_discard, Some(Command::OpenDialog));
    // A new egui window is laid out invisibly on its first frame.
    harness.run_steps(2);
    harness.get_by_label("Discard").click();
    harness.run_steps(2);
    assert_eq!(harness.state().design, edited, "the edits are still there");
    assert!(harness.state().is_modified(), "and still count as unsaved");
    // A file that fails to load: the same, and the status says why.
    let missing = std::path::PathBuf::from("/no/such/design.toml");
    harness
        .state_mut()
        .commands
        .push(Command::Open(missing.clone()));
    harness.run();
    assert_eq!(
        harness.state().pending_discard,
        Some(Command::Open(missing))
    );
    harness.run_steps(2);
    harness.get_by_label("Discard").click();
    harness.run_steps(2);
    assert_eq!(harness.state().design, edited);
    assert!(harness.state().is_modified());
    assert!(
        harness.state().status.contains("cannot read"),
        "{}",
        harness.state().status
    );
    // Quit asks again rather than closing on unsaved work.
    harness.state_mut().commands.push(Command::Quit);
    harness.run();
    assert_eq!(harness.state().pending_discard, Some(Command::Quit));
}

#[test]
fn opening_a_file_starts_a_new_history_so_undo_cannot_save_the_old_design_over_it() {
    let dir = std::env::temp_dir().join(format!("hardpoint-open-history-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("hatchback.toml");
    let text = hardpoint::io::presets::PRESETS
        .iter()
        .find(|(name, _)| *name == "hatchback")
        .expect("preset")
        .1;
    std::fs::write(&file, text).expect("writes");
    let mut harness = harness();
    type_into_table(&mut harness, "uca_outer", 2, "470");
    harness.state_mut().commands.push(Command::Save);
    harness.state_mut().path = Some(dir.join("saloon.toml"));
    harness.run();
    assert!(!harness.state().is_modified(), "saved");
    harness
        .state_mut()
        .commands
        .push(Command::Open(file.clone()));
    harness.run();
    let opened = harness.state().design.clone();
    assert_eq!(
        opened.name,
        hardpoint::io::parse_design(text).expect("parses").name
    );
    assert_eq!(harness.state().can_undo(), (false, false), "a new history");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(
        harness.state().design,
        opened,
        "undo does not bring the old design back"
    );
    assert_eq!(harness.state().path.as_deref(), Some(file.as_path()));
    harness.state_mut().commands.push(Command::Save);
    harness.run();
    let saved = hardpoint::io::parse_design(&std::fs::read_to_string(&file).expect("reads"))
        .expect("parses");
    assert_eq!(
        saved, opened,
        "Save writes the opened design to its own file"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn save_rewrites_the_opened_file_in_place_keeping_its_comments() {
    let dir = std::env::temp_dir().join(format!("hardpoint-save-comments-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("saloon.toml");
    let text = hardpoint::io::presets::PRESETS[0].1.replacen(
        "uca_outer = [",
        "# moved in review\nuca_outer = [",
        1,
    );
    std::fs::write(&file, &text).expect("writes");
    let mut harness = harness();
    harness
        .state_mut()
        .commands
        .push(Command::Open(file.clone()));
    harness.run();
    type_into_table(&mut harness, "uca_outer", 2, "470");
    harness.state_mut().commands.push(Command::Save);
    harness.run();
    let saved = std::fs::read_to_string(&file).expect("reads");
    assert!(
        saved.contains("# moved in review\nuca_outer = [") && saved.contains(", 470]"),
        "{saved}"
    );
    let comments = |t: &str| t.lines().filter(|l| l.contains('#')).count();
    assert_eq!(comments(&saved), comments(&text), "every comment kept");
    assert_eq!(
        hardpoint::io::parse_design(&saved).expect("parses"),
        harness.state().design
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ranges_set_the_swept_ranges() {
    let mut harness = harness();
    harness.state_mut().view.ui.bump_range_mm = 50.0;
    harness.state_mut().view.ui.roll_range_deg = 1.5;
    harness.state_mut().view.ui.rack_range_mm = 20.0;
    harness.run();
    let front = harness
        .state()
        .analysis()
        .axle(AxlePosition::Front)
        .expect("front");
    let ends = |s: &hardpoint::kinematics::Sweep| {
        (
            s.steps.first().expect("steps").input,
            s.steps.last().expect("steps").input,
        )
    };
    let (lo, hi) = ends(&front.bump);
    assert!(
        (lo + 0.050).abs() < 1e-12 && (hi - 0.050).abs() < 1e-12,
        "bump {lo}..{hi}"
    );
    let (lo, hi) = ends(&front.roll);
    assert!(
        (hi - 1.5f64.to_radians()).abs() < 1e-12 && (lo + hi).abs() < 1e-12,
        "roll"
    );
    let (lo, hi) = ends(front.steer.as_ref().expect("the front steers"));
    assert!(
        (lo + 0.020).abs() < 1e-12 && (hi - 0.020).abs() < 1e-12,
        "rack {lo}..{hi}"
    );
    let rear = harness
        .state()
        .analysis()
        .axle(AxlePosition::Rear)
        .expect("rear");
    assert!(rear.steer.is_none(), "the rear axle has no rack sweep");
}

#[test]
fn frames_that_change_nothing_recompute_nothing() {
    let mut harness = harness();
    harness.state_mut().view.ui.ride_window = true;
    harness.state_mut().view.ui.handling_window = true;
    harness.run();
    // The derived figures are the same allocations frame after frame: computed once per
    // design revision, not per frame (a recomputation builds the new figures while the old
    // are still held, so it always has new addresses).
    let addresses = |app: &HardpointApp| {
        let bump = &app
            .analysis()
            .axle(AxlePosition::Front)
            .expect("front")
            .bump;
        (
            bump.steps.as_ptr() as usize,
            app.ride().expect("ride").checks.as_ptr() as usize,
            app.handling(false).expect("handling").response.as_ptr() as usize,
        )
    };
    let before = addresses(harness.state());
    harness.run_steps(5);
    assert_eq!(
        addresses(harness.state()),
        before,
        "recomputed without a change"
    );
    // An edit recomputes them.
    type_into_table(&mut harness, "uca_outer", 2, "470");
    let after = addresses(harness.state());
    assert_ne!(after.0, before.0, "the sweeps follow the edit");
    assert_ne!(after.1, before.1, "the ride figures follow the edit");
    assert_ne!(after.2, before.2, "the handling report follows the edit");
}

#[test]
fn moving_a_right_side_point_edits_the_left_mirrored_or_an_override() {
    let mut harness = harness();
    let right = PointRef {
        axle: AxlePosition::Front,
        side: Side::Right,
        point: PointId::TierodInner,
    };
    let to = glam::DVec3::new(-0.1, -0.4, 0.2);
    harness
        .state_mut()
        .commands
        .push(Command::MovePoint { point: right, to });
    harness.run();
    let front = |app: &HardpointApp| app.design.front.clone().expect("front");
    let left = front(harness.state()).hardpoints.get(PointId::TierodInner);
    assert_eq!(
        left,
        Some(glam::DVec3::new(-0.1, 0.4, 0.2)),
        "mirrored to the left"
    );
    assert!(front(harness.state()).right_overrides.is_empty());
    harness.state_mut().view.ui.symmetric = false;
    let moved = glam::DVec3::new(-0.1, -0.41, 0.2);
    harness.state_mut().commands.push(Command::MovePoint {
        point: right,
        to: moved,
    });
    harness.run();
    let after = front(harness.state());
    assert_eq!(
        after.hardpoints.get(PointId::TierodInner),
        left,
        "left untouched"
    );
    assert_eq!(after.right_overrides.get(PointId::TierodInner), Some(moved));
    assert_eq!(
        after.right_hardpoints().get(PointId::TierodInner),
        Some(moved)
    );
}

#[test]
fn the_kc_window_shows_the_rig_and_a_typed_bushing_rate_is_one_undo_step() {
    use hardpoint::kinematics::{BushingForm, PointId};
    let mut harness = harness();
    harness.state_mut().view.ui.kc_window = true;
    harness.run();
    harness.get_by_label("compliance steer (deg/kN)");
    let steer = |app: &HardpointApp| {
        let figures = app.kc().expect("K&C figures");
        figures.gradients[0].compliant.expect("finite")
    };
    let before = steer(harness.state());
    let original = harness.state().design.clone();
    let front = original.front.as_ref().expect("front");
    let (point, mut spec) = front.compliance.bushings[0].clone();
    assert_eq!(point, PointId::LcaFront);
    if let BushingForm::Axisymmetric { radial, .. } = &mut spec.form {
        *radial *= 0.25;
    }
    harness.state_mut().commands.push(Command::SetBushing {
        axle: AxlePosition::Front,
        point,
        spec: Box::new(spec),
    });
    harness.run();
    let after = steer(harness.state());
    assert!(
        (after - before).abs() > 1e-4,
        "a softer bushing steers more: {before} -> {after}"
    );
    harness.snapshot("app_kc_window");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(harness.state().design, original, "one undo step");
    assert!((steer(harness.state()) - before).abs() < 1e-12);
}

#[test]
fn the_view_shows_the_axle_deflected_on_the_rig_exaggerated() {
    let mut harness = harness();
    let wheel_center = |app: &HardpointApp| {
        app.scene()
            .pickable
            .iter()
            .find(|p| {
                p.id.axle == AxlePosition::Front
                    && p.id.side == Side::Left
                    && p.id.point == PointId::WheelCenter
            })
            .expect("front left wheel centre")
            .position
    };
    let at_rest = wheel_center(harness.state());
    {
        let ui = &mut harness.state_mut().view.ui;
        ui.kc_window = true;
        ui.kc_pose_shown = true;
        ui.kc_load = 1.0;
        ui.kc_exaggeration = 50.0;
    }
    harness.run();
    let deflected = wheel_center(harness.state());
    // 3000 N outward at the left contact patch, ×50: the wheel centre visibly moves outward.
    assert!(deflected.y - at_rest.y > 0.01, "{at_rest} -> {deflected}");
    harness.snapshot("app_kc_deflected");
    harness.state_mut().view.ui.kc_pose_shown = false;
    harness.run();
    assert!(
        (wheel_center(harness.state()) - at_rest).length() < 1e-6,
        "back to the pose"
    );
}

#[test]
fn the_gradients_window_predicts_what_a_small_move_does() {
    let mut harness = harness();
    let point = PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point: PointId::TierodInner,
    };
    harness.state_mut().view.selected = Some(point);
    harness.state_mut().view.ui.gradient_window = true;
    harness.run();
    harness.get_by_label_contains("+1 mm in z:");
    let bump_steer = |app: &HardpointApp| {
        let a = app.analysis().axle(AxlePosition::Front).expect("front");
        let step = a.bump.design_step().expect("design");
        MetricId::BumpSteer
            .value(step, Side::Left, a.model.static_track())
            .expect("defined")
    };
    let before = bump_steer(harness.state());
    let design = harness.state().design.clone();
    let analysis = hardpoint::analysis::Analysis::compute(
        &design,
        &harness.state().view.ui.analysis_settings(),
    );
    let g = hardpoint::gradients::point_gradients(
        &design,
        &analysis,
        &harness.state().view.ui.analysis_settings(),
        AxlePosition::Front,
        PointId::TierodInner,
        &[],
    )
    .expect("gradients");
    let dz = g.of(MetricId::BumpSteer).expect("defined")[2];
    harness.snapshot("app_gradients_window");
    // +0.1 mm in z: bump steer changes by 0.1 × the gradient, to first order.
    let mut to = design
        .front
        .as_ref()
        .unwrap()
        .hardpoints
        .get(PointId::TierodInner)
        .unwrap();
    to.z += 0.0001;
    harness
        .state_mut()
        .commands
        .push(Command::MovePoint { point, to });
    harness.run();
    let change = bump_steer(harness.state()) - before;
    assert!(
        (change - 0.1 * dz).abs() < 1e-3 * (0.1 * dz).abs(),
        "{change} vs {}",
        0.1 * dz
    );
}

/// Runs frames until the study run ends (at most 60 s).
fn until_the_study_ends(harness: &mut Harness<'_, HardpointApp>) {
    let start = std::time::Instant::now();
    harness.run_steps(3);
    while harness.state().study.status.running {
        assert!(start.elapsed().as_secs() < 60, "the study did not end");
        std::thread::sleep(std::time::Duration::from_millis(20));
        harness.run_steps(3);
    }
}

/// Runs the Study window's DOE and waits for it to end.
fn run_the_doe(harness: &mut Harness<'_, HardpointApp>) {
    harness
        .state_mut()
        .commands
        .push(Command::StudyRun(hardpoint::ui::study_ui::StudyRun::Doe));
    until_the_study_ends(harness);
}

#[test]
fn the_study_window_runs_in_the_background_and_applies_a_point_as_one_undo_step() {
    use hardpoint::ui::study_ui::{
        DoeChoice, GoalChoice, ObjectiveDraft, QuantityDraft, ReduceChoice, StudyRun, VariableDraft,
    };
    let mut harness = harness();
    {
        let view = &mut harness.state_mut().view;
        view.ui.study_window = true;
        view.study.variables.push(VariableDraft {
            path: "front.hardpoints.tierod_inner.z".into(),
            min: 185.0,
            max: 195.0,
            values: String::new(),
        });
        view.study.objectives.push(ObjectiveDraft {
            quantity: QuantityDraft {
                metric: "front.bump_steer_deg_per_mm".into(),
                motion: hardpoint::ui::MotionChoice::Bump,
                from: -50.0,
                to: 50.0,
                reduce: ReduceChoice::Rms,
                at: 0.0,
            },
            goal: GoalChoice::Minimise,
            target: 0.0,
        });
        view.study.objectives.push(ObjectiveDraft {
            quantity: QuantityDraft {
                metric: "front.roll_centre_z_mm".into(),
                motion: hardpoint::ui::MotionChoice::Bump,
                from: 0.0,
                to: 0.0,
                reduce: ReduceChoice::ValueAt,
                at: 0.0,
            },
            goal: GoalChoice::Maximise,
            target: 0.0,
        });
        view.study.doe = DoeChoice::OneAtATime;
    }
    run_the_doe(&mut harness);
    let status = &harness.state().study.status;
    assert_eq!(status.points.len(), 3, "{}", status.message);
    assert_eq!(status.sensitivity.len(), 2);
    // The DOE's tornado chart and scatter, a point previewed (deterministic: the plan is).
    harness
        .state_mut()
        .commands
        .push(Command::StudyPreview(Some(1)));
    harness.run_steps(3);
    harness.snapshot("app_study_window");
    // A long NSGA-II run is cancelled and keeps its front.
    harness.state_mut().view.study.population = 8;
    harness.state_mut().view.study.generations = 100_000;
    harness
        .state_mut()
        .commands
        .push(Command::StudyRun(StudyRun::Optimise));
    harness.run_steps(3);
    std::thread::sleep(std::time::Duration::from_millis(300));
    harness.state_mut().commands.push(Command::StudyCancel);
    until_the_study_ends(&mut harness);
    let status = &harness.state().study.status;
    assert!(
        status.message.starts_with("cancelled"),
        "{}",
        status.message
    );
    assert!(!status.points.is_empty());
    // Apply a front point: the design takes its tie-rod height; undo restores.
    let original = harness.state().design.clone();
    let x = status.points[0].x[0];
    harness.state_mut().commands.push(Command::StudyApply(0));
    harness.run_steps(3);
    let z = harness
        .state()
        .design
        .front
        .as_ref()
        .unwrap()
        .hardpoints
        .get(PointId::TierodInner)
        .unwrap()
        .z;
    assert!((z * 1000.0 - x).abs() < 1e-9);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run_steps(3);
    assert_eq!(harness.state().design, original, "one undo step");
}

/// A case study in the Study window: each listed bar diameter run once under the Manoeuvre
/// window's ramp steer, the runs overlaid by name, and the thicker bar rolling the car less at
/// the same lateral acceleration.
#[test]
fn the_study_window_runs_a_case_study_and_overlays_its_runs() {
    use hardpoint::ui::state::{ManoeuvreChoice, ManoeuvreSettings};
    use hardpoint::ui::study_ui::{DoeChoice, GoalChoice, ObjectiveDraft, QuantityDraft};
    let mut harness = harness();
    {
        let view = &mut harness.state_mut().view;
        view.ui.study_window = true;
        view.ui.manoeuvre = ManoeuvreSettings {
            choice: ManoeuvreChoice::RampSteer,
            speed_kph: 70.0,
            linear_tyres: true,
            start_s: 0.3,
            steer_rate_deg_s: 20.0,
            end_s: 2.5,
            ..ManoeuvreSettings::default()
        };
        view.study
            .variables
            .push(hardpoint::ui::study_ui::VariableDraft {
                path: "front.arb.diameter_mm".into(),
                min: 14.0,
                max: 34.0,
                values: "16, 30".into(),
            });
        view.study.objectives.push(ObjectiveDraft {
            quantity: QuantityDraft {
                metric: "simulation.roll_gradient_deg_per_g".into(),
                motion: hardpoint::ui::MotionChoice::Bump,
                from: 0.0,
                to: 0.0,
                reduce: hardpoint::ui::study_ui::ReduceChoice::Rms,
                at: 0.0,
            },
            goal: GoalChoice::Minimise,
            target: 0.0,
        });
        view.study.doe = DoeChoice::Cases;
    }
    run_the_doe(&mut harness);
    let status = &harness.state().study.status;
    assert_eq!(status.points.len(), 2, "{}", status.message);
    let curves = status.case_curves.as_ref().expect("the runs overlaid");
    assert_eq!(curves.cases.len(), 2);
    assert_eq!(curves.cases[0].0, "front.arb.diameter_mm = 16 mm");
    assert_eq!(curves.cases[1].0, "front.arb.diameter_mm = 30 mm");
    // Roll at the largest lateral acceleration both runs reach, by nearest sample.
    let roll_at = |k: usize, ay: f64| {
        let points = curves.cases[k].1.as_ref().expect("ran");
        points
            .iter()
            .min_by(|a, b| (a[0] - ay).abs().total_cmp(&(b[0] - ay).abs()))
            .map(|p| p[1])
            .expect("samples")
    };
    let reach = |k: usize| {
        curves.cases[k]
            .1
            .as_ref()
            .expect("ran")
            .iter()
            .map(|p| p[0].abs())
            .fold(0.0, f64::max)
    };
    let ay = 0.8 * reach(0).min(reach(1));
    assert!(ay > 0.1, "the ramp reached {ay} g");
    let (soft, stiff) = (roll_at(0, ay).abs(), roll_at(1, ay).abs());
    assert!(stiff < soft, "roll at {ay:.2} g: {soft} vs {stiff} deg");
    harness.run_steps(3);
    harness.snapshot("app_study_case_runs");
}

/// Where a point is on screen, from the viewport's rect and the app's camera.
fn on_screen(harness: &Harness<'_, HardpointApp>, id: PointRef) -> egui::Pos2 {
    let app = harness.state();
    let p = app
        .scene()
        .pickable
        .iter()
        .find(|p| p.id == id)
        .expect("pickable")
        .position;
    let rect = harness.get_by_label("3D view").rect();
    let size = glam::Vec2::new(rect.width(), rect.height());
    let (pixel, _) = app.view.camera.project(p, size).expect("visible");
    rect.min + egui::vec2(pixel.x, pixel.y)
}

#[test]
fn a_fast_drag_pressed_and_moved_in_one_frame_moves_the_point_not_the_camera() {
    let mut harness = harness();
    let id = PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point: PointId::UcaOuter,
    };
    let start = on_screen(&harness, id);
    let camera = harness.state().view.camera;
    let before = uca_outer_z(harness.state());
    // Press and move 30 px in one frame: the drag is recognised where the pointer has got
    // to, 30 px from the point; the pick must use where the button went down.
    harness.drag_at(start);
    harness.hover_at(start + egui::vec2(0.0, -30.0));
    harness.run();
    harness.hover_at(start + egui::vec2(0.0, -40.0));
    harness.run();
    harness.drop_at(start + egui::vec2(0.0, -40.0));
    harness.run();
    let app = harness.state();
    assert_eq!(app.view.camera, camera, "the camera did not orbit");
    assert_eq!(app.view.selected, Some(id));
    assert!(
        uca_outer_z(app) > before + 0.005,
        "the point rose: {before} -> {}",
        uca_outer_z(app)
    );
}

#[test]
fn the_view_keys_fly_the_camera_to_standard_views_which_persist() {
    let mut harness = harness();
    harness.key_press(egui::Key::Num1);
    harness.run_steps(40);
    let camera = harness.state().view.camera;
    assert!(
        matches!(
            camera.projection,
            hardpoint::render::Projection::Orthographic { .. }
        ),
        "the front view is orthographic: {camera:?}"
    );
    assert!(
        camera.yaw.abs() < 1e-5 && camera.pitch.abs() < 1e-5,
        "{camera:?}"
    );
    let persisted = harness.state().view.to_persist();
    assert_eq!(persisted.standard_view, Some(StandardView::Front));
    assert!(persisted.camera_ortho_height.is_some());
    // The persisted camera comes back orthographic.
    assert_eq!(persisted.camera(), camera);
    harness.key_press(egui::Key::Num7);
    harness.run_steps(40);
    let top = harness.state().view.camera;
    assert!(top.pitch > 1.5, "from above: {top:?}");
    harness.key_press(egui::Key::Num5);
    harness.run_steps(40);
    assert!(matches!(
        harness.state().view.camera.projection,
        hardpoint::render::Projection::Perspective { .. }
    ));
}

/// End on, both axles would lie one over the other: the front and rear views show the table's
/// axle only, the side view both.
#[test]
fn the_front_view_shows_only_the_table_axle() {
    let mut harness = harness();
    let axles = |harness: &Harness<'_, HardpointApp>| {
        let mut axles: Vec<AxlePosition> = harness
            .state()
            .scene()
            .pickable
            .iter()
            .map(|p| p.id.axle)
            .collect();
        axles.dedup();
        axles
    };
    harness.key_press(egui::Key::Num1);
    harness.run_steps(40);
    assert_eq!(axles(&harness), [AxlePosition::Front]);
    harness.state_mut().view.ui.table_axle = hardpoint::ui::AxleChoice::Rear;
    harness.run_steps(2);
    assert_eq!(axles(&harness), [AxlePosition::Rear]);
    harness.key_press(egui::Key::Num3);
    harness.run_steps(40);
    assert_eq!(
        harness.state().view.ui.standard_view,
        Some(StandardView::Side)
    );
    assert_eq!(axles(&harness), [AxlePosition::Front, AxlePosition::Rear]);
}

#[test]
fn new_or_open_asks_whether_to_keep_the_baseline() {
    let mut harness = harness();
    harness.state_mut().commands.push(Command::SetBaseline);
    harness.run();
    assert!(harness.state().baseline.is_some());
    assert!(harness.state().baseline_name.contains("unsaved design"));
    harness.state_mut().commands.push(Command::NewFromPreset(1));
    harness.run_steps(3);
    assert!(
        harness.state().baseline.is_none(),
        "set aside, not compared silently"
    );
    harness.get_by_label("Keep the baseline").click();
    harness.run_steps(2);
    assert!(harness.state().baseline.is_some(), "kept on request");
    harness.state_mut().commands.push(Command::NewFromPreset(2));
    harness.run_steps(3);
    harness.get_by_label("Clear it").click();
    harness.run_steps(2);
    assert!(harness.state().baseline.is_none());
    assert!(harness.state().baseline_question.is_none());
}

/// The app with a baseline set and `uca_outer` moved since, its dialogs picking `file` in a
/// scratch folder of its own (removed by the caller).
fn edited_against_a_baseline_picking(
    test: &str,
    file: &str,
) -> (
    Harness<'static, HardpointApp>,
    std::path::PathBuf,
    std::path::PathBuf,
) {
    let dir = std::env::temp_dir().join(format!("hardpoint-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join(file);
    let mut harness = harness();
    let target = file.clone();
    harness.state_mut().picker = Box::new(move |_| Some(target.clone()));
    harness.state_mut().commands.push(Command::SetBaseline);
    harness.run();
    type_into_table(&mut harness, "uca_outer", 2, "470");
    (harness, dir, file)
}

#[test]
fn a_plot_exports_as_svg_with_its_curve_and_the_baseline() {
    let (mut harness, dir, file) = edited_against_a_baseline_picking("plot-svg", "camber.svg");
    harness
        .state_mut()
        .commands
        .push(Command::ExportPlotDialog(MetricId::Camber));
    harness.run();
    let svg = std::fs::read_to_string(&file).expect("written");
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    assert!(svg.contains("Camber to body (deg)") && svg.contains("Wheel travel (mm)"));
    // Each curve named once in the legend; the current solid (one line in its red), the
    // baseline dashed (many short lines in its blue).
    let named = |name: &str| svg.lines().filter(|l| l.trim() == name).count();
    assert_eq!(named("current"), 1, "current in the legend");
    assert_eq!(named("baseline"), 1, "baseline in the legend");
    let lines_in = |colour: &str| {
        svg.lines()
            .filter(|l| l.starts_with("<polyline") && l.contains(colour))
            .count()
    };
    assert_eq!(
        lines_in("#C82828"),
        2,
        "the current curve and its legend swatch"
    );
    assert!(lines_in("#3C6EC8") > 10, "the baseline dashed");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn file_import_brings_a_chrono_axle_in_as_one_undo_step_and_export_writes_it_back() {
    use hardpoint::kinematics::Topology;
    use hardpoint::ui::Foreign;
    let source = std::path::PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/chrono/MacPhersonStrut.json"
    ));
    let dir = std::env::temp_dir().join(format!("hardpoint-import-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut harness = harness();
    let picked = source.clone();
    harness.state_mut().picker = Box::new(move |_| Some(picked.clone()));
    let before = harness.state().design.clone();
    harness
        .state_mut()
        .commands
        .push(Command::ImportDialog(Foreign::ChronoJson));
    harness.run();
    let front = harness.state().design.front.clone().expect("front");
    assert_eq!(
        front.topology,
        Topology::MacPherson,
        "{}",
        harness.state().status
    );
    assert!(
        harness.state().status.starts_with("imported"),
        "{}",
        harness.state().status
    );
    // Written out again, the Chrono file has the same points (written without a template, the
    // wheel centre at the file's origin).
    let out = dir.join("front.json");
    let target = out.clone();
    harness.state_mut().picker = Box::new(move |_| Some(target.clone()));
    harness
        .state_mut()
        .commands
        .push(Command::ExportDialog(Foreign::ChronoJson));
    harness.run();
    let written = std::fs::read_to_string(&out).expect("exported");
    let back = hardpoint::io::chrono::parse_chrono(&written).expect("reads");
    let original =
        hardpoint::io::chrono::parse_chrono(&std::fs::read_to_string(&source).unwrap()).unwrap();
    let shift = original.points.get(PointId::WheelCenter).unwrap()
        - back.points.get(PointId::WheelCenter).unwrap();
    for (id, p) in original.points.iter() {
        assert!(
            (back.points.get(id).unwrap() + shift - p).length() < 1e-9,
            "{id}"
        );
    }
    // One undo brings the double wishbone back.
    harness.state_mut().commands.push(Command::Undo);
    harness.run();
    assert_eq!(harness.state().design, before);
    // A damaged file changes nothing and says where.
    let damaged = dir.join("bad.json");
    std::fs::write(&damaged, "{ \"Template\": \"DoubleWishbone\" }").unwrap();
    harness.state_mut().picker = Box::new(move |_| Some(damaged.clone()));
    harness
        .state_mut()
        .commands
        .push(Command::ImportDialog(Foreign::ChronoJson));
    harness.run();
    assert_eq!(harness.state().design, before);
    assert!(
        harness.state().status.contains("/Spindle/COM"),
        "{}",
        harness.state().status
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn file_export_report_writes_the_design_report_with_the_baseline() {
    let (mut harness, dir, file) = edited_against_a_baseline_picking("report", "report.html");
    harness
        .state_mut()
        .commands
        .push(Command::ExportReportDialog);
    harness.run();
    let html = std::fs::read_to_string(&file).expect("written");
    for id in [
        "design",
        "views",
        "hardpoints",
        "curves",
        "metrics",
        "ride",
        "handling",
        "kc",
    ] {
        assert!(html.contains(&format!("<section id=\"{id}\">")), "{id}");
    }
    assert!(html.contains("<th>Δx</th>"), "the baseline beside it");
    assert!(
        html.contains("data:image/png;base64,"),
        "the views embedded"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn set_toe_by_the_tie_rod_is_one_undo_step() {
    use hardpoint::ui::SetUpTarget;
    let mut harness = harness();
    let before = harness.state().design.clone();
    harness.state_mut().commands.push(Command::SetUp {
        axle: AxlePosition::Front,
        target: SetUpTarget::Toe(0.3f64.to_radians()),
    });
    harness.run();
    // A design field: the turnbuckle is stored, the axle as set up has the toe.
    let front = harness.state().design.front.clone().unwrap();
    assert!(front.setup.tie_rod > 0.0);
    let toe = hardpoint::kinematics::setup::baked(&front)
        .unwrap()
        .wheel
        .static_toe;
    assert!(
        (toe.to_degrees() - 0.3).abs() < 1e-9,
        "{}",
        harness.state().status
    );
    assert!(
        harness.state().status.contains("tie rod"),
        "{}",
        harness.state().status
    );
    harness.state_mut().commands.push(Command::Undo);
    harness.run();
    assert_eq!(harness.state().design, before);
}

/// Runs frames until the Manoeuvre window's run ends (at most 60 s).
fn until_the_manoeuvre_ends(harness: &mut Harness<'_, HardpointApp>) {
    let start = std::time::Instant::now();
    harness.run_steps(2);
    while harness.state().manoeuvre.status.progress.is_some() {
        assert!(start.elapsed().as_secs() < 60, "the manoeuvre did not end");
        std::thread::sleep(std::time::Duration::from_millis(20));
        harness.run_steps(2);
    }
    harness.run_steps(2);
}

#[test]
fn the_manoeuvre_window_runs_in_the_background_compares_with_the_baseline_and_plays_back() {
    use hardpoint::ui::state::{ManoeuvreChoice, ManoeuvreSettings};
    let mut harness = harness();
    {
        let ui = &mut harness.state_mut().view.ui;
        ui.manoeuvre_window = true;
        ui.manoeuvre = ManoeuvreSettings {
            choice: ManoeuvreChoice::RampSteer,
            speed_kph: 70.0,
            linear_tyres: true,
            start_s: 0.3,
            steer_rate_deg_s: 20.0,
            end_s: 2.5,
            ..ManoeuvreSettings::default()
        };
    }
    harness.run();
    harness.state_mut().commands.push(Command::SetBaseline);
    harness.run();
    harness.get_by_label("Run").click();
    until_the_manoeuvre_ends(&mut harness);
    let figure = |h: &Harness<'_, HardpointApp>| {
        let status = &h.state().manoeuvre.status;
        let result = status
            .current
            .as_ref()
            .expect("ran")
            .as_ref()
            .expect("result");
        result
            .report
            .ramp
            .expect("ramp")
            .roll_gradient
            .expect("roll")
    };
    let before = figure(&harness);
    assert!(harness.state().manoeuvre.status.baseline.is_some());
    harness.get_by_label("roll gradient (deg/g)");
    // The tie rod's inner end raised (bump steer): the window says the old run is stale, and
    // with "Live" ticked it runs again on the new geometry.
    type_into_table(&mut harness, "tierod_inner", 2, "170");
    harness.run_steps(2);
    assert!(harness.state().manoeuvre.status.stale);
    harness.state_mut().view.ui.manoeuvre_live = true;
    harness.run_steps(2);
    until_the_manoeuvre_ends(&mut harness);
    assert!(!harness.state().manoeuvre.status.stale);
    let after = figure(&harness);
    assert!((after - before).abs() > 1e-9, "{before} -> {after}");
    harness
        .get_all_by_label_contains("Δ")
        .next()
        .expect("deltas shown");
    // Played back at 2 s the car rolls: the view's road turns by the run's roll.
    {
        let view = &mut harness.state_mut().view;
        view.playback_shown = true;
        view.playback_time = 2.0;
    }
    harness.run_steps(3);
    let road_roll = harness.state().view.camera.road_roll;
    assert!(road_roll.abs() > 0.005, "{road_roll}");
    harness.snapshot("app_manoeuvre_window");
}

#[test]
fn a_point_grabbed_off_centre_keeps_its_offset_from_the_pointer() {
    let mut harness = harness();
    // The top view, orthographic: a drag moves the point in the horizontal plane, and a
    // purely vertical drag on screen moves it along x only.
    harness.key_press(egui::Key::Num7);
    harness.run_steps(40);
    let id = PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point: PointId::LcaFront,
    };
    let start = on_screen(&harness, id);
    let point = |app: &HardpointApp| {
        app.design
            .front
            .as_ref()
            .expect("front")
            .hardpoints
            .get(PointId::LcaFront)
            .expect("point")
    };
    let before = point(harness.state());
    // Pressed 4 px beside the point (within the pick radius), then moved straight up.
    let grab = start + egui::vec2(4.0, 0.0);
    harness.drag_at(grab);
    for dy in [-10.0, -20.0, -30.0] {
        harness.hover_at(grab + egui::vec2(0.0, dy));
        harness.run();
    }
    harness.drop_at(grab + egui::vec2(0.0, -30.0));
    harness.run();
    let app = harness.state();
    assert_eq!(app.view.selected, Some(id), "the grabbed point");
    let after = point(app);
    assert!(
        (after - before).length() > 0.005,
        "the point moved: {before} -> {after}"
    );
    // It did not jump sideways to the pointer: only the coordinate along the drag moved.
    let moved = after - before;
    let sideways = if moved.x.abs() > moved.y.abs() {
        moved.y
    } else {
        moved.x
    };
    assert!(
        sideways.abs() < 1.5e-4,
        "moved {moved} m: {} mm across the drag",
        sideways * 1e3
    );
    assert!(moved.z.abs() < 1e-12, "{moved}");
}

#[test]
fn the_view_menus_toggles_keep_it_open() {
    let mut harness = harness();
    harness.get_by_label("View").click();
    harness.run();
    harness.get_by_label("Labels").click();
    harness.run();
    assert!(harness.state().view.ui.labels, "the toggle took");
    // Still open: the next toggle is there to click.
    harness.get_by_label("Roll axis").click();
    harness.run();
    assert!(harness.state().view.ui.roll_axis);
}

#[test]
fn the_subframe_window_lists_the_modes_and_the_view_draws_and_animates_the_tubes() {
    use hardpoint::kinematics::{Section, SubframeElastic};
    let mut harness = harness();
    let cylinders = |app: &HardpointApp| app.scene().cylinders.len();
    // The rigid saloon subframe drawn as a frame through its mounts (a rail a side, two cross
    // tubes, a tube to each of the 6 carried points: 10), then the same car with its flexible
    // one's 16 members.
    harness.state_mut().commands.push(Command::NewFromPreset(2));
    harness.run();
    let rigid = cylinders(harness.state()) - 10;
    harness.state_mut().commands.push(Command::NewFromPreset(3));
    harness.run();
    assert!(harness.state().design.has_flexible_subframe());
    assert_eq!(cylinders(harness.state()) - rigid, 16);
    let (report, builds) = harness.state().subframe(AxlePosition::Front);
    let report = report.expect("flexible").as_ref().expect("builds");
    assert!(report.free.len() >= 6 && report.mounted.len() >= 6);
    let mass = report.mass.expect("a frame");
    harness.state_mut().view.ui.subframe_window = true;
    harness.state_mut().view.ui.kc_window = true;
    harness.run();
    harness.get_by_label("free-free (6 rigid modes left out)");
    assert!(harness.state().kc().expect("K&C").rigid_subframe.is_some());
    // A point the subframe does not carry moves: nothing of the subframe is recomputed.
    let uca = PointRef {
        axle: AxlePosition::Front,
        side: Side::Left,
        point: PointId::UcaOuter,
    };
    let to = harness
        .state()
        .design
        .front
        .as_ref()
        .expect("front")
        .hardpoints
        .get(PointId::UcaOuter)
        .expect("uca")
        + glam::DVec3::new(0.0, 0.0, 0.005);
    harness
        .state_mut()
        .commands
        .push(Command::MovePoint { point: uca, to });
    harness.run();
    assert_eq!(harness.state().subframe(AxlePosition::Front).1, builds);
    // On the rig, deflected ×50 under the lateral load, the tubes (drawn first) move with the
    // attachments.
    let tube_ends = |app: &HardpointApp| {
        let scene = app.scene();
        scene
            .cylinders
            .iter()
            .take(16)
            .map(|c| c.world_from_unit)
            .collect::<Vec<_>>()
    };
    let at_rest = tube_ends(harness.state());
    {
        let ui = &mut harness.state_mut().view.ui;
        ui.kc_pose_shown = true;
        ui.kc_load = 1.0;
        ui.kc_exaggeration = 50.0;
    }
    harness.run();
    assert_ne!(tube_ends(harness.state()), at_rest);
    harness.state_mut().view.ui.kc_pose_shown = false;
    // Animating the first free mode draws every member in its eight elements.
    harness.state_mut().view.ui.kc_window = false;
    harness.state_mut().view.ui.subframe_mode = Some((false, 0));
    // An animation repaints every frame: step, not settle.
    harness.run_steps(3);
    assert_eq!(cylinders(harness.state()) - rigid, 16 * 8);
    harness.state_mut().view.ui.subframe_mode = None;
    harness.run_steps(3);
    harness.run();
    harness.snapshot("app_subframe_window");
    // A thicker wall is one undo step, and the frame weighs more.
    let original = harness.state().design.clone();
    let mut member = match original
        .front
        .as_ref()
        .and_then(|a| a.compliance.subframe.as_ref())
        .and_then(|s| s.elastic.as_ref())
    {
        Some(SubframeElastic::Frame(f)) => f.members[0].clone(),
        _ => panic!("a frame"),
    };
    member.section = Section::Tube {
        outer: 0.05,
        wall: 0.004,
    };
    harness.state_mut().commands.push(Command::MemberSection {
        axle: AxlePosition::Front,
        member: 0,
        spec: Box::new(member),
    });
    harness.run();
    let (report, after) = harness.state().subframe(AxlePosition::Front);
    assert_eq!(after, builds + 1);
    assert!(
        report
            .expect("flexible")
            .as_ref()
            .expect("builds")
            .mass
            .expect("frame")
            > mass
    );
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::Z);
    harness.run();
    assert_eq!(harness.state().design, original, "one undo step");
}

/// Steer mode draws its plots: the turning radius, infinite straight ahead and undefined at
/// the centre (a gap), within its window, titled so; no line gets a NaN point (egui asserts
/// on one in debug builds: this test panicked before the gaps were split out).
#[test]
fn the_steer_plots_draw_the_turning_radius_within_its_window() {
    let mut harness = harness();
    harness.state_mut().view.ui.motion = hardpoint::ui::MotionChoice::Steer;
    harness.run_steps(3);
    let _ = harness.get_by_label_contains("Turning radius (mm) (drawn within 20 m)");
}
