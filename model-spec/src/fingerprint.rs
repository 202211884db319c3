//! The fingerprint of a model's mechanics: what a generated simulator compiles in, hashed
//! from a serialisation of its own, so that the value depends on the data only, not on how
//! the Rust types spell or print them.

use crate::{Body, Clubhead, Joint, Model, Shaft};
use serde::Serialize;
use shaft_invariants::ShaftProperties;

/// What every simulator compiles in, in a fixed order with fixed names: changing either
/// changes every fingerprint, and the simulators must be generated again.
#[derive(Serialize)]
struct Mechanics<'m> {
    gravity: [f64; 3],
    bodies: Vec<BodyMechanics<'m>>,
    joints: Vec<JointMechanics<'m>>,
    coordinates: &'m [String],
    club: Option<ClubMechanics>,
}

#[derive(Serialize)]
struct BodyMechanics<'m> {
    name: &'m str,
    mass: f64,
    com: [f64; 3],
    inertia: [[f64; 3]; 3],
}

#[derive(Serialize)]
struct JointMechanics<'m> {
    name: &'m str,
    parent: Option<usize>,
    child: usize,
    origin: [f64; 3],
    axes: &'m [[f64; 3]],
    coordinates: &'m [usize],
}

#[derive(Serialize)]
struct ClubMechanics {
    held_by: usize,
    grip: [f64; 3],
    shaft_axis: [f64; 3],
    toe_axis: [f64; 3],
    #[serde(skip_serializing_if = "Option::is_none")]
    clubhead: Option<ClubheadMechanics>,
}

#[derive(Serialize)]
struct ClubheadMechanics {
    mass: f64,
    com: [f64; 3],
    principal_inertia: [f64; 3],
    face_centre_depth: f64,
    static_loft: f64,
}

impl<'m> BodyMechanics<'m> {
    fn of(b: &'m Body) -> Self {
        BodyMechanics { name: &b.name, mass: b.mass, com: b.com, inertia: b.inertia }
    }
}

impl<'m> JointMechanics<'m> {
    fn of(j: &'m Joint) -> Self {
        JointMechanics {
            name: &j.name,
            parent: j.parent,
            child: j.child,
            origin: j.origin,
            axes: &j.axes,
            coordinates: &j.coordinates,
        }
    }
}

impl ClubheadMechanics {
    fn of(h: &Clubhead) -> Self {
        ClubheadMechanics {
            mass: h.mass,
            com: h.com,
            principal_inertia: h.principal_inertia,
            face_centre_depth: h.face_centre_depth,
            static_loft: h.static_loft,
        }
    }
}

impl Model {
    /// A fingerprint of what every generated simulator compiles in from this model: gravity,
    /// bodies, joints, coordinates, and the club's holder, grip, axes and clubhead. Not the
    /// shaft, which each simulator chooses for itself, nor its basis and foreshortening switch,
    /// which only the flexible ones compile in (they report them and a swing checks them),
    /// nor what is read at run time (generators, objective, initial state, ball). A simulator
    /// carries the fingerprint of the model it was generated from, so that a model edited
    /// since is refused instead of flown with the old equations.
    ///
    /// FNV-1a (64 bit) of the data as JSON, fields in a fixed order, every float written
    /// exactly (the shortest text that reads back to it).
    pub fn mechanics_fingerprint(&self) -> u64 {
        self.fingerprint(true)
    }

    /// As [`mechanics_fingerprint`](Self::mechanics_fingerprint) without the clubhead: what a
    /// parametric simulator compiles in, which takes the clubhead at run time as it takes the
    /// shaft.
    pub fn fingerprint_without_clubhead(&self) -> u64 {
        self.fingerprint(false)
    }

    fn fingerprint(&self, with_clubhead: bool) -> u64 {
        let mechanics = Mechanics {
            gravity: self.gravity,
            bodies: self.bodies.iter().map(BodyMechanics::of).collect(),
            joints: self.joints.iter().map(JointMechanics::of).collect(),
            coordinates: &self.coordinates,
            club: self.club.as_ref().map(|c| ClubMechanics {
                held_by: c.held_by,
                grip: c.grip,
                shaft_axis: c.shaft_axis,
                toe_axis: c.toe_axis,
                clubhead: with_clubhead.then(|| ClubheadMechanics::of(&c.clubhead)),
            }),
        };
        fnv1a(&mechanics)
    }
}

/// What a simulator with a folded-in shaft compiles in from its shaft file
/// ([`Shaft::properties`]), in a fixed order with fixed names.
#[derive(Serialize)]
struct ShaftData<'s> {
    length: f64,
    density: f64,
    area: &'s [f64],
    youngs_modulus: &'s [f64],
    shear_modulus: &'s [f64],
    second_moment: &'s [f64],
    damping: f64,
}

impl Shaft {
    /// A fingerprint of what a simulator folds in from this shaft: its length, density,
    /// property polynomials and damping (not its name or notes). A simulator carries the
    /// fingerprint of the shaft file it was generated from, so that a shaft edited since is
    /// refused instead of flown as it was. FNV-1a of the data as JSON, as
    /// [`Model::mechanics_fingerprint`].
    pub fn fingerprint(&self) -> u64 {
        // Taken apart whole, so that what the invariants take and what is hashed cannot differ.
        let ShaftProperties {
            length,
            density,
            area,
            youngs_modulus,
            shear_modulus,
            second_moment,
            damping,
        } = self.properties();
        fnv1a(&ShaftData {
            length,
            density,
            area,
            youngs_modulus,
            shear_modulus,
            second_moment,
            damping,
        })
    }
}

/// FNV-1a (64 bit) of `data` as JSON, every float written exactly.
fn fnv1a(data: &impl Serialize) -> u64 {
    let text = serde_json::to_string(data).expect("plain data serialises");
    text.bytes().fold(0xcbf2_9ce4_8422_2325, |hash: u64, byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0100_0000_01b3)
    })
}
