//! The operator's reference path: the phases of `[operation]` compiled into
//! the clearance of the payload's lowest point above the still water level
//! as a function of time (the thesis's reference z*_w, positive when clear
//! of the water).
//!
//! Each phase is a straight line in time (hold: speed 0; lower, splash,
//! land: constant speed). Where two phases meet, the speed changes:
//!
//! * with `transitions = "ramp"` (the default) by a **constant-acceleration
//!   (parabolic) blend centred on the phase boundary**: over
//!   `[T - tau/2, T + tau/2]`, `tau = |v_after - v_before| / a_max`, the
//!   speed ramps linearly from `v_before` to `v_after`. The clearance is
//!   then C1 (continuous speed, bounded acceleration `a_max`), equal to the
//!   straight lines outside the blends, and the phase boundaries `T` are
//!   where they were: each phase keeps its timing, the blend only rounds
//!   the corner (at `T` itself the clearance differs from the corner of the
//!   straight lines by `(v_after - v_before)^2 / (8 a_max)`). The stop
//!   after the last timed phase and the change to the landing approach speed
//!   are blended the same way; t = 0 is not (the engine starts the payload
//!   already moving at the first phase's speed, with no jolt).
//! * with `transitions = "step"` by a step, as in the thesis (a
//!   piecewise-linear z*_w; the thesis saw the wire force ring at its
//!   reference's slope change, and so does liftsim: a stiff winch stops the
//!   submerged payload at once and the wire snaps).
//!
//! [`ReferencePoint::rate_up_m_s`] is the exact time derivative of
//! [`ReferencePoint::clearance_m`] everywhere (also during a landing, whose
//! clearance keeps falling at the approach speed), and
//! [`ReferencePoint::accel_up_m_s2`] that of the rate (zero outside the
//! blends).

use serde::Serialize;

use crate::operation::{Operation, Phase, Transitions};

/// One timed, linear piece of the plan (the straight line of one phase,
/// before its corners are blended).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceSegment {
    /// Index of the phase in `operation.phases`.
    pub phase: usize,
    /// Start time, s.
    pub t_start_s: f64,
    /// End time, s.
    pub t_end_s: f64,
    /// Clearance of the straight line at `t_start_s`, m (positive up, above
    /// still water).
    pub clearance_start_m: f64,
    /// Rate of change of the clearance, m/s (negative while lowering).
    pub rate_up_m_s: f64,
}

/// A constant-acceleration blend between two speeds, centred on a phase
/// boundary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ReferenceBlend {
    /// The phase boundary, s (centre of the blend).
    pub t_center_s: f64,
    /// Half the blend's duration, s: `|rate_after - rate_before| / (2 a)`.
    pub half_width_s: f64,
    /// Clearance of the straight lines' corner at `t_center_s`, m.
    pub corner_clearance_m: f64,
    /// Rate before the blend, m/s (positive up).
    pub rate_before_up_m_s: f64,
    /// Rate after the blend, m/s (positive up).
    pub rate_after_up_m_s: f64,
    /// Constant acceleration within the blend, m/s^2 (positive up).
    pub accel_up_m_s2: f64,
}

impl ReferenceBlend {
    /// Start of the blend, s.
    pub fn t_start_s(&self) -> f64 {
        self.t_center_s - self.half_width_s
    }

    /// End of the blend, s.
    pub fn t_end_s(&self) -> f64 {
        self.t_center_s + self.half_width_s
    }
}

/// The reference at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReferencePoint {
    /// Reference clearance of the payload's lowest point above the still
    /// water level, m (positive up). During a landing it keeps falling at
    /// the approach speed (the payout a flat sea and a still deck would
    /// need).
    pub clearance_m: f64,
    /// Its exact time derivative, m/s (positive up). During a landing: the
    /// approach speed relative to the deck, negative.
    pub rate_up_m_s: f64,
    /// Time derivative of `rate_up_m_s`, m/s^2 (positive up): the blend's
    /// acceleration inside a blend, zero elsewhere.
    pub accel_up_m_s2: f64,
    /// Index of the current phase (`operation.phases.len()` after the last
    /// timed phase when the plan does not end with a landing). Phases
    /// change at the boundaries of the straight lines, blends or not.
    pub phase: usize,
    /// `Some(approach speed, m/s)` once the landing phase has begun.
    pub landing_speed_m_s: Option<f64>,
}

/// The compiled plan.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReferencePath {
    /// The timed pieces, in time order, contiguous from t = 0.
    pub segments: Vec<ReferenceSegment>,
    /// The blends at the phase boundaries where the speed changes, in time
    /// order, never overlapping (empty with `transitions = "step"`).
    pub blends: Vec<ReferenceBlend>,
    /// The landing phase (index, approach speed m/s), when the plan ends with one.
    pub landing: Option<(usize, f64)>,
    /// Clearance at the end of the last timed piece (straight lines), m.
    pub final_clearance_m: f64,
    /// Acceleration bound of the blends in force, m/s^2 (`None` with steps).
    pub max_accel_m_s2: Option<f64>,
}

/// The straight lines of `op`: segments, landing, final clearance.
fn straight_lines(
    op: &Operation,
    payload_height_m: f64,
) -> (Vec<ReferenceSegment>, Option<(usize, f64)>, f64) {
    let mut segments = Vec::with_capacity(op.phases.len());
    let mut t = 0.0;
    let mut clearance = op.initial_clearance_m;
    let mut landing = None;
    for (i, p) in op.phases.iter().enumerate() {
        let (duration, rate) = match *p {
            Phase::Hold { duration_s } => (duration_s, 0.0),
            Phase::Lower {
                speed_m_s,
                to_depth_m,
            } => ((clearance + to_depth_m) / speed_m_s, -speed_m_s),
            Phase::Splash {
                speed_m_s,
                margin_m,
            } => (
                (clearance + payload_height_m + margin_m) / speed_m_s,
                -speed_m_s,
            ),
            Phase::SetDown { speed_m_s, .. } => {
                let to = p.target_depth_m().unwrap_or(-clearance);
                ((clearance + to) / speed_m_s, -speed_m_s)
            }
            Phase::Land { speed_m_s } => {
                landing = Some((i, speed_m_s));
                break;
            }
        };
        segments.push(ReferenceSegment {
            phase: i,
            t_start_s: t,
            t_end_s: t + duration,
            clearance_start_m: clearance,
            rate_up_m_s: rate,
        });
        t += duration;
        clearance += rate * duration;
    }
    (segments, landing, clearance)
}

/// The speed change at the end of each segment: (boundary time, corner
/// clearance, rate before, rate after).
fn corners(
    segments: &[ReferenceSegment],
    landing: Option<(usize, f64)>,
) -> impl Iterator<Item = (f64, f64, f64, f64)> + '_ {
    segments.iter().enumerate().map(move |(k, s)| {
        let after = match segments.get(k + 1) {
            Some(next) => next.rate_up_m_s,
            None => landing.map_or(0.0, |(_, v)| -v),
        };
        let d = s.t_end_s - s.t_start_s;
        (
            s.t_end_s,
            s.clearance_start_m + s.rate_up_m_s * d,
            s.rate_up_m_s,
            after,
        )
    })
}

impl ReferencePath {
    /// Compiles `op` for a payload of vertical extent `payload_height_m`
    /// (a `splash` phase ends when the payload's top is `margin_m` deep).
    ///
    /// With `transitions = "ramp"` the blends use
    /// `op.max_accel_m_s2`, or [`Self::min_accel_m_s2`] if that is larger
    /// (a plan whose phases are too short for the blends at their ends;
    /// scenario validation rejects such a plan with an error naming
    /// `operation.max_accel_m_s2`, so this only matters for an
    /// [`Operation`] built in code).
    pub fn new(op: &Operation, payload_height_m: f64) -> Self {
        let (segments, landing, final_clearance_m) = straight_lines(op, payload_height_m);
        let mut blends = Vec::new();
        let mut max_accel_m_s2 = None;
        if op.transitions == Transitions::Ramp {
            let a = op
                .max_accel_m_s2
                .max(min_accel_for(&segments, landing))
                .max(f64::MIN_POSITIVE);
            max_accel_m_s2 = Some(a);
            blends.reserve(segments.len());
            for (t, c, v0, v1) in corners(&segments, landing) {
                let dv = v1 - v0;
                if dv != 0.0 {
                    blends.push(ReferenceBlend {
                        t_center_s: t,
                        half_width_s: dv.abs() / (2.0 * a),
                        corner_clearance_m: c,
                        rate_before_up_m_s: v0,
                        rate_after_up_m_s: v1,
                        accel_up_m_s2: a.copysign(dv),
                    });
                }
            }
        }
        Self {
            segments,
            blends,
            landing,
            final_clearance_m,
            max_accel_m_s2,
        }
    }

    /// The smallest blend acceleration, m/s^2, for which the blends of
    /// `op` fit: each phase must be at least as long as the halves of the
    /// blends at its two ends (`(|dv_start| + |dv_end|) / (2 a)`), and the
    /// first phase's end blend must start at or after t = 0. 0 when no
    /// speed changes.
    pub fn min_accel_m_s2(op: &Operation, payload_height_m: f64) -> f64 {
        let (segments, landing, _) = straight_lines(op, payload_height_m);
        min_accel_for(&segments, landing)
    }

    /// End of the last timed piece, s (where a landing begins).
    pub fn timed_end_s(&self) -> f64 {
        self.segments.last().map_or(0.0, |s| s.t_end_s)
    }

    /// The straight line (no blend) at `t_s`: clearance, rate, phase,
    /// landing speed.
    fn line_at(&self, t_s: f64) -> (f64, f64, usize, Option<f64>) {
        let i = self.segments.partition_point(|s| s.t_end_s <= t_s);
        if let Some(s) = self.segments.get(i) {
            let dt = (t_s - s.t_start_s).max(0.0);
            return (
                s.clearance_start_m + s.rate_up_m_s * dt,
                s.rate_up_m_s,
                s.phase,
                None,
            );
        }
        let dt = (t_s - self.timed_end_s()).max(0.0);
        match self.landing {
            Some((phase, speed)) => (
                self.final_clearance_m - speed * dt,
                -speed,
                phase,
                Some(speed),
            ),
            None => (
                self.final_clearance_m,
                0.0,
                self.segments.last().map_or(0, |s| s.phase + 1),
                None,
            ),
        }
    }

    /// The reference at time `t_s` (no allocation; O(log phases)).
    pub fn at(&self, t_s: f64) -> ReferencePoint {
        let (clearance, rate, phase, landing) = self.line_at(t_s);
        let mut p = ReferencePoint {
            clearance_m: clearance,
            rate_up_m_s: rate,
            accel_up_m_s2: 0.0,
            phase,
            landing_speed_m_s: landing,
        };
        let i = self.blends.partition_point(|b| b.t_end_s() <= t_s);
        if let Some(b) = self.blends.get(i)
            && t_s > b.t_start_s()
        {
            let since_start = t_s - b.t_start_s();
            p.clearance_m = b.corner_clearance_m
                + b.rate_before_up_m_s * (t_s - b.t_center_s)
                + 0.5 * b.accel_up_m_s2 * since_start * since_start;
            p.rate_up_m_s = b.rate_before_up_m_s + b.accel_up_m_s2 * since_start;
            p.accel_up_m_s2 = b.accel_up_m_s2;
        }
        p
    }
}

/// [`ReferencePath::min_accel_m_s2`] from the straight lines.
fn min_accel_for(segments: &[ReferenceSegment], landing: Option<(usize, f64)>) -> f64 {
    let mut dv_start = 0.0; // no blend at t = 0
    let mut a_min: f64 = 0.0;
    for ((_, _, v0, v1), s) in corners(segments, landing).zip(segments) {
        let dv_end = (v1 - v0).abs();
        let d = s.t_end_s - s.t_start_s;
        let need = dv_start + dv_end;
        if need > 0.0 {
            a_min = a_min.max(need / (2.0 * d));
        }
        dv_start = dv_end;
    }
    a_min
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thesis_plan(transitions: Transitions, max_accel_m_s2: f64) -> Operation {
        Operation {
            initial_clearance_m: 5.0,
            phases: vec![
                Phase::Hold { duration_s: 10.0 },
                Phase::Splash {
                    speed_m_s: 0.2,
                    margin_m: 1.0,
                },
                Phase::Lower {
                    speed_m_s: 0.5,
                    to_depth_m: 20.0,
                },
            ],
            transitions,
            max_accel_m_s2,
        }
    }

    #[test]
    fn hold_splash_lower_by_hand_with_steps() {
        // Start 5 m clear, hold 10 s, splash at 0.2 m/s until the top of a
        // 2.5 m payload is 1 m deep (bottom 3.5 m deep: 8.5 m at 0.2 m/s =
        // 42.5 s), then 0.5 m/s to 20 m (16.5 m = 33 s).
        let r = ReferencePath::new(&thesis_plan(Transitions::Step, 0.2), 2.5);
        assert_eq!(r.segments.len(), 3);
        assert!(r.blends.is_empty());
        assert!((r.timed_end_s() - 85.5).abs() < 1e-12);
        let p = r.at(5.0);
        assert_eq!((p.clearance_m, p.rate_up_m_s, p.phase), (5.0, 0.0, 0));
        let p = r.at(20.0);
        assert!((p.clearance_m - 3.0).abs() < 1e-12 && p.rate_up_m_s == -0.2 && p.phase == 1);
        let p = r.at(52.5);
        assert!((p.clearance_m + 3.5).abs() < 1e-12 && p.phase == 2, "{p:?}");
        let p = r.at(1000.0);
        assert!((p.clearance_m + 20.0).abs() < 1e-12 && p.rate_up_m_s == 0.0 && p.phase == 3);
        assert_eq!(p.landing_speed_m_s, None);
    }

    #[test]
    fn ramp_blends_by_hand() {
        // a = 0.2: blends of 1 s at 10 s (0 -> -0.2), 1.5 s at 52.5 s
        // (-0.2 -> -0.5) and 2.5 s at 85.5 s (-0.5 -> 0).
        let r = ReferencePath::new(&thesis_plan(Transitions::Ramp, 0.2), 2.5);
        assert_eq!(r.blends.len(), 3);
        let w: Vec<f64> = r.blends.iter().map(|b| 2.0 * b.half_width_s).collect();
        for (got, want) in w.iter().zip([1.0, 1.5, 2.5]) {
            assert!((got - want).abs() < 1e-12, "{w:?}");
        }
        // Mid-blend at the boundary: half the speed change, and the corner
        // rounded by dv^2 / (8 a) = 0.04 / 1.6 = 0.025 m.
        let p = r.at(10.0);
        assert!((p.rate_up_m_s + 0.1).abs() < 1e-12, "{p:?}");
        assert!((p.clearance_m - (5.0 - 0.025)).abs() < 1e-12, "{p:?}");
        assert!((p.accel_up_m_s2 + 0.2).abs() < 1e-12);
        // Outside the blends: exactly the straight lines.
        let p = r.at(20.0);
        assert!((p.clearance_m - 3.0).abs() < 1e-12 && p.rate_up_m_s == -0.2);
        assert_eq!(p.accel_up_m_s2, 0.0);
        let p = r.at(1000.0);
        assert!((p.clearance_m + 20.0).abs() < 1e-12 && p.rate_up_m_s == 0.0);
        // 86.75 s is the end of the stop blend: at rest on the final depth.
        let p = r.at(86.75);
        assert!((p.clearance_m + 20.0).abs() < 1e-12 && p.rate_up_m_s.abs() < 1e-12);
    }

    #[test]
    fn min_accel_is_the_tightest_phase() {
        // Hold 1 s, lower 1 m at 1 m/s (1 s), stop: the lowering phase has
        // dv 1 at both ends -> a >= (1 + 1) / (2 * 1) = 1; the hold has
        // dv 0 at t = 0 and 1 at its end -> a >= 1 / 2.
        let op = Operation {
            initial_clearance_m: 10.0,
            phases: vec![
                Phase::Hold { duration_s: 1.0 },
                Phase::Lower {
                    speed_m_s: 1.0,
                    to_depth_m: -9.0,
                },
            ],
            transitions: Transitions::Ramp,
            max_accel_m_s2: 0.1,
        };
        assert!((ReferencePath::min_accel_m_s2(&op, 2.0) - 1.0).abs() < 1e-12);
        let r = ReferencePath::new(&op, 2.0);
        assert_eq!(r.max_accel_m_s2, Some(1.0));
        // The two blends just touch at t = 1.5 s.
        assert!((r.blends[0].t_end_s() - r.blends[1].t_start_s()).abs() < 1e-12);
    }

    #[test]
    fn landing_follows_the_timed_phases() {
        let op = Operation {
            initial_clearance_m: 10.0,
            phases: vec![
                Phase::Lower {
                    speed_m_s: 1.0,
                    to_depth_m: -6.0,
                },
                Phase::Land { speed_m_s: 0.25 },
            ],
            transitions: Transitions::Step,
            max_accel_m_s2: 0.2,
        };
        let r = ReferencePath::new(&op, 2.0);
        assert!((r.timed_end_s() - 4.0).abs() < 1e-12);
        let p = r.at(2.0);
        assert!((p.clearance_m - 8.0).abs() < 1e-12);
        let p = r.at(4.5);
        assert_eq!(
            (p.phase, p.landing_speed_m_s, p.rate_up_m_s),
            (1, Some(0.25), -0.25)
        );
        assert!((p.clearance_m - (6.0 - 0.125)).abs() < 1e-12);
    }
}
