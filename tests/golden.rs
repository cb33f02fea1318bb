//! Text goldens: one sweep CSV and the JSON of each command that writes JSON, byte for byte,
//! so a change of any output (a column, a number, its format) is seen in review.
//! They are insta snapshots: `INSTA_UPDATE=always cargo test --test golden` rewrites them; a
//! mismatch prints the diff and leaves `NAME.snap.new` beside the golden. The numbers themselves are tested against hand calculations elsewhere
//! (identities.rs, ride.rs, handling.rs); these guard the files users keep.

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

/// `actual` against its snapshot `tests/golden/NAME.snap` (insta: a mismatch shows the diff and
/// leaves `NAME.snap.new`; `INSTA_UPDATE=always` rewrites them).
fn check(name: &str, actual: &[u8]) {
    let text = String::from_utf8(actual.to_vec()).expect("the program writes UTF-8");
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("golden");
    settings.set_prepend_module_to_snapshot(false);
    settings.set_omit_expression(true);
    settings.bind(|| insta::assert_snapshot!(name, text));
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
