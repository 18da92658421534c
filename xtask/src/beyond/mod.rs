//! The `--extended` items beyond the paper that are not about bifurcations: escape statistics,
//! basin integrity, windowed RQA and the chaos maps (`extended`), Table 1 against surrogates
//! (`significance`), the car on random roads (`random_roads`).

pub(crate) mod extended;
pub(crate) mod random_roads;
pub(crate) mod significance;
