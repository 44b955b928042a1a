//! The official 135-value HMD-Poser input vector, built from consecutive 60 Hz ticks exactly
//! as the official prepare_data.py does, with per-scenario zero padding.

use std::ops::Range;

use glam::{DMat3, DVec3};

use crate::frame::ValidFrame;
use crate::resample::{DevicePoses, Tick};
use crate::rotation::{mat_to_6d, IDENTITY_6D};

/// Length of one feature vector.
pub const FEATURE_LEN: usize = 135;

/// 6D global rotations of head, left hand, right hand, left leg, right leg, pelvis.
pub const GLOBAL_ROTATIONS: Range<usize> = 0..36;
/// 6D of `R(t-1)^-1 R(t)` for the same six parts.
pub const ROTATION_DELTAS: Range<usize> = 36..72;
/// World positions of head, left hand, right hand.
pub const POSITIONS: Range<usize> = 72..81;
/// The head's world position in one feature row (the first of `POSITIONS`): where the
/// official evaluation, and replay, anchor the predicted head.
pub fn head_position(row: &[f32]) -> DVec3 {
    let p = &row[POSITIONS.start..POSITIONS.start + 3];
    DVec3::new(p[0].into(), p[1].into(), p[2].into())
}

/// `p(t) - p(t-1)` of those three.
pub const POSITION_DELTAS: Range<usize> = 81..90;
/// 6D of `R_head^T R_hand`, left then right.
pub const HANDS_IN_HEAD_ROTATIONS: Range<usize> = 90..102;
/// 6D of `Rh(t-1)^-1 Rh(t)` of those two.
pub const HANDS_IN_HEAD_ROTATION_DELTAS: Range<usize> = 102..114;
/// `R_head^T (p_hand - p_head)`, left then right.
pub const HANDS_IN_HEAD_POSITIONS: Range<usize> = 114..120;
/// Their per-tick deltas.
pub const HANDS_IN_HEAD_POSITION_DELTAS: Range<usize> = 120..126;
/// World free accelerations of left leg, right leg, pelvis.
pub const ACCELERATIONS: Range<usize> = 126..135;

crate::named_enum! {
    /// Which devices feed the model; the features of absent IMUs are zeroed exactly as the
    /// official dataloader does when it trains the scenario.
    #[derive(Default)]
    pub enum Scenario: "scenario" {
        #[default]
        Hmd = "hmd",
        /// Headset, controllers and the two lower-leg IMUs.
        Hmd2Imu = "hmd-2imu",
        /// Plus the pelvis IMU.
        Hmd3Imu = "hmd-3imu",
    }
}

impl Scenario {
    /// The richest scenario a frame's IMUs support: both legs and pelvis, both legs, or none.
    pub fn from_devices(frame: &ValidFrame) -> Scenario {
        match (
            frame.left_leg().is_some() && frame.right_leg().is_some(),
            frame.pelvis().is_some(),
        ) {
            (true, true) => Scenario::Hmd3Imu,
            (true, false) => Scenario::Hmd2Imu,
            (false, _) => Scenario::Hmd,
        }
    }

    /// The feature ranges this scenario sets to zero (official dataloader masks).
    pub fn masked_ranges(self) -> &'static [Range<usize>] {
        const HMD: [Range<usize>; 3] = [18..36, 54..72, 126..135];
        const HMD_2IMU: [Range<usize>; 3] = [30..36, 66..72, 132..135];
        match self {
            Scenario::Hmd => &HMD,
            Scenario::Hmd2Imu => &HMD_2IMU,
            Scenario::Hmd3Imu => &[],
        }
    }
}

/// What one tick contributes to the next tick's deltas.
#[derive(Clone, Copy, Debug, PartialEq)]
struct History {
    rotations: [DMat3; 6],
    positions: [DVec3; 3],
    hands_in_head_rotations: [DMat3; 2],
    hands_in_head_positions: [DVec3; 2],
}

impl History {
    fn of(p: &DevicePoses) -> History {
        let m = |q| DMat3::from_quat(q);
        let head = m(p.head.rotation);
        let in_head_rotation = |hand| head.transpose() * m(hand);
        let in_head_position = |hand: DVec3| head.transpose() * (hand - p.head.position);
        History {
            rotations: [
                head,
                m(p.left_hand.rotation),
                m(p.right_hand.rotation),
                m(p.left_leg.rotation),
                m(p.right_leg.rotation),
                m(p.pelvis.rotation),
            ],
            positions: [p.head.position, p.left_hand.position, p.right_hand.position],
            hands_in_head_rotations: [
                in_head_rotation(p.left_hand.rotation),
                in_head_rotation(p.right_hand.rotation),
            ],
            hands_in_head_positions: [
                in_head_position(p.left_hand.position),
                in_head_position(p.right_hand.position),
            ],
        }
    }
}

/// Builds feature vectors tick by tick, holding the previous tick for the deltas.
///
/// On the first tick and on every `reset` tick there is no previous tick: rotation deltas are
/// the identity's 6D and position deltas zero, i.e. the motion is taken to start at rest (the
/// official data instead drops its first frame, which a stream cannot do).
#[derive(Clone, Debug, Default)]
pub struct FeatureBuilder {
    previous: Option<History>,
    /// The poses `previous` was made of: a snapshot keeps these, not the derived matrices.
    previous_poses: Option<DevicePoses>,
}

impl FeatureBuilder {
    /// The feature vector of `tick` under `scenario`; remembers the tick for the next deltas.
    pub fn push(&mut self, tick: &Tick, scenario: Scenario) -> [f32; FEATURE_LEN] {
        let now = History::of(&tick.poses);
        let previous = if tick.reset { None } else { self.previous };
        let mut out = [0.0f64; FEATURE_LEN];
        let mut put =
            |start: usize, values: &[f64]| out[start..start + values.len()].copy_from_slice(values);
        let rotation_delta = |before: Option<&DMat3>, after: &DMat3| match before {
            Some(b) => mat_to_6d(&(b.transpose() * *after)),
            None => IDENTITY_6D,
        };

        for (i, r) in now.rotations.iter().enumerate() {
            put(GLOBAL_ROTATIONS.start + 6 * i, &mat_to_6d(r));
            put(
                ROTATION_DELTAS.start + 6 * i,
                &rotation_delta(previous.as_ref().map(|p| &p.rotations[i]), r),
            );
        }
        for (i, p) in now.positions.iter().enumerate() {
            put(POSITIONS.start + 3 * i, &p.to_array());
            let delta = previous.map_or(DVec3::ZERO, |h| *p - h.positions[i]);
            put(POSITION_DELTAS.start + 3 * i, &delta.to_array());
        }
        for i in 0..2 {
            let r = &now.hands_in_head_rotations[i];
            put(HANDS_IN_HEAD_ROTATIONS.start + 6 * i, &mat_to_6d(r));
            let before = previous.as_ref().map(|p| &p.hands_in_head_rotations[i]);
            put(
                HANDS_IN_HEAD_ROTATION_DELTAS.start + 6 * i,
                &rotation_delta(before, r),
            );
            let p = now.hands_in_head_positions[i];
            put(HANDS_IN_HEAD_POSITIONS.start + 3 * i, &p.to_array());
            let delta = previous.map_or(DVec3::ZERO, |h| p - h.hands_in_head_positions[i]);
            put(
                HANDS_IN_HEAD_POSITION_DELTAS.start + 3 * i,
                &delta.to_array(),
            );
        }
        let p = &tick.poses;
        for (i, imu) in [p.left_leg, p.right_leg, p.pelvis].iter().enumerate() {
            put(ACCELERATIONS.start + 3 * i, &imu.acceleration.to_array());
        }
        for range in scenario.masked_ranges() {
            out[range.clone()].fill(0.0);
        }

        self.previous = Some(now);
        self.previous_poses = Some(tick.poses);
        out.map(|v| v as f32)
    }

    /// Forgets the history; the next tick is treated as a first tick.
    pub fn reset(&mut self) {
        self.previous = None;
        self.previous_poses = None;
    }

    /// The previous tick's device poses, the whole history (for a session snapshot).
    pub fn history(&self) -> Option<DevicePoses> {
        self.previous_poses
    }

    /// A builder whose next deltas are taken from `history`, as [`FeatureBuilder::history`]
    /// returned it (`History::of` is a pure function of the poses).
    pub fn restored(history: Option<DevicePoses>) -> Self {
        FeatureBuilder {
            previous: history.as_ref().map(History::of),
            previous_poses: history,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::frame::{ImuReading, WorldPose};
    use glam::DQuat;

    fn tick(reset: bool, turn: f64, x: f64) -> Tick {
        let pose = |p: DVec3| WorldPose {
            position: p,
            rotation: DQuat::from_rotation_z(turn),
        };
        let imu = ImuReading {
            rotation: DQuat::from_rotation_x(turn),
            acceleration: DVec3::new(1.0, 2.0, 3.0),
        };
        Tick {
            index: 0,
            time_s: 0.0,
            covers_seq: None,
            reset,
            poses: DevicePoses {
                head: pose(DVec3::new(x, 0.0, 1.6)),
                left_hand: pose(DVec3::new(x + 0.3, 0.2, 1.0)),
                right_hand: pose(DVec3::new(x - 0.3, 0.2, 1.0)),
                left_leg: imu,
                right_leg: imu,
                pelvis: imu,
            },
        }
    }

    fn identity_6d_f32() -> [f32; 6] {
        IDENTITY_6D.map(|v| v as f32)
    }

    #[test]
    fn slices_tile_the_vector() {
        let ranges = [
            GLOBAL_ROTATIONS,
            ROTATION_DELTAS,
            POSITIONS,
            POSITION_DELTAS,
            HANDS_IN_HEAD_ROTATIONS,
            HANDS_IN_HEAD_ROTATION_DELTAS,
            HANDS_IN_HEAD_POSITIONS,
            HANDS_IN_HEAD_POSITION_DELTAS,
            ACCELERATIONS,
        ];
        assert_eq!(ranges[0].start, 0);
        assert!(ranges.windows(2).all(|w| w[0].end == w[1].start));
        assert_eq!(ranges[8].end, FEATURE_LEN);
    }

    #[test]
    fn first_and_reset_ticks_have_identity_and_zero_deltas() {
        let mut builder = FeatureBuilder::default();
        for f in [builder.push(&tick(true, 0.2, 0.0), Scenario::Hmd3Imu), {
            builder.push(&tick(false, 0.1, 0.0), Scenario::Hmd3Imu);
            builder.push(&tick(true, 0.4, 1.0), Scenario::Hmd3Imu)
        }] {
            for part in 0..6 {
                assert_eq!(
                    f[ROTATION_DELTAS.start + 6 * part..][..6],
                    identity_6d_f32()
                );
            }
            assert!(f[POSITION_DELTAS].iter().all(|&v| v == 0.0));
            assert_eq!(f[HANDS_IN_HEAD_ROTATION_DELTAS][..6], identity_6d_f32());
            assert!(f[HANDS_IN_HEAD_POSITION_DELTAS].iter().all(|&v| v == 0.0));
        }
    }

    #[test]
    fn deltas_follow_the_official_equations() {
        let mut builder = FeatureBuilder::default();
        builder.push(&tick(true, 0.1, 0.0), Scenario::Hmd3Imu);
        let f = builder.push(&tick(false, 0.35, 0.02), Scenario::Hmd3Imu);
        // R(t-1)^-1 R(t) of two z rotations is the z rotation by their difference.
        let expected = mat_to_6d(&DMat3::from_rotation_z(0.25));
        for (got, want) in f[ROTATION_DELTAS][..6].iter().zip(expected) {
            assert!((*got as f64 - want).abs() < 1e-6);
        }
        assert!((f[POSITION_DELTAS.start] - 0.02).abs() < 1e-6);
        // The hands turn with the head, so their in-head rotation is the identity.
        assert_eq!(f[HANDS_IN_HEAD_ROTATIONS][..6], identity_6d_f32());
        // In-head position of the left hand: R_head^T (0.3, 0.2, -0.6).
        let local = DMat3::from_rotation_z(0.35).transpose() * DVec3::new(0.3, 0.2, -0.6);
        assert!((f[HANDS_IN_HEAD_POSITIONS.start] as f64 - local.x).abs() < 1e-6);
        assert_eq!(
            f[ACCELERATIONS],
            [1.0, 2.0, 3.0, 1.0, 2.0, 3.0, 1.0, 2.0, 3.0]
        );
    }

    #[test]
    fn scenarios_zero_exactly_the_official_slices() {
        let full = FeatureBuilder::default().push(&tick(true, 0.3, 0.0), Scenario::Hmd3Imu);
        for scenario in [Scenario::Hmd, Scenario::Hmd2Imu] {
            let f = FeatureBuilder::default().push(&tick(true, 0.3, 0.0), scenario);
            for i in 0..FEATURE_LEN {
                let masked = scenario.masked_ranges().iter().any(|r| r.contains(&i));
                assert_eq!(
                    f[i],
                    if masked { 0.0 } else { full[i] },
                    "{scenario:?} [{i}]"
                );
            }
        }
        let count = |s: Scenario| s.masked_ranges().iter().map(|r| r.len()).sum::<usize>();
        assert_eq!(
            (
                count(Scenario::Hmd),
                count(Scenario::Hmd2Imu),
                count(Scenario::Hmd3Imu)
            ),
            (45, 15, 0)
        );
    }

    #[test]
    fn scenario_names_are_the_official_ones() {
        let names: Vec<String> = Scenario::ALL
            .iter()
            .map(|s| serde_json::to_string(s).unwrap())
            .collect();
        assert_eq!(names, ["\"hmd\"", "\"hmd-2imu\"", "\"hmd-3imu\""]);
        for (scenario, json) in Scenario::ALL.iter().zip(&names) {
            assert_eq!(format!("\"{}\"", scenario.name()), *json);
        }
    }
}
