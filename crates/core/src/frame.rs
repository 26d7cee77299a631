//! Reference frames as types, after sguaba: a [`Vec3<Ned>`] cannot be added
//! to a [`Vec3<Body>`] by mistake.
//!
//! * [`Ned`]: North-East-Down, x north, y east, z down, origin at the still
//!   water level above the vessel's mean position; taken as inertial.
//! * [`Body`]: vessel-fixed, x forward (bow), y starboard, z down (keel),
//!   origin at the vessel's reference point (the RAO reference point).
//!
//! The rotation BODY -> NED is `R = Rz(psi) Ry(theta) Rx(phi)` (Fossen 2011,
//! eq. 2.18). The thesis's eq. 3.5 mislabels the elementary rotations as
//! R_z and prints sin(phi) for sin(psi) in R_z,psi; its product eq. 3.6 is
//! right and is what [`Rotation::from_euler_zyx`] implements.

use core::fmt::Debug;
use core::marker::PhantomData;
use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

use nalgebra::{Matrix3, Vector3};

/// A reference frame marker.
pub trait Frame: Copy + Clone + Debug + Default + PartialEq + 'static {
    /// Short name used in messages and output columns.
    const NAME: &'static str;
}

/// North-East-Down, inertial (x north, y east, z down; z = 0 at still water).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ned;
impl Frame for Ned {
    const NAME: &'static str = "ned";
}

/// Vessel BODY frame (x forward, y starboard, z down).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Body;
impl Frame for Body {
    const NAME: &'static str = "body";
}

/// A 3-vector whose components are expressed in frame `F`.
///
/// The unit is the caller's (m, m/s, rad/s, N ...): name it in the binding.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vec3<F: Frame> {
    /// Components `[x, y, z]` in frame `F`.
    pub v: Vector3<f64>,
    _frame: PhantomData<F>,
}

impl<F: Frame> Default for Vec3<F> {
    fn default() -> Self {
        Self::zeros()
    }
}

impl<F: Frame> Vec3<F> {
    /// From components in frame `F`.
    pub const fn new(x: f64, y: f64, z: f64) -> Self {
        Self {
            v: Vector3::new(x, y, z),
            _frame: PhantomData,
        }
    }
    /// The zero vector.
    pub const fn zeros() -> Self {
        Self::new(0.0, 0.0, 0.0)
    }
    /// Wraps an nalgebra vector known to be in frame `F`.
    pub const fn from_vector(v: Vector3<f64>) -> Self {
        Self {
            v,
            _frame: PhantomData,
        }
    }
    /// x component.
    pub fn x(&self) -> f64 {
        self.v.x
    }
    /// y component.
    pub fn y(&self) -> f64 {
        self.v.y
    }
    /// z component (down in both NED and BODY).
    pub fn z(&self) -> f64 {
        self.v.z
    }
    /// Euclidean norm.
    pub fn norm(&self) -> f64 {
        self.v.norm()
    }
    /// Dot product.
    pub fn dot(&self, other: &Self) -> f64 {
        self.v.dot(&other.v)
    }
    /// Cross product (both in `F`).
    pub fn cross(&self, other: &Self) -> Self {
        Self::from_vector(self.v.cross(&other.v))
    }
}

impl<F: Frame> Add for Vec3<F> {
    type Output = Self;
    fn add(self, rhs: Self) -> Self {
        Self::from_vector(self.v + rhs.v)
    }
}
impl<F: Frame> Sub for Vec3<F> {
    type Output = Self;
    fn sub(self, rhs: Self) -> Self {
        Self::from_vector(self.v - rhs.v)
    }
}
impl<F: Frame> AddAssign for Vec3<F> {
    fn add_assign(&mut self, rhs: Self) {
        self.v += rhs.v;
    }
}
impl<F: Frame> SubAssign for Vec3<F> {
    fn sub_assign(&mut self, rhs: Self) {
        self.v -= rhs.v;
    }
}
impl<F: Frame> Neg for Vec3<F> {
    type Output = Self;
    fn neg(self) -> Self {
        Self::from_vector(-self.v)
    }
}
impl<F: Frame> Mul<f64> for Vec3<F> {
    type Output = Self;
    fn mul(self, rhs: f64) -> Self {
        Self::from_vector(self.v * rhs)
    }
}
impl<F: Frame> Mul<Vec3<F>> for f64 {
    type Output = Vec3<F>;
    fn mul(self, rhs: Vec3<F>) -> Vec3<F> {
        rhs * self
    }
}

/// A rotation taking components in frame `A` to components in frame `B`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rotation<A: Frame, B: Frame> {
    /// The orthonormal matrix `R` with `v_B = R v_A`.
    pub m: Matrix3<f64>,
    _frames: PhantomData<(A, B)>,
}

impl<A: Frame, B: Frame> Rotation<A, B> {
    /// Wraps a matrix known to be orthonormal.
    pub const fn from_matrix_unchecked(m: Matrix3<f64>) -> Self {
        Self {
            m,
            _frames: PhantomData,
        }
    }
    /// The identity (frames aligned).
    pub fn identity() -> Self {
        Self::from_matrix_unchecked(Matrix3::identity())
    }
    /// Applies the rotation: components in `A` -> components in `B`.
    pub fn apply(&self, v: Vec3<A>) -> Vec3<B> {
        Vec3::from_vector(self.m * v.v)
    }
    /// The inverse rotation (its transpose).
    pub fn inverse(&self) -> Rotation<B, A> {
        Rotation::from_matrix_unchecked(self.m.transpose())
    }
}

impl<A: Frame, B: Frame> Default for Rotation<A, B> {
    /// The identity.
    fn default() -> Self {
        Self::identity()
    }
}

impl Rotation<Body, Ned> {
    /// `R = Rz(psi) Ry(theta) Rx(phi)`: BODY -> NED from the zyx Euler angles
    /// roll `phi_rad`, pitch `theta_rad`, yaw `psi_rad` (Fossen eq. 2.18,
    /// thesis eq. 3.6).
    pub fn from_euler_zyx(phi_rad: f64, theta_rad: f64, psi_rad: f64) -> Self {
        let (sphi, cphi) = phi_rad.sin_cos();
        let (sth, cth) = theta_rad.sin_cos();
        let (spsi, cpsi) = psi_rad.sin_cos();
        #[rustfmt::skip]
        let m = Matrix3::new(
            cpsi * cth, -spsi * cphi + cpsi * sth * sphi,  spsi * sphi + cpsi * cphi * sth,
            spsi * cth,  cpsi * cphi + sphi * sth * spsi, -cpsi * sphi + sth * spsi * cphi,
            -sth,        cth * sphi,                       cth * cphi,
        );
        Self::from_matrix_unchecked(m)
    }
}

/// Elementary rotation about x by `phi_rad` (R_x,phi of thesis eq. 3.5).
pub fn rot_x(phi_rad: f64) -> Matrix3<f64> {
    let (s, c) = phi_rad.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

/// Elementary rotation about y by `theta_rad` (R_y,theta of eq. 3.5).
pub fn rot_y(theta_rad: f64) -> Matrix3<f64> {
    let (s, c) = theta_rad.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Elementary rotation about z by `psi_rad` (R_z,psi of eq. 3.5, with the
/// (2,1) entry sin(psi), not the printed sin(phi)).
pub fn rot_z(psi_rad: f64) -> Matrix3<f64> {
    let (s, c) = psi_rad.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// Skew-symmetric matrix `S(a)` with `S(a) b = a x b` (Fossen eq. 2.10).
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn product_of_elementary_rotations() {
        let (phi, th, psi) = (0.3, -0.2, 1.1);
        let r = Rotation::from_euler_zyx(phi, th, psi);
        let p = rot_z(psi) * rot_y(th) * rot_x(phi);
        assert_relative_eq!(r.m, p, epsilon = 1e-15);
        assert_relative_eq!(r.m * r.m.transpose(), Matrix3::identity(), epsilon = 1e-15);
        assert_relative_eq!(r.m.determinant(), 1.0, epsilon = 1e-15);
    }

    #[test]
    fn small_roll_lifts_starboard_point() {
        // Positive roll (starboard down) moves a starboard point down (+z NED).
        let r = Rotation::from_euler_zyx(0.01, 0.0, 0.0);
        let p = r.apply(Vec3::<Body>::new(0.0, 20.0, 0.0));
        assert_relative_eq!(p.z(), 20.0 * 0.01_f64.sin(), epsilon = 1e-12);
    }

    #[test]
    fn skew_is_cross_product() {
        let a = Vector3::new(1.0, -2.0, 0.5);
        let b = Vector3::new(0.3, 0.7, -4.0);
        assert_relative_eq!(skew(&a) * b, a.cross(&b), epsilon = 1e-15);
    }
}
