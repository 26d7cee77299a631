//! Human-readable summary tables for the terminal.

use std::io::Write;

use control::Mode;
use liftsim_scenario::Summary;

fn opt(v: Option<f64>, scale: f64, prec: usize) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{:.prec$}", x / scale))
}

/// The compensation efficiency where it measures what the mode does:
/// `n/a` for the modes that do not aim at heave compensation (wave
/// synchronisation follows the waves, deck tracking the deck).
fn efficiency(s: &Summary) -> String {
    match s.scenario.control.mode {
        Mode::WaveSync | Mode::Deck => "n/a".to_string(),
        _ => opt(s.metrics.compensation_efficiency, 1.0, 3),
    }
}

/// What the efficiency row means, printed under the table.
pub const EFFICIENCY_NOTE: &str = "(*) 1 - payload residual RMS / tip heave RMS: the part of the \
     crane tip's heave kept off the payload (1 = all, 0 = none, < 0 = amplified); n/a for \
     wave-sync and deck, which follow the waves or the deck instead";

/// The rows: label, unit, value per summary.
fn rows(s: &Summary) -> Vec<(&'static str, String)> {
    let m = &s.metrics;
    let mut rows = vec![
        (
            "max wire tension [kN]",
            format!("{:.1}", m.max_wire_tension_n / 1e3),
        ),
        (
            "min wire tension [kN]",
            format!("{:.1}", m.min_wire_tension_n / 1e3),
        ),
        (
            "std wire tension [kN]",
            format!("{:.1}", m.std_wire_tension_n / 1e3),
        ),
        ("slack events", m.slack_events.to_string()),
        ("max snap load [kN]", opt(m.max_snap_load_n, 1e3, 1)),
        (
            "max |hydro force| [kN]",
            format!("{:.1}", m.max_abs_hydro_force_n / 1e3),
        ),
        (
            "splash zone max |hydro| [kN]",
            opt(m.splash_zone_max_abs_hydro_force_n, 1e3, 1),
        ),
        (
            "DNV slack sling",
            if m.dnv_slack_sling_ok {
                "ok".into()
            } else {
                "FAIL".into()
            },
        ),
        ("tip heave rms [m]", format!("{:.3}", m.tip_heave_rms_m)),
        (
            "payload residual rms [m]",
            opt(m.payload_residual_rms_m, 1.0, 3),
        ),
        ("compensation efficiency (*)", efficiency(s)),
        (
            "max winch speed [m/s]",
            format!("{:.3}", m.max_winch_speed_m_s),
        ),
        (
            "max winch accel [m/s^2]",
            format!("{:.3}", m.max_winch_accel_m_s2),
        ),
        (
            "max winch power [kW]",
            format!("{:.1}", m.max_winch_power_w / 1e3),
        ),
        ("saturation events", m.saturation_events.to_string()),
        (
            "landing rel. velocity [m/s]",
            opt(m.landing_relative_velocity_m_s, 1.0, 3),
        ),
    ];
    if let Some(b) = &m.seabed {
        rows.extend([
            (
                "seabed landing speed [m/s]",
                opt(b.seabed_landing_speed_m_s, 1.0, 3),
            ),
            (
                "seabed contacts / lift-offs",
                format!("{} / {}", b.seabed_contacts, b.seabed_lift_offs),
            ),
            (
                "heave in the hold [m]",
                opt(b.hold_heave_amplitude_m, 1.0, 3),
            ),
            ("tension DAF", opt(b.tension_daf, 1.0, 3)),
            ("max top tension [kN]", opt(b.max_top_tension_n, 1e3, 1)),
        ]);
    }
    rows.push(("realtime factor", format!("{:.0}", s.realtime_factor)));
    rows
}

/// One run: a two-column table.
pub fn write_summary_table(out: &mut dyn Write, s: &Summary) -> std::io::Result<()> {
    write_comparison_table(out, &[(s.scenario.control.mode.name(), s)])
}

/// Several runs side by side, one column each (e.g. `none`, `wave-sync`,
/// `blended`).
pub fn write_comparison_table(
    out: &mut dyn Write,
    runs: &[(&str, &Summary)],
) -> std::io::Result<()> {
    let table: Vec<Vec<(&str, String)>> = runs.iter().map(|(_, s)| rows(s)).collect();
    let Some(first) = table.first() else {
        return Ok(());
    };
    let w0 = first.iter().map(|(l, _)| l.len()).max().unwrap_or(0);
    let widths: Vec<usize> = runs
        .iter()
        .zip(&table)
        .map(|((name, _), r)| {
            r.iter()
                .map(|(_, v)| v.len())
                .chain(std::iter::once(name.len()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    write!(out, "{:w0$}", "")?;
    for ((name, _), w) in runs.iter().zip(&widths) {
        write!(out, "  {name:>w$}")?;
    }
    writeln!(out)?;
    for (i, (label, _)) in first.iter().enumerate() {
        write!(out, "{label:w0$}")?;
        for (r, w) in table.iter().zip(&widths) {
            let v = r.get(i).map_or("", |(_, v)| v.as_str());
            write!(out, "  {v:>w$}")?;
        }
        writeln!(out)?;
    }
    writeln!(out, "{EFFICIENCY_NOTE}")?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use sim_runner::Sample;
    use sim_runner::metrics::{MetricsConfig, ResidualWindow, compute_metrics};

    #[test]
    fn comparison_table_has_one_column_per_run() {
        let text = "[sea]\nkind = \"regular\"\namplitude_m = 1.0\nomega_rad_s = 0.8\n[vessel]\nrao_file = \"v.json\"\n";
        let scenario =
            liftsim_scenario::parse_scenario(text, std::path::Path::new("s.toml"), &[]).unwrap();
        let cfg = MetricsConfig {
            payload_height_m: 2.5,
            weight_in_air_n: 1e5,
            slack_threshold_n: 0.0,
            residual_window: ResidualWindow::WholeRun,
            compensator_stroke_m: None,
            seabed: None,
        };
        let samples = [
            Sample {
                wire_tension_n: 123_400.0,
                ..Sample::default()
            },
            Sample {
                wire_tension_n: 0.0,
                ..Sample::default()
            },
        ];
        let s = Summary::new(compute_metrics(&samples, &cfg), 10.0, 0.005, scenario);
        let mut out = Vec::new();
        write_comparison_table(&mut out, &[("none", &s), ("wave-sync", &s)]).unwrap();
        let text = String::from_utf8(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 19);
        assert!(text.ends_with(&format!("{EFFICIENCY_NOTE}\n")), "{text}");
        assert!(
            lines[0].trim_start().starts_with("none") && lines[0].ends_with("wave-sync"),
            "{text}"
        );
        assert!(
            lines[1].starts_with("max wire tension [kN]") && lines[1].ends_with("123.4"),
            "{text}"
        );
        assert!(
            text.contains("slack events") && text.contains("FAIL"),
            "{text}"
        );
        assert!(lines[17].ends_with("2000"), "{text}");
    }
}
