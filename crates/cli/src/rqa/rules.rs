//! The values of the threshold options (`--eps`, `--eps-std`, `--eps-diameter`, `--rr`): one
//! number or several (comma-separated, `FROM:TO:COUNT` ranges), each checked against its rule.

use roadchaos_rqa::Threshold;

use crate::error::CliError;

/// The values of a threshold option: one or several (`a,b,c`, `FROM:TO:COUNT`).
#[derive(Debug, Clone, PartialEq)]
pub struct Values(pub Vec<f64>);

/// The most values a threshold option takes.
const MAX_VALUES: usize = 100_000;

/// A threshold option's text as its values: comma-separated numbers and `FROM:TO:COUNT`
/// ranges (`COUNT >= 2` evenly spaced values from `FROM` to `TO`, both included, each rounded
/// to 15 significant digits).
pub(super) fn parse_values(text: &str) -> Result<Values, String> {
    let number = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{t}' is not a number"))
    };
    let mut values = Vec::new();
    for item in text.split(',') {
        match item.split(':').collect::<Vec<_>>()[..] {
            [v] => values.push(number(v)?),
            [from, to, count] => {
                let (from, to) = (number(from)?, number(to)?);
                let count: usize = count
                    .trim()
                    .parse()
                    .ok()
                    .filter(|&c| (2..=MAX_VALUES).contains(&c))
                    .ok_or_else(|| {
                        format!("'{item}': COUNT must be a whole number from 2 to {MAX_VALUES}")
                    })?;
                // rounded to 15 significant digits: 0.1:0.2:3 gives 0.15, not 0.15000000000000002
                let step = (to - from) / (count - 1) as f64;
                values.extend((0..count).map(|k| {
                    let v = from + step * k as f64;
                    format!("{v:.14e}").parse::<f64>().unwrap_or(v)
                }));
            }
            _ => return Err(format!("'{item}': give a number or FROM:TO:COUNT")),
        }
        if values.len() > MAX_VALUES {
            return Err(format!("more than {MAX_VALUES} values"));
        }
    }
    Ok(Values(values))
}

/// A threshold outside its rule's range is refused, naming the option.
pub(super) fn check_threshold(threshold: Threshold) -> Result<(), CliError> {
    let (name, value) = match threshold {
        Threshold::Fixed(e) => ("--eps", e),
        Threshold::FractionOfStd(f) => ("--eps-std", f),
        Threshold::FractionOfDiameter(f) => ("--eps-diameter", f),
        Threshold::RecurrenceRate(r) => ("--rr", r),
    };
    let ok = match threshold {
        Threshold::RecurrenceRate(r) => r > 0.0 && r <= 1.0,
        _ => value.is_finite() && value > 0.0,
    };
    if ok {
        return Ok(());
    }
    Err(CliError::usage(format!(
        "{name} {value}: must be {}",
        if name == "--rr" {
            "in (0, 1]"
        } else {
            "finite and > 0"
        }
    )))
}
