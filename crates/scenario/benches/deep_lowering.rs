//! A deep-water lowering (docs/performance.md): the bundled
//! `deep-template` scenario (a 150 t template through the splash zone to
//! the seabed at 1500 m, landed and set down, JONSWAP Hs 2.5 m with 150
//! components, a power-law current) on its wire of 30 segments, 1900 s
//! simulated at its time step 0.008 s, without and with heave
//! compensation.
//!
//! As `reference_lowering`: the timed part is one [`Engine::run`] of the
//! distributed wire's engine (setup outside it); besides criterion's
//! estimate the bench prints the real-time factor of the fastest of three
//! runs, for the wall clock and for the thread's on-CPU time.
//!
//! `cargo bench -p liftsim-scenario --bench deep_lowering`

use std::time::Duration;

#[path = "common/timing.rs"]
mod timing;

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use liftsim_scenario::build::{engine_setup, line_lift};
use liftsim_scenario::{FileCheck, Scenario, load_scenario, resolve_scenario_path};
use sim_runner::engine::{Engine, Stock, WithLift};
use wire_winch::LineLift;

fn scenario(name: &str) -> Scenario {
    let path = resolve_scenario_path(name).expect("bundled deep-water scenario");
    load_scenario(&path, &[], FileCheck::Check).expect("it loads")
}

fn engine(s: &Scenario) -> Engine<WithLift<Stock, LineLift>> {
    let (setup, metrics) = engine_setup(s).expect("engine setup");
    let line = line_lift(s, &setup.lift)
        .expect("line")
        .expect("a distributed wire");
    Engine::new(setup.with_lift(line), metrics).expect("engine")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("deep_lowering_1500m_30_segments");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(30));
    for name in ["deep-template", "deep-template-heave"] {
        let s = scenario(name);
        let sim_s = s.simulation.duration_s;
        let (best, best_cpu) = timing::best_of(
            3,
            || engine(&s),
            |e| e.run(&mut |_| {}).expect("run").wall_seconds,
        );
        eprintln!(
            "{name}: {sim_s} s simulated, best wall {best:.3} s (realtime factor {:.0}), best \
             on-CPU {best_cpu:.3} s (realtime factor {:.0}) (loadavg {})",
            sim_s / best,
            sim_s / best_cpu,
            timing::load_average()
        );
        g.bench_function(name, |b| {
            b.iter_batched(
                || engine(&s),
                |e| e.run(&mut |_| {}).expect("run"),
                BatchSize::LargeInput,
            )
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
