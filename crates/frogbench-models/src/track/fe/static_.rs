//! Static response of the track to a vertical point load, with the Winkler-beam values of the
//! equivalent continuous support for comparison.

use super::assemble::Assembly;
use super::factor::SpdFactor;
use super::model::{finite, TrackModel};
use super::FeError;

/// Static response to one point load (downward positive in every output; SI).
#[derive(Debug, Clone, PartialEq)]
pub struct StaticResult {
    /// The load, N (downward).
    pub load: f64,
    /// Where it acts, m.
    pub load_x: f64,
    /// Largest downward rail deflection, m.
    pub max_deflection: f64,
    /// Where, m.
    pub max_deflection_x: f64,
    /// Rail deflection under the load, m.
    pub deflection_under_load: f64,
    /// Largest absolute rail bending moment (at the nodes), N m.
    pub max_moment: f64,
    /// Where, m.
    pub max_moment_x: f64,
    /// Support positions, m.
    pub support_x: Vec<f64>,
    /// Rail-pad forces (compression positive), N, one per support.
    pub support_forces: Vec<f64>,
    /// Rail bending stiffness at the load, N m2.
    pub rail_ei: f64,
    /// Rail mass per length at the load, kg/m.
    pub rail_mass_per_length: f64,
    /// Static stiffness of the support nearest the load (pad, USP and ballast in series), N/m.
    pub support_stiffness: f64,
    /// Sleeper spacing at that support, m.
    pub sleeper_spacing: f64,
    /// Winkler `beta = (k / 4 EI)^(1/4)` with `k = k_s / a`, 1/m.
    pub winkler_beta: f64,
    /// Winkler deflection under the load `P beta / (2 k)`, m.
    pub winkler_deflection: f64,
    /// Winkler moment under the load `P / (4 beta)`, N m.
    pub winkler_moment: f64,
    /// Rail node positions, m.
    pub x: Vec<f64>,
    /// Rail deflection at the nodes (downward positive), m.
    pub deflection: Vec<f64>,
    /// Rail bending moment at the nodes (sagging positive), N m.
    pub moment: Vec<f64>,
}

/// Static response of `model` to a downward point load `load_n` (N) at `x` (m).
pub fn static_response(model: &TrackModel, load_n: f64, x: f64) -> Result<StaticResult, FeError> {
    finite("load_n", load_n)?;
    finite("x", x)?;
    let asm = Assembly::new(model)?;
    let mut fac = SpdFactor::new(&asm.pattern)?;
    fac.factorize(&asm.k)?;
    let u = static_solve(&asm, &mut fac, &[(x, load_n)])
        .ok_or_else(|| FeError::invalid("x", "outside the rail"))?;
    let nn = asm.nodes_x.len();
    let deflection: Vec<f64> = (0..nn).map(|i| -u[asm.w_dof[i]]).collect();
    let moment = node_moments(&asm, &u);
    let imax = argmax(&deflection, |v| v);
    let mmax = argmax(&moment, f64::abs);
    let support_forces: Vec<f64> = asm
        .supports
        .iter()
        .zip(&model.supports)
        .map(|(sd, s)| s.pad.stiffness * (u[sd.sleeper] - u[asm.w_dof[sd.node]]))
        .collect();
    let (d, w) = asm
        .point(x)
        .ok_or_else(|| FeError::invalid("x", "outside the rail"))?;
    let under: f64 = -(0..4).map(|k| w[k] * u[d[k]]).sum::<f64>();
    let sec = model.section_at(x);
    let ei = sec.bending_stiffness();
    let js = model.nearest_support(x).unwrap_or(0);
    let ks = model.supports[js].static_stiffness();
    let a = model.spacing_at(js);
    let k = ks / a;
    let beta = (k / (4.0 * ei)).powf(0.25);
    Ok(StaticResult {
        load: load_n,
        load_x: x,
        max_deflection: deflection[imax],
        max_deflection_x: asm.nodes_x[imax],
        deflection_under_load: under,
        max_moment: moment[mmax].abs(),
        max_moment_x: asm.nodes_x[mmax],
        support_x: model.supports.iter().map(|s| s.x).collect(),
        support_forces,
        rail_ei: ei,
        rail_mass_per_length: sec.mass_per_length(),
        support_stiffness: ks,
        sleeper_spacing: a,
        winkler_beta: beta,
        winkler_deflection: load_n * beta / (2.0 * k),
        winkler_moment: load_n / (4.0 * beta),
        x: asm.nodes_x.clone(),
        deflection,
        moment,
    })
}

/// Static displacements under downward point loads `(x, P)` (m, N) with `fac` holding the
/// factorised stiffness; `None` if a load is off the rail.
pub(crate) fn static_solve(
    asm: &Assembly,
    fac: &mut SpdFactor,
    loads: &[(f64, f64)],
) -> Option<Vec<f64>> {
    let mut rhs = vec![0.0; asm.pattern.n];
    for &(x, p) in loads {
        let (d, w) = asm.point(x)?;
        for k in 0..4 {
            rhs[d[k]] -= p * w[k];
        }
    }
    fac.solve(&mut rhs);
    Some(rhs)
}

/// Rail bending moment at each node (sagging positive), N m: the mean of the two adjacent
/// elements' end moments.
pub(crate) fn node_moments(asm: &Assembly, u: &[f64]) -> Vec<f64> {
    let nn = asm.nodes_x.len();
    let mut sum = vec![0.0; nn];
    let mut cnt = vec![0.0; nn];
    for (e, el) in asm.elements.iter().enumerate() {
        let (m1, m2, _) = el.internal_forces(&asm.element_u(e, u));
        sum[e] += m1;
        sum[e + 1] += m2;
        cnt[e] += 1.0;
        cnt[e + 1] += 1.0;
    }
    sum.iter().zip(&cnt).map(|(s, c)| s / c).collect()
}

fn argmax(v: &[f64], f: impl Fn(f64) -> f64) -> usize {
    (0..v.len())
        .max_by(|&a, &b| f(v[a]).total_cmp(&f(v[b])))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::super::model::{BeamTheory, RailSection};
    use super::super::test_inputs::plain_support;
    use super::*;

    fn uniform(theory: BeamTheory, spacing: f64, ks_scale: f64) -> TrackModel {
        let mut s = plain_support();
        s.pad.stiffness *= ks_scale;
        s.ballast.stiffness *= ks_scale;
        let mut m = TrackModel::uniform(-15.0, 15.0, spacing, RailSection::uic54(), s);
        m.beam = theory;
        m
    }

    #[test]
    fn support_forces_sum_to_the_load() {
        // Static equilibrium: the pad forces carry the whole load (exact up to round-off).
        let m = uniform(BeamTheory::Timoshenko, 0.6, 1.0);
        for x in [0.3, 0.0, 0.17] {
            let r = static_response(&m, 100e3, x).unwrap();
            let sum: f64 = r.support_forces.iter().sum();
            assert!((sum - 100e3).abs() < 1e-3, "{sum}");
        }
    }

    #[test]
    fn winkler_closed_form_for_the_equivalent_continuous_support() {
        // parameters.md: beta = (k/4EI)^(1/4), w0 = P beta/(2k), M0 = P/(4 beta), k = k_s/a,
        // k_s = pad and ballast in series (33.3 MN/m), a = 0.6 m, so beta a = 0.78.
        // Expected discrepancy of discrete vs continuous support at beta a = 0.78 (computed
        // with this model and consistent with the classical result that the continuous
        // approximation holds for beta a < pi/4, Timoshenko 1915 / Esveld 2001): deflection
        // within 2 % both over a sleeper (stiffer) and at mid-span (softer), the mean within
        // 0.5 %; the moment is lowered over a sleeper and raised at mid-span by up to ~ 15 %
        // (the support reaction is a point force), their mean within 3 %.
        let m = uniform(BeamTheory::EulerBernoulli, 0.6, 1.0);
        let over = static_response(&m, 100e3, 0.3).unwrap();
        let mid = static_response(&m, 100e3, 0.0).unwrap();
        let w0 = over.winkler_deflection;
        let m0 = over.winkler_moment;
        assert!((over.winkler_beta * 0.6 - 0.78).abs() < 0.01);
        let dw_over = over.deflection_under_load / w0 - 1.0;
        let dw_mid = mid.deflection_under_load / w0 - 1.0;
        assert!(dw_over < 0.0 && dw_over > -0.02, "over {dw_over}");
        assert!(dw_mid > 0.0 && dw_mid < 0.02, "mid {dw_mid}");
        assert!((0.5 * (dw_over + dw_mid)).abs() < 0.005);
        let dm_over = over.max_moment / m0 - 1.0;
        let dm_mid = mid.max_moment / m0 - 1.0;
        assert!(dm_over < 0.0 && dm_over > -0.15, "over {dm_over}");
        assert!(dm_mid > 0.0 && dm_mid < 0.15, "mid {dm_mid}");
        assert!((0.5 * (dm_over + dm_mid)).abs() < 0.03);
    }

    #[test]
    fn discrete_support_tends_to_winkler_as_spacing_shrinks() {
        // Same k = k_s/a with a = 0.15 m (beta a = 0.19): within 0.1 % (deflection) and 1 %
        // (moment) of Winkler (the discreteness error falls as (beta a)^2 or faster).
        let m = uniform(BeamTheory::EulerBernoulli, 0.15, 0.25);
        let r = static_response(&m, 100e3, 0.075).unwrap();
        let dw = r.deflection_under_load / r.winkler_deflection - 1.0;
        let dm = r.max_moment / r.winkler_moment - 1.0;
        assert!(dw.abs() < 1e-3, "{dw}");
        assert!(dm.abs() < 1e-2, "{dm}");
    }

    #[test]
    fn timoshenko_adds_shear_deflection() {
        // Shear flexibility (kappa G A = 226 MN) adds deflection: Timoshenko deflects more than
        // Euler-Bernoulli, by 0.5-6 % on this track (measured 4.4 %).
        let eb = static_response(&uniform(BeamTheory::EulerBernoulli, 0.6, 1.0), 1e5, 0.3).unwrap();
        let ti = static_response(&uniform(BeamTheory::Timoshenko, 0.6, 1.0), 1e5, 0.3).unwrap();
        let r = ti.deflection_under_load / eb.deflection_under_load - 1.0;
        assert!(r > 0.005 && r < 0.06, "{r}");
    }

    #[test]
    fn mesh_refinement_leaves_static_nodal_values_unchanged() {
        // Hermite / IIE elements are exact at the nodes for nodal loads (no span loads), so
        // halving the element length changes the deflection under a load at a node by < 1e-9.
        let mut a = uniform(BeamTheory::Timoshenko, 0.6, 1.0);
        let r1 = static_response(&a, 1e5, 0.0).unwrap();
        a.element_length = 0.025;
        let r2 = static_response(&a, 1e5, 0.0).unwrap();
        let d = r1.deflection_under_load / r2.deflection_under_load - 1.0;
        assert!(d.abs() < 1e-9, "{d}");
    }

    #[test]
    fn bad_load_position_is_an_error() {
        let m = uniform(BeamTheory::Timoshenko, 0.6, 1.0);
        assert!(static_response(&m, 1e5, 99.0).is_err());
        assert!(static_response(&m, f64::NAN, 0.0).is_err());
    }
}
