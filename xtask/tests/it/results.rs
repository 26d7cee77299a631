//! `cargo xtask results`: the committed results pages are what their
//! committed CSVs give (a stale page fails here), and a changed CSV
//! changes the pages' tables.

use std::path::{Path, PathBuf};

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

/// The pages and every CSV under `docs/results/` copied to a fresh root.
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
            if f.extension().is_some_and(|e| e == "csv") {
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
