//! Validation of the time-domain hydro model against analytic results.

use approx::assert_relative_eq;
use hydro::{HydroCoefficients, HydroInput, HydroModel, PayloadShape};
use liftsim_core::wave::{ParticleKinematics, SurfaceKinematics};
use liftsim_core::{Ned, Vec3};
use liftsim_validation::check;

/// Relative difference |a - b| / |b|.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

const RHO: f64 = 1025.0;
const G: f64 = 9.80665;
const D: f64 = 2.5; // thesis sphere diameter, m

fn sphere() -> HydroModel {
    HydroModel::new(
        PayloadShape::Sphere { diameter_m: D },
        &HydroCoefficients::default(),
    )
    .unwrap()
}

/// Input with the payload centre at depth `z_c` (NED) in still water.
fn still(z_c: f64, w: f64) -> HydroInput {
    HydroInput {
        center_m: Vec3::new(0.0, 0.0, z_c),
        velocity_m_s: Vec3::new(0.0, 0.0, w),
        ..Default::default()
    }
}

/// Sphere volume by hand: (4/3) pi (1.25)^3 = (4/3) pi 1.953125 = 8.18123 m^3
/// (the thesis's "8.18 m^3"; its printed (d/2)^2 would give 6.54).
const SPHERE_V: f64 = 8.181_230_868_723_42;

#[test]
fn sphere_volume_is_corrected_formula() {
    check!(
        id: "hydro.shape.sphere_volume",
        what: "volume of the thesis sphere (d 2.5 m)",
        reference: "analytic: (4/3) pi (d/2)^3 = 8.1812 m^3 (thesis prints (d/2)^2: corrected)",
        unit: "relative",
        measured: rel(PayloadShape::Sphere { diameter_m: D }.volume_m3(), SPHERE_V),
        at_most: 1e-12,
    );
}

#[test]
fn buoyancy_full_and_half_submerged_sphere() {
    let m = sphere();
    // Fully under: centre 10 m deep.
    let f = m.evaluate(&still(10.0, 0.0));
    check!(
        id: "hydro.buoyancy.sphere_full",
        what: "buoyancy of the fully submerged sphere",
        reference: "analytic: Archimedes, rho g V",
        unit: "relative",
        measured: rel(f.buoyancy_n.z(), -RHO * G * SPHERE_V),
        at_most: 1e-12,
    );
    assert_eq!(f.buoyancy_n.x(), 0.0);
    assert_eq!(f.submergence_m, D);
    // Half under: centre at the still water level.
    let f = m.evaluate(&still(0.0, 0.0));
    assert_relative_eq!(f.submergence_m, 1.25, max_relative = 1e-15);
    check!(
        id: "hydro.buoyancy.sphere_half",
        what: "buoyancy of the sphere with its centre at the still water level",
        reference: "analytic: rho g V / 2",
        unit: "relative",
        measured: rel(f.buoyancy_n.z(), -RHO * G * SPHERE_V / 2.0),
        at_most: 1e-12,
    );
    // Clear of the water: nothing at all.
    let f = m.evaluate(&still(-1.3, 1.0));
    assert_eq!(f.total_n, Vec3::zeros());
    assert_eq!(f.added_mass.z_kg, 0.0);
}

#[test]
fn buoyancy_follows_the_wave_surface() {
    // Centre 1.25 m above still water, crest of 1.25 m: half submerged.
    let m = sphere();
    let mut i = still(-1.25, 0.0);
    i.surface = SurfaceKinematics {
        elevation_up_m: 1.25,
        ..Default::default()
    };
    let f = m.evaluate(&i);
    check!(
        id: "hydro.buoyancy.follows_surface",
        what: "buoyancy of the sphere half under a 1.25 m crest (centre 1.25 m above still water)",
        reference: "analytic: rho g V / 2 (submergence from the local surface)",
        unit: "relative",
        measured: rel(f.buoyancy_n.z(), -RHO * G * SPHERE_V / 2.0),
        at_most: 1e-12,
    );
}

#[test]
fn added_mass_of_submerged_sphere_is_half_displaced_mass() {
    let m = sphere();
    let f = m.evaluate(&still(10.0, 0.0));
    let half = 0.5 * RHO * SPHERE_V; // 4192.9 kg
    check!(
        id: "hydro.added_mass.sphere",
        what: "added mass of the submerged sphere in x, y and z",
        reference: "analytic: potential flow, C_A = 1/2: rho V / 2 = 4193 kg",
        unit: "relative",
        measured: rel(f.added_mass.z_kg, half)
            .max(rel(f.added_mass.x_kg, half))
            .max(rel(f.added_mass.y_kg, half)),
        at_most: 1e-12,
    );
    // Half submerged: profile s^2 (3 - 2 s) at s = 1/2 is 1/2.
    let f = m.evaluate(&still(0.0, 0.0));
    check!(
        id: "hydro.added_mass.sphere_half",
        what: "added mass of the half-submerged sphere",
        reference: "analytic: submergence profile s^2 (3 - 2 s) at s = 1/2, i.e. rho V / 4",
        unit: "relative",
        measured: rel(f.added_mass.z_kg, half / 2.0),
        at_most: 1e-12,
    );
}

#[test]
fn slamming_pushes_up_on_entry_and_vanishes_on_exit() {
    let m = sphere();
    // Lowest point 0.625 m under (centre at z = -0.625), moving down 1 m/s.
    let f = m.evaluate(&still(-0.625, 1.0));
    // dA/dh = 0.5 rho pi h (d - h) = 0.5 * 1025 * pi * 0.625 * 1.875 = 1887.0 kg/m
    let expected = 0.5 * RHO * core::f64::consts::PI * 0.625 * 1.875 * 1.0 * 1.0;
    assert!(f.slamming_n.z() < 0.0, "slamming must point up (NED -z)");
    check!(
        id: "hydro.slamming.sphere_entry",
        what: "slamming force on the sphere 0.625 m under, entering at 1 m/s",
        reference: "analytic: dA/dh hdot^2, dA/dh = 0.5 rho pi h (d - h) = 1887 N",
        unit: "relative",
        measured: rel(-f.slamming_n.z(), expected),
        at_most: 1e-12,
    );
    // Twice the entry speed: four times the force.
    let f2 = m.evaluate(&still(-0.625, 2.0));
    assert_relative_eq!(
        f2.slamming_n.z(),
        4.0 * f.slamming_n.z(),
        max_relative = 1e-12
    );
    // Surface rising at 1 m/s on a stationary payload: same relative entry.
    let mut i = still(-0.625, 0.0);
    i.surface.rate_up_m_s = 1.0;
    assert_relative_eq!(
        m.evaluate(&i).slamming_n.z(),
        f.slamming_n.z(),
        max_relative = 1e-12
    );
    // Leaving the water: no slamming.
    let f = m.evaluate(&still(-0.625, -1.0));
    assert_eq!(f.slamming_n.z(), 0.0);
    // Switched off by the user.
    let off = HydroCoefficients {
        slamming: false,
        ..Default::default()
    };
    let m = HydroModel::new(PayloadShape::Sphere { diameter_m: D }, &off).unwrap();
    assert_eq!(m.evaluate(&still(-0.625, 1.0)).slamming_n.z(), 0.0);
}

#[test]
fn drag_matches_hand_formula() {
    let m = sphere();
    // Fully submerged, sinking at 2 m/s in still water:
    // F = 1/2 rho C_D A v^2 = 0.5 * 1025 * 1.0 * pi 1.25^2 * 4 = 10 063 N, upward.
    let f = m.evaluate(&still(10.0, 2.0));
    let a = core::f64::consts::PI * 1.25 * 1.25;
    assert_relative_eq!(
        f.drag_quadratic_n.z(),
        -0.5 * RHO * 1.0 * a * 4.0,
        max_relative = 1e-12
    );
    // Oblique relative flow: payload moving north 1 m/s, current east 1 m/s,
    // water rising 0.5 m/s: v_r = (-1, 1, -0.5), |v_r| = 1.5.
    let mut i = still(10.0, 0.0);
    i.velocity_m_s = Vec3::new(1.0, 0.0, 0.0);
    i.water.velocity_m_s = Vec3::new(0.0, 1.0, -0.5);
    let f = m.evaluate(&i);
    let q = 0.5 * RHO * 1.5 * a;
    assert_relative_eq!(f.drag_quadratic_n.x(), -q, max_relative = 1e-12);
    assert_relative_eq!(f.drag_quadratic_n.y(), q, max_relative = 1e-12);
    assert_relative_eq!(f.drag_quadratic_n.z(), -0.5 * q, max_relative = 1e-12);

    // Horizontal cylinder D = 1, L = 4, fully under, swinging east 0.5 m/s:
    // cross-flow area D L = 4 m^2, C_D = 1.2: F_y = -0.5*1025*1.2*4*0.25 = -615 N.
    let c = HydroModel::new(
        PayloadShape::HorizontalCylinder {
            diameter_m: 1.0,
            length_m: 4.0,
        },
        &HydroCoefficients::default(),
    )
    .unwrap();
    let mut i = still(5.0, 0.0);
    i.velocity_m_s = Vec3::new(0.0, 0.5, 0.0);
    assert_relative_eq!(
        c.evaluate(&i).drag_quadratic_n.y(),
        -615.0,
        max_relative = 1e-12
    );
}

#[test]
fn linear_drag_matches_hand_formula() {
    let co = HydroCoefficients {
        linear_damping_z_n_s_m: 3000.0,
        ..Default::default()
    };
    let m = HydroModel::new(PayloadShape::Sphere { diameter_m: D }, &co).unwrap();
    // Full: -3000 * 0.4 = -1200 N for 0.4 m/s down; half submerged: half.
    assert_relative_eq!(
        m.evaluate(&still(10.0, 0.4)).drag_linear_n.z(),
        -1200.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        m.evaluate(&still(0.0, 0.4)).drag_linear_n.z(),
        -600.0,
        max_relative = 1e-12
    );
}

#[test]
fn water_acceleration_force_is_morison_inertia() {
    // Sphere: C_M = 1 + C_A = 1.5, F = 1.5 rho V a_w (Morison inertia term).
    let m = sphere();
    let mut i = still(10.0, 0.0);
    i.water = ParticleKinematics {
        velocity_m_s: Vec3::zeros(),
        acceleration_m_s2: Vec3::new(0.2, 0.0, -0.3),
    };
    let f = m.evaluate(&i);
    check!(
        id: "hydro.inertia.morison_sphere",
        what: "water-inertia force on the submerged sphere in an accelerating flow",
        reference: "analytic: Morison inertia term (1 + C_A) rho V a_w, C_M = 1.5",
        unit: "relative",
        measured: rel(f.water_inertia_n.x(), 1.5 * RHO * SPHERE_V * 0.2)
            .max(rel(f.water_inertia_n.z(), -1.5 * RHO * SPHERE_V * 0.3)),
        at_most: 1e-12,
    );
}

#[test]
fn totals_are_sums_of_terms() {
    let co = HydroCoefficients {
        linear_damping_x_n_s_m: 100.0,
        ..Default::default()
    };
    let m = HydroModel::new(
        PayloadShape::Box {
            length_x_m: 3.0,
            width_y_m: 2.0,
            height_m: 1.5,
        },
        &co,
    )
    .unwrap();
    let i = HydroInput {
        center_m: Vec3::new(0.0, 0.0, 0.1),
        velocity_m_s: Vec3::new(0.3, -0.2, 0.8),
        surface: SurfaceKinematics {
            elevation_up_m: 0.2,
            rate_up_m_s: 0.4,
            accel_up_m_s2: 0.0,
        },
        water: ParticleKinematics {
            velocity_m_s: Vec3::new(0.5, 0.1, -0.4),
            acceleration_m_s2: Vec3::new(0.1, 0.0, 0.3),
        },
    };
    let f = m.evaluate(&i);
    let sum =
        f.buoyancy_n + f.drag_quadratic_n + f.drag_linear_n + f.slamming_n + f.water_inertia_n;
    assert_relative_eq!(f.total_n.v, sum.v, max_relative = 1e-14);
    // h = 0.2 + 0.1 + 0.75 = 1.05 m, hdot = 0.4 + 0.8 = 1.2 m/s.
    assert_relative_eq!(f.submergence_m, 1.05, max_relative = 1e-14);
    assert_relative_eq!(f.submergence_rate_m_s, 1.2, max_relative = 1e-14);
    assert_relative_eq!(
        f.buoyancy_n.z(),
        -RHO * G * 6.0 * 1.05,
        max_relative = 1e-12
    );
}

fn all_shapes() -> Vec<PayloadShape> {
    vec![
        PayloadShape::Sphere { diameter_m: D },
        PayloadShape::HorizontalCylinder {
            diameter_m: 1.5,
            length_m: 6.0,
        },
        PayloadShape::VerticalCylinder {
            diameter_m: 1.2,
            height_m: 4.0,
        },
        PayloadShape::Box {
            length_x_m: 3.0,
            width_y_m: 2.0,
            height_m: 1.5,
        },
    ]
}

/// Moving state with the lowest point at submergence `h` in still-water
/// terms (surface at 0.3 m up and rising, currents and accelerations on).
fn moving_at(m: &HydroModel, h: f64) -> HydroInput {
    let zeta = 0.3;
    let half = 0.5 * m.shape().height_m();
    HydroInput {
        center_m: Vec3::<Ned>::new(1.0, 2.0, h - zeta - half),
        velocity_m_s: Vec3::new(0.4, -0.3, 0.9),
        surface: SurfaceKinematics {
            elevation_up_m: zeta,
            rate_up_m_s: 0.5,
            accel_up_m_s2: 0.1,
        },
        water: ParticleKinematics {
            velocity_m_s: Vec3::new(-0.2, 0.6, -0.5),
            acceleration_m_s2: Vec3::new(0.3, -0.1, -0.4),
        },
    }
}

#[test]
fn forces_continuous_at_entry_and_full_submergence() {
    // The force is continuous in h: its change across h0 goes to zero with
    // the gap. Lipschitz for most terms; the horizontal cylinder's waterline
    // chord 2 sqrt(h (D - h)) makes its vertical drag and slamming grow like
    // sqrt(h) at entry, so the bound is C sqrt(eps). A jump (e.g. a linear
    // added-mass ramp, thesis eq. 5.2) would stay O(1e-2) here as eps -> 0.
    for shape in all_shapes() {
        let m = HydroModel::new(shape, &HydroCoefficients::default()).unwrap();
        let scale = RHO * G * shape.volume_m3();
        for h0 in [0.0, shape.height_m()] {
            for eps in [1e-4, 1e-6, 1e-8, 1e-10] {
                let a = m.evaluate(&moving_at(&m, h0 - eps));
                let b = m.evaluate(&moving_at(&m, h0 + eps));
                let bound = 2.0 * eps.sqrt();
                let jump = (a.total_n - b.total_n).norm() / scale;
                assert!(
                    jump < bound,
                    "{shape:?} h={h0} eps={eps}: force jump {jump}"
                );
                let dam = (a.added_mass.z_kg - b.added_mass.z_kg).abs() / (RHO * shape.volume_m3());
                assert!(dam < bound, "{shape:?} h={h0}: added mass jump {dam}");
                let ds = (a.slamming_n - b.slamming_n).norm() / scale;
                assert!(ds < bound, "{shape:?} h={h0}: slamming jump {ds}");
            }
        }
    }
}

#[test]
fn full_submergence_values_per_shape() {
    // Buoyancy of each fully submerged shape = rho g V, V by hand.
    let cases = [
        (
            PayloadShape::HorizontalCylinder {
                diameter_m: 1.5,
                length_m: 6.0,
            },
            core::f64::consts::PI * 0.5625 * 6.0,
        ),
        (
            PayloadShape::VerticalCylinder {
                diameter_m: 1.2,
                height_m: 4.0,
            },
            core::f64::consts::PI * 0.36 * 4.0,
        ),
        (
            PayloadShape::Box {
                length_x_m: 3.0,
                width_y_m: 2.0,
                height_m: 1.5,
            },
            9.0,
        ),
    ];
    for (shape, v) in cases {
        let m = HydroModel::new(shape, &HydroCoefficients::default()).unwrap();
        let f = m.evaluate(&still(20.0, 0.0));
        check!(
            id: "hydro.buoyancy.shapes_full",
            what: "buoyancy and volume of a submerged horizontal cylinder, vertical cylinder and box",
            reference: "analytic: rho g V with V by hand",
            unit: "relative",
            measured: rel(f.buoyancy_n.z(), -RHO * G * v).max(rel(f.submerged_volume_m3, v)),
            at_most: 1e-12,
        );
    }
    // Horizontal cylinder: 2-D C_A = 1 in heave and sway: A = rho V, at half
    // submergence half of it (half the circle is under).
    let shape = PayloadShape::HorizontalCylinder {
        diameter_m: 1.5,
        length_m: 6.0,
    };
    let m = HydroModel::new(shape, &HydroCoefficients::default()).unwrap();
    let v = shape.volume_m3();
    check!(
        id: "hydro.added_mass.horizontal_cylinder",
        what: "heave added mass of a submerged horizontal cylinder",
        reference: "analytic: 2-D potential flow, C_A = 1: rho V",
        unit: "relative",
        measured: rel(m.evaluate(&still(20.0, 0.0)).added_mass.z_kg, RHO * v),
        at_most: 1e-12,
    );

    let half = m.evaluate(&still(0.0, 0.0));
    assert_relative_eq!(half.added_mass.z_kg, RHO * v / 2.0, max_relative = 1e-12);
    assert_relative_eq!(
        half.buoyancy_n.z(),
        -RHO * G * v / 2.0,
        max_relative = 1e-12
    );
}

#[test]
fn overrides_replace_defaults() {
    let co = HydroCoefficients {
        drag_coefficient_z: Some(2.0),
        added_mass_z_kg: Some(1234.0),
        water_density_kg_m3: 1000.0,
        ..Default::default()
    };
    let m = HydroModel::new(PayloadShape::Sphere { diameter_m: D }, &co).unwrap();
    let f = m.evaluate(&still(10.0, 1.0));
    assert_eq!(f.added_mass.z_kg, 1234.0);
    let a = core::f64::consts::PI * 1.25 * 1.25;
    assert_relative_eq!(
        f.drag_quadratic_n.z(),
        -0.5 * 1000.0 * 2.0 * a,
        max_relative = 1e-12
    );
}

#[test]
fn bad_input_is_an_error() {
    let d = HydroCoefficients::default();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(HydroModel::new(PayloadShape::Sphere { diameter_m: bad }, &d).is_err());
        assert!(
            HydroModel::new(
                PayloadShape::HorizontalCylinder {
                    diameter_m: 1.0,
                    length_m: bad
                },
                &d
            )
            .is_err()
        );
        assert!(
            HydroModel::new(
                PayloadShape::VerticalCylinder {
                    diameter_m: bad,
                    height_m: 1.0
                },
                &d
            )
            .is_err()
        );
        assert!(
            HydroModel::new(
                PayloadShape::Box {
                    length_x_m: 1.0,
                    width_y_m: 1.0,
                    height_m: bad
                },
                &d
            )
            .is_err()
        );
        let c = HydroCoefficients {
            water_density_kg_m3: bad,
            ..d
        };
        assert!(HydroModel::new(PayloadShape::Sphere { diameter_m: 1.0 }, &c).is_err());
    }
    let c = HydroCoefficients {
        drag_coefficient_x: Some(-0.1),
        ..d
    };
    let e = HydroModel::new(PayloadShape::Sphere { diameter_m: 1.0 }, &c).unwrap_err();
    assert!(e.to_string().contains("drag_coefficient_x"), "{e}");
    let c = HydroCoefficients {
        added_mass_z_kg: Some(-1.0),
        ..d
    };
    assert!(HydroModel::new(PayloadShape::Sphere { diameter_m: 1.0 }, &c).is_err());
    let c = HydroCoefficients {
        entry_transition_m: Some(3.0),
        ..d
    };
    let e = HydroModel::new(
        PayloadShape::Box {
            length_x_m: 1.0,
            width_y_m: 1.0,
            height_m: 2.0,
        },
        &c,
    )
    .unwrap_err();
    assert!(e.to_string().contains("entry_transition_m"), "{e}");
    let e = HydroModel::new(PayloadShape::Sphere { diameter_m: -2.0 }, &d).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid diameter_m = -2: must be finite and > 0"
    );
}

#[test]
fn nan_state_does_not_panic() {
    let m = sphere();
    let mut i = still(f64::NAN, f64::NAN);
    i.surface.elevation_up_m = f64::NAN;
    let f = m.evaluate(&i);
    assert!(f.total_n.z().is_nan());
}

#[test]
fn the_payload_section_deserialises_with_defaults_and_rejects_unknown_keys() {
    let p: hydro::PayloadConfig =
        toml::from_str("shape = \"box\"\nlength_m = 3\nwidth_m = 2\nheight_m = 1.5\n").unwrap();
    assert_eq!(
        p.geometry("payload").unwrap(),
        PayloadShape::Box {
            length_x_m: 3.0,
            width_y_m: 2.0,
            height_m: 1.5
        }
    );
    assert_eq!(p.mass_kg, 21_000.0);
    for bad in ["shape = \"cone\"", "diameter = 2.0", "length_x_m = 3.0"] {
        assert!(
            toml::from_str::<hydro::PayloadConfig>(bad).is_err(),
            "{bad}"
        );
    }
}

/// The closed-form water-line area is `dV/dh` and the centroid depth
/// `int_0^h V dz / V(h)`, both by numerical differentiation and
/// integration of the submerged volume, for every shape.
#[test]
fn waterline_area_and_centroid_depth_match_the_volume() {
    let shapes = [
        PayloadShape::Sphere { diameter_m: 2.5 },
        PayloadShape::HorizontalCylinder {
            diameter_m: 1.5,
            length_m: 4.0,
        },
        PayloadShape::VerticalCylinder {
            diameter_m: 2.0,
            height_m: 3.0,
        },
        PayloadShape::Box {
            length_x_m: 4.0,
            width_y_m: 3.0,
            height_m: 2.0,
        },
    ];
    for shape in shapes {
        let m = HydroModel::new(shape, &HydroCoefficients::default()).unwrap();
        let height = shape.height_m();
        let volume = |h: f64| m.submerged(h).volume_m3;
        for frac in [0.1, 0.3, 0.5, 0.8, 0.97] {
            let h = frac * height;
            let dh = 1e-6 * height;
            let numeric = (volume(h + dh) - volume(h - dh)) / (2.0 * dh);
            check!(
                id: "hydro.shape.waterline_area",
                what: "water-line area against dV/dh of the submerged volume, 4 shapes, 5 submergences",
                reference: "numerical: central difference of PayloadShape's submerged volume",
                unit: "relative",
                measured: (shape.waterline_area_m2(h) - numeric).abs() / numeric,
                at_most: 1e-6,
            );
            let n = 2000;
            let step = h / n as f64;
            let mut acc = volume(0.0) + volume(h);
            for i in 1..n {
                acc += if i % 2 == 1 { 4.0 } else { 2.0 } * volume(step * i as f64);
            }
            let integral = acc * step / 3.0 / volume(h);
            check!(
                id: "hydro.model.centroid_depth",
                what: "depth of the submerged part's centroid against int V dz / V, 4 shapes, 5 submergences",
                reference: "numerical: Simpson's rule on PayloadShape's submerged volume",
                unit: "m",
                measured: (m.submerged_centroid_depth_m(h) - integral).abs(),
                at_most: 1e-6,
            );
        }
        assert_eq!(m.submerged_centroid_depth_m(0.0), 0.0);
    }
}

#[test]
fn submerged_centroid_positions() {
    use core::f64::consts::PI;
    let c = Vec3::<Ned>::new(1.0, 2.0, 0.0);
    // Half-submerged sphere: hemisphere centroid 3R/8 below the centre.
    let p = sphere().submerged_centroid_m(c, 0.0);
    assert_relative_eq!(p.z(), 3.0 * 1.25 / 8.0, max_relative = 1e-12);
    assert_eq!((p.x(), p.y()), (1.0, 2.0));
    // Fully submerged sphere: the centre itself.
    assert_relative_eq!(
        sphere()
            .submerged_centroid_m(Vec3::new(0.0, 0.0, 10.0), 0.0)
            .z(),
        10.0,
        max_relative = 1e-12
    );
    // Half-submerged horizontal cylinder: 4R/(3 pi) below the axis.
    let m = HydroModel::new(
        PayloadShape::HorizontalCylinder {
            diameter_m: 1.5,
            length_m: 6.0,
        },
        &HydroCoefficients::default(),
    )
    .unwrap();
    assert_relative_eq!(
        m.submerged_centroid_m(c, 0.0).z(),
        4.0 * 0.75 / (3.0 * PI),
        max_relative = 1e-12
    );
    // Box 1.5 m high, bottom 0.6 m under: centroid 0.3 m under the surface.
    let b = HydroModel::new(
        PayloadShape::Box {
            length_x_m: 3.0,
            width_y_m: 2.0,
            height_m: 1.5,
        },
        &HydroCoefficients::default(),
    )
    .unwrap();
    assert_relative_eq!(
        b.submerged_centroid_m(Vec3::new(0.0, 0.0, -0.15), 0.0).z(),
        0.3,
        max_relative = 1e-12
    );
    // Clear of the water: the lowest point.
    assert_relative_eq!(
        b.submerged_centroid_m(Vec3::new(0.0, 0.0, -5.0), 0.0).z(),
        -4.25,
        max_relative = 1e-12
    );
}

#[test]
fn thesis_preset_reproduces_eq_5_2_fully_submerged() {
    // Thesis eq. 5.2 with d_p = d (fully under), corrected volume, rho = 1000:
    // F = m_a (a - a0) + 1/2 rho C_d A_p (w - w0)|w - w0| + rho g V_p.
    // Payload sinking at w = 1.5 m/s in still water, not accelerating:
    // drag magnitude 0.5*1000*1.0*pi*1.5625*2.25 = 5522.3 N, buoyancy
    // 1000*g*8.18123 = 80231.5 N (standard gravity), both upward.
    let m = HydroModel::new(
        PayloadShape::Sphere { diameter_m: D },
        &HydroCoefficients::thesis_2008(),
    )
    .unwrap();
    let f = m.evaluate(&still(10.0, 1.5));
    let drag = 0.5 * 1000.0 * 1.0 * core::f64::consts::PI * 1.5625 * 2.25;
    let buoy = 1000.0 * liftsim_core::consts::STANDARD_GRAVITY_M_S2 * SPHERE_V;
    assert_relative_eq!(f.total_n.z(), -(drag + buoy), max_relative = 1e-12);
    assert_relative_eq!(
        f.added_mass.z_kg,
        0.5 * 1000.0 * SPHERE_V,
        max_relative = 1e-12
    );
}

/// The circle segment's area at its ends is the acos formula's bit for bit
/// (no acos call there), and half the circle at mid-height.
#[test]
fn circle_segment_ends_are_exact() {
    use hydro::shape::circle_segment_area;
    let r = 1.25_f64;
    let formula = |h: f64| {
        let c = ((r - h) / r).clamp(-1.0, 1.0);
        r * r * c.acos() - (r - h) * (h * (2.0 * r - h)).max(0.0).sqrt()
    };
    for h in [0.0, 2.0 * r, 3.0 * r, -1.0, 0.3, r, 2.0 * r - 1e-9] {
        assert_eq!(circle_segment_area(r, h), formula(h), "h = {h}");
    }
    let half = 0.5 * core::f64::consts::PI * r * r;
    assert!((circle_segment_area(r, r) - half).abs() < 1e-15);
    assert_eq!(
        circle_segment_area(r, 2.0 * r),
        core::f64::consts::PI * r * r
    );
}
