//! Output files that appear whole or not at all: rows go to a temporary file in the target's
//! folder, renamed over the target only when the run succeeds. A failed or interrupted run
//! leaves an existing file untouched and no partial file under the target name.
//!
//! Only regular files (and new names) are replaced that way. A device, a FIFO or a terminal
//! (`-o /dev/null`, `-o /dev/stdout` into a pipe) is written through, never replaced; a
//! symbolic link is followed, and the file it points to is replaced atomically.

use crate::error::describe_io;
use crate::{Error, Result};
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// A file being written beside its target, renamed over it by [`AtomicFile::commit`]; or a
/// device or FIFO written in place.
pub struct AtomicFile {
    tmp: Option<NamedTempFile>,
    direct: Option<File>,
    target: PathBuf,
}

/// Large buffer: a sweep writes many short rows.
pub const BUFFER_BYTES: usize = 1 << 16;

impl AtomicFile {
    /// Prepares to write `path`, refusing a directory or a folder that does not exist.
    pub fn create(path: &Path) -> Result<AtomicFile> {
        let shown = path.display().to_string();
        let io = |reason: String| Error::Write {
            path: shown.clone(),
            reason,
            source: None,
        };
        // Follow links to what they name: the link itself is never replaced.
        let resolved = match std::fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => std::fs::canonicalize(path).ok(),
            _ => None,
        };
        let path: &Path = resolved.as_deref().unwrap_or(path);
        if let Ok(m) = std::fs::metadata(path) {
            if !m.is_file() && !m.is_dir() {
                // A device, FIFO or socket: write through, as the shell's `>` would.
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .open(path)
                    .map_err(|e| io(describe_io(&e)))?;
                return Ok(AtomicFile {
                    tmp: None,
                    direct: Some(f),
                    target: path.to_path_buf(),
                });
            }
        }
        if path.is_dir() {
            return Err(io("it is a directory; give a file name".into()));
        }
        // As the shell would: a read-only file is not replaced.
        if std::fs::metadata(path).is_ok_and(|m| m.permissions().readonly()) {
            return Err(io("it is read-only".into()));
        }
        let dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !dir.is_dir() {
            return Err(io(format!("the folder {} does not exist", dir.display())));
        }
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = tempfile::Builder::new()
            .prefix(&format!(".{name}."))
            .suffix(".partial")
            .tempfile_in(&dir)
            .map_err(|e| {
                io(format!(
                    "cannot create a file in {} ({})",
                    dir.display(),
                    describe_io(&e)
                ))
            })?;
        Ok(AtomicFile {
            tmp: Some(tmp),
            direct: None,
            target: path.to_path_buf(),
        })
    }

    /// A buffered writer on the temporary file.
    pub fn writer(&self) -> Result<BufWriter<File>> {
        let file = match (&self.tmp, &self.direct) {
            (Some(t), _) => t.as_file(),
            (None, Some(d)) => d,
            (None, None) => return Err(Error::input("no output file")),
        };
        let f = file
            .try_clone()
            .map_err(|e| Error::write(self.target.display().to_string(), e))?;
        Ok(BufWriter::with_capacity(BUFFER_BYTES, f))
    }

    /// Moves the finished file into place, with the permissions of the file it replaces
    /// (or the usual rw-r--r-- for a new one, not the temporary file's owner-only mode).
    pub fn commit(self) -> Result<()> {
        let target = self.target;
        let Some(tmp) = self.tmp else {
            // Written through: nothing to move into place.
            return Ok(());
        };
        let perms = std::fs::metadata(&target)
            .map(|m| m.permissions())
            .ok()
            .or_else(default_permissions);
        if let Some(perms) = perms {
            // Best effort: a file system without permissions still gets the data.
            let _ = tmp.as_file().set_permissions(perms);
        }
        // No fsync: the rename makes the file appear whole to every reader and keeps the old
        // one through any failure of the run; forcing 100 MB of rows to disk first cost more
        // than computing them, for a guarantee (surviving a power cut) no shell redirect gives.
        tmp.persist(&target)
            .map(|_| ())
            .map_err(|e| Error::write(target.display().to_string(), e.error))
    }
}

#[cfg(unix)]
fn default_permissions() -> Option<std::fs::Permissions> {
    use std::os::unix::fs::PermissionsExt;
    // rw-rw-rw- less the process's umask, as for any file the shell creates (the kernel
    // reports the umask in /proc; 022 where it cannot be read).
    let umask = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("Umask:"))
                .and_then(|v| u32::from_str_radix(v.trim(), 8).ok())
        })
        .unwrap_or(0o022);
    Some(std::fs::Permissions::from_mode(0o666 & !umask))
}

#[cfg(not(unix))]
fn default_permissions() -> Option<std::fs::Permissions> {
    None
}
