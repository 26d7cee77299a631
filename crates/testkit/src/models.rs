//! Test models with their reference solutions, after diffsol's
//! `test_models`: each model is built from the crates' public API, and its
//! reference is computed here by hand from the model's numbers, not by the
//! crate under test.
//!
//! * [`ThesisLift`]: the thesis's lift system (wire, winch and 21 t
//!   payload of thesis 5.3) hanging from the thesis's tip with the drum
//!   braked; references: the static tension `m g`, the wire stiffness
//!   `E A / l`, the hanging length `l + m g / k`, the axial wire mode
//!   `sqrt(k / m)`, the pendulum `sqrt(g / l_hang)`.
//! * [`RegularSea`]: one deep-water Airy wave; reference: its elevation
//!   `a cos(w t - k x)` with `k = w^2 / g`.
//! * [`construction_vessel`]: the bundled construction vessel's RAOs and
//!   its files under `data/vessels/`.

use std::f64::consts::PI;
use std::path::PathBuf;

use liftsim_core::consts::STANDARD_GRAVITY_M_S2;
use liftsim_core::thesis;
use liftsim_core::{Body, Ned, Vec3};
use vessel_rao::RaoTable;
use waves::WaveRealisation;
use wire_winch::{LiftInput, LiftState, LiftSystem, WinchCommand};

/// The thesis's lift system hanging from the thesis's tip, drum braked at
/// the wire length the thesis gives at the surface.
#[derive(Clone, Debug)]
pub struct ThesisLift {
    /// The system (`LiftSystem::thesis()`).
    pub system: LiftSystem,
}

impl Default for ThesisLift {
    fn default() -> Self {
        Self {
            system: LiftSystem::thesis(),
        }
    }
}

impl ThesisLift {
    /// Payload mass, kg (thesis 5.3).
    pub const MASS_KG: f64 = 21_000.0;
    /// Payout with the drum braked, m (the thesis's 75 m).
    pub const PAYOUT_M: f64 = 75.0;

    /// The thesis's tip in BODY, m: (-5, 20, -25).
    pub fn tip_body_m() -> Vec3<Body> {
        let [x, y, z] = thesis::TIP_BODY_M;
        Vec3::new(x, y, z)
    }

    /// The tip in NED, m: the BODY tip with the vessel at rest at the
    /// origin.
    pub fn tip_ned_m() -> Vec3<Ned> {
        let [x, y, z] = thesis::TIP_BODY_M;
        Vec3::new(x, y, z)
    }

    /// The input that holds the drum braked at [`Self::PAYOUT_M`] below a
    /// still tip.
    pub fn braked_input() -> LiftInput {
        LiftInput {
            tip_position_m: Self::tip_ned_m(),
            winch: WinchCommand {
                payout_ref_m: Self::PAYOUT_M,
                brake: true,
                ..WinchCommand::default()
            },
            ..LiftInput::default()
        }
    }

    /// The payload hanging at rest in air.
    pub fn hanging_state(&self) -> LiftState {
        self.system
            .equilibrium_state(Self::tip_ned_m(), Self::PAYOUT_M, Vec3::zeros())
            .expect("the thesis system hangs in air")
    }

    /// Reference: the static wire tension in air, `m g`, N.
    pub fn static_tension_n() -> f64 {
        Self::MASS_KG * STANDARD_GRAVITY_M_S2
    }

    /// Reference: the wire's axial stiffness `E pi d^2 / 4 / l` from the
    /// thesis's E = 1.4e11 Pa, d = 0.075 m, l = 75 m, N/m (8.25e6).
    pub fn wire_stiffness_n_m() -> f64 {
        1.4e11 * PI * 0.075 * 0.075 / 4.0 / Self::PAYOUT_M
    }

    /// Reference: the tip-to-payload distance hanging at rest, the payout
    /// stretched by the static tension, `l + m g / k`, m.
    pub fn hanging_length_m() -> f64 {
        Self::PAYOUT_M + Self::static_tension_n() / Self::wire_stiffness_n_m()
    }

    /// Reference: the axial mode of the payload on the wire with the drum
    /// braked, `sqrt(k / m)`, rad/s.
    pub fn wire_mode_rad_s() -> f64 {
        (Self::wire_stiffness_n_m() / Self::MASS_KG).sqrt()
    }

    /// Reference: the small-swing pendulum frequency `sqrt(g / l)` for a
    /// hanging length `hang_m` (tip to payload centre), rad/s.
    pub fn pendulum_rad_s(hang_m: f64) -> f64 {
        (STANDARD_GRAVITY_M_S2 / hang_m).sqrt()
    }
}

/// One deep-water Airy wave travelling north, phase 0 at the origin.
#[derive(Clone, Copy, Debug)]
pub struct RegularSea {
    /// Amplitude, m.
    pub amplitude_m: f64,
    /// Frequency, rad/s.
    pub omega_rad_s: f64,
}

impl RegularSea {
    /// The crate `waves` realisation of this sea.
    pub fn realisation(&self) -> WaveRealisation {
        WaveRealisation::regular(self.amplitude_m, self.omega_rad_s, 0.0, 0.0, None)
            .expect("a valid regular wave")
    }

    /// Reference: the deep-water wave number `w^2 / g`, rad/m.
    pub fn wavenumber_rad_m(&self) -> f64 {
        self.omega_rad_s * self.omega_rad_s / STANDARD_GRAVITY_M_S2
    }

    /// Reference: the elevation `a cos(w t - k x)` at north `x_m`, time
    /// `t_s`, m (up).
    pub fn elevation_up_m(&self, x_m: f64, t_s: f64) -> f64 {
        self.amplitude_m * (self.omega_rad_s * t_s - self.wavenumber_rad_m() * x_m).cos()
    }
}

/// The bundled construction vessel's RAO table.
pub fn construction_vessel() -> RaoTable {
    vessel_rao::bundled::construction_vessel().expect("the bundled vessel loads")
}

/// A bundled vessel file, `data/vessels/<name>` in the repository.
pub fn vessel_file(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../data/vessels")
        .join(name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lift_references_match_the_crate() {
        let lift = ThesisLift::default();
        assert_eq!(lift.system.mass_kg(), ThesisLift::MASS_KG);
        assert!((ThesisLift::wire_stiffness_n_m() - 8.25e6).abs() / 8.25e6 < 1e-3);
        let x = lift.hanging_state();
        let hang = x[2] - ThesisLift::tip_ned_m().v.z;
        let want = ThesisLift::hanging_length_m();
        assert!(
            (hang - want).abs() < 1e-9 * want,
            "hanging length {hang} vs {want}"
        );
    }

    #[test]
    fn the_regular_sea_reference_matches_the_crate() {
        let sea = RegularSea {
            amplitude_m: 1.5,
            omega_rad_s: 0.7,
        };
        let r = sea.realisation();
        for (x, t) in [(0.0, 0.0), (13.0, 2.5), (-40.0, 7.1)] {
            let d = r.elevation_up_m(x, 0.0, t) - sea.elevation_up_m(x, t);
            assert!(d.abs() < 1e-9, "x {x}, t {t}: {d}");
        }
    }

    #[test]
    fn the_vessel_files_exist() {
        assert!(vessel_file("construction_vessel.json").is_file());
        assert!(!construction_vessel().omega_rad_s().is_empty());
    }
}
