//! Vessel motion in time from a wave realisation through the RAOs.
//!
//! For wave component i (amplitude `a_i`, frequency `w_i`, wave number
//! `k_i`, NED direction of travel `dir_i`, phase `phase_i` at the NED
//! origin, see [`liftsim_core::wave`]) and a vessel whose mean position is
//! the NED point `x_v` with mean yaw `psi_0`:
//!
//! * relative heading `beta_i = dir_i - psi_0` (both measured from north
//!   towards east, so this is the liftsim heading: towards starboard is
//!   positive);
//! * phase of the elevation at the vessel `phase_i - k_i . x_v`;
//! * DOF j (in the vessel's mean axes) is `Re{ sum_i c_ij e^{i w_i t} }`
//!   with `c_ij = RAO_j(w_i, beta_i) a_i e^{i phase_i} e^{-i k_i . x_v}`;
//!   its rate and acceleration are the same sums with `i w_i c_ij` and
//!   `-w_i^2 c_ij`: analytic, no differencing.
//!
//! The NED state then is `eta = [x_v + Rz(psi_0) [surge, sway, 0],
//! z_v + heave, roll, pitch, psi_0 + yaw]` (the RAO angles are small, and
//! to first order equal to the zyx Euler angles), and `nu`, `nu_dot` follow
//! exactly from [`VesselState::from_eta`].
//!
//! A second vessel in the same wave field is just another [`RaoVessel`]
//! built from the same components at its own [`Placement`]; both can be
//! evaluated from one shared [`PhasorClock`] because the coefficient
//! vectors are in the components' order.
//!
//! Forward speed: zero for now. With speed `U` the RAO would be looked up
//! at the encounter frequency `w_e = w - k U cos(beta)`, the phasors would
//! rotate at `w_e`, and the mean position would move; only
//! [`RaoVessel::new`] and the clock's frequencies change, the per-step code
//! stays as it is.

use liftsim_core::check;
use liftsim_core::frame::{Ned, Vec3};
use liftsim_core::phasor::PhasorClock;
use liftsim_core::vessel::{VesselMotion, VesselState};
use liftsim_core::wave::{WaveComponent, WaveField};

use crate::table::{C64, RaoTable};
use crate::{Dof, Error};

/// Where a vessel sits in the wave field: its mean position and heading.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Placement {
    /// Mean NED position of the BODY origin, m (z normally 0: the origin
    /// at the still water line).
    pub position_ned_m: Vec3<Ned>,
    /// Mean yaw (heading of the bow), rad, from north towards east.
    pub yaw_rad: f64,
}

impl Placement {
    /// At NED (`north_m`, `east_m`, 0) with mean yaw `yaw_rad`.
    pub fn new(north_m: f64, east_m: f64, yaw_rad: f64) -> Result<Self, Error> {
        check::finite("north_m", north_m)?;
        check::finite("east_m", east_m)?;
        check::finite("yaw_rad", yaw_rad)?;
        Ok(Self {
            position_ned_m: Vec3::new(north_m, east_m, 0.0),
            yaw_rad,
        })
    }

    /// A second vessel at `offset_body_m` (m, in THIS vessel's mean BODY
    /// axes: forward, starboard; z ignored) and relative yaw
    /// `relative_yaw_rad` (positive: its bow turned to starboard of ours).
    pub fn offset_by(&self, offset_body_m: [f64; 2], relative_yaw_rad: f64) -> Result<Self, Error> {
        check::finite("offset_x_m", offset_body_m[0])?;
        check::finite("offset_y_m", offset_body_m[1])?;
        check::finite("relative_yaw_rad", relative_yaw_rad)?;
        let (s, c) = self.yaw_rad.sin_cos();
        let p = self.position_ned_m;
        Ok(Self {
            position_ned_m: Vec3::new(
                p.x() + c * offset_body_m[0] - s * offset_body_m[1],
                p.y() + s * offset_body_m[0] + c * offset_body_m[1],
                p.z(),
            ),
            yaw_rad: self.yaw_rad + relative_yaw_rad,
        })
    }
}

/// Value, rate and acceleration of the six DOFs in the vessel's mean axes
/// (translations m, m/s, m/s^2 along x forward, y starboard, z down;
/// rotations rad, rad/s, rad/s^2).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DofMotion {
    /// Surge, sway, heave (m), roll, pitch, yaw (rad).
    pub value: [f64; 6],
    /// Their time derivatives.
    pub rate: [f64; 6],
    /// Their second time derivatives.
    pub accel: [f64; 6],
}

/// One component's six coefficients, split into real and imaginary parts.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct CoeffRow {
    re: [f64; 6],
    im: [f64; 6],
}

/// A vessel moving in a given set of wave components through its RAOs.
#[derive(Clone, Debug)]
pub struct RaoVessel {
    placement: Placement,
    cos_yaw: f64,
    sin_yaw: f64,
    omega_rad_s: Vec<f64>,
    /// Component i's coefficients, real and imaginary parts per DOF
    /// (laid out so the step loop vectorises over the six DOFs).
    coeff: Vec<CoeffRow>,
    /// The same, per DOF, for use with [`PhasorClock::response`].
    per_dof: [Vec<C64>; 6],
}

impl RaoVessel {
    /// The vessel described by `table`, placed at `placement`, in the sea
    /// made of `components` (validated: amplitude >= 0, omega > 0, wave
    /// number >= 0, all finite).
    pub fn new(
        table: &RaoTable,
        components: &[WaveComponent],
        placement: Placement,
    ) -> Result<Self, Error> {
        let p = placement.position_ned_m;
        check::finite("placement.north_m", p.x())?;
        check::finite("placement.east_m", p.y())?;
        check::finite("placement.down_m", p.z())?;
        check::finite("placement.yaw_rad", placement.yaw_rad)?;
        let mut omega = Vec::with_capacity(components.len());
        let mut coeff = Vec::with_capacity(components.len());
        for (i, c) in components.iter().enumerate() {
            check::non_negative(&format!("components[{i}].amplitude_m"), c.amplitude_m)?;
            check::positive(&format!("components[{i}].omega_rad_s"), c.omega_rad_s)?;
            check::non_negative(
                &format!("components[{i}].wavenumber_rad_m"),
                c.wavenumber_rad_m,
            )?;
            check::finite(&format!("components[{i}].direction_rad"), c.direction_rad)?;
            check::finite(&format!("components[{i}].phase_rad"), c.phase_rad)?;
            let beta = c.direction_rad - placement.yaw_rad;
            let rao = table.rao(c.omega_rad_s, beta)?;
            // Complex elevation amplitude at the vessel's mean position.
            let zeta = C64::from_polar(c.amplitude_m, c.phase_at(p.x(), p.y(), 0.0));
            let mut row = [C64::new(0.0, 0.0); 6];
            for j in 0..6 {
                row[j] = rao[j] * zeta;
            }
            omega.push(c.omega_rad_s);
            coeff.push(row);
        }
        let per_dof = std::array::from_fn(|j| coeff.iter().map(|r: &[C64; 6]| r[j]).collect());
        let coeff = coeff
            .iter()
            .map(|r| CoeffRow {
                re: r.map(|z| z.re),
                im: r.map(|z| z.im),
            })
            .collect();
        let (sin_yaw, cos_yaw) = placement.yaw_rad.sin_cos();
        Ok(Self {
            placement,
            cos_yaw,
            sin_yaw,
            omega_rad_s: omega,
            coeff,
            per_dof,
        })
    }

    /// As [`new`](Self::new) with the components of a wave field (e.g. a
    /// `waves` realisation); a clock over `field.components()` frequencies
    /// serves both.
    pub fn in_field<W: WaveField + ?Sized>(
        table: &RaoTable,
        field: &W,
        placement: Placement,
    ) -> Result<Self, Error> {
        Self::new(table, field.components(), placement)
    }

    /// The placement.
    pub fn placement(&self) -> Placement {
        self.placement
    }

    /// The components' frequencies, rad/s, in their order.
    pub fn omega_rad_s(&self) -> &[f64] {
        &self.omega_rad_s
    }

    /// Coefficients `c_ij` of DOF `dof` (one per component, in the
    /// components' order): `Re{sum_i c_ij e^{i w_i t}}` is the DOF's motion
    /// in the vessel's mean axes, so `clock.response(coefficients(dof))`
    /// gives its value, rate and acceleration.
    pub fn coefficients(&self, dof: Dof) -> &[C64] {
        &self.per_dof[dof.index()]
    }

    /// A phasor clock over this vessel's component frequencies starting at
    /// `t0_s` with step `dt_s` (any clock over the same frequencies in the
    /// same order serves, e.g. the wave field's).
    pub fn clock(&self, t0_s: f64, dt_s: f64) -> Result<PhasorClock, Error> {
        Ok(PhasorClock::new(&self.omega_rad_s, t0_s, dt_s)?)
    }

    /// Six-DOF motion from unit phasors `u_i = e^{i w_i t}`; without
    /// `ACCEL` the accelerations are not summed and are NaN.
    #[inline]
    fn accumulate<const ACCEL: bool, I: Iterator<Item = C64>>(&self, phasors: I) -> DofMotion {
        let mut val = [0.0; 6];
        let mut rate = [0.0; 6];
        let mut acc = [if ACCEL { 0.0 } else { f64::NAN }; 6];
        for ((u, &w), c) in phasors.zip(&self.omega_rad_s).zip(&self.coeff) {
            let w2 = w * w;
            for j in 0..6 {
                // z = c u; value Re z, rate Re{i w z} = -w Im z,
                // acceleration Re{-w^2 z}.
                let zr = c.re[j] * u.re - c.im[j] * u.im;
                let zi = c.re[j] * u.im + c.im[j] * u.re;
                val[j] += zr;
                rate[j] -= w * zi;
                if ACCEL {
                    acc[j] -= w2 * zr;
                }
            }
        }
        DofMotion {
            value: val,
            rate,
            accel: acc,
        }
    }

    /// The clock path of [`accumulate`](Self::accumulate), kept out of line
    /// (inlined into the runner's step loop it vectorises worse).
    #[inline(never)]
    fn sum_clock<const ACCEL: bool>(&self, clock: &PhasorClock) -> Result<DofMotion, Error> {
        let u = clock.phasors();
        if u.len() != self.coeff.len() {
            return Err(Error::ClockMismatch {
                clock: u.len(),
                vessel: self.coeff.len(),
            });
        }
        Ok(self.accumulate::<ACCEL, _>(u.iter().copied()))
    }

    /// Six-DOF motion (mean axes) at time `t_s`, evaluated directly (one
    /// `sin_cos` per component).
    pub fn dof_motion_at(&self, t_s: f64) -> DofMotion {
        self.accumulate::<true, _>(
            self.omega_rad_s
                .iter()
                .map(|&w| C64::from_polar(1.0, w * t_s)),
        )
    }

    /// Six-DOF motion (mean axes) at the clock's time: O(N), no allocation,
    /// no trigonometry. The clock must run over this vessel's frequencies
    /// in the same order (only the count can be checked here).
    pub fn dof_motion_from_clock(&self, clock: &PhasorClock) -> Result<DofMotion, Error> {
        self.sum_clock::<true>(clock)
    }

    /// As [`dof_motion_from_clock`](Self::dof_motion_from_clock) without
    /// the six acceleration sums (for an integrator stage that needs only
    /// positions and velocities): `accel` is NaN. Values and rates are
    /// bitwise those of the full call.
    pub fn dof_motion_from_clock_no_accel(&self, clock: &PhasorClock) -> Result<DofMotion, Error> {
        self.sum_clock::<false>(clock)
    }

    /// The NED state from the DOF motion (see the module documentation).
    pub fn state_from_dof_motion(&self, m: &DofMotion) -> VesselState {
        let (c, s) = (self.cos_yaw, self.sin_yaw);
        let p = self.placement.position_ned_m;
        let horiz = |a: &[f64; 6]| (c * a[0] - s * a[1], s * a[0] + c * a[1]);
        let (x, y) = horiz(&m.value);
        let (xd, yd) = horiz(&m.rate);
        let (xdd, ydd) = horiz(&m.accel);
        let eta = [
            p.x() + x,
            p.y() + y,
            p.z() + m.value[2],
            m.value[3],
            m.value[4],
            self.placement.yaw_rad + m.value[5],
        ];
        let eta_dot = [xd, yd, m.rate[2], m.rate[3], m.rate[4], m.rate[5]];
        let eta_ddot = [xdd, ydd, m.accel[2], m.accel[3], m.accel[4], m.accel[5]];
        VesselState::from_eta(&eta, &eta_dot, &eta_ddot)
    }

    /// The vessel state at the clock's time: the fixed-step path for the
    /// runner (no allocation, no per-component trigonometry).
    pub fn state_from_clock(&self, clock: &PhasorClock) -> Result<VesselState, Error> {
        Ok(self.state_from_dof_motion(&self.dof_motion_from_clock(clock)?))
    }
}

impl VesselMotion for RaoVessel {
    fn state_at(&self, t_s: f64) -> VesselState {
        self.state_from_dof_motion(&self.dof_motion_at(t_s))
    }

    /// From the clock's phasors (no trigonometry); NaN for a clock over
    /// other frequencies, which [`VesselMotion::check_clock`] refuses.
    fn state_on(&self, clock: &PhasorClock) -> VesselState {
        self.state_from_clock(clock)
            .unwrap_or_else(|_| VesselState::nan())
    }

    fn check_clock(&self, clock: &PhasorClock) -> Result<(), liftsim_core::InvalidParameter> {
        if clock.omega_rad_s() == self.omega_rad_s.as_slice() {
            Ok(())
        } else {
            Err(liftsim_core::InvalidParameter::new(
                "vessel",
                format!("{} frequencies", self.omega_rad_s.len()),
                format!(
                    "must move in the sea's {} components, in their order",
                    clock.omega_rad_s().len()
                ),
            ))
        }
    }

    fn at_rest(&self) -> VesselState {
        VesselState {
            position_m: self.placement.position_ned_m,
            euler_rad: [0.0, 0.0, self.placement.yaw_rad],
            ..VesselState::default()
        }
    }
}
