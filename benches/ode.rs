//! ODE steppers on the quarter-car right-hand side: ns per accepted step for RK4, DOPRI5 and
//! DOP853 at rtol = atol = 1e-6, 1e-8, 1e-10, beside the `ode_solvers` Dopri5 and the
//! `differential-equations` DOP853 on the same problem and tolerances.
//!
//! Before timing, a table of accuracy (max-norm error of the final state against a DOP853 run at
//! 1e-13) and work is printed to stderr, so speed is compared at known accuracy.
//! Run: `cargo bench -p roadchaos-benches --bench ode`.

use std::hint::black_box;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use differential_equations::prelude::{ExplicitRungeKutta, IVP, ODE};
use roadchaos_model::{QuarterCar, Variant, presets};
use roadchaos_ode::{Discard, Dop853, Dopri5, Integrator, Method, Options, Output, Rk4, System};

const T_END: f64 = 200.0;
const Y0: [f64; 4] = [0.0; 4];
const TOLS: [f64; 3] = [1e-6, 1e-8, 1e-10];

fn car() -> QuarterCar<roadchaos_model::Harmonic> {
    QuarterCar::new(presets::PAPER, presets::POINT_2, Variant::Derived).unwrap()
}

/// The quarter car behind the `ode_solvers` trait.
struct OdeSolversCar(QuarterCar<roadchaos_model::Harmonic>);
impl ode_solvers::System<f64, ode_solvers::Vector4<f64>> for OdeSolversCar {
    fn system(&self, t: f64, y: &ode_solvers::Vector4<f64>, dy: &mut ode_solvers::Vector4<f64>) {
        let mut d = [0.0; 4];
        self.0.rhs(t, &[y[0], y[1], y[2], y[3]], &mut d);
        dy.copy_from_slice(&d);
    }
}

/// The quarter car behind the `differential-equations` trait.
struct DeCar(QuarterCar<roadchaos_model::Harmonic>);
impl ODE<f64, [f64; 4]> for DeCar {
    fn diff(&self, t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
        self.0.rhs(t, y, dydt);
    }
}

struct Run {
    y: [f64; 4],
    steps: u64,
    evals: u64,
}

fn ours<M: Method<4>>(method: M, opts: Options<4>) -> Run {
    let sol = Integrator::new(method, opts)
        .solve(&car(), 0.0, Y0, T_END, Output::None, &mut Discard)
        .unwrap();
    Run {
        y: sol.y,
        steps: sol.stats.accepted,
        evals: sol.stats.rhs_evals,
    }
}

/// `ode_solvers` Dopri5 with `Sparse` output (the state after every step; its final state is
/// the solver's own). Its `Dense` output evaluated at `x_end` returned a wrong state here (see
/// docs/benchmarks.md), so it is not used.
fn ode_solvers_dopri5(tol: f64) -> Run {
    ode_solvers_dopri5_with(tol, ode_solvers::dop_shared::OutputType::Sparse, T_END)
}

fn ode_solvers_dopri5_with(tol: f64, out: ode_solvers::dop_shared::OutputType, dx: f64) -> Run {
    let mut s = ode_solvers::Dopri5::new(
        OdeSolversCar(car()),
        0.0,
        T_END,
        dx,
        ode_solvers::Vector4::from(Y0),
        tol,
        tol,
    );
    s.set_output(out);
    let stats = s.integrate().unwrap();
    let y = s.y_out().last().unwrap();
    Run {
        y: [y[0], y[1], y[2], y[3]],
        steps: u64::from(stats.accepted_steps),
        evals: u64::from(stats.num_eval),
    }
}

fn de_dop853(tol: f64) -> Run {
    let sys = DeCar(car());
    let sol = IVP::ode(&sys, 0.0, T_END, Y0)
        .t_eval([T_END])
        .method(ExplicitRungeKutta::dop853().rtol(tol).atol(tol))
        .solve()
        .unwrap();
    Run {
        y: *sol.y.last().unwrap(),
        steps: sol.steps.accepted as u64,
        evals: sol.evals.function as u64,
    }
}

fn dist(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn accuracy_table() {
    let reference = ours(Dop853::new(), Options::default().rtol(1e-13).atol(1e-13)).y;
    eprintln!(
        "quarter car (point 2, Derived), tau in [0, {T_END}], error = max |y - y_ref| at the end"
    );
    eprintln!(
        "{:<28} {:>8} {:>12} {:>9} {:>9}",
        "solver", "tol", "error", "steps", "rhs"
    );
    let line = |name: &str, tol: f64, r: Run| {
        eprintln!(
            "{name:<28} {tol:>8.0e} {:>12.3e} {:>9} {:>9}",
            dist(&r.y, &reference),
            r.steps,
            r.evals
        );
    };
    for tol in TOLS {
        let opts = Options::default().rtol(tol).atol(tol);
        line("roadchaos DOPRI5", tol, ours(Dopri5::new(), opts.clone()));
        line("ode_solvers Dopri5", tol, ode_solvers_dopri5(tol));
        let dense = ode_solvers::dop_shared::OutputType::Dense;
        line(
            "ode_solvers Dopri5, Dense dx=1",
            tol,
            ode_solvers_dopri5_with(tol, dense, 1.0),
        );
        line("roadchaos DOP853", tol, ours(Dop853::new(), opts));
        line("differential-equations DOP853", tol, de_dop853(tol));
    }
    for h in [0.01, 0.005] {
        line(
            "roadchaos RK4 (h)",
            h,
            ours(Rk4::new(), Options::default().fixed_step(h)),
        );
    }
}

fn steppers(c: &mut Criterion) {
    accuracy_table();
    let mut g = c.benchmark_group("ode/quarter_car");
    for tol in TOLS {
        let opts = Options::default().rtol(tol).atol(tol);
        let steps = ours(Dopri5::new(), opts.clone()).steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_with_input(BenchmarkId::new("roadchaos_dopri5", tol), &opts, |b, o| {
            b.iter(|| black_box(ours(Dopri5::new(), o.clone()).y))
        });
        let steps = ode_solvers_dopri5(tol).steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_with_input(
            BenchmarkId::new("ode_solvers_dopri5", tol),
            &tol,
            |b, &t| b.iter(|| black_box(ode_solvers_dopri5(t).y)),
        );
        let steps = ours(Dop853::new(), opts.clone()).steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_with_input(BenchmarkId::new("roadchaos_dop853", tol), &opts, |b, o| {
            b.iter(|| black_box(ours(Dop853::new(), o.clone()).y))
        });
        let steps = de_dop853(tol).steps;
        g.throughput(Throughput::Elements(steps));
        g.bench_with_input(BenchmarkId::new("diffeq_dop853", tol), &tol, |b, &t| {
            b.iter(|| black_box(de_dop853(t).y))
        });
    }
    let h = 0.01;
    g.throughput(Throughput::Elements((T_END / h).round() as u64));
    g.bench_function(BenchmarkId::new("roadchaos_rk4", h), |b| {
        b.iter(|| black_box(ours(Rk4::new(), Options::default().fixed_step(h)).y))
    });
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = steppers
}
criterion_main!(benches);
