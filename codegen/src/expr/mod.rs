//! A small computer-algebra system: a hash-consed expression arena in the style of egg's
//! `RecExpr`. Children are always inserted before their parents, so walking the arena in
//! index order is a valid evaluation order: straight-line emission falls out of it, and
//! identical subexpressions are shared by construction (structural common-subexpression
//! elimination).
//!
//! Simplification happens on construction: constant folding, identities (x + 0, x·1, x·0,
//! x⁰), flattening of nested sums and products, collection of like terms in sums
//! (2x + 3x → 5x) and of like factors in products (x·x → x²). Sums and products are stored
//! with their operands sorted by id, so equal expressions built in any order are one node.

mod diff;
mod eval;
mod subst;
mod walk;

pub use eval::Evaluator;

use std::collections::HashMap;

/// Index of a node in an [`Arena`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Id(u32);

impl Id {
    /// Position in the arena.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// Index of a symbol (an input of the expression).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Symbol(pub u32);

/// One node of the expression DAG.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, stored as its bit pattern so nodes can be hashed (−0.0 is normalised to 0.0).
    Const(u64),
    /// An input.
    Sym(Symbol),
    /// Sum of at least two operands, sorted by id; at most one constant, first.
    Add(Box<[Id]>),
    /// Product of at least two operands, sorted by id; at most one constant, first.
    Mul(Box<[Id]>),
    /// Integer power, exponent ∉ {0, 1}.
    Pow(Id, i32),
    /// sin.
    Sin(Id),
    /// cos.
    Cos(Id),
    /// Square root.
    Sqrt(Id),
}

/// The arena: every node ever built, deduplicated.
#[derive(Debug, Default, Clone)]
pub struct Arena {
    nodes: Vec<Node>,
    index: HashMap<Node, Id>,
    symbols: Vec<String>,
}

impl Arena {
    /// An empty arena.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether the arena holds no node.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The node behind an id.
    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id.index()]
    }

    /// Number of symbols declared.
    pub fn symbol_count(&self) -> usize {
        self.symbols.len()
    }

    fn insert(&mut self, node: Node) -> Id {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = Id(u32::try_from(self.nodes.len()).expect("expression arena overflow"));
        self.nodes.push(node.clone());
        self.index.insert(node, id);
        id
    }

    /// Inserts a node as it is, without simplification (for rewrites that deliberately leave
    /// the canonical form, such as [`crate::emit`]'s reduction); it is still deduplicated.
    pub(crate) fn raw(&mut self, node: Node) -> Id {
        self.insert(node)
    }

    /// Declares a new symbol and returns it as an expression.
    pub fn symbol(&mut self, name: &str) -> (Symbol, Id) {
        let s = Symbol(self.symbols.len() as u32);
        self.symbols.push(name.to_owned());
        (s, self.insert(Node::Sym(s)))
    }

    /// The expression of an already declared symbol.
    pub fn node_of_symbol(&mut self, s: Symbol) -> Id {
        self.insert(Node::Sym(s))
    }

    /// A constant.
    pub fn constant(&mut self, value: f64) -> Id {
        let value = if value == 0.0 { 0.0 } else { value };
        self.insert(Node::Const(value.to_bits()))
    }

    /// The value of a constant node.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(*bits)),
            _ => None,
        }
    }

    /// Zero.
    pub fn zero(&mut self) -> Id {
        self.constant(0.0)
    }

    /// One.
    pub fn one(&mut self) -> Id {
        self.constant(1.0)
    }

    /// Splits a term into its numeric coefficient and the rest (`3·x·y` → `(3, x·y)`).
    fn split_coefficient(&mut self, id: Id) -> (f64, Id) {
        match self.node(id).clone() {
            Node::Const(bits) => (f64::from_bits(bits), self.one()),
            Node::Mul(factors) => match self.as_const(factors[0]) {
                Some(c) => (c, self.mul_sorted(factors[1..].to_vec())),
                None => (1.0, id),
            },
            _ => (1.0, id),
        }
    }

    /// Sum of any number of terms.
    pub fn add(&mut self, terms: &[Id]) -> Id {
        let mut flat = Vec::with_capacity(terms.len());
        for &t in terms {
            match self.node(t) {
                Node::Add(inner) => flat.extend_from_slice(inner),
                _ => flat.push(t),
            }
        }
        let (mut constant, mut constant_scale) = (0.0, 0.0f64);
        // Like terms: rest → (summed coefficient, largest contribution), in first-seen order.
        let mut coefficients: Vec<(Id, f64, f64)> = Vec::with_capacity(flat.len());
        let mut position: HashMap<Id, usize> = HashMap::new();
        for t in flat {
            if let Some(c) = self.as_const(t) {
                constant += c;
                constant_scale = constant_scale.max(c.abs());
                continue;
            }
            let (c, rest) = self.split_coefficient(t);
            match position.get(&rest) {
                Some(&i) => {
                    coefficients[i].1 += c;
                    coefficients[i].2 = coefficients[i].2.max(c.abs());
                }
                None => {
                    position.insert(rest, coefficients.len());
                    coefficients.push((rest, c, c.abs()));
                }
            }
        }
        // A sum of coefficients that cancels to rounding noise is zero: keeping 1e-16-sized
        // leftovers would turn exact cancellations (of geometry constants, say) into work.
        let cancelled = |sum: f64, scale: f64| sum.abs() <= 1e-13 * scale;
        if cancelled(constant, constant_scale) {
            constant = 0.0;
        }
        let mut operands: Vec<Id> = Vec::with_capacity(coefficients.len() + 1);
        for (rest, c, scale) in coefficients {
            if !cancelled(c, scale) {
                let term = if c == 1.0 {
                    rest
                } else {
                    let k = self.constant(c);
                    self.mul(&[k, rest])
                };
                operands.push(term);
            }
        }
        operands.sort_unstable();
        if constant != 0.0 {
            operands.insert(0, self.constant(constant));
        }
        match operands.len() {
            0 => self.zero(),
            1 => operands[0],
            _ => self.insert(Node::Add(operands.into_boxed_slice())),
        }
    }

    /// Product of any number of factors.
    pub fn mul(&mut self, factors: &[Id]) -> Id {
        let mut flat = Vec::with_capacity(factors.len());
        for &f in factors {
            match self.node(f) {
                Node::Mul(inner) => flat.extend_from_slice(inner),
                _ => flat.push(f),
            }
        }
        let mut constant = 1.0;
        let mut powers: Vec<(Id, i32)> = Vec::with_capacity(flat.len());
        let mut position: HashMap<Id, usize> = HashMap::new();
        for f in flat {
            if let Some(c) = self.as_const(f) {
                constant *= c;
                continue;
            }
            let (base, k) = match self.node(f) {
                Node::Pow(b, k) => (*b, *k),
                _ => (f, 1),
            };
            match position.get(&base) {
                Some(&i) => powers[i].1 += k,
                None => {
                    position.insert(base, powers.len());
                    powers.push((base, k));
                }
            }
        }
        if constant == 0.0 {
            return self.zero();
        }
        let mut operands: Vec<Id> =
            powers.into_iter().filter(|&(_, k)| k != 0).map(|(b, k)| self.pow(b, k)).collect();
        operands.sort_unstable();
        if constant != 1.0 {
            let c = self.constant(constant);
            if operands.is_empty() {
                return c;
            }
            operands.insert(0, c);
        }
        self.mul_sorted(operands)
    }

    /// Builds a product from operands already simplified and sorted.
    fn mul_sorted(&mut self, operands: Vec<Id>) -> Id {
        match operands.len() {
            0 => self.one(),
            1 => operands[0],
            _ => self.insert(Node::Mul(operands.into_boxed_slice())),
        }
    }

    /// Integer power.
    pub fn pow(&mut self, base: Id, k: i32) -> Id {
        if k == 0 {
            return self.one();
        }
        if k == 1 {
            return base;
        }
        if let Some(c) = self.as_const(base) {
            return self.constant(c.powi(k));
        }
        match self.node(base).clone() {
            Node::Pow(b, j) => self.pow(b, j * k),
            _ => self.insert(Node::Pow(base, k)),
        }
    }

    /// a − b.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        let nb = self.neg(b);
        self.add(&[a, nb])
    }

    /// −a.
    pub fn neg(&mut self, a: Id) -> Id {
        let m = self.constant(-1.0);
        self.mul(&[m, a])
    }

    /// c·a for a numeric c.
    pub fn scale(&mut self, c: f64, a: Id) -> Id {
        let k = self.constant(c);
        self.mul(&[k, a])
    }

    /// a / b.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        let inv = self.pow(b, -1);
        self.mul(&[a, inv])
    }

    /// sin a.
    pub fn sin(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(c) => self.constant(c.sin()),
            None => self.insert(Node::Sin(a)),
        }
    }

    /// cos a.
    pub fn cos(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(c) => self.constant(c.cos()),
            None => self.insert(Node::Cos(a)),
        }
    }

    /// √a.
    pub fn sqrt(&mut self, a: Id) -> Id {
        match self.as_const(a) {
            Some(c) => self.constant(c.sqrt()),
            None => self.insert(Node::Sqrt(a)),
        }
    }

    /// Children of a node (empty for leaves).
    pub fn children(&self, id: Id) -> &[Id] {
        match self.node(id) {
            Node::Const(_) | Node::Sym(_) => &[],
            Node::Add(ops) | Node::Mul(ops) => ops,
            Node::Pow(b, _) => std::slice::from_ref(b),
            Node::Sin(a) | Node::Cos(a) | Node::Sqrt(a) => std::slice::from_ref(a),
        }
    }

    /// Every node reachable from `roots`, in arena (= evaluation) order.
    pub fn reachable(&self, roots: &[Id]) -> Vec<Id> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            stack.extend_from_slice(self.children(id));
        }
        (0..self.nodes.len()).filter(|&i| seen[i]).map(|i| Id(i as u32)).collect()
    }
}
