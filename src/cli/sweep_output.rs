//! Where a sweep's rows go: stdout or a file replaced only when the whole sweep succeeds,
//! an SVG plot beside it, a progress bar on a terminal, and Ctrl-C wired to the sweep's stop
//! flag.

use super::{warn, FormatArg, Result};
use statics::report::atomic::{AtomicFile, BUFFER_BYTES};
use statics::report::{Format, RowFormat, RowWriter};
use statics::sweep::{End, Sample, Sweep};
use statics::Error;
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};

/// The format asked for, else the one the -o file's extension names, else a table.
pub fn format_for(format: Option<FormatArg>, out: Option<&std::path::Path>) -> Format {
    format.map_or_else(
        || out.and_then(Format::from_extension).unwrap_or(Format::Table),
        Format::from,
    )
}

/// Refuses, before anything runs, an output whose extension says another format than the
/// one written, and the same file named twice.
fn check_paths(out: Option<&Path>, plot: Option<&Path>, format: Option<FormatArg>) -> Result<()> {
    if let Some(o) = out {
        let ext = o
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        let written = format_for(format, out);
        let fits = match ext.as_deref() {
            None => true,
            Some("csv") => written == Format::Csv,
            Some("json") => written == Format::Json,
            Some("txt" | "md") => written == Format::Table,
            Some(_) => false,
        };
        if !fits {
            return Err(Error::input(format!(
                "-o {}: the extension does not match the {} that would be written; use .csv, .json, or .txt/.md \
                 for a table (or no extension)",
                o.display(),
                match written {
                    Format::Csv => "CSV",
                    Format::Json => "JSON",
                    Format::Table => "table",
                }
            ))
            .into());
        }
    }
    if let Some(p) = plot {
        super::svg_file::check(p)?;
    }
    if let (Some(o), Some(p)) = (out, plot) {
        if same_file(o, p) {
            return Err(Error::input(format!("-o and --plot name the same file, {}", o.display())).into());
        }
    }
    Ok(())
}

/// True when two paths name one file (after resolving links), or are the same text.
pub fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    }
}

fn progress_bar(count: u64) -> Option<indicatif::ProgressBar> {
    (std::io::stderr().is_terminal() && count >= 200_000).then(|| {
        let bar = indicatif::ProgressBar::new(count);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    })
}

/// Ctrl-C stops a sweep within a point, so that the temporary files are removed and no
/// output file is replaced by a partial one.
static INTERRUPTED: AtomicBool = AtomicBool::new(false);

/// The flag the signal handler raises, for searches that should give up when it is
/// (`IkOptions::cancel`).
pub fn stop_flag() -> &'static AtomicBool {
    &INTERRUPTED
}

/// True once the user has interrupted the run (SIGINT, SIGTERM or SIGHUP during a sweep).
pub fn interrupted() -> bool {
    INTERRUPTED.load(Ordering::Relaxed)
}

/// Runs `sweep`, writing its rows to `out` (or stdout) and its plot to `plot`; files are
/// replaced only when the whole sweep succeeds.
pub fn write(
    sweep: &Sweep,
    out: Option<&std::path::Path>,
    plot_path: Option<&std::path::Path>,
    format: Option<FormatArg>,
    precision: u8,
    limits: bool,
) -> Result<String> {
    check_paths(out, plot_path, format)?;
    let file = out.map(AtomicFile::create).transpose()?;
    let plot_file = plot_path.map(AtomicFile::create).transpose()?;
    let sink: Box<dyn Write> = match &file {
        Some(f) => Box::new(f.writer()?),
        None => Box::new(std::io::BufWriter::with_capacity(
            BUFFER_BYTES,
            std::io::stdout().lock(),
        )),
    };
    let shown = out.map_or("stdout".into(), |p| p.display().to_string());
    let io_err = |e: std::io::Error| Error::write(shown.clone(), e);
    let row_format = RowFormat::new(format_for(format, out), sweep.columns(), usize::from(precision))
        .with_integers(&["limiting_joint"]);
    let mut writer = RowWriter::new(sink, row_format.clone()).map_err(io_err)?;
    let mut plot = plot_path.map(|_| {
        let p = sweep.plot();
        if limits {
            p.with_limits(sweep.limit_lines())
        } else {
            p
        }
    });
    let progress = progress_bar(sweep.range.count);
    if file.is_some() || plot_file.is_some() {
        // Best effort: without a handler, SIGINT still leaves the target files untouched.
        let _ = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed));
    }
    let count = sweep.range.count;
    let stride = plot.as_ref().map_or(0, |p| p.stride());
    let summary = sweep.run(&row_format, stride, &INTERRUPTED, |block| {
        writer.rows_formatted(&block.bytes, block.rows).map_err(io_err)?;
        if let Some(p) = &mut plot {
            for s in block.samples.drain(..) {
                match s {
                    Sample::Point(i, x, ys) => p.add(i, i + 1 == count, x, &ys),
                    Sample::Gap => p.gap(),
                }
            }
        }
        if let Some(bar) = &progress {
            bar.set_position(block.done);
        }
        Ok(())
    })?;
    match summary.end {
        End::Complete => {}
        End::Failed(why) => {
            writer.finish().map_err(io_err)?;
            return Err(Error::input(format!("--strict: {why}")).into());
        }
        End::Interrupted => {
            let what: Vec<String> = out
                .iter()
                .chain(plot_path.iter())
                .map(|p| p.display().to_string())
                .collect();
            return Err(super::Failure::Interrupted {
                what: (!what.is_empty()).then(|| what.join(" and ")),
            });
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    drop(writer.finish().map_err(io_err)?);
    for w in summary.warnings(sweep) {
        warn(&w);
    }
    if summary.tally.written == 0 {
        // Nothing computed: the targets keep what they held (the temporaries are dropped).
        return Err(Error::NoSolution(format!(
            "no point of the sweep could be computed ({} of {} skipped)",
            summary.tally.skipped, count
        ))
        .into());
    }
    if let (Some(p), Some(target), Some(path)) = (&plot, plot_file, plot_path) {
        let bytes = super::svg_file::bytes(path, p.render()?)?;
        let mut w = target.writer()?;
        w.write_all(&bytes)
            .and_then(|()| w.flush())
            .map_err(|e| Error::write(path.display().to_string(), e))?;
        drop(w);
        target.commit()?;
    }
    if let Some(file) = file {
        file.commit()?;
    }
    Ok(String::new())
}
