//! Session snapshots (`hmdposer-session/1`) and the resume tokens that carry them: a session's
//! start parameters and whole state, signed with HMAC-SHA256 under a key the replicas share,
//! valid until an expiry, and only for the same model and body model.

use base64::Engine as _;
use prost::Message as _;
use ring::hmac;

use super::proto as pb;
use super::{inbound_from_proto, scenario_to_proto, start_to_proto, Inbound, StartParams};
use crate::features::FEATURE_LEN;
use crate::frame::ValidFrame;
use crate::model::LstmState;
use crate::mounts::{MountOffsets, RigidOffset};
use crate::resample::ResamplerState;
use crate::session::flat::{self, POSE_VALUES};
use crate::session::{SessionState, TickMeta};
use crate::smoothing::Filtered;

/// The snapshot format this build writes and reads.
pub const FORMAT: &str = "hmdposer-session/1";
/// Shortest session key: HMAC-SHA256's own block of strength.
pub const MIN_KEY_BYTES: usize = 32;
/// A resume id: 128 random bits, lower-case hex.
pub const RESUME_ID_HEX: usize = 32;

/// Whether `id` has the form of a resume id (anything else is refused unread).
pub fn is_resume_id(id: &str) -> bool {
    id.len() == RESUME_ID_HEX
        && id
            .bytes()
            .all(|b| b.is_ascii_digit() || (b'a'..=b'f').contains(&b))
}

/// Milliseconds since the Unix epoch: token expiry is wall-clock time, shared across replicas.
pub fn now_unix_ms() -> u64 {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as u64)
}

/// A fresh resume id from the system's random source.
pub fn new_resume_id() -> String {
    use ring::rand::SecureRandom as _;
    let mut bytes = [0u8; RESUME_ID_HEX / 2];
    ring::rand::SystemRandom::new()
        .fill(&mut bytes)
        .expect("the system's random source");
    hex::encode(bytes)
}

const BASE64: base64::engine::GeneralPurpose = base64::engine::general_purpose::URL_SAFE_NO_PAD;

/// The keys resume tokens are signed and checked with. The first signs; every one verifies, so
/// a key can be rotated in by adding it second on every replica, then moving it first.
pub struct SessionKeys {
    keys: Vec<hmac::Key>,
    /// From a file the replicas share (tokens resume anywhere), or this process's own.
    shared: bool,
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum KeyError {
    #[error(
        "the session key file holds no key (one key per line, at least {MIN_KEY_BYTES} bytes)"
    )]
    Empty,
    #[error("session key on line {line} has {bytes} bytes; at least {MIN_KEY_BYTES} are needed (openssl rand -hex 32)")]
    Short { line: usize, bytes: usize },
}

impl SessionKeys {
    /// One key per non-empty line (trailing white space is not part of a key).
    pub fn from_file_contents(contents: &[u8]) -> Result<Self, KeyError> {
        let mut keys = Vec::new();
        for (n, line) in contents.split(|&b| b == b'\n').enumerate() {
            let key = line.trim_ascii_end();
            if key.is_empty() {
                continue;
            }
            if key.len() < MIN_KEY_BYTES {
                return Err(KeyError::Short {
                    line: n + 1,
                    bytes: key.len(),
                });
            }
            keys.push(hmac::Key::new(hmac::HMAC_SHA256, key));
        }
        match keys.is_empty() {
            true => Err(KeyError::Empty),
            false => Ok(SessionKeys { keys, shared: true }),
        }
    }

    /// A random key of this process only: its tokens resume on this replica alone.
    pub fn random() -> Self {
        let rng = ring::rand::SystemRandom::new();
        let key = hmac::Key::generate(hmac::HMAC_SHA256, &rng).expect("the system's random source");
        SessionKeys {
            keys: vec![key],
            shared: false,
        }
    }

    pub fn shared(&self) -> bool {
        self.shared
    }
}

/// What a snapshot must match to be resumed: the network (`Manifest::model_sha256`, the same
/// for every runtime) and the body model (`BodyModel::sha256`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Identity {
    pub model_sha256: String,
    pub body_sha256: String,
}

impl Identity {
    pub fn new(manifest: &crate::model::Manifest, body: &crate::body::BodyModel) -> Identity {
        Identity {
            model_sha256: manifest.model_sha256().to_owned(),
            body_sha256: body.sha256(),
        }
    }
}

/// A resume token, as handed to a client.
#[derive(Debug, Clone, PartialEq)]
pub struct ResumeToken {
    pub token: String,
    /// The first tick a session resumed from it sends.
    pub tick_index: u64,
    pub expires_unix_ms: u64,
    /// `time_s` of the newest frame the session accepted: a resumed client sends the frames
    /// after it.
    pub input_time_s: Option<f64>,
}

/// A snapshot that verified: the session's start parameters and state.
#[derive(Debug, Clone, PartialEq)]
pub struct Restored {
    pub params: StartParams,
    pub state: SessionState,
    /// The session's id where the snapshot was taken.
    pub origin_session_id: String,
    /// Its key in the shared snapshot store, if it had one.
    pub resume_id: Option<String>,
}

/// Why a resume token was refused; nothing of it was loaded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ResumeError {
    #[error("resume token is not a snapshot: {0}")]
    Malformed(String),
    #[error("resume token's signature does not verify with this server's session keys (forged, altered, or signed by a replica with another key)")]
    Forged,
    #[error("resume token expired {0} ms ago")]
    Expired(u64),
    #[error("resume token is for model {theirs}, this server runs {ours}")]
    OtherModel { theirs: String, ours: String },
    #[error("resume token is for body model {theirs}, this server uses {ours}")]
    OtherBody { theirs: String, ours: String },
    #[error("resume token belongs to another tenant")]
    OtherTenant,
    #[error("resume token holds an unusable session: {0}")]
    Unusable(String),
    #[error("no snapshot under this resume_id (ended, expired, or never written)")]
    NotFound,
    #[error("the snapshot store cannot be read: {0}")]
    StoreUnavailable(String),
}

impl ResumeError {
    /// Label value for the refused-sessions metric.
    pub fn reason(&self) -> &'static str {
        match self {
            ResumeError::Malformed(_) => "resume_malformed",
            ResumeError::Forged => "resume_forged",
            ResumeError::Expired(_) => "resume_expired",
            ResumeError::OtherModel { .. } => "resume_other_model",
            ResumeError::OtherBody { .. } => "resume_other_body",
            ResumeError::OtherTenant => "resume_other_tenant",
            ResumeError::Unusable(_) => "resume_unusable",
            ResumeError::NotFound => "resume_not_found",
            ResumeError::StoreUnavailable(_) => "resume_store_unavailable",
        }
    }
}

/// Who may resume a snapshot and how it is sealed.
pub struct Sealer {
    pub keys: SessionKeys,
    pub identity: Identity,
    pub ttl_ms: u64,
}

/// The session being sealed, beyond its state.
pub struct Origin<'a> {
    pub session_id: &'a str,
    /// "" without authentication.
    pub tenant: &'a str,
    pub params: &'a StartParams,
    /// Its key in the shared snapshot store, if any.
    pub resume_id: Option<&'a str>,
}

impl Sealer {
    /// The signed snapshot of a session, valid for the sealer's time to live from `now_unix_ms`.
    pub fn seal(&self, origin: &Origin<'_>, state: &SessionState, now_unix_ms: u64) -> ResumeToken {
        let expires_unix_ms = now_unix_ms.saturating_add(self.ttl_ms);
        let snapshot = to_proto(origin, state, &self.identity, now_unix_ms, expires_unix_ms);
        let bytes = snapshot.encode_to_vec();
        let tag = hmac::sign(&self.keys.keys[0], &bytes);
        let signed = pb::SignedSnapshot {
            snapshot: bytes,
            hmac_sha256: tag.as_ref().to_vec(),
        };
        ResumeToken {
            token: BASE64.encode(signed.encode_to_vec()),
            tick_index: state.next_tick(),
            expires_unix_ms,
            input_time_s: state.resampler.newest.map(|(time_s, _, _)| time_s),
        }
    }

    /// The snapshot in `token`, if it verifies, has not expired, belongs to `tenant` and
    /// matches this server's model and body model. The signature is checked before anything
    /// inside is decoded.
    pub fn open(
        &self,
        token: &str,
        tenant: &str,
        now_unix_ms: u64,
    ) -> Result<Restored, ResumeError> {
        let malformed = |what: &str| ResumeError::Malformed(what.to_owned());
        let bytes = BASE64
            .decode(token.trim())
            .map_err(|_| malformed("not base64url (unpadded)"))?;
        let signed = pb::SignedSnapshot::decode(bytes.as_slice())
            .map_err(|_| malformed("not a signed snapshot"))?;
        let verified = self
            .keys
            .keys
            .iter()
            .any(|key| hmac::verify(key, &signed.snapshot, &signed.hmac_sha256).is_ok());
        if !verified {
            return Err(ResumeError::Forged);
        }
        let s = pb::SessionSnapshot::decode(signed.snapshot.as_slice())
            .map_err(|_| malformed("signed, but not a session snapshot"))?;
        if s.format != FORMAT {
            return Err(ResumeError::Unusable(format!(
                "format {:?}, this server reads {FORMAT}",
                s.format
            )));
        }
        if now_unix_ms > s.expires_unix_ms {
            return Err(ResumeError::Expired(now_unix_ms - s.expires_unix_ms));
        }
        if s.model_sha256 != self.identity.model_sha256 {
            return Err(ResumeError::OtherModel {
                theirs: s.model_sha256,
                ours: self.identity.model_sha256.clone(),
            });
        }
        if s.body_sha256 != self.identity.body_sha256 {
            return Err(ResumeError::OtherBody {
                theirs: s.body_sha256,
                ours: self.identity.body_sha256.clone(),
            });
        }
        if s.tenant != tenant {
            return Err(ResumeError::OtherTenant);
        }
        from_proto(s)
    }
}

fn to_proto(
    origin: &Origin<'_>,
    state: &SessionState,
    identity: &Identity,
    issued_unix_ms: u64,
    expires_unix_ms: u64,
) -> pb::SessionSnapshot {
    let mut start = start_to_proto(origin.params);
    start.resume_token.clear();
    start.resume_id.clear();
    let r = &state.resampler;
    let (tracked, imu, heading) = state.mounts.to_raw();
    let mut mounts = Vec::with_capacity(45);
    for offset in tracked {
        mounts.extend(flat::world_pose(&crate::frame::WorldPose {
            position: offset.translation,
            rotation: offset.rotation,
        }));
    }
    for q in imu.iter().chain(&heading) {
        mounts.extend(q.to_array());
    }
    pb::SessionSnapshot {
        format: FORMAT.to_owned(),
        model_sha256: identity.model_sha256.clone(),
        body_sha256: identity.body_sha256.clone(),
        issued_unix_ms,
        expires_unix_ms,
        session_id: origin.session_id.to_owned(),
        tenant: origin.tenant.to_owned(),
        resume_id: origin.resume_id.unwrap_or_default().to_owned(),
        start: Some(start),
        scenario: scenario_to_proto(state.scenario) as i32,
        mounts,
        fixed_betas: state.fixed_betas.map(|b| b.to_vec()).unwrap_or_default(),
        explicit_mounts: state.explicit_mounts.to_vec(),
        resampler: Some(pb::SnapshotResampler {
            newest: r.newest.map(|(time_s, seq, poses)| pb::SnapshotSample {
                time_s,
                seq,
                poses: flat::device_poses(&poses),
            }),
            grid_origin_s: r.grid_origin_s,
            next_on_grid: r.next_on_grid,
            next_index: r.next_index,
            restart_next: r.restart_next,
        }),
        feature_history: state
            .feature_history
            .as_ref()
            .map(flat::device_poses)
            .unwrap_or_default(),
        lstm_h: state.lstm.h.clone(),
        lstm_c: state.lstm.c.clone(),
        betas: state.betas.to_vec(),
        accepted_frames: state.accepted_frames,
        last_frame: state.last_frame.as_ref().map(frame_to_proto),
        smoothing: state
            .smoothing
            .as_ref()
            .map(Filtered::to_flat)
            .unwrap_or_default(),
        queue: state
            .queue
            .iter()
            .map(|(features, meta)| pb::SnapshotTick {
                features: features.to_vec(),
                index: meta.index,
                time_s: meta.time_s,
                covers_seq: meta.covers_seq,
                frame_number: meta.frame_number,
                head_position: meta.head_position.to_array().to_vec(),
            })
            .collect(),
    }
}

fn frame_to_proto(f: &ValidFrame) -> pb::SnapshotFrame {
    let pose = |p: Option<crate::frame::WorldPose>| {
        p.map(|p| flat::world_pose(&p).to_vec()).unwrap_or_default()
    };
    let imu = |r: Option<crate::frame::ImuReading>| {
        r.map(|r| flat::imu_reading(&r).to_vec())
            .unwrap_or_default()
    };
    pb::SnapshotFrame {
        time_s: f.time_s(),
        seq: f.seq(),
        head: pose(Some(f.head())),
        left_hand: pose(f.left_hand()),
        right_hand: pose(f.right_hand()),
        left_leg: imu(f.left_leg()),
        right_leg: imu(f.right_leg()),
        pelvis: imu(f.pelvis()),
    }
}

fn unusable(what: &str) -> ResumeError {
    ResumeError::Unusable(format!("{what} has the wrong number of values"))
}

/// `v` as an array of exactly `N`, or `what` is unusable.
fn exactly<T: Copy, const N: usize>(v: &[T], what: &str) -> Result<[T; N], ResumeError> {
    v.try_into().map_err(|_| unusable(what))
}

/// `None` for no values, `Some` for exactly `N`.
fn optional<T: Copy, const N: usize>(v: &[T], what: &str) -> Result<Option<[T; N]>, ResumeError> {
    match v.is_empty() {
        true => Ok(None),
        false => exactly(v, what).map(Some),
    }
}

fn from_proto(s: pb::SessionSnapshot) -> Result<Restored, ResumeError> {
    let start = s
        .start
        .ok_or_else(|| ResumeError::Unusable("no start".into()))?;
    let message = pb::ClientMessage {
        message: Some(pb::client_message::Message::Start(start)),
    };
    let params = match inbound_from_proto(message) {
        Ok(Inbound::Start(params)) => params,
        Ok(_) => unreachable!("a start message decodes to a start"),
        Err(e) => return Err(ResumeError::Unusable(e.to_string())),
    };
    let scenario = super::protobuf::scenario_from_proto(s.scenario)
        .map_err(|e| ResumeError::Unusable(e.to_string()))?;
    let mounts: [f64; 45] = exactly(&s.mounts, "mounts")?;
    let pose_at = |i: usize| -> [f64; POSE_VALUES] { std::array::from_fn(|k| mounts[i * 7 + k]) };
    let quat_at =
        |i: usize| glam::DQuat::from_array(std::array::from_fn(|k| mounts[21 + i * 4 + k]));
    let tracked = [0, 1, 2].map(|i| {
        let p = flat::world_pose_from(&pose_at(i));
        RigidOffset {
            translation: p.position,
            rotation: p.rotation,
        }
    });
    let mounts = MountOffsets::from_raw(tracked, [0, 1, 2].map(quat_at), [3, 4, 5].map(quat_at));
    let device_poses =
        |v: &[f64], what: &str| flat::device_poses_from(v).ok_or_else(|| unusable(what));
    let r = s.resampler.unwrap_or_default();
    let newest = match r.newest {
        None => None,
        Some(n) => Some((n.time_s, n.seq, device_poses(&n.poses, "resampler")?)),
    };
    let feature_history = match s.feature_history.is_empty() {
        true => None,
        false => Some(device_poses(&s.feature_history, "feature_history")?),
    };
    let queue = s
        .queue
        .iter()
        .map(|t| {
            let features: [f32; FEATURE_LEN] = exactly(&t.features, "queue")?;
            let head: [f64; 3] = exactly(&t.head_position, "queue")?;
            let meta = TickMeta {
                index: t.index,
                time_s: t.time_s,
                covers_seq: t.covers_seq,
                frame_number: t.frame_number,
                head_position: glam::DVec3::from_array(head),
            };
            Ok((features, meta))
        })
        .collect::<Result<Vec<_>, ResumeError>>()?;
    let last_frame = s.last_frame.as_ref().map(frame_from_proto).transpose()?;
    let state = SessionState {
        scenario,
        mounts,
        fixed_betas: optional(&s.fixed_betas, "fixed_betas")?,
        explicit_mounts: exactly(&s.explicit_mounts, "explicit_mounts")?,
        resampler: ResamplerState {
            newest,
            grid_origin_s: r.grid_origin_s,
            next_on_grid: r.next_on_grid,
            next_index: r.next_index,
            restart_next: r.restart_next,
        },
        feature_history,
        queue,
        lstm: LstmState {
            h: s.lstm_h,
            c: s.lstm_c,
        },
        betas: exactly(&s.betas, "betas")?,
        accepted_frames: s.accepted_frames,
        last_frame,
        smoothing: match s.smoothing.is_empty() {
            true => None,
            false => Some(Filtered::from_flat(&s.smoothing).ok_or_else(|| unusable("smoothing"))?),
        },
    };
    Ok(Restored {
        params,
        state,
        origin_session_id: s.session_id,
        resume_id: is_resume_id(&s.resume_id).then_some(s.resume_id),
    })
}

fn frame_from_proto(f: &pb::SnapshotFrame) -> Result<ValidFrame, ResumeError> {
    let pose = |v: &[f64]| -> Result<_, ResumeError> {
        Ok(optional(v, "last_frame")?.map(|p| flat::world_pose_from(&p)))
    };
    let imu = |v: &[f64]| -> Result<_, ResumeError> {
        Ok(optional(v, "last_frame")?.map(|p| flat::imu_reading_from(&p)))
    };
    let head = pose(&f.head)?.ok_or_else(|| unusable("last_frame"))?;
    Ok(ValidFrame::restored(
        f.time_s,
        f.seq,
        head,
        [pose(&f.left_hand)?, pose(&f.right_hand)?],
        [imu(&f.left_leg)?, imu(&f.right_leg)?, imu(&f.pelvis)?],
    ))
}
