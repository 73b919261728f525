//! The library's shape, measured: the command line and the renderers stay a thin share of
//! the code, command files stay small and no function grows past a page. These are the
//! budgets the project set itself; a change that breaks one should split code, not the test.
#![allow(clippy::expect_used)]

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("src/ is readable") {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn sources() -> Vec<(PathBuf, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&root, &mut files);
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("a source file is text");
            (p.strip_prefix(&root).expect("under src").to_path_buf(), text)
        })
        .collect()
}

fn binary_side(path: &Path) -> bool {
    path.starts_with("cli") || path.starts_with("report") || path == Path::new("main.rs")
}

#[test]
fn the_command_line_and_renderers_are_at_most_thirty_percent_of_the_lines() {
    let files = sources();
    let total: usize = files.iter().map(|(_, t)| t.lines().count()).sum();
    let binary: usize = files
        .iter()
        .filter(|(p, _)| binary_side(p))
        .map(|(_, t)| t.lines().count())
        .sum();
    assert!(
        binary * 10 <= total * 3,
        "src/cli, src/report and src/main.rs hold {binary} of {total} lines ({:.1} %, budget 30 %)",
        100.0 * binary as f64 / total as f64
    );
}

#[test]
fn no_command_file_is_over_250_lines() {
    for (path, text) in sources().iter().filter(|(p, _)| p.starts_with("cli")) {
        let n = text.lines().count();
        assert!(n <= 250, "src/{} has {n} lines (budget 250)", path.display());
    }
}

/// The line count of every `fn` with a body: from its signature to the closing brace at the
/// signature's indentation (rustfmt's layout, which CI enforces).
fn function_lengths(text: &str) -> Vec<(String, usize, usize)> {
    let lines: Vec<&str> = text.lines().collect();
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let trimmed = line.trim_start();
        let indent = &line[..line.len() - trimmed.len()];
        let after_vis = trimmed
            .strip_prefix("pub(crate) ")
            .or_else(|| trimmed.strip_prefix("pub(super) "))
            .or_else(|| trimmed.strip_prefix("pub "))
            .unwrap_or(trimmed);
        let after_const = after_vis.strip_prefix("const ").unwrap_or(after_vis);
        let Some(rest) = after_const.strip_prefix("fn ") else {
            continue;
        };
        let name: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        let closing = format!("{indent}}}");
        // A declaration without a body (in a trait) ends with `;` before any `{`.
        let body_start = lines[i..]
            .iter()
            .position(|l| l.contains('{') || l.trim_end().ends_with(';'));
        if body_start.is_some_and(|k| !lines[i + k].contains('{')) {
            continue;
        }
        if let Some(end) = lines[i..].iter().position(|l| l.trim_end() == closing) {
            out.push((name, i + 1, end + 1));
        }
    }
    out
}

#[test]
fn the_measure_of_functions_counts_what_it_should() {
    let text = "fn a() {\n    1;\n}\n\nimpl X {\n    pub fn b(&self) -> u8 {\n        2\n    }\n}\n";
    assert_eq!(
        function_lengths(text),
        vec![("a".to_string(), 1, 3), ("b".to_string(), 6, 3)]
    );
}

#[test]
fn no_function_is_over_100_lines() {
    let mut long = Vec::new();
    for (path, text) in sources() {
        for (name, line, n) in function_lengths(&text) {
            if n > 100 {
                long.push(format!("src/{}:{line} {name} ({n} lines)", path.display()));
            }
        }
    }
    assert!(long.is_empty(), "functions over 100 lines: {}", long.join(", "));
}
