//! `liftsim rao` end to end: the real binary on the bundled vessel files
//! and on vessel-rao's fixtures (and edited copies of them): the import
//! flags reach the importer, `--info` says what was used and where it came
//! from, and every refusal exits 2 with one line naming the file, the line
//! where there is one, and the option.

use std::path::PathBuf;

use liftsim_testkit::cli::{run_cli, run_cli_ok, stderr};
use liftsim_testkit::models::vessel_file as data;

const BIN: &str = env!("CARGO_BIN_EXE_liftsim");

/// Runs `liftsim` with `args`, expecting exit code 2; its stderr.
fn refused(args: &[&str]) -> String {
    let o = run_cli(BIN, args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    stderr(&o)
}

/// Runs `liftsim` with `args`: exit code, stdout, stderr.
fn liftsim(args: &[&str]) -> (i32, String, String) {
    let o = run_cli(BIN, args);
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        stderr(&o),
    )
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

// ---- The import options on the command line, and every refusal. ----

/// A vessel-rao test fixture.
fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../vessel-rao/tests/data")
        .join(name)
}

/// hand_made.4 (ULEN 2 m; blocks PER = 100, 10, -1, 0 s), its lines
/// (line 37 is empty).
fn hand_made_lines() -> Vec<String> {
    std::fs::read_to_string(fixture("hand_made.4"))
        .unwrap()
        .lines()
        .map(str::to_string)
        .collect()
}

/// The 7 columns of a row (empty for an empty line).
fn cols(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

/// A WAMIT run in a temporary directory: `v.4` and optional companions.
struct Run {
    dir: tempfile::TempDir,
}

impl Run {
    fn new(four: &[String]) -> Self {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("v.4"), four.join("\n") + "\n").unwrap();
        Self { dir }
    }
    fn with(self, ext: &str, text: &str) -> Self {
        std::fs::write(self.dir.path().join(format!("v.{ext}")), text).unwrap();
        self
    }
    fn four(&self) -> String {
        self.dir.path().join("v.4").display().to_string()
    }
    fn rao(&self, args: &[&str]) -> (i32, String, String) {
        let f = self.four();
        let mut a = vec!["rao", f.as_str()];
        a.extend_from_slice(args);
        liftsim(&a)
    }
}

/// Exit 2, one line on stderr, no panic, no stdout, every needle present.
fn refused_with(r: (i32, String, String), needles: &[&str]) -> String {
    let (code, out, err) = r;
    assert_eq!(code, 2, "stderr: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "not one line: {err}");
    assert!(out.is_empty(), "stdout on error: {out}");
    for n in needles {
        assert!(err.contains(n), "missing {n:?} in: {err}");
    }
    err
}

/// Line (1-based) of the first row of `lines` starting with `prefix`.
fn line_of(lines: &[String], prefix: &str) -> usize {
    lines
        .iter()
        .position(|l| l.trim_start().starts_with(prefix))
        .unwrap()
        + 1
}

#[test]
fn import_options_reach_the_importer_and_info_says_where_each_came_from() {
    let run = Run::new(&hand_made_lines()).with(
        "out",
        " Gravity:     9.80665                Length scale:        2.00000\n Water depth:        infinite\n",
    );
    let (code, out, err) = run.rao(&["--info"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.starts_with(&format!("file: {} (WAMIT .4 motion RAOs)", run.four())),
        "{out}"
    );
    assert!(
        out.contains("read with: ") && out.contains("v.out"),
        "{out}"
    );
    assert!(
        out.contains("ULEN                   2 m") && out.contains("v.out line 1: Length scale]"),
        "{out}"
    );
    assert!(out.contains("long-wave check        passed"), "{out}");
    assert!(
        out.contains(
            "frequencies            3 from 0.0000 to 0.6283 rad/s (periods inf to 10.0000 s)"
        ),
        "{out}"
    );
    // BETA 0, 90, 180 are liftsim 0, 270, 180, mirrored: the full circle.
    assert!(
        out.contains(
            "headings               3 tabulated: 0, 180, 270 deg (and their mirror images)"
        ),
        "{out}"
    );
    assert!(
        out.contains("covered headings       the full circle"),
        "{out}"
    );
    // The user's options override the .out and say so.
    let (code, out, err) = run.rao(&[
        "--info",
        "--ulen",
        "2",
        "--water-depth",
        "inf",
        "--mirror",
        "true",
        "--period-column",
        "period",
        "--header-lines",
        "0",
        "--xbody=0,0,0",
        "--solved-modes",
        "surge,sway,heave,roll,pitch,yaw",
        "--free-floating",
        "true",
        "--long-wave-check",
        "true",
    ]);
    assert_eq!(code, 0, "{err}");
    for row in [
        "ULEN",
        "first column",
        "header lines",
        "solved modes",
        "body origin (global)",
        "water depth",
        "mirror port-starboard",
        "free floating",
    ] {
        let line = out
            .lines()
            .find(|l| l.trim_start().starts_with(row))
            .unwrap_or_else(|| panic!("{row}: {out}"));
        assert!(line.ends_with("[user option]"), "{line}");
    }
    // --info is not combined with the table's own options.
    let (code, _, err) = run.rao(&["--info", "--omega", "0.5"]);
    assert_eq!(code, 2, "{err}");
    // The same table as the library reads with the same options.
    let (code, out, err) = run.rao(&["--omega", "0.6", "--heading", "90", "--ulen", "4"]);
    assert_eq!(code, 0, "{err}");
    let t = vessel_rao::import_table(
        std::path::Path::new(&run.four()),
        &vessel_rao::ImportOptions {
            ulen_m: Some(4.0),
            ..Default::default()
        },
    )
    .unwrap()
    .table;
    let roll: f64 = fields(out.lines().nth(4).unwrap())[4].parse().unwrap();
    assert_eq!(roll, t.rao_deg(0.6, 90.0).unwrap()[3].re);
}

#[test]
fn generalized_modes_are_skipped_with_a_note_on_stderr() {
    let mut lines = hand_made_lines();
    let extra: Vec<String> = lines
        .iter()
        .filter(|l| cols(l).get(2) == Some(&"6"))
        .map(|l| l.replacen("   6 ", "   7 ", 1))
        .collect();
    lines.extend(extra);
    let run = Run::new(&lines);
    let (code, out, err) = run.rao(&["--ulen", "2"]);
    assert_eq!(code, 0, "{err}");
    assert!(!out.is_empty());
    assert!(
        err.starts_with(&format!("note: {}: modes I = 7 skipped", run.four()))
            && err.contains("12 rows, first on line 74"),
        "{err}"
    );
}

#[test]
fn every_refused_option_exits_2_naming_file_line_and_option() {
    let base = hand_made_lines();
    let v4 = |run: &Run| run.four();

    // ulen_m: the user's value (no line), the .out's (its line), and a
    // ULEN that the long-wave check shows to be wrong.
    let run = Run::new(&base);
    refused_with(
        run.rao(&["--ulen", "0"]),
        &[
            &v4(&run),
            "ULEN = 0 m (user option)",
            "[option `ulen_m`, --ulen]",
        ],
    );
    let run = Run::new(&base).with("out", " Gravity:   9.80665     Length scale:  -2.0\n");
    refused_with(
        run.rao(&[]),
        &["v.out:1:", "ULEN = -2 m", "[option `ulen_m`, --ulen]"],
    );
    let run = Run::new(&base);
    refused_with(
        run.rao(&["--ulen", "0.1"]),
        &[
            &v4(&run),
            "ULEN = 2.0000 m would fit",
            "pass `--ulen 2.0000`",
            "[option `ulen_m`, --ulen]",
        ],
    );

    // period_column: a PER = -1 row read as a frequency (its line); a
    // frequency-first copy of the period file (the check says why); the
    // .cfg's IPEROUT out of range (its line).
    let run = Run::new(&base);
    let line = line_of(&base, "-1.0");
    refused_with(
        run.rao(&["--ulen", "2", "--period-column", "frequency"]),
        &[
            &format!("v.4:{line}: first column -1: must be >= 0 when it is the frequency"),
            "[option `period_column`, --period-column]",
        ],
    );
    let freq_first: Vec<String> = base
        .iter()
        .filter(|l| !l.trim().is_empty())
        .filter_map(|l| {
            let mut c: Vec<String> = l.split_whitespace().map(str::to_string).collect();
            let per: f64 = c[0].parse().unwrap();
            (per > 0.0).then(|| {
                c[0] = format!("{:.6}", std::f64::consts::TAU / per);
                c.join(" ")
            })
        })
        .collect();
    let run = Run::new(&freq_first);
    refused_with(
        run.rao(&["--ulen", "2"]),
        &[
            &v4(&run),
            "The first column looks like frequency (rad/s), not period",
            "pass `--period-column frequency`",
            "[option `period_column`, --period-column]",
        ],
    );
    let (code, _, err) = run.rao(&["--ulen", "2", "--period-column", "frequency"]);
    assert_eq!(code, 0, "read as frequency it loads: {err}");
    let run = Run::new(&base).with("cfg", "IPEROUT = 7\n");
    refused_with(
        run.rao(&[]),
        &[
            "v.cfg:1:",
            "IPEROUT = 7: WAMIT defines 1..4",
            "[option `period_column`, --period-column]",
        ],
    );

    // header_lines: a header line not skipped (line 1), more header lines
    // than the file has, the .cfg's NUMHDR out of range (its line).
    let mut with_header = vec!["  PER  BETA  I  |X|  phase  Re  Im".to_string()];
    with_header.extend(base.iter().cloned());
    let run = Run::new(&with_header);
    let (code, _, err) = run.rao(&["--ulen", "2"]);
    assert_eq!(code, 0, "a leading text line is a header: {err}");
    refused_with(
        run.rao(&["--ulen", "2", "--header-lines", "0"]),
        &[
            "v.4:1:",
            "is text, not a row of 7 numbers",
            "[option `header_lines`, --header-lines]",
        ],
    );
    refused_with(
        run.rao(&["--header-lines", "100000"]),
        &[
            &v4(&run),
            "100000 header lines (user option)",
            "[option `header_lines`, --header-lines]",
        ],
    );
    let run = Run::new(&base).with("cfg", "NUMHDR = 3\n");
    refused_with(
        run.rao(&[]),
        &[
            "v.cfg:1:",
            "NUMHDR = 3: WAMIT allows 0 or 1",
            "[option `header_lines`, --header-lines]",
        ],
    );

    // solved_modes: a mode with no rows (the first block's line), a mode
    // declared unsolved whose rows are not zero (the row's line), one row
    // missing from a block (the block's line).
    let no_roll: Vec<String> = base
        .iter()
        .filter(|l| cols(l).get(2) != Some(&"4"))
        .cloned()
        .collect();
    let run = Run::new(&no_roll);
    refused_with(
        run.rao(&["--ulen", "2"]),
        &[
            "v.4:1:",
            "no rows for I = 4 (roll)",
            "[option `solved_modes`, --solved-modes]",
        ],
    );
    let (code, _, err) = run.rao(&[
        "--ulen",
        "2",
        "--solved-modes",
        "surge,sway,heave,pitch,yaw",
    ]);
    assert_eq!(code, 0, "roll declared unsolved is zero: {err}");
    let run = Run::new(&base);
    let err = refused_with(
        run.rao(&[
            "--ulen",
            "2",
            "--solved-modes",
            "surge,sway,heave,pitch,yaw",
        ]),
        &[
            "row I = 4 (roll) is non-zero, but roll is not a solved mode (user option)",
            "[option `solved_modes`, --solved-modes]",
        ],
    );
    // The line named is a non-zero roll row of v.4.
    let at = format!("{}:", run.four());
    let line: usize = err[err.find(&at).unwrap() + at.len()..]
        .split(':')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let c = cols(&base[line - 1]);
    assert!(
        c[2] == "4" && c[3].parse::<f64>().unwrap() != 0.0,
        "line {line}: {c:?}"
    );
    let mut one_missing = base.clone();
    one_missing.remove(27); // PER = 10, BETA = 90, I = 4
    let run = Run::new(&one_missing);
    refused_with(
        run.rao(&["--ulen", "2"]),
        &[
            "v.4:25:",
            "missing DOF: no row I = 4 (roll)",
            "[option `solved_modes`, --solved-modes]",
        ],
    );

    // xbody_m: a body rotated in the global frame (the .out's line).
    let run = Run::new(&base).with(
        "out",
        " Gravity:   9.80665     Length scale:  2.0\n XBODY =    0.0000 YBODY =    0.0000 ZBODY =    0.0000 PHIBODY =  30.0\n",
    );
    refused_with(
        run.rao(&[]),
        &[
            "v.out:2:",
            "PHIBODY = 30 deg",
            "[option `xbody_m`, --xbody]",
        ],
    );

    // water_depth_m: the user's (no line) and the .out's (its line).
    let run = Run::new(&base);
    refused_with(
        run.rao(&["--ulen", "2", "--water-depth", "-5"]),
        &[
            &v4(&run),
            "water depth -5 m (user option): must be > 0",
            "[option `water_depth_m`, --water-depth]",
        ],
    );
    let run = Run::new(&base).with("out", " Water depth:   -5.0\n");
    refused_with(
        run.rao(&["--ulen", "2"]),
        &[
            &v4(&run),
            "v.out line 1: Water depth",
            "[option `water_depth_m`, --water-depth]",
        ],
    );

    // long_wave_check (and free_floating): heave of the long-wave block
    // flipped; a moored body or the check turned off reads it.
    let flipped: Vec<String> = base
        .iter()
        .map(|l| {
            let c = cols(l);
            if c.first() == Some(&"100.0000") && c[2] == "3" {
                l.replace(
                    "1.000000E+00     0.0000 1.000000E+00",
                    "1.000000E+00   180.0000 -1.000000E+00",
                )
            } else {
                l.clone()
            }
        })
        .collect();
    assert_ne!(flipped, base);
    let run = Run::new(&flipped);
    refused_with(
        run.rao(&["--ulen", "2"]),
        &[
            &v4(&run),
            "does not tend to the long-wave limit of a free-floating body",
            "free_floating = false (--free-floating false)",
            "[option `long_wave_check`, --long-wave-check]",
        ],
    );
    for off in [["--free-floating", "false"], ["--long-wave-check", "false"]] {
        let (code, _, err) = run.rao(&["--ulen", "2", off[0], off[1]]);
        assert_eq!(code, 0, "{off:?}: {err}");
    }

    // mirror_port_starboard: mirroring a table with both sides.
    let both = data("construction_vessel.json");
    refused_with(
        liftsim(&["rao", both.to_str().unwrap(), "--mirror", "true"]),
        &[
            "construction_vessel.json: mirror_port_starboard is set but headings",
            "[option `mirror_port_starboard`, --mirror]",
        ],
    );

    // Values the command line itself refuses: one clap message, exit 2.
    for bad in [
        vec!["--period-column", "freq"],
        vec!["--solved-modes", "surge,bob"],
        vec!["--xbody", "1,2"],
        vec!["--mirror", "maybe"],
        vec!["--header-lines", "-1"],
    ] {
        let (code, _, err) = Run::new(&base).rao(&bad);
        assert_eq!(code, 2, "{bad:?}: {err}");
        assert!(
            err.contains(bad[0]) && !err.contains("panicked"),
            "{bad:?}: {err}"
        );
    }
}

#[test]
fn capytaine_refusals_name_the_file_and_option() {
    let nc = fixture("capytaine/small_barge.nc");
    let f = nc.to_str().unwrap();
    let (code, out, err) = liftsim(&["rao", f, "--info"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("(Capytaine netCDF dataset)"), "{out}");
    refused_with(
        liftsim(&["rao", f, "--water-depth", "0"]),
        &[
            "small_barge.nc",
            "water depth 0 m (user option)",
            "[option `water_depth_m`, --water-depth]",
        ],
    );
}

#[test]
fn a_heading_outside_a_one_heading_table_is_one_error_and_no_output() {
    let f = fixture("one_heading.4");
    let f = f.to_str().unwrap();
    for extra in [&[][..], &["--omega", "0.5"][..]] {
        let mut a = vec!["rao", f, "--heading", "150"];
        a.extend_from_slice(extra);
        refused_with(
            liftsim(&a),
            &[
                "one_heading.4: heading 150 deg is outside the headings the table covers (180 deg; tolerance 5 deg)",
            ],
        );
    }
    // Within the tolerance: the one heading's RAOs, and the note.
    let (code, out, err) = liftsim(&["rao", f, "--heading", "176", "--omega", "0.5"]);
    assert_eq!(code, 0, "{err}");
    let (_, at180, _) = liftsim(&["rao", f, "--heading", "180", "--omega", "0.5"]);
    assert_eq!(out, at180);
    assert!(
        err.contains("note: ") && err.contains("one heading (180 deg"),
        "{err}"
    );
}
