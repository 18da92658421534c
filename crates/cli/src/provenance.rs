//! What every result records about the program that made it.

use serde_json::{Value, json};

/// The program, its version and the git revision it was built from (`build.rs`; "unknown"
/// outside a checkout).
pub fn program() -> Value {
    json!({
        "name": "roadchaos",
        "version": env!("CARGO_PKG_VERSION"),
        "git_revision": env!("ROADCHAOS_GIT_REVISION"),
    })
}
