//! Beyond the paper: which of Table 1's numbers say more than linear correlations do. The
//! measures of '1' and '2' against IAAFT surrogates of the `[y, x2]` series (multivariate: the
//! two coordinates kept together) and against twin surrogates, with the transitivity of their
//! recurrence networks.

use std::path::PathBuf;
use std::time::Instant;

use roadchaos_rqa::surrogates::Kind;
use roadchaos_rqa::{
    Engine, NETWORK_STATISTICS, Points, Profile, Progress, Settings, Statistics, SurrogateInput,
    SurrogateMethod, network_statistics, surrogate_test_with,
};
use serde_json::json;

use crate::context::{Context, POINTS};
use crate::error::Result;
use crate::output::{Cell, Csv};
use crate::paper::rqa::{EPS, HEADLINE_SAMPLING, headline, series};

/// Table 1's measures, as the RQA crate names them and as the paper prints them, and TREND
/// (which the paper does not give: does '2', the escape transient, drift?).
const MEASURES: [(&str, &str); 5] = [
    ("RR", "RR"),
    ("DET", "DET"),
    ("LAM", "LAM"),
    ("ENTR", "L_ENTR"),
    ("TREND", "TREND"),
];

/// The recurrence network's statistics in the table (of [`NETWORK_STATISTICS`]).
const NETWORK: [&str; 1] = ["transitivity"];

/// The seed of every surrogate set (surrogate `i` from `seed_of(SEED, i)`).
const SEED: u64 = 1;

/// IAAFT until the spectral error changes by less than 1e-6 between iterations.
const IAAFT: Kind = Kind::Iaaft {
    tolerance: 1e-6,
    max_iterations: 1000,
};

/// The surrogate test of Table 1: per point, surrogate kind and measure, the observed value, the
/// surrogates' mean, std and 95 % range, the rank p-values and the z-score.
pub fn significance(ctx: &Context) -> Result<Vec<PathBuf>> {
    let t = Instant::now();
    let h = headline(ctx);
    let count = if ctx.quick { 19 } else { 199 };
    let settings = Settings::new(h.norm, EPS, Profile::Paper);
    let methods = [
        ("iaaft", SurrogateMethod::Series(IAAFT)),
        ("twin", SurrogateMethod::Twin { min_separation: 1 }),
    ];
    let mut csv = Csv::new(&[
        "point",
        "surrogates",
        "measure",
        "observed [1]",
        "mean [1]",
        "std [1]",
        "q0.025 [1]",
        "q0.975 [1]",
        "p_greater [1]",
        "p_less [1]",
        "p_two_sided [1]",
        "z [1]",
    ]);
    let network = |p: &Points, s: &Settings| network_statistics(p, s, None);
    let statistics = Statistics {
        names: &NETWORK_STATISTICS,
        of: &network,
    };
    let mut runs = Vec::new();
    for (label, road) in POINTS {
        let p = series(road, h.variant, [0.0; 4], h.n)?;
        for (kind, method) in methods {
            let test = surrogate_test_with(
                SurrogateInput::Points(&p),
                method,
                count,
                SEED,
                &settings,
                Engine::MatrixFree,
                Some(statistics),
                &Progress::new(),
            )
            .map_err(|e| format!("{label}, {kind} surrogates: {e}"))?;
            let all = test.significance();
            let network_rows = test.statistic_significance();
            let measure_rows = MEASURES.iter().map(|(name, printed)| {
                let s = all.iter().find(|(n, _)| n == name).map(|(_, s)| *s);
                (*printed, s)
            });
            let network_rows = NETWORK.iter().map(|name| {
                let s = network_rows
                    .iter()
                    .find(|(n, _)| n == name)
                    .and_then(|(_, s)| *s);
                (*name, s)
            });
            for (printed, s) in measure_rows.chain(network_rows) {
                let s = s.ok_or_else(|| format!("{label}, {kind}: {printed} is undefined"))?;
                csv.cells(&[
                    Cell::Label(label),
                    Cell::Label(kind),
                    Cell::Label(printed),
                    Cell::Float(s.observed),
                    Cell::Float(s.mean),
                    Cell::Float(s.std),
                    Cell::Float(s.quantiles[0]),
                    Cell::Float(s.quantiles[4]),
                    Cell::Float(s.p_greater),
                    Cell::Float(s.p_less),
                    Cell::Float(s.p_two_sided),
                    s.z.map_or(Cell::Missing, Cell::Float),
                ]);
            }
            let mut run = json!({ "point": label, "surrogates": kind, "samples": p.len() });
            if let Some(twins) = test.points_with_twins {
                run["points_with_twins"] = json!(twins);
            } else {
                let iterations = test.surrogates.iter().map(|r| r.iterations).max();
                let spectral = test.surrogates.iter().filter_map(|r| r.spectral_error);
                run["iaaft_iterations_max"] = json!(iterations);
                run["spectral_error_max"] = json!(spectral.fold(0.0, f64::max));
            }
            runs.push(run);
        }
    }
    ctx.write_table("significance", "significance_table1", &csv, t, json!({
        "question": "which of Table 1's measures of '1' and '2' exceed what a linear Gaussian process with the same values and spectra (IAAFT) gives, and whether they are typical of the same dynamics (twin surrogates)",
        "series": { "variant": format!("{:?}", h.variant), "transient": HEADLINE_SAMPLING.transient, "stride": HEADLINE_SAMPLING.stride, "samples": h.n, "embedding": "[y, x2]" },
        "settings": { "epsilon": EPS, "norm": format!("{:?}", h.norm), "profile": "paper" },
        "surrogates": { "count": count, "seed": SEED, "iaaft": "multivariate (the two coordinates kept together), tolerance 1e-6, at most 1000 iterations", "twin": "twins from the recurrence matrix at the same epsilon, any separation" },
        "p_values": "rank-based, (k + 1) / (count + 1); the smallest possible is 1 / (count + 1)",
        "trend": "TREND (RecurrenceAnalysis.jl's definition, the 10 outermost diagonals left out): the change of the diagonals' recurrence rate with their distance from the line of identity, in recurrence rate per 1000 samples",
        "network": "transitivity of the recurrence network (the recurrence matrix at the same epsilon without its main diagonal as adjacency matrix), of the original and of each surrogate",
        "runs": runs,
    }))
}
