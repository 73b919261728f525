//! How a YAML file's errors read: serde_yaml's messages with their positions, in plain
//! words and short excerpts; nesting and blank files refused before parsing.

use crate::error::{Error, Result};

/// Every `` `...` `` and `"..."` quotation in `message` cut to 24 characters, control
/// characters escaped, so that an error never echoes a line of someone's file.
pub(super) fn excerpts_shortened(message: &str) -> String {
    let mut out = String::new();
    let mut rest = message;
    while let Some(start) = rest.find(['`', '"']) {
        let quote = rest[start..].chars().next().unwrap_or('"');
        let Some(len) = rest[start + 1..].find(quote) else {
            break;
        };
        let inner = &rest[start + 1..start + 1 + len];
        out.push_str(&rest[..start]);
        out.push(quote);
        let mut shown: String = inner.chars().take(24).flat_map(char::escape_default).collect();
        if inner.chars().count() > 24 {
            shown.push_str("...");
        }
        out.push_str(&shown);
        out.push(quote);
        rest = &rest[start + len + 2..];
    }
    out.push_str(rest);
    out
}

/// The YAML scanner's two most common complaints in the user's words, on the right line:
/// a tab (YAML indents with spaces only) and a key without its colon (the scanner notices
/// only on the line after). Returns the line and column to report.
pub(super) fn plain_words(message: &mut String, text: &str, line: usize, column: usize) -> (usize, usize) {
    let lines: Vec<&str> = text.lines().collect();
    let at = |l: usize| lines.get(l.wrapping_sub(1)).copied().unwrap_or("");
    if message.starts_with("found character that cannot start any token") {
        if let Some(tab) = at(line).find('\t') {
            *message = "a tab character: YAML indents with spaces only; replace the tab with spaces".into();
            return (line, tab + 1);
        }
    }
    if message.starts_with("could not find expected ':'") {
        // The key is on the last line before this one that holds something.
        let key_line = (1..line)
            .rev()
            .find(|&l| {
                let t = at(l).trim();
                !t.is_empty() && !t.starts_with('#')
            })
            .unwrap_or(line);
        let words = at(key_line).trim();
        *message = format!("`{words}` needs a ':' after its key (write `key: value`)");
        let indent = at(key_line).len() - at(key_line).trim_start().len();
        return (key_line, indent + 1);
    }
    (line, column)
}

/// Deepest nesting accepted; a robot description needs about five levels.
pub(super) const MAX_NESTING: usize = 64;

/// Refuses absurdly nested text before the YAML parser sees it: the parser's cost grows
/// with the depth, and no description needs more than a few levels. Counts flow brackets
/// outside quotes and comments, and the indentation and dashes that open block levels.
pub(super) fn check_nesting(text: &str, source_name: &str) -> Result<()> {
    let refuse = |line: usize, col: usize| Error::Parse {
        location: format!("{source_name}:{line}:{col}"),
        message: format!("nesting deeper than {MAX_NESTING} levels: this is not a robot description"),
    };
    let mut depth = 0usize;
    for (n, line) in text.lines().enumerate() {
        let lead = line.chars().take_while(|c| matches!(c, ' ' | '\t' | '-')).count();
        if lead > 4 * MAX_NESTING {
            return Err(refuse(n + 1, lead));
        }
        let mut quote: Option<char> = None;
        let mut prev = ' ';
        for (col, c) in line.chars().enumerate() {
            match (quote, c) {
                (Some(q), c) if c == q => quote = None,
                (Some(_), _) => {}
                (None, '\'' | '"') => quote = Some(c),
                (None, '#') if prev.is_whitespace() || col == 0 => break,
                (None, '[' | '{') => {
                    depth += 1;
                    if depth > MAX_NESTING {
                        return Err(refuse(n + 1, col + 1));
                    }
                }
                (None, ']' | '}') => depth = depth.saturating_sub(1),
                _ => {}
            }
            prev = c;
        }
    }
    Ok(())
}

/// True when the text holds no YAML content: only blank lines, comments and document markers.
pub(super) fn is_blank(text: &str) -> bool {
    text.lines()
        .map(str::trim)
        .all(|l| l.is_empty() || l.starts_with('#') || l == "---" || l == "...")
}

pub(super) fn parse_error(e: &serde_yaml::Error, text: &str, source_name: &str) -> Error {
    let mut message = e.to_string();
    let location = match e.location() {
        Some(loc) => {
            // serde_yaml appends the position in words; it is already in the prefix.
            if let Some(cut) = message.find(" at line ") {
                message.truncate(cut);
            }
            let (line, column) = (loc.line(), loc.column());
            let (line, column) = plain_words(&mut message, text, line, column);
            format!("{source_name}:{line}:{column}")
        }
        None => source_name.to_string(),
    };
    // A file that is not a description may hold secrets: quote at most a short, printable
    // excerpt of what was found.
    message = excerpts_shortened(&message);
    // serde names Rust types; say what the file should hold instead.
    for (rust, yaml) in [
        (
            "struct RobotFile",
            "a robot description (a mapping with name, convention and joints)",
        ),
        ("struct PlacementFile", "a placement {xyz: [..], rpy: [..]}"),
        ("struct JointFile", "a joint {type: .., ...}"),
        ("expected f64", "expected a number"),
    ] {
        message = message.replace(rust, yaml);
    }
    Error::Parse { location, message }
}
