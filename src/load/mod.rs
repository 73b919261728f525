//! Loaders: each turns one description format into the one kinematic model.
//! `--robot` takes a built-in name or a file path; [`resolve`] decides which.

pub mod builtin;
mod coupling;
pub mod mjcf;
pub mod tip_names;
pub mod tool_load;
pub mod urdf;
pub mod xml;
pub mod yaml;

use crate::error::{Error, Result};
use std::io::Read;
use std::path::Path;

/// Largest description file read; real descriptions are a few kB, and a bound keeps a wrong
/// path (a log, a disk image) from being read whole into memory.
pub const MAX_FILE_BYTES: u64 = 8 * 1024 * 1024;

pub use urdf::{ChainChoice, Loaded};

/// A built-in robot by name, or a description file by path, read as the format its content
/// shows (see [`Format::of`]), whatever its extension. A name with a path separator or an
/// extension is a path.
/// `choice` picks the chain of a URDF and is refused for other robots.
pub fn resolve(spec: &str, choice: &ChainChoice) -> Result<Loaded> {
    let path = Path::new(spec);
    let looks_like_path = spec.contains('/') || spec.contains('\\') || path.extension().is_some();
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
                nearest: builtin::nearest(spec).map(str::to_string),
                builtins: builtin::NAMES.join(", "),
            });
        }
    }
    let text = read_text(path)?;
    parse_text(&text, spec, Some(path), choice)
}

/// A description's text, in the format its content shows, as if read from `path` (which
/// places the files it names, relative to it; none are read unless the text names some).
pub fn parse_text(text: &str, spec: &str, path: Option<&Path>, choice: &ChainChoice) -> Result<Loaded> {
    let mut loaded = match Format::of(text) {
        Format::Urdf => urdf::parse(text, spec, choice),
        Format::Mjcf => mjcf::parse(text, spec, path, choice),
        Format::Yaml => yaml::parse_file(text, spec, path.and_then(Path::parent), choice),
        other => Err(other.refusal(spec)),
    }?;
    loaded.warnings.extend(upward_gravity(&loaded.robot, spec));
    Ok(loaded)
}

/// Gravity with a component up the world's vertical (+z, or +y for a planar arm, whose
/// plane is x-y): almost always a sign slip, since a mount that hangs the arm upside down
/// is a `base:` rotation with gravity left pointing down.
fn upward_gravity(robot: &crate::model::Robot, spec: &str) -> Option<String> {
    let g = robot.gravity;
    let (axis, up) = if robot.planar { ("y", g.y) } else { ("z", g.z) };
    (up > 0.0).then(|| {
        format!(
            "{spec}: gravity [{}, {}, {}] m/s^2 points up (a positive {axis} component): is the sign right? \
             gravity is the acceleration of a falling body, and a ceiling or wall mount is a `base:` rotation",
            crate::output::tidy(g.x),
            crate::output::tidy(g.y),
            crate::output::tidy(g.z)
        )
    })
}

/// What a description file holds, told from its content.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Format {
    /// YAML: a DH table, or a wrapper around a URDF.
    Yaml,
    /// XML whose top element is `<robot>`.
    Urdf,
    /// A `<robot>` that still holds xacro macros.
    Xacro,
    /// XML whose top element is `<mujoco>`.
    Mjcf,
    /// Some other XML document, with its top element's name.
    OtherXml(String),
}

impl Format {
    /// Why a file of this format is not read as a robot (for formats other than YAML and
    /// URDF, or YAML where a URDF is expected).
    pub fn refusal(&self, spec: &str) -> Error {
        let message = match self {
            Format::Xacro => format!(
                "this is a xacro file, not yet a URDF: expand it first, e.g. `xacro {spec} > robot.urdf` (statics never runs xacro, which evaluates Python from the file)"
            ),
            Format::Mjcf => "this is a MuJoCo (MJCF) model: load it directly with --robot, or wrap it with `mjcf:`".into(),
            Format::OtherXml(root) => format!(
                "an XML file whose top element is <{root}>: statics reads URDF (<robot>) and YAML descriptions"
            ),
            Format::Yaml | Format::Urdf => "not a URDF: it does not start with an XML element".into(),
        };
        Error::Parse {
            location: spec.to_string(),
            message,
        }
    }

    /// Tells the format from the first element: text that starts (after a byte-order mark,
    /// white space, an XML declaration and comments) with `<` is XML, anything else YAML.
    pub fn of(text: &str) -> Format {
        let mut rest = text.trim_start_matches('\u{feff}').trim_start();
        loop {
            if let Some(r) = rest.strip_prefix("<?") {
                rest = r.split_once("?>").map_or("", |(_, after)| after).trim_start();
            } else if let Some(r) = rest.strip_prefix("<!--") {
                rest = r.split_once("-->").map_or("", |(_, after)| after).trim_start();
            } else {
                break;
            }
        }
        let Some(tag) = rest.strip_prefix('<') else {
            return Format::Yaml;
        };
        let name: String = tag
            .chars()
            .take_while(|c| c.is_alphanumeric() || matches!(c, '_' | '-' | '.' | ':'))
            .take(40)
            .collect();
        match name.as_str() {
            // Expanded files keep the xacro namespace declaration, but no xacro elements.
            "robot" if has_xacro_element(text) => Format::Xacro,
            "robot" => Format::Urdf,
            "mujoco" => Format::Mjcf,
            _ => Format::OtherXml(name),
        }
    }
}

/// A `<xacro:...>` element outside comments (expanded files often keep the macros they
/// came from in comments).
fn has_xacro_element(text: &str) -> bool {
    memchr::memmem::find_iter(text.as_bytes(), b"<xacro:").any(|at| {
        let before = &text.as_bytes()[..at];
        let opened = memchr::memmem::rfind(before, b"<!--");
        let closed = memchr::memmem::rfind(before, b"-->");
        match (opened, closed) {
            (Some(o), Some(c)) => c > o,
            (Some(_), None) => false,
            (None, _) => true,
        }
    })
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
    let mut bytes = Vec::with_capacity(meta.len().min(MAX_FILE_BYTES) as usize + 1);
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
    if let Some(at) = memchr::memchr(0, &bytes) {
        return Err(io(format!("it is not text (a NUL byte at offset {at})")));
    }
    String::from_utf8(bytes).map_err(|e| {
        io(format!(
            "it is not UTF-8 text (invalid byte at offset {})",
            e.utf8_error().valid_up_to()
        ))
    })
}

pub use crate::error::describe_io;

#[cfg(test)]
mod tests {
    use super::Format;

    #[test]
    fn the_format_is_told_from_the_content() {
        assert_eq!(Format::of("name: arm\n"), Format::Yaml);
        assert_eq!(Format::of("# <robot>\nname: arm\n"), Format::Yaml);
        assert_eq!(
            Format::of("\u{feff}<?xml version='1.0'?>\n<!-- a <mujoco> -->\n<robot name='r'>"),
            Format::Urdf
        );
        let xacro = "<robot xmlns:xacro='http://www.ros.org/wiki/xacro'>";
        assert_eq!(Format::of(xacro), Format::Urdf);
        assert_eq!(
            Format::of(&format!("{xacro}<xacro:property name='a'/>")),
            Format::Xacro
        );
        let commented = format!("{xacro}<!-- from <xacro:arm/> --><link name='a'/>");
        assert_eq!(Format::of(&commented), Format::Urdf);
        let after = format!("{xacro}<!-- a --><xacro:arm/>");
        assert_eq!(Format::of(&after), Format::Xacro);
        assert_eq!(Format::of("<mujoco model='m'>"), Format::Mjcf);
        assert_eq!(Format::of("<html>"), Format::OtherXml("html".into()));
    }
}
