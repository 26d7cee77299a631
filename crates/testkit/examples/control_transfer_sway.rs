//! End-to-end figures with the full runner: deck landing in sea
//! state 4, pendulum damping (active and passive running wheel) and the
//! winch / compensating-cylinder split in sea state 5. Prints the numbers
//! docs/control.md quotes and writes its SVG plots into docs/control/.
//!
//! `cargo run --release -p liftsim-testkit --example control_transfer_sway`

use std::path::{Path, PathBuf};

use control::running_wheel::{RunningWheel, RunningWheelConfig};
use liftsim_output::plots::{Line, line, time_plot};
use liftsim_testkit::transfer_sway::*;
use plotters::style::RGBColor;
use sim_runner::Sample;

type R<T> = Result<T, Box<dyn std::error::Error>>;

const BLUE: RGBColor = RGBColor(31, 119, 180);
const ORANGE: RGBColor = RGBColor(255, 127, 14);
const GREEN: RGBColor = RGBColor(44, 160, 44);
const RED: RGBColor = RGBColor(214, 39, 40);

/// Seeds of the deck-landing spread.
const SEEDS: [u64; 8] = [1, 2, 3, 4, 5, 6, 7, 8];

fn write(dir: &Path, name: &str, svg: &str) -> R<()> {
    let path = dir.join(name);
    liftsim_output::write_atomic(&path, svg.as_bytes().to_vec())?;
    println!("wrote {}", path.display());
    Ok(())
}

fn deck(dir: &Path) -> R<()> {
    println!(
        "== Deck landing: v2v-ss4 (thesis SS4), {} seeds",
        SEEDS.len()
    );
    println!("mode   seed  t_land[s]  closing[m/s]  recontacts  max_sep_after[m]");
    let mut plot_runs = Vec::new();
    for mode in ["deck", "heave", "none"] {
        let mut v = Vec::new();
        let mut rc = Vec::new();
        for seed in SEEDS {
            let s = scenario(
                "v2v-ss4",
                &sets(&[
                    &format!("control.mode=\"{mode}\""),
                    &format!("sea.seed={seed}"),
                ]),
            )?;
            let r = run(&s)?;
            match landing(&r) {
                Some(l) => {
                    println!(
                        "{mode:6} {seed:4} {:10.2} {:13.3} {:11} {:17.3}",
                        l.t_s, l.closing_speed_m_s, l.recontacts, l.max_separation_m
                    );
                    v.push(l.closing_speed_m_s);
                    rc.push(f64::from(l.recontacts));
                }
                None => println!("{mode:6} {seed:4} no landing"),
            }
            if seed == SEEDS[0] {
                plot_runs.push((mode, r));
            }
        }
        let (m, sd) = mean_std(&v);
        let max = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let min = v.iter().copied().fold(f64::INFINITY, f64::min);
        let (rm, _) = mean_std(&rc);
        println!(
            "{mode:6} closing speed mean {m:.3} std {sd:.3} min {min:.3} max {max:.3} m/s; recontacts mean {rm:.2}"
        );
    }
    let colors = [BLUE, GREEN, ORANGE];
    let labels = ["deck", "heave", "none"];
    let lines: Vec<Line> = plot_runs
        .iter()
        .zip(colors)
        .zip(labels)
        .map(|(((_, r), c), l)| line(r.samples(), l, c, |s| s.payload_to_deck_m))
        .collect();
    let svg = time_plot(
        &format!(
            "v2v-ss4 seed {}: payload bottom above the landing point",
            SEEDS[0]
        ),
        "height above deck [m]",
        &lines,
        &[],
    )?;
    write(dir, "deck_landing.svg", &svg)?;
    Ok(())
}

fn sway(dir: &Path) -> R<()> {
    println!("== Pendulum damping: control-sway-calm (5 deg initial swing, calm sea)");
    let cases: [(&str, Vec<String>); 3] = [
        ("none", vec![]),
        ("active", sets(&["control.pendulum.damping_ratio=0.1"])),
        (
            "running wheel",
            sets(&["control.running_wheel.damper_n_s_m=70000.0"]),
        ),
    ];
    let mut lines = Vec::new();
    let mut base = None;
    for ((name, set), color) in cases.iter().zip([ORANGE, BLUE, GREEN]) {
        let s = scenario("control-sway-calm", set)?;
        let r = run(&s)?;
        let d = swing_decay(r.samples(), 0.0, s.simulation.duration_s, 1e-3);
        let l = hanging_length_m(r.samples());
        match d {
            Some(d) => {
                println!(
                    "{name:14} sigma {:.5} 1/s, 1/e decay time {:.1} s, zeta {:.4}, omega_d {:.4} rad/s, peaks {} ({:.4} -> {:.4} rad), L {l:.2} m",
                    d.sigma_1_s,
                    d.decay_time_s,
                    d.zeta,
                    d.omega_d_rad_s,
                    d.peaks,
                    d.first_peak_rad,
                    d.last_peak_rad
                );
                if *name == "none" {
                    base = Some(d);
                } else if let Some(b) = base {
                    println!(
                        "{name:14} decay time ratio damped / none = {:.4} (sigma ratio {:.1})",
                        d.decay_time_s / b.decay_time_s,
                        d.sigma_1_s / b.sigma_1_s.max(1e-12)
                    );
                }
            }
            None => println!("{name:14} no decay fit"),
        }
        if let Some(w) = r.output.wheel_peak_offset_m {
            println!("{name:14} wheel peak offset {w:.3} m");
        }
        if *name == "running wheel" {
            let rw = s.control.running_wheel.ok_or("no wheel")?;
            let model = RunningWheel::new(RunningWheelConfig {
                payload_mass_kg: s.payload.mass_kg,
                wheel_mass_kg: rw.wheel_mass_kg,
                length_m: l,
                spring_n_m: rw.spring_n_m,
                damper_n_s_m: rw.damper_n_s_m,
                pendulum_friction_n_m_s: 0.0,
                gravity_m_s2: 9.81,
            })?;
            let m = model.linear_modes();
            println!("{name:14} linear analysis of eqs. 3.41-3.42: {m:?}");
        }
        if let Some(p) = r.output.control.pendulum_saturations {
            println!("{name:14} pendulum damper saturations {p:?}");
        }
        lines.push(line(r.samples(), name, color, |s| {
            s.swing_angle_rad.to_degrees()
        }));
    }
    let svg = time_plot(
        "control-sway-calm: swing angle after a 5 deg release",
        "swing angle [deg]",
        &lines,
        &[],
    )?;
    write(dir, "pendulum_decay.svg", &svg)?;
    Ok(())
}

fn split(dir: &Path) -> R<()> {
    split_case(dir, "", &[])?;
    split_case(
        dir,
        "_small",
        &sets(&[
            "control.secondary.max_stroke_m=0.1",
            "control.secondary.max_speed_m_s=0.1",
            "control.secondary.max_power_w=10000.0",
        ]),
    )
}

fn split_case(dir: &Path, tag: &str, set: &[String]) -> R<()> {
    println!("== Several actuators: control-split-ss5 (SS5, heave) {set:?}");
    let s = scenario("control-split-ss5", set)?;
    let mut alone_s = s.clone();
    alone_s.control.secondary = None;
    let split = run(&s)?;
    let alone = run(&alone_s)?;
    let t0 = 20.0;
    let ua = winch_use(alone.samples(), t0);
    let us = winch_use(split.samples(), t0);
    let ea = efficiency(alone.samples(), t0);
    // The split run's tip includes the cylinder's offset: measure against
    // the nominal tip of the winch-alone run (same sea, same vessel).
    let es = efficiency_against_tip(split.samples(), alone.samples(), t0);
    println!("winch alone: {ua:?}, efficiency {ea:.4}");
    println!("with split : {us:?}, efficiency {es:.4}");
    println!(
        "saving: travel {:.3}, energy {:.3}, peak power {:.3}, rms power {:.3}, peak speed {:.3}",
        1.0 - us.travel_m / ua.travel_m,
        1.0 - us.energy_j / ua.energy_j,
        1.0 - us.peak_power_w / ua.peak_power_w,
        1.0 - us.rms_power_w / ua.rms_power_w,
        1.0 - us.peak_speed_m_s / ua.peak_speed_m_s
    );
    println!(
        "winch drive saturations alone {:?}",
        alone.output.saturation
    );
    println!(
        "winch drive saturations split {:?}",
        split.output.saturation
    );
    println!(
        "controller winch saturations alone {:?}",
        alone.output.control.winch_saturations
    );
    println!(
        "controller winch saturations split {:?}",
        split.output.control.winch_saturations
    );
    if let Some(a) = split.output.control.allocation {
        println!("allocation report: {a:?}");
        println!(
            "commanded savings: travel {:.3}, energy {:.3}, peak power {:.3}",
            a.winch_travel_saving(),
            a.winch_energy_saving(),
            a.winch_peak_power_saving()
        );
    }
    let offset: Vec<(f64, f64)> = split
        .samples()
        .iter()
        .zip(alone.samples())
        .map(|(x, a)| (x.t_s, x.tip_z_up_m - a.tip_z_up_m))
        .collect();
    let peak_offset = offset.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    println!("cylinder peak offset {peak_offset:.3} m");
    let win = |v: &[Sample]| -> Vec<Sample> {
        v.iter()
            .filter(|s| s.t_s >= 100.0 && s.t_s <= 160.0)
            .copied()
            .collect()
    };
    let (a, b) = (win(alone.samples()), win(split.samples()));
    let svg = time_plot(
        "control-split-ss5: winch speed, winch alone vs winch + cylinder",
        "speed [m/s]",
        &[
            line(&a, "winch alone", ORANGE, |s| s.winch_speed_m_s),
            line(&b, "winch with cylinder", BLUE, |s| s.winch_speed_m_s),
            Line {
                label: "cylinder offset up [m]",
                color: GREEN,
                points: offset
                    .iter()
                    .copied()
                    .filter(|p| p.0 >= 100.0 && p.0 <= 160.0)
                    .collect(),
            },
        ],
        &[],
    )?;
    write(dir, &format!("split_winch_speed{tag}.svg"), &svg)?;
    let svg = time_plot(
        "control-split-ss5: winch power",
        "power [W]",
        &[
            line(&a, "winch alone", ORANGE, |s| s.winch_power_w),
            line(&b, "winch with cylinder", BLUE, |s| s.winch_power_w),
        ],
        &[],
    )?;
    write(dir, &format!("split_winch_power{tag}.svg"), &svg)?;
    let _ = RED;
    Ok(())
}

fn main() -> R<()> {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../docs/control");
    std::fs::create_dir_all(&dir)?;
    let which: Vec<String> = std::env::args().skip(1).collect();
    let on = |w: &str| which.is_empty() || which.iter().any(|a| a == w);
    if on("deck") {
        deck(&dir)?;
    }
    if on("sway") {
        sway(&dir)?;
    }
    if on("split") {
        split(&dir)?;
    }
    Ok(())
}
