//! The one walk behind [`Arena::diff`] and [`Arena::substitute`]: a rewrite of every node
//! reachable from a root, children before parents, with an explicit stack instead of
//! recursion, so the depth of an expression costs heap, not thread stack.
//!
//! The walk is depth first and visits a node's operands in their stored order, so the
//! rewritten nodes are created in the order a recursive rewrite would create them. That
//! order is part of the result: ids order the operands of every sum and product built
//! afterwards, and the emitted program follows the arena.

use super::{Arena, Id};
use std::collections::HashMap;

/// What a rewrite does at each node.
pub(super) trait Rewrite {
    /// The result for a node without children (a constant or a symbol).
    fn leaf(&mut self, a: &mut Arena, leaf: Id) -> Id;

    /// Takes the result of operand `i` of `parent`, as soon as it is known; by default it is
    /// kept for [`Rewrite::node`].
    fn operand(&mut self, a: &mut Arena, parent: Id, i: usize, result: Id, kept: &mut Vec<Id>) {
        let _ = (a, parent, i);
        kept.push(result);
    }

    /// The result for `node`, from what [`Rewrite::operand`] kept of its operands.
    fn node(&mut self, a: &mut Arena, node: Id, kept: Vec<Id>) -> Id;
}

/// A node whose operands are being rewritten.
struct Frame {
    node: Id,
    /// The operand to rewrite next.
    next: usize,
    kept: Vec<Id>,
}

impl Arena {
    /// The rewrite of `root`. `cache` maps nodes already rewritten (by this rewrite) to their
    /// results; every node rewritten here is added to it.
    pub(super) fn rewrite(
        &mut self,
        root: Id,
        cache: &mut HashMap<Id, Id>,
        rule: &mut impl Rewrite,
    ) -> Id {
        if let Some(&r) = cache.get(&root) {
            return r;
        }
        if self.children(root).is_empty() {
            let r = rule.leaf(self, root);
            cache.insert(root, r);
            return r;
        }
        let mut stack = vec![Frame { node: root, next: 0, kept: Vec::new() }];
        while let Some(top) = stack.last_mut() {
            let (node, i) = (top.node, top.next);
            let Some(&child) = self.children(node).get(i) else {
                let frame = stack.pop().expect("the top frame exists");
                let r = rule.node(self, node, frame.kept);
                cache.insert(node, r);
                if let Some(parent) = stack.last_mut() {
                    let i = parent.next;
                    parent.next += 1;
                    rule.operand(self, parent.node, i, r, &mut parent.kept);
                }
                continue;
            };
            let known = match cache.get(&child) {
                Some(&r) => Some(r),
                None if self.children(child).is_empty() => {
                    let r = rule.leaf(self, child);
                    cache.insert(child, r);
                    Some(r)
                }
                None => None,
            };
            match known {
                Some(r) => {
                    top.next += 1;
                    rule.operand(self, node, i, r, &mut top.kept);
                }
                None => stack.push(Frame { node: child, next: 0, kept: Vec::new() }),
            }
        }
        cache[&root]
    }
}
