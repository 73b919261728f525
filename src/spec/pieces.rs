//! A spec read entry by entry: the YAML parser holds every event of a document in memory
//! at once (about 130 bytes per byte of text), so a spec of many entries is cut at its
//! `queries:` block sequence and each entry parsed on its own; what is left is parsed as a
//! spec with no entries. Anything the cut could change the meaning of (an anchor used across
//! entries, a flow sequence, a second `queries:`) fails to parse in pieces, and the whole
//! text is then parsed at once, as before, so the answer and every error are the same.

use super::{Entry, Spec};

/// The spec in pieces, or `None` where the text does not cut cleanly (the caller parses it
/// whole).
pub fn parse(text: &str, source: &str) -> Option<Spec> {
    let (mut spec, items) = checked(text, source)?;
    for p in items {
        spec.queries.push(p.entry(source).ok()?);
    }
    Some(spec)
}

/// The spec without its entries, and each entry's name and text (every one checked by
/// parsing it, then dropped): `None` where the text does not cut cleanly.
pub fn checked(text: &str, source: &str) -> Option<(Spec, Vec<Pending>)> {
    let (head, items) = cut(text)?;
    let spec: Spec = crate::load::yaml::deserialize(&head, source).ok()?;
    if !spec.queries.is_empty() {
        return None;
    }
    let mut named = Vec::with_capacity(items.len());
    for mut item in items {
        let one: Vec<Entry> = crate::load::yaml::deserialize(&item, source).ok()?;
        let [entry] = <[Entry; 1]>::try_from(one).ok()?;
        item.shrink_to_fit();
        named.push(Pending {
            name: entry.name,
            robot: entry.robot,
            body: Body::Text(item),
        });
    }
    Some((spec, named))
}

/// An entry of a spec, parsed or still text (see [`super::read`]).
#[derive(Debug)]
pub struct Pending {
    name: String,
    robot: Option<String>,
    body: Body,
}

#[derive(Debug)]
enum Body {
    Parsed(Box<Entry>),
    Text(String),
}

impl Pending {
    pub(super) fn parsed(entry: Entry) -> Pending {
        Pending {
            name: entry.name.clone(),
            robot: entry.robot.clone(),
            body: Body::Parsed(Box::new(entry)),
        }
    }

    /// The entry's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The entry's own robot, if it names one.
    pub fn robot(&self) -> Option<&str> {
        self.robot.as_deref()
    }

    /// The entry (its text was checked when the spec was read; `source` names the file
    /// should it fail all the same).
    pub fn entry(self, source: &str) -> crate::error::Result<Entry> {
        match self.body {
            Body::Parsed(e) => Ok(*e),
            Body::Text(t) => {
                let one: Vec<Entry> = crate::load::yaml::deserialize(&t, source)?;
                one.into_iter().next().ok_or_else(|| {
                    crate::error::Error::input(format!("{source}: entry '{}' vanished", self.name))
                })
            }
        }
    }
}

/// The text without its `queries:` block (an empty list in its place), and the block's
/// items, each as a one-item sequence. `None` unless `queries:` stands alone on a
/// line at the top level, followed by a block sequence.
fn cut(text: &str) -> Option<(String, Vec<String>)> {
    // The cut reads lines, indentation and comments with Rust's idea of white space; YAML's
    // is narrower (a vertical tab or a no-break space is not white space, a lone CR is a
    // line break). Text with any such character is parsed whole, which judges it.
    let bytes = text.as_bytes();
    let odd = text.char_indices().any(|(i, c)| match c {
        ' ' | '\n' => false,
        '\r' => bytes.get(i + 1) != Some(&b'\n'),
        c => c.is_whitespace() || c.is_control(),
    });
    if odd {
        return None;
    }
    let lines: Vec<&str> = text.split_inclusive('\n').collect();
    let start = lines.iter().position(|l| l.trim_end() == "queries:")?;
    let content = |l: &str| {
        let t = l.trim_start();
        !(t.is_empty() || t.starts_with('#'))
    };
    let first = (start + 1..lines.len()).find(|&i| content(lines[i]))?;
    let indent = lines[first].len() - lines[first].trim_start().len();
    if !lines[first].trim_start().starts_with("- ") {
        return None;
    }
    let is_item = |l: &str| {
        l.get(..indent).is_some_and(|lead| lead.trim().is_empty())
            && l.get(indent..).is_some_and(|r| r.starts_with("- "))
    };
    // The block ends at the first line back at the top level that is not an item.
    let end = (first..lines.len())
        .find(|&i| {
            let l = lines[i];
            content(l) && !l.starts_with(' ') && !(indent == 0 && l.starts_with("- "))
        })
        .unwrap_or(lines.len());
    // Each item keeps its lines as they are, indentation and comments included: an indented
    // block sequence is a document of its own, and a line means there what it means in the
    // whole text (a comment, or a line of a quoted scalar that starts with '#').
    let mut items: Vec<String> = Vec::new();
    for l in &lines[first..end] {
        if is_item(l) {
            items.push(String::new());
        }
        items.last_mut()?.push_str(l);
    }
    let mut head: String = lines[..start].concat();
    head.push_str("queries: []\n");
    head.extend(lines[end..].iter().copied());
    Some((head, items))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// In pieces and whole, the same spec; and what does not cut cleanly is left whole.
    #[test]
    fn pieces_give_the_whole_spec() {
        let text = "robot: planar-3r\n# entries\nqueries:\n  - name: a\n    torques: {q: [10, 20, 30], force: {fy: -10}}\n\n  # between\n  - name: b\n    fk:\n      q: [1, 2, 3]\nframe: world\n";
        let whole: Spec = crate::load::yaml::deserialize(text, "t").unwrap();
        let pieces = parse(text, "t").unwrap();
        assert_eq!(format!("{pieces:?}"), format!("{whole:?}"));
        assert_eq!(pieces.queries.len(), 2);
        assert_eq!(pieces.frame.as_deref(), Some("world"));
        let commented = "robot: planar-3r\nqueries:\n  - name: a\n    fk: {q: [1, 2, 3]}\n# ab: 1\n  - name: b\n    fk: {q: [1, 2, 3]}\n";
        let whole: Spec = crate::load::yaml::deserialize(commented, "t").unwrap();
        assert_eq!(
            format!("{:?}", parse(commented, "t").unwrap()),
            format!("{whole:?}")
        );
        let flush =
            "robot: planar-3r\nqueries:\n- name: a\n  fk: {q: [1, 2, 3]}\n- name: b\n  fk: {q: [3, 2, 1]}\n";
        let whole: Spec = crate::load::yaml::deserialize(flush, "t").unwrap();
        assert_eq!(format!("{:?}", parse(flush, "t").unwrap()), format!("{whole:?}"));
        // White space that YAML does not count as such, and a control character the whole
        // parse refuses (found by fuzzing: the cut took the line for a comment): left whole.
        for odd in ["\u{b}", "\u{a0}", "\t", "\r"] {
            let text =
                format!("robot: planar-3r\nqueries:\n  - name: a\n    fk: {{q: [1, 2, 3]}}\n  {odd}# x\n");
            assert!(parse(&text, "t").is_none(), "{odd:?}");
        }
        // A line indented less than the items (found by fuzzing: its first characters were
        // cut off) and a quoted name running over a line that starts with '#'.
        let short = "robot: planar-3r\nqueries:\n  - name: a\n T\n";
        assert!(crate::load::yaml::deserialize::<Spec>(short, "t").is_err());
        assert!(parse(short, "t").is_none());
        let quoted = "robot: planar-3r\nqueries:\n  - name: 'x\n    # y\n    z'\n    fk: {q: [1, 2, 3]}\n";
        let whole: Spec = crate::load::yaml::deserialize(quoted, "t").unwrap();
        assert_eq!(format!("{:?}", parse(quoted, "t").unwrap()), format!("{whole:?}"));
        let crlf = "robot: planar-3r\r\nqueries:\r\n  - name: a\r\n    fk: {q: [1, 2, 3]}\r\n";
        assert_eq!(parse(crlf, "t").unwrap().queries.len(), 1);
        // Text that is not ASCII where the cut looks: no panic, the same spec.
        let wide = "robot: planar-3r\nqueries:\n  - name: \u{e9}t\u{e9}\n    fk: {q: [1, 2, 3]}\n\u{e9}: 1\n";
        assert!(parse(wide, "t").is_none());
        for left_whole in [
            "robot: planar-3r\nqueries: [{name: a, fk: {q: [1, 2, 3]}}]\n",
            "robot: planar-3r\nqueries:\n  - &x\n    name: a\n    fk: {q: [1, 2, 3]}\n  - *x\n",
            "robot: planar-3r\nqueries:\n  - name: a\n    fk: {q: [1, 2, 3]}\nqueries:\n  - name: b\n    fk: {q: [1, 2, 3]}\n",
        ] {
            assert!(parse(left_whole, "t").is_none(), "{left_whole}");
        }
    }
}
