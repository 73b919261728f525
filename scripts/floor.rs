//! Floors for the benchmarks: programs that do only the unavoidable part of a statics run,
//! on every core, so that scripts/bench.sh can say how far above it statics is.
//!
//! `floor sweep N`: the rows of the planar-3r pose sweep of N points (x, q1..q3, tau1..tau3,
//! g1..g3: closed-form inverse kinematics of the 3R arm and tau = J^T F, as the figure 6.2
//! sweep), formatted with the same number formatter in chunks of 8,192 points on every
//! thread and written in order.
//!
//! `floor batch FILE N`: reads the CSV FILE with the same CSV reader, parses the N joint
//! values of each row and writes 3N numbers and an empty last cell per row (the shape of
//! `statics torques --input` rows), parsing and formatting in blocks of 1,024 rows on every
//! thread, written in order.
//!
//! Usage: `floor sweep 1000000 > out.csv`, `floor batch q.csv 6 > out.csv` (scripts/bench.sh).

use rayon::prelude::*;
use std::io::Write;

const CHUNK: u64 = 8192;
const BLOCK: usize = 1024;

fn write_row(buf: &mut ryu::Buffer, out: &mut Vec<u8>, row: &[f64]) {
    for (k, v) in row.iter().enumerate() {
        if k > 0 {
            out.push(b',');
        }
        out.extend_from_slice(buf.format_finite(*v + 0.0).as_bytes());
    }
}

/// One point of the figure 6.2 sweep: the planar 3R arm (links 0.5, 0.5, 0.1 m) with its
/// tool at (x, 0) pointing along +x, pushing with fy = 10 N.
fn sweep_row(x: f64) -> [f64; 10] {
    let (l1, l2, l3) = (0.5, 0.5, 0.1);
    let (wx, wy) = (x - l3, 0.0f64);
    let c2 = ((wx * wx + wy * wy - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let q2 = -c2.acos();
    let q1 = wy.atan2(wx) - (l2 * q2.sin()).atan2(l1 + l2 * c2);
    let q3 = -q1 - q2;
    // tau = J^T F with F = (0, 10) at the tool point: tau_i = 10 (x_tool - x_joint_i).
    let x1 = 0.0;
    let x2 = l1 * q1.cos();
    let x3 = x2 + l2 * (q1 + q2).cos();
    let f = 10.0;
    let d = 180.0 / std::f64::consts::PI;
    [
        x,
        q1 * d,
        q2 * d,
        q3 * d,
        f * (x - x1),
        f * (x - x2),
        f * (x - x3),
        0.0,
        0.0,
        0.0,
    ]
}

fn sweep(n: u64, out: &mut impl Write) -> std::io::Result<()> {
    writeln!(out, "x,q1,q2,q3,tau1,tau2,tau3,g1,g2,g3")?;
    let chunks: Vec<u64> = (0..n.div_ceil(CHUNK)).collect();
    let slots = 2 * rayon::current_num_threads();
    for round in chunks.chunks(slots) {
        let blocks: Vec<Vec<u8>> = round
            .par_iter()
            .map(|c| {
                let mut buf = ryu::Buffer::new();
                let mut bytes = Vec::with_capacity(CHUNK as usize * 200);
                for i in c * CHUNK..((c + 1) * CHUNK).min(n) {
                    let x = 0.2 + 0.9 * i as f64 / (n - 1).max(1) as f64;
                    write_row(&mut buf, &mut bytes, &sweep_row(x));
                    bytes.push(b'\n');
                }
                bytes
            })
            .collect();
        for b in &blocks {
            out.write_all(b)?;
        }
    }
    Ok(())
}

fn batch(path: &str, joints: usize, out: &mut impl Write) -> Result<(), Box<dyn std::error::Error>> {
    let mut reader = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .flexible(true)
        .buffer_capacity(1 << 16)
        .from_path(path)?;
    reader.headers()?;
    let names: Vec<String> = (1..=3 * joints).map(|i| format!("v{i}")).collect();
    writeln!(out, "{},error", names.join(","))?;
    // Blocks of records go round: reader -> worker -> writer -> reader, their buffers reused.
    let blocks = 4 * rayon::current_num_threads();
    let (to_reader, free) = std::sync::mpsc::sync_channel::<Vec<csv::StringRecord>>(blocks);
    for _ in 0..blocks {
        to_reader.send(Vec::new())?;
    }
    enum Event {
        Read(Vec<csv::StringRecord>, usize),
        Done(u64, Vec<u8>, Vec<csv::StringRecord>),
        End,
    }
    let (events_tx, events) = std::sync::mpsc::channel::<Event>();
    let reader_tx = events_tx.clone();
    std::thread::spawn(move || {
        while let Ok(mut block) = free.recv() {
            let mut used = 0;
            while used < BLOCK {
                if block.len() == used {
                    block.push(csv::StringRecord::new());
                }
                if !reader.read_record(&mut block[used]).unwrap_or(false) {
                    break;
                }
                used += 1;
            }
            let last = used < BLOCK;
            if used > 0 && reader_tx.send(Event::Read(block, used)).is_err() {
                return;
            }
            if last {
                let _ = reader_tx.send(Event::End);
                return;
            }
        }
    });
    let mut waiting = std::collections::BTreeMap::new();
    let (mut sent, mut written, mut end) = (0u64, 0u64, false);
    rayon::in_place_scope(|scope| -> std::io::Result<()> {
        while !end || written < sent {
            match events.recv() {
                Ok(Event::Read(block, used)) => {
                    let (tx, seq) = (events_tx.clone(), sent);
                    sent += 1;
                    scope.spawn(move |_| {
                        let mut buf = ryu::Buffer::new();
                        let mut row = vec![0.0; 3 * joints];
                        let mut bytes = Vec::with_capacity(used * 300);
                        for record in &block[..used] {
                            for j in 0..joints {
                                let q: f64 = record.get(j).and_then(|t| t.parse().ok()).unwrap_or(0.0);
                                // Three numbers per joint, with a torque's many digits.
                                row[j] = q;
                                row[joints + j] = q * 0.12345678901234567;
                                row[2 * joints + j] = q * 0.7654321098765432;
                            }
                            write_row(&mut buf, &mut bytes, &row);
                            bytes.extend_from_slice(b",\n");
                        }
                        let _ = tx.send(Event::Done(seq, bytes, block));
                    });
                }
                Ok(Event::Done(seq, bytes, block)) => {
                    waiting.insert(seq, (bytes, block));
                }
                Ok(Event::End) => end = true,
                Err(_) => break,
            }
            while let Some((bytes, block)) = waiting.remove(&written) {
                out.write_all(&bytes)?;
                written += 1;
                let _ = to_reader.send(block);
            }
        }
        Ok(())
    })?;
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let stdout = std::io::stdout().lock();
    let mut out = std::io::BufWriter::with_capacity(1 << 16, stdout);
    let result: Result<(), Box<dyn std::error::Error>> = match args.get(1).map(String::as_str) {
        Some("sweep") => {
            let n = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1_000_000);
            sweep(n, &mut out).map_err(Into::into)
        }
        Some("batch") => match (args.get(2), args.get(3).and_then(|a| a.parse().ok())) {
            (Some(path), Some(joints)) => batch(path, joints, &mut out),
            _ => Err("usage: floor batch FILE JOINTS".into()),
        },
        _ => Err("usage: floor sweep N | floor batch FILE JOINTS".into()),
    };
    if let Err(e) = result.and_then(|()| out.flush().map_err(Into::into)) {
        eprintln!("floor: {e}");
        std::process::exit(1);
    }
}
