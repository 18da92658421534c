//! `--plot`: the recurrence plot of the analysed points (PNG, or SVG with a title and axes), at
//! the ε the analysis resolved.

use std::path::Path;

use roadchaos_files::plot::{Axes, recurrence_svg};
use roadchaos_files::{OutputId, Outputs, recurrence_png};
use roadchaos_rqa::{
    Analysis, Points, RecurrenceMatrix, Settings, Threshold, cross_recurrence_matrix,
    joint_recurrence_matrix, recurrence_matrix,
};

use super::args::{Mode, RqaArgs};
use crate::error::CliError;

/// Writes the plot of `analysis` (of `points`, and `second` for cross and joint recurrence,
/// whose own ε is `joint_epsilon`) to `id`.
#[allow(clippy::too_many_arguments)]
pub(super) fn write(
    args: &RqaArgs,
    mode: &Mode,
    settings: Settings,
    points: &Points,
    second: Option<&Points>,
    (analysis, joint_epsilon): (&Analysis, Option<f64>),
    outputs: &mut Outputs,
    id: OutputId,
) -> Result<(), CliError> {
    let (mut matrix, epsilon) = matrix(mode, settings, points, second, analysis, joint_epsilon)?;
    if args.skeleton {
        matrix = roadchaos_rqa::skeletonize(&matrix, None)?;
    }
    let svg = args
        .plot
        .as_ref()
        .is_some_and(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("svg")));
    if svg {
        let (title, x, y) = labels(args, mode, epsilon, &matrix, joint_epsilon, points.len());
        let axes = Axes {
            title: &title,
            x: &x,
            y: &y,
            log_x: false,
            log_y: false,
        };
        let text = recurrence_svg(&matrix, args.plot_size, &axes).map_err(CliError::compute)?;
        outputs.write(id, text.as_bytes())?;
    } else {
        let png = recurrence_png(&matrix, args.plot_size).map_err(CliError::compute)?;
        outputs.write(id, &png)?;
    }
    Ok(())
}

/// The matrix to draw and its ε. ε was resolved once, by the analysis (a --rr search is
/// O(N²)): the plot uses that ε (ε = 0, which only a --rr search gives, is searched again: no
/// fixed ε can be 0).
fn matrix(
    mode: &Mode,
    settings: Settings,
    points: &Points,
    second: Option<&Points>,
    analysis: &Analysis,
    joint_epsilon: Option<f64>,
) -> Result<(RecurrenceMatrix, f64), CliError> {
    let resolved = if analysis.epsilon > 0.0 {
        Settings {
            threshold: Threshold::Fixed(analysis.epsilon),
            ..settings
        }
    } else {
        settings
    };
    Ok(match (mode, second) {
        (Mode::Cross(_), Some(y)) => cross_recurrence_matrix(points, y, &resolved)?,
        (Mode::Joint(_), Some(y)) => {
            let sy = match joint_epsilon {
                Some(ey) if ey > 0.0 => Settings {
                    threshold: Threshold::Fixed(ey),
                    ..settings
                },
                _ => settings,
            };
            joint_recurrence_matrix(points, &resolved, y, &sy)?
        }
        _ => recurrence_matrix(points, &resolved)?,
    })
}

/// A name that fits the square canvas: a long file name is cut.
fn short(path: &Path) -> String {
    let name = path.file_name().map_or_else(
        || "standard input".into(),
        |n| n.to_string_lossy().into_owned(),
    );
    if name.chars().count() > 20 {
        name.chars().take(19).chain(std::iter::once('…')).collect()
    } else {
        name
    }
}

/// The SVG's title and axis labels.
fn labels(
    args: &RqaArgs,
    mode: &Mode,
    epsilon: f64,
    matrix: &RecurrenceMatrix,
    joint_epsilon: Option<f64>,
    n: usize,
) -> (String, String, String) {
    let name = short(&args.series.input);
    match (mode, &joint_epsilon) {
        (Mode::Cross(p), _) => (
            format!(
                "cross: ε = {epsilon:.3e}, {} × {}",
                matrix.rows(),
                matrix.cols()
            ),
            format!("point j of {}", short(p)),
            format!("point i of {name}"),
        ),
        (Mode::Joint(p), ey) => (
            format!(
                "joint: ε = {epsilon:.3e}, {:.3e}, N = {n}",
                ey.unwrap_or(f64::NAN)
            ),
            "point j".to_owned(),
            format!("point i of {name} and {}", short(p)),
        ),
        _ => (
            format!("{name}: ε = {epsilon:.3e}, N = {n}"),
            "point j".to_owned(),
            "point i".to_owned(),
        ),
    }
}
