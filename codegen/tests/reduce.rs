//! The emission-time reduction: same values, fewer operations.

use codegen::emit::{OpCount, Output, reduce, straight_line};
use codegen::expr::{Arena, Evaluator, Id, Node};
use codegen::mechanics::{BeamOptions, derive};
use quote::quote;
use rand::{Rng, SeedableRng, rngs::StdRng};
use std::collections::HashMap;
use std::path::Path;

fn ops(arena: &Arena, roots: &[Id]) -> OpCount {
    let outputs: Vec<Output> =
        roots.iter().map(|&value| Output { target: quote!(out), value }).collect();
    straight_line(arena, &|_| quote!(x), &outputs).1
}

/// Multiplications and additions performed, fused into one instruction or not.
fn mul_add(ops: OpCount) -> (usize, usize) {
    (ops.mul + ops.fma, ops.add + ops.fma)
}

fn relative_difference(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn equal_coefficients_are_multiplied_once() {
    let mut a = Arena::new();
    let (_, x) = a.symbol("x");
    let (_, y) = a.symbol("y");
    let (_, z) = a.symbol("z");
    let (_, w) = a.symbol("w");
    // 2.5x + 2.5y − 2.5z + w: three multiplications by 2.5 before, one after.
    let terms = [a.scale(2.5, x), a.scale(2.5, y), a.scale(-2.5, z), w];
    let sum = a.add(&terms);
    let before = ops(&a, &[sum]);
    let reduced = reduce(&mut a, &[sum]);
    let after = ops(&a, &reduced);
    assert_eq!((mul_add(before).0, mul_add(after).0), (3, 1));
    assert_eq!(mul_add(before).1, mul_add(after).1);
    let ev = Evaluator::new(&a, &[1.5, -0.25, 4.0, 7.0]);
    assert_eq!(ev.value(sum), 2.5 * (1.5 - 0.25 - 4.0) + 7.0);
    assert!(relative_difference(ev.value(sum), ev.value(reduced[0])) < 1e-15);
}

#[test]
fn a_coefficient_shared_elsewhere_is_left_in_place() {
    let mut a = Arena::new();
    let (_, x) = a.symbol("x");
    let (_, y) = a.symbol("y");
    let (kx, ky) = (a.scale(2.5, x), a.scale(2.5, y));
    let sum = a.add(&[kx, ky]);
    // 2.5x is an output of its own too: grouping would not save its multiplication, so
    // both expressions come back as they were.
    let reduced = reduce(&mut a, &[sum, kx]);
    assert_eq!(reduced, vec![sum, kx]);
}

#[test]
fn shared_operand_pairs_are_computed_once() {
    let mut a = Arena::new();
    let s: Vec<Id> = (0..5).map(|i| a.symbol(&format!("s{i}")).1).collect();
    // s0 + s1 + s2, s0 + s1 + s3, s0 + s1 + s4 and the products s0·s1·s2, s0·s1·s3.
    let sums: Vec<Id> = (2..5).map(|k| a.add(&[s[0], s[1], s[k]])).collect();
    let products: Vec<Id> = (2..4).map(|k| a.mul(&[s[0], s[1], s[k]])).collect();
    let roots: Vec<Id> = sums.iter().chain(&products).copied().collect();
    let before = ops(&a, &roots);
    assert_eq!(mul_add(before), (4, 6));
    let reduced = reduce(&mut a, &roots);
    let after = ops(&a, &reduced);
    assert_eq!(mul_add(after), (3, 4));
    let values = [0.3, -1.7, 2.9, 0.011, 5.0];
    let ev = Evaluator::new(&a, &values);
    for (&r, &n) in roots.iter().zip(&reduced) {
        assert!(relative_difference(ev.value(r), ev.value(n)) < 1e-15);
    }
}

/// A random DAG of sums and products (and so powers) over a few symbols, built through the
/// simplifying constructors (so in canonical form) and sharing subexpressions at random.
fn random_dag(a: &mut Arena, rng: &mut StdRng, symbols: usize, nodes: usize) -> Vec<Id> {
    let mut pool: Vec<Id> = (0..symbols).map(|i| a.symbol(&format!("v{i}")).1).collect();
    for _ in 0..nodes {
        let k = rng.random_range(2..6);
        let mut operands: Vec<Id> = (0..k).map(|_| pool[rng.random_range(0..pool.len())]).collect();
        if rng.random_bool(0.4) {
            let c = [2.0, -2.0, 0.5, 3.25, -3.25][rng.random_range(0..5)];
            operands[0] = a.scale(c, operands[0]);
        }
        let node = if rng.random_bool(0.5) { a.add(&operands) } else { a.mul(&operands) };
        pool.push(node);
    }
    pool[pool.len() - 10..].to_vec()
}

/// Every node of `roots` evaluated with the absolute values of constants and symbols (and
/// sines and cosines bounded by the larger of 1 and their argument's bound): it bounds the sum
/// of the magnitudes that any association of the same sums and products adds up, so rounding
/// differences are within a few ulps of it.
fn magnitudes(a: &Arena, roots: &[Id], values: &[f64]) -> HashMap<Id, f64> {
    let mut m: HashMap<Id, f64> = HashMap::new();
    for id in a.reachable(roots) {
        let operand = |o: &Id| m[o];
        let v = match a.node(id) {
            Node::Const(bits) => f64::from_bits(*bits).abs(),
            Node::Sym(s) => values[s.0 as usize].abs(),
            Node::Add(ops) => ops.iter().map(operand).sum(),
            Node::Mul(ops) => ops.iter().map(operand).product(),
            Node::Pow(b, k) => m[b].powi(*k),
            // |sin x| ≤ 1, and an error δ in x is one of about δ in sin x.
            Node::Sin(x) | Node::Cos(x) => m[x].max(1.0),
            Node::Sqrt(x) => m[x].sqrt(),
        };
        m.insert(id, v);
    }
    m
}

#[test]
fn random_expressions_keep_their_values() {
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..30 {
        let mut a = Arena::new();
        let roots = random_dag(&mut a, &mut rng, 6, 120);
        let before = ops(&a, &roots).total();
        let reduced = reduce(&mut a, &roots);
        assert!(ops(&a, &reduced).total() <= before);
        for _ in 0..5 {
            let values: Vec<f64> = (0..6).map(|_| rng.random_range(-1.1..1.1)).collect();
            let ev = Evaluator::new(&a, &values);
            let size = magnitudes(&a, &roots, &values);
            for (&r, &n) in roots.iter().zip(&reduced) {
                let (x, y) = (ev.value(r), ev.value(n));
                if size[&r].is_finite() {
                    assert!((x - y).abs() <= 1e-13 * size[&r], "{x} vs {y}");
                }
            }
        }
    }
}

#[test]
fn the_flexible_golfer_keeps_its_equations_with_fewer_operations() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let model = model_spec::load_model(&root.join("model-spec/models/golfer.json")).unwrap();
    let mut eq = derive(&model, BeamOptions::default());
    let roots: Vec<Id> = eq.mass_matrix.iter().flatten().chain(&eq.forces).copied().collect();
    let before = ops(&eq.arena, &roots);
    let reduced = reduce(&mut eq.arena, &roots);
    let after = ops(&eq.arena, &reduced);
    assert!(
        (after.total() as f64) < 0.85 * before.total() as f64,
        "{before} → {after}: expected at least 15 % fewer operations"
    );
    let mut rng = StdRng::seed_from_u64(3);
    for _ in 0..20 {
        let mut values = vec![0.0; eq.arena.symbol_count()];
        for (i, s) in eq.q.iter().enumerate() {
            // Joint angles in radians; the shaft's coordinates a few centimetres.
            let scale = if i < 4 { 2.0 } else { 0.05 };
            values[s.0 as usize] = rng.random_range(-scale..scale);
        }
        for s in eq.u.iter().chain(&eq.tau) {
            values[s.0 as usize] = rng.random_range(-20.0..20.0);
        }
        let ev = Evaluator::new(&eq.arena, &values);
        // Each entry against its own rounding scale: one scale for all would be the axial
        // stiffness's force, against which the twist's entries could be wrong in the fifth digit.
        let size = magnitudes(&eq.arena, &roots, &values);
        for (&r, &n) in roots.iter().zip(&reduced) {
            let (x, y) = (ev.value(r), ev.value(n));
            assert!((x - y).abs() <= 1e-13 * size[&r], "{x} vs {y} (scale {})", size[&r]);
        }
    }
}
