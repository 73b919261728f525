//! The README's toolchain promise holds: `rust-version` in Cargo.toml is at least what every
//! locked dependency (test ones included) declares, so `cargo test` works on that toolchain.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::process::Command;

/// Major, minor, patch: "1.89" is 1.89.0.
fn version(v: &str) -> [u64; 3] {
    let mut out = [0; 3];
    for (slot, p) in out.iter_mut().zip(v.split('.')) {
        *slot = p.parse().unwrap_or(0);
    }
    out
}

#[test]
fn rust_version_covers_every_locked_dependency() {
    let host = String::from_utf8(Command::new("rustc").arg("-vV").output().unwrap().stdout).unwrap();
    let host = host
        .lines()
        .find_map(|l| l.strip_prefix("host: "))
        .unwrap()
        .to_string();
    let metadata = |offline: bool| {
        let mut c = Command::new(env!("CARGO"));
        c.args([
            "metadata",
            "--format-version",
            "1",
            "--locked",
            "--filter-platform",
            &host,
        ]);
        if offline {
            c.arg("--offline");
        }
        c.current_dir(env!("CARGO_MANIFEST_DIR")).output().unwrap()
    };
    // The build has fetched every host dependency; without them at hand, fetch.
    let mut out = metadata(true);
    if !out.status.success() {
        out = metadata(false);
    }
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let meta: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let packages = meta["packages"].as_array().unwrap();
    let ours = packages.iter().find(|p| p["name"] == "statics").unwrap();
    let promised = version(ours["rust_version"].as_str().unwrap());
    for p in packages {
        if let Some(v) = p["rust_version"].as_str() {
            assert!(
                version(v) <= promised,
                "{} {} needs Rust {v}, but Cargo.toml promises {promised:?}",
                p["name"],
                p["version"]
            );
        }
    }
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let stated = ours["rust_version"].as_str().unwrap();
    assert!(
        readme.contains(&format!("Rust toolchain ({stated} or newer")),
        "the README states another version"
    );
    assert!(
        readme.contains("cargo install --locked"),
        "the README installs with the locked versions"
    );
}
