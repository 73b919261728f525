//! An MJCF document as an owned tree of elements, with every `<include>` replaced by the
//! children of the file it names, and each element's `file:line:column` for messages.

use crate::error::{Error, Result};
use crate::load::xml;
use std::path::{Path, PathBuf};

/// Deepest chain of files including each other.
const MAX_INCLUDE_DEPTH: usize = 16;
/// Most files read for one model, so that files including others many times over cannot
/// multiply into a huge model.
const MAX_FILES: usize = 256;

/// The files being read (to refuse loops) and how many have been read.
struct Reading {
    stack: Vec<PathBuf>,
    files: usize,
}

/// One element: its tag, attributes in file order, children, and where it was written.
#[derive(Debug, Clone)]
pub struct El {
    pub tag: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<El>,
    pub at: String,
}

impl El {
    /// The attribute `name`, if written.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    /// The children called `tag`.
    pub fn all<'e>(&'e self, tag: &'e str) -> impl Iterator<Item = &'e El> + 'e {
        self.children.iter().filter(move |c| c.tag == tag)
    }

    /// A parse error at this element.
    pub fn error(&self, message: String) -> Error {
        Error::Parse {
            location: self.at.clone(),
            message,
        }
    }
}

/// What no statics question depends on: never parsed.
fn used_by_statics(open: &[&[u8]], name: &[u8]) -> bool {
    match open {
        [] => true,
        [_] => !matches!(
            name,
            b"asset"
                | b"visual"
                | b"contact"
                | b"sensor"
                | b"tendon"
                | b"keyframe"
                | b"extension"
                | b"custom"
                | b"statistic"
                | b"deformable"
        ),
        _ => !matches!(name, b"light" | b"camera"),
    }
}

/// Reads `path` (shown as `source`) and every file it includes, into one tree whose root is
/// the `<mujoco>` element.
pub fn read(text: &str, source: &str, path: Option<&Path>) -> Result<El> {
    let mut reading = Reading {
        stack: path
            .and_then(|p| std::fs::canonicalize(p).ok())
            .into_iter()
            .collect(),
        files: 1,
    };
    let dir = path
        .and_then(Path::parent)
        .map(Path::to_path_buf)
        .unwrap_or_default();
    let root = document(text, source, &dir, &mut reading)?;
    if root.tag != "mujoco" {
        return Err(root.error(format!("the top element is <{}>, not <mujoco>", root.tag)));
    }
    Ok(root)
}

/// One file's tree; includes are read relative to `dir`, the main model's folder (as MuJoCo
/// does).
fn document(text: &str, source: &str, dir: &Path, reading: &mut Reading) -> Result<El> {
    let skimmed = xml::skim(text, source, &used_by_statics)?;
    let doc = skimmed.parse(source)?;
    let mut out = convert(doc.root_element(), &mut skimmed.locator(source));
    expand(&mut out, dir, reading)?;
    Ok(out)
}

fn convert(node: roxmltree::Node, locator: &mut xml::Locator) -> El {
    // The element's place first: the locator moves forward through the file.
    let at = locator.node(node);
    // Depth is bounded by the skim (256 levels), so recursion is safe here.
    El {
        tag: node.tag_name().name().to_string(),
        attrs: node
            .attributes()
            .map(|a| (a.name().to_string(), a.value().to_string()))
            .collect(),
        children: node
            .children()
            .filter(roxmltree::Node::is_element)
            .map(|c| convert(c, locator))
            .collect(),
        at,
    }
}

/// Replaces every `<include file>` below `el` by the included file's top-level children.
fn expand(el: &mut El, dir: &Path, reading: &mut Reading) -> Result<()> {
    let mut children = Vec::with_capacity(el.children.len());
    for mut child in std::mem::take(&mut el.children) {
        if child.tag != "include" {
            expand(&mut child, dir, reading)?;
            children.push(child);
            continue;
        }
        let Some(file) = child.get("file") else {
            return Err(child.error("<include> has no file=\"...\"".into()));
        };
        let path = dir.join(file);
        let shown = path.display().to_string();
        let canonical = std::fs::canonicalize(&path).map_err(|e| Error::read(&shown, e))?;
        if reading.stack.contains(&canonical) {
            return Err(child.error(format!(
                "<include file=\"{file}\"> includes a file that is already being read: an include loop"
            )));
        }
        if reading.stack.len() >= MAX_INCLUDE_DEPTH {
            return Err(child.error(format!("includes nested deeper than {MAX_INCLUDE_DEPTH} files")));
        }
        reading.files += 1;
        if reading.files > MAX_FILES {
            return Err(child.error(format!(
                "more than {MAX_FILES} files included: this is not a robot model"
            )));
        }
        let text = crate::load::read_text(&path)?;
        reading.stack.push(canonical);
        let included = document(&text, &shown, dir, reading)?;
        reading.stack.pop();
        if included.tag != "mujoco" {
            return Err(included.error(format!(
                "an included file's top element is <{}>, not <mujoco>",
                included.tag
            )));
        }
        children.extend(included.children);
    }
    el.children = children;
    Ok(())
}
