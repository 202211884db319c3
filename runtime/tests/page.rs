//! The swing page's scene from a recorded swing: what it embeds, how large it is, and that a
//! trajectory it cannot draw is refused when the page is written.

use std::path::Path;

use runtime::page::{self, Golfer, PageError};
use runtime::simulator::{Job, Outcome, Series, Simulator, run_simulator};

/// An edit of a recorded trajectory.
type Edit<'a> = &'a dyn Fn(&mut Series);
use serde_json::Value;

fn golfer() -> model_spec::Model {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../model-spec/models/golfer.json");
    model_spec::load_model(&path).expect("the golfer model loads")
}

fn swing(model: &model_spec::Model) -> Outcome {
    let timings = runtime::study::default_start(model).expect("the default start");
    run_simulator(Simulator::Blue, model, &Job::Simulate(timings), Some(1e-3), &mut |_| {})
        .expect("the swing reaches the ball")
}

#[test]
fn the_scene_holds_every_sample_and_the_impact_readouts() {
    let model = golfer();
    let o = swing(&model);
    let scene = page::scene(&[&o], &Golfer::of(&model)).expect("a scene");
    let shaft = &scene["shafts"][0];
    let series = o.series.as_ref().expect("recorded");
    let n = series.times.len();
    assert_eq!(shaft["t"].as_array().map(Vec::len), Some(n));
    assert_eq!(shaft["stations"], 11);
    assert_eq!(shaft["shaft"][n - 1].as_array().map(Vec::len), Some(33));
    assert_eq!(shaft["joints"][0].as_array().map(Vec::len), Some(3 * model.joints.len()));
    // The last sample is the impact: its readouts are the impact metrics, unrounded.
    let r = &shaft["readouts"];
    assert_eq!(shaft["impact_time_s"].as_f64(), Some(o.impact_time));
    assert_eq!(r["speed_mps"][n - 1].as_f64(), Some(o.metrics.speed));
    assert_eq!(r["face_angle_deg"][n - 1].as_f64(), Some(o.metrics.face_angle.to_degrees()));
    let generators: Vec<&str> = model.torque_generators.iter().map(|g| g.name.as_str()).collect();
    assert_eq!(scene["generators"], serde_json::json!(generators));
    // The ball rests on the face at the impact and flies as the flight was computed.
    let flight = shaft["ball"]["flight"].as_array().expect("a flight");
    let landing = flight.last().and_then(Value::as_array).expect("a landing point");
    assert!((landing[1].as_f64().unwrap() - o.ball.flight.carry_m).abs() < 1e-5);
}

#[test]
fn the_page_is_one_file_of_under_two_megabytes_per_shaft() {
    let model = golfer();
    let o = swing(&model);
    let scene = page::scene(&[&o, &o], &Golfer::of(&model)).expect("a scene");
    let one = page::page(&page::scene(&[&o], &Golfer::of(&model)).unwrap(), "blue");
    let two = page::page(&scene, "blue, blue");
    let per_shaft = two.len() - one.len();
    assert!(per_shaft < 2_000_000 && one.len() < 2_000_000, "{per_shaft} B per shaft");
    // Nothing to fetch: no script, style or image from elsewhere.
    for tag in ["<script src", "<link", "<img", "@import"] {
        assert!(!one.contains(tag), "{tag}");
    }
    assert!(one.contains(&format!("three.js {}", page::THREE_VERSION)));
}

#[test]
fn a_trajectory_that_cannot_be_drawn_is_refused() {
    let model = golfer();
    let g = Golfer::of(&model);
    let o = swing(&model);
    let edited = |edit: Edit| {
        let mut o = o.clone();
        edit(o.series.as_mut().expect("recorded"));
        page::scene(&[&o], &g).map(|_| ()).unwrap_err()
    };
    let mut none = o.clone();
    none.series = None;
    assert!(matches!(page::scene(&[&none], &g), Err(PageError::NoTrajectory { .. })));
    assert!(matches!(page::scene(&[], &g), Err(PageError::NoSwing)));
    let empty = edited(&|s| *s = Series::default());
    assert!(matches!(empty, PageError::EmptyTrajectory { .. }), "{empty}");
    let cases: [(&str, Edit); 5] = [
        ("pose rows", &|s| {
            s.pose.pop();
        }),
        ("not finite", &|s| s.clubhead[3].com[1] = f64::NAN),
        ("not finite", &|s| s.pose[2].shaft[4][0] = f64::INFINITY),
        ("times not increasing", &|s| s.times[5] = s.times[4]),
        ("joint centres", &|s| {
            s.pose[0].joints.pop();
        }),
    ];
    for (what, edit) in cases {
        let e = edited(edit);
        assert!(matches!(e, PageError::Malformed { .. }) && e.to_string().contains(what), "{e}");
    }
    let filmstrip = page::write_filmstrip(Path::new("/nonexistent"), &[&none], 0.02).unwrap_err();
    assert!(matches!(filmstrip, PageError::NoTrajectory { .. }), "{filmstrip}");
}

#[test]
fn the_gif_animates_the_swing_with_one_palette_and_is_the_same_every_time() {
    let model = golfer();
    let o = swing(&model);
    let dir = std::env::temp_dir().join(format!("swingsim-gif-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let write = |name: &str| {
        let path = dir.join(name);
        page::write_gif(&path, &[&o], 0.02135).expect("the GIF is written");
        std::fs::read(path).expect("the GIF is read")
    };
    let bytes = write("a.gif");
    assert_eq!(bytes, write("b.gif"), "deterministic");
    let _ = std::fs::remove_dir_all(&dir);
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options.read_info(bytes.as_slice()).expect("a GIF");
    assert!(decoder.global_palette().is_some_and(|p| p.len() == 3 * 256));
    let (mut frames, mut drawn) = (0, 0);
    while let Some(frame) = decoder.read_next_frame().expect("a frame") {
        assert!(frame.palette.is_none(), "frame {frames} has a palette of its own");
        // The background's index is the most common; a frame showing the model has others.
        let mut counts = [0usize; 256];
        frame.buffer.iter().for_each(|&i| counts[i as usize] += 1);
        let background = counts.iter().max().copied().unwrap_or(0);
        drawn += usize::from(background < frame.buffer.len() * 99 / 100);
        frames += 1;
    }
    assert_eq!(frames, 60);
    assert_eq!(drawn, frames, "every frame draws the golfer and the club");
}
