//! Optional output smoothing: a One Euro filter (Casiez, Roussel and Vogel, CHI 2012) on every
//! joint's local rotation, on the rotation manifold, and on the root position. The filter's
//! state is the session's (snapshots carry it, so a resumed session smooths on exactly).

use glam::{DMat3, DQuat, DVec3};

use crate::body::NUM_JOINTS;
use crate::kinematics::Skeleton;
use crate::rotation::quat_from_mat;

/// Cut-off of the speed estimate that drives the adaptive cut-off, Hz (the paper's d_cutoff).
pub const DERIVATIVE_CUTOFF_HZ: f64 = 1.0;
/// Largest `min_cutoff` accepted, Hz: the 60 Hz poses' Nyquist rate is 30 Hz, and beyond it a
/// filter does nothing.
pub const MAX_MIN_CUTOFF_HZ: f64 = 30.0;
/// Largest `beta` accepted.
pub const MAX_BETA: f64 = 100.0;
/// A gap between poses longer than this restarts the filter (the body may have moved anywhere).
pub const RESTART_GAP_S: f64 = 0.5;

/// The filter's two knobs, as a session's `start.output.smoothing` gives them.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Smoothing {
    /// Cut-off at rest, Hz: lower removes more jitter from slow motion and adds more lag.
    pub min_cutoff_hz: f64,
    /// How fast the cut-off rises with speed (per rad/s for rotations, per m/s for the root):
    /// higher follows fast motion with less lag.
    pub beta: f64,
}

impl Smoothing {
    /// The knobs if they are usable, or what is wrong with them.
    pub fn new(min_cutoff_hz: f64, beta: f64) -> Result<Smoothing, String> {
        if !(min_cutoff_hz > 0.0 && min_cutoff_hz <= MAX_MIN_CUTOFF_HZ) {
            return Err(format!(
                "min_cutoff must be above 0 and at most {MAX_MIN_CUTOFF_HZ} Hz, got {min_cutoff_hz}"
            ));
        }
        if !(0.0..=MAX_BETA).contains(&beta) {
            return Err(format!("beta must be from 0 to {MAX_BETA}, got {beta}"));
        }
        Ok(Smoothing {
            min_cutoff_hz,
            beta,
        })
    }
}

/// `MIN_CUTOFF_HZ,BETA`, as the command line takes it (`--smoothing 1,0.5`).
impl std::str::FromStr for Smoothing {
    type Err = String;

    fn from_str(value: &str) -> Result<Smoothing, String> {
        let (cutoff, beta) = value
            .split_once(',')
            .ok_or_else(|| format!("{value:?} is not MIN_CUTOFF_HZ,BETA"))?;
        let number = |s: &str| s.trim().parse::<f64>().map_err(|e| format!("{s:?}: {e}"));
        Smoothing::new(number(cutoff)?, number(beta)?)
    }
}

/// What the filter remembers of the previous pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Filtered {
    pub time_s: f64,
    /// Filtered local rotations, unit, each in the hemisphere of the previous.
    pub rotations: [DQuat; NUM_JOINTS],
    /// Filtered angular velocities, rad/s, in each joint's parent frame.
    pub angular_rates: [DVec3; NUM_JOINTS],
    /// Filtered root position and velocity (m, m/s).
    pub root: DVec3,
    pub root_rate: DVec3,
}

/// `Filtered` as flat values (a snapshot's): time, rotations (x, y, z, w each), angular rates,
/// root, root rate.
pub const FILTERED_VALUES: usize = 1 + NUM_JOINTS * 4 + NUM_JOINTS * 3 + 3 + 3;

impl Filtered {
    pub fn to_flat(&self) -> Vec<f64> {
        let mut out = Vec::with_capacity(FILTERED_VALUES);
        out.push(self.time_s);
        self.rotations.iter().for_each(|q| out.extend(q.to_array()));
        self.angular_rates
            .iter()
            .for_each(|w| out.extend(w.to_array()));
        out.extend(self.root.to_array());
        out.extend(self.root_rate.to_array());
        out
    }

    /// The inverse of `to_flat`; `None` unless every value is finite and every rotation unit
    /// (within 1e-6), so no restored filter can put a NaN into a pose.
    pub fn from_flat(v: &[f64]) -> Option<Filtered> {
        if v.len() != FILTERED_VALUES || !v.iter().all(|x| x.is_finite()) {
            return None;
        }
        let rates_at = 1 + NUM_JOINTS * 4;
        let root_at = rates_at + NUM_JOINTS * 3;
        let vec3 = |at: usize| DVec3::new(v[at], v[at + 1], v[at + 2]);
        let rotations: [DQuat; NUM_JOINTS] = std::array::from_fn(|j| {
            let at = 1 + j * 4;
            DQuat::from_xyzw(v[at], v[at + 1], v[at + 2], v[at + 3])
        });
        if rotations.iter().any(|q| (q.length() - 1.0).abs() > 1e-6) {
            return None;
        }
        Some(Filtered {
            time_s: v[0],
            rotations,
            angular_rates: std::array::from_fn(|j| vec3(rates_at + j * 3)),
            root: vec3(root_at),
            root_rate: vec3(root_at + 3),
        })
    }
}

/// The smoothing factor of a first-order low-pass at `cutoff_hz` for a step of `dt_s`.
fn alpha(dt_s: f64, cutoff_hz: f64) -> f64 {
    let tau = 1.0 / (2.0 * std::f64::consts::PI * cutoff_hz);
    1.0 / (1.0 + tau / dt_s)
}

/// The rotation vector (axis times angle, the shortest way) of a unit quaternion; well
/// conditioned near the identity, where a pose's per-tick rotations are.
fn log(q: DQuat) -> DVec3 {
    let q = if q.w < 0.0 { -q } else { q };
    let v = q.xyz();
    let s = v.length();
    if s < 1e-12 {
        return 2.0 * v;
    }
    v * (2.0 * s.atan2(q.w) / s)
}

fn exp(w: DVec3) -> DQuat {
    let angle = w.length();
    if angle < 1e-12 {
        return DQuat::from_xyzw(0.5 * w.x, 0.5 * w.y, 0.5 * w.z, 1.0).normalize();
    }
    DQuat::from_axis_angle(w / angle, angle)
}

/// A session's filter: its knobs and what it remembers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Smoother {
    pub smoothing: Smoothing,
    pub state: Option<Filtered>,
}

impl Smoother {
    pub fn new(smoothing: Smoothing) -> Smoother {
        Smoother {
            smoothing,
            state: None,
        }
    }

    /// Filters a posed skeleton in place at `time_s`: its local rotations, then FK from `rest`,
    /// then every joint moved so that the root is the filtered root. `state` is the previous
    /// pose's filter and becomes this one's; the first pose (and one after a gap of more than
    /// `RESTART_GAP_S`, or with time going back) passes unchanged.
    pub fn apply(&mut self, time_s: f64, skeleton: &mut Skeleton, rest: &[DVec3; NUM_JOINTS]) {
        let Smoother { smoothing, state } = self;
        let raw_root = skeleton.root_position();
        let raw: [DQuat; NUM_JOINTS] = std::array::from_fn(|j| quat_from_mat(&skeleton.local[j]));
        let previous = state
            .filter(|p| time_s > p.time_s && time_s - p.time_s <= RESTART_GAP_S)
            .map(|p| (p, time_s - p.time_s));
        let Some((previous, dt_s)) = previous else {
            *state = Some(Filtered {
                time_s,
                rotations: raw,
                angular_rates: [DVec3::ZERO; NUM_JOINTS],
                root: raw_root,
                root_rate: DVec3::ZERO,
            });
            return;
        };
        let derivative = alpha(dt_s, DERIVATIVE_CUTOFF_HZ);
        let cutoff = |speed: f64| smoothing.min_cutoff_hz + smoothing.beta * speed;
        let mut next = previous;
        next.time_s = time_s;
        for (j, &new) in raw.iter().enumerate() {
            // The step from the filtered rotation to the new one, in the joint's parent frame.
            let step = log(new * previous.rotations[j].inverse());
            let rate = previous.angular_rates[j].lerp(step / dt_s, derivative);
            let a = alpha(dt_s, cutoff(rate.length()));
            next.angular_rates[j] = rate;
            next.rotations[j] = (exp(a * step) * previous.rotations[j]).normalize();
        }
        let step = raw_root - previous.root;
        next.root_rate = previous.root_rate.lerp(step / dt_s, derivative);
        next.root = previous.root + alpha(dt_s, cutoff(next.root_rate.length())) * step;
        let local = next.rotations.map(DMat3::from_quat);
        *skeleton = Skeleton::from_local(local, rest);
        let shift = next.root - skeleton.root_position();
        skeleton.joints.iter_mut().for_each(|p| *p += shift);
        *state = Some(next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::SMPL_PARENTS;

    fn rest() -> [DVec3; NUM_JOINTS] {
        let mut rest = [DVec3::ZERO; NUM_JOINTS];
        for j in 1..NUM_JOINTS {
            rest[j] = rest[SMPL_PARENTS[j] as usize] + DVec3::new(0.0, 0.1, 0.0);
        }
        rest
    }

    fn skeleton(angle: f64, root: DVec3) -> Skeleton {
        let mut local = [DMat3::IDENTITY; NUM_JOINTS];
        local[18] = DMat3::from_rotation_z(angle);
        let mut s = Skeleton::from_local(local, &rest());
        let shift = root - s.root_position();
        s.joints.iter_mut().for_each(|p| *p += shift);
        s
    }

    fn angle_of(s: &Skeleton) -> f64 {
        let q = quat_from_mat(&s.local[18]);
        2.0 * q.z.atan2(q.w)
    }

    #[test]
    fn knobs_are_bounded() {
        assert!(Smoothing::new(1.0, 0.5).is_ok());
        for (cutoff, beta) in [
            (0.0, 0.0),
            (-1.0, 0.0),
            (31.0, 0.0),
            (f64::NAN, 0.0),
            (1.0, -0.1),
        ] {
            assert!(Smoothing::new(cutoff, beta).is_err(), "{cutoff} {beta}");
        }
        assert!(Smoothing::new(1.0, f64::INFINITY).is_err());
        assert_eq!("2, 0.5".parse(), Smoothing::new(2.0, 0.5));
        assert!("2".parse::<Smoothing>().is_err() && "a,1".parse::<Smoothing>().is_err());
    }

    #[test]
    fn a_constant_pose_passes_and_jitter_is_damped_on_the_manifold() {
        let mut filter = Smoother::new(Smoothing::new(1.0, 0.0).unwrap());
        let dt = 1.0 / 60.0;
        // Alternating +-0.05 rad about a 0.3 rad elbow bend: a 30 Hz jitter.
        let mut out = Vec::new();
        for i in 0..120 {
            let jitter = if i % 2 == 0 { 0.05 } else { -0.05 };
            let mut s = skeleton(0.3 + jitter, DVec3::new(0.0, 0.0, 1.0));
            filter.apply(i as f64 * dt, &mut s, &rest());
            out.push(angle_of(&s));
        }
        let tail = &out[60..];
        let spread = tail.iter().cloned().fold(f64::MIN, f64::max)
            - tail.iter().cloned().fold(f64::MAX, f64::min);
        assert!(spread < 0.01, "jitter of 0.1 rad left at {spread}");
        let mean = tail.iter().sum::<f64>() / tail.len() as f64;
        assert!((mean - 0.3).abs() < 0.005, "{mean}");
        // Rotations stay rotations and the root stays where it was.
        let s = filter.state.unwrap();
        assert!(s.rotations.iter().all(|q| (q.length() - 1.0).abs() < 1e-12));
        assert!((s.root - DVec3::new(0.0, 0.0, 1.0)).length() < 1e-12);
    }

    #[test]
    fn beta_follows_fast_motion_with_less_lag() {
        // A 2 rad/s ramp of the elbow: the filtered angle trails it by speed x lag.
        let trail = |beta: f64| {
            let mut filter = Smoother::new(Smoothing::new(1.0, beta).unwrap());
            let mut last = 0.0;
            for i in 0..60 {
                let t = i as f64 / 60.0;
                let mut s = skeleton(2.0 * t, DVec3::new(0.5 * t, 0.0, 1.0));
                filter.apply(t, &mut s, &rest());
                last = 2.0 * t - angle_of(&s);
            }
            last
        };
        let (slow, fast) = (trail(0.0), trail(5.0));
        assert!(
            slow > 0.2 && fast < 0.5 * slow,
            "beta 0: {slow}, beta 5: {fast}"
        );
    }

    #[test]
    fn a_gap_or_time_going_back_restarts_and_the_state_round_trips() {
        let mut filter = Smoother::new(Smoothing::new(0.5, 0.0).unwrap());
        let mut s = skeleton(0.0, DVec3::ZERO);
        filter.apply(0.0, &mut s, &rest());
        let mut s = skeleton(1.0, DVec3::X);
        filter.apply(1.0, &mut s, &rest());
        assert!((angle_of(&s) - 1.0).abs() < 1e-12, "a 1 s gap restarts");
        let mut s = skeleton(0.2, DVec3::Y);
        filter.apply(0.5, &mut s, &rest());
        assert!(
            (angle_of(&s) - 0.2).abs() < 1e-12,
            "time going back restarts"
        );
        assert_eq!(filter.state.unwrap().time_s, 0.5);
        let flat = filter.state.unwrap().to_flat();
        assert_eq!(flat.len(), FILTERED_VALUES);
        assert_eq!(Filtered::from_flat(&flat), filter.state);
        let mut bad = flat.clone();
        bad[5] = f64::NAN;
        assert_eq!(Filtered::from_flat(&bad), None);
        let mut not_unit = flat;
        not_unit[1] = 0.5;
        assert_eq!(Filtered::from_flat(&not_unit), None);
    }
}
