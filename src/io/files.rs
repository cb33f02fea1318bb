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

use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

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

/// UTF-8 text from bytes, a leading BOM dropped; the 1-based line of the first invalid byte
/// otherwise.
///
/// # Errors
/// The line number of the first byte that is not UTF-8.
pub(crate) fn text_from_bytes(bytes: Vec<u8>) -> Result<String, usize> {
    match String::from_utf8(bytes) {
        Ok(text) => Ok(match text.strip_prefix('\u{feff}') {
            Some(rest) => rest.to_owned(),
            None => text,
        }),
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
    loop {
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let temp_name = format!(".{name}.{}.{n}.hardpoint-tmp", std::process::id());
        let temp = match dir {
            Some(d) => d.join(temp_name),
            None => PathBuf::from(temp_name),
        };
        match OpenOptions::new().write(true).create_new(true).open(&temp) {
            Ok(file) => return Ok((temp, file)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(e),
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
    if let Err(e) = result {
        let _ = fs::remove_file(&temp);
        return Err(e);
    }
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
        assert!(!same_file(&path, &bad));
        let _ = fs::remove_dir_all(&dir);
    }
}
