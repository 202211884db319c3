//! Operation-count reduction of the expressions an emitted module evaluates.
//!
//! The arena's canonical form (flat sums and products, a coefficient on every term) is what
//! lets simplification and structural sharing work during the derivation, but it hides work
//! that is shared only in part: `a + b + c` and `a + b + d` share `a + b`, and `k·x + k·y`
//! needs one multiplication, not two. Just before emission, [`reduce`] rebuilds what the
//! outputs need with three rewrites that leave the canonical form:
//!
//! 1. **factoring**: in a sum, the products that nothing else uses and that share a factor
//!    are added up first and multiplied by it once (`x·a + x·b → x·(a + b)`), the most shared
//!    factor first and recursively (a multivariate Horner scheme);
//! 2. **coefficient grouping**: in a sum, the terms with the same coefficient magnitude that
//!    nothing else uses are added first and multiplied once (`k·x − k·y → k·(x − y)`);
//!    after both, the single-use sums and products they leave inside others are spliced
//!    back into them (`0.2·(2·(a − b)) → 0.4·(a − b)`);
//! 3. **pair extraction**: the pair of operands that most sums (or most products, constants
//!    aside) have in common becomes a node of its own, again and again while some pair is
//!    shared by at least two. Each extraction of a pair shared by n nodes saves n − 1
//!    operations; the greedy order breaks ties by the pair itself, so the result is
//!    deterministic.
//!
//! All three only reassociate and distribute, so the values change by rounding only. The
//! rebuilt nodes are appended to the arena as they are (no re-simplification, which would
//! flatten them back), children before parents.

use crate::expr::{Arena, Id, Node};
use std::cmp::Reverse;
use std::collections::{BTreeMap, BTreeSet, BinaryHeap, HashMap};

/// The expressions for `roots` with fewer operations, appended to `arena`; one id per root,
/// with the same value up to rounding.
pub fn reduce(arena: &mut Arena, roots: &[Id]) -> Vec<Id> {
    let mut program = Program::lift(arena, roots);
    // Each round can expose more to the next (grouping makes new scaled sums); two suffice.
    for _ in 0..2 {
        program.factor_sums();
        program.group_coefficients();
        program.splice();
    }
    program.extract_pairs();
    program.lower(arena)
}

/// Which n-ary operation a [`Def::Nary`] is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
enum Op {
    Sum,
    Product,
}

impl Op {
    /// The constant that leaves the operation's result unchanged.
    fn neutral(self) -> f64 {
        match self {
            Op::Sum => 0.0,
            Op::Product => 1.0,
        }
    }
}

/// One expression of the program; operands index [`Program::defs`].
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Def {
    /// A constant or a symbol: kept as it is.
    Leaf(Id),
    /// sin, cos, √ or an integer power of another definition.
    Unary(Unary, usize),
    /// A sum (constant term) or product (coefficient) of non-constant operands, sorted.
    Nary {
        /// Sum or product.
        op: Op,
        /// The constant term or coefficient, as bits so definitions can be hashed.
        constant: u64,
        /// The other operands (a multiset, sorted).
        operands: Vec<usize>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Unary {
    Sin,
    Cos,
    Sqrt,
    Pow(i32),
}

/// The expressions being rewritten, deduplicated like the arena.
struct Program {
    defs: Vec<Def>,
    index: HashMap<Def, usize>,
    roots: Vec<usize>,
}

impl Program {
    /// The nodes reachable from `roots`, in arena order.
    fn lift(arena: &Arena, roots: &[Id]) -> Self {
        let mut program = Program { defs: Vec::new(), index: HashMap::new(), roots: Vec::new() };
        let mut of: HashMap<Id, usize> = HashMap::new();
        for id in arena.reachable(roots) {
            let def = match arena.node(id) {
                Node::Const(_) | Node::Sym(_) => Def::Leaf(id),
                Node::Sin(a) => Def::Unary(Unary::Sin, of[a]),
                Node::Cos(a) => Def::Unary(Unary::Cos, of[a]),
                Node::Sqrt(a) => Def::Unary(Unary::Sqrt, of[a]),
                Node::Pow(b, k) => Def::Unary(Unary::Pow(*k), of[b]),
                Node::Add(ops) | Node::Mul(ops) => {
                    let op =
                        if matches!(arena.node(id), Node::Add(_)) { Op::Sum } else { Op::Product };
                    let (constant, rest) = match arena.as_const(ops[0]) {
                        Some(c) => (c, &ops[1..]),
                        None => (op.neutral(), &ops[..]),
                    };
                    program.nary(op, constant, rest.iter().map(|o| of[o]).collect())
                }
            };
            let lifted = program.intern(def);
            of.insert(id, lifted);
        }
        program.roots = roots.iter().map(|r| of[r]).collect();
        program
    }

    fn nary(&self, op: Op, constant: f64, mut operands: Vec<usize>) -> Def {
        operands.sort_unstable();
        Def::Nary { op, constant: constant.to_bits(), operands }
    }

    /// The definition's index, added if new. Rewrites edit definitions in place and rebuild
    /// the index afterwards, so a hit is checked against the current definition.
    fn intern(&mut self, def: Def) -> usize {
        if let Some(&i) = self.index.get(&def)
            && self.defs[i] == def
        {
            return i;
        }
        self.defs.push(def.clone());
        self.index.insert(def, self.defs.len() - 1);
        self.defs.len() - 1
    }

    /// How many live definitions (those the roots still reach) and roots use each
    /// definition: rewrites leave dead definitions behind, which must not count.
    fn uses(&self) -> Vec<u32> {
        let mut uses = vec![0u32; self.defs.len()];
        let mut stack: Vec<usize> = self.roots.clone();
        while let Some(d) = stack.pop() {
            uses[d] += 1;
            if uses[d] > 1 {
                continue;
            }
            match &self.defs[d] {
                Def::Leaf(_) => {}
                Def::Unary(_, a) => stack.push(*a),
                Def::Nary { operands, .. } => stack.extend_from_slice(operands),
            }
        }
        uses
    }

    /// Rewrite 1: `x·a + x·b → x·(a + b)` over private products sharing a factor, the most
    /// shared factor first and again inside (a multivariate Horner scheme).
    fn factor_sums(&mut self) {
        let uses = self.uses();
        let existing = self.defs.len();
        // A term nothing else uses, or one this rewrite made.
        let private = |t: usize| t >= existing || uses[t] == 1;
        for s in 0..existing {
            let Def::Nary { op: Op::Sum, constant, operands } = &self.defs[s] else { continue };
            if uses[s] == 0 {
                continue;
            }
            let (constant, terms) = (f64::from_bits(*constant), operands.clone());
            let (extra, factored) = self.factor(terms.clone(), &private);
            if factored != terms {
                self.defs[s] = self.nary(Op::Sum, constant + extra, factored);
            }
        }
        self.rebuild_index();
    }

    /// The terms of a sum with common factors pulled out, and a constant to add (terms that
    /// were a constant times the factor).
    fn factor(
        &mut self,
        mut terms: Vec<usize>,
        private: &dyn Fn(usize) -> bool,
    ) -> (f64, Vec<usize>) {
        loop {
            // How many private product terms hold each factor.
            let mut holders: BTreeMap<usize, usize> = BTreeMap::new();
            for &t in &terms {
                if let Def::Nary { op: Op::Product, operands, .. } = &self.defs[t]
                    && private(t)
                {
                    let mut factors = operands.clone();
                    factors.dedup();
                    for f in factors {
                        *holders.entry(f).or_default() += 1;
                    }
                }
            }
            let best =
                holders.iter().filter(|&(_, &n)| n > 1).max_by_key(|&(&f, &n)| (n, Reverse(f)));
            let Some((&factor, _)) = best else { return (0.0, terms) };
            let (with, without): (Vec<usize>, Vec<usize>) = terms.iter().partition(|&&t| {
                private(t)
                    && matches!(&self.defs[t], Def::Nary { op: Op::Product, operands, .. }
                        if operands.contains(&factor))
            });
            let mut constant = 0.0;
            let mut cofactors = Vec::with_capacity(with.len());
            for t in with {
                let Def::Nary { constant: c, operands: mut rest, .. } = self.defs[t].clone() else {
                    unreachable!("holders are products")
                };
                remove_one(&mut rest, factor);
                if rest.is_empty() {
                    constant += f64::from_bits(c);
                } else {
                    let def = self.nary(Op::Product, f64::from_bits(c), rest);
                    cofactors.push(self.intern_simplified(def));
                }
            }
            let (extra, cofactors) = self.factor(cofactors, private);
            let inner = self.nary(Op::Sum, constant + extra, cofactors);
            let inner = self.intern_simplified(inner);
            let term = self.nary(Op::Product, 1.0, vec![factor, inner]);
            terms = without;
            terms.push(self.intern(term));
        }
    }

    /// Rewrite 2: `k·x + k·y → k·(x + y)` over private terms of equal coefficient magnitude.
    fn group_coefficients(&mut self) {
        let uses = self.uses();
        for s in 0..self.defs.len() {
            let Def::Nary { op: Op::Sum, constant, operands } = &self.defs[s] else { continue };
            if uses[s] == 0 {
                continue;
            }
            let (constant, terms) = (*constant, operands.clone());
            // Private scaled terms by coefficient magnitude, in operand order.
            let mut groups: Vec<(u64, Vec<usize>)> = Vec::new();
            for &t in &terms {
                let Def::Nary { op: Op::Product, constant: c, .. } = &self.defs[t] else {
                    continue;
                };
                let magnitude = f64::from_bits(*c).abs();
                if uses[t] != 1 || magnitude == 1.0 {
                    continue;
                }
                match groups.iter_mut().find(|(m, _)| *m == magnitude.to_bits()) {
                    Some((_, members)) => members.push(t),
                    None => groups.push((magnitude.to_bits(), vec![t])),
                }
            }
            let mut kept: Vec<usize> = terms.clone();
            let mut changed = false;
            for (magnitude, members) in groups.into_iter().filter(|(_, m)| m.len() > 1) {
                let magnitude = f64::from_bits(magnitude);
                let inner: Vec<usize> = members
                    .iter()
                    .map(|&t| {
                        let Def::Nary { constant: c, operands: factors, .. } = self.defs[t].clone()
                        else {
                            unreachable!("members are products")
                        };
                        let sign = f64::from_bits(c).signum();
                        let unit = self.nary(Op::Product, sign, factors);
                        self.intern_simplified(unit)
                    })
                    .collect();
                let inner = self.nary(Op::Sum, 0.0, inner);
                let inner = self.intern(inner);
                let scaled = self.nary(Op::Product, magnitude, vec![inner]);
                let scaled = self.intern(scaled);
                kept.retain(|t| !members.contains(t));
                kept.push(scaled);
                changed = true;
            }
            if changed {
                self.defs[s] = self.nary(Op::Sum, f64::from_bits(constant), kept);
            }
        }
        self.rebuild_index();
    }

    /// Merges into each sum (product) the sums (products) that only it uses, which the first
    /// two rewrites leave behind (`0.2·(2·(a − b)) → 0.4·(a − b)`); before pair extraction,
    /// which nests them on purpose.
    fn splice(&mut self) {
        let mut uses = self.uses();
        for d in 0..self.defs.len() {
            if uses[d] == 0 {
                continue;
            }
            let Def::Nary { op, constant, operands } = self.defs[d].clone() else { continue };
            let mut constant = f64::from_bits(constant);
            let mut merged = Vec::with_capacity(operands.len());
            let mut pending = operands;
            let mut changed = false;
            while let Some(o) = pending.pop() {
                match &self.defs[o] {
                    // A neutral node of one operand is that operand.
                    Def::Nary { op: inner, constant: c, operands: inner_operands }
                        if inner_operands.len() == 1 && f64::from_bits(*c) == inner.neutral() =>
                    {
                        // The use moves from the alias to its operand.
                        if uses[o] == 1 {
                            uses[o] = 0;
                        } else {
                            uses[o] -= 1;
                            uses[inner_operands[0]] += 1;
                        }
                        pending.push(inner_operands[0]);
                        changed = true;
                    }
                    Def::Nary { op: inner, constant: c, operands: inner_operands }
                        if *inner == op && uses[o] == 1 =>
                    {
                        constant = match op {
                            Op::Sum => constant + f64::from_bits(*c),
                            Op::Product => constant * f64::from_bits(*c),
                        };
                        pending.extend_from_slice(inner_operands);
                        uses[o] = 0;
                        changed = true;
                    }
                    _ => merged.push(o),
                }
            }
            if changed {
                self.defs[d] = self.nary(op, constant, merged);
            }
        }
        self.rebuild_index();
    }

    /// Interns a definition, replacing a neutral-constant n-ary node of one operand by that
    /// operand.
    fn intern_simplified(&mut self, def: Def) -> usize {
        match &def {
            Def::Nary { op, constant, operands }
                if operands.len() == 1 && f64::from_bits(*constant) == op.neutral() =>
            {
                operands[0]
            }
            _ => self.intern(def),
        }
    }

    fn rebuild_index(&mut self) {
        self.index = self.defs.iter().cloned().enumerate().map(|(i, d)| (d, i)).collect();
    }

    /// Rewrite 3: greedy extraction of the most shared operand pair, until none is shared.
    fn extract_pairs(&mut self) {
        let mut pairs = Pairs::default();
        for (n, def) in self.defs.iter().enumerate() {
            if let Def::Nary { op, operands, .. } = def {
                pairs.add_node(n, *op, operands);
            }
        }
        while let Some((op, a, b)) = pairs.most_shared() {
            let holders: Vec<usize> = pairs.holders(op, a, b);
            // A node that is exactly `a ∘ b` serves as the pair; otherwise a new one.
            let exact = holders.iter().copied().find(|&n| {
                matches!(&self.defs[n], Def::Nary { constant, operands, .. }
                    if operands.len() == 2 && f64::from_bits(*constant) == op.neutral())
            });
            let pair = match exact {
                Some(n) => n,
                None => {
                    let def = self.nary(op, op.neutral(), vec![a, b]);
                    let n = self.intern(def);
                    pairs.add_node(n, op, &[a, b]);
                    n
                }
            };
            for n in holders.into_iter().filter(|&n| n != pair) {
                let Def::Nary { operands, .. } = &mut self.defs[n] else { continue };
                pairs.remove_node(n, op, operands);
                remove_one(operands, a);
                remove_one(operands, b);
                operands.push(pair);
                operands.sort_unstable();
                pairs.add_node(n, op, operands);
            }
        }
        self.rebuild_index();
    }

    /// Appends the program to the arena; returns the roots' ids.
    fn lower(&self, arena: &mut Arena) -> Vec<Id> {
        let mut lowered: Vec<Option<Id>> = vec![None; self.defs.len()];
        for &root in &self.roots {
            // Post-order walk with an explicit stack: the programs are deep.
            let mut stack = vec![(root, false)];
            while let Some((d, expanded)) = stack.pop() {
                if lowered[d].is_some() {
                    continue;
                }
                let children: Vec<usize> = match &self.defs[d] {
                    Def::Leaf(_) => Vec::new(),
                    Def::Unary(_, a) => vec![*a],
                    Def::Nary { operands, .. } => operands.clone(),
                };
                if !expanded {
                    stack.push((d, true));
                    stack.extend(
                        children.iter().filter(|&&c| lowered[c].is_none()).map(|&c| (c, false)),
                    );
                    continue;
                }
                let child = |c: usize| lowered[c].expect("children are lowered first");
                let id = match &self.defs[d] {
                    Def::Leaf(id) => *id,
                    Def::Unary(u, a) => arena.raw(match u {
                        Unary::Sin => Node::Sin(child(*a)),
                        Unary::Cos => Node::Cos(child(*a)),
                        Unary::Sqrt => Node::Sqrt(child(*a)),
                        Unary::Pow(k) => Node::Pow(child(*a), *k),
                    }),
                    Def::Nary { op, constant, operands } => {
                        let constant = f64::from_bits(*constant);
                        let mut ids: Vec<Id> = operands.iter().map(|&o| child(o)).collect();
                        ids.sort_unstable();
                        if constant != op.neutral() {
                            ids.insert(0, arena.constant(constant));
                        }
                        match (ids.len(), op) {
                            (0, _) => arena.constant(constant),
                            (1, _) => ids[0],
                            (_, Op::Sum) => arena.raw(Node::Add(ids.into_boxed_slice())),
                            (_, Op::Product) => arena.raw(Node::Mul(ids.into_boxed_slice())),
                        }
                    }
                };
                lowered[d] = Some(id);
            }
        }
        self.roots.iter().map(|&r| lowered[r].expect("roots are lowered")).collect()
    }
}

fn remove_one(operands: &mut Vec<usize>, x: usize) {
    if let Some(p) = operands.iter().position(|&o| o == x) {
        operands.remove(p);
    }
}

/// An operand pair of one kind of n-ary node, the smaller operand first.
type PairKey = (Op, usize, usize);

/// Operand pairs of the n-ary nodes: how many nodes hold each, and which.
#[derive(Default)]
struct Pairs {
    /// Holders of each pair (a ≤ b).
    holders: HashMap<PairKey, BTreeSet<usize>>,
    /// Candidates by count, largest first, then by smallest pair; stale entries are skipped.
    queue: BinaryHeap<(usize, Reverse<PairKey>)>,
}

impl Pairs {
    fn pairs_of(operands: &[usize]) -> impl Iterator<Item = (usize, usize)> + '_ {
        operands
            .iter()
            .enumerate()
            .flat_map(move |(i, &a)| operands[i + 1..].iter().map(move |&b| (a, b)))
    }

    fn add_node(&mut self, n: usize, op: Op, operands: &[usize]) {
        for (a, b) in Self::pairs_of(operands) {
            let holders = self.holders.entry((op, a, b)).or_default();
            if holders.insert(n) && holders.len() > 1 {
                self.queue.push((holders.len(), Reverse((op, a, b))));
            }
        }
    }

    fn remove_node(&mut self, n: usize, op: Op, operands: &[usize]) {
        for (a, b) in Self::pairs_of(operands) {
            if let Some(holders) = self.holders.get_mut(&(op, a, b)) {
                holders.remove(&n);
            }
        }
    }

    fn holders(&self, op: Op, a: usize, b: usize) -> Vec<usize> {
        self.holders.get(&(op, a, b)).map(|h| h.iter().copied().collect()).unwrap_or_default()
    }

    /// The pair held by the most nodes (at least two), removed from the queue.
    fn most_shared(&mut self) -> Option<PairKey> {
        while let Some((count, Reverse(key))) = self.queue.pop() {
            let current = self.holders.get(&key).map_or(0, BTreeSet::len);
            if current == count && count > 1 {
                return Some(key);
            }
            if current > 1 && current < count {
                self.queue.push((current, Reverse(key)));
            }
        }
        None
    }
}
