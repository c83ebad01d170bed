//! One contact state of the session's crossing-side wheel: the wheel at a position `x` along
//! the crossing and a lateral shift, pressed down by a given vertical load or approach, with
//! prescribed creepages; every patch with its normal and tangential solution. What
//! `frogbench contact at` reports, and the validation cases of docs/contact.md.

use super::inputs::{contact_inputs, ContactInputs};
use crate::contact::model::ContactModel;
use crate::contact::search::{search, touching_height, SurfaceTable, WheelPlacement};
use crate::contact::wheel_rail::NormalSolution;
use crate::contact::{ContactError, CreepForces, Creepage};
use crate::geometry::BodyKind;
use crate::session::Session;
use frogbench_models::units::to_mm;
use std::path::Path;
use thiserror::Error;

/// How the wheel is pressed onto the rails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Loading {
    /// The summed vertical contact force, N (> 0).
    Load(f64),
    /// The vertical approach of the wheel from first touch, m (> 0).
    Approach(f64),
}

/// One contact state to solve (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactQuery {
    /// Position along the crossing, m from TP.
    pub x: f64,
    /// Lateral shift of the wheelset towards the crossing-side rail, m.
    pub lateral_shift: f64,
    /// Load or approach.
    pub loading: Loading,
    /// The normal model; `None`: the session's `run.numerics.contact_model`.
    pub model: Option<ContactModel>,
    /// Creepages at every patch (Kalker's convention; phi in 1/m).
    pub creepage: Creepage,
    /// Friction coefficient; `None`: the session's `run.friction`.
    pub mu: Option<f64>,
    /// Press the wheel onto this body alone (e.g. the nose without the wing rail); `None`:
    /// every body at `x`.
    pub only: Option<BodyKind>,
}

/// One loaded patch of a contact state (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchState {
    /// The body carrying it.
    pub body: BodyKind,
    /// Lateral position of the deepest point on the rail, m (rail frame).
    pub y_rail: f64,
    /// Position on the wheel profile (S), m.
    pub s_wheel: f64,
    /// Contact angle, rad.
    pub contact_angle: f64,
    /// The normal solution (rolling radius and patch).
    pub normal: NormalSolution,
    /// Creep forces on the wheel, contact frame.
    pub forces: CreepForces,
}

/// A solved contact state (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct ContactState {
    /// The model used.
    pub model: ContactModel,
    /// Height of the wheel's tape-circle point, m (rail frame).
    pub wheel_z: f64,
    /// Vertical approach of the wheel from first touch, m.
    pub approach: f64,
    /// Summed vertical force of the patches, N.
    pub vertical_force: f64,
    /// The loaded patches.
    pub patches: Vec<PatchState>,
}

/// Why a contact state could not be solved.
#[derive(Debug, Error)]
pub enum ContactAtError {
    /// The session's inputs could not be read.
    #[error("{0}")]
    Setup(String),
    /// A query value is outside its range.
    #[error("{name} = {value} {unit}: {why}")]
    Query {
        /// The option or field.
        name: &'static str,
        /// Its value, in the unit named.
        value: f64,
        /// The unit of the value.
        unit: &'static str,
        /// What was expected.
        why: &'static str,
    },
    /// The contact computation refused the state.
    #[error(transparent)]
    Contact(#[from] ContactError),
}

/// Solves the contact state `q` of the session's crossing-side wheel (module docs).
pub fn contact_at(
    s: &Session,
    base: &Path,
    q: &ContactQuery,
) -> Result<ContactState, ContactAtError> {
    let bad = |name, value, unit, why| ContactAtError::Query {
        name,
        value,
        unit,
        why,
    };
    if !q.x.is_finite() {
        return Err(bad("x", q.x, "m", "must be finite"));
    }
    if !(q.lateral_shift.is_finite() && q.lateral_shift.abs() <= 0.05) {
        let why = "must be finite and within 50 mm";
        return Err(bad("lateral shift", q.lateral_shift, "m", why));
    }
    match q.loading {
        Loading::Load(n) if !(n.is_finite() && n > 0.0 && n <= 2e6) => {
            return Err(bad("load", n, "N", "must be positive and at most 2 MN"))
        }
        Loading::Approach(d) if !(d.is_finite() && d > 0.0 && d <= 2e-3) => {
            return Err(bad("approach", d, "m", "must be positive and at most 2 mm"))
        }
        _ => {}
    }
    q.creepage.check()?;
    let ContactInputs {
        mut contact,
        geometry,
        placement,
        ..
    } = contact_inputs(s, base).map_err(|e| ContactAtError::Setup(e.to_string()))?;
    if let Some(m) = q.model {
        contact.model = m;
    }
    if let Some(mu) = q.mu {
        contact.mu = mu;
    }
    let mut bodies = geometry.bodies_at(q.x);
    if let Some(kind) = q.only {
        bodies.retain(|b| b.kind == kind);
        if bodies.is_empty() {
            return Err(ContactAtError::Setup(format!(
                "no {kind:?} body at x = {:.1} mm",
                to_mm(q.x)
            )));
        }
    }
    let tables: Vec<SurfaceTable> = bodies
        .iter()
        .map(|b| SurfaceTable::from_profile(&b.profile, crate::contact::search::DEFAULT_GRID))
        .collect();
    let refs: Vec<&SurfaceTable> = tables.iter().collect();
    let at = WheelPlacement {
        y: placement.y + q.lateral_shift,
        ..placement
    };
    let touch = touching_height(&contact.wheel, at, &refs).ok_or(ContactError::BadKinematics {
        name: "wheel lateral position (no rail under the wheel)",
        value: at.y,
    })?;
    let z = match q.loading {
        Loading::Load(n) => contact.height_for_load(at, &refs, n)?,
        Loading::Approach(d) => touch - d,
    };
    let at = WheelPlacement { z, ..at };
    let mut cands = Vec::new();
    search(&contact.wheel, at, &refs, &contact.search, &mut cands);
    let mut patches = Vec::new();
    let mut vertical = 0.0;
    for c in cands.iter().filter(|c| c.penetration > 0.0) {
        let Some(n) = contact.normal_patch(c, &at, refs[c.body])? else {
            continue;
        };
        let forces =
            n.normal
                .creep_forces(&contact.material, contact.mu, &q.creepage, &contact.fastsim)?;
        vertical += n.normal.load * c.contact_angle.cos();
        patches.push(PatchState {
            body: bodies[c.body].kind,
            y_rail: c.y,
            s_wheel: c.s_wheel,
            contact_angle: c.contact_angle,
            normal: n,
            forces,
        });
    }
    Ok(ContactState {
        model: contact.model,
        wheel_z: z,
        approach: touch - z,
        vertical_force: vertical,
        patches,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn query(loading: Loading, model: ContactModel) -> ContactQuery {
        ContactQuery {
            x: 0.3,
            lateral_shift: 0.0,
            loading,
            model: Some(model),
            creepage: Creepage::default(),
            mu: None,
            only: Some(BodyKind::NoseRail),
        }
    }

    #[test]
    fn the_load_is_carried_and_the_approach_reproduces_it() {
        // The default session's nose alone at 300 mm, 90 kN: the patches carry the load
        // (1e-6), and pressing the wheel down by the approach found gives the same state back.
        let s = Session::default_session();
        for m in ContactModel::ALL {
            let st = contact_at(&s, Path::new("."), &query(Loading::Load(90e3), m)).unwrap();
            assert!((st.vertical_force - 90e3).abs() < 0.1, "{m:?} {st:?}");
            assert!(st.patches.iter().all(|p| p.body == BodyKind::NoseRail));
            let again = contact_at(
                &s,
                Path::new("."),
                &query(Loading::Approach(st.approach), m),
            )
            .unwrap();
            assert!((again.vertical_force - 90e3).abs() < 1.0, "{m:?}");
        }
    }

    #[test]
    fn bad_queries_are_refused_with_the_value() {
        let s = Session::default_session();
        for l in [
            Loading::Load(-1.0),
            Loading::Load(f64::NAN),
            Loading::Approach(0.0),
            Loading::Approach(1.0),
        ] {
            let e = contact_at(&s, Path::new("."), &query(l, ContactModel::Kp)).unwrap_err();
            assert!(matches!(e, ContactAtError::Query { .. }), "{e}");
        }
        let mut q = query(Loading::Load(9e4), ContactModel::Kp);
        q.lateral_shift = 0.2;
        assert!(contact_at(&s, Path::new("."), &q).is_err());
        q.lateral_shift = 0.0;
        q.creepage.xi = f64::INFINITY;
        assert!(contact_at(&s, Path::new("."), &q).is_err());
    }
}
