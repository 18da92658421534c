//! `roadchaos`: the command line for a user's own data and runs.

use std::process::ExitCode;

mod basin;
mod bifurcation;
mod error;
mod escape_map;
mod invariants;
mod limits;
mod melnikov;
mod models;
mod provenance;
mod ride;
mod roads;
mod rqa;
mod series;
mod simulate;
mod stdout;
mod sweep;
mod tiles;

use basin::BasinArgs;
use bifurcation::{ContinueArgs, DiagramArgs};
use clap::{CommandFactory, Parser, Subcommand};
use escape_map::EscapeMapArgs;
use invariants::InvariantsArgs;
use ride::RideArgs;
use rqa::RqaArgs;
use simulate::SimulateArgs;
use sweep::SweepArgs;

/// The version with the git revision it was built from (`build.rs`; "unknown" outside a
/// checkout, e.g. from a published package).
const VERSION: &str = concat!(
    env!("CARGO_PKG_VERSION"),
    " (git ",
    env!("ROADCHAOS_GIT_REVISION"),
    ")"
);

/// roadchaos: recurrence analysis and simulation of the Borowiec-Litak quarter car, and of your
/// own data.
#[derive(Debug, Parser)]
///
/// Exit codes: 0 success, 1 a computation failed, 2 a wrong argument, 3 a bad input file,
/// 4 an output cannot be written, 5 the output folder holds other results or a tile is in use
/// (docs/reliability.md).
#[command(name = "roadchaos", version = VERSION, about, long_about = None)]
struct Cli {
    /// Worker threads (default: all cores; at most 4 x the cores). Results do not depend on it.
    #[arg(long, global = true)]
    jobs: Option<usize>,
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Recurrence quantification analysis of a CSV/whitespace table (all measures, any convention profile, JSON or CSV output, histograms, recurrence plot).
    ///
    /// The input is a CSV, semicolon-, tab- or whitespace-separated file (the delimiter is
    /// detected on the first line, or --delimiter; a UTF-8 BOM is stripped; \n, \r\n and \r end
    /// lines; lines starting with # are comments). The first row is a header only when none of
    /// its cells is a number. A missing value (NA, nan, an empty cell) or a non-finite number
    /// is an error naming the file's line and column, never a dropped row; comma-separated
    /// integers with no header are refused as ambiguous (give --decimal-comma for numbers like
    /// 0,5, or --delimiter comma). Either several columns form the phase-space points
    /// (--columns; all columns by default), or one column is embedded with delay coordinates
    /// (--column, --dim, --delay; either `auto`: the delay at the first minimum of the mutual
    /// information, the dimension by false nearest neighbours). The threshold is fixed (--eps),
    /// relative to the standard deviation (--eps-std) or to the phase-space diameter
    /// (--eps-diameter), or chosen exactly for a recurrence rate (--rr). --cross FILE2 and --joint FILE2 analyse the cross and the
    /// joint recurrence with a second table read the same way; --window W --step S gives the
    /// measures in sliding windows, one row each (of the cross or joint recurrence too, both
    /// tables' windows at the same times); --rr-curve EPS,... the recurrence rate at
    /// many thresholds from one pass over the pairs; several thresholds (--eps 0.1,0.2 or
    /// --eps 0.05:0.5:16, as for --eps-std, --eps-diameter, --rr) every measure at each from
    /// one sweep, a row each; --neighbours K a fixed amount of nearest neighbours instead of
    /// one ε (each column the K points nearest to its own), --adaptive-neighbours K the adaptive
    /// neighbourhood size. --surrogates N tests every measure against
    /// N surrogates (--surrogate-kind iaaft, aaft, phase, shuffle, block-shuffle or twin; --seed):
    /// the surrogates' mean, std and quantiles, rank p-values (k + 1)/(N + 1) and the z-score.
    ///
    /// RQA tools differ in their conventions (Theiler window, whether the line of identity counts,
    /// ≤ or <), which changes RR, DET and TT by several per cent. Pick a --profile to reproduce a
    /// tool — paper, accrqa, pyunicorn, recurrenceanalysis (RecurrenceAnalysis.jl, CRP Toolbox),
    /// pyrqa — then override single conventions. The JSON output records every convention used.
    ///
    /// The matrix-free engine needs O(N) memory; --plot and --engine dense need N²/8 bytes, checked
    /// against --max-memory before any work starts. A progress bar is shown when stderr is a
    /// terminal.
    ///
    /// Examples:
    ///   roadchaos rqa series.csv --columns 2,3 --eps 0.01 --profile paper
    ///   roadchaos rqa x.txt --column 1 --dim 3 --delay 6 --rr 0.05 --format csv --plot rp.png
    ///   roadchaos rqa x.csv --cross y.csv --eps 0.05 --theiler 0
    ///   roadchaos rqa x.csv --eps-std 0.1 --window 1000 --step 250 --format csv
    ///   roadchaos rqa x.csv --rr-curve 0.001,0.003,0.01,0.03 --format csv
    ///   roadchaos rqa x.csv --column 1 --dim 3 --delay 6 --eps 0.3:2.55:16 --format csv --plot eps.svg
    ///   roadchaos rqa x.csv --column 1 --dim 3 --delay 6 --neighbours 50 --profile pyunicorn --strict
    ///   roadchaos rqa x.csv --column 1 --dim 3 --delay 6 --eps-std 0.2 --surrogates 199 --seed 1
    ///   roadchaos rqa x.csv --column 1 --dim auto --delay auto --rr 0.05
    #[command(verbatim_doc_comment)]
    Rqa(Box<RqaArgs>),
    /// The largest Lyapunov exponent and the correlation dimension and entropy of a measured series (Rosenstein, Kantz, Grassberger-Procaccia), each with its scaling region.
    ///
    /// The input is read as `rqa` reads it: --columns form the points, or --column is embedded
    /// with --dim and --delay (either `auto`). Rosenstein et al. (1993) follow each point and
    /// its nearest neighbour, Kantz (1994) each point and its neighbours within ε, for
    /// --horizon steps: the mean logarithm of their distance grows as λ1 t before it saturates.
    /// Neighbours are at least --theiler samples apart in time (default: the mean period, so
    /// that a neighbour is not the same stretch of trajectory); boxes on the first two
    /// coordinates find them (Schreiber 1995). Grassberger & Procaccia (1983): the correlation
    /// sum C_m(ε) on 10 thresholds per decade over 5 decades below the diameter, for each
    /// embedding dimension of --dims; D2 is the slope of ln C against ln ε, K2 the mean of
    /// ln(C_m / C_m+1) / (τ dt).
    ///
    /// Every slope is read off a scaling region chosen by one rule: before the curve reaches
    /// --saturation of its rise, the longest run of at least --min-points points whose local
    /// slopes agree within a factor 1 + --tolerance. The JSON records each estimate with its
    /// fit (region, r², standard error), or why there is none; --curves and --sums write the
    /// curves the slopes came from, to check by eye. The exponents are per time unit of --dt.
    ///
    /// Examples:
    ///   roadchaos invariants henon.csv --column 1 --dim 2 --delay 1
    ///   roadchaos invariants lorenz.csv --column 1 --dim 3 --delay 10 --dt 0.01 --curves div.csv --sums c.csv
    ///   roadchaos invariants eeg.csv --column 2 --dim auto --delay auto --dt 0.004 --methods rosenstein
    #[command(verbatim_doc_comment)]
    Invariants(Box<InvariantsArgs>),
    /// One trajectory at a forcing (ω, a) from a chosen initial state, sampled every --dt.
    ///
    /// The oscillator (--model quarter-car with --variant, or helmholtz with --beta) starts at
    /// rest, at --initial (comma-separated state), or (--steady, quarter car) with the unsprung
    /// mass on its steady state of Eq. 9; DOP853 or DOPRI5 (--rtol, --atol) or RK4 (--step)
    /// integrate it with the escape event (the model's escape rule). The CSV has the time and
    /// every state component, from --transient for --duration; the JSON sidecar beside it
    /// records the settings and the escape time, if the orbit escaped, and with --spectrum the
    /// orbit's Lyapunov spectrum and Kaplan-Yorke dimension over the same time.
    ///
    /// Example:
    ///   roadchaos simulate --omega 1.5 --a 0.12115 --duration 4000 --dt 0.1 --out p2.csv
    #[command(verbatim_doc_comment)]
    Simulate(Box<SimulateArgs>),
    /// The Melnikov critical curve a_c(ω): the smallest forcing amplitude at which the well's stable and unstable manifolds touch.
    ///
    /// Above a_c the Melnikov function has simple zeros: the manifolds of the saddle cross, a
    /// homoclinic (or heteroclinic) tangle forms, basin boundaries turn fractal and the safe
    /// basin starts to erode. The quarter car's curve is the corrected derivation (its
    /// heteroclinic orbit, the unsprung response of --variant), beside the paper's Eq. 18 as
    /// printed (docs/melnikov.md); the Helmholtz-Thompson curve is Thompson's closed form at
    /// --beta. A model file's curve needs its [melnikov] section — the potential V(q) of the
    /// well coordinate, the damping c and the forcing's amplitude F(ω) per unit a of
    /// q'' + c q' + V'(q) = a F(ω) sin(ωt) — whose separatrix (homoclinic to the lower barrier,
    /// or heteroclinic between two of equal height) is found and integrated numerically
    /// (docs/models.md). The CSV has ω and a_c; the JSON sidecar records the model and the
    /// separatrix.
    ///
    /// Examples:
    ///   roadchaos melnikov --out mel.csv
    ///   roadchaos melnikov --model models/duffing-twin-well.toml --set delta=0.1 --omega 0.2:3:100 --out duffing.csv
    #[command(verbatim_doc_comment)]
    Melnikov(Box<melnikov::MelnikovArgs>),
    /// Classify an oscillator's orbit from rest over a grid of forcing frequencies ω and amplitudes a.
    ///
    /// Each grid point is integrated from rest for --time (at least 200 forcing periods) with its
    /// tangent dynamics: RK4 with a whole number of steps per forcing period (h ≤ 0.025), 8
    /// amplitudes per SIMD batch, batches over the cores; a lane stops when the orbit escapes
    /// (the model's escape rule: |y| through 2 y_s for the quarter car). An escaped point records
    /// its escape time; a bounded one its largest Lyapunov exponent (Benettin, tangent
    /// renormalised once per period, averaged over the second half) and the 0-1 test's K on the
    /// once-per-period samples of the second half, and a class from both (chaotic if λ > 0.01
    /// and K > 0.5, periodic if λ < −0.001, else quasi-periodic); a failed integration is
    /// "undecided", never folded into another class.
    ///
    /// Early stopping (off with --full-length): a lane whose once-per-period samples repeat
    /// (period k ≤ 8, to 1e-6, for at least 8 periods, shrinking) has settled on a periodic
    /// orbit; its exponent is then the Floquet exponent ln|μmax|/(kT) of the orbit's monodromy
    /// matrix, and the lane takes the next amplitude of its row.
    ///
    /// The CSV has the class as a label and as a code, and empty cells where a value does not
    /// apply; the JSON sidecar beside each tile records the settings and the columns.
    ///
    /// The grid is split into --tile i/n (rows of ω), one CSV per tile, so tiles can run on a
    /// cluster (e.g. a Slurm array over i). Each tile's sidecar records the settings that made
    /// it and SHA-256 digests of them and of the CSV: a rerun skips a tile only if both match,
    /// recomputes an unfinished or damaged one, and refuses one made with other settings
    /// (--overwrite recomputes it); a lock keeps two processes off one tile. Then
    /// `roadchaos sweep-merge DIR n` checks every tile and writes sweep.csv.
    ///
    /// Examples:
    ///   roadchaos sweep --out sweep --omega 1:2:20 --a 0.01:0.2:20 --time 500 --tile 0/4
    ///   roadchaos sweep --model helmholtz --beta 0.1 --omega 0.5:1.2:30 --a 0.01:0.3:30 --out ht
    #[command(verbatim_doc_comment)]
    Sweep(Box<SweepArgs>),
    /// The safe basin at one forcing (ω, a) and its integrity measures (GIM, LIM, IF).
    ///
    /// A grid of initial well coordinates and rates (y0, v0 of the quarter car's sprung mass —
    /// the unsprung mass starting on its steady state x2 = A cos(φ − ψ) of the paper's Eq. 9, so
    /// it brings no transient of its own; x0, v0 of Helmholtz-Thompson) is integrated with the
    /// batched RK4 (8 states per SIMD batch, batches over the cores) up to --time; each state
    /// gets its escape time (the model's escape rule), empty if it stayed.
    /// The CSV lists the grid (a JSON sidecar beside it the settings); stdout gets a JSON summary: the global integrity measure (safe
    /// states over states of the unforced well), the local one (largest safe disc around the
    /// origin) and the integrity factor (largest safe disc anywhere), both over the unforced
    /// well's (Soliman & Thompson).
    ///
    /// With --attractors FILE every attractor gets its basin: each cell is followed on the
    /// stroboscopic map until it repeats (a period-k orbit, k ≤ 8, to --tolerance), escapes, or
    /// reaches --max-periods (an aperiodic set); the end states are grouped into attractors in
    /// the grid's order (the same labels on any thread count), the largest basin first. The CSV
    /// then has each cell's label (A0, A1, … or escaped), its code, escape time and the periods
    /// it took to settle; FILE has the attractors' strobe points; stdout and the sidecar get the
    /// basin fractions with standard errors and the basin entropy S_b, S_bb in boxes of
    /// --entropy-box cells (Daza et al. 2016) with the ln 2 criterion for a fractal boundary,
    /// the uncertainty exponent α with the boundary's dimension 2 − α (Grebogi et al. 1983),
    /// the Wada test by merging at --wada-radius cells (Daza et al. 2018) and each attractor's
    /// integrity; --shocks adds each attractor's minimal fatal shock (Halekotte & Feudel 2020);
    /// --check-step maps the grid again with half the step (--check-runs N: N times, the step
    /// divided by 2 to N + 1) and marks the cells whose label changes (final-state
    /// sensitivity), with their share. With --along-a FROM:TO:COUNT (or
    /// --along-omega) the grid is mapped at each forcing of the path and the attractors are
    /// tracked from one to the next by the distance of their strobe sets (--match-distance):
    /// --out gets every basin's share at every forcing, FILE the tracks' points, the sidecar
    /// their births and deaths.
    ///
    /// Examples:
    ///   roadchaos basin --omega 1.5 --a 0.08 --y0 -0.3:0.3:64 --v0 -0.3:0.3:64 --out basin.csv
    ///   roadchaos basin --model models/duffing-two-wells.toml --omega 1.2 --a 0.12 --y0 -1.8:1.8:200 --v0 -1.2:1.2:200 --attractors att.csv --out labels.csv
    ///   roadchaos basin --model models/duffing-two-wells.toml --omega 1.2 --along-a 0:0.4:17 --y0 -1.8:1.8:40 --v0 -1.2:1.2:40 --attractors tracks.csv --out shares.csv
    ///
    /// With --attractors and --tile i/n (no FILE) only the tile's rows of initial well
    /// coordinates are mapped, into --out DIR (resumable and locked as the sweep's tiles), and
    /// `roadchaos basin-merge DIR n` writes the basins, exactly those of one run:
    ///   for i in 0 1 2 3; do roadchaos basin --model models/duffing-two-wells.toml --omega 1.2 --a 0.12 --y0 -1.8:1.8:200 --v0 -1.2:1.2:200 --attractors --tile $i/4 --out tiles; done
    ///   roadchaos basin-merge tiles 4 --plot basins.svg
    ///
    /// With --samples N (and --seed) the states are drawn at random from the rectangle of
    /// --y0 from:to and --v0 from:to: fractions with binomial standard errors, no grid measures:
    ///   roadchaos basin --model models/duffing-two-wells.toml --omega 1.2 --a 0.12 --y0 -1.8:1.8 --v0 -1.2:1.2 --samples 10000 --attractors att.csv --out states.csv
    #[command(verbatim_doc_comment)]
    Basin(Box<BasinArgs>),
    /// Merge the tiles of `basin --attractors --tile i/n`: `roadchaos basin-merge DIR N`.
    ///
    /// Checks every tile 0..N as sweep-merge does, rebuilds the model from the description the
    /// tiles record (a model file from its text, its SHA-256 checked), merges the rows'
    /// attractors in row order, maps the rest state, and writes DIR/basin.csv (the label
    /// grid), DIR/basin.json and DIR/attractors.csv, byte for byte as one run over the whole
    /// grid writes them; --plot, --shocks, --entropy-box and --wada-radius as in basin.
    BasinMerge(basin::BasinMergeArgs),
    /// Continue a branch of periodic orbits in one parameter (a or ω): amplitude, Floquet multipliers, stability, and special points located on it.
    ///
    /// The orbit through the state one forcing period after rest at --from is corrected by
    /// multiple shooting (--segments per forcing period, DOP853 with the variational
    /// equations) and followed by pseudo-arclength continuation (adaptive steps, --ds,
    /// --ds-max) until the parameter leaves [--from, --to], through folds. Folds, period
    /// doublings (a multiplier through −1), Neimark-Sacker points (a complex pair through the
    /// unit circle) and branch points are located by bisection and written as rows labelled
    /// by their kind. The JSON sidecar lists them with the settings.
    ///
    /// --switch period-doubling|branch-point also continues the branch born at the first such
    /// point (or the --switch-index-th) into --switch-out: the orbit of twice the period,
    /// started --switch-offset along the eigenvector of the multiplier −1, or the crossing
    /// branch, started along the second null direction. A branch without such a point is an
    /// error, and no file is written.
    ///
    /// Examples:
    ///   roadchaos continue --parameter a --omega 1.5 --from 0.005 --to 0.125 --out branch.csv
    ///   roadchaos continue --parameter omega --a 0.08 --from 2.5 --to 0.5 --out response.csv
    ///   roadchaos continue --model helmholtz --omega 0.8 --from 0.01 --to 0.11 --out p1.csv \
    ///       --switch period-doubling --switch-out p2.csv
    #[command(verbatim_doc_comment)]
    Continue(Box<ContinueArgs>),
    /// A brute-force stroboscopic bifurcation diagram, up and down the parameter (a or ω).
    ///
    /// At each value in turn the state left by the previous one is integrated (RK4, a whole
    /// number of --steps-per-period) for --transient-periods and sampled once per forcing
    /// period (--strobe-points): the sweep up the values and, separately, the sweep down them,
    /// both from rest, so that coexisting attractors and hysteresis show. An escaped state
    /// restarts the next value from rest. The CSV has one row per section point.
    ///
    /// Example:
    ///   roadchaos bifurcation --parameter a --omega 1.5 --values 0.10:0.1225:400 --out diagram.csv
    #[command(verbatim_doc_comment)]
    Bifurcation(Box<DiagramArgs>),
    /// Drive the paper's car once over a random road of ISO 8608: the road, the response, the ride numbers of ISO 2631-1, suspension travel, tyre load and the escape, in SI units.
    ///
    /// The road is drawn from G_d(n) = G_d(n₀) (n/n₀)^(−w), n₀ = 0.1 cycles/m, of a --class
    /// (A to H) or any --reference-psd, over --band and --length, by random phases or filtered
    /// white noise (--method), from --seed: the same seed gives the same road, byte for byte.
    /// The paper's dimensionless car (Eq. 8 as derived from Eqs 1-2, the form that is a
    /// physical car) is given physical scales: its time runs at τ = 2π f t for a body frequency
    /// --body-frequency f (1 Hz by default) and its lengths are in --length-unit metres (0.4 m
    /// by default, which puts the saddle of its well at 10 cm of suspension travel; neither is
    /// in the paper). It starts resting on the road and drives over the road's length at
    /// --speed (DOP853, --rtol, --atol), sampled at --sampling-rate, until the end or the
    /// escape (|y| through twice the saddle).
    ///
    /// --out DIR gets road.csv (distance and height, in metres) and response.csv (time, road, travel,
    /// body acceleration, its W_k-weighted value, relative dynamic tyre load), each with a JSON
    /// sidecar (settings, columns, SHA-256); response.json and stdout carry the ride numbers:
    /// weighted RMS, VDV and crest factor (ISO 2631-1), travel RMS and peak, tyre load RMS and
    /// minimum, the share of time the wheel is unloaded, the escape time and distance.
    ///
    /// Example:
    ///   roadchaos ride --class D --speed 20 --length 2000 --seed 1 --out ride-d
    #[command(verbatim_doc_comment)]
    Ride(Box<RideArgs>),
    /// The escape probability of the paper's car over ISO 8608 road classes and speeds: many random roads per cell, tiled like the sweep.
    ///
    /// Every cell (a --classes class, or a --reference-psd level, at a --speed) drives the car
    /// of `roadchaos ride` (the same scales, start and escape rule; see its manual) over
    /// --seeds roads of seeds --seed … --seed + seeds − 1, each over its whole --length, and
    /// counts the drives that leave the well: the escape probability with its 95 % Wilson
    /// interval and the mean time and distance to escape of those that escaped (conditional on
    /// escape, with a 95 % interval). Every cell drives the same seeds, so the cells differ by
    /// the class and the speed, not by the draws. The road's RMS vertical velocity under the
    /// wheel, v (∫ (2πn)² G_d(n) dn)^½, is a column: compare it with the harmonic road's
    /// threshold (docs/model.md).
    ///
    /// The cells (PSD-major) are split into --tile i/n, one CSV and sidecar per tile, resumable
    /// and locked like the sweep's tiles; `roadchaos escape-map-merge DIR n` checks them and
    /// writes escape-map.csv (and with --plot the map as SVG).
    ///
    /// Examples:
    ///   roadchaos escape-map --classes A:H --speed 5:40:8 --seeds 200 --out map
    ///   roadchaos escape-map --reference-psd 1e-4:1e-3:10 --speed 20:20:1 --seeds 100 --out psd
    #[command(verbatim_doc_comment)]
    EscapeMap(Box<EscapeMapArgs>),
    /// Merge the tiles of an escape map: `roadchaos escape-map-merge DIR N`.
    ///
    /// Checks every tile 0..N as sweep-merge does (present once, whole, the same settings,
    /// every row on its cell in order, no tile of another tiling in DIR), then writes
    /// DIR/escape-map.csv and DIR/escape-map.json.
    EscapeMapMerge {
        /// The escape map's output folder.
        dir: std::path::PathBuf,
        /// Number of tiles.
        tiles: usize,
        /// Also draw the merged map's escape probabilities over (speed, G_d(n₀)) as SVG here.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<std::path::PathBuf>,
    },
    /// Merge the parts of a split RQA: `roadchaos rqa-merge DIR`.
    ///
    /// Reads every rqa-part-IIII-of-NNNN.part that `roadchaos rqa … --tile i/n --partial DIR`
    /// wrote, checks that they are the parts 0..n of one analysis (the same settings, the same
    /// inputs by path, size and SHA-256, each part once), joins the diagonal lines that cross
    /// the parts' borders, and prints the JSON (or CSV) of the single run, byte for byte.
    ///
    /// Example:
    ///   for i in 0 1 2 3; do roadchaos rqa x.csv --eps 0.1 --tile $i/4 --partial parts; done
    ///   roadchaos rqa-merge parts
    #[command(verbatim_doc_comment)]
    RqaMerge(rqa::RqaMergeArgs),
    /// Merge the tiles of a sweep: `roadchaos sweep-merge DIR N`.
    ///
    /// Checks that every tile 0..N is present once, whole (the CSV's SHA-256 and row count its
    /// sidecar records), made with the same settings, with every row on its grid point in grid
    /// order, and that no tile of another tiling is in DIR; then writes DIR/sweep.csv and
    /// DIR/sweep.json.
    SweepMerge {
        /// The sweep's output folder.
        dir: std::path::PathBuf,
        /// Number of tiles.
        tiles: usize,
        /// Also draw the merged sweep's classes over (ω, a) as an SVG map here.
        #[arg(long, value_name = "FILE.svg")]
        plot: Option<std::path::PathBuf>,
    },
    /// Print a shell completion script: `roadchaos completions bash > /etc/bash_completion.d/roadchaos`
    /// (or zsh, fish, elvish, powershell).
    Completions {
        /// The shell.
        shell: clap_complete::Shell,
    },
    /// Print a manual page (roff): `roadchaos man > roadchaos.1; man ./roadchaos.1`, or one
    /// subcommand's, `roadchaos man continue > roadchaos-continue.1`.
    Man {
        /// The subcommand whose page to print (its options in full); the overview if none.
        subcommand: Option<String>,
    },
}

fn run(cli: &Cli) -> Result<(), error::CliError> {
    limits::set_jobs(cli.jobs)?;
    match &cli.command {
        Command::Rqa(args) => rqa::run(args),
        Command::RqaMerge(args) => rqa::merge(args),
        Command::Invariants(args) => invariants::run(args),
        Command::Simulate(args) => simulate::run(args),
        Command::Melnikov(args) => melnikov::run(args),
        Command::Sweep(args) => sweep::run(args),
        Command::Basin(args) => basin::run(args),
        Command::BasinMerge(args) => basin::merge(args),
        Command::Ride(args) => ride::run(args),
        Command::EscapeMap(args) => escape_map::run(args),
        Command::EscapeMapMerge { dir, tiles, plot } => {
            tiles::merge(&escape_map::ESCAPE_MAP, dir, *tiles, plot.as_deref())
                .and_then(|p| stdout::print(format!("{}\n", p.display()).as_bytes()))
        }
        Command::Continue(args) => bifurcation::run_continue_cmd(args),
        Command::Bifurcation(args) => bifurcation::run_diagram_cmd(args),
        Command::SweepMerge { dir, tiles, plot } => {
            tiles::merge(&tiles::SWEEP, dir, *tiles, plot.as_deref())
                .and_then(|p| stdout::print(format!("{}\n", p.display()).as_bytes()))
        }
        Command::Completions { shell } => {
            let mut out = Vec::new();
            clap_complete::generate(*shell, &mut Cli::command(), "roadchaos", &mut out);
            stdout::print(&out)
        }
        Command::Man { subcommand } => {
            let root = Cli::command();
            let page = match subcommand {
                None => root,
                Some(name) => {
                    let names: Vec<String> = root
                        .get_subcommands()
                        .map(|c| c.get_name().to_owned())
                        .collect();
                    let Some(sub) = root.find_subcommand(name) else {
                        return Err(error::CliError::usage(format!(
                            "man {name}: no such subcommand (one of {})",
                            names.join(", ")
                        )));
                    };
                    sub.clone()
                        .name(format!("roadchaos-{name}"))
                        .version(VERSION)
                }
            };
            let mut out = Vec::new();
            clap_mangen::Man::new(page)
                .render(&mut out)
                .map_err(|e| error::CliError::output(format!("the manual page: {e}")))?;
            stdout::print(&out)
        }
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return clap_exit(&e),
    };
    limits::handle_signals();
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.kind as u8)
        }
    }
}

/// What clap's parse error asks for: `--help` and `--version` written to standard output
/// (exit 0, or 4 when it cannot be written), a usage error to standard error (exit 2).
fn clap_exit(e: &clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            match stdout::print(e.render().to_string().as_bytes()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(failed) => {
                    eprintln!("error: {failed}");
                    ExitCode::from(failed.kind as u8)
                }
            }
        }
        _ => {
            let _ = e.print();
            ExitCode::from(u8::try_from(e.exit_code()).unwrap_or(2))
        }
    }
}

#[cfg(test)]
mod properties {
    use super::*;
    use proptest::prelude::*;

    fn value() -> impl Strategy<Value = String> {
        prop_oneof![
            any::<f64>().prop_map(|v| v.to_string()),
            any::<i64>().prop_map(|v| v.to_string()),
            any::<u64>().prop_map(|v| v.to_string()),
            "[-0-9.e:/,a-z]{0,12}",
            Just("inf".to_string()),
            Just("-0".to_string()),
            Just("1:2:0".to_string()),
            Just("18446744073709551615".to_string()),
        ]
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1500))]

        /// Random values for every numeric option of `rqa` (its surrogate test too), `sweep` and
        /// `basin`: parsing and the checks that run before any work never panic.
        #[test]
        fn argument_checks_never_panic(
            flag in prop::sample::select(vec![
                "--eps", "--eps-std", "--eps-diameter", "--rr", "--theiler", "--lmin", "--dim",
                "--delay", "--skip", "--limit", "--plot-size", "--max-memory", "--column",
            ]),
            v in value(),
            tflag in prop::sample::select(vec![
                "--surrogates", "--block-len", "--iaaft-tolerance", "--iaaft-iterations",
                "--twin-separation", "--seed",
            ]),
            kind in prop::sample::select(vec!["iaaft", "block-shuffle", "twin"]),
            sflag in prop::sample::select(vec!["--omega", "--a", "--time", "--tile", "--settle-tolerance", "--beta"]),
            sv in value(),
        ) {
            if let Ok(Cli { command: Command::Rqa(args), .. }) =
                Cli::try_parse_from(["roadchaos", "rqa", "in.csv", "--eps", "0.1", flag, &v])
                    .or_else(|_| Cli::try_parse_from(["roadchaos", "rqa", "in.csv", flag, &v]))
            {
                let _ = args.settings();
            }
            if let Ok(Cli { command: Command::Rqa(args), .. }) = Cli::try_parse_from([
                "roadchaos", "rqa", "in.csv", "--eps", "0.1", "--surrogates", "9",
                "--surrogate-kind", kind, tflag, &v,
            ]) {
                let _ = args.surrogate.plan();
            }
            if let Ok(Cli { command: Command::Sweep(args), .. }) =
                Cli::try_parse_from(["roadchaos", "sweep", "--out", "x", sflag, &sv])
            {
                let _ = sweep::axes(&args);
                let _ = tiles::tile_of(&args.tile);
                let _ = args.model.build();
            }
            let _ = tiles::tile_of(&sv);
            let _ = sv.parse::<roadchaos_escape::Axis>();
        }
    }
}
