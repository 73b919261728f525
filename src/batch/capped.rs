//! The reader under the CSV parser: a cap on the length of one record, and the file's line
//! at any byte it has passed.

use std::io::Read;

/// Longest input record accepted (a line, or several where a quoted field holds line
/// breaks): far beyond any row of numbers, small enough that a file without line breaks or
/// with a runaway quote is refused long before it fills memory.
pub const MAX_LINE_BYTES: usize = 1 << 20;

/// The reader under the CSV parser: it fails once the record being read grows past `max`
/// bytes, and knows the file's line at any byte offset it has passed (the CSV parser's own
/// line count skips blank lines).
pub(super) struct Capped<R> {
    inner: R,
    max: u64,
    /// Bytes read so far.
    pub(super) offset: u64,
    /// Where the record being read starts.
    pub(super) record_start: u64,
    /// Offsets of the line breaks read but not yet passed by [`Capped::line_at`].
    breaks: std::collections::VecDeque<u64>,
    /// Line breaks before the last offset asked about.
    lines_passed: u64,
}

impl<R: Read> Capped<R> {
    pub(super) fn new(inner: R, max: usize) -> Capped<R> {
        Capped {
            inner,
            max: max as u64,
            offset: 0,
            record_start: 0,
            breaks: std::collections::VecDeque::new(),
            lines_passed: 0,
        }
    }

    /// The 1-based line of byte `at`; offsets must be asked in increasing order.
    pub(super) fn line_at(&mut self, at: u64) -> u64 {
        while self.breaks.front().is_some_and(|b| *b < at) {
            self.breaks.pop_front();
            self.lines_passed += 1;
        }
        self.lines_passed + 1
    }
}

impl<R: Read> Read for Capped<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        // The parser reads ahead by one buffer at most, so a record over the cap shows as
        // bytes read far past its start.
        if self.offset.saturating_sub(self.record_start) > self.max {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!(
                    "the record here is longer than {} MiB (a line without an end, or an unterminated quote): not a table of numbers",
                    self.max >> 20
                ),
            ));
        }
        let n = self.inner.read(buf)?;
        for k in memchr::memchr_iter(b'\n', &buf[..n]) {
            self.breaks.push_back(self.offset + k as u64);
        }
        self.offset += n as u64;
        Ok(n)
    }
}

/// The file's line where the record just read starts. The parser stands just past the
/// record's `\n` (or on the `\n` after its `\r`), and a quoted field may hold line breaks.
pub(super) fn record_line<R: Read>(csv_in: &mut csv::Reader<Capped<R>>, record: &csv::StringRecord) -> u64 {
    let end = csv_in.position().byte();
    // The next record starts here, for the length cap.
    csv_in.get_mut().record_start = end;
    let inside: usize = record
        .iter()
        .map(|f| memchr::memchr_iter(b'\n', f.as_bytes()).count())
        .sum();
    csv_in
        .get_mut()
        .line_at(end.saturating_sub(1))
        .saturating_sub(inside as u64)
        .max(1)
}
