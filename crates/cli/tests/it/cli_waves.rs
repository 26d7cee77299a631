//! `liftsim spectrum` and `liftsim realise`: output format, physics of the
//! output, and exit code 2 with a message naming the argument on bad input.

use std::f64::consts::PI;
use std::process::Output;

use liftsim_testkit::cli::{run_cli, stderr, stdout_ok};

const BIN: &str = env!("CARGO_BIN_EXE_liftsim");

fn csv(out: &Output) -> (String, Vec<(f64, f64)>) {
    let text = String::from_utf8(out.stdout.clone()).expect("utf8");
    let mut lines = text.lines();
    let header = lines.next().unwrap_or_default().to_string();
    let rows = lines
        .map(|l| {
            let (a, b) = l.split_once(',').expect("two columns");
            (a.parse().expect("number"), b.parse().expect("number"))
        })
        .collect();
    (header, rows)
}

#[test]
fn spectrum_prints_pm_density_on_an_even_grid() {
    let out = run_cli(
        BIN,
        &[
            "spectrum",
            "--kind",
            "pierson-moskowitz",
            "--hs",
            "3",
            "--tp",
            "9",
            "--omega-min",
            "0.2",
            "--omega-max",
            "3",
            "--n",
            "1401",
        ],
    );
    stdout_ok(&out);
    let (header, rows) = csv(&out);
    assert_eq!(header, "omega_rad_s,s_m2s_rad");
    assert_eq!(rows.len(), 1401);
    assert_eq!(rows[0].0, 0.2);
    assert_eq!(rows[1400].0, 3.0);
    let wp = 2.0 * PI / 9.0;
    for &(w, s) in &rows {
        let exact = 5.0 / 16.0 * 9.0 * wp.powi(4) / w.powi(5) * (-1.25 * (wp / w).powi(4)).exp();
        assert!(
            (s - exact).abs() <= 1e-12 * exact + 1e-300,
            "w {w}: {s} vs {exact}"
        );
    }
    // trapezoid area ~ Hs^2/16 (the band [0.2, 3] holds all but 0.6 % here)
    let h = rows[1].0 - rows[0].0;
    let area: f64 = rows.windows(2).map(|p| 0.5 * (p[0].1 + p[1].1) * h).sum();
    assert!((area / (9.0 / 16.0) - 1.0).abs() < 0.01, "area {area}");
}

#[test]
fn spectrum_jonswap_with_wp_and_dnv_gamma_peaks_at_wp() {
    let out = run_cli(
        BIN,
        &[
            "spectrum",
            "--kind",
            "jonswap",
            "--hs",
            "2.1",
            "--wp",
            "1.25",
            "--n",
            "901",
            "--omega-min",
            "0.8",
            "--omega-max",
            "1.7",
        ],
    );
    stdout_ok(&out);
    let (_, rows) = csv(&out);
    let peak = rows
        .iter()
        .cloned()
        .fold((0.0, f64::MIN), |a, r| if r.1 > a.1 { r } else { a });
    assert!((peak.0 - 1.25).abs() <= 1e-3 + 1e-12, "peak at {}", peak.0);
}

#[test]
fn realise_prints_a_record_with_the_target_hm0() {
    let args = [
        "realise",
        "--kind",
        "pierson-moskowitz",
        "--hs",
        "2.5",
        "--tp",
        "8",
        "--components",
        "300",
        "--seed",
        "9",
        "--duration-s",
        "10800",
        "--dt-s",
        "0.5",
    ];
    let out = run_cli(BIN, &args);
    stdout_ok(&out);
    let (header, rows) = csv(&out);
    assert_eq!(header, "t_s,elevation_up_m");
    assert_eq!(rows.len(), 21601);
    assert_eq!(rows[0].0, 0.0);
    assert_eq!(rows[21600].0, 10800.0);
    let n = rows.len() as f64;
    let mean = rows.iter().map(|r| r.1).sum::<f64>() / n;
    let var = rows.iter().map(|r| (r.1 - mean).powi(2)).sum::<f64>() / n;
    let hm0 = 4.0 * var.sqrt();
    assert!((hm0 / 2.5 - 1.0).abs() < 0.03, "Hm0 {hm0}");
    let err = stderr(&out);
    assert!(
        err.contains("Hm0") && err.contains("target Hs = 2.5 m"),
        "{err}"
    );
    // the Hm0 printed on stderr is the one of the printed record
    let printed: f64 = err
        .split("= ")
        .nth(2)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|t| t.parse().ok())
        .unwrap_or_else(|| panic!("no Hm0 in {err:?}"));
    assert!((printed - hm0).abs() < 1e-4, "stderr {err} vs Hm0 {hm0}");
    // same seed: bitwise the same output
    let again = run_cli(BIN, &args);
    assert_eq!(out.stdout, again.stdout);
}

fn assert_rejected(args: &[&str], arg: &str) {
    let out = run_cli(BIN, args);
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "args {args:?}: stderr {err}");
    assert!(out.stdout.is_empty() || !String::from_utf8_lossy(&out.stdout).contains("\n0"));
    assert!(
        err.contains(arg),
        "args {args:?}: stderr {err:?} should name {arg}"
    );
    assert!(
        !err.contains("panicked") && !err.contains("RUST_BACKTRACE"),
        "{err}"
    );
    assert!(err.starts_with("error:"), "{err:?}");
    // Our range checks give exactly one line; clap's own parse errors
    // (missing or conflicting arguments, bad enum values) add a usage line.
    if err.starts_with("error: argument --") {
        assert_eq!(err.trim_end().lines().count(), 1, "one message: {err:?}");
        assert!(err.contains("must"), "states what is allowed: {err:?}");
    }
}

#[test]
fn bad_input_exits_2_naming_the_argument() {
    let spec = |extra: &[&str]| {
        let mut v = vec!["spectrum", "--kind", "jonswap"];
        v.extend_from_slice(extra);
        v.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        (spec(&["--hs", "-1", "--tp", "8"]), "--hs"),
        (spec(&["--hs", "0", "--tp", "8"]), "--hs"),
        (spec(&["--hs", "NaN", "--tp", "8"]), "--hs"),
        (spec(&["--hs", "inf", "--tp", "8"]), "--hs"),
        (spec(&["--hs", "2", "--tp", "-8"]), "--tp"),
        (spec(&["--hs", "2", "--tp", "0"]), "--tp"),
        (spec(&["--hs", "2", "--tp", "nan"]), "--tp"),
        (spec(&["--hs", "2", "--wp", "-0.5"]), "--wp"),
        (spec(&["--hs", "2", "--tp", "8", "--gamma", "0"]), "--gamma"),
        (
            spec(&["--hs", "2", "--tp", "8", "--gamma", "-3"]),
            "--gamma",
        ),
        (
            spec(&["--hs", "2", "--tp", "8", "--gamma", "inf"]),
            "--gamma",
        ),
        (spec(&["--hs", "2", "--tp", "8", "--n", "0"]), "--n"),
        (spec(&["--hs", "2", "--tp", "8", "--n", "-4"]), "--n"),
        (
            spec(&[
                "--hs",
                "2",
                "--tp",
                "8",
                "--omega-min",
                "1",
                "--omega-max",
                "1",
            ]),
            "--omega-max",
        ),
        (
            spec(&[
                "--hs",
                "2",
                "--tp",
                "8",
                "--omega-min",
                "2",
                "--omega-max",
                "1",
            ]),
            "--omega-max",
        ),
        (
            spec(&["--hs", "2", "--tp", "8", "--omega-min", "-1"]),
            "--omega-min",
        ),
        (spec(&["--hs", "2"]), "--tp"),
        (spec(&["--hs", "2", "--tp", "8", "--wp", "0.7"]), "--wp"),
    ];
    for (args, name) in &cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_rejected(&a, name);
    }
    assert_rejected(
        &[
            "spectrum",
            "--kind",
            "pierson-moskowitz",
            "--hs",
            "2",
            "--tp",
            "8",
            "--gamma",
            "3",
        ],
        "--gamma",
    );
    assert_rejected(
        &[
            "spectrum",
            "--kind",
            "bretschneider",
            "--hs",
            "2",
            "--tp",
            "8",
        ],
        "--kind",
    );
    let real = |extra: &[&str]| {
        let mut v = vec![
            "realise",
            "--kind",
            "pierson-moskowitz",
            "--hs",
            "2",
            "--tp",
            "8",
        ];
        v.extend_from_slice(extra);
        v.iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let ok = ["--components", "50", "--duration-s", "10", "--dt-s", "0.1"];
    let with = |k: &str, v: &str| {
        let mut e: Vec<&str> = ok.to_vec();
        if let Some(i) = e.iter().position(|x| *x == k) {
            e[i + 1] = v;
        } else {
            e.push(k);
            e.push(v);
        }
        real(&e)
    };
    let cases = vec![
        (with("--components", "0"), "--components"),
        (with("--components", "-3"), "--components"),
        (with("--duration-s", "0"), "--duration-s"),
        (with("--duration-s", "-5"), "--duration-s"),
        (with("--duration-s", "NaN"), "--duration-s"),
        (with("--dt-s", "0"), "--dt-s"),
        (with("--dt-s", "inf"), "--dt-s"),
        (with("--dt-s", "1e-12"), "--dt-s"),
        (with("--depth", "0"), "--depth"),
        (with("--depth", "-20"), "--depth"),
        (with("--omega-max", "0.1"), "--omega-max"),
        (with("--omega-max", "1e300"), "--omega-max"),
    ];
    for (args, name) in &cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_rejected(&a, name);
    }
    // and a good realise call with finite depth works
    let out = run_cli(
        BIN,
        &with("--depth", "30")
            .iter()
            .map(String::as_str)
            .collect::<Vec<_>>(),
    );
    stdout_ok(&out);
}

#[test]
fn help_lists_the_wave_subcommands() {
    let out = run_cli(BIN, &["--help"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("spectrum") && text.contains("realise"));
    for sub in ["spectrum", "realise"] {
        let out = run_cli(BIN, &[sub, "--help"]);
        assert!(out.status.success());
        let t = String::from_utf8_lossy(&out.stdout);
        assert!(t.contains("--hs") && t.contains("--kind"), "{t}");
    }
}
