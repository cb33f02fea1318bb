//! Damaged files never crash the reader or what runs after it: every preset truncated at many
//! points, and with bytes overwritten, deleted or duplicated at random (fixed seed), either
//! parses to a design that analyses without panicking or is an error that names a line.

mod common;

use common::Rng;
use hardpoint::analysis::{Analysis, AnalysisSettings};
use hardpoint::io::presets::PRESETS;
use hardpoint::io::{parse_design, parse_hardpoint_table, write_hardpoint_table};

/// Reads `text`; a design that parses is analysed (sweeps, pose) and its problems listed.
fn read_and_use(text: &str) -> Result<(), String> {
    match parse_design(text) {
        Ok(design) => {
            let analysis = Analysis::compute(&design, &AnalysisSettings::default());
            let _ = analysis.problems();
            Ok(())
        }
        Err(e) => Err(e.to_string()),
    }
}

#[track_caller]
fn names_a_line(message: &str, what: &str) {
    assert!(
        message.contains("line ") || message.contains(" axle"),
        "{what}: the message names no line or axle: {message}"
    );
}

#[test]
fn truncated_design_files_are_errors_with_a_line_or_valid_designs() {
    for (name, text) in PRESETS {
        let cuts = (0..text.len()).step_by(97).chain([text.len() - 1]);
        for cut in cuts {
            let Some(prefix) = text.get(..cut) else {
                continue;
            };
            if let Err(message) = read_and_use(prefix) {
                names_a_line(&message, &format!("{name} cut at byte {cut}"));
            }
        }
    }
}

#[test]
fn randomly_damaged_design_files_never_crash_the_reader() {
    let mut rng = Rng(0x4441_4D41_4745_4421); // "DAMAGED!"
    let junk = b"=[]{}\",.#\n 0123456789-e+naifxyz_";
    let mut rejected = 0;
    for (name, text) in PRESETS {
        for case in 0..150 {
            let mut bytes = text.as_bytes().to_vec();
            for _ in 0..1 + rng.next_u64() % 4 {
                let at = (rng.next_u64() as usize) % bytes.len();
                match rng.next_u64() % 3 {
                    0 => bytes[at] = junk[(rng.next_u64() as usize) % junk.len()],
                    1 => {
                        bytes.remove(at);
                    }
                    _ => {
                        let b = bytes[at];
                        bytes.insert(at, b);
                    }
                }
            }
            let Ok(damaged) = String::from_utf8(bytes) else {
                continue;
            };
            if let Err(message) = read_and_use(&damaged) {
                names_a_line(&message, &format!("{name} case {case}"));
                rejected += 1;
            }
        }
    }
    assert!(
        rejected > 100,
        "the damage was noticed ({rejected} rejected)"
    );
}

#[test]
fn damaged_hardpoint_tables_are_errors_or_tables() {
    let mut rng = Rng(0x5441_424C_4553_2121); // "TABLES!!"
    for (_, text) in PRESETS {
        let design = parse_design(text).expect("preset");
        for axle in [design.front.as_ref(), design.rear.as_ref()]
            .into_iter()
            .flatten()
        {
            let table = write_hardpoint_table(&axle.hardpoints, &axle.right_overrides);
            for cut in (0..table.len()).step_by(13) {
                let _ = parse_hardpoint_table(&table[..cut], axle.topology);
            }
            for _ in 0..100 {
                let mut bytes = table.as_bytes().to_vec();
                let at = (rng.next_u64() as usize) % bytes.len();
                bytes[at] = b",x9-.\n#"[(rng.next_u64() as usize) % 7];
                if let Ok(damaged) = String::from_utf8(bytes)
                    && let Err(e) = parse_hardpoint_table(&damaged, axle.topology)
                {
                    let message = e.to_string();
                    assert!(
                        message.contains("line ") || message.contains("no row for"),
                        "{message}"
                    );
                }
            }
        }
    }
}
