//! `--payload-com`: a payload centred off the tool point weighs as a payload at the tool
//! point of the same arm with its tool moved there (a second description, not the option),
//! in torques, sweep, batch mode, capacity and the polytope.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::run;

/// robots/ur5.yaml with its tool 0.04, -0.02, 0.1 m out in tool axes.
fn moved_tool(dir: &std::path::Path) -> String {
    let text = std::fs::read_to_string("robots/ur5.yaml").unwrap();
    let p = dir.join("ur5-moved.yaml");
    std::fs::write(&p, format!("{text}tool: {{xyz: [0.04, -0.02, 0.1]}}\n")).unwrap();
    p.to_str().unwrap().to_string()
}

fn stdout(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(out.code, 0, "{args:?}: {}", out.stderr);
    out.stdout
}

/// The g columns (CSV) of every row.
fn g_columns(csv: &str) -> Vec<Vec<f64>> {
    let mut lines = csv.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let cols: Vec<usize> = (0..head.len())
        .filter(|&i| head[i].starts_with('g') && head[i][1..].parse::<u32>().is_ok())
        .collect();
    lines
        .map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            cols.iter().map(|&i| cells[i].parse().unwrap()).collect()
        })
        .collect()
}

fn close(a: &[Vec<f64>], b: &[Vec<f64>]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        for (u, v) in x.iter().zip(y) {
            assert!((u - v).abs() < 1e-9 * (1.0 + v.abs()), "{u} vs {v}");
        }
    }
}

#[test]
fn an_offset_payload_is_a_payload_at_a_moved_tool() {
    let dir = tempfile::tempdir().unwrap();
    let moved = moved_tool(dir.path());
    let com = ["--payload", "3", "--payload-com", "0.04,-0.02,0.1"];
    let at_tool = ["--payload", "3"];
    let q = "10,-70,60,-80,-90,20";
    let with = |robot: &str, extra: &[&str], cmd: &[&str]| {
        let mut v: Vec<&str> = cmd.to_vec();
        v.extend(["--robot", robot]);
        v.extend(extra);
        stdout(&v)
    };
    // torques
    let a = with("robots/ur5.yaml", &com, &["torques", "--q", q, "--format", "csv"]);
    let b = with(&moved, &at_tool, &["torques", "--q", q, "--format", "csv"]);
    close(&g_columns(&a), &g_columns(&b));
    // sweep
    let a = with(
        "robots/ur5.yaml",
        &com,
        &["sweep", "--vary", "q2=-90:0:30", "--q", q, "--format", "csv"],
    );
    let b = with(
        &moved,
        &at_tool,
        &["sweep", "--vary", "q2=-90:0:30", "--q", q, "--format", "csv"],
    );
    close(&g_columns(&a), &g_columns(&b));
    // batch
    let input = dir.path().join("q.csv");
    std::fs::write(
        &input,
        "q1,q2,q3,q4,q5,q6\n10,-70,60,-80,-90,20\n0,-45,30,0,10,0\n",
    )
    .unwrap();
    let input = input.to_str().unwrap();
    let a = with("robots/ur5.yaml", &com, &["torques", "--input", input]);
    let b = with(&moved, &at_tool, &["torques", "--input", input]);
    close(&g_columns(&a), &g_columns(&b));
    // capacity and the polytope: at their answers, the efforts G + J^T F, with G from
    // `torques` (checked above) and J from `jacobian`, put the limiting joint at its limit.
    let json = |v: Vec<&str>| -> serde_json::Value { serde_json::from_str(&stdout(&v)).unwrap() };
    let t = json(vec![
        "torques",
        "--robot",
        "robots/ur5.yaml",
        "--q",
        q,
        "--payload",
        "3",
        "--payload-com",
        "0.04,-0.02,0.1",
        "--format",
        "json",
    ]);
    let g: Vec<f64> = (1..=6).map(|i| t[format!("g{i}")].as_f64().unwrap()).collect();
    let j = json(vec![
        "jacobian",
        "--robot",
        "robots/ur5.yaml",
        "--q",
        q,
        "--format",
        "json",
    ]);
    let jac: Vec<Vec<f64>> = j["jacobian"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect();
    let tau_max = [150.0, 150.0, 150.0, 28.0, 28.0, 28.0];
    let effort = |i: usize, f: &[f64]| g[i] + (0..f.len()).map(|r| jac[r][i] * f[r]).sum::<f64>();
    let c = json(vec![
        "capacity",
        "--robot",
        "robots/ur5.yaml",
        "--q",
        q,
        "--direction",
        "fz=-1",
        "--payload",
        "3",
        "--payload-com",
        "0.04,-0.02,0.1",
        "--format",
        "json",
    ]);
    let (mag, joint) = (
        c["capacity"].as_f64().unwrap(),
        c["limiting_joint"].as_f64().unwrap() as usize - 1,
    );
    let at_cap = [0.0, 0.0, -mag];
    assert!((effort(joint, &at_cap).abs() - tau_max[joint]).abs() < 1e-9 * tau_max[joint]);
    let p = json(vec![
        "polytope",
        "--robot",
        "robots/ur5.yaml",
        "--q",
        q,
        "--payload",
        "3",
        "--payload-com",
        "0.04,-0.02,0.1",
        "--format",
        "json",
    ]);
    let verts: Vec<Vec<f64>> = p["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| {
            v.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        })
        .collect();
    for f in p["faces"].as_array().unwrap() {
        let i = f["joint"].as_u64().unwrap() as usize - 1;
        let sign = if f["bound"] == "upper" { 1.0 } else { -1.0 };
        for k in f["vertices"].as_array().unwrap() {
            let v = &verts[k.as_u64().unwrap() as usize];
            assert!(
                (effort(i, v) - sign * tau_max[i]).abs() < 1e-7 * tau_max[i],
                "joint {i}"
            );
        }
    }
    let out = run(&["torques", "--robot", "ur5", "--q", q, "--payload-com", "0,0,0.1"]);
    assert_eq!(out.code, 2, "--payload-com needs --payload: {}", out.stderr);
}

/// A planar arm takes the centre as `x,y`, as `--at` does: on the vertical 2R (links of 0.8 m),
/// 2 kg centred 0.1 m beyond the tool point along the last link weighs as if link 2 were
/// 0.9 m long: the payload adds m g (0.8 c1 + 0.9 c12) and m g 0.9 c12. A spatial arm still
/// wants three numbers, and the message says how many each arm takes.
#[test]
fn a_planar_arm_takes_the_centre_as_x_y() {
    let g = |extra: &[&str]| -> Vec<f64> {
        let mut args = vec![
            "torques",
            "--robot",
            "vertical-2r",
            "--q",
            "10,20",
            "--format",
            "csv",
        ];
        args.extend_from_slice(extra);
        g_columns(&stdout(&args)).remove(0)
    };
    let bare = g(&[]);
    let two = g(&["--payload", "2", "--payload-com", "0.1,0"]);
    let three = g(&["--payload", "2", "--payload-com", "0.1,0,0"]);
    let (c1, c12) = (10f64.to_radians().cos(), 30f64.to_radians().cos());
    let w = 2.0 * 9.81;
    let want = [bare[0] + w * (0.8 * c1 + 0.9 * c12), bare[1] + w * 0.9 * c12];
    close(std::slice::from_ref(&two), &[want.to_vec()]);
    close(&[two], &[three]);
    let spatial = run(&[
        "torques",
        "--robot",
        "ur5",
        "--q",
        "0,0,0,0,0,0",
        "--payload",
        "2",
        "--payload-com",
        "0.1,0",
    ]);
    assert_eq!(spatial.code, 1);
    assert!(
        spatial
            .stderr
            .contains("ur5 takes x,y,z in m (tool axes), 2 numbers given"),
        "{}",
        spatial.stderr
    );
}
