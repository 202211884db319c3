//! Emission of straight-line Rust from the expression arena.
//!
//! [`straight_line`] walks the nodes an output needs in arena order (children before
//! parents): a node used more than once becomes a `let` temporary, a node used once is
//! inlined into its user, `sin`/`cos` of the same argument share one `sin_cos()` call.
//! [`module`] assembles whole simulators from [`crate::mechanics::Equations`], after
//! [`reduce`] has cut the operation count of what they evaluate.

mod module;
mod ops;
mod reduce;

pub use module::{EmittedModel, FunctionStats, module};
pub use ops::OpCount;
pub use reduce::reduce;

use crate::expr::{Arena, Id, Node, Symbol};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use std::collections::HashMap;

/// Where one output value goes: an assignable place such as `m[0][1]`.
pub struct Output {
    /// The place expression.
    pub target: TokenStream,
    /// The value.
    pub value: Id,
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
    Unary,
    Atom,
}

#[derive(Clone)]
struct Rendered {
    tokens: TokenStream,
    prec: Prec,
}

impl Rendered {
    fn atom(tokens: TokenStream) -> Self {
        Rendered { tokens, prec: Prec::Atom }
    }

    /// The tokens, parenthesised unless they bind at least as tightly as `min`.
    fn at(&self, min: Prec) -> TokenStream {
        let t = &self.tokens;
        if self.prec >= min { t.clone() } else { quote!((#t)) }
    }
}

/// A float literal that round-trips exactly.
fn literal(value: f64) -> Rendered {
    let lit = Literal::f64_unsuffixed(value.abs());
    if value < 0.0 {
        Rendered { tokens: quote!(-#lit), prec: Prec::Unary }
    } else {
        Rendered::atom(quote!(#lit))
    }
}

/// The body of a function computing `outputs` from the symbols mapped by `inputs`,
/// and its operation count.
pub fn straight_line(
    arena: &Arena,
    inputs: &dyn Fn(Symbol) -> TokenStream,
    outputs: &[Output],
) -> (TokenStream, OpCount) {
    let roots: Vec<Id> = outputs.iter().map(|o| o.value).collect();
    let order = arena.reachable(&roots);
    let mut uses = vec![0u32; arena.len()];
    for &id in &order {
        for c in arena.children(id) {
            uses[c.index()] += 1;
        }
    }
    for r in &roots {
        uses[r.index()] += 1;
    }
    let mut sin_of: HashMap<Id, Id> = HashMap::new();
    let mut cos_of: HashMap<Id, Id> = HashMap::new();
    for &id in &order {
        match arena.node(id) {
            Node::Sin(a) => {
                sin_of.insert(*a, id);
            }
            Node::Cos(a) => {
                cos_of.insert(*a, id);
            }
            _ => {}
        }
    }

    let mut ops = OpCount::default();
    let mut rendered: HashMap<Id, Rendered> = HashMap::with_capacity(order.len());
    let mut body = TokenStream::new();
    for &id in &order {
        if rendered.contains_key(&id) {
            continue;
        }
        let node = arena.node(id);
        match node {
            Node::Const(bits) => {
                rendered.insert(id, literal(f64::from_bits(*bits)));
                continue;
            }
            Node::Sym(s) => {
                rendered.insert(id, Rendered::atom(inputs(*s)));
                continue;
            }
            Node::Sin(a) | Node::Cos(a) => {
                if let (Some(&s), Some(&c)) = (sin_of.get(a), cos_of.get(a)) {
                    let arg = rendered[a].at(Prec::Atom);
                    let (sn, cn) =
                        (format_ident!("s{}", a.index()), format_ident!("c{}", a.index()));
                    body.extend(quote! { let (#sn, #cn) = #arg.sin_cos(); });
                    ops.trig += 1;
                    ops.statements += 1;
                    rendered.insert(s, Rendered::atom(quote!(#sn)));
                    rendered.insert(c, Rendered::atom(quote!(#cn)));
                    continue;
                }
            }
            _ => {}
        }
        let expr = render(arena, node, &rendered, &mut ops);
        if uses[id.index()] > 1 {
            let name = format_ident!("x{}", id.index());
            let t = &expr.tokens;
            body.extend(quote! { let #name = #t; });
            ops.statements += 1;
            rendered.insert(id, Rendered::atom(quote!(#name)));
        } else {
            rendered.insert(id, expr);
        }
    }
    for o in outputs {
        let target = &o.target;
        let value = &rendered[&o.value].tokens;
        body.extend(quote! { #target = #value; });
        ops.statements += 1;
    }
    (body, ops)
}

fn render(arena: &Arena, node: &Node, r: &HashMap<Id, Rendered>, ops: &mut OpCount) -> Rendered {
    match node {
        Node::Const(_) | Node::Sym(_) => unreachable!("leaves are rendered by the caller"),
        Node::Add(terms) => {
            // Inline products fuse with the running sum: rest + a·b + c·d → fma_sum(rest,
            // [(a, b), (c, d)]), one fused multiply-add per product, in order.
            let (fused, plain): (Vec<Id>, Vec<Id>) =
                terms.iter().partition(|&&t| fusable(arena, t, r));
            // With no plain term, the first product starts the sum unfused.
            let (first, fused) =
                if plain.is_empty() { (vec![fused[0]], &fused[1..]) } else { (plain, &fused[..]) };
            let sum = plain_sum(arena, &first, r, ops);
            let pairs: Vec<TokenStream> = fused
                .iter()
                .map(|&t| {
                    let Node::Mul(factors) = arena.node(t) else {
                        unreachable!("fusable is a product")
                    };
                    // The product's multiplications were counted when it was rendered; the
                    // fused one replaces its last multiplication and the addition.
                    ops.mul -= 1;
                    ops.fma += 1;
                    let (a, b) = fma_operands(arena, factors, r);
                    quote!(#a, #b)
                })
                .collect();
            let acc = sum.tokens.clone();
            match pairs.as_slice() {
                [] => sum,
                _ => Rendered::atom(quote!(fma_sum!(#acc; #(#pairs);*))),
            }
        }
        Node::Mul(factors) => {
            let (coefficient, rest) = coefficient_and_factors(arena, factors);
            let product = product(arena, rest, r, ops);
            if coefficient == 1.0 {
                product
            } else if coefficient == -1.0 {
                let p = product.at(Prec::Unary);
                Rendered { tokens: quote!(-#p), prec: Prec::Unary }
            } else {
                ops.mul += 1;
                let c = literal(coefficient).tokens;
                let p = product.at(Prec::Unary);
                Rendered { tokens: quote!(#c * #p), prec: Prec::Product }
            }
        }
        Node::Pow(b, k) => power(&r[b], *k, ops),
        Node::Sin(a) => {
            ops.trig += 1;
            let a = r[a].at(Prec::Atom);
            Rendered::atom(quote!(#a.sin()))
        }
        Node::Cos(a) => {
            ops.trig += 1;
            let a = r[a].at(Prec::Atom);
            Rendered::atom(quote!(#a.cos()))
        }
        Node::Sqrt(a) => {
            ops.sqrt += 1;
            let a = r[a].at(Prec::Atom);
            Rendered::atom(quote!(#a.sqrt()))
        }
    }
}

/// A product's numeric coefficient (1 if none) and its other factors.
fn coefficient_and_factors<'a>(arena: &Arena, factors: &'a [Id]) -> (f64, &'a [Id]) {
    match arena.as_const(factors[0]) {
        Some(c) => (c, &factors[1..]),
        None => (1.0, factors),
    }
}

/// A sum rendered with `+` and `−`.
fn plain_sum(
    arena: &Arena,
    terms: &[Id],
    r: &HashMap<Id, Rendered>,
    ops: &mut OpCount,
) -> Rendered {
    if terms.len() == 1 {
        return r[&terms[0]].clone();
    }
    ops.add += terms.len() - 1;
    let mut tokens = TokenStream::new();
    for (i, &t) in terms.iter().enumerate() {
        match negated_term(arena, t, r) {
            Some(positive) if i > 0 => {
                let p = positive.at(Prec::Product);
                tokens.extend(quote!(- #p));
            }
            _ => {
                let p = if i == 0 { r[&t].at(Prec::Sum) } else { r[&t].at(Prec::Product) };
                if i > 0 {
                    tokens.extend(quote!(+));
                }
                tokens.extend(p);
            }
        }
    }
    Rendered { tokens, prec: Prec::Sum }
}

/// Whether a term of a sum is an inline product with at least one multiplication and no
/// division: one that [`fma_operands`] can split.
fn fusable(arena: &Arena, t: Id, r: &HashMap<Id, Rendered>) -> bool {
    if r[&t].prec == Prec::Atom {
        return false;
    }
    let Node::Mul(factors) = arena.node(t) else { return false };
    let (coefficient, rest) = coefficient_and_factors(arena, factors);
    let divides = rest.iter().any(|f| matches!(arena.node(*f), Node::Pow(_, k) if *k < 0));
    !divides && (rest.len() >= 2 || (rest.len() == 1 && coefficient.abs() != 1.0))
}

/// A product c·f₁⋯fₖ as the two operands (c·f₁⋯fₖ₋₁, fₖ) of a fused multiply-add.
fn fma_operands(
    arena: &Arena,
    factors: &[Id],
    r: &HashMap<Id, Rendered>,
) -> (TokenStream, TokenStream) {
    let (coefficient, rest) = coefficient_and_factors(arena, factors);
    let (last, head) = rest.split_last().expect("a fusable product has a factor");
    let b = r[last].at(Prec::Sum);
    let a = if head.is_empty() {
        literal(coefficient)
    } else {
        let p = product(arena, head, r, &mut OpCount::default());
        if coefficient == 1.0 {
            p
        } else if coefficient == -1.0 {
            let p = p.at(Prec::Unary);
            Rendered { tokens: quote!(-#p), prec: Prec::Unary }
        } else {
            let c = literal(coefficient).tokens;
            let p = p.at(Prec::Unary);
            Rendered { tokens: quote!(#c * #p), prec: Prec::Product }
        }
    };
    (a.at(Prec::Sum), b)
}

/// For a term `−c·rest` (c > 0), the rendering of `c·rest`.
fn negated_term(arena: &Arena, t: Id, r: &HashMap<Id, Rendered>) -> Option<Rendered> {
    if r[&t].prec == Prec::Atom {
        // Bound to a temporary (or a leaf): use it as it is.
        return None;
    }
    match arena.node(t) {
        Node::Const(bits) if f64::from_bits(*bits) < 0.0 => Some(literal(-f64::from_bits(*bits))),
        Node::Mul(factors) => {
            let c = arena.as_const(factors[0])?;
            if c >= 0.0 {
                return None;
            }
            let mut dummy = OpCount::default();
            let p = product(arena, &factors[1..], r, &mut dummy);
            if c == -1.0 {
                Some(p)
            } else {
                let lit = literal(-c).tokens;
                let p = p.at(Prec::Unary);
                Some(Rendered { tokens: quote!(#lit * #p), prec: Prec::Product })
            }
        }
        _ => None,
    }
}

/// Product of non-constant factors; negative powers go to one denominator.
fn product(
    arena: &Arena,
    factors: &[Id],
    r: &HashMap<Id, Rendered>,
    ops: &mut OpCount,
) -> Rendered {
    let mut numerator: Vec<Rendered> = Vec::new();
    let mut denominator: Vec<Rendered> = Vec::new();
    for &f in factors {
        match arena.node(f) {
            // An inlined 1/bᵏ joins the one division of the product; its own division,
            // counted when it was rendered, is not performed.
            Node::Pow(b, k) if *k < 0 && r[&f].prec != Prec::Atom => {
                ops.div -= 1;
                let mut uncounted = OpCount::default();
                denominator.push(power(&r[b], -k, &mut uncounted));
                ops.powi += uncounted.powi;
                ops.mul += uncounted.mul;
            }
            _ => numerator.push(r[&f].clone()),
        }
    }
    let join = |parts: &[Rendered], ops: &mut OpCount| -> Rendered {
        if parts.len() == 1 {
            return parts[0].clone();
        }
        ops.mul += parts.len() - 1;
        let mut tokens = parts[0].at(Prec::Product);
        for p in &parts[1..] {
            let p = p.at(Prec::Unary);
            tokens.extend(quote!(* #p));
        }
        Rendered { tokens, prec: Prec::Product }
    };
    let num = if numerator.is_empty() { literal(1.0) } else { join(&numerator, ops) };
    if denominator.is_empty() {
        return num;
    }
    ops.div += 1;
    let den = join(&denominator, ops).at(Prec::Unary);
    let num = num.at(Prec::Product);
    Rendered { tokens: quote!(#num / #den), prec: Prec::Product }
}

fn power(base: &Rendered, k: i32, ops: &mut OpCount) -> Rendered {
    if k == 1 {
        return base.clone();
    }
    let b = base.at(Prec::Atom);
    if k == 2 && base.prec == Prec::Atom {
        ops.mul += 1;
        return Rendered { tokens: quote!(#b * #b), prec: Prec::Product };
    }
    if k < 0 {
        ops.div += 1;
        let p = power(base, -k, ops).at(Prec::Unary);
        return Rendered { tokens: quote!(1.0 / #p), prec: Prec::Product };
    }
    ops.powi += 1;
    let k = Literal::i32_unsuffixed(k);
    Rendered::atom(quote!(#b.powi(#k)))
}
