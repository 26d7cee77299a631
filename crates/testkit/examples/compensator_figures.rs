//! docs/control.md's "Passive, active and hybrid" figures: the thesis sea
//! states SS3-SS6 with no compensation, active (winch) compensation, the
//! passive compensator of `passive-ss5`, the hybrid of `hybrid-ss5` and its
//! active-only cylinder; and the passive compensator's efficiency against
//! the period of a regular wave beside the closed form. Prints the tables
//! and writes the SVG plots into docs/control/.
//!
//! ```sh
//! cargo run --release -p liftsim-testkit --example compensator_figures [OUT_DIR]
//! ```
//!
//! The cases are those of crates/testkit/src/compensator_cases.rs, which
//! crates/testkit/tests/it/compensator_figures.rs asserts.

use std::path::{Path, PathBuf};

use liftsim_output::plots::{Line, time_plot, xy_plot};
use liftsim_testkit::compensator_cases::*;
use plotters::style::RGBColor;

/// Line colours.
const PALETTE: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

fn write(dir: &Path, name: &str, svg: Result<String, liftsim_output::Error>) {
    let svg = svg.unwrap_or_else(|e| panic!("plot {name}: {e}"));
    let path = dir.join(name);
    liftsim_output::write_atomic(&path, svg.into_bytes())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    println!("  wrote {}", path.display());
}

fn line(i: usize, label: &'static str, points: Vec<(f64, f64)>) -> Line {
    Line {
        label,
        color: PALETTE[i % PALETTE.len()],
        points,
    }
}

fn sea_states(dir: &Path) {
    println!("\n## SS3-SS6, held at 20 m (hold from {HOLD_FROM_S} s to 300 s)\n");
    println!(
        "| SS | compensation | tip heave [m] | payload heave [m] | efficiency | tension range [kN] | slack / max snap [kN] | max winch power [kW] | max active power [kW] | active energy [MJ] | end-stop hits |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
    let mut rows = Vec::new();
    for ss in 3..=6 {
        for c in Compensation::ALL {
            let r = sea_state_row(ss, c);
            println!(
                "| {} | {} | {:.3} | {:.3} | {:.2} | {:.1} | {} / {:.0} | {:.1} | {:.1} | {:.3} | {} |",
                r.ss,
                c.name(),
                r.tip_heave_m,
                r.payload_heave_m,
                r.efficiency,
                r.tension_range_n / 1e3,
                r.slack_events,
                r.max_snap_n / 1e3,
                r.max_winch_power_w / 1e3,
                r.max_active_power_w / 1e3,
                r.active_energy_j / 1e6,
                r.end_stop_hits
            );
            rows.push(r);
        }
    }
    let per = |f: fn(&SeaStateRow) -> f64| -> Vec<Line> {
        Compensation::ALL
            .iter()
            .enumerate()
            .map(|(i, c)| {
                line(
                    i,
                    c.name(),
                    rows.iter()
                        .filter(|r| r.compensation == *c)
                        .map(|r| (f64::from(r.ss), f(r)))
                        .collect(),
                )
            })
            .collect()
    };
    write(
        dir,
        "compensators_heave.svg",
        xy_plot(
            "Payload heave at 20 m, thesis sea states",
            "sea state",
            "payload heave (std) [m]",
            &per(|r| r.payload_heave_m),
            &[],
        ),
    );
    write(
        dir,
        "compensators_tension.svg",
        xy_plot(
            "Wire tension range over the lowering",
            "sea state",
            "max - min tension [kN]",
            &per(|r| r.tension_range_n / 1e3),
            &[],
        ),
    );
    write(
        dir,
        "compensators_power.svg",
        xy_plot(
            "Largest power of the compensating actuator (winch or cylinder)",
            "sea state",
            "max |power| [kW]",
            &per(|r| r.max_winch_power_w.max(r.max_active_power_w) / 1e3),
            &[],
        ),
    );
    // SS5 time series in the hold.
    let mut lines = Vec::new();
    for (i, c) in [
        Compensation::None,
        Compensation::Passive,
        Compensation::Hybrid,
    ]
    .into_iter()
    .enumerate()
    {
        let r = run(&sea_state_case(5, c));
        let pts: Vec<(f64, f64)> = r
            .samples()
            .iter()
            .filter(|s| (150.0..=210.0).contains(&s.t_s))
            .map(|s| (s.t_s, s.payload_z_up_m))
            .collect();
        let mean = pts.iter().map(|p| p.1).sum::<f64>() / pts.len() as f64;
        lines.push(line(
            i,
            c.name(),
            pts.into_iter().map(|(t, z)| (t, z - mean)).collect(),
        ));
    }
    write(
        dir,
        "compensators_ss5.svg",
        time_plot(
            "SS5, payload held at 20 m: elevation about its mean",
            "m, up",
            &lines,
            &[],
        ),
    );
}

fn period_sweep(dir: &Path) {
    println!(
        "\n## Passive efficiency against wave period (T0 {SWEEP_T0_S} s, zeta {SWEEP_ZETA}, payload in air)\n"
    );
    println!("| period [s] | efficiency, simulated | efficiency, closed form |");
    println!("| --- | --- | --- |");
    let mut sim = Vec::new();
    for t in SWEEP_PERIODS_S {
        let (t, s, c) = period_point(t);
        println!("| {t} | {s:.4} | {c:.4} |");
        sim.push((t, s));
    }
    let closed: Vec<(f64, f64)> = (0..=150)
        .map(|i| {
            let t = 4.0 + 17.0 * f64::from(i) / 150.0;
            (t, 1.0 - transmissibility(SWEEP_T0_S / t, SWEEP_ZETA))
        })
        .collect();
    write(
        dir,
        "compensator_efficiency_period.svg",
        xy_plot(
            "Passive compensator (T0 15 s, zeta 0.1): efficiency 1 - payload / tip heave",
            "wave period [s]",
            "efficiency",
            &[
                line(0, "closed form 1 - |H(w)|", closed),
                line(3, "liftsim (regular waves, whole engine)", sim),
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
    period_sweep(&dir);
    sea_states(&dir);
}
