//! What every XML description (URDF, MJCF) goes through before a parser sees it: a linear
//! scan that bounds nesting depth, element count and attributes per element, so that a
//! hostile file costs at most a scan of its bytes (the tree parser checks duplicate
//! attributes pairwise, and deep nesting costs stack in whatever walks the tree), and cuts
//! out what the reader never uses before the parse (DTDs refused) sees it.

use crate::error::{Error, Result};

/// Deepest element nesting accepted; robot descriptions nest fewer than 20 levels
/// (MJCF bodies nest one level per link).
pub const MAX_DEPTH: usize = 256;
/// Most elements accepted; a 200 kB mobile manipulator has about 4,000.
pub const MAX_ELEMENTS: usize = 200_000;
/// Most attributes on one element; description elements carry fewer than 20.
pub const MAX_ATTRIBUTES: usize = 256;

/// `file:line:column` of a byte offset.
pub fn location(source: &str, text: &str, offset: usize) -> String {
    let before = &text.as_bytes()[..offset.min(text.len())];
    let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
    let col = before.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
    format!("{source}:{line}:{col}")
}

fn refuse(source: &str, text: &str, offset: usize, what: String) -> Error {
    Error::Parse {
        location: location(source, text, offset),
        message: format!("{what}: this is not a robot description"),
    }
}

/// Which elements a reader needs: given the names of the open elements above (outermost
/// first) and an element's name, whether to keep it.
pub type Keep<'k> = &'k dyn Fn(&[&[u8]], &[u8]) -> bool;

/// A description with the elements its reader never uses cut out, and the way back from a
/// position in what is left to the position in the file.
pub struct Skimmed<'t> {
    original: &'t str,
    text: std::borrow::Cow<'t, str>,
    /// At each cut: the offset in `text`, and the bytes removed before it in all.
    cuts: Vec<(usize, usize)>,
}

impl Skimmed<'_> {
    /// What is left to parse.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// `file:line:column` in the file of an offset in [`Skimmed::text`].
    pub fn location(&self, source: &str, offset: usize) -> String {
        location(source, self.original, self.original_offset(offset))
    }

    /// The offset in the file of an offset in [`Skimmed::text`].
    fn original_offset(&self, offset: usize) -> usize {
        let k = self.cuts.partition_point(|c| c.0 <= offset);
        offset + k.checked_sub(1).map_or(0, |k| self.cuts[k].1)
    }

    /// Locations of many nodes in document order at the cost of one pass over the file
    /// (where [`Skimmed::node_location`] counts lines from the start every time).
    pub fn locator<'s>(&'s self, source: &'s str) -> Locator<'s> {
        Locator {
            skimmed: self,
            source,
            at: 0,
            line: 1,
            line_start: 0,
        }
    }

    /// `file:line:column` of a node of the document parsed from [`Skimmed::text`].
    pub fn node_location(&self, source: &str, node: roxmltree::Node) -> String {
        self.location(source, node.range().start)
    }

    /// A parse error at `node`.
    pub fn error_at(&self, source: &str, node: roxmltree::Node, message: String) -> Error {
        Error::Parse {
            location: self.node_location(source, node),
            message,
        }
    }

    /// Parses what is left into a tree, refusing DTDs, with the file's positions in
    /// messages.
    pub fn parse(&self, source: &str) -> Result<roxmltree::Document<'_>> {
        roxmltree::Document::parse(&self.text).map_err(|e| {
            let pos = e.pos();
            // The parser counts rows and columns (in characters) in what is left.
            let row_start: usize = self
                .text
                .split_inclusive('\n')
                .take(pos.row.saturating_sub(1) as usize)
                .map(str::len)
                .sum();
            let col: usize = self.text[row_start..]
                .chars()
                .take(pos.col.saturating_sub(1) as usize)
                .map(char::len_utf8)
                .sum();
            Error::Parse {
                location: self.location(source, row_start + col),
                message: format!("not well-formed XML: {e}"),
            }
        })
    }
}

/// `file:line:column` of nodes met in document order, counting each line break once.
pub struct Locator<'s> {
    skimmed: &'s Skimmed<'s>,
    source: &'s str,
    /// The file offset counted up to, its line, and where that line starts.
    at: usize,
    line: usize,
    line_start: usize,
}

impl Locator<'_> {
    /// Where `node` starts in the file; nodes must come in document order (an earlier one
    /// is still located right, by counting again from the start).
    pub fn node(&mut self, node: roxmltree::Node) -> String {
        let original = self.skimmed.original;
        let to = self
            .skimmed
            .original_offset(node.range().start)
            .min(original.len());
        if to < self.at {
            (self.at, self.line, self.line_start) = (0, 1, 0);
        }
        for k in memchr::memchr_iter(b'\n', &original.as_bytes()[self.at..to]) {
            self.line += 1;
            self.line_start = self.at + k + 1;
        }
        self.at = to;
        // Columns in bytes, as `location` counts them.
        let col = to - self.line_start + 1;
        format!("{}:{}:{col}", self.source, self.line)
    }
}

/// Scans `text` once, refusing it if it nests, counts or attributes beyond the bounds, and
/// cuts out every element that `keep` rejects (with all inside it), so that the parser
/// never sees what the reader does not use. Malformed markup is left for the parser.
pub fn skim<'t>(text: &'t str, source: &str, keep: Keep) -> Result<Skimmed<'t>> {
    let b = text.as_bytes();
    let (mut elements, mut i) = (0usize, 0);
    let mut open: Vec<&[u8]> = Vec::new();
    let mut skipping: Option<(usize, usize)> = None;
    let mut blank: Vec<(usize, usize)> = Vec::new();
    // Past the next `end`; None when the text ends first.
    let find_past = |from: usize, end: &[u8]| -> Option<usize> {
        memchr::memmem::find(&b[from.min(b.len())..], end).map(|p| from + p + end.len())
    };
    let skip_past = |from: usize, end: &[u8]| find_past(from, end).unwrap_or(b.len());
    while let Some(p) = memchr::memchr(b'<', &b[i..]) {
        let start = i + p;
        // White space between tags means nothing to a reader of descriptions.
        if p > 0 && skipping.is_none() && b[i..start].iter().all(u8::is_ascii_whitespace) {
            cut(&mut blank, i, start);
        }
        let rest = &b[start..];
        if rest.starts_with(b"<!--") {
            let end = find_past(start + 4, b"-->");
            // Nothing reads comments.
            if let (None, Some(end)) = (skipping, end) {
                cut(&mut blank, start, end);
            }
            i = end.unwrap_or(b.len());
        } else if rest.starts_with(b"<![CDATA[") {
            i = skip_past(start + 9, b"]]>");
        } else if rest.starts_with(b"<?") || rest.starts_with(b"<!") {
            i = skip_past(start + 2, b">");
        } else if rest.starts_with(b"</") {
            i = skip_past(start + 2, b">");
            open.pop();
            if let Some((from, _)) = skipping.filter(|s| s.1 == open.len()) {
                cut(&mut blank, from, i);
                skipping = None;
            }
        } else {
            elements += 1;
            if elements > MAX_ELEMENTS {
                let what = format!("more than {MAX_ELEMENTS} elements");
                return Err(refuse(source, text, start, what));
            }
            let name_len = rest[1..]
                .iter()
                .position(|c| c.is_ascii_whitespace() || matches!(c, b'/' | b'>'))
                .unwrap_or(rest.len() - 1);
            let name = &rest[1..1 + name_len];
            let (end, attributes) = tag_end(b, start + 1 + name_len);
            if attributes > MAX_ATTRIBUTES {
                let what = format!("an element with more than {MAX_ATTRIBUTES} attributes");
                return Err(refuse(source, text, start, what));
            }
            let closed = end > b.len() || b[end - 2] == b'/';
            if skipping.is_none() && !keep(&open, name) {
                if closed {
                    cut(&mut blank, start, end.min(b.len()));
                } else {
                    skipping = Some((start, open.len()));
                }
            }
            if !closed {
                open.push(name);
                if open.len() > MAX_DEPTH {
                    let what = format!("elements nested deeper than {MAX_DEPTH} levels");
                    return Err(refuse(source, text, start, what));
                }
            }
            i = end.min(b.len());
        }
        if i >= b.len() {
            break;
        }
    }
    if blank.is_empty() {
        return Ok(Skimmed {
            original: text,
            text: std::borrow::Cow::Borrowed(text),
            cuts: Vec::new(),
        });
    }
    let mut out = String::with_capacity(text.len());
    let (mut cuts, mut kept_to) = (Vec::with_capacity(blank.len()), 0);
    for (from, to) in blank {
        // Whole elements are cut, so every piece starts and ends on a character boundary.
        out.push_str(&text[kept_to..from]);
        kept_to = to;
        cuts.push((out.len(), to - out.len()));
    }
    out.push_str(&text[kept_to..]);
    Ok(Skimmed {
        original: text,
        text: std::borrow::Cow::Owned(out),
        cuts,
    })
}

/// Adds `from..to` to the cuts, joined to the last one where they touch.
fn cut(cuts: &mut Vec<(usize, usize)>, from: usize, to: usize) {
    match cuts.last_mut() {
        Some(last) if last.1 == from => last.1 = to,
        _ => cuts.push((from, to)),
    }
}

/// The offset just past the `>` that ends the tag starting at `from`, and the number of
/// attributes (quoted values) in it; past the end of the text if it never ends.
fn tag_end(b: &[u8], from: usize) -> (usize, usize) {
    let (mut at, mut attributes) = (from, 0);
    while let Some(p) = memchr::memchr3(b'>', b'"', b'\'', &b[at..]) {
        let c = b[at + p];
        if c == b'>' {
            return (at + p + 1, attributes);
        }
        attributes += 1;
        match memchr::memchr(c, &b[at + p + 1..]) {
            Some(q) => at += p + 1 + q + 1,
            None => break,
        }
    }
    (b.len() + 1, attributes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn keep_all(_: &[&[u8]], _: &[u8]) -> bool {
        true
    }

    fn check_bounds(text: &str, source: &str) -> Result<()> {
        skim(text, source, &keep_all).map(|_| ())
    }

    #[test]
    fn depth_elements_and_attributes_are_bounded() {
        let deep = "<a>".repeat(MAX_DEPTH + 1);
        let e = check_bounds(&deep, "f").unwrap_err().to_string();
        assert!(e.contains("deeper than 256"), "{e}");
        let flat = format!("<r>{}</r>", "<a/>".repeat(MAX_ELEMENTS));
        let e = check_bounds(&flat, "f").unwrap_err().to_string();
        assert!(e.contains("more than 200000 elements"), "{e}");
        let attrs: String = (0..=MAX_ATTRIBUTES).map(|k| format!(" a{k}='1'")).collect();
        let e = check_bounds(&format!("<r{attrs}/>"), "f")
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("f:1:1:"), "{e}");
        // Self-closing tags, comments, CDATA and quoted '>' or '=' do not count as depth.
        let fine = format!(
            "<?xml version='1.0'?><r>{}<!-- <a> --><![CDATA[<a>]]><b x='>=' y=\"<\"/></r>",
            "<a/>".repeat(1000)
        );
        check_bounds(&fine, "f").unwrap();
        let nested = "<a>".repeat(MAX_DEPTH) + &"</a>".repeat(MAX_DEPTH);
        check_bounds(&(nested.clone() + &nested), "f").unwrap();
    }

    #[test]
    fn skimming_blanks_whole_elements_and_keeps_positions() {
        let text = "<r>\n<a x='1'><v>\n<w/></v></a>\n<v/><b/></r>";
        let keep = |_: &[&[u8]], name: &[u8]| name != b"v";
        let out = skim(text, "f", &keep).unwrap();
        assert_eq!(out.text(), "<r><a x='1'></a><b/></r>");
        let doc = out.parse("f").unwrap();
        let b = doc.descendants().find(|n| n.has_tag_name("b")).unwrap();
        assert_eq!(out.node_location("f", b), "f:4:5");
        let a = doc.descendants().find(|n| n.has_tag_name("a")).unwrap();
        assert_eq!(out.node_location("f", a), "f:2:1");
        // The locator, walking the nodes in order, finds the same places.
        let mut locator = out.locator("f");
        for node in doc.descendants().filter(roxmltree::Node::is_element) {
            assert_eq!(locator.node(node), out.node_location("f", node));
        }
        let compact = "<r><a x=' 1 '> t </a></r>";
        assert!(matches!(
            skim(compact, "f", &keep_all).unwrap().text,
            std::borrow::Cow::Borrowed(_)
        ));
        // A parse error after a cut is placed in the file, not in what is left.
        let bad = skim("<r><v>\n\n</v>\n  <b></r>", "f", &keep).unwrap();
        let e = bad.parse("f").unwrap_err().to_string();
        assert!(e.starts_with("f:4:"), "{e}");
    }

    #[test]
    fn locations_count_lines_and_columns() {
        assert_eq!(location("f", "ab\ncd", 4), "f:2:2");
        assert_eq!(location("f", "", 0), "f:1:1");
    }
}
