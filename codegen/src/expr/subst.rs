use super::walk::Rewrite;
use super::{Arena, Id, Node, Symbol};
use std::collections::HashMap;

impl Arena {
    /// `e` with the symbols in `map` replaced, rebuilt through the simplifying
    /// constructors. `cache` memoises per node and must only be used with the same `map`.
    pub fn substitute(
        &mut self,
        e: Id,
        map: &HashMap<Symbol, Id>,
        cache: &mut HashMap<Id, Id>,
    ) -> Id {
        self.rewrite(e, cache, &mut Substitution(map))
    }
}

/// Replacement of symbols, every node above them rebuilt.
struct Substitution<'m>(&'m HashMap<Symbol, Id>);

impl Rewrite for Substitution<'_> {
    fn leaf(&mut self, a: &mut Arena, leaf: Id) -> Id {
        match a.node(leaf) {
            Node::Sym(s) => self.0.get(s).copied().unwrap_or(leaf),
            _ => leaf,
        }
    }

    fn node(&mut self, a: &mut Arena, node: Id, kept: Vec<Id>) -> Id {
        match *a.node(node) {
            Node::Const(_) | Node::Sym(_) => unreachable!("leaves have no operands"),
            Node::Add(_) => a.add(&kept),
            Node::Mul(_) => a.mul(&kept),
            Node::Pow(_, k) => a.pow(kept[0], k),
            Node::Sin(_) => a.sin(kept[0]),
            Node::Cos(_) => a.cos(kept[0]),
            Node::Sqrt(_) => a.sqrt(kept[0]),
        }
    }
}
