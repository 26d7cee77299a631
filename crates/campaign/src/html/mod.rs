//! `report.html`: one self-contained page next to `cases.csv` (no file or
//! network it loads): an operability heat map per group (control mode and
//! the other non-sea axes), the limiting Hs against the period, the stats
//! table (sortable, at most [`MAX_STATS_ROWS`] rows; `stats.csv` has them
//! all) and, for chosen case-seeds, the time-series plots. The data is one
//! JSON object in the page; `report.js` draws it. Built from the records
//! like the other reports, so it is as deterministic as they are.

use std::path::Path;

use serde::Serialize;

use crate::cases::{Plan, Role};
use crate::error::Result;
use crate::operability::OperabilityTable;
use crate::plots::{period_label, title_of};
use crate::store::write_atomic;
use crate::timeseries::TimeSeries;

/// Most rows of the stats table in the page.
pub const MAX_STATS_ROWS: usize = 2000;

const CSS: &str = include_str!("report.css");
const JS: &str = include_str!("report.js");

/// The page's data (serialised into it as JSON).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Page {
    /// The campaign's name (or file stem).
    pub title: String,
    /// Facts shown at the top: (what, value).
    pub facts: Vec<(String, String)>,
    /// The period axis's label with its unit (empty without one).
    pub period_label: String,
    /// The Hs values of the maps, m.
    pub hs_m: Vec<f64>,
    /// The periods of the maps (rows); a single `null` without a period axis.
    pub periods: Vec<Option<f64>>,
    /// One heat map per group.
    pub maps: Vec<HeatMap>,
    /// Limiting Hs against the period, one chart per combination of the
    /// non-mode group axes, one line per control mode.
    pub limits: Vec<LimitChart>,
    /// The stats table.
    pub stats: Table,
    /// The time series of the chosen case-seeds.
    pub series: Vec<Series>,
    /// What the page could not show, and why.
    pub notes: Vec<String>,
}

/// One group's operability map.
#[derive(Debug, Clone, Serialize)]
pub struct HeatMap {
    /// `operability: control_mode = heave, ...`.
    pub title: String,
    /// `cells[period][hs]`, `null` when not run.
    pub cells: Vec<Vec<Option<MapCell>>>,
    /// The limiting Hs per period, m.
    pub limiting_hs_m: Vec<Option<f64>>,
    /// Operable cells.
    pub workable: usize,
    /// Cells run.
    pub run: usize,
}

/// One Hs x period cell.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct MapCell {
    /// Enough seeds pass.
    pub operable: bool,
    /// Share of the seeds present that pass.
    pub pass_fraction: f64,
}

/// One chart of limiting Hs against the period.
#[derive(Debug, Clone, Serialize)]
pub struct LimitChart {
    /// The other group axes' values.
    pub title: String,
    /// One line per group of the chart.
    pub lines: Vec<LimitLine>,
}

/// A group's limiting Hs per period.
#[derive(Debug, Clone, Serialize)]
pub struct LimitLine {
    /// The control mode (or the group's labels).
    pub label: String,
    /// (period, limiting Hs or `null` when the smallest Hs fails).
    pub points: Vec<(f64, Option<f64>)>,
}

/// A table of text cells as the CSV has them.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Table {
    /// Column names.
    pub columns: Vec<String>,
    /// Rows (at most [`MAX_STATS_ROWS`]).
    pub rows: Vec<Vec<String>>,
    /// Rows in the CSV.
    pub total: usize,
}

impl Table {
    /// Adds a row while under the limit; counts it always.
    pub fn push(&mut self, row: &[String]) {
        if self.rows.len() < MAX_STATS_ROWS {
            self.rows.push(row.to_vec());
        }
        self.total += 1;
    }
}

/// A case-seed's time series.
#[derive(Debug, Clone, Serialize)]
pub struct Series {
    /// The case-seed id.
    pub id: String,
    /// Its axis values, `name = value, ...`.
    pub label: String,
    /// The series.
    #[serde(flatten)]
    pub data: TimeSeries,
}

/// The heat maps and limiting-Hs charts of the operability tables.
pub fn operability(page: &mut Page, plan: &Plan, tables: &[OperabilityTable]) {
    page.period_label = period_label(plan).to_owned();
    if let Some(t) = tables.first() {
        page.hs_m = t.hs_m.clone();
        page.periods = t.periods.clone();
    }
    for t in tables {
        page.maps.push(HeatMap {
            title: title_of(plan, &t.group),
            cells: (0..t.periods.len())
                .map(|p| {
                    (0..t.hs_m.len())
                        .map(|h| {
                            t.cell(p, h).map(|c| MapCell {
                                operable: c.operable,
                                pass_fraction: c.pass_fraction,
                            })
                        })
                        .collect()
                })
                .collect(),
            limiting_hs_m: (0..t.periods.len()).map(|p| t.limiting_hs_m(p)).collect(),
            workable: t.workable_cells(),
            run: t.run_cells(),
        });
    }
    if plan.period.is_none() {
        return;
    }
    let groups: Vec<&str> = plan
        .columns
        .iter()
        .filter(|c| c.role == Role::Group)
        .map(|c| c.name.as_str())
        .collect();
    let mode_col = groups.iter().position(|g| *g == "control_mode");
    for t in tables {
        let others: Vec<String> = groups
            .iter()
            .zip(&t.group)
            .enumerate()
            .filter(|(i, _)| Some(*i) != mode_col)
            .map(|(_, (name, v))| format!("{name} = {v}"))
            .collect();
        let title = if others.is_empty() {
            "limiting Hs".to_owned()
        } else {
            format!("limiting Hs: {}", others.join(", "))
        };
        let line = LimitLine {
            label: match mode_col {
                Some(i) => t.group.get(i).cloned().unwrap_or_default(),
                None if t.group.is_empty() => "all".to_owned(),
                None => t.group.join(", "),
            },
            points: t
                .periods
                .iter()
                .enumerate()
                .filter_map(|(p, per)| Some(((*per)?, t.limiting_hs_m(p))))
                .collect(),
        };
        match page.limits.iter_mut().find(|c| c.title == title) {
            Some(c) => c.lines.push(line),
            None => page.limits.push(LimitChart {
                title,
                lines: vec![line],
            }),
        }
    }
}

/// The JSON of the page, safe inside a `<script>` element.
fn data_json(page: &Page) -> Result<String> {
    let json = serde_json::to_string(page).map_err(|e| crate::Error::Report {
        message: format!("report data: {e}"),
    })?;
    Ok(json.replace("</", "<\\/"))
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The page's text.
pub fn render(page: &Page) -> Result<String> {
    let data = data_json(page)?;
    let title = escape(&page.title);
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n\
         <title>{title}: campaign report</title>\n<style>\n{CSS}</style>\n</head>\n\
         <body>\n<header><h1>{title}</h1><p class=\"sub\">liftsim campaign report</p></header>\n\
         <div id=\"errors\" hidden></div>\n<main id=\"report\"><noscript>This report \
         draws its tables and plots with JavaScript.</noscript></main>\n\
         <script id=\"data\" type=\"application/json\">{data}</script>\n\
         <script>\n{JS}</script>\n</body>\n</html>\n"
    ))
}

/// Writes `dir/report.html`.
pub fn write(dir: &Path, page: &Page) -> Result<()> {
    write_atomic(&dir.join("report.html"), render(page)?.as_bytes())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_cannot_close_the_script_element() {
        let page = Page {
            title: "a </script><b>".to_owned(),
            notes: vec!["</script>".to_owned()],
            ..Page::default()
        };
        let html = render(&page).unwrap();
        assert_eq!(html.matches("</script>").count(), 2, "{html}");
        assert!(html.contains("<title>a &lt;/script&gt;&lt;b&gt;: campaign report</title>"));
        // The JSON still parses, with the text intact.
        let start = html.find("application/json\">").unwrap() + 18;
        let end = start + html[start..].find("</script>").unwrap();
        let v: serde_json::Value = serde_json::from_str(&html[start..end]).unwrap();
        assert_eq!(v["notes"][0], "</script>");
    }

    #[test]
    fn table_keeps_the_first_rows_and_counts_all() {
        let mut t = Table::default();
        for i in 0..MAX_STATS_ROWS + 5 {
            t.push(&[i.to_string()]);
        }
        assert_eq!(t.rows.len(), MAX_STATS_ROWS);
        assert_eq!(t.total, MAX_STATS_ROWS + 5);
    }
}
