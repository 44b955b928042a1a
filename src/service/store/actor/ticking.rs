//! The store's model side: batches planned across the ready sessions go to idle workers, and
//! their results come back as poses delivered in tick order (or as errors to their sessions).

use super::*;

impl Store {
    /// Sends the ready batches while a worker is idle.
    pub(super) fn dispatch(&mut self) {
        let now = Instant::now();
        let workers = self
            .parts
            .limits
            .workers
            .saturating_sub(self.failed_workers);
        let plan = self
            .pacer
            .plan(now, &self.policy, workers, self.sessions.len());
        self.note_plan(plan);
        // Draining sessions flush at once instead of waiting for batch partners. Whether a
        // round is due is decided once: a burst shared across workers leaves the queue below
        // the plan's batch after the first share, and the rest must not wait for the deadline.
        let due = self.draining.is_some() || self.ready.is_due(now, &plan);
        if !due {
            return;
        }
        let busy_now = self.busy_clock.reading(now);
        // Only a round that waited past the floor for its partners was paid for with latency
        // (a lockstep room arrives whole and does not wait).
        let waited = self
            .ready
            .oldest()
            .map(|at| now.saturating_duration_since(at));
        let whole = !plan.split && waited.is_some_and(|w| w > self.policy.max_wait);
        while let Some(&worker) = self.idle_workers.last() {
            let sessions = &self.sessions;
            let pending = |id| sessions.get(&id).map(Live::pending);
            // A round waited for goes whole to one worker; catch-up chunks are always shared,
            // as a backlogged session's lag is what a split cuts.
            let chunk = self.ready.next_frames(&self.policy, pending).unwrap_or(1);
            let sharing = if whole && chunk == 1 {
                1
            } else {
                self.idle_workers.len()
            };
            let Some(batch) = self.ready.next_batch(&self.policy, sharing, pending) else {
                break;
            };
            let mut items = Vec::with_capacity(batch.sessions.len());
            for id in &batch.sessions {
                let live = self
                    .sessions
                    .get_mut(id)
                    .expect("planned sessions are live");
                let session = &mut live.session;
                let mut features = Vec::with_capacity(batch.frames * FEATURE_LEN);
                let metas = session.take_ticks(batch.frames, &mut features);
                let ready_at: Vec<ReadyMark> = live.ready_at.drain(..metas.len()).collect();
                for mark in &ready_at {
                    let metrics = &self.parts.metrics;
                    let wait = now.duration_since(mark.at).as_secs_f64();
                    metrics.queue_wait_seconds.observe(wait);
                    let batching = mark.batch_wait(now, busy_now).as_secs_f64();
                    metrics.batch_wait_seconds.observe(batching);
                }
                self.queued_ticks -= metas.len();
                live.queued = false;
                live.in_flight = true;
                items.push(JobItem {
                    session: *id,
                    features,
                    state: session.take_state(),
                    metas,
                    ready_at,
                });
            }
            let metrics = &self.parts.metrics;
            metrics.queued_ticks.set(self.queued_ticks as i64);
            metrics.batch_sessions.observe(items.len() as f64);
            metrics.batch_frames.observe(batch.frames as f64);
            let panic = self.parts.limits.fault_injection.as_ref().is_some_and(|f| {
                items.iter().any(|item| {
                    self.sessions
                        .get(&item.session)
                        .is_some_and(|live| live.params.client_session_id == f.panic_for_client)
                })
            });
            let job = Job {
                frames: batch.frames,
                items,
                dispatched: now,
                dispatched_busy: busy_now,
                panic,
            };
            self.idle_workers.pop();
            self.busy_clock.set(self.idle_workers.is_empty(), now);
            let pool = self
                .pool
                .as_ref()
                .expect("the pool lives as long as the loop");
            if let Err(job) = pool.submit(worker, job) {
                warn!(worker, "model worker stopped; its batch fails");
                self.failed_workers += 1;
                self.parts.readiness.worker_lost();
                self.fail_job(job, "model worker stopped".into());
            } else if let Some(busy) = self.busy_since.get_mut(worker) {
                *busy = Some(now);
            }
        }
    }

    pub(super) fn on_event(&mut self, event: Event) {
        match event {
            Event::CallCosts(costs) => {
                let measured = crate::service::batcher::min_shared_batch(&costs);
                // Never worth splitting: no batch is large enough to share.
                self.policy.min_shared = measured.unwrap_or(usize::MAX);
                self.pacer.measured(&costs);
                let costs_ms: Vec<String> = costs
                    .iter()
                    .map(|(b, t)| format!("{b}:{:.3}", t.as_secs_f64() * 1e3))
                    .collect();
                info!(
                    min_shared = ?measured,
                    costs_ms = %costs_ms.join(" "),
                    "batch split threshold from the measured call times"
                );
            }
            Event::WorkerReady(worker) => {
                info!(worker, "model worker ready");
                self.idle_workers.push(worker);
                self.busy_clock.set(false, Instant::now());
                self.parts.metrics.workers_ready.inc();
                self.parts.readiness.worker_ready();
            }
            Event::WorkerFailed(worker, message) => {
                warn!(worker, %message, "model worker failed its warm-up step");
                self.failed_workers += 1;
            }
            Event::JobDone(done) => self.on_job_done(*done),
        }
    }

    fn on_job_done(&mut self, done: JobDone) {
        self.idle_workers.push(done.worker);
        self.busy_clock.set(false, Instant::now());
        self.pacer
            .call_done(done.job.items.len(), done.job.frames, done.inference);
        if let Some(busy) = self.busy_since.get_mut(done.worker) {
            *busy = None;
        }
        let metrics = Arc::clone(&self.parts.metrics);
        metrics
            .inference_seconds
            .observe(done.inference.as_secs_f64());
        if let Some(cpu) = done.inference_cpu {
            metrics.model_cpu_seconds.inc_by(cpu.as_secs_f64());
        }
        if done.panicked {
            metrics.worker_panics.inc();
        }
        let outputs = match done.outputs {
            Ok(outputs) => outputs,
            Err(message) => {
                warn!(worker = done.worker, %message, "model call failed; its sessions close");
                return self.fail_job(done.job, message);
            }
        };
        let inference_us = done.inference.as_micros() as u64;
        let dispatched = (done.job.dispatched, done.job.dispatched_busy);
        for (item, output) in done.job.items.into_iter().zip(outputs) {
            metrics.model_ticks.inc_by(item.metas.len() as u64);
            self.deliver(item, output, dispatched, inference_us);
        }
    }

    /// The batcher's plan, as metrics (it changes at most every few ticks).
    fn note_plan(&self, plan: WaitPlan) {
        let metrics = &self.parts.metrics;
        metrics
            .batch_wait_target_seconds
            .set(plan.wait.as_secs_f64());
        metrics.batch_target_sessions.set(plan.batch as i64);
        metrics.call_contention.set(self.pacer.contention());
    }

    fn fail_job(&mut self, job: Job, message: String) {
        for item in job.items {
            self.retire(
                item.session,
                Retire::Error(ServiceError::Internal(message.clone())),
            );
        }
    }

    /// Applies one session's model output (kinematics) and sends its poses in tick order.
    fn deliver(
        &mut self,
        item: JobItem,
        output: StepOutput,
        (dispatched, dispatched_busy): (Instant, Duration),
        inference_us: u64,
    ) {
        let id = item.session;
        // A session retired while its batch ran is simply not found.
        let Some(live) = self.sessions.get_mut(&id) else {
            return;
        };
        live.in_flight = false;
        let applied = live
            .session
            .put_state(item.state)
            .and_then(|()| live.session.apply(&item.metas, &output, &self.parts.body));
        if let (Ok(_), Some(recording)) = (&applied, &mut live.recording) {
            recording.chunk(item.metas.len());
        }
        let poses = match applied {
            Ok(poses) => poses,
            Err(error) => {
                let error = ServiceError::Internal(error.to_string());
                return self.retire(id, Retire::Error(error));
            }
        };
        let now = Instant::now();
        for (mut pose, ready) in poses.into_iter().zip(item.ready_at) {
            if let (Some(vmc), Some(rig)) = (&live.vmc, pose.pose.unity_rig.take()) {
                vmc.send(pose.time_s, rig);
            }
            let total = now.duration_since(ready.at);
            let timings = Timings {
                queue_us: dispatched.duration_since(ready.at).as_micros() as u64,
                batch_wait_us: ready.batch_wait(dispatched, dispatched_busy).as_micros() as u64,
                inference_us,
                total_us: total.as_micros() as u64,
            };
            let message = Outbound::Pose(Box::new(PoseMessage {
                pose,
                parts: live.params.output,
                timings,
            }));
            if let Err(retire) = live.send(message) {
                return self.retire(id, retire);
            }
            live.ticks_sent += 1;
            self.parts
                .metrics
                .latency_seconds
                .observe(total.as_secs_f64());
        }
        if let Some(oldest) = live.ready_at.front() {
            live.queued = true;
            self.ready.push(id, oldest.at);
        }
        let snapshot = std::mem::take(&mut live.snapshot_wanted);
        for _ in 0..std::mem::take(&mut live.checkpoints_wanted) {
            self.send_resume_point(id, NoticeKind::Checkpoint);
        }
        if snapshot {
            self.snapshot_soon(id);
        }
        self.finish_if_done(id);
    }
}
