//! The `statics` binary: parse the command line, run, map errors to exit codes.

mod cli;
mod report;

use clap::Parser;
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        // Help and version exit 0; usage errors exit 2 with clap's own "error: ..." message.
        Err(e) => e.exit(),
    };
    match cli::run(cli) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            match stdout.write_all(out.as_bytes()).and_then(|()| stdout.flush()) {
                Ok(()) => ExitCode::SUCCESS,
                // A closed pipe (`statics ... | head`) is the reader's choice, not a failure.
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
                Err(e) => {
                    eprintln!("error: cannot write the output: {e}");
                    ExitCode::FAILURE
                }
            }
        }
        Err(e) => {
            eprintln!("error: {e}");
            match e {
                // The shell's convention for a run stopped by SIGINT.
                statics::Error::Interrupted { .. } => ExitCode::from(130),
                // Batch mode: the good rows were written; some rows failed.
                statics::Error::RowsFailed { .. } => ExitCode::from(3),
                _ => ExitCode::FAILURE,
            }
        }
    }
}
