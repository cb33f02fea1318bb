//! Every input that once crashed the program (exit 101, an abort, an unbounded allocation) or
//! damaged the machine, run as a user would: each must end with a clear message and exit 2
//! (or a quiet 0 for a closed pipe), never a panic, and never touch what it must not.

use std::ffi::OsStr;
use std::os::unix::ffi::OsStrExt;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

fn hardpoint<S: AsRef<OsStr>>(args: &[S]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::null())
        .output()
        .expect("runs")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("hardpoint-crashes-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit 2 with `needle` in the message, and no panic.
#[track_caller]
fn fails_cleanly(out: &Output, needle: &str) {
    let err = stderr(out);
    assert_eq!(out.status.code(), Some(2), "exit status; stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains(needle), "expected `{needle}` in: {err}");
}

#[test]
fn a_file_name_that_is_not_utf8_is_reported_not_a_panic() {
    let name = OsStr::from_bytes(b"x\xff.toml");
    let out = hardpoint(&[OsStr::new("summary"), name]);
    fails_cleanly(&out, "cannot read x");
}

#[test]
fn absurd_poses_stop_at_the_lock_without_huge_allocations() {
    let png = scratch("pose.png");
    let png = png.to_str().expect("utf8");
    for (key, value, needle) in [
        ("--travel", "1e300", "beyond ±10000 mm"),
        ("--travel", "1e8", "beyond ±10000 mm"),
        ("--rack", "1e9", "beyond ±10000 mm"),
        ("--roll", "1e8", "beyond ±80 deg"),
        ("--travel", "inf", "not a finite number"),
    ] {
        let out = hardpoint(&["render", "default", "--out", png, key, value]);
        fails_cleanly(&out, needle);
    }
    // Within the bounds but past the lock: the lock is named, found by continuation.
    let out = hardpoint(&["render", "default", "--out", png, "--travel", "9000"]);
    fails_cleanly(&out, "the mechanism locks at travel");
    let out = hardpoint(&["render", "default", "--out", png, "--roll", "79"]);
    fails_cleanly(&out, "the mechanism locks at roll");
}

#[test]
fn a_full_disk_or_a_closed_pipe_on_stdout_is_handled() {
    let full = std::fs::File::create("/dev/full").expect("/dev/full");
    let out = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(["sweep", "default"])
        .stdout(full)
        .output()
        .expect("runs");
    fails_cleanly(&out, "cannot write to standard output");
    // A closed pipe: the reader goes away after one byte; the program ends quietly.
    let mut child = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(["sweep", "default", "--step", "0.01"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawns");
    {
        use std::io::Read;
        let mut stdout = child.stdout.take().expect("pipe");
        let mut one = [0u8; 1];
        stdout.read_exact(&mut one).expect("one byte");
    }
    let out = child.wait_with_output().expect("ends");
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(stderr(&out).is_empty(), "quiet: {}", stderr(&out));
    // And a full stderr does not turn exit 2 into a panic.
    let out = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args(["summary", "no/such/design.toml"])
        .stderr(std::fs::File::create("/dev/full").expect("/dev/full"))
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn a_point_far_outside_any_car_is_an_error_naming_it() {
    let text = hardpoint::io::presets::PRESETS[0].1.replacen(
        "lca_front = [230, 355, 124]",
        "lca_front = [230, 355, 1e9]",
        1,
    );
    assert!(text.contains("1e9"), "the preset has the point");
    let file = scratch("far.toml");
    std::fs::write(&file, text).expect("writes");
    let png = scratch("far.png");
    let out = hardpoint(&[
        OsStr::new("render"),
        file.as_os_str(),
        OsStr::new("--out"),
        png.as_os_str(),
    ]);
    fails_cleanly(
        &out,
        "`front.hardpoints.lca_front`: 1000000000 mm is beyond ±100000 mm",
    );
    assert!(!png.exists(), "no image written");
}

#[test]
fn endless_and_oversized_inputs_are_cut_off_with_a_message() {
    let out = hardpoint(&["summary", "/dev/zero"]);
    fails_cleanly(&out, "/dev/zero is larger than 16 MiB");
}

#[test]
fn out_to_a_device_writes_into_it_and_never_replaces_it() {
    use std::os::unix::fs::FileTypeExt;
    let out = hardpoint(&["sweep", "default", "--out", "/dev/null"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let kind = std::fs::metadata("/dev/null").expect("meta").file_type();
    assert!(kind.is_char_device(), "/dev/null is still a device");
}

#[test]
fn bad_out_paths_fail_and_leave_no_temporary_files() {
    let dir = scratch("outdir");
    std::fs::create_dir_all(&dir).expect("dir");
    let out = hardpoint(&[
        OsStr::new("sweep"),
        OsStr::new("default"),
        OsStr::new("--out"),
        dir.as_os_str(),
    ]);
    fails_cleanly(&out, "it is a directory");
    let out = hardpoint(&["sweep", "default", "--out", ""]);
    fails_cleanly(&out, "a value is required for '--out <FILE.csv>'");
    let parent = dir.parent().expect("parent");
    let litter: Vec<_> = std::fs::read_dir(parent)
        .expect("lists")
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with("-tmp"))
        .collect();
    assert!(litter.is_empty(), "{litter:?}");
}

#[test]
fn out_equal_to_an_input_is_refused_and_the_input_kept() {
    let design = scratch("input.toml");
    std::fs::write(&design, hardpoint::io::presets::PRESETS[0].1).expect("writes");
    let before = std::fs::read(&design).expect("reads");
    let out = hardpoint(&[
        OsStr::new("sweep"),
        design.as_os_str(),
        OsStr::new("--out"),
        design.as_os_str(),
    ]);
    fails_cleanly(&out, "is also an input of this command");
    assert_eq!(
        std::fs::read(&design).expect("reads"),
        before,
        "input untouched"
    );
}

#[test]
fn absurd_options_get_messages_in_the_users_units() {
    for (args, needle) in [
        (
            &["sweep", "default", "--step", "-1"][..],
            "--step -1 mm: the step must be at least 1e-6 mm",
        ),
        (
            &["sweep", "default", "--step", "1e-17"][..],
            "the step must be at least 1e-6 mm",
        ),
        (
            &["handling", "default", "--speed-kph", "1e-9"][..],
            "--speed-kph: 0.000000001 km/h is not in 1 to 500 km/h",
        ),
        (
            &["sweep", "default", "--axle", "rear", "--axle", "front"][..],
            "'--axle <AXLE>' cannot be used multiple times",
        ),
        (
            &["sweep", "--bogus", "default"][..],
            "unexpected argument '--bogus'",
        ),
    ] {
        fails_cleanly(&hardpoint(args), needle);
    }
}

#[test]
fn help_works_on_every_subcommand_and_version_on_the_program() {
    for sub in [
        "sweep",
        "summary",
        "export-hardpoints",
        "import-hardpoints",
        "render",
        "ride",
        "handling",
    ] {
        let out = hardpoint(&[sub, "--help"]);
        assert!(out.status.success(), "{sub} --help: {}", stderr(&out));
        assert!(String::from_utf8_lossy(&out.stdout).contains("Usage: hardpoint"));
    }
    let out = hardpoint(&["--version"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("hardpoint "));
}

#[test]
fn a_successful_render_prints_nothing_on_stderr() {
    let png = scratch("quiet.png");
    let out = Command::new(env!("CARGO_BIN_EXE_hardpoint"))
        .args([
            "render",
            "default",
            "--samples",
            "1",
            "--width",
            "64",
            "--height",
            "48",
            "--out",
        ])
        .arg(&png)
        .env_remove("XDG_RUNTIME_DIR")
        .output()
        .expect("runs");
    assert!(out.status.success(), "{}", stderr(&out));
    assert!(stderr(&out).is_empty(), "stderr: {}", stderr(&out));
}

#[test]
fn a_full_disk_leaves_the_old_file_whole_and_no_temporary_file() {
    // A 64 KiB tmpfs: the 180 kB sweep cannot fit. Needs root (CI and the developers'
    // machines run as root); elsewhere the test says so and checks nothing.
    let dir = scratch("smallfs");
    std::fs::create_dir_all(&dir).expect("dir");
    let mounted = Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"])
        .arg(&dir)
        .status()
        .is_ok_and(|s| s.success());
    if !mounted {
        eprintln!("skipped: cannot mount a small tmpfs here (not root?)");
        return;
    }
    let target = dir.join("out.csv");
    std::fs::write(&target, "old content\n").expect("writes");
    let out = hardpoint(&[
        OsStr::new("sweep"),
        OsStr::new("default"),
        OsStr::new("--out"),
        target.as_os_str(),
    ]);
    let kept = std::fs::read_to_string(&target);
    let entries: Vec<String> = std::fs::read_dir(&dir)
        .expect("lists")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    let _ = Command::new("umount").arg(&dir).status();
    fails_cleanly(&out, "No space left on device");
    assert_eq!(
        kept.expect("reads"),
        "old content\n",
        "the old file is whole"
    );
    assert_eq!(entries, ["out.csv"], "no temporary file left");
}
