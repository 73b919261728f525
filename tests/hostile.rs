//! Hostile files and faults: signals, closed pipes, outputs that would replace inputs or
//! carry the wrong extension, names with control characters, batch inputs that are not
//! tables, numbers at the edges of the doubles.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
use common::{run, run_line};
use std::io::{BufRead, BufReader, Read};
use std::process::{Command, Stdio};

fn statics() -> Command {
    Command::new(assert_cmd::cargo::cargo_bin("statics"))
}

const LONG_SWEEP: [&str; 9] = [
    "sweep",
    "--robot",
    "planar-3r",
    "--vary",
    "x=0.2:1.1",
    "--points",
    "100000000",
    "--pose",
    "y=0,phi=0",
];

/// SIGTERM and SIGHUP stop a sweep like Ctrl-C: exit 130, the target untouched, no
/// temporary file left.
#[test]
fn termination_signals_leave_no_litter() {
    for signal in ["-TERM", "-HUP"] {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("long.csv");
        std::fs::write(&path, "precious\n").unwrap();
        let child = statics()
            .args(LONG_SWEEP)
            .arg("-o")
            .arg(&path)
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        let started = std::time::Instant::now();
        while std::fs::read_dir(dir.path()).unwrap().count() < 2 && started.elapsed().as_secs() < 20 {
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        std::thread::sleep(std::time::Duration::from_millis(200));
        assert!(Command::new("kill")
            .args([signal, &child.id().to_string()])
            .status()
            .unwrap()
            .success());
        let stopped = std::time::Instant::now();
        let out = child.wait_with_output().unwrap();
        assert!(
            stopped.elapsed().as_millis() < 2000,
            "{signal}: stopping took {:?}",
            stopped.elapsed()
        );
        assert_eq!(
            out.status.code(),
            Some(130),
            "{signal}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "precious\n");
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "{signal}: a temporary file was left"
        );
    }
}

/// A reader that closes the pipe early (`| head`) ends the run quietly with exit 0.
#[test]
fn a_closed_pipe_is_a_quiet_end() {
    let mut child = statics()
        .args(LONG_SWEEP)
        .args(["--format", "csv"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    stdout.read_line(&mut line).unwrap();
    assert!(line.starts_with("x,q1"), "{line}");
    drop(stdout);
    let status = child.wait().unwrap();
    let mut err = String::new();
    child.stderr.take().unwrap().read_to_string(&mut err).unwrap();
    assert_eq!((status.code(), err.as_str()), (Some(0), ""));
}

/// -o and --plot write what their extension says, never replace an input, and a sweep with
/// nothing computed leaves the target as it was.
#[test]
fn outputs_are_checked_before_anything_runs() {
    let dir = tempfile::tempdir().unwrap();
    let at = |name: &str| dir.path().join(name).to_str().unwrap().to_string();
    let sweep = [
        "sweep",
        "--robot",
        "planar-3r",
        "--vary",
        "x=0.2:1.1:0.1",
        "--pose",
        "y=0,phi=0",
    ];
    let with = |extra: &[&str]| {
        let mut v: Vec<String> = sweep.iter().map(|s| s.to_string()).collect();
        v.extend(extra.iter().map(|s| s.to_string()));
        let refs: Vec<&str> = v.iter().map(String::as_str).collect();
        run(&refs)
    };
    let out = with(&["-o", &at("out.xlsx")]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("the extension does not match") && out.stderr.contains(".csv, .json"),
        "{}",
        out.stderr
    );
    let out = with(&["--plot", &at("plot.pdf")]);
    assert!(
        out.code == 1 && out.stderr.contains("plots are SVG or PNG"),
        "{}",
        out.stderr
    );
    // A PNG is a PNG: its signature, and the picture's display size twice over (IHDR).
    let out = with(&["--plot", &at("plot.png")]);
    assert_eq!(out.code, 0, "{}", out.stderr);
    let png = std::fs::read(at("plot.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    let be = |i: usize| u32::from_be_bytes([png[i], png[i + 1], png[i + 2], png[i + 3]]);
    assert_eq!((be(16), be(20)), (2560, 1600));
    let out = with(&["-o", &at("rows.csv"), "--format", "json"]);
    assert!(
        out.code == 1 && out.stderr.contains("the extension does not match the JSON"),
        "{}",
        out.stderr
    );
    let out = with(&["-o", &at("same"), "--plot", &at("same")]);
    assert!(
        out.code == 1 && out.stderr.contains("name the same file"),
        "{}",
        out.stderr
    );
    // The robot file as the output.
    let arm = at("arm.yaml");
    std::fs::write(&arm, statics::load::builtin::source("planar-3r").unwrap()).unwrap();
    let out = run(&[
        "sweep",
        "--robot",
        &arm,
        "--vary",
        "x=0.2:1.1:0.1",
        "--pose",
        "y=0,phi=0",
        "-o",
        &arm,
    ]);
    assert!(
        out.code == 1 && out.stderr.contains("is the robot description"),
        "{}",
        out.stderr
    );
    assert_eq!(
        std::fs::read_to_string(&arm).unwrap(),
        statics::load::builtin::source("planar-3r").unwrap()
    );
    // Nothing computed: the old file stays.
    let keep = at("keep.csv");
    std::fs::write(&keep, "old rows\n").unwrap();
    let out = run(&[
        "sweep",
        "--robot",
        "planar-3r",
        "--vary",
        "x=5:6:0.5",
        "--pose",
        "y=0,phi=0",
        "-o",
        &keep,
    ]);
    assert_eq!(out.code, 1, "{}", out.stderr);
    assert_eq!(std::fs::read_to_string(&keep).unwrap(), "old rows\n");
    // A read-only target is refused, as the shell would.
    let ro = at("ro.csv");
    std::fs::write(&ro, "mine\n").unwrap();
    let mut perms = std::fs::metadata(&ro).unwrap().permissions();
    perms.set_readonly(true);
    std::fs::set_permissions(&ro, perms).unwrap();
    let out = with(&["-o", &ro]);
    assert!(
        out.code == 1 && out.stderr.contains("it is read-only"),
        "{}",
        out.stderr
    );
    assert_eq!(std::fs::read_to_string(&ro).unwrap(), "mine\n");
}

/// A new output file gets the permissions of the umask, like any file the shell creates.
#[cfg(unix)]
#[test]
fn new_files_honour_the_umask() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("private.csv");
    let bin = assert_cmd::cargo::cargo_bin("statics");
    let status = Command::new("sh")
        .arg("-c")
        .arg(format!(
            "umask 077 && '{}' sweep --robot planar-3r --vary x=0.2:1.1:0.1 --pose y=0,phi=0 -o '{}'",
            bin.display(),
            path.display()
        ))
        .status()
        .unwrap();
    assert!(status.success());
    assert_eq!(
        std::fs::metadata(&path).unwrap().permissions().mode() & 0o777,
        0o600
    );
}

/// A name with a newline could forge a line in any output: it is refused at load time.
#[test]
fn control_characters_in_names_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("r.yaml");
    std::fs::write(
        &path,
        "name: \"evil\\nssh-ed25519 AAAA\"\nconvention: planar\njoints:\n  - {type: revolute, a: 1}\n",
    )
    .unwrap();
    let out = run(&["check", "--robot", path.to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("holds a control character (U+000A)"),
        "{}",
        out.stderr
    );
    assert_eq!(out.stderr.lines().count(), 1, "one line: {}", out.stderr);
}

/// Batch input that is not a table: a line without end (/dev/zero) is refused with its line
/// number instead of filling memory; a short record and an unterminated quote each get their
/// row with an error.
#[test]
fn batch_input_that_is_not_a_table() {
    if std::path::Path::new("/dev/zero").exists() {
        let out = run_line("torques --robot planar-3r --input /dev/zero");
        assert_eq!(out.code, 1);
        assert!(
            out.stderr
                .contains("/dev/zero:1: the record here is longer than 1 MiB"),
            "{}",
            out.stderr
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("log.csv");
    std::fs::write(
        &path,
        "t,q1,q2,q3\n1,10,20,30\n2,10,20\n3,\"10,20,30\n4,10,20,30\n",
    )
    .unwrap();
    let out = run(&[
        "torques",
        "--robot",
        "planar-3r",
        "--input",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 3, "{}", out.stderr);
    let lines: Vec<&str> = out.stdout.lines().collect();
    assert!(lines[1].starts_with("1,10,20,30,"), "{}", out.stdout);
    assert!(
        lines[2].starts_with("2,") && lines[2].contains("the record has 3 fields where the header has 4"),
        "{}",
        out.stdout
    );
    assert!(out.stdout.contains("unterminated quote"), "{}", out.stdout);
}

/// A URDF axis of huge components is the same direction, not a zero axis.
#[test]
fn a_huge_urdf_axis_is_normalised_without_overflow() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("a.urdf");
    std::fs::write(
        &path,
        r#"<robot name="a"><link name="base"/><link name="tip"><inertial><mass value="1"/><origin xyz="0.5 0 0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
<joint name="j" type="revolute"><parent link="base"/><child link="tip"/><axis xyz="0 1e200 1e200"/><limit lower="-3" upper="3" effort="10" velocity="1"/></joint></robot>"#,
    )
    .unwrap();
    let v = common::json(&[
        "torques",
        "--robot",
        path.to_str().unwrap(),
        "--q",
        "0",
        "--format",
        "json",
    ]);
    // Gravity -9.81 z on 1 kg at 0.5 m along x, axis (0, 1, 1)/sqrt 2: G = 0.5 * 9.81 / sqrt 2.
    let want = 0.5 * 9.81 / 2f64.sqrt();
    assert!((v["tau1"].as_f64().unwrap().abs() - want).abs() < 1e-9, "{v}");
}

/// -o writes through devices and FIFOs instead of replacing them, and follows a link to the
/// file it names.
#[cfg(unix)]
#[test]
fn special_files_are_written_through() {
    use std::os::unix::fs::FileTypeExt;
    let sweep = [
        "sweep",
        "--robot",
        "planar-3r",
        "--vary",
        "x=0.2:1.1:0.1",
        "--pose",
        "y=0,phi=0",
        "--format",
        "csv",
        "-o",
    ];
    let mut args: Vec<&str> = sweep.to_vec();
    args.push("/dev/null");
    let out = run(&args);
    assert_eq!(out.code, 0, "{}", out.stderr);
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device(),
        "/dev/null is still a device"
    );
    // A link: the file it names gets the rows; the link stays a link.
    let dir = tempfile::tempdir().unwrap();
    let real = dir.path().join("real.csv");
    let link = dir.path().join("link.csv");
    std::fs::write(&real, "old\n").unwrap();
    std::os::unix::fs::symlink(&real, &link).unwrap();
    let mut args: Vec<&str> = sweep.to_vec();
    let l = link.to_str().unwrap().to_string();
    args.push(&l);
    assert_eq!(run(&args).code, 0);
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    assert!(std::fs::read_to_string(&real).unwrap().starts_with("x,q1"));
    // A FIFO: a reader on the other end gets the rows.
    let fifo = dir.path().join("pipe");
    if Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        let reader_path = fifo.clone();
        let reader = std::thread::spawn(move || std::fs::read_to_string(reader_path).unwrap());
        let mut args: Vec<&str> = sweep.to_vec();
        let f = fifo.to_str().unwrap().to_string();
        args.push(&f);
        assert_eq!(run(&args).code, 0);
        assert!(reader.join().unwrap().starts_with("x,q1"));
        assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
    }
}

/// A spec writes only inside its own folder (unless allowed), and never over its inputs.
#[test]
fn a_spec_writes_only_where_its_owner_allows() {
    let root = tempfile::tempdir().unwrap();
    let specs = root.path().join("specs");
    let victim = root.path().join("victim");
    std::fs::create_dir_all(&specs).unwrap();
    std::fs::create_dir_all(&victim).unwrap();
    let keys = victim.join("authorized_keys");
    std::fs::write(&keys, "ssh-ed25519 mine\n").unwrap();
    let sweep = "    sweep: {vary: {x: [0.2, 1.1, 0.1]}, pose: {y: 0, phi: 0}}\n";
    let spec = specs.join("s.yaml");
    std::fs::write(
        &spec,
        format!("robot: planar-3r\nqueries:\n  - name: escape\n{sweep}    output: ok.csv\n    plot: ../victim/authorized_keys\n"),
    )
    .unwrap();
    let out = run(&["run", spec.to_str().unwrap()]);
    assert_eq!(out.code, 1, "{}", out.stdout);
    assert!(
        out.stdout.contains("is outside the spec's folder"),
        "{}",
        out.stdout
    );
    assert_eq!(std::fs::read_to_string(&keys).unwrap(), "ssh-ed25519 mine\n");
    // The spec may not overwrite itself.
    std::fs::write(
        &spec,
        format!("robot: planar-3r\nqueries:\n  - name: self\n{sweep}    output: s.yaml\n"),
    )
    .unwrap();
    let out = run(&["run", spec.to_str().unwrap()]);
    assert_eq!(out.code, 1);
    assert!(
        out.stdout.contains("one of the spec's own inputs"),
        "{}",
        out.stdout
    );
    assert!(std::fs::read_to_string(&spec)
        .unwrap()
        .starts_with("robot: planar-3r"));
    // Allowed explicitly, a folder outside is fine.
    std::fs::write(
        &spec,
        format!("robot: planar-3r\nqueries:\n  - name: allowed\n{sweep}    output: ../victim/rows.csv\n"),
    )
    .unwrap();
    let out = run(&[
        "run",
        spec.to_str().unwrap(),
        "--allow-output-dir",
        victim.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 0, "{}{}", out.stdout, out.stderr);
    assert!(victim.join("rows.csv").exists());
}

/// Every line number in a batch or measurements message is the file's line, with CRLF line
/// ends, blank lines and quoted fields that hold line breaks.
#[test]
fn batch_line_numbers_are_the_files_lines() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("crlf.csv", "q1,q2\r\n10,20\r\nx,20\r\n30,40\r\n", 3),
        ("blank.csv", "q1,q2\n\n10,20\n\nx,20\n30,40\n", 5),
        ("blank-crlf.csv", "q1,q2\r\n\r\n10,20\r\n\r\nx,20\r\n30,40", 5),
        ("quoted.csv", "q1,q2\n\"1\n0\",20\nx,20\n", 4),
    ];
    for (name, text, line) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        let out = run(&[
            "torques",
            "--robot",
            "vertical-2r",
            "--input",
            path.to_str().unwrap(),
        ]);
        assert_eq!(out.code, 3, "{name}: {}", out.stderr);
        assert!(
            out.stderr
                .contains(&format!("{name}:{line}: q1 'x' is not a number")),
            "{name}: {}",
            out.stderr
        );
        assert!(
            out.stdout.contains(&format!("line {line}: q1 'x'")),
            "{name}: {}",
            out.stdout
        );
    }
    let path = dir.path().join("m.csv");
    std::fs::write(&path, "q1,q2,tau1,tau2\r\n\r\n60,-90,616,204\r\n\r\n30,x,1,2\r\n").unwrap();
    let out = run(&[
        "estimate-mass",
        "--robot",
        "vertical-2r",
        "--measurements",
        path.to_str().unwrap(),
    ]);
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("m.csv:5: q2 'x' is not a number"),
        "{}",
        out.stderr
    );
}

/// A record that never ends (a runaway quote over millions of lines, a header of millions
/// of columns) is refused at its line once it passes 1 MiB, in little memory.
#[test]
fn records_are_capped_whatever_their_line_breaks() {
    let dir = tempfile::tempdir().unwrap();
    let quoted = format!("q1,q2\n10,20\n\"{}\",1\n", "a\n".repeat(3_000_000));
    let header = format!("q1,q2{}\n1,2\n", ",x".repeat(2_000_000));
    for (name, text, says) in [
        (
            "quote.csv",
            quoted,
            "quote.csv:3: the record here is longer than 1 MiB",
        ),
        (
            "header.csv",
            header,
            "header.csv:1: the record here is longer than 1 MiB",
        ),
    ] {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        let out = run(&[
            "torques",
            "--robot",
            "vertical-2r",
            "--input",
            path.to_str().unwrap(),
        ]);
        assert_eq!(out.code, 1, "{name}");
        assert!(out.stderr.contains(says), "{name}: {}", out.stderr);
    }
}

/// A spec's cost grows with its entries, not with their square: eight times the entries
/// take well under twenty-four times as long (a line per entry found by rescanning the text
/// made it sixty-four).
#[test]
fn a_long_spec_runs_in_linear_time() {
    let dir = tempfile::tempdir().unwrap();
    let time = |n: usize| {
        let mut text = String::from("robot: planar-3r\nqueries:\n");
        for k in 0..n {
            text += &format!("  - name: e{k}\n    torques: {{q: [10, 20, 30], force: {{fy: 10}}}}\n");
        }
        let path = dir.path().join(format!("s{n}.yaml"));
        std::fs::write(&path, text).unwrap();
        let start = std::time::Instant::now();
        let out = run(&["run", path.to_str().unwrap(), "--format", "csv"]);
        assert_eq!(out.code, 0, "{}", out.stderr);
        assert_eq!(out.stdout.lines().count(), 9 * n + 1, "a row per field");
        start.elapsed().as_secs_f64()
    };
    let (small, large) = (time(500), time(4000));
    assert!(
        large < 24.0 * small + 0.5,
        "500 entries: {small:.2} s, 4000: {large:.2} s"
    );
}

/// Ctrl-C stops a sweep within 100 ms even where one point costs far more: every point of
/// this sweep is out of reach of the Stanford arm, whose chain has no closed-form IK here, so
/// each runs the whole numerical search (65 starts, most of a second in a debug build) first.
#[test]
fn an_interrupt_stops_a_slow_sweep_promptly() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("slow.csv");
    let child = statics()
        .args([
            "sweep", "--robot", "stanford", "--vary", "x=5:6", "--points", "100000",
        ])
        .args(["--pose", "y=0.2,z=0.3,roll=0,pitch=90,yaw=0", "-o"])
        .arg(&path)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let start = std::time::Instant::now();
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let out = child.wait_with_output().unwrap();
    let took = start.elapsed();
    assert_eq!(
        out.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(took < std::time::Duration::from_millis(100), "took {took:?}");
    assert!(!path.exists());
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        0,
        "no temporary file left"
    );
}

/// Near misses get a suggestion; a wrong `--only` lists the entries.
#[test]
fn names_that_almost_match_are_suggested() {
    let out = run_line("torques --robot Planar-3R --q 0,0,0");
    assert_eq!(out.code, 1);
    assert!(out.stderr.contains("did you mean 'planar-3r'?"), "{}", out.stderr);
    let out = run_line("run examples/chapter6.yaml --only nope");
    assert_eq!(out.code, 1);
    assert!(
        out.stderr.contains("(its entries: pin push (example 6.1a), "),
        "{}",
        out.stderr
    );
    let dir = tempfile::tempdir().unwrap();
    let one = dir.path().join("one.yaml");
    std::fs::write(
        &one,
        "name: one\nconvention: planar\njoints:\n  - {type: revolute, a: 1}\n",
    )
    .unwrap();
    let out = run(&["check", "--robot", one.to_str().unwrap()]);
    assert!(
        out.stdout.contains("planar, 1 joint, task space"),
        "{}",
        out.stdout
    );
}
