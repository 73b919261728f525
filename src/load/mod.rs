//! Loaders: each turns one description format into the one kinematic model.
//! `--robot` takes a built-in name or a file path; [`resolve`] decides which.

pub mod builtin;
pub mod spec;
pub mod urdf;
pub mod yaml;

use crate::error::{Error, Result};
use std::io::Read;
use std::path::Path;

/// Largest description file read; real descriptions are a few kB, and a bound keeps a wrong
/// path (a log, a disk image) from being read whole into memory.
pub const MAX_FILE_BYTES: u64 = 8 * 1024 * 1024;

pub use urdf::{ChainChoice, Loaded};

/// A built-in robot by name, or a description file by path: `.urdf` files are URDF, others
/// YAML (which may wrap a URDF). A name with a path separator or an extension is a path.
/// `choice` picks the chain of a URDF and is refused for other robots.
pub fn resolve(spec: &str, choice: &ChainChoice) -> Result<Loaded> {
    let path = Path::new(spec);
    let looks_like_path = spec.contains('/') || spec.contains('\\') || path.extension().is_some();
    let is_urdf = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("urdf"));
    if !looks_like_path {
        if let Some(robot) = builtin::try_load(spec) {
            refuse_choice(choice, spec)?;
            return robot.map(|robot| Loaded {
                robot,
                warnings: Vec::new(),
            });
        }
        if !path.exists() {
            return Err(Error::UnknownRobot {
                name: spec.to_string(),
                builtins: builtin::NAMES.join(", "),
            });
        }
    }
    let text = read_text(path)?;
    if is_urdf {
        return urdf::parse(&text, spec, choice);
    }
    yaml::parse_file(&text, spec, path.parent(), choice)
}

/// `--tip` and `--root` only mean something for a tree of links.
pub fn refuse_choice(choice: &ChainChoice, source: &str) -> Result<()> {
    if choice.tip.is_some() || choice.root.is_some() {
        return Err(Error::NotATree {
            source_name: source.to_string(),
        });
    }
    Ok(())
}

/// Reads a whole UTF-8 text file, refusing directories, huge files and binary content.
pub fn read_text(path: &Path) -> Result<String> {
    let shown = path.display().to_string();
    let io = |reason: String| Error::Io {
        path: shown.clone(),
        reason,
        source: None,
    };
    let meta = std::fs::metadata(path).map_err(|e| Error::read(&shown, e))?;
    if meta.is_dir() {
        return Err(io("it is a directory".into()));
    }
    let file = std::fs::File::open(path).map_err(|e| Error::read(&shown, e))?;
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| Error::read(&shown, e))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(io(format!(
            "it is larger than {} MiB, far more than any robot description",
            MAX_FILE_BYTES / (1024 * 1024)
        )));
    }
    // A NUL never occurs in YAML, URDF or MJCF text; such a file is binary, and nothing
    // of it is quoted back.
    if let Some(at) = bytes.iter().position(|&b| b == 0) {
        return Err(io(format!("it is not text (a NUL byte at offset {at})")));
    }
    String::from_utf8(bytes).map_err(|e| {
        io(format!(
            "it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

/// A short, stable description of an I/O failure (no paths, no OS error numbers).
pub fn describe_io(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => e.to_string(),
    }
}
