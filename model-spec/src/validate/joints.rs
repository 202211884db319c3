//! Bodies and the joint tree: mass, frame and inertia of each body; each joint's parent, child
//! and axes; one root at ground, no cycle, the coordinates named from the root outward.

use super::Validator;
use super::checks::{err, name, within};
use super::geometry::{
    cross, dot, perpendicular, position, principal_inertia, rotate_principal, unit,
};
use crate::SpecError;
use crate::file::*;
use crate::model::*;
use std::collections::HashSet;

/// A rigid body's mass (kg): from the spin-up benchmark's 1 mg stand-in for a tip body to
/// ten tonnes.
pub(super) const BODY_MASS_KG: (f64, f64) = (1e-6, 1e4);

/// A joint as its entry says, before the tree is ordered: the parent body (`None` for
/// ground), the child body and the axes.
type Resolved = (Option<usize>, usize, Vec<[f64; 3]>);

/// The joints as their entries say, before the tree is ordered.
struct Links {
    /// Each joint's parent, child and axes, in the file's order.
    resolved: Vec<Resolved>,
    /// Each body's parent joint.
    parent_joint: Vec<Option<usize>>,
    /// The one joint attached to ground.
    root: usize,
}

impl Validator<'_> {
    pub(super) fn body(&self, b: &BodySpec, p: &str) -> Result<Body, SpecError> {
        let f = self.file;
        within(f, &format!("{p}.mass_kg"), b.mass_kg, BODY_MASS_KG, "kg", "a body's mass")?;
        position(f, &format!("{p}.frame.origin_m"), b.frame.origin_m)?;
        let z = unit(f, &format!("{p}.frame.z_axis"), b.frame.z_axis)?;
        let x = unit(f, &format!("{p}.frame.x_axis"), b.frame.x_axis)?;
        perpendicular(f, &format!("{p}.frame.x_axis"), x, z)?;
        let y = cross(z, x);
        position(f, &format!("{p}.com_m"), b.com_m)?;
        principal_inertia(f, &format!("{p}.principal_inertia_kgm2"), b.principal_inertia_kgm2)?;
        let axes = [x, y, z];
        let mut com = b.frame.origin_m;
        for (k, axis) in axes.iter().enumerate() {
            for d in 0..3 {
                com[d] += b.com_m[k] * axis[d];
            }
        }
        Ok(Body {
            name: b.name.clone(),
            mass: b.mass_kg,
            com,
            inertia: rotate_principal(&axes, b.principal_inertia_kgm2),
        })
    }

    pub(super) fn joint_tree(
        &self,
        raw: &ModelFile,
        body_index: &dyn Fn(&str) -> Option<usize>,
    ) -> Result<(Vec<Joint>, Vec<String>), SpecError> {
        let Links { resolved, parent_joint, root } = self.resolve_joints(raw, body_index)?;
        let order = self.root_outward(raw, &resolved, &parent_joint, root)?;
        self.name_coordinates(raw, &resolved, &order)
    }

    /// Each joint's parent, child and axes, checked one by one; one root, every body a child.
    fn resolve_joints(
        &self,
        raw: &ModelFile,
        body_index: &dyn Fn(&str) -> Option<usize>,
    ) -> Result<Links, SpecError> {
        let f = self.file;
        let n = raw.bodies.len();
        let mut joint_names = HashSet::new();
        let mut parent_joint: Vec<Option<usize>> = vec![None; n];
        let mut resolved = Vec::with_capacity(raw.joints.len());
        let mut root: Option<usize> = None;
        for (i, j) in raw.joints.iter().enumerate() {
            let p = format!("$.joints[{i}]");
            name(f, &format!("{p}.name"), &j.name)?;
            if !joint_names.insert(j.name.as_str()) {
                return Err(err(
                    f,
                    format!("{p}.name"),
                    format!("duplicate joint name `{}`", j.name),
                ));
            }
            let child = body_index(&j.child).ok_or_else(|| {
                err(f, format!("{p}.child"), format!("unknown body `{}`", j.child))
            })?;
            let parent = if j.parent == "ground" {
                if let Some(r) = root {
                    return Err(err(
                        f,
                        format!("{p}.parent"),
                        format!(
                            "second root: joint `{}` is already attached to ground; \
                             the joint tree must have exactly one root",
                            raw.joints[r].name
                        ),
                    ));
                }
                root = Some(i);
                None
            } else if j.parent.is_empty() {
                return Err(err(
                    f,
                    format!("{p}.parent"),
                    "missing parent: name a body or `ground`",
                ));
            } else {
                Some(body_index(&j.parent).ok_or_else(|| {
                    err(
                        f,
                        format!("{p}.parent"),
                        format!("unknown parent `{}`: name a body or `ground`", j.parent),
                    )
                })?)
            };
            if parent == Some(child) {
                return Err(err(
                    f,
                    format!("{p}.parent"),
                    "a joint cannot connect a body to itself",
                ));
            }
            if let Some(other) = parent_joint[child] {
                return Err(err(
                    f,
                    format!("{p}.child"),
                    format!(
                        "body `{}` already hangs from joint `{}`: each body has one parent joint",
                        j.child, raw.joints[other].name
                    ),
                ));
            }
            parent_joint[child] = Some(i);
            position(f, &format!("{p}.origin_m"), j.origin_m)?;
            let axes = self.joint_axes(j, &p)?;
            if j.coordinates.len() != axes.len() {
                return Err(err(
                    f,
                    format!("{p}.coordinates"),
                    format!(
                        "a {:?} joint needs {} coordinate name(s), got {}",
                        j.kind,
                        axes.len(),
                        j.coordinates.len()
                    )
                    .to_lowercase(),
                ));
            }
            resolved.push((parent, child, axes));
        }
        let Some(root) = root else {
            return Err(err(
                f,
                "$.joints",
                "no joint is attached to `ground`: the tree needs one root",
            ));
        };
        for (b, pj) in parent_joint.iter().enumerate() {
            if pj.is_none() {
                return Err(err(
                    f,
                    format!("$.bodies[{b}]"),
                    format!("body `{}` is not the child of any joint", raw.bodies[b].name),
                ));
            }
        }
        Ok(Links { resolved, parent_joint, root })
    }

    /// A joint's axes, as many as its kind has degrees of freedom, each of unit length.
    fn joint_axes(&self, j: &JointSpec, p: &str) -> Result<Vec<[f64; 3]>, SpecError> {
        let f = self.file;
        let axes = match j.kind {
            JointKind::Revolute => {
                if j.axes.is_some() {
                    return Err(err(
                        f,
                        format!("{p}.axes"),
                        "a revolute joint takes `axis`, not `axes`",
                    ));
                }
                let a = j.axis.ok_or_else(|| {
                    err(f, format!("{p}.axis"), "missing `axis` of the revolute joint")
                })?;
                vec![unit(f, &format!("{p}.axis"), a)?]
            }
            JointKind::Universal => {
                if j.axis.is_some() {
                    return Err(err(
                        f,
                        format!("{p}.axis"),
                        "a universal joint takes `axes`, not `axis`",
                    ));
                }
                let [a, b] = j.axes.ok_or_else(|| {
                    err(
                        f,
                        format!("{p}.axes"),
                        "missing `axes` (two directions) of the universal joint",
                    )
                })?;
                let a = unit(f, &format!("{p}.axes[0]"), a)?;
                let b = unit(f, &format!("{p}.axes[1]"), b)?;
                if dot(a, b).abs() > 1.0 - 1e-6 {
                    return Err(err(
                        f,
                        format!("{p}.axes[1]"),
                        "the two axes of a universal joint must not be parallel",
                    ));
                }
                vec![a, b]
            }
            JointKind::Fixed => {
                if j.axis.is_some() || j.axes.is_some() {
                    return Err(err(f, format!("{p}.axis"), "a fixed joint has no axis"));
                }
                vec![]
            }
        };
        Ok(axes)
    }

    /// The joints' indices from the root outward; a body never reached lies on a cycle.
    fn root_outward(
        &self,
        raw: &ModelFile,
        resolved: &[Resolved],
        parent_joint: &[Option<usize>],
        root: usize,
    ) -> Result<Vec<usize>, SpecError> {
        let f = self.file;
        let n = raw.bodies.len();
        let mut order = vec![root];
        let mut reached = vec![false; n];
        reached[resolved[root].1] = true;
        let mut k = 0;
        while k < order.len() {
            let body = resolved[order[k]].1;
            for (i, (parent, _, _)) in resolved.iter().enumerate() {
                if *parent == Some(body) {
                    reached[resolved[i].1] = true;
                    order.push(i);
                }
            }
            k += 1;
        }
        if let Some(b) = reached.iter().position(|r| !r) {
            let j = parent_joint[b].unwrap_or(root);
            return Err(err(
                f,
                format!("$.joints[{j}].parent"),
                format!(
                    "joint `{}` closes a cycle: body `{}` cannot be reached from ground",
                    raw.joints[j].name, raw.bodies[b].name
                ),
            ));
        }
        Ok(order)
    }

    /// The joints in `order` with their coordinates, named once each, numbered in that order.
    fn name_coordinates(
        &self,
        raw: &ModelFile,
        resolved: &[Resolved],
        order: &[usize],
    ) -> Result<(Vec<Joint>, Vec<String>), SpecError> {
        let f = self.file;
        let mut coordinates: Vec<String> = Vec::new();
        let mut joints = Vec::with_capacity(order.len());
        for &i in order {
            let (parent, child, axes) = resolved[i].clone();
            let mut indices = Vec::new();
            for (c, name) in raw.joints[i].coordinates.iter().enumerate() {
                self::name(f, &format!("$.joints[{i}].coordinates[{c}]"), name)?;
                if coordinates.contains(name) {
                    return Err(err(
                        f,
                        format!("$.joints[{i}].coordinates[{c}]"),
                        format!("duplicate coordinate name `{name}`"),
                    ));
                }
                indices.push(coordinates.len());
                coordinates.push(name.clone());
            }
            joints.push(Joint {
                name: raw.joints[i].name.clone(),
                parent,
                child,
                origin: raw.joints[i].origin_m,
                axes,
                coordinates: indices,
            });
        }
        Ok((joints, coordinates))
    }
}
