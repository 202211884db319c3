//! The club flown instead of the model's: a club file (`--club-file`) and the flags that set
//! one figure each. Any of them flies every shaft on the parametric simulator, which takes the
//! length and the clubhead at run time.

use model_spec::{ClubChange, ClubFile, ClubheadSpec, SpecError};
use runtime::command::{Failure, finite, one_line};
use std::path::{Path, PathBuf};

/// The club's flags, shared by `simulate`, `optimize` and `compare`.
#[derive(clap::Args)]
pub struct ClubArgs {
    /// A club file: `{"length_m": …, "clubhead": {…}}`, either part optional (the clubhead as
    /// in a model file). The flags below override its figures.
    #[arg(long)]
    pub club_file: Option<PathBuf>,
    /// The shaft's length, grip to tip (m); its profile is stretched evenly to it.
    #[arg(long, allow_hyphen_values = true)]
    pub length_m: Option<f64>,
    /// The clubhead's mass (kg).
    #[arg(long, allow_hyphen_values = true)]
    pub head_mass_kg: Option<f64>,
    /// The clubhead's centre of mass from the shaft tip along the shaft, toward the toe and
    /// behind the face (m), three values separated by commas.
    #[arg(long, value_delimiter = ',', num_args = 3, allow_hyphen_values = true)]
    pub head_com_m: Option<Vec<f64>>,
    /// The clubhead's principal inertia about its centre of mass along the same axes (kg·m²),
    /// three values separated by commas.
    #[arg(long, value_delimiter = ',', num_args = 3, allow_hyphen_values = true)]
    pub head_inertia_kgm2: Option<Vec<f64>>,
    /// How far the face centre lies in front of the centre of mass (m).
    #[arg(long, allow_hyphen_values = true)]
    pub face_depth_m: Option<f64>,
    /// The face's static loft (degrees).
    #[arg(long, allow_hyphen_values = true)]
    pub loft_deg: Option<f64>,
}

/// Each flag and the club-file path its value takes.
const FLAGS: [(&str, &str); 6] = [
    ("--length-m", "$.length_m"),
    ("--head-mass-kg", "$.clubhead.mass_kg"),
    ("--head-com-m", "$.clubhead.com_m"),
    ("--head-inertia-kgm2", "$.clubhead.principal_inertia_kgm2"),
    ("--face-depth-m", "$.clubhead.face_centre_depth_m"),
    ("--loft-deg", "$.clubhead.static_loft_deg"),
];

impl ClubArgs {
    fn head_flags(&self) -> bool {
        self.head_mass_kg.is_some()
            || self.head_com_m.is_some()
            || self.head_inertia_kgm2.is_some()
            || self.face_depth_m.is_some()
            || self.loft_deg.is_some()
    }

    /// The club these flags fly for `model`: nothing changed when none is given.
    pub fn change(&self, model: &model_spec::Model) -> Result<ClubChange, Failure> {
        let spec_error = |e: SpecError| Failure::Input(one_line(&e.to_string()));
        let (mut raw, mut change) = match &self.club_file {
            Some(path) => model_spec::load_club(path).map_err(spec_error)?,
            None => (ClubFile::default(), ClubChange::default()),
        };
        if self.length_m.is_none() && !self.head_flags() {
            return Ok(change);
        }
        // Checked here, so that the message names the flag.
        let scalars = [
            ("length-m", self.length_m),
            ("head-mass-kg", self.head_mass_kg),
            ("face-depth-m", self.face_depth_m),
            ("loft-deg", self.loft_deg),
        ];
        let triples =
            [("head-com-m", &self.head_com_m), ("head-inertia-kgm2", &self.head_inertia_kgm2)];
        for (name, value) in scalars {
            value.map(|v| finite(name, v)).transpose()?;
        }
        for (name, values) in triples {
            for &v in values.iter().flatten() {
                finite(name, v)?;
            }
        }
        let base = change
            .clubhead
            .clone()
            .or_else(|| model.club.as_ref().map(|c| c.clubhead.clone()))
            .ok_or_else(|| Failure::Input("the model has no club to change".into()))?;
        raw.length_m = self.length_m.or(raw.length_m);
        if self.head_flags() {
            let mut head = raw.clubhead.take().unwrap_or_else(|| spec_of(&base));
            head.mass_kg = self.head_mass_kg.unwrap_or(head.mass_kg);
            head.com_m = triple(&self.head_com_m).unwrap_or(head.com_m);
            head.principal_inertia_kgm2 =
                triple(&self.head_inertia_kgm2).unwrap_or(head.principal_inertia_kgm2);
            head.face_centre_depth_m = self.face_depth_m.unwrap_or(head.face_centre_depth_m);
            head.static_loft_deg = self.loft_deg.unwrap_or(head.static_loft_deg);
            raw.clubhead = Some(head);
        }
        let checked = model_spec::validate_club(&raw, Path::new("the club flags"))
            .map_err(|e| self.flag_error(e))?;
        change.length = checked.length;
        if let Some(flagged) = checked.clubhead {
            // The figures no flag sets stay bit for bit as they were (not through degrees).
            let mut head = base;
            if self.head_mass_kg.is_some() {
                head.mass = flagged.mass;
            }
            if self.head_com_m.is_some() {
                head.com = flagged.com;
            }
            if self.head_inertia_kgm2.is_some() {
                head.principal_inertia = flagged.principal_inertia;
            }
            if self.face_depth_m.is_some() {
                head.face_centre_depth = flagged.face_centre_depth;
            }
            if self.loft_deg.is_some() {
                head.static_loft = flagged.static_loft;
            }
            change.clubhead = Some(head);
        }
        Ok(change)
    }

    /// A flag's value refused by the club file's checks, reported under the flag's name.
    fn flag_error(&self, e: SpecError) -> Failure {
        let SpecError::Invalid { path, message, .. } = &e else {
            return Failure::Input(one_line(&e.to_string()));
        };
        match FLAGS.iter().find(|(_, p)| path.starts_with(p)) {
            Some((flag, _)) => Failure::Input(format!("{flag}: {message}")),
            None => Failure::Input(one_line(&e.to_string())),
        }
    }
}

fn triple(values: &Option<Vec<f64>>) -> Option<[f64; 3]> {
    values.as_ref().map(|v| [v[0], v[1], v[2]])
}

/// A clubhead as a club file writes it.
fn spec_of(h: &model_spec::Clubhead) -> ClubheadSpec {
    ClubheadSpec {
        mass_kg: h.mass,
        com_m: h.com,
        principal_inertia_kgm2: h.principal_inertia,
        face_centre_depth_m: h.face_centre_depth,
        static_loft_deg: h.static_loft.to_degrees(),
        source: None,
    }
}
