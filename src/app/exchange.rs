//! File ▸ Import into this axle and File ▸ Export: other tools' files (`crate::io::chrono`,
//! `adams`, `hardpoint_csv`, `workbook`). An import is one undo step and keeps the file the
//! design came from; a file that cannot be read leaves the design as it was and the status
//! line says where it went wrong.

use std::path::Path;

use super::HardpointApp;
use crate::io::{self, files};
use crate::kinematics::{AxleModel, Hardpoints};
use crate::ui::Foreign;
use crate::units::{m_to_mm, rad_to_deg};

/// The file extensions of a kind, for the dialogs' filters.
pub(super) fn extensions(kind: Foreign) -> &'static [&'static str] {
    match kind {
        Foreign::ChronoJson => &["json"],
        Foreign::AdamsHardpoints => &["sub", "txt"],
        Foreign::HardpointCsv => &["csv"],
        Foreign::Workbook => &["xlsx"],
    }
}

impl HardpointApp {
    /// Reads `path` as `kind` into the table's axle; the status says what happened.
    pub(super) fn import_foreign(&mut self, kind: Foreign, path: &Path) {
        let position = self.view.ui.table_axle.position();
        let mut design = self.design.clone();
        let result: Result<Vec<String>, String> = (|| {
            let named = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
            let mut notes = Vec::new();
            match kind {
                Foreign::ChronoJson => {
                    let text = files::read_text(path).map_err(|e| e.to_string())?;
                    let suspension = io::chrono::parse_chrono(&text).map_err(|e| named(&e))?;
                    io::chrono::import_into(&mut design, position, &suspension, None)
                        .map_err(|e| named(&e))?;
                    notes.extend(suspension.notes);
                }
                Foreign::AdamsHardpoints | Foreign::HardpointCsv | Foreign::Workbook => {
                    let axle = design
                        .axle_mut(position)
                        .ok_or_else(|| format!("the design has no {} axle", position.name()))?;
                    let (left, right) = match kind {
                        Foreign::AdamsHardpoints => {
                            let text = files::read_text(path).map_err(|e| e.to_string())?;
                            let table = io::adams::parse_adams(&text, axle.topology)
                                .map_err(|e| named(&e))?;
                            notes.extend(
                                table
                                    .unknown
                                    .iter()
                                    .map(|(line, name)| format!("line {line}: `{name}` left out")),
                            );
                            // Adams's points are the axle as set up (as its export writes).
                            axle.setup = crate::kinematics::SetupAdjustments::default();
                            (table.left, Hardpoints::default())
                        }
                        Foreign::HardpointCsv => {
                            let text = files::read_text(path).map_err(|e| e.to_string())?;
                            let table = io::parse_hardpoint_table_in(&text, axle.topology, None)
                                .map_err(|e| named(&e))?;
                            (table.left, table.right)
                        }
                        _ => {
                            let bytes = files::read_bytes(path).map_err(|e| e.to_string())?;
                            let table = io::workbook::read_hardpoint_sheet(
                                &bytes,
                                Some(&io::workbook::hardpoint_sheet(position)),
                                axle.topology,
                                None,
                            )
                            .map_err(|e| named(&e))?;
                            (table.left, table.right)
                        }
                    };
                    axle.hardpoints = left;
                    axle.right_overrides = right;
                }
            }
            let axle = design.axle(position).ok_or("no axle")?;
            AxleModel::from_design(&design, position, axle).map_err(|e| named(&e))?;
            Ok(notes)
        })();
        match result {
            Ok(notes) => {
                let before = std::mem::replace(&mut self.design, design);
                self.close_edit();
                self.note_edit(before);
                self.close_edit();
                let mut status = format!(
                    "imported {} into the {} axle",
                    path.display(),
                    position.name()
                );
                for note in notes {
                    status.push_str("; ");
                    status.push_str(&note);
                }
                self.status = status;
            }
            Err(message) => self.status = format!("not imported: {message}"),
        }
    }

    /// The design report of the current design (its text as Save would write it, hashed),
    /// with the baseline beside it when one is set.
    pub(super) fn report_html(&self) -> String {
        use crate::io::report::{Baseline, ReportInput, write_report};
        let text = io::write_design(&self.design);
        write_report(&ReportInput {
            design: &self.design,
            file: self.path.as_ref().map(|p| p.display().to_string()),
            text: &text,
            analysis: &self.derived.analysis,
            baseline: self.baseline.as_ref().map(|(design, derived)| Baseline {
                name: &self.baseline_name,
                design,
                analysis: &derived.analysis,
            }),
            views: crate::views::report_views(&self.design),
        })
    }

    /// Solves the turnbuckle (toe) or the shim stack (camber) and makes the adjusted axle the
    /// design, one undo step; the status says the adjustment or why there is none.
    pub(super) fn set_up(
        &mut self,
        position: crate::kinematics::AxlePosition,
        target: crate::ui::SetUpTarget,
    ) {
        use crate::kinematics::setup::{solve_camber, solve_ride_height, solve_toe};
        use crate::ui::SetUpTarget;
        let solved = match target {
            SetUpTarget::Toe(toe) => {
                solve_toe(&self.design, position, toe).map(|(change, axle)| {
                    (
                        format!(
                            "tie rod {:+.3} mm: static toe {:.3} deg",
                            m_to_mm(change),
                            rad_to_deg(toe)
                        ),
                        axle,
                    )
                })
            }
            SetUpTarget::RideHeight(height) => solve_ride_height(&self.design, position, height)
                .map(|(change, axle)| {
                    (
                        format!(
                            "pushrod {:+.3} mm: ride height {:+.1} mm",
                            m_to_mm(change),
                            m_to_mm(height)
                        ),
                        axle,
                    )
                }),
            SetUpTarget::Clear => self
                .design
                .axle(position)
                .cloned()
                .map(|mut axle| {
                    axle.setup = crate::kinematics::SetupAdjustments::default();
                    ("adjustments cleared".to_owned(), axle)
                })
                .ok_or(crate::kinematics::setup::SetupError::NoAxle(
                    position.name(),
                )),
            SetUpTarget::Camber(camber) => {
                solve_camber(&self.design, position, camber, glam::DVec3::Y).map(|(stack, axle)| {
                    (
                        format!(
                            "camber shims {:+.3} mm: static camber {:.3} deg",
                            m_to_mm(stack),
                            rad_to_deg(camber)
                        ),
                        axle,
                    )
                })
            }
        };
        match solved {
            Ok((what, axle)) => {
                let mut design = self.design.clone();
                match position {
                    crate::kinematics::AxlePosition::Front => design.front = Some(axle),
                    crate::kinematics::AxlePosition::Rear => design.rear = Some(axle),
                }
                let before = std::mem::replace(&mut self.design, design);
                self.close_edit();
                self.note_edit(before);
                self.close_edit();
                self.status = format!("{} axle set up: {what}", position.name());
            }
            Err(e) => {
                self.status = format!("not set up: {e}");
                self.status_is_problem = true;
            }
        }
    }

    /// Writes the table's axle (the design, for a workbook) to `path` as `kind`.
    pub(super) fn export_foreign(&mut self, kind: Foreign, path: &Path) {
        let position = self.view.ui.table_axle.position();
        let Some(as_drawn) = self.design.axle(position) else {
            self.status = format!("the design has no {} axle", position.name());
            return;
        };
        // Other tools get the axle as set up (they have no set-up adjustments of their own);
        // the hardpoint table keeps the points as drawn, beside the design's adjustments.
        let axle = match crate::kinematics::setup::baked(as_drawn) {
            Ok(axle) => axle,
            Err(e) => {
                self.status = format!("not exported: set-up: {e}");
                self.status_is_problem = true;
                return;
            }
        };
        let bytes: Result<Vec<u8>, String> = match kind {
            Foreign::ChronoJson => {
                let name = format!("{} {}", self.design.name, position.name());
                io::chrono::write_chrono(&axle, &name, None)
                    .map(String::into_bytes)
                    .map_err(|e| e.to_string())
            }
            Foreign::AdamsHardpoints if !axle.right_overrides.is_empty() => Err(
                "an Adams [HARDPOINT] table is symmetric (left/right), but this axle overrides right-side points: export the hardpoint table instead".into(),
            ),
            Foreign::AdamsHardpoints => Ok(io::adams::write_adams(
                &axle.hardpoints,
                &format!("{} {} axle", self.design.name, position.name()),
            )
            .into_bytes()),
            Foreign::HardpointCsv => Ok(io::write_hardpoint_table(
                &as_drawn.hardpoints,
                &as_drawn.right_overrides,
            )
            .into_bytes()),
            Foreign::Workbook => io::workbook::write_workbook(
                &self.design,
                &self.derived.analysis,
                io::convention::Convention::Iso,
            )
            .map_err(|e| e.to_string()),
        };
        match bytes {
            Ok(bytes) => self.write_export(path, &bytes),
            Err(message) => self.status = format!("not exported: {message}"),
        }
    }
}
