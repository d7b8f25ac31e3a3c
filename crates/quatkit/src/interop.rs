//! Optional interoperability, each behind a cargo feature of the same name (none is on by
//! default; the crate's only required dependency stays `multiversion`):
//!
//! - `serde`: [`Quat`] as `[x, y, z, w]`, [`Vec3`] as `[x, y, z]`, [`Mat3`] as its rows,
//!   [`EulerRot`] as scipy's notation (`"ZYX"`, `"zyx"`);
//! - `mint`: `From`/`Into` between [`Quat`], [`Vec3`], [`Mat3`] and `mint`'s `Quaternion`,
//!   `Vector3`, `RowMatrix3` and `ColumnMatrix3`;
//! - `approx`: `AbsDiffEq`, `RelativeEq` and `UlpsEq` for [`Quat`], [`Vec3`] and [`Mat3`]
//!   (component-wise; `q` and `-q` are different quaternions here, as in glam);
//! - `bytemuck`: `Zeroable` and `Pod` for [`Quat`], [`Vec3`] and [`Mat3`] of `f32`/`f64`
//!   (all `#[repr(C)]` with fields of one type, so without padding), for casting slices
//!   of them to and from `&[f32]`/`&[f64]` or bytes;
//! - `glam`: `From`/`Into` with `glam::{Quat, DQuat, Vec3, DVec3, Mat3, DMat3, EulerRot}`;
//! - `nalgebra`: `From`/`Into` with `nalgebra::{Quaternion, UnitQuaternion, Vector3,
//!   Matrix3, Rotation3}`.
//!
//! Storage orders: quatkit and glam store quaternions scalar-last (`[x, y, z, w]`), as does
//! nalgebra's `coords`; nalgebra's `Quaternion::new` takes `w` first. quatkit's matrices
//! are row-major (`m[row][col]`), glam's and nalgebra's column-major: the conversions keep
//! the *matrix* (entry `(r, c)` stays at `(r, c)`), not the memory layout.

#[allow(unused_imports)] // each feature uses some of them
use crate::{EulerRot, Mat3, Quat, Real, Vec3};

#[cfg(feature = "serde")]
mod serde_impls {
    use super::*;
    use serde::de::Error as _;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    impl<T: Real + Serialize> Serialize for Quat<T> {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            self.to_array().serialize(s)
        }
    }
    impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Quat<T> {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            <[T; 4]>::deserialize(d).map(Quat::from_array)
        }
    }
    impl<T: Real + Serialize> Serialize for Vec3<T> {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            self.to_array().serialize(s)
        }
    }
    impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Vec3<T> {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            <[T; 3]>::deserialize(d).map(Vec3::from_array)
        }
    }
    impl<T: Real + Serialize> Serialize for Mat3<T> {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            self.m.serialize(s)
        }
    }
    impl<'de, T: Real + Deserialize<'de>> Deserialize<'de> for Mat3<T> {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            <[[T; 3]; 3]>::deserialize(d).map(|m| Mat3 { m })
        }
    }
    impl Serialize for EulerRot {
        fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_str(self.name())
        }
    }
    impl<'de> Deserialize<'de> for EulerRot {
        fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
            let name = <&str>::deserialize(d)?;
            EulerRot::parse(name).map_err(|_| D::Error::custom(format_args!("invalid Euler sequence {name:?}")))
        }
    }
}

#[cfg(feature = "mint")]
mod mint_impls {
    use super::*;

    impl<T: Real> From<mint::Quaternion<T>> for Quat<T> {
        fn from(q: mint::Quaternion<T>) -> Self {
            Quat::from_xyzw(q.v.x, q.v.y, q.v.z, q.s)
        }
    }
    impl<T: Real> From<Quat<T>> for mint::Quaternion<T> {
        fn from(q: Quat<T>) -> Self {
            mint::Quaternion { v: mint::Vector3 { x: q.x, y: q.y, z: q.z }, s: q.w }
        }
    }
    impl<T: Real> From<mint::Vector3<T>> for Vec3<T> {
        fn from(v: mint::Vector3<T>) -> Self {
            Vec3::new(v.x, v.y, v.z)
        }
    }
    impl<T: Real> From<Vec3<T>> for mint::Vector3<T> {
        fn from(v: Vec3<T>) -> Self {
            mint::Vector3 { x: v.x, y: v.y, z: v.z }
        }
    }
    impl<T: Real> From<mint::RowMatrix3<T>> for Mat3<T> {
        fn from(m: mint::RowMatrix3<T>) -> Self {
            let r: [[T; 3]; 3] = m.into();
            Mat3 { m: r }
        }
    }
    impl<T: Real> From<Mat3<T>> for mint::RowMatrix3<T> {
        fn from(m: Mat3<T>) -> Self {
            m.m.into()
        }
    }
    impl<T: Real> From<mint::ColumnMatrix3<T>> for Mat3<T> {
        fn from(m: mint::ColumnMatrix3<T>) -> Self {
            let cols: [[T; 3]; 3] = m.into();
            Mat3 { m: core::array::from_fn(|r| core::array::from_fn(|c| cols[c][r])) }
        }
    }
    impl<T: Real> From<Mat3<T>> for mint::ColumnMatrix3<T> {
        fn from(m: Mat3<T>) -> Self {
            m.transpose().m.into()
        }
    }
}

#[cfg(feature = "approx")]
mod approx_impls {
    use super::*;
    use approx::{AbsDiffEq, RelativeEq, UlpsEq};

    macro_rules! approx_for {
        ($ty:ident, |$s:ident| $components:expr) => {
            impl<T: Real + AbsDiffEq<Epsilon = T>> AbsDiffEq for $ty<T> {
                type Epsilon = T;
                fn default_epsilon() -> T {
                    T::default_epsilon()
                }
                fn abs_diff_eq(&self, other: &Self, epsilon: T) -> bool {
                    let (a, b) = (
                        {
                            let $s = self;
                            $components
                        },
                        {
                            let $s = other;
                            $components
                        },
                    );
                    a.iter().zip(b.iter()).all(|(x, y)| x.abs_diff_eq(y, epsilon))
                }
            }
            impl<T: Real + RelativeEq<Epsilon = T>> RelativeEq for $ty<T> {
                fn default_max_relative() -> T {
                    T::default_max_relative()
                }
                fn relative_eq(&self, other: &Self, epsilon: T, max_relative: T) -> bool {
                    let (a, b) = (
                        {
                            let $s = self;
                            $components
                        },
                        {
                            let $s = other;
                            $components
                        },
                    );
                    a.iter().zip(b.iter()).all(|(x, y)| x.relative_eq(y, epsilon, max_relative))
                }
            }
            impl<T: Real + UlpsEq<Epsilon = T>> UlpsEq for $ty<T> {
                fn default_max_ulps() -> u32 {
                    T::default_max_ulps()
                }
                fn ulps_eq(&self, other: &Self, epsilon: T, max_ulps: u32) -> bool {
                    let (a, b) = (
                        {
                            let $s = self;
                            $components
                        },
                        {
                            let $s = other;
                            $components
                        },
                    );
                    a.iter().zip(b.iter()).all(|(x, y)| x.ulps_eq(y, epsilon, max_ulps))
                }
            }
        };
    }
    approx_for!(Quat, |q| q.to_array());
    approx_for!(Vec3, |v| v.to_array());
    approx_for!(Mat3, |m| m.to_row_major());
}

// `Zeroable` and `Pod` are unsafe traits: implementing them is a promise about the memory
// layout that no derive can make without an `unsafe impl` either (bytemuck's derive emits
// the same). The promise holds: each type is `#[repr(C)]` with fields of one type `T`
// (`f32` or `f64`, themselves `Pod`), so there is no padding, every bit pattern is a valid
// value, and all zeros is a value. The crate denies `unsafe_code`; it is allowed on these
// impls only.
#[cfg(feature = "bytemuck")]
#[allow(unsafe_code)]
mod bytemuck_impls {
    use super::*;
    use bytemuck::{Pod, Zeroable};

    // SAFETY: see the comment above the module: repr(C), fields of one Pod type, no padding.
    unsafe impl<T: Real + Zeroable> Zeroable for Quat<T> {}
    // SAFETY: as above.
    unsafe impl<T: Real + Pod> Pod for Quat<T> {}
    // SAFETY: as above.
    unsafe impl<T: Real + Zeroable> Zeroable for Vec3<T> {}
    // SAFETY: as above.
    unsafe impl<T: Real + Pod> Pod for Vec3<T> {}
    // SAFETY: as above (`[[T; 3]; 3]` has no padding either).
    unsafe impl<T: Real + Zeroable> Zeroable for Mat3<T> {}
    // SAFETY: as above.
    unsafe impl<T: Real + Pod> Pod for Mat3<T> {}
}

#[cfg(feature = "glam")]
mod glam_impls {
    use super::*;

    macro_rules! glam_for {
        ($t:ty, $q:ty, $v:ty, $m:ty) => {
            impl From<$q> for Quat<$t> {
                fn from(q: $q) -> Self {
                    Quat::from_xyzw(q.x, q.y, q.z, q.w)
                }
            }
            impl From<Quat<$t>> for $q {
                fn from(q: Quat<$t>) -> Self {
                    <$q>::from_xyzw(q.x, q.y, q.z, q.w)
                }
            }
            impl From<$v> for Vec3<$t> {
                fn from(v: $v) -> Self {
                    Vec3::new(v.x, v.y, v.z)
                }
            }
            impl From<Vec3<$t>> for $v {
                fn from(v: Vec3<$t>) -> Self {
                    <$v>::new(v.x, v.y, v.z)
                }
            }
            impl From<$m> for Mat3<$t> {
                fn from(m: $m) -> Self {
                    // glam's to_cols_array_2d is column-major: cols[c][r]
                    let cols = m.to_cols_array_2d();
                    Mat3 { m: core::array::from_fn(|r| core::array::from_fn(|c| cols[c][r])) }
                }
            }
            impl From<Mat3<$t>> for $m {
                fn from(m: Mat3<$t>) -> Self {
                    <$m>::from_cols_array_2d(&m.transpose().m)
                }
            }
        };
    }
    glam_for!(f32, glam::Quat, glam::Vec3, glam::Mat3);
    glam_for!(f64, glam::DQuat, glam::DVec3, glam::DMat3);

    macro_rules! euler_pairs {
        ($($v:ident),*) => {
            impl From<EulerRot> for glam::EulerRot {
                fn from(e: EulerRot) -> Self {
                    match e { $(EulerRot::$v => glam::EulerRot::$v),* }
                }
            }
            impl From<glam::EulerRot> for EulerRot {
                fn from(e: glam::EulerRot) -> Self {
                    match e { $(glam::EulerRot::$v => EulerRot::$v),* }
                }
            }
        };
    }
    euler_pairs!(
        XYX, XYZ, XZX, XZY, YXY, YXZ, YZX, YZY, ZXY, ZXZ, ZYX, ZYZ, XYXEx, XYZEx, XZXEx, XZYEx, YXYEx, YXZEx, YZXEx,
        YZYEx, ZXYEx, ZXZEx, ZYXEx, ZYZEx
    );
}

#[cfg(feature = "nalgebra")]
mod nalgebra_impls {
    use super::*;
    use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

    macro_rules! nalgebra_for {
        ($t:ty) => {
            impl From<Quaternion<$t>> for Quat<$t> {
                fn from(q: Quaternion<$t>) -> Self {
                    Quat::from_xyzw(q.i, q.j, q.k, q.w)
                }
            }
            impl From<Quat<$t>> for Quaternion<$t> {
                fn from(q: Quat<$t>) -> Self {
                    Quaternion::new(q.w, q.x, q.y, q.z)
                }
            }
            impl From<UnitQuaternion<$t>> for Quat<$t> {
                fn from(q: UnitQuaternion<$t>) -> Self {
                    q.into_inner().into()
                }
            }
            /// Normalizes (a zero quaternion gives NaN components, as `UnitQuaternion::new_normalize`).
            impl From<Quat<$t>> for UnitQuaternion<$t> {
                fn from(q: Quat<$t>) -> Self {
                    UnitQuaternion::new_normalize(q.into())
                }
            }
            impl From<Vector3<$t>> for Vec3<$t> {
                fn from(v: Vector3<$t>) -> Self {
                    Vec3::new(v.x, v.y, v.z)
                }
            }
            impl From<Vec3<$t>> for Vector3<$t> {
                fn from(v: Vec3<$t>) -> Self {
                    Vector3::new(v.x, v.y, v.z)
                }
            }
            impl From<Matrix3<$t>> for Mat3<$t> {
                fn from(m: Matrix3<$t>) -> Self {
                    Mat3 { m: core::array::from_fn(|r| core::array::from_fn(|c| m[(r, c)])) }
                }
            }
            impl From<Mat3<$t>> for Matrix3<$t> {
                fn from(m: Mat3<$t>) -> Self {
                    Matrix3::from_fn(|r, c| m.m[r][c])
                }
            }
            impl From<Rotation3<$t>> for Mat3<$t> {
                fn from(r: Rotation3<$t>) -> Self {
                    r.into_inner().into()
                }
            }
        };
    }
    nalgebra_for!(f32);
    nalgebra_for!(f64);
}
