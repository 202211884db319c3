use super::walk::Rewrite;
use super::{Arena, Id, Node, Symbol};
use std::collections::HashMap;

impl Arena {
    /// ∂e/∂s. `cache` memoises derivatives with respect to `s` and must only ever be used
    /// with the same symbol; reuse it across calls to share work.
    pub fn diff(&mut self, e: Id, s: Symbol, cache: &mut HashMap<Id, Id>) -> Id {
        self.rewrite(e, cache, &mut Derivative(Seed::Symbol(s)))
    }

    /// The directional derivative of `e` along the symbols' tangents in `seeds`
    /// (Σ ∂e/∂s · seeds[s], the symbols not in `seeds` held fixed): forward-mode
    /// differentiation, one pass whatever the number of symbols. `cache` must only be used
    /// with the same `seeds`.
    pub fn tangent(
        &mut self,
        e: Id,
        seeds: &HashMap<Symbol, Id>,
        cache: &mut HashMap<Id, Id>,
    ) -> Id {
        self.rewrite(e, cache, &mut Derivative(Seed::Tangents(seeds)))
    }
}

/// What the symbols' derivatives are.
enum Seed<'m> {
    /// 1 for this symbol, 0 for every other: the partial derivative.
    Symbol(Symbol),
    /// The given expression for the symbols listed, 0 for the others: a directional one.
    Tangents(&'m HashMap<Symbol, Id>),
}

/// Differentiation: the sum, product and chain rules from the symbols' seeds.
struct Derivative<'m>(Seed<'m>);

impl Rewrite for Derivative<'_> {
    fn leaf(&mut self, a: &mut Arena, leaf: Id) -> Id {
        match (a.node(leaf), &self.0) {
            (Node::Sym(t), Seed::Symbol(s)) if t == s => a.one(),
            (Node::Sym(t), Seed::Tangents(seeds)) => match seeds.get(t) {
                Some(&d) => d,
                None => a.zero(),
            },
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
