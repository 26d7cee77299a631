//! The `cargo xtask` command line: help, exit codes, sweep and merge with
//! the synthetic runner.

use std::path::Path;
use std::process::Output;

use liftsim_testkit::cli::run_cli_in;

fn xtask(args: &[&str], dir: &Path) -> Output {
    run_cli_in(env!("CARGO_BIN_EXE_xtask"), dir, args)
}

fn setup(campaign: &str) -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("base.toml"), "#\n").unwrap();
    std::fs::write(d.path().join("c.toml"), campaign).unwrap();
    d
}

#[test]
fn no_argument_prints_the_task_list() {
    let d = tempfile::tempdir().unwrap();
    let o = xtask(&[], d.path());
    assert!(o.status.success());
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(
        s.contains("sweep CAMPAIGN.toml")
            && s.contains("merge")
            && s.contains("validate")
            && s.contains("results [--check]")
            && s.contains("tidy"),
        "{s}"
    );
    let o = xtask(&["frobnicate"], d.path());
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sweep_shards_and_merge_from_the_command_line() {
    let d = setup(
        "base_scenario = \"base.toml\"\nseeds = 2\n[axes]\n\
         control_mode = [\"none\", \"heave\"]\nhs_m = [1.0, 2.0, 3.0]\ntp_s = [8.0]\n",
    );
    let p = d.path();
    let o = xtask(
        &[
            "sweep",
            "c.toml",
            "--out",
            "all",
            "--runner",
            "synthetic",
            "--quiet",
        ],
        p,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.stdout.is_empty(), "--quiet prints nothing");
    for i in 0..2 {
        let shard = format!("{i}/2");
        let out = format!("s{i}");
        let o = xtask(
            &[
                "sweep",
                "c.toml",
                "--out",
                &out,
                "--shard",
                &shard,
                "--runner",
                "synthetic",
                "--jobs",
                "1",
            ],
            p,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let o = xtask(&["merge", "--out", "merged", "s0", "s1"], p);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for f in [
        "cases.csv",
        "stats.csv",
        "operability.csv",
        "gain.csv",
        "plots/gain.svg",
    ] {
        assert_eq!(
            std::fs::read(p.join("all").join(f)).unwrap(),
            std::fs::read(p.join("merged").join(f)).unwrap(),
            "{f}"
        );
    }
    // A merge with a shard missing says so in its exit code.
    let o = xtask(&["merge", "--out", "half", "s0"], p);
    assert_eq!(o.status.code(), Some(1));
}

#[test]
fn exit_codes_for_failed_cases_and_bad_input() {
    let d =
        setup("base_scenario = \"base.toml\"\n[axes]\nhs_m = [1.0]\ncontrol_mode = [\"heave\"]\n");
    let p = d.path();
    // The process runner with a liftsim that always fails: recorded, exit 1.
    let o = xtask(
        &[
            "sweep",
            "c.toml",
            "--out",
            "o",
            "--runner",
            "process",
            "--liftsim",
            "/nonexistent/liftsim",
            "--quiet",
        ],
        p,
    );
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let csv = std::fs::read_to_string(p.join("o/cases.csv")).unwrap();
    assert!(
        csv.contains("failed") && csv.contains("cannot start"),
        "{csv}"
    );
    // The default in-process runner on a base scenario that is not a
    // valid scenario: recorded with the loader's message, exit 1.
    let o = xtask(&["sweep", "c.toml", "--out", "o2", "--quiet"], p);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let csv = std::fs::read_to_string(p.join("o2/cases.csv")).unwrap();
    assert!(csv.contains("failed") && csv.contains("base.toml"), "{csv}");
    // A bad campaign: exit 2, the field named, no panic.
    std::fs::write(
        p.join("bad.toml"),
        "base_scenario = \"base.toml\"\nseeds = 0\n",
    )
    .unwrap();
    let o = xtask(&["sweep", "bad.toml", "--runner", "synthetic"], p);
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("seeds") && !e.contains("panicked"), "{e}");
    let o = xtask(&["sweep", "c.toml", "--shard", "2/2"], p);
    assert_eq!(o.status.code(), Some(2));
}
