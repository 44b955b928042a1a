//! Resampling on the device timeline: jittered 72/90/120 Hz samples in, exact 60 Hz model ticks
//! out (slerp rotations, lerp positions), gaps reset history, never extrapolating.

use glam::{DMat3, DQuat, DVec3};

use crate::frame::{ImuReading, ValidFrame, WorldPose};

/// The model's frame rate: 60 Hz, the only rate the network was trained at
/// (`model::FRAME_RATE_HZ` is this number).
pub const TICK_RATE_HZ: f64 = 60.0;
/// Default longest interval between two samples that is still interpolated across.
pub const DEFAULT_MAX_GAP_S: f64 = 0.25;
/// A sample this close before a tick counts as being at it, so 60 Hz input whose timestamps are
/// off by float rounding is not delayed by a whole sample.
pub const TICK_TOLERANCE_S: f64 = 1e-6;

/// Where a controller that has never been tracked is assumed to be until it is first seen,
/// relative to the head in its heading frame (x = outward, y = forward, z = up), metres:
/// arms hanging at the sides.
const UNSEEN_HAND_OFFSET: DVec3 = DVec3::new(0.2, 0.0, -0.6);

/// Every device's pose at one instant, in the model world. Devices that were not in a frame are
/// held at their last known pose (see [`Resampler`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DevicePoses {
    pub head: WorldPose,
    pub left_hand: WorldPose,
    pub right_hand: WorldPose,
    pub left_leg: ImuReading,
    pub right_leg: ImuReading,
    pub pelvis: ImuReading,
}

/// One 60 Hz model tick.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tick {
    /// Session-wide tick counter, never restarting (not even after a gap).
    pub index: u64,
    /// Device time of the tick, seconds.
    pub time_s: f64,
    /// `seq` of the newest frame the tick was interpolated from.
    pub covers_seq: Option<u64>,
    /// First tick of the session or after a gap: feature history restarts here.
    pub reset: bool,
    pub poses: DevicePoses,
}

#[derive(Clone, Copy, Debug, PartialEq)]
struct Sample {
    time_s: f64,
    seq: Option<u64>,
    poses: DevicePoses,
}

/// Turns validated frames into 60 Hz ticks on the device timeline.
///
/// The tick grid is `t0 + k / 60` with `t0` the first sample's time (or the first sample after
/// a gap). A tick is emitted once a sample at or after it exists, interpolated between the two
/// samples around it; there is no extrapolation past the newest sample. Samples further apart
/// than `max_gap_s` are not interpolated across: the grid restarts at the later one, whose tick
/// has `reset` set. A device missing from a frame keeps its last known pose (so its deltas are
/// zero); a controller never seen yet hangs at the head's side, an IMU never seen yet is identity
/// with zero acceleration (its features are masked by the scenario anyway).
#[derive(Clone)]
pub struct Resampler {
    max_gap_s: f64,
    newest: Option<Sample>,
    grid_origin_s: f64,
    next_on_grid: u64,
    next_index: u64,
    /// The next sample starts a new grid as after a gap (set by `restart_history`).
    restart_next: bool,
    /// Output buffer reused across pushes; not state.
    ticks: Vec<Tick>,
}

/// Everything a [`Resampler`] carries from one frame to the next, as plain values: what a
/// session snapshot holds (its `max_gap_s` comes from the session's configuration).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ResamplerState {
    /// The newest sample: its time, `seq` and every device's (completed) pose.
    pub newest: Option<(f64, Option<u64>, DevicePoses)>,
    pub grid_origin_s: f64,
    pub next_on_grid: u64,
    pub next_index: u64,
    pub restart_next: bool,
}

impl std::fmt::Debug for Resampler {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Resampler")
            .field("max_gap_s", &self.max_gap_s)
            .field("newest", &self.newest)
            .field("grid_origin_s", &self.grid_origin_s)
            .field("next_on_grid", &self.next_on_grid)
            .field("next_index", &self.next_index)
            .finish_non_exhaustive()
    }
}

impl Default for Resampler {
    fn default() -> Self {
        Self::new(DEFAULT_MAX_GAP_S)
    }
}

impl Resampler {
    /// `max_gap_s` should span a few device sample intervals: below one interval every sample
    /// is a gap and every tick a reset tick.
    pub fn new(max_gap_s: f64) -> Self {
        Resampler {
            max_gap_s,
            newest: None,
            grid_origin_s: 0.0,
            next_on_grid: 0,
            next_index: 0,
            restart_next: false,
            ticks: Vec::with_capacity(4),
        }
    }

    pub fn state(&self) -> ResamplerState {
        ResamplerState {
            newest: self.newest.map(|s| (s.time_s, s.seq, s.poses)),
            grid_origin_s: self.grid_origin_s,
            next_on_grid: self.next_on_grid,
            next_index: self.next_index,
            restart_next: self.restart_next,
        }
    }

    /// A resampler that goes on exactly where the one `state` was taken from stopped.
    pub fn restored(max_gap_s: f64, state: &ResamplerState) -> Self {
        Resampler {
            newest: state
                .newest
                .map(|(time_s, seq, poses)| Sample { time_s, seq, poses }),
            grid_origin_s: state.grid_origin_s,
            next_on_grid: state.next_on_grid,
            next_index: state.next_index,
            restart_next: state.restart_next,
            ..Resampler::new(max_gap_s)
        }
    }

    /// Index of the next tick this resampler emits.
    pub fn next_index(&self) -> u64 {
        self.next_index
    }

    /// Time of the newest accepted sample: the `previous_time_s` for [`crate::frame::validate`].
    pub fn last_time_s(&self) -> Option<f64> {
        self.newest.map(|s| s.time_s)
    }

    /// Adds a sample and returns the ticks it completes (usually 0 or 1, in order).
    ///
    /// A frame not after the newest sample (which `validate` with [`Resampler::last_time_s`]
    /// rules out) is ignored and yields nothing.
    pub fn push(&mut self, frame: &ValidFrame) -> &[Tick] {
        self.ticks.clear();
        let time_s = frame.time_s();
        let previous = match self.newest {
            Some(p) if time_s <= p.time_s => return &self.ticks,
            previous => previous,
        };
        let sample = Sample {
            time_s,
            seq: frame.seq(),
            poses: complete(frame, previous.map(|p| p.poses)),
        };
        match previous {
            Some(p) if time_s - p.time_s <= self.max_gap_s && !self.restart_next => {
                self.emit_between(&p, &sample)
            }
            _ => {
                self.grid_origin_s = time_s;
                self.next_on_grid = 0;
                self.emit(time_s, &sample, true, sample.poses);
            }
        }
        self.newest = Some(sample);
        self.restart_next = false;
        &self.ticks
    }

    /// Makes the next sample start a new grid with a `reset` tick, as after a gap, instead of
    /// being interpolated from the newest one (whose poses were read differently, for
    /// example before a calibration). Tick indices go on; time still has to increase.
    pub fn restart_history(&mut self) {
        self.restart_next = true;
    }

    fn tick_time(&self) -> f64 {
        self.grid_origin_s + self.next_on_grid as f64 / TICK_RATE_HZ
    }

    fn emit_between(&mut self, from: &Sample, to: &Sample) {
        let span = to.time_s - from.time_s;
        loop {
            let t = self.tick_time();
            if t > to.time_s + TICK_TOLERANCE_S {
                break;
            }
            let alpha = ((t - from.time_s) / span).clamp(0.0, 1.0);
            self.emit(t, to, false, interpolate(&from.poses, &to.poses, alpha));
        }
    }

    fn emit(&mut self, time_s: f64, newest: &Sample, reset: bool, poses: DevicePoses) {
        self.ticks.push(Tick {
            index: self.next_index,
            time_s,
            covers_seq: newest.seq,
            reset,
            poses,
        });
        self.next_index += 1;
        self.next_on_grid += 1;
    }
}

/// Fills the devices a frame lacks from the previous sample (held), or the never-seen defaults.
fn complete(frame: &ValidFrame, previous: Option<DevicePoses>) -> DevicePoses {
    let head = frame.head();
    let idle_imu = ImuReading {
        rotation: DQuat::IDENTITY,
        acceleration: DVec3::ZERO,
    };
    let held = previous.unwrap_or_else(|| DevicePoses {
        head,
        left_hand: unseen_hand(&head, 1.0),
        right_hand: unseen_hand(&head, -1.0),
        left_leg: idle_imu,
        right_leg: idle_imu,
        pelvis: idle_imu,
    });
    DevicePoses {
        head,
        left_hand: frame.left_hand().unwrap_or(held.left_hand),
        right_hand: frame.right_hand().unwrap_or(held.right_hand),
        left_leg: frame.left_leg().unwrap_or(held.left_leg),
        right_leg: frame.right_leg().unwrap_or(held.right_leg),
        pelvis: frame.pelvis().unwrap_or(held.pelvis),
    }
}

/// A hanging hand beside the head, upright and facing the head's heading; `side` is +1 for
/// left, -1 for right.
fn unseen_hand(head: &WorldPose, side: f64) -> WorldPose {
    let horizontal = |v: DVec3| DVec3::new(v.x, v.y, 0.0).try_normalize();
    // Looking straight up or down leaves no heading in the gaze; the crown then points forward.
    let forward = horizontal(head.rotation * DVec3::Z)
        .or_else(|| horizontal(head.rotation * DVec3::Y))
        .unwrap_or(DVec3::Y);
    let left = DVec3::Z.cross(forward);
    let offset = UNSEEN_HAND_OFFSET;
    WorldPose {
        position: head.position + side * offset.x * left + offset.y * forward + offset.z * DVec3::Z,
        rotation: DQuat::from_mat3(&DMat3::from_cols(left, DVec3::Z, forward)),
    }
}

fn interpolate(a: &DevicePoses, b: &DevicePoses, alpha: f64) -> DevicePoses {
    let pose = |a: &WorldPose, b: &WorldPose| WorldPose {
        position: a.position.lerp(b.position, alpha),
        rotation: a.rotation.slerp(b.rotation, alpha).normalize(),
    };
    let imu = |a: &ImuReading, b: &ImuReading| ImuReading {
        rotation: a.rotation.slerp(b.rotation, alpha).normalize(),
        acceleration: a.acceleration.lerp(b.acceleration, alpha),
    };
    DevicePoses {
        head: pose(&a.head, &b.head),
        left_hand: pose(&a.left_hand, &b.left_hand),
        right_hand: pose(&a.right_hand, &b.right_hand),
        left_leg: imu(&a.left_leg, &b.left_leg),
        right_leg: imu(&a.right_leg, &b.right_leg),
        pelvis: imu(&a.pelvis, &b.pelvis),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::convention::Convention;
    use crate::frame::{validate, Frame, InputSettings, TrackedPose};

    fn zup() -> InputSettings {
        InputSettings {
            convention: Convention::ZUp,
            ..Default::default()
        }
    }

    /// A z-up frame whose head moves along x at 1 m/s and whose left hand sits still at x = 5.
    fn frame(time_s: f64, with_left_hand: bool) -> ValidFrame {
        let pose = |x: f64| TrackedPose {
            position: [x as f32, 0.0, 1.6],
            orientation: [0.0, 0.0, 0.0, 1.0],
            tracked: true,
        };
        let raw = Frame {
            time_s,
            seq: Some((time_s * 1000.0) as u64),
            head: Some(pose(time_s)),
            left_hand: with_left_hand.then(|| pose(5.0)),
            right_hand: None,
            left_leg_imu: None,
            right_leg_imu: None,
            pelvis_imu: None,
        };
        validate(&raw, &zup(), None).unwrap()
    }

    fn run(resampler: &mut Resampler, times: &[f64]) -> Vec<Tick> {
        times
            .iter()
            .flat_map(|&t| resampler.push(&frame(t, true)).to_vec())
            .collect()
    }

    #[test]
    fn samples_on_the_grid_give_one_tick_each() {
        let times: Vec<f64> = (0..10).map(|k| 0.25 + k as f64 / 60.0).collect();
        let ticks = run(&mut Resampler::default(), &times);
        assert_eq!(ticks.len(), 10);
        for (k, tick) in ticks.iter().enumerate() {
            assert_eq!(tick.index, k as u64);
            assert_eq!(tick.reset, k == 0);
            assert!((tick.time_s - times[k]).abs() < 1e-12);
            assert!((tick.poses.head.position.x - times[k]).abs() < 1e-6);
        }
    }

    #[test]
    fn higher_rates_interpolate_and_never_run_ahead_of_the_newest_sample() {
        let mut resampler = Resampler::default();
        let mut ticks = Vec::new();
        for k in 0..90 {
            let t =
                k as f64 / 90.0 + if k % 2 == 1 { 0.0007 } else { -0.0004 } * (k > 0) as u8 as f64;
            for tick in resampler.push(&frame(t, true)) {
                assert!(
                    tick.time_s <= t + TICK_TOLERANCE_S,
                    "tick {} after newest sample {t}",
                    tick.time_s
                );
                assert_eq!(tick.covers_seq, Some((t * 1000.0) as u64));
                ticks.push(*tick);
            }
        }
        // 0 .. 0.989 s holds ticks 0 .. 59.
        assert_eq!(ticks.len(), 60);
        for (k, tick) in ticks.iter().enumerate() {
            assert!((tick.time_s - k as f64 / 60.0).abs() < 1e-12);
            // The head moves linearly, so interpolation is exact up to f32 input rounding.
            assert!((tick.poses.head.position.x - tick.time_s).abs() < 1e-6);
        }
    }

    #[test]
    fn a_gap_restarts_the_grid_with_a_reset_tick() {
        let mut resampler = Resampler::default();
        let ticks = run(&mut resampler, &[0.0, 1.0 / 60.0, 0.4, 0.4 + 1.0 / 60.0]);
        let times: Vec<f64> = ticks.iter().map(|t| t.time_s).collect();
        let resets: Vec<bool> = ticks.iter().map(|t| t.reset).collect();
        assert_eq!(times.len(), 4);
        assert!((times[2] - 0.4).abs() < 1e-12 && (times[3] - (0.4 + 1.0 / 60.0)).abs() < 1e-12);
        assert_eq!(resets, [true, false, true, false]);
        assert_eq!(
            ticks.iter().map(|t| t.index).collect::<Vec<_>>(),
            [0, 1, 2, 3]
        );
    }

    #[test]
    fn a_gap_shorter_than_the_limit_is_interpolated_across() {
        let ticks = run(&mut Resampler::new(0.25), &[0.0, 0.2]);
        assert_eq!(ticks.len(), 13);
        assert!(ticks[1..].iter().all(|t| !t.reset));
    }

    #[test]
    fn missing_controllers_hold_their_last_pose() {
        let mut resampler = Resampler::default();
        resampler.push(&frame(0.0, true));
        let tick = resampler.push(&frame(1.0 / 60.0, false))[0];
        assert_eq!(
            tick.poses.left_hand.position,
            DVec3::new(5.0, 0.0, 1.6f32 as f64)
        );
    }

    #[test]
    fn a_never_seen_controller_hangs_beside_the_head() {
        let tick = Resampler::default().push(&frame(0.0, false))[0];
        let head = tick.poses.head;
        let hand = tick.poses.left_hand;
        // Identity z-up head: SMPL frame, facing +z (straight up), so the crown gives the heading.
        assert!((hand.position.z - (head.position.z - 0.6)).abs() < 1e-9);
        assert!(((hand.position - head.position).truncate().length() - 0.2).abs() < 1e-9);
        assert!(
            (hand.rotation * DVec3::Y - DVec3::Z).length() < 1e-9,
            "upright"
        );
    }

    #[test]
    fn a_frame_not_after_the_newest_is_ignored() {
        let mut resampler = Resampler::default();
        resampler.push(&frame(0.5, true));
        let before = format!("{resampler:?}");
        assert!(resampler.push(&frame(0.5, true)).is_empty());
        assert_eq!(format!("{resampler:?}"), before);
        assert_eq!(resampler.last_time_s(), Some(0.5));
    }
}
