//! The menu bar and the motion toolbar.

use eframe::egui;

use super::{
    AxlesShown, BUMP_RANGE_MM, Command, MotionChoice, RACK_RANGE_MM, ROLL_RANGE_DEG, Shown,
    ViewState,
};

/// File, Edit and View menus, then the motion and pose controls.
pub(crate) fn menu_ui(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    egui::MenuBar::new().ui(ui, |ui| {
        ui.menu_button("File", |ui| file_menu(ui, view, shown, commands));
        ui.menu_button("Edit", |ui| edit_menu(ui, view, shown, commands));
        // The View menu stays open while its toggles are clicked (a standard view closes it).
        egui::containers::menu::MenuButton::new("View")
            .config(
                egui::containers::menu::MenuConfig::new()
                    .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside),
            )
            .ui(ui, |ui| view_menu(ui, view));
        ui.separator();
        toolbar_ui(ui, view);
    });
}

/// File: new, open, save, import, export, quit.
fn file_menu(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    ui.menu_button("New from preset", |ui| {
        for (i, name) in shown.design_presets.iter().enumerate() {
            if ui.button(*name).clicked() {
                commands.push(Command::NewFromPreset(i));
            }
        }
    });
    if ui.button("Open…").clicked() {
        commands.push(Command::OpenDialog);
    }
    ui.menu_button("Open recent", |ui| {
        for path in view.ui.recent.clone() {
            if ui.button(path.display().to_string()).clicked() {
                commands.push(Command::Open(path));
            }
        }
    });
    if ui.button("Save").clicked() {
        commands.push(Command::Save);
    }
    if ui.button("Save as…").clicked() {
        commands.push(Command::SaveAsDialog);
    }
    ui.separator();
    use super::command::Foreign;
    ui.menu_button("Import into this axle", |ui| {
        for kind in [
            Foreign::ChronoJson,
            Foreign::AdamsHardpoints,
            Foreign::HardpointCsv,
            Foreign::Workbook,
        ] {
            if ui.button(format!("{}…", kind.label())).clicked() {
                commands.push(Command::ImportDialog(kind));
            }
        }
    });
    ui.menu_button("Export", |ui| {
        for kind in [
            Foreign::ChronoJson,
            Foreign::AdamsHardpoints,
            Foreign::Workbook,
        ] {
            if ui.button(format!("{}…", kind.label())).clicked() {
                commands.push(Command::ExportDialog(kind));
            }
        }
    });
    if ui.button("Export hardpoint table (CSV)…").clicked() {
        commands.push(Command::ExportHardpointsDialog);
    }
    if ui.button("Export curves (CSV)…").clicked() {
        commands.push(Command::ExportCurvesDialog);
    }
    if ui.button("Export view (PNG)…").clicked() {
        commands.push(Command::ExportViewDialog);
    }
    if ui.button("Export report (HTML)…").clicked() {
        commands.push(Command::ExportReportDialog);
    }
    ui.separator();
    if ui.button("Quit").clicked() {
        commands.push(Command::Quit);
    }
}

/// Edit: undo, redo, the baseline, symmetric editing.
fn edit_menu(
    ui: &mut egui::Ui,
    view: &mut ViewState,
    shown: &Shown<'_>,
    commands: &mut Vec<Command>,
) {
    let (can_undo, can_redo) = (shown.can_undo, shown.can_redo);
    if ui
        .add_enabled(can_undo, egui::Button::new("Undo"))
        .clicked()
    {
        commands.push(Command::Undo);
    }
    if ui
        .add_enabled(can_redo, egui::Button::new("Redo"))
        .clicked()
    {
        commands.push(Command::Redo);
    }
    ui.separator();
    if ui.button("Set as baseline").clicked() {
        commands.push(Command::SetBaseline);
    }
    if ui
        .add_enabled(
            shown.baseline.is_some(),
            egui::Button::new(match shown.baseline_name {
                Some(name) => format!("Clear baseline ({name})"),
                None => "Clear baseline".to_owned(),
            }),
        )
        .clicked()
    {
        commands.push(Command::ClearBaseline);
    }
    ui.separator();
    ui.checkbox(&mut view.ui.symmetric, "Edit left and right together");
}

/// View: the standard views, what the 3D view draws, the windows.
fn view_menu(ui: &mut egui::Ui, view: &mut ViewState) {
    for (standard, key) in crate::render::StandardView::ALL
        .into_iter()
        .zip(["1", "Ctrl+1", "3", "7", "5"])
    {
        let title = format!("{} view", super::plot_axes::capitalised(standard.name()));
        if ui
            .add(egui::Button::new(title).shortcut_text(key))
            .clicked()
        {
            view.view_request = Some(super::ViewRequest::Standard(standard));
            ui.close();
        }
    }
    if ui
        .add(egui::Button::new("Fit to the car").shortcut_text("Home"))
        .clicked()
    {
        view.view_request = Some(super::ViewRequest::Reset);
        ui.close();
    }
    ui.separator();
    ui.checkbox(&mut view.ui.steer_axis, "Steer axis");
    ui.checkbox(&mut view.ui.front_view, "Front-view ICs and roll centre");
    ui.checkbox(&mut view.ui.side_view, "Side-view IC and anti line");
    ui.checkbox(&mut view.ui.roll_axis, "Roll axis");
    ui.checkbox(&mut view.ui.ackermann, "Ackermann (steer, top view)");
    ui.checkbox(&mut view.ui.labels, "Labels");
    ui.checkbox(&mut view.ui.hide_wheels, "Hide wheels");
    ui.checkbox(&mut view.ui.outline_wheels, "Tyres as outlines");
    ui.checkbox(&mut view.ui.translucent_wheels, "Translucent tyres");
    ui.checkbox(
        &mut view.ui.see_through_orthographic,
        "See-through tyres in front, side and top views",
    );
    ui.checkbox(&mut view.ui.frame_time, "Frame time");
    ui.separator();
    ui.checkbox(&mut view.ui.ride_window, "Ride & roll");
    ui.checkbox(&mut view.ui.handling_window, "Handling");
    ui.checkbox(&mut view.ui.kc_window, "K&C rig");
    ui.checkbox(&mut view.ui.subframe_window, "Subframe");
    ui.checkbox(&mut view.ui.gradient_window, "Gradients");
    ui.checkbox(&mut view.ui.study_window, "Study");
    ui.checkbox(&mut view.ui.manoeuvre_window, "Manoeuvre");
}

/// The motion, pose and range controls and the snap step.
fn toolbar_ui(ui: &mut egui::Ui, view: &mut ViewState) {
    let before = view.ui.motion;
    let motion_label = ui.label("Motion");
    egui::ComboBox::from_id_salt("motion")
        .selected_text(motion_name(view.ui.motion))
        .show_ui(ui, |ui| {
            for m in [MotionChoice::Bump, MotionChoice::Roll, MotionChoice::Steer] {
                ui.selectable_value(&mut view.ui.motion, m, motion_name(m));
            }
        })
        .response
        .labelled_by(motion_label.id);
    if view.ui.motion != before {
        view.ui.pose_value = 0.0;
    }
    let (half, unit) = match view.ui.motion {
        MotionChoice::Bump => (view.ui.bump_range_mm, " mm"),
        MotionChoice::Roll => (view.ui.roll_range_deg, "°"),
        MotionChoice::Steer => (view.ui.rack_range_mm, " mm"),
    };
    let range = -half..=half;
    let pose = ui.label("Pose");
    ui.add(egui::Slider::new(&mut view.ui.pose_value, range).suffix(unit))
        .labelled_by(pose.id);
    if ui
        .button("0")
        .on_hover_text("back to the design position")
        .clicked()
    {
        view.ui.pose_value = 0.0;
    }
    ui.menu_button("Ranges…", |ui| {
        egui::Grid::new("ranges").show(ui, |ui| {
            ui.label("bump ±");
            ui.add(
                egui::DragValue::new(&mut view.ui.bump_range_mm)
                    .range(BUMP_RANGE_MM.0..=BUMP_RANGE_MM.1)
                    .suffix(" mm"),
            );
            ui.end_row();
            ui.label("roll ±");
            ui.add(
                egui::DragValue::new(&mut view.ui.roll_range_deg)
                    .range(ROLL_RANGE_DEG.0..=ROLL_RANGE_DEG.1)
                    .speed(0.05)
                    .suffix("°"),
            );
            ui.end_row();
            ui.label("rack ±");
            ui.add(
                egui::DragValue::new(&mut view.ui.rack_range_mm)
                    .range(RACK_RANGE_MM.0..=RACK_RANGE_MM.1)
                    .suffix(" mm"),
            );
            ui.end_row();
        });
    });
    ui.separator();
    let show_label = ui.label("Show");
    egui::ComboBox::from_id_salt("shown")
        .selected_text(match view.ui.shown {
            AxlesShown::Front => "front axle",
            AxlesShown::Rear => "rear axle",
            AxlesShown::Both => "both axles",
        })
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut view.ui.shown, AxlesShown::Front, "front axle");
            ui.selectable_value(&mut view.ui.shown, AxlesShown::Rear, "rear axle");
            ui.selectable_value(&mut view.ui.shown, AxlesShown::Both, "both axles");
        })
        .response
        .labelled_by(show_label.id);
    let snap = ui.label("Ctrl-drag snaps to");
    ui.add(
        egui::DragValue::new(&mut view.ui.snap_mm)
            .range(0.0..=10.0)
            .speed(0.1)
            .suffix(" mm"),
    )
    .labelled_by(snap.id)
    .on_hover_text(
        "with Ctrl held, dragged coordinates snap to this step; without, they round to \
         0.1 mm (0.01 mm with Shift, which moves the point a tenth of the pointer)",
    );
}

/// The motion's name as the UI shows it.
pub(crate) fn motion_name(m: MotionChoice) -> &'static str {
    match m {
        MotionChoice::Bump => "bump",
        MotionChoice::Roll => "roll",
        MotionChoice::Steer => "steer (rack)",
    }
}
