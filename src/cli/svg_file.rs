//! Picture files: the `--plot` name checked before anything runs, and the SVG written whole
//! or not at all (a temporary file renamed over the target).

use super::Result;
use statics::report::atomic::AtomicFile;
use statics::Error;
use std::path::Path;

/// Refuses a `--plot` name whose extension is not `.svg` (no extension is fine).
pub fn check(path: &Path) -> Result<()> {
    let svg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_none_or(|e| e.eq_ignore_ascii_case("svg"));
    if svg {
        Ok(())
    } else {
        Err(Error::input(format!(
            "--plot {}: plots are SVG; name the file .svg",
            path.display()
        ))
        .into())
    }
}

/// Writes `svg` to `path`, replacing it only once all is written.
pub fn write(path: &Path, svg: &str) -> Result<()> {
    let file = AtomicFile::create(path)?;
    {
        use std::io::Write;
        let mut w = file.writer()?;
        w.write_all(svg.as_bytes())
            .and_then(|()| w.flush())
            .map_err(|e| Error::input(format!("{}: {e}", path.display())))?;
    }
    file.commit()?;
    Ok(())
}
