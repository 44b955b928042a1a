//! The store actor: the one task that owns every live session. Here: admission, frames,
//! calibration, draining and retirement; `ticking`: batches to the model workers and their
//! poses back in tick order.

use std::collections::{HashMap, VecDeque};
use std::sync::Arc;

use tokio::sync::{mpsc, oneshot};
use tokio::time::{Duration, Instant};
use tracing::{info, warn};

use crate::calibration::Calibration;
use crate::features::FEATURE_LEN;
use crate::frame::Frame;
use crate::model::StepOutput;
use crate::protocol::error::ServiceError;
use crate::protocol::{
    describe_calibration, Accepted, Closing, NoticeKind, Outbound, PoseMessage, StartParams,
    Timings,
};
use crate::service::auth::Tenant;
use crate::service::batch_wait::{BusyClock, Pacer, ReadyMark};
use crate::service::batcher::{BatchPolicy, ReadyQueue, WaitPlan};
use crate::service::metrics::Reason;
use crate::service::rate::{self, TokenBucket};
use crate::service::vmc::VmcStream;
use crate::service::worker::{Event, Job, JobDone, JobItem, WorkerPool};
use crate::session::SessionError;

use super::{
    Command, Health, Outlet, SessionId, StoreHandle, StoreParts, COMMAND_CAPACITY, STUCK_AFTER,
};

// Model calls: planning batches, handing them to the workers, delivering their poses.
mod ticking;
// Resume tokens: sessions restored from them, and sealed into them.
mod resume;
// The session record and why one is freed.
mod live;

use live::{Live, Retire};

/// Starts the worker threads and the store task.
pub fn spawn(parts: StoreParts) -> std::io::Result<(StoreHandle, tokio::task::JoinHandle<()>)> {
    let (events_tx, events) = mpsc::unbounded_channel();
    let state_len = parts.model.state_len();
    let policy = BatchPolicy {
        max_batch: parts.limits.max_batch,
        max_wait: parts.limits.max_wait,
        latency_budget: parts.limits.latency_budget,
        max_chunk: parts.limits.max_chunk,
        min_shared: crate::service::batcher::MIN_SHARED_BATCH,
    };
    // No worker is ready yet: ticks that wait now wait for a worker.
    let mut busy_clock = BusyClock::default();
    busy_clock.set(true, Instant::now());
    let pool = WorkerPool::start(
        Arc::clone(&parts.model),
        parts.limits.workers,
        policy.plan_sizes(),
        state_len,
        events_tx,
    )?;
    let snapshot_store = parts.snapshots.clone();
    let (commands_tx, commands) = mpsc::channel(COMMAND_CAPACITY);
    let (control_tx, control) = mpsc::unbounded_channel();
    let store = Store {
        pacer: Pacer::new(&policy),
        busy_clock,
        policy,
        sessions: HashMap::new(),
        ready: ReadyQueue::default(),
        idle_workers: Vec::new(),
        failed_workers: 0,
        pool: Some(pool),
        state_len,
        next_id: 0,
        queued_ticks: 0,
        draining: None,
        busy_since: vec![None; parts.limits.workers],
        tenant_sessions: HashMap::new(),
        ended_snapshots: Vec::new(),
        late_snapshots: Vec::new(),
        parts,
    };
    let task = tokio::spawn(store.run(commands, control, events));
    Ok((
        StoreHandle {
            snapshot_store: snapshot_store.map(|s| s.store),
            commands: commands_tx,
            control: control_tx,
        },
        task,
    ))
}

struct Store {
    parts: StoreParts,
    policy: BatchPolicy,
    /// How long ready ticks wait for partners, from the load (`batch_wait`).
    pacer: Pacer,
    /// Time with every worker busy: splits a tick's wait into batching and queueing.
    busy_clock: BusyClock,
    sessions: HashMap<SessionId, Live>,
    ready: ReadyQueue,
    idle_workers: Vec<usize>,
    failed_workers: usize,
    pool: Option<WorkerPool>,
    state_len: usize,
    next_id: u64,
    /// Ready ticks of all sessions not yet handed to a worker.
    queued_ticks: usize,
    draining: Option<Vec<oneshot::Sender<()>>>,
    /// When each worker's current model call was handed over (None: idle).
    busy_since: Vec<Option<Instant>>,
    /// Open sessions per tenant name.
    tenant_sessions: HashMap<String, usize>,
    /// Resume ids of sessions that ended for good, to delete from the snapshot store.
    ended_snapshots: Vec<String>,
    /// Snapshots taken between intervals, waiting for the writer to be free.
    late_snapshots: Vec<resume::Taken>,
}

impl Store {
    async fn run(
        mut self,
        mut commands: mpsc::Receiver<Command>,
        mut control: mpsc::UnboundedReceiver<Command>,
        mut events: mpsc::UnboundedReceiver<Event>,
    ) {
        // An idle session closes at most a second after its time-out (one scan of the
        // sessions a second is cheap next to the ticks they cost).
        let reap_every = (self.parts.limits.idle_timeout / 4)
            .clamp(Duration::from_millis(10), Duration::from_secs(1));
        let mut reaper = tokio::time::interval(reap_every);
        reaper.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
        let mut snapshot_timer = self.parts.snapshots.as_ref().map(|s| {
            let mut timer = tokio::time::interval(s.interval);
            timer.set_missed_tick_behavior(tokio::time::MissedTickBehavior::Delay);
            timer
        });
        let (mut commands_open, mut control_open) = (true, true);
        while commands_open || control_open {
            let deadline = (!self.idle_workers.is_empty())
                .then(|| self.ready.deadline(&self.pacer.current()))
                .flatten();
            tokio::select! {
                biased;
                Some(event) = events.recv() => self.on_event(event),
                command = control.recv(), if control_open => match command {
                    Some(command) => self.on_command(command),
                    None => control_open = false,
                },
                command = commands.recv(), if commands_open => match command {
                    Some(command) => self.on_command(command),
                    None => commands_open = false,
                },
                _ = tokio::time::sleep_until(deadline.unwrap_or_else(Instant::now)),
                    if deadline.is_some() => {}
                _ = reaper.tick() => self.reap(),
                _ = resume::tick(&mut snapshot_timer) => self.snapshot_all(),
            }
            self.dispatch();
            self.finish_drain();
        }
        // Joining the worker threads blocks until their current call ends.
        if let Some(pool) = self.pool.take() {
            let _ = tokio::task::spawn_blocking(move || drop(pool)).await;
        }
    }

    fn on_command(&mut self, command: Command) {
        match command {
            Command::Open {
                params,
                out,
                tenant,
                reply,
            } => self.open(*params, out, tenant, reply),
            Command::Frame {
                id,
                frame,
                received,
            } => self.on_frame(id, &frame, received),
            Command::Calibrate { id, calibration } => self.on_calibrate(id, &calibration),
            Command::Checkpoint { id } => self.on_checkpoint(id),
            Command::Reject { id, error } => self.reject_frame(id, error),
            Command::End { id, error } => {
                if let Some(live) = self.sessions.get_mut(&id) {
                    live.ending = true;
                    live.end_error = live.end_error.take().or(error);
                    self.finish_if_done(id);
                }
            }
            Command::Disconnected { id } => self.retire(id, Retire::Gone),
            Command::Drain { done } => self.drain(done),
            Command::HandOver { reply } => {
                let _ = reply.send(self.hand_over());
            }
            Command::Health { reply } => {
                let now = Instant::now();
                let stuck_workers = (0..self.busy_since.len())
                    .filter(|&w| {
                        self.busy_since[w].is_some_and(|at| now.duration_since(at) > STUCK_AFTER)
                    })
                    .collect();
                let _ = reply.send(Health {
                    stuck_workers,
                    failed_workers: self.failed_workers,
                    workers: self.parts.limits.workers,
                });
            }
        }
    }

    fn refusal(&self, tenant: Option<&Tenant>) -> Option<ServiceError> {
        let limits = &self.parts.limits;
        let tenant_open = |t: &Tenant| self.tenant_sessions.get(&t.name).copied().unwrap_or(0);
        if self.draining.is_some() || self.parts.readiness.is_cordoned() {
            Some(ServiceError::ShuttingDown)
        } else if let Some(t) = tenant.filter(|t| tenant_open(t) >= t.max_sessions) {
            Some(ServiceError::QuotaExceeded(format!(
                "tenant {} has {} sessions open, its quota",
                t.name,
                tenant_open(t)
            )))
        } else if self.failed_workers == limits.workers {
            Some(ServiceError::Internal("no model worker could start".into()))
        } else if self.sessions.len() >= limits.max_sessions {
            Some(ServiceError::Overloaded(format!(
                "{} sessions open, the maximum",
                limits.max_sessions
            )))
        } else if self.queued_ticks >= limits.max_queued_ticks {
            Some(ServiceError::Overloaded(format!(
                "{} ticks wait for the model, the batcher is saturated",
                self.queued_ticks
            )))
        } else {
            None
        }
    }

    /// The session's VMC stream, or the refusal of a target this server does not have.
    fn vmc_stream(&self, params: &StartParams) -> Result<Option<VmcStream>, ServiceError> {
        let Some(name) = &params.vmc_target else {
            return Ok(None);
        };
        match &self.parts.vmc {
            Some(vmc) => vmc.stream(name).map(Some),
            None => Err(crate::service::vmc::unknown_target(
                name,
                std::iter::empty(),
            )),
        }
    }

    fn open(
        &mut self,
        params: StartParams,
        out: Outlet,
        tenant: Option<Arc<Tenant>>,
        reply: oneshot::Sender<Result<SessionId, ServiceError>>,
    ) {
        let admitted = match self.refusal(tenant.as_deref()) {
            Some(refusal) => Err(refusal),
            None => self.admit(params, tenant.as_deref()),
        };
        // A resumed session's target is the one its snapshot names.
        let admitted = admitted.and_then(|a| Ok((self.vmc_stream(&a.params)?, a)));
        let (
            vmc,
            resume::Admitted {
                params,
                session,
                resumed_from,
                resume_id,
            },
        ) = match admitted {
            Ok(admitted) => admitted,
            Err(refusal) => {
                self.parts
                    .metrics
                    .sessions_refused
                    .get_or_create(&Reason::of(refusal.reason()))
                    .inc();
                let _ = reply.send(Err(refusal));
                return;
            }
        };
        let id = SessionId(self.next_id);
        self.next_id += 1;
        let tenant_name = tenant.as_ref().map_or("", |t| t.name.as_str());
        let span = tracing::info_span!(
            "session",
            id = %id,
            client = %params.client_session_id,
            tenant = tenant_name
        );
        if let Some(t) = &tenant {
            *self.tenant_sessions.entry(t.name.clone()).or_insert(0) += 1;
        }
        let recording =
            self.parts.recorder.as_ref().and_then(|recorder| {
                recorder.open(id, &params, resumed_from.is_some(), tenant_name)
            });
        let params_rate = params.expected_input_rate_hz;
        let now = Instant::now();
        let accepted = Outbound::Accepted(Accepted {
            session_id: id.to_string(),
            client_session_id: params.client_session_id.clone(),
            scenario: session.scenario(),
            model: Arc::clone(&self.parts.model_info),
            resumed: resumed_from.is_some(),
            tick_index: session.next_tick(),
            resume_id: resume_id.clone(),
            input_time_s: session.last_input_time_s(),
        });
        let mut live = Live {
            params,
            session,
            out,
            span,
            ready_at: VecDeque::new(),
            in_flight: false,
            queued: false,
            ending: false,
            end_error: None,
            opened: now,
            last_frame: now,
            ticks_sent: 0,
            frame_budget: TokenBucket::new(
                rate::max_frame_rate(params_rate, self.parts.limits.max_tick_rate),
                self.parts.limits.rate_burst_s,
                now,
            ),
            tick_budget: TokenBucket::new(
                self.parts.limits.max_tick_rate,
                self.parts.limits.rate_burst_s,
                now,
            ),
            rate_limited: false,
            tenant,
            checkpoints_wanted: 0,
            checkpoint_budget: TokenBucket::new(
                rate::MAX_CHECKPOINT_RATE,
                rate::CHECKPOINT_BURST / rate::MAX_CHECKPOINT_RATE,
                now,
            ),
            handing_over: false,
            resume_id,
            snapshot_frames: None,
            snapshot_wanted: false,
            recording,
            vmc,
        };
        live.span.in_scope(|| match &resumed_from {
            None => info!(scenario = ?live.params.scenario, "session opened"),
            Some(origin) => info!(%origin, tick = live.session.next_tick(), "session resumed"),
        });
        // Ticks a restored session brought with it, as if they had just become ready.
        let backlog = live.pending();
        if backlog > 0 {
            let mark = self.busy_clock.mark(now);
            live.ready_at.extend(std::iter::repeat_n(mark, backlog));
            live.queued = true;
            self.ready.push(id, now);
            self.queued_ticks += backlog;
        }
        if resumed_from.is_some() {
            self.parts.metrics.sessions_resumed.inc();
        }
        self.parts.metrics.sessions_live.inc();
        self.parts.metrics.sessions_opened.inc();
        self.sessions.insert(id, live);
        self.parts.readiness.sessions_changed(self.sessions.len());
        self.send_or_retire(id, accepted);
        if reply.send(Ok(id)).is_err() {
            self.retire(id, Retire::Gone);
        }
    }

    fn on_frame(&mut self, id: SessionId, frame: &Frame, received: Instant) {
        let metrics = Arc::clone(&self.parts.metrics);
        let Some(live) = self.sessions.get_mut(&id) else {
            return;
        };
        metrics.frames_received.inc();
        live.last_frame = received;
        if live.ending {
            let error = ServiceError::invalid_message("frame after end");
            return self.reject_frame(id, error);
        }
        if !live.frame_budget.has_token(received) || !live.tick_budget.has_token(received) {
            let reason = Reason::of(ServiceError::RateLimited(String::new()).reason());
            metrics.frames_rejected.get_or_create(&reason).inc();
            if std::mem::replace(&mut live.rate_limited, true) {
                return;
            }
            let error = ServiceError::RateLimited(format!(
                "frames arrive faster than a device sends them (at most {:.0} frames and {:.0} \
                 model ticks per second); frames are dropped until the rate falls back",
                live.frame_budget.rate(),
                live.tick_budget.rate()
            ));
            return self.send_or_retire(id, Outbound::Error(error));
        }
        live.rate_limited = false;
        let scenario_known = live.session.scenario().is_some();
        let result = live.session.push(frame);
        if let Some(recording) = &mut live.recording {
            // A frame refused for the backlog never reached the session's state (nor would it
            // reach replay's, which has none); an invalid one is refused by replay the same way.
            if !matches!(result, Err(SessionError::Backlog { .. })) {
                recording.frame(frame);
            }
        }
        live.frame_budget.spend(1.0, received);
        if let Ok(ready) = result {
            live.tick_budget.spend(ready as f64, received);
        }
        match result {
            Ok(ready) => {
                metrics.frames_processed.inc();
                if let (false, Some(scenario)) = (scenario_known, live.session.scenario()) {
                    // Inferred from this first frame: the client learns which one it got.
                    let notice = Outbound::Notice(NoticeKind::Scenario, scenario.name().to_owned());
                    self.send_or_retire(id, notice);
                }
                let Some(live) = self.sessions.get_mut(&id) else {
                    return;
                };
                let mark = self.busy_clock.mark(received);
                live.ready_at.extend(std::iter::repeat_n(mark, ready));
                self.pacer.ticks_ready(ready, received);
                self.queued_ticks += ready;
                metrics.queued_ticks.set(self.queued_ticks as i64);
                if ready > 0 && !live.in_flight && !live.queued {
                    live.queued = true;
                    self.ready.push(id, received);
                }
            }
            Err(e) => self.reject_frame(id, e.into()),
        }
    }

    fn on_calibrate(&mut self, id: SessionId, calibration: &Calibration) {
        let Some(live) = self.sessions.get_mut(&id) else {
            return;
        };
        if let Some(recording) = &mut live.recording {
            recording.calibrate(calibration);
        }
        match live.session.calibrate(calibration, &self.parts.body) {
            Ok(calibrated) => {
                let text = describe_calibration(&calibrated);
                live.span
                    .in_scope(|| info!(?calibration, %text, "calibrated"));
                let notice = Outbound::Notice(NoticeKind::Calibrated, text);
                self.send_or_retire(id, notice);
            }
            Err(e) => self.reject_frame(id, e.into()),
        }
    }

    fn reject_frame(&mut self, id: SessionId, error: ServiceError) {
        self.parts
            .metrics
            .frames_rejected
            .get_or_create(&Reason::of(error.reason()))
            .inc();
        self.send_or_retire(id, Outbound::Error(error));
    }

    fn drain(&mut self, done: oneshot::Sender<()>) {
        self.draining.get_or_insert_with(Vec::new).push(done);
        self.parts.readiness.set_draining();
        self.end_all("server shutting down: flushing complete ticks, then closing");
    }

    /// Every session flushes and closes as draining (with `migrate` where it can resume
    /// elsewhere).
    fn end_all(&mut self, why: &str) {
        let ids: Vec<SessionId> = self.sessions.keys().copied().collect();
        for id in ids {
            self.send_or_retire(id, Outbound::Notice(NoticeKind::Draining, why.to_owned()));
            if let Some(live) = self.sessions.get_mut(&id) {
                live.ending = true;
                live.handing_over = true;
                self.finish_if_done(id);
            }
        }
    }

    /// `POST /admin/drain?migrate=true` (the caller has cordoned the server).
    fn hand_over(&mut self) -> Option<usize> {
        if !self.migrates() {
            return None;
        }
        let open = self.sessions.len();
        self.end_all("server handing its sessions over: flushing complete ticks, then migrate");
        Some(open)
    }

    fn finish_drain(&mut self) {
        if self.sessions.is_empty() {
            if let Some(waiters) = self.draining.as_mut() {
                for done in waiters.drain(..) {
                    let _ = done.send(());
                }
            }
        }
    }

    fn reap(&mut self) {
        let timeout = self.parts.limits.idle_timeout;
        let now = Instant::now();
        let idle: Vec<SessionId> = self
            .sessions
            .iter()
            .filter(|(_, live)| !live.ending && now.duration_since(live.last_frame) >= timeout)
            .map(|(id, _)| *id)
            .collect();
        for id in idle {
            let notice = Outbound::Notice(
                NoticeKind::IdleTimeout,
                format!("no frame for {:.1} s: closing", timeout.as_secs_f64()),
            );
            self.send_or_retire(id, notice);
            self.retire(id, Retire::Idle);
        }
    }

    fn send_or_retire(&mut self, id: SessionId, message: Outbound) {
        if let Some(live) = self.sessions.get(&id) {
            if let Err(retire) = live.send(message) {
                self.retire(id, retire);
            }
        }
    }

    /// Closes an ending session once its last complete tick has been sent.
    fn finish_if_done(&mut self, id: SessionId) {
        let Some(live) = self.sessions.get(&id) else {
            return;
        };
        if live.ending && !live.in_flight && live.pending() == 0 {
            let why = match (&live.end_error, live.handing_over) {
                (Some(error), _) => Retire::Error(error.clone()),
                (None, true) => Retire::Draining,
                (None, false) => Retire::Finished,
            };
            if matches!(why, Retire::Draining) && self.migrates() {
                // Every pose owed is sent and no call holds the state: hand it over, and
                // store it too, for a client whose connection breaks before the notice.
                self.send_resume_point(id, NoticeKind::Migrate);
                self.snapshot_soon(id);
            }
            self.retire(id, why);
        }
    }

    /// Frees a session: the only place one leaves the store, so a session closed twice (a
    /// client gone while it is being reaped) is freed once.
    fn retire(&mut self, id: SessionId, why: Retire) {
        let Some(mut live) = self.sessions.remove(&id) else {
            return;
        };
        if let Some(recording) = live.recording.take() {
            recording.close(why.reason());
        }
        self.parts.readiness.sessions_changed(self.sessions.len());
        self.queued_ticks -= live.ready_at.len();
        if let Some(tenant) = &live.tenant {
            if let Some(open) = self.tenant_sessions.get_mut(&tenant.name) {
                *open -= 1;
                if *open == 0 {
                    self.tenant_sessions.remove(&tenant.name);
                }
            }
        }
        let metrics = &self.parts.metrics;
        metrics.queued_ticks.set(self.queued_ticks as i64);
        metrics.sessions_live.dec();
        metrics
            .sessions_closed
            .get_or_create(&Reason::of(why.reason()))
            .inc();
        let lived = live.last_frame.duration_since(live.opened).as_secs_f64();
        if live.ticks_sent > 1 && lived > 0.0 {
            metrics
                .session_tick_rate_hz
                .observe(live.ticks_sent as f64 / lived);
        }
        live.span.in_scope(|| {
            info!(
                reason = why.reason(),
                ticks = live.ticks_sent,
                "session closed"
            )
        });
        if let (Some(resume_id), Retire::Finished | Retire::Idle | Retire::Error(_)) =
            (&live.resume_id, &why)
        {
            // Over for good: nobody may resume it. A lost client or a drain keeps it.
            self.drop_late_snapshot(id);
            self.ended_snapshots.push(resume_id.clone());
        }
        let closing = match why {
            Retire::Gone => return,
            Retire::Finished => Closing::Normal("session ended".into()),
            Retire::Idle => Closing::Normal("idle timeout".into()),
            Retire::Draining => Closing::Draining,
            Retire::Error(e) => Closing::Error(e),
        };
        // The room kept free by `Live::send` takes this last message.
        live.out.close(Outbound::Close(closing));
    }
}
