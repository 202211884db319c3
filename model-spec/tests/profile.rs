//! Measured profiles: the shipped design profiles fit to the shipped shaft files, rig units
//! give the same shaft as SI, and every bad input is located by file, line and column.

use model_spec::{
    FittedProfile, ProfileOptions, Shaft, SpecError, load_profile, load_shaft, parse_profile,
};
use serde_json::Value;
use std::path::{Path, PathBuf};

const SHAFTS: [&str; 4] = ["green", "orange", "red", "blue"];
const LENGTH: f64 = 0.91;
const DENSITY: f64 = 1510.0;

fn shafts_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models/shafts")
}

fn options(name: &str) -> ProfileOptions {
    ProfileOptions { density_kg_m3: Some(DENSITY), ..ProfileOptions::new(name, LENGTH) }
}

/// A shipped profile's rows: x, A, E, G, I, EI, GJ, ρA.
fn design_rows(name: &str) -> Vec<[f64; 8]> {
    let text = std::fs::read_to_string(shafts_dir().join(format!("{name}.csv"))).unwrap();
    text.lines()
        .skip(1)
        .map(|line| {
            let v: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            v.try_into().unwrap()
        })
        .collect()
}

/// ρA, EI and GJ of a shaft at ξ.
fn products(s: &Shaft, xi: f64) -> [f64; 3] {
    let i = s.second_moment.eval(xi);
    [s.density * s.area.eval(xi), s.youngs_modulus.eval(xi) * i, 2.0 * s.shear_modulus.eval(xi) * i]
}

/// A shipped shaft file's stated `max_rel_fit_error` and coefficients of each property.
fn stated(json: &Value, key: &str) -> (f64, Vec<f64>) {
    let p = &json["properties"][key];
    let c = p["coefficients_xi_ascending"].as_array().unwrap();
    (p["max_rel_fit_error"].as_f64().unwrap(), c.iter().map(|c| c.as_f64().unwrap()).collect())
}

/// The shipped profiles read directly and their fits follow the shipped shaft files.
///
/// Both are fits to the same stations, so at a station k, for each product q (ρA, EI, GJ),
/// |q_fit − q_json| ≤ |q_fit − q_k| + |q_k − q_json|. The first term is at most the report's
/// error. For the second, the files state each factor P's error relative to the factor's
/// largest value (their A and I figures are exactly max|P_json − P_k| / max|P_k| over these
/// stations), so at station k the factor is within e_P = stated·max|P|/|P_k| plus the rounding
/// of its coefficients to seven significant digits (at most Σ|c_j|·5e-7 / |P_k|), and a
/// product of two factors within (1 + e_E)(1 + e_I) − 1.
#[test]
fn the_shipped_profiles_fit_as_the_shipped_files() {
    for name in SHAFTS {
        let fitted = load_profile(&shafts_dir().join(format!("{name}.csv")), &options(name))
            .unwrap_or_else(|e| panic!("{e}"));
        let json_path = shafts_dir().join(format!("{name}.json"));
        let shipped = load_shaft(&json_path).unwrap();
        let json: Value =
            serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
        let rows = design_rows(name);
        // Columns of A, E, G, I in the rows.
        let factors = [
            ("area_m2", 1),
            ("youngs_modulus_pa", 2),
            ("shear_modulus_pa", 3),
            ("second_moment_m4", 4),
        ]
        .map(|(key, col)| {
            let (stated, c) = stated(&json, key);
            let largest = rows.iter().map(|r| r[col].abs()).fold(0.0, f64::max);
            let rounding: f64 = c.iter().map(|c| c.abs() * 5e-7).sum();
            move |r: &[f64; 8]| (stated * largest + rounding) / r[col].abs()
        });
        let [e_a, e_e, e_g, e_i] = &factors;
        let r = &fitted.report;
        let mut worst = [0.0f64; 3];
        for row in &rows {
            let xi = row[0] / LENGTH;
            let (mine, theirs) = (products(&fitted.shaft, xi), products(&shipped, xi));
            let measured = [row[7], row[5], row[6]];
            let json_error = [
                e_a(row),
                (1.0 + e_e(row)) * (1.0 + e_i(row)) - 1.0,
                (1.0 + e_g(row)) * (1.0 + e_i(row)) - 1.0,
            ];
            let fit_error = [
                r.mass_per_length.max_rel,
                r.bending_stiffness.max_rel,
                r.torsional_stiffness.max_rel,
            ];
            for q in 0..3 {
                let apart = (mine[q] - theirs[q]).abs() / measured[q];
                let tolerance = fit_error[q] + json_error[q];
                assert!(
                    apart <= tolerance,
                    "{name}: quantity {q} at x = {}: {apart:.4} apart, tolerance {tolerance:.4}",
                    row[0]
                );
                worst[q] = worst[q].max(apart / tolerance);
            }
        }
        println!(
            "{name}: fit errors ρA {:.4} EI {:.4} GJ {:.4}; apart from the JSON at most {:.2} \
             {:.2} {:.2} of the tolerance",
            r.mass_per_length.max_rel,
            r.bending_stiffness.max_rel,
            r.torsional_stiffness.max_rel,
            worst[0],
            worst[1],
            worst[2]
        );
        assert_eq!(r.stations, 41);
        assert!(r.bending_stiffness.max_rel <= r.bound);
    }
}

/// The fitted shaft's file is a shaft file: it reads back as the same shaft.
#[test]
fn the_fitted_file_reads_back() {
    let fitted = load_profile(&shafts_dir().join("red.csv"), &options("red")).unwrap();
    let text = serde_json::to_string_pretty(&fitted.file).unwrap();
    let again = model_spec::parse_shaft(&text, Path::new("red.json")).unwrap();
    assert_eq!(again, fitted.shaft);
    assert_eq!(fitted.shaft.name, "red");
}

/// The outer and inner diameters of the round tube with area A and second moment I:
/// D² − d² = 4A/π and D² + d² = 16I/A.
fn diameters(area: f64, second: f64) -> (f64, f64) {
    let (diff, sum) = (4.0 * area / std::f64::consts::PI, 16.0 * second / area);
    (((sum + diff) / 2.0).sqrt(), ((sum - diff) / 2.0).sqrt())
}

/// The blue profile as a rig writes it: from the butt in SI, or from the tip in inches and
/// lbf·in² (listed tip first, the order such a rig measures in).
fn rig_profile(us: bool) -> String {
    const INCH: f64 = 0.0254;
    const LBF_IN2: f64 = 4.4482216152605 * INCH * INCH;
    let mut rows = design_rows("blue");
    let mut text = if us {
        rows.reverse();
        "from_tip_in,OD (in),ID (in),EI (lbf·in²),GJ (lbf·in²)\n".to_owned()
    } else {
        "from_butt_m,outer_diameter_m,inner_diameter_m,EI_Nm2,GJ_Nm2\n".to_owned()
    };
    for r in rows {
        let (d_out, d_in) = diameters(r[1], r[4]);
        let line = if us {
            let s = (LENGTH - r[0]).max(0.0) / INCH;
            format!("{s},{},{},{},{}\n", d_out / INCH, d_in / INCH, r[5] / LBF_IN2, r[6] / LBF_IN2)
        } else {
            format!("{},{d_out},{d_in},{},{}\n", r[0], r[5], r[6])
        };
        text.push_str(&line);
    }
    text
}

/// Inches and lbf·in² from the tip give the shaft SI from the butt gives. The two tables differ
/// only by the rounding of the unit conversions (a few units in the 16th digit); the fit's
/// weighted Vandermonde matrix has a condition number of order 1e4 here, so the polynomials
/// agree to about 1e-12, and 1e-9 leaves room without hiding a wrong factor (the smallest,
/// an inch for a metre, is 2.5e-2).
#[test]
fn rig_units_from_the_tip_give_the_si_shaft() {
    let si =
        parse_profile(&rig_profile(false), Path::new("blue_si.csv"), &options("blue")).unwrap();
    let us = parse_profile(&rig_profile(true), Path::new("blue_us.csv"), &options("blue")).unwrap();
    for k in 0..=100 {
        let xi = k as f64 / 100.0;
        let (a, b) = (&si.shaft, &us.shaft);
        for (p, q) in [
            (&a.area, &b.area),
            (&a.youngs_modulus, &b.youngs_modulus),
            (&a.shear_modulus, &b.shear_modulus),
            (&a.second_moment, &b.second_moment),
        ] {
            let (u, v) = (p.eval(xi), q.eval(xi));
            assert!((u - v).abs() <= 1e-9 * u.abs(), "ξ = {xi}: {u} against {v}");
        }
    }
    // The diameters describe the shipped sections exactly, so the fit is the direct one's.
    let direct = load_profile(&shafts_dir().join("blue.csv"), &options("blue")).unwrap();
    let (d, s) = (&direct.report, &si.report);
    assert!((d.bending_stiffness.max_rel - s.bending_stiffness.max_rel).abs() < 1e-6);
}

/// With only the mass per length, the wall sets I; ρA does not depend on it, and EI and GJ,
/// fitted through I, follow the stations about as well whatever the wall.
#[test]
fn mass_per_length_with_a_wall_thickness() {
    let rows = design_rows("green");
    let mut text = "x_m,mass_per_length_kg_m,EI_Nm2,GJ_Nm2\n".to_owned();
    for r in &rows {
        text.push_str(&format!("{},{},{},{}\n", r[0], r[7], r[5], r[6]));
    }
    let fit = |wall: f64| {
        let o = ProfileOptions { wall_thickness_m: Some(wall), ..options("green") };
        parse_profile(&text, Path::new("green_mass.csv"), &o).unwrap_or_else(|e| panic!("{e}"))
    };
    let (thin, thick): (FittedProfile, FittedProfile) = (fit(0.8e-3), fit(1.2e-3));
    let direct = load_profile(&shafts_dir().join("green.csv"), &options("green")).unwrap();
    assert_eq!(thin.shaft.area, thick.shaft.area);
    for f in [&thin, &thick] {
        let r = &f.report;
        // The direct fit's EI error is the tube's kink at the tip reinforcement (4 %); a
        // different I through the same kink moves it by at most a fifth of that.
        assert!(
            r.bending_stiffness.max_rel < 1.2 * direct.report.bending_stiffness.max_rel,
            "{r:?}"
        );
        assert!(r.torsional_stiffness.max_rel < 1.2 * direct.report.torsional_stiffness.max_rel);
    }
    // The thicker wall of the same area has a smaller diameter, hence a smaller I.
    assert!(thick.shaft.second_moment.eval(0.5) < thin.shaft.second_moment.eval(0.5));
}

/// The blue profile from the butt in SI, with `edit` applied to its lines (0: the header).
fn reject(edit: impl FnOnce(&mut Vec<String>)) -> SpecError {
    reject_with(edit, &options("blue"))
}

fn reject_with(edit: impl FnOnce(&mut Vec<String>), options: &ProfileOptions) -> SpecError {
    let mut lines: Vec<String> = rig_profile(false).lines().map(str::to_owned).collect();
    edit(&mut lines);
    parse_profile(&lines.join("\n"), Path::new("bent.csv"), options)
        .expect_err("the edit must be rejected")
}

/// The error is a profile error at `line` and `column`, names the file and says `words`.
#[track_caller]
fn assert_located(e: &SpecError, line: usize, column: &str, words: &str) {
    let text = e.to_string();
    match e {
        SpecError::Profile { line: l, column: c, .. } => {
            assert_eq!((*l, c.as_str()), (line, column), "{text}")
        }
        other => panic!("expected a profile error, got {other}"),
    }
    assert!(text.starts_with("bent.csv: "), "names the file: {text}");
    assert!(text.contains(&format!("line {line}, column {column}")), "locates it: {text}");
    assert!(text.contains(words), "says what is wrong ({words}): {text}");
}

/// Replaces cell `column` of line `line`.
fn set(lines: &mut [String], line: usize, column: usize, value: &str) {
    let mut cells: Vec<String> = lines[line].split(',').map(str::to_owned).collect();
    cells[column] = value.to_owned();
    lines[line] = cells.join(",");
}

#[test]
fn a_missing_stiffness_is_located_at_the_header() {
    let e = reject(|l| {
        for line in l.iter_mut() {
            let cut = line.rfind(',').unwrap();
            line.truncate(cut);
        }
    });
    assert_located(&e, 1, "GJ", "no GJ");
}

#[test]
fn a_missing_station_column_is_located() {
    let e = reject(|l| set(l, 0, 0, "station"));
    assert_located(&e, 1, "station", "unknown column");
}

#[test]
fn unsorted_and_duplicate_stations_are_located() {
    let e = reject(|l| l.swap(5, 6));
    assert_located(&e, 7, "from_butt_m", "stations must increase");
    let e = reject(|l| {
        let first = l[5].split(',').next().unwrap().to_owned();
        set(l, 6, 0, &first);
    });
    assert_located(&e, 7, "from_butt_m", "duplicate station: line 6");
}

#[test]
fn a_zero_or_negative_stiffness_is_located() {
    let e = reject(|l| set(l, 10, 3, "0"));
    assert_located(&e, 11, "EI_Nm2", "must be positive");
    let e = reject(|l| set(l, 12, 4, "-5.1"));
    assert_located(&e, 13, "GJ_Nm2", "must be positive");
}

#[test]
fn an_unknown_unit_is_located() {
    let e = reject(|l| set(l, 0, 3, "EI_psi"));
    assert_located(&e, 1, "EI_psi", "unknown unit `psi`");
    let e = reject(|l| set(l, 0, 3, "EI"));
    assert_located(&e, 1, "EI", "no unit");
}

#[test]
fn a_station_beyond_the_length_is_located() {
    let e = reject(|l| set(l, 41, 0, "0.95"));
    assert_located(&e, 42, "from_butt_m", "beyond the shaft's length");
}

#[test]
fn a_non_numeric_or_missing_cell_is_located() {
    let e = reject(|l| set(l, 20, 4, "n/a"));
    assert_located(&e, 21, "GJ_Nm2", "`n/a` is not a finite number");
    let e = reject(|l| set(l, 20, 2, "inf"));
    assert_located(&e, 21, "inner_diameter_m", "not a finite number");
    let e = reject(|l| {
        let cut = l[8].rfind(',').unwrap();
        l[8].truncate(cut);
    });
    assert_located(&e, 9, "GJ_Nm2", "4 cells, but the header names 5 columns");
}

#[test]
fn a_torque_column_is_refused_with_the_reason() {
    let e = reject(|l| set(l, 0, 4, "torque_deg"));
    assert_located(&e, 1, "torque_deg", "gives no GJ at a station");
}

#[test]
fn a_section_needs_its_geometry() {
    let e = reject(|l| {
        for line in l.iter_mut() {
            let cells: Vec<&str> = line.split(',').collect();
            *line = [cells[0], cells[1], cells[3], cells[4]].join(",");
        }
    });
    assert_located(&e, 1, "outer_diameter_m", "needs its partner column");
    let e = reject(|l| set(l, 30, 2, "0.02"));
    assert_located(&e, 31, "inner_diameter_m", "not below the outer");
}

#[test]
fn the_density_is_needed_once() {
    let e = reject_with(|_| {}, &ProfileOptions::new("blue", LENGTH));
    assert_located(&e, 1, "density_kg_m3", "no density");
}

/// One misread station (EI doubled) is more than a polynomial may miss: refused there.
#[test]
fn a_fit_beyond_the_bound_is_refused_at_its_station() {
    let e = reject(|l| {
        let ei: f64 = l[15].split(',').nth(3).unwrap().parse().unwrap();
        set(l, 15, 3, &(2.0 * ei).to_string());
    });
    assert_located(&e, 16, "EI_Nm2", "the degree-6 fit misses EI by");
    // The shipped blue profile fits within the default bound, not within a tighter one.
    let tight = ProfileOptions { max_rel_error: 0.05, ..options("blue") };
    let e = reject_with(|_| {}, &tight);
    assert_located(&e, 29, "EI_Nm2", "more than the 5.0 % allowed");
}

/// Too few stations leave no error to judge a fit by.
#[test]
fn too_few_stations_are_refused() {
    let e = reject(|l| l.truncate(8));
    assert_located(&e, 1, "from_butt_m", "7 stations");
}

/// A modulus beside its stiffness must agree with it through the second moment.
#[test]
fn a_modulus_that_contradicts_its_stiffness_is_located() {
    let text = std::fs::read_to_string(shafts_dir().join("green.csv")).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    set(&mut lines, 9, 2, "1.0e11");
    let e = parse_profile(&lines.join("\n"), Path::new("bent.csv"), &options("green"))
        .expect_err("E × I no longer gives EI");
    assert_located(&e, 10, "youngs_modulus_pa", "but column `EI_Nm2` says");
}

/// A wall too thick for the mass per length would make the tube solid.
#[test]
fn a_wall_too_thick_for_the_mass_is_located() {
    let rows = design_rows("green");
    let mut text = "x_m,mass_per_length_kg_m,EI_Nm2,GJ_Nm2\n".to_owned();
    for r in &rows {
        text.push_str(&format!("{},{},{},{}\n", r[0], r[7], r[5], r[6]));
    }
    let o = ProfileOptions { wall_thickness_m: Some(5e-3), ..options("green") };
    let e = parse_profile(&text, Path::new("bent.csv"), &o).expect_err("a 5 mm wall");
    assert_located(&e, 2, "mass_per_length_kg_m", "would be solid");
    let e =
        parse_profile(&text, Path::new("bent.csv"), &options("green")).expect_err("no wall given");
    assert_located(&e, 1, "mass_per_length_kg_m", "ProfileOptions::wall_thickness_m");
}
