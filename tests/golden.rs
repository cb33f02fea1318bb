//! Text goldens: one sweep CSV and the JSON of each command that writes JSON, byte for byte,
//! so a change of any output (a column, a number, its format) is seen in review.
//! `UPDATE_GOLDENS=1 cargo test --test golden` rewrites them; a mismatch leaves `NAME.new`
//! beside the golden. The numbers themselves are tested against hand calculations elsewhere
//! (identities.rs, ride.rs, handling.rs); these guard the files users keep.

use std::path::PathBuf;
use std::process::Command;

fn run(args: &[&str]) -> Vec<u8> {
    let out = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out.stdout
}

fn check(name: &str, actual: &[u8]) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(name);
    let update = matches!(
        std::env::var("UPDATE_GOLDENS").as_deref(),
        Ok("1" | "true" | "yes")
    );
    if update {
        std::fs::write(&path, actual).expect("writes golden");
        return;
    }
    let expected = std::fs::read(&path)
        .unwrap_or_else(|_| panic!("no golden {}: run with UPDATE_GOLDENS=1", path.display()));
    if expected != actual {
        let new = path.with_extension(format!(
            "{}.new",
            path.extension().and_then(|e| e.to_str()).unwrap_or("")
        ));
        std::fs::write(&new, actual).expect("writes");
        let first = expected
            .split(|b| *b == b'\n')
            .zip(actual.split(|b| *b == b'\n'))
            .position(|(a, b)| a != b)
            .map_or(0, |i| i + 1);
        panic!(
            "{name} differs from its golden (first at line {first}); see {}",
            new.display()
        );
    }
}

#[test]
fn sweep_csv_matches_its_golden() {
    check(
        "sweep_default_front_bump.csv",
        &run(&[
            "sweep", "default", "--from", "-40", "--to", "40", "--step", "20",
        ]),
    );
    check(
        "sweep_hatchback_front_steer.csv",
        &run(&[
            "sweep",
            "presets/hatchback.toml",
            "--motion",
            "steer",
            "--from",
            "-20",
            "--to",
            "20",
            "--step",
            "10",
        ]),
    );
}

#[test]
fn ride_json_matches_its_golden() {
    check(
        "ride_default_olley_sport.json",
        &run(&["ride", "default", "--preset", "olley_sport", "--json"]),
    );
}

#[test]
fn handling_json_matches_its_golden() {
    check(
        "handling_default_80kph.json",
        &run(&["handling", "default", "--speed-kph", "80", "--json"]),
    );
}

#[test]
fn summary_matches_its_golden() {
    check("summary_default.txt", &run(&["summary", "default"]));
}
