//! `swingsim sweep`: one result line per job with `optimize --json`'s numbers, resumed after
//! a rerun or a killed run, split by shards, a bad job an error line among good ones.
//!
//! The jobs are rigid-club optimisations (a few tenths of a second each) but for one blue
//! one (about a second), which checks that a flexible shaft's result is also `optimize`'s.
//! Each test works in its own temporary directory, the binary's working directory.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::{Command, Output};

use serde_json::Value;

/// A fresh directory under the system's temporary directory, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(test: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("swingsim-sweep-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create the scratch directory");
        Self(dir)
    }

    fn write(&self, name: &str, text: &str) {
        std::fs::write(self.0.join(name), text).expect("write a scratch file");
    }

    fn read(&self, name: &str) -> String {
        std::fs::read_to_string(self.0.join(name)).expect("read a scratch file")
    }

    /// Runs `swingsim args` here.
    fn swingsim(&self, args: &[&str]) -> Output {
        Command::new(env!("CARGO_BIN_EXE_swingsim"))
            .args(args)
            .current_dir(&self.0)
            .output()
            .expect("run swingsim")
    }

    /// Runs `swingsim args` here and checks that it succeeded; its stdout.
    fn succeeds(&self, args: &[&str]) -> String {
        let output = self.swingsim(args);
        assert!(
            output.status.success(),
            "swingsim {args:?}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        String::from_utf8(output.stdout).expect("UTF-8 output")
    }

    /// The results file's lines by id.
    fn results(&self, name: &str) -> BTreeMap<String, Value> {
        by_id(&self.read(name))
    }
}

/// Result lines by id, each without its id; every line is one complete JSON object.
fn by_id(text: &str) -> BTreeMap<String, Value> {
    let mut results = BTreeMap::new();
    for line in text.lines() {
        let mut value: Value = serde_json::from_str(line).expect("a JSON result line");
        let id = value.as_object_mut().and_then(|o| o.remove("id")).expect("an id");
        let id = id.as_str().expect("a string id").to_owned();
        assert!(results.insert(id, value).is_none(), "one line per job");
    }
    results
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Cheap jobs: the rigid club with both optimisers and another golfer.
const RIGID_JOBS: &str = r#"{"id": "rigid-nm", "shaft": "rigid", "optimizer": "nelder-mead"}
{"id": "rigid-cobyla", "shaft": "rigid"}
{"id": "rigid-strong", "shaft": "rigid", "strength": 1.2, "optimizer": "nelder-mead"}
{"id": "rigid-carry", "shaft": "rigid", "goal": "carry", "lateral_weight": 2}
"#;

/// The numbers of `optimize --json` with `args`.
fn optimized(dir: &Scratch, args: &[&str]) -> Value {
    let mut all = vec!["optimize", "--json"];
    all.extend(args);
    serde_json::from_str(dir.succeeds(&all).trim()).expect("optimize prints JSON")
}

#[test]
fn each_job_is_optimize_bit_for_bit() {
    let dir = Scratch::new("optimize");
    let blue = r#"{"id": "blue", "shaft": "blue"}"#;
    dir.write("jobs.jsonl", &format!("{RIGID_JOBS}\n{blue}\n"));
    let summary = dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl"]);
    assert!(summary.contains("5 jobs: 5 ran (0 failed), 0 skipped"), "{summary}");
    let results = dir.results("results.jsonl");
    assert_eq!(results.len(), 5);
    // serde_json reads back the exact f64 it wrote (float_roundtrip), so equal values are
    // equal bits.
    let expected = [
        ("rigid-nm", vec!["--shaft", "rigid", "--optimizer", "nelder-mead"]),
        ("rigid-cobyla", vec!["--shaft", "rigid"]),
        ("rigid-carry", vec!["--shaft", "rigid", "--objective", "carry", "--lateral-weight", "2"]),
        ("blue", vec!["--shaft", "blue"]),
    ];
    for (id, args) in expected {
        assert_eq!(results[id], optimized(&dir, &args), "{id}");
    }
    let (normal, strong) = (&results["rigid-nm"], &results["rigid-strong"]);
    assert!(strong["clubhead_speed_mps"].as_f64() > normal["clubhead_speed_mps"].as_f64());
}

#[test]
fn a_rerun_skips_everything_and_a_partial_last_line_is_run_again() {
    let dir = Scratch::new("resume");
    dir.write("jobs.jsonl", RIGID_JOBS);
    dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl"]);
    let full = dir.read("results.jsonl");
    let summary = dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl"]);
    assert!(summary.contains("4 jobs: 0 ran (0 failed), 4 skipped"), "{summary}");
    assert_eq!(dir.read("results.jsonl"), full, "nothing appended");

    // A run killed while writing its last line: the line is cut short, without its newline.
    let lines: Vec<&str> = full.lines().collect();
    let cut = format!("{}\n{}", lines[..3].join("\n"), &lines[3][..lines[3].len() / 2]);
    dir.write("results.jsonl", &cut);
    let summary = dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl"]);
    assert!(summary.contains("4 jobs: 1 ran (0 failed), 3 skipped"), "{summary}");
    assert_eq!(dir.results("results.jsonl"), by_id(&full));
}

#[test]
fn two_shards_cover_every_job_once() {
    let dir = Scratch::new("shards");
    dir.write("jobs.jsonl", RIGID_JOBS);
    for shard in ["0/2", "1/2"] {
        let summary =
            dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl", "--shard", shard]);
        assert!(summary.contains("2 jobs: 2 ran"), "{shard}: {summary}");
    }
    let ids: Vec<String> = dir.results("results.jsonl").into_keys().collect();
    assert_eq!(ids, ["rigid-carry", "rigid-cobyla", "rigid-nm", "rigid-strong"]);
    for bad in ["2/2", "0/0", "1", "-1/2", "a/b"] {
        let output = dir.swingsim(&["sweep", "jobs.jsonl", "--out", "r.jsonl", "--shard", bad]);
        assert_eq!(output.status.code(), Some(2), "--shard {bad}");
    }
}

#[test]
fn a_bad_job_is_an_error_line_and_the_others_run() {
    let dir = Scratch::new("bad-job");
    let jobs = [
        r#"{"id": "good", "shaft": "rigid", "optimizer": "nelder-mead"}"#,
        r#"{"id": "purple", "shaft": "purple"}"#,
        r#"{"id": "typo", "shaft": "rigid", "optimiser": "cobyla"}"#,
        r#"{"id": "weak", "shaft": "rigid", "strength": 0.1}"#,
        r#"{"id": "three", "shaft": "rigid", "strength": [1, 1, 1]}"#,
    ];
    dir.write("jobs.jsonl", &(jobs.join("\n") + "\n"));
    let summary = dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl"]);
    assert!(summary.contains("5 jobs: 5 ran (4 failed)"), "{summary}");
    let results = dir.results("results.jsonl");
    assert!(results["good"]["feasible"].as_bool().expect("a swing"));
    let error = |id: &str| results[id]["error"].as_str().expect("an error").to_owned();
    assert!(error("purple").contains("unknown shaft `purple`"), "{}", error("purple"));
    assert!(error("typo").starts_with("jobs.jsonl:3: unknown field `optimiser`"));
    assert!(error("weak").contains("strength 0.1 must lie within"), "{}", error("weak"));
    assert!(error("three").contains("3 strength factors for a model with 4"));
}

#[test]
fn per_generator_strengths_equal_to_the_scalar_give_its_result() {
    let dir = Scratch::new("strengths");
    let jobs = [
        r#"{"id": "every", "shaft": "rigid", "strength": 1.1, "optimizer": "nelder-mead"}"#,
        r#"{"id": "each", "shaft": "rigid", "strength": [1.1, 1.1, 1.1, 1.1], "optimizer": "nelder-mead"}"#,
    ];
    dir.write("jobs.jsonl", &(jobs.join("\n") + "\n"));
    dir.succeeds(&["sweep", "jobs.jsonl", "--out", "results.jsonl"]);
    let results = dir.results("results.jsonl");
    assert!(results["every"].get("error").is_none(), "{}", results["every"]);
    assert_eq!(results["every"], results["each"]);
}

#[test]
fn bad_files_stop_the_sweep_with_one_located_line() {
    let dir = Scratch::new("bad-files");
    let refused = |args: &[&str], message: &str| {
        let output = dir.swingsim(args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    };
    refused(&["sweep", "missing.jsonl", "--out", "r.jsonl"], "cannot read missing.jsonl");
    let job = r#"{"id": "a", "shaft": "rigid"}"#;
    dir.write("twice.jsonl", &format!("{job}\n\n{job}\n"));
    refused(
        &["sweep", "twice.jsonl", "--out", "r.jsonl"],
        "twice.jsonl:3: id `a` is also line 1's",
    );
    dir.write("no-id.jsonl", &format!("{job}\n{{\"shaft\": \"rigid\"}}\n"));
    refused(&["sweep", "no-id.jsonl", "--out", "r.jsonl"], "no-id.jsonl:2: a job needs an `id`");
    dir.write("jobs.jsonl", &format!("{job}\n"));
    refused(&["sweep", "jobs.jsonl", "--out", "./jobs.jsonl"], "is the jobs file");
    dir.write("r.jsonl", "{\"id\": \"x\"}\nnot json\n");
    refused(&["sweep", "jobs.jsonl", "--out", "r.jsonl"], "r.jsonl:2: not a result line");
}

#[test]
fn the_results_do_not_depend_on_the_thread_count() {
    let dir = Scratch::new("threads");
    dir.write("jobs.jsonl", RIGID_JOBS);
    let mut runs = Vec::new();
    for threads in ["1", "3"] {
        let output = Command::new(env!("CARGO_BIN_EXE_swingsim"))
            .args(["sweep", "jobs.jsonl", "--out", &format!("{threads}.jsonl")])
            .env("RAYON_NUM_THREADS", threads)
            .current_dir(&dir.0)
            .output()
            .expect("run swingsim");
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        runs.push(dir.results(&format!("{threads}.jsonl")));
    }
    assert_eq!(runs[0], runs[1]);
}
