//! The items of the paper itself: Figs 2-4 (the Melnikov analysis), Figs 5-6 (the simulated
//! series), Figs 7-10 (escape and recurrence) and Table 1.

pub(crate) mod melnikov;
pub(crate) mod rqa;
pub(crate) mod series;
pub(crate) mod table1;
