//! Norms, thresholds and the conventions that distinguish one RQA tool from another.

/// The norm of the distance `|x_i − x_j|` in phase space.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Norm {
    /// `√Σ (x_i,d − x_j,d)²` (compared as squares, with an exact check at the rounding boundary).
    Euclidean,
    /// `max_d |x_i,d − x_j,d|` (supremum).
    Maximum,
    /// `Σ |x_i,d − x_j,d|` (taxicab).
    Manhattan,
}

/// The recurrence test: `R_ij = 1` when `|x_i − x_j| ≤ ε` or `< ε`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Comparison {
    /// `d ≤ ε` (AccRQA, RecurrenceAnalysis.jl, the paper's Eq. 19 with Θ(0) = 1).
    LessEqual,
    /// `d < ε` (pyunicorn).
    Less,
}

/// How the threshold ε is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Threshold {
    /// This ε.
    Fixed(f64),
    /// `ε = f σ`, with σ the population standard deviation of the source data
    /// ([`Points::source_std`](crate::Points::source_std)).
    FractionOfStd(f64),
    /// `ε = f D`, with D the largest distance between two points (phase-space diameter).
    FractionOfDiameter(f64),
    /// The smallest ε whose recurrence rate (as defined by the conventions) is at least this
    /// value, found exactly by selection on the distance distribution without storing it.
    RecurrenceRate(f64),
}

/// Which lines enter the line-length entropies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum EntropyLines {
    /// Lines of length `>= l_min` (resp. `v_min`, `w_min`), normalised among themselves (all tools
    /// compared here).
    AtLeastMin,
    /// All lines, from length 1.
    All,
}

/// Whether lines that touch the border of the recurrence matrix are counted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Border {
    /// Counted like any other (all tools compared here, for black lines; pyunicorn for white ones).
    Include,
    /// Dropped: a line that starts in the first or ends in the last row (column, diagonal element)
    /// may be cut short by the finite window, so it is not a measured length.
    Exclude,
}

/// Every convention that changes the numbers, explicit. The Theiler windows exclude the pairs with
/// `|i − j| < w` (so `w = 0` excludes nothing, `w = 1` the line of identity, LOI).
///
/// With `C_w` the number of recurrences and `A_w` the number of cells with `|i − j| ≥ w`:
///
/// - `RR = C_{w_rr} / A_{w_rr}` (so `w_rr = 0` gives `ΣR/N²`, `w_rr = 1` gives `(ΣR − N)/(N² − N)`);
/// - diagonal lines are taken on the diagonals with `|i − j| ≥ w_diagonal`; with
///   `w_diagonal = 0` the LOI is a line of length `N` and counts in DET, L and ENTR (AccRQA), but
///   never in `L_max`;
/// - `DET = Σ_{l≥l_min} l P(l) / Σ_{l≥1} l P(l)`, i.e. over the recurrences outside the
///   diagonal window;
/// - vertical lines: in every column, the cells with `|i − j| < w_vertical` count as
///   non-recurrent (they break lines); `LAM = Σ_{v≥v_min} v P(v) / Σ_{v≥1} v P(v)`;
/// - white vertical lines (recurrence times) are the runs of non-recurrent cells in a column;
/// - TREND regresses the diagonals' recurrence rates on their distance from the LOI over the
///   diagonals `w_diagonal ≤ k < N − trend_border` (see [`Measures`](crate::Measures)).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Conventions {
    /// `≤` or `<`.
    pub comparison: Comparison,
    /// Theiler window of the recurrence rate.
    pub theiler_rr: usize,
    /// Theiler window of the diagonal lines.
    pub theiler_diagonal: usize,
    /// Theiler window of the vertical (black and white) lines.
    pub theiler_vertical: usize,
    /// Shortest diagonal line that counts as deterministic (`l_min >= 1`).
    pub l_min: usize,
    /// Shortest vertical line that counts as laminar (`v_min >= 1`).
    pub v_min: usize,
    /// Shortest white vertical line entering the recurrence-time measures (`w_min >= 1`).
    pub w_min: usize,
    /// Lines entering the entropies.
    pub entropy: EntropyLines,
    /// Black lines (diagonal and vertical) touching the border.
    pub border: Border,
    /// White vertical lines touching the border (a censored recurrence time).
    pub white_border: Border,
    /// Outermost diagonals (counted from the corners of the matrix) left out of TREND, whose
    /// few cells make their recurrence rates noisy: 10 in every profile (RecurrenceAnalysis.jl's
    /// `border`). Settings serialised before TREND existed read as 10.
    #[cfg_attr(feature = "serde", serde(default = "default_trend_border"))]
    pub trend_border: usize,
}

/// The trend border of every profile (RecurrenceAnalysis.jl's default `border`).
const TREND_BORDER: usize = 10;

#[cfg(feature = "serde")]
fn default_trend_border() -> usize {
    TREND_BORDER
}

/// Named sets of conventions, each reproducing one family of tools.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Profile {
    /// AccRQA: `≤`, no Theiler window anywhere; the LOI counts as a diagonal line (in DET, L,
    /// ENTR, not in `L_max`); `RR = ΣR/N²`.
    AccRqa,
    /// pyunicorn: `<`, `RR = ΣR/N²` (LOI included), LOI excluded from the diagonal lines,
    /// included in the vertical lines; white lines at the border counted.
    Pyunicorn,
    /// RecurrenceAnalysis.jl and the CRP Toolbox: `≤`, Theiler window 1 on diagonal and
    /// vertical lines, LOI excluded from RR (`(ΣR − N)/(N² − N)`).
    RecurrenceAnalysisJl,
    /// PyRQA: `≤`, Theiler window on the diagonal lines only (1 here), RR over the whole matrix.
    PyRqa,
    /// The textbook definitions with no Theiler window (Marwan et al. 2007, Eqs for RR, DET, LAM
    /// with `w = 0`): `≤`, `RR = ΣR/N²`, `l_min = v_min = 2`; the LOI then counts as a diagonal
    /// line. (The conventions of the RQA table of Borowiec & Litak, hence the name.)
    Paper,
}

impl Profile {
    /// The conventions of this profile with `l_min = v_min = 2`, `w_min = 1`.
    pub fn conventions(self) -> Conventions {
        let base = Conventions {
            comparison: Comparison::LessEqual,
            theiler_rr: 0,
            theiler_diagonal: 0,
            theiler_vertical: 0,
            l_min: 2,
            v_min: 2,
            w_min: 1,
            entropy: EntropyLines::AtLeastMin,
            border: Border::Include,
            white_border: Border::Include,
            trend_border: TREND_BORDER,
        };
        match self {
            Profile::AccRqa | Profile::Paper => base,
            Profile::Pyunicorn => Conventions {
                comparison: Comparison::Less,
                theiler_diagonal: 1,
                ..base
            },
            Profile::RecurrenceAnalysisJl => Conventions {
                theiler_rr: 1,
                theiler_diagonal: 1,
                theiler_vertical: 1,
                ..base
            },
            Profile::PyRqa => Conventions {
                theiler_diagonal: 1,
                ..base
            },
        }
    }

    /// Every profile, for listings.
    pub const ALL: [Profile; 5] = [
        Profile::AccRqa,
        Profile::Pyunicorn,
        Profile::RecurrenceAnalysisJl,
        Profile::PyRqa,
        Profile::Paper,
    ];

    /// Short name (`accrqa`, `pyunicorn`, `recurrenceanalysis`, `pyrqa`, `paper`).
    pub fn name(self) -> &'static str {
        match self {
            Profile::AccRqa => "accrqa",
            Profile::Pyunicorn => "pyunicorn",
            Profile::RecurrenceAnalysisJl => "recurrenceanalysis",
            Profile::PyRqa => "pyrqa",
            Profile::Paper => "paper",
        }
    }
}

impl Default for Conventions {
    /// The `w = 0` textbook conventions ([`Profile::Paper`]).
    fn default() -> Self {
        Profile::Paper.conventions()
    }
}

/// Everything an analysis needs besides the data.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Settings {
    /// The norm.
    pub norm: Norm,
    /// The threshold rule.
    pub threshold: Threshold,
    /// The conventions.
    pub conventions: Conventions,
}

impl Settings {
    /// Settings with a fixed ε, a norm and a profile.
    pub fn new(norm: Norm, epsilon: f64, profile: Profile) -> Self {
        Self {
            norm,
            threshold: Threshold::Fixed(epsilon),
            conventions: profile.conventions(),
        }
    }
}
