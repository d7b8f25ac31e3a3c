//! The sealed [`Real`] trait: the floating-point scalar every quatkit type is generic over.
//!
//! This file provides:
//! - [`Real`], implemented for `f32` and `f64` only (sealed), with the constants and
//!   elementary functions the quaternion code needs;
//! - [`sinc`] and the small-angle series helpers that keep `exp`, `ln`, rotation vectors and
//!   slerp accurate near zero without thresholds that cost digits.
//!
//! Why our own trait rather than `num-traits::Float`: the set of operations is small, the
//! trait must stay sealed so that SIMD kernels can specialise on the two concrete types, and
//! a math-traits dependency would buy nothing (the crate's one dependency is multiversion).

use core::fmt::{Debug, Display};
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};

pub(crate) mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A floating-point scalar: `f32` or `f64`.
///
/// The trait is sealed; it exists so that every type and kernel is written once.
pub trait Real:
    sealed::Sealed
    + Copy
    + Clone
    + Debug
    + Display
    + Default
    + PartialEq
    + PartialOrd
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + DivAssign
{
    /// 0
    const ZERO: Self;
    /// 1
    const ONE: Self;
    /// 2
    const TWO: Self;
    /// 1/2
    const HALF: Self;
    /// π
    const PI: Self;
    /// π/2
    const FRAC_PI_2: Self;
    /// Machine epsilon.
    const EPSILON: Self;
    /// Positive infinity.
    const INFINITY: Self;
    /// Quiet NaN.
    const NAN: Self;
    /// Name of the type, for messages.
    const NAME: &'static str;

    /// Conversion from `f64` (rounding to nearest for `f32`).
    fn from_f64(v: f64) -> Self;
    /// Widening conversion to `f64`.
    fn to_f64(self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
    /// Sine and cosine together.
    fn sin_cos(self) -> (Self, Self);
    /// Four-quadrant arctangent of `self / x`.
    fn atan2(self, x: Self) -> Self;
    /// Arcsine.
    fn asin(self) -> Self;
    /// Natural exponential.
    fn exp(self) -> Self;
    /// Natural logarithm.
    fn ln(self) -> Self;
    /// `ln(1 + self)`, accurate near zero.
    fn ln_1p(self) -> Self;
    /// `self` raised to a real power.
    fn powf(self, p: Self) -> Self;
    /// Largest integer not above `self`.
    fn floor(self) -> Self;
    /// Absolute value.
    fn abs(self) -> Self;
    /// `sqrt(self² + other²)` without undue overflow.
    fn hypot(self, other: Self) -> Self;
    /// `true` unless NaN or infinite.
    fn is_finite(self) -> bool;
    /// `true` for NaN.
    fn is_nan(self) -> bool;
    /// `|self|` with the sign of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// Larger of two values (NaN-ignoring as in `f64::max`).
    fn max(self, other: Self) -> Self;
    /// Smaller of two values.
    fn min(self, other: Self) -> Self;
    /// `true` if the sign bit is set (so `-0.0` is negative).
    fn is_sign_negative(self) -> bool;
    /// Smallest positive normal value.
    const MIN_POSITIVE: Self;
}

macro_rules! impl_real {
    ($t:ident) => {
        impl Real for $t {
            const ZERO: Self = 0.0;
            const ONE: Self = 1.0;
            const TWO: Self = 2.0;
            const HALF: Self = 0.5;
            const PI: Self = core::$t::consts::PI;
            const FRAC_PI_2: Self = core::$t::consts::FRAC_PI_2;
            const EPSILON: Self = $t::EPSILON;
            const INFINITY: Self = $t::INFINITY;
            const NAN: Self = $t::NAN;
            const NAME: &'static str = stringify!($t);
            const MIN_POSITIVE: Self = $t::MIN_POSITIVE;

            #[inline(always)]
            fn from_f64(v: f64) -> Self {
                v as $t
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $t::sqrt(self)
            }
            #[inline(always)]
            fn sin(self) -> Self {
                $t::sin(self)
            }
            #[inline(always)]
            fn cos(self) -> Self {
                $t::cos(self)
            }
            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                $t::sin_cos(self)
            }
            #[inline(always)]
            fn atan2(self, x: Self) -> Self {
                $t::atan2(self, x)
            }
            #[inline(always)]
            fn asin(self) -> Self {
                $t::asin(self)
            }
            #[inline(always)]
            fn exp(self) -> Self {
                $t::exp(self)
            }
            #[inline(always)]
            fn ln(self) -> Self {
                $t::ln(self)
            }
            #[inline(always)]
            fn ln_1p(self) -> Self {
                $t::ln_1p(self)
            }
            #[inline(always)]
            fn powf(self, p: Self) -> Self {
                $t::powf(self, p)
            }
            #[inline(always)]
            fn floor(self) -> Self {
                $t::floor(self)
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $t::abs(self)
            }
            #[inline(always)]
            fn hypot(self, other: Self) -> Self {
                $t::hypot(self, other)
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                $t::is_finite(self)
            }
            #[inline(always)]
            fn is_nan(self) -> bool {
                $t::is_nan(self)
            }
            #[inline(always)]
            fn copysign(self, sign: Self) -> Self {
                $t::copysign(self, sign)
            }
            #[inline(always)]
            fn max(self, other: Self) -> Self {
                $t::max(self, other)
            }
            #[inline(always)]
            fn min(self, other: Self) -> Self {
                $t::min(self, other)
            }
            #[inline(always)]
            fn is_sign_negative(self) -> bool {
                $t::is_sign_negative(self)
            }
        }
    };
}
impl_real!(f32);
impl_real!(f64);

/// `sqrt(sum of squares)` given that sum: the plain square root when the sum is a normal
/// finite number (the common case, a few cycles), otherwise `slow()` (hypot-based: exact
/// for components that would underflow or overflow when squared).
#[inline(always)]
pub(crate) fn norm_from_squares<T: Real>(sum_sq: T, slow: impl FnOnce() -> T) -> T {
    if sum_sq >= T::MIN_POSITIVE && sum_sq.is_finite() {
        sum_sq.sqrt()
    } else {
        slow()
    }
}

/// The binary exponent `e` of a finite positive `x` (`2^e ≤ x < 2^(e+1)`), subnormals
/// included.
pub(crate) fn exponent_of<T: Real>(x: T) -> i32 {
    let x = x.to_f64(); // exact for f32 and f64
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // subnormal: the leading one of the mantissa gives the exponent
        let mantissa = bits & ((1u64 << 52) - 1);
        -1011 - mantissa.leading_zeros() as i32
    } else {
        biased - 1023
    }
}

/// `x·2^e`, exact whenever the result is a normal number (the factor is applied in steps that
/// each stay in `T`'s normal range: 2^1074 does not fit in one f64).
pub(crate) fn mul_pow2<T: Real>(x: T, e: i32) -> T {
    let lim = -exponent_of(T::MIN_POSITIVE); // 1022 for f64, 126 for f32
    let pow2 = |k: i32| T::from_f64(f64::from_bits(((k + 1023) as u64) << 52));
    let (mut x, mut e) = (x, e);
    while e > lim {
        x *= pow2(lim);
        e -= lim;
    }
    while e < -lim {
        x *= pow2(-lim);
        e += lim;
    }
    x * pow2(e)
}

/// `sin(x)/x`, exactly 1 at 0, accurate to an ulp or so everywhere.
///
/// Below `x² < eps` the series `1 - x²/6` is already exact in the working precision; above,
/// the division is well conditioned. No threshold trades accuracy for speed.
///
/// ```
/// assert_eq!(quatkit::real::sinc(0.0f64), 1.0);
/// assert!((quatkit::real::sinc(1e-3f64) - (1e-3f64).sin() / 1e-3).abs() < 1e-16);
/// ```
#[inline]
#[must_use]
pub fn sinc<T: Real>(x: T) -> T {
    let x2 = x * x;
    if x2 < T::EPSILON {
        T::ONE - x2 / T::from_f64(6.0)
    } else {
        x.sin() / x
    }
}

/// `(cos x, sin(x)/x)` from `x²`.
///
/// Both are even, smooth functions of `x²`; computing them from `x²` (a Taylor series below
/// `x² = 1e-2`, where seven terms reach full double precision) avoids the square root, whose
/// derivative is infinite at 0. That matters when the caller differentiates through it (the
/// [`crate::jet::Jet`] numbers used for angular velocity), e.g. `exp` of a vector that
/// passes through zero.
#[inline]
#[must_use]
pub fn cos_sinc_from_sq<T: Real>(x2: T) -> (T, T) {
    if x2 < T::from_f64(1e-2) {
        // cos x = Σ (-x²)^k/(2k)!, sinc x = Σ (-x²)^k/(2k+1)!, Horner from k = 7 down; by
        // reciprocals of the constants, not divisions (a chain of 16 dependent divisions was
        // most of the cost of a rotation vector's quaternion)
        let (mut c, mut s) = (T::ZERO, T::ZERO);
        for k in (0..=7).rev() {
            let k2 = (2 * k) as f64;
            c = T::ONE - x2 * c * T::from_f64(1.0 / ((k2 + 1.0) * (k2 + 2.0)));
            s = T::ONE - x2 * s * T::from_f64(1.0 / ((k2 + 2.0) * (k2 + 3.0)));
        }
        (c, s)
    } else {
        let x = x2.sqrt();
        let (sn, cs) = x.sin_cos();
        (cs, sn / x)
    }
}

/// `atan2(s, w)/s` from `s²` (with `s ≥ 0`): the factor that turns the vector part of a
/// quaternion into that of its logarithm.
///
/// For `s² < 1e-2·w²` and `w > 0` a series in `x² = s²/w²`
/// (`atan(x)/x = 1 − x²/3 + x⁴/5 − …`, ten terms) keeps it exact and smooth at `s = 0`, so
/// that derivatives taken through it (jets) are right at the identity.
#[inline]
#[must_use]
pub fn atan_ratio_from_sq<T: Real>(s2: T, w: T) -> T {
    if w > T::ZERO && s2 < T::from_f64(1e-2) * w * w {
        let x2 = s2 / (w * w);
        let mut acc = T::ZERO;
        for k in (0..10).rev() {
            let sign = if k % 2 == 0 { T::ONE } else { -T::ONE };
            acc = acc * x2 + sign * T::from_f64(1.0 / (2 * k + 1) as f64);
        }
        acc / w
    } else {
        let s = s2.sqrt();
        s.atan2(w) / s
    }
}

/// Angle in `[-π, π)`: `x` wrapped the way scipy wraps Euler angles, `(x + π) mod 2π − π`.
#[inline]
#[must_use]
pub fn wrap_angle<T: Real>(x: T) -> T {
    let two_pi = T::TWO * T::PI;
    // Values already in range are returned untouched (numpy's `(x + π) % 2π − π` would
    // round them); only out-of-range values pay for the reduction.
    if x >= -T::PI && x < T::PI {
        return x;
    }
    let mut y = x + T::PI;
    y -= (y / two_pi).floor() * two_pi;
    if y >= two_pi {
        y -= two_pi;
    }
    y - T::PI
}
