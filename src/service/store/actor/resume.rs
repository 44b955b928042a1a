//! Sessions that outlive their connection: opening a session from a resume token, and sealing
//! one into a token (`checkpoint` answers, `migrate` notices on a drain).

use tokio::time::Instant;
use tracing::info;

use super::Store;
use crate::protocol::error::ServiceError;
use crate::protocol::snapshot::{new_resume_id, now_unix_ms, Origin};
use crate::protocol::{NoticeKind, Outbound, ResumePoint, StartParams};
use crate::service::auth::Tenant;
use crate::service::metrics::Reason;
use crate::service::rate;
use crate::service::snapshots::{Batch, SnapshotJob};
use crate::service::store::SessionId;
use crate::session::Session;

/// A session ready to be admitted: new, or restored from a resume token.
pub(super) struct Admitted {
    pub params: StartParams,
    pub session: Session,
    /// The session's id on the replica it was taken from, when resumed.
    pub resumed_from: Option<String>,
    /// Its key in the snapshot store: kept from the snapshot, or new.
    pub resume_id: Option<String>,
}

impl Store {
    /// The session `params` asks for: a new one, or the one its resume token carries (which
    /// must verify, be unexpired, be `tenant`'s and be for this model and body model).
    pub(super) fn admit(
        &self,
        params: StartParams,
        tenant: Option<&Tenant>,
    ) -> Result<Admitted, ServiceError> {
        let backlog = self.parts.limits.max_session_backlog;
        let stored = self.parts.snapshots.is_some();
        let Some(token) = &params.resume_token else {
            return Ok(Admitted {
                session: Session::new(params.session_config(backlog), self.state_len),
                params,
                resumed_from: None,
                resume_id: stored.then(new_resume_id),
            });
        };
        let tenant = tenant.map_or("", |t| t.name.as_str());
        let restored = self
            .parts
            .sealer
            .open(token, tenant, now_unix_ms())
            .map_err(ServiceError::ResumeRefused)?;
        let config = restored.params.session_config(backlog);
        let session = Session::restore(config, self.state_len, restored.state)?;
        Ok(Admitted {
            params: restored.params,
            session,
            resumed_from: Some(restored.origin_session_id),
            resume_id: stored.then(|| restored.resume_id.unwrap_or_else(new_resume_id)),
        })
    }

    /// Sends session `id` a notice with its resume token, as it stands now; the caller makes
    /// sure no model call holds its state.
    pub(super) fn send_resume_point(&mut self, id: SessionId, kind: NoticeKind) {
        let Some(live) = self.sessions.get(&id) else {
            return;
        };
        let Some(state) = live.session.snapshot() else {
            return;
        };
        let session_id = id.to_string();
        let origin = Origin {
            session_id: &session_id,
            tenant: live.tenant.as_ref().map_or("", |t| t.name.as_str()),
            params: &live.params,
            resume_id: live.resume_id.as_deref(),
        };
        let token = self.parts.sealer.seal(&origin, &state, now_unix_ms());
        let metrics = &self.parts.metrics;
        metrics.resume_tokens.inc();
        metrics.resume_token_bytes.observe(token.token.len() as f64);
        let message = match kind {
            NoticeKind::Migrate => "server draining: reconnect to the same address and start \
                                    with resume_token; the session continues at tick_index"
                .to_owned(),
            _ => "resume_token continues this session from tick_index".to_owned(),
        };
        live.span.in_scope(|| {
            info!(
                kind = kind.name(),
                tick = token.tick_index,
                "resume token sealed"
            )
        });
        let point = ResumePoint {
            kind,
            message,
            token,
        };
        self.send_or_retire(id, Outbound::Resume(Box::new(point)));
    }

    /// A `checkpoint`: answered now, or once the model call holding the state returns; one
    /// beyond the session's budget is refused (the session goes on).
    pub(super) fn on_checkpoint(&mut self, id: SessionId) {
        let Some(live) = self.sessions.get_mut(&id) else {
            return;
        };
        let now = Instant::now();
        if !live.checkpoint_budget.has_token(now) {
            self.parts.metrics.checkpoints_refused.inc();
            let error = ServiceError::RateLimited(format!(
                "at most {} checkpoints at once and {} a second; this one is not answered, the \
                 session goes on",
                rate::CHECKPOINT_BURST,
                rate::MAX_CHECKPOINT_RATE
            ));
            return self.send_or_retire(id, Outbound::Error(error));
        }
        live.checkpoint_budget.spend(1.0, now);
        if live.in_flight {
            live.checkpoints_wanted += 1;
        } else {
            self.send_resume_point(id, NoticeKind::Checkpoint);
        }
    }

    /// A draining server hands its sessions over only when another replica can read their
    /// tokens.
    pub(super) fn migrates(&self) -> bool {
        self.parts.sealer.keys.shared()
    }
}

/// A session's snapshot on its way to the writer, and the frames it covers.
pub(super) struct Taken {
    id: SessionId,
    frames: u64,
    job: SnapshotJob,
}

impl Store {
    /// One interval of the snapshot store: every session with new frames, and the sessions
    /// that ended for good, to the writer task. A session a model call holds is snapshotted
    /// when the call returns (`Live::snapshot_wanted`): under load a session can be in a call
    /// at nearly every interval, and would otherwise never be written.
    pub(super) fn snapshot_all(&mut self) {
        if self.parts.snapshots.is_none() {
            return;
        }
        let mut write = std::mem::take(&mut self.late_snapshots);
        let ids: Vec<SessionId> = self.sessions.keys().copied().collect();
        for id in ids {
            let Some(live) = self.sessions.get_mut(&id) else {
                continue;
            };
            if live.resume_id.is_none() || !live.has_new_frames() {
                continue;
            }
            if live.in_flight {
                live.snapshot_wanted = true;
            } else if let Some(taken) = self.take_snapshot(id) {
                write.retain(|t| t.id != id);
                write.push(taken);
            }
        }
        let delete = std::mem::take(&mut self.ended_snapshots);
        if let Err(write) = self.send_snapshots(write, delete) {
            // The writer is still on the last batch (Redis slow): skip this interval; the
            // sessions are taken again at the next.
            self.parts
                .metrics
                .snapshots_skipped
                .get_or_create(&Reason::of("writer_busy"))
                .inc_by(write.len() as u64);
        }
    }

    /// `id`'s state now, for the writer as soon as it is free: the model call that held it
    /// returned with a snapshot wanted, or the session is handed over (its `migrate` notice
    /// may never reach a client whose connection breaks, which then resumes by id).
    pub(super) fn snapshot_soon(&mut self, id: SessionId) {
        if self.parts.snapshots.is_none() {
            return;
        }
        let Some(taken) = self.take_snapshot(id) else {
            return;
        };
        self.late_snapshots.retain(|t| t.id != id);
        self.late_snapshots.push(taken);
        let late = std::mem::take(&mut self.late_snapshots);
        if let Err(late) = self.send_snapshots(late, Vec::new()) {
            self.late_snapshots = late;
        }
    }

    /// Forgets a session's snapshot not yet written: it ended for good.
    pub(super) fn drop_late_snapshot(&mut self, id: SessionId) {
        self.late_snapshots.retain(|t| t.id != id);
    }

    fn take_snapshot(&self, id: SessionId) -> Option<Taken> {
        let live = self.sessions.get(&id)?;
        Some(Taken {
            id,
            frames: live.session.accepted_frames(),
            job: SnapshotJob {
                resume_id: live.resume_id.clone()?,
                session_id: id.to_string(),
                tenant: live
                    .tenant
                    .as_ref()
                    .map_or(String::new(), |t| t.name.clone()),
                params: live.params.clone(),
                state: live.session.snapshot()?,
            },
        })
    }

    /// Hands the writer one batch; the writes back when it is still busy with the last
    /// (the deletes are kept for the next batch).
    fn send_snapshots(&mut self, write: Vec<Taken>, delete: Vec<String>) -> Result<(), Vec<Taken>> {
        if write.is_empty() && delete.is_empty() {
            return Ok(());
        }
        let Some(snapshots) = &self.parts.snapshots else {
            return Ok(());
        };
        let covered: Vec<(SessionId, u64)> = write.iter().map(|t| (t.id, t.frames)).collect();
        let batch = Batch {
            write: write.into_iter().map(|t| t.job).collect(),
            delete,
        };
        match snapshots.batches.try_send(batch) {
            Ok(()) => {
                for (id, frames) in covered {
                    if let Some(live) = self.sessions.get_mut(&id) {
                        live.snapshot_frames = Some(frames);
                    }
                }
                Ok(())
            }
            Err(refused) => {
                let batch = refused.into_inner();
                self.ended_snapshots.extend(batch.delete);
                let write = covered
                    .into_iter()
                    .zip(batch.write)
                    .map(|((id, frames), job)| Taken { id, frames, job })
                    .collect();
                Err(write)
            }
        }
    }
}

/// The next tick of an optional timer; never, without one.
pub(super) async fn tick(timer: &mut Option<tokio::time::Interval>) {
    match timer {
        Some(timer) => {
            timer.tick().await;
        }
        None => std::future::pending().await,
    }
}
