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

/// The library's layers, bottom first (docs/architecture.md says what each holds). A module
/// imports only from layers below its own; unit tests (`#[cfg(test)]`) may use any.
const LAYERS: [&[&str]; 9] = [
    &["error", "pool"],
    &["model"],
    &["output"],
    &["input"],
    &["load"],
    &["algo"],
    &["query"],
    &["sweep", "batch"],
    &["report", "spec"],
];

fn layer_of(module: &str) -> Option<usize> {
    LAYERS.iter().position(|l| l.contains(&module))
}

/// The code of a file that counts for its imports: before its unit tests, without comments.
fn production_lines(text: &str) -> Vec<(usize, &str)> {
    let code = text.split("#[cfg(test)]").next().unwrap_or_default();
    code.lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l))
        .filter(|(_, l)| !l.trim_start().starts_with("//"))
        .collect()
}

/// The identifiers after each `crate::` in `line`.
fn crate_paths(line: &str) -> Vec<&str> {
    line.match_indices("crate::")
        .map(|(i, m)| {
            let rest = &line[i + m.len()..];
            let end = rest
                .find(|c: char| !(c.is_alphanumeric() || c == '_'))
                .unwrap_or(rest.len());
            &rest[..end]
        })
        .collect()
}

#[test]
fn every_library_module_has_a_layer() {
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs"))
        .expect("src/lib.rs");
    for line in lib.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        if let Some(k) = words.iter().position(|w| *w == "mod") {
            let name = words[k + 1].trim_end_matches(';');
            assert!(
                layer_of(name).is_some(),
                "src/lib.rs declares `{name}`, which LAYERS does not place"
            );
        }
    }
}

#[test]
fn modules_import_downward_only() {
    let mut upward = Vec::new();
    for (path, text) in sources() {
        let top = path
            .components()
            .next()
            .and_then(|c| c.as_os_str().to_str())
            .map(|c| c.trim_end_matches(".rs"))
            .unwrap_or_default();
        let Some(own) = layer_of(top) else { continue };
        for (n, line) in production_lines(&text) {
            for target in crate_paths(line) {
                if target != top && layer_of(target).is_some_and(|t| t >= own) {
                    upward.push(format!("src/{}:{n}: {top} imports {target}", path.display()));
                }
            }
        }
    }
    assert!(
        upward.is_empty(),
        "imports that do not go down a layer:\n{}",
        upward.join("\n")
    );
}

#[test]
fn the_layer_scan_sees_what_it_should() {
    assert_eq!(
        crate_paths("use crate::model::{Robot}; x = crate::output::tidy(1.0)"),
        ["model", "output"]
    );
    let text = "use crate::a;\n// crate::b\n#[cfg(test)]\nuse crate::c;\n";
    let lines: Vec<&str> = production_lines(text).into_iter().map(|(_, l)| l).collect();
    assert_eq!(lines, ["use crate::a;"]);
}

/// A file's module path: `report/answers.rs` is `report::answers`, `report/mod.rs` is
/// `report`; the command line's files live in the binary's own tree.
fn module_of(path: &Path) -> (bool, Vec<String>) {
    let mut parts: Vec<String> = path
        .components()
        .filter_map(|c| c.as_os_str().to_str().map(str::to_string))
        .collect();
    let file = parts.pop().unwrap_or_default();
    let stem = file.trim_end_matches(".rs");
    if stem != "mod" && stem != "lib" && stem != "main" {
        parts.push(stem.to_string());
    }
    let binary = path.starts_with("cli") || path == Path::new("main.rs");
    (binary, parts)
}

/// The modules a file refers to (by `crate::` and `super::` paths, one level of braces
/// expanded), leaving out `mod` declarations and `pub use` of its own submodules.
fn references(own: &[String], text: &str, modules: &[Vec<String>]) -> Vec<Vec<String>> {
    let is_module = |m: &[String]| modules.iter().any(|k| k.as_slice() == m);
    let mut out = Vec::new();
    for (_, line) in production_lines(text) {
        let t = line.trim_start();
        if t.starts_with("mod ") || t.starts_with("pub mod ") || t.starts_with("pub(crate) mod ") {
            continue;
        }
        let reexport = t.starts_with("pub use ") && !t.contains("crate::") && !t.contains("super::");
        if reexport {
            continue;
        }
        for (start, _) in line.match_indices(['c', 's']) {
            let rest = &line[start..];
            let (mut base, mut rest) = if let Some(r) = rest.strip_prefix("crate::") {
                (Vec::new(), r)
            } else if rest.starts_with("super::") && !line[..start].ends_with("::") {
                let mut base = own.to_vec();
                let mut r = rest;
                while let Some(next) = r.strip_prefix("super::") {
                    base.pop();
                    r = next;
                }
                (base, r)
            } else {
                continue;
            };
            if start > 0 && line[..start].ends_with(|c: char| c.is_alphanumeric() || c == '_') {
                continue;
            }
            // Walk the path while it names modules; braces list several names.
            loop {
                if let Some(inner) = rest.strip_prefix('{') {
                    let group = &inner[..inner.find('}').unwrap_or(inner.len())];
                    for name in group.split(',') {
                        let name: String = name
                            .trim()
                            .chars()
                            .take_while(|c| c.is_alphanumeric() || *c == '_')
                            .collect();
                        let mut m = base.clone();
                        m.push(name);
                        out.push(if is_module(&m) { m } else { base.clone() });
                    }
                    break;
                }
                let name: String = rest
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                let mut m = base.clone();
                m.push(name.clone());
                if name.is_empty() || !is_module(&m) {
                    out.push(base);
                    break;
                }
                base = m;
                match rest[name.len()..].strip_prefix("::") {
                    Some(r) => rest = r,
                    None => {
                        out.push(base);
                        break;
                    }
                }
            }
        }
    }
    out.retain(|m| m.as_slice() != own);
    out.sort();
    out.dedup();
    out
}

#[test]
fn no_modules_import_each_other() {
    let files = sources();
    for binary in [false, true] {
        let mine: Vec<(Vec<String>, &String)> = files
            .iter()
            .filter(|(p, _)| module_of(p).0 == binary)
            .map(|(p, t)| (module_of(p).1, t))
            .collect();
        let modules: Vec<Vec<String>> = mine.iter().map(|(m, _)| m.clone()).collect();
        let edges: Vec<(Vec<String>, Vec<Vec<String>>)> = mine
            .iter()
            .map(|(m, t)| (m.clone(), references(m, t, &modules)))
            .collect();
        let next = |m: &Vec<String>| -> Vec<Vec<String>> {
            edges
                .iter()
                .find(|(k, _)| k == m)
                .map(|(_, r)| r.clone())
                .unwrap_or_default()
        };
        // A path back to where it started is a cycle.
        let mut cycles: Vec<String> = Vec::new();
        for (start, _) in &edges {
            let mut stack = vec![(start.clone(), vec![start.join("::")])];
            let mut seen: Vec<Vec<String>> = Vec::new();
            while let Some((m, trail)) = stack.pop() {
                for n in next(&m) {
                    let mut t = trail.clone();
                    t.push(n.join("::"));
                    if &n == start {
                        cycles.push(t.join(" -> "));
                    } else if !seen.contains(&n) {
                        seen.push(n.clone());
                        stack.push((n, t));
                    }
                }
            }
        }
        assert!(cycles.is_empty(), "import cycles:\n{}", cycles.join("\n"));
    }
}

#[test]
fn the_cycle_scan_resolves_paths() {
    let modules: Vec<Vec<String>> = [vec![], vec!["report"], vec!["report", "text"], vec!["output"]]
        .iter()
        .map(|m| m.iter().map(|s| s.to_string()).collect())
        .collect();
    let own: Vec<String> = vec!["report".into(), "answers".into()];
    let text = "use super::text::{tuple, Style};\nuse super::{Record, Report};\nuse crate::output::rows::Cell;\nmod inner;\n";
    let refs = references(&own, text, &modules);
    let names: Vec<String> = refs.iter().map(|m| m.join("::")).collect();
    assert_eq!(names, ["output", "report", "report::text"]);
}

#[test]
fn no_file_is_over_600_lines() {
    for (path, text) in sources() {
        let n = text.lines().count();
        assert!(
            n <= 600,
            "src/{} has {n} lines (budget 600, unit tests included)",
            path.display()
        );
    }
}
