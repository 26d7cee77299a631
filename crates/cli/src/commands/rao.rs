//! `liftsim rao FILE [--omega W] [--heading DEG] [--point x,y,z] [--info]
//! [import options]`: prints a vessel's motion RAOs in liftsim's convention
//! (BODY x forward, y starboard, z down; heading = direction the waves
//! travel towards, relative to the bow, positive to starboard: 0 following,
//! 90 waves travelling to starboard, 180 head sea).
//!
//! The file is read with [`vessel_rao::import_table`]; the import options
//! (`--ulen`, `--period-column`, ..., [`ImportArgs`]) override what the file
//! and a WAMIT run's `.out` / `.cfg` say. `--info` prints what was used and
//! where it came from (the [`vessel_rao::Provenance`]) and what the table
//! covers, instead of the RAOs; otherwise the provenance's notes go to
//! stderr.
//!
//! With `--omega`: one CSV row per DOF, `dof,unit,amplitude,phase_deg,re,im`
//! (translations m/m, rotations rad/m). Without: the whole curve over the
//! file's frequencies as CSV, one row per frequency, four columns per DOF.
//! With `--point` (BODY coordinates, m) a `point_up` row / columns are
//! added: the small-angle transfer function of that point's upward motion,
//! `-(heave + roll y - pitch x)`, m per m of wave amplitude.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use liftsim_core::frame::{Body, Vec3};
use liftsim_core::{InvalidParameter, check};
use vessel_rao::kinematics::point_vertical_up_rao;
use vessel_rao::{C64, Dof, ImportedTable};

use crate::Error;

mod import_args;
mod info;

pub use import_args::ImportArgs;

/// Arguments of `liftsim rao`.
#[derive(Debug, Clone, Args)]
pub struct RaoArgs {
    /// RAO file: liftsim JSON (`.json`), WAMIT (`.4`, with the run's `.out`
    /// and `.cfg` of the same stem when they exist) or Capytaine netCDF
    /// (`.nc`); the bundled ones are in data/vessels/.
    #[arg(value_name = "FILE")]
    pub file: PathBuf,
    /// Print what was used to read the file and where each value came
    /// from, and the frequencies and headings the table covers, instead of
    /// the RAOs.
    #[arg(long, conflicts_with_all = ["omega", "point"])]
    pub info: bool,
    /// Wave frequency, rad/s (>= 0); without it the whole curve is printed.
    #[arg(long, value_name = "W", allow_negative_numbers = true)]
    pub omega: Option<f64>,
    /// Wave heading, deg: direction the waves travel towards, relative to
    /// the bow, positive to starboard (0 following, 90 waves travelling to
    /// starboard, 180 head sea).
    #[arg(
        long,
        value_name = "DEG",
        default_value_t = 180.0,
        allow_negative_numbers = true
    )]
    pub heading: f64,
    /// A hull point in BODY coordinates, m (x forward, y starboard, z
    /// down), e.g. `--point=-5,20,-25`: adds its upward motion RAO.
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_point, allow_hyphen_values = true)]
    pub point: Option<[f64; 3]>,
    /// How to read the file.
    #[command(flatten)]
    pub import: ImportArgs,
}

/// Three comma-separated finite numbers.
pub(crate) fn parse_point(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!("{s:?}: expected three numbers x,y,z (m)"));
    }
    let mut p = [0.0; 3];
    for (i, part) in parts.iter().enumerate() {
        let v: f64 = part
            .parse()
            .map_err(|_| format!("{part:?} is not a number (expected x,y,z in m)"))?;
        if !v.is_finite() {
            return Err(format!("{part:?}: coordinates must be finite"));
        }
        p[i] = v;
    }
    Ok(p)
}

/// Reads `args.file` with the import options of `args`.
pub fn load(args: &RaoArgs) -> Result<ImportedTable, Error> {
    Ok(vessel_rao::import_table(
        &args.file,
        &args.import.options(),
    )?)
}

fn phase_deg(z: C64) -> f64 {
    if z.norm() == 0.0 {
        0.0
    } else {
        z.arg().to_degrees()
    }
}

/// Runs `liftsim rao`.
pub fn run(args: &RaoArgs, out: &mut dyn Write) -> Result<(), Error> {
    check::finite("heading", args.heading).map_err(|e| Error::argument("heading", e))?;
    let imported = load(args)?;
    if args.info {
        return info::write_info(out, &imported);
    }
    write_table(args, &imported, out)?;
    for note in &imported.provenance.notes {
        eprintln!("note: {}: {note}", imported.provenance.file);
    }
    Ok(())
}

/// The RAOs of `imported` as CSV: at `--omega`, else at every tabulated
/// frequency (`args.file` and the import options are not used here).
pub fn write_table(
    args: &RaoArgs,
    imported: &ImportedTable,
    out: &mut dyn Write,
) -> Result<(), Error> {
    let table = &imported.table;
    // Up front, so that an uncovered heading prints nothing on stdout.
    table.check_heading_deg(args.heading)?;
    let point = args.point.map(|[x, y, z]| Vec3::<Body>::new(x, y, z));
    match args.omega {
        Some(w) => {
            if !(w.is_finite() && w >= 0.0) {
                return Err(Error::argument(
                    "omega",
                    InvalidParameter::new("omega_rad_s", w, "must be finite and >= 0"),
                ));
            }
            let r = table.rao_deg(w, args.heading)?;
            writeln!(out, "dof,unit,amplitude,phase_deg,re,im")?;
            for dof in Dof::ALL {
                let z = r[dof.index()];
                writeln!(
                    out,
                    "{},{},{},{},{},{}",
                    dof.name(),
                    dof.rao_unit(),
                    z.norm(),
                    phase_deg(z),
                    z.re,
                    z.im
                )?;
            }
            if let Some(p) = point {
                let z = point_vertical_up_rao(&r, p);
                writeln!(
                    out,
                    "point_up,m/m,{},{},{},{}",
                    z.norm(),
                    phase_deg(z),
                    z.re,
                    z.im
                )?;
            }
        }
        None => {
            let mut header = String::from("omega_rad_s,period_s");
            for dof in Dof::ALL {
                let u = dof.rao_unit().replace('/', "_");
                let n = dof.name();
                header.push_str(&format!(",{n}_amp_{u},{n}_phase_deg,{n}_re,{n}_im"));
            }
            if point.is_some() {
                header.push_str(",point_up_amp_m_m,point_up_phase_deg,point_up_re,point_up_im");
            }
            writeln!(out, "{header}")?;
            for &w in table.omega_rad_s() {
                let r = table.rao_deg(w, args.heading)?;
                let period = if w > 0.0 {
                    std::f64::consts::TAU / w
                } else {
                    f64::INFINITY
                };
                let mut line = format!("{w},{period}");
                let mut push = |z: C64| {
                    line.push_str(&format!(",{},{},{},{}", z.norm(), phase_deg(z), z.re, z.im))
                };
                for z in r {
                    push(z);
                }
                if let Some(p) = point {
                    push(point_vertical_up_rao(&r, p));
                }
                writeln!(out, "{line}")?;
            }
        }
    }
    Ok(())
}
