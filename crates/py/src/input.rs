//! NumPy arrays in: a 1-D series (embedded with `dim` and `delay`) or a 2-D array of points,
//! one per row, as float64 or float32 in any memory order. The engine's structure-of-arrays
//! [`Points`] is the one copy made: a contiguous float64 series is embedded straight from
//! NumPy's buffer, anything else is read element by element into the columns.

use numpy::ndarray::{ArrayViewD, Axis};
use numpy::{PyReadonlyArrayDyn, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::IntoPyDict;
use roadchaos_rqa::Points;

use crate::errors::{InvalidArgument, InvalidType};
use crate::run::{Failure, bad};

/// The embedding of a 1-D series.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Embedding {
    /// Dimension m.
    pub(crate) dim: usize,
    /// Delay τ in samples.
    pub(crate) delay: usize,
}

/// The points of argument `name`: `x` as float64 or float32 arrays are read directly; anything
/// else (a list, an integer array) goes through `numpy.asarray(x, dtype="float64")`.
pub(crate) fn points(name: &str, x: &Bound<'_, PyAny>, e: Embedding) -> PyResult<Points> {
    if let Ok(a) = x.extract::<PyReadonlyArrayDyn<'_, f64>>() {
        if let (1, Ok(slice)) = (a.ndim(), a.as_slice()) {
            return Points::delay_embedding(slice, e.dim, e.delay)
                .map_err(|err| PyErr::from(Failure::from(err)));
        }
        return from_view(name, a.as_array(), e);
    }
    if let Ok(a) = x.extract::<PyReadonlyArrayDyn<'_, f32>>() {
        return from_view(name, a.as_array(), e);
    }
    points(name, &as_float64(name, x)?, e)
}

/// `numpy.asarray(x, dtype="float64")`: a list or an integer array as the engine reads it.
pub(crate) fn as_float64<'py>(name: &str, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let py = x.py();
    PyModule::import(py, "numpy")?
        .getattr("asarray")?
        .call((x,), Some(&[("dtype", "float64")].into_py_dict(py)?))
        .map_err(|err| InvalidType::new_err(format!("{name}: not an array of numbers ({err})")))
}

/// Points from an array view of any element type that widens to `f64`.
fn from_view<T: Copy + Into<f64>>(
    name: &str,
    view: ArrayViewD<'_, T>,
    e: Embedding,
) -> PyResult<Points> {
    let result = match view.ndim() {
        1 => {
            let series: Vec<f64> = view.iter().map(|&v| v.into()).collect();
            Points::delay_embedding(&series, e.dim, e.delay)
        }
        2 => {
            if e.dim != 1 || e.delay != 1 {
                return Err(bad(
                    "dim, delay",
                    (e.dim, e.delay),
                    format!(
                        "{name} is 2-D, one point per row: delay embedding is for a 1-D series (give dim=1, delay=1)"
                    ),
                ));
            }
            let columns = (0..view.shape()[1])
                .map(|d| {
                    view.index_axis(Axis(1), d)
                        .iter()
                        .map(|&v| v.into())
                        .collect()
                })
                .collect();
            Points::from_columns(columns)
        }
        k => {
            return Err(InvalidArgument::new_err(format!(
                "{name}: an array of shape {:?} has {k} dimensions: give a 1-D series or a 2-D array of points, one per row",
                view.shape()
            )));
        }
    };
    result.map_err(|err| PyErr::from(Failure::from(err)))
}
