//! Borrowing numpy arrays as slices for one kernel call, cheaply.
//!
//! The `numpy` crate's `try_readonly`/`try_readwrite` keep a process-wide table of live
//! borrows (a hash-map lookup and insert per array, and again on release): measured at
//! ~100 ns per array, which was most of the ~450 ns a one-rotation kernel call cost. A kernel
//! call here needs much less: every array is C-contiguous in the kernel's dtype, the outputs
//! are writeable, and no output overlaps another array of the same call. [`views`] checks
//! exactly that from the array headers and hands out plain slices for the call's duration.
//!
//! The arrays stay alive (the caller holds references to them) and cannot be resized (numpy
//! refuses to resize an array that other references point to). Like numpy's own ufuncs, a
//! kernel that runs with the GIL released does not guard against another Python thread
//! writing the same memory at the same time.
//!
//! This module and [`crate::new_array`] are the bindings' only unsafe code (the workspace
//! denies it elsewhere): numpy's array headers and buffers are reached through its C API.
#![allow(unsafe_code)]

use numpy::npyffi::{self, NPY_ARRAY_WRITEABLE};
use numpy::{Element, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;

/// The typed, C-contiguous array behind `a`, or the error naming `name`.
fn typed<'a, 'py, T: Element>(a: &'a Bound<'py, PyAny>, name: &str) -> PyResult<&'a Bound<'py, PyArrayDyn<T>>> {
    let arr = a
        .cast::<PyArrayDyn<T>>()
        .map_err(|_| PyTypeError::new_err(format!("`{name}` must be a numpy array of the kernel's dtype")))?;
    if !arr.is_c_contiguous() {
        return Err(PyValueError::new_err(format!("`{name}` must be C-contiguous")));
    }
    Ok(arr)
}

fn writeable<T: Element>(arr: &Bound<'_, PyArrayDyn<T>>) -> bool {
    // SAFETY: `arr` is a live numpy array (checked by the cast) and we hold the GIL.
    unsafe { (*npyffi::_PyArray_GET_ITEM_DATA(arr.as_array_ptr())).flags & NPY_ARRAY_WRITEABLE != 0 }
}

/// Start pointer and element count of a contiguous array.
fn raw<T: Element>(arr: &Bound<'_, PyArrayDyn<T>>) -> (*mut T, usize) {
    (arr.data(), arr.len())
}

fn overlaps<T>((p, n): (*mut T, usize), (q, m): (*mut T, usize)) -> bool {
    let size = std::mem::size_of::<T>();
    let (a0, b0) = (p as usize, q as usize);
    n > 0 && m > 0 && a0 < b0 + m * size && b0 < a0 + n * size
}

/// # Safety
/// `(p, n)` must describe `n` initialized elements that stay valid and are not written
/// through another reference for `'a`.
unsafe fn shared<'a, T>((p, n): (*mut T, usize)) -> &'a [T] {
    if n == 0 {
        &[]
    } else {
        // SAFETY: forwarded to the caller.
        unsafe { std::slice::from_raw_parts(p, n) }
    }
}

/// # Safety
/// As [`shared`], and no other reference to the elements may exist for `'a`.
unsafe fn exclusive<'a, T>((p, n): (*mut T, usize)) -> &'a mut [T] {
    if n == 0 {
        &mut []
    } else {
        // SAFETY: forwarded to the caller.
        unsafe { std::slice::from_raw_parts_mut(p, n) }
    }
}

/// The input slices and output slices of one call.
pub(crate) type Slices<'a, T, const N: usize, const M: usize> = ([&'a [T]; N], [&'a mut [T]; M]);

/// Slices over the inputs `ins` (each with its parameter name) and the outputs `outs` of
/// one kernel call: each array must be C-contiguous of element type `T`, each output
/// writeable, and no output may share memory with any other array of the call.
// The outputs are `&mut` out of `&Bound`: numpy arrays are shared Python objects; what makes
// each slice unique is the overlap check below, not the borrow of the handle.
#[allow(clippy::mut_from_ref)]
pub(crate) fn views<'a, T: Element, const N: usize, const M: usize>(
    ins: [(&'a Bound<'_, PyAny>, &str); N],
    outs: [&'a Bound<'_, PyAny>; M],
) -> PyResult<Slices<'a, T, N, M>> {
    let mut rin = [(std::ptr::null_mut(), 0); N];
    for (slot, (a, name)) in rin.iter_mut().zip(ins) {
        *slot = raw(typed::<T>(a, name)?);
    }
    let mut rout = [(std::ptr::null_mut(), 0); M];
    for (slot, a) in rout.iter_mut().zip(outs) {
        let arr = typed::<T>(a, "out")?;
        if !writeable(arr) {
            return Err(PyValueError::new_err("`out` must be a writeable array"));
        }
        *slot = raw(arr);
    }
    for (j, &o) in rout.iter().enumerate() {
        let clash = rin.iter().any(|&i| overlaps(o, i)) || rout.iter().skip(j + 1).any(|&p| overlaps(o, p));
        if clash {
            return Err(PyValueError::new_err("`out` must not overlap the inputs"));
        }
    }
    // SAFETY: every range is a live, contiguous numpy buffer of `T` held by the caller for
    // 'a; the output ranges overlap nothing else handed out here, so the `&mut` are unique.
    Ok((rin.map(|r| unsafe { shared(r) }), rout.map(|r| unsafe { exclusive(r) })))
}

/// A slice over one input array that no output of the call can alias (a call without
/// outputs, or an optional input of a call whose outputs the Python layer has just made).
pub(crate) fn input<'a, T: Element>(a: &'a Bound<'_, PyAny>, name: &str) -> PyResult<&'a [T]> {
    let ([s], []) = views::<T, 1, 0>([(a, name)], [])?;
    Ok(s)
}

/// Checks that none of the arrays in `outs` shares memory with one in `others`, whatever
/// their element types (index outputs of `usize` beside float arrays). Non-arrays are left
/// to the typed checks, which reject them.
pub(crate) fn check_apart(outs: &[&Bound<'_, PyAny>], others: &[&Bound<'_, PyAny>]) -> PyResult<()> {
    fn bytes(a: &Bound<'_, PyAny>) -> Option<(*mut u8, usize)> {
        let arr = a.cast::<numpy::PyUntypedArray>().ok()?;
        // SAFETY: a live numpy array; `nbytes` of a contiguous array is its whole buffer.
        let data = unsafe { (*npyffi::_PyArray_GET_ITEM_DATA(arr.as_array_ptr())).data } as *mut u8;
        let itemsize = arr.dtype().itemsize();
        Some((data, arr.len() * itemsize))
    }
    for o in outs {
        let Some(ob) = bytes(o) else { continue };
        if others.iter().filter_map(|a| bytes(a)).any(|a| overlaps(ob, a)) {
            return Err(PyValueError::new_err("`out` must not overlap the inputs"));
        }
    }
    Ok(())
}
