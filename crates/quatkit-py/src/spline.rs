//! `quatkit._core.Spline`: a built keyframe curve (`quatkit::spline::Piecewise`) held by
//! Python, in f64 or f32, with constructors for every method and vectorized evaluation.

use crate::views::{input, views};
use crate::{choice_error, detach_if_large, kernel_error};
use numpy::PyArrayDyn;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use quatkit::spline::{
    self, c2::Boundary, catmull_rom::Parameterization, gltf::Interpolation, Extrapolate, Frame, Piecewise,
};
use quatkit::{Quat, Real, Vec3};

enum Curve {
    F64(Piecewise<f64>),
    F32(Piecewise<f32>),
}

/// A keyframe curve on the unit 3-sphere (see `quatkit.interpolate`).
#[pyclass(module = "quatkit._core", frozen)]
pub struct Spline {
    curve: Curve,
}

/// `n` elements of room, or `MemoryError` (a failed `Vec` allocation aborts the process).
fn room<E>(n: usize) -> PyResult<Vec<E>> {
    let mut v = Vec::new();
    v.try_reserve_exact(n).map_err(|_| pyo3::exceptions::PyMemoryError::new_err("cannot allocate the keys"))?;
    Ok(v)
}

fn quats<T: Real>(flat: &[T]) -> PyResult<Vec<Quat<T>>> {
    let mut v = room(flat.len() / 4)?;
    v.extend(flat.chunks_exact(4).map(|c| Quat::from_xyzw(c[0], c[1], c[2], c[3])));
    Ok(v)
}

fn vecs<T: Real>(flat: &[T]) -> PyResult<Vec<Vec3<T>>> {
    let mut v = room(flat.len() / 3)?;
    v.extend(flat.chunks_exact(3).map(|c| Vec3::new(c[0], c[1], c[2])));
    Ok(v)
}

/// The valid values of each string option of the curves, in the order messages list them:
/// the one place they are defined (`check_option` exposes them to Python's constructors).
const EXTRAPOLATE: &[(&str, Extrapolate)] =
    &[("clamp", Extrapolate::Clamp), ("extrapolate", Extrapolate::Extrapolate), ("error", Extrapolate::Error)];
const FRAME: &[(&str, Frame)] = &[("body", Frame::Body), ("world", Frame::World)];
const PARAMETERIZATION: &[(&str, Parameterization)] = &[
    ("time", Parameterization::Time),
    ("uniform", Parameterization::Uniform),
    ("centripetal", Parameterization::Centripetal),
    ("chordal", Parameterization::Chordal),
];
const BOUNDARY: &[(&str, Boundary)] = &[("chord", Boundary::ChordRates), ("natural", Boundary::Natural)];
const INTERPOLATION: &[(&str, Interpolation)] = &[
    ("STEP", Interpolation::Step),
    ("LINEAR", Interpolation::Linear),
    ("CUBICSPLINE", Interpolation::CubicSpline),
];

/// The option of `options` named `value`, or the structured `"choice"` error for `argument`.
fn choose<V: Copy>(argument: &'static str, value: &str, options: &[(&str, V)]) -> PyResult<V> {
    match options.iter().find(|(name, _)| *name == value) {
        Some(&(_, v)) => Ok(v),
        None => Err(choice_error(argument, value, &options.iter().map(|(name, _)| *name).collect::<Vec<_>>())),
    }
}

fn parse_extrapolate(s: &str) -> PyResult<Extrapolate> {
    choose("extrapolate", s, EXTRAPOLATE)
}

fn parse_frame(s: &str) -> PyResult<Frame> {
    choose("frame", s, FRAME)
}

/// Checks a curve option given to a Python constructor (`argument` one of "extrapolate",
/// "frame", "parameterization", "boundary", "interpolation") against the values the curves
/// accept, raising the same `"choice"` error evaluation would.
#[pyfunction]
pub(crate) fn check_option(argument: &str, value: &str) -> PyResult<()> {
    match argument {
        "extrapolate" => parse_extrapolate(value).map(drop),
        "frame" => parse_frame(value).map(drop),
        "parameterization" => choose("parameterization", value, PARAMETERIZATION).map(drop),
        "boundary" => choose("boundary", value, BOUNDARY).map(drop),
        "interpolation" => choose("interpolation", value, INTERPOLATION).map(drop),
        _ => Err(pyo3::exceptions::PyValueError::new_err(format!("no curve option named {argument:?}"))),
    }
}

/// Builds a curve from `times` and raw `keys` (n×4), normalizing and (optionally)
/// hemisphere-aligning the keys first, with `f` the method's builder.
macro_rules! build_from_keys {
    ($times:expr, $keys:expr, $align:expr, |$t:ident, $k:ident, $T:ident| $body:expr) => {{
        if $times.cast::<PyArrayDyn<f64>>().is_ok() {
            type $T = f64;
            let ([$t, kflat], []) = views::<$T, _, _>([($times, "times"), ($keys, "keys")], [])?;
            let mut $k = quats(kflat)?;
            spline::align_hemispheres(&mut $k, $align).map_err(kernel_error)?;
            let built: quatkit::Result<Piecewise<$T>> = $body;
            Ok(Spline { curve: Curve::F64(built.map_err(kernel_error)?) })
        } else if $times.cast::<PyArrayDyn<f32>>().is_ok() {
            type $T = f32;
            let ([$t, kflat], []) = views::<$T, _, _>([($times, "times"), ($keys, "keys")], [])?;
            let mut $k = quats(kflat)?;
            spline::align_hemispheres(&mut $k, $align).map_err(kernel_error)?;
            let built: quatkit::Result<Piecewise<$T>> = $body;
            Ok(Spline { curve: Curve::F32(built.map_err(kernel_error)?) })
        } else {
            Err(PyTypeError::new_err("times must be a float32 or float64 array"))
        }
    }};
}

#[pymethods]
impl Spline {
    /// Piecewise slerp through the keys.
    #[staticmethod]
    fn slerp(times: &Bound<'_, PyAny>, keys: &Bound<'_, PyAny>, align: bool) -> PyResult<Self> {
        build_from_keys!(times, keys, align, |t, k, T| {
            let controls = k.windows(2).map(|w| [w[0], w[1], w[0], w[1]]).collect();
            Piecewise::new(t.to_vec(), spline::SegmentKind::Slerp, controls, vec![])
        })
    }

    /// Catmull-Rom on S³ with the given parameterization.
    #[staticmethod]
    fn catmull_rom(
        times: &Bound<'_, PyAny>,
        keys: &Bound<'_, PyAny>,
        align: bool,
        parameterization: &str,
    ) -> PyResult<Self> {
        let p = choose("parameterization", parameterization, PARAMETERIZATION)?;
        build_from_keys!(times, keys, align, |t, k, T| spline::catmull_rom::build(t, &k, p))
    }

    /// Squad with time-scaled inner points.
    #[staticmethod]
    fn squad(times: &Bound<'_, PyAny>, keys: &Bound<'_, PyAny>, align: bool) -> PyResult<Self> {
        build_from_keys!(times, keys, align, |t, k, T| spline::squad::build(t, &k))
    }

    /// Kochanek-Bartels with per-key tension, continuity, bias (arrays of n).
    #[staticmethod]
    fn kochanek_bartels(
        times: &Bound<'_, PyAny>,
        keys: &Bound<'_, PyAny>,
        align: bool,
        tension: &Bound<'_, PyAny>,
        continuity: &Bound<'_, PyAny>,
        bias: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        build_from_keys!(times, keys, align, |t, k, T| {
            let ([a, b, c], []) =
                views::<T, _, _>([(tension, "tension"), (continuity, "continuity"), (bias, "bias")], [])?;
            spline::kochanek_bartels::build(t, &k, a, b, c)
        })
    }

    /// Hermite with angular velocities (n×3) at the keys, in `frame`.
    #[staticmethod]
    fn hermite(
        times: &Bound<'_, PyAny>,
        keys: &Bound<'_, PyAny>,
        align: bool,
        omega: &Bound<'_, PyAny>,
        frame: &str,
    ) -> PyResult<Self> {
        let frame = parse_frame(frame)?;
        build_from_keys!(times, keys, align, |t, k, T| {
            let w = input::<T>(omega, "angular_velocities")?;
            spline::hermite::build(t, &k, &vecs(w)?, frame)
        })
    }

    /// Cumulative cubic B-spline; `interpolating` solves for control points through the keys.
    #[staticmethod]
    fn bspline(times: &Bound<'_, PyAny>, keys: &Bound<'_, PyAny>, align: bool, interpolating: bool) -> PyResult<Self> {
        build_from_keys!(times, keys, align, |t, k, T| {
            if interpolating {
                spline::bspline::build_interpolating(t, &k)
            } else {
                spline::bspline::build(t, &k)
            }
        })
    }

    /// C2 spline: `boundary` "chord" (scipy's RotationSpline) or "natural"; `omega` (n×3,
    /// body frame) with NaN rows for keys whose velocity is free.
    #[staticmethod]
    #[pyo3(signature = (times, keys, align, boundary, omega=None))]
    fn c2(
        times: &Bound<'_, PyAny>,
        keys: &Bound<'_, PyAny>,
        align: bool,
        boundary: &str,
        omega: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let boundary = choose("boundary", boundary, BOUNDARY)?;
        build_from_keys!(times, keys, align, |t, k, T| {
            let w = omega.map(|o| input::<T>(o, "angular_velocities")).transpose()?;
            let fixed: Option<Vec<Option<Vec3<T>>>> = w
                .map(|w| vecs(w).map(|v| v.into_iter().map(|v| if v.x.is_nan() { None } else { Some(v) }).collect()))
                .transpose()?;
            spline::c2::build(t, &k, boundary, fixed.as_deref())
        })
    }

    /// A glTF sampler: `interpolation` "STEP", "LINEAR" or "CUBICSPLINE" (tangents n×4).
    #[staticmethod]
    fn gltf(
        times: &Bound<'_, PyAny>,
        values: &Bound<'_, PyAny>,
        interpolation: &str,
        in_tangents: &Bound<'_, PyAny>,
        out_tangents: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        let interp = choose("interpolation", interpolation, INTERPOLATION)?;
        macro_rules! go {
            ($T:ty, $variant:ident) => {{
                let ([tr, vr, ir, or], []) = views::<$T, _, _>(
                    [
                        (times, "times"),
                        (values, "values"),
                        (in_tangents, "in_tangents"),
                        (out_tangents, "out_tangents"),
                    ],
                    [],
                )?;
                let c = spline::gltf::build(tr, &quats(vr)?, interp, &quats(ir)?, &quats(or)?).map_err(kernel_error)?;
                Ok(Spline { curve: Curve::$variant(c) })
            }};
        }
        if times.cast::<PyArrayDyn<f64>>().is_ok() {
            go!(f64, F64)
        } else if times.cast::<PyArrayDyn<f32>>().is_ok() {
            go!(f32, F32)
        } else {
            Err(PyTypeError::new_err("times must be a float32 or float64 array"))
        }
    }

    /// Rotations at times `t` into `out` (len(t)×4).
    fn eval(&self, py: Python<'_>, t: &Bound<'_, PyAny>, extrapolate: &str, out: &Bound<'_, PyAny>) -> PyResult<()> {
        let mode = parse_extrapolate(extrapolate)?;
        macro_rules! go {
            ($c:expr, $T:ty) => {{
                let ([ts], [os]) = views::<$T, _, _>([(t, "t")], [out])?;
                detach_if_large(py, os.len(), || $c.eval(ts, mode, os)).map_err(kernel_error)
            }};
        }
        match &self.curve {
            Curve::F64(c) => go!(c, f64),
            Curve::F32(c) => go!(c, f32),
        }
    }

    /// The rotation at one time given as a Python number, as a new array of 4 (the per-call
    /// fast path of `Slerp(...)(0.3)`: no arrays made for `t` or the result in Python).
    fn eval_one<'py>(&self, py: Python<'py>, t: f64, extrapolate: &str) -> PyResult<Bound<'py, PyAny>> {
        let mode = parse_extrapolate(extrapolate)?;
        macro_rules! go {
            ($c:expr, $T:ty) => {{
                let mut q = [0.0 as $T; 4];
                $c.eval(&[t as $T], mode, &mut q).map_err(kernel_error)?;
                Ok(numpy::PyArray1::from_slice(py, &q).into_any())
            }};
        }
        match &self.curve {
            Curve::F64(c) => go!(c, f64),
            Curve::F32(c) => go!(c, f32),
        }
    }

    /// Angular velocity (order 1) or acceleration (order 2) at times `t` into `out` (len×3).
    fn eval_angular(
        &self,
        py: Python<'_>,
        t: &Bound<'_, PyAny>,
        order: u8,
        frame: &str,
        extrapolate: &str,
        out: &Bound<'_, PyAny>,
    ) -> PyResult<()> {
        let (mode, frame) = (parse_extrapolate(extrapolate)?, parse_frame(frame)?);
        macro_rules! go {
            ($c:expr, $T:ty) => {{
                let ([ts], [os]) = views::<$T, _, _>([(t, "t")], [out])?;
                detach_if_large(py, os.len(), || $c.eval_angular(ts, order, frame, mode, os)).map_err(kernel_error)
            }};
        }
        match &self.curve {
            Curve::F64(c) => go!(c, f64),
            Curve::F32(c) => go!(c, f32),
        }
    }

    /// The knot times (segment boundaries) as a list of floats.
    fn knots(&self) -> Vec<f64> {
        match &self.curve {
            Curve::F64(c) => c.knots().to_vec(),
            Curve::F32(c) => c.knots().iter().map(|&v| f64::from(v)).collect(),
        }
    }

    /// The controls as a flat list (segments × 4 × [x, y, z, w]).
    fn controls(&self) -> Vec<f64> {
        match &self.curve {
            Curve::F64(c) => c.controls().iter().flat_map(|s| s.iter().flat_map(|q| q.to_array())).collect(),
            Curve::F32(c) => {
                c.controls().iter().flat_map(|s| s.iter().flat_map(|q| q.to_array().map(f64::from))).collect()
            }
        }
    }

    /// "float64" or "float32".
    #[getter]
    fn dtype(&self) -> &'static str {
        match &self.curve {
            Curve::F64(_) => "float64",
            Curve::F32(_) => "float32",
        }
    }
}
