//! SVG pictures as PNG: rendered with resvg (pure Rust), the text drawn with a system font.

use crate::{Error, Result};
use resvg::usvg::{fontdb, FontdbResolver, Options, Resolvers, Tree};

/// Sans-serif families to draw the labels with, the first one installed winning.
const SANS: [&str; 6] = [
    "DejaVu Sans",
    "Liberation Sans",
    "Noto Sans",
    "Arial",
    "Helvetica",
    "FreeSans",
];

/// The system's fonts, with "sans-serif" set to an installed family; None without any font.
fn fonts() -> Option<fontdb::Database> {
    let mut db = fontdb::Database::new();
    db.load_system_fonts();
    let installed: Vec<String> = db
        .faces()
        .flat_map(|f| f.families.iter().map(|(name, _)| name.clone()))
        .collect();
    let family = SANS
        .iter()
        .find(|s| installed.iter().any(|i| i == *s))
        .map(|s| s.to_string())
        .or_else(|| installed.first().cloned())?;
    db.set_sans_serif_family(family);
    Some(db)
}

/// The PNG of `svg`, at the picture's display size times `scale`. The text needs a
/// TrueType or OpenType font installed on the system; without one this is an error rather
/// than a picture without its labels.
pub fn svg_to_png(svg: &str, scale: f32) -> Result<Vec<u8>> {
    let db = fonts().ok_or_else(|| {
        Error::input(
            "a PNG needs a font for its labels and the system has none: install one (Debian: fonts-dejavu-core) or \
             name the picture .svg",
        )
    })?;
    let resolver = FontdbResolver::new(move || db);
    let resolvers = Resolvers {
        font: &resolver,
        ..Resolvers::default()
    };
    let tree = Tree::from_str(svg, &Options::default(), &resolvers)
        .map_err(|e| Error::input(format!("cannot read the picture to render it: {e}")))?;
    let size = tree
        .size()
        .to_int_size()
        .scale_by(scale)
        .ok_or_else(|| Error::input("the picture has no size"))?;
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height())
        .ok_or_else(|| Error::input("the picture is too large to render"))?;
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| Error::input(format!("cannot encode the PNG: {e}")))
}
