//! `--model` and its parameters: which oscillator a subcommand runs, and the dispatch to the
//! generic experiments.

use std::path::PathBuf;
use std::sync::OnceLock;

use clap::{Args, ValueEnum};
use roadchaos_model::{HelmholtzThompson, QuarterCarOscillator, Variant, presets};
use roadchaos_modelfile::{ModelFile, SizedOscillator};
use serde_json::{Value, json};

use crate::error::CliError;

/// The oscillators on the command line: a built-in one or a model file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ModelArg {
    /// The paper's quarter car (Eqs 7-8, ε = 1), state [y, v, x2, dx2/dτ], road a cos ωτ.
    QuarterCar,
    /// The Helmholtz-Thompson oscillator x'' + β x' + x − x² = a sin ωt, state [x, dx/dt].
    Helmholtz,
    /// A model file (TOML, docs/models.md).
    File(PathBuf),
}

/// `--model`: `quarter-car`, `helmholtz`, or the path of a model file.
fn model_arg(s: &str) -> Result<ModelArg, String> {
    match s {
        "quarter-car" => Ok(ModelArg::QuarterCar),
        "helmholtz" => Ok(ModelArg::Helmholtz),
        "" => Err("expected quarter-car, helmholtz or a model file (*.toml)".into()),
        path => Ok(ModelArg::File(PathBuf::from(path))),
    }
}

/// A model file read for this run: its text's digest and the parameters it runs with.
#[derive(Debug, Clone)]
struct Loaded {
    file: ModelFile,
    sha256: String,
    values: Vec<(String, f64)>,
}

/// Model variants on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum VariantArg {
    /// Eq. 8 exactly as printed.
    Printed,
    /// Eq. 8 as derived from Eqs 1-2.
    Derived,
}

impl From<VariantArg> for Variant {
    fn from(v: VariantArg) -> Self {
        match v {
            VariantArg::Printed => Variant::AsPrinted,
            VariantArg::Derived => Variant::Derived,
        }
    }
}

/// The options that choose the oscillator, shared by `simulate`, `sweep`, `basin`,
/// `continue` and `bifurcation`.
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// The oscillator: quarter-car (the paper's), helmholtz (Helmholtz-Thompson), or the path
    /// of a model file of 2 to 4 states (TOML; docs/models.md, the gallery in models/).
    #[arg(long, default_value = "quarter-car", value_parser = model_arg, value_name = "quarter-car|helmholtz|FILE")]
    pub model: ModelArg,
    /// A model file's parameter, changed from its default: NAME=VALUE (repeatable).
    #[arg(long = "set", value_name = "NAME=VALUE", allow_hyphen_values = true)]
    set: Vec<String>,
    /// The model file, read once.
    #[arg(skip)]
    loaded: OnceLock<Loaded>,
    /// Quarter car: which Eq. 8 [default: printed].
    #[arg(long, value_enum)]
    variant: Option<VariantArg>,
    /// Helmholtz-Thompson: the damping β [default: 0.1].
    #[arg(long, allow_hyphen_values = true)]
    beta: Option<f64>,
}

/// A model's Melnikov criterion: the built-ins' closed forms, a model file's reduction.
pub enum Criterion {
    /// The quarter car's corrected curve, for this Eq. 8.
    QuarterCar(Variant),
    /// The Helmholtz-Thompson curve at this damping β.
    Helmholtz(f64),
    /// A model file's `[melnikov]` reduction.
    File(Box<roadchaos_modelfile::FileMelnikov>),
}

/// A built oscillator, one arm per model (a model file's by its number of states).
pub enum Model {
    /// The quarter car with the paper's parameters.
    QuarterCar(QuarterCarOscillator),
    /// The Helmholtz-Thompson oscillator.
    Helmholtz(HelmholtzThompson),
    /// A model file's oscillator, at its size.
    File(SizedOscillator),
}

impl ModelArgs {
    /// The quarter car's Eq. 8 (`--variant`, the printed one by default).
    fn variant(&self) -> VariantArg {
        self.variant.unwrap_or(VariantArg::Printed)
    }

    /// The Helmholtz-Thompson damping (`--beta`, 0.1 by default).
    fn beta(&self) -> f64 {
        self.beta.unwrap_or(0.1)
    }

    /// The model file, read and checked once, with `--set` applied (exit 3 for a bad file,
    /// naming its line and column; exit 2 for a bad `--set`).
    fn load(&self, path: &std::path::Path) -> Result<&Loaded, CliError> {
        if let Some(l) = self.loaded.get() {
            return Ok(l);
        }
        let shown = path.display();
        let fail = |e: std::io::Error| CliError::input(format!("--model {shown}: {e}"));
        let mut text = Vec::new();
        // at most one byte past the limit: a FIFO or /dev/zero is not read for ever
        std::io::Read::read_to_end(
            &mut std::io::Read::take(
                std::fs::File::open(path).map_err(fail)?,
                roadchaos_modelfile::MAX_FILE as u64 + 1,
            ),
            &mut text,
        )
        .map_err(fail)?;
        if text.len() > roadchaos_modelfile::MAX_FILE {
            return Err(CliError::input(format!(
                "--model {shown}: more than a model file's {} bytes",
                roadchaos_modelfile::MAX_FILE
            )));
        }
        let text = String::from_utf8(text)
            .map_err(|_| CliError::input(format!("--model {shown}: not UTF-8 text")))?;
        let file = ModelFile::parse(&text)
            .map_err(|e| CliError::input(format!("--model {shown}: {e}")))?;
        let mut overrides = Vec::new();
        for s in &self.set {
            let bad =
                || CliError::usage(format!("--set {s:?}: expected NAME=VALUE, e.g. beta=0.2"));
            let (name, value) = s.split_once('=').ok_or_else(bad)?;
            let value: f64 = value.trim().parse().map_err(|_| bad())?;
            overrides.push((name.trim().to_owned(), value));
        }
        let refs: Vec<(&str, f64)> = overrides.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        let values = file
            .values(&refs)
            .map_err(|m| CliError::usage(format!("--set: {m}")))?;
        let values = file
            .parameters()
            .iter()
            .map(|p| p.0.clone())
            .zip(values)
            .collect();
        let sha256 = roadchaos_files::sha256_hex(text.as_bytes());
        Ok(self.loaded.get_or_init(|| Loaded {
            file,
            sha256,
            values,
        }))
    }

    /// Builds the oscillator, refusing bad parameters and an option of another model.
    pub fn build(&self) -> Result<Model, CliError> {
        match (&self.model, self.variant, self.beta) {
            (ModelArg::QuarterCar | ModelArg::File(_), _, Some(b)) => {
                return Err(CliError::usage(format!(
                    "--beta {b}: the damping of --model helmholtz; the quarter car's parameters are the paper's, a model file's are set with --set"
                )));
            }
            (ModelArg::Helmholtz | ModelArg::File(_), Some(_), _) => {
                return Err(CliError::usage(
                    "--variant: a choice of the quarter car's Eq. 8; give --model quarter-car",
                ));
            }
            _ => {}
        }
        if !self.set.is_empty() && !matches!(self.model, ModelArg::File(_)) {
            return Err(CliError::usage(
                "--set: a model file's parameter; the built-in models take --beta (helmholtz) or --variant (quarter-car)",
            ));
        }
        match &self.model {
            ModelArg::QuarterCar => {
                QuarterCarOscillator::new(presets::PAPER, self.variant().into())
                    .map(Model::QuarterCar)
                    .map_err(CliError::usage)
            }
            ModelArg::Helmholtz => HelmholtzThompson::new(self.beta())
                .map(Model::Helmholtz)
                .map_err(|e| CliError::usage(format!("--beta {}: {e}", self.beta()))),
            ModelArg::File(path) => self.build_file(path),
        }
    }

    /// The model's Melnikov criterion, its options checked as [`build`](Self::build) checks
    /// them; a model file without a `[melnikov]` section is refused.
    pub fn criterion(&self) -> Result<Criterion, CliError> {
        self.build()?;
        match &self.model {
            ModelArg::QuarterCar => Ok(Criterion::QuarterCar(self.variant().into())),
            ModelArg::Helmholtz => Ok(Criterion::Helmholtz(self.beta())),
            ModelArg::File(path) => {
                let l = self.load(path)?;
                let values: Vec<(&str, f64)> =
                    l.values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
                let shown = path.display();
                match roadchaos_modelfile::FileMelnikov::new(&l.file, &values) {
                    Ok(Some(m)) => Ok(Criterion::File(Box::new(m))),
                    Ok(None) => Err(CliError::input(format!(
                        "--model {shown}: no [melnikov] section (the potential and damping of the well coordinate the criterion needs; docs/models.md)"
                    ))),
                    Err(e) => Err(CliError::usage(format!(
                        "--model {shown} with --set: {}",
                        e.message
                    ))),
                }
            }
        }
    }

    /// A model file's oscillator at its size.
    fn build_file(&self, path: &std::path::Path) -> Result<Model, CliError> {
        let l = self.load(path)?;
        let values: Vec<(&str, f64)> = l.values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        let states = l.file.dimension();
        if !SizedOscillator::STATES.contains(&states) {
            return Err(CliError::input(format!(
                "--model {}: {states} states; the command line runs model files of {} to {} states",
                path.display(),
                SizedOscillator::STATES.start(),
                SizedOscillator::STATES.end()
            )));
        }
        // the defaults passed the file's checks: what fails now is --set's
        SizedOscillator::new(&l.file, &values)
            .map(Model::File)
            .map_err(|e| {
                CliError::usage(format!(
                    "--model {} with --set: {}",
                    path.display(),
                    e.message
                ))
            })
    }

    /// The model that a sidecar's [`describe`](Self::describe) names, rebuilt: a built-in's
    /// options, or a model file from the text it records (its SHA-256 checked) with its
    /// parameters; refused (exit 3, naming `what`) unless it describes itself the same way.
    pub fn from_description(v: &Value, what: &str) -> Result<Self, CliError> {
        let bad = |why: String| CliError::input(format!("{what}: its model {why}"));
        let mut m = ModelArgs {
            model: ModelArg::QuarterCar,
            set: Vec::new(),
            loaded: OnceLock::new(),
            variant: None,
            beta: None,
        };
        match v["model"].as_str() {
            Some("quarter-car") => {
                m.variant = Some(match v["variant"].as_str() {
                    Some("AsPrinted") => VariantArg::Printed,
                    Some("Derived") => VariantArg::Derived,
                    other => return Err(bad(format!("names no Eq. 8 ({other:?})"))),
                });
            }
            Some("helmholtz") => {
                m.model = ModelArg::Helmholtz;
                m.beta = Some(
                    v["beta"]
                        .as_f64()
                        .ok_or_else(|| bad("has no beta".into()))?,
                );
            }
            Some("file") => {
                let text = v["text"]
                    .as_str()
                    .ok_or_else(|| bad("records no text".into()))?;
                let sha256 = roadchaos_files::sha256_hex(text.as_bytes());
                if v["sha256"].as_str() != Some(sha256.as_str()) {
                    return Err(bad("file's text does not match its SHA-256".into()));
                }
                let file =
                    ModelFile::parse(text).map_err(|e| bad(format!("file does not parse: {e}")))?;
                let recorded = v["parameters"].as_object();
                let refs: Vec<(&str, f64)> = recorded
                    .into_iter()
                    .flatten()
                    .filter_map(|(n, x)| Some((n.as_str(), x.as_f64()?)))
                    .collect();
                let values = file
                    .values(&refs)
                    .map_err(|e| bad(format!("parameters: {e}")))?;
                let names = file.parameters().iter().map(|p| p.0.clone());
                let values = names.zip(values).collect();
                m.model = ModelArg::File(PathBuf::from(v["path"].as_str().unwrap_or_default()));
                let _ = m.loaded.set(Loaded {
                    file,
                    sha256,
                    values,
                });
            }
            other => return Err(bad(format!("is not one this program runs ({other:?})"))),
        }
        if m.describe() != *v {
            return Err(bad("is not described as it rebuilds (edited?)".into()));
        }
        Ok(m)
    }

    /// The model's description for a JSON sidecar.
    pub fn describe(&self) -> Value {
        match &self.model {
            ModelArg::QuarterCar => {
                let p = presets::PAPER;
                let variant: Variant = self.variant().into();
                json!({
                    "model": "quarter-car",
                    "equations": "Eqs 7-8 with epsilon = 1, state [y, v, x2, dx2/dtau], time tau = A1 t, road x0 = a cos(omega tau)",
                    "variant": format!("{variant:?}"),
                    "C1": p.c1, "C2": p.c2, "A1": p.a1, "A2": p.a2, "A3": p.a3, "M": p.m_ratio,
                    "escape": "|y| rises through 2 y_s, y_s = 1/sqrt(-A3)",
                    "well": "|y| < y_s and v^2/2 + V(y) < V(y_s)",
                    "time_unit": "tau = A1 t",
                })
            }
            ModelArg::Helmholtz => json!({
                "model": "helmholtz",
                "equations": "x'' + beta x' + x - x^2 = a sin(omega t), state [x, dx/dt]",
                "beta": self.beta(),
                "escape": "x rises through 2 (twice the saddle x_s = 1)",
                "well": "x < 1 and v^2/2 + x^2/2 - x^3/3 < 1/6",
                "time_unit": "t",
            }),
            ModelArg::File(path) => match self.loaded.get() {
                Some(l) => json!({
                    "model": "file",
                    "path": path.display().to_string(),
                    "name": l.file.name(),
                    "source": l.file.source(),
                    "sha256": l.sha256,
                    "parameters": l.values.iter().map(|(n, v)| (n.clone(), json!(v))).collect::<serde_json::Map<_, _>>(),
                    "states": l.file.states().iter().map(|s| s.name.clone()).collect::<Vec<_>>(),
                    "text": l.file.text(),
                    "time_unit": "t",
                }),
                None => json!({ "model": "file", "path": path.display().to_string() }),
            },
        }
    }

    /// The model in a few words, for a plot's title.
    pub fn short_name(&self) -> String {
        match &self.model {
            ModelArg::QuarterCar => match Variant::from(self.variant()) {
                Variant::AsPrinted => "quarter car, Eq. 8 as printed".into(),
                Variant::Derived => "quarter car, Eq. 8 derived".into(),
            },
            ModelArg::Helmholtz => format!("Helmholtz-Thompson, β = {}", self.beta()),
            ModelArg::File(path) => match self.loaded.get().and_then(|l| l.file.name()) {
                Some(name) => name.to_owned(),
                None => path.display().to_string(),
            },
        }
    }

    /// The names of the first two state components (a model file's; `y`, `v` or `x`, `v`).
    fn well_names(&self) -> (String, String) {
        match (&self.model, self.loaded.get()) {
            (ModelArg::File(_), Some(l)) => (
                l.file.states()[0].name.clone(),
                l.file.states()[1].name.clone(),
            ),
            (ModelArg::Helmholtz, _) => ("x".into(), "v".into()),
            _ => ("y".into(), "v".into()),
        }
    }

    /// The axis labels of this model's plots: the forcing amplitude, and the basin's two
    /// initial coordinates.
    pub fn plot_labels(&self) -> (&'static str, String, String) {
        match &self.model {
            ModelArg::QuarterCar => (
                amplitude_label("quarter-car"),
                "initial y [units of a]".into(),
                "initial v = dy/dτ [units of a]".into(),
            ),
            ModelArg::Helmholtz => (
                amplitude_label("helmholtz"),
                "initial x".into(),
                "initial v = dx/dt".into(),
            ),
            ModelArg::File(_) => {
                let (q, p) = self.well_names();
                (
                    amplitude_label("file"),
                    format!("initial {q}"),
                    format!("initial {p}"),
                )
            }
        }
    }

    /// The names of the well coordinate and its rate in file headers (`y0`/`v0`, `x0`/`v0`).
    pub fn basin_names(&self) -> (String, String) {
        let (q, p) = self.well_names();
        (format!("{q}0"), format!("{p}0"))
    }
}

/// The forcing amplitude's axis label for a model, by the name its description records
/// (`"model"`: `quarter-car`, `helmholtz` or `file`).
pub fn amplitude_label(model: &str) -> &'static str {
    match model {
        "helmholtz" => "forcing amplitude F",
        "file" => "forcing amplitude a",
        _ => "road amplitude a",
    }
}

/// Runs `$body` with `$osc` bound to the built oscillator, whatever its state size.
macro_rules! with_model {
    ($model:expr, $osc:ident => $body:expr) => {
        match $model {
            $crate::models::Model::QuarterCar(ref $osc) => $body,
            $crate::models::Model::Helmholtz(ref $osc) => $body,
            $crate::models::Model::File(roadchaos_modelfile::SizedOscillator::Two(ref $osc)) => {
                $body
            }
            $crate::models::Model::File(roadchaos_modelfile::SizedOscillator::Three(ref $osc)) => {
                $body
            }
            $crate::models::Model::File(roadchaos_modelfile::SizedOscillator::Four(ref $osc)) => {
                $body
            }
        }
    };
}
pub(crate) use with_model;
