//! Shared by the fuzz targets: reading floats of arbitrary bit patterns out of the input, and
//! the property every kernel must keep (an error, or finite outputs).

use quatkit::Real;

/// Reads the input as a control byte stream plus f64 or f32 bit patterns (NaN, inf,
/// subnormals and all), little-endian.
pub struct Input<'a> {
    pub data: &'a [u8],
}

impl<'a> Input<'a> {
    pub fn byte(&mut self) -> u8 {
        match self.data.split_first() {
            Some((&b, rest)) => {
                self.data = rest;
                b
            }
            None => 0,
        }
    }

    pub fn floats64(&mut self, n: usize) -> Vec<f64> {
        (0..n)
            .map(|_| {
                let mut b = [0u8; 8];
                for x in b.iter_mut() {
                    *x = self.byte();
                }
                f64::from_le_bytes(b)
            })
            .collect()
    }

    #[allow(dead_code)]
    pub fn floats32(&mut self, n: usize) -> Vec<f32> {
        (0..n)
            .map(|_| {
                let mut b = [0u8; 4];
                for x in b.iter_mut() {
                    *x = self.byte();
                }
                f32::from_le_bytes(b)
            })
            .collect()
    }
}

/// The contract of a kernel call on arbitrary input: it returned an error, or every output
/// value is finite (and if any input was non-finite, it must have been an error).
pub fn check<T: Real>(name: &str, inputs_finite: bool, result: quatkit::Result<()>, outputs: &[&[T]]) {
    match result {
        Err(_) => {}
        Ok(()) => {
            assert!(inputs_finite, "{name}: accepted non-finite input");
            for out in outputs {
                assert!(out.iter().all(|x| x.is_finite()), "{name}: non-finite output from finite input");
            }
        }
    }
}

pub fn finite<T: Real>(xs: &[T]) -> bool {
    xs.iter().all(|x| x.is_finite())
}
