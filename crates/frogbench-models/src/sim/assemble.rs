//! The rigid bodies and suspension elements of a vehicle configuration (small motions about
//! the nominal position, docs/simulation.md 1).
//!
//! Every body has five coordinates, in this order: lateral `y` (towards the crossing side),
//! vertical `z` (up), roll about `x` (the crossing side up), pitch about `y` (for a wheelset:
//! its spin perturbation, rolling forward positive), yaw about `z` (nose towards the crossing
//! side); the frame `x` forward, `y`, `z` is right-handed. Coordinates a body does not have are
//! held at their initial values. Bodies move forward at the constant train speed.
//!
//! Suspension elements are Kelvin elements in x, y and z between two attachment points that
//! coincide in the nominal position, with a vertical preload: the static force of the stage,
//! so that the nominal position is in equilibrium under gravity and the static wheel loads.

use crate::units::to_kn;
use crate::vehicle::{VehicleData, VehicleModel, GRAVITY};

/// Number of coordinates per body.
pub const NQ: usize = 5;

/// A rigid body (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// What it is ("wheelset 1", "bogie 1", "car body", "frame").
    pub name: String,
    /// Mass, kg.
    pub mass: f64,
    /// Inertias about x (roll), y (pitch or wheelset spin), z (yaw), kg m^2.
    pub inertia: [f64; 3],
    /// Which coordinates move (y, z, roll, pitch, yaw).
    pub free: [bool; NQ],
    /// Position of the centre of gravity along the track relative to the leading wheelset, m.
    pub x: f64,
    /// Height of the centre of gravity above the rail top, m.
    pub height: f64,
    /// Whether this is a wheelset (its pitch coordinate is the spin, and its axleboxes do not
    /// turn with it).
    pub is_wheelset: bool,
}

impl Body {
    /// Mass or inertia of coordinate `k`.
    pub fn inertia_of(&self, k: usize) -> f64 {
        match k {
            0 | 1 => self.mass,
            _ => self.inertia[k - 2],
        }
    }
}

/// A suspension element (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    /// Index of the upper body.
    pub upper: usize,
    /// Index of the lower body.
    pub lower: usize,
    /// Attachment point: along the track relative to the leading wheelset, lateral from the
    /// centre line, height above the rail top, m.
    pub at: [f64; 3],
    /// Stiffness (x, y, z), N/m.
    pub k: [f64; 3],
    /// Damping (x, y, z), N s/m.
    pub c: [f64; 3],
    /// Static vertical force, N (pushes the upper body up and the lower body down).
    pub preload: f64,
}

/// The bodies and elements of a configuration, with the wheelsets' body indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Assembly {
    /// Rigid bodies.
    pub bodies: Vec<Body>,
    /// Suspension elements.
    pub elements: Vec<Element>,
    /// Body index of each wheelset, leading first.
    pub wheelsets: Vec<usize>,
    /// Wheelset positions relative to the leading one, m.
    pub offsets: Vec<f64>,
    /// The car-body mass used (full vehicle: the payload rule of `vehicle`), kg; 0 otherwise.
    pub car_body_mass: f64,
}

/// Why an assembly is impossible.
#[derive(Debug, Clone, PartialEq)]
pub struct AssemblyError(pub String);

/// Builds `model` from `d` for the static wheel load `q` (N) and wheel radius `r0` (m).
pub fn assemble(
    model: VehicleModel,
    d: &VehicleData,
    q: f64,
    r0: f64,
) -> Result<Assembly, AssemblyError> {
    let ws = &d.wheelset;
    let wheelset = |i: usize, x: f64| Body {
        name: format!("wheelset {}", i + 1),
        mass: ws.mass,
        inertia: [ws.roll_inertia, ws.spin_inertia, ws.yaw_inertia],
        free: [true; NQ],
        x,
        height: r0,
        is_wheelset: true,
    };
    let primary_load = q - 0.5 * ws.mass * GRAVITY;
    if primary_load <= 0.0 {
        return Err(AssemblyError(format!(
            "static wheel load {:.1} kN is below half the wheelset weight",
            to_kn(q)
        )));
    }
    let (p, s) = (&d.primary, &d.secondary);
    let h_sec = s.height.unwrap_or(0.8);
    let primary = |upper: usize, lower: usize, x: f64| -> [Element; 2] {
        [1.0, -1.0].map(|side| Element {
            upper,
            lower,
            at: [x, side * p.semi_spacing, r0],
            k: p.stiffness,
            c: p.damping,
            preload: primary_load,
        })
    };
    let secondary = |upper: usize, lower: usize, x: f64, load: f64| -> [Element; 2] {
        [1.0, -1.0].map(|side| Element {
            upper,
            lower,
            at: [x, side * s.semi_spacing, h_sec],
            k: s.stiffness,
            c: s.damping,
            preload: load,
        })
    };
    let bogie = |i: usize, x: f64| Body {
        name: format!("bogie {}", i + 1),
        mass: d.bogie.mass,
        inertia: [
            d.bogie.roll_inertia,
            d.bogie.pitch_inertia,
            d.bogie.yaw_inertia,
        ],
        free: [true; NQ],
        x,
        height: d.bogie.cog_height,
        is_wheelset: false,
    };
    let fixed = |name: &str, mass: f64, x: f64, height: f64, free_z: bool| Body {
        name: name.to_string(),
        mass,
        inertia: [1.0; 3],
        free: [false, free_z, false, false, false],
        x,
        height,
        is_wheelset: false,
    };
    let offsets = model.wheelset_offsets(d);
    let a = d.bogie.semi_wheelbase;
    let mut out = Assembly {
        bodies: Vec::new(),
        elements: Vec::new(),
        wheelsets: (0..offsets.len()).collect(),
        offsets: offsets.clone(),
        car_body_mass: 0.0,
    };
    for (i, &x) in offsets.iter().enumerate() {
        out.bodies.push(wheelset(i, x));
    }
    match model {
        VehicleModel::Wheelset { sprung } => {
            let m = if sprung {
                2.0 * primary_load / GRAVITY
            } else {
                0.0
            };
            out.bodies.push(fixed("frame", m, 0.0, r0, sprung));
            out.elements.extend(primary(1, 0, 0.0));
        }
        VehicleModel::Bogie => {
            let load = 0.5 * (4.0 * q - (d.bogie.mass + 2.0 * ws.mass) * GRAVITY);
            if load <= 0.0 {
                return Err(AssemblyError(format!(
                    "static wheel load {:.1} kN cannot carry the bogie",
                    to_kn(q)
                )));
            }
            out.bodies.push(bogie(0, -a));
            out.bodies
                .push(fixed("car body", 0.0, -a, d.car_body.cog_height, false));
            out.elements.extend(primary(2, 0, 0.0));
            out.elements.extend(primary(2, 1, -2.0 * a));
            out.elements.extend(secondary(3, 2, -a, load));
        }
        VehicleModel::Vehicle => {
            let l = d.car_body.semi_bogie_distance;
            let m_body = 8.0 * q / GRAVITY - 2.0 * d.bogie.mass - 4.0 * ws.mass;
            if m_body <= 0.0 {
                return Err(AssemblyError(format!(
                    "static wheel load {:.1} kN cannot carry the bogies",
                    to_kn(q)
                )));
            }
            out.car_body_mass = m_body;
            let cb = &d.car_body;
            out.bodies.push(bogie(0, -a));
            out.bodies.push(bogie(1, -2.0 * l - a));
            out.bodies.push(Body {
                name: "car body".into(),
                mass: m_body,
                inertia: [cb.roll_inertia, cb.pitch_inertia, cb.yaw_inertia],
                free: [true; NQ],
                x: -l - a,
                height: cb.cog_height,
                is_wheelset: false,
            });
            out.elements.extend(primary(4, 0, 0.0));
            out.elements.extend(primary(4, 1, -2.0 * a));
            out.elements.extend(primary(5, 2, -2.0 * l));
            out.elements.extend(primary(5, 3, -2.0 * l - 2.0 * a));
            let load = 0.25 * m_body * GRAVITY;
            out.elements.extend(secondary(6, 4, -a, load));
            out.elements.extend(secondary(6, 5, -2.0 * l - a, load));
        }
    }
    Ok(out)
}

/// Displacement of the point `at` (absolute, as in [`Element::at`]) of body `b` with
/// coordinates `q` (y, z, roll, pitch, yaw), m (small rotations: `u = t + omega x r`).
#[inline]
pub fn point_motion(b: &Body, q: &[f64], at: &[f64; 3]) -> [f64; 3] {
    let (ax, ay, az) = (at[0] - b.x, at[1], at[2] - b.height);
    let pitch = if b.is_wheelset { 0.0 } else { q[3] };
    [
        pitch * az - q[4] * ay,
        q[0] + q[4] * ax - q[2] * az,
        q[1] + q[2] * ay - pitch * ax,
    ]
}

/// Adds the generalised forces of the force `f` (N) at the point `at` of body `b` to `out`.
#[inline]
pub fn add_point_force(b: &Body, at: &[f64; 3], f: [f64; 3], out: &mut [f64]) {
    let (ax, ay, az) = (at[0] - b.x, at[1], at[2] - b.height);
    out[0] += f[1];
    out[1] += f[2];
    out[2] += ay * f[2] - az * f[1];
    if !b.is_wheelset {
        out[3] += az * f[0] - ax * f[2];
    }
    out[4] += ax * f[1] - ay * f[0];
}
