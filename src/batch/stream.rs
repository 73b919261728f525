//! The batch engine's pipeline: a thread reads records into blocks, the calling thread
//! hands each block to the worker pool and writes the answered blocks in input order. A
//! block ends at [`BLOCK_ROWS`] rows, when [`BLOCK_WAIT`] has passed since its first, or as
//! soon as the rows read are all that has arrived (so a pipe fed row by row is answered row
//! by row). At most [`IN_FLIGHT_PER_THREAD`] blocks per worker exist at once, their record
//! buffers going back to the reader for reuse, so memory stays flat however long the input.

use super::capped::{record_line, Capped};
use super::rows::unreadable;
use super::{Batch, OnRowError, Summary};
use crate::error::Error;
use crate::output::{Cell, RowFormat, RowWriter};
use crate::query::Evaluator;
use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::sync::mpsc;
use std::time::{Duration, Instant};

/// Rows per block: enough to share out, few enough to answer promptly.
const BLOCK_ROWS: usize = 1024;

/// The longest a block waits for more rows once its first has arrived.
const BLOCK_WAIT: Duration = Duration::from_millis(2);

/// Blocks being read, answered or waiting to be written, per worker thread.
const IN_FLIGHT_PER_THREAD: usize = 4;

/// What the pipeline needs to know of the table.
pub(super) struct Shape<'l> {
    pub(super) layout: &'l super::columns::Layout,
    /// Fields in the header.
    pub(super) fields: usize,
    /// Result columns.
    pub(super) results: usize,
    /// Cells of a row before its error cell, all empty in an unreadable row.
    pub(super) empty_row: usize,
}

/// Why the pipeline stopped short.
pub(super) enum Failure {
    /// Writing the output failed.
    Write(std::io::Error),
    /// The input ended in an error (a read failure, a record over the length cap).
    Input(Error),
}

/// Where a record of a block came from, or why it could not be read.
enum Source {
    Row { line: u64 },
    Unreadable { line: u64, why: String, fatal: bool },
}

/// Records read in a row and, once answered, their rows. Every buffer is kept from block
/// to block (the block goes back to the reader once written); the first `sources.len()`
/// records are this block's.
#[derive(Default)]
struct Records {
    records: Vec<csv::StringRecord>,
    sources: Vec<Source>,
    answered: Block,
}

/// How an answered row ends.
enum Outcome {
    Fine,
    /// Answered, with a joint past its `tau_max`.
    Over(String),
    /// Written with its error cell.
    Failed(String),
    /// The input ends here with this error; nothing is written for it.
    Fatal(String),
}

struct Answered {
    /// Where the row's bytes end in the block.
    end: usize,
    line: u64,
    outcome: Outcome,
}

/// A block of rows, formatted.
#[derive(Default)]
struct Block {
    bytes: Vec<u8>,
    rows: Vec<Answered>,
}

/// What the calling thread hears.
enum Event {
    /// Records to answer.
    Read(Records),
    /// The input is done (its end, or a fatal error already in the last block).
    End,
    /// Block number `.0`, answered.
    Answered(u64, Records),
}

/// Reads records into blocks, taking an empty block from `free` for each, until the input
/// ends or the calling thread is gone.
fn read_records<R: Read>(
    mut csv_in: csv::Reader<Capped<R>>,
    free: mpsc::Receiver<Records>,
    events: mpsc::Sender<Event>,
) {
    let mut done = false;
    while !done {
        let Ok(mut block) = free.recv() else {
            return;
        };
        block.sources.clear();
        let started = Instant::now();
        loop {
            let k = block.sources.len();
            if block.records.len() == k {
                block.records.push(csv::StringRecord::new());
            }
            let next = csv_in.position().byte();
            let source = match csv_in.read_record(&mut block.records[k]) {
                Ok(false) => {
                    done = true;
                    break;
                }
                Ok(true) => Source::Row {
                    line: record_line(&mut csv_in, &block.records[k]),
                },
                Err(e) => {
                    // The record after `next`: past the terminator of the one before.
                    let line = csv_in.get_mut().line_at(next + 1);
                    let (why, fatal) = unreadable(&e);
                    done = fatal;
                    Source::Unreadable { line, why, fatal }
                }
            };
            block.sources.push(source);
            // Nothing more has arrived when the parser has used every byte read (or all but
            // the `\n` of a `\r\n`): the next record may be a long wait.
            let unread = csv_in.get_ref().offset.saturating_sub(csv_in.position().byte());
            if done || unread <= 1 || block.sources.len() >= BLOCK_ROWS || started.elapsed() >= BLOCK_WAIT {
                break;
            }
        }
        if !block.sources.is_empty() && events.send(Event::Read(block)).is_err() {
            return;
        }
    }
    let _ = events.send(Event::End);
}

impl Batch<'_> {
    /// Answers and formats one block of records.
    fn answer_block(&self, eval: &mut Evaluator, shape: &Shape, format: &RowFormat, read: &mut Records) {
        let mut numbers = ryu::Buffer::new();
        let Block { bytes, rows } = &mut read.answered;
        bytes.clear();
        rows.clear();
        let mut s = super::torque_rows::Scratch::default();
        for (source, record) in read.sources.iter().zip(&read.records) {
            let (line, written, outcome) = match source {
                &Source::Row { line } => {
                    match self.row(eval, shape.layout, record, shape.fields, shape.results, &mut s) {
                        Ok(Some(why)) => (line, true, Outcome::Over(why)),
                        Ok(None) => (line, true, Outcome::Fine),
                        Err(why) => {
                            s.cells.push(Cell::Text(format!("line {line}: {why}")));
                            (line, true, Outcome::Failed(why))
                        }
                    }
                }
                Source::Unreadable {
                    line,
                    why,
                    fatal: false,
                } => {
                    // The row still appears, with only its error.
                    s.cells.clear();
                    s.cells.resize(shape.empty_row, Cell::Empty);
                    s.cells.push(Cell::Text(format!("line {line}: {why}")));
                    (*line, true, Outcome::Failed(why.clone()))
                }
                Source::Unreadable {
                    line,
                    why,
                    fatal: true,
                } => (*line, false, Outcome::Fatal(why.clone())),
            };
            if written {
                format.write_cells(&mut numbers, bytes, &s.cells);
            }
            rows.push(Answered {
                end: bytes.len(),
                line,
                outcome,
            });
        }
    }

    /// Writes an answered block in order, keeping the summary; `Ok(false)` when the run
    /// stops here ([`OnRowError::Stop`]).
    fn write_block<W: Write>(
        &self,
        block: &Block,
        source: &str,
        sink: &mut RowWriter<W>,
        summary: &mut Summary,
        diagnostic: &mut dyn FnMut(&str),
    ) -> Result<bool, Failure> {
        let stop = self.on_error == OnRowError::Stop;
        // The bytes of the rows before the current one.
        let mut before = 0;
        for (k, row) in block.rows.iter().enumerate() {
            summary.total += 1;
            let message = |why: &str| format!("{source}:{}: {why}", row.line);
            let ending = match &row.outcome {
                Outcome::Fine => None,
                Outcome::Over(why) if stop => Some(Err(message(why))),
                Outcome::Over(why) => {
                    summary.over_limit += 1;
                    summary.first_over_limit.get_or_insert_with(|| message(why));
                    None
                }
                Outcome::Failed(why) => {
                    summary.failed += 1;
                    match stop {
                        true => Some(Err(message(why))),
                        false => {
                            diagnostic(&message(why));
                            None
                        }
                    }
                }
                Outcome::Fatal(why) => {
                    summary.failed += 1;
                    Some(Ok(message(why)))
                }
            };
            if let Some(end) = ending {
                // This row is not written: the output ends with the one before.
                sink.rows_formatted(&block.bytes[..before], k as u64)
                    .map_err(Failure::Write)?;
                sink.flush().map_err(Failure::Write)?;
                return match end {
                    Err(stopped) => {
                        summary.stopped = Some(stopped);
                        Ok(false)
                    }
                    Ok(fatal) => Err(Failure::Input(Error::input(fatal))),
                };
            }
            before = row.end;
        }
        sink.rows_formatted(&block.bytes, block.rows.len() as u64)
            .map_err(Failure::Write)?;
        Ok(true)
    }
}

/// Runs the pipeline over `csv_in` (its header already read), writing to `sink`.
pub(super) fn run<R: Read + Send + 'static, W: Write>(
    batch: &Batch,
    shape: &Shape,
    csv_in: csv::Reader<Capped<R>>,
    source: &str,
    sink: &mut RowWriter<W>,
    flush_each_block: bool,
    diagnostic: &mut dyn FnMut(&str),
) -> Result<Summary, Failure> {
    let sequential = batch.sequential(shape.layout);
    let blocks = match sequential {
        true => 2,
        false => IN_FLIGHT_PER_THREAD * rayon::current_num_threads().max(1),
    };
    let (to_reader, free) = mpsc::sync_channel(blocks);
    for _ in 0..blocks {
        let _ = to_reader.send(Records::default());
    }
    let (to_caller, events) = mpsc::channel();
    let reader_events = to_caller.clone();
    // Not joined: a reader blocked on a pipe would hold up an early return; it ends when it
    // next finds no one receiving.
    std::thread::spawn(move || read_records(csv_in, free, reader_events));
    let format = sink.format().clone();
    let mut summary = Summary::default();
    // Each pose row's numerical solve starts from the row before: one evaluator, in order.
    let mut tracking = Evaluator::tracking(batch.robot);
    rayon::in_place_scope(|scope| {
        let mut waiting: BTreeMap<u64, Records> = BTreeMap::new();
        let (mut sent, mut written, mut end) = (0u64, 0u64, false);
        while !end || written < sent {
            let Some(event) = crate::pool::recv_helping(&events) else {
                break;
            };
            match event {
                Event::End => end = true,
                Event::Read(mut read) if sequential => {
                    batch.answer_block(&mut tracking, shape, &format, &mut read);
                    waiting.insert(sent, read);
                    sent += 1;
                }
                Event::Read(mut read) => {
                    let (to_caller, format, seq) = (to_caller.clone(), &format, sent);
                    scope.spawn(move |_| {
                        batch.answer_block(&mut Evaluator::new(batch.robot), shape, format, &mut read);
                        let _ = to_caller.send(Event::Answered(seq, read));
                    });
                    sent += 1;
                }
                Event::Answered(seq, read) => {
                    waiting.insert(seq, read);
                }
            }
            while let Some(read) = waiting.remove(&written) {
                written += 1;
                if !batch.write_block(&read.answered, source, sink, &mut summary, diagnostic)? {
                    return Ok(summary);
                }
                if flush_each_block {
                    sink.flush().map_err(Failure::Write)?;
                }
                let _ = to_reader.send(read);
            }
        }
        Ok(summary)
    })
}
