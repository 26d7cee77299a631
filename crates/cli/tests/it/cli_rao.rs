//! `liftsim rao` end to end: the real binary on the bundled vessel files.

use liftsim_testkit::cli::{run_cli, run_cli_ok, stderr};
use liftsim_testkit::models::vessel_file as data;

const BIN: &str = env!("CARGO_BIN_EXE_liftsim");

/// Runs `liftsim` with `args`, expecting exit code 2; its stderr.
fn refused(args: &[&str]) -> String {
    let o = run_cli(BIN, args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    stderr(&o)
}

fn fields(line: &str) -> Vec<String> {
    line.split(',').map(str::to_string).collect()
}

#[test]
fn single_frequency_rows_match_the_library() {
    let file = data("construction_vessel.json");
    let out = run_cli_ok(
        BIN,
        &[
            "rao",
            file.to_str().unwrap(),
            "--omega",
            "0.6",
            "--heading",
            "120",
            "--point=-5,20,-25",
        ],
    );
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "dof,unit,amplitude,phase_deg,re,im");
    assert_eq!(lines.len(), 8, "header, six DOFs, point_up:\n{out}");
    let table = vessel_rao::json::read_json(&file).unwrap();
    let r = table.rao_deg(0.6, 120.0).unwrap();
    for (j, line) in lines[1..7].iter().enumerate() {
        let f = fields(line);
        assert_eq!(f[0], vessel_rao::Dof::ALL[j].name());
        let re: f64 = f[4].parse().unwrap();
        let im: f64 = f[5].parse().unwrap();
        let amp: f64 = f[2].parse().unwrap();
        assert!((re - r[j].re).abs() < 1e-12 && (im - r[j].im).abs() < 1e-12);
        assert!((amp - r[j].norm()).abs() < 1e-12);
    }
    // point_up = -(heave + roll y - pitch x) with (x, y) = (-5, 20).
    let f = fields(lines[7]);
    assert_eq!(f[0], "point_up");
    let want = -(r[2] + r[3] * 20.0 - r[4] * -5.0);
    let re: f64 = f[4].parse().unwrap();
    let im: f64 = f[5].parse().unwrap();
    assert!((re - want.re).abs() < 1e-12 && (im - want.im).abs() < 1e-12);
}

#[test]
fn curve_as_csv_from_a_wamit_file() {
    let file = data("cargo_barge.4");
    let out = run_cli_ok(BIN, &["rao", file.to_str().unwrap(), "--heading", "90"]);
    let lines: Vec<&str> = out.lines().collect();
    let header = fields(lines[0]);
    assert_eq!(header[0], "omega_rad_s");
    assert_eq!(header.len(), 2 + 6 * 4);
    assert!(header.contains(&"roll_amp_rad_m".to_string()));
    let table = vessel_rao::bundled::cargo_barge().unwrap();
    assert_eq!(lines.len() - 1, table.omega_rad_s().len());
    // Long-wave heave at the first frequency: amplitude near 1.
    let first = fields(lines[1]);
    let heave_amp: f64 = first[2 + 2 * 4].parse().unwrap();
    assert!((heave_amp - 1.0).abs() < 0.01, "{heave_amp}");
}

#[test]
fn errors_exit_2_with_a_message() {
    let err = refused(&["rao", "/nonexistent/vessel.json"]);
    assert!(err.contains("/nonexistent/vessel.json"), "{err}");
    let file = data("construction_vessel.json");
    let f = file.to_str().unwrap();
    let err = refused(&["rao", f, "--omega", "-1"]);
    assert!(err.contains("--omega"), "{err}");
    let err = refused(&["rao", f, "--point", "1,2"]);
    assert!(err.contains("x,y,z"), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.4");
    std::fs::write(
        &bad,
        "10.0 0.0 1 1.0 0.0 1.0 0.0\n10.0 0.0 1 1.0 0.0 1.0 0.0\n",
    )
    .unwrap();
    let err = refused(&["rao", bad.to_str().unwrap()]);
    assert!(
        err.contains("bad.4:2:") && err.contains("duplicated row"),
        "{err}"
    );
    let txt = dir.path().join("vessel.txt");
    std::fs::write(&txt, "x").unwrap();
    let err = refused(&["rao", txt.to_str().unwrap()]);
    assert!(err.contains("extension"), "{err}");
}
