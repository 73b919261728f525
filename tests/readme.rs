//! Every `console` example in README.md is run and its output compared, so the README stays
//! true. After an intended output change: `TRYCMD=overwrite cargo test --test readme`, then
//! read the diff.

#[test]
fn readme_examples() {
    trycmd::TestCases::new()
        .register_bin("statics", trycmd::cargo::cargo_bin!("statics"))
        .case("README.md");
}
