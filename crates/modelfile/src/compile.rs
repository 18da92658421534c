//! A model file with its parameters' values: the equations with the parameters folded in,
//! their Jacobian and tangent equations derived, and the tapes that evaluate them; checked at
//! the rest state.

use std::sync::Arc;

use roadchaos_expr::{Fun, Graph, Input, Node, NodeId, Tape, derivative};

use crate::error::ModelFileError;
use crate::spec::ModelFile;

/// The tapes of one model at one set of parameter values.
///
/// Variables: `t`, `omega` shared; `a`, the state `y` and the tangent `δ` per lane (lane
/// registers `0`, `1..1 + N`, `1 + N..1 + 2N`).
#[derive(Debug)]
pub(crate) struct Compiled {
    /// `f(t, y)`.
    pub rhs: Tape,
    /// `f(t, y)` and `J δ`.
    pub tangent: Tape,
    /// `J` by rows.
    pub jacobian: Tape,
    /// The escape margin of `y`.
    pub escape: Tape,
    /// The same, without the tape where it is a threshold on one component.
    pub escape_form: Margin,
    /// The well's margin of `(q, p) = (y₀, y₁)`.
    pub well: Tape,
    /// The graph of [`basin`](Self::basin), over `t`, `omega`, `a` and the state.
    pub graph: Graph,
    /// The basin's start of the components after the first two (empty: the rest state's).
    pub basin: Vec<NodeId>,
}

/// An escape margin's form: most are a threshold on one component, computed here without a
/// tape (the same operations, so the same bits); the others by their tape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Margin {
    /// `y[k] − c`.
    Above(usize, f64),
    /// `c − y[k]`.
    Below(usize, f64),
    /// `−y[k]`.
    Negative(usize),
    /// `|y[k]| − c`.
    Outside(usize, f64),
    /// Any other expression.
    Tape,
}

impl Margin {
    /// The form of the margin `id` (the state `y[k]` is the variable `3 + k`).
    fn of(g: &Graph, id: NodeId) -> Self {
        let state = |n: NodeId| match g.node(n) {
            Node::Var(v) if v >= 3 => Some(v as usize - 3),
            _ => None,
        };
        match g.node(id) {
            Node::Sub(a, b) => match (state(a), g.constant(b), g.constant(a), state(b)) {
                (Some(k), Some(c), _, _) => Margin::Above(k, c),
                (_, _, Some(c), Some(k)) => Margin::Below(k, c),
                _ => match (g.node(a), g.constant(b)) {
                    (Node::Fun(Fun::Abs, x), Some(c)) => {
                        state(x).map_or(Margin::Tape, |k| Margin::Outside(k, c))
                    }
                    _ => Margin::Tape,
                },
            },
            Node::Neg(a) => state(a).map_or(Margin::Tape, Margin::Negative),
            _ => Margin::Tape,
        }
    }

    /// The margin of `y`, or `None` where the tape computes it.
    #[inline(always)]
    pub fn value(self, y: &[f64]) -> Option<f64> {
        match self {
            Margin::Above(k, c) => Some(y[k] - c),
            Margin::Below(k, c) => Some(c - y[k]),
            Margin::Negative(k) => Some(-y[k]),
            Margin::Outside(k, c) => Some(y[k].abs() - c),
            Margin::Tape => None,
        }
    }
}

/// The graph's inputs: `t`, `omega` shared, the rest per lane.
fn inputs(n: usize) -> Vec<Input> {
    let mut v = vec![Input::Shared(0), Input::Shared(1), Input::Lane(0)];
    v.extend((0..2 * n).map(|k| Input::Lane(1 + k as u32)));
    v
}

impl ModelFile {
    /// The equations at the parameter values `values` (in the order of
    /// [`parameters`](Self::parameters)), compiled; refused where the rest state gives a
    /// non-finite rate or Jacobian (a division by zero, say), sits outside the well or has
    /// escaped.
    pub(crate) fn compile(&self, values: &[f64]) -> Result<Arc<Compiled>, ModelFileError> {
        let n = self.states.len();
        let first_parameter = 3 + n as u32;
        let mut g = Graph::new();
        let roots: Vec<NodeId> = self
            .rates
            .iter()
            .map(|r| r.node)
            .chain([self.escape.node, self.well.node])
            .chain(self.basin.iter().map(|b| b.node))
            .collect();
        let mut vars = |g: &mut Graph, v: u32| {
            if v >= first_parameter {
                g.num(values[(v - first_parameter) as usize])
            } else {
                g.var(v)
            }
        };
        let copied = self.graph.copy_into(&roots, &mut g, &mut vars);
        let (f, others) = copied.split_at(n);
        let (margins, basin) = others.split_at(2);
        let mut jac = Vec::with_capacity(n * n);
        for fi in f {
            for j in 0..n {
                jac.push(derivative(&mut g, *fi, 3 + j as u32));
            }
        }
        let mut tangent: Vec<NodeId> = f.to_vec();
        for i in 0..n {
            let mut sum = g.num(0.0);
            for j in 0..n {
                let delta = g.var(3 + (n + j) as u32);
                let term = g.mul(jac[i * n + j], delta);
                sum = g.add(sum, term);
            }
            tangent.push(sum);
        }
        self.check_rest(&g, f, &jac, margins)?;
        self.check_basin(&g, basin)?;
        if let Some(jump) = crate::continuity::first_jump(&g, margins[0], &self.rest) {
            let at: Vec<String> = self
                .states
                .iter()
                .zip(&jump.state)
                .map(|(s, v)| format!("{} = {v:.6}", s.name))
                .collect();
            return Err(ModelFileError::at(
                &self.text,
                self.escape.offset,
                format!(
                    "the escape margin is not continuous: it jumps from {} to {} where an if's condition switches (near {}); write it with min, max or abs, or let both branches agree there",
                    jump.below,
                    jump.above,
                    at.join(", ")
                ),
            ));
        }
        let inputs = inputs(n);
        let tape =
            |outs: &[NodeId]| Tape::new(&g, outs, &inputs).expect("every variable has an input");
        let (rhs, tangent, jacobian) = (tape(f), tape(&tangent), tape(&jac));
        let (escape, well) = (tape(&margins[..1]), tape(&margins[1..]));
        let escape_form = Margin::of(&g, margins[0]);
        let basin = basin.to_vec();
        Ok(Arc::new(Compiled {
            rhs,
            tangent,
            jacobian,
            escape,
            escape_form,
            well,
            graph: g,
            basin,
        }))
    }

    /// The checks at the rest state (`t = 0`, `omega = 1`, `a = 0`).
    fn check_rest(
        &self,
        g: &Graph,
        f: &[NodeId],
        jac: &[NodeId],
        margins: &[NodeId],
    ) -> Result<(), ModelFileError> {
        let n = self.states.len();
        let mut vars = vec![0.0, 1.0, 0.0];
        vars.extend(&self.rest);
        vars.extend(std::iter::repeat_n(0.0, n));
        let at = |k: usize| self.rates[k].offset;
        for (k, fi) in f.iter().enumerate() {
            let v = g.eval(*fi, &vars);
            if !v.is_finite() {
                return Err(ModelFileError::at(
                    &self.text,
                    at(k),
                    format!(
                        "the rate of {} is {v} at the rest state (a division by zero?)",
                        self.states[k].name
                    ),
                ));
            }
            for j in 0..n {
                let d = g.eval(jac[k * n + j], &vars);
                if !d.is_finite() {
                    return Err(ModelFileError::at(
                        &self.text,
                        at(k),
                        format!(
                            "the derivative of {}'s rate by {} is {d} at the rest state",
                            self.states[k].name, self.states[j].name
                        ),
                    ));
                }
            }
        }
        let escape = g.eval(margins[0], &vars);
        if escape.is_nan() || escape >= 0.0 {
            return Err(ModelFileError::at(
                &self.text,
                self.escape.offset,
                format!(
                    "the escape margin is {escape} at the rest state: it must be negative there (escaped exactly where it is positive)"
                ),
            ));
        }
        let well = g.eval(margins[1], &vars);
        if well.is_nan() || well >= 0.0 {
            return Err(ModelFileError::at(
                &self.text,
                self.well.offset,
                format!(
                    "the well's margin is {well} at the rest state: the rest state must lie inside the well (margin < 0)"
                ),
            ));
        }
        Ok(())
    }

    /// The basin's start is finite at the rest state's `(q, p)` (`omega = 1`, `a = 0`).
    fn check_basin(&self, g: &Graph, basin: &[NodeId]) -> Result<(), ModelFileError> {
        let mut vars = vec![0.0, 1.0, 0.0];
        vars.extend(&self.rest);
        for (k, b) in basin.iter().enumerate() {
            let v = g.eval(*b, &vars);
            if !v.is_finite() {
                return Err(ModelFileError::at(
                    &self.text,
                    self.basin[k].offset,
                    format!(
                        "the basin's start of {} is {v} at the rest state (omega = 1, a = 0)",
                        self.states[k + 2].name
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Every check of [`compile`](Self::compile) at the defaults with `overrides`, and the
    /// Melnikov reduction's separatrix.
    pub(crate) fn check_values(&self, overrides: &[(&str, f64)]) -> Result<(), ModelFileError> {
        let values = self
            .values(overrides)
            .map_err(|m| ModelFileError::at(&self.text, 0, m))?;
        self.compile(&values)?;
        crate::FileMelnikov::new(self, overrides).map(drop)
    }
}
