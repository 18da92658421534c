//! `surrogate_test`: every measure of a series against its distribution over surrogates
//! (shuffles, Fourier phases, AAFT, IAAFT, twins), as `roadchaos rqa --surrogates N` computes it.

use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_rqa::surrogates::{Kind, QUANTILE_LEVELS};
use roadchaos_rqa::{Measures, SurrogateInput, SurrogateMethod, surrogate_test as test_of};

use crate::analysis::put_measures;
use crate::input::{as_float64, points};
use crate::options::{Options, THRESHOLD, embedding, engine, settings, threads};
use crate::run::{Failure, bad, interruptible};

/// The surrogate kinds by name (`kind=`), as `--surrogate-kind` names them.
const KINDS: [&str; 6] = ["shuffle", "block-shuffle", "phase", "aaft", "iaaft", "twin"];

/// `kind=` and its parameters into a method.
fn method(o: &mut Options<'_>) -> PyResult<SurrogateMethod> {
    let which = o.choice("kind", &KINDS, 4)?;
    let block_len = o.count("block_len")?;
    let tolerance: f64 = o.or("iaaft_tolerance", "a number", 1e-8)?;
    let iterations = o.count("iaaft_iterations")?.unwrap_or(1000);
    let separation = o.count("twin_separation")?.unwrap_or(1);
    if block_len.is_some() && which != 1 {
        return Err(bad(
            "block_len",
            block_len.unwrap_or(0),
            format!("is for kind='block-shuffle', not kind='{}'", KINDS[which]),
        ));
    }
    let kind = match which {
        0 => Kind::Shuffle,
        1 => match block_len {
            Some(len) if len >= 1 => Kind::BlockShuffle { len },
            Some(len) => return Err(bad("block_len", len, "a block holds at least 1 value")),
            None => {
                return Err(bad(
                    "kind",
                    "block-shuffle",
                    "needs block_len=L (values per block)",
                ));
            }
        },
        2 => Kind::PhaseRandomised,
        3 => Kind::Aaft,
        4 => {
            if !(tolerance.is_finite() && tolerance >= 0.0) || iterations == 0 {
                return Err(bad(
                    "iaaft_tolerance, iaaft_iterations",
                    (tolerance, iterations),
                    "need a finite tolerance >= 0 and at least 1 iteration",
                ));
            }
            Kind::Iaaft {
                tolerance,
                max_iterations: iterations,
            }
        }
        _ => {
            return Ok(SurrogateMethod::Twin {
                min_separation: separation,
            });
        }
    };
    Ok(SurrogateMethod::Series(kind))
}

/// Every measure of `x` against `n` surrogates (each analysed with the same options; a relative
/// threshold is resolved on each): a dict with `observed` (the measures of `x`), `measures`
/// (per measure: `observed`, `mean`, `std`, `quantiles` at `quantile_levels`, the rank
/// p-values `p_greater`, `p_less`, `p_two_sided` and `z`, None where the surrogates all
/// agree), `surrogates` (columns: `seed`, `epsilon`, every measure, `iterations`,
/// `spectral_error`), `points_with_twins` (twin surrogates).
#[pyfunction]
#[pyo3(signature = (x, n, **options))]
pub(crate) fn surrogate_test<'py>(
    py: Python<'py>,
    x: &Bound<'py, PyAny>,
    n: usize,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let mut o = Options::new("surrogate_test", options);
    let s = settings(&mut o, THRESHOLD)?;
    let eng = engine(&mut o)?;
    let t = threads(&mut o)?;
    let e = embedding(&mut o)?;
    let m = method(&mut o)?;
    let seed: u64 = o.or("seed", "an integer >= 0", 1)?;
    o.finish()?;
    if n == 0 {
        return Err(bad(
            "n",
            0,
            "a test needs at least 1 surrogate (199 give p-values down to 0.005)",
        ));
    }
    let p = points("x", x, e)?;
    // a 1-D series (any dtype, or a list) is surrogated as a series and embedded after; a 2-D
    // array as points
    let as_f64 = as_float64("x", x)?;
    let series: Option<Vec<f64>> = as_f64
        .extract::<numpy::PyReadonlyArray1<'py, f64>>()
        .ok()
        .map(|a| a.as_array().to_vec());
    let test = interruptible(py, t, |progress| {
        let input = match &series {
            Some(v) => SurrogateInput::Series {
                x: v,
                dim: e.dim,
                delay: e.delay,
            },
            None => SurrogateInput::Points(&p),
        };
        test_of(input, m, n, seed, &s, eng, progress).map_err(Failure::from)
    })?;
    let d = PyDict::new(py);
    let observed = PyDict::new(py);
    put_measures(&observed, &test.observed.measures)?;
    observed.set_item("epsilon", test.observed.epsilon)?;
    d.set_item("observed", observed)?;
    let measures = PyDict::new(py);
    for (name, sig) in test.significance() {
        let one = PyDict::new(py);
        one.set_item("observed", sig.observed)?;
        one.set_item("mean", sig.mean)?;
        one.set_item("std", sig.std)?;
        one.set_item("quantiles", sig.quantiles.to_vec().into_pyarray(py))?;
        one.set_item("p_greater", sig.p_greater)?;
        one.set_item("p_less", sig.p_less)?;
        one.set_item("p_two_sided", sig.p_two_sided)?;
        one.set_item("z", sig.z)?;
        measures.set_item(name, one)?;
    }
    d.set_item("measures", measures)?;
    d.set_item("quantile_levels", QUANTILE_LEVELS.to_vec().into_pyarray(py))?;
    let runs = PyDict::new(py);
    let seeds: Vec<u64> = test.surrogates.iter().map(|r| r.seed).collect();
    runs.set_item("seed", seeds.into_pyarray(py))?;
    let eps: Vec<f64> = test.surrogates.iter().map(|r| r.epsilon).collect();
    runs.set_item("epsilon", eps.into_pyarray(py))?;
    for (k, name) in Measures::NAMES.iter().enumerate() {
        let v: Vec<f64> = test
            .surrogates
            .iter()
            .map(|r| r.measures.values()[k])
            .collect();
        runs.set_item(*name, v.into_pyarray(py))?;
    }
    let its: Vec<u64> = test
        .surrogates
        .iter()
        .map(|r| r.iterations as u64)
        .collect();
    runs.set_item("iterations", its.into_pyarray(py))?;
    let spectral: Vec<f64> = test
        .surrogates
        .iter()
        .map(|r| r.spectral_error.unwrap_or(f64::NAN))
        .collect();
    runs.set_item("spectral_error", spectral.into_pyarray(py))?;
    d.set_item("surrogates", runs)?;
    d.set_item("points_with_twins", test.points_with_twins)?;
    Ok(d)
}
