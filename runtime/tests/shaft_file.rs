//! A shaft file flown without a rebuild: the parametric simulator with the file's shaft flies
//! the compiled simulator's swing, results are labelled with the file's shaft, and a shaft it
//! cannot fly is refused naming the file.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

fn shafts() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/shafts")
}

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
    let mut shaft: Value = serde_json::from_str(
        &std::fs::read_to_string(shafts().join("green.json")).expect("read a shaft"),
    )
    .expect("JSON");
    shaft["name"] = Value::from("mine");
    let mine = dir.join("mine.json");
    std::fs::write(&mine, shaft.to_string()).expect("write the shaft");
    let out = dir.join("out");
    let quick =
        ["--optimizer", "nelder-mead", "--restarts", "0", "--tol-x-s", "1", "--tol-fun", "100"];
    let output = swingsim(
        &[
            &["compare", "--shaft", "rigid", "--shaft-file", mine.to_str().expect("UTF-8")][..],
            &["--out", out.to_str().expect("UTF-8")],
            &quick,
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
    let quick =
        ["--optimizer", "nelder-mead", "--restarts", "0", "--tol-x-s", "1", "--tol-fun", "100"];
    let args = [
        &["fit", "--strength", "1.0", "--shaft", "rigid", "--shaft-file"][..],
        &[mine.to_str().expect("UTF-8"), "--out", out.to_str().expect("UTF-8")],
        &quick,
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
