//! The expression graph: hash-consed nodes (an equal subexpression is one node), made through
//! constructors that fold constants and drop neutral elements, children always before parents.

use std::collections::HashMap;

/// A node of a [`Graph`] (an index; children have smaller ones than their parents).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub(crate) u32);

impl NodeId {
    /// The node's index in its graph.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// The functions of one argument.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Fun {
    /// `sin`.
    Sin,
    /// `cos`.
    Cos,
    /// `tan`.
    Tan,
    /// `exp`.
    Exp,
    /// `ln`, the natural logarithm.
    Ln,
    /// `sqrt`.
    Sqrt,
    /// `abs`.
    Abs,
    /// `tanh`.
    Tanh,
    /// `sinh`.
    Sinh,
    /// `cosh`.
    Cosh,
}

impl Fun {
    /// Every function with its name in the text.
    pub const ALL: [(&'static str, Fun); 10] = [
        ("sin", Fun::Sin),
        ("cos", Fun::Cos),
        ("tan", Fun::Tan),
        ("exp", Fun::Exp),
        ("ln", Fun::Ln),
        ("sqrt", Fun::Sqrt),
        ("abs", Fun::Abs),
        ("tanh", Fun::Tanh),
        ("sinh", Fun::Sinh),
        ("cosh", Fun::Cosh),
    ];

    /// The function's value at `x` (`libm`'s, out of line: inlined, its bodies would swell the
    /// tape's interpreter loop).
    #[inline(never)]
    pub fn apply(self, x: f64) -> f64 {
        match self {
            Fun::Sin => libm::sin(x),
            Fun::Cos => libm::cos(x),
            Fun::Tan => libm::tan(x),
            Fun::Exp => libm::exp(x),
            Fun::Ln => libm::log(x),
            Fun::Sqrt => x.sqrt(),
            Fun::Abs => x.abs(),
            Fun::Tanh => libm::tanh(x),
            Fun::Sinh => libm::sinh(x),
            Fun::Cosh => libm::cosh(x),
        }
    }
}

/// A comparison of `if(a < b, then, else)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Cmp {
    /// `<`.
    Lt,
    /// `<=`.
    Le,
}

impl Cmp {
    /// Whether `a` compares so with `b` (false if either is NaN).
    #[inline(always)]
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Cmp::Lt => a < b,
            Cmp::Le => a <= b,
        }
    }
}

/// One node: a constant, a variable, or an operation on earlier nodes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant (its bits, so that nodes hash).
    Const(u64),
    /// The variable of this index (the host says what each is).
    Var(u32),
    /// `−a`.
    Neg(NodeId),
    /// `a + b`.
    Add(NodeId, NodeId),
    /// `a − b`.
    Sub(NodeId, NodeId),
    /// `a · b`.
    Mul(NodeId, NodeId),
    /// `a / b`.
    Div(NodeId, NodeId),
    /// `a ^ b` for a `b` that is not a small whole constant.
    Pow(NodeId, NodeId),
    /// `a ^ n` for a whole `n`, `|n| ≤ 64`.
    Powi(NodeId, i32),
    /// `f(a)`.
    Fun(Fun, NodeId),
    /// `min(a, b)`.
    Min(NodeId, NodeId),
    /// `max(a, b)`.
    Max(NodeId, NodeId),
    /// `atan2(y, x)`, the angle of `(x, y)` in `(−π, π]`.
    Atan2(NodeId, NodeId),
    /// `if(l cmp r, then, else)`.
    Select(Cmp, [NodeId; 4]),
}

/// The value of a node from its children's values (`v` gives a child's).
#[inline(always)]
pub fn value(node: &Node, v: impl Fn(NodeId) -> f64) -> f64 {
    match *node {
        Node::Const(bits) => f64::from_bits(bits),
        Node::Var(_) => f64::NAN,
        Node::Neg(a) => -v(a),
        Node::Add(a, b) => v(a) + v(b),
        Node::Sub(a, b) => v(a) - v(b),
        Node::Mul(a, b) => v(a) * v(b),
        Node::Div(a, b) => v(a) / v(b),
        Node::Pow(a, b) => v(a).powf(v(b)),
        Node::Powi(a, n) => v(a).powi(n),
        Node::Fun(f, a) => f.apply(v(a)),
        Node::Min(a, b) => v(a).min(v(b)),
        Node::Max(a, b) => v(a).max(v(b)),
        Node::Atan2(a, b) => atan2(v(a), v(b)),
        Node::Select(c, [l, r, t, e]) => {
            if c.holds(v(l), v(r)) {
                v(t)
            } else {
                v(e)
            }
        }
    }
}

/// `libm::atan2`, out of line (see [`Fun::apply`]).
#[inline(never)]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// The largest whole exponent written as repeated multiplication ([`Node::Powi`]).
const MAX_POWI: f64 = 64.0;

/// Hash-consed nodes.
#[derive(Debug, Clone, Default)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, NodeId>,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// The nodes, children before parents.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node `id`.
    pub fn node(&self, id: NodeId) -> Node {
        self.nodes[id.index()]
    }

    /// The node, made once.
    fn intern(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = NodeId(self.nodes.len() as u32);
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }

    /// The constant `c`, if `id` is one.
    pub fn constant(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    fn is(&self, id: NodeId, c: f64) -> bool {
        self.constant(id)
            .is_some_and(|v| v.to_bits() == c.to_bits())
    }

    /// A node folded to its constant when every child is one.
    fn folded(&mut self, node: Node, children: &[NodeId]) -> NodeId {
        if children.iter().all(|&c| self.constant(c).is_some()) {
            let v = value(&node, |c| self.constant(c).unwrap_or(f64::NAN));
            return self.num(v);
        }
        self.intern(node)
    }

    /// The constant `c`.
    pub fn num(&mut self, c: f64) -> NodeId {
        self.intern(Node::Const(c.to_bits()))
    }

    /// The variable `index`.
    pub fn var(&mut self, index: u32) -> NodeId {
        self.intern(Node::Var(index))
    }

    /// `−a`.
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        if let Node::Neg(inner) = self.node(a) {
            return inner;
        }
        self.folded(Node::Neg(a), &[a])
    }

    /// `a + b`.
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if self.is(a, 0.0) {
            return b;
        }
        if self.is(b, 0.0) {
            return a;
        }
        if let Node::Neg(nb) = self.node(b) {
            return self.sub(a, nb);
        }
        self.folded(Node::Add(a, b), &[a, b])
    }

    /// `a − b`.
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if self.is(b, 0.0) {
            return a;
        }
        if self.is(a, 0.0) {
            return self.neg(b);
        }
        if let Node::Neg(nb) = self.node(b) {
            return self.add(a, nb);
        }
        self.folded(Node::Sub(a, b), &[a, b])
    }

    /// `a · b`.
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        for (x, y) in [(a, b), (b, a)] {
            if self.is(x, 0.0) && self.constant(y).is_none() {
                return x;
            }
            if self.is(x, 1.0) {
                return y;
            }
            if self.is(x, -1.0) {
                return self.neg(y);
            }
        }
        self.folded(Node::Mul(a, b), &[a, b])
    }

    /// `a / b`.
    pub fn div(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if self.is(b, 1.0) {
            return a;
        }
        self.folded(Node::Div(a, b), &[a, b])
    }

    /// `a ^ b` (a whole constant `b` of at most 64 as repeated multiplication).
    pub fn pow(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match self.constant(b) {
            Some(n) if n.fract() == 0.0 && n.abs() <= MAX_POWI => self.powi(a, n as i32),
            _ => self.folded(Node::Pow(a, b), &[a, b]),
        }
    }

    /// `a ^ n`.
    pub fn powi(&mut self, a: NodeId, n: i32) -> NodeId {
        match n {
            0 => self.num(1.0),
            1 => a,
            _ => self.folded(Node::Powi(a, n), &[a]),
        }
    }

    /// `f(a)`.
    pub fn fun(&mut self, f: Fun, a: NodeId) -> NodeId {
        self.folded(Node::Fun(f, a), &[a])
    }

    /// `min(a, b)`.
    pub fn min(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if a == b {
            return a;
        }
        self.folded(Node::Min(a, b), &[a, b])
    }

    /// `max(a, b)`.
    pub fn max(&mut self, a: NodeId, b: NodeId) -> NodeId {
        if a == b {
            return a;
        }
        self.folded(Node::Max(a, b), &[a, b])
    }

    /// `atan2(y, x)`.
    pub fn atan2(&mut self, y: NodeId, x: NodeId) -> NodeId {
        self.folded(Node::Atan2(y, x), &[y, x])
    }

    /// `if(l cmp r, then, otherwise)`.
    pub fn select(
        &mut self,
        cmp: Cmp,
        l: NodeId,
        r: NodeId,
        then: NodeId,
        otherwise: NodeId,
    ) -> NodeId {
        if then == otherwise {
            return then;
        }
        if let (Some(x), Some(y)) = (self.constant(l), self.constant(r)) {
            return if cmp.holds(x, y) { then } else { otherwise };
        }
        self.intern(Node::Select(cmp, [l, r, then, otherwise]))
    }

    /// The values of every node up to `id` with the variables `vars` (a reference evaluation,
    /// in order; the tape is the fast one).
    pub fn eval(&self, id: NodeId, vars: &[f64]) -> f64 {
        let mut values = Vec::with_capacity(id.index() + 1);
        for node in &self.nodes[..=id.index()] {
            let v = match *node {
                Node::Var(i) => vars.get(i as usize).copied().unwrap_or(f64::NAN),
                ref n => value(n, |c| values[c.index()]),
            };
            values.push(v);
        }
        values[id.index()]
    }

    /// Copies what `roots` need into `dst` through its constructors (so that constants fold
    /// and equal nodes merge), each variable `v` made by `vars(dst, v)`: a variable of `dst`, or
    /// a constant where a parameter takes its value. Returns the roots' nodes in `dst`.
    pub fn copy_into(
        &self,
        roots: &[NodeId],
        dst: &mut Graph,
        vars: &mut dyn FnMut(&mut Graph, u32) -> NodeId,
    ) -> Vec<NodeId> {
        let last = roots.iter().map(|r| r.index()).max().map_or(0, |m| m + 1);
        let mut at: Vec<NodeId> = Vec::with_capacity(last);
        for node in &self.nodes[..last] {
            let m = |id: NodeId| at[id.index()];
            let new = match *node {
                Node::Const(bits) => dst.num(f64::from_bits(bits)),
                Node::Var(v) => vars(dst, v),
                Node::Neg(a) => dst.neg(m(a)),
                Node::Add(a, b) => dst.add(m(a), m(b)),
                Node::Sub(a, b) => dst.sub(m(a), m(b)),
                Node::Mul(a, b) => dst.mul(m(a), m(b)),
                Node::Div(a, b) => dst.div(m(a), m(b)),
                Node::Pow(a, b) => dst.pow(m(a), m(b)),
                Node::Powi(a, n) => dst.powi(m(a), n),
                Node::Fun(f, a) => dst.fun(f, m(a)),
                Node::Min(a, b) => dst.min(m(a), m(b)),
                Node::Max(a, b) => dst.max(m(a), m(b)),
                Node::Atan2(a, b) => dst.atan2(m(a), m(b)),
                Node::Select(c, [l, r, t, e]) => dst.select(c, m(l), m(r), m(t), m(e)),
            };
            at.push(new);
        }
        roots.iter().map(|r| at[r.index()]).collect()
    }

    /// Whether `id` depends on the variable `var`.
    pub fn depends_on(&self, id: NodeId, var: u32) -> bool {
        let mut uses = vec![false; id.index() + 1];
        for (k, node) in self.nodes[..=id.index()].iter().enumerate() {
            uses[k] = match *node {
                Node::Var(i) => i == var,
                Node::Const(_) => false,
                _ => children(node).iter().any(|c| uses[c.index()]),
            };
        }
        uses[id.index()]
    }
}

/// The children of a node.
pub fn children(node: &Node) -> Vec<NodeId> {
    match *node {
        Node::Const(_) | Node::Var(_) => Vec::new(),
        Node::Neg(a) | Node::Powi(a, _) | Node::Fun(_, a) => vec![a],
        Node::Add(a, b)
        | Node::Sub(a, b)
        | Node::Mul(a, b)
        | Node::Div(a, b)
        | Node::Pow(a, b)
        | Node::Min(a, b)
        | Node::Max(a, b)
        | Node::Atan2(a, b) => vec![a, b],
        Node::Select(_, ids) => ids.to_vec(),
    }
}
