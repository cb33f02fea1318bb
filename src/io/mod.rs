//! Files: design TOML, hardpoint-table CSV, sweep CSV, the built-in presets. The only module
//! that knows serde; everything it hands the core is checked (finite, in range, complete).

pub mod adams;
pub mod chrono;
pub mod convention;
pub mod csv_rows;
pub mod design_edit;
pub mod design_file;
pub mod files;
pub mod handling_json;
pub mod hardpoint_csv;
pub mod json;
pub mod kc_report;
pub mod number;
pub mod png_image;
pub mod presets;
pub mod report;
pub(crate) mod report_plot;
pub mod report_values;
pub mod ride_json;
pub mod ride_preset;
pub mod schedule_csv;
pub mod simulation;
pub mod stiffness_file;
pub mod study_file;
pub mod study_report;
pub mod subframe_report;
pub mod sweep_csv;
pub mod tir;
pub mod tyre_size;
pub mod workbook;

pub use design_file::{DesignError, check_design, parse_design, write_design};
pub use hardpoint_csv::{
    HardpointTable, TableError, parse_hardpoint_table, parse_hardpoint_table_in,
    write_hardpoint_table, write_hardpoint_table_in,
};
pub use sweep_csv::write_sweep_csv;
