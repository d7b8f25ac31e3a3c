//! Angular velocity and acceleration of a unit-quaternion curve from its derivatives.
//!
//! With `q̇ = dq/dt` and `q̈`: the world-frame (fixed axes) angular velocity is
//! `ω = 2·vec(q̇·q*)` and the body-frame one `ω_b = 2·vec(q*·q̇)`; differentiating once more
//! (the term `q̇·q̇*` is real and drops out) gives `α = 2·vec(q̈·q*)`, `α_b = 2·vec(q*·q̈)`.
//! The curve's `q`, `q̇`, `q̈` come from evaluating it on [`Jet`] numbers.

use crate::jet::Jet;
use crate::quat::Quat;
use crate::real::Real;
use crate::vec3::Vec3;

/// The frame angular velocity and acceleration are expressed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Frame {
    /// The fixed (world) frame: `ω = 2·vec(q̇·q*)`.
    World,
    /// The rotating (body) frame: `ω_b = 2·vec(q*·q̇)` = `q* ω q`.
    Body,
}

/// Splits a quaternion of jets into `(q, q̇, q̈)`.
#[inline]
pub fn split<T: Real>(q: Quat<Jet<T>>) -> (Quat<T>, Quat<T>, Quat<T>) {
    (
        Quat::from_xyzw(q.x.v, q.y.v, q.z.v, q.w.v),
        Quat::from_xyzw(q.x.d, q.y.d, q.z.d, q.w.d),
        Quat::from_xyzw(q.x.dd, q.y.dd, q.z.dd, q.w.dd),
    )
}

/// Angular velocity (order 1) or acceleration (order 2) from a curve point evaluated on jets.
#[inline]
pub fn angular<T: Real>(q: Quat<Jet<T>>, order: u8, frame: Frame) -> Vec3<T> {
    let (q, q1, q2) = split(q);
    let d = if order == 1 { q1 } else { q2 };
    let p = match frame {
        Frame::World => d * q.conjugate(),
        Frame::Body => q.conjugate() * d,
    };
    p.vector() * T::TWO
}
