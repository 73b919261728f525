//! The floor for the sweep benchmark: writes the same rows and columns of f64 as a
//! planar-3r pose sweep (x, q1..q3, tau1..tau3, g1..g3) with the same number formatter and
//! writer, and does nothing else. Usage: `floor N > out.csv` (see scripts/bench.sh).

use std::io::Write;

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let stdout = std::io::stdout().lock();
    let mut out = std::io::BufWriter::with_capacity(1 << 16, stdout);
    let mut buf = ryu::Buffer::new();
    let _ = writeln!(out, "x,q1,q2,q3,tau1,tau2,tau3,g1,g2,g3");
    for i in 0..n {
        // Values of the same magnitudes and digit counts as a real sweep's: full-precision
        // angles and torques, zero gravity torques (the arm is horizontal).
        let x = 0.2 + 0.9 * i as f64 / (n - 1).max(1) as f64;
        let a = 90.0 * (1.0 - x / 1.2).sqrt();
        let row = [x, a, -2.0 * a, a, 10.0 * x, 5.0 * x + 0.5, 1.0, 0.0, 0.0, 0.0];
        for (k, v) in row.iter().enumerate() {
            if k > 0 {
                let _ = out.write_all(b",");
            }
            let _ = out.write_all(buf.format(*v).as_bytes());
        }
        let _ = out.write_all(b"\n");
    }
    let _ = out.flush();
}
