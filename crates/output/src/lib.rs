//! `liftsim-output`: a run's files. `timeseries.csv` (one row per
//! recorded [`Sample`]), `summary.json` ([`Summary`]), the wire's
//! `tension_profile.csv` at chosen depths and SVG plots;
//! [`write_run_outputs`] and [`write_run_result`] write them
//! all-or-nothing ([`atomic`]).
//!
//! * [`atomic`]: staged files renamed into place only when all are written.
//! * [`plots`]: the SVG time plots.
//! * [`error`]: the crate's error enum.
//!
//! Layout of an output directory:
//! `timeseries.csv`, `summary.json`, `plots/{hydro_force, wire_force,
//! payload_to_surface, winch_speed, winch_power}.svg`; with a seabed
//! `plots/{payload_depth, landing, seabed_force}.svg`; with
//! `simulation.profile_depths_m` `tension_profile.csv` and
//! `plots/tension_profile.svg`.

pub mod atomic;
pub mod error;
pub mod plots;

use std::io::Write;
use std::path::{Path, PathBuf};

pub use atomic::{AtomicFiles, write_atomic};
pub use error::Error;
use liftsim_scenario::{RunResult, Summary};
use sim_runner::Sample;
use sim_runner::profile::TensionProfile;
use sim_runner::sample::OPTIONAL_COLUMNS;

/// The columns of `tension_profile.csv`, in order: the depth asked for,
/// when and how deep the payload's lowest point was at the snapshot, the
/// segment (0 at the payload, counting up to the crane tip), the depth of
/// its midpoint and its tension.
pub const PROFILE_COLUMNS: [&str; 6] = [
    "profile_depth_m_down",
    "t_s",
    "payload_depth_m_down",
    "segment",
    "segment_midpoint_depth_m_down",
    "segment_tension_n",
];

/// `tension_profile.csv` contents: a header of [`PROFILE_COLUMNS`], then
/// one row per segment of each profile, profile by profile.
pub fn tension_profile_csv(profiles: &[TensionProfile]) -> Result<Vec<u8>, Error> {
    let err = |e: csv::Error| Error::Render {
        what: "tension_profile.csv".into(),
        message: e.to_string(),
    };
    let rows: usize = profiles.iter().map(|p| p.tension_n.len()).sum();
    let mut w = csv::Writer::from_writer(Vec::with_capacity(rows * 96 + 128));
    w.write_record(PROFILE_COLUMNS).map_err(err)?;
    for p in profiles {
        for (i, (t, z)) in p.tension_n.iter().zip(&p.midpoint_depth_m).enumerate() {
            w.write_record([
                p.profile_depth_m.to_string(),
                p.t_s.to_string(),
                p.payload_depth_m.to_string(),
                i.to_string(),
                z.to_string(),
                t.to_string(),
            ])
            .map_err(err)?;
        }
    }
    w.into_inner().map_err(|e| Error::Render {
        what: "tension_profile.csv".into(),
        message: e.to_string(),
    })
}

/// `timeseries.csv` contents ([`write_timeseries_csv`], in memory).
pub fn timeseries_csv(samples: &[Sample]) -> Result<Vec<u8>, Error> {
    let mut out = Vec::with_capacity(samples.len() * 256 + 512);
    write_timeseries_csv(samples, &mut out)?;
    Ok(out)
}

/// Writes `timeseries.csv` for `samples` to `w` row by row, without
/// holding it in memory: a header of [`sample_columns`], one row per
/// sample, less the optional columns ([`sim_runner::sample::OPTIONAL_COLUMNS`])
/// that are `NaN` in every sample.
pub fn write_timeseries_csv(samples: &[Sample], w: &mut dyn Write) -> Result<(), Error> {
    let err = |e: csv::Error| Error::Render {
        what: "timeseries.csv".into(),
        message: e.to_string(),
    };
    let mut present = [false; OPTIONAL_COLUMNS.len()];
    for s in samples {
        for (p, v) in present.iter_mut().zip(s.optional_values()) {
            *p |= !v.is_nan();
        }
    }
    let columns = sample_columns();
    let drop: Vec<bool> = columns
        .iter()
        .map(|c| {
            OPTIONAL_COLUMNS
                .iter()
                .position(|o| o == c)
                .is_some_and(|k| !samples.is_empty() && !present[k])
        })
        .collect();
    let mut out = csv::Writer::from_writer(DropColumns::new(w, drop));
    if samples.is_empty() {
        // serde writes the header with the first record; write it by hand.
        out.write_record(&columns).map_err(err)?;
    }
    for s in samples {
        out.serialize(s).map_err(err)?;
    }
    out.flush().map_err(|e| Error::Render {
        what: "timeseries.csv".into(),
        message: e.to_string(),
    })
}

/// Passes CSV text through to a writer leaving out the columns marked in
/// `drop` (by index), for text whose fields hold no comma, quote or line
/// break (numbers, booleans and column names, as [`Sample`]'s are).
struct DropColumns<'a> {
    inner: &'a mut dyn Write,
    drop: Vec<bool>,
    /// The current field's index in its row.
    field: usize,
    /// Whether no byte of the current field has been seen.
    at_field_start: bool,
    /// Fields written in the current row.
    kept_in_row: usize,
    /// The bytes to pass on, per call.
    out: Vec<u8>,
}

impl<'a> DropColumns<'a> {
    fn new(inner: &'a mut dyn Write, drop: Vec<bool>) -> Self {
        Self {
            inner,
            drop,
            field: 0,
            at_field_start: true,
            kept_in_row: 0,
            out: Vec::new(),
        }
    }

    fn keeps(&self) -> bool {
        !self.drop.get(self.field).copied().unwrap_or(false)
    }

    /// Starts the current field: its separator when it is kept and not the
    /// row's first kept one.
    fn open_field(&mut self) {
        if self.keeps() {
            if self.kept_in_row > 0 {
                self.out.push(b',');
            }
            self.kept_in_row += 1;
        }
        self.at_field_start = false;
    }
}

impl Write for DropColumns<'_> {
    /// Passes `buf` on field by field: each run of bytes up to the next
    /// separator (found by `memchr`) is copied whole when its field is
    /// kept; a field may continue in the next call.
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.out.clear();
        let mut rest = buf;
        while !rest.is_empty() {
            let end = memchr::memchr2(b',', b'\n', rest).unwrap_or(rest.len());
            let (text, tail) = rest.split_at(end);
            if !text.is_empty() {
                if self.at_field_start {
                    self.open_field();
                }
                if self.keeps() {
                    self.out.extend_from_slice(text);
                }
            }
            match tail.first() {
                Some(b',') => {
                    if self.at_field_start {
                        self.open_field();
                    }
                    self.field += 1;
                    self.at_field_start = true;
                }
                Some(_) => {
                    // A line break; an empty last field is still a field.
                    if self.at_field_start && self.field > 0 {
                        self.open_field();
                    }
                    self.out.push(b'\n');
                    self.field = 0;
                    self.kept_in_row = 0;
                    self.at_field_start = true;
                }
                None => {}
            }
            rest = tail.get(1..).unwrap_or(&[]);
        }
        self.inner.write_all(&self.out)?;
        Ok(buf.len())
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

/// Every column of `timeseries.csv`, in order.
pub fn sample_columns() -> Vec<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let _ = w.serialize(Sample::default());
    let bytes = w.into_inner().unwrap_or_default();
    let text = String::from_utf8_lossy(&bytes);
    text.lines()
        .next()
        .unwrap_or("")
        .split(',')
        .map(str::to_string)
        .collect()
}

/// What [`write_run_outputs`] writes besides CSV and JSON.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plots {
    /// Also write `plots/*.svg`.
    Write,
    /// Skip the plots (campaigns).
    Skip,
}

/// Writes `dir/timeseries.csv`, `dir/summary.json` and (optionally)
/// `dir/plots/*.svg`, all-or-nothing: each file is written to a temporary
/// sibling (the time series streamed row by row, the rest rendered in
/// memory first), then they are all renamed into place.
pub fn write_run_outputs(
    dir: &Path,
    samples: &[Sample],
    summary: &Summary,
    plots: Plots,
) -> Result<Vec<PathBuf>, Error> {
    run_files(dir, samples, summary, plots)?.commit()
}

/// As [`write_run_outputs`] for a run's whole result, adding, when the
/// scenario asks for tension profiles (`simulation.profile_depths_m`),
/// `dir/tension_profile.csv` (header only when the payload reached none
/// of the depths) and, with the plots, `dir/plots/tension_profile.svg`
/// (when it reached one).
pub fn write_run_result(
    dir: &Path,
    result: &RunResult,
    plots: Plots,
) -> Result<Vec<PathBuf>, Error> {
    let summary = &result.summary;
    let mut files = run_files(dir, result.samples(), summary, plots)?;
    let profiles = &result.output.profiles;
    if !summary.scenario.simulation.profile_depths_m.is_empty() {
        files.add(
            dir.join("tension_profile.csv"),
            tension_profile_csv(profiles)?,
        );
        if plots == Plots::Write && !profiles.is_empty() {
            files.add(
                dir.join("plots").join("tension_profile.svg"),
                plots::tension_profile_plot(profiles)?.into_bytes(),
            );
        }
    }
    files.commit()
}

/// The files of [`write_run_outputs`], rendered and not yet written: the
/// plots render on a second thread while timeseries.csv streams on this
/// one (each file's bytes are what one thread would write).
fn run_files(
    dir: &Path,
    samples: &[Sample],
    summary: &Summary,
    plots: Plots,
) -> Result<AtomicFiles, Error> {
    let mut files = AtomicFiles::new();
    let height_m = summary.scenario.payload.height_m();
    let svgs = std::thread::scope(|scope| {
        let job = (plots == Plots::Write)
            .then(|| scope.spawn(move || plots::render_plots(samples, height_m)));
        let csv = files.stream(dir.join("timeseries.csv"), |w| {
            write_timeseries_csv(samples, w)
        });
        let svgs = match job {
            Some(job) => job.join().unwrap_or_else(|_| {
                Err(Error::Render {
                    what: "plots".into(),
                    message: "the plot renderer panicked".into(),
                })
            }),
            None => Ok(Vec::new()),
        };
        csv.and(svgs)
    })?;
    let json = summary.to_json().map_err(|e| Error::Render {
        what: "summary.json".into(),
        message: e.to_string(),
    })?;
    files.add(dir.join("summary.json"), json.into_bytes());
    for (name, svg) in svgs {
        files.add(
            dir.join("plots").join(format!("{name}.svg")),
            svg.into_bytes(),
        );
    }
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The columns of `text` less those marked in `drop`, one line at a
    /// time (what [`DropColumns`] must give).
    fn dropped_by_lines(text: &str, drop: &[bool]) -> String {
        let mut out = String::new();
        for line in text.split_inclusive('\n') {
            let (body, nl) = line.strip_suffix('\n').map_or((line, ""), |b| (b, "\n"));
            let kept: Vec<&str> = body
                .split(',')
                .enumerate()
                .filter(|(i, _)| !drop.get(*i).copied().unwrap_or(false))
                .map(|(_, f)| f)
                .collect();
            if !body.is_empty() {
                out.push_str(&kept.join(","));
            }
            out.push_str(nl);
        }
        out
    }

    /// Fed in chunks of every size from 1 byte to the whole text, so that
    /// fields and separators straddle the calls, the filter gives the
    /// line-by-line result: empty fields, an empty line, a dropped first
    /// and last column, numbers of different lengths.
    #[test]
    fn columns_are_dropped_whatever_the_chunks() {
        let text = "a,b,c,d,e\n1.5,NaN,-0.25,NaN,true\n,NaN,,NaN,\n\n12345678.9,NaN,3,NaN,false\n";
        for drop in [
            vec![false, true, false, true, false],
            vec![true, false, false, false, true],
            vec![false; 5],
        ] {
            let want = dropped_by_lines(text, &drop);
            for chunk in 1..=text.len() {
                let mut sink = Vec::new();
                let mut w = DropColumns::new(&mut sink, drop.clone());
                for part in text.as_bytes().chunks(chunk) {
                    w.write_all(part).unwrap();
                }
                assert_eq!(String::from_utf8(sink).unwrap(), want, "chunks of {chunk}");
            }
        }
    }
}
