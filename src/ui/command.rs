//! What the UI asks the app to do: every change to the design and every side effect (files,
//! dialogs, undo, baseline) goes through one of these; the app runs them after the UI pass.

use std::path::PathBuf;

use glam::DVec3;

use crate::kinematics::{AxlePosition, BushingSpec, PointId};
use crate::render::PointRef;
use crate::ride::AxleElastics;

/// Another tool's file, for File ▸ Import and Export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Foreign {
    /// A Chrono::Vehicle suspension JSON: the whole axle.
    ChronoJson,
    /// An Adams/Car subsystem's `[HARDPOINT]` block: the axle's hardpoints.
    AdamsHardpoints,
    /// A hardpoint table (CSV, its convention stamped).
    HardpointCsv,
    /// A workbook: export the whole design; import a hardpoint sheet.
    Workbook,
}

impl Foreign {
    /// As the menu names it.
    pub fn label(self) -> &'static str {
        match self {
            Foreign::ChronoJson => "Chrono suspension (JSON)",
            Foreign::AdamsHardpoints => "Adams/Car hardpoints (.sub)",
            Foreign::HardpointCsv => "Hardpoint table (CSV)",
            Foreign::Workbook => "Workbook (xlsx)",
        }
    }
}

/// What a set-up solve aims at (SI: rad, m), or clearing the adjustments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SetUpTarget {
    Toe(f64),
    Camber(f64),
    /// The body's height above its design position at static load, by the pushrod's length.
    RideHeight(f64),
    /// Every adjustment back to zero: the axle as drawn.
    Clear,
}

/// A request from the UI.
#[derive(Clone, Debug, PartialEq)]
pub enum Command {
    /// Move a hardpoint to a design coordinate (m, vehicle frame, on its own side). With
    /// symmetric editing a right-side point moves its left twin mirrored; without, it becomes
    /// a right-side override.
    MovePoint {
        point: PointRef,
        to: DVec3,
    },
    /// Replace the bushing at `point` of an axle.
    SetBushing {
        axle: AxlePosition,
        point: PointId,
        spec: Box<BushingSpec>,
    },
    /// Replace a flexible subframe's member (its section or material) on an axle.
    MemberSection {
        axle: AxlePosition,
        member: usize,
        spec: Box<crate::kinematics::MemberSpec>,
    },
    /// Put a ride preset's springs, bars and dampers into the design (front, rear).
    ApplyRideSetup(Box<[AxleElastics; 2]>),
    /// The answer to "discard unsaved changes?": run the waiting command, or drop it.
    Discard(bool),
    NewFromPreset(usize),
    Open(PathBuf),
    OpenDialog,
    Save,
    SaveAsDialog,
    ExportHardpointsDialog,
    /// Set an axle up as a mechanic would (one undo step): the tie-rod turnbuckle for a static
    /// toe, camber shims (outboard, along Y) for a static camber (rad), the pushrod's length
    /// for a ride height (m), or clear the adjustments.
    SetUp {
        axle: AxlePosition,
        target: SetUpTarget,
    },
    /// Bring the table's axle in from another tool's file (one undo step).
    ImportDialog(Foreign),
    /// Write the table's axle (a workbook: the design) in another tool's format.
    ExportDialog(Foreign),
    ExportCurvesDialog,
    ExportViewDialog,
    /// The design report (HTML), with the baseline beside it when one is set.
    ExportReportDialog,
    /// One plot (this metric, the chosen axle and motion, with the baseline) as SVG.
    ExportPlotDialog(crate::metric::MetricId),
    Undo,
    Redo,
    /// Run the Study window's study (a DOE or NSGA-II) in the background; cancel it.
    StudyRun(super::study_ui::StudyRun),
    StudyCancel,
    /// Overlay a result point's curves on the plots (`None`: stop).
    StudyPreview(Option<usize>),
    /// Put a result point's variables into the design (one undo step).
    StudyApply(usize),
    StudyOpenDialog,
    StudySaveDialog,
    /// Run the Manoeuvre window's manoeuvre in the background (and the baseline's beside it);
    /// cancel it.
    ManoeuvreRun,
    ManoeuvreCancel,
    SetBaseline,
    ClearBaseline,
    /// After New or Open: keep comparing with the baseline set aside (true) or clear it.
    KeepBaseline(bool),
    Quit,
}
