//! Bindings of the rigid-motion kernels (`quatkit::batch::pose_*`, `dq_*`): poses of 7
//! scalars `[q, t]`, dual quaternions of 8, exponential coordinates of 6, matrices of 16 (the
//! Python layer flattens `(..., 4, 4)` to `(..., 16)`). Declared after `lib.rs`'s macros so
//! that `dispatch!` and `kernel!` are in scope.

use crate::views::views;
use crate::{out_or_new, run};
use numpy::PyArrayDyn;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use quatkit::batch;

kernel!(pose_compose, batch::pose_compose, [a, b], tail = [7]);
kernel!(pose_inverse, batch::pose_inverse, [p], tail = [7]);
kernel!(pose_from_matrix, batch::pose_from_matrix, [m], tail = [7]);
kernel!(pose_to_matrix, batch::pose_to_matrix, [p], tail = [4, 4]);
kernel!(pose_to_dual_quat, batch::pose_to_dual_quat, [p], tail = [8]);
kernel!(pose_from_dual_quat, batch::pose_from_dual_quat, [d], tail = [7]);
kernel!(pose_to_exp_coords, batch::pose_to_exp_coords, [p], tail = [6]);
kernel!(pose_from_exp_coords, batch::pose_from_exp_coords, [e], tail = [7]);
kernel!(pose_pow, batch::pose_pow, [p, t], tail = [7]);
kernel!(pose_sclerp, batch::pose_sclerp, [a, b, t], tail = [7]);
kernel!(dq_mul, batch::dq_mul, [a, b], tail = [8]);
kernel!(dq_inverse, batch::dq_inverse, [d], tail = [8]);
kernel!(dq_normalize, batch::dq_normalize, [d], tail = [8]);
kernel!(dq_norm, batch::dq_norm, [d], tail = [2]);
kernel!(dq_exp, batch::dq_exp, [d], tail = [8]);
kernel!(dq_ln, batch::dq_ln, [d], tail = [8]);
kernel!(dq_pow, batch::dq_pow, [d, t], tail = [8]);

apply_kernel!(
    /// `R·v + t` (or the inverse) of poses `p` on vectors `v`.
    pose_apply,
    batch::pose_apply,
    p
);

/// Blended poses of `bones` (n, 7) by `weights` (m, n) into `out` (m, 7).
#[pyfunction]
fn pose_blend(
    py: Python<'_>,
    bones: &Bound<'_, PyAny>,
    weights: &Bound<'_, PyAny>,
    iterations: usize,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(out, |T| {
        let ([b, w], [o]) = views::<T, _, _>([(bones, "bones"), (weights, "weights")], [out])?;
        run(py, o.len() * (1 + iterations) * (w.len() / o.len().max(1) + 1), || batch::pose_blend(b, w, iterations, o))
    })
}

/// Dual-quaternion linear blend skinning of `vertices` (m, 3) by `bones` (n, 7) and
/// `weights` (m, n) in one pass; a new (m, 3) array.
#[pyfunction]
fn pose_skin<'py>(
    py: Python<'py>,
    bones: &Bound<'py, PyAny>,
    weights: &Bound<'py, PyAny>,
    vertices: &Bound<'py, PyAny>,
) -> PyResult<Option<Bound<'py, PyAny>>> {
    dispatch!(vertices, |T| {
        let mut fresh = None;
        let target = out_or_new::<T>(None, &mut fresh, vertices, &[3])?;
        let ([b, w, v], [o]) =
            views::<T, _, _>([(bones, "bones"), (weights, "weights"), (vertices, "vertices")], [target])?;
        run(py, w.len(), || batch::pose_skin(b, w, v, o))?;
        Ok(fresh)
    })
}

/// Adds the rigid-motion functions to `_core`.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(pose_compose, m)?)?;
    m.add_function(wrap_pyfunction!(pose_apply, m)?)?;
    m.add_function(wrap_pyfunction!(pose_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(pose_from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(pose_to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(pose_to_dual_quat, m)?)?;
    m.add_function(wrap_pyfunction!(pose_from_dual_quat, m)?)?;
    m.add_function(wrap_pyfunction!(pose_to_exp_coords, m)?)?;
    m.add_function(wrap_pyfunction!(pose_from_exp_coords, m)?)?;
    m.add_function(wrap_pyfunction!(pose_pow, m)?)?;
    m.add_function(wrap_pyfunction!(pose_sclerp, m)?)?;
    m.add_function(wrap_pyfunction!(pose_blend, m)?)?;
    m.add_function(wrap_pyfunction!(pose_skin, m)?)?;
    m.add_function(wrap_pyfunction!(dq_mul, m)?)?;
    m.add_function(wrap_pyfunction!(dq_inverse, m)?)?;
    m.add_function(wrap_pyfunction!(dq_normalize, m)?)?;
    m.add_function(wrap_pyfunction!(dq_norm, m)?)?;
    m.add_function(wrap_pyfunction!(dq_exp, m)?)?;
    m.add_function(wrap_pyfunction!(dq_ln, m)?)?;
    m.add_function(wrap_pyfunction!(dq_pow, m)?)?;
    Ok(())
}
