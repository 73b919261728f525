//! Picture files: the `--plot` name checked before anything runs (.svg, .png, or no
//! extension for SVG), and the picture written whole or not at all (a temporary file renamed
//! over the target).

use super::Result;
use statics::report::atomic::AtomicFile;
use statics::Error;
use std::path::Path;

/// True when `path` names a PNG.
fn is_png(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"))
}

/// Refuses a `--plot` name whose extension is neither `.svg` nor `.png` (no extension is SVG).
pub fn check(path: &Path) -> Result<()> {
    let svg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_none_or(|e| e.eq_ignore_ascii_case("svg"));
    if svg || is_png(path) {
        Ok(())
    } else {
        Err(Error::input(format!(
            "--plot {}: plots are SVG or PNG; name the file .svg or .png",
            path.display()
        ))
        .into())
    }
}

/// The file's bytes: the SVG as it is, or rendered as PNG for a `.png` name (at twice the
/// picture's display size, for sharp text).
pub fn bytes(path: &Path, svg: String) -> Result<Vec<u8>> {
    if is_png(path) {
        Ok(statics::output::png::svg_to_png(&svg, 2.0)?)
    } else {
        Ok(svg.into_bytes())
    }
}

/// Writes `svg` to `path` (as PNG for a `.png` name), replacing it only once all is written.
pub fn write(path: &Path, svg: String) -> Result<()> {
    let bytes = bytes(path, svg)?;
    let file = AtomicFile::create(path)?;
    {
        use std::io::Write;
        let mut w = file.writer()?;
        w.write_all(&bytes)
            .and_then(|()| w.flush())
            .map_err(|e| Error::input(format!("{}: {e}", path.display())))?;
    }
    file.commit()?;
    Ok(())
}
