//! WAMIT `.4` motion RAO files (as written by WAMIT and by tools exporting
//! to its format), read into and written from liftsim's convention, with
//! the WAMIT run's `.out` and `.cfg` beside them when they exist
//! ([`crate::wamit_out`]).
//!
//! # The file
//! Optional header lines (WAMIT's `NUMHDR = 1` writes one), then
//! whitespace-separated rows `C BETA I |X| phase_deg Re Im`:
//! * `C`: the period column, as WAMIT's `IPEROUT` says
//!   ([`PeriodColumn`]): period `T` s (default), frequency rad/s,
//!   infinite-depth wavenumber `K L = w^2 L / g` or finite-depth wavenumber
//!   `nu L`. Periods: `PER < 0` (WAMIT writes -1) is the infinite period,
//!   zero frequency, kept as `omega = 0`; `PER = 0` is the zero period,
//!   infinite frequency: those rows are checked and then dropped, since
//!   liftsim takes every RAO as zero above the highest tabulated frequency.
//!   In the other columns a value must be `>= 0` (0 is zero frequency).
//! * `BETA`: the direction **towards which** the waves travel, deg,
//!   counter-clockwise (seen from above) from +x, in WAMIT's frame x
//!   forward, y to **port**, z **up**.
//! * `I`: the mode; 1..6 surge, sway, heave, roll, pitch, yaw of body 1 in
//!   WAMIT's frame. `I >= 7` (generalized modes, or the modes of further
//!   bodies) are skipped with a note.
//! * `Re`, `Im`: the complex amplitude `X` with motion `Re{X e^{+i w t}}`,
//!   phase referred to the incident wave elevation at the **global
//!   origin**. Translations per unit wave amplitude; rotations per
//!   `A / ULEN`, so rad/m is `X / ULEN`. `|X|` and `phase` must agree with
//!   `Re`, `Im` (to 2e-3 relative, the files' print precision); `Re`, `Im`
//!   are used.
//! * Empty lines are skipped; any other line must have exactly 7 numbers
//!   (Fortran `D` exponents are accepted).
//!
//! # Conversion to liftsim (BODY x forward, y starboard, z down)
//! WAMIT's frame is liftsim's rotated 180 deg about x, a proper rotation:
//! vectors and rotation vectors both map as `(x, y, z) -> (x, -y, -z)`. So
//! surge and roll keep their sign; sway, heave, pitch and yaw change it.
//! The heading towards starboard is `beta = -BETA` (mod 360). The time
//! convention is liftsim's already. Rotations are divided by ULEN.
//!
//! Phase reference: WAMIT's incident wave is
//! `eta = Re{A e^{i w t} e^{-i nu (X cos BETA + Y sin BETA)}}` in global
//! coordinates (`nu` the wavenumber), so at the body origin `(XBODY,
//! YBODY)` the elevation is `A e^{-i nu (XBODY cos BETA + YBODY sin BETA)}`.
//! liftsim refers the phase to the elevation at the vessel (body) origin:
//! `X_liftsim = X e^{+i nu (XBODY cos BETA + YBODY sin BETA)}` (before the
//! frame change, which does not touch the phase). The motions are those of
//! the body origin (XBODY, YBODY, ZBODY), liftsim's BODY origin.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use liftsim_core::check;

use crate::import::{
    ImportedTable, LongWaveInputs, apply_long_wave_check, mirror_refusal, mirror_setting,
    water_depth,
};
use crate::long_wave::wavenumber_rad_m;
use crate::options::{
    DEFAULTS, Format, ImportOptions, Origin, PeriodColumn, Provenance, Setting, names,
};
use crate::table::{C64, Rao6, RaoTable};
use crate::wamit_out::{WamitCfg, WamitOut, parse_cfg, parse_out};
use crate::{Dof, Error};

/// Sign of each DOF under the WAMIT -> liftsim frame change.
pub const WAMIT_TO_LIFTSIM_SIGN: [f64; 6] = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0];

/// The texts of the WAMIT run's companion files, `(file name, text)`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Companions<'a> {
    /// The formatted output file `.out`.
    pub out: Option<(&'a str, &'a str)>,
    /// The configuration file `.cfg`.
    pub cfg: Option<(&'a str, &'a str)>,
}

fn parse_number(field: &str) -> Option<f64> {
    let s = field.replace(['D', 'd'], "E");
    s.parse::<f64>().ok()
}

fn is_text_line(line: &str) -> bool {
    let t = line.trim();
    !t.is_empty() && t.split_whitespace().any(|f| parse_number(f).is_none())
}

struct Row {
    line: usize,
    value: C64,
}

/// One (column value, BETA) block of rows.
#[derive(Default)]
struct Cell {
    first_line: usize,
    rows: [Option<Row>; 6],
}

/// Reads a `.4` file with the `.out` and `.cfg` of the same stem when they
/// exist.
pub fn import_wamit4(path: &Path, options: &ImportOptions) -> Result<ImportedTable, Error> {
    let read = |p: &Path| {
        std::fs::read_to_string(p).map_err(|source| Error::Io {
            path: p.to_path_buf(),
            source,
        })
    };
    let text = read(path)?;
    let mut texts = Vec::new();
    for ext in ["out", "cfg"] {
        let p = path.with_extension(ext);
        if p.is_file() {
            texts.push((p.display().to_string(), read(&p)?));
        } else {
            texts.push((String::new(), String::new()));
        }
    }
    let pick = |i: usize| {
        let (n, t): &(String, String) = &texts[i];
        (!n.is_empty()).then_some((n.as_str(), t.as_str()))
    };
    let companions = Companions {
        out: pick(0),
        cfg: pick(1),
    };
    import_wamit4_text(&text, &path.display().to_string(), companions, options)
}

/// Reads the text of a `.4` file (`source_name` names it in errors) with
/// the texts of its companion files.
pub fn import_wamit4_text(
    text: &str,
    source_name: &str,
    companions: Companions<'_>,
    options: &ImportOptions,
) -> Result<ImportedTable, Error> {
    let src = source_name;
    let out: Option<(&str, WamitOut)> = companions
        .out
        .map(|(n, t)| parse_out(t, n).map(|o| (n, o)))
        .transpose()?;
    let cfg: Option<(&str, WamitCfg)> = companions
        .cfg
        .map(|(n, t)| parse_cfg(t, n).map(|c| (n, c)))
        .transpose()?;
    let out_name = out.as_ref().map_or("", |o| o.0);
    let o = out.as_ref().map(|o| &o.1);
    let mut notes = Vec::new();
    let mut companion_names = Vec::new();
    if let Some((n, _)) = &out {
        companion_names.push(n.to_string());
    }
    if let Some((n, _)) = &cfg {
        companion_names.push(n.to_string());
    }

    // Physical settings.
    let gravity = Setting::pick(
        None,
        o.and_then(|o| o.gravity_m_s2)
            .map(|(g, l)| (g, Origin::file(out_name, Some(l), "Gravity"))),
        DEFAULTS.gravity_m_s2,
    );
    if !(gravity.value.is_finite() && gravity.value > 0.0) {
        return Err(Error::parse(
            out_name,
            line_of(&gravity.origin),
            format!("Gravity = {}: must be > 0", gravity.value),
        ));
    }
    let depth = water_depth(
        options.water_depth_m,
        o.and_then(|o| o.water_depth_m)
            .map(|(h, l)| (h, Origin::file(out_name, Some(l), "Water depth"))),
        src,
    )?;
    let ulen = Setting::pick(
        options.ulen_m,
        o.and_then(|o| o.ulen_m)
            .map(|(u, l)| (u, Origin::file(out_name, Some(l), "Length scale"))),
        DEFAULTS.ulen_m,
    );
    if !(ulen.value.is_finite() && ulen.value > 0.0) {
        return Err(Error::import(
            if ulen.origin == Origin::User {
                src
            } else {
                out_name
            },
            line_of_opt(&ulen.origin),
            names::ULEN,
            format!(
                "ULEN = {} m ({}): must be finite and > 0",
                ulen.value, ulen.origin
            ),
        ));
    }
    let body1 = o.and_then(|o| o.bodies.first());
    if let Some(o) = o
        && o.bodies.len() > 1
    {
        notes.push(format!(
            "the run has {} bodies: body 1 (XBODY on {out_name} line {}) is read, modes I >= 7 are the others'",
            o.bodies.len(),
            o.bodies[0].line
        ));
    }
    if let Some(b) = body1
        && b.phibody_deg != 0.0
    {
        return Err(Error::import(
            out_name,
            Some(b.line),
            names::XBODY,
            format!(
                "PHIBODY = {} deg: a body rotated in WAMIT's global frame is not read (its headings \
                 would be relative to the global X axis, not the bow); rerun with PHIBODY = 0",
                b.phibody_deg
            ),
        ));
    }
    let xbody = Setting::pick(
        options.xbody_m,
        body1.map(|b| (b.xbody_m, Origin::file(out_name, Some(b.line), "XBODY"))),
        DEFAULTS.xbody_m,
    );
    if xbody.value.iter().any(|v| !v.is_finite()) {
        return Err(Error::import(
            src,
            None,
            names::XBODY,
            format!("xbody_m = {:?}: must be finite", xbody.value),
        ));
    }

    // Header lines.
    let lines: Vec<&str> = text.lines().collect();
    let header = header_lines(&lines, src, options, cfg.as_ref())?;
    if header.value > lines.len() {
        return Err(Error::import(
            src,
            None,
            names::HEADER_LINES,
            format!(
                "{} header lines ({}) but the file has {} lines",
                header.value,
                header.origin,
                lines.len()
            ),
        ));
    }

    // Rows.
    const FIELDS: [&str; 7] = ["C", "BETA", "I", "|X|", "phase", "Re", "Im"];
    let mut raw: Vec<(usize, f64, f64, usize, C64)> = Vec::new();
    let mut skipped_modes: BTreeMap<usize, (usize, usize)> = BTreeMap::new();
    for (idx, line_text) in lines.iter().enumerate().skip(header.value) {
        let line = idx + 1;
        let trimmed = line_text.trim();
        if trimmed.is_empty() {
            continue;
        }
        let fields: Vec<&str> = trimmed.split_whitespace().collect();
        let text_hint = || {
            if is_text_line(trimmed) && raw.is_empty() {
                Some(Error::import(
                    src,
                    Some(line),
                    names::HEADER_LINES,
                    format!(
                        "{trimmed:?} is text, not a row of 7 numbers (C BETA I |X| phase Re Im); \
                         {} header lines were skipped ({}): if the file has more, say how many",
                        header.value, header.origin
                    ),
                ))
            } else {
                None
            }
        };
        if fields.len() != 7 {
            return Err(text_hint().unwrap_or_else(|| {
                Error::parse(
                    src,
                    line,
                    format!(
                        "{} fields in {trimmed:?}: a .4 row has 7 (PER BETA I |X| phase Re Im)",
                        fields.len()
                    ),
                )
            }));
        }
        let mut v = [0.0; 7];
        for (k, f) in fields.iter().enumerate() {
            let name = if k == 0 { "PER" } else { FIELDS[k] };
            let x = match parse_number(f) {
                Some(x) => x,
                None => {
                    return Err(text_hint().unwrap_or_else(|| {
                        Error::parse(src, line, format!("{name} = {f:?} is not a number"))
                    }));
                }
            };
            if !x.is_finite() {
                return Err(Error::parse(
                    src,
                    line,
                    format!("{name} = {f}: must be finite"),
                ));
            }
            v[k] = x;
        }
        let [c, beta, mode, modulus, phase_deg, re, im] = v;
        if mode.fract() != 0.0 || mode < 1.0 {
            return Err(Error::parse(
                src,
                line,
                format!(
                    "I = {}: the mode must be an integer >= 1 (1..6 rigid-body modes)",
                    fields[2]
                ),
            ));
        }
        let z = C64::new(re, im);
        let polar = C64::from_polar(modulus, phase_deg.to_radians());
        if (z - polar).norm() > 2e-3 * modulus.max(z.norm()) + 1e-9 {
            return Err(Error::parse(
                src,
                line,
                format!(
                    "|X| = {} and phase = {} deg disagree with Re = {}, Im = {}",
                    fields[3], fields[4], fields[5], fields[6]
                ),
            ));
        }
        let mode = mode as usize;
        if mode > 6 {
            let e = skipped_modes.entry(mode).or_insert((line, 0));
            e.1 += 1;
            continue;
        }
        raw.push((line, c, beta, mode - 1, z));
    }
    if !skipped_modes.is_empty() {
        let first = skipped_modes.values().map(|v| v.0).min().unwrap_or(0);
        let count: usize = skipped_modes.values().map(|v| v.1).sum();
        let modes: Vec<String> = skipped_modes.keys().map(|m| m.to_string()).collect();
        notes.push(format!(
            "modes I = {} skipped (generalized modes or further bodies): {count} rows, first on line {first}",
            modes.join(", ")
        ));
    }
    if raw.is_empty() {
        return Err(Error::table(src, "no data rows of modes 1..6"));
    }

    // What the first column is.
    let column = period_column(
        &raw,
        src,
        options,
        cfg.as_ref(),
        out.as_ref(),
        ColumnScale {
            ulen_m: ulen.value,
            g: gravity.value,
            depth_m: depth.value,
        },
    )?;
    let to_omega = |c: f64, line: usize| -> Result<Option<f64>, Error> {
        column_to_omega(column.value, c, ulen.value, gravity.value, depth.value).ok_or_else(|| {
            Error::import(
                src,
                Some(line),
                names::PERIOD_COLUMN,
                format!(
                    "first column {c}: must be >= 0 when it is the {} ({})",
                    column.value, column.origin
                ),
            )
        })
    };

    // Grid.
    let mut cells: BTreeMap<(u64, u64), Cell> = BTreeMap::new();
    let mut columns: Vec<(f64, f64, usize)> = Vec::new(); // (c, omega, first line)
    let mut betas: Vec<f64> = Vec::new();
    let mut first_line_of_beta: Vec<usize> = Vec::new();
    for &(line, c, beta, j, z) in &raw {
        let Some(w) = to_omega(c, line)? else {
            // Zero period (infinite frequency): dropped.
            continue;
        };
        let c_key = if column.value == PeriodColumn::Period && c < 0.0 {
            -1.0f64
        } else {
            c
        };
        if !columns
            .iter()
            .any(|&(k, _, _)| k.to_bits() == c_key.to_bits())
        {
            columns.push((c_key, w, line));
        }
        if !betas.iter().any(|&b| b.to_bits() == beta.to_bits()) {
            betas.push(beta);
            first_line_of_beta.push(line);
        }
        let cell = cells.entry((c_key.to_bits(), beta.to_bits())).or_default();
        if cell.first_line == 0 {
            cell.first_line = line;
        }
        if let Some(prev) = &cell.rows[j] {
            return Err(Error::parse(
                src,
                line,
                format!(
                    "duplicated row: PER = {c}, BETA = {beta}, I = {} already given on line {}",
                    j + 1,
                    prev.line
                ),
            ));
        }
        cell.rows[j] = Some(Row { line, value: z });
    }
    if cells.is_empty() {
        return Err(Error::table(src, "no data rows"));
    }
    columns.sort_by(|a, b| a.1.total_cmp(&b.1));
    for w in columns.windows(2) {
        if let [a, b] = w
            && a.1 == b.1
        {
            return Err(Error::parse(
                src,
                b.2,
                format!(
                    "first-column values {} (line {}) and {} give the same frequency",
                    a.0, a.2, b.0
                ),
            ));
        }
    }
    let headings: Vec<f64> = betas
        .iter()
        .map(|&b| (-b).rem_euclid(360.0) % 360.0)
        .collect();
    for i in 0..headings.len() {
        for k in (i + 1)..headings.len() {
            if (headings[i] - headings[k]).abs() < 1e-9 {
                return Err(Error::parse(
                    src,
                    first_line_of_beta[k],
                    format!(
                        "BETA = {} is the same direction as BETA = {} (line {})",
                        betas[k], betas[i], first_line_of_beta[i]
                    ),
                ));
            }
        }
    }

    // Solved modes.
    let solved = solved_modes(options, out.as_ref())?;
    let declared = solved.origin != Origin::Default;
    for dof in Dof::ALL {
        let j = dof.index();
        let is_solved = solved.value.contains(&dof);
        let present = cells.values().filter_map(|c| c.rows[j].as_ref());
        if !is_solved {
            if let Some(r) = present.clone().find(|r| r.value.norm() != 0.0) {
                return Err(Error::import(
                    src,
                    Some(r.line),
                    names::SOLVED_MODES,
                    format!(
                        "row I = {} ({}) is non-zero, but {} is not a solved mode ({})",
                        j + 1,
                        dof.name(),
                        dof.name(),
                        solved.origin
                    ),
                ));
            }
        } else if present.count() == 0 {
            let first = cells.values().map(|c| c.first_line).min().unwrap_or(1);
            return Err(Error::import(
                src,
                Some(first),
                names::SOLVED_MODES,
                format!(
                    "no rows for I = {} ({}) in the file (first block on line {first}){}: if {} was not solved \
                     (IMODE({}) = 0), say so with the solved modes",
                    j + 1,
                    dof.name(),
                    if declared {
                        format!(", but {} lists it as solved", solved.origin)
                    } else {
                        String::new()
                    },
                    dof.name(),
                    j + 1
                ),
            ));
        }
    }

    // Values in liftsim's convention.
    let nw = columns.len();
    let mut data: Vec<Rao6> = Vec::with_capacity(nw * betas.len());
    for &beta in &betas {
        let (sb, cb) = beta.to_radians().sin_cos();
        for &(c, w, _) in &columns {
            let cell = cells.get(&(c.to_bits(), beta.to_bits())).ok_or_else(|| {
                Error::table(
                    src,
                    format!("ragged grid: no rows for PER = {c} s, BETA = {beta} deg"),
                )
            })?;
            let nu = wavenumber_rad_m(w, depth.value, gravity.value);
            let [x0, y0, _] = xbody.value;
            let shift = C64::from_polar(1.0, nu * (x0 * cb + y0 * sb));
            let mut r = [C64::new(0.0, 0.0); 6];
            for dof in Dof::ALL {
                let j = dof.index();
                let value = match &cell.rows[j] {
                    Some(row) => row.value,
                    None if !solved.value.contains(&dof) => C64::new(0.0, 0.0),
                    None => {
                        return Err(Error::import(
                            src,
                            Some(cell.first_line),
                            names::SOLVED_MODES,
                            format!(
                                "missing DOF: no row I = {} ({}) for PER = {c}, BETA = {beta} deg \
                                 (block starting on line {})",
                                j + 1,
                                dof.name(),
                                cell.first_line
                            ),
                        ));
                    }
                };
                let scale = if dof.is_rotation() {
                    1.0 / ulen.value
                } else {
                    1.0
                };
                r[j] = value * shift * (WAMIT_TO_LIFTSIM_SIGN[j] * scale);
            }
            data.push(r);
        }
    }
    if headings.len() == 1 {
        notes.push(format!(
            "one heading ({} deg, liftsim convention): only headings within the heading tolerance are covered",
            headings[0]
        ));
    }
    let mirror = mirror_setting(options.mirror_port_starboard, &headings);
    let omegas = columns.iter().map(|f| f.1).collect();
    let table = RaoTable::new(src, omegas, headings, data, mirror.value)
        .map_err(|e| mirror_refusal(src, e))?;

    // Free floating and the long-wave check.
    let free = Setting::pick(
        options.free_floating,
        out.as_ref().map(|(n, o)| match o.external_stiffness {
            Some((nonzero, l)) => (
                !nonzero,
                Origin::file(
                    n,
                    Some(l),
                    if nonzero {
                        "external stiffness matrix is non-zero"
                    } else {
                        "external stiffness matrix is zero"
                    },
                ),
            ),
            None => (true, Origin::file(n, None, "no external stiffness matrix")),
        }),
        DEFAULTS.free_floating,
    );
    let reread = matches!(column.value, PeriodColumn::Period | PeriodColumn::Frequency)
        .then_some(column.value);
    let long_wave_check = apply_long_wave_check(
        &table,
        &LongWaveInputs {
            source_name: src,
            free: &free,
            user_check: options.long_wave_check,
            depth_m: depth.value,
            gravity_m_s2: gravity.value,
            reread,
            ulen: Some(&ulen),
            solved: &solved.value,
        },
    )?;
    let provenance = Provenance {
        file: src.to_string(),
        format: Format::Wamit4,
        companions: companion_names,
        ulen_m: Some(ulen),
        period_column: Some(column),
        header_lines: Some(header),
        solved_modes: solved,
        xbody_m: Some(xbody),
        water_depth_m: depth,
        gravity_m_s2: gravity,
        mirror_port_starboard: mirror,
        free_floating: free,
        long_wave_check,
        notes,
    };
    Ok(ImportedTable { table, provenance })
}

fn line_of(o: &Origin) -> usize {
    line_of_opt(o).unwrap_or(0)
}

fn line_of_opt(o: &Origin) -> Option<usize> {
    match o {
        Origin::File { line, .. } => *line,
        _ => None,
    }
}

fn header_lines(
    lines: &[&str],
    src: &str,
    options: &ImportOptions,
    cfg: Option<&(&str, WamitCfg)>,
) -> Result<Setting<usize>, Error> {
    if let Some(h) = options.header_lines {
        return Ok(Setting::new(h, Origin::User));
    }
    if let Some((n, c)) = cfg
        && let Some((v, l)) = c.numhdr
    {
        if !(0..=1).contains(&v) {
            return Err(Error::import(
                n,
                Some(l),
                names::HEADER_LINES,
                format!("NUMHDR = {v}: WAMIT allows 0 or 1"),
            ));
        }
        return Ok(Setting::new(
            v as usize,
            Origin::file(n, Some(l), format!("NUMHDR = {v}")),
        ));
    }
    let n = lines.iter().take_while(|l| is_text_line(l)).count();
    if n > 0 {
        return Ok(Setting::new(
            n,
            Origin::file(
                src,
                Some(1),
                if n == 1 {
                    "line 1 is text, not numbers".to_string()
                } else {
                    format!("lines 1..{n} are text, not numbers")
                },
            ),
        ));
    }
    Ok(Setting::new(DEFAULTS.header_lines, Origin::Default))
}

/// `w` of a first-column value `c`: `Some(Some(w))`, `Some(None)` for the
/// zero period (infinite frequency, dropped), `None` if not allowed.
fn column_to_omega(
    column: PeriodColumn,
    c: f64,
    ulen_m: f64,
    g: f64,
    depth_m: f64,
) -> Option<Option<f64>> {
    match column {
        PeriodColumn::Period if c < 0.0 => Some(Some(0.0)),
        PeriodColumn::Period if c == 0.0 => Some(None),
        PeriodColumn::Period => Some(Some(std::f64::consts::TAU / c)),
        _ if c < 0.0 => None,
        PeriodColumn::Frequency => Some(Some(c)),
        PeriodColumn::InfiniteDepthWavenumber => Some(Some((c * g / ulen_m).sqrt())),
        PeriodColumn::FiniteDepthWavenumber => {
            let nu = c / ulen_m;
            let t = if depth_m.is_finite() {
                (nu * depth_m).tanh()
            } else {
                1.0
            };
            Some(Some((g * nu * t).sqrt()))
        }
    }
}

/// The first-column value WAMIT writes for period `t_s` under `column`.
fn column_of_period(column: PeriodColumn, t_s: f64, ulen_m: f64, g: f64, depth_m: f64) -> f64 {
    let w = std::f64::consts::TAU / t_s;
    match column {
        PeriodColumn::Period => t_s,
        PeriodColumn::Frequency => w,
        PeriodColumn::InfiniteDepthWavenumber => w * w * ulen_m / g,
        PeriodColumn::FiniteDepthWavenumber => wavenumber_rad_m(w, depth_m, g) * ulen_m,
    }
}

/// What converts a WAMIT first column to a frequency: the length scale
/// ULEN (m), gravity (m/s^2) and the water depth (m, infinite allowed).
#[derive(Clone, Copy, Debug)]
struct ColumnScale {
    ulen_m: f64,
    g: f64,
    depth_m: f64,
}

fn period_column(
    raw: &[(usize, f64, f64, usize, C64)],
    src: &str,
    options: &ImportOptions,
    cfg: Option<&(&str, WamitCfg)>,
    out: Option<&(&str, WamitOut)>,
    scale: ColumnScale,
) -> Result<Setting<PeriodColumn>, Error> {
    let ColumnScale { ulen_m, g, depth_m } = scale;
    if let Some(p) = options.period_column {
        return Ok(Setting::new(p, Origin::User));
    }
    if let Some((n, c)) = cfg
        && let Some((v, l)) = c.iperout
    {
        let p = PeriodColumn::from_iperout(v).ok_or_else(|| {
            Error::import(
                n,
                Some(l),
                names::PERIOD_COLUMN,
                format!("IPEROUT = {v}: WAMIT defines 1..4"),
            )
        })?;
        return Ok(Setting::new(
            p,
            Origin::file(n, Some(l), format!("IPEROUT = {v}")),
        ));
    }
    let Some((n, o)) = out else {
        return Ok(Setting::new(DEFAULTS.period_column, Origin::Default));
    };
    if o.periods_s.is_empty() {
        return Ok(Setting::new(DEFAULTS.period_column, Origin::Default));
    }
    // Match the file's positive column values against each reading of the
    // .out's periods (both are printed to about 6 digits).
    let mut values: Vec<(f64, usize)> = raw
        .iter()
        .filter(|r| r.1 > 0.0)
        .map(|r| (r.1, r.0))
        .collect();
    values.sort_by(|a, b| a.0.total_cmp(&b.0));
    values.dedup_by(|a, b| a.0 == b.0);
    let close = |a: f64, b: f64| (a - b).abs() <= 2e-4 * a.abs().max(b.abs());
    let matching: Vec<PeriodColumn> = PeriodColumn::ALL
        .into_iter()
        .filter(|&p| {
            let cand: Vec<f64> = o
                .periods_s
                .iter()
                .map(|&(t, _)| column_of_period(p, t, ulen_m, g, depth_m))
                .collect();
            !values.is_empty()
                && values
                    .iter()
                    .all(|&(v, _)| cand.iter().any(|&c| close(v, c)))
        })
        .collect();
    let first = o.periods_s[0].1;
    let last = o.periods_s[o.periods_s.len() - 1].1;
    // Readings that give the same frequencies (K L and nu L in deep water)
    // are one answer.
    let mut distinct: Vec<PeriodColumn> = Vec::new();
    for &p in &matching {
        let same = distinct.iter().any(|&q| {
            values.iter().all(|&(v, _)| {
                let a = column_to_omega(p, v, ulen_m, g, depth_m).flatten();
                let b = column_to_omega(q, v, ulen_m, g, depth_m).flatten();
                matches!((a, b), (Some(a), Some(b)) if close(a, b))
            })
        });
        if !same {
            distinct.push(p);
        }
    }
    match distinct.as_slice() {
        [p] => Ok(Setting::new(
            *p,
            Origin::file(
                n,
                Some(first),
                format!(
                    "the .4's first column matches the periods of lines {first}..{last} read as {}",
                    p.key()
                ),
            ),
        )),
        [] => {
            let (v, l) = values.first().copied().unwrap_or((0.0, 1));
            Err(Error::import(
                src,
                Some(l),
                names::PERIOD_COLUMN,
                format!(
                    "the first column ({v} on line {l}, ...) matches none of the periods listed in {n} \
                     (lines {first}..{last}) read as period, frequency, K L or nu L: the .out may belong \
                     to another run; say what the column is"
                ),
            ))
        }
        several => {
            let keys: Vec<&str> = several.iter().map(|p| p.key()).collect();
            Err(Error::import(
                src,
                None,
                names::PERIOD_COLUMN,
                format!(
                    "the first column matches the periods of {n} (lines {first}..{last}) read as {}: \
                     ambiguous; say which",
                    keys.join(" or ")
                ),
            ))
        }
    }
}

fn solved_modes(
    options: &ImportOptions,
    out: Option<&(&str, WamitOut)>,
) -> Result<Setting<Vec<Dof>>, Error> {
    if let Some(m) = &options.solved_modes {
        let mut v = m.clone();
        v.sort();
        v.dedup();
        return Ok(Setting::new(v, Origin::User));
    }
    if let Some((n, o)) = out
        && let Some((modes, l)) = &o.solved_modes
    {
        let v: Vec<Dof> = Dof::ALL
            .into_iter()
            .filter(|d| modes.contains(&(d.index() + 1)))
            .collect();
        return Ok(Setting::new(
            v,
            Origin::file(n, Some(*l), "diagonal of the first added-mass table"),
        ));
    }
    Ok(Setting::new(Dof::ALL.to_vec(), Origin::Default))
}

/// How to write a `.4` file.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WamitWrite {
    /// ULEN, m (rotations are written per `A / ULEN`).
    pub ulen_m: f64,
    /// Body origin in WAMIT's global frame, m: phases are written referred
    /// to the elevation at the global origin.
    pub xbody_m: [f64; 3],
    /// Water depth, m (infinite: deep water).
    pub water_depth_m: f64,
    /// Gravity, m/s^2.
    pub gravity_m_s2: f64,
}

impl WamitWrite {
    /// ULEN `ulen_m`, body at the origin, deep water, standard gravity.
    pub fn with_ulen(ulen_m: f64) -> Self {
        Self {
            ulen_m,
            xbody_m: DEFAULTS.xbody_m,
            water_depth_m: DEFAULTS.water_depth_m,
            gravity_m_s2: DEFAULTS.gravity_m_s2,
        }
    }
}

/// The `.4` text of a table (its data as given, before mirroring),
/// converted back to WAMIT's frame and headings with length scale
/// `ulen_m`. `omega = 0` is written as `PER = -1`.
pub fn to_wamit4(table: &RaoTable, ulen_m: f64) -> Result<String, Error> {
    to_wamit4_with(table, &WamitWrite::with_ulen(ulen_m))
}

/// As [`to_wamit4`], for a body at `write.xbody_m` (phases referred to the
/// global origin, the inverse of the reader's shift).
pub fn to_wamit4_with(table: &RaoTable, write: &WamitWrite) -> Result<String, Error> {
    check::positive("ulen_m", write.ulen_m)?;
    check::positive("gravity_m_s2", write.gravity_m_s2)?;
    let mut out = String::new();
    let nw = table.omega_rad_s().len();
    for iw in 0..nw {
        let w = table.omega_rad_s()[iw];
        let per = if w == 0.0 {
            -1.0
        } else {
            std::f64::consts::TAU / w
        };
        let nu = wavenumber_rad_m(w, write.water_depth_m, write.gravity_m_s2);
        for (ih, &h) in table.heading_deg().iter().enumerate() {
            let beta = (360.0 - h).rem_euclid(360.0) % 360.0;
            let (sb, cb) = beta.to_radians().sin_cos();
            let [x0, y0, _] = write.xbody_m;
            let unshift = C64::from_polar(1.0, -nu * (x0 * cb + y0 * sb));
            let r = table.point(ih, iw).unwrap_or([C64::new(0.0, 0.0); 6]);
            for dof in Dof::ALL {
                let j = dof.index();
                let scale = if dof.is_rotation() { write.ulen_m } else { 1.0 };
                let x = r[j] * unshift * (WAMIT_TO_LIFTSIM_SIGN[j] * scale);
                let _ = writeln!(
                    out,
                    "{} {} {:5} {} {} {} {}",
                    fortran(per),
                    fortran(beta),
                    j + 1,
                    fortran(x.norm()),
                    fortran(x.arg().to_degrees()),
                    fortran(x.re),
                    fortran(x.im)
                );
            }
        }
    }
    Ok(out)
}

/// Writes a `.4` file (temporary file renamed into place).
pub fn write_wamit4(table: &RaoTable, path: &Path, ulen_m: f64) -> Result<(), Error> {
    crate::write_atomically(path, to_wamit4(table, ulen_m)?.as_bytes())
}

/// `1.23456789E+01`-style scientific notation with 9 significant digits.
fn fortran(x: f64) -> String {
    let s = format!("{x:.8E}");
    // Rust writes `1.2E1` / `1.2E-1`; WAMIT readers expect a signed,
    // two-digit exponent.
    match s.split_once('E') {
        Some((mantissa, exp)) => {
            let (sign, digits) = match exp.strip_prefix('-') {
                Some(d) => ('-', d),
                None => ('+', exp),
            };
            format!("{mantissa:>15}E{sign}{digits:0>2}")
        }
        None => s,
    }
}
