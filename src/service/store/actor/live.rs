//! A live session as the store actor keeps it, and why one is freed.

use std::collections::VecDeque;
use std::sync::Arc;

use tokio::time::Instant;
use tracing::Span;

use crate::protocol::error::ServiceError;
use crate::protocol::{Outbound, StartParams};
use crate::service::auth::Tenant;
use crate::service::batch_wait::ReadyMark;
use crate::service::rate::TokenBucket;
use crate::service::recorder::Recording;
use crate::service::store::{Outlet, Undeliverable};
use crate::service::vmc::VmcStream;
use crate::session::Session;

/// A live session as the store keeps it.
pub(super) struct Live {
    pub(super) params: StartParams,
    pub(super) session: Session,
    pub(super) out: Outlet,
    pub(super) span: Span,
    /// When each pending tick became ready, oldest first.
    pub(super) ready_at: VecDeque<ReadyMark>,
    pub(super) in_flight: bool,
    pub(super) queued: bool,
    pub(super) ending: bool,
    /// Why the client's stream broke, when it did on a message it could not skip.
    pub(super) end_error: Option<ServiceError>,
    pub(super) opened: Instant,
    pub(super) last_frame: Instant,
    pub(super) ticks_sent: u64,
    /// Wall-clock budgets of frames and ticks (`rate`).
    pub(super) frame_budget: TokenBucket,
    pub(super) tick_budget: TokenBucket,
    /// The client was told it is rate limited and frames are being dropped: one error per
    /// episode, or a flood of frames would become a flood of errors.
    pub(super) rate_limited: bool,
    pub(super) tenant: Option<Arc<Tenant>>,
    /// `checkpoint`s that arrived while a model call held the state: each is answered when it
    /// returns (at most the checkpoint budget's burst).
    pub(super) checkpoints_wanted: u32,
    /// Wall-clock budget of `checkpoint` answers (`rate::MAX_CHECKPOINT_RATE`).
    pub(super) checkpoint_budget: TokenBucket,
    /// Ending to move to another replica (a drain or a hand-over): closes as draining, with a
    /// `migrate` notice first where another replica can resume it.
    pub(super) handing_over: bool,
    /// Its key in the snapshot store (`--snapshot-store`).
    pub(super) resume_id: Option<String>,
    /// Frames accepted when its snapshot was last handed to the writer: unchanged sessions
    /// are not written again.
    pub(super) snapshot_frames: Option<u64>,
    /// An interval's snapshot found a model call holding the state: taken when it returns.
    pub(super) snapshot_wanted: bool,
    /// `--record-dir`: what the session takes and how it is stepped, for replay.
    pub(super) recording: Option<Recording>,
    /// `start.output.vmc_target`: where its poses also go as VMC.
    pub(super) vmc: Option<VmcStream>,
}

impl Live {
    pub(super) fn pending(&self) -> usize {
        self.session.pending_ticks()
    }

    /// Frames accepted since its last snapshot went to the writer.
    pub(super) fn has_new_frames(&self) -> bool {
        let frames = self.session.accepted_frames();
        frames > 0 && self.snapshot_frames != Some(frames)
    }

    /// Queues `message`, keeping room for the final `Close`.
    pub(super) fn send(&self, message: Outbound) -> Result<(), Retire> {
        self.out.send(message).map_err(|why| match why {
            Undeliverable::Gone => Retire::Gone,
            Undeliverable::Full(queued) => Retire::Error(ServiceError::SlowConsumer(queued)),
        })
    }
}

/// Why a session is freed.
#[derive(Debug)]
pub(super) enum Retire {
    Finished,
    Idle,
    Draining,
    Gone,
    Error(ServiceError),
}

impl Retire {
    pub(super) fn reason(&self) -> &'static str {
        match self {
            Retire::Finished => "ended",
            Retire::Idle => "idle_timeout",
            Retire::Draining => "draining",
            Retire::Gone => "disconnected",
            Retire::Error(e) => e.reason(),
        }
    }
}
