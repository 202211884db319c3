//! The `swingsim` command line on bad input and failed runs: each exits with 2 (bad input) or
//! 1 (a failure during the run) and prints one readable `error: …` line naming what is wrong.
//!
//! Every swing here is the rigid club's (half a millisecond each), but for one blue swing (the
//! shaft's column units), two of the quasi-static stretch's and a blue comparison interrupted
//! as soon as it starts; elsewhere a flexible shaft is named only where the command fails
//! before simulating. Each test works in its own temporary directory, which is also the
//! binary's working directory.

use std::path::{Path, PathBuf};
use std::process::Command;

use serde_json::Value;

/// Starting timings that reach the ball with the rigid club (the default optimiser start).
const GOOD_TIMINGS: &str = "[0.001, 0.30, 0.03, 0.30, 0.08, 0.30, 0.10, 0.30]";

/// Text that betrays a panic or a Rust `Debug` dump rather than a message for the user.
const NOT_FOR_USERS: [&str; 7] =
    ["panicked", "backtrace", "Some(", "None", "Err(", "Os {", "kind: "];

/// A fresh directory under the system's temporary directory, removed when dropped.
struct Scratch(PathBuf);

impl Scratch {
    fn new(test: &str) -> Self {
        let dir = std::env::temp_dir().join(format!("swingsim-cli-{}-{test}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("create the scratch directory");
        Self(dir)
    }

    /// Writes `text` to `name` in the directory and returns its path.
    fn file(&self, name: &str, text: &str) -> PathBuf {
        let path = self.0.join(name);
        std::fs::write(&path, text).expect("write a scratch file");
        path
    }

    /// The workspace's golfer model edited by `edit`, written to `name`. The shaft file is made
    /// absolute, since it is resolved from the model file's directory.
    fn model(&self, name: &str, edit: impl FnOnce(&mut Value)) -> PathBuf {
        let models = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models");
        let text = std::fs::read_to_string(models.join("golfer.json")).expect("read the model");
        let mut model: Value = serde_json::from_str(&text).expect("the model is JSON");
        let shaft = model.pointer_mut("/club/shaft/file").expect("the model names a shaft file");
        *shaft = Value::from(models.join("shafts/blue.json").to_str().expect("UTF-8 path"));
        edit(&mut model);
        self.file(name, &model.to_string())
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// The path as the command line gets it (and as the error message shows it).
fn arg(path: &Path) -> &str {
    path.to_str().expect("scratch paths are UTF-8")
}

/// Runs `swingsim args` in `dir`.
fn swingsim(dir: &Scratch, args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_swingsim"))
        .args(args)
        .current_dir(&dir.0)
        .output()
        .expect("run swingsim")
}

/// Runs `swingsim args` in `dir` and checks that it succeeded; its output.
fn succeeds(dir: &Scratch, args: &[&str]) -> std::process::Output {
    let output = swingsim(dir, args);
    assert!(
        output.status.success(),
        "swingsim {args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// Runs `swingsim args` in `dir` and checks that it failed with exit code `code`, printing
/// nothing on stdout and one readable line on stderr that contains every one of `names`.
fn fails(dir: &Scratch, args: &[&str], code: i32, names: &[&str]) {
    let output = swingsim(dir, args);
    let stderr = String::from_utf8(output.stderr).expect("stderr is UTF-8");
    assert_eq!(output.status.code(), Some(code), "swingsim {args:?}: exit code; stderr: {stderr}");
    assert!(output.stdout.is_empty(), "swingsim {args:?} printed results although it failed");
    let line = stderr.strip_suffix('\n').expect("stderr ends with a newline");
    assert!(!line.contains('\n'), "swingsim {args:?}: more than one line on stderr:\n{stderr}");
    let message = line.strip_prefix("error: ").expect("the line starts with `error: `");
    assert!(!message.trim().is_empty(), "swingsim {args:?}: empty message");
    for text in NOT_FOR_USERS {
        assert!(!line.contains(text), "swingsim {args:?}: `{text}` in {line:?}");
    }
    for name in names {
        assert!(line.contains(name), "swingsim {args:?}: {line:?} does not name `{name}`");
    }
}

/// As [`fails`] with exit code 2 (bad input), and checks that the refused command did not
/// create its output directory `out`.
fn refused_before_output(dir: &Scratch, args: &[&str], names: &[&str], out: &Path) {
    fails(dir, args, 2, names);
    assert!(!out.exists(), "swingsim {args:?} created its output directory although refused");
}

/// The names of the entries of `dir`, sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("list the directory")
        .map(|e| e.expect("a directory entry").file_name().into_string().expect("UTF-8 name"))
        .collect();
    names.sort();
    names
}

#[test]
fn unknown_shaft_in_simulate() {
    let dir = Scratch::new("unknown_shaft_in_simulate");
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    fails(&dir, &["simulate", "--shaft", "purple", "--timings", arg(&timings)], 2, &["`purple`"]);
}

#[test]
fn unknown_shaft_in_compare() {
    let dir = Scratch::new("unknown_shaft_in_compare");
    let out = dir.0.join("out");
    let args = ["compare", "--shaft", "green,purple", "--out", arg(&out)];
    refused_before_output(&dir, &args, &["`purple`"], &out);
}

#[test]
fn negative_timing() {
    let dir = Scratch::new("negative_timing");
    let timings = dir.file("timings.json", "[-0.1, 0.30, 0.03, 0.30, 0.08, 0.30, 0.10, 0.30]");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "the torso generator's timing", "t_on = -0.1 s"]);
}

#[test]
fn reversed_timing() {
    let dir = Scratch::new("reversed_timing");
    let timings = dir.file("timings.json", "[0.001, 0.30, 0.03, 0.30, 0.08, 0.30, 0.30, 0.10]");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "the wrist generator's", "t_on = 0.3 s, t_off = 0.1 s"]);
}

#[test]
fn wrong_number_of_timings() {
    let dir = Scratch::new("wrong_number_of_timings");
    let timings = dir.file("timings.json", "[0.001, 0.30, 0.03, 0.30]");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "$: expected 8", "got 4"]);
}

#[test]
fn non_numeric_timing() {
    let dir = Scratch::new("non_numeric_timing");
    let timings = dir.file("timings.json", r#"{"timings": [0.001, 0.30, "x", 0.30]}"#);
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "$.timings[2]: \"x\" is not a number"]);
    let timings = dir.file("bare.json", "[0.001, true]");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "$[1]: true is not a number"]);
}

/// A byte-order mark before the timings is accepted, as before a model.
#[test]
fn timings_after_a_byte_order_mark() {
    let dir = Scratch::new("timings_after_a_byte_order_mark");
    let timings = dir.file("timings.json", &format!("\u{feff}{GOOD_TIMINGS}"));
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    succeeds(&dir, &args);
}

/// Two `timings` in one file: which one was meant is unknowable, so neither is taken.
#[test]
fn duplicate_timings_key() {
    let dir = Scratch::new("duplicate_timings_key");
    let text = format!(r#"{{"timings": {GOOD_TIMINGS}, "shaft": "rigid", "timings": [0.1]}}"#);
    let timings = dir.file("timings.json", &text);
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "duplicate field `timings`"]);
}

#[test]
fn timings_file_not_json() {
    let dir = Scratch::new("timings_file_not_json");
    let timings = dir.file("timings.json", "[0.001, 0.30, abc]");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&timings), "line 1 column"]);
}

/// An invalid start is bad input, refused before the optimiser spends thousands of swings on it.
#[test]
fn reversed_starting_timing() {
    let dir = Scratch::new("reversed_starting_timing");
    let start = dir.file("start.json", "[0.001, 0.30, 0.03, 0.30, 0.08, 0.30, 0.30, 0.10]");
    let args = ["optimize", "--shaft", "rigid", "--start", arg(&start)];
    fails(&dir, &args, 2, &[arg(&start), "t_off = 0.1 s"]);
}

#[test]
fn non_numeric_speed() {
    let dir = Scratch::new("non_numeric_speed");
    fails(&dir, &["ball", "--speed-mps", "abc", "--loft-deg", "10"], 2, &["--speed-mps", "'abc'"]);
}

#[test]
fn negative_speed() {
    let dir = Scratch::new("negative_speed");
    fails(&dir, &["ball", "--speed-mps", "-5", "--loft-deg", "10"], 2, &["--speed-mps"]);
}

#[test]
fn loft_beyond_vertical() {
    let dir = Scratch::new("loft_beyond_vertical");
    fails(&dir, &["ball", "--speed-mps", "40", "--loft-deg", "-100"], 2, &["--loft-deg", "90"]);
    for flag in ["--attack-deg", "--face-deg", "--path-deg"] {
        let args = ["ball", "--speed-mps", "40", "--loft-deg", "12", flag, "180"];
        fails(&dir, &args, 2, &[flag, "between -90 and 90"]);
    }
}

#[test]
fn negative_ball_speed() {
    let dir = Scratch::new("negative_ball_speed");
    let args = ["flight", "--ball-speed-mps", "-3", "--launch-deg", "10", "--backspin-rpm", "2500"];
    fails(&dir, &args, 2, &["--ball-speed-mps"]);
}

#[test]
fn contact_off_the_face() {
    let dir = Scratch::new("contact_off_the_face");
    for (flag, value, limit) in
        [("--contact-toe-m", "90", "0.0635"), ("--contact-up-m", "-0.04", "0.03556")]
    {
        let args = ["ball", "--speed-mps", "40", "--loft-deg", "12", flag, value];
        fails(&dir, &args, 2, &[flag, limit]);
    }
}

#[test]
fn launch_beyond_the_aerodynamic_models() {
    // At 1e5 m/s the flight printed a carry of 0 and a landing angle of `null`; at 3e5 rpm
    // (spin ratio 9.6) the ball flew backwards.
    let dir = Scratch::new("launch_beyond_the_aerodynamic_models");
    let flight = |speed: &'static str, spin: &'static str| {
        ["flight", "--ball-speed-mps", speed, "--launch-deg", "12", "--backspin-rpm", spin]
    };
    fails(&dir, &flight("1e5", "2500"), 2, &["--ball-speed-mps", "170"]);
    fails(&dir, &flight("70", "3e5"), 2, &["spin ratio", "9.57"]);
}

#[test]
fn a_model_without_torque_generators_has_no_swing() {
    // The model is at fault, not the timings file: the error names the model's
    // `$.torque_generators`.
    let dir = Scratch::new("a_model_without_torque_generators_has_no_swing");
    let passive = dir.model("passive.json", |m| m["torque_generators"] = Value::Array(vec![]));
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&passive), "--timings"];
    fails(
        &dir,
        &[&args[..], &[arg(&timings)]].concat(),
        2,
        &[arg(&passive), "$.torque_generators"],
    );
    let three = dir.model("three.json", |m| {
        m["torque_generators"].as_array_mut().expect("generators are a list").truncate(3)
    });
    let out = dir.0.join("out");
    for command in ["compare", "fit"] {
        let mut args = vec![command, "--model", arg(&three), "--out", arg(&out)];
        if command == "fit" {
            args.extend(["--strength", "1"]);
        }
        refused_before_output(&dir, &args, &["default start", "has 3", "--start"], &out);
    }
    fails(&dir, &["optimize", "--shaft", "rigid", "--model", arg(&three)], 2, &["has 3"]);
}

#[test]
fn a_single_swing_writes_what_compare_writes() {
    let dir = Scratch::new("a_single_swing_writes_what_compare_writes");
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let out = dir.0.join("runs/one");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings), "--out", arg(&out)];
    let output =
        Command::new(env!("CARGO_BIN_EXE_swingsim")).args(args).output().expect("run swingsim");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let mut expected: Vec<String> =
        ["results.json", "rigid_timeseries.csv", "swing.html", "swing.gif"]
            .map(String::from)
            .into();
    for plot in ["rigid_swing", "torques", "trajectory", "swing_frames"] {
        expected.extend([format!("{plot}.png"), format!("{plot}.svg")]);
    }
    expected.sort();
    assert_eq!(entries(&out), expected);
    let text = std::fs::read_to_string(out.join("results.json")).expect("read results.json");
    let results: Value = serde_json::from_str(&text).expect("results.json is JSON");
    assert_eq!(results[0]["shaft"], "rigid");
    let csv = std::fs::read_to_string(out.join("rigid_timeseries.csv")).expect("read the CSV");
    let header = csv.lines().next().expect("a header");
    assert!(header.starts_with("t_s,q_torso_rad,"), "{header}");
    assert!(header.contains(",u_wrist_radps,") && header.contains(",tau_arm_nm,"), "{header}");
    // The shaft's stretch and bending coordinates are displacements (headed `_m`), its twist an
    // angle.
    let flexible = dir.0.join("runs/blue");
    let args = ["simulate", "--shaft", "blue", "--timings", arg(&timings), "--out", arg(&flexible)];
    let status = Command::new(env!("CARGO_BIN_EXE_swingsim")).args(args).output().expect("run");
    assert!(status.status.success(), "{}", String::from_utf8_lossy(&status.stderr));
    let csv = std::fs::read_to_string(flexible.join("blue_timeseries.csv")).expect("read");
    let header = csv.lines().next().expect("a header");
    for column in ["q_shaft_bend_toe_2_m", "u_shaft_stretch_1_mps", "q_shaft_twist_1_rad"] {
        assert!(header.split(',').any(|c| c == column), "{column} in {header}");
    }
    let stdout = String::from_utf8(output.stdout).expect("stdout is UTF-8");
    let speed = results[0]["clubhead_speed_mps"].as_f64().expect("a speed");
    assert!(stdout.contains(&format!("{speed:.3}")), "the table shows the written speed");
    // An output directory that cannot be made is refused before the swing.
    let blocked = dir.file("blocked", "");
    let args = ["optimize", "--shaft", "rigid", "--out", arg(&blocked)];
    let quick = ["--optimizer", "nelder-mead", "--tol-fun", "1"];
    fails(&dir, &[&args[..], &quick].concat(), 2, &["output directory"]);
}

#[test]
fn flight_and_strike_flags_out_of_range() {
    let dir = Scratch::new("flight_and_strike_flags_out_of_range");
    let flight = |flag: &'static str, value: &'static str| {
        let mut args = vec!["flight"];
        for (name, default) in
            [("--ball-speed-mps", "60"), ("--launch-deg", "12"), ("--backspin-rpm", "2500")]
        {
            args.extend([name, if name == flag { value } else { default }]);
        }
        if !args.contains(&flag) {
            args.extend([flag, value]);
        }
        args
    };
    // Angles beyond ±90° (a launch at 1e10°, a direction of 180° that would carry backwards)
    // and speeds too small for a finite spin ratio are refused.
    fails(&dir, &flight("--launch-deg", "1e10"), 2, &["--launch-deg", "90"]);
    fails(&dir, &flight("--direction-deg", "180"), 2, &["--direction-deg", "90"]);
    fails(&dir, &flight("--ball-speed-mps", "1e-170"), 2, &["--ball-speed-mps", "0.1"]);
    let ball = |extra: &[&'static str]| {
        [&["ball", "--speed-mps", "40", "--loft-deg", "12"][..], extra].concat()
    };
    let fast = ["ball", "--speed-mps", "300", "--loft-deg", "12"];
    fails(&dir, &fast, 2, &["--speed-mps", "100"]);
    fails(&dir, &ball(&["--bulge-m", "0.001"]), 2, &["--bulge-m", "0.1"]);
    // A face parallel to the path, or an attack steeper than the loft's normal, is no strike:
    // bad input (exit 2), not a failed run.
    fails(&dir, &ball(&["--face-deg", "45", "--path-deg", "-45"]), 2, &["no approach"]);
    fails(&dir, &ball(&["--attack-deg", "-89"]), 2, &["no approach"]);
}

#[test]
fn models_that_cannot_fly_a_ball_or_strike_it() {
    let dir = Scratch::new("models_that_cannot_fly_a_ball_or_strike_it");
    let upward = dir.model("upward.json", |m| m["gravity_mps2"] = serde_json::json!([0, 0, 9.81]));
    let args = ["flight", "--ball-speed-mps", "60", "--launch-deg", "12", "--backspin-rpm", "2500"];
    fails(&dir, &[&args[..], &["--model", arg(&upward)]].concat(), 2, &["$.gravity_mps2"]);
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings), "--model"];
    fails(&dir, &[&args[..], &[arg(&upward)]].concat(), 2, &["$.gravity_mps2"]);
    let feather = dir.model("feather.json", |m| m["club"]["clubhead"]["mass_kg"] = 1e-6.into());
    let args = ["ball", "--speed-mps", "40", "--loft-deg", "12", "--model", arg(&feather)];
    fails(&dir, &args, 2, &["$.club.clubhead.mass_kg", "[0.05, 1]"]);
    // Prescribed motions are not part of a swing: a model with them is refused, not flown
    // without them.
    let driven = dir.model("driven.json", |m| {
        m["torque_generators"].as_array_mut().expect("a list").pop();
        m["drives"] = serde_json::json!([{
            "coordinate": "wrist",
            "motion": { "type": "spin_up", "final_rate_radps": 10.0, "duration_s": 0.1 }
        }]);
    });
    let timings = dir.file("six.json", "[0.001, 0.30, 0.03, 0.30, 0.08, 0.30]");
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&driven), "--timings"];
    fails(&dir, &[&args[..], &[arg(&timings)]].concat(), 2, &["$.drives"]);
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_stdout_is_one_line_and_exit_1() {
    // A write error on stdout is reported in one line, without a panic's backtrace.
    let full =
        std::fs::OpenOptions::new().write(true).open("/dev/full").expect("Linux's /dev/full");
    let output = Command::new(env!("CARGO_BIN_EXE_swingsim"))
        .args(["flight", "--ball-speed-mps", "60", "--launch-deg", "12", "--backspin-rpm", "2500"])
        .stdout(full)
        .output()
        .expect("run swingsim");
    let stderr = String::from_utf8(output.stderr).expect("UTF-8");
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.starts_with("error: cannot write the results to stdout"), "{stderr}");
}

#[test]
fn save_refuses_what_is_not_a_file_and_follows_links() {
    let dir = Scratch::new("save_refuses_what_is_not_a_file_and_follows_links");
    let optimize =
        |save: &Path| ["optimize", "--shaft", "rigid", "--save", arg(save)].map(String::from);
    // Saving to a device is refused: a device must never be replaced by a regular file.
    if Path::new("/dev/null").exists() {
        let args = optimize(Path::new("/dev/null"));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        fails(&dir, &args, 2, &["/dev/null", "not a regular file"]);
    }
    #[cfg(unix)]
    {
        let target = dir.file("target.json", "");
        let link = dir.0.join("link.json");
        std::os::unix::fs::symlink(&target, &link).expect("make a link");
        let args = optimize(&link);
        let status = Command::new(env!("CARGO_BIN_EXE_swingsim"))
            .args(&args)
            .output()
            .expect("run swingsim")
            .status;
        assert!(status.success());
        assert!(link.symlink_metadata().expect("the link").file_type().is_symlink());
        let saved = std::fs::read_to_string(&target).expect("read the timings");
        assert!(saved.contains("\"timings\""), "the link's target holds the timings: {saved}");
    }
    // A run whose --out fails writes no timings either.
    let blocked = dir.0.join("blocked");
    std::fs::create_dir_all(blocked.join("results.json")).expect("block results.json");
    let saved = dir.0.join("saved.json");
    let mut args = optimize(&saved).to_vec();
    args.extend(["--out".into(), arg(&blocked).into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails(&dir, &args, 1, &["a directory is in the way"]);
    assert!(!saved.exists(), "the timings were saved although the run failed");
    assert_eq!(entries(&dir.0).iter().filter(|n| n.ends_with(".tmp")).count(), 0);
    // Inside --out it would overwrite a result, or a result it (results.json held only the
    // timings); a name over 255 bytes failed only after the run.
    let out = dir.0.join("runs");
    std::fs::create_dir(&out).expect("make the output directory");
    let mut args = optimize(&out.join("results.json")).to_vec();
    args.extend(["--out".into(), arg(&out).into()]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails(&dir, &args, 2, &["--save", "must not be inside --out"]);
    let long = dir.0.join("x".repeat(256));
    let args = optimize(&long);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    fails(&dir, &args, 2, &["longer than 255 bytes"]);
}

#[test]
fn an_output_path_too_long_for_its_files_is_refused_before_the_run() {
    // At about 4050 bytes the plots failed after the run, with the plotting library's
    // internals and the staging directory's name in the message.
    let dir = Scratch::new("an_output_path_too_long_for_its_files_is_refused_before_the_run");
    // Between the check's 3900 bytes and PATH_MAX (4096), where the directories themselves
    // can still be made.
    let mut out = dir.0.clone();
    while out.as_os_str().len() < 3750 {
        out.push("d".repeat(150));
    }
    out.push("d".repeat(3950 - out.as_os_str().len()));
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings), "--out", arg(&out)];
    fails(&dir, &args, 2, &["over 3900 bytes"]);
    assert!(!dir.0.join("d".repeat(150)).exists());
}

#[cfg(unix)]
#[test]
fn an_interrupted_run_leaves_no_output() {
    // SIGINT left the staging directory with its half-written files. The run is interrupted
    // once its staging directory exists, with `kill`, so that it is the handler that cleans up.
    let dir = Scratch::new("an_interrupted_run_leaves_no_output");
    let out = dir.0.join("made/out");
    let child = Command::new(env!("CARGO_BIN_EXE_swingsim"))
        .args(["compare", "--shaft", "blue", "--out", arg(&out)])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("start swingsim");
    let staged = || {
        std::fs::read_dir(&out).is_ok_and(|mut entries| {
            entries.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().contains("staging")))
        })
    };
    let started = std::time::Instant::now();
    while !staged() {
        assert!(started.elapsed().as_secs() < 60, "no staging directory after 60 s");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    let pid = child.id().to_string();
    let killed = Command::new("kill").args(["-INT", &pid]).status().expect("run kill");
    assert!(killed.success());
    let output = child.wait_with_output().expect("wait for swingsim");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(130), "{stderr}");
    assert!(stderr.ends_with("error: interrupted\n"), "{stderr}");
    assert!(!dir.0.join("made").exists(), "the interrupted run left {}", out.display());
}

#[test]
fn a_newline_in_a_path_stays_on_the_one_line() {
    let dir = Scratch::new("a_newline_in_a_path_stays_on_the_one_line");
    fails(&dir, &["simulate", "--shaft", "rigid", "--timings", "no\nfile"], 2, &["no\\nfile"]);
}

#[test]
fn the_default_model_is_the_workspaces() {
    // The default model is the workspace's, whatever model-spec directory lies under the
    // current one.
    let dir = Scratch::new("the_default_model_is_the_workspaces");
    std::fs::create_dir_all(dir.0.join("model-spec/models")).expect("make the directories");
    dir.file("model-spec/models/golfer.json", "not a model");
    let args = ["flight", "--ball-speed-mps", "60", "--launch-deg", "12", "--backspin-rpm", "2500"];
    succeeds(&dir, &args);
}

#[test]
fn missing_flag() {
    let dir = Scratch::new("missing_flag");
    fails(&dir, &["ball", "--speed-mps", "40"], 2, &["--loft-deg"]);
}

#[test]
fn misspelt_flag() {
    let dir = Scratch::new("misspelt_flag");
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaf", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 2, &["'--shaf'", "'--shaft'"]);
}

#[test]
fn negative_objective_weight() {
    let dir = Scratch::new("negative_objective_weight");
    let model = dir.model("model.json", |m| m["objective"]["weights"]["loft"] = Value::from(-1.0));
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model), "$.objective.weights.loft"]);
}

#[test]
fn non_numeric_objective_weight() {
    let dir = Scratch::new("non_numeric_objective_weight");
    let model = dir.model("model.json", |m| m["objective"]["weights"]["loft"] = Value::from("abc"));
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model), "$.objective.weights.loft", "\"abc\""]);
}

#[test]
fn missing_model_file() {
    let dir = Scratch::new("missing_model_file");
    let model = dir.0.join("no-such-model.json");
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model)]);
}

#[test]
fn missing_timings_file() {
    let dir = Scratch::new("missing_timings_file");
    let timings = dir.0.join("no-such-timings.json");
    fails(&dir, &["simulate", "--shaft", "rigid", "--timings", arg(&timings)], 2, &[arg(&timings)]);
}

#[test]
fn missing_shaft_file() {
    let dir = Scratch::new("missing_shaft_file");
    let shaft = dir.0.join("no-such-shaft.json");
    let model = dir.model("model.json", |m| m["club"]["shaft"]["file"] = Value::from(arg(&shaft)));
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model), "$.club.shaft.file", arg(&shaft)]);
}

/// A directory cannot be made under a regular file, whoever runs the test (root included).
#[test]
fn output_directory_under_a_file() {
    let dir = Scratch::new("output_directory_under_a_file");
    let file = dir.file("file.txt", "not a directory\n");
    let out = file.join("sub");
    fails(&dir, &["compare", "--out", arg(&out)], 2, &[arg(&out)]);
    assert_eq!(std::fs::read_to_string(&file).expect("read"), "not a directory\n");
    assert_eq!(entries(&dir.0), ["file.txt"]);
}

/// `results.json` is written first; when it cannot be, nothing half-written is left and the
/// earlier time series stays as it was.
#[test]
fn unwritable_results_file() {
    let dir = Scratch::new("unwritable_results_file");
    let out = dir.0.join("out");
    std::fs::create_dir_all(out.join("results.json")).expect("a directory in the file's place");
    std::fs::write(out.join("rigid_timeseries.csv"), "earlier\n").expect("an earlier result");
    let results = out.join("results.json");
    fails(&dir, &["compare", "--shaft", "rigid", "--out", arg(&out)], 1, &[arg(&results)]);
    assert_eq!(entries(&out), ["results.json", "rigid_timeseries.csv"]);
    let csv = std::fs::read_to_string(out.join("rigid_timeseries.csv")).expect("read");
    assert_eq!(csv, "earlier\n");
}

/// A plot that cannot be written, the last file of a comparison: none of the others is left
/// behind either.
#[test]
fn a_directory_in_the_way_of_a_plot() {
    let dir = Scratch::new("a_directory_in_the_way_of_a_plot");
    let out = dir.0.join("out");
    std::fs::create_dir_all(out.join("torques.svg")).expect("a directory in the plot's place");
    let blocked = out.join("torques.svg");
    let args = ["compare", "--shaft", "rigid", "--out", arg(&out)];
    fails(&dir, &args, 1, &[arg(&blocked), "a directory is in the way"]);
    assert_eq!(entries(&out), ["torques.svg"]);
    let args = ["fit", "--shaft", "rigid", "--strength", "1", "--out", arg(&out)];
    std::fs::create_dir(out.join("fit.svg")).expect("a directory in the plot's place");
    fails(&dir, &args, 1, &[arg(&out.join("fit.svg")), "a directory is in the way"]);
    assert_eq!(entries(&out), ["fit.svg", "torques.svg"]);
}

/// A run that fails removes the output directory it created, with the parents it created.
#[test]
fn a_failed_run_leaves_no_output_directory() {
    let dir = Scratch::new("a_failed_run_leaves_no_output_directory");
    let model = dir.model("model.json", |m| m["objective"]["max_time_s"] = Value::from(0.01));
    let out = dir.0.join("new").join("out");
    let args = ["compare", "--shaft", "rigid", "--model", arg(&model), "--out", arg(&out)];
    fails(&dir, &args, 1, &["rigid", "no feasible swing"]);
    assert_eq!(entries(&dir.0), ["model.json"]);
}

#[test]
fn save_file_under_a_file() {
    let dir = Scratch::new("save_file_under_a_file");
    let file = dir.file("file.txt", "not a directory\n");
    let save = file.join("timings.json");
    // Refused as bad input before the optimisation runs.
    fails(&dir, &["optimize", "--shaft", "rigid", "--save", arg(&save)], 2, &[arg(&save)]);
    let folder = dir.0.join("folder");
    std::fs::create_dir(&folder).expect("a directory in the file's place");
    let args = ["optimize", "--shaft", "blue", "--save", arg(&folder)];
    fails(&dir, &args, 2, &[arg(&folder), "is a directory"]);
    assert_eq!(entries(&dir.0), ["file.txt", "folder"]);
}

/// A comparison whose optimisation fails writes nothing: the earlier results stay.
#[test]
fn failed_comparison_keeps_earlier_results() {
    let dir = Scratch::new("failed_comparison_keeps_earlier_results");
    let out = dir.0.join("out");
    std::fs::create_dir_all(&out).expect("create the output directory");
    std::fs::write(out.join("results.json"), "[]\n").expect("an earlier result");
    // No swing reaches the ball in 10 ms, so every timing the optimiser tries is infeasible.
    let model = dir.model("model.json", |m| m["objective"]["max_time_s"] = Value::from(0.01));
    let args = ["compare", "--shaft", "rigid", "--model", arg(&model), "--out", arg(&out)];
    fails(&dir, &args, 1, &["rigid", "no feasible swing"]);
    assert_eq!(entries(&out), ["results.json"]);
    assert_eq!(std::fs::read_to_string(out.join("results.json")).expect("read"), "[]\n");
}

/// With t_on = t_off the generators never produce torque: the club only sags under gravity.
#[test]
fn generators_never_on() {
    let dir = Scratch::new("generators_never_on");
    let timings = dir.file("timings.json", "[0, 0, 0, 0, 0, 0, 0, 0]");
    let args = ["simulate", "--shaft", "rigid", "--timings", arg(&timings)];
    fails(&dir, &args, 1, &["rigid", "no impact before 0.5 s"]);
}

/// The strongest, fastest golfer the model file allows launches the ball at about 590 m/s:
/// the swing is flown, and the run fails (exit 1) at the flight, saying why.
#[test]
fn a_swing_beyond_the_flight_models_fails_the_run() {
    let dir = Scratch::new("a_swing_beyond_the_flight_models_fails_the_run");
    let model = dir.model("model.json", |m| {
        for generator in m["torque_generators"].as_array_mut().expect("an array of generators") {
            generator["max_torque_nm"] = Value::from(1e4);
            generator["activation_time_s"] = Value::from(1e-4);
            generator["max_velocity_radps"] = Value::from(1e3);
            generator["gamma"] = Value::from(0.1);
        }
    });
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 1, &["rigid", "ball flight", "launch speed", "170"]);
}

#[test]
fn negative_lateral_weight() {
    let dir = Scratch::new("negative_lateral_weight");
    let args = ["optimize", "--shaft", "rigid", "--objective", "carry", "--lateral-weight", "-1"];
    fails(&dir, &args, 2, &["--lateral-weight"]);
    // At 100 the search returned a ball left at rest by the face (score 0), exit 0.
    let args = ["optimize", "--shaft", "rigid", "--objective", "carry", "--lateral-weight", "100"];
    fails(&dir, &args, 2, &["--lateral-weight", "[0, 20]"]);
}

#[test]
fn unknown_objective() {
    let dir = Scratch::new("unknown_objective");
    fails(&dir, &["optimize", "--shaft", "rigid", "--objective", "distance"], 2, &["distance"]);
}

#[test]
fn negative_strength() {
    let dir = Scratch::new("negative_strength");
    let out = dir.0.join("out");
    let args = ["fit", "--shaft", "rigid", "--strength", "0.8,-1", "--out", arg(&out)];
    refused_before_output(&dir, &args, &["-1"], &out);
}

#[test]
fn strength_beyond_any_golfer() {
    let dir = Scratch::new("strength_beyond_any_golfer");
    fails(&dir, &["fit", "--shaft", "rigid", "--strength", "1e6"], 2, &["1000000", "0.25, 3]"]);
    fails(&dir, &["design", "--strength", "3.5"], 2, &["3.5", "0.25, 3]"]);
    fails(&dir, &["fit", "--strength", "1e-300"], 2, &["1e-300", "0.25, 3]"]);
}

#[test]
fn a_model_edited_since_generation_is_refused() {
    // The simulators compile in the bodies, joints, gravity and club geometry: a model that
    // changes them would be flown with the old equations, so it is refused, for the rigid club
    // and a flexible shaft alike, before anything is flown.
    let dir = Scratch::new("a_model_edited_since_generation_is_refused");
    let model = dir.model("model.json", |m| m["bodies"][0]["mass_kg"] = Value::from(30.0));
    let timings = dir.file("timings.json", GOOD_TIMINGS);
    for shaft in ["rigid", "blue"] {
        let args =
            ["simulate", "--shaft", shaft, "--model", arg(&model), "--timings", arg(&timings)];
        fails(&dir, &args, 2, &[arg(&model), "cargo xtask gen"]);
    }
    // The flexible simulators also compile in the model's shaft basis; the rigid club has
    // none, so it still flies.
    let model =
        dir.model("basis.json", |m| m["club"]["shaft"]["basis"]["bend_toe"] = Value::from(vec![2]));
    let args = ["simulate", "--shaft", "blue", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model), "shaft basis", "cargo xtask gen"]);
    // …and its foreshortening and section-inertia switches.
    let model = dir.model("frame.json", |m| {
        m["club"]["shaft"]["section_inertia"] = Value::from("section_frame")
    });
    let args = ["simulate", "--shaft", "blue", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model), "shaft switches", "cargo xtask gen"]);
    let model = dir.model("switch.json", |m| m["club"]["shaft"]["foreshortening"] = false.into());
    let args = ["simulate", "--shaft", "blue", "--model", arg(&model), "--timings", arg(&timings)];
    fails(&dir, &args, 2, &[arg(&model), "shaft switches", "cargo xtask gen"]);
    let args = ["simulate", "--shaft", "rigid", "--model", arg(&model), "--timings", arg(&timings)];
    succeeds(&dir, &args);
}

#[test]
fn non_numeric_strength() {
    let dir = Scratch::new("non_numeric_strength");
    fails(&dir, &["fit", "--shaft", "rigid", "--strength", "strong"], 2, &["strong", "--strength"]);
}

#[test]
fn design_name_with_a_path() {
    let dir = Scratch::new("design_name_with_a_path");
    let out = dir.0.join("out");
    let long = "x".repeat(101);
    // Echoed escaped, so the message stays on one line; and short enough for a file name.
    for (name, says) in [("../x", "../x"), ("a\nb", "a\\nb"), (long.as_str(), "1 to 100")] {
        let args = ["design", "--name", name, "--out", arg(&out)];
        refused_before_output(&dir, &args, &["--name", says], &out);
    }
}

#[test]
fn design_for_a_zero_strength_golfer() {
    let dir = Scratch::new("design_for_a_zero_strength_golfer");
    fails(&dir, &["design", "--strength", "0"], 2, &["strength 0"]);
}

#[test]
fn design_name_of_the_report() {
    let dir = Scratch::new("design_name_of_the_report");
    fails(&dir, &["design", "--name", "design"], 2, &["--name", "design.json"]);
    fails(&dir, &["design", "--name", "DESIGN"], 2, &["--name", "design.json"]);
    // The base shaft's name would label both rows of the table.
    fails(&dir, &["design", "--name", "blue"], 2, &["--name `blue`", "the model's shaft"]);
}

#[test]
fn search_settings_out_of_range() {
    let dir = Scratch::new("search_settings_out_of_range");
    for (flag, value) in [("--tol-x-s", "0"), ("--tol-fun", "-1e-4"), ("--tol-fun", "inf")] {
        let args = ["optimize", "--shaft", "rigid", flag, value];
        fails(&dir, &args, 2, &[flag, "positive and finite"]);
    }
    fails(
        &dir,
        &["optimize", "--shaft", "rigid", "--restarts", "two"],
        2,
        &["'two'", "--restarts"],
    );
    let out = dir.0.join("out");
    let args = ["compare", "--shaft", "rigid", "--tol-x-s", "nan", "--out", arg(&out)];
    refused_before_output(&dir, &args, &["--tol-x-s"], &out);
}

#[test]
fn search_settings_reach_the_optimizer() {
    // The rigid club's optimisation from the default start, as the library runs it with the
    // same settings: the command reports the library's best timings, value and counts.
    use runtime::optimize::NelderMeadOptions;
    use runtime::simulator::{Job, Simulator, run_simulator};
    use runtime::study::DEFAULT_START;
    let dir = Scratch::new("search_settings_reach_the_optimizer");
    let options =
        NelderMeadOptions { tol_x: 1e-3, tol_fun: 1e-3, max_restarts: 1, ..Default::default() };
    let model = {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
        model_spec::load_model(&path).expect("the golfer model loads")
    };
    let goal = runtime::objective::Goal::Clubhead;
    let job = Job::Optimize { start: DEFAULT_START.to_vec(), optimizer: options.into(), goal };
    let want = run_simulator(Simulator::Rigid, &model, &job, None, &mut |_| {}).expect("optimises");
    let summary = want.optimization.expect("an optimisation");

    let args =
        ["--optimizer", "nelder-mead", "--restarts", "1", "--tol-x-s", "1e-3", "--tol-fun", "1e-3"];
    let output = Command::new(env!("CARGO_BIN_EXE_swingsim"))
        .args(["optimize", "--shaft", "rigid", "--json"])
        .args(args)
        .current_dir(&dir.0)
        .output()
        .expect("run swingsim");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let got: Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    assert_eq!(got["objective_evaluations"], summary.evaluations);
    assert_eq!(got["restarts"], summary.restarts);
    assert_eq!(got["objective"], want.objective.value);
    let timings: Vec<f64> = serde_json::from_value(got["timings"].clone()).expect("timings");
    assert_eq!(timings, want.timings);

    // Looser than the defaults, and at most one restart: fewer swings than the default search.
    let default = Job::Optimize {
        start: DEFAULT_START.to_vec(),
        optimizer: NelderMeadOptions::default().into(),
        goal,
    };
    let full =
        run_simulator(Simulator::Rigid, &model, &default, None, &mut |_| {}).expect("optimises");
    let full = full.optimization.expect("an optimisation");
    assert!(summary.restarts <= 1 && full.restarts > 1, "{summary:?} vs {full:?}");
    assert!(summary.evaluations < full.evaluations, "{summary:?} vs {full:?}");
}

#[test]
fn saved_timings_fly_the_same_swing_to_the_bit() {
    // JSON numbers are printed shortest-exact and parsed correctly rounded (serde_json's
    // `float_roundtrip`: its default parser reads this swing's 0.10724872338129507 one unit in
    // the last place high), so the optimised timings survive the file: `simulate` flies exactly
    // the timings `optimize` found. They are compared as printed, so that the check does not
    // depend on how this test parses numbers.
    let dir = Scratch::new("saved_timings_fly_the_same_swing_to_the_bit");
    let saved = dir.0.join("best.json");
    let swingsim = |args: &[&str]| -> (String, Value) {
        let output = succeeds(&dir, args);
        let text = String::from_utf8(output.stdout).expect("UTF-8");
        let value = serde_json::from_str(&text).expect("one JSON object");
        (text, value)
    };
    let printed_timings = |text: &str| -> String {
        let start = text.find("\"timings\":[").expect("timings are printed");
        let end = start + text[start..].find(']').expect("the array ends");
        text[start..end].to_owned()
    };
    let search =
        ["--optimizer", "nelder-mead", "--restarts", "1", "--tol-x-s", "1e-3", "--tol-fun", "1e-3"];
    let (optimized_text, optimized) = swingsim(
        &[&["optimize", "--shaft", "rigid", "--json", "--save", arg(&saved)][..], &search].concat(),
    );
    let (flown_text, flown) =
        swingsim(&["simulate", "--shaft", "rigid", "--json", "--timings", arg(&saved)]);
    assert_eq!(printed_timings(&flown_text), printed_timings(&optimized_text));
    for field in ["objective", "clubhead_speed_mps", "impact_time_s", "carry_m"] {
        let (a, b) = (flown[field].as_f64(), optimized[field].as_f64());
        assert!(a.is_some() && a.map(f64::to_bits) == b.map(f64::to_bits), "{field}: {a:?} {b:?}");
    }
}

/// The spec sheet of a shipped shaft: every figure in the JSON, in the shafts' ranges, and the
/// profile plot in `--out`.
#[test]
fn shaft_spec_sheet() {
    let dir = Scratch::new("shaft_spec_sheet");
    let out = dir.0.join("out");
    let output = succeeds(&dir, &["shaft", "blue", "--json", "--out", arg(&out)]);
    let sheet: Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    let number = |key: &str| sheet[key].as_f64().unwrap_or_else(|| panic!("no `{key}`: {sheet}"));
    for key in [
        "length_m",
        "balance_point_from_butt_m",
        "balance_point_from_tip_pct",
        "ei_butt_nm2",
        "ei_butt_station_from_butt_m",
        "ei_mid_nm2",
        "ei_mid_station_from_butt_m",
        "ei_tip_nm2",
        "ei_tip_station_from_butt_m",
        "clamp_length_m",
        "tip_mass_kg",
        "frequency_hz",
        "torque_test_nm",
        "torque_span_m",
        "bend_point_from_tip_m",
        "bend_point_from_tip_pct",
        "buckling_load_n",
    ] {
        number(key);
    }
    assert_eq!(sheet["name"], "blue");
    // The shafts' design data: 51.6 g below the hands (model reference sec. 4); frequency and
    // torque in the ranges the shafts span on these rigs.
    assert!((number("mass_kg") - 0.0516).abs() < 1e-4, "{sheet}");
    assert!((300.0..450.0).contains(&number("frequency_cpm")), "{sheet}");
    assert!((3.0..7.0).contains(&number("torque_deg")), "{sheet}");
    assert_eq!(entries(&out), ["blue_profile.png", "blue_profile.svg"]);
    // The table names the rig.
    let table = succeeds(&dir, &["shaft", "green"]);
    let table = String::from_utf8(table.stdout).expect("UTF-8");
    assert!(table.contains("cpm") && table.contains("0.127 m") && table.contains("0.205 kg"));
}

#[test]
fn shaft_file_with_a_bad_value() {
    let dir = Scratch::new("shaft_file_with_a_bad_value");
    let shafts = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/shafts");
    let text = std::fs::read_to_string(shafts.join("green.json")).expect("read a shaft");
    let mut shaft: Value = serde_json::from_str(&text).expect("the shaft is JSON");
    shaft["properties"]["second_moment_m4"]["coefficients_xi_ascending"][2] = Value::from("x");
    let bad = dir.file("bad.json", &shaft.to_string());
    let path = "$.properties.second_moment_m4.coefficients_xi_ascending[2]";
    fails(&dir, &["shaft", arg(&bad), "--json"], 2, &[arg(&bad), path]);
    // Valid, but too short for the EI stations 0.15 m from each end.
    shaft = serde_json::from_str(&text).expect("the shaft is JSON");
    shaft["length_m"] = Value::from(0.25);
    shaft["name"] = Value::from("short");
    shaft.as_object_mut().expect("an object").remove("derived_from_polynomials");
    let short = dir.file("short.json", &shaft.to_string());
    fails(&dir, &["shaft", arg(&short)], 2, &[arg(&short), "$.length_m", "0.3 m"]);
    fails(&dir, &["shaft", "purple"], 2, &["`purple`", "green, orange, red, blue"]);
}

/// A bend profile: fitted, its error printed, its shaft saved as a file that reads back with
/// the same sheet; without a length it is refused.
#[test]
fn shaft_from_a_bend_profile() {
    let dir = Scratch::new("shaft_from_a_bend_profile");
    let csv = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/shafts/blue.csv");
    let saved = dir.0.join("measured.json");
    let args = ["--length-m", "0.91", "--density-kg-m3", "1510", "--json"];
    let output =
        succeeds(&dir, &[&["shaft", arg(&csv), "--save", arg(&saved)][..], &args].concat());
    let fitted: Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    assert_eq!(fitted["name"], "measured");
    let ei = fitted["fit"]["bending_stiffness"]["max_rel"].as_f64().expect("the EI fit error");
    assert!(ei > 0.0 && ei <= fitted["fit"]["bound"].as_f64().expect("a bound"), "{fitted}");
    let output = succeeds(&dir, &["shaft", arg(&saved), "--json"]);
    let read: Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    assert_eq!(read["frequency_cpm"], fitted["frequency_cpm"]);
    fails(&dir, &["shaft", arg(&csv)], 2, &[arg(&csv), "--length-m"]);
    let strict = [&["shaft", arg(&csv), "--max-rel-error", "0.05"][..], &args[..2]].concat();
    fails(&dir, &[&strict[..], &["--density-kg-m3", "1510"]].concat(), 2, &[arg(&csv), "line"]);
}

/// The model's `"axial": "quasi_static"` flies the blue shaft with its stretch condensed: the
/// same swing as the integrated stretch's within the accuracy contract, a stretch basis of two
/// terms is refused naming the switch, and so is SQP, whose sensitivities need the stretch
/// integrated.
#[test]
fn the_quasi_static_stretch_is_a_model_switch() {
    let dir = Scratch::new("quasi-static");
    let condensed =
        dir.model("condensed.json", |m| m["club"]["shaft"]["axial"] = "quasi_static".into());
    let timings =
        dir.file("timings.json", "[0.0136, 0.373, 0.0324, 0.2348, 0.0787, 0.0791, 0.0, 0.0068]");
    let timings = arg(&timings);
    let speed = |model: &[&str]| {
        let args =
            [&["simulate", "--shaft", "blue", "--timings", timings, "--json"], model].concat();
        let report: Value = serde_json::from_slice(&succeeds(&dir, &args).stdout).expect("JSON");
        report["clubhead_speed_mps"].as_f64().expect("a speed")
    };
    let (dynamic, quasi_static) = (speed(&[]), speed(&["--model", arg(&condensed)]));
    assert!(dynamic != quasi_static && (dynamic - quasi_static).abs() < 5e-3);
    let two_terms = dir.model("two_terms.json", |m| {
        m["club"]["shaft"]["axial"] = "quasi_static".into();
        m["club"]["shaft"]["basis"]["stretch"] = serde_json::json!([1, 2]);
    });
    fails(
        &dir,
        &["simulate", "--shaft", "blue", "--timings", timings, "--model", arg(&two_terms)],
        2,
        &["$.club.shaft.axial", "one term"],
    );
    // SQP's sensitivities need the stretch integrated: refused before any swing is flown.
    fails(
        &dir,
        &["optimize", "--shaft", "blue", "--optimizer", "sqp", "--model", arg(&condensed)],
        2,
        &["quasi_static", "--optimizer sqp"],
    );
}
