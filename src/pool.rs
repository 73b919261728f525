//! Waiting for results of jobs on the rayon pool without stalling it.

use std::sync::mpsc::{Receiver, TryRecvError};
use std::time::Duration;

/// The next message of `rx`, or `None` once every sender is gone. Called on a thread of a
/// rayon pool (a caller's own parallel loop, or a pool of one thread), it runs pool jobs
/// while it waits: the job that would send the message may be queued behind this very
/// thread, and a blocking wait would never end.
pub(crate) fn recv_helping<T>(rx: &Receiver<T>) -> Option<T> {
    if rayon::current_thread_index().is_none() {
        return rx.recv().ok();
    }
    loop {
        match rx.try_recv() {
            Ok(v) => return Some(v),
            Err(TryRecvError::Disconnected) => return None,
            Err(TryRecvError::Empty) => {
                if rayon::yield_now() != Some(rayon::Yield::Executed) {
                    // Nothing to run here: the message comes from elsewhere (another
                    // worker, the batch reader).
                    std::thread::sleep(Duration::from_micros(50));
                }
            }
        }
    }
}
