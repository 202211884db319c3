//! The objective: the weights of the paper's Eq. 3, the attack and loft bands, the limits.

use super::Validator;
use super::checks::{err, finite, positive, within};
use crate::SpecError;
use crate::file::ObjectiveSpec;
use crate::model::Objective;

impl Validator<'_> {
    pub(super) fn objective(&self, o: &ObjectiveSpec) -> Result<Objective, SpecError> {
        let f = self.file;
        let w = &o.weights;
        let weights = [w.attack, w.path, w.face, w.loft];
        for (name, v) in ["attack", "path", "face", "loft"].iter().zip(weights) {
            let p = format!("$.objective.weights.{name}");
            // Eq. 3's weights are 1 m/s per degree; at 1000 a thousandth of a degree costs
            // 1 m/s already.
            within(f, &p, v, (0.0, 1e3), "", "a weight (m/s per degree; the paper's is 1)")?;
        }
        // The paper has no face-offset term (0); at 1e4 m/s per metre a tenth of a millimetre
        // costs 1 m/s.
        let p = "$.objective.weights.face_offset";
        within(f, p, w.face_offset, (0.0, 1e4), "", "a weight (m/s per metre; the paper's is 0)")?;
        for (name, band) in
            [("attack_band_deg", o.attack_band_deg), ("loft_band_deg", o.loft_band_deg)]
        {
            let p = format!("$.objective.{name}");
            finite(f, &p, &band)?;
            for (k, edge) in band.iter().enumerate() {
                within(f, &format!("{p}[{k}]"), *edge, (-90.0, 90.0), "°", "an angle")?;
            }
            if band[0] > band[1] {
                return Err(err(f, p, "band must be [low, high] with low ≤ high"));
            }
        }
        // A downswing takes a quarter of a second.
        within(f, "$.objective.max_time_s", o.max_time_s, (1e-3, 10.0), "s", "a time limit")?;
        positive(
            f,
            "$.objective.max_tip_deflection_m",
            o.max_tip_deflection_m,
            "deflection limit",
        )?;
        Ok(Objective {
            weights,
            face_offset_weight: w.face_offset,
            attack_band_deg: o.attack_band_deg,
            loft_band_deg: o.loft_band_deg,
            max_time: o.max_time_s,
            max_tip_deflection: o.max_tip_deflection_m,
        })
    }
}
