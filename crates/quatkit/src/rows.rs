//! Row helpers shared by the batch kernels and the curve evaluator: a neutral module (it
//! uses only the error type), so that `spline` need not call into `batch`.
//!
//! This file provides `check_out` (the output slice's length) and `finite_row` (the
//! finiteness contract of every row of results).

use crate::error::{Error, Result};

/// Checks that `out` holds exactly `n` elements of `width` scalars.
#[inline]
pub(crate) fn check_out(out: usize, n: usize, width: usize) -> Result<()> {
    if out == n * width {
        Ok(())
    } else {
        Err(Error::Length { what: "out", expected: n * width, got: out })
    }
}

/// The contract of every kernel: finite inputs give a finite row of results, or the call
/// fails, with `NonFinite` when an input of that row was NaN/inf, else `Overflow` (finite inputs
/// whose result leaves the floating-point range). One compare per output value, on data
/// still in registers, so the check costs next to nothing in the streaming kernels.
#[inline(always)]
pub(crate) fn finite_row<T: crate::real::Real>(i: usize, inputs: &[&[T]], y: &[T]) -> Result<()> {
    let inputs_finite = inputs.iter().all(|x| x.iter().all(|v| v.is_finite()));
    if inputs_finite && y.iter().all(|v| v.is_finite()) {
        return Ok(());
    }
    if !inputs_finite {
        Err(Error::NonFinite { what: "input", index: Some(i) })
    } else {
        Err(Error::Overflow { what: "kernel", index: Some(i) })
    }
}
