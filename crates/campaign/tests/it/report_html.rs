//! `report.html` in headless Chromium: a real campaign's report loads
//! without a single console message (an error or an uncaught exception
//! is one; report.js writes none otherwise), draws every section and
//! marks itself ready.
//!
//! Chromium is Debian's `chromium` package (`apt-get install chromium`;
//! `.ci/run` installs it when it can), or the browser named by
//! `LIFTSIM_CHROMIUM`. Without one the test fails and says so.

use std::path::{Path, PathBuf};
use std::process::Command;

use liftsim_campaign::reports::ReportOptions;
use liftsim_campaign::{Shard, SimRunner, SweepOptions, sweep};

/// The headless browser: `$LIFTSIM_CHROMIUM`, else the first of the usual
/// names on the PATH.
fn chromium() -> PathBuf {
    if let Some(p) = std::env::var_os("LIFTSIM_CHROMIUM") {
        return PathBuf::from(p);
    }
    let path = std::env::var_os("PATH").unwrap_or_default();
    for name in ["chromium", "chromium-browser", "google-chrome", "chrome"] {
        for dir in std::env::split_paths(&path) {
            let p = dir.join(name);
            if p.is_file() {
                return p;
            }
        }
    }
    panic!(
        "no headless Chromium for the report.html test: install Debian's `chromium` \
         package (apt-get install chromium; .ci/run does when it runs as root or with \
         sudo) or set LIFTSIM_CHROMIUM to a Chromium or Chrome executable"
    );
}

/// Loads `page` in headless Chromium; returns (DOM after the scripts ran,
/// the console messages).
fn load(page: &Path) -> (String, Vec<String>) {
    let profile = tempfile::tempdir().unwrap();
    let out = Command::new(chromium())
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=5000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg("--dump-dom")
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("start chromium");
    assert!(
        out.status.success(),
        "chromium exited with {}: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    let console = String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter(|l| l.contains(":CONSOLE"))
        .map(str::to_owned)
        .collect();
    (String::from_utf8_lossy(&out.stdout).into_owned(), console)
}

#[test]
fn report_html_loads_in_headless_chromium_without_console_errors() {
    let dir = tempfile::tempdir().unwrap();
    let base = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/scenarios/thesis-ss5.toml")
        .canonicalize()
        .unwrap();
    let campaign = dir.path().join("c.toml");
    std::fs::write(
        &campaign,
        format!(
            r#"name = "report-check"
base_scenario = "{}"
seed = 3
seeds = 2
baseline_mode = "none"

[set]
"sea.kind" = "jonswap"
"simulation.duration_s" = 20.0

[paths]
period_as = "wp_rad_s"

[axes]
control_mode = ["none", "heave"]
hs_m = [1.0, 3.0]
tp_s = [7.0, 10.0]

[criteria]
no_slack = true
max_tension_n = 300000.0
"#,
            base.display()
        ),
    )
    .unwrap();
    let out = dir.path().join("out");
    let opts = SweepOptions {
        campaign: campaign.clone(),
        out: out.clone(),
        jobs: Some(2),
        shard: Shard::ALL,
        resume: false,
        quiet: true,
        keep_timeseries: false,
        report: ReportOptions {
            series: vec!["c0003-s01".to_owned(), "c0006-s00".to_owned()],
        },
    };
    let r = sweep(&opts, &SimRunner::new("sea.seed")).unwrap();
    assert_eq!(r.failed_now, 0, "{r:?}");
    let page = out.join("report.html");
    assert!(r.reports.files.iter().any(|f| f == "report.html"), "{r:?}");

    let (dom, console) = load(&page);
    assert!(console.is_empty(), "console messages: {console:#?}");
    assert!(
        dom.contains("data-ready=\"yes\""),
        "the page did not finish: {dom}"
    );
    // The error box stays hidden (report.js shows script errors there).
    assert!(
        dom.contains("<div id=\"errors\" hidden=\"\"></div>"),
        "the page shows an error: {dom}"
    );
    for id in [
        "campaign",
        "operability",
        "limiting-hs",
        "stats",
        "timeseries",
    ] {
        assert!(
            dom.contains(&format!("<section id=\"{id}\"")),
            "no section {id}"
        );
    }
    // Two heat maps (one per mode), the limiting-Hs chart and the time
    // series plots are SVG; the stats table has a header per column.
    assert!(dom.matches("<svg").count() >= 4, "{dom}");
    assert!(dom.contains("<table class=\"stats\""), "{dom}");
    assert!(dom.contains("title=\"sort by n_seeds\""), "{dom}");
    assert!(
        dom.contains("c0003-s01") && dom.contains("c0006-s00"),
        "{dom}"
    );
    // Self-contained: nothing loaded from a file or the network.
    let html = std::fs::read_to_string(&page).unwrap();
    for needle in ["src=\"", "href=\"", "@import", "url("] {
        assert!(!html.contains(needle), "report.html references `{needle}`");
    }
}

#[test]
fn the_console_check_sees_an_uncaught_error() {
    let dir = tempfile::tempdir().unwrap();
    let page = dir.path().join("bad.html");
    std::fs::write(
        &page,
        "<!DOCTYPE html><html><body><script>noSuchFunction();</script></body></html>",
    )
    .unwrap();
    let (_, console) = load(&page);
    assert!(
        console.iter().any(|l| l.contains("noSuchFunction")),
        "{console:#?}"
    );
}
