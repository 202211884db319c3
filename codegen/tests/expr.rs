//! The CAS: simplification identities, canonical forms, differentiation, emission.

use codegen::emit::{Output, straight_line};
use codegen::expr::{Arena, Evaluator, Node};
use quote::quote;
use std::collections::HashMap;

#[test]
fn identities_fold_on_construction() {
    let mut a = Arena::new();
    let (_, x) = a.symbol("x");
    let (_, y) = a.symbol("y");
    let zero = a.zero();
    let one = a.one();
    assert_eq!(a.add(&[x, zero]), x);
    assert_eq!(a.mul(&[x, one]), x);
    assert_eq!(a.mul(&[x, zero]), zero);
    assert_eq!(a.pow(x, 0), one);
    assert_eq!(a.pow(x, 1), x);
    assert_eq!(a.sub(x, x), zero);
    let two = a.constant(2.0);
    let three = a.constant(3.0);
    let five = a.constant(5.0);
    assert_eq!(a.add(&[two, three]), five);
    let (tx, thx) = (a.mul(&[two, x]), a.mul(&[three, x]));
    let fx = a.mul(&[five, x]);
    assert_eq!(a.add(&[tx, thx]), fx, "like terms collect");
    let xx = a.mul(&[x, x]);
    assert_eq!(xx, a.pow(x, 2), "like factors collect");
    let inv = a.pow(x, -1);
    assert_eq!(a.mul(&[x, inv]), one);
    // Operand order does not matter: one node either way.
    let xy = a.add(&[x, y]);
    assert_eq!(xy, a.add(&[y, x]));
    let p = a.mul(&[x, y, two]);
    assert_eq!(p, a.mul(&[two, y, x]));
    // Nested sums flatten.
    let s = a.add(&[xy, x]);
    let expected = a.add(&[tx, y]);
    assert_eq!(s, expected);
    let c = a.constant(0.5);
    assert_eq!(a.sin(zero), zero);
    let cz = a.cos(zero);
    assert_eq!(a.as_const(cz), Some(1.0));
    let r = a.sqrt(c);
    assert_eq!(a.as_const(r), Some(0.5f64.sqrt()));
}

#[test]
fn children_precede_parents() {
    let mut a = Arena::new();
    let (_, x) = a.symbol("x");
    let s = a.sin(x);
    let e = a.add(&[s, x]);
    let order = a.reachable(&[e]);
    for &id in &order {
        for c in a.children(id) {
            assert!(c < &id);
        }
    }
    assert_eq!(order.last(), Some(&e));
}

/// f(x, y) = sin(x y) cos²x + √(x² + 1) / y − 3 x⁴ y
fn sample(a: &mut Arena) -> (codegen::expr::Symbol, codegen::expr::Symbol, codegen::expr::Id) {
    let (sx, x) = a.symbol("x");
    let (sy, y) = a.symbol("y");
    let xy = a.mul(&[x, y]);
    let s = a.sin(xy);
    let c = a.cos(x);
    let c2 = a.pow(c, 2);
    let t1 = a.mul(&[s, c2]);
    let x2 = a.pow(x, 2);
    let one = a.one();
    let r = a.add(&[x2, one]);
    let r = a.sqrt(r);
    let t2 = a.div(r, y);
    let x4 = a.pow(x, 4);
    let t3 = a.mul(&[x4, y]);
    let t3 = a.scale(-3.0, t3);
    (sx, sy, a.add(&[t1, t2, t3]))
}

#[test]
fn derivatives_match_the_analytic_ones() {
    let mut a = Arena::new();
    let (sx, sy, f) = sample(&mut a);
    let dfx = a.diff(f, sx, &mut HashMap::new());
    let dfy = a.diff(f, sy, &mut HashMap::new());
    for (x, y) in [(0.3, 1.7), (-1.2, 0.4), (2.5, -0.9)] {
        let ev = Evaluator::new(&a, &[x, y]);
        let fx: f64 = y * (x * y).cos() * x.cos().powi(2) - 2.0 * (x * y).sin() * x.cos() * x.sin()
            + x / ((x * x + 1.0f64).sqrt() * y)
            - 12.0 * x.powi(3) * y;
        let fy: f64 = x * (x * y).cos() * x.cos().powi(2)
            - (x * x + 1.0f64).sqrt() / (y * y)
            - 3.0 * x.powi(4);
        // Same operations in a different order: a few ulps of the largest term.
        assert!(
            (ev.value(dfx) - fx).abs() < 1e-12 * fx.abs().max(1.0),
            "{} vs {fx}",
            ev.value(dfx)
        );
        assert!(
            (ev.value(dfy) - fy).abs() < 1e-12 * fy.abs().max(1.0),
            "{} vs {fy}",
            ev.value(dfy)
        );
    }
}

#[test]
fn derivative_of_an_independent_expression_is_zero_node() {
    let mut a = Arena::new();
    let (sx, x) = a.symbol("x");
    let (_, y) = a.symbol("y");
    let e = a.sin(y);
    assert_eq!(a.diff(e, sx, &mut HashMap::new()), a.zero());
    let sx_node = a.sin(x);
    let d = a.diff(sx_node, sx, &mut HashMap::new());
    assert!(matches!(a.node(d), Node::Cos(arg) if *arg == x));
}

/// Differentiation and substitution walk the arena with a heap stack: an expression nested
/// 100,000 deep fits the test thread's default stack.
#[test]
fn deep_expressions_need_no_deep_stack() {
    let mut a = Arena::new();
    let (sx, x) = a.symbol("x");
    let (_, y) = a.symbol("y");
    // e₀ = x, eₖ₊₁ = sin eₖ + x, so e′ₖ₊₁ = cos eₖ · e′ₖ + 1: every level one sum deeper.
    let mut e = x;
    for _ in 0..100_000 {
        let s = a.sin(e);
        e = a.add(&[s, x]);
    }
    let de = a.diff(e, sx, &mut HashMap::new());
    let map = HashMap::from([(sx, y)]);
    let swapped = a.substitute(e, &map, &mut HashMap::new());
    assert_eq!(a.diff(swapped, sx, &mut HashMap::new()), a.zero());
    let (x0, y0) = (0.7, -0.4);
    let ev = Evaluator::new(&a, &[x0, y0]);
    let (mut v, mut d, mut w) = (x0, 1.0, y0);
    for _ in 0..100_000 {
        (v, d, w) = (v.sin() + x0, v.cos() * d + 1.0, w.sin() + y0);
    }
    // The same operations in the same order as the recurrence: equal to the last bit.
    assert_eq!(ev.value(e), v);
    assert_eq!(ev.value(de), d);
    assert_eq!(ev.value(swapped), w);
}

#[test]
fn emission_shares_sin_cos_and_counts_operations() {
    let mut a = Arena::new();
    let (_, _, f) = sample(&mut a);
    let names = ["x", "y"];
    let inputs = |s: codegen::expr::Symbol| {
        let n = proc_macro2::Ident::new(names[s.0 as usize], proc_macro2::Span::call_site());
        quote!(#n)
    };
    let (body, ops) = straight_line(&a, &inputs, &[Output { target: quote!(out), value: f }]);
    let text = body.to_string();
    assert!(text.contains("sin ()") || text.contains("sin()"), "{text}");
    assert_eq!(ops.sqrt, 1);
    assert_eq!(ops.trig, 2, "sin(xy) and cos(x) are different arguments: {text}");
    assert!(ops.total() > 5 && ops.total() < 30, "{ops}");
}

#[test]
fn inline_products_fuse_with_their_sum() {
    let mut a = Arena::new();
    let (_, x) = a.symbol("x");
    let (_, y) = a.symbol("y");
    let (_, z) = a.symbol("z");
    let (_, w) = a.symbol("w");
    // 2.5·x·y − z·w + x: two fused multiply-adds (one with a negated factor) on top of x,
    // and the one multiplication by 2.5.
    let k = a.constant(2.5);
    let p = a.mul(&[k, x, y]);
    let zw = a.mul(&[z, w]);
    let q = a.neg(zw);
    let f = a.add(&[p, q, x]);
    let names = ["x", "y", "z", "w"];
    let inputs = |s: codegen::expr::Symbol| {
        let n = proc_macro2::Ident::new(names[s.0 as usize], proc_macro2::Span::call_site());
        quote!(#n)
    };
    let (body, ops) = straight_line(&a, &inputs, &[Output { target: quote!(out), value: f }]);
    let text = body.to_string().replace(' ', "");
    assert_eq!((ops.add, ops.mul, ops.fma), (0, 1, 2), "{text}");
    assert!(text.contains("fma_sum!("), "{text}");
    assert!(text.contains("-z") || text.contains("-w"), "{text}");
}

/// The directional derivative along (vx, vy) is vx ∂f/∂x + vy ∂f/∂y, the seeds being symbols
/// themselves (as the emitted tangent's direction inputs are).
#[test]
fn the_tangent_is_the_derivatives_along_the_direction() {
    let mut a = Arena::new();
    let (sx, sy, f) = sample(&mut a);
    let (_, vx) = a.symbol("vx");
    let (_, vy) = a.symbol("vy");
    let seeds = HashMap::from([(sx, vx), (sy, vy)]);
    let df = a.tangent(f, &seeds, &mut HashMap::new());
    let dfx = a.diff(f, sx, &mut HashMap::new());
    let dfy = a.diff(f, sy, &mut HashMap::new());
    for (x, y, dx, dy) in [(0.3, 1.7, 1.0, 0.0), (-1.2, 0.4, 0.5, -2.0), (2.5, -0.9, -0.3, 0.7)] {
        let ev = Evaluator::new(&a, &[x, y, dx, dy]);
        let expected = dx * ev.value(dfx) + dy * ev.value(dfy);
        let got = ev.value(df);
        assert!((got - expected).abs() < 1e-12 * expected.abs().max(1.0), "{got} vs {expected}");
    }
}
