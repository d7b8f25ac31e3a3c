//! `quatkit._core.Spline`: a built keyframe curve (`quatkit::spline::Piecewise`) held by
//! Python, in f64 or f32, with constructors for every method and vectorized evaluation.

use crate::views::{input, views};
use crate::{choice_error, detach_if_large, kernel_error};
use numpy::PyArrayDyn;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quatkit::spline::registry::{self, ParamDefault, ParamKind, ThroughKeys};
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

/// The enum value of each option name, in the order of the option's choices in the method
/// registry (`quatkit::spline::registry`), which is the one list of valid names: a name is
/// checked against the registry's list, then converted by its position here.
const EXTRAPOLATE: [Extrapolate; 3] = [Extrapolate::Clamp, Extrapolate::Extrapolate, Extrapolate::Error];
const FRAME: [Frame; 2] = [Frame::Body, Frame::World];
const PARAMETERIZATION: [Parameterization; 4] =
    [Parameterization::Time, Parameterization::Uniform, Parameterization::Centripetal, Parameterization::Chordal];
const INTERPOLATION: [Interpolation; 3] = [Interpolation::Step, Interpolation::Linear, Interpolation::CubicSpline];
/// The C2 builder's boundary rule: a binding detail (scipy's `RotationSpline` or the natural
/// spline), not a user option, so not in the registry.
const BOUNDARY: &[&str] = &["chord", "natural"];
const BOUNDARIES: [Boundary; 2] = [Boundary::ChordRates, Boundary::Natural];

/// The registry's list of choices for the option `argument` (the shared options, then every
/// method's choice parameters).
fn registry_choices(argument: &str) -> Option<&'static [&'static str]> {
    let shared = [registry::EXTRAPOLATE, registry::FRAME];
    shared.iter().chain(registry::METHODS.iter().flat_map(|m| m.params.iter())).find_map(|p| match p.kind {
        ParamKind::Choice(options) if p.name == argument => Some(options),
        _ => None,
    })
}

/// The position of `value` among `options`, or the structured `"choice"` error for `argument`.
fn choose(argument: &'static str, value: &str, options: &[&str]) -> PyResult<usize> {
    options.iter().position(|o| *o == value).ok_or_else(|| choice_error(argument, value, options))
}

/// `value`'s position among the registry's choices for `argument`.
fn choose_registered(argument: &'static str, value: &str) -> PyResult<usize> {
    let options = registry_choices(argument)
        .ok_or_else(|| pyo3::exceptions::PyValueError::new_err(format!("no curve option named {argument:?}")))?;
    choose(argument, value, options)
}

fn parse_extrapolate(s: &str) -> PyResult<Extrapolate> {
    Ok(EXTRAPOLATE[choose_registered("extrapolate", s)?])
}

fn parse_frame(s: &str) -> PyResult<Frame> {
    Ok(FRAME[choose_registered("frame", s)?])
}

/// Checks a curve option given to a Python constructor (`argument` one of "extrapolate",
/// "frame", "parameterization", "boundary", "interpolation") against the values the curves
/// accept, raising the same `"choice"` error evaluation would.
#[pyfunction]
pub(crate) fn check_option(argument: &str, value: &str) -> PyResult<()> {
    match argument {
        "extrapolate" => choose_registered("extrapolate", value).map(drop),
        "frame" => choose_registered("frame", value).map(drop),
        "parameterization" => choose_registered("parameterization", value).map(drop),
        "interpolation" => choose_registered("interpolation", value).map(drop),
        "boundary" => choose("boundary", value, BOUNDARY).map(drop),
        _ => Err(pyo3::exceptions::PyValueError::new_err(format!("no curve option named {argument:?}"))),
    }
}

/// The method registry (`quatkit::spline::registry::METHODS`) as a list of dicts, one per
/// method in the table's order: `name`, `class`, `params` (each `name`, `kind`, `choices`,
/// `default`, `description`), `continuity` (its label), `continuity_note`, `through_keys`
/// (`"yes"`, `"no"` or the flag that makes it pass through them), `min_keys`, `aligns_keys`,
/// `description`. `quatkit.interpolate.METHODS` holds it; the CLI, the README's method table
/// and the tests read it from there.
#[pyfunction]
pub(crate) fn methods(py: Python<'_>) -> PyResult<Vec<Bound<'_, PyDict>>> {
    registry::METHODS
        .iter()
        .map(|m| {
            let d = PyDict::new(py);
            d.set_item("name", m.name)?;
            d.set_item("class", m.class)?;
            let params = m
                .params
                .iter()
                .map(|p| {
                    let e = PyDict::new(py);
                    let (kind, choices): (&str, &[&str]) = match p.kind {
                        ParamKind::Choice(c) => ("choice", c),
                        ParamKind::Flag => ("flag", &[]),
                        ParamKind::PerKey => ("per_key", &[]),
                        ParamKind::Vectors { .. } => ("vectors", &[]),
                        ParamKind::Quats => ("quats", &[]),
                    };
                    e.set_item("name", p.name)?;
                    e.set_item("kind", kind)?;
                    e.set_item("choices", choices.to_vec())?;
                    match p.default {
                        ParamDefault::Choice(c) => e.set_item("default", c)?,
                        ParamDefault::Flag(f) => e.set_item("default", f)?,
                        ParamDefault::Number(x) => e.set_item("default", x)?,
                        ParamDefault::Required => e.set_item("default", "required")?,
                        _ => e.set_item("default", py.None())?,
                    }
                    e.set_item("description", p.description)?;
                    Ok(e)
                })
                .collect::<PyResult<Vec<_>>>()?;
            d.set_item("params", params)?;
            d.set_item("continuity", m.continuity.label())?;
            d.set_item("continuity_note", m.continuity_note)?;
            let through = match m.through_keys {
                ThroughKeys::Yes => "yes",
                ThroughKeys::No => "no",
                ThroughKeys::WithFlag(flag) => flag,
            };
            d.set_item("through_keys", through)?;
            d.set_item("min_keys", m.min_keys)?;
            d.set_item("aligns_keys", m.aligns_keys)?;
            d.set_item("description", m.description)?;
            Ok(d)
        })
        .collect()
}

impl From<Piecewise<f64>> for Curve {
    fn from(c: Piecewise<f64>) -> Self {
        Curve::F64(c)
    }
}

impl From<Piecewise<f32>> for Curve {
    fn from(c: Piecewise<f32>) -> Self {
        Curve::F32(c)
    }
}

/// Builds a curve from `times` and raw `keys` (n×4), normalizing and (optionally)
/// hemisphere-aligning the keys first, with `$body` the method's builder: the element type
/// comes from `times` through the crate's one `dispatch!`.
macro_rules! build_from_keys {
    ($times:expr, $keys:expr, $align:expr, |$t:ident, $k:ident, $T:ident| $body:expr) => {{
        dispatch!($times, |$T| {
            let ([$t, kflat], []) = views::<$T, _, _>([($times, "times"), ($keys, "keys")], [])?;
            let mut $k = quats(kflat)?;
            spline::align_hemispheres(&mut $k, $align).map_err(kernel_error)?;
            let built: quatkit::Result<Piecewise<$T>> = $body;
            Ok(Spline { curve: built.map_err(kernel_error)?.into() })
        })
    }};
}

/// Runs `$body` with `$c` the built curve and `$T` its element type: the one match on the
/// two precisions that evaluation, knots and controls share.
macro_rules! with_curve {
    ($curve:expr, |$c:ident, $T:ident| $body:expr) => {
        match $curve {
            Curve::F64($c) => {
                type $T = f64;
                $body
            }
            Curve::F32($c) => {
                type $T = f32;
                $body
            }
        }
    };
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
        let p = PARAMETERIZATION[choose_registered("parameterization", parameterization)?];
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
        let boundary = BOUNDARIES[choose("boundary", boundary, BOUNDARY)?];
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
        let interp = INTERPOLATION[choose_registered("interpolation", interpolation)?];
        dispatch!(times, |T| {
            let ([tr, vr, ir, or], []) = views::<T, _, _>(
                [(times, "times"), (values, "values"), (in_tangents, "in_tangents"), (out_tangents, "out_tangents")],
                [],
            )?;
            let c = spline::gltf::build(tr, &quats(vr)?, interp, &quats(ir)?, &quats(or)?).map_err(kernel_error)?;
            Ok(Spline { curve: c.into() })
        })
    }

    /// Rotations at times `t` into `out` (len(t)×4).
    fn eval(&self, py: Python<'_>, t: &Bound<'_, PyAny>, extrapolate: &str, out: &Bound<'_, PyAny>) -> PyResult<()> {
        let mode = parse_extrapolate(extrapolate)?;
        with_curve!(&self.curve, |c, T| {
            let ([ts], [os]) = views::<T, _, _>([(t, "t")], [out])?;
            detach_if_large(py, os.len(), || c.eval(ts, mode, os)).map_err(kernel_error)
        })
    }

    /// The rotation at one time given as a Python number, as a new array of 4 (the per-call
    /// fast path of `Slerp(...)(0.3)`: no arrays made for `t` or the result in Python).
    fn eval_one<'py>(&self, py: Python<'py>, t: f64, extrapolate: &str) -> PyResult<Bound<'py, PyAny>> {
        let mode = parse_extrapolate(extrapolate)?;
        with_curve!(&self.curve, |c, T| {
            let mut q = [0.0 as T; 4];
            c.eval(&[t as T], mode, &mut q).map_err(kernel_error)?;
            Ok(numpy::PyArray1::from_slice(py, &q).into_any())
        })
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
        with_curve!(&self.curve, |c, T| {
            let ([ts], [os]) = views::<T, _, _>([(t, "t")], [out])?;
            detach_if_large(py, os.len(), || c.eval_angular(ts, order, frame, mode, os)).map_err(kernel_error)
        })
    }

    /// The knot times (segment boundaries) as a list of floats.
    fn knots(&self) -> Vec<f64> {
        with_curve!(&self.curve, |c, T| c.knots().iter().map(|&v| <T as Real>::to_f64(v)).collect())
    }

    /// The controls as a flat list (segments × 4 × [x, y, z, w]).
    fn controls(&self) -> Vec<f64> {
        with_curve!(&self.curve, |c, T| {
            c.controls().iter().flat_map(|s| s.iter().flat_map(|q| q.to_array().map(<T as Real>::to_f64))).collect()
        })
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
