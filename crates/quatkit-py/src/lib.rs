//! `quatkit._core`: thin PyO3 wrappers over `quatkit::batch`.
//!
//! Each function takes C-contiguous float32 or float64 numpy arrays (the Python layer
//! guarantees dtype agreement and contiguity), borrows them as slices, runs one batch
//! kernel with the GIL released for large inputs, and writes into a caller-allocated
//! output array. Errors from the kernels become `KernelError` (a `ValueError` subclass)
//! carrying `(message, kind, index)` so that the Python layer can phrase them in scipy's
//! words and name the N-D position. The kernels never panic; there is no unwrap on data.

use numpy::{Element, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn, PyReadwriteArrayDyn};
use pyo3::create_exception;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use quatkit::{batch, Error, EulerSeq, Real};

mod spline;

create_exception!(_core, KernelError, PyValueError, "A quatkit kernel rejected its input.");

/// Work below this many scalars runs with the GIL held: releasing it costs more than it
/// saves for a handful of rotations.
const RELEASE_GIL_ABOVE: usize = 4096;

pub(crate) fn kernel_error(e: Error) -> PyErr {
    let kind = match &e {
        Error::Length { .. } => "length",
        Error::Broadcast { .. } => "broadcast",
        Error::NonFinite { .. } => "nonfinite",
        Error::ZeroNorm { .. } => "zeronorm",
        Error::NonPositiveDeterminant { .. } => "determinant",
        Error::Antiparallel { .. } => "antiparallel",
        Error::Domain { .. } => "domain",
        Error::Overflow { .. } => "overflow",
    };
    KernelError::new_err((e.to_string(), kind, e.index()))
}

pub(crate) fn readonly<'py, T: Element>(a: &Bound<'py, PyAny>, name: &str) -> PyResult<PyReadonlyArrayDyn<'py, T>> {
    let arr = a
        .cast::<PyArrayDyn<T>>()
        .map_err(|_| PyTypeError::new_err(format!("`{name}` must be a numpy array of the kernel's dtype")))?;
    arr.try_readonly().map_err(|e| PyValueError::new_err(format!("`{name}`: {e}")))
}

pub(crate) fn readwrite<'py, T: Element>(a: &Bound<'py, PyAny>) -> PyResult<PyReadwriteArrayDyn<'py, T>> {
    let arr = a
        .cast::<PyArrayDyn<T>>()
        .map_err(|_| PyTypeError::new_err("`out` must be a numpy array of the input dtype"))?;
    arr.try_readwrite().map_err(|e| PyValueError::new_err(format!("`out` must not overlap the inputs: {e}")))
}

pub(crate) fn slice<'a, T: Element>(a: &'a PyReadonlyArrayDyn<'_, T>) -> PyResult<&'a [T]> {
    a.as_slice().map_err(|_| PyValueError::new_err("input arrays must be C-contiguous"))
}

pub(crate) fn slice_mut<'a, T: Element>(a: &'a mut PyReadwriteArrayDyn<'_, T>) -> PyResult<&'a mut [T]> {
    a.as_slice_mut().map_err(|_| PyValueError::new_err("`out` must be C-contiguous"))
}

/// Runs `f`, releasing the GIL when the output is large.
fn run<R: Send>(py: Python<'_>, size: usize, f: impl FnOnce() -> quatkit::Result<R> + Send) -> PyResult<R> {
    let r = if size > RELEASE_GIL_ABOVE { py.detach(f) } else { f() };
    r.map_err(kernel_error)
}

/// Runs `$body` with `$T` bound to the element type of `$probe` (f64 or f32).
macro_rules! dispatch {
    ($probe:expr, |$T:ident| $body:expr) => {{
        if $probe.cast::<PyArrayDyn<f64>>().is_ok() {
            type $T = f64;
            $body
        } else if $probe.cast::<PyArrayDyn<f32>>().is_ok() {
            type $T = f32;
            $body
        } else {
            Err(PyTypeError::new_err("quatkit kernels take float32 or float64 arrays"))
        }
    }};
}

/// A pyfunction `name(in..., out)` over a kernel `f(in..., out)` of the same arity.
macro_rules! kernel {
    ($name:ident, $f:path, [$($arg:ident),*]) => {
        #[pyfunction]
        fn $name(py: Python<'_>, $($arg: &Bound<'_, PyAny>,)* out: &Bound<'_, PyAny>) -> PyResult<()> {
            dispatch!(out, |T| {
                $(let $arg = readonly::<T>($arg, stringify!($arg))?;)*
                let mut o = readwrite::<T>(out)?;
                $(let $arg = slice(&$arg)?;)*
                let o = slice_mut(&mut o)?;
                run(py, o.len(), || $f($($arg,)* o))
            })
        }
    };
}

kernel!(compose, batch::compose, [a, b]);
kernel!(compose_normalized, batch::compose_normalized, [a, b]);
kernel!(conjugate, batch::conjugate, [q]);
kernel!(inverse, batch::inverse, [q]);
kernel!(normalize, batch::normalize, [q]);
kernel!(canonical, batch::canonical, [q]);
kernel!(magnitude, batch::magnitude, [q]);
kernel!(angle_between, batch::angle_between, [a, b]);
kernel!(norm, batch::norm, [q]);
kernel!(exp, batch::exp, [q]);
kernel!(ln, batch::ln, [q]);
kernel!(powf, batch::powf, [q, t]);
kernel!(to_matrix, batch::to_matrix, [q]);
kernel!(to_rotvec, batch::to_rotvec, [q]);
kernel!(from_rotvec, batch::from_rotvec, [r]);
kernel!(to_mrp, batch::to_mrp, [q]);
kernel!(from_mrp, batch::from_mrp, [p]);
kernel!(slerp, batch::slerp, [q0, q1, t]);
kernel!(slerp_long, batch::slerp_long, [q0, q1, t]);
kernel!(slerp_approx, batch::slerp_approx, [q0, q1, t]);
kernel!(nlerp, batch::nlerp, [q0, q1, t]);
kernel!(lerp, batch::lerp, [q0, q1, t]);
kernel!(bezier, batch::bezier, [controls, t]);

#[pyfunction]
fn bezier_nd(
    py: Python<'_>,
    controls: &Bound<'_, PyAny>,
    t: &Bound<'_, PyAny>,
    dim: usize,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(out, |T| {
        let (c, t, mut o) = (readonly::<T>(controls, "controls")?, readonly::<T>(t, "t")?, readwrite::<T>(out)?);
        let (c, t, o) = (slice(&c)?, slice(&t)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::bezier_nd(c, t, dim, o))
    })
}

#[pyfunction]
fn rotate(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    v: &Bound<'_, PyAny>,
    inverse: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(out, |T| {
        let (q, v, mut o) = (readonly::<T>(q, "q")?, readonly::<T>(v, "v")?, readwrite::<T>(out)?);
        let (q, v, o) = (slice(&q)?, slice(&v)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::rotate(q, v, inverse, o))
    })
}

#[pyfunction]
fn to_matrix4(py: Python<'_>, q: &Bound<'_, PyAny>, column_major: bool, out: &Bound<'_, PyAny>) -> PyResult<()> {
    dispatch!(out, |T| {
        let (q, mut o) = (readonly::<T>(q, "q")?, readwrite::<T>(out)?);
        let (q, o) = (slice(&q)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::to_matrix4(q, column_major, o))
    })
}

#[pyfunction]
fn from_matrix(py: Python<'_>, m: &Bound<'_, PyAny>, assume_valid: bool, out: &Bound<'_, PyAny>) -> PyResult<()> {
    dispatch!(out, |T| {
        let (m, mut o) = (readonly::<T>(m, "m")?, readwrite::<T>(out)?);
        let (m, o) = (slice(&m)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::from_matrix(m, assume_valid, o))
    })
}

#[pyfunction]
fn rotation_pow(py: Python<'_>, q: &Bound<'_, PyAny>, n: f64, out: &Bound<'_, PyAny>) -> PyResult<()> {
    dispatch!(out, |T| {
        let (q, mut o) = (readonly::<T>(q, "q")?, readwrite::<T>(out)?);
        let (q, o) = (slice(&q)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::rotation_pow(q, n as T, o))
    })
}

fn parse_seq(seq: &str) -> PyResult<EulerSeq> {
    EulerSeq::parse(seq).map_err(|_| PyValueError::new_err(format!("invalid Euler sequence {seq:?}")))
}

#[pyfunction]
fn from_euler(py: Python<'_>, angles: &Bound<'_, PyAny>, seq: &str, out: &Bound<'_, PyAny>) -> PyResult<()> {
    let seq = parse_seq(seq)?;
    dispatch!(out, |T| {
        let (a, mut o) = (readonly::<T>(angles, "angles")?, readwrite::<T>(out)?);
        let (a, o) = (slice(&a)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::from_euler(a, seq, o))
    })
}

/// Returns the index of the first rotation at gimbal lock, or None.
#[pyfunction]
fn to_euler(py: Python<'_>, q: &Bound<'_, PyAny>, seq: &str, out: &Bound<'_, PyAny>) -> PyResult<Option<usize>> {
    let seq = parse_seq(seq)?;
    dispatch!(out, |T| {
        let (q, mut o) = (readonly::<T>(q, "q")?, readwrite::<T>(out)?);
        let (q, o) = (slice(&q)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::to_euler(q, seq, o))
    })
}

#[pyfunction]
fn from_davenport(
    py: Python<'_>,
    axes: &Bound<'_, PyAny>,
    angles: &Bound<'_, PyAny>,
    k: usize,
    extrinsic: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(out, |T| {
        let (ax, an, mut o) = (readonly::<T>(axes, "axes")?, readonly::<T>(angles, "angles")?, readwrite::<T>(out)?);
        let (ax, an, o) = (slice(&ax)?, slice(&an)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::from_davenport(ax, an, k, extrinsic, o))
    })
}

#[pyfunction]
fn to_davenport(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    axes: &Bound<'_, PyAny>,
    extrinsic: bool,
    out: &Bound<'_, PyAny>,
) -> PyResult<Option<usize>> {
    dispatch!(out, |T| {
        let (q, ax, mut o) = (readonly::<T>(q, "q")?, readonly::<T>(axes, "axes")?, readwrite::<T>(out)?);
        let (q, ax, o) = (slice(&q)?, slice(&ax)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::to_davenport(q, ax, extrinsic, o))
    })
}

#[pyfunction]
#[pyo3(signature = (a, b, t, dim, out))]
fn slerp_nd(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    t: &Bound<'_, PyAny>,
    dim: usize,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(out, |T| {
        let (a, b, t, mut o) =
            (readonly::<T>(a, "a")?, readonly::<T>(b, "b")?, readonly::<T>(t, "t")?, readwrite::<T>(out)?);
        let (a, b, t, o) = (slice(&a)?, slice(&b)?, slice(&t)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::slerp_nd(a, b, t, dim, o))
    })
}

#[pyfunction]
#[pyo3(signature = (q, weights, groups, out))]
fn mean(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    weights: Option<&Bound<'_, PyAny>>,
    groups: usize,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    dispatch!(out, |T| {
        let q = readonly::<T>(q, "q")?;
        let w = weights.map(|w| readonly::<T>(w, "weights")).transpose()?;
        let mut o = readwrite::<T>(out)?;
        let q = slice(&q)?;
        let w = w.as_ref().map(slice).transpose()?;
        let o = slice_mut(&mut o)?;
        run(py, q.len(), || batch::mean(q, w, groups, o))
    })
}

#[pyfunction]
fn reduce(
    py: Python<'_>,
    p: &Bound<'_, PyAny>,
    left: &Bound<'_, PyAny>,
    right: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    left_index: &Bound<'_, PyAny>,
    right_index: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let mut li = readwrite::<usize>(left_index)?;
    let mut ri = readwrite::<usize>(right_index)?;
    let (li, ri) = (slice_mut(&mut li)?, slice_mut(&mut ri)?);
    dispatch!(out, |T| {
        let (p, l, r, mut o) = (
            readonly::<T>(p, "p")?,
            readonly::<T>(left, "left")?,
            readonly::<T>(right, "right")?,
            readwrite::<T>(out)?,
        );
        let (p, l, r, o) = (slice(&p)?, slice(&l)?, slice(&r)?, slice_mut(&mut o)?);
        run(py, p.len() * (l.len() + r.len()), || batch::reduce(p, l, r, o, li, ri))
    })
}

#[pyfunction]
fn polar(
    py: Python<'_>,
    m: &Bound<'_, PyAny>,
    rotation_only: bool,
    newton: bool,
    q_out: &Bound<'_, PyAny>,
    s_out: &Bound<'_, PyAny>,
    iterations: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let mut it = readwrite::<usize>(iterations)?;
    let it = slice_mut(&mut it)?;
    dispatch!(q_out, |T| {
        let (m, mut q, mut s) = (readonly::<T>(m, "m")?, readwrite::<T>(q_out)?, readwrite::<T>(s_out)?);
        let (m, q, s) = (slice(&m)?, slice_mut(&mut q)?, slice_mut(&mut s)?);
        run(py, m.len() * 8, || batch::polar(m, rotation_only, newton, q, s, it))
    })
}

kernel!(nearest_rotation, batch::nearest_rotation, [m]);

/// Five arrays passed together (the affine parts, or their output buffers).
type Arrays5<'py> = (Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>, Bound<'py, PyAny>);

#[pyfunction]
fn decompose_affine(py: Python<'_>, m: &Bound<'_, PyAny>, t: &Bound<'_, PyAny>, outs: Arrays5<'_>) -> PyResult<()> {
    let (ot, of, or, ou, ok) = outs;
    dispatch!(m, |T| {
        let (m, t) = (readonly::<T>(m, "m")?, readonly::<T>(t, "t")?);
        let (mut a, mut b, mut c, mut d, mut e) = (
            readwrite::<T>(&ot)?,
            readwrite::<T>(&of)?,
            readwrite::<T>(&or)?,
            readwrite::<T>(&ou)?,
            readwrite::<T>(&ok)?,
        );
        let (m, t) = (slice(&m)?, slice(&t)?);
        let (a, b, c, d, e) =
            (slice_mut(&mut a)?, slice_mut(&mut b)?, slice_mut(&mut c)?, slice_mut(&mut d)?, slice_mut(&mut e)?);
        run(py, m.len() * 8, || batch::decompose_affine(m, t, a, b, c, d, e))
    })
}

#[pyfunction]
fn compose_affine(py: Python<'_>, parts: Arrays5<'_>, out: &Bound<'_, PyAny>) -> PyResult<()> {
    let (t, f, r, u, k) = parts;
    dispatch!(out, |T| {
        let (t, f, r, u, k) = (
            readonly::<T>(&t, "t")?,
            readonly::<T>(&f, "f")?,
            readonly::<T>(&r, "r")?,
            readonly::<T>(&u, "u")?,
            readonly::<T>(&k, "k")?,
        );
        let mut o = readwrite::<T>(out)?;
        let (t, f, r, u, k, o) = (slice(&t)?, slice(&f)?, slice(&r)?, slice(&u)?, slice(&k)?, slice_mut(&mut o)?);
        run(py, o.len(), || batch::compose_affine(t, f, r, u, k, o))
    })
}

/// Returns `(quat[4], rssd, sensitivity[9])` as Python lists of floats.
#[pyfunction]
#[pyo3(signature = (a, b, weights))]
fn align_vectors(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    b: &Bound<'_, PyAny>,
    weights: Option<&Bound<'_, PyAny>>,
) -> PyResult<(Vec<f64>, f64, Vec<f64>)> {
    dispatch!(a, |T| {
        let (a, b) = (readonly::<T>(a, "a")?, readonly::<T>(b, "b")?);
        let w = weights.map(|w| readonly::<T>(w, "weights")).transpose()?;
        let (a, b) = (slice(&a)?, slice(&b)?);
        let w = w.as_ref().map(slice).transpose()?;
        let r = run(py, a.len(), || batch::align_vectors(a, b, w))?;
        Ok((
            r.rotation.to_array().iter().map(|&v| Real::to_f64(v)).collect(),
            Real::to_f64(r.rssd),
            r.sensitivity.iter().map(|&v| Real::to_f64(v)).collect(),
        ))
    })
}

/// quatkit's compiled kernels. Use the `quatkit` package, not this module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("KernelError", m.py().get_type::<KernelError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<spline::Spline>()?;
    m.add_function(wrap_pyfunction!(compose, m)?)?;
    m.add_function(wrap_pyfunction!(compose_normalized, m)?)?;
    m.add_function(wrap_pyfunction!(conjugate, m)?)?;
    m.add_function(wrap_pyfunction!(inverse, m)?)?;
    m.add_function(wrap_pyfunction!(normalize, m)?)?;
    m.add_function(wrap_pyfunction!(canonical, m)?)?;
    m.add_function(wrap_pyfunction!(magnitude, m)?)?;
    m.add_function(wrap_pyfunction!(angle_between, m)?)?;
    m.add_function(wrap_pyfunction!(norm, m)?)?;
    m.add_function(wrap_pyfunction!(exp, m)?)?;
    m.add_function(wrap_pyfunction!(ln, m)?)?;
    m.add_function(wrap_pyfunction!(powf, m)?)?;
    m.add_function(wrap_pyfunction!(rotation_pow, m)?)?;
    m.add_function(wrap_pyfunction!(rotate, m)?)?;
    m.add_function(wrap_pyfunction!(to_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(to_matrix4, m)?)?;
    m.add_function(wrap_pyfunction!(from_matrix, m)?)?;
    m.add_function(wrap_pyfunction!(to_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(from_rotvec, m)?)?;
    m.add_function(wrap_pyfunction!(to_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(from_mrp, m)?)?;
    m.add_function(wrap_pyfunction!(from_euler, m)?)?;
    m.add_function(wrap_pyfunction!(to_euler, m)?)?;
    m.add_function(wrap_pyfunction!(from_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(to_davenport, m)?)?;
    m.add_function(wrap_pyfunction!(slerp, m)?)?;
    m.add_function(wrap_pyfunction!(slerp_long, m)?)?;
    m.add_function(wrap_pyfunction!(slerp_approx, m)?)?;
    m.add_function(wrap_pyfunction!(nlerp, m)?)?;
    m.add_function(wrap_pyfunction!(lerp, m)?)?;
    m.add_function(wrap_pyfunction!(slerp_nd, m)?)?;
    m.add_function(wrap_pyfunction!(bezier, m)?)?;
    m.add_function(wrap_pyfunction!(bezier_nd, m)?)?;
    m.add_function(wrap_pyfunction!(mean, m)?)?;
    m.add_function(wrap_pyfunction!(reduce, m)?)?;
    m.add_function(wrap_pyfunction!(align_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(polar, m)?)?;
    m.add_function(wrap_pyfunction!(nearest_rotation, m)?)?;
    m.add_function(wrap_pyfunction!(decompose_affine, m)?)?;
    m.add_function(wrap_pyfunction!(compose_affine, m)?)?;
    Ok(())
}
