//! Tests of the moving track: the equivalence with a beam on discrete supports.

use super::*;
use std::f64::consts::PI;

fn default_track() -> MovingTrack {
    // The defaults of new sessions: pad 200 MN/m, 28 kNs/m; ballast 40 MN/m, 47 kNs/m (railFE).
    MovingTrack::new(
        &ballasted_54e1(),
        Kelvin {
            stiffness: 200e6,
            damping: 28e3,
        },
        Kelvin {
            stiffness: 40e6,
            damping: 47e3,
        },
    )
}

#[test]
fn static_stiffness_is_the_winkler_point_stiffness() {
    // docs/parameters.md closed form: w0 = P beta / (2k), k = k_s / a.
    let t = default_track();
    let b = t.vertical_beam;
    let ks: f64 = 200e6 * 40e6 / 240e6;
    let k = ks / 0.6;
    let beta = (k / (4.0 * 210e9 * 2346e-8)).powf(0.25);
    assert!((t.vertical.static_stiffness() - 2.0 * k / beta).abs() < 1e-6 * 2.0 * k / beta);
    assert!((b.point_stiffness() - t.vertical.static_stiffness()).abs() < 1e-3);
    // Masses: rail over 2/beta, sleepers per metre over 2/beta.
    let l = 2.0 / beta;
    assert!((t.vertical.rail_mass - 54.77 * l).abs() < 1e-9);
    assert!((t.vertical.sleeper_mass - 140.0 / 0.6 * l).abs() < 1e-9);
}

/// Complex number for the receptance of the discrete model.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);
impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn inv(self) -> C {
        let d = self.0 * self.0 + self.1 * self.1;
        C(self.0 / d, -self.1 / d)
    }
    fn abs(self) -> f64 {
        self.0.hypot(self.1)
    }
}

/// Point receptance |w/P| (m/N) at the middle support of an Euler-Bernoulli rail on `spans`
/// discrete supports (two elements per span, consistent mass), free ends, at `omega` (rad/s).
/// Each support is the pad in series with the sleeper mass on the ballast. Banded Gaussian
/// elimination (half-bandwidth 3, no pivoting: the matrix is dominated by its diagonal here).
fn discrete_receptance(b: &BeamOnSupports, spans: usize, omega: f64) -> f64 {
    let ne = 2 * spans;
    let le = b.spacing / 2.0;
    let n = 2 * (ne + 1);
    const BW: usize = 3;
    // Band storage: a[i][j - i + BW] for |i - j| <= BW.
    let mut a = vec![[C(0.0, 0.0); 2 * BW + 1]; n];
    let ek = b.ei / le.powi(3);
    let kl = [
        [12.0, 6.0 * le, -12.0, 6.0 * le],
        [6.0 * le, 4.0 * le * le, -6.0 * le, 2.0 * le * le],
        [-12.0, -6.0 * le, 12.0, -6.0 * le],
        [6.0 * le, 2.0 * le * le, -6.0 * le, 4.0 * le * le],
    ];
    let em = b.rail_mass_per_m * le / 420.0;
    let ml = [
        [156.0, 22.0 * le, 54.0, -13.0 * le],
        [22.0 * le, 4.0 * le * le, 13.0 * le, -3.0 * le * le],
        [54.0, 13.0 * le, 156.0, -22.0 * le],
        [-13.0 * le, -3.0 * le * le, -22.0 * le, 4.0 * le * le],
    ];
    let w2 = omega * omega;
    for e in 0..ne {
        for i in 0..4 {
            for j in 0..4 {
                let (gi, gj) = (2 * e + i, 2 * e + j);
                let v = C(ek * kl[i][j] - w2 * em * ml[i][j], 0.0);
                a[gi][gj + BW - gi] = a[gi][gj + BW - gi].add(v);
            }
        }
    }
    let pad = C(b.pad.stiffness, omega * b.pad.damping);
    let under = C(
        b.ballast.stiffness - w2 * b.sleeper_mass,
        omega * b.ballast.damping,
    );
    let support = pad.inv().add(under.inv()).inv();
    for s in 0..=spans {
        let g = 2 * (2 * s);
        a[g][BW] = a[g][BW].add(support);
    }
    let mut rhs = vec![C(0.0, 0.0); n];
    let load = 2 * (2 * (spans / 2));
    rhs[load] = C(1.0, 0.0);
    for k in 0..n {
        let p = a[k][BW].inv();
        for i in k + 1..(k + BW + 1).min(n) {
            let f = a[i][k + BW - i].mul(p);
            for j in k..(k + BW + 1).min(n) {
                let v = f.mul(a[k][j + BW - k]);
                a[i][j + BW - i] = a[i][j + BW - i].sub(v);
            }
            rhs[i] = rhs[i].sub(f.mul(rhs[k]));
        }
    }
    let mut x = vec![C(0.0, 0.0); n];
    for k in (0..n).rev() {
        let mut s = rhs[k];
        for j in k + 1..(k + BW + 1).min(n) {
            s = s.sub(a[k][j + BW - k].mul(x[j]));
        }
        x[k] = s.mul(a[k][BW].inv());
    }
    x[load].abs()
}

/// |w/F| of the moving-track chain at `omega` (rad/s), m/N.
fn chain_receptance(c: &SupportChain, omega: f64) -> f64 {
    let w2 = omega * omega;
    let pad = C(c.pad.stiffness, omega * c.pad.damping);
    let under = C(
        c.ballast.stiffness - w2 * c.sleeper_mass,
        omega * c.ballast.damping,
    );
    let support = pad.inv().add(under.inv()).inv();
    support.add(C(-w2 * c.rail_mass, 0.0)).inv().abs()
}

fn peak(f: impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let mut best = (lo, 0.0);
    let mut hz = lo;
    while hz <= hi {
        let v = f(2.0 * PI * hz);
        if v > best.1 {
            best = (hz, v);
        }
        hz += 0.5;
    }
    best
}

#[test]
fn static_stiffness_agrees_with_a_beam_on_discrete_supports() {
    // Beam on 40 discrete supports (Euler-Bernoulli elements: exact for nodal loads), load on
    // the middle support, omega -> 0. For beta a = 0.78 the continuous (Winkler) point
    // stiffness is expected within a few per cent of the discrete one (the load sits on a
    // support, which makes the discrete track slightly stiffer; measured 0.3-0.5 %).
    // Tolerance 2 %.
    for (pad, bal) in [(200e6, 40e6), (65e6, 137.75e6), (300e6, 40e6)] {
        let t = MovingTrack::new(
            &ballasted_54e1(),
            Kelvin {
                stiffness: pad,
                damping: 0.0,
            },
            Kelvin {
                stiffness: bal,
                damping: 0.0,
            },
        );
        let k_discrete = 1.0 / discrete_receptance(&t.vertical_beam, 40, 1e-6);
        let k_moving = t.vertical.static_stiffness();
        let r = k_moving / k_discrete;
        assert!((r - 1.0).abs() < 0.02, "pad {pad} ballast {bal}: ratio {r}");
    }
}

#[test]
fn first_resonance_agrees_with_a_beam_on_discrete_supports() {
    // The receptance peak of the full-track resonance (rail and sleepers on the ballast) of
    // the discrete model and of the moving track, both with the session's damping, searched
    // from 20 to 400 Hz on a 0.5 Hz grid (both at 69 Hz for the defaults). Tolerance 5 %.
    let t = default_track();
    let (f_d, _) = peak(
        |w| discrete_receptance(&t.vertical_beam, 40, w),
        20.0,
        400.0,
    );
    let (f_m, _) = peak(|w| chain_receptance(&t.vertical, w), 20.0, 400.0);
    let r = f_m / f_d;
    assert!((r - 1.0).abs() < 0.05, "moving {f_m} Hz, discrete {f_d} Hz");
    let f = t.vertical.natural_frequencies();
    assert!(f[0] > 30.0 && f[0] < 200.0 && f[1] > 300.0, "{f:?}");
}

#[test]
fn chain_forces_and_static_displacement() {
    let c = default_track().vertical;
    let (ur, us) = c.static_displacement(-89e3);
    let (fr, fs) = c.forces(ur, us, 0.0, 0.0);
    // Equilibrium: the pad pushes the rail up by 89 kN; the sleeper is in balance.
    assert!((fr - 89e3).abs() < 1e-6 && fs.abs() < 1e-6, "{fr} {fs}");
    assert!((ur - (-89e3 / c.static_stiffness())).abs() < 1e-12);
}
