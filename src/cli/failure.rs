//! How a command fails: a library error (said in the command line's words, with its flag
//! names), or one of the outcomes that only the program has (some batch rows failed, a run
//! interrupted), each with its exit code.

use statics::error::not_invertible_message;
use std::fmt;

/// A failed command.
#[derive(Debug)]
pub enum Failure {
    /// The library refused or failed.
    Lib(statics::Error),
    /// Batch mode: the good rows were written; some rows failed (exit 3).
    RowsFailed { failed: u64, total: u64 },
    /// The user stopped the run (exit 130); no output file was replaced.
    Interrupted { what: Option<String> },
}

/// `Result` with a [`Failure`].
pub type Result<T, E = Failure> = std::result::Result<T, E>;

impl From<statics::Error> for Failure {
    fn from(e: statics::Error) -> Failure {
        Failure::Lib(e)
    }
}

impl Failure {
    /// True for a write to stdout that failed because the reader closed the pipe.
    pub fn is_broken_pipe(&self) -> bool {
        use std::error::Error as _;
        match self {
            Failure::Lib(e @ statics::Error::Write { path, .. }) if path == "stdout" => e
                .source()
                .and_then(|s| s.downcast_ref::<std::io::Error>())
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe),
            _ => false,
        }
    }

    /// The process exit code.
    pub fn exit_code(&self) -> u8 {
        match self {
            Failure::Lib(_) => 1,
            Failure::RowsFailed { .. } => 3,
            // The shell's convention for a run stopped by SIGINT.
            Failure::Interrupted { .. } => 130,
        }
    }
}

/// A library error in the command line's words.
pub fn explain(e: &statics::Error) -> String {
    match e {
        statics::Error::NotInvertible {
            joints,
            task,
            components,
            condition,
        } => not_invertible_message(*joints, task, *components, *condition, "pass --pinv"),
        statics::Error::MissingColumns {
            source_name,
            columns,
            instead,
        } => {
            let flags = if instead.starts_with("joint values") {
                "--q or --pose"
            } else {
                "--tau"
            };
            format!("{source_name}: the header needs columns {columns}, or give {flags} for every row")
        }
        other => other.to_string(),
    }
}

impl fmt::Display for Failure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Failure::Lib(
                e @ (statics::Error::NotInvertible { .. } | statics::Error::MissingColumns { .. }),
            ) => f.write_str(&explain(e)),
            Failure::Lib(statics::Error::NoSuchLink {
                source_name,
                role,
                what,
                name,
                nearest,
            }) => {
                write!(
                    f,
                    "{source_name}: --{role}: no {what} named '{name}'{}",
                    statics::error::did_you_mean(nearest)
                )
            }
            Failure::Lib(statics::Error::AmbiguousTip {
                source_name,
                leaves,
                why,
                common,
            }) => {
                let list = statics::error::name_list(leaves);
                match common {
                    Some(c) => write!(f, "{source_name}: no single tool link: {why} ({list}): choose the tool link with --tip (or `tip:` in a YAML wrapper): --tip {c}, the link they all hang from, or one of them"),
                    None => write!(f, "{source_name}: no single tool link: {why} ({list}): choose one with --tip (or `tip:` in a YAML wrapper)"),
                }
            }
            Failure::Lib(statics::Error::NotATree { source_name }) => {
                write!(f, "--tip and --root choose links or bodies of a URDF or MJCF model; {source_name} is neither")
            }
            Failure::Lib(e) => write!(f, "{e}"),
            Failure::RowsFailed { failed, total } => {
                write!(
                    f,
                    "{failed} of {total} rows could not be computed (their `error` cells say why)"
                )
            }
            Failure::Interrupted { what } => match what {
                Some(w) => write!(f, "interrupted; {w} was left as it was"),
                None => f.write_str("interrupted"),
            },
        }
    }
}
