//! The four variants of problem IV (Paper B 6.1-6.3): which crossing sleepers share a design
//! variable, what each variable sets (rail-pad stiffness or USP bedding modulus) and its bounds.

use crate::optim::DesignVariable;
use std::fmt;
use std::str::FromStr;

/// Lower bound of a rail-pad stiffness, MN/m. ENGINEERING CHOICE: Paper B's Table B-4 (the
/// bounds) is not printed in the thesis; 50 MN/m is a very soft pad, below the "soft" 65 MN/m
/// of Zhai et al. (2004) (docs/parameters.md). Paper B's pads reach their lower bound
/// while the rail deflection, pad compression and rail moment constraints become active; here the
/// rail-deflection limit (Ur) binds before it, near 110 MN/m (see docs/optim.md, "Problem IV").
pub const PAD_STIFFNESS_MIN_MN_PER_M: f64 = 50.0;

/// Upper bound of a rail-pad stiffness, MN/m: the reference turnout's pad (thesis Table 6.2,
/// row "ref": 3032), the stiffest pad considered; every optimum of Paper B is softer.
pub const PAD_STIFFNESS_MAX_MN_PER_M: f64 = 3032.0;

/// Lower bound of a USP bedding modulus, MN/m3: a very soft USP, 0.05 N/mm3 (voestalpine and
/// Getzner product data, EN 16730; docs/parameters.md). ENGINEERING CHOICE (Table
/// B-4 not printed); Paper B's optima, 83-300 MN/m3, lie inside.
pub const USP_MODULUS_MIN_MN_PER_M3: f64 = 50.0;

/// Upper bound of a USP bedding modulus, MN/m3: a very hard USP, 0.40 N/mm3 (same source).
/// The reference turnout has no USP; a USP variable starts here, at the design nearest to it.
pub const USP_MODULUS_MAX_MN_PER_M3: f64 = 400.0;

/// Which elastic property of the crossing sleepers a design variable sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Property {
    /// Rail-pad stiffness, MN/m (damping kept at the case's value).
    PadStiffness,
    /// Under-sleeper-pad bedding modulus, MN/m3 (damping per area
    /// [`crate::track::fe::USP_DAMPING_PER_AREA`], Paper B v03/v04).
    UspModulus,
}

/// One design variable of problem IV: the property it sets on which crossing sleepers.
#[derive(Debug, Clone, PartialEq)]
pub struct Group {
    /// What it sets.
    pub property: Property,
    /// The crossing sleepers it sets, numbered from 1 (`track.fe_sleepers[].sleeper`).
    pub sleepers: Vec<usize>,
    /// The variable (name, bounds in MN/m or MN/m3, unit).
    pub variable: DesignVariable,
}

/// Which elastic properties of the crossing panel are design variables (Paper B 6; thesis 6.2).
///
/// Every variant keeps the damping of pads and USPs fixed: the session's per-sleeper edits
/// (`track.fe_sleepers`) carry stiffness and modulus only, so a damping variable could not be
/// saved with the design (Paper B varies the damping too; see docs/optim.md).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ElasticityVariant {
    /// One pad stiffness for all crossing sleepers, no USP (Paper B v01/v02). CLI name `pads`.
    HomogeneousPads,
    /// One pad stiffness and one USP modulus for all crossing sleepers (Paper B v03/v04, USP
    /// damping fixed at 48 kNs/m3). CLI name `pads-usps`.
    PadsAndUsps,
    /// Pad stiffness and USP modulus per zone: front (sleepers 1-3), middle (4-6, the
    /// transition under the nose) and rear (7 to the end) (Paper B v07-v10; thesis Figure 6.2,
    /// Table 6.2). CLI name `zones`.
    ThreeZones,
    /// Pad stiffness and USP modulus of every crossing sleeper (Paper B v100: 11 x 2 of its
    /// 44 variables; the 22 damping variables are not represented). CLI name `sleepers`.
    PerSleeper,
}

impl ElasticityVariant {
    /// Every variant, in the order of the paper.
    pub const ALL: [ElasticityVariant; 4] = [
        ElasticityVariant::HomogeneousPads,
        ElasticityVariant::PadsAndUsps,
        ElasticityVariant::ThreeZones,
        ElasticityVariant::PerSleeper,
    ];

    /// The CLI name (`pads`, `pads-usps`, `zones`, `sleepers`).
    pub fn name(self) -> &'static str {
        match self {
            ElasticityVariant::HomogeneousPads => "pads",
            ElasticityVariant::PadsAndUsps => "pads-usps",
            ElasticityVariant::ThreeZones => "zones",
            ElasticityVariant::PerSleeper => "sleepers",
        }
    }

    /// The design variables for a crossing panel of `n` sleepers, or why the panel does not
    /// fit the variant (three zones need at least 7 sleepers).
    pub fn groups(self, n: usize) -> Result<Vec<Group>, String> {
        if n == 0 {
            return Err("the FE case has no crossing sleepers ([track.crossing])".into());
        }
        let all: Vec<usize> = (1..=n).collect();
        let g = |property, name: &str, sleepers: Vec<usize>| {
            let variable = match property {
                Property::PadStiffness => DesignVariable::new(
                    name,
                    PAD_STIFFNESS_MIN_MN_PER_M,
                    PAD_STIFFNESS_MAX_MN_PER_M,
                    "MN/m",
                ),
                Property::UspModulus => DesignVariable::new(
                    name,
                    USP_MODULUS_MIN_MN_PER_M3,
                    USP_MODULUS_MAX_MN_PER_M3,
                    "MN/m3",
                ),
            };
            Group {
                property,
                sleepers,
                variable,
            }
        };
        use Property::{PadStiffness as Pad, UspModulus as Usp};
        Ok(match self {
            ElasticityVariant::HomogeneousPads => vec![g(Pad, "kp", all)],
            ElasticityVariant::PadsAndUsps => vec![g(Pad, "kp", all.clone()), g(Usp, "ku", all)],
            ElasticityVariant::ThreeZones => {
                if n < 7 {
                    return Err(format!(
                        "three zones (front 1-3, middle 4-6, rear 7-) need at least 7 crossing \
                         sleepers, the FE case has {n}"
                    ));
                }
                let zones = [("F", 1..=3), ("M", 4..=6), ("R", 7..=n)];
                let mut v: Vec<Group> = zones
                    .iter()
                    .map(|(z, r)| g(Pad, &format!("kp_{z}"), r.clone().collect()))
                    .collect();
                v.extend(
                    zones
                        .iter()
                        .map(|(z, r)| g(Usp, &format!("ku_{z}"), r.clone().collect())),
                );
                v
            }
            ElasticityVariant::PerSleeper => {
                let mut v: Vec<Group> = all
                    .iter()
                    .map(|&j| g(Pad, &format!("kp{j}"), vec![j]))
                    .collect();
                v.extend(all.iter().map(|&j| g(Usp, &format!("ku{j}"), vec![j])));
                v
            }
        })
    }
}

impl fmt::Display for ElasticityVariant {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ElasticityVariant {
    type Err = String;

    /// Parses a CLI name; the error lists the accepted ones.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ElasticityVariant::ALL
            .into_iter()
            .find(|v| v.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown elasticity variant `{s}`: expected pads, pads-usps, zones or sleepers"
                )
            })
    }
}
