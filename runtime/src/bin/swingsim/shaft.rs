//! `swingsim shaft`: a shaft's spec sheet, the figures shaft makers list, computed from its
//! model on the common rigs (see `runtime::spec_sheet`).

use runtime::spec_sheet::{BeamProfile, SpecSheet, SpecSheetError, spec_sheet};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};

use crate::failure::{Failure, one_line};
use crate::output::Output;

/// The flags of `swingsim shaft`.
#[derive(clap::Args)]
pub struct ShaftArgs {
    /// A shipped shaft (green, orange, red, blue) or a shaft file.
    shaft: String,
    /// Print the figures as one JSON object on stdout instead of the table.
    #[arg(long)]
    json: bool,
    /// Also write the EI and GJ profile plot `<name>_profile.{png,svg}` into this directory.
    #[arg(long)]
    out: Option<PathBuf>,
}

/// The shafts shipped in `model-spec/models/shafts`.
const SHIPPED: [&str; 4] = ["green", "orange", "red", "blue"];

const METRES_PER_INCH: f64 = 0.0254;

pub fn run(args: ShaftArgs) -> Result<(), Failure> {
    let path = shaft_path(&args.shaft)?;
    let shaft =
        model_spec::load_shaft(&path).map_err(|e| Failure::Input(one_line(&e.to_string())))?;
    let sheet = spec_sheet(&shaft).map_err(|e| match e {
        SpecSheetError::TooShort { .. } => {
            Failure::Input(format!("{}: $.length_m: {e}", path.display()))
        }
        other => Failure::Input(format!("{}: $.properties: {other}", path.display())),
    })?;
    if let Some(dir) = &args.out {
        let output = Output::prepare(dir)?;
        plot_profile(&output, &BeamProfile::of(&shaft), &shaft.name)?;
        output.commit()?;
    }
    let figures = figures(&shaft.name, &sheet);
    if args.json {
        say!("{figures}");
    } else {
        print_sheet(&figures, &path);
    }
    Ok(())
}

/// A shipped shaft's file for its name, else the argument as a file.
fn shaft_path(arg: &str) -> Result<PathBuf, Failure> {
    if SHIPPED.contains(&arg) {
        let workspace = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
        // Canonical when it can be, so that the table names the file without a detour.
        let workspace = workspace.canonicalize().unwrap_or(workspace);
        return Ok(workspace.join(format!("model-spec/models/shafts/{arg}.json")));
    }
    let path = PathBuf::from(arg);
    if !path.exists() && path.extension().is_none() && path.components().count() == 1 {
        return Err(Failure::Input(format!(
            "`{arg}` is neither a shipped shaft ({}) nor a file",
            SHIPPED.join(", ")
        )));
    }
    Ok(path)
}

/// The figures as the JSON object, SI with the industry's units alongside.
fn figures(name: &str, s: &SpecSheet) -> Value {
    let [butt, mid, tip] = s.ei_nm2;
    let [butt_x, mid_x, tip_x] = s.ei_stations_m;
    let from_tip = s.length_m - s.bend_point.from_butt_m;
    json!({
        "name": name,
        "length_m": s.length_m,
        "mass_kg": s.mass_kg,
        "balance_point_from_butt_m": s.balance_point_m,
        "balance_point_from_tip_pct": 100.0 * (1.0 - s.balance_point_m / s.length_m),
        "ei_butt_nm2": butt,
        "ei_butt_station_from_butt_m": butt_x,
        "ei_mid_nm2": mid,
        "ei_mid_station_from_butt_m": mid_x,
        "ei_tip_nm2": tip,
        "ei_tip_station_from_butt_m": tip_x,
        "clamp_length_m": s.clamp_length_m,
        "tip_mass_kg": s.tip_mass_kg,
        "frequency_hz": s.frequency_hz,
        "frequency_cpm": 60.0 * s.frequency_hz,
        "torque_test_nm": s.torque_test_nm,
        "torque_span_m": s.length_m - s.clamp_length_m,
        "torque_deg": s.twist_rad.to_degrees(),
        "bend_point_from_tip_m": from_tip,
        "bend_point_from_tip_pct": 100.0 * from_tip / s.length_m,
        "buckling_load_n": s.bend_point.critical_load_n,
    })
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
