//! `cargo xtask tidy` on the repository itself: module docs, dependency
//! direction, the code map, docs without history, results pages with
//! their command. The checks' own tests (each fails on a planted
//! violation) are in `xtask/src/tidy/`.

#[test]
fn the_repository_is_tidy() {
    let root = xtask::validate::workspace_root();
    let failures = xtask::tidy::tidy(&root).expect("tidy reads the repository");
    let list: Vec<String> = failures.iter().map(ToString::to_string).collect();
    assert!(
        failures.is_empty(),
        "cargo xtask tidy: {} failures\n{}",
        failures.len(),
        list.join("\n")
    );
}
