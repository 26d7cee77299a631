//! Operability tables: per group (control mode and the other non-sea
//! axes), pass or fail per Hs x period cell, and the limiting Hs per
//! period.
//!
//! Limiting Hs at a period: the largest Hs run at that period such that
//! every Hs run at that period up to and including it is operable (cells
//! not run are skipped); none when the smallest Hs run already fails.

use crate::cases::{Plan, Role};
use crate::criteria::operable;
use crate::reports::CaseCounts;

/// One Hs x period cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cell {
    /// Whether the case is operable (enough seeds pass).
    pub operable: bool,
    /// Fraction of the seeds present that pass.
    pub pass_fraction: f64,
}

/// The operability grid of one group.
#[derive(Debug, Clone, PartialEq)]
pub struct OperabilityTable {
    /// The group's labels (one per `Role::Group` column, in column order).
    pub group: Vec<String>,
    /// The period values (ascending), or a single `None` without a period
    /// axis. Shared by all tables of a campaign.
    pub periods: Vec<Option<f64>>,
    /// The Hs values, m (ascending). Shared by all tables of a campaign.
    pub hs_m: Vec<f64>,
    /// Row-major cells (`periods x hs_m`); `None` when not run.
    cells: Vec<Option<Cell>>,
}

impl OperabilityTable {
    /// The cell at period index `p`, Hs index `h`.
    pub fn cell(&self, p: usize, h: usize) -> Option<Cell> {
        self.cells.get(p * self.hs_m.len() + h).copied().flatten()
    }

    /// The limiting Hs at period index `p` (see the module doc).
    pub fn limiting_hs_m(&self, p: usize) -> Option<f64> {
        let mut best = None;
        for (h, hs) in self.hs_m.iter().enumerate() {
            match self.cell(p, h) {
                None => continue,
                Some(c) if c.operable => best = Some(*hs),
                Some(_) => break,
            }
        }
        best
    }

    /// Operable cells at period index `p`.
    pub fn workable_in_row(&self, p: usize) -> usize {
        (0..self.hs_m.len())
            .filter(|h| self.cell(p, *h).is_some_and(|c| c.operable))
            .count()
    }

    /// Operable cells in the table.
    pub fn workable_cells(&self) -> usize {
        self.cells.iter().flatten().filter(|c| c.operable).count()
    }

    /// Cells that were run.
    pub fn run_cells(&self) -> usize {
        self.cells.iter().flatten().count()
    }
}

fn sorted_unique(mut v: Vec<f64>) -> Vec<f64> {
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

fn index_of(v: &[f64], x: f64) -> Option<usize> {
    v.binary_search_by(|p| p.total_cmp(&x)).ok()
}

/// Builds one table per group, groups in order of first appearance in
/// the product. Cases without a record contribute no cell; several cases
/// on one cell (a sea-state list with repeated Hs and period) combine by
/// "all must be operable".
pub fn build_tables(
    plan: &Plan,
    counts: &[CaseCounts],
    pass_fraction: f64,
) -> Vec<OperabilityTable> {
    let group_cols: Vec<usize> = plan
        .columns
        .iter()
        .enumerate()
        .filter(|(_, c)| c.role == Role::Group)
        .map(|(i, _)| i)
        .collect();
    let hs_m = sorted_unique(plan.cases.iter().filter_map(|c| c.hs_m).collect());
    let periods: Vec<Option<f64>> = if plan.period.is_some() {
        sorted_unique(plan.cases.iter().filter_map(|c| c.period).collect())
            .into_iter()
            .map(Some)
            .collect()
    } else {
        vec![None]
    };
    let mut tables: Vec<OperabilityTable> = Vec::new();
    for case in &plan.cases {
        let group: Vec<String> = group_cols
            .iter()
            .map(|i| case.labels.get(*i).cloned().unwrap_or_default())
            .collect();
        let t = match tables.iter().position(|t| t.group == group) {
            Some(i) => &mut tables[i],
            None => {
                tables.push(OperabilityTable {
                    group,
                    periods: periods.clone(),
                    hs_m: hs_m.clone(),
                    cells: vec![None; periods.len() * hs_m.len()],
                });
                let last = tables.len() - 1;
                &mut tables[last]
            }
        };
        let Some(c) = counts.get(case.index).copied() else {
            continue;
        };
        if c.present == 0 {
            continue;
        }
        let (Some(hs), p) = (case.hs_m, case.period) else {
            continue;
        };
        let pi = match p {
            Some(p) => periods.iter().position(|q| *q == Some(p)),
            None => Some(0),
        };
        let (Some(pi), Some(hi)) = (pi, index_of(&hs_m, hs)) else {
            continue;
        };
        let new = Cell {
            operable: operable(c.pass, c.present, pass_fraction),
            pass_fraction: c.pass as f64 / c.present as f64,
        };
        let slot = &mut t.cells[pi * hs_m.len() + hi];
        *slot = Some(match *slot {
            None => new,
            Some(old) => Cell {
                operable: old.operable && new.operable,
                pass_fraction: old.pass_fraction.min(new.pass_fraction),
            },
        });
    }
    tables
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::campaign::Campaign;
    use std::path::Path;

    fn plan(text: &str) -> Plan {
        Plan::new(&Campaign::from_toml(text, Path::new("c.toml")).unwrap()).unwrap()
    }

    /// Counts from a pass/fail function of (hs, tp), one seed per case.
    fn counts(plan: &Plan, pass: impl Fn(f64, f64) -> bool) -> Vec<CaseCounts> {
        plan.cases
            .iter()
            .map(|c| CaseCounts {
                present: 1,
                ok: 1,
                pass: usize::from(pass(c.hs_m.unwrap(), c.period.unwrap())),
            })
            .collect()
    }

    #[test]
    fn limiting_hs_is_the_last_before_the_first_failure() {
        let p = plan(
            "base_scenario = \"b\"\n[axes]\nhs_m = [3.0, 1.0, 2.0, 4.0]\ntp_s = [6.0, 10.0]\n",
        );
        // Tp 6: fails from Hs 3; Tp 10: fails at 2 but passes again at 3
        // (non-monotone): the limiting Hs is still 1.
        let t = build_tables(
            &p,
            &counts(&p, |hs, tp| if tp == 6.0 { hs < 3.0 } else { hs != 2.0 }),
            1.0,
        );
        assert_eq!(t.len(), 1);
        assert_eq!(t[0].hs_m, [1.0, 2.0, 3.0, 4.0]);
        assert_eq!(t[0].periods, [Some(6.0), Some(10.0)]);
        assert_eq!(t[0].limiting_hs_m(0), Some(2.0));
        assert_eq!(t[0].limiting_hs_m(1), Some(1.0));
        assert_eq!(t[0].workable_in_row(1), 3);
        let all = build_tables(&p, &counts(&p, |_, _| true), 1.0);
        assert_eq!(all[0].limiting_hs_m(0), Some(4.0));
        let none = build_tables(&p, &counts(&p, |_, _| false), 1.0);
        assert_eq!(none[0].limiting_hs_m(0), None);
        assert_eq!(none[0].workable_cells(), 0);
        assert_eq!(none[0].run_cells(), 8);
    }

    #[test]
    fn cells_not_run_are_skipped_and_groups_split_by_mode() {
        let p = plan(
            "base_scenario = \"b\"\n[axes]\ncontrol_mode = [\"none\", \"heave\"]\n\
             [[sea_state]]\nhs_m = 1.2\nwp_rad_s = 1.57\n\
             [[sea_state]]\nhs_m = 3.0\nwp_rad_s = 1.57\n\
             [[sea_state]]\nhs_m = 5.4\nwp_rad_s = 0.74\n",
        );
        let mode = |i: usize| p.cases[i].labels[0].clone();
        let c: Vec<CaseCounts> = p
            .cases
            .iter()
            .map(|c| CaseCounts {
                present: 4,
                ok: 4,
                // none: only Hs 1.2 passes; heave: 3 of 4 seeds at Hs 5.4.
                pass: match (mode(c.index).as_str(), c.hs_m) {
                    ("none", Some(h)) if h < 2.0 => 4,
                    ("none", _) => 1,
                    (_, Some(h)) if h > 5.0 => 3,
                    _ => 4,
                },
            })
            .collect();
        let t = build_tables(&p, &c, 0.75);
        assert_eq!(t.len(), 2);
        assert_eq!(t[0].group, ["none"]);
        assert_eq!(t[0].periods, [Some(0.74), Some(1.57)]);
        assert_eq!(t[0].limiting_hs_m(1), Some(1.2));
        assert_eq!(t[0].limiting_hs_m(0), None);
        assert_eq!(t[1].limiting_hs_m(0), Some(5.4));
        assert_eq!(t[1].limiting_hs_m(1), Some(3.0));
        assert_eq!(t[1].cell(0, 0), None);
        assert_eq!(t[1].cell(0, 2).unwrap().pass_fraction, 0.75);
        assert_eq!((t[0].workable_cells(), t[1].workable_cells()), (1, 3));
    }
}
