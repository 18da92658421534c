//! Symbolic derivatives: `∂e/∂x` by the rules of calculus, built in the same graph (so a
//! Jacobian shares nodes with its equations) and simplified by its constructors.

use crate::graph::{Cmp, Fun, Graph, Node, NodeId};

/// `∂id/∂var`, a node of `g`. Where a rule has no derivative (`abs` at 0, the corner of
/// `min`/`max`, the jump of `if`) it takes the branch's: `sign(a)`, the chosen argument's, the
/// chosen value's.
///
/// ```
/// use roadchaos_expr::{Graph, derivative};
/// let mut g = Graph::new();
/// let x = g.var(0);
/// let x3 = g.powi(x, 3);
/// let d = derivative(&mut g, x3, 0); // 3 x^2
/// assert_eq!(g.eval(d, &[2.0]), 12.0);
/// ```
pub fn derivative(g: &mut Graph, id: NodeId, var: u32) -> NodeId {
    let mut d: Vec<NodeId> = Vec::with_capacity(id.index() + 1);
    for k in 0..=id.index() {
        let node = g.nodes()[k];
        let here = NodeId(k as u32);
        let dk = rule(g, here, node, var, |c| d[c.index()]);
        d.push(dk);
    }
    d[id.index()]
}

/// The derivative of one node from its children's (`dc`).
fn rule(
    g: &mut Graph,
    here: NodeId,
    node: Node,
    var: u32,
    dc: impl Fn(NodeId) -> NodeId,
) -> NodeId {
    match node {
        Node::Const(_) => g.num(0.0),
        Node::Var(i) => g.num(if i == var { 1.0 } else { 0.0 }),
        Node::Neg(a) => {
            let da = dc(a);
            g.neg(da)
        }
        Node::Add(a, b) => {
            let (da, db) = (dc(a), dc(b));
            g.add(da, db)
        }
        Node::Sub(a, b) => {
            let (da, db) = (dc(a), dc(b));
            g.sub(da, db)
        }
        Node::Mul(a, b) => {
            let (da, db) = (dc(a), dc(b));
            let l = g.mul(da, b);
            let r = g.mul(a, db);
            g.add(l, r)
        }
        Node::Div(a, b) => {
            // (a/b)' = a'/b − (a/b) b'/b
            let (da, db) = (dc(a), dc(b));
            let l = g.div(da, b);
            let q = g.div(db, b);
            let r = g.mul(here, q);
            g.sub(l, r)
        }
        Node::Pow(a, b) => {
            // (a^b)' = a^b (b' ln a + b a'/a)
            let (da, db) = (dc(a), dc(b));
            let ln = g.fun(Fun::Ln, a);
            let l = g.mul(db, ln);
            let q = g.div(da, a);
            let r = g.mul(b, q);
            let s = g.add(l, r);
            g.mul(here, s)
        }
        Node::Powi(a, n) => {
            let da = dc(a);
            let p = g.powi(a, n - 1);
            let c = g.num(f64::from(n));
            let cp = g.mul(c, p);
            g.mul(cp, da)
        }
        Node::Fun(f, a) => {
            let da = dc(a);
            let outer = outer_derivative(g, here, f, a);
            g.mul(outer, da)
        }
        Node::Min(a, b) => {
            let (da, db) = (dc(a), dc(b));
            g.select(Cmp::Le, a, b, da, db)
        }
        Node::Max(a, b) => {
            let (da, db) = (dc(a), dc(b));
            g.select(Cmp::Le, b, a, da, db)
        }
        Node::Atan2(y, x) => {
            // atan2(y, x)' = (x y' − y x') / (x² + y²)
            let (dy, dx) = (dc(y), dc(x));
            let (xdy, ydx) = (g.mul(x, dy), g.mul(y, dx));
            let top = g.sub(xdy, ydx);
            let (x2, y2) = (g.powi(x, 2), g.powi(y, 2));
            let bottom = g.add(x2, y2);
            g.div(top, bottom)
        }
        Node::Select(c, [l, r, t, e]) => {
            let (dt, de) = (dc(t), dc(e));
            g.select(c, l, r, dt, de)
        }
    }
}

/// `f'(a)`, where `here` is the node `f(a)`.
fn outer_derivative(g: &mut Graph, here: NodeId, f: Fun, a: NodeId) -> NodeId {
    match f {
        Fun::Sin => g.fun(Fun::Cos, a),
        Fun::Cos => {
            let s = g.fun(Fun::Sin, a);
            g.neg(s)
        }
        Fun::Tan => {
            // 1 + tan²
            let one = g.num(1.0);
            let t2 = g.powi(here, 2);
            g.add(one, t2)
        }
        Fun::Exp => here,
        Fun::Ln => {
            let one = g.num(1.0);
            g.div(one, a)
        }
        Fun::Sqrt => {
            let half = g.num(0.5);
            g.div(half, here)
        }
        Fun::Abs => {
            let zero = g.num(0.0);
            let (minus, plus) = (g.num(-1.0), g.num(1.0));
            g.select(Cmp::Lt, a, zero, minus, plus)
        }
        Fun::Tanh => {
            let one = g.num(1.0);
            let t2 = g.powi(here, 2);
            g.sub(one, t2)
        }
        Fun::Sinh => g.fun(Fun::Cosh, a),
        Fun::Cosh => g.fun(Fun::Sinh, a),
    }
}
