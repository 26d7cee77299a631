//! Best-of-N timing of engine runs for the scenario crate's benches: the
//! engine's own wall clock around the step loop and the thread's on-CPU
//! time, with the machine's load average to read them by.

/// On-CPU time of the calling thread, s (Linux `schedstat`), if readable.
fn thread_cpu_s() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    let ns: f64 = s.split_whitespace().next()?.parse().ok()?;
    Some(ns * 1e-9)
}

/// The fastest of `runs` runs, each of a fresh engine from `make` (not
/// timed) run by `run` (which returns the engine's wall seconds of its
/// step loop): `(best wall s, best on-CPU s)`; on-CPU is NaN where the
/// thread's time cannot be read.
pub fn best_of<E>(
    runs: usize,
    mut make: impl FnMut() -> E,
    mut run: impl FnMut(E) -> f64,
) -> (f64, f64) {
    (0..runs)
        .map(|_| {
            let engine = make();
            let c0 = thread_cpu_s();
            let wall = run(engine);
            let cpu = match (c0, thread_cpu_s()) {
                (Some(a), Some(b)) => b - a,
                _ => f64::NAN,
            };
            (wall, cpu)
        })
        .fold((f64::INFINITY, f64::INFINITY), |(w, c), (a, b)| {
            (w.min(a), c.min(b))
        })
}

/// The 1, 5 and 15 minute load averages (`/proc/loadavg`), or empty.
pub fn load_average() -> String {
    let load = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    load.split_whitespace()
        .take(3)
        .collect::<Vec<_>>()
        .join(" ")
}
