//! `swingsim shaft`: a shaft's spec sheet, the figures shaft makers list, computed from its
//! model on the common rigs (see `runtime::spec_sheet`).

use runtime::command::{Failure, one_line, shaft_path, spec_figures};
use runtime::spec_sheet::BeamProfile;
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

use crate::output::{Output, StagedFile};

/// The flags of `swingsim shaft`.
#[derive(clap::Args)]
pub struct ShaftArgs {
    /// A shipped shaft (green, orange, red, blue), a shaft file (JSON), or a measured bend
    /// profile (CSV: stations from the butt or the tip in m, mm or in; EI and GJ in N·m²,
    /// lbf·in² or kgf·mm²; mass per length, diameters or the section), fitted to the shaft
    /// polynomials by least squares.
    shaft: String,
    /// A bend profile's length below the hands (m).
    #[arg(long, allow_hyphen_values = true)]
    length_m: Option<f64>,
    /// A bend profile's density (kg/m³), unless it has a density column.
    #[arg(long, allow_hyphen_values = true)]
    density_kg_m3: Option<f64>,
    /// A bend profile's tube wall (m), when it gives the mass per length and no section.
    #[arg(long, allow_hyphen_values = true)]
    wall_m: Option<f64>,
    /// The largest relative error of ρA, EI or GJ at a station that a profile's fit may
    /// leave [default: 0.15].
    #[arg(long, allow_hyphen_values = true)]
    max_rel_error: Option<f64>,
    /// Write a bend profile's fitted shaft to this shaft file (its stem is the shaft's name).
    #[arg(long)]
    save: Option<PathBuf>,
    /// Print the figures as one JSON object on stdout instead of the table.
    #[arg(long)]
    json: bool,
    /// Also write the EI and GJ profile plot `<name>_profile.{png,svg}` into this directory.
    #[arg(long)]
    out: Option<PathBuf>,
}

const METRES_PER_INCH: f64 = 0.0254;

pub fn run(args: ShaftArgs) -> Result<(), Failure> {
    let path = shaft_path(&args.shaft)?;
    let (shaft, fit) = if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("csv")) {
        let fitted = fit_profile(&path, &args)?;
        (fitted.shaft, Some(fitted.report))
    } else {
        if args.save.is_some() || args.length_m.is_some() {
            return Err(Failure::Input(
                "--length-m and --save are for a bend profile (a .csv file)".into(),
            ));
        }
        let shaft = model_spec::load_shaft(&path)?;
        (shaft, None)
    };
    let mut figures = spec_figures(&shaft, &path)?;
    if let Some(dir) = &args.out {
        let output = Output::prepare(dir)?;
        plot_profile(&output, &BeamProfile::of(&shaft), &shaft.name)?;
        output.commit()?;
    }
    if let Some(report) = &fit {
        figures["fit"] = fit_figures(report);
    }
    if args.json {
        say!("{figures}");
    } else {
        print_sheet(&figures, &path);
        if let Some(report) = &fit {
            print_fit(report);
        }
    }
    Ok(())
}

/// A bend profile read and fitted (and saved with `--save`), its shaft named after `--save`'s
/// file or the profile's.
fn fit_profile(path: &Path, args: &ShaftArgs) -> Result<model_spec::FittedProfile, Failure> {
    let Some(length_m) = args.length_m else {
        return Err(Failure::Input(format!(
            "{}: a bend profile needs the shaft's length below the hands: give --length-m",
            path.display()
        )));
    };
    let named = args.save.as_deref().unwrap_or(path);
    let name = named.file_stem().and_then(|s| s.to_str()).unwrap_or("profile");
    let mut options = model_spec::ProfileOptions::new(name, length_m);
    options.density_kg_m3 = args.density_kg_m3;
    options.wall_thickness_m = args.wall_m;
    if let Some(bound) = args.max_rel_error {
        options.max_rel_error = bound;
    }
    let fitted = model_spec::load_profile(path, &options)
        .map_err(|e| Failure::Input(one_line(&e.to_string())))?;
    if let Some(save) = &args.save {
        let text = serde_json::to_string_pretty(&fitted.file).expect("a shaft file serialises");
        StagedFile::write(save, &(text + "\n"))?.commit()?;
    }
    Ok(fitted)
}

/// The fit's worst errors, as JSON.
fn fit_figures(r: &model_spec::FitReport) -> Value {
    let error =
        |e: &model_spec::FitError| json!({ "max_rel": e.max_rel, "x_m": e.x_m, "line": e.line });
    json!({
        "stations": r.stations,
        "span_m": [r.span_m.0, r.span_m.1],
        "mass_per_length": error(&r.mass_per_length),
        "bending_stiffness": error(&r.bending_stiffness),
        "torsional_stiffness": error(&r.torsional_stiffness),
        "second_moment": error(&r.second_moment),
        "bound": r.bound,
    })
}

/// The fit's worst errors, one line each.
fn print_fit(r: &model_spec::FitReport) {
    say!(
        "fitted to {} stations from {:.3} m to {:.3} m (bound {:.1} % at any station):",
        r.stations,
        r.span_m.0,
        r.span_m.1,
        100.0 * r.bound
    );
    for (label, e) in [
        ("mass per length", &r.mass_per_length),
        ("EI", &r.bending_stiffness),
        ("GJ", &r.torsional_stiffness),
        ("I", &r.second_moment),
    ] {
        say!("  {label:<16} worst {:.2} % at {:.3} m (line {})", 100.0 * e.max_rel, e.x_m, e.line);
    }
}

fn print_sheet(f: &Value, path: &Path) {
    let v = |k: &str| f[k].as_f64().unwrap_or(f64::NAN);
    let inches = |k: &str| v(k) / METRES_PER_INCH;
    say!("shaft {} ({})", f["name"].as_str().unwrap_or(""), path.display());
    say!("{:<14} {:>9.3} m      ({:.2} in)", "length", v("length_m"), inches("length_m"));
    say!("{:<14} {:>9.1} g", "mass", 1e3 * v("mass_kg"));
    say!(
        "{:<14} {:>9.3} m      from the butt ({:.1} % of the length from the tip)",
        "balance point",
        v("balance_point_from_butt_m"),
        v("balance_point_from_tip_pct")
    );
    for (label, key) in [("EI butt", "ei_butt"), ("EI mid", "ei_mid"), ("EI tip", "ei_tip")] {
        say!(
            "{label:<14} {:>9.1} N m^2  at {:.3} m from the butt",
            v(&format!("{key}_nm2")),
            v(&format!("{key}_station_from_butt_m"))
        );
    }
    say!(
        "{:<14} {:>9.1} cpm    ({:.3} Hz; butt clamped over {} m, {} kg at the tip)",
        "frequency",
        v("frequency_cpm"),
        v("frequency_hz"),
        v("clamp_length_m"),
        v("tip_mass_kg")
    );
    say!(
        "{:<14} {:>9.2} deg    under 1 ft lbf ({:.4} N m) over {:.3} m from the clamp to the tip",
        "torque",
        v("torque_deg"),
        v("torque_test_nm"),
        v("torque_span_m")
    );
    say!(
        "{:<14} {:>9.3} m      from the tip ({:.1} in, {:.1} % of the length; compression test, \
         ends pinned, buckling load {:.0} N)",
        "bend point",
        v("bend_point_from_tip_m"),
        inches("bend_point_from_tip_m"),
        v("bend_point_from_tip_pct"),
        v("buckling_load_n")
    );
}

/// `<name>_profile.{png,svg}`: EI and GJ along the shaft from the butt.
fn plot_profile(output: &Output, profile: &BeamProfile, name: &str) -> Result<(), Failure> {
    let along = |p: &model_spec::Polynomial| -> Vec<(f64, f64)> {
        (0..=200)
            .map(|i| {
                let xi = i as f64 / 200.0;
                (xi * profile.length_m, p.eval(xi))
            })
            .collect()
    };
    let ei = along(&profile.bending_stiffness_nm2);
    let gj = along(&profile.torsional_stiffness_nm2);
    // A file's name may hold any text; the plot's file name keeps only the safe characters.
    let stem: String =
        name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' { c } else { '_' }).collect();
    runtime::plot::write_curves(
        output.staging(),
        &format!("{stem}_profile"),
        &format!("{name}: stiffness along the shaft"),
        "x from the butt (m)",
        "stiffness (N m^2)",
        &[("EI (bending)", &ei), ("GJ (torsion)", &gj)],
    )
    .map_err(|e| Failure::Run(format!("plots: {e}")))?;
    Ok(())
}
