//! Every rejection names the JSON path of the offending value.

use model_spec::{Axial, SpecError, parse_model, parse_shaft};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

fn golfer_path() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/golfer.json")
}

fn golfer() -> Value {
    serde_json::from_str(&std::fs::read_to_string(golfer_path()).unwrap()).unwrap()
}

fn blue() -> Value {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/shafts/blue.json");
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// Validates a mutated golfer and returns the error, which must exist.
fn reject(edit: impl FnOnce(&mut Value)) -> SpecError {
    let mut v = golfer();
    edit(&mut v);
    parse_model(&v.to_string(), &golfer_path()).expect_err("the edit must be rejected")
}

fn assert_names(e: &SpecError, path: &str, words: &str) {
    let text = e.to_string();
    assert_eq!(e.path(), path, "{text}");
    assert!(text.contains("golfer.json"), "names the file: {text}");
    assert!(text.contains(path), "names the path: {text}");
    assert!(text.contains(words), "says what is wrong ({words}): {text}");
}

#[test]
fn the_shipped_models_are_valid() {
    let m = parse_model(&golfer().to_string(), &golfer_path()).unwrap();
    assert_eq!(m.coordinates, ["torso", "shoulder", "arm", "wrist"]);
    let club = m.club.unwrap();
    assert_eq!(club.shaft.name, "blue");
    for name in ["green", "orange", "red", "blue"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("models/shafts/{name}.json"));
        model_spec::load_shaft(&path).unwrap();
    }
    let pendulum = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/double_pendulum.json");
    model_spec::load_model(&pendulum).unwrap();
}

#[test]
fn malformed_json_gives_line_and_column() {
    let e = parse_model("{\n  \"name\": \"x\",\n  \"bodies\": [,]\n}", &golfer_path()).unwrap_err();
    match e {
        SpecError::Syntax { line, column, .. } => assert_eq!((line, column), (3, 14)),
        other => panic!("expected a syntax error, got {other}"),
    }
}

#[test]
fn wrong_type_is_located() {
    let e = reject(|v| v["bodies"][1]["mass_kg"] = json!("heavy"));
    assert_names(&e, "$.bodies[1].mass_kg", "invalid type");
}

#[test]
fn unknown_field_is_rejected_and_named() {
    let e = reject(|v| v["bodies"][0]["colour"] = json!("red"));
    assert_names(&e, "$.bodies[0].colour", "unknown field `colour`");
}

#[test]
fn missing_value_is_named() {
    let e = reject(|v| {
        v["bodies"][2].as_object_mut().unwrap().remove("mass_kg");
    });
    assert_names(&e, "$.bodies[2]", "missing field `mass_kg`");
}

#[test]
fn unknown_joint_type() {
    let e = reject(|v| v["joints"][2]["type"] = json!("prismatic"));
    assert_names(&e, "$.joints[2].type", "unknown variant `prismatic`");
}

#[test]
fn missing_and_unknown_parent() {
    let e = reject(|v| v["joints"][1]["parent"] = json!(""));
    assert_names(&e, "$.joints[1].parent", "missing parent");
    let e = reject(|v| v["joints"][1]["parent"] = json!("pelvis"));
    assert_names(&e, "$.joints[1].parent", "unknown parent `pelvis`");
}

#[test]
fn cycle_is_rejected() {
    // arm hangs from hand and hand from arm: neither reaches ground.
    let e = reject(|v| v["joints"][1]["parent"] = json!("hand"));
    assert_names(&e, "$.joints[1].parent", "cycle");
}

#[test]
fn two_roots_are_rejected() {
    let e = reject(|v| v["joints"][2]["parent"] = json!("ground"));
    assert_names(&e, "$.joints[2].parent", "second root");
}

#[test]
fn duplicate_names() {
    let e = reject(|v| v["bodies"][2]["name"] = json!("arm"));
    assert_names(&e, "$.bodies[2].name", "duplicate body name `arm`");
    let e = reject(|v| v["joints"][2]["name"] = json!("torso"));
    assert_names(&e, "$.joints[2].name", "duplicate joint name");
    let e = reject(|v| v["joints"][2]["coordinates"] = json!(["arm"]));
    assert_names(&e, "$.joints[2].coordinates[0]", "duplicate coordinate name `arm`");
}

#[test]
fn non_positive_mass() {
    let e = reject(|v| v["bodies"][1]["mass_kg"] = json!(0.0));
    assert_names(&e, "$.bodies[1].mass_kg", "0 kg is outside [1e-6, 10000] kg, a body's mass");
    let e = reject(|v| v["club"]["clubhead"]["mass_kg"] = json!(-0.2));
    assert_names(&e, "$.club.clubhead.mass_kg", "outside [1e-6, 10000] kg");
    let e = reject(|v| v["club"]["clubhead"]["principal_inertia_kgm2"] = json!([0.0, 0.0, 0.0]));
    assert_names(&e, "$.club.clubhead.principal_inertia_kgm2[0]", "must be positive");
    let e = reject(|v| v["club"]["clubhead"]["face_centre_depth_m"] = json!(-0.01));
    assert_names(&e, "$.club.clubhead.face_centre_depth_m", "in front of the face");
}

#[test]
fn inertia_breaking_the_triangle_inequality() {
    let e = reject(|v| v["bodies"][1]["principal_inertia_kgm2"] = json!([0.1, 0.1, 0.3]));
    assert_names(&e, "$.bodies[1].principal_inertia_kgm2[2]", "triangle inequality");
}

#[test]
fn zero_length_axis() {
    let e = reject(|v| v["joints"][0]["axis"] = json!([0.0, 0.0, 0.0]));
    assert_names(&e, "$.joints[0].axis", "zero length");
    let e = reject(|v| v["joints"][1]["axes"][1] = json!([0.0, 0.0, 0.0]));
    assert_names(&e, "$.joints[1].axes[1]", "zero length");
}

#[test]
fn infinite_number() {
    // JSON has no NaN; a literal too large for f64 is the way infinity gets in.
    let text = golfer().to_string().replace("34.61", "1e999");
    let e = parse_model(&text, &golfer_path()).unwrap_err();
    assert_names(&e, "$.bodies[0].mass_kg", "out of range");
}

#[test]
fn basis_exponents() {
    let e = reject(|v| v["club"]["shaft"]["basis"]["bend_toe"] = json!([1, 2]));
    assert_names(&e, "$.club.shaft.basis.bend_toe[0]", "clamped");
    let e = reject(|v| v["club"]["shaft"]["basis"]["stretch"] = json!([1, 1]));
    assert_names(&e, "$.club.shaft.basis.stretch[1]", "repeated");
    let e = reject(|v| v["club"]["shaft"]["basis"]["twist"] = json!([40]));
    assert_names(&e, "$.club.shaft.basis.twist[0]", "out of range");
}

#[test]
fn missing_shaft_file() {
    let e = reject(|v| v["club"]["shaft"]["file"] = json!("shafts/purple.json"));
    assert_names(&e, "$.club.shaft.file", "cannot read shaft file");
}

#[test]
fn shaft_stiffness_must_be_positive_along_the_whole_length() {
    // I(ξ) = 1e-9 (1 − 2ξ)² touches zero at mid-length only: the ends look fine.
    let mut v = blue();
    v["properties"]["second_moment_m4"]["coefficients_xi_ascending"] = json!([1e-9, -4e-9, 4e-9]);
    let e = parse_shaft(&v.to_string(), Path::new("blue.json")).unwrap_err();
    let text = e.to_string();
    assert_eq!(e.path(), "$.properties.second_moment_m4");
    assert!(text.contains("EI"), "{text}");
    assert!(text.contains("x = 0.455"), "names where it fails: {text}");
}

#[test]
fn the_golfer_and_the_objective_are_physical() {
    // Each value ran and then failed (exit 1, a step-size underflow or a flight that never
    // landed), or gave an objective of ±∞ printed as `null`.
    let cases: [(&str, Value, &str, &str); 12] = [
        (
            "/torque_generators/0/max_torque_nm",
            json!(1e300),
            "$.torque_generators[0].max_torque_nm",
            "peak torque",
        ),
        (
            "/torque_generators/0/max_velocity_radps",
            json!(1e-300),
            "$.torque_generators[0].max_velocity_radps",
            "ωmax",
        ),
        ("/torque_generators/1/gamma", json!(1e300), "$.torque_generators[1].gamma", "Γ"),
        (
            "/torque_generators/2/activation_time_s",
            json!(10.0),
            "$.torque_generators[2].activation_time_s",
            "time constant",
        ),
        ("/objective/weights/attack", json!(1e308), "$.objective.weights.attack", "m/s per degree"),
        (
            "/objective/weights/face_offset",
            json!(1e5),
            "$.objective.weights.face_offset",
            "m/s per metre",
        ),
        (
            "/objective/loft_band_deg",
            json!([1e300, 1e301]),
            "$.objective.loft_band_deg[0]",
            "an angle",
        ),
        ("/objective/max_time_s", json!(1e15), "$.objective.max_time_s", "a time limit"),
        (
            "/initial_state/angles_deg/wrist",
            json!(1e6),
            "$.initial_state.angles_deg.wrist",
            "within a turn",
        ),
        (
            "/initial_state/rates_degps",
            json!({ "torso": 1e5 }),
            "$.initial_state.rates_degps.torso",
            "ten turns",
        ),
        ("/gravity_mps2", json!([0.0, 0.0, -1e300]), "$.gravity_mps2", "gravity's magnitude"),
        (
            "/torque_generators/0/name",
            json!("tor\nso"),
            "$.torque_generators[0].name",
            "control character",
        ),
    ];
    for (pointer, value, path, words) in cases {
        let e = reject(|v| *v.pointer_mut(pointer).expect("the golfer has the field") = value);
        assert_names(&e, path, words);
    }
}

#[test]
fn shaft_materials_are_physical() {
    // A shaft's products (EI of 1e308 and more) are refused when the file is read, not when
    // `design` writes its stiffened shaft.
    let refused = |edit: &dyn Fn(&mut Value)| {
        let mut v = blue();
        edit(&mut v);
        parse_shaft(&v.to_string(), Path::new("blue.json")).unwrap_err()
    };
    let e = refused(&|v| v["density_kg_m3"] = json!(1e5));
    assert_eq!(e.path(), "$.density_kg_m3");
    assert!(e.to_string().contains("osmium"), "{e}");
    let e = refused(&|v| {
        v["properties"]["youngs_modulus_pa"]["coefficients_xi_ascending"] = json!([1e300])
    });
    assert_eq!(e.path(), "$.properties.youngs_modulus_pa");
    assert!(e.to_string().contains("diamond"), "{e}");
    let e = refused(&|v| {
        v["properties"]["shear_modulus_pa"]["coefficients_xi_ascending"] = json!([2e12])
    });
    assert_eq!(e.path(), "$.properties.shear_modulus_pa");
    let e = refused(&|v| {
        v["properties"]["second_moment_m4"]["coefficients_xi_ascending"] = json!([1e300])
    });
    assert_eq!(e.path(), "$.properties.second_moment_m4");
    assert!(e.to_string().contains("0.1 m⁴"), "{e}");
    let e = refused(&|v| v["properties"]["area_m2"]["coefficients_xi_ascending"] = json!([2.0]));
    assert_eq!(e.path(), "$.properties.area_m2");
    for (field, value) in
        [("length_m", json!(1e300)), ("length_m", json!(1e-300)), ("damping_s", json!(1e300))]
    {
        let e = refused(&|v| v[field] = value.clone());
        assert_eq!(e.path(), format!("$.{field}"), "{e}");
    }
    let e = refused(&|v| {
        v["properties"]["area_m2"]["coefficients_xi_ascending"] = json!(vec![1e-5; 14])
    });
    assert_eq!(e.path(), "$.properties.area_m2.coefficients_xi_ascending");
    assert!(e.to_string().contains("at most 13"), "{e}");
}

#[test]
fn json_of_the_wrong_shape_is_described_in_json_terms() {
    // serde named our Rust types ("struct ShaftFile with 9 elements") and read an array as a
    // struct's fields, blaming its first element.
    let shaft = |text: &str| parse_shaft(text, Path::new("s.json")).unwrap_err();
    for (text, path, words) in [
        ("[]", "$", "expected a JSON object"),
        ("\n  [1, 2]", "$", "found `[` (line 2, column 3)"),
        (
            "{\"properties\": {\"area_m2\": []}}",
            "$.properties.area_m2",
            "array, expected an object",
        ),
        ("{\"properties\": {\"area_m2\": 5}}", "$.properties.area_m2", "expected an object"),
        ("{\"name\": ", "$.name", "EOF"),
        ("{\"length_m\": \"0.9\"}", "$.length_m", "string \"0.9\", expected a number"),
        ("{\"length_m\": [0.9]}", "$.length_m", "invalid type: array, expected a number"),
        (
            "{\"properties\": {\"area_m2\": {\"coefficients_xi_ascending\": {}}}}",
            "$.properties.area_m2.coefficients_xi_ascending",
            "object, expected an array",
        ),
    ] {
        let e = shaft(text);
        let message = e.to_string();
        assert_eq!(e.path(), path, "{text}: {message}");
        assert!(message.contains(words), "{text}: {message}");
        for rust in ["struct", "f64", "sequence", "map", "?"] {
            assert!(!message.contains(rust), "{text}: {message}");
        }
    }
    // Text after the document is refused, not ignored.
    let mut text = blue().to_string();
    text.push_str(" x");
    let e = parse_shaft(&text, Path::new("blue.json")).unwrap_err();
    assert!(e.to_string().contains("trailing characters"), "{e}");
    // A byte-order mark is not an error.
    let mut text = "\u{feff}".to_owned();
    text.push_str(&blue().to_string());
    parse_shaft(&text, Path::new("blue.json")).expect("a shaft saved with a byte-order mark");
}

#[test]
fn cycle_detected_for_non_root_loop() {
    let e = reject(|v| v["joints"][2]["parent"] = json!("hand"));
    assert_names(&e, "$.joints[2].parent", "itself");
}

#[test]
fn foreshortening_is_on_unless_switched_off() {
    let on = parse_model(&golfer().to_string(), &golfer_path()).unwrap();
    assert!(on.club.unwrap().foreshortening);
    let mut v = golfer();
    v["club"]["shaft"]["foreshortening"] = json!(false);
    let off = parse_model(&v.to_string(), &golfer_path()).unwrap();
    assert!(!off.club.unwrap().foreshortening);
}

#[test]
fn the_stretch_is_integrated_unless_condensed_and_condensed_only_with_one_term() {
    let dynamic = parse_model(&golfer().to_string(), &golfer_path()).unwrap();
    assert_eq!(dynamic.club.as_ref().unwrap().axial, Axial::Dynamic);
    let mut v = golfer();
    v["club"]["shaft"]["axial"] = json!("quasi_static");
    let condensed = parse_model(&v.to_string(), &golfer_path()).unwrap();
    assert_eq!(condensed.club.as_ref().unwrap().axial, Axial::QuasiStatic);
    // A swing setting: the simulators fly it as they are.
    assert_eq!(condensed.mechanics_fingerprint(), dynamic.mechanics_fingerprint());
    let e = reject(|v| {
        v["club"]["shaft"]["axial"] = json!("quasi_static");
        v["club"]["shaft"]["basis"]["stretch"] = json!([1, 2]);
    });
    assert_names(&e, "$.club.shaft.axial", "one term, this one has 2");
    let e = reject(|v| v["club"]["shaft"]["axial"] = json!("static"));
    assert_names(&e, "$.club.shaft.axial", "quasi_static");
}

#[test]
fn drives_are_checked_and_located() {
    let spin = json!({ "type": "spin_up", "final_rate_radps": 6.0, "duration_s": 15.0 });
    let samples = |t: Value, a: Value| json!({ "type": "samples", "times_s": t, "angles_deg": a });
    let drive = |c: &str, m: Value| json!([{ "coordinate": c, "motion": m }]);
    // Accepted: a wrist moved by captured kinematics once its generator is removed.
    let mut v = golfer();
    v["torque_generators"].as_array_mut().unwrap().pop();
    v["drives"] = drive("wrist", samples(json!([0.0, 0.1, 0.2]), json!([-90.0, -60.0, 0.0])));
    let m = parse_model(&v.to_string(), &golfer_path()).unwrap();
    assert_eq!(m.drives.len(), 1);
    assert_eq!(m.drives[0].coordinate, 3);

    let e = reject(|v| v["drives"] = drive("elbow", spin.clone()));
    assert_names(&e, "$.drives[0].coordinate", "unknown coordinate `elbow`");
    let e = reject(|v| v["drives"] = drive("wrist", spin.clone()));
    assert_names(&e, "$.drives[0].coordinate", "already moved by a torque generator");
    let e = reject(|v| {
        v["torque_generators"].as_array_mut().unwrap().pop();
        v["drives"] = json!([{ "coordinate": "wrist", "motion": spin }, { "coordinate": "wrist", "motion": spin }]);
    });
    assert_names(&e, "$.drives[1].coordinate", "another drive");
    let e = reject(|v| {
        v["torque_generators"].as_array_mut().unwrap().pop();
        v["drives"] = drive(
            "wrist",
            json!({ "type": "spin_up", "final_rate_radps": -6.0, "duration_s": 15.0 }),
        );
    });
    assert_names(&e, "$.drives[0].motion.final_rate_radps", "positive");
    let e = reject(|v| {
        v["torque_generators"].as_array_mut().unwrap().pop();
        v["drives"] = drive("wrist", samples(json!([0.0, 0.2, 0.1]), json!([0.0, 1.0, 2.0])));
    });
    assert_names(&e, "$.drives[0].motion.times_s[2]", "strictly increasing");
    let e = reject(|v| {
        v["torque_generators"].as_array_mut().unwrap().pop();
        v["drives"] = drive("wrist", samples(json!([0.0, 0.2]), json!([0.0])));
    });
    assert_names(&e, "$.drives[0].motion", "as many angles as times");
    let e = reject(|v| {
        v["torque_generators"].as_array_mut().unwrap().pop();
        v["drives"] = drive("wrist", json!({ "type": "wobble" }));
    });
    assert!(e.to_string().contains("$.drives[0].motion"), "{e}");
}

#[test]
fn the_ball_section_is_optional_field_by_field_and_checked() {
    use model_spec::Aerodynamics;
    let reference = parse_model(&golfer().to_string(), &golfer_path()).unwrap().ball;
    // Without the section, or with only some fields, the rest are the reference's values.
    let mut v = golfer();
    v.as_object_mut().unwrap().remove("ball");
    let absent = parse_model(&v.to_string(), &golfer_path()).unwrap().ball;
    assert_eq!(absent, reference);
    assert_eq!(absent.inertia, 0.4 * 0.04593 * 0.021335 * 0.021335);
    assert_eq!(absent.aerodynamics, Aerodynamics::Usga);
    v["ball"] = json!({ "air_density_kg_m3": 0.0, "aerodynamics": "smits_smith" });
    let partial = parse_model(&v.to_string(), &golfer_path()).unwrap().ball;
    assert_eq!((partial.air_density, partial.aerodynamics), (0.0, Aerodynamics::SmitsSmith));
    assert_eq!((partial.mass, partial.restitution), (reference.mass, reference.restitution));

    // Each of the extreme values failed at run time, without a path, or flew nonsense.
    let cases: [(&str, Value, &str); 12] = [
        ("mass_kg", json!(0.0), "a golf ball's mass"),
        ("mass_kg", json!(1e308), "outside [0.004593, 0.4593] kg"),
        ("radius_m", json!(1e-308), "a golf ball's radius"),
        ("inertia_factor", json!(0.7), "thin spherical shell"),
        ("restitution", json!(1.2), "[0, 1]"),
        ("friction", json!(-0.1), "negative"),
        ("air_density_kg_m3", json!(-1.0), "air's density"),
        ("air_density_kg_m3", json!(1e308), "outside [0, 2] kg/m³"),
        ("air_viscosity_pa_s", json!(0.0), "air's viscosity"),
        ("air_viscosity_pa_s", json!(1e-308), "outside [1.8e-6, 1.8e-4] Pa·s"),
        ("spin_decay", json!(-1.0), "spin decay"),
        ("spin_decay", json!(1e308), "outside [0, 0.01]"),
    ];
    for (field, value, words) in cases {
        let e = reject(|v| v["ball"][field] = value);
        assert_names(&e, &format!("$.ball.{field}"), words);
    }
    let e = reject(|v| v["ball"]["aerodynamics"] = json!("magic"));
    assert_names(&e, "$.ball.aerodynamics", "unknown variant");
}

#[test]
fn the_mechanics_fingerprint_follows_what_a_simulator_compiles_in() {
    let fingerprint = |edit: fn(&mut Value)| {
        let mut v = golfer();
        edit(&mut v);
        parse_model(&v.to_string(), &golfer_path()).expect("a valid model").mechanics_fingerprint()
    };
    let shipped = fingerprint(|_| {});
    assert_eq!(fingerprint(|_| {}), shipped, "deterministic");
    // Read at run time, or chosen by each simulator: no change.
    let same: [fn(&mut Value); 5] = [
        |v| v["objective"]["max_time_s"] = json!(0.4),
        |v| v["torque_generators"][0]["max_torque_nm"] = json!(250.0),
        |v| v["ball"] = json!({ "restitution": 0.7 }),
        |v| v["description"] = json!("another text"),
        |v| v["club"]["shaft"]["basis"]["bend_face"] = json!([2, 3, 4]),
    ];
    for edit in same {
        assert_eq!(fingerprint(edit), shipped);
    }
    // Compiled in: each changes it.
    let other: [fn(&mut Value); 5] = [
        |v| v["bodies"][0]["mass_kg"] = json!(30.0),
        |v| v["gravity_mps2"] = json!([0.0, 0.0, -9.7]),
        |v| v["club"]["grip_m"][0] = json!(0.01),
        |v| v["club"]["clubhead"]["mass_kg"] = json!(0.21),
        |v| v["joints"][0]["origin_m"][2] = json!(1.0),
    ];
    for edit in other {
        assert_ne!(fingerprint(edit), shipped);
    }
}

/// Sizes beyond any mechanism: at 1e200 m the emitted equations overflow (and the code
/// generator ran out of memory on them), at 5e-324 kg a body has no mass to speak of.
#[test]
fn sizes_beyond_any_mechanism() {
    let e = reject(|v| v["club"]["grip_m"] = json!([1e200, 0.0, 0.0]));
    assert_names(&e, "$.club.grip_m[0]", "1e200 m is outside [-100, 100] m, a position");
    let e = reject(|v| v["club"]["clubhead"]["com_m"] = json!([0.0, -101.0, 0.0]));
    assert_names(&e, "$.club.clubhead.com_m[1]", "outside [-100, 100] m");
    let e = reject(|v| v["bodies"][0]["com_m"][2] = json!(1e200));
    assert_names(&e, "$.bodies[0].com_m[2]", "outside [-100, 100] m");
    let e = reject(|v| v["bodies"][1]["frame"]["origin_m"][0] = json!(-1e3));
    assert_names(&e, "$.bodies[1].frame.origin_m[0]", "outside [-100, 100] m");
    let e = reject(|v| v["joints"][0]["origin_m"] = json!([1e200, 0.0, 0.0]));
    assert_names(&e, "$.joints[0].origin_m[0]", "outside [-100, 100] m");
    let e = reject(|v| v["club"]["clubhead"]["face_centre_depth_m"] = json!(1e6));
    assert_names(&e, "$.club.clubhead.face_centre_depth_m", "outside [0, 100] m");
    let e = reject(|v| v["bodies"][2]["mass_kg"] = json!(5e-324));
    assert_names(&e, "$.bodies[2].mass_kg", "outside [1e-6, 10000] kg");
    let e = reject(|v| v["bodies"][2]["mass_kg"] = json!(1e300));
    assert_names(&e, "$.bodies[2].mass_kg", "outside [1e-6, 10000] kg");
    let e = reject(|v| v["bodies"][1]["principal_inertia_kgm2"] = json!([1e300, 1e300, 1e300]));
    assert_names(&e, "$.bodies[1].principal_inertia_kgm2[0]", "outside [0, 10000] kg·m²");
}

/// A direction written with huge components is still a direction: it is normalised without
/// overflowing (it became the zero vector, and a singular mass matrix, before).
#[test]
fn huge_axis_components_give_the_same_direction() {
    let reference = parse_model(&golfer().to_string(), &golfer_path()).unwrap();
    let mut v = golfer();
    let axis: Vec<f64> = v["club"]["shaft_axis"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap() * 1e300)
        .collect();
    v["club"]["shaft_axis"] = json!(axis);
    let axis: Vec<f64> = v["joints"][0]["axis"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap() * 1e300)
        .collect();
    v["joints"][0]["axis"] = json!(axis);
    let scaled = parse_model(&v.to_string(), &golfer_path()).unwrap();
    let (a, b) = (reference.club.unwrap().shaft_axis, scaled.club.unwrap().shaft_axis);
    for k in 0..3 {
        assert!((a[k] - b[k]).abs() < 1e-15, "{a:?} vs {b:?}");
    }
    assert_eq!(reference.joints[0].axes.len(), scaled.joints[0].axes.len());
    for (a, b) in reference.joints[0].axes.iter().zip(&scaled.joints[0].axes) {
        for k in 0..3 {
            assert!((a[k] - b[k]).abs() < 1e-15, "{a:?} vs {b:?}");
        }
    }
}

/// Coordinate names follow the rules of every other name: they appear in messages, tables
/// and the emitted code's coordinate list.
#[test]
fn coordinate_names_are_names() {
    let e = reject(|v| v["joints"][0]["coordinates"][0] = json!("q\"1\n"));
    assert_names(&e, "$.joints[0].coordinates[0]", "control character");
    let e = reject(|v| v["joints"][0]["coordinates"][0] = json!("x".repeat(101)));
    assert_names(&e, "$.joints[0].coordinates[0]", "at most 100 characters");
    let e = reject(|v| v["joints"][0]["coordinates"][0] = json!(" "));
    assert_names(&e, "$.joints[0].coordinates[0]", "must not be empty");
}

#[test]
fn too_many_shape_functions() {
    let e = reject(|v| {
        v["club"]["shaft"]["basis"] = json!({
            "stretch": (1..=12).collect::<Vec<u32>>(),
            "twist": (1..=12).collect::<Vec<u32>>(),
            "bend_toe": [2, 3],
            "bend_face": [2],
        })
    });
    assert_names(&e, "$.club.shaft.basis", "27 shape functions are more than the 24");
}

/// A key given twice in an object read by name: the first value would never be checked.
#[test]
fn duplicate_keys_in_named_values() {
    let mut text = golfer().to_string();
    let at = text.find("\"angles_deg\":{").expect("the golfer has initial angles") + 14;
    text.insert_str(at, "\"torso\":999999,");
    let e = parse_model(&text, &golfer_path()).expect_err("a duplicate key is refused");
    assert_names(&e, "$.initial_state.angles_deg", "duplicate key `torso`");
    let mut shaft = blue().to_string();
    let at = shaft.find("\"derived_from_polynomials\":{").expect("blue has derived figures") + 28;
    shaft.insert_str(at, "\"mass_kg\":999,");
    let e = parse_shaft(&shaft, Path::new("blue.json")).expect_err("a duplicate key is refused");
    assert!(e.to_string().contains("duplicate key `mass_kg`"), "{e}");
    assert_eq!(e.path(), "$.derived_from_polynomials", "{e}");
}

/// A modulus negative over a fifth of a millimetre of the shaft, where sampling could not see
/// it (the sections' product was lowest at the tip): refused at the dip.
#[test]
fn a_negative_modulus_in_a_narrow_band() {
    let mut shaft = blue();
    let dip = [4e12 * (0.50025f64.powi(2) - 1e-8), -8e12 * 0.50025, 4e12];
    shaft["properties"]["youngs_modulus_pa"]["coefficients_xi_ascending"] = json!(dip);
    let e = parse_shaft(&shaft.to_string(), Path::new("dip.json")).expect_err("refused");
    assert_eq!(e.path(), "$.properties.youngs_modulus_pa", "{e}");
    assert!(e.to_string().contains("must be positive over the whole length"), "{e}");
    assert!(e.to_string().contains("ξ = 0.5002"), "{e}");
}

/// Figures for the reader must be the polynomials' own, and a fit error a relative error.
#[test]
fn stale_derived_figures_and_fit_errors() {
    let check = |edit: &dyn Fn(&mut Value), path: &str, words: &str| {
        let mut shaft = blue();
        edit(&mut shaft);
        let e = parse_shaft(&shaft.to_string(), Path::new("blue.json")).expect_err("refused");
        assert_eq!(e.path(), path, "{e}");
        assert!(e.to_string().contains(words), "{e}");
    };
    check(
        &|s| s["derived_from_polynomials"]["mass_kg"] = json!(999.0),
        "$.derived_from_polynomials.mass_kg",
        "says 999 kg, but the polynomials give 0.05159",
    );
    check(
        &|s| s["derived_from_polynomials"]["EI_tip_Nm2"] = json!(15.0),
        "$.derived_from_polynomials.EI_tip_Nm2",
        "the polynomials give 14.53",
    );
    check(
        &|s| s["properties"]["area_m2"]["max_rel_fit_error"] = json!(-5.0),
        "$.properties.area_m2.max_rel_fit_error",
        "outside [0, 1]",
    );
    // Notes of other kinds are the reader's.
    let mut shaft = blue();
    shaft["derived_from_polynomials"]["frequency_Hz"] = json!(5.0);
    parse_shaft(&shaft.to_string(), Path::new("blue.json")).expect("a note is not checked");
}
