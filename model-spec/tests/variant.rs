//! Model variants: a file that `extends` a model is that model with the variant's members
//! merged in (RFC 7396), its paths anchored at the base, and says what it changes in `source`.

use std::path::{Path, PathBuf};

fn golfer() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/golfer.json")
}

/// A scratch directory holding `files`.
fn scratch(test: &str, files: &[(&str, String)]) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("model-variant-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, text) in files {
        std::fs::write(dir.join(name), text).unwrap();
    }
    dir
}

fn variant(members: &str) -> String {
    format!(r#"{{"extends": {:?}, {members}}}"#, golfer().to_str().unwrap())
}

#[test]
fn a_variant_changes_only_what_it_names() {
    let text = variant(
        r#""source": "attack band mirrored", "objective": {"attack_band_deg": [-6.0, -2.0]},
           "initial_state": {"angles_deg": {"torso": -75.0}}, "force_velocity": {"eccentric_plateau": "none"}"#,
    );
    let dir = scratch("changes", &[("v.json", text)]);
    let base = model_spec::load_model(&golfer()).unwrap();
    let v = model_spec::load_model(&dir.join("v.json")).unwrap();
    let (o, b) = (v.objective.as_ref().unwrap(), base.objective.as_ref().unwrap());
    assert_eq!(o.attack_band_deg, [-6.0, -2.0]);
    assert_eq!((o.loft_band_deg, o.weights), (b.loft_band_deg, b.weights));
    assert_eq!(v.initial_state.angles[0], (-75.0f64).to_radians());
    assert_eq!(v.initial_state.angles[1..], base.initial_state.angles[1..]);
    assert!(v.torque_generators.iter().all(|g| g.eccentric_plateau.is_none()));
    // The base's shaft file, relative to the base: the same mechanics.
    assert_eq!(v.club.as_ref().unwrap().shaft_file, base.club.as_ref().unwrap().shaft_file);
    assert_eq!(v.mechanics_fingerprint(), base.mechanics_fingerprint());
    assert_eq!(v.file, dir.join("v.json"));
}

#[test]
fn null_removes_a_member() {
    let text = variant(r#""source": "a golfer to move by hand", "objective": null"#);
    let dir = scratch("null", &[("v.json", text)]);
    let v = model_spec::load_model(&dir.join("v.json")).unwrap();
    let base = model_spec::load_model(&golfer()).unwrap();
    assert!(base.objective.is_some() && v.objective.is_none());
    assert_eq!(v.bodies, base.bodies);
}

#[test]
fn a_variant_says_what_it_changes() {
    let dir = scratch("source", &[("v.json", variant(r#""name": "v""#))]);
    let e = model_spec::load_model(&dir.join("v.json")).unwrap_err();
    assert_eq!(e.path(), "$.source", "{e}");
}

#[test]
fn a_cycle_and_a_missing_base_are_refused() {
    let cycle = r#"{"extends": "b.json", "source": "a"}"#.to_owned();
    let back = r#"{"extends": "a.json", "source": "b"}"#.to_owned();
    let missing = r#"{"extends": "nowhere.json", "source": "c"}"#.to_owned();
    let dir = scratch("cycle", &[("a.json", cycle), ("b.json", back), ("c.json", missing)]);
    let e = model_spec::load_model(&dir.join("a.json")).unwrap_err();
    assert!(e.to_string().contains("cycle"), "{e}");
    let e = model_spec::load_model(&dir.join("c.json")).unwrap_err();
    assert!(e.to_string().contains("nowhere.json") && e.path() == "$.extends", "{e}");
}

#[test]
fn a_wrong_member_names_the_variant_and_the_path() {
    let text = variant(r#""source": "s", "objective": {"attack_band_deg": "steep"}"#);
    let dir = scratch("wrong", &[("v.json", text)]);
    let e = model_spec::load_model(&dir.join("v.json")).unwrap_err();
    assert!(e.to_string().contains("v.json"), "{e}");
    assert_eq!(e.path(), "$.objective.attack_band_deg", "{e}");
}

/// Every shipped variant and club file of the reproduction study loads, and the model
/// variants keep the golfer's mechanics, so the compiled simulators fly them; but those with
/// the hand moved onto the arm, which changes the bodies.
#[test]
fn the_shipped_variants_load() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/variants");
    let base = model_spec::load_model(&golfer()).unwrap().mechanics_fingerprint();
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_str().unwrap().to_owned();
        if name.starts_with("club_") {
            model_spec::load_club(&path).unwrap_or_else(|e| panic!("{e}"));
        } else {
            let model = model_spec::load_model(&path).unwrap_or_else(|e| panic!("{e}"));
            let same = model.mechanics_fingerprint() == base;
            assert_eq!(same, !name.contains("hand_on_arm"), "{name}");
        }
        count += 1;
    }
    assert!(count >= 13, "{count} files");
}
