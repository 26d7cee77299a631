//! `cargo xtask results`: the committed results pages are what their
//! committed CSVs give (a stale page fails here), and a changed CSV
//! changes the pages' tables.

use std::path::{Path, PathBuf};

use xtask::results::blocks::Sources;
use xtask::results::{PAGES, RESULTS_DIR, render_pages, results};

/// The first line where `a` and `b` differ, both versions.
fn first_difference(a: &str, b: &str) -> String {
    let (la, lb): (Vec<&str>, Vec<&str>) = (a.lines().collect(), b.lines().collect());
    for i in 0..la.len().max(lb.len()) {
        let (x, y) = (la.get(i), lb.get(i));
        if x != y {
            return format!(
                "line {}:\n  committed: {}\n  generated: {}",
                i + 1,
                x.unwrap_or(&"<none>"),
                y.unwrap_or(&"<none>")
            );
        }
    }
    String::new()
}

#[test]
fn the_committed_pages_match_their_csvs() {
    let root = xtask::validate::workspace_root();
    let pages = render_pages(&root).expect("the results pages render");
    assert_eq!(pages.len(), PAGES.len());
    for p in &pages {
        assert!(
            !p.is_stale(),
            "{} is stale: run `cargo xtask results` and commit the page\n{}",
            p.path.display(),
            first_difference(&p.old, &p.new)
        );
        assert!(
            !xtask::results::markers::names(&p.old).is_empty(),
            "{} has no generated block",
            p.path.display()
        );
    }
}

/// The pages and every CSV and campaign file under `docs/results/`
/// copied to a fresh root.
fn copy_of_the_results() -> tempfile::TempDir {
    let root = xtask::validate::workspace_root();
    let tmp = tempfile::tempdir().unwrap();
    for page in PAGES {
        let to = tmp.path().join(page);
        std::fs::create_dir_all(to.parent().unwrap()).unwrap();
        std::fs::copy(root.join(page), to).unwrap();
    }
    for campaign in std::fs::read_dir(root.join(RESULTS_DIR)).unwrap() {
        let campaign = campaign.unwrap().path();
        if !campaign.is_dir() {
            continue;
        }
        let to_dir = tmp
            .path()
            .join(RESULTS_DIR)
            .join(campaign.file_name().unwrap());
        std::fs::create_dir_all(&to_dir).unwrap();
        for f in std::fs::read_dir(&campaign).unwrap() {
            let f = f.unwrap().path();
            if f.extension().is_some_and(|e| e == "csv" || e == "toml") {
                std::fs::copy(&f, to_dir.join(f.file_name().unwrap())).unwrap();
            }
        }
    }
    tmp
}

/// Sets `column` to `value` in the records of `path` matching `filter`.
fn plant(path: &Path, filter: &[(&str, &str)], column: &str, value: &str) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let headers = r.headers().unwrap().clone();
    let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(&headers).unwrap();
    let mut planted = 0;
    for rec in r.records() {
        let mut rec: Vec<String> = rec.unwrap().iter().map(str::to_owned).collect();
        if filter.iter().all(|(c, v)| rec[col(c)] == *v) {
            rec[col(column)] = value.to_owned();
            planted += 1;
        }
        w.write_record(&rec).unwrap();
    }
    assert_eq!(planted, 1, "{filter:?} in {}", path.display());
    std::fs::write(path, w.into_inner().unwrap()).unwrap();
}

fn page(root: &Path, rel: &str) -> String {
    std::fs::read_to_string(root.join(rel)).unwrap()
}

#[test]
fn a_planted_csv_changes_the_tables() {
    let tmp = copy_of_the_results();
    let root = tmp.path();
    let stats: PathBuf = root.join(RESULTS_DIR).join("thesis/stats.csv");
    let cell = [
        ("feedforward", "position"),
        ("control_mode", "wave-sync"),
        ("sea_state", "SS3"),
    ];
    plant(&stats, &cell, "n_pass", "3");
    plant(&stats, &cell, "max_wire_tension_n_mpm", "987654.3");
    let grid = root.join(RESULTS_DIR).join("operability/gain.csv");
    plant(&grid, &[("control_mode", "heave")], "workable_cells", "77");

    assert!(
        render_pages(root).unwrap().iter().all(|p| p.is_stale()),
        "both pages quote the planted records"
    );
    let stale = results(root, true).unwrap();
    assert_eq!(stale.len(), PAGES.len());
    let before = page(root, "docs/results/campaigns.md");
    let stale = results(root, false).unwrap();
    assert_eq!(stale.len(), PAGES.len(), "written");

    let campaigns = page(root, "docs/results/campaigns.md");
    assert_ne!(campaigns, before);
    assert!(
        campaigns.contains("| position | wave-sync | SS3 | 3 | 987.7 |"),
        "{campaigns}"
    );
    assert!(
        campaigns.contains("| position | wave-sync | 3 of 20 |"),
        "{campaigns}"
    );
    assert!(campaigns.contains("| heave | 77 | 121 |"), "{campaigns}");
    let results_md = page(root, "docs/results.md");
    assert!(
        results_md.contains("| position | wave-sync | 3 / 988 kN /"),
        "{results_md}"
    );
    // Only the generated blocks changed: the text around them is the same.
    let committed = page(
        &xtask::validate::workspace_root(),
        "docs/results/campaigns.md",
    );
    let outside = |t: &str| -> Vec<String> {
        t.lines()
            .filter(|l| !l.starts_with('|'))
            .map(str::to_owned)
            .collect()
    };
    assert_eq!(outside(&campaigns), outside(&committed));
    // Rendering again finds nothing stale.
    assert!(results(root, true).unwrap().is_empty());
}

#[test]
fn a_broken_marker_or_a_missing_csv_is_an_error() {
    let tmp = copy_of_the_results();
    let root = tmp.path();
    let p = root.join("docs/results.md");
    let text = page(root, "docs/results.md");
    let broken = text.replacen("<!-- end thesis/remedies -->", "", 1);
    std::fs::write(&p, broken).unwrap();
    let e = render_pages(root).unwrap_err().to_string();
    assert!(
        e.contains("not closed") || e.contains("inside block"),
        "{e}"
    );

    std::fs::write(&p, &text).unwrap();
    std::fs::remove_file(root.join(RESULTS_DIR).join("thesis/stats.csv")).unwrap();
    let e = render_pages(root).unwrap_err().to_string();
    assert!(e.contains("thesis/stats.csv"), "{e}");
}

#[test]
fn the_deep_water_tables_name_the_criteria_failed() {
    let tmp = copy_of_the_results();
    let root = tmp.path();
    let dir = root.join(RESULTS_DIR).join("deep-water");
    let stats = dir.join("stats.csv");
    let committed = page(root, "docs/results.md");
    assert!(
        committed.contains(
            "**Compensation extends the workable region to Hs 1 m (Tp 7-13 s), \
             Hs 2 m (Tp 9-13 s)**"
        ),
        "{committed}"
    );
    // heave at Hs 2 m Tp 9 s: both seeds now fail the DAF.
    let cell = [("control_mode", "heave"), ("tp_s", "9"), ("hs_m", "2")];
    plant(&stats, &cell, "n_pass", "0");
    plant(&stats, &cell, "operable", "false");
    plant(&stats, &cell, "tension_daf_mean", "1.4567");
    plant(&stats, &cell, "tension_daf_max", "1.5");
    let stale = results(root, false).unwrap();
    assert_eq!(stale.len(), PAGES.len(), "both pages quote the cell");
    let campaigns = page(root, "docs/results/campaigns.md");
    assert!(
        campaigns.contains("| heave | 9 | 2 | 0.34 | 0 of 2 | 0.18 | 0.21 | 1.46 | 0 | 0 | DAF |"),
        "{campaigns}"
    );
    let results_md = page(root, "docs/results.md");
    for expected in [
        "| heave | 9 | pass | DAF | DAF (1 of 2 pass) | slack, DAF |",
        "- `heave`: workable in 7 of 20 cells; beyond `none`: Hs 1 m (Tp 7-13 s), \
         Hs 2 m (Tp 11-13 s).",
        "**Compensation extends the workable region to Hs 1 m (Tp 7-13 s), \
         Hs 2 m (Tp 11-13 s)**",
        "| heave | DAF | <= 1.3 | 1.06-3.38 | Hs 2 m (Tp 5-9 s), Hs 3-4 m (every Tp) |",
    ] {
        assert!(results_md.contains(expected), "{expected}\n{results_md}");
    }
    // heave-only fails the hold heave there: now no mode works in it.
    assert!(
        results_md.contains("No mode is workable at Hs 2 m (Tp 5-9 s), Hs 3-4 m (every Tp)."),
        "{results_md}"
    );

    // A stricter limit in the campaign file moves the verdicts: a
    // stats.csv that still calls the cells operable contradicts it.
    let toml = dir.join("campaign.toml");
    let text = std::fs::read_to_string(&toml).unwrap();
    let stricter = text.replace(
        "metric = \"hold_heave_amplitude_m\"\nmax = 0.5",
        "metric = \"hold_heave_amplitude_m\"\nmax = 0.2",
    );
    assert_ne!(stricter, text);
    std::fs::write(&toml, stricter).unwrap();
    let e = render_pages(root).unwrap_err().to_string();
    assert!(e.contains("operable = true, yet"), "{e}");
    assert!(e.contains("hold heave"), "{e}");

    // A record failing no criterion the file gives is an error, as is a
    // missing campaign file.
    std::fs::write(&toml, text).unwrap();
    plant(
        &stats,
        &[("control_mode", "heave"), ("tp_s", "9"), ("hs_m", "1")],
        "n_pass",
        "1",
    );
    let e = render_pages(root).unwrap_err().to_string();
    assert!(e.contains("no criterion"), "{e}");
    std::fs::remove_file(&toml).unwrap();
    let e = render_pages(root).unwrap_err().to_string();
    assert!(e.contains("deep-water/campaign.toml"), "{e}");
}

/// A synthetic Hs-Tp landing grid (Hs 1-2 m x Tp 6-10 s x none / heave,
/// 2 seeds, hold heave <= 0.5 m and DAF <= 1.3) under `dir/synthetic/`:
/// `hold(mode, hs, tp)` and `daf(mode, hs, tp)` give both seeds' value.
fn synthetic_grid(
    dir: &Path,
    hold: &dyn Fn(&str, f64, f64) -> f64,
    daf: &dyn Fn(&str, f64, f64) -> f64,
) {
    let d = dir.join("synthetic");
    std::fs::create_dir_all(&d).unwrap();
    std::fs::write(
        d.join("campaign.toml"),
        "name = \"synthetic\"\nbase_scenario = \"x.toml\"\nseeds = 2\n\
         [criteria]\npass_fraction = 1.0\n\
         [[criteria.metric]]\nmetric = \"hold_heave_amplitude_m\"\nmax = 0.5\n\
         [[criteria.metric]]\nmetric = \"tension_daf\"\nmax = 1.3\n",
    )
    .unwrap();
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record([
        "case_index",
        "control_mode",
        "tp_s",
        "hs_m",
        "n_seeds",
        "n_failed",
        "n_pass",
        "operable",
        "hold_heave_amplitude_m_mean",
        "hold_heave_amplitude_m_max",
        "tension_daf_mean",
        "tension_daf_max",
        "saturation_events_max",
    ])
    .unwrap();
    let mut i = 0;
    for mode in ["none", "heave"] {
        for tp in [6.0, 8.0, 10.0] {
            for hs in [1.0, 2.0] {
                let (h, f) = (hold(mode, hs, tp), daf(mode, hs, tp));
                let ok = h <= 0.5 && f <= 1.3;
                let sat = if mode == "heave" && f > 1.3 { 3 } else { 0 };
                w.write_record([
                    i.to_string(),
                    mode.to_owned(),
                    tp.to_string(),
                    hs.to_string(),
                    "2".to_owned(),
                    "0".to_owned(),
                    if ok { "2" } else { "0" }.to_owned(),
                    ok.to_string(),
                    h.to_string(),
                    h.to_string(),
                    f.to_string(),
                    f.to_string(),
                    sat.to_string(),
                ])
                .unwrap();
                i += 1;
            }
        }
    }
    std::fs::write(d.join("stats.csv"), w.into_inner().unwrap()).unwrap();
}

#[test]
fn the_workable_statement_follows_a_synthetic_grid() {
    let tmp = tempfile::tempdir().unwrap();
    let sources = Sources::new(tmp.path().to_owned());
    // none: the hold heave grows with Hs and Tp, fails at Hs 2 m Tp 8-10 s;
    // heave: the hold heave is small, the DAF fails at Hs 2 m Tp 10 s.
    let hold = |m: &str, hs: f64, tp: f64| {
        if m == "none" {
            0.2 * hs * tp / 6.0
        } else {
            0.1
        }
    };
    let daf = |m: &str, hs: f64, tp: f64| {
        if m == "none" {
            1.0 + 0.1 * hs
        } else {
            1.0 + 0.1 * hs * tp / 6.0
        }
    };
    synthetic_grid(tmp.path(), &hold, &daf);
    let text = sources.render("synthetic/workable").unwrap();
    for expected in [
        "A cell is workable when both its seeds meet every criterion of `campaign.toml` \
         (hold heave <= 0.5 m, DAF <= 1.3).",
        "- Without compensation (`none`): workable at Hs 1 m (every Tp), Hs 2 m (Tp 6 s), \
         4 of 6 cells.",
        "- `heave`: workable in 5 of 6 cells; beyond `none`: Hs 2 m (Tp 8 s).",
        "**Compensation extends the workable region to Hs 2 m (Tp 8 s)**",
        "No mode is workable at Hs 2 m (Tp 10 s).",
        "in at least one seed with `heave` at Hs 2 m (Tp 10 s).",
    ] {
        assert!(text.contains(expected), "{expected}\n{text}");
    }
    let table = sources.render("synthetic/binding").unwrap();
    for expected in [
        "| none | hold heave | <= 0.5 m | 0.20-0.67 m | Hs 2 m (Tp 8-10 s) | Hs 2 m (Tp 8-10 s) |",
        "| none | DAF | <= 1.3 | 1.10-1.20 | no cell | no cell |",
        "| heave | hold heave | <= 0.5 m | 0.10 m | no cell | no cell |",
        "| heave | DAF | <= 1.3 | 1.10-1.33 | Hs 2 m (Tp 10 s) | Hs 2 m (Tp 10 s) |",
    ] {
        assert!(table.contains(expected), "{expected}\n{table}");
    }

    // heave fails the DAF at Hs 1 m Tp 6 s too, where none works, and
    // none fails the hold heave at Hs 2 m Tp 10 s together with the DAF.
    let daf2 = |m: &str, hs: f64, tp: f64| {
        if m == "heave" && hs == 1.0 && tp == 6.0 {
            1.4
        } else if m == "none" && hs == 2.0 && tp == 10.0 {
            1.35
        } else {
            daf(m, hs, tp)
        }
    };
    synthetic_grid(tmp.path(), &hold, &daf2);
    let text = sources.render("synthetic/workable").unwrap();
    for expected in [
        "- `heave`: workable in 4 of 6 cells; beyond `none`: Hs 2 m (Tp 8 s); \
         not workable where `none` is: Hs 1 m (Tp 6 s).",
        "with `heave` at Hs 1 m (Tp 6 s), Hs 2 m (Tp 10 s).",
    ] {
        assert!(text.contains(expected), "{expected}\n{text}");
    }
    let table = sources.render("synthetic/binding").unwrap();
    assert!(
        table.contains(
            "| none | hold heave | <= 0.5 m | 0.20-0.67 m | Hs 2 m (Tp 8-10 s) | Hs 2 m (Tp 8 s) |"
        ),
        "{table}"
    );

    // Compensation that adds nothing says so.
    synthetic_grid(tmp.path(), &|_, _, _| 0.1, &|_, _, _| 1.1);
    let text = sources.render("synthetic/workable").unwrap();
    assert!(
        text.contains("**Compensation does not extend the workable region** of `none`.")
            && text.contains("(`none`): workable in every cell, 6 of 6 cells.")
            && text.contains("beyond `none`: no cell.")
            && text.contains("Every cell is workable in some mode.")
            && text.contains(
                "The winch reaches a drive limit (speed, acceleration, torque or \
                              power) in at least one seed in no cell."
            ),
        "{text}"
    );
}

/// `cargo xtask results --check` exits 1 and names the page while a
/// generated block is stale, leaves the page as it is, and exits 0 once
/// `cargo xtask results` has rewritten it.
#[test]
fn check_fails_while_a_generated_block_is_stale() {
    let tmp = copy_of_the_results();
    let root = tmp.path();
    let run = |args: &[&str]| {
        let mut all = vec!["results", "--root", root.to_str().unwrap()];
        all.extend_from_slice(args);
        liftsim_testkit::cli::run_cli_in(env!("CARGO_BIN_EXE_xtask"), root, &all)
    };
    let o = run(&["--check"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(String::from_utf8_lossy(&o.stdout).contains("up to date"));

    let p = root.join("docs/results.md");
    let fresh = page(root, "docs/results.md");
    let edited = fresh.replacen(
        "- `heave`: workable in 8 of 20 cells;",
        "- `heave`: workable in 9 of 20 cells;",
        1,
    );
    assert_ne!(edited, fresh, "the page has the deep-water statement");
    std::fs::write(&p, &edited).unwrap();
    let o = run(&["--check"]);
    assert_eq!(o.status.code(), Some(1));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("stale: docs/results.md"), "{out}");
    assert!(!out.contains("campaigns.md"), "{out}");
    assert_eq!(
        page(root, "docs/results.md"),
        edited,
        "--check writes nothing"
    );

    let o = run(&[]);
    assert_eq!(o.status.code(), Some(0));
    assert_eq!(page(root, "docs/results.md"), fresh);
    assert_eq!(run(&["--check"]).status.code(), Some(0));
}
