//! `model=`: the paper's quarter car, the Helmholtz-Thompson oscillator or a model file, built
//! from the keyword options as `roadchaos --model` builds it, and the macros that run generic
//! code at the built model's state size.

use pyo3::prelude::*;
use roadchaos_model::{HelmholtzThompson, QuarterCarOscillator, Variant, presets};
use roadchaos_modelfile::{ModelFile, SizedOscillator};

use crate::options::Options;
use crate::run::bad;

/// A built oscillator, one arm per model (a model file's by its number of states).
pub(crate) enum Model {
    QuarterCar(QuarterCarOscillator),
    Helmholtz(HelmholtzThompson),
    File(SizedOscillator),
}

/// Runs `$body` with `$osc` bound to the model's oscillator, whatever its state size.
macro_rules! with_model {
    ($model:expr, $osc:ident => $body:expr) => {
        match $model {
            $crate::model::Model::QuarterCar(ref $osc) => $body,
            $crate::model::Model::Helmholtz(ref $osc) => $body,
            $crate::model::Model::File(roadchaos_modelfile::SizedOscillator::Two(ref $osc)) => {
                $body
            }
            $crate::model::Model::File(roadchaos_modelfile::SizedOscillator::Three(ref $osc)) => {
                $body
            }
            $crate::model::Model::File(roadchaos_modelfile::SizedOscillator::Four(ref $osc)) => {
                $body
            }
        }
    };
}
pub(crate) use with_model;

/// `model=` (`quarter-car`, `helmholtz`, or the path of a model file), `model_text=` (a model
/// file's text), `parameters=` (a model file's parameters by name, as `--set`), `variant=`
/// (`printed`, `derived`: which Eq. 8) and `beta=` (Helmholtz-Thompson's damping).
pub(crate) fn model(o: &mut Options<'_>) -> PyResult<Model> {
    let path: Option<std::path::PathBuf> = o.get(
        "model",
        "\"quarter-car\", \"helmholtz\" or the path of a model file",
    )?;
    let text: Option<String> = o.get("model_text", "the text of a model file (TOML)")?;
    let parameters: Option<std::collections::BTreeMap<String, f64>> =
        o.get("parameters", "a dict of parameter names and numbers")?;
    let variant = match o.choice("variant", &["printed", "derived"], 0)? {
        0 => Variant::AsPrinted,
        _ => Variant::Derived,
    };
    let beta: Option<f64> = o.get("beta", "a number")?;
    let builtin = path
        .as_ref()
        .and_then(|p| p.to_str())
        .filter(|p| ["quarter-car", "helmholtz"].contains(p));
    let file = match (&path, text, builtin) {
        (Some(_), Some(_), _) => {
            return Err(bad(
                "model_text",
                "...",
                "give model= or model_text=, not both",
            ));
        }
        (_, Some(t), _) => Some(("model_text", t)),
        (Some(p), None, None) => {
            let t =
                std::fs::read_to_string(p).map_err(|e| bad("model", p.display().to_string(), e))?;
            Some(("model", t))
        }
        _ => None,
    };
    let Some((key, text)) = file else {
        if parameters.is_some() {
            return Err(bad(
                "parameters",
                "{...}",
                "a model file's; the built-in models take beta= or variant=",
            ));
        }
        return match builtin {
            Some("helmholtz") => {
                let beta = beta.unwrap_or(0.1);
                HelmholtzThompson::new(beta)
                    .map(Model::Helmholtz)
                    .map_err(|e| bad("beta", beta, e))
            }
            _ => QuarterCarOscillator::new(presets::PAPER, variant)
                .map(Model::QuarterCar)
                .map_err(|e| bad("model", "quarter-car", e)),
        };
    };
    if let Some(b) = beta {
        return Err(bad(
            "beta",
            b,
            "Helmholtz-Thompson's damping; a model file's parameters are set with parameters=",
        ));
    }
    let shown = path
        .as_ref()
        .map_or_else(|| "<text>".to_owned(), |p| p.display().to_string());
    let file = ModelFile::parse(&text).map_err(|e| bad(key, &shown, e))?;
    let overrides: Vec<(&str, f64)> = parameters
        .iter()
        .flatten()
        .map(|(k, v)| (k.as_str(), *v))
        .collect();
    if !SizedOscillator::STATES.contains(&file.dimension()) {
        return Err(bad(
            key,
            &shown,
            format!(
                "{} states; model files of {} to {} states run here",
                file.dimension(),
                SizedOscillator::STATES.start(),
                SizedOscillator::STATES.end()
            ),
        ));
    }
    // the defaults passed the file's checks: what fails now is parameters='s
    SizedOscillator::new(&file, &overrides)
        .map(Model::File)
        .map_err(|e| bad("parameters", "{...}", e.message))
}

/// A number option that must be finite and > 0.
pub(crate) fn positive(o: &mut Options<'_>, key: &'static str, default: f64) -> PyResult<f64> {
    let v = o.or(key, "a number", default)?;
    if !(v.is_finite() && v > 0.0) {
        return Err(bad(key, v, "must be finite and > 0"));
    }
    Ok(v)
}

/// Runs `$run::<_, N, M, A>($osc, ...)` at the model's sizes: `N` states, `M = 2N` for the
/// eight-lane batches, `A = N (N + 1)` for the variational system.
macro_rules! with_sizes {
    ($model:expr, $run:ident ( $($arg:expr),* )) => {
        match $model {
            $crate::model::Model::QuarterCar(ref osc) => $run::<_, 4, 8, 20>(osc, $($arg),*),
            $crate::model::Model::Helmholtz(ref osc) => $run::<_, 2, 4, 6>(osc, $($arg),*),
            $crate::model::Model::File(roadchaos_modelfile::SizedOscillator::Two(ref osc)) => {
                $run::<_, 2, 4, 6>(osc, $($arg),*)
            }
            $crate::model::Model::File(roadchaos_modelfile::SizedOscillator::Three(ref osc)) => {
                $run::<_, 3, 6, 12>(osc, $($arg),*)
            }
            $crate::model::Model::File(roadchaos_modelfile::SizedOscillator::Four(ref osc)) => {
                $run::<_, 4, 8, 20>(osc, $($arg),*)
            }
        }
    };
}
pub(crate) use with_sizes;
