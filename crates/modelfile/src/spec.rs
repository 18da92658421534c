//! Reading a model file: the TOML parsed with the spans of its values, every expression parsed
//! into one graph over `t`, `omega`, `a`, the states and the parameters, and the file's rules
//! checked, each error at the line and column of the value it concerns.

use std::collections::BTreeMap;

use roadchaos_expr::{Graph, NodeId, ParseError, parse};
use serde::Deserialize;
use toml::Spanned;

use crate::error::ModelFileError;

/// The largest model file read (bytes).
pub const MAX_FILE: usize = 1 << 20;
/// The most state components.
pub const MAX_STATES: usize = 8;
/// The names every expression may use besides the states and parameters: time, the forcing's
/// frequency and amplitude.
pub const FORCING: [&str; 3] = ["t", "omega", "a"];

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: Option<String>,
    source: Option<String>,
    #[serde(default)]
    parameters: BTreeMap<String, Spanned<f64>>,
    state: Spanned<Vec<RawState>>,
    escape: Spanned<RawMargin>,
    well: Spanned<RawMargin>,
    rest: Option<Spanned<Vec<Spanned<f64>>>>,
    melnikov: Option<RawMelnikov>,
    basin: Option<RawBasin>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBasin {
    state: Spanned<Vec<Spanned<String>>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMelnikov {
    potential: Spanned<String>,
    damping: Spanned<String>,
    forcing: Option<Spanned<String>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawState {
    name: Spanned<String>,
    #[serde(default)]
    unit: Option<String>,
    rate: Spanned<String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RawMargin {
    margin: Spanned<String>,
}

/// One state component of a model file.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// Its name in the equations.
    pub name: String,
    /// Its unit, as the file says (for the tables' headers).
    pub unit: Option<String>,
}

/// An expression of the file: its graph node and where its text starts in the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Located {
    pub node: NodeId,
    pub offset: usize,
}

/// A model file, read and checked (see the crate's documentation for its form).
///
/// The graph's variables are `t`, `omega`, `a` (0, 1, 2), the states (`3..3 + N`) and the
/// parameters after them, in the order of [`parameters`](Self::parameters).
#[derive(Debug, Clone)]
pub struct ModelFile {
    pub(crate) text: String,
    pub(crate) name: Option<String>,
    pub(crate) source: Option<String>,
    pub(crate) states: Vec<State>,
    pub(crate) parameters: Vec<(String, f64)>,
    pub(crate) graph: Graph,
    pub(crate) rates: Vec<Located>,
    pub(crate) escape: Located,
    pub(crate) well: Located,
    pub(crate) rest: Vec<f64>,
    pub(crate) melnikov: Option<Reduction>,
    /// The basin's start of the components after the first two (none: the rest state's).
    pub(crate) basin: Vec<Located>,
}

/// The file's one-degree-of-freedom reduction for the Melnikov criterion: the well
/// coordinate's potential, the damping coefficient and the harmonic forcing's amplitude per
/// unit `a`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Reduction {
    pub potential: Located,
    pub damping: Located,
    pub forcing: Option<Located>,
}

/// Where the characters of a TOML string value start in the file: after its opening quote(s)
/// and the newline a multi-line string drops. `None` for a string with escapes (its
/// characters are not the file's), whose errors then point at the string itself.
fn value_start(text: &str, span: std::ops::Range<usize>, value: &str) -> Option<usize> {
    let raw = text.get(span.clone())?;
    let skip = if raw.starts_with("\"\"\"") || raw.starts_with("'''") {
        3 + usize::from(raw[3..].starts_with('\n'))
    } else {
        1
    };
    let body = raw.get(skip..)?;
    body.starts_with(value).then_some(span.start + skip)
}

impl ModelFile {
    /// Reads a model file's text.
    pub fn parse(text: &str) -> Result<Self, ModelFileError> {
        if text.len() > MAX_FILE {
            return Err(ModelFileError::at(
                text,
                0,
                format!(
                    "the model file has {} bytes, more than {MAX_FILE}",
                    text.len()
                ),
            ));
        }
        let raw: RawFile = toml::from_str(text).map_err(|e| {
            let at = e.span().map_or(0, |s| s.start);
            ModelFileError::at(text, at, e.message().trim().to_owned())
        })?;
        let file = Self::from_raw(text, raw)?;
        // the defaults must give a working oscillator: every check of `instantiate` at load
        file.check_values(&[])?;
        Ok(file)
    }

    fn from_raw(text: &str, raw: RawFile) -> Result<Self, ModelFileError> {
        let err = |offset: usize, m: String| ModelFileError::at(text, offset, m);
        let states_at = raw.state.span().start;
        let raw_states = raw.state.into_inner();
        if raw_states.len() < 2 || raw_states.len() > MAX_STATES {
            return Err(err(
                states_at,
                format!(
                    "{} states: a model has the well coordinate and its rate first, at most {MAX_STATES} in all",
                    raw_states.len()
                ),
            ));
        }
        let mut names: Vec<String> = FORCING.iter().map(|s| s.to_string()).collect();
        let mut states = Vec::new();
        for s in &raw_states {
            check_name(text, &s.name, &names, "state")?;
            names.push(s.name.get_ref().clone());
            states.push(State {
                name: s.name.get_ref().clone(),
                unit: s.unit.clone(),
            });
        }
        let mut parameters = Vec::new();
        for (name, value) in &raw.parameters {
            let at = value.span().start;
            let spanned = Spanned::new(at..at, name.clone());
            check_name(text, &spanned, &names, "parameter")?;
            if !value.get_ref().is_finite() {
                return Err(err(
                    at,
                    format!("parameter {name} = {}: not finite", value.get_ref()),
                ));
            }
            names.push(name.clone());
            parameters.push((name.clone(), *value.get_ref()));
        }
        let refs: Vec<&str> = names.iter().map(String::as_str).collect();
        let mut graph = Graph::new();
        let mut expression = |s: &Spanned<String>| -> Result<Located, ModelFileError> {
            let start = value_start(text, s.span(), s.get_ref());
            let node = parse(s.get_ref(), &refs, &mut graph).map_err(|e: ParseError| {
                let at = start.map_or(s.span().start, |b| b + e.offset);
                err(at, e.message)
            })?;
            Ok(Located {
                node,
                offset: start.unwrap_or(s.span().start),
            })
        };
        let rates = raw_states
            .iter()
            .map(|s| expression(&s.rate))
            .collect::<Result<Vec<_>, _>>()?;
        let escape = expression(&raw.escape.get_ref().margin)?;
        let well = expression(&raw.well.get_ref().margin)?;
        let melnikov = match &raw.melnikov {
            None => None,
            Some(m) => Some(Reduction {
                potential: expression(&m.potential)?,
                damping: expression(&m.damping)?,
                forcing: m.forcing.as_ref().map(&mut expression).transpose()?,
            }),
        };
        let n = states.len();
        let basin = match &raw.basin {
            None => Vec::new(),
            Some(b) => {
                if b.state.get_ref().len() != n - 2 {
                    return Err(err(
                        b.state.span().start,
                        format!(
                            "the basin's state has {} expressions, the model {} states after the first two",
                            b.state.get_ref().len(),
                            n - 2
                        ),
                    ));
                }
                b.state
                    .get_ref()
                    .iter()
                    .map(&mut expression)
                    .collect::<Result<Vec<_>, _>>()?
            }
        };
        let rest = rest_state(text, raw.rest, n)?;
        let file = ModelFile {
            text: text.to_owned(),
            name: raw.name,
            source: raw.source,
            states,
            parameters,
            graph,
            rates,
            escape,
            well,
            rest,
            melnikov,
            basin,
        };
        file.check_dependencies()?;
        Ok(file)
    }

    /// The margins depend on what they may: the escape margin on the state (and parameters)
    /// alone, the well's on the first two components alone.
    fn check_dependencies(&self) -> Result<(), ModelFileError> {
        let n = self.states.len() as u32;
        let forcing = |id: NodeId| (0..3u32).find(|&v| self.graph.depends_on(id, v));
        for (what, m) in [
            ("the escape margin", self.escape),
            ("the well's margin", self.well),
        ] {
            if let Some(v) = forcing(m.node) {
                return Err(ModelFileError::at(
                    &self.text,
                    m.offset,
                    format!(
                        "{what} is a function of the state, not of {}",
                        FORCING[v as usize]
                    ),
                ));
            }
        }
        if let Some(m) = &self.melnikov {
            self.check_reduction(m)?;
        }
        for e in &self.basin {
            // omega, a and the cell's (q, p)
            let allowed = [1, 2, 3, 4];
            let n = self.states.len() as u32;
            if let Some(v) = (0..3 + n)
                .filter(|v| !allowed.contains(v))
                .find(|&v| self.graph.depends_on(e.node, v))
            {
                return Err(ModelFileError::at(
                    &self.text,
                    e.offset,
                    format!(
                        "the basin's start is a function of omega, a and the cell's ({}, {}), not of {}",
                        self.states[0].name,
                        self.states[1].name,
                        self.variable_name(v)
                    ),
                ));
            }
        }
        if let Some(v) = (2..n).find(|&k| self.graph.depends_on(self.well.node, 3 + k)) {
            return Err(ModelFileError::at(
                &self.text,
                self.well.offset,
                format!(
                    "the well's margin reads {}: the unforced well is a region of the first two components ({}, {})",
                    self.states[v as usize].name, self.states[0].name, self.states[1].name
                ),
            ));
        }
        Ok(())
    }

    /// The Melnikov reduction reads what it may: the potential the well coordinate, the
    /// damping nothing but parameters, the forcing `omega` besides them.
    fn check_reduction(&self, m: &Reduction) -> Result<(), ModelFileError> {
        let q = 3u32;
        let n = self.states.len() as u32;
        let reads = |e: Located, allowed: &[u32]| {
            (0..3 + n)
                .filter(|v| !allowed.contains(v))
                .find(|&v| self.graph.depends_on(e.node, v))
                .map(|v| self.variable_name(v))
        };
        let q_name = &self.states[0].name;
        let checks = [
            (
                m.potential,
                vec![q],
                format!("the potential is a function of {q_name} (the well coordinate)"),
            ),
            (
                m.damping,
                vec![],
                "the damping is a number of the parameters".to_owned(),
            ),
        ];
        let forcing = m.forcing.map(|f| {
            (
                f,
                vec![1],
                "the forcing's amplitude is a function of omega and the parameters".to_owned(),
            )
        });
        for (e, allowed, what) in checks.into_iter().chain(forcing) {
            if let Some(name) = reads(e, &allowed) {
                return Err(ModelFileError::at(
                    &self.text,
                    e.offset,
                    format!("{what}, not of {name}"),
                ));
            }
        }
        Ok(())
    }

    /// The name of the graph's variable `v`.
    fn variable_name(&self, v: u32) -> &str {
        let v = v as usize;
        let n = self.states.len();
        if v < 3 {
            FORCING[v]
        } else if v < 3 + n {
            &self.states[v - 3].name
        } else {
            &self.parameters[v - 3 - n].0
        }
    }

    /// The number of state components.
    pub fn dimension(&self) -> usize {
        self.states.len()
    }

    /// The states, in order.
    pub fn states(&self) -> &[State] {
        &self.states
    }

    /// The parameters and their defaults, in the order of their names.
    pub fn parameters(&self) -> &[(String, f64)] {
        &self.parameters
    }

    /// The file's text, as read.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// The model's name, if the file gives one.
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// The model's source (a paper), if the file gives one.
    pub fn source(&self) -> Option<&str> {
        self.source.as_deref()
    }

    /// The rest state, where a sweep starts.
    pub fn rest(&self) -> &[f64] {
        &self.rest
    }

    /// The parameter values with `overrides` applied (an unknown name is an error with the
    /// closest one).
    pub fn values(&self, overrides: &[(&str, f64)]) -> Result<Vec<f64>, String> {
        let mut values: Vec<f64> = self.parameters.iter().map(|p| p.1).collect();
        for (name, v) in overrides {
            let Some(k) = self.parameters.iter().position(|p| p.0 == *name) else {
                let known: Vec<&str> = self.parameters.iter().map(|p| p.0.as_str()).collect();
                return Err(format!(
                    "the model has no parameter {name:?} (its parameters: {})",
                    if known.is_empty() {
                        "none".to_owned()
                    } else {
                        known.join(", ")
                    }
                ));
            };
            if !v.is_finite() {
                return Err(format!("{name} = {v}: not finite"));
            }
            values[k] = *v;
        }
        Ok(values)
    }
}

/// The `rest` state: `n` finite values, zeros where the file gives none.
fn rest_state(
    text: &str,
    rest: Option<Spanned<Vec<Spanned<f64>>>>,
    n: usize,
) -> Result<Vec<f64>, ModelFileError> {
    let err = |offset: usize, m: String| ModelFileError::at(text, offset, m);
    Ok(match rest {
        None => vec![0.0; n],
        Some(r) => {
            let at = r.span().start;
            let values: Vec<f64> = r.get_ref().iter().map(|v| *v.get_ref()).collect();
            if values.len() != n {
                return Err(err(
                    at,
                    format!("rest has {} values, the model {n} states", values.len()),
                ));
            }
            if let Some(bad) = r.get_ref().iter().find(|v| !v.get_ref().is_finite()) {
                return Err(err(
                    bad.span().start,
                    "the rest state must be finite".into(),
                ));
            }
            values
        }
    })
}

/// A state's or parameter's name: an identifier, not taken, not a function's or `pi`.
fn check_name(
    text: &str,
    name: &Spanned<String>,
    taken: &[String],
    what: &str,
) -> Result<(), ModelFileError> {
    let n = name.get_ref();
    let at = name.span().start;
    let valid = n
        .chars()
        .next()
        .is_some_and(|c| c.is_alphabetic() || c == '_')
        && n.chars().all(|c| c.is_alphanumeric() || c == '_');
    let reserved = roadchaos_expr::is_reserved(n);
    if !valid {
        return Err(ModelFileError::at(
            text,
            at,
            format!("{what} name {n:?} is not a name (letters, digits, _)"),
        ));
    }
    if reserved {
        return Err(ModelFileError::at(
            text,
            at,
            format!("{what} name {n:?} is a function's or a constant's"),
        ));
    }
    if taken.contains(n) {
        let why = if FORCING.contains(&n.as_str()) {
            "is the forcing's (t, omega, a)"
        } else {
            "is taken"
        };
        return Err(ModelFileError::at(
            text,
            at,
            format!("{what} name {n:?} {why}"),
        ));
    }
    Ok(())
}
