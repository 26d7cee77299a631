//! End-to-end tests of the campaign machinery with the synthetic runner:
//! enumeration, sharding, resume, failure recording, determinism across
//! thread counts and shards, the Gumbel MPM and the limiting Hs.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

use liftsim_campaign::RunMetrics;
use liftsim_campaign::cases::Unit;
use liftsim_campaign::reports::ReportOptions;
use liftsim_campaign::{
    Campaign, CaseRunner, Plan, Shard, SweepOptions, SyntheticRunner, merge, sweep,
};
use liftsim_testkit::cli::{col, csv_rows};

/// A campaign file and its base scenario in a fresh directory.
fn campaign_dir(text: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("base.toml"), "# synthetic base\n").unwrap();
    let path = dir.path().join("c.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

fn opts(campaign: &Path, out: &Path) -> SweepOptions {
    SweepOptions {
        campaign: campaign.to_owned(),
        out: out.to_owned(),
        jobs: Some(2),
        shard: Shard::ALL,
        resume: false,
        quiet: true,
        keep_timeseries: false,
        report: ReportOptions::default(),
    }
}

/// Every file under `dir`, relative path to bytes.
fn tree(dir: &Path) -> BTreeMap<PathBuf, Vec<u8>> {
    fn walk(root: &Path, d: &Path, out: &mut BTreeMap<PathBuf, Vec<u8>>) {
        for e in std::fs::read_dir(d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                out.insert(
                    p.strip_prefix(root).unwrap().to_owned(),
                    std::fs::read(&p).unwrap(),
                );
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

const GRID: &str = r#"
name = "grid"
base_scenario = "base.toml"
seed = 7
seeds = 3
[axes]
control_mode = ["none", "heave"]
hs_m = { from = 1.0, to = 6.0, step = 0.5 }
tp_s = [6.0, 10.0]
[criteria]
no_slack = true
max_tension_n = "swl"
pass_fraction = 0.6
"#;

/// Counts the runs it forwards to the synthetic runner.
struct Counting {
    inner: SyntheticRunner,
    calls: AtomicUsize,
}

impl CaseRunner for Counting {
    fn run(&self, b: &Path, o: &[(String, String)], s: u64) -> Result<RunMetrics, String> {
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.inner.run(b, o, s)
    }
}

#[test]
fn product_enumeration_order_overrides_and_labels() {
    let (_d, path) = campaign_dir(
        r#"
base_scenario = "base.toml"
seeds = 2
set = { "sea.kind" = "jonswap" }
[axes]
control_mode = ["none", "wave-sync"]
heading_deg = [180.0, 150.0]
hs_m = [1.0, 2.5]
wp_rad_s = [0.8]
[[axis]]
path = "wire.diameter_m"
name = "wire_d"
values = [0.075, 0.1, 0.125]
"#,
    );
    let plan = Plan::new(&Campaign::load(&path).unwrap()).unwrap();
    // modes x headings x wire x wp (1) x hs.
    assert_eq!(plan.cases.len(), 2 * 2 * 3 * 2);
    assert_eq!(plan.n_units(), 48);
    let names: Vec<&str> = plan.columns.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        ["control_mode", "heading_deg", "wire_d", "wp_rad_s", "hs_m"]
    );
    // Innermost (Hs) fastest, control mode slowest.
    assert_eq!(plan.cases[0].labels, ["none", "180", "0.075", "0.8", "1"]);
    assert_eq!(plan.cases[1].labels, ["none", "180", "0.075", "0.8", "2.5"]);
    assert_eq!(plan.cases[2].labels, ["none", "180", "0.1", "0.8", "1"]);
    assert_eq!(
        plan.cases[23].labels,
        ["wave-sync", "150", "0.125", "0.8", "2.5"]
    );
    let o: Vec<(&str, &str)> = plan.cases[23]
        .overrides
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    assert_eq!(
        o,
        [
            ("sea.kind", "\"jonswap\""),
            ("control.mode", "\"wave-sync\""),
            ("sea.heading_deg", "150.0"),
            ("wire.diameter_m", "0.125"),
            ("sea.wp_rad_s", "0.8"),
            ("sea.hs_m", "2.5"),
        ]
    );
    // Every combination exactly once.
    let mut seen: Vec<&Vec<String>> = plan.cases.iter().map(|c| &c.labels).collect();
    seen.sort();
    seen.dedup();
    assert_eq!(seen.len(), 24);
    // Seeds: distinct, the same list for every case, below 2^53.
    assert_eq!(plan.seeds.len(), 2);
    assert_ne!(plan.seeds[0], plan.seeds[1]);
    assert!(plan.seeds.iter().all(|s| *s < 1 << 53));
    assert_eq!(
        plan.unit_id(Unit {
            case: 23,
            seed_index: 1
        }),
        "c0023-s01"
    );
}

#[test]
fn shards_partition_the_units() {
    let (_d, path) = campaign_dir(GRID);
    let plan = Plan::new(&Campaign::load(&path).unwrap()).unwrap();
    for n in [1, 2, 3, 7, 200] {
        let mut all: Vec<(usize, usize)> = Vec::new();
        for i in 0..n {
            let s = plan.shard_units(Shard { index: i, count: n });
            all.extend(s.iter().map(|u| (u.case, u.seed_index)));
        }
        let total = all.len();
        all.sort_unstable();
        all.dedup();
        assert_eq!(total, plan.n_units(), "n = {n}: a unit in two shards");
        assert_eq!(all.len(), plan.n_units(), "n = {n}: a unit in no shard");
    }
    assert!("3/3".parse::<Shard>().is_err());
    assert!("1/0".parse::<Shard>().is_err());
    assert!("x".parse::<Shard>().is_err());
    assert_eq!("2/5".parse::<Shard>(), Ok(Shard { index: 2, count: 5 }));
}

#[test]
fn deterministic_across_jobs_and_sharding() {
    let (d, path) = campaign_dir(GRID);
    let runner = SyntheticRunner {
        fail_above_hs_m: Some(5.2),
        ..Default::default()
    };
    let one = d.path().join("one");
    let mut o = opts(&path, &one);
    o.jobs = Some(1);
    let r1 = sweep(&o, &runner).unwrap();
    assert_eq!(r1.ran, 2 * 11 * 2 * 3);
    let four = d.path().join("four");
    let mut o = opts(&path, &four);
    o.jobs = Some(4);
    sweep(&o, &runner).unwrap();
    let t1 = tree(&one);
    assert!(t1.contains_key(Path::new("cases.csv")));
    assert!(t1.contains_key(Path::new("plots/operability-none.svg")));
    assert!(t1.contains_key(Path::new("plots/gain.svg")));
    assert_eq!(t1, tree(&four), "--jobs 1 and --jobs 4 differ");

    let shards: Vec<PathBuf> = (0..3).map(|i| d.path().join(format!("shard{i}"))).collect();
    for (i, s) in shards.iter().enumerate() {
        let mut o = opts(&path, s);
        o.shard = Shard { index: i, count: 3 };
        o.jobs = Some(3 - i);
        sweep(&o, &runner).unwrap();
    }
    let merged = d.path().join("merged");
    let m = merge(
        &merged,
        &shards,
        None,
        &SyntheticRunner::default(),
        &ReportOptions::default(),
    )
    .unwrap();
    assert_eq!(m.reports.missing, 0);
    assert_eq!(
        t1,
        tree(&merged),
        "sharded + merged differs from a single run"
    );
    // Merging into one of the shard directories gives the same files too.
    merge(
        &shards[0],
        &shards,
        None,
        &SyntheticRunner::default(),
        &ReportOptions::default(),
    )
    .unwrap();
    assert_eq!(t1, tree(&shards[0]));
}

#[test]
fn failures_are_recorded_and_the_campaign_goes_on() {
    let (d, path) = campaign_dir(GRID);
    let runner = SyntheticRunner {
        fail_above_hs_m: Some(3.2),
        ..Default::default()
    };
    let out = d.path().join("out");
    let r = sweep(&opts(&path, &out), &runner).unwrap();
    // Hs 3.5 .. 6.0: 6 of 11 Hs values fail, for every mode, Tp, seed.
    assert_eq!(r.failed_now, 2 * 6 * 2 * 3);
    assert_eq!(r.reports.failed, r.failed_now);
    assert_eq!(r.reports.records, r.ran);
    let (head, rows) = csv_rows(&out.join("cases.csv"));
    assert_eq!(rows.len(), r.ran);
    let (hs, status, err, pass) = (
        col(&head, "hs_m"),
        col(&head, "status"),
        col(&head, "error"),
        col(&head, "pass"),
    );
    for row in &rows {
        let failed = row[hs].parse::<f64>().unwrap() > 3.2;
        assert_eq!(row[status], if failed { "failed" } else { "ok" });
        assert_eq!(row[err].contains("synthetic blow-up"), failed);
        if failed {
            assert_eq!(row[pass], "false");
        }
    }
    let (head, rows) = csv_rows(&out.join("stats.csv"));
    let nf = col(&head, "n_failed");
    assert!(rows.iter().any(|r| r[nf] == "3"));
    // Failed cases are not operable: the limiting Hs is at most 3.0.
    let (head, rows) = csv_rows(&out.join("operability.csv"));
    let lim = col(&head, "limiting_hs_m");
    for row in &rows {
        assert!(row[lim].is_empty() || row[lim].parse::<f64>().unwrap() <= 3.0);
    }
}

#[test]
fn resume_runs_only_what_is_missing_or_failed() {
    let (d, path) = campaign_dir(GRID);
    let runner = Counting {
        inner: SyntheticRunner {
            fail_when: Some(("sea.hs_m".into(), "6.0".into())),
            ..Default::default()
        },
        calls: AtomicUsize::new(0),
    };
    let out = d.path().join("out");
    sweep(&opts(&path, &out), &runner).unwrap();
    let full = tree(&out);
    let n = runner.calls.swap(0, Ordering::Relaxed);
    assert_eq!(n, 132);
    // Without --resume a second run into the same directory is refused.
    let e = sweep(&opts(&path, &out), &runner).unwrap_err();
    assert!(e.to_string().contains("--resume"), "{e}");
    // A "killed" campaign: five records lost, one half-written temp file.
    let cases = out.join("cases");
    for id in [
        "c0000-s00",
        "c0005-s02",
        "c0017-s01",
        "c0030-s00",
        "c0042-s02",
    ] {
        std::fs::remove_file(cases.join(format!("{id}.json"))).unwrap();
    }
    std::fs::write(cases.join(".tmp-half"), "{\"case_id\":").unwrap();
    // And one record torn (as by a machine crash): unreadable, so rerun.
    std::fs::write(cases.join("c0001-s00.json"), "{\"case_id\": \"c00").unwrap();
    let mut o = opts(&path, &out);
    o.resume = true;
    let r = sweep(&o, &runner).unwrap();
    // Hs 6.0 failed for 2 modes x 2 Tp x 3 seeds = 12: retried.
    assert_eq!(runner.calls.load(Ordering::Relaxed), 6 + 12);
    assert_eq!((r.ran, r.skipped), (18, 114));
    assert!(
        !cases.join(".tmp-half").exists(),
        "--resume removes stale temporaries"
    );
    assert_eq!(full, tree(&out));
    // A different campaign is refused even with --resume.
    std::fs::write(&path, GRID.replace("seeds = 3", "seeds = 4")).unwrap();
    let e = sweep(&o, &runner).unwrap_err();
    assert!(e.to_string().contains("different campaign"), "{e}");
}

#[test]
fn stats_mpm_matches_the_synthetic_gumbel_location() {
    // The synthetic per-seed maximum tension is exactly Gumbel:
    // W (1 + 0.25 c (1 + 0.15 g)), c = hs f (0.5 + 0.5 (2 pi / tp)), g
    // standard Gumbel: location W (1 + 0.25 c), scale W 0.25 c 0.15.
    let (d, path) = campaign_dir(
        "base_scenario = \"base.toml\"\nseeds = 2000\nseed = 3\n\
         [axes]\nhs_m = [2.0]\ntp_s = [8.0]\ncontrol_mode = [\"none\"]\n",
    );
    let out = d.path().join("out");
    sweep(&opts(&path, &out), &SyntheticRunner::default()).unwrap();
    let (head, rows) = csv_rows(&out.join("stats.csv"));
    let w = liftsim_campaign::synthetic::WEIGHT_N;
    let c = 2.0 * (0.5 + 0.5 * (2.0 * std::f64::consts::PI / 8.0));
    let (mu, beta) = (w * (1.0 + 0.25 * c), w * 0.25 * c * 0.15);
    let mpm: f64 = rows[0][col(&head, "max_wire_tension_n_mpm")]
        .parse()
        .unwrap();
    let mean: f64 = rows[0][col(&head, "max_wire_tension_n_mean")]
        .parse()
        .unwrap();
    let se = 1.053 * beta / 2000f64.sqrt();
    liftsim_validation::check!(
        id: "campaign.stats.campaign_mpm",
        what: "most probable maximum tension of a 2000-seed synthetic campaign (stats.csv, Gumbel MLE)",
        reference: "analytic: the synthetic maxima are exactly Gumbel; MPM = location (in MLE standard errors 1.053 beta / sqrt n)",
        unit: "standard errors",
        measured: (mpm - mu).abs() / se,
        at_most: 4.0,
        "mpm {mpm} vs {mu} (se {se})"
    );
    let mean_exact = mu + 0.577_215_664_901_532_9 * beta;
    liftsim_validation::check!(
        id: "campaign.stats.campaign_mean",
        what: "mean of the per-seed maxima of the same campaign (stats.csv)",
        reference: "analytic: Gumbel mean mu + gamma beta (in standard errors 1.2825 beta / sqrt n)",
        unit: "standard errors",
        measured: (mean - mean_exact).abs() / (1.2825 * beta / 2000f64.sqrt()),
        at_most: 4.0,
    );

    // The most probable minimum of the minima mirrors it.
    let mpmin: f64 = rows[0][col(&head, "min_wire_tension_n_mpm")]
        .parse()
        .unwrap();
    assert!((mpmin - w * (1.0 - 0.25 * c)).abs() < 4.0 * se, "{mpmin}");
}

#[test]
fn operability_limiting_hs_from_a_tension_limit() {
    // One seed, criterion max tension <= 1.5 W: with the synthetic model
    // the limit is reached at c (1 + 0.15 g) = 2 in mode none. Compute
    // each cell's verdict independently from the runner's own summary
    // and check the limiting Hs the tables report.
    let (d, path) = campaign_dir(
        "base_scenario = \"base.toml\"\nseeds = 1\n\
         [axes]\ncontrol_mode = [\"none\", \"heave\"]\n\
         hs_m = { from = 1.0, to = 6.0, step = 0.5 }\ntp_s = [5.0, 9.0, 13.0]\n\
         [criteria]\nmax_tension_n = 309015.0\n",
    );
    let out = d.path().join("out");
    let campaign = Campaign::load(&path).unwrap();
    let plan = Plan::new(&campaign).unwrap();
    let runner = SyntheticRunner::default();
    sweep(&opts(&path, &out), &runner).unwrap();
    let (head, rows) = csv_rows(&out.join("operability.csv"));
    assert_eq!(rows.len(), 2 * 3);
    for row in &rows {
        let mode = &row[col(&head, "control_mode")];
        let tp = &row[col(&head, "tp_s")];
        let mut expect = None;
        for case in plan
            .cases
            .iter()
            .filter(|c| c.labels[0] == *mode && c.labels[1] == *tp)
        {
            let m = runner
                .run(Path::new("base.toml"), &case.overrides, plan.seeds[0])
                .unwrap();
            if m.metrics.max_wire_tension_n <= 309_015.0 {
                expect = case.hs_m;
            } else {
                break;
            }
        }
        let got = &row[col(&head, "limiting_hs_m")];
        assert_eq!(
            *got,
            expect.map(|h| format!("{h}")).unwrap_or_default(),
            "{row:?}"
        );
    }
    // Compensation raises the limit at every Tp.
    let (ghead, grows) = csv_rows(&out.join("gain.csv"));
    let heave = grows
        .iter()
        .find(|r| r[col(&ghead, "control_mode")] == "heave")
        .unwrap();
    assert!(heave[col(&ghead, "gain_vs_none")].parse::<i64>().unwrap() > 0);
}

#[test]
fn keep_timeseries_keeps_each_runs_output() {
    let (d, path) =
        campaign_dir("base_scenario = \"base.toml\"\nseeds = 2\n[axes]\nhs_m = [1.0]\n");
    let out = d.path().join("out");
    let mut o = opts(&path, &out);
    o.keep_timeseries = true;
    sweep(&o, &SyntheticRunner::default()).unwrap();
    assert!(out.join("timeseries/c0000-s00/timeseries.csv").is_file());
    assert!(out.join("timeseries/c0000-s01/timeseries.csv").is_file());
}

#[test]
fn missing_base_scenario_is_a_clear_error() {
    let (d, path) = campaign_dir("base_scenario = \"nope.toml\"\n");
    let e = sweep(
        &opts(&path, &d.path().join("o")),
        &SyntheticRunner::default(),
    )
    .unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("base_scenario") && msg.contains("nope.toml"),
        "{msg}"
    );
}

#[test]
fn peak_memory_of_a_1000_case_campaign() {
    // 1000 cases (10 x 10 x 10) x 1 seed with the synthetic runner;
    // prints the process's peak RSS for docs/performance.md.
    let (d, path) = campaign_dir(
        "base_scenario = \"base.toml\"\nseeds = 1\n\
         [axes]\nhs_m = { from = 0.5, to = 5.0, step = 0.5 }\ntp_s = { from = 4.0, to = 13.0, step = 1.0 }\n\
         [[axis]]\npath = \"wire.diameter_m\"\nvalues = [0.05, 0.055, 0.06, 0.065, 0.07, 0.075, 0.08, 0.085, 0.09, 0.095]\n",
    );
    let out = d.path().join("out");
    let t = std::time::Instant::now();
    let r = sweep(&opts(&path, &out), &SyntheticRunner::default()).unwrap();
    assert_eq!(r.ran, 1000);
    eprintln!(
        "1000-case synthetic campaign: {:.2} s, peak RSS {:?} KiB",
        t.elapsed().as_secs_f64(),
        liftsim_campaign::memory::peak_rss_kib()
    );
}

/// Panics on one case: a bug in a physics crate must not end the campaign.
struct Panicky;

impl CaseRunner for Panicky {
    fn run(&self, b: &Path, o: &[(String, String)], s: u64) -> Result<RunMetrics, String> {
        if o.iter().any(|(k, v)| k == "sea.hs_m" && v == "2.0") {
            panic!("index out of bounds in a physics crate");
        }
        SyntheticRunner::default().run(b, o, s)
    }
}

#[test]
fn a_panicking_run_is_recorded_as_failed() {
    let (d, path) = campaign_dir("base_scenario = \"base.toml\"\n[axes]\nhs_m = [1.0, 2.0, 3.0]\n");
    let out = d.path().join("out");
    let r = sweep(&opts(&path, &out), &Panicky).unwrap();
    assert_eq!((r.ran, r.failed_now), (3, 1));
    let rec = std::fs::read_to_string(out.join("cases/c0001-s00.json")).unwrap();
    assert!(rec.contains("panic: index out of bounds"), "{rec}");
}
