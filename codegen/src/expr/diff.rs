use super::walk::Rewrite;
use super::{Arena, Id, Node, Symbol};
use std::collections::HashMap;

impl Arena {
    /// ∂e/∂s. `cache` memoises derivatives with respect to `s` and must only ever be used
    /// with the same symbol; reuse it across calls to share work.
    pub fn diff(&mut self, e: Id, s: Symbol, cache: &mut HashMap<Id, Id>) -> Id {
        self.rewrite(e, cache, &mut Derivative(s))
    }
}

/// Differentiation by one symbol: the sum, product and chain rules.
struct Derivative(Symbol);

impl Rewrite for Derivative {
    fn leaf(&mut self, a: &mut Arena, leaf: Id) -> Id {
        match a.node(leaf) {
            Node::Sym(t) if *t == self.0 => a.one(),
            _ => a.zero(),
        }
    }

    /// A product's terms are built as each factor's derivative is known: the term with
    /// factor i differentiated, unless that derivative is zero.
    fn operand(&mut self, a: &mut Arena, parent: Id, i: usize, d: Id, kept: &mut Vec<Id>) {
        if !matches!(a.node(parent), Node::Mul(_)) {
            kept.push(d);
        } else if a.as_const(d) != Some(0.0) {
            let mut factors = a.children(parent).to_vec();
            factors[i] = d;
            kept.push(a.mul(&factors));
        }
    }

    fn node(&mut self, a: &mut Arena, node: Id, kept: Vec<Id>) -> Id {
        match *a.node(node) {
            Node::Const(_) | Node::Sym(_) => unreachable!("leaves have no operands"),
            Node::Add(_) | Node::Mul(_) => a.add(&kept),
            Node::Pow(b, k) => {
                let db = kept[0];
                if a.as_const(db) == Some(0.0) {
                    db
                } else {
                    let p = a.pow(b, k - 1);
                    let k = a.constant(k as f64);
                    a.mul(&[k, p, db])
                }
            }
            Node::Sin(x) => {
                let c = a.cos(x);
                a.mul(&[c, kept[0]])
            }
            Node::Cos(x) => {
                let sn = a.sin(x);
                let m = a.constant(-1.0);
                a.mul(&[m, sn, kept[0]])
            }
            Node::Sqrt(x) => {
                let r = a.sqrt(x);
                let h = a.constant(0.5);
                let inv = a.pow(r, -1);
                a.mul(&[h, kept[0], inv])
            }
        }
    }
}
