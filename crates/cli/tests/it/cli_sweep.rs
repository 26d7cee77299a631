//! `liftsim sweep` and `liftsim merge` as separate processes: shards
//! merged bitwise equal to one sweep, exit codes (1 for a failed case, 2
//! for a bad campaign file), the peak memory of a 100,000-case synthetic
//! campaign, and `--resume` after `kill -9` losing only the case-seeds in
//! flight.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use liftsim_testkit::cli::{run_cli, run_cli_in};

const LIFTSIM: &str = env!("CARGO_BIN_EXE_liftsim");

fn setup(campaign: &str) -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("base.toml"), "#\n").unwrap();
    std::fs::write(d.path().join("c.toml"), campaign).unwrap();
    d
}

fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

const SMALL: &str = "base_scenario = \"base.toml\"\nseeds = 2\n[axes]\n\
                     control_mode = [\"none\", \"heave\"]\nhs_m = [1.0, 2.0, 3.0]\ntp_s = [8.0]\n";

#[test]
fn sweep_shards_and_merge_are_one_sweep() {
    let d = setup(SMALL);
    let p = d.path();
    let syn = ["--runner", "synthetic", "--quiet"];
    let o = run_cli_in(
        LIFTSIM,
        p,
        &[&["sweep", "c.toml", "--out", "all"][..], &syn].concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(o.stdout.is_empty(), "--quiet prints nothing");
    for i in 0..3 {
        let shard = format!("{i}/3");
        let out = format!("s{i}");
        let args = [
            &["sweep", "c.toml", "--out", &out, "--shard", &shard][..],
            &syn,
        ]
        .concat();
        let o = run_cli_in(LIFTSIM, p, &args);
        assert!(o.status.success(), "{}", stderr(&o));
    }
    // Two of three shards: the merge says what is missing and exits 1.
    let o = run_cli_in(
        LIFTSIM,
        p,
        &[
            "merge",
            "--out",
            "part",
            "s0",
            "s1",
            "--runner",
            "synthetic",
        ],
    );
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("missing"), "{}", stderr(&o));
    let o = run_cli_in(
        LIFTSIM,
        p,
        &[
            "merge",
            "--out",
            "m",
            "s0",
            "s1",
            "s2",
            "--runner",
            "synthetic",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["cases.csv", "stats.csv", "operability.csv", "report.html"] {
        assert_eq!(
            std::fs::read(p.join("all").join(f)).unwrap(),
            std::fs::read(p.join("m").join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn a_failed_case_is_exit_1_and_a_bad_campaign_exit_2() {
    // A malformed option and an invalid campaign file: exit 2.
    let d = setup(SMALL);
    let p = d.path();
    let o = run_cli_in(
        LIFTSIM,
        p,
        &[
            "sweep",
            "c.toml",
            "--out",
            "o",
            "--runner",
            "synthetic",
            "--shard",
            "1/0",
        ],
    );
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    std::fs::write(
        p.join("bad.toml"),
        "base_scenario = \"base.toml\"\nseeds = 0\n",
    )
    .unwrap();
    let o = run_cli_in(LIFTSIM, p, &["sweep", "bad.toml", "--runner", "synthetic"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("seeds"), "{}", stderr(&o));
    // A real base scenario with a case that cannot run: recorded, exit 1.
    let base = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/scenarios/thesis-ss5.toml")
        .canonicalize()
        .unwrap();
    std::fs::write(
        p.join("real.toml"),
        format!(
            "base_scenario = \"{}\"\nseeds = 1\n[set]\n\"simulation.duration_s\" = 2.0\n\
             [[axis]]\npath = \"wire.damping_ratio\"\nvalues = [0.02, -5.0]\n",
            base.display()
        ),
    )
    .unwrap();
    let o = run_cli_in(LIFTSIM, p, &["sweep", "real.toml", "--out", "r", "--quiet"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("1 case-seeds failed"), "{}", stderr(&o));
    let csv = std::fs::read_to_string(p.join("r/cases.csv")).unwrap();
    assert!(csv.contains("damping_ratio"), "{csv}");
}

/// 10 Hs x 10 Tp x 1000 wire diameters = 100,000 cases, 1 seed each.
fn hundred_k() -> String {
    let diameters: Vec<String> = (1..=1000)
        .map(|i| format!("{:.3}", f64::from(i) * 1e-3))
        .collect();
    format!(
        "base_scenario = \"base.toml\"\nseeds = 1\n[axes]\n\
         hs_m = {{ from = 0.5, to = 5.0, step = 0.5 }}\ntp_s = {{ from = 4.0, to = 13.0, step = 1.0 }}\n\
         [[axis]]\npath = \"wire.diameter_m\"\nvalues = [{}]\n",
        diameters.join(", ")
    )
}

/// The `peak memory (VmHWM) X MiB` that `--verbose` prints.
fn peak_mib(stderr: &str) -> f64 {
    stderr
        .split("peak memory (VmHWM) ")
        .nth(1)
        .and_then(|s| s.split(" MiB").next())
        .and_then(|s| s.trim().parse().ok())
        .unwrap_or_else(|| panic!("no peak memory in {stderr}"))
}

#[test]
fn a_100000_case_synthetic_campaign_stays_under_200_mib() {
    let d = setup(&hundred_k());
    let o = run_cli_in(
        LIFTSIM,
        d.path(),
        &[
            "sweep",
            "c.toml",
            "--out",
            "o",
            "--runner",
            "synthetic",
            "--jobs",
            "2",
            "--verbose",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("100000 case-seeds, 100000 run"), "{out}");
    let peak = peak_mib(&stderr(&o));
    eprintln!("100000-case synthetic campaign: {}", stderr(&o).trim());
    assert!(peak < 200.0, "peak memory {peak} MiB");
}

#[test]
fn resume_after_kill_9_loses_only_the_cases_in_flight() {
    // 2000 case-seeds with a CPU cost each, killed part-way.
    let d = setup(
        "base_scenario = \"base.toml\"\nseeds = 20\n[axes]\n\
         hs_m = { from = 0.5, to = 5.0, step = 0.5 }\ntp_s = { from = 4.0, to = 13.0, step = 1.0 }\n",
    );
    let p = d.path();
    let args = [
        "sweep",
        "c.toml",
        "--out",
        "o",
        "--runner",
        "synthetic",
        "--synthetic-spin",
        "2000000",
        "--jobs",
        "2",
        "--quiet",
    ];
    let mut child = Command::new(LIFTSIM)
        .args(args)
        .current_dir(p)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let cases = p.join("o/cases");
    let count = || {
        std::fs::read_dir(&cases).map_or(0, |rd| {
            rd.filter_map(Result::ok)
                .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
                .count()
        })
    };
    let deadline = Instant::now() + Duration::from_secs(120);
    while count() < 200 {
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended early");
        assert!(Instant::now() < deadline, "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let kept = count();
    assert!(kept < 2000, "killed too late: {kept} records");
    // Every record on disk is whole: the resumed run keeps all of them and
    // runs only the rest.
    let o = run_cli_in(
        LIFTSIM,
        p,
        &[&args[..args.len() - 1], &["--resume"]].concat(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains(&format!(
            "2000 case-seeds, {} run (0 failed), {kept} already complete",
            2000 - kept
        )),
        "{out}"
    );
    // And the result is that of an uninterrupted sweep.
    let o = run_cli_in(
        LIFTSIM,
        p,
        &[
            "sweep",
            "c.toml",
            "--out",
            "clean",
            "--runner",
            "synthetic",
            "--quiet",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["cases.csv", "stats.csv", "operability.csv"] {
        assert_eq!(
            std::fs::read(p.join("o").join(f)).unwrap(),
            std::fs::read(p.join("clean").join(f)).unwrap(),
            "{f}"
        );
    }
}

#[test]
fn sweep_help_names_its_options() {
    let o = run_cli(LIFTSIM, &["sweep", "--help"]);
    let s = String::from_utf8_lossy(&o.stdout);
    for opt in ["--shard", "--resume", "--runner", "--report-case", "--jobs"] {
        assert!(s.contains(opt), "{opt}: {s}");
    }
}
