//! The library's error type: every failure a user can cause, with the offending value.

use thiserror::Error;

pub type Result<T, E = Error> = std::result::Result<T, E>;

#[derive(Debug, Error)]
pub enum Error {
    /// A robot description that parses but does not describe a valid robot.
    #[error("{source_name}: {message}")]
    Model { source_name: String, message: String },

    /// A description file that cannot be read or parsed; `location` is `file:line:column`.
    #[error("{location}: {message}")]
    Parse { location: String, message: String },

    #[error("cannot read {path}: {reason}")]
    Io { path: String, reason: String },

    #[error("cannot write {path}: {reason}")]
    Write { path: String, reason: String },

    #[error("no built-in robot or file named '{name}' (built-in robots: {builtins})")]
    UnknownRobot { name: String, builtins: String },

    /// A value that does not fit the robot or the command.
    #[error("{0}")]
    Input(String),

    /// Inverse kinematics found no joint values for the pose.
    #[error("{0}")]
    NoSolution(String),

    /// Batch mode: some rows could not be computed (each is reported with its line).
    #[error("{failed} of {total} rows could not be computed (their `error` cells say why)")]
    RowsFailed { failed: u64, total: u64 },

    /// The user stopped the run (Ctrl-C); no output file was replaced.
    #[error("interrupted{}", what.as_ref().map_or(String::new(), |w| format!("; {w} was left as it was")))]
    Interrupted { what: Option<String> },

    /// `J^T F = tau` has no unique answer: J^T is not square, or singular here.
    #[error("{}", not_invertible_message(*joints, task, *components, *condition))]
    NotInvertible {
        joints: usize,
        task: String,
        components: usize,
        condition: f64,
    },
}

impl Error {
    pub fn input(message: impl Into<String>) -> Error {
        Error::Input(message.into())
    }
}

fn not_invertible_message(joints: usize, task: &str, components: usize, condition: f64) -> String {
    if joints != components {
        format!(
            "cannot invert J^T: the robot has {joints} joints but its task space {task} has \
             {components} components, so J^T is {joints} x {components}; give the robot a \
             `task_space` of {joints} components, or pass --pinv for the least-squares / \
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
             torques do not determine the wrench; move away from the singularity, or pass --pinv \
             for the minimum-norm wrench"
        )
    }
}
