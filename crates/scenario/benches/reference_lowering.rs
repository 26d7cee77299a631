//! The whole reference lowering (docs/performance.md): the bundled
//! `thesis-ss5` scenario (Pierson-Moskowitz Hs 3 m, 200 wave components,
//! RAO vessel, fixed crane tip, elastic wire, winch, splash-zone hydro)
//! run for 300 s simulated at the accuracy-validated time step 0.01 s
//! (`crates/testkit/tests/it/time_step.rs`, docs/performance.md) with
//! `none`, `wave-sync` and `heave` control, and with `none` at 0.005 s for
//! comparison; and `none`
//! at 0.01 s with an exact re-anchoring every 10 steps
//! (`..._anchor_every_10`) and with the incremental anchor moved every
//! step (`..._anchor_every_1`) against the default (incremental, every 2
//! steps; crates/waves/src/probe/anchor.rs); and `none` at 0.005 s with
//! the vessel evaluated every step (`..._vessel_every_step`) against its
//! coarse grid (sim-runner's `engine::vessel_grid`).
//!
//! Scenario loading, wave realisation, RAO interpolation and engine
//! construction are outside the timed part: each iteration times one
//! [`Engine::run`] (step loop, controller, sensors, metrics per step,
//! decimated recording). Besides criterion's estimate the bench prints the
//! real-time factor `300 s / time` of the fastest of a few runs, both for
//! the wall clock and for the thread's on-CPU time
//! (`/proc/thread-self/schedstat`, which other processes on a loaded
//! machine do not inflate), with the load average.
//!
//! `cargo bench -p liftsim-scenario --bench reference_lowering`

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use liftsim_scenario::build::engine_setup;
use liftsim_scenario::{FileCheck, Scenario, load_scenario, resolve_scenario_path};
use sim_runner::engine::{Engine, Stock};
use std::time::Duration;

#[path = "common/timing.rs"]
mod timing;

/// Simulated duration, s.
const DURATION_S: f64 = 300.0;

fn scenario(mode: &str, dt_s: f64) -> Scenario {
    let path = resolve_scenario_path("thesis-ss5").expect("bundled thesis-ss5");
    let sets = [
        format!("simulation.duration_s={DURATION_S}"),
        format!("simulation.dt_s={dt_s}"),
        format!("control.mode={mode}"),
    ];
    load_scenario(&path, &sets, FileCheck::Check).expect("thesis-ss5 loads")
}

/// How a bench case departs from the engine's defaults.
#[derive(Clone, Copy, Default)]
struct Variant {
    /// The wave anchor moved exactly every that many steps (an
    /// alternative to the anchor that follows the payload, to measure its
    /// cost) instead of following the payload every 2 steps.
    anchor_interval: Option<u32>,
    /// The vessels' coarse grid step, s (0: the vessels evaluated every
    /// step, to measure what the coarse grid saves).
    vessel_grid_step_s: Option<f64>,
}

/// The engine for `s` in variant `v`.
fn engine(s: &Scenario, v: Variant) -> Engine<Stock> {
    let (mut setup, metrics) = engine_setup(s).expect("engine setup");
    if let Some(k) = v.anchor_interval {
        setup.anchor_interval_steps = k;
    }
    if let Some(h) = v.vessel_grid_step_s {
        setup.vessel_grid_step_s = h;
    }
    Engine::new(setup, metrics).expect("engine")
}

/// With `LIFTSIM_BENCH_ONE_RUN=MODE,DT[,VESSEL_GRID_STEP_S]` set, the
/// bench makes one run and exits (for profiling under callgrind or perf
/// without criterion's loop).
fn one_run_from_env() -> bool {
    let Ok(spec) = std::env::var("LIFTSIM_BENCH_ONE_RUN") else {
        return false;
    };
    let mut fields = spec.split(',');
    let mode = fields.next().unwrap_or("none");
    let dt = fields.next().unwrap_or("0.005");
    let usage = "LIFTSIM_BENCH_ONE_RUN=MODE,DT[,VESSEL_GRID_STEP_S]";
    let s = scenario(mode, dt.parse().expect(usage));
    let v = Variant {
        vessel_grid_step_s: fields.next().map(|h| h.parse().expect(usage)),
        ..Variant::default()
    };
    let e = engine(&s, v);
    let out = e.run(&mut |_| {}).expect("run");
    eprintln!(
        "{mode} dt {dt}: {} steps, wall {:.3} s, max tension {:.1} N",
        out.steps, out.wall_seconds, out.metrics.max_wire_tension_n
    );
    true
}

fn bench(c: &mut Criterion) {
    if one_run_from_env() {
        return;
    }
    let mut g = c.benchmark_group("reference_lowering_300s");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(8));
    let anchor = |k| Variant {
        anchor_interval: Some(k),
        ..Variant::default()
    };
    let vessel_every_step = Variant {
        vessel_grid_step_s: Some(0.0),
        ..Variant::default()
    };
    for (mode, dt, variant) in [
        ("none", 0.01, Variant::default()),
        ("none", 0.01, anchor(10)),
        ("none", 0.01, anchor(1)),
        ("wave-sync", 0.01, Variant::default()),
        ("heave", 0.01, Variant::default()),
        ("none", 0.005, Variant::default()),
        ("none", 0.005, vessel_every_step),
    ] {
        let s = scenario(mode, dt);
        let mut name = format!("{mode}_dt{dt}");
        if let Some(k) = variant.anchor_interval {
            name += &format!("_anchor_every_{k}");
        }
        if variant.vessel_grid_step_s.is_some() {
            name += "_vessel_every_step";
        }
        // Real-time factor of the fastest of 5 runs: the engine's own wall
        // clock around the step loop, and the thread's on-CPU time.
        let (best, best_cpu) = timing::best_of(
            5,
            || engine(&s, variant),
            |e| e.run(&mut |_| {}).expect("run").wall_seconds,
        );
        eprintln!(
            "{name}: {:.0} steps, best wall {:.3} s (realtime factor {:.0}), best on-CPU \
             {:.3} s (realtime factor {:.0}) (loadavg {})",
            DURATION_S / dt,
            best,
            DURATION_S / best,
            best_cpu,
            DURATION_S / best_cpu,
            timing::load_average()
        );
        g.bench_function(&name, |b| {
            b.iter_batched(
                || engine(&s, variant),
                |e| e.run(&mut |_| {}).expect("run"),
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
