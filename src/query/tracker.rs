//! Inverse kinematics along a path of poses: each solve starts from the answer before, so
//! that a sweep or a log of poses stays on one branch of the solutions.

use crate::algo::ik::{self, IkOptions, IkWorkspace};
use crate::error::Result;
use crate::model::{Robot, Workspace};
use nalgebra::Isometry3;

/// Carries the numerical solver's seed from one solve to the next. The first solve uses the
/// caller's options (their seed, else the restarts); each later one starts from the last
/// answer. Closed-form solutions need no seed and carry none. Warm solves never allocate.
#[derive(Debug, Clone, Default)]
pub struct SeedTracker {
    opts: Option<IkOptions>,
}

/// Same solver settings, whatever the seed.
fn same_settings(a: &IkOptions, b: &IkOptions) -> bool {
    a.elbow == b.elbow
        && a.tolerance == b.tolerance
        && a.max_iterations == b.max_iterations
        && a.restarts == b.restarts
}

impl SeedTracker {
    /// A tracker with nothing carried yet.
    pub fn new() -> SeedTracker {
        SeedTracker::default()
    }

    /// Forgets the carried seed: the next solve starts from the caller's options.
    pub fn reset(&mut self) {
        self.opts = None;
    }

    /// Carries `seed` as if the last solve under `opts` had ended there (`None`: forgets,
    /// as [`SeedTracker::reset`]). A path cut into pieces continues piece by piece.
    pub fn continue_from(&mut self, opts: &IkOptions, seed: Option<&[f64]>) {
        self.opts = seed.map(|s| IkOptions {
            seed: Some(s.to_vec()),
            strategy: ik::Strategy::Continue,
            ..opts.clone()
        });
    }

    /// The seed the next solve will start from, if any.
    pub fn seed(&self) -> Option<&[f64]> {
        self.opts.as_ref().and_then(|o| o.seed.as_deref())
    }

    /// Solves `target` into `q` (see [`ik::solve`]), starting from the carried seed where
    /// there is one, and carries the answer.
    ///
    /// ```
    /// use statics::algo::ik::IkWorkspace;
    /// use statics::query::SeedTracker;
    /// use statics::{builtin, forward_kinematics, IkOptions, Workspace};
    /// let robot = builtin::load("puma560")?;
    /// let (mut ws, mut iws) = (Workspace::new(&robot), IkWorkspace::new(&robot));
    /// let mut tracker = SeedTracker::new();
    /// let mut q = [0.0; 6];
    /// for k in 0..3 {
    ///     let target = *forward_kinematics(&robot, &mut ws, &[0.1 * k as f64, 0.5, -1.2, 0.3, 0.4, 0.2])?;
    ///     tracker.solve(&robot, &mut ws, &mut iws, &target, &IkOptions::default(), &mut q)?;
    ///     // Each answer seeds the next solve.
    ///     assert_eq!(tracker.seed(), Some(&q[..]));
    /// }
    /// # Ok::<(), statics::Error>(())
    /// ```
    pub fn solve(
        &mut self,
        robot: &Robot,
        ws: &mut Workspace,
        iws: &mut IkWorkspace,
        target: &Isometry3<f64>,
        opts: &IkOptions,
        q: &mut [f64],
    ) -> Result<()> {
        if iws.branch_fixed() {
            // Nothing to carry: the planar closed form's branch is chosen, not found.
            return ik::solve(robot, ws, iws, target, opts, q);
        }
        if self.opts.as_ref().is_some_and(|o| !same_settings(o, opts)) {
            self.opts = None;
        }
        let o = self.opts.get_or_insert_with(|| opts.clone());
        ik::solve(robot, ws, iws, target, o, q)?;
        match &mut o.seed {
            Some(seed) => seed.copy_from_slice(q),
            None => o.seed = Some(q.to_vec()),
        }
        // From here on each solve continues from the last answer.
        o.strategy = ik::Strategy::Continue;
        Ok(())
    }
}
