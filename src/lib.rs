//! Hardpoint: suspension kinematics for chassis engineers.
//!
//! Module map (see ARCHITECTURE.md): [`kinematics`] is the pure solver and metrics core;
//! [`io`] reads and writes design files, hardpoint tables and sweep CSVs; [`units`] holds the
//! only unit conversions; [`cli`] runs the command-line subcommands.

// No unwrap or expect in shipped code (the house style: errors are values); tests may.
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

/// A table of figures (the registry's building block, `figure.rs`): an enum `$name` with one
/// variant per figure of the typed result `$report`, each with its key (the last segment of its
/// dotted path, as the JSON writers and the studies spell it), its edge unit, a label for
/// people, and how its value (in the edge unit, exactly as the JSON has always written it;
/// `None` where the report has none) is read from the report.
macro_rules! figure_table {
    ($(#[$doc:meta])* $name:ident of $report:ty {
        $($id:ident => ($key:expr, $unit:expr, $label:expr, $value:expr),)*
    }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $($id,)*
        }

        impl $name {
            /// Every figure of the table, in the order the reports write them.
            pub const ALL: &'static [$name] = &[$($name::$id,)*];

            /// The key (the last segment of the figure's dotted path).
            pub fn key(self) -> &'static str {
                match self {
                    $($name::$id => $key,)*
                }
            }

            /// The edge unit of [`Self::value`].
            pub fn unit(self) -> $crate::units::Unit {
                match self {
                    $($name::$id => $unit,)*
                }
            }

            /// The name people read.
            pub fn label(self) -> &'static str {
                match self {
                    $($name::$id => $label,)*
                }
            }

            /// The value in the edge unit; `None` where the report has none.
            pub fn value(self, report: &$report) -> Option<f64> {
                let read: fn(&$report) -> Option<f64> = match self {
                    $($name::$id => $value,)*
                };
                read(report)
            }

            /// The figure whose key is `key`.
            pub fn from_key(key: &str) -> Option<$name> {
                Self::ALL.iter().copied().find(|f| f.key() == key)
            }
        }
    };
}

pub mod analysis;
pub mod app;
pub mod cli;
pub mod compliance;
pub mod design_path;
pub mod figure;
pub mod gradients;
pub mod handling;
pub mod io;
pub mod kinematics;
pub mod metric;
pub mod render;
pub mod ride;
pub mod study;
pub mod tyre;
pub mod ui;
pub mod units;
pub mod vehicle;
pub mod views;
