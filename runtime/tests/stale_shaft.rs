//! A simulator folds its shaft file in: a shaft file edited since `cargo xtask gen` is refused
//! (exit 2, "run `cargo xtask gen`") instead of flown as it was, and a shaft file must carry
//! its own name.

use std::path::{Path, PathBuf};
use std::process::Command;

use generated::models::{golfer_blue, golfer_green};
use runtime::swing::{Swing, SwingError};
use serde_json::Value;

/// A copy of the workspace's golfer model and its four shafts in a directory of its own,
/// the green shaft's density raised by 1 % (a valid shaft, not the one compiled in).
struct Edited(PathBuf);

impl Edited {
    fn new(test: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("swingsim-stale-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("shafts")).expect("create the scratch directory");
        let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models");
        std::fs::copy(models.join("golfer.json"), dir.join("golfer.json")).expect("copy");
        for shaft in ["green", "orange", "red", "blue"] {
            let name = format!("shafts/{shaft}.json");
            std::fs::copy(models.join(&name), dir.join(&name)).expect("copy a shaft");
        }
        let green = dir.join("shafts/green.json");
        let mut shaft: Value =
            serde_json::from_str(&std::fs::read_to_string(&green).expect("read")).expect("JSON");
        let density = shaft["density_kg_m3"].as_f64().expect("a density");
        shaft["density_kg_m3"] = Value::from(1.01 * density);
        // Its figures for the reader (mass, EI, GJ) no longer hold; a shaft may omit them.
        shaft.as_object_mut().expect("an object").remove("derived_from_polynomials");
        std::fs::write(&green, shaft.to_string()).expect("write the edited shaft");
        Self(dir)
    }

    fn model(&self) -> model_spec::Model {
        model_spec::load_model(&self.0.join("golfer.json")).expect("the model loads")
    }
}

impl Drop for Edited {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn an_edited_shaft_file_is_refused_and_the_others_fly() {
    let edited = Edited::new("library");
    let model = edited.model();
    match Swing::<_, 10, 20>::new(golfer_green::Simulator, &model) {
        Err(SwingError::StaleShaft { shaft, file }) => {
            assert_eq!(shaft, "green");
            assert!(file.ends_with("green.json"), "{file}");
        }
        other => panic!("the edited green shaft is flown: {:?}", other.map(|_| ())),
    }
    assert!(Swing::<_, 10, 20>::new(golfer_blue::Simulator, &model).is_ok());
}

#[test]
fn the_command_line_says_to_generate_again() {
    let edited = Edited::new("cli");
    let output = Command::new(env!("CARGO_BIN_EXE_swingsim"))
        .args(["optimize", "--shaft", "green", "--model"])
        .arg(edited.0.join("golfer.json"))
        .output()
        .expect("run swingsim");
    let stderr = String::from_utf8(output.stderr).expect("UTF-8");
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("green.json") && stderr.contains("cargo xtask gen"), "{stderr}");
}

#[test]
fn a_shaft_file_named_otherwise_than_its_shaft_is_refused() {
    let edited = Edited::new("name");
    let blue = edited.0.join("shafts/blue.json");
    let other = edited.0.join("shafts/other.json");
    std::fs::copy(&blue, &other).expect("copy");
    let error = model_spec::load_shaft(&other).expect_err("the name differs from the file's");
    let text = error.to_string();
    assert!(text.contains("other.json") && text.contains("$.name"), "{text}");
}
