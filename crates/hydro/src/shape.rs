//! Payload shapes and the geometry of their submerged part.
//!
//! A shape is described in NED with its **reference point at its geometric
//! centre**; it does not rotate (the payload is a point mass for the
//! dynamics, its orientation stays level). The horizontal cylinder's axis is
//! along NED x (north); a scenario whose cylinder lies east-west swaps the
//! drag and added-mass coefficients of x and y.
//!
//! Submergence `h` (m) is the depth of the shape's lowest point below the
//! local free surface, clamped to `[0, height]`. All submerged quantities are
//! continuous in `h` and equal zero at `h = 0`.
//!
//! Volume of a sphere: `(4/3) pi (d/2)^3` (the thesis's eq. 5.4 / 5.10 prints
//! `(d/2)^2`; docs/theory.md lists the correction). Submerged cap volume
//! `V(h) = (pi/3) h^2 (3 d/2 - h)` is thesis eq. 5.7 (correct as printed).

use liftsim_core::check;

use crate::Error;

/// The payload geometry (a scenario's `[payload]` is [`crate::PayloadConfig`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PayloadShape {
    /// Sphere of diameter `diameter_m` (thesis chapter 5).
    Sphere {
        /// Diameter, m.
        diameter_m: f64,
    },
    /// Circular cylinder lying with its axis along NED x.
    HorizontalCylinder {
        /// Diameter, m.
        diameter_m: f64,
        /// Length along the axis (NED x), m.
        length_m: f64,
    },
    /// Circular cylinder standing with its axis along NED z.
    VerticalCylinder {
        /// Diameter, m.
        diameter_m: f64,
        /// Height along NED z, m.
        height_m: f64,
    },
    /// A subsea structure as DNV-RP-H103 describes one: a box-shaped
    /// envelope (its areas set where the payload is under water) holding
    /// a displaced volume of its own, with given projected areas. Its
    /// submerged volume and horizontal areas grow in proportion to the
    /// submergence, its vertical area by the flat bottom's smoothstep.
    Generic {
        /// Envelope along NED x, m.
        length_x_m: f64,
        /// Envelope along NED y, m.
        width_y_m: f64,
        /// Envelope along NED z, m.
        height_m: f64,
        /// Displaced volume fully submerged, m^3 (<= the envelope's).
        volume_m3: f64,
        /// Projected area normal to NED x (drag in x), m^2.
        area_x_m2: f64,
        /// Projected area normal to NED y, m^2.
        area_y_m2: f64,
        /// Projected area normal to NED z (heave drag area), m^2.
        area_z_m2: f64,
    },
    /// Rectangular box with faces normal to the NED axes.
    Box {
        /// Extent along NED x, m.
        length_x_m: f64,
        /// Extent along NED y, m.
        width_y_m: f64,
        /// Extent along NED z, m.
        height_m: f64,
    },
}

/// Geometry of the submerged part at one submergence.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Submerged {
    /// Submergence of the lowest point below the surface, m, in `[0, height]`.
    pub submergence_m: f64,
    /// Submerged volume, m^3.
    pub volume_m3: f64,
    /// Submerged volume over total volume, in `[0, 1]`.
    pub volume_fraction: f64,
    /// Submerged area projected on the plane normal to NED x, m^2.
    pub area_x_m2: f64,
    /// Submerged area projected on the plane normal to NED y, m^2.
    pub area_y_m2: f64,
    /// Submerged area projected on a horizontal plane (normal to NED z), m^2.
    pub area_z_m2: f64,
    /// Vertical added-mass profile `f(h)` in `[0, 1]`:
    /// `A_z(h) = A_z,full f(h)`.
    pub heave_profile: f64,
    /// `df/dh`, 1/m (zero outside `(0, height)`).
    pub heave_profile_slope_per_m: f64,
}

impl PayloadShape {
    /// Checks that every dimension is finite and > 0.
    pub fn validate(&self) -> Result<(), Error> {
        match *self {
            Self::Sphere { diameter_m } => {
                check::positive("diameter_m", diameter_m)?;
            }
            Self::HorizontalCylinder {
                diameter_m,
                length_m,
            } => {
                check::positive("diameter_m", diameter_m)?;
                check::positive("length_m", length_m)?;
            }
            Self::VerticalCylinder {
                diameter_m,
                height_m,
            } => {
                check::positive("diameter_m", diameter_m)?;
                check::positive("height_m", height_m)?;
            }
            Self::Box {
                length_x_m,
                width_y_m,
                height_m,
            } => {
                check::positive("length_x_m", length_x_m)?;
                check::positive("width_y_m", width_y_m)?;
                check::positive("height_m", height_m)?;
            }
            Self::Generic {
                length_x_m,
                width_y_m,
                height_m,
                volume_m3,
                area_x_m2,
                area_y_m2,
                area_z_m2,
            } => {
                check::positive("length_x_m", length_x_m)?;
                check::positive("width_y_m", width_y_m)?;
                check::positive("height_m", height_m)?;
                check::in_range(
                    "volume_m3",
                    volume_m3,
                    0.0,
                    length_x_m * width_y_m * height_m,
                )?;
                check::in_range("area_x_m2", area_x_m2, 0.0, width_y_m * height_m)?;
                check::in_range("area_y_m2", area_y_m2, 0.0, length_x_m * height_m)?;
                check::in_range("area_z_m2", area_z_m2, 0.0, length_x_m * width_y_m)?;
            }
        }
        Ok(())
    }

    /// Vertical extent, m (the submergence at which the shape is fully under).
    pub fn height_m(&self) -> f64 {
        match *self {
            Self::Sphere { diameter_m } | Self::HorizontalCylinder { diameter_m, .. } => diameter_m,
            Self::VerticalCylinder { height_m, .. }
            | Self::Box { height_m, .. }
            | Self::Generic { height_m, .. } => height_m,
        }
    }

    /// Total (displaced when fully submerged) volume, m^3. Sphere:
    /// `(4/3) pi (d/2)^3` (corrected thesis eq. 5.4).
    pub fn volume_m3(&self) -> f64 {
        use core::f64::consts::PI;
        match *self {
            Self::Sphere { diameter_m } => {
                let r = 0.5 * diameter_m;
                4.0 / 3.0 * PI * r * r * r
            }
            Self::HorizontalCylinder {
                diameter_m,
                length_m,
            } => PI * 0.25 * diameter_m * diameter_m * length_m,
            Self::VerticalCylinder {
                diameter_m,
                height_m,
            } => PI * 0.25 * diameter_m * diameter_m * height_m,
            Self::Box {
                length_x_m,
                width_y_m,
                height_m,
            } => length_x_m * width_y_m * height_m,
            Self::Generic { volume_m3, .. } => volume_m3,
        }
    }

    /// Water-line area at submergence `h_m` of the lowest point (clamped
    /// to `[0, height]`), m^2: `dV/dh`, the horizontal section of the shape
    /// at the free surface (the section just below it at `h = height`).
    pub fn waterline_area_m2(&self, h_m: f64) -> f64 {
        use core::f64::consts::PI;
        let h = h_m.clamp(0.0, self.height_m());
        match *self {
            Self::Sphere { diameter_m } => PI * h * (diameter_m - h),
            Self::HorizontalCylinder {
                diameter_m,
                length_m,
            } => 2.0 * (h * (diameter_m - h)).max(0.0).sqrt() * length_m,
            Self::VerticalCylinder { diameter_m, .. } => PI * 0.25 * diameter_m * diameter_m,
            Self::Generic {
                volume_m3,
                height_m,
                ..
            } => volume_m3 / height_m,
            Self::Box {
                length_x_m,
                width_y_m,
                ..
            } => length_x_m * width_y_m,
        }
    }

    /// Area of the flat bottom, m^2 (`None` for the round-bottomed sphere and
    /// horizontal cylinder).
    pub fn flat_bottom_area_m2(&self) -> Option<f64> {
        match *self {
            Self::VerticalCylinder { diameter_m, .. } => {
                Some(core::f64::consts::PI * 0.25 * diameter_m * diameter_m)
            }
            Self::Box {
                length_x_m,
                width_y_m,
                ..
            } => Some(length_x_m * width_y_m),
            Self::Generic { area_z_m2, .. } => Some(area_z_m2),
            _ => None,
        }
    }

    /// Full projected areas normal to NED x, y, z, m^2.
    pub fn full_areas_m2(&self) -> [f64; 3] {
        let s = self.submerged(self.height_m(), self.height_m());
        [s.area_x_m2, s.area_y_m2, s.area_z_m2]
    }

    /// Geometry of the submerged part at submergence `h_m` (clamped to
    /// `[0, height]`; a NaN submergence propagates as NaN so that a diverged
    /// simulation shows). Never panics, even on an unvalidated shape. `transition_m` (> 0, <= height) is the
    /// depth over which a flat bottom's vertical added mass and vertical drag
    /// area build up (smoothstep, see `docs/hydro.md`); it is ignored by the
    /// round-bottomed shapes, whose profiles follow from their geometry.
    pub fn submerged(&self, h_m: f64, transition_m: f64) -> Submerged {
        use core::f64::consts::PI;
        let height = self.height_m();
        let h = clamp_nan(h_m, 0.0, height);
        let total_v = self.volume_m3();
        match *self {
            Self::Sphere { diameter_m } => {
                let r = 0.5 * diameter_m;
                let v = PI / 3.0 * h * h * (3.0 * r - h);
                let waterplane = PI * h * (diameter_m - h);
                let a_z = if h <= r { waterplane } else { PI * r * r };
                let side = circle_segment_area(r, h);
                Submerged {
                    submergence_m: h,
                    volume_m3: v,
                    volume_fraction: v / total_v,
                    area_x_m2: side,
                    area_y_m2: side,
                    area_z_m2: a_z,
                    // f = V(h)/V = s^2 (3 - 2 s), s = h/d.
                    heave_profile: v / total_v,
                    heave_profile_slope_per_m: waterplane / total_v,
                }
            }
            Self::HorizontalCylinder {
                diameter_m,
                length_m,
            } => {
                let r = 0.5 * diameter_m;
                let seg = circle_segment_area(r, h);
                let chord = 2.0 * (h * (diameter_m - h)).max(0.0).sqrt();
                let width = if h <= r { chord } else { diameter_m };
                let disc = PI * r * r;
                Submerged {
                    submergence_m: h,
                    volume_m3: seg * length_m,
                    volume_fraction: seg / disc,
                    area_x_m2: seg,
                    area_y_m2: h * length_m,
                    area_z_m2: width * length_m,
                    heave_profile: seg / disc,
                    heave_profile_slope_per_m: chord / disc,
                }
            }
            Self::VerticalCylinder { diameter_m, .. } => {
                let bottom = PI * 0.25 * diameter_m * diameter_m;
                let (f, df) = smoothstep(h, transition_m);
                Submerged {
                    submergence_m: h,
                    volume_m3: bottom * h,
                    volume_fraction: h / height,
                    area_x_m2: diameter_m * h,
                    area_y_m2: diameter_m * h,
                    area_z_m2: bottom * f,
                    heave_profile: f,
                    heave_profile_slope_per_m: df,
                }
            }
            Self::Box {
                length_x_m,
                width_y_m,
                ..
            } => {
                let bottom = length_x_m * width_y_m;
                let (f, df) = smoothstep(h, transition_m);
                Submerged {
                    submergence_m: h,
                    volume_m3: bottom * h,
                    volume_fraction: h / height,
                    area_x_m2: width_y_m * h,
                    area_y_m2: length_x_m * h,
                    area_z_m2: bottom * f,
                    heave_profile: f,
                    heave_profile_slope_per_m: df,
                }
            }
            Self::Generic {
                volume_m3,
                area_x_m2,
                area_y_m2,
                area_z_m2,
                ..
            } => {
                let (f, df) = smoothstep(h, transition_m);
                let u = h / height;
                Submerged {
                    submergence_m: h,
                    volume_m3: volume_m3 * u,
                    volume_fraction: u,
                    area_x_m2: area_x_m2 * u,
                    area_y_m2: area_y_m2 * u,
                    area_z_m2: area_z_m2 * f,
                    heave_profile: f,
                    heave_profile_slope_per_m: df,
                }
            }
        }
    }
}

/// Area of the segment of a circle of radius `r_m` cut at depth `h_m` from
/// its lowest point (`0 <= h <= 2 r`), m^2:
/// `r^2 acos((r - h)/r) - (r - h) sqrt(h (2 r - h))`.
pub fn circle_segment_area(r_m: f64, h_m: f64) -> f64 {
    let c = ((r_m - h_m) / r_m).clamp(-1.0, 1.0);
    let s = (h_m * (2.0 * r_m - h_m)).max(0.0).sqrt();
    // acos(-1) = pi and acos(1) = 0 exactly: the whole circle (a payload
    // fully submerged, most of a lowering) and none need no library call.
    let angle = if c == -1.0 {
        core::f64::consts::PI
    } else if c == 1.0 {
        0.0
    } else {
        c.acos()
    };
    r_m * r_m * angle - (r_m - h_m) * s
}

/// C1 smoothstep `f = 3 u^2 - 2 u^3`, `u = h / l` clamped to [0, 1], and
/// `df/dh`.
fn smoothstep(h_m: f64, l_m: f64) -> (f64, f64) {
    let u = clamp_nan(h_m / l_m, 0.0, 1.0);
    (u * u * (3.0 - 2.0 * u), 6.0 * u * (1.0 - u) / l_m)
}

/// `x` clamped to `[lo, hi]`; NaN stays NaN; never panics (unlike
/// `f64::clamp` with NaN bounds).
fn clamp_nan(x: f64, lo: f64, hi: f64) -> f64 {
    if x < lo {
        lo
    } else if x > hi {
        hi
    } else {
        x
    }
}
