//! With the `serde` feature, settings and results survive a JSON round trip unchanged.
#![cfg(feature = "serde")]

use roadchaos_rqa::{Analysis, Engine, Norm, Points, Profile, Progress, Settings, rqa};

#[test]
fn analysis_and_settings_round_trip() {
    let x: Vec<f64> = (0..300).map(|i| (0.3 * i as f64).sin()).collect();
    let p = Points::delay_embedding(&x, 2, 2).unwrap();
    let s = Settings::new(Norm::Maximum, 0.1, Profile::Pyunicorn);
    let a = rqa(&p, &s, Engine::MatrixFree, &Progress::new()).unwrap();
    let back: Analysis = serde_json::from_str(&serde_json::to_string(&a).unwrap()).unwrap();
    assert_eq!(back, a);
    let back: Settings = serde_json::from_str(&serde_json::to_string(&s).unwrap()).unwrap();
    assert_eq!(back, s);
}

/// Settings written before TREND existed (no `trend_border`) read with the profiles' border.
#[test]
fn settings_without_a_trend_border_read_with_the_default() {
    let s = Settings::new(Norm::Euclidean, 0.2, Profile::RecurrenceAnalysisJl);
    let mut v: serde_json::Value = serde_json::to_value(s).unwrap();
    v["conventions"]
        .as_object_mut()
        .unwrap()
        .remove("trend_border")
        .unwrap();
    let back: Settings = serde_json::from_value(v).unwrap();
    assert_eq!(back, s);
    assert_eq!(back.conventions.trend_border, 10);
}
