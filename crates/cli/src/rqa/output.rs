//! What `roadchaos rqa` writes: the measures of one analysis, of windows, or an RR(ε) curve, as
//! JSON (with the settings, the input and the program) or CSV (pandas-ready: one header line,
//! counts as integers); the line-length histograms.

use roadchaos_rqa::{Analysis, LineBootstrap, Measures, Settings, Threshold, Window};
use serde_json::{Map, Value, json};

use super::confidence;

/// One measure's value: a real, or a count (the longest lines, NMPRT), written as an integer.
#[derive(Debug, Clone, Copy, PartialEq)]
enum MeasureValue {
    /// A real number.
    Real(f64),
    /// A whole number (of points, of lines).
    Count(u64),
}

impl MeasureValue {
    fn json(self) -> Value {
        match self {
            MeasureValue::Real(v) => json!(v),
            MeasureValue::Count(c) => json!(c),
        }
    }

    fn text(self) -> String {
        match self {
            MeasureValue::Real(v) => format!("{v}"),
            MeasureValue::Count(c) => format!("{c}"),
        }
    }
}

/// Measures in the order of [`Measures::NAMES`]: `(name, value)`.
fn measure_list(m: &Measures) -> Vec<(&'static str, MeasureValue)> {
    use MeasureValue::{Count, Real};
    // one value per name: a measure added to the library and not here fails to compile
    let values: [MeasureValue; Measures::NAMES.len()] = [
        Real(m.rr),
        Real(m.det),
        Real(m.l),
        Count(m.l_max as u64),
        Real(m.div),
        Real(m.entr),
        Real(m.trend),
        Real(m.lam),
        Real(m.tt),
        Count(m.v_max as u64),
        Real(m.v_entr),
        Real(m.det_over_rr),
        Real(m.lam_over_det),
        Real(m.mrt),
        Real(m.rte),
        Count(m.nmprt),
        Count(m.w_max as u64),
    ];
    Measures::NAMES.into_iter().zip(values).collect()
}

/// The measures as CSV cells, in the order of [`Measures::NAMES`] (the longest lines as
/// integers).
pub(crate) fn measure_cells(m: &Measures) -> impl Iterator<Item = String> {
    measure_list(m).into_iter().map(|(_, v)| v.text())
}

/// A Rust name (`LessEqual`) as the label the options use (`less-equal`).
fn label(debug: impl std::fmt::Debug) -> String {
    let name = format!("{debug:?}");
    let mut out = String::new();
    for (i, ch) in name.chars().enumerate() {
        if ch.is_uppercase() && i > 0 {
            out.push('-');
        }
        out.extend(ch.to_lowercase());
    }
    out
}

/// The threshold as the user gave it, with the ε it resolved to (`None` where it resolves in
/// each window separately).
fn threshold_json(t: Threshold, epsilon: Option<f64>) -> Value {
    let mut v = match t {
        Threshold::Fixed(e) => json!({ "kind": "fixed", "epsilon": e }),
        Threshold::FractionOfStd(f) => json!({ "kind": "fraction-of-std", "fraction": f }),
        Threshold::FractionOfDiameter(f) => {
            json!({ "kind": "fraction-of-diameter", "fraction": f })
        }
        Threshold::RecurrenceRate(r) => json!({ "kind": "recurrence-rate", "target": r }),
    };
    if let (Some(e), false) = (epsilon, matches!(t, Threshold::Fixed(_))) {
        v["epsilon"] = json!(e);
    }
    v
}

/// The norm, the threshold (`threshold`: `None` for an RR(ε) curve, which has none) and every
/// convention; `loi_line` where an analysis says how it counted the line of identity.
fn settings_json(s: &Settings, threshold: Option<Value>, loi_line: Option<bool>) -> Value {
    let c = s.conventions;
    let mut v = json!({
        "norm": label(s.norm),
        "comparison": label(c.comparison),
        "theiler_rr": c.theiler_rr,
        "theiler_diagonal": c.theiler_diagonal,
        "theiler_vertical": c.theiler_vertical,
        "l_min": c.l_min, "v_min": c.v_min, "w_min": c.w_min,
        "entropy": label(c.entropy),
        "border": label(c.border),
        "white_border": label(c.white_border),
        "trend_border": c.trend_border,
    });
    if let Some(t) = threshold {
        v["threshold"] = t;
    }
    if let Some(l) = loi_line {
        v["loi_counted_as_diagonal_line"] = json!(l);
    }
    v
}

/// Every measure of an analysis by name, the longest lines as integers.
pub(crate) fn measures_json(a: &Analysis) -> Map<String, Value> {
    measure_list(&a.measures)
        .into_iter()
        .map(|(k, v)| (k.to_string(), v.json()))
        .collect()
}

/// What one run of `rqa` analysed: the recurrence (`auto`, `cross` or `joint`), its input and
/// points, and for two series the second one's.
pub(crate) struct Inputs {
    /// `auto`, `cross` or `joint`.
    pub recurrence: &'static str,
    /// The first input (path, bytes, SHA-256).
    pub input: Value,
    /// Its number of points.
    pub points: usize,
    /// How the --column was embedded (and, chosen with `auto`, from which curves).
    pub embedding: Option<Value>,
    /// The second input of a cross or joint analysis, its points and (joint) its own ε.
    pub second: Option<(Value, usize, Option<f64>)>,
}

impl Inputs {
    fn into_json(self, mut v: Value) -> Value {
        v["recurrence"] = json!(self.recurrence);
        v["points"] = json!(self.points);
        v["input"] = self.input;
        if let Some(e) = self.embedding {
            v["embedding"] = e;
        }
        if let Some((input, points, epsilon)) = self.second {
            v["second_input"] = input;
            v["second_points"] = json!(points);
            if let Some(e) = epsilon {
                v["second_epsilon"] = json!(e);
            }
        }
        v["program"] = crate::provenance::program();
        v
    }
}

/// One analysis as JSON: every measure, ε, the counts, the settings, the inputs, the program.
pub(crate) fn to_json(a: &Analysis, s: &Settings, inputs: Inputs) -> Value {
    inputs.into_json(json!({
        "measures": measures_json(a),
        "epsilon": a.epsilon,
        "recurrences": a.recurrences,
        "cells": a.cells,
        "settings": settings_json(s, Some(threshold_json(s.threshold, Some(a.epsilon))), Some(a.histograms.loi_line)),
    }))
}

/// The header of a measures table: `epsilon` and every measure, after `lead`.
fn header(lead: &[&str]) -> String {
    lead.iter()
        .copied()
        .chain(std::iter::once("epsilon"))
        .chain(Measures::NAMES)
        .collect::<Vec<_>>()
        .join(",")
}

/// One row: `lead` cells, ε and every measure.
fn row(lead: &[String], a: &Analysis) -> String {
    lead.iter()
        .cloned()
        .chain(std::iter::once(format!("{}", a.epsilon)))
        .chain(measure_cells(&a.measures))
        .collect::<Vec<_>>()
        .join(",")
}

/// One analysis as CSV: a header line and one row of ε and the measures.
pub(crate) fn to_csv(a: &Analysis) -> String {
    format!("{}\n{}\n", header(&[]), row(&[], a))
}

/// Windowed RQA as JSON: the settings once, then per window its first point, the end (one
/// past its last), ε and every measure; with a confidence band (`band`: its draws) the band
/// and each window's p-values against it.
pub(crate) fn windows_json(
    w: &[Window],
    len: usize,
    step: usize,
    s: &Settings,
    inputs: Inputs,
    band: Option<(&LineBootstrap, usize)>,
) -> Value {
    let windows: Vec<Value> = w
        .iter()
        .map(|w| {
            let mut v = json!({
                "start": w.start,
                "end": w.start + len,
                "epsilon": w.analysis.epsilon,
                "recurrences": w.analysis.recurrences,
                "cells": w.analysis.cells,
                "measures": measures_json(&w.analysis),
            });
            if let Some((band, _)) = band {
                v["p_two_sided"] = confidence::window_json(band, w);
            }
            v
        })
        .collect();
    let fixed = matches!(s.threshold, Threshold::Fixed(_));
    let mut v = json!({
        "window": len,
        "step": step,
        "windows": windows,
        "settings": settings_json(
            s,
            Some(threshold_json(s.threshold, None)),
            w.first().map(|w| w.analysis.histograms.loi_line),
        ),
        "threshold_resolved_per_window": !fixed,
    });
    if let Some((band, draws)) = band {
        v["confidence"] = confidence::to_json(band, draws);
    }
    inputs.into_json(v)
}

/// Windowed RQA as CSV: one row per window, `start` (its first point, from 0) and `end` (one
/// past its last) first; with a confidence band, each line measure's two-sided p-value against
/// it last (`DET_p_two_sided`, …).
pub(crate) fn windows_csv(w: &[Window], len: usize, band: Option<&LineBootstrap>) -> String {
    let mut out = header(&["start", "end"]);
    if let Some(band) = band {
        out.push(',');
        out.push_str(&confidence::csv_header(band).join(","));
    }
    out.push('\n');
    for w in w {
        out.push_str(&row(
            &[w.start.to_string(), (w.start + len).to_string()],
            &w.analysis,
        ));
        if let Some(band) = band {
            out.push(',');
            out.push_str(&confidence::csv_cells(band, w).join(","));
        }
        out.push('\n');
    }
    out
}

/// Every measure at several thresholds as JSON: per threshold (in the order given) the rule
/// with its resolved ε, the counts and the measures; the norm and conventions once.
pub(crate) fn thresholds_json(
    analyses: &[Analysis],
    thresholds: &[Threshold],
    s: &Settings,
    inputs: Inputs,
) -> Value {
    let entries: Vec<Value> = analyses
        .iter()
        .zip(thresholds)
        .map(|(a, &t)| {
            json!({
                "threshold": threshold_json(t, Some(a.epsilon)),
                "epsilon": a.epsilon,
                "recurrences": a.recurrences,
                "cells": a.cells,
                "measures": measures_json(a),
            })
        })
        .collect();
    let loi_line = analyses.first().map(|a| a.histograms.loi_line);
    inputs.into_json(json!({
        "thresholds": entries,
        "settings": settings_json(s, None, loi_line),
    }))
}

/// Every measure at several thresholds as CSV: one row per threshold in the order given, the
/// rule's value first where ε is relative to the data (`fraction_of_std`,
/// `fraction_of_diameter`, `target_rr`), then ε and the measures.
pub(crate) fn thresholds_csv(analyses: &[Analysis], thresholds: &[Threshold]) -> String {
    let lead = match thresholds.first() {
        Some(Threshold::FractionOfStd(_)) => Some("fraction_of_std"),
        Some(Threshold::FractionOfDiameter(_)) => Some("fraction_of_diameter"),
        Some(Threshold::RecurrenceRate(_)) => Some("target_rr"),
        Some(Threshold::Fixed(_)) | None => None,
    };
    let mut out = header(lead.as_slice());
    out.push('\n');
    for (a, &t) in analyses.iter().zip(thresholds) {
        let value = match t {
            Threshold::FractionOfStd(v)
            | Threshold::FractionOfDiameter(v)
            | Threshold::RecurrenceRate(v) => Some(format!("{v}")),
            Threshold::Fixed(_) => None,
        };
        out.push_str(&row(value.as_slice(), a));
        out.push('\n');
    }
    out
}

/// An RR(ε) curve as JSON: the rates, the norm and the conventions that count them.
pub(crate) fn rr_curve_json(eps: &[f64], rr: &[f64], s: &Settings, inputs: Inputs) -> Value {
    let curve: Vec<Value> = eps
        .iter()
        .zip(rr)
        .map(|(e, r)| json!({ "epsilon": e, "RR": r }))
        .collect();
    inputs.into_json(json!({ "rr_curve": curve, "settings": settings_json(s, None, None) }))
}

/// An RR(ε) curve as CSV: `epsilon,RR` rows in the order given.
pub(crate) fn rr_curve_csv(eps: &[f64], rr: &[f64]) -> String {
    let mut out = String::from("epsilon,RR\n");
    for (e, r) in eps.iter().zip(rr) {
        out.push_str(&format!("{e},{r}\n"));
    }
    out
}

/// `length,diagonal,vertical,white` rows for every length with a non-zero count.
pub(crate) fn histograms_csv(a: &Analysis) -> String {
    let h = &a.histograms;
    let mut s = String::from("length,diagonal,vertical,white\n");
    for l in 1..h.diagonal.len() {
        let (d, v, w) = (h.diagonal[l], h.vertical[l], h.white[l]);
        if d + v + w > 0 {
            s.push_str(&format!("{l},{d},{v},{w}\n"));
        }
    }
    s
}
