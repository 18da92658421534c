//! The command line's tables (`roadchaos-files`) as dicts of columns: the CSV's headers (units
//! in brackets) as keys, integers as int64 arrays, numbers as float64 arrays at full precision
//! (NaN in an empty cell), labels as lists of str (None in an empty cell). The Python layer
//! turns such a dict into a `pandas.DataFrame` on request.

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_files::{Column, Csv};

/// `csv` as a dict of columns, in the file's column order.
pub(crate) fn table<'py>(py: Python<'py>, csv: &Csv) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (name, column) in csv.header().iter().zip(csv.columns()) {
        match column {
            Column::Int(v) => d.set_item(name, v.into_pyarray(py))?,
            Column::Float(v) => d.set_item(name, v.into_pyarray(py))?,
            Column::Label(v) => d.set_item(name, v)?,
        }
    }
    Ok(d)
}
