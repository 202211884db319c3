use super::{Arena, Id, Node};

/// Numeric evaluation of arena nodes for given symbol values, for tests: evaluates every node
/// in index order.
pub struct Evaluator<'a> {
    arena: &'a Arena,
    values: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    /// Evaluates every node with `symbols[s]` as the value of symbol `s`.
    pub fn new(arena: &'a Arena, symbols: &[f64]) -> Self {
        let mut values = Vec::with_capacity(arena.len());
        for node in &arena.nodes {
            let v = match node {
                Node::Const(bits) => f64::from_bits(*bits),
                Node::Sym(s) => symbols[s.0 as usize],
                Node::Add(ops) => ops.iter().map(|o| values[o.index()]).sum(),
                Node::Mul(ops) => ops.iter().map(|o| values[o.index()]).product(),
                Node::Pow(b, k) => f64::powi(values[b.index()], *k),
                Node::Sin(a) => f64::sin(values[a.index()]),
                Node::Cos(a) => f64::cos(values[a.index()]),
                Node::Sqrt(a) => f64::sqrt(values[a.index()]),
            };
            values.push(v);
        }
        Evaluator { arena, values }
    }

    /// Value of one node.
    pub fn value(&self, id: Id) -> f64 {
        debug_assert!(id.index() < self.arena.len());
        self.values[id.index()]
    }
}
