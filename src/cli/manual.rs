//! `statics man` and the completion scripts: the manual pages, and the built-in robot names
//! that clap's generated scripts do not know.

use super::{Cli, Result};

/// One manual page in roff: the whole tool's, or a command's (`statics-torques(1)`), with
/// the exit codes as a section of their own.
fn man_page(cmd: clap::Command) -> Result<String> {
    let mut out = Vec::new();
    clap_mangen::Man::new(cmd)
        .render(&mut out)
        .map_err(|e| statics::Error::input(format!("cannot render the manual page: {e}")))?;
    let mut page = examples_unfilled(&String::from_utf8_lossy(&out));
    // A command's page is statics-NAME(1), but what one types is `statics NAME`.
    if let Some(at) = page.find(".SH SYNOPSIS\n") {
        let from = at + ".SH SYNOPSIS\n".len();
        if page[from..].starts_with("\\fBstatics\\-") {
            page.replace_range(from..from + "\\fBstatics\\-".len(), "\\fBstatics ");
        }
    }
    page.push_str(".SH \"EXIT STATUS\"\n");
    page.push_str(&exit_codes!().replace('-', "\\-"));
    page.push('\n');
    Ok(page)
}

/// The text after the options (examples, conventions) as its own section, with the example
/// lines (indented in `--help`) set as written rather than filled and justified into ragged
/// gaps; the exit codes, which `--help` ends with, have their own section.
fn examples_unfilled(page: &str) -> String {
    let mut out = String::with_capacity(page.len());
    let (mut extra, mut unfilled) = (false, false);
    for line in page.lines() {
        if line.starts_with(".SH") {
            extra = line == ".SH EXTRA";
            if extra {
                out.push_str(".SH \"EXAMPLES AND CONVENTIONS\"\n");
                continue;
            }
        }
        let example = extra && line.starts_with("  ");
        if example != unfilled {
            out.push_str(if example { ".nf\n" } else { ".fi\n" });
            unfilled = example;
        }
        if extra && line.starts_with("Exit codes:") {
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    if unfilled {
        out.push_str(".fi\n");
    }
    out
}

/// The pages of `statics man`: printed, one command's, or all written into a folder.
pub fn man(command: Option<&str>, dir: Option<&std::path::Path>) -> Result<String> {
    let top = <Cli as clap::CommandFactory>::command();
    let sub = |name: &str| -> Result<clap::Command> {
        let found = top.get_subcommands().find(|c| c.get_name() == name).cloned();
        let names: Vec<&str> = top.get_subcommands().map(|c| c.get_name()).collect();
        let c = found.ok_or_else(|| {
            statics::Error::input(format!(
                "man: no command '{name}' (commands: {})",
                names.join(", ")
            ))
        })?;
        Ok(c.name(format!("statics-{name}")))
    };
    match (command, dir) {
        (Some(name), _) => man_page(sub(name)?),
        (None, None) => man_page(top),
        (None, Some(dir)) => {
            let mut written = vec![];
            let mut pages = vec![("statics.1".to_string(), man_page(top.clone())?)];
            for c in top.get_subcommands().filter(|c| c.get_name() != "help") {
                pages.push((
                    format!("statics-{}.1", c.get_name()),
                    man_page(sub(c.get_name())?)?,
                ));
            }
            for (file, page) in pages {
                let path = dir.join(&file);
                std::fs::write(&path, page)
                    .map_err(|e| statics::Error::write(path.display().to_string(), e))?;
                written.push(file);
            }
            Ok(format!(
                "wrote {} pages into {}: {}\n",
                written.len(),
                dir.display(),
                written.join(", ")
            ))
        }
    }
}

/// The generated completion script with the built-in robot names offered (beside files)
/// wherever `--robot` takes a value: clap knows the option takes a file, not that it also
/// takes these names.
pub fn robot_names_in(shell: clap_complete::Shell, script: &str) -> String {
    let names = statics::builtin::NAMES.join(" ");
    match shell {
        clap_complete::Shell::Bash => {
            let mut out = String::with_capacity(script.len());
            let mut robot_case = false;
            for line in script.lines() {
                let t = line.trim();
                if t == "--robot)" || t == "-r)" {
                    robot_case = true;
                } else if robot_case && t == "COMPREPLY=($(compgen -f \"${cur}\"))" {
                    out.push_str(&line.replace(
                        "COMPREPLY=($(compgen -f \"${cur}\"))",
                        &format!("COMPREPLY=($(compgen -W \"{names}\" -- \"${{cur}}\") $(compgen -f \"${{cur}}\"))"),
                    ));
                    out.push('\n');
                    robot_case = false;
                    continue;
                } else {
                    robot_case = false;
                }
                out.push_str(line);
                out.push('\n');
            }
            out
        }
        clap_complete::Shell::Fish => script
            .lines()
            .map(|l| {
                if l.contains(" -l robot ") && l.ends_with(" -r") {
                    format!("{l} -F -a \"{names}\"\n")
                } else {
                    format!("{l}\n")
                }
            })
            .collect(),
        clap_complete::Shell::Zsh => script.replace(
            ":NAME|FILE:_default'",
            &format!(
                ":NAME|FILE:{{_alternative \"robots:built-in robot:({names})\" \"files:file:_files\"}}'"
            ),
        ),
        _ => script.to_string(),
    }
}
