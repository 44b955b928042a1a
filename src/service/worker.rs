//! Model worker threads: plain OS threads, one `ModelWorker` each (a model step is synchronous
//! and CPU-bound, so it never runs on the async runtime). The store hands a batch to an idle worker
//! and gets it back, states updated, on its event channel.

use std::sync::mpsc as std_mpsc;
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::Duration;

use tokio::sync::mpsc;
use tokio::time::Instant;

use crate::model::{LstmState, Model, StepOutput, StepRequest};
use crate::service::batch_wait::ReadyMark;
use crate::service::cpu;
use crate::service::session_id::SessionId;
use crate::session::TickMeta;

/// One session's part of a batch: its ticks' features and its LSTM state, moved out of the
/// session for the duration of the call.
#[derive(Debug)]
pub struct JobItem {
    pub session: SessionId,
    pub features: Vec<f32>,
    pub state: LstmState,
    pub metas: Vec<TickMeta>,
    /// When each tick became ready (for the wait and latency metrics).
    pub ready_at: Vec<ReadyMark>,
}

/// A model call for several sessions, `frames` ticks each.
#[derive(Debug)]
pub struct Job {
    pub frames: usize,
    pub items: Vec<JobItem>,
    pub dispatched: Instant,
    /// The store's `BusyClock` at `dispatched`.
    pub dispatched_busy: Duration,
    /// Fault injection (tests only, `Limits::fault_injection`): the call panics.
    pub panic: bool,
}

/// A finished model call; `outputs[i]` belongs to `job.items[i]`.
#[derive(Debug)]
pub struct JobDone {
    pub worker: usize,
    pub job: Job,
    pub outputs: Result<Vec<StepOutput>, String>,
    /// The call panicked (the worker caught it and goes on with a fresh model worker).
    pub panicked: bool,
    pub inference: Duration,
    /// CPU time the worker thread spent in the call (None where the OS cannot say).
    pub inference_cpu: Option<Duration>,
}

/// Reports from the model workers to the store.
#[derive(Debug)]
pub enum Event {
    /// The first worker's measured time of one single-frame call per batch size, before it
    /// reports ready (`batcher::min_shared_batch`).
    CallCosts(Vec<(usize, Duration)>),
    WorkerReady(usize),
    WorkerFailed(usize, String),
    JobDone(Box<JobDone>),
}

/// The running worker threads.
pub struct WorkerPool {
    senders: Vec<std_mpsc::Sender<Job>>,
    threads: Vec<JoinHandle<()>>,
}

impl WorkerPool {
    /// Starts `count` threads. Each first optimises the plans for `plan_sizes` (batch sizes x
    /// chunk lengths; the plans are shared, so the threads split that work), then steps one
    /// zero-state tick (a real model call, so a broken model fails readiness, not a client)
    /// and reports `Event::WorkerReady` or `Event::WorkerFailed`; then it serves jobs until
    /// the pool is dropped.
    pub fn start(
        model: Arc<Model>,
        count: usize,
        plan_sizes: (Vec<usize>, Vec<usize>),
        state_len: usize,
        events: mpsc::UnboundedSender<Event>,
    ) -> std::io::Result<Self> {
        let mut senders = Vec::with_capacity(count);
        let mut threads = Vec::with_capacity(count);
        for index in 0..count {
            let (tx, rx) = std_mpsc::channel::<Job>();
            let model = Arc::clone(&model);
            let events = events.clone();
            let plan_sizes = plan_sizes.clone();
            let thread = std::thread::Builder::new()
                .name(format!("hmdposer-model-{index}"))
                .spawn(move || serve_jobs(index, &model, &plan_sizes, state_len, rx, events))?;
            senders.push(tx);
            threads.push(thread);
        }
        Ok(WorkerPool { senders, threads })
    }

    pub fn len(&self) -> usize {
        self.senders.len()
    }

    pub fn is_empty(&self) -> bool {
        self.senders.is_empty()
    }

    /// Hands a job to worker `index`, which the caller knows to be idle. Returns the job when
    /// that worker has stopped.
    pub fn submit(&self, index: usize, job: Job) -> Result<(), Job> {
        self.senders[index].send(job).map_err(|e| e.0)
    }
}

impl Drop for WorkerPool {
    fn drop(&mut self) {
        // Closing the channels ends each thread after its current job.
        self.senders.clear();
        for thread in self.threads.drain(..) {
            let _ = thread.join();
        }
    }
}

fn serve_jobs(
    index: usize,
    model: &Model,
    (batch_sizes, frames): &(Vec<usize>, Vec<usize>),
    state_len: usize,
    jobs: std_mpsc::Receiver<Job>,
    events: mpsc::UnboundedSender<Event>,
) {
    let _span = tracing::info_span!("model_worker", worker = index).entered();
    let started = std::time::Instant::now();
    if let Err(e) = model.warm_up(batch_sizes, frames) {
        let _ = events.send(Event::WorkerFailed(index, e.to_string()));
        return;
    }
    tracing::debug!(
        plans = model.cached_plans().len(),
        seconds = started.elapsed().as_secs_f64(),
        "model plans optimised"
    );
    let mut worker = model.worker();
    let mut state = LstmState::zeros(state_len);
    let features = vec![0.0f32; crate::features::FEATURE_LEN];
    let warm_up = worker.step(
        1,
        &mut [StepRequest {
            features: &features,
            state: &mut state,
        }],
    );
    if index == 0 && warm_up.is_ok() {
        let costs = time_calls(&mut worker, batch_sizes, state_len);
        if events.send(Event::CallCosts(costs)).is_err() {
            return;
        }
    }
    let ready = match warm_up {
        Ok(_) => Event::WorkerReady(index),
        Err(e) => Event::WorkerFailed(index, e.to_string()),
    };
    let failed = matches!(ready, Event::WorkerFailed(..));
    if events.send(ready).is_err() || failed {
        return;
    }
    while let Ok(mut job) = jobs.recv() {
        let started = Instant::now();
        let cpu_started = cpu::thread_time();
        let mut requests: Vec<StepRequest> = job
            .items
            .iter_mut()
            .map(|item| StepRequest {
                features: &item.features,
                state: &mut item.state,
            })
            .collect();
        // A panic in a model call (a kernel bug, a bad weights file found late) fails this
        // batch's sessions, not the worker: the thread survives and steps later batches with
        // a fresh model worker, since the panicked one's scratch may be half-written.
        let inject = job.panic;
        let stepped = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            if inject {
                panic!("injected fault (Limits::fault_injection)");
            }
            worker.step(job.frames, &mut requests)
        }));
        drop(requests);
        let (outputs, panicked) = match stepped {
            Ok(result) => (result.map_err(|e| e.to_string()), false),
            Err(payload) => {
                let message = payload
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| payload.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "a model call panicked".to_owned());
                worker = model.worker();
                (Err(format!("model call panicked: {message}")), true)
            }
        };
        let inference_cpu = cpu_started
            .zip(cpu::thread_time())
            .map(|(start, end)| end.saturating_sub(start));
        let done = JobDone {
            worker: index,
            job,
            outputs,
            panicked,
            inference: started.elapsed(),
            inference_cpu,
        };
        if events.send(Event::JobDone(Box::new(done))).is_err() {
            return;
        }
    }
}

/// The median of three timed single-frame calls per batch size (after one untimed), on zero
/// features and state: what a call of each size costs this model on this CPU. A size that
/// fails is left out (the warm-up step has already shown the model runs).
fn time_calls(
    worker: &mut crate::model::ModelWorker,
    batch_sizes: &[usize],
    state_len: usize,
) -> Vec<(usize, Duration)> {
    let features = vec![0.0f32; crate::features::FEATURE_LEN];
    let mut costs = Vec::new();
    for &batch in batch_sizes {
        let mut states = vec![LstmState::zeros(state_len); batch];
        let mut times = Vec::new();
        for attempt in 0..4 {
            let mut requests: Vec<StepRequest> = states
                .iter_mut()
                .map(|state| StepRequest {
                    features: &features,
                    state,
                })
                .collect();
            // The wall clock, even under a test's paused tokio time.
            let started = std::time::Instant::now();
            if worker.step(1, &mut requests).is_err() {
                break;
            }
            if attempt > 0 {
                times.push(started.elapsed());
            }
        }
        if times.len() == 3 {
            times.sort_unstable();
            costs.push((batch, times[1]));
        }
    }
    costs
}
