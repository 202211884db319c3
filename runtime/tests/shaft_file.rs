//! Your own club without a rebuild. A shaft file: the parametric simulator with the file's
//! shaft flies the compiled simulator's swing, results are labelled with the file's shaft, and
//! a shaft it cannot fly is refused naming the file. A club file or the club flags put another
//! length and clubhead on any flexible shaft: the model's own club this way flies the compiled
//! simulator's swing, another one changes what the mechanics say it must, and bad figures are
//! refused naming the club file's JSON path or the flag.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

fn shafts() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/shafts")
}

/// A search that stops at once: these tests check labels and files, not optima.
const QUICK: [&str; 8] =
    ["--optimizer", "nelder-mead", "--restarts", "0", "--tol-x-s", "1", "--tol-fun", "100"];

fn swingsim(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_swingsim")).args(args).output().expect("run swingsim")
}

fn scratch(test: &str) -> PathBuf {
    let dir =
        std::env::temp_dir().join(format!("swingsim-shaft-file-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create the scratch directory");
    dir
}

fn json(output: &Output) -> Value {
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).expect("one JSON object")
}

/// Fails with exit 2 and one line naming every one of `names`.
fn refused(output: &Output, names: &[&str]) {
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    for name in names {
        assert!(stderr.contains(name), "{stderr} does not name {name}");
    }
}

#[test]
fn the_blue_file_flies_the_compiled_blue_swing() {
    let dir = scratch("blue");
    let timings = dir.join("timings.json");
    std::fs::write(&timings, "[0.0136, 0.373, 0.0324, 0.2348, 0.0787, 0.0791, 0.0, 0.0068]")
        .expect("write the timings");
    let t = timings.to_str().expect("UTF-8");
    let file = shafts().join("blue.json");
    let compiled = json(&swingsim(&["simulate", "--shaft", "blue", "--timings", t, "--json"]));
    let flown = json(&swingsim(&[
        "simulate",
        "--shaft-file",
        file.to_str().expect("UTF-8"),
        "--timings",
        t,
        "--json",
    ]));
    assert_eq!(flown["shaft"], "blue");
    // The parametric simulator evaluates the same invariants at run time that the compiled one
    // folds in (M and f agree to 1e-12, tests/parametric.rs); measured 5e-16 here.
    for key in ["impact_time_s", "clubhead_speed_mps", "dynamic_loft_deg", "carry_m"] {
        let (a, b) = (compiled[key].as_f64().expect(key), flown[key].as_f64().expect(key));
        assert!((a - b).abs() <= 1e-9 * a.abs(), "{key}: {a} against {b}");
    }
}

#[test]
fn a_compared_file_is_labelled_with_its_shaft() {
    let dir = scratch("compare");
    let mine = my_shaft(&dir);
    let out = dir.join("out");
    let output = swingsim(
        &[
            &["compare", "--shaft", "rigid", "--shaft-file", mine.to_str().expect("UTF-8")][..],
            &["--out", out.to_str().expect("UTF-8")],
            &QUICK,
        ]
        .concat(),
    );
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let table = String::from_utf8(output.stdout).expect("UTF-8");
    assert!(table.lines().any(|l| l.starts_with("mine ")), "{table}");
    let results: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).expect("read"))
            .expect("JSON");
    assert_eq!(results[1]["shaft"], "mine");
    assert!(out.join("mine_timeseries.csv").exists());
}

#[test]
fn a_shaft_file_that_cannot_fly_is_refused() {
    let blue = shafts().join("blue.json");
    let blue = blue.to_str().expect("UTF-8");
    refused(&swingsim(&["compare", "--shaft", "blue", "--shaft-file", blue]), &["`blue`"]);
    refused(&swingsim(&["fit", "--shaft", "blue", "--shaft-file", blue]), &["`blue`"]);
    refused(&swingsim(&["optimize", "--shaft", "missing.json"]), &["missing.json"]);
}

/// A copy of the green shaft named `mine`, in `dir`.
fn my_shaft(dir: &Path) -> PathBuf {
    let mut shaft: Value = serde_json::from_str(
        &std::fs::read_to_string(shafts().join("green.json")).expect("read a shaft"),
    )
    .expect("JSON");
    shaft["name"] = Value::from("mine");
    let mine = dir.join("mine.json");
    std::fs::write(&mine, shaft.to_string()).expect("write the shaft");
    mine
}

#[test]
fn fit_ranks_a_shaft_file_beside_the_compiled_shafts() {
    let dir = scratch("fit");
    let mine = my_shaft(&dir);
    let out = dir.join("out");
    let args = [
        &["fit", "--strength", "1.0", "--shaft", "rigid", "--shaft-file"][..],
        &[mine.to_str().expect("UTF-8"), "--out", out.to_str().expect("UTF-8")],
        &QUICK,
    ]
    .concat();
    let output = swingsim(&args);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let table = String::from_utf8(output.stdout).expect("UTF-8");
    assert!(table.lines().any(|l| l.starts_with("1         mine ")), "{table}");
    let fit: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("fit.json")).expect("read"))
            .expect("JSON");
    let rows = fit[0]["shafts"].as_array().expect("one row per shaft");
    let labels: Vec<&str> = rows.iter().map(|r| r["shaft"].as_str().expect("a label")).collect();
    assert_eq!(labels, ["rigid", "mine"]);
    let best = fit[0]["best_shaft"].as_str().expect("a best shaft");
    assert!(labels.contains(&best), "{best}");
}

#[test]
fn a_design_starts_from_the_shaft_file() {
    let dir = scratch("design");
    let mine = my_shaft(&dir);
    let mine = mine.to_str().expect("UTF-8");
    // The base is the file's shaft, so its name is taken.
    refused(
        &swingsim(&["design", "--shaft-file", mine, "--name", "mine"]),
        &["--name `mine`", "the model's shaft"],
    );
    refused(&swingsim(&["design", "--shaft-file", "missing.json"]), &["missing.json"]);
}

const TIMINGS: &str = "[0.0136, 0.373, 0.0324, 0.2348, 0.0787, 0.0791, 0.0, 0.0068]";

fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).expect("write a scratch file");
    path.to_str().expect("UTF-8").to_owned()
}

/// The model's clubhead, as its file gives it.
fn model_clubhead() -> Value {
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    let model: Value =
        serde_json::from_str(&std::fs::read_to_string(model).expect("read the model"))
            .expect("JSON");
    model["club"]["clubhead"].clone()
}

fn simulate(timings: &str, extra: &[&str]) -> Value {
    json(&swingsim(&[&["simulate", "--timings", timings, "--json"][..], extra].concat()))
}

/// The model's own length and clubhead, given at run time, fly the compiled blue swing: every
/// number reported agrees to 1e-9 relative (the run-time inputs reorder a few products;
/// measured 2e-12).
#[test]
fn the_models_club_at_run_time_flies_the_compiled_swing() {
    let dir = scratch("same");
    let timings = write(&dir, "timings.json", TIMINGS);
    let club = serde_json::json!({ "length_m": 0.91, "clubhead": model_clubhead() });
    let club = write(&dir, "club.json", &club.to_string());
    let compiled = simulate(&timings, &["--shaft", "blue"]);
    let run_time = simulate(&timings, &["--shaft", "blue", "--club-file", &club]);
    let (compiled, run_time) = (compiled.as_object().unwrap(), run_time.as_object().unwrap());
    let mut compared = 0;
    for (key, a) in compiled {
        let b = &run_time[key];
        match (a.as_f64(), b.as_f64()) {
            (Some(a), Some(b)) if key != "swing_rhs_evaluations" && key != "rhs_evaluations" => {
                assert!((a - b).abs() <= 1e-9 * a.abs().max(1e-9), "{key}: {a} against {b}");
                compared += 1;
            }
            _ => {}
        }
    }
    assert!(compared >= 24, "only {compared} numbers compared");
    assert_eq!(run_time["shaft"], "blue");
}

/// A heavier clubhead on the same swing: the golfer's torques move more mass, so the head
/// arrives later and slower; the ball leaves a heavier head faster for the same head speed,
/// but not by enough to undo the lost speed here. Each figure is a flag.
#[test]
fn a_heavier_head_is_slower() {
    let dir = scratch("heavy");
    let timings = write(&dir, "timings.json", TIMINGS);
    let base = simulate(&timings, &["--shaft", "orange"]);
    let heavy = simulate(&timings, &["--shaft", "orange", "--head-mass-kg", "0.22"]);
    let speed = |v: &Value| v["clubhead_speed_mps"].as_f64().unwrap();
    let time = |v: &Value| v["impact_time_s"].as_f64().unwrap();
    assert!(speed(&heavy) < speed(&base), "{} against {}", speed(&heavy), speed(&base));
    assert!(time(&heavy) > time(&base), "{} against {}", time(&heavy), time(&base));
    assert_eq!(heavy["shaft"], "orange");
}

/// More loft on the same swing: the dynamic loft at impact grows by the static loft's change
/// to within what the shaft's own bending changes between the two swings.
#[test]
fn the_loft_flag_adds_to_the_dynamic_loft() {
    let dir = scratch("loft");
    let timings = write(&dir, "timings.json", TIMINGS);
    let base = simulate(&timings, &["--shaft", "blue"]);
    let lofted = simulate(&timings, &["--shaft", "blue", "--loft-deg", "12.5"]);
    let loft = |v: &Value| v["dynamic_loft_deg"].as_f64().unwrap();
    let added = loft(&lofted) - loft(&base);
    assert!((added - 2.0).abs() < 0.05, "added {added}°");
}

#[test]
fn bad_club_figures_are_refused() {
    let dir = scratch("bad");
    let timings = write(&dir, "timings.json", TIMINGS);
    let t = timings.as_str();
    let long = write(&dir, "long.json", r#"{"length_m": 3}"#);
    refused(&swingsim(&["simulate", "--timings", t, "--club-file", &long]), &[&long, "$.length_m"]);
    let unknown = write(&dir, "unknown.json", r#"{"lenght_m": 1.1}"#);
    refused(&swingsim(&["simulate", "--timings", t, "--club-file", &unknown]), &["lenght_m"]);
    let mut head = model_clubhead();
    head["principal_inertia_kgm2"] = serde_json::json!([1e-4, 1e-4, 5e-4]);
    let lopsided =
        write(&dir, "lopsided.json", &serde_json::json!({ "clubhead": head }).to_string());
    refused(
        &swingsim(&["simulate", "--timings", t, "--club-file", &lopsided]),
        &["$.clubhead.principal_inertia_kgm2"],
    );
    refused(&swingsim(&["simulate", "--timings", t, "--loft-deg", "95"]), &["--loft-deg"]);
    refused(&swingsim(&["simulate", "--timings", t, "--head-mass-kg", "-1"]), &["--head-mass-kg"]);
    refused(&swingsim(&["simulate", "--timings", t, "--length-m", "nan"]), &["--length-m"]);
    refused(
        &swingsim(&["simulate", "--timings", t, "--shaft", "rigid", "--length-m", "1.0"]),
        &["rigid"],
    );
    refused(&swingsim(&["fit", "--shaft", "rigid", "--length-m", "1.0"]), &["rigid"]);
}
