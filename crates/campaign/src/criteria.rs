//! Operability criteria applied to one run's summary.

use crate::campaign::{Criteria, TensionLimit};
use crate::metrics::{Metric, RunMetrics};

/// The verdict on one run: whether it passes, and the name of every
/// criterion it fails (`slack`, `dnv_slack_sling`, `max_tension`,
/// `landing_velocity`, `winch_speed`, `winch_power`, `metric:<key>`,
/// `failed_run`). A criterion whose metric is absent or not finite (a
/// compensator metric of a run without one, say) fails with
/// `missing:<key>`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verdict {
    /// True when no criterion failed.
    pub pass: bool,
    /// The failed criteria, in the order above.
    pub reasons: Vec<String>,
}

/// A metric's number, or the `missing:<key>` reason.
fn number(m: &RunMetrics, metric: Metric) -> Result<f64, String> {
    m.get(metric)
        .number()
        .ok_or_else(|| format!("missing:{metric}"))
}

/// Applies the criteria to a completed run's metrics.
pub fn judge(c: &Criteria, m: &RunMetrics) -> Verdict {
    let mut reasons = Vec::new();
    let at_most = |reasons: &mut Vec<String>, name: &str, metric: Metric, limit: Option<f64>| {
        if let Some(limit) = limit {
            match number(m, metric) {
                Ok(v) if v <= limit => {}
                Ok(_) => reasons.push(name.to_owned()),
                Err(e) => reasons.push(e),
            }
        }
    };
    if c.no_slack && m.metrics.slack_events > 0 {
        reasons.push("slack".to_owned());
    }
    if c.dnv_slack_sling && !m.metrics.dnv_slack_sling_ok {
        reasons.push("dnv_slack_sling".to_owned());
    }
    match &c.max_tension_n {
        Some(TensionLimit::Newton(limit)) => {
            at_most(
                &mut reasons,
                "max_tension",
                Metric::MaxWireTensionN,
                Some(*limit),
            );
        }
        Some(TensionLimit::Named(_)) => match number(m, Metric::SafeWorkingLoadN) {
            Ok(swl) => at_most(
                &mut reasons,
                "max_tension",
                Metric::MaxWireTensionN,
                Some(swl),
            ),
            Err(e) => reasons.push(e),
        },
        None => {}
    }
    if let Some(limit) = c.landing_velocity_m_s {
        // None (or not finite): no landing in this operation, nothing to judge.
        if let Some(v) = m.get(Metric::LandingRelativeVelocityMS).number()
            && v.abs() > limit
        {
            reasons.push("landing_velocity".to_owned());
        }
    }
    at_most(
        &mut reasons,
        "winch_speed",
        Metric::MaxWinchSpeedMS,
        c.max_winch_speed_m_s,
    );
    at_most(
        &mut reasons,
        "winch_power",
        Metric::MaxWinchPowerW,
        c.max_winch_power_w,
    );
    for lim in &c.metric {
        match number(m, lim.metric) {
            Ok(v) => {
                if lim.max.is_some_and(|x| v > x) || lim.min.is_some_and(|x| v < x) {
                    reasons.push(format!("metric:{}", lim.metric));
                }
            }
            Err(e) => reasons.push(e),
        }
    }
    Verdict {
        pass: reasons.is_empty(),
        reasons,
    }
}

/// Whether a case with `passed` of `total` seeds passing is operable.
/// Compared in integers (`passed >= ceil(fraction * total)` up to 1e-9),
/// so 0.9 of 20 seeds means 18.
pub fn operable(passed: usize, total: usize, fraction: f64) -> bool {
    if total == 0 {
        return false;
    }
    let need = (fraction * total as f64 - 1e-9).ceil().max(0.0) as usize;
    passed >= need.max(1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::campaign::MetricLimit;
    use crate::runner::CaseRunner;

    fn run() -> RunMetrics {
        crate::synthetic::SyntheticRunner::default()
            .run(std::path::Path::new("b"), &[], 1)
            .unwrap()
    }

    #[test]
    fn each_criterion_fails_on_its_own_metric() {
        let c = Criteria {
            no_slack: true,
            dnv_slack_sling: true,
            max_tension_n: Some(TensionLimit::Named("swl".into())),
            landing_velocity_m_s: Some(0.5),
            max_winch_speed_m_s: Some(2.0),
            max_winch_power_w: Some(1e6),
            pass_fraction: 1.0,
            metric: vec![MetricLimit {
                metric: Metric::MaxSnapLoadN,
                max: Some(10.0),
                min: None,
            }],
        };
        let mut good = run();
        let g = &mut good.metrics;
        g.slack_events = 0;
        g.dnv_slack_sling_ok = true;
        g.max_wire_tension_n = 100.0;
        g.landing_relative_velocity_m_s = None;
        g.max_winch_speed_m_s = 2.0;
        g.max_winch_power_w = 1e6;
        g.max_snap_load_n = Some(0.0);
        good.safe_working_load_n = Some(100.0);
        assert_eq!(judge(&c, &good).reasons, Vec::<String>::new());
        let mut bad = good.clone();
        let b = &mut bad.metrics;
        b.slack_events = 1;
        b.dnv_slack_sling_ok = false;
        b.max_wire_tension_n = 100.5;
        b.landing_relative_velocity_m_s = Some(-0.6);
        b.max_winch_speed_m_s = 2.01;
        b.max_winch_power_w = 1.1e6;
        b.max_snap_load_n = Some(11.0);
        let v = judge(&c, &bad);
        assert!(!v.pass);
        assert_eq!(
            v.reasons,
            [
                "slack",
                "dnv_slack_sling",
                "max_tension",
                "landing_velocity",
                "winch_speed",
                "winch_power",
                "metric:max_snap_load_n"
            ]
        );
        let mut missing = good.clone();
        missing.metrics.max_winch_power_w = f64::NAN;
        missing.metrics.max_snap_load_n = None;
        missing.safe_working_load_n = None;
        assert_eq!(
            judge(&c, &missing).reasons,
            [
                "missing:safe_working_load_n",
                "missing:max_winch_power_w",
                "missing:max_snap_load_n"
            ]
        );
    }

    #[test]
    fn no_criteria_passes_everything() {
        assert!(judge(&Criteria::default(), &run()).pass);
    }

    #[test]
    fn operable_fraction_in_integers() {
        assert!(operable(18, 20, 0.9));
        assert!(!operable(17, 20, 0.9));
        assert!(operable(20, 20, 1.0));
        assert!(!operable(19, 20, 1.0));
        assert!(operable(1, 3, 1.0 / 3.0));
        assert!(!operable(0, 0, 0.5));
    }
}
