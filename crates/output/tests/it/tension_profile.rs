//! The wire's tension profile at chosen depths (`simulation.profile_depths_m`):
//! held in a calm sea, the recorded segment tensions are the analytic static
//! profile (the payload's submerged weight plus the submerged wire's below
//! each midpoint); lowered slowly enough to be quasi-static they are those
//! of the line hanging at rest at the same payout
//! (`wire_winch::line::statics`); each snapshot is taken at the first step
//! at or below its depth; `tension_profile.csv` has its columns, one row
//! per segment, and reads back to the same numbers; the files are staged
//! and renamed with the run's others; the depths are checked.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use liftsim_core::consts::STANDARD_GRAVITY_M_S2 as G;
use liftsim_core::lift::{LiftInput, LiftModel};
use liftsim_core::{Ned, Vec3};
use liftsim_output::{PROFILE_COLUMNS, Plots, tension_profile_csv, write_run_result};
use liftsim_scenario::{
    FileCheck, RunResult, Scenario, ScenarioError, load_scenario_text, run_scenario,
};
use liftsim_validation::check;
use sim_runner::profile::TensionProfile;

/// The thesis's sphere on a 25 kg/m wire of 3 segments, lowered from the
/// air at 0.05 m/s from t = 0 (no speed change before 40 m) in a sea of 1
/// micrometre: quasi-static (the tension at the payload differs from the
/// line at rest by the payload's drag, 6.3 N of 124 kN).
const CALM: &str = r#"
[simulation]
duration_s = 580.0
dt_s = 0.003
output_interval_s = 0.6
profile_depths_m = [5.0, 15.0, 25.0, 500.0]

[sea]
kind = "jonswap"
hs_m = 1e-6
tp_s = 8.0

[vessel]
rao_file = "../vessels/construction_vessel.json"

[wire]
mass_per_length_kg_m = 25.0
segments = 3

[operation]
initial_clearance_m = 1.0

[[operation.phases]]
kind = "splash"
speed_m_s = 0.05

[[operation.phases]]
kind = "lower"
speed_m_s = 0.05
to_depth_m = 40.0
"#;

/// The thesis's sphere on a 25 kg/m wire of 8 segments (18 m each) in a
/// sea of 1 micrometre: lowered at 1 m/s to 120 m, held for 60 s (its
/// lowest point settles 2 cm deeper, at 120.02 m), then crept on at 1
/// mm/s, recorded at every step. The profile at 60 m is taken on the way
/// down, the one at 120.05 m creeping, 30 s after the hold (the
/// wire-payload mode the start of the creep rings decays over 4 s to
/// 0.04 N; the drag of 1 mm/s is 3 mN), the one at 500 m never.
const HELD: &str = r#"
[simulation]
duration_s = 231.0
dt_s = 0.003
output_interval_s = 0.003
profile_depths_m = [60.0, 120.05, 500.0]

[sea]
kind = "jonswap"
hs_m = 1e-6
tp_s = 8.0

[vessel]
rao_file = "../vessels/construction_vessel.json"

[wire]
mass_per_length_kg_m = 25.0
segments = 8

[operation]
initial_clearance_m = 1.0
max_accel_m_s2 = 0.1

[[operation.phases]]
kind = "splash"
speed_m_s = 0.5

[[operation.phases]]
kind = "lower"
speed_m_s = 1.0
to_depth_m = 120.0

[[operation.phases]]
kind = "hold"
duration_s = 60.0

[[operation.phases]]
kind = "lower"
speed_m_s = 0.001
to_depth_m = 120.3
"#;

/// Where the bundled scenarios are: the vessel's path is relative to it.
fn scenario_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/scenarios/profile-test.toml")
}

fn load(text: &str, sets: &[&str]) -> Result<Scenario, ScenarioError> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    load_scenario_text(text, &scenario_path(), &sets, FileCheck::Check)
}

/// [`HELD`] and its run, once for all the tests that read it.
fn held() -> &'static (Scenario, RunResult) {
    static RUN: OnceLock<(Scenario, RunResult)> = OnceLock::new();
    RUN.get_or_init(|| {
        let s = load(HELD, &[]).unwrap();
        let r = run_scenario(&s, &mut |_| {}).unwrap();
        (s, r)
    })
}

/// The static tension of a wire of submerged weight `w_n_m` (N/m of
/// unstretched wire) and axial stiffness `ea_n`, hanging in still water
/// below depth `z_m` (m, down) from a payload of submerged weight `w_p_n`
/// at depth `z_p_m`: `dT/dz = w / (1 + T/EA)` (the unstretched length
/// per metre of depth), integrated from `T(z_p) = w_p` in closed form.
fn static_tension_n(w_p_n: f64, w_n_m: f64, ea_n: f64, z_p_m: f64, z_m: f64) -> f64 {
    let c = w_p_n + w_p_n * w_p_n / (2.0 * ea_n) + w_n_m * (z_p_m - z_m);
    // T + T^2 / 2EA = c, written to keep the digits of T << EA.
    2.0 * c / (1.0 + (1.0 + 2.0 * c / ea_n).sqrt())
}

#[test]
fn a_held_profile_is_the_payloads_and_the_wires_submerged_weight_below() {
    let (s, r) = held();
    let profiles = &r.output.profiles;
    assert_eq!(profiles.len(), 2, "500 m is never reached: {profiles:?}");
    let p = &profiles[1];
    assert_eq!(p.profile_depth_m, 120.05);
    // Creeping at the end of the plan, after the hold (which ends at
    // 184 s).
    assert!(p.t_s > 200.0, "{p:?}");

    let g = G;
    let rho = s.payload.water_density_kg_m3;
    let w_p = (s.payload.mass_kg - rho * s.payload.volume_m3()) * g;
    let d = s.wire.diameter_m;
    let area = std::f64::consts::PI * 0.25 * d * d;
    let w = (s.wire.mass_per_length_kg_m - rho * area) * g;
    let ea = s.wire.e_pa * area;
    let z_p = p.payload_depth_m - 0.5 * s.payload.height_m();
    let n = p.tension_n.len();
    let mut worst: f64 = 0.0;
    let mut compared = 0;
    // The segments wholly in the water, below the top one (which runs up
    // through the air to the tip).
    for i in 0..n - 1 {
        let z = p.midpoint_depth_m[i];
        if z <= 0.0 {
            continue;
        }
        let exact = static_tension_n(w_p, w, ea, z_p, z);
        worst = worst.max((p.tension_n[i] - exact).abs() / exact);
        compared += 1;
    }
    assert!(compared >= 5, "{compared} segments in the water: {p:?}");
    // The wire's weight in it: from the payload's 122 kN up by 201 N/m.
    assert!(p.tension_n[compared - 1] - p.tension_n[0] > 15e3, "{p:?}");
    check!(
        id: "output.tension_profile.held_static_tension",
        what: "segment tensions recorded at 120.05 m (sphere on an 8-segment 25 kg/m wire, calm sea, after a 60 s hold, creeping at 1 mm/s) against the static tension at each segment's midpoint depth",
        reference: "analytic: payload's submerged weight plus the submerged wire below the depth, dT/dz = w / (1 + T/EA)",
        unit: "relative",
        measured: worst,
        at_most: 1e-6,
        "worst relative difference {worst:e} over {compared} segments"
    );
}

#[test]
fn each_snapshot_is_taken_at_the_first_step_at_or_below_its_depth() {
    let (s, r) = held();
    let samples = r.samples();
    let half = 0.5 * s.payload.height_m();
    let depth = |k: usize| -samples[k].payload_z_up_m + half;
    let dt = s.simulation.dt_s;
    assert_eq!(samples.len(), s.simulation.steps() + 1);
    for p in &r.output.profiles {
        let k = (p.t_s / dt).round() as usize;
        assert_eq!(samples[k].t_s, p.t_s, "{p:?}");
        assert!(
            depth(k - 1) < p.profile_depth_m && depth(k) >= p.profile_depth_m,
            "{} m: {} m at {} s, {} m a step before",
            p.profile_depth_m,
            depth(k),
            p.t_s,
            depth(k - 1)
        );
        assert!((0..k).all(|j| depth(j) < p.profile_depth_m), "{p:?}");
        assert!((p.payload_depth_m - depth(k)).abs() < 1e-9, "{p:?}");
        // The same instant as the sample: the tension at the payload.
        assert_eq!(p.tension_n[0], samples[k].wire_tension_n);
        assert!(p.payout_m > p.profile_depth_m, "{p:?}");
        // Midpoints from the payload up to the crane tip.
        assert!(
            p.midpoint_depth_m.windows(2).all(|w| w[1] < w[0])
                && p.midpoint_depth_m[0] < p.payload_depth_m
                && p.midpoint_depth_m[p.midpoint_depth_m.len() - 1] > p.tip_position_m.z(),
            "{p:?}"
        );
    }
    // At 60 m the payload was going down at 1 m/s: the snapshot is within
    // one step (3 mm) of the depth.
    let p = &r.output.profiles[0];
    assert!(p.payload_depth_m - 60.0 < 1.0 * dt + 1e-6, "{p:?}");
}

#[test]
fn the_one_segment_wire_has_one_segment_per_profile() {
    let s = load(
        CALM,
        &[
            "wire.mass_per_length_kg_m=0",
            "wire.segments=1",
            "simulation.duration_s=340",
            "simulation.output_interval_s=0.003",
            "simulation.profile_depths_m=[2.0, 5.0, 15.0]",
        ],
    )
    .unwrap();
    let r = run_scenario(&s, &mut |_| {}).unwrap();
    let profiles = &r.output.profiles;
    assert_eq!(profiles.len(), 3, "{profiles:?}");
    let half = 0.5 * s.payload.height_m();
    for p in profiles {
        assert_eq!((p.tension_n.len(), p.midpoint_depth_m.len()), (1, 1));
        let k = (p.t_s / s.simulation.dt_s).round() as usize;
        let sample = &r.samples()[k];
        assert_eq!(p.tension_n[0], sample.wire_tension_n);
        let centre = -sample.payload_z_up_m;
        assert!((p.payload_depth_m - (centre + half)).abs() < 1e-9);
        let mid = 0.5 * (centre + p.tip_position_m.z());
        assert!((p.midpoint_depth_m[0] - mid).abs() < 1e-9, "{p:?}");
    }
}

#[test]
fn a_quasi_static_profile_is_the_line_hanging_at_rest() {
    let s = load(CALM, &[]).unwrap();
    let r = run_scenario(&s, &mut |_| {}).unwrap();
    let profiles = &r.output.profiles;
    // 500 m is never reached: no profile.
    assert_eq!(profiles.len(), 3, "{profiles:?}");

    let tip = liftsim_scenario::build::tip_body(&s).unwrap();
    let lift = liftsim_scenario::build::lift_system(&s, &tip).unwrap();
    let line = liftsim_scenario::build::line_lift(&s, &lift)
        .unwrap()
        .expect("a distributed wire");
    let rho = s.payload.water_density_kg_m3;
    let buoyancy = rho * s.payload.volume_m3() * G;
    // The drag of the water flowing up past the sphere at the lowering
    // speed, up (6.3 N).
    let r_m = 0.5 * s.payload.height_m();
    let drag = 0.5 * rho * s.payload.cd * std::f64::consts::PI * r_m * r_m * 0.05 * 0.05;
    let (mut worst_tension, mut worst_depth) = (0.0_f64, 0.0_f64);
    for p in profiles {
        assert!(
            p.payload_depth_m >= p.profile_depth_m && p.payload_depth_m < p.profile_depth_m + 0.01,
            "{p:?}"
        );
        // The line at rest at the same payout under the same tip, the
        // payload fully submerged (buoyancy and drag up).
        let at_rest = line
            .equilibrium_state(
                p.tip_position_m,
                p.payout_m,
                Vec3::<Ned>::new(0.0, 0.0, -buoyancy - drag),
            )
            .unwrap();
        let input = LiftInput {
            tip_position_m: p.tip_position_m,
            ..LiftInput::default()
        };
        let mut want = vec![[0.0; 2]; line.max_segments()];
        let n = line.tension_profile(&at_rest, &input, &mut want);
        assert_eq!(n, p.tension_n.len(), "segments at {} m", p.profile_depth_m);
        let top = want[0][0];
        for (i, w) in want[..n].iter().enumerate() {
            worst_tension = worst_tension.max((p.tension_n[i] - w[0]).abs() / top);
            worst_depth = worst_depth.max((p.midpoint_depth_m[i] - w[1]).abs());
        }
        // Increasing up the wire by the wire's weight in water.
        assert!(p.tension_n.windows(2).all(|w| w[1] > w[0]), "{p:?}");
    }
    check!(
        id: "output.tension_profile.quasi_static_tension",
        what: "segment tensions recorded at 5, 15 and 25 m (sphere lowered at 0.05 m/s, calm) against the line at rest at the same payout with the payload's drag",
        reference: "independent: wire_winch::line::statics fixed point",
        unit: "relative to the tension at the payload",
        measured: worst_tension,
        at_most: 5e-6,
        "worst relative difference {worst_tension:e}"
    );
    check!(
        id: "output.tension_profile.quasi_static_depth",
        what: "segment midpoint depths recorded at 5, 15 and 25 m against the line at rest",
        reference: "independent: wire_winch::line::statics fixed point",
        unit: "m",
        measured: worst_depth,
        at_most: 1e-5,
        "worst depth difference {worst_depth:e} m"
    );

    // The files: the CSV's columns and one row per segment; the plot.
    let dir = tempfile::tempdir().unwrap();
    let written = write_run_result(dir.path(), &r, Plots::Write).unwrap();
    let csv_path = dir.path().join("tension_profile.csv");
    assert!(written.contains(&csv_path), "{written:?}");
    assert!(written.contains(&dir.path().join("plots/tension_profile.svg")));
    let mut rd = csv::Reader::from_path(&csv_path).unwrap();
    let header: Vec<String> = rd.headers().unwrap().iter().map(str::to_string).collect();
    assert_eq!(header, PROFILE_COLUMNS);
    let rows: Vec<csv::StringRecord> = rd.records().map(Result::unwrap).collect();
    let segments: usize = profiles.iter().map(|p| p.tension_n.len()).sum();
    assert_eq!(rows.len(), segments);
    let first: Vec<f64> = rows[0].iter().map(|v| v.parse().unwrap()).collect();
    let p0 = &profiles[0];
    assert_eq!(
        first,
        vec![
            5.0,
            p0.t_s,
            p0.payload_depth_m,
            0.0,
            p0.midpoint_depth_m[0],
            p0.tension_n[0]
        ]
    );
}

/// The profiles `tension_profile.csv` holds, read back (the crane tip and
/// payout, not in the file, left NaN).
fn read_profiles(bytes: &[u8]) -> Vec<TensionProfile> {
    let mut rd = csv::Reader::from_reader(bytes);
    let header: Vec<String> = rd.headers().unwrap().iter().map(str::to_string).collect();
    assert_eq!(header, PROFILE_COLUMNS);
    let mut out: Vec<TensionProfile> = Vec::new();
    for row in rd.records() {
        let v: Vec<f64> = row.unwrap().iter().map(|c| c.parse().unwrap()).collect();
        let segment = v[3] as usize;
        if segment == 0 {
            out.push(TensionProfile {
                profile_depth_m: v[0],
                t_s: v[1],
                payload_depth_m: v[2],
                payout_m: f64::NAN,
                tip_position_m: Vec3::new(f64::NAN, f64::NAN, f64::NAN),
                tension_n: Vec::new(),
                midpoint_depth_m: Vec::new(),
            });
        }
        let p = out.last_mut().expect("a profile starts at segment 0");
        assert_eq!(
            (
                p.profile_depth_m,
                p.t_s,
                p.payload_depth_m,
                p.tension_n.len()
            ),
            (v[0], v[1], v[2], segment)
        );
        p.midpoint_depth_m.push(v[4]);
        p.tension_n.push(v[5]);
    }
    out
}

#[test]
fn tension_profile_csv_reads_back_to_the_same_numbers() {
    let (_, r) = held();
    let profiles = &r.output.profiles;
    let bytes = tension_profile_csv(profiles).unwrap();
    let back = read_profiles(&bytes);
    assert_eq!(back.len(), profiles.len());
    for (a, b) in profiles.iter().zip(&back) {
        // Bit for bit: every number is written in full.
        assert_eq!(
            (a.profile_depth_m, a.t_s, a.payload_depth_m),
            (b.profile_depth_m, b.t_s, b.payload_depth_m)
        );
        assert_eq!(a.tension_n, b.tension_n);
        assert_eq!(a.midpoint_depth_m, b.midpoint_depth_m);
    }
    // Written again from what was read, the same bytes.
    assert_eq!(tension_profile_csv(&back).unwrap(), bytes);
    // No profile reached: the header alone.
    let empty = String::from_utf8(tension_profile_csv(&[]).unwrap()).unwrap();
    assert_eq!(empty.trim_end(), PROFILE_COLUMNS.join(","));
}

/// The names in `dir` (not recursing).
fn names(dir: &Path) -> Vec<String> {
    let mut n: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    n.sort();
    n
}

#[test]
fn the_profile_files_are_staged_and_renamed_with_the_runs_others() {
    let (_, r) = held();
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    std::fs::create_dir(&out).unwrap();
    // A file named `plots` blocks the plots directory: the write fails
    // before anything is renamed into place, so no tension_profile.csv
    // (nor any other file) appears beside it.
    std::fs::write(out.join("plots"), b"in the way").unwrap();
    assert!(write_run_result(&out, r, Plots::Write).is_err());
    assert_eq!(names(&out), ["plots"]);

    // Unblocked, over an old plot: the new one replaces it whole, and no
    // temporary is left.
    std::fs::remove_file(out.join("plots")).unwrap();
    std::fs::create_dir(out.join("plots")).unwrap();
    let svg_path = out.join("plots/tension_profile.svg");
    std::fs::write(&svg_path, "old contents, not an SVG".repeat(10_000)).unwrap();
    let written = write_run_result(&out, r, Plots::Write).unwrap();
    assert!(written.contains(&svg_path) && written.contains(&out.join("tension_profile.csv")));
    let svg = std::fs::read_to_string(&svg_path).unwrap();
    assert!(
        svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"),
        "{}",
        &svg[..80.min(svg.len())]
    );
    // One legend entry per profile reached.
    assert_eq!(svg.matches("payload at ").count(), 2, "{svg}");
    assert!(
        svg.contains("payload at 60 m") && svg.contains("payload at 120.05 m"),
        "{svg}"
    );
    for d in [out.clone(), out.join("plots")] {
        for n in names(&d) {
            assert!(!n.ends_with(".tmp"), "{n} left in {}", d.display());
        }
    }
    let csv = std::fs::read(out.join("tension_profile.csv")).unwrap();
    assert_eq!(csv, tension_profile_csv(&r.output.profiles).unwrap());
}

#[test]
fn without_profile_depths_no_profile_file_is_written() {
    let s = load(
        CALM,
        &["simulation.profile_depths_m=[]", "simulation.duration_s=2"],
    )
    .unwrap();
    let r = run_scenario(&s, &mut |_| {}).unwrap();
    assert!(r.output.profiles.is_empty());
    let dir = tempfile::tempdir().unwrap();
    let written = write_run_result(dir.path(), &r, Plots::Skip).unwrap();
    assert_eq!(written.len(), 2, "{written:?}");
    // The same files, byte for byte, as the samples and summary alone.
    let plain = tempfile::tempdir().unwrap();
    let files =
        liftsim_output::write_run_outputs(plain.path(), r.samples(), &r.summary, Plots::Write)
            .unwrap();
    let with = write_run_result(dir.path(), &r, Plots::Write).unwrap();
    assert_eq!(files.len(), with.len());
    for (a, b) in files.iter().zip(&with) {
        assert_eq!(a.strip_prefix(plain.path()), b.strip_prefix(dir.path()));
        assert_eq!(
            std::fs::read(a).unwrap(),
            std::fs::read(b).unwrap(),
            "{a:?}"
        );
    }
    assert!(!dir.path().join("tension_profile.csv").exists());
    assert!(!dir.path().join("plots/tension_profile.svg").exists());
    // The echo of the scenario leaves the empty list out.
    let json = std::fs::read_to_string(dir.path().join("summary.json")).unwrap();
    assert!(!json.contains("profile_depths_m"), "{json}");
}

#[test]
fn bad_profile_depths_name_the_field_the_value_and_the_range() {
    let msg = |sets: &[&str]| load(CALM, sets).unwrap_err().to_string();
    let many: Vec<String> = (1..=101).map(|d| format!("{d}.0")).collect();
    let too_many = format!("simulation.profile_depths_m=[{}]", many.join(", "));
    // The `--set`s and what the error must name.
    let cases: [(&[&str], &[&str]); 11] = [
        (
            &["simulation.profile_depths_m=[5.0, -3.0]"],
            &[
                "simulation.profile_depths_m[1] = -3",
                "must be a finite number in (0, 10000]",
            ],
        ),
        (
            &["simulation.profile_depths_m=[0.0]"],
            &["simulation.profile_depths_m[0] = 0", "(0, 10000]"],
        ),
        (
            &["simulation.profile_depths_m=[5.0, nan]"],
            &["simulation.profile_depths_m[1]", "(0, 10000]"],
        ),
        (
            &["simulation.profile_depths_m=[5.0, inf]"],
            &["simulation.profile_depths_m[1]", "(0, 10000]"],
        ),
        (
            &["simulation.profile_depths_m=[20000.0]"],
            &["simulation.profile_depths_m[0] = 20000", "(0, 10000]"],
        ),
        (
            &["simulation.profile_depths_m=[15.0, 5.0]"],
            &[
                "simulation.profile_depths_m[1] = 5",
                "deeper than the depth before it (15 m)",
                "depths increase",
            ],
        ),
        (
            &["simulation.profile_depths_m=[15.0, 15.0]"],
            &["simulation.profile_depths_m[1] = 15", "depths increase"],
        ),
        (
            &[too_many.as_str()],
            &["simulation.profile_depths_m", "at most 100 depths"],
        ),
        (
            &["simulation.profile_depths_m=\"deep\""],
            &["profile_depths_m"],
        ),
        // Below the seabed.
        (
            &[
                "sea.depth_m=100",
                "simulation.profile_depths_m=[50.0, 150.0]",
            ],
            &[
                "simulation.profile_depths_m[1] = 150",
                "(0, 100]",
                "sea.depth_m",
            ],
        ),
        (
            &["sea.depth_m=100", "simulation.profile_depths_m=[100.5]"],
            &["simulation.profile_depths_m[0] = 100.5", "(0, 100]"],
        ),
    ];
    for (sets, needles) in cases {
        let e = msg(sets);
        for n in needles {
            assert!(e.contains(n), "{sets:?}: no {n:?} in {e}");
        }
    }
    // At the seabed: reachable (a landing), allowed.
    let s = load(
        CALM,
        &["sea.depth_m=100", "simulation.profile_depths_m=[100.0]"],
    )
    .unwrap();
    assert_eq!(s.simulation.profile_depths_m, [100.0]);
}
