//! Stills of the swing for reports: `swing_frames.{png,svg}`, the golfer and club at eight
//! instants from the top of the backswing to the impact, face-on (top row) and down the
//! line (bottom row), like the paper's Figure 1; and an animated GIF of one swing.

use std::path::{Path, PathBuf};

use generated::Pose;
use plotters::coord::Shift;
use plotters::prelude::*;
use rayon::prelude::*;

use super::PageError;
use crate::simulator::{Outcome, Series};

/// Instants of the filmstrip.
const INSTANTS: usize = 8;

/// Pixels of one panel.
const PANEL: (u32, u32) = (200, 230);

/// Metres shown across a panel: the whole swing spans about 2.6 m.
const SPAN_M: f64 = 3.4;

/// A view: which axes of N go right and up on the page.
#[derive(Clone, Copy)]
enum View {
    /// From the ball's side (−Y) toward the golfer: X to the right, Z up.
    FaceOn,
    /// From behind the golfer along the target line (−X): −Y to the right, Z up.
    DownTheLine,
}

impl View {
    fn project(self, p: [f64; 3]) -> (f64, f64) {
        match self {
            View::FaceOn => (p[0], p[2]),
            View::DownTheLine => (-p[1], p[2]),
        }
    }

    fn name(self) -> &'static str {
        match self {
            View::FaceOn => "face-on",
            View::DownTheLine => "down the line",
        }
    }
}

fn rgb(hex: &str) -> RGBColor {
    let byte = |i: usize| u8::from_str_radix(hex.get(i..i + 2).unwrap_or("55"), 16).unwrap_or(0x55);
    RGBColor(byte(1), byte(3), byte(5))
}

/// The sample of `series` nearest `t` (the impact, its last, after it).
fn nearest(series: &Series, t: f64) -> usize {
    let i = series.times.partition_point(|&s| s < t);
    if i == 0 {
        return 0;
    }
    if i >= series.times.len() {
        return series.times.len() - 1;
    }
    if t - series.times[i - 1] <= series.times[i] - t { i - 1 } else { i }
}

/// The recorded series of every outcome, or the first that has none as the error.
fn recorded<'a>(outcomes: &[&'a Outcome]) -> Result<Vec<(&'a Outcome, &'a Series)>, PageError> {
    if outcomes.is_empty() {
        return Err(PageError::NoSwing);
    }
    outcomes
        .iter()
        .map(|o| match &o.series {
            Some(s) if !s.times.is_empty() && s.pose.len() == s.times.len() => Ok((*o, s)),
            Some(_) => Err(PageError::EmptyTrajectory { shaft: o.shaft.clone() }),
            None => Err(PageError::NoTrajectory { shaft: o.shaft.clone() }),
        })
        .collect()
}

/// What one panel draws: each swing's pose and clubhead CM at one instant, and the ball
/// and the ground.
struct Frame<'a> {
    poses: Vec<(&'a Pose, [f64; 3], RGBColor)>,
    ball: [f64; 3],
    label: String,
}

/// Where the first swing's ball rests: on the face at the impact, a radius along its normal.
fn ball(series: &Series, radius: f64) -> [f64; 3] {
    let h = series.clubhead.last().expect("checked non-empty");
    std::array::from_fn(|i| h.face_centre[i] + radius * h.face_normal[i])
}

fn frame_at<'a>(swings: &[(&'a Outcome, &'a Series)], t: f64, ball: [f64; 3]) -> Frame<'a> {
    let poses = swings
        .iter()
        .enumerate()
        .map(|(k, (o, s))| {
            let i = nearest(s, t);
            (&s.pose[i], s.clubhead[i].com, rgb(super::scene::colour(&o.shaft, k)))
        })
        .collect();
    Frame { poses, ball, label: format!("t = {t:.3} s") }
}

/// Draws one panel: the body segments in grey, the shaft in each swing's colour through its
/// stations, the clubhead as a disc at its CM; centred on `centre` (in the view's plane).
fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    frame: &Frame,
    view: View,
    centre: (f64, f64),
    radius: f64,
) -> Result<(), String> {
    let text = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    let (w, h) = area.dim_in_pixel();
    let scale = w as f64 / SPAN_M;
    let to_px = |p: [f64; 3]| {
        let (x, y) = view.project(p);
        (
            (w as f64 / 2.0 + (x - centre.0) * scale).round() as i32,
            (h as f64 / 2.0 - (y - centre.1) * scale).round() as i32,
        )
    };
    area.fill(&WHITE).map_err(text)?;
    let ball = to_px(frame.ball);
    let ground = ball.1 + (radius * scale).round() as i32;
    let turf = RGBColor(0x6f, 0x9a, 0x60);
    area.draw(&PathElement::new(vec![(0, ground), (w as i32, ground)], turf.stroke_width(1)))
        .map_err(text)?;
    area.draw(&Circle::new(ball, (radius * scale).max(2.0) as i32, BLACK.stroke_width(1)))
        .map_err(text)?;
    let body = RGBColor(0x9a, 0x86, 0x6e);
    // Segment by segment: a thick polyline's joins spike at sharp corners.
    let segments = |points: &[(i32, i32)], style: ShapeStyle| -> Result<(), String> {
        for pair in points.windows(2) {
            area.draw(&PathElement::new(pair.to_vec(), style)).map_err(text)?;
        }
        Ok(())
    };
    for (pose, com, colour) in &frame.poses {
        let chain: Vec<(i32, i32)> =
            pose.joints.iter().chain(pose.shaft.first()).map(|&p| to_px(p)).collect();
        segments(&chain, body.stroke_width(4))?;
        for &c in &chain {
            area.draw(&Circle::new(c, 3, body.filled())).map_err(text)?;
        }
        let shaft: Vec<(i32, i32)> = pose.shaft.iter().map(|&p| to_px(p)).collect();
        segments(&shaft, colour.stroke_width(2))?;
        area.draw(&Circle::new(to_px(*com), 4, colour.filled())).map_err(text)?;
    }
    area.draw(&Text::new(frame.label.clone(), (6, 6), ("sans-serif", 13).into_font()))
        .map_err(text)?;
    Ok(())
}

/// The middle, in `view`, of everything `series` shows from the top of the backswing to the
/// impact: every panel of a view is centred on it, so that the figure does not jump.
fn centre(series: &Series, view: View) -> (f64, f64) {
    let points = series.pose.iter().flat_map(|p| p.joints.iter().chain(&p.shaft));
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in points.map(|&p| view.project(p)) {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    (0.5 * (x0 + x1), 0.5 * (y0 + y1))
}

fn filmstrip<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    swings: &[(&Outcome, &Series)],
    radius: f64,
) -> Result<(), String> {
    let text = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(text)?;
    let first = swings[0].1;
    let (t0, t1) = (first.times[0], *first.times.last().expect("checked non-empty"));
    let instants: Vec<f64> =
        (0..INSTANTS).map(|k| t0 + (t1 - t0) * k as f64 / (INSTANTS - 1) as f64).collect();
    let rows = root.split_evenly((2, 1));
    for (row, view) in rows.iter().zip([View::FaceOn, View::DownTheLine]) {
        let c = centre(first, view);
        for (area, &t) in row.split_evenly((1, INSTANTS)).iter().zip(&instants) {
            let mut frame = frame_at(swings, t, ball(first, radius));
            if t == instants[0] {
                frame.label = format!("{} {}", view.name(), frame.label);
            }
            panel(area, &frame, view, c, radius)?;
        }
    }
    root.present().map_err(text)
}

/// Writes `swing_frames.png` and `swing_frames.svg` into `dir`: the swings of `outcomes`
/// overlaid, each in its colour, with a ball of `ball_radius_m` (m).
pub fn write_filmstrip(
    dir: &Path,
    outcomes: &[&Outcome],
    ball_radius_m: f64,
) -> Result<[PathBuf; 2], PageError> {
    crate::plot::register_embedded_font().map_err(|e| PageError::Draw {
        path: dir.join("swing_frames.png"),
        message: e.to_string(),
    })?;
    let swings = recorded(outcomes)?;
    let size = (PANEL.0 * INSTANTS as u32, PANEL.1 * 2);
    let png = dir.join("swing_frames.png");
    let draw_error =
        |path: &Path, message: String| PageError::Draw { path: path.to_owned(), message };
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        filmstrip(&root, &swings, ball_radius_m).map_err(|e| draw_error(&png, e))?;
    }
    let svg = dir.join("swing_frames.svg");
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        filmstrip(&root, &swings, ball_radius_m).map_err(|e| draw_error(&svg, e))?;
    }
    std::fs::write(&svg, text).map_err(|source| PageError::Io { path: svg.clone(), source })?;
    Ok([png, svg])
}

/// Frames of the GIF: the swing from the top of the backswing to the impact, then the impact
/// held.
const GIF_FRAMES: usize = 48;
const GIF_HOLD: usize = 12;
/// Delay per frame (hundredths of a second): about a tenth of real time for a 0.25 s swing.
const GIF_DELAY_CS: u16 = 5;

/// Writes an animated GIF of the first of `outcomes` (with the others overlaid) to `path`,
/// face-on and down the line side by side, with a ball of `ball_radius_m` (m).
pub fn write_gif(path: &Path, outcomes: &[&Outcome], ball_radius_m: f64) -> Result<(), PageError> {
    crate::plot::register_embedded_font()
        .map_err(|e| PageError::Draw { path: path.to_owned(), message: e.to_string() })?;
    let swings = recorded(outcomes)?;
    let draw_error = |message: String| PageError::Draw { path: path.to_owned(), message };
    let first = swings[0].1;
    let (t0, t1) = (first.times[0], *first.times.last().expect("checked non-empty"));
    let (w, h) = (2 * PANEL.0 * 3 / 2, PANEL.1 * 3 / 2);
    // Frames are drawn in parallel; one palette, learnt once from every sixth frame, serves
    // the whole animation, and the frames are mapped to it in parallel and encoded in order:
    // the file is the same whatever the thread count.
    let frames = (0..GIF_FRAMES + GIF_HOLD)
        .into_par_iter()
        .map(|k| {
            let t = t0 + (t1 - t0) * (k.min(GIF_FRAMES - 1)) as f64 / (GIF_FRAMES - 1) as f64;
            let mut pixels = vec![0u8; (w * h * 3) as usize];
            {
                let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
                let text = |e: DrawingAreaErrorKind<_>| e.to_string();
                for (area, view) in
                    root.split_evenly((1, 2)).iter().zip([View::FaceOn, View::DownTheLine])
                {
                    let mut frame = frame_at(&swings, t, ball(first, ball_radius_m));
                    frame.label = format!("{} {}", view.name(), frame.label);
                    panel(area, &frame, view, centre(first, view), ball_radius_m)
                        .map_err(draw_error)?;
                }
                root.present().map_err(text).map_err(draw_error)?;
            }
            Ok(pixels)
        })
        .collect::<Result<Vec<_>, PageError>>()?;
    let sample: Vec<u8> = frames
        .iter()
        .step_by(6)
        .flat_map(|pixels| pixels.chunks_exact(3).flat_map(|c| [c[0], c[1], c[2], 255]))
        .collect();
    let quantizer = color_quant::NeuQuant::new(10, 256, &sample);
    let indexed: Vec<Vec<u8>> = frames
        .par_iter()
        .map(|pixels| {
            // Runs of one colour (the background, above all) are looked up once.
            let mut last: Option<(&[u8], u8)> = None;
            pixels
                .chunks_exact(3)
                .map(|c| match last {
                    Some((rgb, index)) if rgb == c => index,
                    _ => {
                        let index = quantizer.index_of(&[c[0], c[1], c[2], 255]) as u8;
                        last = Some((c, index));
                        index
                    }
                })
                .collect()
        })
        .collect();
    let mut bytes = Vec::new();
    {
        let palette = quantizer.color_map_rgb();
        let mut encoder = gif::Encoder::new(&mut bytes, w as u16, h as u16, &palette)
            .map_err(|e| draw_error(e.to_string()))?;
        encoder.set_repeat(gif::Repeat::Infinite).map_err(|e| draw_error(e.to_string()))?;
        for pixels in indexed {
            let mut frame = gif::Frame::from_indexed_pixels(w as u16, h as u16, pixels, None);
            frame.delay = GIF_DELAY_CS;
            encoder.write_frame(&frame).map_err(|e| draw_error(e.to_string()))?;
        }
    }
    std::fs::write(path, bytes).map_err(|source| PageError::Io { path: path.to_owned(), source })
}
