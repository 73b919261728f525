//! The library's error type: every failure a caller can cause, with the offending value.
//! Messages speak of the library's terms (the pseudo-inverse, the tool link); the command
//! line adds its own flag names where it reports them.

use thiserror::Error;

/// `Result` with the library's [`enum@Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// What went wrong, with the values involved.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// A robot description that parses but does not describe a valid robot.
    #[error("{source_name}: {message}")]
    Model {
        /// The file or built-in robot.
        source_name: String,
        /// What is wrong with it.
        message: String,
    },

    /// A description file that cannot be read or parsed.
    #[error("{location}: {message}")]
    Parse {
        /// `file:line:column`.
        location: String,
        /// What is wrong there.
        message: String,
    },

    /// A file that cannot be read.
    #[error("cannot read {path}: {reason}")]
    Io {
        /// The file.
        path: String,
        /// Why, in words.
        reason: String,
        /// The operating system's error, where there is one.
        #[source]
        source: Option<std::io::Error>,
    },

    /// A file (or stdout) that cannot be written.
    #[error("cannot write {path}: {reason}")]
    Write {
        /// The file, or `stdout`.
        path: String,
        /// Why, in words.
        reason: String,
        /// The operating system's error, where there is one.
        #[source]
        source: Option<std::io::Error>,
    },

    /// A chain end named by the caller that the link tree does not have.
    #[error(
        "{source_name}: no {what} named '{name}' for the chain's {role}{}",
        did_you_mean(nearest)
    )]
    NoSuchLink {
        /// The description.
        source_name: String,
        /// `root` or `tip`.
        role: &'static str,
        /// What the format calls its frames: `link`, or `body or site`.
        what: &'static str,
        /// The name asked for.
        name: String,
        /// The nearest names the description has, nearest first (possibly none).
        nearest: Vec<String>,
    },

    /// A link tree whose tool link no rule settles: several leaves tie, or several links
    /// carry the same conventional end-effector name.
    #[error("{source_name}: no single tool link: {why} ({}): {}", name_list(leaves), match common {
        Some(c) => format!("the link they all hang from, '{c}', is the likely tool link; choose it or one of them as the chain's tip"),
        None => "choose the tool link (the chain's tip)".to_string(),
    })]
    AmbiguousTip {
        /// The description.
        source_name: String,
        /// The tied leaves or links, sorted.
        leaves: Vec<String>,
        /// Why they tie, e.g. `2 leaves tie with 8 movable joints above each`.
        why: String,
        /// The deepest link they all hang from, where it has joints above it.
        common: Option<String>,
    },

    /// A root or tip link chosen for a description that is not a tree of links.
    #[error("the chain's root and tip are chosen in a URDF or MJCF model; {source_name} is neither")]
    NotATree {
        /// The description.
        source_name: String,
    },

    /// A batch input whose header lacks the columns a query needs, with no default given.
    #[error("{source_name}: the header needs columns {columns}, or {instead} for every row from the caller")]
    MissingColumns {
        /// The input.
        source_name: String,
        /// The columns it needs.
        columns: String,
        /// What the caller could give instead: `joint values or a pose`, `joint efforts`.
        instead: &'static str,
    },

    /// A robot name that is neither built in nor a file.
    #[error("no built-in robot or file named '{name}'{} (built-in robots: {builtins})", nearest.as_ref().map_or(String::new(), |n| format!(": did you mean '{n}'?")))]
    UnknownRobot {
        /// The name asked for.
        name: String,
        /// The built-in name nearest to it, if one is close.
        nearest: Option<String>,
        /// The built-in names, comma-separated.
        builtins: String,
    },

    /// A value that does not fit the robot or the question.
    #[error("{0}")]
    Input(String),

    /// A list of values of the wrong length for the robot.
    #[error("{robot} has {expected} {per}, so it needs {expected} {what}, but {got} {verb} given",
        verb = if *got == 1 { "was" } else { "were" })]
    Dimension {
        /// The robot's name.
        robot: String,
        /// What the values are (`joint values`, `joint efforts`, `wrench components`).
        what: &'static str,
        /// What there is one value per (`joints`, `task components`).
        per: &'static str,
        /// How many the robot needs.
        expected: usize,
        /// How many were given.
        got: usize,
    },

    /// Inverse kinematics found no joint values for the pose.
    #[error("{0}")]
    NoSolution(String),

    /// A search given up because its cancel flag was raised (see `IkOptions::cancel`).
    #[error("stopped: the run was interrupted")]
    Cancelled,

    /// A result that is not a finite number at this configuration.
    #[error("{field} is not a finite number at this configuration; nothing printed")]
    NotFinite {
        /// The first such field.
        field: String,
    },

    /// `J^T F = tau` has no unique answer: J^T is not square, or singular here.
    #[error("{}", not_invertible_message(*joints, task, *components, *condition, "ask for the pseudo-inverse"))]
    NotInvertible {
        /// The robot's joints.
        joints: usize,
        /// The task space, e.g. `[x, y]`.
        task: String,
        /// Its components.
        components: usize,
        /// The condition number of the task Jacobian here.
        condition: f64,
    },
}

impl Error {
    /// An [`Error::Input`] with this message.
    pub fn input(message: impl Into<String>) -> Error {
        Error::Input(message.into())
    }

    /// A cannot-read error from an I/O error.
    pub fn read(path: impl Into<String>, e: std::io::Error) -> Error {
        Error::Io {
            path: path.into(),
            reason: describe_io(&e),
            source: Some(e),
        }
    }

    /// A cannot-write error from an I/O error.
    pub fn write(path: impl Into<String>, e: std::io::Error) -> Error {
        Error::Write {
            path: path.into(),
            reason: e.to_string(),
            source: Some(e),
        }
    }
}

/// `: did you mean 'a' or 'b'?`, or nothing without suggestions.
pub fn did_you_mean(nearest: &[String]) -> String {
    match nearest {
        [] => String::new(),
        [one] => format!("; did you mean '{one}'?"),
        [init @ .., last] => format!(
            "; did you mean {} or '{last}'?",
            init.iter()
                .map(|n| format!("'{n}'"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The message of [`Error::NotInvertible`]; `pinv` names the way to ask for the pseudo-inverse
/// (the command line names its flag).
pub fn not_invertible_message(
    joints: usize,
    task: &str,
    components: usize,
    condition: f64,
    pinv: &str,
) -> String {
    if joints != components {
        format!(
            "cannot invert J^T: the robot has {joints} joints but its task space {task} has \
             {components} components, so J^T is {joints} x {components}; give the robot a \
             `task_space` of {joints} components, or {pinv} for the least-squares / \
             minimum-norm wrench"
        )
    } else {
        let cond = if condition.is_finite() {
            format!("{condition:.3e}")
        } else {
            "infinite".to_string()
        };
        format!(
            "the Jacobian is singular at this configuration (condition number {cond}): the joint \
             torques do not determine the wrench; move away from the singularity, or {pinv} \
             for the minimum-norm wrench"
        )
    }
}

/// Names for a message: all of them when few, else the first eight and how many more, so
/// that a file with thousands of links still gives a short line.
pub fn name_list<S: AsRef<str>>(names: &[S]) -> String {
    const SHOWN: usize = 8;
    let mut out: Vec<&str> = names.iter().take(SHOWN).map(AsRef::as_ref).collect();
    let more = names.len().saturating_sub(SHOWN);
    let tail = format!("and {more} more");
    if more > 0 {
        out.push(&tail);
    }
    out.join(", ")
}

/// A short, stable description of an I/O failure (no paths, no OS error numbers).
pub fn describe_io(e: &std::io::Error) -> String {
    match e.kind() {
        std::io::ErrorKind::NotFound => "no such file".into(),
        std::io::ErrorKind::PermissionDenied => "permission denied".into(),
        _ => e.to_string(),
    }
}
