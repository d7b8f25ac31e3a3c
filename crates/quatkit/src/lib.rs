//! # quatkit
//!
//! Quaternions, rotations and rotation interpolation, in pure Rust (one dependency,
//! `multiversion`, which compiles the SIMD kernels for AVX-512, AVX2 and the baseline;
//! [`simd`] picks one at run time).
//! The core of the `quatkit` Python package, usable on its own.
//!
//! ## Conventions (stated once, used everywhere)
//!
//! - Storage is scalar-last: [`Quat`] is `#[repr(C)]` `[x, y, z, w]` (as scipy, glam,
//!   Eigen's storage, glTF and ROS). `from_wxyz` / `to_wxyz` convert at the edges.
//! - Hamilton product (`i·j = k`); unit quaternions act as active rotations of column
//!   vectors in right-handed frames: `q.mul_vec3(v)` is `q·(v, 0)·q⁻¹`.
//! - Composition: `q1 * q0` applies `q0` first, then `q1`.
//! - Angles are radians. Matrices are row-major (`m[row][col]`, numpy's C order); the
//!   OpenGL column-major layout is a separately named export.
//! - Every type is generic over [`Real`] (`f32` or `f64`).
//! - Angles are computed with `atan2` forms, never `acos` of a dot product, so small angles
//!   keep full relative precision.
//!
//! ## Map
//!
//! - [`Quat`] (`quat/`): construction, conversion, algebra, operators, interpolation;
//! - [`DualQuat`]: dual quaternions and rigid motions (screws, exp coordinates, sclerp);
//! - [`euler`]: Euler and Davenport angles ([`EulerRot`]);
//! - [`Rotation2`]: 2D rotations as unit complex numbers;
//! - [`slerp_nd`]: slerp of unit vectors of any dimension;
//! - [`batch`]: kernels over slices, the entry points of the Python bindings;
//! - [`slices`]: the element slices batch kernels take besides flat ones (`&[Quat<T>]`, ...),
//!   used by [`batch::typed`];
//! - [`parallel`]: how many threads they use ([`parallel::Parallelism`]: single, a number, or
//!   automatic), for the process or for one call;
//! - [`simd`]: the SIMD level the lane kernels run at (AVX-512, AVX2, baseline) and the
//!   `QUATKIT_SIMD` variable that lowers it;
//! - [`eigen`]: the symmetric 4×4 eigensolver behind nearest rotations, means and alignment;
//! - [`spline`]: keyframe interpolation on the 3-sphere (slerp, Bézier, Catmull-Rom, squad,
//!   Kochanek-Bartels, Hermite, cumulative B-splines, C2 splines, glTF samplers);
//! - [`polar`], [`affine`]: polar decomposition and the decomposition of affine matrices
//!   for animation (Shoemake & Duff 1992);
//! - [`interop`]: optional `serde`, `mint`, `approx`, `bytemuck`, `glam` and `nalgebra`
//!   support, one cargo feature each;
//! - [`internal`]: entry points for the Python bindings and the crate's tests (unstable);
//! - [`jet`]: second-order automatic differentiation, which gives every spline its exact
//!   angular velocity and acceleration.
//!
//! ```
//! use quatkit::{Quat, Vec3};
//! let q0 = Quat::from_axis_angle(Vec3::Z, std::f64::consts::FRAC_PI_2);
//! let q1 = Quat::from_axis_angle(Vec3::X, std::f64::consts::FRAC_PI_2);
//! // q1 * q0: first about z, then about x
//! let v = (q1 * q0).mul_vec3(Vec3::X);
//! assert!((v - Vec3::Z).length() < 1e-15);
//! ```

// Every fallible or panicking public function says when (`# Errors` / `# Panics`).
#![warn(clippy::missing_errors_doc, clippy::missing_panics_doc)]

pub mod affine;
pub mod batch;
mod dual_quat;
pub mod eigen;
pub mod error;
pub mod euler;
pub mod internal;
pub mod interop;
pub mod jet;
pub(crate) mod lanes;
mod mat3;
pub mod parallel;
pub mod polar;
mod quat;
pub mod real;
mod rotation2;
mod rows;
pub mod simd;
pub mod slices;
mod sphere;
pub mod spline;
mod vec3;

pub use dual_quat::{DualQuat, Screw};
pub use error::{Error, Result};
pub use euler::{EulerRot, EulerSeq};
pub use mat3::{Mat3, Mat4};
pub use quat::Quat;
pub use real::Real;
pub use rotation2::Rotation2;
pub use sphere::slerp_nd;
pub use vec3::Vec3;

/// The crate README's example, compiled and run as a doctest (`cargo test --doc`).
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
