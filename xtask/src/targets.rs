//! What `cargo xtask gen` generates: one simulator module per target.

use codegen::emit::EmittedModel;
use model_spec::{BasisSpec, SectionInertia};
use std::path::{Path, PathBuf};

/// One generated simulator.
pub struct Target {
    /// Module name under `generated::models`.
    pub module: &'static str,
    /// Model file, relative to the workspace root.
    pub model: &'static str,
    /// One-line description for the module docs.
    pub title: &'static str,
    /// Treat the club as rigid (every shape-function list empty).
    pub rigid_club: bool,
    /// Shaft file replacing the model's, relative to the workspace root.
    pub shaft: Option<&'static str>,
    /// Shape-function exponents replacing the model's (ignored with `rigid_club`).
    pub basis: Option<BasisSpec>,
    /// Leave the shaft invariants as run-time inputs: one simulator for any shaft.
    pub parametric: bool,
    /// `false` switches the model's foreshortening term off (only to show what it does).
    pub foreshortening: bool,
    /// The frame of the sections' rotary inertia replacing the model's.
    pub section_inertia: Option<SectionInertia>,
}

/// Every target, in output order.
pub fn all() -> Vec<Target> {
    vec![
        Target {
            module: "double_pendulum",
            model: "model-spec/models/double_pendulum.json",
            title: "Planar compound double pendulum (closed-form reference)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: None,
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_rigid",
            model: "model-spec/models/golfer.json",
            title: "Golfer with a rigid club (blue shaft's mass distribution plus clubhead)",
            rigid_club: true,
            parametric: false,
            foreshortening: true,
            shaft: None,
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_green",
            model: "model-spec/models/golfer.json",
            title: "Golfer with the flexible green shaft (smooth, untuned)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: Some("model-spec/models/shafts/green.json"),
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_orange",
            model: "model-spec/models/golfer.json",
            title: "Golfer with the flexible orange shaft (smooth, untuned)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: Some("model-spec/models/shafts/orange.json"),
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_red",
            model: "model-spec/models/golfer.json",
            title: "Golfer with the flexible red shaft (tuned)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: Some("model-spec/models/shafts/red.json"),
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_blue",
            model: "model-spec/models/golfer.json",
            title: "Golfer with the flexible blue shaft (heavily tuned)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: Some("model-spec/models/shafts/blue.json"),
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_parametric",
            model: "model-spec/models/golfer.json",
            title: "Golfer with a flexible shaft whose data are given at run time",
            rigid_club: false,
            parametric: true,
            foreshortening: true,
            shaft: None,
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "golfer_section_frame",
            model: "model-spec/models/golfer.json",
            title: "Golfer with the blue shaft, one shape function per field and the sections' \
                    rotary inertia in their deformed frame (check of the grip-axes switch)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: None,
            basis: Some(BasisSpec {
                stretch: vec![1],
                twist: vec![1],
                bend_toe: vec![2],
                bend_face: vec![2],
            }),
            section_inertia: Some(SectionInertia::SectionFrame),
        },
        Target {
            module: "cantilever_uniform",
            model: "model-spec/models/cantilever.json",
            title: "Cantilevered uniform test shaft with a tip mass (closed-form beam checks)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: None,
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "cantilever_blue_cubic",
            model: "model-spec/models/cantilever.json",
            title: "Cantilevered blue shaft with a tip mass, cubic bending basis (convergence check)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: Some("model-spec/models/shafts/blue.json"),
            basis: Some(BasisSpec {
                stretch: vec![],
                twist: vec![1],
                bend_toe: vec![2, 3],
                bend_face: vec![],
            }),
            section_inertia: None,
        },
        Target {
            module: "cantilever_blue_fine",
            model: "model-spec/models/cantilever.json",
            title: "Cantilevered blue shaft with a tip mass, bending basis ξ² … ξ⁸ (convergence check)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: Some("model-spec/models/shafts/blue.json"),
            basis: Some(BasisSpec {
                stretch: vec![],
                twist: vec![1],
                bend_toe: vec![2, 3, 4, 5, 6, 7, 8],
                bend_face: vec![],
            }),
            section_inertia: None,
        },
        Target {
            module: "spinup",
            model: "model-spec/models/spinup.json",
            title: "Spin-up of a rotating cantilever (Kane, Ryan & Banerjee 1987)",
            rigid_club: false,
            parametric: false,
            foreshortening: true,
            shaft: None,
            basis: None,
            section_inertia: None,
        },
        Target {
            module: "spinup_no_foreshortening",
            model: "model-spec/models/spinup.json",
            title: "The spin-up beam without the foreshortening term (diverges)",
            rigid_club: false,
            parametric: false,
            foreshortening: false,
            shaft: None,
            basis: None,
            section_inertia: None,
        },
    ]
}

/// Derives and emits one target.
pub fn emit(root: &Path, target: &Target) -> Result<EmittedModel, Box<dyn std::error::Error>> {
    let mut model = model_spec::load_model(&root.join(target.model))?;
    if let Some(club) = model.club.as_mut() {
        if let Some(basis) = &target.basis {
            club.basis = basis.clone();
        }
        if target.rigid_club {
            club.basis = BasisSpec::rigid();
        }
        club.foreshortening &= target.foreshortening;
        if let Some(frame) = target.section_inertia {
            club.section_inertia = frame;
        }
        if let Some(shaft) = target.shaft {
            club.shaft = model_spec::load_shaft(&root.join(shaft))?;
        }
    }
    // The parametric simulator's unknowns are the shaft's data, which a club without shape
    // functions (rigid) does not have: golfer_rigid is that club.
    let rigid = model.club.as_ref().is_some_and(|c| c.basis == BasisSpec::rigid());
    if target.parametric && rigid {
        return Err(format!(
            "{}: $.club.shaft.basis: the parametric simulator `{}` needs at least one shape \
             function (an empty basis makes the club rigid)",
            root.join(target.model).display(),
            target.module
        )
        .into());
    }
    let options = codegen::mechanics::BeamOptions { parametric: target.parametric };
    let equations = codegen::mechanics::derive(&model, options);
    Ok(codegen::emit::module(&equations, target.model, target.title)?)
}

/// `generated/src/models/mod.rs`.
pub fn module_list() -> String {
    let mut s = String::from(
        "//! Generated by `cargo xtask gen`: do not edit. One module per simulator.\n\n",
    );
    for t in all() {
        // Emitted code is formatted by the pinned prettyplease, not by rustfmt.
        s.push_str(&format!("#[rustfmt::skip]\npub mod {};\n", t.module));
    }
    s
}

/// JSON Schemas of the model and shaft files, for editors.
pub fn schemas(root: &Path) -> Vec<(PathBuf, String)> {
    let model = schemars::schema_for!(model_spec::ModelFile);
    let shaft = schemars::schema_for!(model_spec::ShaftFile);
    let club = schemars::schema_for!(model_spec::ClubFile);
    let pretty =
        |s: &schemars::Schema| serde_json::to_string_pretty(s).expect("schemas serialise") + "\n";
    vec![
        (root.join("model-spec/model.schema.json"), pretty(&model)),
        (root.join("model-spec/shaft.schema.json"), pretty(&shaft)),
        (root.join("model-spec/club.schema.json"), pretty(&club)),
    ]
}
