//! The passive compensator's efficiency against wave period through the
//! whole engine (vessel RAOs, crane tip, wire, gas spring) beside the damped
//! sprung mass's closed form; the numbers of docs/control.md's figure.

use liftsim_testkit::compensator_cases::{SWEEP_PERIODS_S, period_point};
use liftsim_validation::check;

#[test]
fn passive_efficiency_against_period_is_the_sprung_mass_closed_form() {
    for t in SWEEP_PERIODS_S {
        let (_, sim, closed) = period_point(t);
        // Compare transmissibilities (1 - efficiency), relative.
        let (ts, tc) = (1.0 - sim, 1.0 - closed);
        check!(
            id: "testkit.compensator.efficiency_vs_period",
            what: "transmissibility of the in-air passive compensator (T0 15 s, zeta 0.1) in a regular wave, whole engine, 15 periods 5-20 s",
            reference: "analytic: sqrt((1 + (2 z r)^2) / ((1 - r^2)^2 + (2 z r)^2))",
            unit: "relative",
            measured: (ts - tc).abs() / tc,
            at_most: 0.03,
            "period {t} s: efficiency {sim:.4} vs {closed:.4}"
        );
    }
}
