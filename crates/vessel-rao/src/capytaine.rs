//! Capytaine results read directly: the dataset that
//! `capytaine.assemble_dataset` (or `BEMSolver.fill_dataset`) builds, saved
//! as netCDF-4 / HDF5 by `capytaine.io.xarray.save_dataset_as_netcdf` or as
//! netCDF-3 by xarray, read with the pure-Rust `netcdf-reader` crate
//! ([`import_netcdf`]); or the same dataset's arrays handed over in memory
//! ([`Dataset`], [`import_dataset`]: Python's `liftsim` passes an
//! `xarray.Dataset` this way, without writing a file).
//!
//! # What is read
//! * complex variables are stored split along a `complex` dimension whose
//!   coordinate is `["re", "im"]`;
//! * the frequency dimension is the one of `omega`, `period`, `freq`,
//!   `wavenumber` or `wavelength` that the data use; the frequency is the
//!   `omega` coordinate (rad/s), else `2 pi / period` or `2 pi freq`;
//! * `wave_direction` (rad), `radiating_dof` / `influenced_dof` (names;
//!   `Surge`, `Sway`, `Heave`, `Roll`, `Pitch`, `Yaw` are the rigid-body
//!   DOFs, any others are generalized DOFs), `water_depth` (m, `inf` for
//!   deep water), `g` (m/s^2), `rotation_center` (m), `forward_speed`
//!   (must be 0); any other dimension must have one value;
//! * the RAOs: the variable `RAO` (dims frequency x `wave_direction` x
//!   `radiating_dof`, as `capytaine.post_pro.rao` returns it) if present;
//!   otherwise they are solved here from `excitation_force` `F`,
//!   `added_mass` `A`, `radiation_damping` `B`, `inertia_matrix` `M`,
//!   `hydrostatic_stiffness` `C` and the optional extra `dissipation` `D`
//!   and `stiffness` `K` (Capytaine's names for the extra matrices of
//!   `post_pro.rao`), all `(influenced_dof, radiating_dof)`:
//!   `[-w^2 (M + A) - i w (B + D) + C + K] X = F`, one complex system per
//!   frequency and heading (faer, LU with partial pivoting), over all the
//!   file's DOFs; the generalized DOFs are then dropped with a note.
//!
//! # Conventions
//! Capytaine's time convention is `x(t) = Re{X e^{-i w t}}`, liftsim's
//! `Re{X e^{+i w t}}`: the RAO is the complex conjugate. Its incident wave
//! has unit real elevation at the global origin and travels towards
//! `wave_direction`, measured from +x towards +y; z is up. liftsim takes the
//! hull's x forward (so y to port, the frame of WAMIT): signs and headings
//! convert as for WAMIT ([`crate::wamit`]): `beta = -wave_direction`,
//! sway, heave, pitch and yaw negated. The rigid-body DOFs are the motions
//! of (and rotations about) the rotation centre; its horizontal position
//! `(x_c, y_c)` shifts the phase reference from the global origin to the
//! elevation above it: `X e^{+i k (x_c cos b + y_c sin b)}` (after the
//! conjugation, `k` the wavenumber, `b` the wave direction).

use std::path::Path;

use faer::Mat;
use faer::linalg::solvers::Solve;
use ndarray::ArrayD;
use netcdf_reader::NcFile;

use crate::import::{
    ImportedTable, LongWaveInputs, apply_long_wave_check, mirror_refusal, mirror_setting,
    water_depth,
};
use crate::long_wave::wavenumber_rad_m;
use crate::options::{DEFAULTS, Format, ImportOptions, Origin, Provenance, Setting, names};
use crate::table::{C64, Rao6, RaoTable};
use crate::wamit::WAMIT_TO_LIFTSIM_SIGN;
use crate::{Dof, Error};

/// Names of the frequency dimension Capytaine may use.
const FREQUENCY_DIMS: [&str; 5] = ["omega", "period", "freq", "wavenumber", "wavelength"];

/// Names of the rigid-body DOFs in Capytaine, in liftsim's order.
const RIGID_DOFS: [&str; 6] = ["surge", "sway", "heave", "roll", "pitch", "yaw"];

/// Where a dataset's variables come from: a netCDF file ([`Nc`]) or
/// arrays handed over in memory ([`Dataset`]).
trait Source {
    /// The source's name in messages (the file).
    fn name(&self) -> &str;
    /// Whether the variable (or coordinate) exists.
    fn has(&self, var: &str) -> bool;
    /// A numeric variable as f64 with its dimension names.
    fn var(&self, var: &str) -> Result<Var, Error>;
    /// A variable of names (a string coordinate).
    fn strings(&self, var: &str) -> Result<Vec<String>, Error>;

    /// A scalar (or one-value) variable, if present.
    fn scalar(&self, var: &str) -> Result<Option<f64>, Error> {
        if !self.has(var) {
            return Ok(None);
        }
        let v = self.var(var)?;
        if v.data.len() != 1 {
            return Err(Error::netcdf(
                self.name(),
                format!(
                    "{var} has {} values (dims {:?}): liftsim reads a dataset with one",
                    v.data.len(),
                    v.dims
                ),
            ));
        }
        Ok(v.data.iter().next().copied())
    }
}

struct Nc<'a> {
    file: &'a NcFile,
    name: &'a str,
}

/// A variable read as f64 with its dimension names.
struct Var {
    name: String,
    dims: Vec<String>,
    data: ArrayD<f64>,
}

impl Source for Nc<'_> {
    fn name(&self) -> &str {
        self.name
    }

    fn has(&self, var: &str) -> bool {
        self.file.variable(var).is_ok()
    }

    fn var(&self, var: &str) -> Result<Var, Error> {
        let v = self
            .file
            .variable(var)
            .map_err(|e| Error::netcdf(self.name, format!("no variable {var:?}: {e}")))?;
        let dims = v.dimensions().iter().map(|d| d.name.clone()).collect();
        let data = self
            .file
            .read_variable_as_f64(var)
            .map_err(|e| Error::netcdf(self.name, format!("variable {var:?}: {e}")))?;
        Ok(Var {
            name: var.to_string(),
            dims,
            data,
        })
    }

    fn strings(&self, var: &str) -> Result<Vec<String>, Error> {
        self.file
            .read_variable_as_strings(var)
            .map_err(|e| Error::netcdf(self.name, format!("variable {var:?} (names): {e}")))
    }
}

/// One variable of a [`Dataset`] held in memory.
#[derive(Clone, Debug, PartialEq)]
pub enum DatasetVariable {
    /// Numbers: the dimension names, the shape (one length per dimension)
    /// and the values in row-major (C) order. A complex variable is split
    /// along a last dimension `complex` (coordinate `["re", "im"]`), as
    /// Capytaine saves it.
    Numbers {
        /// Dimension names.
        dims: Vec<String>,
        /// Length of each dimension.
        shape: Vec<usize>,
        /// The values, row-major.
        values: Vec<f64>,
    },
    /// Names (a string coordinate such as `radiating_dof` or `complex`).
    Names(Vec<String>),
}

/// A Capytaine dataset held in memory: its variables and coordinates by
/// name, with the names and dimensions that [`import_netcdf`] reads from
/// a file (module doc). Built by a caller that has the dataset's arrays
/// (Python's `liftsim.vessel_from_capytaine` from an `xarray.Dataset`).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Dataset {
    /// The dataset's name in messages.
    pub name: String,
    /// Variables and coordinates by name.
    pub variables: std::collections::BTreeMap<String, DatasetVariable>,
}

impl Source for Dataset {
    fn name(&self) -> &str {
        &self.name
    }

    fn has(&self, var: &str) -> bool {
        self.variables.contains_key(var)
    }

    fn var(&self, var: &str) -> Result<Var, Error> {
        match self.variables.get(var) {
            Some(DatasetVariable::Numbers {
                dims,
                shape,
                values,
            }) => {
                if dims.len() != shape.len() {
                    return Err(Error::netcdf(
                        &self.name,
                        format!(
                            "variable {var:?}: {} dimension names {dims:?} for a shape {shape:?}",
                            dims.len()
                        ),
                    ));
                }
                let data =
                    ArrayD::from_shape_vec(ndarray::IxDyn(shape), values.clone()).map_err(|e| {
                        Error::netcdf(
                            &self.name,
                            format!(
                                "variable {var:?}: {} values do not fill the shape {shape:?}: {e}",
                                values.len()
                            ),
                        )
                    })?;
                Ok(Var {
                    name: var.to_string(),
                    dims: dims.clone(),
                    data,
                })
            }
            Some(DatasetVariable::Names(_)) => Err(Error::netcdf(
                &self.name,
                format!("variable {var:?} holds names where numbers are needed"),
            )),
            None => Err(Error::netcdf(
                &self.name,
                format!("no variable {var:?} in the dataset"),
            )),
        }
    }

    fn strings(&self, var: &str) -> Result<Vec<String>, Error> {
        match self.variables.get(var) {
            Some(DatasetVariable::Names(n)) => Ok(n.clone()),
            Some(DatasetVariable::Numbers { .. }) => Err(Error::netcdf(
                &self.name,
                format!("variable {var:?} (names): holds numbers, not names"),
            )),
            None => Err(Error::netcdf(
                &self.name,
                format!("no variable {var:?} (names) in the dataset"),
            )),
        }
    }
}

/// Reads a Capytaine dataset held in memory ([`Dataset`]), exactly as
/// [`import_netcdf`] reads one from a file; the provenance's format is
/// [`Format::CapytaineDataset`].
pub fn import_dataset(dataset: &Dataset, options: &ImportOptions) -> Result<ImportedTable, Error> {
    import_source(dataset, options, Format::CapytaineDataset)
}

impl Var {
    /// The value at the given named indices; every other dimension must
    /// have one value.
    fn at(&self, source: &str, idx: &[(&str, usize)]) -> Result<f64, Error> {
        let shape = self.data.shape();
        let mut pos = Vec::with_capacity(self.dims.len());
        for (d, dim) in self.dims.iter().enumerate() {
            match idx.iter().find(|(n, _)| n == dim) {
                Some(&(_, i)) if i < shape[d] => pos.push(i),
                Some(&(_, i)) => {
                    return Err(Error::netcdf(
                        source,
                        format!(
                            "{}: dimension {dim:?} has {} values, index {i} asked for (the \
                             coordinates and the data disagree)",
                            self.name, shape[d]
                        ),
                    ));
                }
                None if shape[d] == 1 => pos.push(0),
                None => {
                    return Err(Error::netcdf(
                        source,
                        format!(
                            "{}: dimension {dim:?} has {} values; liftsim reads a dataset with one",
                            self.name, shape[d]
                        ),
                    ));
                }
            }
        }
        Ok(self.data[pos.as_slice()])
    }

    fn complex_at(
        &self,
        source: &str,
        reim: Option<(usize, usize)>,
        idx: &[(&str, usize)],
    ) -> Result<C64, Error> {
        let Some((ire, iim)) = reim.filter(|_| self.dims.iter().any(|d| d == "complex")) else {
            return Ok(C64::new(self.at(source, idx)?, 0.0));
        };
        let mut a = idx.to_vec();
        a.push(("complex", ire));
        let re = self.at(source, &a)?;
        a.pop();
        a.push(("complex", iim));
        Ok(C64::new(re, self.at(source, &a)?))
    }
}

/// Reads a Capytaine netCDF dataset.
pub fn import_netcdf(path: &Path, options: &ImportOptions) -> Result<ImportedTable, Error> {
    let name = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|source| Error::Io {
        path: path.to_path_buf(),
        source,
    })?;
    import_netcdf_bytes(bytes, &name, options)
}

/// As [`import_netcdf`] for the bytes of a file (`source_name` names it).
pub fn import_netcdf_bytes(
    bytes: Vec<u8>,
    source_name: &str,
    options: &ImportOptions,
) -> Result<ImportedTable, Error> {
    let file = NcFile::from_vec(bytes)
        .map_err(|e| Error::netcdf(source_name, format!("not a readable netCDF file: {e}")))?;
    let nc = Nc {
        file: &file,
        name: source_name,
    };
    import_source(&nc, options, Format::CapytaineNetcdf)
}

/// The dataset of `nc` -> liftsim's RAO table.
fn import_source(
    nc: &dyn Source,
    options: &ImportOptions,
    format: Format,
) -> Result<ImportedTable, Error> {
    let src = nc.name();
    let mut notes = Vec::new();

    // Complex split.
    let reim = if nc.has("complex") {
        let parts = nc.strings("complex")?;
        let find = |p: &str| parts.iter().position(|s| s.trim() == p);
        match (find("re"), find("im")) {
            (Some(a), Some(b)) => Some((a, b)),
            _ => {
                return Err(Error::netcdf(
                    src,
                    format!("coordinate complex = {parts:?}: expected [\"re\", \"im\"]"),
                ));
            }
        }
    } else {
        None
    };

    let stored = ["RAO", "rao"].into_iter().find(|v| nc.has(v));
    let main = match stored {
        Some(v) => nc.var(v)?,
        None => {
            if !nc.has("excitation_force") {
                return Err(Error::netcdf(
                    src,
                    "neither a variable RAO nor excitation_force: not a Capytaine dataset of motions",
                ));
            }
            nc.var("excitation_force")?
        }
    };
    let freq_dim = FREQUENCY_DIMS
        .into_iter()
        .find(|d| main.dims.iter().any(|m| m == d))
        .ok_or_else(|| {
            Error::netcdf(
                src,
                format!(
                    "{} has dims {:?}: none is a frequency ({})",
                    main.name,
                    main.dims,
                    FREQUENCY_DIMS.join(", ")
                ),
            )
        })?;
    let omegas: Vec<f64> = if nc.has("omega") {
        nc.var("omega")?.data.iter().copied().collect()
    } else if nc.has("period") {
        let p = nc.var("period")?;
        p.data.iter().map(|t| std::f64::consts::TAU / t).collect()
    } else if nc.has("freq") {
        let f = nc.var("freq")?;
        f.data.iter().map(|f| std::f64::consts::TAU * f).collect()
    } else {
        return Err(Error::netcdf(
            src,
            format!("no omega, period or freq coordinate for the dimension {freq_dim:?}"),
        ));
    };
    let nw = omegas.len();
    let freq_axis = main.dims.iter().position(|d| d == freq_dim);
    if freq_axis.and_then(|a| main.data.shape().get(a).copied()) != Some(nw) {
        return Err(Error::netcdf(
            src,
            format!(
                "{} and the frequency coordinate have different lengths",
                main.name
            ),
        ));
    }
    for (i, &w) in omegas.iter().enumerate() {
        if !(w.is_finite() && w > 0.0) {
            return Err(Error::netcdf(
                src,
                format!("omega[{i}] = {w}: the RAOs need finite frequencies > 0"),
            ));
        }
    }
    let directions: Vec<f64> = nc.var("wave_direction")?.data.iter().copied().collect();
    let nb = directions.len();
    if let Some(u) = nc.scalar("forward_speed")?
        && u != 0.0
    {
        return Err(Error::netcdf(
            src,
            format!("forward_speed = {u} m/s: liftsim reads zero-speed RAOs"),
        ));
    }

    // DOFs.
    let dof_dim = if stored.is_some() {
        "radiating_dof"
    } else {
        "influenced_dof"
    };
    let names_in_file = nc.strings(dof_dim)?;
    let rigid: Vec<Option<Dof>> = names_in_file
        .iter()
        .map(|n| {
            RIGID_DOFS
                .iter()
                .position(|r| n.trim().eq_ignore_ascii_case(r))
                .map(|i| Dof::ALL[i])
        })
        .collect();
    let others: Vec<&str> = names_in_file
        .iter()
        .zip(&rigid)
        .filter(|(_, r)| r.is_none())
        .map(|(n, _)| n.trim())
        .collect();
    if !others.is_empty() {
        notes.push(format!(
            "generalized DOFs {} solved with the rigid-body ones, then skipped",
            others.join(", ")
        ));
    }
    let in_file: Vec<Dof> = Dof::ALL
        .into_iter()
        .filter(|d| rigid.contains(&Some(*d)))
        .collect();
    let solved = match &options.solved_modes {
        Some(m) => {
            if let Some(d) = m.iter().find(|d| !in_file.contains(d)) {
                return Err(Error::import(
                    src,
                    None,
                    names::SOLVED_MODES,
                    format!(
                        "{} is listed as solved but the dataset's {dof_dim} are {names_in_file:?}",
                        d.name()
                    ),
                ));
            }
            let mut v = m.clone();
            v.sort();
            v.dedup();
            Setting::new(v, Origin::User)
        }
        None => Setting::new(
            in_file.clone(),
            Origin::file(src, None, format!("{dof_dim} coordinate")),
        ),
    };

    // Physics.
    let gravity = Setting::pick(
        None,
        nc.scalar("g")?.map(|g| (g, Origin::file(src, None, "g"))),
        DEFAULTS.gravity_m_s2,
    );
    let depth = water_depth(
        options.water_depth_m,
        nc.scalar("water_depth")?
            .map(|h| (h, Origin::file(src, None, "water_depth"))),
        src,
    )?;
    let centre = if nc.has("rotation_center") {
        let v = nc.var("rotation_center")?;
        let axes = if nc.has("space_coordinate") {
            nc.strings("space_coordinate")?
        } else {
            vec!["x".into(), "y".into(), "z".into()]
        };
        let mut c = [0.0; 3];
        for (k, axis) in ["x", "y", "z"].iter().enumerate() {
            let i = axes.iter().position(|a| a.trim() == *axis).ok_or_else(|| {
                Error::netcdf(src, format!("space_coordinate {axes:?} has no {axis:?}"))
            })?;
            c[k] = v.at(src, &[("space_coordinate", i)])?;
        }
        Some((c, Origin::file(src, None, "rotation_center")))
    } else {
        None
    };
    let xbody = Setting::pick(options.xbody_m, centre, DEFAULTS.xbody_m);
    if xbody.value.iter().any(|v| !v.is_finite()) {
        return Err(Error::import(
            src,
            None,
            names::XBODY,
            format!("rotation centre {:?}: must be finite", xbody.value),
        ));
    }

    // The RAOs in Capytaine's convention, X[iw][ib][k] over the file's DOFs.
    let ndof = names_in_file.len();
    let mut x = vec![vec![vec![C64::new(0.0, 0.0); ndof]; nb]; nw];
    let mut moored = None;
    if let Some(v) = stored {
        notes.push(format!("RAOs taken from the variable {v}"));
        for (iw, row) in x.iter_mut().enumerate() {
            for (ib, col) in row.iter_mut().enumerate() {
                for (k, z) in col.iter_mut().enumerate() {
                    *z = main.complex_at(
                        src,
                        reim,
                        &[(freq_dim, iw), ("wave_direction", ib), ("radiating_dof", k)],
                    )?;
                }
            }
        }
    } else {
        let required = |v: &str| -> Result<Var, Error> {
            if nc.has(v) {
                nc.var(v)
            } else {
                Err(Error::netcdf(
                    src,
                    format!(
                        "no variable RAO and no {v}: to solve for the RAOs the dataset needs \
                         excitation_force, added_mass, radiation_damping, inertia_matrix and \
                         hydrostatic_stiffness"
                    ),
                ))
            }
        };
        let a = required("added_mass")?;
        let b = required("radiation_damping")?;
        let m = required("inertia_matrix")?;
        let c = required("hydrostatic_stiffness")?;
        let d = nc
            .has("dissipation")
            .then(|| nc.var("dissipation"))
            .transpose()?;
        let k = nc
            .has("stiffness")
            .then(|| nc.var("stiffness"))
            .transpose()?;
        let radiating = nc.strings("radiating_dof")?;
        if radiating != names_in_file {
            return Err(Error::netcdf(
                src,
                format!(
                    "radiating_dof {radiating:?} and influenced_dof {names_in_file:?} differ: \
                     the equations of motion need the same DOFs"
                ),
            ));
        }
        if let Some(k) = &k {
            let nonzero = k.data.iter().any(|&v| v != 0.0);
            moored = Some((
                !nonzero,
                Origin::file(
                    src,
                    None,
                    if nonzero {
                        "stiffness (external) is non-zero"
                    } else {
                        "stiffness (external) is zero"
                    },
                ),
            ));
        }
        if d.is_some() {
            notes.push("the dataset's dissipation matrix is added to the radiation damping".into());
        }
        let mat = |v: &Var, i: usize, j: usize, iw: Option<usize>| -> Result<f64, Error> {
            let mut idx = vec![("influenced_dof", i), ("radiating_dof", j)];
            if let Some(iw) = iw {
                idx.push((freq_dim, iw));
            }
            v.at(src, &idx)
        };
        for (iw, &w) in omegas.iter().enumerate() {
            let mut h = Mat::<C64>::zeros(ndof, ndof);
            for i in 0..ndof {
                for j in 0..ndof {
                    let mass = mat(&m, i, j, None)? + mat(&a, i, j, Some(iw))?;
                    let mut damp = mat(&b, i, j, Some(iw))?;
                    let mut stiff = mat(&c, i, j, None)?;
                    if let Some(d) = &d {
                        damp += mat(d, i, j, None)?;
                    }
                    if let Some(k) = &k {
                        stiff += mat(k, i, j, None)?;
                    }
                    let z = C64::new(-w * w * mass + stiff, -w * damp);
                    if !(z.re.is_finite() && z.im.is_finite()) {
                        return Err(Error::netcdf(
                            src,
                            format!(
                                "the equations of motion at omega = {w} rad/s have a non-finite \
                                 coefficient ({}, {})",
                                names_in_file[i], names_in_file[j]
                            ),
                        ));
                    }
                    h[(i, j)] = z;
                }
            }
            let lu = h.partial_piv_lu();
            for ib in 0..nb {
                let mut f = Mat::<C64>::zeros(ndof, 1);
                for i in 0..ndof {
                    f[(i, 0)] = main.complex_at(
                        src,
                        reim,
                        &[
                            (freq_dim, iw),
                            ("wave_direction", ib),
                            ("influenced_dof", i),
                        ],
                    )?;
                }
                let mut sol = f.clone();
                lu.solve_in_place(sol.as_mut());
                let residual = &h * &sol - &f;
                let rn = residual.norm_l2();
                let fnorm = f.norm_l2();
                if !(rn.is_finite() && rn <= 1e-8 * fnorm.max(f64::MIN_POSITIVE)) {
                    return Err(Error::netcdf(
                        src,
                        format!(
                            "the equations of motion at omega = {w} rad/s, wave_direction = {} rad \
                             are singular (residual {rn:e} of {fnorm:e})",
                            directions[ib]
                        ),
                    ));
                }
                for k in 0..ndof {
                    x[iw][ib][k] = sol[(k, 0)];
                }
            }
        }
    }

    // liftsim's convention.
    let mut data: Vec<Rao6> = Vec::with_capacity(nw * nb);
    let mut headings = Vec::with_capacity(nb);
    for (ib, &b) in directions.iter().enumerate() {
        let deg = b.to_degrees();
        headings.push((-deg).rem_euclid(360.0) % 360.0);
        let (sb, cb) = b.sin_cos();
        for (iw, &w) in omegas.iter().enumerate() {
            let k = wavenumber_rad_m(w, depth.value, gravity.value);
            let [x0, y0, _] = xbody.value;
            let shift = C64::from_polar(1.0, k * (x0 * cb + y0 * sb));
            let mut r = [C64::new(0.0, 0.0); 6];
            for (f, dof) in rigid.iter().enumerate() {
                if let Some(dof) = dof
                    && solved.value.contains(dof)
                {
                    let j = dof.index();
                    r[j] = x[iw][ib][f].conj() * shift * WAMIT_TO_LIFTSIM_SIGN[j];
                }
            }
            data.push(r);
        }
    }
    let mirror = mirror_setting(options.mirror_port_starboard, &headings);
    let table = RaoTable::new(src, omegas, headings, data, mirror.value)
        .map_err(|e| mirror_refusal(src, e))?;
    let free = Setting::pick(options.free_floating, moored, DEFAULTS.free_floating);
    let long_wave_check = apply_long_wave_check(
        &table,
        &LongWaveInputs {
            source_name: src,
            free: &free,
            user_check: options.long_wave_check,
            depth_m: depth.value,
            gravity_m_s2: gravity.value,
            reread: None,
            ulen: None,
            solved: &solved.value,
        },
    )?;
    for (field, given) in [
        (names::ULEN.field, options.ulen_m.is_some()),
        (names::PERIOD_COLUMN.field, options.period_column.is_some()),
        (names::HEADER_LINES.field, options.header_lines.is_some()),
    ] {
        if given {
            notes.push(format!(
                "option {field} does not apply to a Capytaine dataset: ignored"
            ));
        }
    }
    let provenance = Provenance {
        file: src.to_string(),
        format,
        companions: Vec::new(),
        ulen_m: None,
        period_column: None,
        header_lines: None,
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
