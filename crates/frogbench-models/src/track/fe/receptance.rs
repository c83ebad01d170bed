//! Track receptance: the rail's vertical displacement per unit harmonic force at the same
//! point, `alpha(f) = b' (K - w^2 M + i w C)^-1 b` (m/N), from the complex dynamic stiffness
//! factorised with faer's sparse LU (the symbolic analysis done once for all frequencies).

use super::assemble::Assembly;
use super::beam::pinned_pinned_frequency;
use super::model::{finite, TrackModel};
use super::FeError;
use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{c64, Conj, MatMut};
use serde::Serialize;

/// Receptance at one point.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReceptanceCurve {
    /// Point, m.
    pub x_m: f64,
    /// |alpha|, m/N, one per frequency.
    pub magnitude_m_per_n: Vec<f64>,
    /// Phase of alpha, degrees (0: in phase with the force, downward displacement for a
    /// downward force).
    pub phase_deg: Vec<f64>,
}

/// Receptances of a track and the resonances read from them.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReceptanceResult {
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The requested points.
    pub points: Vec<ReceptanceCurve>,
    /// Above the support nearest the first requested point (or the rail's middle).
    pub above_sleeper: ReceptanceCurve,
    /// Mid-span between that support and the next one.
    pub mid_span: ReceptanceCurve,
    /// Pinned-pinned frequency found from the curves: the largest mid-span / above-sleeper
    /// ratio (interpolated), Hz; `None` when it lies at the end of the sweep.
    pub pinned_pinned_hz: Option<f64>,
    /// Closed form of the model's beam theory for the local span and section, Hz.
    pub pinned_pinned_closed_form_hz: f64,
    /// Track resonance: the lowest local maximum of the above-sleeper receptance that reaches
    /// half the curve's largest value, Hz (interpolated); `None` if none inside the sweep.
    pub track_resonance_hz: Option<f64>,
}

/// Receptances of `model` at `freqs_hz` (Hz, > 0) at the points `points_x_m` (m).
pub fn receptance(
    model: &TrackModel,
    freqs_hz: &[f64],
    points_x_m: &[f64],
) -> Result<ReceptanceResult, FeError> {
    if freqs_hz.is_empty() {
        return Err(FeError::invalid("frequencies_hz", "no frequencies"));
    }
    for (i, &f) in freqs_hz.iter().enumerate() {
        super::model::positive(&format!("frequencies_hz[{i}]"), f)?;
    }
    for (i, &x) in points_x_m.iter().enumerate() {
        finite(&format!("points_x_m[{i}]"), x)?;
    }
    let asm = Assembly::new(model)?;
    let centre = points_x_m
        .first()
        .copied()
        .unwrap_or(0.5 * (model.x_start + model.x_end));
    let js = model.nearest_support(centre).unwrap_or(0);
    let jn = if js + 1 < model.supports.len() {
        js + 1
    } else {
        js.saturating_sub(1)
    };
    let xs = model.supports[js].x;
    let xm = 0.5 * (xs + model.supports[jn].x);
    let mut all: Vec<f64> = points_x_m.to_vec();
    all.push(xs);
    all.push(xm);
    let pts = all
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            asm.point(x)
                .ok_or_else(|| FeError::invalid(format!("points_x_m[{i}]"), "outside the rail"))
        })
        .collect::<Result<Vec<_>, _>>()?;
    // Full (both triangles) pattern for LU.
    let (col_ptr, row_idx, map) = full_pattern(&asm);
    let n = asm.pattern.n;
    let sym = SymbolicSparseColMatRef::new_checked(n, n, &col_ptr, None, &row_idx);
    let symbolic =
        SymbolicLu::try_new(sym).map_err(|e| FeError::Solver(format!("symbolic LU: {e:?}")))?;
    let np = all.len();
    let mut mag = vec![vec![0.0; freqs_hz.len()]; np];
    let mut ph = vec![vec![0.0; freqs_hz.len()]; np];
    let mut vals = vec![c64::new(0.0, 0.0); row_idx.len()];
    let mut rhs = vec![c64::new(0.0, 0.0); n * np];
    for (fi, &f) in freqs_hz.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        for (v, &q) in vals.iter_mut().zip(&map) {
            *v = c64::new(asm.k[q] - w * w * asm.m[q], w * asm.c[q]);
        }
        let a = SparseColMatRef::new(sym, &vals);
        let lu = Lu::try_new_with_symbolic(symbolic.clone(), a)
            .map_err(|e| FeError::Solver(format!("LU at {f} Hz: {e:?}")))?;
        rhs.iter_mut().for_each(|v| *v = c64::new(0.0, 0.0));
        for (p, (d, wts)) in pts.iter().enumerate() {
            for k in 0..4 {
                rhs[p * n + d[k]] += c64::new(wts[k], 0.0);
            }
        }
        lu.solve_in_place_with_conj(
            Conj::No,
            MatMut::from_column_major_slice_mut(&mut rhs, n, np),
        );
        for (p, (d, wts)) in pts.iter().enumerate() {
            let mut z = c64::new(0.0, 0.0);
            for k in 0..4 {
                z += rhs[p * n + d[k]] * wts[k];
            }
            mag[p][fi] = z.norm();
            ph[p][fi] = z.arg().to_degrees();
        }
    }
    let curve = |p: usize| ReceptanceCurve {
        x_m: all[p],
        magnitude_m_per_n: mag[p].clone(),
        phase_deg: ph[p].clone(),
    };
    let above = curve(np - 2);
    let mid = curve(np - 1);
    let ratio: Vec<f64> = mid
        .magnitude_m_per_n
        .iter()
        .zip(&above.magnitude_m_per_n)
        .map(|(m, a)| (m / a).ln())
        .collect();
    let ipp = argmax(&ratio);
    let pinned_pinned_hz = interior_peak(freqs_hz, &ratio, ipp);
    let peak = above.magnitude_m_per_n.iter().cloned().fold(0.0, f64::max);
    let a = &above.magnitude_m_per_n;
    let track_resonance_hz = (1..a.len().saturating_sub(1))
        .find(|&i| a[i] >= a[i - 1] && a[i] > a[i + 1] && a[i] >= 0.5 * peak)
        .and_then(|i| interior_peak(freqs_hz, a, i));
    Ok(ReceptanceResult {
        frequencies_hz: freqs_hz.to_vec(),
        points: (0..points_x_m.len()).map(curve).collect(),
        pinned_pinned_closed_form_hz: pinned_pinned_frequency(
            model.section_at(xm),
            (model.supports[jn].x - xs).abs(),
            model.beam,
        ),
        above_sleeper: above,
        mid_span: mid,
        pinned_pinned_hz,
        track_resonance_hz,
    })
}

/// Both-triangle CSC pattern of the assembly and, per entry, its index in the upper values.
fn full_pattern(asm: &Assembly) -> (Vec<usize>, Vec<usize>, Vec<usize>) {
    let p = &asm.pattern;
    let mut cols: Vec<Vec<(usize, usize)>> = vec![Vec::new(); p.n];
    for j in 0..p.n {
        for q in p.col_ptr[j]..p.col_ptr[j + 1] {
            let i = p.row_idx[q];
            cols[j].push((i, q));
            if i != j {
                cols[i].push((j, q));
            }
        }
    }
    let (mut cp, mut ri, mut map) = (vec![0], Vec::new(), Vec::new());
    for mut c in cols {
        c.sort_by_key(|e| e.0);
        for (i, q) in c {
            ri.push(i);
            map.push(q);
        }
        cp.push(ri.len());
    }
    (cp, ri, map)
}

fn argmax(v: &[f64]) -> usize {
    (0..v.len())
        .max_by(|&a, &b| v[a].total_cmp(&v[b]))
        .unwrap_or(0)
}

/// Parabolic refinement of a maximum at interior index `i` of `y(f)`; `None` at the ends.
fn interior_peak(f: &[f64], y: &[f64], i: usize) -> Option<f64> {
    if i == 0 || i + 1 >= y.len() {
        return None;
    }
    let (x0, x1, x2) = (f[i - 1], f[i], f[i + 1]);
    let (y0, y1, y2) = (y[i - 1], y[i], y[i + 1]);
    let d = (x0 - x1) * (x0 - x2) * (x1 - x2);
    let a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / d;
    let b = (x2 * x2 * (y0 - y1) + x1 * x1 * (y2 - y0) + x0 * x0 * (y1 - y2)) / d;
    if a < 0.0 {
        Some((-b / (2.0 * a)).clamp(x0, x2))
    } else {
        Some(x1)
    }
}

#[cfg(test)]
mod tests {
    use super::super::model::{BeamTheory, RailSection};
    use super::super::test_inputs::plain_support;
    use super::*;

    fn track(theory: BeamTheory) -> TrackModel {
        let mut m = TrackModel::uniform(-15.0, 15.0, 0.6, RailSection::uic54(), plain_support());
        m.beam = theory;
        m
    }

    #[test]
    fn static_limit_matches_static_response() {
        // At 0.1 Hz the receptance equals the static deflection per unit load (to 1e-4).
        let m = track(BeamTheory::Timoshenko);
        let r = receptance(&m, &[0.1], &[0.3]).unwrap();
        let s = super::super::static_response(&m, 1.0, 0.3).unwrap();
        let stat = s.deflection_under_load;
        assert!((r.points[0].magnitude_m_per_n[0] / stat - 1.0).abs() < 1e-4);
    }

    #[test]
    fn pinned_pinned_frequency_from_the_curves() {
        // The rail's pinned-pinned mode has nodes at the supports: the mid-span peak and the
        // above-sleeper antiresonance sit at the simply supported span's first frequency
        // (parameters.md closed form for Euler-Bernoulli; Timoshenko frequency equation).
        // Tolerance 1.5 %: mesh (6 elements per span) and the finite, damped supports.
        for theory in [BeamTheory::EulerBernoulli, BeamTheory::Timoshenko] {
            let m = track(theory);
            let f0 = pinned_pinned_frequency(&RailSection::uic54(), 0.6, theory);
            let freqs: Vec<f64> = (0..=120).map(|i| f0 * (0.85 + 0.0025 * i as f64)).collect();
            let r = receptance(&m, &freqs, &[]).unwrap();
            let fp = r.pinned_pinned_hz.unwrap();
            assert!((fp / f0 - 1.0).abs() < 0.015, "{theory:?}: {fp} vs {f0}");
            assert!((r.pinned_pinned_closed_form_hz - f0).abs() < 1e-9);
        }
    }

    #[test]
    fn track_resonance_lies_below_pinned_pinned() {
        let m = track(BeamTheory::Timoshenko);
        let freqs: Vec<f64> = (1..=150).map(|i| 10.0 * i as f64).collect();
        let r = receptance(&m, &freqs, &[0.0]).unwrap();
        let tr = r.track_resonance_hz.unwrap();
        assert!(tr > 30.0 && tr < 600.0, "{tr}");
    }
}
