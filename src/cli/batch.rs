//! Batch mode on the command line (`--input FILE` or `--input -`): opens the input, streams
//! the library's batch rows to stdout and turns its summary into an exit status.

use super::{warn, JointArgs, Result};
use clap::Args;
use statics::batch::{Batch, Job, OnRowError, Output};
use statics::report::atomic::AtomicFile;
use statics::report::Format;
use statics::Error;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

/// Where batch rows go.
#[derive(Debug, Args)]
pub struct BatchOutArgs {
    /// With --input: write the rows to FILE instead of stdout; FILE is replaced only when the
    /// run ends (rows with errors included), never left half-written; .csv or .json picks the
    /// format unless --format does
    #[arg(short = 'o', long = "output", value_name = "FILE", requires = "input")]
    pub out: Option<PathBuf>,
}

impl BatchOutArgs {
    /// The rows' format: --format json or csv as given, else the -o file's extension, else CSV.
    pub fn format(&self, output: &super::OutputArgs) -> Format {
        match (
            output.format,
            self.out.as_deref().and_then(Format::from_extension),
        ) {
            (super::FormatArg::Json, _) => Format::Json,
            (super::FormatArg::Csv, _) => Format::Csv,
            (_, Some(f)) => f,
            _ => Format::Csv,
        }
    }
}

/// Refuses an output file whose extension names another format than `format`, or that is an
/// input (`inputs`).
fn check_out(out: &Path, format: Format, inputs: &[&str]) -> Result<()> {
    let fits = match Format::from_extension(out) {
        Some(f) => f == format,
        None => out.extension().is_none(),
    };
    if !fits {
        let written = if format == Format::Json { "JSON" } else { "CSV" };
        return Err(Error::input(format!(
            "-o {}: the extension does not match the {written} that would be written; use .csv or .json (or no \
             extension)",
            out.display()
        ))
        .into());
    }
    for input in inputs.iter().filter(|i| **i != "-") {
        if super::sweep_output::same_file(out, Path::new(input)) {
            return Err(Error::input(format!(
                "-o {}: that is an input of this run; an output may not replace an input",
                out.display()
            ))
            .into());
        }
    }
    Ok(())
}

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
    at: &super::at_point::AtPoint,
    job: Job,
    input: &str,
    joints: &JointArgs,
    output: &super::OutputArgs,
    strict: bool,
    out: (&BatchOutArgs, &str),
) -> Result<String> {
    let robot = &at.robot;
    // A --pose for every row places the tool point, as pose columns do.
    let fixed = match joints.q.is_none() && joints.ik.pose.is_none() {
        true => None,
        false => Some(
            statics::Evaluator::new(robot)
                .resolve(&at.joints(joints.joints(robot)?)?)?
                .q,
        ),
    };
    let batch = Batch {
        robot,
        job,
        unit: joints.ik.unit(),
        ik: joints.ik.options(robot)?,
        fixed,
        at: at.at(),
        on_error: on_error(strict),
        delimiter: joints.delimiter,
        explain: super::failure::explain,
    };
    run(&batch, input, out.0.format(output), out.0.out.as_deref(), out.1)
}

/// Runs `batch` over `input` (a path, or `-` for stdin), writing to `out` (else stdout);
/// `robot_file` may not be the output either. Ok when every row succeeded; exit 3 when some
/// did not; with `--strict`, the first bad row is an error (exit 1) and `out` is left as it was.
pub fn run(
    batch: &Batch,
    input: &str,
    format: Format,
    out: Option<&Path>,
    robot_file: &str,
) -> Result<String> {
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
    if let Some(path) = out {
        check_out(path, format, &[input, robot_file])?;
    }
    let file = out.map(AtomicFile::create).transpose()?;
    let shown = out.map_or("stdout".to_string(), |p| p.display().to_string());
    let writer: Box<dyn Write> = match &file {
        Some(f) => Box::new(f.writer()?),
        None => Box::new(std::io::BufWriter::with_capacity(
            1 << 16,
            std::io::stdout().lock(),
        )),
    };
    let sink = Output {
        writer,
        name: &shown,
        format,
        // Whoever feeds a pipe row by row wants each answer as soon as it exists.
        flush_each_row: from_stdin,
    };
    let summary = batch.run(reader, &source, sink, &mut |m| eprintln!("error: {m}"))?;
    // Rows that failed are answered in their error cells: the file is the run's output. A
    // stop under --strict leaves the old file as it was.
    if let (Some(f), None) = (file, &summary.stopped) {
        f.commit()?;
    }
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
