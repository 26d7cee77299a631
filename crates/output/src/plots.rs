//! SVG plots of a run (plotters, SVG backend): the thesis's figure set
//! (figures 5.7-5.14: hydrodynamic force, wire force, payload-to-surface
//! distance against its reference) over time, with the splash zone shaded,
//! plus winch speed and power; with a seabed the payload's depth, its
//! landing and the seabed's reaction; and the wire's tension against
//! depth at chosen payload depths ([`tension_profile_plot`]).

use plotters::prelude::*;

use sim_runner::Sample;
use sim_runner::metrics::splash_zone_spans;
use sim_runner::profile::TensionProfile;

use crate::Error;

/// Plot size, pixels.
const SIZE: (u32, u32) = (900, 450);

/// One line on a plot.
pub struct Line {
    /// Legend text.
    pub label: &'static str,
    /// Colour.
    pub color: RGBColor,
    /// `(x, y)` points (x is time in s on [`time_plot`]).
    pub points: Vec<(f64, f64)>,
}

fn render_err(what: &str, e: impl std::fmt::Display) -> Error {
    Error::Render {
        what: what.to_string(),
        message: e.to_string(),
    }
}

/// The line of `f(sample)` against the sample time, s, leaving out
/// non-finite values, at most [`MAX_LINE_POINTS`] points ([`envelope`]).
pub fn line(
    samples: &[Sample],
    label: &'static str,
    color: RGBColor,
    f: impl Fn(&Sample) -> f64,
) -> Line {
    Line {
        label,
        color,
        points: envelope(samples, |s| (s.t_s, f(s))),
    }
}

/// Most points of a [`line`]: four per pixel of the plot's width.
pub const MAX_LINE_POINTS: usize = 4 * SIZE.0 as usize;

/// The finite points `point(s)` of `samples` in order, all of them up to
/// [`MAX_LINE_POINTS`] samples; beyond, the samples are cut into
/// `MAX_LINE_POINTS / 2` runs of consecutive ones and each run gives its
/// lowest and its highest point (the first of equals, in time order), so
/// that the line's envelope at the plot's resolution is the full series'
/// and its size does not grow with the run's length.
pub fn envelope(samples: &[Sample], point: impl Fn(&Sample) -> (f64, f64)) -> Vec<(f64, f64)> {
    let finite = |s: &Sample| Some(point(s)).filter(|(x, y)| x.is_finite() && y.is_finite());
    let n = samples.len();
    if n <= MAX_LINE_POINTS {
        return samples.iter().filter_map(finite).collect();
    }
    let runs = MAX_LINE_POINTS / 2;
    let mut out = Vec::with_capacity(MAX_LINE_POINTS);
    for r in 0..runs {
        let run = &samples[r * n / runs..(r + 1) * n / runs];
        let mut lo: Option<(usize, (f64, f64))> = None;
        let mut hi: Option<(usize, (f64, f64))> = None;
        for (i, p) in run
            .iter()
            .enumerate()
            .filter_map(|(i, s)| Some((i, finite(s)?)))
        {
            if lo.is_none_or(|(_, q)| p.1 < q.1) {
                lo = Some((i, p));
            }
            if hi.is_none_or(|(_, q)| p.1 > q.1) {
                hi = Some((i, p));
            }
        }
        match (lo, hi) {
            (Some(a), Some(b)) if a.0 < b.0 => out.extend([a.1, b.1]),
            (Some(a), Some(b)) if a.0 > b.0 => out.extend([b.1, a.1]),
            (Some(a), _) => out.push(a.1),
            _ => {}
        }
    }
    out
}

/// The SI prefix for values up to `max_abs` in unit `unit` (`N`, `W`):
/// the unit name (`kN`, `MW`) and the factor the values are multiplied by,
/// so that the axis reads in the hundreds at most.
pub fn si_prefix(max_abs: f64, unit: &str) -> (String, f64) {
    let (prefix, factor) = if max_abs >= 1e9 {
        ("G", 1e-9)
    } else if max_abs >= 1e6 {
        ("M", 1e-6)
    } else if max_abs >= 1e3 {
        ("k", 1e-3)
    } else {
        ("", 1.0)
    };
    (format!("{prefix}{unit}"), factor)
}

/// `lines` in the SI prefix that suits their largest value ([`si_prefix`])
/// of `unit`, with that unit's name.
pub fn in_si_prefix(lines: Vec<Line>, unit: &str) -> (Vec<Line>, String) {
    let max_abs = lines
        .iter()
        .flat_map(|l| l.points.iter())
        .map(|(_, y)| y.abs())
        .fold(0.0, f64::max);
    let (name, factor) = si_prefix(max_abs, unit);
    let lines = lines
        .into_iter()
        .map(|l| Line {
            points: l.points.into_iter().map(|(t, y)| (t, y * factor)).collect(),
            ..l
        })
        .collect();
    (lines, name)
}

/// An axis tick as people write it: no trailing zeros (`200`, `2.5`,
/// `0.125`), at most four decimals.
fn tick(v: &f64) -> String {
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".to_string()
    } else {
        s.to_string()
    }
}

/// Renders one time plot to an SVG string; `spans` are shaded (and
/// labelled "splash zone"; pass none for other plots).
pub fn time_plot(
    title: &str,
    y_label: &str,
    lines: &[Line],
    spans: &[(f64, f64)],
) -> Result<String, Error> {
    xy_plot(title, "t [s]", y_label, lines, spans)
}

/// Renders lines against any x (labelled `x_label`) to an SVG string;
/// `spans` of x are shaded as on [`time_plot`].
pub fn xy_plot(
    title: &str,
    x_label: &str,
    y_label: &str,
    lines: &[Line],
    spans: &[(f64, f64)],
) -> Result<String, Error> {
    let series: Vec<Series<'_>> = lines
        .iter()
        .map(|l| Series {
            label: l.label.to_string(),
            color: l.color,
            points: &l.points,
        })
        .collect();
    chart(
        title,
        x_label,
        y_label,
        &series,
        spans,
        &tick,
        SeriesLabelPosition::UpperRight,
    )
}

/// One line of [`chart`].
struct Series<'a> {
    label: String,
    color: RGBColor,
    points: &'a [(f64, f64)],
}

/// Renders `series` to an SVG string, the y ticks written by `y_tick`.
fn chart(
    title: &str,
    x_label: &str,
    y_label: &str,
    lines: &[Series<'_>],
    spans: &[(f64, f64)],
    y_tick: &dyn Fn(&f64) -> String,
    legend: SeriesLabelPosition,
) -> Result<String, Error> {
    let mut svg = String::new();
    let (mut t0, mut t1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (t, y) in lines.iter().flat_map(|l| l.points.iter()) {
        t0 = t0.min(*t);
        t1 = t1.max(*t);
        y0 = y0.min(*y);
        y1 = y1.max(*y);
    }
    if !t0.is_finite() {
        (t0, t1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    if t1 <= t0 {
        t1 = t0 + 1.0;
    }
    let pad = if y1 > y0 {
        0.05 * (y1 - y0)
    } else {
        y0.abs().max(1.0) * 0.05
    };
    let (y0, y1) = (y0 - pad, y1 + pad);
    {
        let root = SVGBackend::with_string(&mut svg, SIZE).into_drawing_area();
        let e = |e| render_err(title, e);
        root.fill(&WHITE).map_err(e)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 20))
            .margin(10)
            .margin_right(30)
            .x_label_area_size(40)
            .y_label_area_size(80)
            .build_cartesian_2d(t0..t1, y0..y1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .x_label_formatter(&tick)
            .y_label_formatter(y_tick)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(e)?;
        let shade = RGBColor(120, 170, 230).mix(0.25);
        let mut first = true;
        for &(a, b) in spans {
            let series = chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(a, y0), (b, y1)],
                    shade.filled(),
                )))
                .map_err(e)?;
            if first {
                series.label("splash zone").legend(move |(x, y)| {
                    Rectangle::new([(x, y - 5), (x + 15, y + 5)], shade.filled())
                });
                first = false;
            }
        }
        for l in lines {
            let color = l.color;
            chart
                .draw_series(LineSeries::new(
                    l.points.iter().copied(),
                    color.stroke_width(2),
                ))
                .map_err(e)?
                .label(l.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 15, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .position(legend)
            .draw()
            .map_err(e)?;
        root.present().map_err(e)?;
    }
    Ok(svg)
}

/// The plot files (`plots/<name>.svg`) and their SVG text.
pub fn render_plots(
    samples: &[Sample],
    payload_height_m: f64,
) -> Result<Vec<(&'static str, String)>, Error> {
    let spans = splash_zone_spans(samples, payload_height_m);
    let blue = RGBColor(31, 119, 180);
    let orange = RGBColor(255, 127, 14);
    let green = RGBColor(44, 160, 44);
    let (hydro, hydro_unit) = in_si_prefix(
        vec![line(samples, "hydro_force_up_n", blue, |s| {
            s.hydro_force_up_n
        })],
        "N",
    );
    let (wire, wire_unit) = in_si_prefix(
        vec![line(samples, "wire_tension_n", blue, |s| s.wire_tension_n)],
        "N",
    );
    let (power, power_unit) = in_si_prefix(
        vec![line(samples, "winch_power_w", blue, |s| s.winch_power_w)],
        "W",
    );
    let mut plots = vec![
        (
            "hydro_force",
            time_plot(
                "Hydrodynamic force on the payload (Fh)",
                &format!("force up [{hydro_unit}]"),
                &hydro,
                &spans,
            )?,
        ),
        (
            "wire_force",
            time_plot(
                "Wire force (Ft)",
                &format!("tension [{wire_unit}]"),
                &wire,
                &spans,
            )?,
        ),
        (
            "payload_to_surface",
            time_plot(
                "Payload to surface (z_w) and its reference (z*_w)",
                "distance, + clear of water [m]",
                &[
                    line(samples, "payload_to_surface_m", blue, |s| {
                        s.payload_to_surface_m
                    }),
                    line(samples, "reference_payload_to_surface_m", orange, |s| {
                        s.reference_payload_to_surface_m
                    }),
                    line(samples, "wave_at_payload_up_m", green, |s| {
                        s.wave_at_payload_up_m
                    }),
                ],
                &spans,
            )?,
        ),
        (
            "winch_speed",
            time_plot(
                "Winch pay-out speed",
                "speed [m/s]",
                &[line(samples, "winch_speed_m_s", blue, |s| {
                    s.winch_speed_m_s
                })],
                &spans,
            )?,
        ),
        (
            "winch_power",
            time_plot(
                "Winch motor power",
                &format!("power [{power_unit}]"),
                &power,
                &spans,
            )?,
        ),
    ];
    if samples.iter().any(|s| s.payload_to_seabed_m.is_finite()) {
        plots.extend(seabed_plots(samples, payload_height_m)?);
    }
    Ok(plots)
}

/// Height above the seabed below which `landing.svg` shows the approach,
/// m.
const LANDING_WINDOW_M: f64 = 25.0;

/// With a seabed: the payload's depth against the seabed's over the whole
/// run (`payload_depth.svg`), and its approach, landing and heave on the
/// seabed (`landing.svg`: height above the seabed once within
/// [`LANDING_WINDOW_M`], and the seabed's reaction).
fn seabed_plots(
    samples: &[Sample],
    payload_height_m: f64,
) -> Result<Vec<(&'static str, String)>, Error> {
    let blue = RGBColor(31, 119, 180);
    let orange = RGBColor(255, 127, 14);
    let half = 0.5 * payload_height_m;
    let depth = time_plot(
        "Payload depth and the seabed",
        "depth of the lowest point, + down [m]",
        &[
            line(samples, "payload lowest point", blue, |s| {
                -s.payload_z_up_m + half
            }),
            line(samples, "seabed", orange, |s| {
                -s.payload_z_up_m + half + s.payload_to_seabed_m
            }),
        ],
        &[],
    )?;
    let start = samples
        .iter()
        .position(|s| s.payload_to_seabed_m < LANDING_WINDOW_M)
        .unwrap_or(samples.len());
    let near = &samples[start..];
    let (reaction, unit) = in_si_prefix(
        vec![line(near, "seabed_force_up_n", orange, |s| {
            s.seabed_force_up_n
        })],
        "N",
    );
    let landing = time_plot(
        "Landing: payload above the seabed (heave and contacts)",
        "payload_to_seabed_m, + clear [m]",
        &[line(near, "payload_to_seabed_m", blue, |s| {
            s.payload_to_seabed_m
        })],
        &[],
    )?;
    let force = time_plot(
        "Seabed reaction on the payload",
        &format!("force up [{unit}]"),
        &reaction,
        &[],
    )?;
    Ok(vec![
        ("payload_depth", depth),
        ("landing", landing),
        ("seabed_force", force),
    ])
}

/// Colours of successive series in a plot (the first six of matplotlib's
/// tab10), shared by every crate that draws several series.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
];

/// The wire's tension against the depth of each segment's midpoint, one
/// line per profile (`plots/tension_profile.svg`), depth increasing
/// downwards, tension in the SI prefix that suits it.
pub fn tension_profile_plot(profiles: &[TensionProfile]) -> Result<String, Error> {
    let max_abs = profiles
        .iter()
        .flat_map(|p| p.tension_n.iter())
        .map(|t| t.abs())
        .fold(0.0, f64::max);
    let (unit, factor) = si_prefix(max_abs, "N");
    // Plotted as elevation (-depth) and labelled as depth.
    let points: Vec<Vec<(f64, f64)>> = profiles
        .iter()
        .map(|p| {
            p.tension_n
                .iter()
                .zip(&p.midpoint_depth_m)
                .map(|(t, z)| (t * factor, -z))
                .filter(|(t, z)| t.is_finite() && z.is_finite())
                .collect()
        })
        .collect();
    let series: Vec<Series<'_>> = profiles
        .iter()
        .zip(&points)
        .enumerate()
        .map(|(i, (p, pts))| Series {
            label: format!(
                "payload at {} m (t = {} s)",
                tick(&p.profile_depth_m),
                tick(&p.t_s)
            ),
            color: PALETTE[i % PALETTE.len()],
            points: pts,
        })
        .collect();
    chart(
        "Wire tension along the wire at chosen payload depths",
        &format!("segment tension [{unit}]"),
        "segment midpoint depth, + down [m]",
        &series,
        &[],
        &|v: &f64| tick(&-v),
        // The tension falls with depth: the lower right is clear.
        SeriesLabelPosition::LowerRight,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Up to the limit every finite point is kept; beyond it the line is
    /// bounded, in time order, and keeps each run's extremes (the global
    /// ones among them), whatever the run's length.
    #[test]
    fn long_lines_keep_their_envelope_in_bounded_points() {
        let samples = |n: usize| -> Vec<Sample> {
            (0..n)
                .map(|i| Sample {
                    t_s: 0.05 * i as f64,
                    wire_tension_n: if i % 97 == 3 {
                        f64::NAN
                    } else {
                        (0.37 * i as f64).sin() * (1.0 + (i % 1000) as f64)
                    },
                    ..Sample::default()
                })
                .collect()
        };
        let short = samples(MAX_LINE_POINTS);
        let l = line(&short, "t", RGBColor(0, 0, 0), |s| s.wire_tension_n);
        let finite = short
            .iter()
            .filter(|s| s.wire_tension_n.is_finite())
            .count();
        assert_eq!(l.points.len(), finite);
        for n in [MAX_LINE_POINTS + 1, 96_000, 400_000] {
            let long = samples(n);
            let l = line(&long, "t", RGBColor(0, 0, 0), |s| s.wire_tension_n);
            assert!(l.points.len() <= MAX_LINE_POINTS, "{n}: {}", l.points.len());
            assert!(l.points.len() >= MAX_LINE_POINTS / 2, "{n}");
            assert!(
                l.points.windows(2).all(|w| w[0].0 < w[1].0),
                "{n}: time order"
            );
            let ys = long
                .iter()
                .map(|s| s.wire_tension_n)
                .filter(|y| y.is_finite());
            let (lo, hi) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
                (a.min(y), b.max(y))
            });
            assert!(l.points.iter().any(|p| p.1 == lo) && l.points.iter().any(|p| p.1 == hi));
            assert!(l.points.iter().all(|p| p.1.is_finite()));
        }
    }

    #[test]
    fn prefixes_and_ticks_read_like_an_engineer_writes_them() {
        assert_eq!(si_prefix(212_000.0, "N"), ("kN".to_string(), 1e-3));
        assert_eq!(si_prefix(2.4e6, "W"), ("MW".to_string(), 1e-6));
        assert_eq!(si_prefix(12.0, "N"), ("N".to_string(), 1.0));
        assert_eq!(tick(&200.0), "200");
        assert_eq!(tick(&2.5), "2.5");
        assert_eq!(tick(&-0.0), "0");
        let svg = time_plot(
            "t",
            "tension [kN]",
            &[Line {
                label: "x",
                color: BLACK,
                points: vec![(0.0, 150.0), (10.0, 250.0)],
            }],
            &[],
        )
        .unwrap();
        assert!(
            svg.contains("200") && !svg.contains("200.0"),
            "ticks as written"
        );
    }

    #[test]
    fn a_run_with_a_seabed_adds_its_depth_and_landing_plots() {
        let mk = |t: f64, gap: f64| Sample {
            t_s: t,
            payload_z_up_m: -100.0 + gap,
            payload_to_seabed_m: gap,
            seabed_force_up_n: if gap < 0.0 { 1.0e5 } else { 0.0 },
            ..Sample::default()
        };
        let with: Vec<Sample> = (0..50)
            .map(|i| mk(f64::from(i), 30.0 - f64::from(i)))
            .collect();
        let names: Vec<&str> = render_plots(&with, 2.0)
            .unwrap()
            .iter()
            .map(|p| p.0)
            .collect();
        for n in ["payload_depth", "landing", "seabed_force", "wire_force"] {
            assert!(names.contains(&n), "{names:?}");
        }
        let without = vec![Sample::default(); 3];
        let names: Vec<&str> = render_plots(&without, 2.0)
            .unwrap()
            .iter()
            .map(|p| p.0)
            .collect();
        assert!(!names.contains(&"landing"), "{names:?}");
    }
}
