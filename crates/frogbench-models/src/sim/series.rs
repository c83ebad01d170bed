//! Output series of a passage, sampled at the output rate, for the leading wheelset (as the
//! thesis reports it): per rail body ("channel") the normal force, the peak pressure S, the
//! energy dissipation T-gamma and the contact position; the wheel trajectory. Unfiltered; the
//! damage indices filter them (`damage`).

use crate::geometry::BodyKind;
use crate::units::{to_kn, to_mm, to_mpa, to_mrad};
use std::fmt::Write;

/// A rail body channel of the series.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Channel {
    /// Crossing side: closure rail (before the knuckle).
    ClosureRail,
    /// Crossing side: wing rail.
    WingRail,
    /// Crossing side: nose rail.
    NoseRail,
    /// Crossing side: plain rail after the nose.
    PlainRail,
    /// Opposite side: the stock (running) rail.
    StockRail,
    /// Opposite side: the check rail (flange-back contact).
    CheckRail,
}

impl Channel {
    /// All channels, crossing side first.
    pub const ALL: [Channel; 6] = [
        Channel::ClosureRail,
        Channel::WingRail,
        Channel::NoseRail,
        Channel::PlainRail,
        Channel::StockRail,
        Channel::CheckRail,
    ];

    /// The channel of a crossing-side body.
    pub fn of(kind: BodyKind) -> Channel {
        match kind {
            BodyKind::ClosureRail => Channel::ClosureRail,
            BodyKind::WingRail => Channel::WingRail,
            BodyKind::NoseRail => Channel::NoseRail,
            BodyKind::PlainRail => Channel::PlainRail,
        }
    }

    /// Machine name.
    pub fn name(self) -> &'static str {
        match self {
            Channel::ClosureRail => "closure_rail",
            Channel::WingRail => "wing_rail",
            Channel::NoseRail => "nose_rail",
            Channel::PlainRail => "plain_rail",
            Channel::StockRail => "stock_rail",
            Channel::CheckRail => "check_rail",
        }
    }

    /// Whether the channel is under the crossing-side wheel.
    pub fn crossing_side(self) -> bool {
        !matches!(self, Channel::StockRail | Channel::CheckRail)
    }
}

/// One channel's samples (SI; positions NaN where there is no contact).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ChannelSeries {
    /// Summed normal force of the patches on the body, N.
    pub normal_force: Vec<f64>,
    /// Largest Hertz peak pressure S of the patches, Pa.
    pub pressure: Vec<f64>,
    /// Summed energy dissipation T-gamma, N (J/m).
    pub t_gamma: Vec<f64>,
    /// Lateral contact position on the rail (largest patch), m, rail frame.
    pub y_rail: Vec<f64>,
    /// Contact position on the wheel (largest patch; S coordinate), m.
    pub s_wheel: Vec<f64>,
    /// Smallest S coordinate of any loaded patch on the body, m (for the danger zone).
    pub s_wheel_min: Vec<f64>,
}

impl ChannelSeries {
    fn push_empty(&mut self) {
        self.normal_force.push(0.0);
        self.pressure.push(0.0);
        self.t_gamma.push(0.0);
        self.y_rail.push(f64::NAN);
        self.s_wheel.push(f64::NAN);
        self.s_wheel_min.push(f64::NAN);
    }

    /// Adds a patch to the last sample.
    pub fn add(&mut self, load: f64, p0: f64, t_gamma: f64, y_rail: f64, s_wheel: f64) {
        let k = self.normal_force.len() - 1;
        let was = self.normal_force[k];
        self.normal_force[k] += load;
        self.pressure[k] = self.pressure[k].max(p0);
        self.t_gamma[k] += t_gamma;
        if load > was || self.y_rail[k].is_nan() {
            self.y_rail[k] = y_rail;
            self.s_wheel[k] = s_wheel;
        }
        let m = self.s_wheel_min[k];
        self.s_wheel_min[k] = if m.is_nan() { s_wheel } else { m.min(s_wheel) };
    }
}

/// The series of a passage.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Series {
    /// Output rate, Hz.
    pub rate: f64,
    /// Time, s.
    pub t: Vec<f64>,
    /// Position of the leading wheelset, m from TP.
    pub x: Vec<f64>,
    /// Vertical position of the crossing-side wheel's tape circle, m (up; nominal rail top 0).
    pub wheel_z: Vec<f64>,
    /// Lateral position of the wheelset at rail level, m (towards the crossing side).
    pub wheel_y: Vec<f64>,
    /// Yaw of the leading wheelset, rad.
    pub yaw: Vec<f64>,
    /// Vertical displacement of the crossing-side rail mass, m.
    pub rail_z: Vec<f64>,
    /// Vertical wheel-rail force on the crossing-side wheel (all patches), N.
    pub wheel_load: Vec<f64>,
    /// Vertical wheel-rail force on the opposite wheel, N.
    pub opposite_load: Vec<f64>,
    /// Channels in the order of [`Channel::ALL`].
    pub channels: Vec<ChannelSeries>,
}

impl Series {
    /// Empty series at `rate` (Hz), with room for `n` samples.
    pub fn new(rate: f64, n: usize) -> Series {
        let mut s = Series {
            rate,
            channels: vec![ChannelSeries::default(); Channel::ALL.len()],
            ..Series::default()
        };
        // Room for every sample: no vector grows (and copies itself) during a passage.
        for v in [
            &mut s.t,
            &mut s.x,
            &mut s.wheel_z,
            &mut s.wheel_y,
            &mut s.yaw,
            &mut s.rail_z,
            &mut s.wheel_load,
            &mut s.opposite_load,
        ] {
            v.reserve(n);
        }
        for c in &mut s.channels {
            for v in [
                &mut c.normal_force,
                &mut c.pressure,
                &mut c.t_gamma,
                &mut c.y_rail,
                &mut c.s_wheel,
                &mut c.s_wheel_min,
            ] {
                v.reserve(n);
            }
        }
        s
    }

    /// Starts a new sample: time (s), position (m) and
    /// `[wheel_z, wheel_y, yaw, rail_z, wheel_load, opposite_load]` (SI).
    pub fn push(&mut self, t: f64, x: f64, wheel: [f64; 6]) {
        self.t.push(t);
        self.x.push(x);
        self.wheel_z.push(wheel[0]);
        self.wheel_y.push(wheel[1]);
        self.yaw.push(wheel[2]);
        self.rail_z.push(wheel[3]);
        self.wheel_load.push(wheel[4]);
        self.opposite_load.push(wheel[5]);
        for c in &mut self.channels {
            c.push_empty();
        }
    }

    /// The samples of `c`.
    pub fn channel(&self, c: Channel) -> &ChannelSeries {
        let i = Channel::ALL.iter().position(|&q| q == c).unwrap_or(0);
        &self.channels[i]
    }

    /// Mutable samples of `c`.
    pub fn channel_mut(&mut self, c: Channel) -> &mut ChannelSeries {
        let i = Channel::ALL.iter().position(|&q| q == c).unwrap_or(0);
        &mut self.channels[i]
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// The series as CSV (mm, kN, MPa, N; one row per sample, empty cells where a channel has
    /// no contact).
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "t_s,x_mm,wheel_z_mm,wheel_y_mm,yaw_mrad,rail_z_mm,wheel_load_kn,opposite_load_kn",
        );
        for c in Channel::ALL {
            let n = c.name();
            let _ = write!(
                out,
                ",{n}_force_kn,{n}_pressure_mpa,{n}_t_gamma_n,{n}_y_mm,{n}_s_wheel_mm"
            );
        }
        out.push('\n');
        let cell = |v: f64| {
            if v.is_nan() {
                String::new()
            } else {
                format!("{v:.4}")
            }
        };
        for i in 0..self.len() {
            let _ = write!(
                out,
                "{:.6},{:.3},{:.5},{:.5},{:.5},{:.5},{:.4},{:.4}",
                self.t[i],
                to_mm(self.x[i]),
                to_mm(self.wheel_z[i]),
                to_mm(self.wheel_y[i]),
                to_mrad(self.yaw[i]),
                to_mm(self.rail_z[i]),
                to_kn(self.wheel_load[i]),
                to_kn(self.opposite_load[i])
            );
            for c in &self.channels {
                let _ = write!(
                    out,
                    ",{},{},{},{},{}",
                    cell(to_kn(c.normal_force[i])),
                    cell(to_mpa(c.pressure[i])),
                    cell(c.t_gamma[i]),
                    cell(to_mm(c.y_rail[i])),
                    cell(to_mm(c.s_wheel[i]))
                );
            }
            out.push('\n');
        }
        out
    }
}
