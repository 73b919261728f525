//! The catalogue of bad inputs (tests/bad_inputs/catalogue.md): each case's exact stderr
//! and exit code. Files too big or too odd to commit are generated first.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::fmt::Write as _;
use std::path::Path;

fn generate(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    // 10 MB: a valid description padded with a comment.
    let mut big = String::from("name: big\nconvention: planar\njoints:\n  - {type: revolute}\n# ");
    big.push_str(&"x".repeat(10 * 1024 * 1024));
    big.push('\n');
    std::fs::write(dir.join("big.yaml"), big).unwrap();
    let deep = format!(
        "name: deep\nconvention: planar\njoints: {}{}\n",
        "[".repeat(100_000),
        "]".repeat(100_000)
    );
    std::fs::write(dir.join("deep.yaml"), deep).unwrap();
    let mut many = String::from("name: centipede\nconvention: planar\njoints:\n");
    for _ in 0..1000 {
        writeln!(many, "  - {{type: revolute, a: 0.01}}").unwrap();
    }
    std::fs::write(dir.join("many-joints.yaml"), many).unwrap();
    let deep = format!(
        "<mujoco><worldbody>{}{}</worldbody></mujoco>\n",
        "<body>".repeat(20_000),
        "</body>".repeat(20_000)
    );
    std::fs::write(dir.join("deep.xml"), deep).unwrap();
}

#[test]
fn bad_inputs_catalogue() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/bad_inputs");
    generate(&root.join("catalogue.in/generated"));
    trycmd::TestCases::new()
        .register_bin("statics", trycmd::cargo::cargo_bin!("statics"))
        .case(root.join("catalogue.md"));
}
