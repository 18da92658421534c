//! The tape computes what the graph computes, bit for bit, for one lane and eight, and keeps
//! the terms of the shared inputs alone out of the lane phase.

use roadchaos_expr::{Graph, Input, Tape, derivative, parse};

const NAMES: [&str; 5] = ["t", "omega", "x", "v", "a"];
const INPUTS: [Input; 5] = [
    Input::Shared(0),
    Input::Shared(1),
    Input::Lane(0),
    Input::Lane(1),
    Input::Lane(2),
];

fn graph() -> (Graph, Vec<roadchaos_expr::NodeId>) {
    let mut g = Graph::new();
    let mut outs = vec![
        parse("v", &NAMES, &mut g).unwrap(),
        parse(
            "-0.1*v - x + x^2 + a*sin(omega*t) + if(x < 0, abs(x), min(x, v)) + tanh(v)^3",
            &NAMES,
            &mut g,
        )
        .unwrap(),
    ];
    let jac: Vec<_> = outs
        .clone()
        .into_iter()
        .flat_map(|o| [2u32, 3].map(|v| (o, v)))
        .collect();
    for (o, v) in jac {
        outs.push(derivative(&mut g, o, v));
    }
    (g, outs)
}

#[test]
fn one_lane_and_eight_equal_the_graph_bit_for_bit() {
    let (g, outs) = graph();
    let tape = Tape::new(&g, &outs, &INPUTS).unwrap();
    let (t, omega) = (0.37, 1.5);
    let shared = tape.shared(&[t, omega]);
    let mut regs = vec![[0.0; 8]; tape.registers()];
    let lanes: Vec<[f64; 3]> = (0..8)
        .map(|l| {
            let l = l as f64;
            [0.3 * l - 1.0, 0.7 - 0.2 * l, 0.01 * l]
        })
        .collect();
    for (l, s) in lanes.iter().enumerate() {
        for k in 0..3 {
            regs[k][l] = s[k];
        }
    }
    tape.lanes(&shared, &mut regs);
    for (k, o) in outs.iter().enumerate() {
        let out = tape.output(k, &shared, &regs);
        for (l, s) in lanes.iter().enumerate() {
            let want = g.eval(*o, &[t, omega, s[0], s[1], s[2]]);
            assert_eq!(out[l].to_bits(), want.to_bits(), "output {k}, lane {l}");
            // one lane alone
            let mut one = vec![[0.0; 1]; tape.registers()];
            for j in 0..3 {
                one[j] = [s[j]];
            }
            tape.lanes(&shared, &mut one);
            assert_eq!(tape.output(k, &shared, &one)[0].to_bits(), want.to_bits());
        }
    }
}

#[test]
fn terms_of_time_alone_are_shared() {
    let mut g = Graph::new();
    let e = parse("a*sin(omega*t) + cos(omega*t)^2 - x", &NAMES, &mut g).unwrap();
    let tape = Tape::new(&g, &[e], &INPUTS).unwrap();
    // sin(ωt), cos(ωt)^2 and ωt in the shared phase; a·s, the sum, the difference per lane
    assert_eq!(tape.lane_instructions(), 3);
    let missing = Tape::new(&g, &[e], &INPUTS[..3]);
    assert!(missing.is_err());
}
