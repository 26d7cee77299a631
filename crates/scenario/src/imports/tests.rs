//! The scenario's RAO imports on real files: the `[vessel.import]` options
//! reach the importer, a refusal is blamed on the option or on `rao_file`
//! with its line, and the sea's directions must lie within the headings a
//! one-heading (head-sea) table covers.

use std::path::{Path, PathBuf};

use crate::{FileCheck, Origin, ScenarioError, load_scenario};

fn fixture(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../vessel-rao/tests/data")
        .join(name);
    crate::bundled::normalise(&p).display().to_string()
}

fn bundled_vessel(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/vessels")
        .join(name);
    crate::bundled::normalise(&p).display().to_string()
}

/// A scenario file in a temporary directory: `[sea]` heading on line 5.
struct Case {
    _dir: tempfile::TempDir,
    path: PathBuf,
}

fn case(sea_heading_deg: f64, sea_extra: &str, vessel: &str) -> Case {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("s.toml");
    std::fs::write(
        &path,
        format!(
            "[sea]\nkind = \"pierson-moskowitz\"\nhs_m = 3.0\nwp_rad_s = 1.05\nheading_deg = \
             {sea_heading_deg}\n{sea_extra}[vessel]\n{vessel}"
        ),
    )
    .unwrap();
    Case { _dir: dir, path }
}

fn one_heading(sea_heading_deg: f64, sea_extra: &str, vessel_extra: &str) -> Case {
    case(
        sea_heading_deg,
        sea_extra,
        &format!(
            "rao_file = \"{}\"\n{vessel_extra}",
            fixture("one_heading.4")
        ),
    )
}

fn load(c: &Case, sets: &[&str]) -> Result<crate::Scenario, ScenarioError> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    load_scenario(&c.path, &sets, FileCheck::Check)
}

fn field(r: Result<crate::Scenario, ScenarioError>) -> crate::FieldError {
    match r {
        Err(ScenarioError::Field(f)) => *f,
        other => panic!("expected a field error, got {other:?}"),
    }
}

#[test]
fn a_head_sea_table_takes_head_seas_and_records_what_it_used() {
    let s = load(&one_heading(180.0, "", ""), &[]).unwrap();
    assert_eq!(s.imports.len(), 1);
    let imp = &s.imports[0];
    assert_eq!(imp.section, "vessel");
    assert_eq!(imp.covered, "180 deg");
    assert_eq!(imp.headings_deg, [180.0]);
    assert_eq!(imp.frequencies, 43);
    assert!(imp.provenance.file.ends_with("one_heading.4"));
    // Within the tolerance (5 deg) of the one heading; the vessel's
    // heading counts: sea 210 against a bow at 30 is a head sea.
    load(&one_heading(184.0, "", ""), &[]).unwrap();
    let c = case(
        210.0,
        "",
        &format!(
            "rao_file = \"{}\"\nheading_deg = 30.0\n",
            fixture("one_heading.4")
        ),
    );
    load(&c, &[]).unwrap();
    // Without the file check nothing is imported.
    let s = load_scenario(&one_heading(90.0, "", "").path, &[], FileCheck::Skip).unwrap();
    assert!(s.imports.is_empty());
}

#[test]
fn a_heading_outside_the_table_names_sea_heading_deg_its_line_and_the_range() {
    let c = one_heading(150.0, "", "");
    let e = field(load(&c, &[]));
    assert_eq!(e.path, "sea.heading_deg");
    assert_eq!(e.value, "150");
    assert_eq!(e.origin, Origin::File { line: Some(5) });
    for want in [
        "the waves travel towards 150 deg relative to the bow of [vessel]",
        "(sea.heading_deg - vessel.heading_deg = 150 - 0)",
        "one_heading.4 covers: 180 deg (tolerance 5 deg)",
    ] {
        assert!(e.allowed.contains(want), "{want:?} not in {e}");
    }
    assert!(
        e.to_string()
            .starts_with(&format!("{}:5: sea.heading_deg = 150: ", c.path.display()))
    );
    // The bow turned instead of the sea: the same relative heading.
    let c = case(
        180.0,
        "",
        &format!(
            "rao_file = \"{}\"\nheading_deg = 30.0\n",
            fixture("one_heading.4")
        ),
    );
    let e = field(load(&c, &[]));
    assert!(
        e.allowed.contains("towards 150 deg") && e.allowed.contains("= 180 - 30"),
        "{e}"
    );
    // Given with --set: named as such.
    let e = field(load(&one_heading(180.0, "", ""), &["sea.heading_deg=90"]));
    assert_eq!(
        (e.path.as_str(), &e.origin),
        ("sea.heading_deg", &Origin::Set)
    );
}

#[test]
fn a_spread_sea_needs_every_direction_bin_covered() {
    let e = field(load(&one_heading(180.0, "spreading = 4.0\n", ""), &[]));
    assert_eq!(e.path, "sea.heading_deg");
    assert!(
        e.allowed.contains("(sea.heading_deg - vessel.heading_deg = 180 - 0) with sea.spreading = 4, whose direction bins reach 12 deg relative to the bow, outside the headings that")
            && e.allowed.contains("a spread sea needs a table that covers its direction bins"),
        "{e}"
    );
    // A table covering the full circle takes it.
    let c = case(
        180.0,
        "spreading = 4.0\n",
        &format!(
            "rao_file = \"{}\"\n",
            bundled_vessel("construction_vessel.json")
        ),
    );
    let s = load(&c, &[]).unwrap();
    assert_eq!(s.imports[0].covered, "the full circle");
}

#[test]
fn import_options_reach_the_importer_and_its_refusals_have_a_line() {
    // A ULEN the long-wave check shows to be wrong: blamed on the option.
    let c = one_heading(180.0, "", "[vessel.import]\nulen_m = 0.1\n");
    let e = field(load(&c, &[]));
    assert_eq!(e.path, "vessel.import.ulen_m");
    assert_eq!(e.value, "0.1");
    assert_eq!(e.origin, Origin::File { line: Some(9) });
    assert!(
        e.allowed
            .contains("the rotations look scaled by a wrong ULEN"),
        "{e}"
    );
    // Turned off, the same file imports, and the provenance says so.
    let c = one_heading(
        180.0,
        "",
        "[vessel.import]\nulen_m = 0.1\nlong_wave_check = false\n",
    );
    let s = load(&c, &[]).unwrap();
    let p = &s.imports[0].provenance;
    assert_eq!(p.ulen_m.as_ref().unwrap().value, 0.1);
    assert!(matches!(
        p.long_wave_check,
        vessel_rao::options::LongWaveOutcome::Skipped(_)
    ));
    // A refusal about the file itself: blamed on rao_file (line 7).
    let c = one_heading(
        180.0,
        "",
        "[vessel.import]\nperiod_column = \"frequency\"\n",
    );
    let e = field(load(&c, &[]));
    assert_eq!(e.path, "vessel.import.period_column");
    let c = one_heading(180.0, "", "[vessel.import]\nheader_lines = 100000\n");
    let e = field(load(&c, &[]));
    assert_eq!(e.path, "vessel.import.header_lines");
    assert_eq!(e.origin, Origin::File { line: Some(9) });
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.4");
    std::fs::write(&bad, "10.0 180.0 1 1.0 0.0 1.0 0.0\n").unwrap();
    let c = case(180.0, "", &format!("rao_file = \"{}\"\n", bad.display()));
    let e = field(load(&c, &[]));
    assert_eq!(e.path, "vessel.rao_file");
    assert_eq!(e.origin, Origin::File { line: Some(7) });
    assert!(
        e.allowed.contains("bad.4:1:") && e.allowed.contains("solved_modes"),
        "{e}"
    );
}

#[test]
fn import_values_are_checked_by_toml_path_before_any_file_is_read() {
    let c = one_heading(180.0, "", "[vessel.import]\nwater_depth_m = -3.0\n");
    let e = field(load(&c, &[]));
    assert_eq!(
        (e.path.as_str(), e.value.as_str(), &e.origin),
        (
            "vessel.import.water_depth_m",
            "-3",
            &Origin::File { line: Some(9) }
        )
    );
    let c = one_heading(180.0, "", "[vessel.import]\nulen = 2.0\n");
    let e = field(load(&c, &[]));
    assert_eq!(e.path, "vessel.import.ulen");
    assert!(
        e.allowed.contains("unknown field; allowed here: ulen_m"),
        "{e}"
    );
    let c = one_heading(180.0, "", "[vessel.import]\nsolved_modes = [\"bob\"]\n");
    let e = field(load(&c, &[]));
    assert!(e.path.starts_with("vessel.import.solved_modes"), "{e}");
    assert!(e.allowed.contains("\"surge\""), "{e}");
}

#[test]
fn the_second_vessel_is_imported_and_checked_against_its_own_bow() {
    let second = |heading_deg: f64| {
        format!(
            "rao_file = \"{}\"\n[second_vessel]\nrao_file = \"{}\"\noffset_m = [0.0, 40.0, 0.0]\n\
             heading_deg = {heading_deg}\nlanding_point_body_m = [0.0, 0.0, -3.0]\n\
             [second_vessel.import]\nwater_depth_m = inf\n",
            bundled_vessel("construction_vessel.json"),
            fixture("one_heading.4")
        )
    };
    let s = load(&case(180.0, "", &second(0.0)), &[]).unwrap();
    let sections: Vec<&str> = s.imports.iter().map(|i| i.section).collect();
    assert_eq!(sections, ["vessel", "second_vessel"]);
    assert_eq!(s.imports[1].covered, "180 deg");
    let e = field(load(&case(180.0, "", &second(30.0)), &[]));
    assert_eq!(e.path, "sea.heading_deg");
    assert!(
        e.allowed.contains(
            "towards 150 deg relative to the bow of [second_vessel] (sea.heading_deg - \
             second_vessel.heading_deg = 180 - 30)"
        ),
        "{e}"
    );
}

#[test]
fn the_run_builds_the_vessel_from_the_table_the_check_read() {
    // The checked scenario keeps its table: the vessel builds from it with
    // the file gone, the same vessel as from the file.
    let dir = tempfile::tempdir().unwrap();
    let rao = dir.path().join("vessel.json");
    std::fs::copy(bundled_vessel("construction_vessel.json"), &rao).unwrap();
    let c = case(225.0, "", &format!("rao_file = \"{}\"\n", rao.display()));
    let s = load(&c, &[]).unwrap();
    let from_file = crate::build::engine_setup(&s).unwrap().0.vessel;
    std::fs::remove_file(&rao).unwrap();
    let kept = crate::build::engine_setup(&s).unwrap().0.vessel;
    let t = 12.3;
    use liftsim_core::vessel::VesselMotion;
    assert_eq!(kept.state_at(t), from_file.state_at(t));
    // A section that names another file than the kept table's reads it.
    let mut other = s.clone();
    other.vessel.rao_file = Some(PathBuf::from(bundled_vessel("cargo_barge.json")));
    let barge = crate::build::engine_setup(&other).unwrap().0.vessel;
    assert_ne!(barge.state_at(t), kept.state_at(t));
    // And a table the check did not read is read (here: gone, an error).
    let mut unchecked = s.clone();
    unchecked.imports.clear();
    assert!(crate::build::engine_setup(&unchecked).is_err());
}
