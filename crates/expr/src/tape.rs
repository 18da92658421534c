//! The straight-line program of a set of outputs: the nodes they need, in order, split into the
//! shared phase (nodes of the shared inputs alone — time, frequency — computed once per call,
//! in `f64`) and the lane phase (nodes of a lane's inputs, computed for `L` lanes at once).
//! Constants live in the tape; nothing but arithmetic is done.

use crate::graph::{Cmp, Fun, Graph, Node, NodeId, children};

/// The most values the shared phase keeps (its inputs included); further shared nodes are
/// computed in the lane phase instead.
pub const SHARED: usize = 16;

/// The shared phase's values at one call: a [`Tape::shared`]'s result, read by [`Tape::lanes`].
pub type SharedValues = [f64; SHARED];

/// What a variable of the graph is to the tape.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// The same for every lane (time, frequency): the shared input of this index.
    Shared(u32),
    /// Each lane's own (a state component, an amplitude): the lane register of this index.
    Lane(u32),
}

/// An instruction's operand.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Arg {
    /// A constant of the tape.
    K(u32),
    /// A shared value.
    S(u32),
    /// A lane register.
    L(u32),
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Op {
    Neg,
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Powi(i32),
    Fun(Fun),
    Min,
    Max,
    Atan2,
    Select(Cmp),
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Instr {
    op: Op,
    dst: u32,
    args: [Arg; 4],
}

/// Why a tape cannot be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TapeError {
    /// More shared inputs than the shared phase holds.
    #[error("{inputs} shared inputs, more than {SHARED}")]
    TooManyShared {
        /// How many were given.
        inputs: usize,
    },
    /// A variable of the graph that `inputs` does not say.
    #[error("variable {var} has no input")]
    UnknownVariable {
        /// The variable.
        var: u32,
    },
}

/// The program of `outputs` (see the module's documentation).
///
/// ```
/// use roadchaos_expr::{Graph, Input, Tape, parse};
/// let mut g = Graph::new();
/// // x' = v, v' = -x + a sin(omega t): t, omega shared; x, v, a per lane
/// let names = ["t", "omega", "x", "v", "a"];
/// let f = parse("-x + a*sin(omega*t)", &names, &mut g).unwrap();
/// let inputs = [Input::Shared(0), Input::Shared(1), Input::Lane(0), Input::Lane(1), Input::Lane(2)];
/// let tape = Tape::new(&g, &[f], &inputs).unwrap();
/// let shared = tape.shared(&[0.5, 2.0]);
/// let mut regs = vec![[0.0; 2]; tape.registers()];
/// regs[0] = [1.0, 2.0]; // x of two lanes
/// regs[2] = [0.1, 0.2]; // a
/// tape.lanes(&shared, &mut regs);
/// let out = tape.output(0, &shared, &regs);
/// assert_eq!(out, [-1.0 + 0.1 * 1f64.sin(), -2.0 + 0.2 * 1f64.sin()]);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Tape {
    constants: Vec<f64>,
    shared_inputs: usize,
    shared: Vec<Instr>,
    lane_inputs: usize,
    lane: Vec<Instr>,
    registers: usize,
    outputs: Vec<Arg>,
}

impl Tape {
    /// The tape of `outputs` of `g`, with `inputs[v]` saying what variable `v` is.
    pub fn new(g: &Graph, outputs: &[NodeId], inputs: &[Input]) -> Result<Self, TapeError> {
        let count = |f: fn(&Input) -> Option<u32>| {
            inputs
                .iter()
                .filter_map(f)
                .map(|i| i as usize + 1)
                .max()
                .unwrap_or(0)
        };
        let shared_inputs = count(|i| match i {
            Input::Shared(k) => Some(*k),
            Input::Lane(_) => None,
        });
        let lane_inputs = count(|i| match i {
            Input::Lane(k) => Some(*k),
            Input::Shared(_) => None,
        });
        if shared_inputs > SHARED {
            return Err(TapeError::TooManyShared {
                inputs: shared_inputs,
            });
        }
        let needed = reachable(g, outputs);
        let mut tape = Tape {
            constants: Vec::new(),
            shared_inputs,
            shared: Vec::new(),
            lane_inputs,
            lane: Vec::new(),
            registers: lane_inputs,
            outputs: Vec::new(),
        };
        let mut at: Vec<Option<Arg>> = vec![None; g.nodes().len()];
        for (k, node) in g.nodes().iter().enumerate() {
            if needed[k] {
                at[k] = Some(tape.place(node, &at, inputs)?);
            }
        }
        tape.outputs = outputs
            .iter()
            .map(|o| at[o.index()].unwrap_or(Arg::K(0)))
            .collect();
        Ok(tape)
    }

    /// Where the value of `node` will be: a constant, an input, or a new instruction's result.
    fn place(
        &mut self,
        node: &Node,
        at: &[Option<Arg>],
        inputs: &[Input],
    ) -> Result<Arg, TapeError> {
        let arg = |id: NodeId| at[id.index()].unwrap_or(Arg::K(0));
        let (op, kids): (Op, Vec<NodeId>) = match *node {
            Node::Const(bits) => {
                self.constants.push(f64::from_bits(bits));
                return Ok(Arg::K(self.constants.len() as u32 - 1));
            }
            Node::Var(v) => {
                return match inputs.get(v as usize) {
                    Some(Input::Shared(k)) => Ok(Arg::S(*k)),
                    Some(Input::Lane(k)) => Ok(Arg::L(*k)),
                    None => Err(TapeError::UnknownVariable { var: v }),
                };
            }
            Node::Neg(_) => (Op::Neg, children(node)),
            Node::Add(..) => (Op::Add, children(node)),
            Node::Sub(..) => (Op::Sub, children(node)),
            Node::Mul(..) => (Op::Mul, children(node)),
            Node::Div(..) => (Op::Div, children(node)),
            Node::Pow(..) => (Op::Pow, children(node)),
            Node::Powi(_, n) => (Op::Powi(n), children(node)),
            Node::Fun(f, _) => (Op::Fun(f), children(node)),
            Node::Min(..) => (Op::Min, children(node)),
            Node::Max(..) => (Op::Max, children(node)),
            Node::Atan2(..) => (Op::Atan2, children(node)),
            Node::Select(c, _) => (Op::Select(c), children(node)),
        };
        let mut args = [Arg::K(0); 4];
        for (slot, kid) in args.iter_mut().zip(&kids) {
            *slot = arg(*kid);
        }
        let lane = args[..kids.len()].iter().any(|a| matches!(a, Arg::L(_)));
        let shared_slots = self.shared_inputs + self.shared.len();
        if !lane && shared_slots < SHARED {
            self.shared.push(Instr {
                op,
                dst: shared_slots as u32,
                args,
            });
            return Ok(Arg::S(shared_slots as u32));
        }
        let dst = self.registers as u32;
        self.registers += 1;
        self.lane.push(Instr { op, dst, args });
        Ok(Arg::L(dst))
    }

    /// The lane registers a call needs: the lane inputs (`0..lane_inputs`, set by the caller)
    /// and the results.
    pub fn registers(&self) -> usize {
        self.registers
    }

    /// The number of instructions of the lane phase (what a call costs per lane).
    pub fn lane_instructions(&self) -> usize {
        self.lane.len()
    }

    /// The number of lane inputs.
    pub fn lane_inputs(&self) -> usize {
        self.lane_inputs
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs.len()
    }

    /// The shared phase for the shared inputs `inputs` (missing ones read as NaN).
    #[inline]
    pub fn shared(&self, inputs: &[f64]) -> SharedValues {
        let mut s = [f64::NAN; SHARED];
        for (slot, v) in s.iter_mut().zip(inputs.iter().take(self.shared_inputs)) {
            *slot = *v;
        }
        for ins in &self.shared {
            let [a, b, c, d] = ins.args.map(|x| self.scalar(x, &s));
            s[ins.dst as usize] = apply(ins.op, a, b, c, d);
        }
        s
    }

    #[inline(always)]
    fn scalar(&self, a: Arg, s: &SharedValues) -> f64 {
        match a {
            Arg::K(i) => self.constants.get(i as usize).copied().unwrap_or(0.0),
            Arg::S(i) => s[i as usize],
            Arg::L(_) => f64::NAN,
        }
    }

    #[inline(always)]
    fn load<const L: usize>(&self, a: Arg, s: &SharedValues, regs: &[[f64; L]]) -> [f64; L] {
        match a {
            Arg::L(i) => regs[i as usize],
            other => [self.scalar(other, s); L],
        }
    }

    /// The lane phase for `L` lanes: `regs[..lane_inputs()]` hold the lane inputs, the rest
    /// (at least [`registers`](Self::registers) in all) receives the results.
    ///
    /// Each instruction writes its register in place from its operands' registers (an
    /// operand is always an earlier register than the result: the registers below the result
    /// are read, the result's is written, nothing is copied through the stack).
    #[inline(always)]
    pub fn lanes<const L: usize>(&self, s: &SharedValues, regs: &mut [[f64; L]]) {
        for ins in &self.lane {
            let (below, from) = regs.split_at_mut(ins.dst as usize);
            let out = &mut from[0];
            let [a, b, c, d] = ins.args;
            match ins.op {
                Op::Add => self.binary(a, b, s, below, out, |x, y| x + y),
                Op::Sub => self.binary(a, b, s, below, out, |x, y| x - y),
                Op::Mul => self.binary(a, b, s, below, out, |x, y| x * y),
                Op::Div => self.binary(a, b, s, below, out, |x, y| x / y),
                Op::Min => self.binary(a, b, s, below, out, f64::min),
                Op::Max => self.binary(a, b, s, below, out, f64::max),
                Op::Neg => self.binary(a, a, s, below, out, |x, _| -x),
                Op::Powi(2) => self.binary(a, a, s, below, out, |x, _| x * x),
                op => {
                    let (a, b) = (self.load(a, s, below), self.load(b, s, below));
                    match op {
                        Op::Select(cmp) => {
                            let (c, d) = (self.load(c, s, below), self.load(d, s, below));
                            for l in 0..L {
                                out[l] = if cmp.holds(a[l], b[l]) { c[l] } else { d[l] };
                            }
                        }
                        Op::Powi(n) => (0..L).for_each(|l| out[l] = a[l].powi(n)),
                        Op::Fun(f) => fun_lanes(f, &a, out),
                        Op::Pow => pow_lanes(&a, &b, out),
                        _ => atan2_lanes(&a, &b, out),
                    }
                }
            }
        }
    }

    /// `out = f(a, b)` lane by lane, each operand read where it is: a register of `below`, or
    /// one constant or shared value for every lane.
    #[inline(always)]
    fn binary<const L: usize>(
        &self,
        a: Arg,
        b: Arg,
        s: &SharedValues,
        below: &[[f64; L]],
        out: &mut [f64; L],
        f: impl Fn(f64, f64) -> f64,
    ) {
        match (a, b) {
            (Arg::L(i), Arg::L(j)) => {
                let (x, y) = (&below[i as usize], &below[j as usize]);
                (0..L).for_each(|l| out[l] = f(x[l], y[l]));
            }
            (Arg::L(i), k) => {
                let (x, k) = (&below[i as usize], self.scalar(k, s));
                (0..L).for_each(|l| out[l] = f(x[l], k));
            }
            (k, Arg::L(j)) => {
                let (k, y) = (self.scalar(k, s), &below[j as usize]);
                (0..L).for_each(|l| out[l] = f(k, y[l]));
            }
            (k, m) => *out = [f(self.scalar(k, s), self.scalar(m, s)); L],
        }
    }

    /// Output `k` after [`lanes`](Self::lanes).
    #[inline(always)]
    pub fn output<const L: usize>(
        &self,
        k: usize,
        s: &SharedValues,
        regs: &[[f64; L]],
    ) -> [f64; L] {
        self.load(self.outputs[k], s, regs)
    }
}

/// `a^b` on every lane, out of line.
#[inline(never)]
fn pow_lanes<const L: usize>(a: &[f64; L], b: &[f64; L], r: &mut [f64; L]) {
    (0..L).for_each(|l| r[l] = a[l].powf(b[l]));
}

/// `atan2(a, b)` on every lane, out of line.
#[inline(never)]
fn atan2_lanes<const L: usize>(a: &[f64; L], b: &[f64; L], r: &mut [f64; L]) {
    (0..L).for_each(|l| r[l] = crate::graph::atan2(a[l], b[l]));
}

/// `f` on every lane, the function chosen once for all of them (out of line, as `libm`'s
/// bodies are: the interpreter's loop stays small).
#[inline(never)]
fn fun_lanes<const L: usize>(f: Fun, a: &[f64; L], r: &mut [f64; L]) {
    macro_rules! each {
        ($m:path) => {
            (0..L).for_each(|l| r[l] = $m(a[l]))
        };
    }
    match f {
        Fun::Sin => each!(libm::sin),
        Fun::Cos => each!(libm::cos),
        Fun::Tan => each!(libm::tan),
        Fun::Exp => each!(libm::exp),
        Fun::Ln => each!(libm::log),
        Fun::Sqrt => each!(f64::sqrt),
        Fun::Abs => each!(f64::abs),
        Fun::Tanh => each!(libm::tanh),
        Fun::Sinh => each!(libm::sinh),
        Fun::Cosh => each!(libm::cosh),
    }
}

/// One operation on scalars (`c`, `d` are the values `if` chooses between).
#[inline(always)]
fn apply(op: Op, a: f64, b: f64, c: f64, d: f64) -> f64 {
    match op {
        Op::Neg => -a,
        Op::Add => a + b,
        Op::Sub => a - b,
        Op::Mul => a * b,
        Op::Div => a / b,
        Op::Pow => a.powf(b),
        Op::Powi(n) => a.powi(n),
        Op::Fun(f) => f.apply(a),
        Op::Min => a.min(b),
        Op::Max => a.max(b),
        Op::Atan2 => crate::graph::atan2(a, b),
        Op::Select(cmp) => {
            if cmp.holds(a, b) {
                c
            } else {
                d
            }
        }
    }
}

/// Which nodes the outputs need.
fn reachable(g: &Graph, outputs: &[NodeId]) -> Vec<bool> {
    let mut needed = vec![false; g.nodes().len()];
    for o in outputs {
        needed[o.index()] = true;
    }
    for k in (0..g.nodes().len()).rev() {
        if needed[k] {
            for c in children(&g.nodes()[k]) {
                needed[c.index()] = true;
            }
        }
    }
    needed
}
