//! Reading and writing the user's files, for the CLI and the app alike: bounded, checked reads
//! and atomic writes that never lose what was there.
//!
//! Reads: at most [`MAX_INPUT_BYTES`] (a device such as `/dev/zero` is cut off with a message, not
//! read forever), UTF-8 checked with the line of the first bad byte named, a leading byte-order
//! mark dropped.
//!
//! Writes ([`write_atomically`]): to a regular file (or a path that does not exist yet) through a
//! temporary file with a unique name beside the target, written, flushed to disk, given the
//! target's permissions and renamed over it, the directory then flushed too; the temporary file is
//! removed on any failure, so a full disk leaves the old file whole and no litter. A symbolic
//! link is written through (its target replaced, the link kept). A target that exists and is not
//! a regular file (`/dev/null`, a FIFO, `/dev/stdout`) is written directly: renaming over a device
//! node would replace it with a plain file.
//!
//! A target that exists and is read-only (mode 0444) is refused unless
//! [`allow_replacing_read_only`] was called (the CLI's `--force`), as `cp -i` users expect.
//! Every temporary file still being written is listed, so [`remove_live_temporaries`] (called
//! on SIGINT, SIGTERM or SIGHUP) leaves none behind; a temporary of this naming beside the same
//! target that a process no longer running left (a `kill -9`, a power cut) is removed by the next
//! write to that target.

use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The temporary files being written now: what a signal handler removes.
static LIVE_TEMPORARIES: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Whether a read-only target may be replaced (the CLI's `--force`).
static REPLACE_READ_ONLY: AtomicBool = AtomicBool::new(false);

/// Lets writes replace read-only targets from now on (the CLI's `--force`).
pub fn allow_replacing_read_only() {
    REPLACE_READ_ONLY.store(true, Ordering::SeqCst);
}

/// Removes every temporary file a write of this process is still making: for a signal handler,
/// just before the process exits. The targets are left as they were.
pub fn remove_live_temporaries() {
    let mut live = LIVE_TEMPORARIES
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    for temp in live.drain(..) {
        let _ = fs::remove_file(temp);
    }
}

fn track_temporary(temp: &Path, live: bool) {
    let mut list = LIVE_TEMPORARIES
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    if live {
        list.push(temp.to_owned());
    } else {
        list.retain(|p| p != temp);
    }
}

/// The largest input file read (16 MiB): far above any design or table, far below memory.
pub const MAX_INPUT_BYTES: u64 = 16 * 1024 * 1024;

/// A file that could not be read or written. Paths go last in the messages.
#[derive(Debug, thiserror::Error)]
pub enum FileError {
    #[error("cannot read {}: {source}", path.display())]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{} is larger than {} MiB; is it the right file?", path.display(), MAX_INPUT_BYTES / (1024 * 1024))]
    TooLarge { path: PathBuf },
    #[error("{}: line {line} is not UTF-8 text", path.display())]
    NotUtf8 { path: PathBuf, line: usize },
    #[error("cannot write {}: {source}", path.display())]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// Reads a text file: at most [`MAX_INPUT_BYTES`], UTF-8, a leading BOM dropped.
///
/// # Errors
/// [`FileError::Read`], [`FileError::TooLarge`], [`FileError::NotUtf8`] (naming the line).
pub fn read_text(path: &Path) -> Result<String, FileError> {
    let bytes = read_bytes(path)?;
    text_from_bytes(bytes).map_err(|line| FileError::NotUtf8 {
        path: path.to_owned(),
        line,
    })
}

/// Reads a file's bytes (a workbook): at most [`MAX_INPUT_BYTES`].
///
/// # Errors
/// [`FileError::Read`], [`FileError::TooLarge`].
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, FileError> {
    let read_err = |source| FileError::Read {
        path: path.to_owned(),
        source,
    };
    let file = File::open(path).map_err(read_err)?;
    let mut bytes = Vec::new();
    file.take(MAX_INPUT_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(read_err)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(FileError::TooLarge {
            path: path.to_owned(),
        });
    }
    Ok(bytes)
}

/// A lone `\r` (the line end of classic Mac OS files and some exports) made `\n`, so every
/// reader counts the lines a person sees; `\r\n` stays as it is.
fn lone_carriage_returns_as_newlines(text: String) -> String {
    if !text.contains('\r') {
        return text;
    }
    let mut out = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\r' && chars.peek() != Some(&'\n') {
            out.push('\n');
        } else {
            out.push(c);
        }
    }
    out
}

/// UTF-8 text from bytes, a leading BOM dropped, lone carriage returns read as line ends; the 1-based line of the first invalid byte
/// otherwise.
///
/// # Errors
/// The line number of the first byte that is not UTF-8.
pub(crate) fn text_from_bytes(bytes: Vec<u8>) -> Result<String, usize> {
    match String::from_utf8(bytes) {
        Ok(text) => {
            let text = match text.strip_prefix('\u{feff}') {
                Some(rest) => rest.to_owned(),
                None => text,
            };
            Ok(lone_carriage_returns_as_newlines(text))
        }
        Err(e) => {
            let valid = e.utf8_error().valid_up_to();
            Err(e.as_bytes()[..valid]
                .iter()
                .filter(|b| **b == b'\n')
                .count()
                + 1)
        }
    }
}

/// Whether two paths name the same existing file (same device and inode on Unix), so that an
/// output never overwrites the input it is made from.
pub(crate) fn same_file(a: &Path, b: &Path) -> bool {
    match (fs::metadata(a), fs::metadata(b)) {
        (Ok(ma), Ok(mb)) => {
            #[cfg(unix)]
            {
                use std::os::unix::fs::MetadataExt;
                ma.dev() == mb.dev() && ma.ino() == mb.ino()
            }
            #[cfg(not(unix))]
            {
                let _ = (ma, mb);
                matches!((fs::canonicalize(a), fs::canonicalize(b)), (Ok(x), Ok(y)) if x == y)
            }
        }
        _ => false,
    }
}

/// Whether two paths name the same file, existing or to be written: [`same_file`], or the same
/// resolved folder and file name (`out.csv` and `./out.csv`, `a/../out.csv`).
pub(crate) fn same_target(a: &Path, b: &Path) -> bool {
    if same_file(a, b) {
        return true;
    }
    let resolved = |p: &Path| {
        let parent = p.parent().filter(|d| !d.as_os_str().is_empty());
        let dir = fs::canonicalize(parent.unwrap_or(Path::new("."))).ok()?;
        Some(dir.join(p.file_name()?))
    };
    match (resolved(a), resolved(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// Writes `bytes` to `path` so that a failure at any point leaves the previous contents whole
/// (see the module documentation for the rules on links and special files).
///
/// # Errors
/// [`FileError::Write`] naming `path`: an empty path, a directory, a full disk, no permission.
pub fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), FileError> {
    write_atomically_with(path, |out| out.write_all(bytes))
}

/// [`write_atomically`] with the contents streamed by `write` (through a buffer), so a large
/// output never has to be held in memory whole.
///
/// # Errors
/// As [`write_atomically`], and whatever `write` returns.
pub(crate) fn write_atomically_with(
    path: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), FileError> {
    let write_err = |source| FileError::Write {
        path: path.to_owned(),
        source,
    };
    if path.as_os_str().is_empty() {
        return Err(write_err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "the path is empty",
        )));
    }
    // Through a symbolic link to what it points at (the link itself stays).
    let target = match fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => resolve_link(path).map_err(write_err)?,
        _ => path.to_owned(),
    };
    match fs::metadata(&target) {
        Ok(m) if m.is_dir() => Err(write_err(std::io::Error::new(
            std::io::ErrorKind::IsADirectory,
            "it is a directory",
        ))),
        Ok(m) if !m.is_file() => {
            // A device, FIFO or socket: written in place, never renamed over.
            let file = OpenOptions::new()
                .write(true)
                .open(&target)
                .map_err(write_err)?;
            let mut out = std::io::BufWriter::new(file);
            write(&mut out)
                .and_then(|()| out.flush())
                .map_err(write_err)
        }
        Ok(m) if m.permissions().readonly() && !REPLACE_READ_ONLY.load(Ordering::SeqCst) => {
            Err(write_err(std::io::Error::new(
                std::io::ErrorKind::PermissionDenied,
                "it is read-only (give --force to replace it)",
            )))
        }
        Ok(m) => replace_regular(&target, write, Some(m.permissions())).map_err(write_err),
        Err(_) => replace_regular(&target, write, None).map_err(write_err),
    }
}

/// The final target of a symbolic link (followed through chains; a dangling link gives the
/// path it names, which the write then creates).
fn resolve_link(path: &Path) -> std::io::Result<PathBuf> {
    if let Ok(real) = fs::canonicalize(path) {
        return Ok(real);
    }
    let mut current = path.to_owned();
    for _ in 0..40 {
        match fs::read_link(&current) {
            Ok(next) => {
                current = match current.parent() {
                    Some(parent) if next.is_relative() => parent.join(next),
                    _ => next,
                };
            }
            Err(_) => return Ok(current),
        }
    }
    Err(std::io::Error::other("too many levels of symbolic links"))
}

/// A temporary name beside `target` that no other write of this process or another uses:
/// `.NAME.PID.N.hardpoint-tmp`, created with `create_new` so an existing file is never touched.
fn temporary_beside(target: &Path) -> std::io::Result<(PathBuf, File)> {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let dir = target.parent().filter(|p| !p.as_os_str().is_empty());
    let name = target
        .file_name()
        .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
    remove_stale_temporaries(dir.unwrap_or(Path::new(".")), &name);
    loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let temp_name = format!(".{name}.{}.{n}.hardpoint-tmp", std::process::id());
        let temp = match dir {
            Some(d) => d.join(temp_name),
            None => PathBuf::from(temp_name),
        };
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(file) => {
                track_temporary(&temp, true);
                return Ok((temp, file));
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
        }
    }
}

/// Removes `.NAME.PID.N.hardpoint-tmp` files in `dir` for this target `name` whose process
/// `PID` is no longer running (Linux: no `/proc/PID`): what a killed write left. Nothing else is
/// touched: not another name's, not a running process's, not a name that does not parse.
fn remove_stale_temporaries(dir: &Path, name: &str) {
    let proc_fs = Path::new("/proc/self");
    if !proc_fs.exists() {
        return;
    }
    let Ok(entries) = fs::read_dir(dir) else {
        return;
    };
    let prefix = format!(".{name}.");
    for entry in entries.flatten() {
        let file_name = entry.file_name();
        let Some(rest) = file_name
            .to_str()
            .and_then(|n| n.strip_prefix(&prefix))
            .and_then(|n| n.strip_suffix(".hardpoint-tmp"))
        else {
            continue;
        };
        let Some((pid, counter)) = rest.split_once('.') else {
            continue;
        };
        let (Ok(pid), Ok(_)) = (pid.parse::<u32>(), counter.parse::<u64>()) else {
            continue;
        };
        if pid != std::process::id() && !Path::new("/proc").join(pid.to_string()).exists() {
            let _ = fs::remove_file(entry.path());
        }
    }
}

/// Temporary file, flush to disk, permissions, rename, directory flush; the temporary removed on
/// any failure.
fn replace_regular(
    target: &Path,
    write: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    permissions: Option<fs::Permissions>,
) -> std::io::Result<()> {
    let (temp, file) = temporary_beside(target)?;
    let result = (|| {
        let mut out = std::io::BufWriter::with_capacity(256 * 1024, file);
        write(&mut out)?;
        let file = out.into_inner().map_err(|e| e.into_error())?;
        file.sync_all()?;
        if let Some(p) = permissions {
            fs::set_permissions(&temp, p)?;
        }
        drop(file);
        fs::rename(&temp, target)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&temp);
    }
    track_temporary(&temp, false);
    result?;
    // The rename is durable once the directory entry is on disk (not all systems allow this).
    if let Some(dir) = target.parent().filter(|p| !p.as_os_str().is_empty())
        && let Ok(d) = File::open(dir)
    {
        let _ = d.sync_all();
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("hardpoint-files-{name}-{}", std::process::id()));
        let _ = fs::remove_dir_all(&dir);
        fs::create_dir_all(&dir).expect("scratch dir");
        dir
    }

    fn leftovers(dir: &Path) -> Vec<String> {
        fs::read_dir(dir)
            .expect("lists")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".hardpoint-tmp"))
            .collect()
    }

    #[test]
    fn replaces_a_file_keeping_its_permissions_and_a_users_tmp_file() {
        use std::os::unix::fs::PermissionsExt;
        let dir = scratch("replace");
        let target = dir.join("design.toml");
        fs::write(&target, "old").expect("writes");
        fs::set_permissions(&target, fs::Permissions::from_mode(0o640)).expect("chmod");
        // A file of the user's that a fixed `.tmp` name would have clobbered.
        let users = dir.join("design.toml.tmp");
        fs::write(&users, "mine").expect("writes");
        write_atomically(&target, b"new").expect("replaces");
        assert_eq!(fs::read_to_string(&target).expect("reads"), "new");
        let mode = fs::metadata(&target).expect("meta").permissions().mode() & 0o777;
        assert_eq!(mode, 0o640, "permissions kept");
        assert_eq!(fs::read_to_string(&users).expect("reads"), "mine");
        assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_read_only_target_is_refused_and_kept() {
        use std::os::unix::fs::PermissionsExt;
        let dir = scratch("read-only");
        let target = dir.join("locked.toml");
        fs::write(&target, "old").expect("writes");
        fs::set_permissions(&target, fs::Permissions::from_mode(0o444)).expect("chmod");
        let error = write_atomically(&target, b"new").expect_err("refused");
        assert!(error.to_string().contains("read-only"), "{error}");
        assert!(error.to_string().contains("--force"), "{error}");
        assert_eq!(fs::read_to_string(&target).expect("reads"), "old");
        assert!(leftovers(&dir).is_empty(), "{:?}", leftovers(&dir));
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn a_dead_processs_temporary_for_the_same_target_is_swept_and_nothing_else() {
        let dir = scratch("stale");
        let target = dir.join("out.csv");
        // PIDs above Linux's largest (2^22) never run.
        let dead = dir.join(".out.csv.4999999.3.hardpoint-tmp");
        let running = dir.join(format!(".out.csv.{}.99.hardpoint-tmp", std::process::id()));
        let other = dir.join(".other.csv.4999999.3.hardpoint-tmp");
        let odd = dir.join(".out.csv.x.3.hardpoint-tmp");
        for p in [&dead, &running, &other, &odd] {
            fs::write(p, "partial").expect("writes");
        }
        write_atomically(&target, b"new").expect("writes");
        assert!(!dead.exists(), "a dead writer's temporary is swept");
        for kept in [&running, &other, &odd] {
            assert!(kept.exists(), "{} kept", kept.display());
        }
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn writes_through_a_symlink_and_into_special_files_without_replacing_them() {
        use std::os::unix::fs::FileTypeExt;
        let dir = scratch("links");
        let real = dir.join("real.csv");
        fs::write(&real, "old").expect("writes");
        let link = dir.join("link.csv");
        std::os::unix::fs::symlink(&real, &link).expect("symlink");
        write_atomically(&link, b"through").expect("writes");
        assert!(
            fs::symlink_metadata(&link)
                .expect("meta")
                .file_type()
                .is_symlink()
        );
        assert_eq!(fs::read_to_string(&real).expect("reads"), "through");
        // A character device stays a device.
        write_atomically(Path::new("/dev/null"), b"nothing").expect("writes");
        assert!(
            fs::metadata("/dev/null")
                .expect("meta")
                .file_type()
                .is_char_device()
        );
        assert!(leftovers(&dir).is_empty());
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn failures_name_the_path_and_leave_nothing_behind() {
        let dir = scratch("fail");
        for bad in [dir.clone(), PathBuf::new(), dir.join("missing/sub/x.csv")] {
            let err = write_atomically(&bad, b"x").expect_err("fails").to_string();
            assert!(err.starts_with("cannot write"), "{err}");
        }
        // A full disk: /dev/full accepts no bytes; written directly, it reports the error.
        let err = write_atomically(Path::new("/dev/full"), b"x")
            .expect_err("full")
            .to_string();
        assert!(err.contains("/dev/full"), "{err}");
        assert!(leftovers(&dir).is_empty());
        let _ = fs::remove_dir_all(&dir);
    }

    #[test]
    fn reads_are_bounded_checked_and_drop_a_bom() {
        let dir = scratch("read");
        let path = dir.join("bom.toml");
        fs::write(&path, "\u{feff}name = 1\n").expect("writes");
        assert_eq!(read_text(&path).expect("reads"), "name = 1\n");
        let bad = dir.join("bad.toml");
        fs::write(&bad, b"a = 1\nb = 2\nc = \"\xff\"\n").expect("writes");
        let err = read_text(&bad).expect_err("not utf-8").to_string();
        assert!(err.contains("line 3 is not UTF-8"), "{err}");
        let err = read_text(Path::new("/dev/zero"))
            .expect_err("endless")
            .to_string();
        assert!(err.contains("larger than 16 MiB"), "{err}");
        assert!(same_file(&path, &dir.join(".").join("bom.toml")));
        let mac = dir.join("mac.csv");
        fs::write(&mac, "name,x_mm\rlca_front,1\r\nwheel_center,2\r").expect("writes");
        let text = read_text(&mac).expect("reads");
        assert_eq!(text, "name,x_mm\nlca_front,1\r\nwheel_center,2\n");
        assert_eq!(text.lines().count(), 3);
        assert!(!same_file(&path, &bad));
        let _ = fs::remove_dir_all(&dir);
    }
}
