//! Assembly of a whole simulator module from derived equations.

use super::{OpCount, Output, reduce::reduce, straight_line};
use crate::expr::{Arena, Id, Symbol};
use crate::mechanics::vector::V3;
use crate::mechanics::{ClubheadExprs, Equations};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};
use shaft_invariants::Invariant;
use std::collections::HashMap;

/// Operation count of one emitted function.
#[derive(Debug, Clone)]
pub struct FunctionStats {
    /// Function name.
    pub name: &'static str,
    /// Its operations.
    pub ops: OpCount,
}

/// A formatted simulator module and its statistics.
pub struct EmittedModel {
    /// Rust source, formatted.
    pub source: String,
    /// Per-function operation counts.
    pub functions: Vec<FunctionStats>,
}

/// Lints that straight-line arithmetic trips by construction.
const ALLOWED_LINTS: &str = "clippy::all, unused_variables";

/// Emits the simulator module for `eq`. `origin` names the model file in the header.
pub fn module(eq: &Equations, origin: &str, title: &str) -> Result<EmittedModel, syn::Error> {
    let n = eq.coordinates.len();
    let mut names: HashMap<Symbol, TokenStream> = HashMap::new();
    for (i, s) in eq.q.iter().enumerate() {
        let i = Literal::usize_unsuffixed(i);
        names.insert(*s, quote!(q[#i]));
    }
    for (i, s) in eq.u.iter().enumerate() {
        let i = Literal::usize_unsuffixed(i);
        names.insert(*s, quote!(u[#i]));
    }
    for (i, s) in eq.tau.iter().enumerate() {
        let i = Literal::usize_unsuffixed(i);
        names.insert(*s, quote!(tau[#i]));
    }
    for (i, inv) in eq.invariants.iter().enumerate() {
        let i = Literal::usize_unsuffixed(i);
        names.insert(inv.symbol, quote!(self.invariants[#i]));
    }
    let inputs = |s: Symbol| names[&s].clone();
    let idx = Literal::usize_unsuffixed;
    let (arena, reduced) = reduced(eq);
    let arena = &arena;
    let value = |id: Id| reduced[&id];

    let mut functions = Vec::new();
    let mut stats = |name: &'static str, ops: OpCount| functions.push(FunctionStats { name, ops });

    let mut mass_outputs = Vec::new();
    for j in 0..n {
        for k in 0..=j {
            let (jl, kl) = (idx(j), idx(k));
            mass_outputs
                .push(Output { target: quote!(m[#jl][#kl]), value: value(eq.mass_matrix[j][k]) });
        }
    }
    let (mass_body, ops) = straight_line(arena, &inputs, &mass_outputs);
    stats("mass_matrix", ops);
    let mirror: Vec<TokenStream> = (0..n)
        .flat_map(|j| (0..j).map(move |k| (j, k)))
        .map(|(j, k)| {
            let (jl, kl) = (idx(j), idx(k));
            quote!(m[#kl][#jl] = m[#jl][#kl];)
        })
        .collect();

    let force_outputs: Vec<Output> = (0..n)
        .map(|j| {
            let jl = idx(j);
            Output { target: quote!(f[#jl]), value: value(eq.forces[j]) }
        })
        .collect();
    let (force_body, ops) = straight_line(arena, &inputs, &force_outputs);
    stats("forces", ops);

    let both: Vec<Output> = mass_outputs
        .iter()
        .chain(&force_outputs)
        .map(|o| Output { target: o.target.clone(), value: o.value })
        .collect();
    let (dynamics_body, ops) = straight_line(arena, &inputs, &both);
    stats("dynamics", ops);

    let (energy_body, ops) =
        straight_line(arena, &inputs, &[Output { target: quote!(e), value: value(eq.energy) }]);
    stats("energy", ops);

    let clubhead = match &eq.clubhead {
        None => TokenStream::new(),
        Some(c) => {
            let mut outputs = Vec::new();
            for (field, v) in clubhead_vectors(c) {
                let field = format_ident!("{}", field);
                for (d, &value_id) in v.iter().enumerate() {
                    let d = idx(d);
                    outputs.push(Output { target: quote!(out.#field[#d]), value: value(value_id) });
                }
            }
            for r in 0..3 {
                for col in 0..3 {
                    let (rl, cl) = (idx(r), idx(col));
                    outputs.push(Output {
                        target: quote!(out.orientation[#rl][#cl]),
                        value: value(c.orientation[r][col]),
                    });
                }
            }
            let (body, ops) = straight_line(arena, &inputs, &outputs);
            stats("clubhead", ops);
            let tip = value(eq.tip_deflection.expect("a club has a tip"));
            let (tip_body, ops) =
                straight_line(arena, &inputs, &[Output { target: quote!(d), value: tip }]);
            stats("tip_deflection", ops);
            quote! {
                impl crate::Club<DOF> for Simulator {
                    fn clubhead(&self, q: &[f64; DOF], u: &[f64; DOF], out: &mut crate::ClubheadState) {
                        #body
                    }

                    fn tip_deflection(&self, q: &[f64; DOF]) -> f64 {
                        let d;
                        #tip_body
                        d
                    }
                }
            }
        }
    };

    let mut header = format!(
        " Generated by `cargo xtask gen` from `{origin}`: do not edit.\n\n {title}: {n} degrees of freedom.\n\n Emitted operations:\n"
    );
    for f in &functions {
        header.push_str(&format!(" - `{}`: {}\n", f.name, f.ops));
    }
    let simulator = simulator_type(eq);
    let dof = idx(n);
    let coordinates = eq.coordinates.iter().map(|c| Literal::string(c));
    let fingerprint = Literal::u64_suffixed(eq.mechanics_fingerprint);
    let (foreshortening_item, foreshortening_const) = match eq.foreshortening {
        Some(keep) => (
            quote! {
                /// Whether the shaft keeps the foreshortening term (the model's switch).
                pub const FORESHORTENING: bool = #keep;
            },
            quote! { const FORESHORTENING: Option<bool> = Some(FORESHORTENING); },
        ),
        None => (TokenStream::new(), TokenStream::new()),
    };
    let allowed: TokenStream = ALLOWED_LINTS.parse().expect("lint list parses");
    let tokens = quote! {
        #![doc = #header]
        #![allow(#allowed)]

        /// Number of generalized coordinates.
        pub const DOF: usize = #dof;

        /// Names of the generalized coordinates, in state order.
        pub const COORDINATES: [&str; DOF] = [#(#coordinates),*];

        /// `Model::mechanics_fingerprint` of the model these equations were derived from.
        pub const MECHANICS_FINGERPRINT: u64 = #fingerprint;

        #foreshortening_item

        #simulator

        impl crate::Multibody<DOF> for Simulator {
            const MECHANICS_FINGERPRINT: Option<u64> = Some(MECHANICS_FINGERPRINT);
            #foreshortening_const

            fn coordinates(&self) -> [&'static str; DOF] {
                COORDINATES
            }

            fn mass_matrix(&self, q: &[f64; DOF], m: &mut [[f64; DOF]; DOF]) {
                #mass_body
                #(#mirror)*
            }

            fn forces(&self, q: &[f64; DOF], u: &[f64; DOF], tau: &[f64; DOF], f: &mut [f64; DOF]) {
                #force_body
            }

            fn dynamics(
                &self,
                q: &[f64; DOF],
                u: &[f64; DOF],
                tau: &[f64; DOF],
                m: &mut [[f64; DOF]; DOF],
                f: &mut [f64; DOF],
            ) {
                #dynamics_body
                #(#mirror)*
            }

            fn energy(&self, q: &[f64; DOF], u: &[f64; DOF]) -> f64 {
                let e;
                #energy_body
                e
            }
        }

        #clubhead
    };
    let file: syn::File = syn::parse2(tokens)?;
    Ok(EmittedModel { source: prettyplease::unparse(&file), functions })
}

/// The clubhead's vector outputs, by their `ClubheadState` field names.
fn clubhead_vectors(c: &ClubheadExprs) -> [(&'static str, V3); 6] {
    [
        ("com", c.com),
        ("com_velocity", c.com_velocity),
        ("angular_velocity", c.angular_velocity),
        ("face_centre", c.face_centre),
        ("face_centre_velocity", c.face_centre_velocity),
        ("face_normal", c.face_normal),
    ]
}

/// A copy of the arena with every output's expression rebuilt by [`reduce`], and the map
/// from each output's expression to its reduced one.
fn reduced(eq: &Equations) -> (Arena, HashMap<Id, Id>) {
    let mut roots: Vec<Id> = eq.mass_matrix.iter().flatten().chain(&eq.forces).copied().collect();
    roots.push(eq.energy);
    if let Some(c) = &eq.clubhead {
        roots.extend(clubhead_vectors(c).iter().flat_map(|(_, v)| v));
        roots.extend(c.orientation.iter().flatten());
    }
    roots.extend(eq.tip_deflection);
    let mut arena = eq.arena.clone();
    let reduced = reduce(&mut arena, &roots);
    (arena, roots.into_iter().zip(reduced).collect())
}

/// The simulator type: a unit struct, or for a parametric model a struct carrying the shaft
/// invariants, built from a shaft's data at run time.
fn simulator_type(eq: &Equations) -> TokenStream {
    if eq.invariants.is_empty() {
        return quote! {
            /// The simulator: equations of motion M(q) q̈ = f(q, q̇, τ).
            #[derive(Debug, Clone, Copy, Default)]
            pub struct Simulator;
        };
    }
    let count = Literal::usize_unsuffixed(eq.invariants.len());
    let list = eq.invariants.iter().map(|input| match input.invariant {
        Invariant::Damping => quote!(crate::Invariant::Damping),
        Invariant::Moment(w, k) => {
            let w = format_ident!("{}", w.name());
            let k = Literal::usize_unsuffixed(k);
            quote!(crate::Invariant::Moment(crate::ShaftWeight::#w, #k))
        }
    });
    let length = Literal::f64_unsuffixed(eq.shaft_length.expect("a parametric model has a shaft"));
    quote! {
        /// The run-time inputs, in order.
        pub const INVARIANTS: [crate::Invariant; #count] = [#(#list),*];

        /// The shaft length the geometry was generated for (m).
        pub const LENGTH: f64 = #length;

        /// The simulator: equations of motion M(q) q̈ = f(q, q̇, τ) for the shaft whose
        /// invariants it carries.
        #[derive(Debug, Clone, Copy)]
        pub struct Simulator {
            invariants: [f64; #count],
        }

        impl Simulator {
            /// The simulator for one shaft; `None` when its length differs from [`LENGTH`]
            /// (the joint geometry depends on it).
            pub fn new(shaft: &crate::ShaftProperties) -> Option<Self> {
                if (shaft.length - LENGTH).abs() > 1e-12 * LENGTH {
                    return None;
                }
                Some(Simulator { invariants: INVARIANTS.map(|i| shaft.invariant(i)) })
            }
        }
    }
}
