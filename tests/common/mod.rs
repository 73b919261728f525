//! Helpers shared by the tests that run the binary: run a command line, read its JSON.

#![allow(dead_code, clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use assert_cmd::Command;
use statics::algo::torques::{joint_torques, wrench_from_torques, Load};
use statics::algo::{fk::forward_kinematics, jacobian::tool_jacobian, linalg::condition_number};
use statics::model::{Frame, Robot, Workspace};

/// What a run of the binary gave.
pub struct Out {
    pub code: i32,
    pub stdout: String,
    pub stderr: String,
}

pub fn run(args: &[&str]) -> Out {
    let out = Command::cargo_bin("statics")
        .unwrap()
        .args(args)
        .output()
        .unwrap();
    Out {
        code: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8(out.stdout).unwrap(),
        stderr: String::from_utf8(out.stderr).unwrap(),
    }
}

/// The words of a command line without quoting (every argument free of spaces).
pub fn line(cmd: &str) -> Vec<&str> {
    cmd.split_whitespace().collect()
}

pub fn run_line(cmd: &str) -> Out {
    run(&line(cmd))
}

/// The peak resident memory (kB) of the binary run with `args` under `/usr/bin/time`
/// (stdout discarded), and whether it succeeded, with its stderr; `None` where the machine
/// has no `/usr/bin/time`.
pub fn peak_kb(args: &[&std::ffi::OsStr]) -> Option<(f64, bool, String)> {
    if !std::path::Path::new("/usr/bin/time").exists() {
        eprintln!("no /usr/bin/time: skipped");
        return None;
    }
    let out = std::process::Command::new("/usr/bin/time")
        .args(["-f", "%M"])
        .arg(assert_cmd::cargo::cargo_bin("statics"))
        .args(args)
        .stdout(std::process::Stdio::null())
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    let kb = stderr.trim().lines().last().unwrap().parse().unwrap();
    Some((kb, out.status.success(), stderr))
}

/// Runs a command that must succeed and parses its stdout as JSON.
pub fn json(args: &[&str]) -> serde_json::Value {
    let out = run(args);
    assert_eq!(out.code, 0, "{args:?}: {}", out.stderr);
    serde_json::from_str(&out.stdout).unwrap()
}

pub fn json_line(cmd: &str) -> serde_json::Value {
    json(&line(cmd))
}

/// A numeric field of a JSON object.
pub fn field(v: &serde_json::Value, name: &str) -> f64 {
    v[name]
        .as_f64()
        .unwrap_or_else(|| panic!("no numeric field {name} in {v}"))
}

/// A small deterministic generator (xorshift64*), so failures reproduce.
pub struct Rng(pub u64);

impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }

    /// A configuration inside the joint limits (or +-3.1 rad / [0, 1] m where none are given).
    pub fn q(&mut self, robot: &statics::model::Robot) -> Vec<f64> {
        robot
            .joints
            .iter()
            .map(|j| {
                let (lo, hi) = j.limits.unwrap_or(match j.kind {
                    statics::model::JointKind::Revolute => (-3.1, 3.1),
                    statics::model::JointKind::Prismatic => (0.0, 1.0),
                });
                self.range(lo, hi)
            })
            .collect()
    }
}

struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Torques, Jacobian and wrench of two descriptions of one arm agree to 1e-9 at 30 random
/// configurations, in world and tool frames.
pub fn assert_same_arm(a: &Robot, b: &Robot, seed: u64) {
    assert_eq!(a.dof(), b.dof());
    assert_eq!(a.task_space, b.task_space);
    let (mut wa, mut wb) = (Workspace::new(a), Workspace::new(b));
    let mut rng = XorShift(seed);
    let mut checked = 0;
    while checked < 30 {
        let q: Vec<f64> = (0..a.dof()).map(|_| -3.0 + 6.0 * rng.next()).collect();
        let wrench: Vec<f64> = (0..a.task_space.len())
            .map(|_| -20.0 + 40.0 * rng.next())
            .collect();
        for frame in [Frame::World, Frame::Tool] {
            let ta = joint_torques(a, &mut wa, &q, &wrench, frame, Load::default())
                .unwrap()
                .clone();
            let tb = joint_torques(b, &mut wb, &q, &wrench, frame, Load::default())
                .unwrap()
                .clone();
            assert!((&ta - &tb).amax() < 1e-9, "{} {frame} tau: {ta} vs {tb}", a.name);
            forward_kinematics(a, &mut wa, &q).unwrap();
            forward_kinematics(b, &mut wb, &q).unwrap();
            tool_jacobian(a, &mut wa, frame);
            tool_jacobian(b, &mut wb, frame);
            assert!(
                (&wa.task_jacobian - &wb.task_jacobian).amax() < 1e-9,
                "{} {frame} J",
                a.name
            );
            if a.dof() == a.task_space.len() && condition_number(&wa.task_jacobian) < 1e4 {
                let fa = wrench_from_torques(
                    a,
                    &mut wa,
                    &q,
                    ta.as_slice(),
                    frame,
                    Load::default(),
                    statics::Inversion::Exact,
                )
                .unwrap();
                let fb = wrench_from_torques(
                    b,
                    &mut wb,
                    &q,
                    ta.as_slice(),
                    frame,
                    Load::default(),
                    statics::Inversion::Exact,
                )
                .unwrap();
                assert!((&fa.x - &fb.x).amax() < 1e-9, "{} {frame} wrench", a.name);
            }
        }
        checked += 1;
    }
}
