//! The end-to-end compensation figures with the full runner: runs
//! the cases of docs/control.md ("End-to-end figures": compensation
//! efficiency, wave synchronisation, blending, prediction), prints the
//! numbers and writes the SVG plots into docs/control/.
//!
//! ```sh
//! cargo run --release -p liftsim-testkit --example control_compensation [OUT_DIR]
//! ```
//!
//! The runs are those of crates/testkit/tests/it/control_compensation.rs
//! (same harness, `crates/testkit/src/control_harness.rs`), which asserts the figures.

use std::path::{Path, PathBuf};

use liftsim_output::plots::{Line, time_plot};
use liftsim_testkit::control_harness::*;
use plotters::style::RGBColor;
use sim_runner::Sample;
use sim_runner::metrics::splash_zone_spans;

/// Payload (sphere) height, m.
const H_M: f64 = 2.5;
/// Plotted time window of the 300 s hold cases, s.
const WINDOW_S: (f64, f64) = (100.0, 160.0);

/// Line colours.
const PALETTE: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
];

/// A plot line coloured by index.
fn series(i: usize, label: &'static str, points: Vec<(f64, f64)>) -> Line {
    Line {
        label,
        color: PALETTE[i % PALETTE.len()],
        points: points.into_iter().filter(|(_, y)| y.is_finite()).collect(),
    }
}

fn in_window(s: &Sample) -> bool {
    s.t_s >= WINDOW_S.0 && s.t_s <= WINDOW_S.1
}

fn residual_points(o: &Outcome) -> Vec<(f64, f64)> {
    o.run
        .samples
        .iter()
        .filter(|s| in_window(s))
        .map(|s| {
            (
                s.t_s,
                s.payload_z_up_m - 0.5 * H_M - s.reference_payload_to_surface_m,
            )
        })
        .collect()
}

fn tip_points(o: &Outcome) -> Vec<(f64, f64)> {
    let mean = o.run.samples.iter().map(|s| s.tip_z_up_m).sum::<f64>() / o.run.samples.len() as f64;
    o.run
        .samples
        .iter()
        .filter(|s| in_window(s))
        .map(|s| (s.t_s, s.tip_z_up_m - mean))
        .collect()
}

fn write(dir: &Path, name: &str, svg: Result<String, liftsim_output::Error>) {
    let svg = svg.unwrap_or_else(|e| panic!("plot {name}: {e}"));
    let path = dir.join(name);
    liftsim_output::write_atomic(&path, svg.into_bytes())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    println!("  wrote {}", path.display());
}

/// Swing statistics and the damper's horizontal tip stroke and speed.
fn swing_line(o: &Outcome) -> String {
    let swing = rms(o.run.samples.iter().map(|s| s.swing_angle_rad));
    let drop = rms(o.run.samples.iter().map(pendulum_drop_m));
    let st = &o.steps;
    let stroke = st
        .iter()
        .map(|x| x.tip_offset_m[0].abs().max(x.tip_offset_m[1].abs()))
        .fold(0.0, f64::max);
    let dt = st[1].t_s - st[0].t_s;
    let speed = st
        .windows(2)
        .map(|w| {
            (w[1].tip_offset_m[0] - w[0].tip_offset_m[0])
                .hypot(w[1].tip_offset_m[1] - w[0].tip_offset_m[1])
                / dt
        })
        .fold(0.0, f64::max);
    format!(
        "swing RMS {swing:.4} rad, pendulum drop L(1-cos) RMS {drop:.4} m, damper stroke {stroke:.2} m, speed {speed:.2} m/s"
    )
}

fn efficiency(dir: &Path) {
    println!("\n## Compensation efficiency (control-heave-ss5, 300 s in air)");
    let mut rows = Vec::new();
    for (mode, damp) in [
        ("none", false),
        ("heave-only", false),
        ("heave", false),
        ("none", true),
        ("heave-only", true),
        ("heave", true),
    ] {
        let s = with_mode("control-heave-ss5", mode, &[]);
        let o = if damp {
            run(&s)
        } else {
            run_with(&s, undamped, 0.0)
        };
        let m = &o.run.metrics;
        let lever: Vec<f64> = o
            .steps
            .iter()
            .map(|x| x.tip_up_m - x.vessel_heave_up_m)
            .collect();
        println!(
            "{mode:>10} {:>12}: tip RMS {:.4} m, residual {:.4} m, efficiency {:.4}, RMS(tip - heave) {:.4} m, max winch speed {:.2} m/s\n             {}",
            if damp { "+ damping" } else { "no damping" },
            m.tip_heave_rms_m,
            m.payload_residual_rms_m.unwrap_or(f64::NAN),
            m.compensation_efficiency.unwrap_or(f64::NAN),
            std(&lever),
            m.max_winch_speed_m_s,
            swing_line(&o)
        );
        rows.push((mode, damp, o));
    }
    for zeta in [0.2, 0.5, 2.0] {
        let s = with_mode("control-heave-ss5", "heave", &[]);
        let o = run_with(&s, |c| c.pendulum = Some(ideal_pendulum_damping(zeta)), 0.0);
        println!(
            "     heave + damping zeta {zeta}: efficiency {:.4}; {}",
            o.run.metrics.compensation_efficiency.unwrap_or(f64::NAN),
            swing_line(&o)
        );
    }
    for mode in ["heave-only", "heave"] {
        let s = with_mode(
            "thesis-ss5",
            mode,
            &[
                "control.feedforward=\"velocity\"",
                "winch.kv=471000.0",
                "winch.kp=3.0",
            ],
        );
        let o = run(&s);
        println!(
            "thesis-ss5 lowering (stiff winch), {mode}: efficiency {:.4} over the whole run ({})",
            o.run.metrics.compensation_efficiency.unwrap_or(f64::NAN),
            o.run.metrics.payload_residual_window
        );
    }
    let get = |mode: &str, damp: bool| {
        rows.iter()
            .find(|r| r.0 == mode && r.1 == damp)
            .map(|r| &r.2)
            .expect("case")
    };
    let free = get("heave", false);
    write(
        dir,
        "efficiency_undamped.svg",
        time_plot(
            "SS5, payload in air, heave, no pendulum damping",
            "m, up",
            &[
                series(0, "tip - mean", tip_points(free)),
                series(
                    1,
                    "payload residual (bottom - reference)",
                    residual_points(free),
                ),
                series(
                    2,
                    "- L (1 - cos theta) (pendulum drop)",
                    free.run
                        .samples
                        .iter()
                        .filter(|s| in_window(s))
                        .map(|s| (s.t_s, -pendulum_drop_m(s)))
                        .collect(),
                ),
            ],
            &[],
        ),
    );
    write(
        dir,
        "efficiency.svg",
        time_plot(
            "SS5, payload in air, ideal winch + ideal active pendulum damping (zeta 1)",
            "m, up",
            &[
                series(0, "tip - mean", tip_points(get("heave", true))),
                series(
                    1,
                    "residual, heave-only",
                    residual_points(get("heave-only", true)),
                ),
                series(3, "residual, heave", residual_points(get("heave", true))),
            ],
            &[],
        ),
    );
}

fn wave_sync(dir: &Path) {
    println!("\n## Wave synchronisation (control-wave-sync-ss5, 300 s above the surface)");
    let s = scenario("control-wave-sync-ss5", &[]);
    let mut plotted = Vec::new();
    for damp in [false, true] {
        let o = if damp {
            run(&s)
        } else {
            run_with(&s, undamped, 0.0)
        };
        let above: Vec<&Sample> = o
            .run
            .samples
            .iter()
            .filter(|s| s.payload_to_surface_m > 0.0)
            .collect();
        let err: Vec<f64> = above
            .iter()
            .map(|s| s.payload_to_surface_m - s.reference_payload_to_surface_m)
            .collect();
        let wave: Vec<f64> = above.iter().map(|s| s.wave_at_payload_up_m).collect();
        let e = rms(err.iter().copied());
        println!(
            "{:>12}: {} of {} samples above the surface; error RMS {e:.4} m (about its mean {:.4} m), wave RMS {:.4} m, ratio {:.4}, max winch speed {:.2} m/s\n              {}",
            if damp { "+ damping" } else { "no damping" },
            above.len(),
            o.run.samples.len(),
            std(&err),
            std(&wave),
            e / std(&wave),
            o.run.metrics.max_winch_speed_m_s,
            swing_line(&o)
        );
        plotted.push(o);
    }
    let err_points = |o: &Outcome| -> Vec<(f64, f64)> {
        o.run
            .samples
            .iter()
            .filter(|s| in_window(s))
            .map(|s| {
                (
                    s.t_s,
                    s.payload_to_surface_m - s.reference_payload_to_surface_m,
                )
            })
            .collect()
    };
    write(
        dir,
        "wave_sync.svg",
        time_plot(
            "SS5, wave-sync, payload above the surface",
            "m",
            &[
                series(
                    0,
                    "wave elevation under the payload",
                    plotted[1]
                        .run
                        .samples
                        .iter()
                        .filter(|s| in_window(s))
                        .map(|s| (s.t_s, s.wave_at_payload_up_m))
                        .collect(),
                ),
                series(1, "distance error, no damping", err_points(&plotted[0])),
                series(
                    3,
                    "distance error, ideal pendulum damping",
                    err_points(&plotted[1]),
                ),
            ],
            &[],
        ),
    );
}

fn blending(dir: &Path) {
    println!("\n## Blending (control-blended-ss5, thesis lowering through the splash zone)");
    let mut curves = Vec::new();
    let mut spans = Vec::new();
    for shape in ["linear", "smooth-step"] {
        let a = format!("control.alpha_shape=\"{shape}\"");
        for dt in [0.005, 0.0025] {
            let d = format!("simulation.dt_s={dt}");
            let o = run(&scenario("control-blended-ss5", &[&a, &d]));
            let near = |c: f64| c.abs() < 0.25 || (c + H_M).abs() < 0.25;
            let (mut worst, mut worst_t, mut worst_rate, mut n) = (0.0f64, 0.0, 0.0f64, 0);
            let mut elsewhere = 0.0f64;
            for w in o.steps.windows(2) {
                let d = (w[1].payout_ref_m - w[0].payout_ref_m).abs();
                if near(w[0].clearance_m) || near(w[1].clearance_m) {
                    n += 1;
                    if d > worst {
                        (worst, worst_t) = (d, w[1].t_s);
                    }
                    worst_rate =
                        worst_rate.max((w[1].payout_rate_ref_m_s - w[0].payout_rate_ref_m_s).abs());
                } else {
                    elsewhere = elsewhere.max(d);
                }
            }
            let crossings: Vec<String> = o
                .steps
                .windows(2)
                .filter(|w| {
                    (w[0].clearance_m > 0.0) != (w[1].clearance_m > 0.0)
                        || (w[0].clearance_m > -H_M) != (w[1].clearance_m > -H_M)
                })
                .map(|w| format!("{:.2}", w[1].t_s))
                .collect();
            let m = &o.run.metrics;
            println!(
                "{shape:>12}, dt {dt}: {n} steps within 0.25 m of a boundary; largest reference step there {:.2} mm ({:.3} m/s, at t = {worst_t:.2} s), elsewhere {:.2} mm; largest rate-reference step there {:.4} m/s\n              boundary crossings at t = {}; slack events {}, max tension {:.0} kN, splash-zone max |Fh| {:.1} kN",
                worst * 1e3,
                worst / dt,
                elsewhere * 1e3,
                worst_rate,
                crossings.join(", "),
                m.slack_events,
                m.max_wire_tension_n / 1e3,
                m.splash_zone_max_abs_hydro_force_n.unwrap_or(0.0) / 1e3,
            );
            if dt == 0.005 {
                let p0 = o.steps[0].payout_ref_m;
                let pts: Vec<(f64, f64)> = o
                    .steps
                    .iter()
                    .step_by(4)
                    .filter(|x| x.t_s >= 30.0 && x.t_s <= 56.0)
                    .map(|x| (x.t_s, x.payout_ref_m - p0))
                    .collect();
                let colour = if shape == "linear" { 0 } else { 1 };
                curves.push(series(
                    colour,
                    if shape == "linear" {
                        "winch reference, linear"
                    } else {
                        "winch reference, smooth-step"
                    },
                    pts,
                ));
                if shape == "linear" {
                    let first = o.run.samples[0].winch_payout_m;
                    curves.push(series(
                        3,
                        "winch payout (actual), linear",
                        o.run
                            .samples
                            .iter()
                            .filter(|s| s.t_s >= 30.0 && s.t_s <= 56.0)
                            .map(|s| (s.t_s, s.winch_payout_m - first))
                            .collect(),
                    ));
                    spans = splash_zone_spans(&o.run.samples, H_M)
                        .into_iter()
                        .filter(|(a, b)| *b >= 30.0 && *a <= 56.0)
                        .map(|(a, b)| (a.max(30.0), b.min(56.0)))
                        .collect();
                }
            }
        }
    }
    write(
        dir,
        "blending.svg",
        time_plot(
            "SS5, blended: winch payout reference through the splash zone",
            "payout since t = 0 [m]",
            &curves,
            &spans,
        ),
    );
}

fn prediction(dir: &Path) {
    println!("\n## Prediction (control-prediction-ss5, 0.5 s delay, ideal pendulum damping)");
    let (ideal, delayed, predicted) = prediction_cases();
    let cases = [
        ("no delay", run(&ideal)),
        ("0.5 s measurement delay", run(&delayed)),
        ("0.5 s command delay", run_with(&ideal, |_| {}, 0.5)),
        ("0.5 s delay + predictor", run(&predicted)),
    ];
    let mut eff = Vec::new();
    for (name, o) in &cases {
        let e = o.run.metrics.compensation_efficiency.unwrap_or(f64::NAN);
        let (_, r60, e60) = efficiency_in(&o.run.samples, H_M, 60.0, f64::INFINITY);
        println!(
            "{name:>24}: efficiency {e:.4} (whole run), {e60:.4} from t = 60 s (residual {r60:.4} m); predictor refits {}",
            o.run.control.predictor_refits
        );
        eff.push((e, e60));
    }
    let rec = |k: usize| {
        let f = |i: usize| if k == 0 { eff[i].0 } else { eff[i].1 };
        (f(3) - f(1)) / (f(0) - f(1))
    };
    println!(
        "  fraction of the lost efficiency recovered: {:.3} (whole run, incl. the ~35 s before the first fit), {:.3} (from t = 60 s)",
        rec(0),
        rec(1)
    );
    write(
        dir,
        "prediction.svg",
        time_plot(
            "SS5, heave + ideal pendulum damping, payload residual with 0.5 s delay",
            "payload bottom - reference [m]",
            &[
                series(1, "0.5 s delay", residual_points(&cases[1].1)),
                series(
                    3,
                    "0.5 s delay + AR predictor",
                    residual_points(&cases[3].1),
                ),
                series(0, "no delay", residual_points(&cases[0].1)),
            ],
            &[],
        ),
    );
}

fn main() {
    let dir = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/control"));
    let dir = liftsim_scenario::bundled::normalise(&dir);
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    efficiency(&dir);
    wave_sync(&dir);
    blending(&dir);
    prediction(&dir);
}
