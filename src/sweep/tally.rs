//! What the points of a sweep came to: how many were written and skipped, and where joints
//! passed their effort limits, merged in order across chunks.

/// Counts and first occurrences over a run of points.
#[derive(Debug, Clone, Default)]
pub struct Tally {
    /// Points computed and written.
    pub written: u64,
    /// Points that could not be computed (skipped).
    pub skipped: u64,
    /// The first skipped value and why it failed.
    pub first_skip: Option<(f64, String)>,
    /// The last skipped value.
    pub last_skip: f64,
    /// Per joint: points past tau_max, and the first such value.
    pub over: Vec<(u64, f64)>,
    /// The failure that stopped a run that stops at the first one.
    pub stop: Option<String>,
}

impl Tally {
    /// An empty tally for `n` joints.
    pub fn new(n: usize) -> Tally {
        Tally {
            over: vec![(0, 0.0); n],
            ..Tally::default()
        }
    }

    pub(crate) fn skip(&mut self, v: f64, why: String) {
        self.skipped += 1;
        self.first_skip.get_or_insert((v, why));
        self.last_skip = v;
    }

    /// Adds `later`, whose points all come after this tally's, and empties it.
    pub(crate) fn merge(&mut self, later: &mut Tally) {
        self.written += later.written;
        self.skipped += later.skipped;
        if self.first_skip.is_none() {
            self.first_skip = later.first_skip.take();
        }
        if later.skipped > 0 {
            self.last_skip = later.last_skip;
        }
        for (mine, theirs) in self.over.iter_mut().zip(&later.over) {
            if mine.0 == 0 {
                mine.1 = theirs.1;
            }
            mine.0 += theirs.0;
        }
        *later = Tally::new(self.over.len());
    }
}

pub use crate::output::tidy;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merging_keeps_the_first_and_last_skips() {
        let mut a = Tally::new(1);
        a.skip(1.0, "first".into());
        let mut b = Tally::new(1);
        b.skip(2.0, "second".into());
        b.skip(3.0, "third".into());
        b.over[0] = (2, 2.5);
        a.merge(&mut b);
        assert_eq!(a.skipped, 3);
        assert_eq!(a.first_skip, Some((1.0, "first".into())));
        assert_eq!(a.last_skip, 3.0);
        assert_eq!(a.over[0], (2, 2.5));
        assert_eq!(b.skipped, 0);
        assert_eq!(tidy(1.2000000000000002), "1.2");
        assert_eq!(tidy(-0.0), "0");
    }
}
