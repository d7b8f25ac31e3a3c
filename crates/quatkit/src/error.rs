//! Errors returned by the fallible (`try_`) constructors and by every batch kernel.
//!
//! This file provides [`Error`], one enum for the whole crate. Batch kernels report the
//! element index of the first offending input, so that the Python layer can say where in an
//! N-D batch the problem is. Nothing in this crate panics on bad data; it returns one of
//! these instead.

use core::fmt;

/// What went wrong, and for batches, at which element.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// A slice length is not the one the operation needs.
    Length {
        /// Which argument.
        what: &'static str,
        /// Length required (in scalars).
        expected: usize,
        /// Length given.
        got: usize,
    },
    /// Two batch operands have element counts that cannot be paired (neither equal nor 1).
    Broadcast {
        /// Element count of the first operand.
        left: usize,
        /// Element count of the second operand.
        right: usize,
    },
    /// A NaN or infinity in an input.
    NonFinite {
        /// Which argument.
        what: &'static str,
        /// Element index in the batch.
        index: usize,
    },
    /// A quaternion (or vector) of zero norm where a direction or rotation is needed.
    ZeroNorm {
        /// Which argument.
        what: &'static str,
        /// Element index in the batch.
        index: usize,
    },
    /// A matrix with `det <= 0` where a rotation matrix is needed.
    NonPositiveDeterminant {
        /// Element index in the batch.
        index: usize,
    },
    /// Antiparallel unit vectors where the arc between them is not unique.
    Antiparallel {
        /// Element index in the batch.
        index: usize,
    },
    /// Finite inputs whose result does not fit the floating-point range (an intermediate or
    /// the result overflowed or underflowed to a non-finite value).
    Overflow {
        /// Which operation.
        what: &'static str,
        /// Element index in the batch.
        index: usize,
    },
    /// An argument outside its domain (message says which and why).
    Domain {
        /// Human-readable description.
        message: &'static str,
        /// Element index in the batch.
        index: usize,
    },
}

impl Error {
    /// The element index the error refers to, if any.
    #[must_use]
    pub fn index(&self) -> Option<usize> {
        match self {
            Error::NonFinite { index, .. }
            | Error::ZeroNorm { index, .. }
            | Error::NonPositiveDeterminant { index }
            | Error::Antiparallel { index }
            | Error::Overflow { index, .. }
            | Error::Domain { index, .. } => Some(*index),
            Error::Length { .. } | Error::Broadcast { .. } => None,
        }
    }

    /// The same error at a different element index (kernels that work on one element and
    /// are called in a loop use this to report the batch position).
    #[must_use]
    pub fn at(self, i: usize) -> Self {
        match self {
            Error::NonFinite { what, .. } => Error::NonFinite { what, index: i },
            Error::ZeroNorm { what, .. } => Error::ZeroNorm { what, index: i },
            Error::NonPositiveDeterminant { .. } => Error::NonPositiveDeterminant { index: i },
            Error::Antiparallel { .. } => Error::Antiparallel { index: i },
            Error::Domain { message, .. } => Error::Domain { message, index: i },
            Error::Overflow { what, .. } => Error::Overflow { what, index: i },
            other => other,
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Length { what, expected, got } => {
                write!(f, "`{what}` has length {got}, expected {expected}")
            }
            Error::Broadcast { left, right } => {
                write!(f, "cannot pair {left} elements with {right} elements")
            }
            Error::NonFinite { what, index } => {
                write!(f, "non-finite value (NaN or inf) in `{what}` at index {index}")
            }
            Error::ZeroNorm { what, index } => {
                write!(f, "zero norm in `{what}` at index {index}")
            }
            Error::NonPositiveDeterminant { index } => {
                write!(f, "non-positive determinant (left-handed or null coordinate frame) in matrix at index {index}")
            }
            Error::Antiparallel { index } => {
                write!(f, "antiparallel vectors at index {index}: the arc between them is not unique")
            }
            Error::Overflow { what, index } => {
                write!(f, "the result of `{what}` is outside the floating-point range at index {index}")
            }
            Error::Domain { message, index } => write!(f, "{message} at index {index}"),
        }
    }
}

impl std::error::Error for Error {}

/// Result alias used throughout the crate.
pub type Result<T> = core::result::Result<T, Error>;
