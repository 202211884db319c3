//! Plots of recorded swings, as PNG and SVG, in the layout of the paper's figures:
//!
//! - per shaft (`<shaft>_swing.{png,svg}`, the paper's Fig. 3): joint angles, clubhead CM
//!   velocity components and generator torques against time, one panel each;
//! - across shafts (`torques.{png,svg}`, Fig. 4): the torso, shoulder and wrist generator
//!   torques, one panel per generator and one line per shaft;
//! - the ball's flight from every shaft's impact (`trajectory.{png,svg}`): side and top views;
//! - across golfers (`fit.{png,svg}`): each shaft's optimised objective, clubhead speed and
//!   carry against the golfer's strength.
//!
//! Rendering uses plotters without system libraries: its SVG backend writes `<text>` elements
//! itself, and its bitmap backend rasterises text with the pure-Rust `ab_glyph` font backend
//! from a font embedded in the binary (Hack, from the `epaint_default_fonts` crate, MIT and
//! Bitstream Vera licences), registered as `sans-serif`. No fontconfig, no system font files.
//!
//! Every file is written to a temporary name in the output directory and renamed into place,
//! so a reader never sees a half-written plot.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::register_font;
use thiserror::Error;

use crate::simulator::{Outcome, Simulator};

/// Why a plot could not be written.
#[derive(Debug, Error)]
pub enum PlotError {
    /// The embedded font could not be parsed.
    #[error("the embedded plot font is invalid")]
    Font,
    /// An outcome has no recorded trajectory.
    #[error("shaft {shaft} has no recorded trajectory to plot")]
    NoTrajectory {
        /// The shaft's name.
        shaft: &'static str,
    },
    /// plotters failed to draw.
    #[error("cannot draw {path}: {message}")]
    Draw {
        /// The file being drawn.
        path: PathBuf,
        /// plotters' message.
        message: String,
    },
    /// Writing or renaming the file failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

/// Size of each image (pixels; SVG user units).
const SIZE: (u32, u32) = (900, 1000);

/// One line of a panel.
struct Line {
    label: String,
    colour: RGBColor,
    points: Vec<(f64, f64)>,
}

/// One panel: a chart with a caption, axis labels and lines.
struct Panel {
    caption: String,
    x_label: &'static str,
    y_label: &'static str,
    lines: Vec<Line>,
}

/// The x-axis label of every time-series panel.
const TIME: &str = "time (s)";

/// The colour a shaft is drawn in: its name's, black for the rigid club.
fn shaft_colour(o: &Outcome, outcomes: &[&Outcome]) -> RGBColor {
    match o.simulator {
        Simulator::Green => RGBColor(0, 150, 0),
        Simulator::Orange => RGBColor(240, 140, 0),
        Simulator::Red => RGBColor(210, 0, 0),
        Simulator::Blue => RGBColor(0, 70, 220),
        Simulator::Rigid => BLACK,
        // Shaft files and run-time clubs: one colour each, in the order flown.
        Simulator::Parametric => {
            let k = outcomes
                .iter()
                .filter(|p| p.simulator == Simulator::Parametric)
                .position(|p| p.shaft == o.shaft)
                .unwrap_or(0);
            RUN_TIME_PALETTE[k % RUN_TIME_PALETTE.len()]
        }
    }
}

/// Colours of the shafts flown by the parametric simulator, apart from the compiled ones'.
const RUN_TIME_PALETTE: [RGBColor; 4] =
    [RGBColor(120, 0, 160), RGBColor(0, 160, 170), RGBColor(150, 90, 30), RGBColor(230, 0, 140)];

/// Colours of the lines within one shaft's panels.
const PALETTE: [RGBColor; 4] =
    [RGBColor(0, 70, 220), RGBColor(210, 0, 0), RGBColor(0, 150, 0), RGBColor(120, 0, 160)];

/// Writes the per-shaft figures for every outcome and the torque overlay across them into
/// `dir`, as PNG and SVG. Returns the files written.
pub fn write_plots(outcomes: &[&Outcome], dir: &Path) -> Result<Vec<PathBuf>, PlotError> {
    register_embedded_font()?;
    let mut written = Vec::new();
    for outcome in outcomes {
        let panels = swing_panels(outcome)?;
        let swing = if outcome.optimization.is_some() { "optimised swing" } else { "swing" };
        let title = format!("{} shaft: {swing}", outcome.shaft);
        written.extend(write_figure(dir, &format!("{}_swing", outcome.shaft), &title, &panels)?);
    }
    if !outcomes.is_empty() {
        let panels = overlay_panels(outcomes)?;
        written.extend(write_figure(dir, "torques", "Generator torques across shafts", &panels)?);
        let panels = trajectory_panels(outcomes);
        written.extend(write_figure(dir, "trajectory", "Ball flight", &panels)?);
    }
    Ok(written)
}

/// The ball's flight from each shaft's impact, seen from the side (height against
/// down-range distance) and from above (lateral, positive left, against down-range).
fn trajectory_panels(outcomes: &[&Outcome]) -> Vec<Panel> {
    let view = |caption: &str, y_label: &'static str, k: usize| Panel {
        caption: caption.to_owned(),
        x_label: "down-range X (m)",
        y_label,
        lines: outcomes
            .iter()
            .map(|o| Line {
                label: o.shaft.clone(),
                colour: shaft_colour(o, outcomes),
                points: o.ball.flight.trajectory.iter().map(|(_, p)| (p[0], p[k])).collect(),
            })
            .collect(),
    };
    vec![view("Side view", "height Z (m)", 2), view("Top view", "lateral Y (m)", 1)]
}

/// One panel of labelled curves y(t), as `<stem>.png` and `<stem>.svg` in `dir`: for
/// studies outside the swing (the spin-up benchmark, say). Returns the files written.
pub fn write_time_series(
    dir: &Path,
    stem: &str,
    title: &str,
    y_label: &'static str,
    series: &[(&str, &[(f64, f64)])],
) -> Result<[PathBuf; 2], PlotError> {
    write_curves(dir, stem, title, TIME, y_label, series)
}

/// One panel of labelled curves y(x) with the given axis labels, as `<stem>.png` and
/// `<stem>.svg` in `dir`. Returns the files written.
pub fn write_curves(
    dir: &Path,
    stem: &str,
    title: &str,
    x_label: &'static str,
    y_label: &'static str,
    series: &[(&str, &[(f64, f64)])],
) -> Result<[PathBuf; 2], PlotError> {
    register_embedded_font()?;
    let lines = series
        .iter()
        .zip(PALETTE.iter().cycle())
        .map(|((label, points), colour)| Line {
            label: (*label).to_owned(),
            colour: *colour,
            points: points.to_vec(),
        })
        .collect();
    let panel = Panel { caption: title.to_owned(), x_label, y_label, lines };
    write_figure(dir, stem, title, &[panel])
}

/// The fitting study (`fit.{png,svg}`): the optimised score, clubhead speed and carry of each
/// shaft against the golfer's strength (the factor on every Tm), one line per shaft.
/// `golfers` holds each strength with its outcomes, in the order of the shafts.
pub fn write_fit_plot(
    golfers: &[(f64, Vec<&Outcome>)],
    score_label: &'static str,
    dir: &Path,
) -> Result<[PathBuf; 2], PlotError> {
    register_embedded_font()?;
    let shafts: &[&Outcome] = golfers.first().map_or(&[], |(_, o)| o.as_slice());
    let panel = |caption: &str, y_label: &'static str, value: &dyn Fn(&Outcome) -> f64| Panel {
        caption: caption.to_owned(),
        x_label: "strength (factor on every Tm)",
        y_label,
        lines: shafts
            .iter()
            .map(|&shaft| Line {
                label: shaft.shaft.clone(),
                colour: shaft_colour(shaft, shafts),
                points: {
                    let mut points: Vec<(f64, f64)> = golfers
                        .iter()
                        .filter_map(|(strength, outcomes)| {
                            let o = outcomes.iter().find(|o| o.shaft == shaft.shaft)?;
                            Some((*strength, value(o)))
                        })
                        .collect();
                    // In strength order, whatever order the strengths were given in.
                    points.sort_by(|a, b| a.0.total_cmp(&b.0));
                    points
                },
            })
            .collect(),
    };
    let panels = [
        panel("Optimized objective", score_label, &|o| o.score),
        panel("Clubhead speed at impact", "speed (m/s)", &|o| o.metrics.speed),
        panel("Carry", "carry (m)", &|o| o.ball.flight.carry_m),
    ];
    write_figure(dir, "fit", "Shaft fitting across golfer strengths", &panels)
}

/// Registers the embedded font once per process.
pub(crate) fn register_embedded_font() -> Result<(), PlotError> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        register_font("sans-serif", FontStyle::Normal, epaint_default_fonts::HACK_REGULAR).is_ok()
    });
    if ok { Ok(()) } else { Err(PlotError::Font) }
}

/// Fig. 3 for one shaft: joint angles (deg), clubhead CM velocity components (m/s) and the
/// generator torques (N·m) against time.
fn swing_panels(outcome: &Outcome) -> Result<Vec<Panel>, PlotError> {
    let series = outcome
        .series
        .as_ref()
        .ok_or(PlotError::NoTrajectory { shaft: outcome.simulator.name() })?;
    let joints = outcome.timings.len() / 2;
    let column = |rows: &[Vec<f64>], i: usize, scale: f64| -> Vec<(f64, f64)> {
        series.times.iter().zip(rows).map(|(&t, row)| (t, scale * row[i])).collect()
    };
    let joint_lines = |rows: &[Vec<f64>], scale: f64| -> Vec<Line> {
        (0..joints)
            .map(|i| Line {
                label: outcome.coordinates[i].to_owned(),
                colour: PALETTE[i % PALETTE.len()],
                points: column(rows, i, scale),
            })
            .collect()
    };
    let velocity = ["x", "y", "z"]
        .iter()
        .enumerate()
        .map(|(k, axis)| Line {
            label: format!("V{axis}"),
            colour: PALETTE[k],
            points: series
                .times
                .iter()
                .zip(&series.clubhead)
                .map(|(&t, head)| (t, head.com_velocity[k]))
                .collect(),
        })
        .collect();
    Ok(vec![
        Panel {
            caption: "Joint angles".into(),
            x_label: TIME,
            y_label: "angle (deg)",
            lines: joint_lines(&series.q, 180.0 / std::f64::consts::PI),
        },
        Panel {
            caption: "Clubhead CM velocity".into(),
            x_label: TIME,
            y_label: "velocity (m/s)",
            lines: velocity,
        },
        Panel {
            caption: "Generator torques".into(),
            x_label: TIME,
            y_label: "torque (N m)",
            lines: joint_lines(&series.torques, 1.0),
        },
    ])
}

/// Fig. 4: the torso, shoulder and wrist torques, one line per shaft.
fn overlay_panels(outcomes: &[&Outcome]) -> Result<Vec<Panel>, PlotError> {
    let mut panels = Vec::new();
    for name in ["torso", "shoulder", "wrist"] {
        let mut lines = Vec::new();
        for outcome in outcomes {
            let series = outcome
                .series
                .as_ref()
                .ok_or(PlotError::NoTrajectory { shaft: outcome.simulator.name() })?;
            let Some(i) = outcome.coordinates.iter().position(|c| *c == name) else { continue };
            lines.push(Line {
                label: outcome.shaft.clone(),
                colour: shaft_colour(outcome, outcomes),
                points: series.times.iter().zip(&series.torques).map(|(&t, r)| (t, r[i])).collect(),
            });
        }
        panels.push(Panel {
            caption: format!("{name} torque"),
            x_label: TIME,
            y_label: "torque (N m)",
            lines,
        });
    }
    Ok(panels)
}

/// Renders `panels` to `<stem>.png` and `<stem>.svg` in `dir`, each through a temporary file.
fn write_figure(
    dir: &Path,
    stem: &str,
    title: &str,
    panels: &[Panel],
) -> Result<[PathBuf; 2], PlotError> {
    let png = dir.join(format!("{stem}.png"));
    // The image encoder picks the format from the extension, so the temporary name keeps it.
    let png_tmp = dir.join(format!(".{stem}.tmp{}.png", std::process::id()));
    let draw_error = |path: &Path, e: String| PlotError::Draw { path: path.to_owned(), message: e };
    {
        let root = BitMapBackend::new(&png_tmp, SIZE).into_drawing_area();
        draw(&root, title, panels).map_err(|e| draw_error(&png, e))?;
    }
    rename(&png_tmp, &png)?;

    let svg = dir.join(format!("{stem}.svg"));
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        draw(&root, title, panels).map_err(|e| draw_error(&svg, e))?;
    }
    let svg_tmp = dir.join(format!(".{stem}.tmp{}.svg", std::process::id()));
    std::fs::write(&svg_tmp, text).map_err(|source| PlotError::Io { path: svg.clone(), source })?;
    rename(&svg_tmp, &svg)?;
    Ok([png, svg])
}

fn rename(from: &Path, to: &Path) -> Result<(), PlotError> {
    std::fs::rename(from, to).map_err(|source| {
        let _ = std::fs::remove_file(from);
        PlotError::Io { path: to.to_owned(), source }
    })
}

/// Lines with at most this many points are drawn with a marker at each.
const MARKED_POINTS: usize = 12;

/// Draws the title and the panels stacked vertically, then presents (writes) the image.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    panels: &[Panel],
) -> Result<(), String> {
    let text = |e: DrawingAreaErrorKind<DB::ErrorType>| e.to_string();
    root.fill(&WHITE).map_err(text)?;
    let root = root.titled(title, ("sans-serif", 22)).map_err(text)?;
    for (area, panel) in root.split_evenly((panels.len().max(1), 1)).iter().zip(panels) {
        let points = panel.lines.iter().flat_map(|l| l.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in points {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
        if x0 > x1 {
            (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
        }
        if x1 - x0 <= 0.0 {
            // One abscissa (a single strength): centred.
            (x0, x1) = (x0 - 0.5, x1 + 0.5);
        }
        let pad = if y1 > y0 { 0.05 * (y1 - y0) } else { 1.0 };
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.caption, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(32)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(text)?;
        chart
            .configure_mesh()
            .x_desc(panel.x_label)
            .y_desc(panel.y_label)
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(text)?;
        for line in &panel.lines {
            let colour = line.colour;
            chart
                .draw_series(LineSeries::new(line.points.iter().copied(), colour.stroke_width(2)))
                .map_err(text)?
                .label(line.label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2))
                });
            // A few points (a fit's strengths) are marked, so that one point alone shows.
            if line.points.len() <= MARKED_POINTS {
                let marks = line.points.iter().map(|&p| Circle::new(p, 4, colour.filled()));
                chart.draw_series(marks).map_err(text)?;
            }
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 12))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(text)?;
    }
    root.present().map_err(text)
}
