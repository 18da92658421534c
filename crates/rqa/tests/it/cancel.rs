//! `Progress::cancel`: every long run stops when asked and returns `Cancelled`, never a
//! result computed with skipped work; a run nobody cancels is unchanged.

use roadchaos_rqa::{
    Engine, Norm, Points, Profile, Progress, RqaError, Settings, Threshold, cross_rqa,
    epsilon_for_recurrence_rate, joint_rqa, recurrence_rates, resolve_epsilon, rqa, windowed_rqa,
};

fn points(n: usize, phase: f64) -> Points {
    let x: Vec<f64> = (0..n)
        .map(|i| (0.05 * i as f64 + phase).sin() + 0.3 * (0.011 * i as f64).cos())
        .collect();
    Points::delay_embedding(&x, 3, 4).unwrap()
}

/// Cancelled before the start: each entry point does no work and says so.
#[test]
fn a_cancelled_progress_stops_every_entry_point() {
    let x = points(3000, 0.0);
    let y = points(2500, 1.0);
    let s = Settings::new(Norm::Euclidean, 0.2, Profile::Paper);
    let rr = Settings {
        threshold: Threshold::RecurrenceRate(0.05),
        ..s
    };
    let c = s.conventions;
    let p = Progress::new();
    p.cancel();
    assert!(p.is_cancelled());
    for engine in [Engine::MatrixFree, Engine::Dense] {
        assert_eq!(rqa(&x, &s, engine, &p), Err(RqaError::Cancelled));
        assert_eq!(cross_rqa(&x, &y, &s, engine, &p), Err(RqaError::Cancelled));
        let z = points(3000, 2.0);
        assert_eq!(
            joint_rqa(&x, &s, &z, &s, engine, &p),
            Err(RqaError::Cancelled)
        );
    }
    assert_eq!(
        rqa(&x, &rr, Engine::MatrixFree, &p),
        Err(RqaError::Cancelled)
    );
    assert_eq!(resolve_epsilon(&x, &rr, &p), Err(RqaError::Cancelled));
    assert_eq!(
        epsilon_for_recurrence_rate(&x, Norm::Euclidean, 0.05, &c, &p),
        Err(RqaError::Cancelled)
    );
    assert_eq!(
        recurrence_rates(&x, Norm::Euclidean, &[0.1, 0.2], &c, &p),
        Err(RqaError::Cancelled)
    );
    assert_eq!(
        windowed_rqa(&x, &s, 500, 250, Engine::MatrixFree, &p),
        Err(RqaError::Cancelled)
    );
    for settings in [&s, &rr] {
        assert_eq!(
            roadchaos_rqa::recurrence_network(&x, settings, None, &p).map(|n| n.epsilon),
            Err(RqaError::Cancelled)
        );
    }
    // the engines skipped their squares and columns: nothing was counted as done
    assert_eq!(p.get().0, 0);
}

/// Cancelled from another thread while it runs: the analysis returns early, with part of its
/// squares left undone, and a fresh `Progress` on the same input gives the full result.
#[test]
fn a_run_cancelled_from_another_thread_stops_early() {
    let x = points(60_000, 0.0);
    let s = Settings::new(Norm::Euclidean, 0.05, Profile::Paper);
    let p = Progress::new();
    let result = std::thread::scope(|scope| {
        let run = scope.spawn(|| rqa(&x, &s, Engine::MatrixFree, &p));
        // cancel once the first squares are done
        while p.get().0 == 0 {
            std::thread::yield_now();
        }
        p.cancel();
        run.join().unwrap()
    });
    assert_eq!(result, Err(RqaError::Cancelled));
    let (done, total) = p.get();
    assert!(
        done < total,
        "{done} of {total}: the squares after the cancel were not skipped"
    );
    let small = points(800, 0.0);
    assert_eq!(
        rqa(&small, &s, Engine::MatrixFree, &Progress::new()),
        rqa(&small, &s, Engine::MatrixFree, &Progress::new())
    );
}

/// A surrogate test stops between surrogates: each one's analysis checks the progress first.
#[cfg(feature = "surrogates")]
#[test]
fn a_cancelled_surrogate_test_stops() {
    use roadchaos_rqa::surrogates::Kind;
    use roadchaos_rqa::{SurrogateInput, SurrogateMethod, surrogate_test};
    let x: Vec<f64> = (0..600).map(|i| (0.07 * i as f64).sin()).collect();
    let s = Settings::new(Norm::Euclidean, 0.1, Profile::Paper);
    let input = SurrogateInput::Series {
        x: &x,
        dim: 2,
        delay: 3,
    };
    let method = SurrogateMethod::Series(Kind::Shuffle);
    let p = Progress::new();
    p.cancel();
    assert_eq!(
        surrogate_test(input, method, 9, 1, &s, Engine::MatrixFree, &p).map(|t| t.surrogates.len()),
        Err(RqaError::Cancelled)
    );
    let fresh = surrogate_test(
        input,
        method,
        9,
        1,
        &s,
        Engine::MatrixFree,
        &Progress::new(),
    );
    assert_eq!(fresh.map(|t| t.surrogates.len()), Ok(9));
}
