//! Keyword options: read by name from the call's `**options`, each checked where it is read,
//! with the same rules and the same words as the command line's flags (`roadchaos rqa
//! --help`). An option nobody reads is a `TypeError`, as Python gives for a misspelt keyword.

use std::collections::BTreeSet;

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use roadchaos_rqa::{
    Border, Comparison, Conventions, EntropyLines, Norm, Profile, Settings, Threshold,
};

use crate::errors::InvalidType;
use crate::input::Embedding;
use crate::run::bad;

/// The keyword options of one call, consumed as they are read.
pub(crate) struct Options<'py> {
    given: Option<Bound<'py, PyDict>>,
    read: BTreeSet<&'static str>,
    function: &'static str,
}

impl<'py> Options<'py> {
    /// The options `given` to `function` (for messages).
    pub(crate) fn new(function: &'static str, given: Option<&Bound<'py, PyDict>>) -> Self {
        Self {
            given: given.cloned(),
            read: BTreeSet::new(),
            function,
        }
    }

    /// Option `key` (`None` when absent or `None`), converted to `T`; a value of another
    /// type is a `ValueError` naming the key and what it must be.
    pub(crate) fn get<T: for<'a> FromPyObject<'a, 'py>>(
        &mut self,
        key: &'static str,
        must_be: &str,
    ) -> PyResult<Option<T>> {
        self.read.insert(key);
        let Some(dict) = &self.given else {
            return Ok(None);
        };
        match dict.get_item(key)? {
            Some(v) if !v.is_none() => v
                .extract::<T>()
                .map(Some)
                .map_err(|_| bad(key, Repr(&v), format!("must be {must_be}"))),
            _ => Ok(None),
        }
    }

    /// Option `key` or `default`.
    pub(crate) fn or<T: for<'a> FromPyObject<'a, 'py>>(
        &mut self,
        key: &'static str,
        must_be: &str,
        default: T,
    ) -> PyResult<T> {
        Ok(self.get(key, must_be)?.unwrap_or(default))
    }

    /// A count option (`int >= 0`).
    pub(crate) fn count(&mut self, key: &'static str) -> PyResult<Option<usize>> {
        self.get(key, "an integer >= 0")
    }

    /// A flag option (`bool`), false by default.
    pub(crate) fn flag(&mut self, key: &'static str) -> PyResult<bool> {
        self.or(key, "True or False", false)
    }

    /// A name option: one of `names` (`default` when absent), its index.
    pub(crate) fn choice(
        &mut self,
        key: &'static str,
        names: &[&str],
        default: usize,
    ) -> PyResult<usize> {
        let must_be = format!("one of {}", quoted(names));
        match self.get::<String>(key, &must_be)? {
            None => Ok(default),
            Some(v) => names
                .iter()
                .position(|n| *n == v)
                .ok_or_else(|| bad(key, v, format!("must be {must_be}"))),
        }
    }

    /// Refuses the options given but never read.
    pub(crate) fn finish(self) -> PyResult<()> {
        let Some(dict) = &self.given else {
            return Ok(());
        };
        let mut unknown = Vec::new();
        for key in dict.keys() {
            let key: String = key.extract()?;
            if !self.read.contains(key.as_str()) {
                unknown.push(key);
            }
        }
        if unknown.is_empty() {
            return Ok(());
        }
        let known: Vec<&str> = self.read.iter().copied().collect();
        Err(InvalidType::new_err(format!(
            "{}() got unexpected keyword argument{} {}; its options are {}",
            self.function,
            if unknown.len() == 1 { "" } else { "s" },
            quoted(&unknown.iter().map(String::as_str).collect::<Vec<_>>()),
            quoted(&known)
        )))
    }
}

/// `'a', 'b', 'c'`.
fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("'{n}'"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// A Python object shown by its `repr()` in messages.
pub(crate) struct Repr<'a, 'py>(pub(crate) &'a Bound<'py, PyAny>);

impl crate::run::Shown for Repr<'_, '_> {
    fn shown(&self) -> String {
        self.0
            .repr()
            .map_or_else(|_| "<object>".into(), |r| r.to_string())
    }
}

/// The norms by name (`max` is accepted for `maximum`, as on the command line).
const NORMS: [&str; 4] = ["euclidean", "maximum", "max", "manhattan"];

/// `dim` and `delay` (both >= 1; the embedding window must not overflow).
pub(crate) fn embedding(o: &mut Options<'_>) -> PyResult<Embedding> {
    let dim = o.or("dim", "an integer >= 1", 1usize)?;
    let delay = o.or("delay", "an integer >= 1", 1usize)?;
    if dim == 0 || delay == 0 {
        return Err(bad("dim, delay", (dim, delay), "both must be >= 1"));
    }
    Ok(Embedding { dim, delay })
}

/// The norm of `norm=` (Euclidean by default).
pub(crate) fn norm(o: &mut Options<'_>, key: &'static str) -> PyResult<Norm> {
    Ok(match o.choice(key, &NORMS, 0)? {
        0 => Norm::Euclidean,
        1 | 2 => Norm::Maximum,
        _ => Norm::Manhattan,
    })
}

/// The threshold rule: exactly one of the options `keys` names (`eps`, `eps_std`,
/// `eps_diameter`, `rr`: [`THRESHOLD`]).
pub(crate) fn threshold(o: &mut Options<'_>, keys: [&'static str; 4]) -> PyResult<Threshold> {
    let mut given = Vec::new();
    for (i, key) in keys.iter().enumerate() {
        if let Some(v) = o.get::<f64>(key, "a number")? {
            given.push((i, *key, v));
        }
    }
    let [(i, key, v)] = given[..] else {
        return Err(if given.is_empty() {
            InvalidType::new_err(format!(
                "give a threshold: {}",
                keys.iter()
                    .map(|k| format!("{k}="))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        } else {
            InvalidType::new_err(format!(
                "{}: give one threshold rule",
                given
                    .iter()
                    .map(|(_, k, v)| format!("{k}={v}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        });
    };
    if i == 3 {
        if !(v > 0.0 && v <= 1.0) {
            return Err(bad(key, v, "must be in (0, 1]"));
        }
        return Ok(Threshold::RecurrenceRate(v));
    }
    if !(v.is_finite() && v > 0.0) {
        return Err(bad(key, v, "must be finite and > 0"));
    }
    Ok(match i {
        0 => Threshold::Fixed(v),
        1 => Threshold::FractionOfStd(v),
        _ => Threshold::FractionOfDiameter(v),
    })
}

/// The keys of the first series' threshold rule.
pub(crate) const THRESHOLD: [&str; 4] = ["eps", "eps_std", "eps_diameter", "rr"];

/// The settings of an analysis: `norm`, the threshold rule of `keys`, `profile` and each
/// convention that overrides it.
pub(crate) fn settings(o: &mut Options<'_>, keys: [&'static str; 4]) -> PyResult<Settings> {
    let norm = norm(o, "norm")?;
    let threshold = threshold(o, keys)?;
    settings_of(o, norm, threshold)
}

/// Several thresholds by one rule: exactly one of the options `keys` names, as a sequence of
/// numbers, each checked as [`threshold`] checks one.
pub(crate) fn thresholds(o: &mut Options<'_>, keys: [&'static str; 4]) -> PyResult<Vec<Threshold>> {
    let mut given = Vec::new();
    for (i, key) in keys.iter().enumerate() {
        if let Some(v) = o.get::<Vec<f64>>(key, "a sequence of numbers")? {
            given.push((i, *key, v));
        }
    }
    let [(i, key, ref values)] = given[..] else {
        let names: Vec<&str> = given.iter().map(|(_, k, _)| *k).collect();
        return Err(InvalidType::new_err(match names.is_empty() {
            true => format!(
                "give the thresholds as a sequence: one of {}",
                quoted(&keys)
            ),
            false => format!("{}: give one threshold rule", quoted(&names)),
        }));
    };
    if values.is_empty() {
        return Err(bad(key, Vec::<f64>::new(), "give at least one threshold"));
    }
    values
        .iter()
        .map(|&v| match i {
            3 if v > 0.0 && v <= 1.0 => Ok(Threshold::RecurrenceRate(v)),
            3 => Err(bad(key, v, "every target must be in (0, 1]")),
            _ if !(v.is_finite() && v > 0.0) => {
                Err(bad(key, v, "every threshold must be finite and > 0"))
            }
            0 => Ok(Threshold::Fixed(v)),
            1 => Ok(Threshold::FractionOfStd(v)),
            _ => Ok(Threshold::FractionOfDiameter(v)),
        })
        .collect()
}

/// [`settings`] with the norm and the threshold read already: `profile` and each convention
/// that overrides it.
pub(crate) fn settings_of(
    o: &mut Options<'_>,
    norm: Norm,
    threshold: Threshold,
) -> PyResult<Settings> {
    Ok(Settings {
        norm,
        threshold,
        conventions: conventions(o)?,
    })
}

/// `profile` and each convention that overrides it.
pub(crate) fn conventions(o: &mut Options<'_>) -> PyResult<Conventions> {
    let mut c = profile(o)?.conventions();
    if let Some(w) = o.count("theiler")? {
        c.theiler_rr = w;
        c.theiler_diagonal = w;
        c.theiler_vertical = w;
    }
    c.theiler_rr = o.count("theiler_rr")?.unwrap_or(c.theiler_rr);
    c.theiler_diagonal = o.count("theiler_diagonal")?.unwrap_or(c.theiler_diagonal);
    c.theiler_vertical = o.count("theiler_vertical")?.unwrap_or(c.theiler_vertical);
    c.trend_border = o.count("trend_border")?.unwrap_or(c.trend_border);
    for (key, slot) in [
        ("lmin", &mut c.l_min),
        ("vmin", &mut c.v_min),
        ("wmin", &mut c.w_min),
    ] {
        if let Some(v) = o.count(key)? {
            if v == 0 {
                return Err(bad(key, 0, "lines are at least 1 long"));
            }
            *slot = v;
        }
    }
    if o.flag("strict")? {
        c.comparison = Comparison::Less;
    }
    if o.flag("entropy_all_lines")? {
        c.entropy = EntropyLines::All;
    }
    if o.flag("exclude_border_lines")? {
        c.border = Border::Exclude;
    }
    if o.flag("exclude_border_white")? {
        c.white_border = Border::Exclude;
    }
    Ok(c)
}

/// The profile of `profile=` (`paper` by default), by [`Profile::name`].
pub(crate) fn profile(o: &mut Options<'_>) -> PyResult<Profile> {
    let names: Vec<&str> = Profile::ALL.iter().map(|p| p.name()).collect();
    let paper = Profile::ALL
        .iter()
        .position(|p| *p == Profile::Paper)
        .expect("the paper's profile is listed");
    Ok(Profile::ALL[o.choice("profile", &names, paper)?])
}

/// The engine of `engine=` (`matrix-free` by default).
pub(crate) fn engine(o: &mut Options<'_>) -> PyResult<roadchaos_rqa::Engine> {
    Ok(match o.choice("engine", &["matrix-free", "dense"], 0)? {
        0 => roadchaos_rqa::Engine::MatrixFree,
        _ => roadchaos_rqa::Engine::Dense,
    })
}

/// `threads=`: the size of the call's pool (`None`: rayon's global pool).
pub(crate) fn threads(o: &mut Options<'_>) -> PyResult<Option<usize>> {
    o.count("threads")
}
