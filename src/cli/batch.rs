//! Batch mode on the command line (`--input FILE` or `--input -`): opens the input, streams
//! the library's batch rows to stdout and turns its summary into an exit status.

use super::{warn, JointArgs, Result};
use statics::batch::{Batch, Job, OnRowError, Output};
use statics::model::Robot;
use statics::report::Format;
use statics::Error;
use std::io::Read;

/// Stop at the first bad row with `--strict`.
pub fn on_error(strict: bool) -> OnRowError {
    if strict {
        OnRowError::Stop
    } else {
        OnRowError::Continue
    }
}

/// Batch mode for a command with the shared joint arguments: their --q or --pose (if any)
/// applies to rows without joint columns, and their IK settings to pose rows.
pub fn run_with(
    robot: &Robot,
    job: Job,
    input: &str,
    joints: &JointArgs,
    output: &super::OutputArgs,
    strict: bool,
) -> Result<String> {
    let batch = Batch {
        robot,
        job,
        unit: joints.ik.unit(),
        ik: joints.ik.options(robot)?,
        fixed: joints.fixed(robot)?,
        on_error: on_error(strict),
        delimiter: joints.delimiter,
        explain: super::failure::explain,
    };
    run(&batch, input, output.batch_format())
}

/// Runs `batch` over `input` (a path, or `-` for stdin). Ok when every row succeeded; exit 3
/// when some did not; with `--strict`, the first bad row is an error (exit 1).
pub fn run(batch: &Batch, input: &str, format: Format) -> Result<String> {
    if format == Format::Table {
        return Err(
            Error::input("--input writes csv or json rows: add --format csv or --format json").into(),
        );
    }
    let from_stdin = input == "-";
    let source = if from_stdin {
        "stdin".to_string()
    } else {
        input.to_string()
    };
    // Read on a thread of the library's (the CSV reader buffers).
    let reader: Box<dyn Read + Send> = if from_stdin {
        Box::new(std::io::stdin())
    } else {
        Box::new(std::fs::File::open(input).map_err(|e| Error::read(input, e))?)
    };
    let out = Output {
        writer: std::io::BufWriter::with_capacity(1 << 16, std::io::stdout().lock()),
        name: "stdout",
        format,
        // Whoever feeds a pipe row by row wants each answer as soon as it exists.
        flush_each_row: from_stdin,
    };
    let summary = batch.run(reader, &source, out, &mut |m| eprintln!("error: {m}"))?;
    if let Some(stop) = summary.stopped {
        return Err(Error::input(format!("--strict: {stop}")).into());
    }
    if let Some(first) = &summary.first_over_limit {
        warn(&format!(
            "{} of {} rows need more than a joint's tau_max (first: {first})",
            summary.over_limit, summary.total
        ));
    }
    if summary.total == 0 {
        warn(&format!("{source}: no rows after the header"));
    }
    if summary.failed > 0 {
        return Err(super::Failure::RowsFailed {
            failed: summary.failed,
            total: summary.total,
        });
    }
    Ok(String::new())
}
