//! Every `console` example in README.md and in docs/*.md is run and its output compared, so
//! the documents stay true. After an intended output change: `TRYCMD=overwrite cargo test --test readme`, then
//! read the diff.
//!
//! The README shows what a terminal shows. An example that exits non-zero is marked by an
//! HTML comment on the line before its block, `<!-- exit 1 -->` (invisible when rendered);
//! the test runs a copy of the README where the harness's `? 1` line is added after the
//! command, and with TRYCMD=overwrite copies the refreshed outputs back without it.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::Path;

const CASES: &str = "cases.md";

/// README text with `? N` after the command of every block marked `<!-- exit N -->`.
fn with_exit_lines(readme: &str) -> String {
    let mut out = String::new();
    let mut pending: Option<String> = None;
    let mut in_marked = false;
    for line in readme.lines() {
        out.push_str(line);
        out.push('\n');
        if let Some(code) = line
            .strip_prefix("<!-- exit ")
            .and_then(|l| l.strip_suffix(" -->"))
        {
            pending = Some(code.to_string());
        } else if line == "```console" && pending.is_some() {
            in_marked = true;
        } else if in_marked && line.starts_with("$ ") {
            out.push_str(&format!("? {}\n", pending.take().unwrap()));
            in_marked = false;
        } else if !line.is_empty() {
            pending = None;
        }
    }
    out
}

/// The inverse: the harness lines that `with_exit_lines` added, taken out again.
fn without_exit_lines(cases: &str) -> String {
    let mut out = String::new();
    let mut code: Option<String> = None;
    let mut after_command = false;
    for line in cases.lines() {
        if after_command && code.as_deref().is_some_and(|c| line == format!("? {c}")) {
            after_command = false;
            code = None;
            continue;
        }
        after_command = false;
        if let Some(c) = line
            .strip_prefix("<!-- exit ")
            .and_then(|l| l.strip_suffix(" -->"))
        {
            code = Some(c.to_string());
        } else if line.starts_with("$ ") && code.is_some() {
            after_command = true;
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The documents whose `console` examples run: the README and every page under docs/.
fn documents(root: &Path) -> Vec<String> {
    let mut docs = vec!["README.md".to_string()];
    let mut pages: Vec<String> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".md"))
        .map(|n| format!("docs/{n}"))
        .collect();
    pages.sort();
    docs.extend(pages);
    docs
}

#[test]
fn readme_examples() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for doc in documents(root) {
        let text = std::fs::read_to_string(root.join(&doc)).unwrap();
        if !text.contains("```console") {
            continue;
        }
        // At the root, so that the examples' paths read as in the README.
        let cases = root.join(format!(".{}-{CASES}", doc.replace('/', "-")));
        std::fs::write(&cases, with_exit_lines(&text)).unwrap();
        let outcome = std::panic::catch_unwind(|| {
            trycmd::TestCases::new()
                .register_bin("statics", trycmd::cargo::cargo_bin!("statics"))
                .case(&cases);
        });
        if std::env::var("TRYCMD").is_ok_and(|v| v == "overwrite") {
            let refreshed = std::fs::read_to_string(&cases).unwrap();
            std::fs::write(root.join(&doc), without_exit_lines(&refreshed)).unwrap();
        }
        std::fs::remove_file(&cases).unwrap();
        if let Err(e) = outcome {
            std::panic::resume_unwind(e);
        }
    }
}

#[test]
fn exit_lines_round_trip() {
    let readme = "text\n\n<!-- exit 1 -->\n```console\n$ statics x\nerror: y\n\n```\n\n```console\n$ statics z\nok\n```\n";
    let cases = with_exit_lines(readme);
    assert!(cases.contains("$ statics x\n? 1\nerror: y"), "{cases}");
    assert!(!cases.contains("$ statics z\n?"), "{cases}");
    assert_eq!(without_exit_lines(&cases), readme);
}
