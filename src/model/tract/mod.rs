//! The tract runtime over `model.onnx` (cargo feature `tract`): the symbolic graph, typed once,
//! plus a cache of plans optimised for concrete (batch bucket, frames) sizes, which tract runs
//! markedly faster; and each worker thread's per-plan states.

mod graph;

use std::collections::hash_map::Entry;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, PoisonError};

use tract_onnx::prelude::tract_data::internal::{ensure, TractErrorContext};
use tract_onnx::prelude::*;

use super::manifest::ModelDir;
use super::runtime::{all_finite, batch_bucket, Model};
use super::{ModelError, StepOutput, StepRequest, FEATURE_LEN, NUM_BETAS, POSE6D_LEN};
use graph::SymbolicGraph;

/// Sizes a plan is optimised for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
struct PlanKey {
    batch: usize,
    frames: usize,
}

type Plan = Arc<TypedSimplePlan>;

/// Built at most once; concurrent callers wanting the same sizes wait for the first one.
type PlanSlot = Arc<Mutex<Option<Plan>>>;

/// The typed graph and its plans, shared by every worker thread.
pub(crate) struct TractGraph {
    graph: SymbolicGraph,
    plans: Mutex<HashMap<PlanKey, PlanSlot>>,
}

impl TractGraph {
    /// Checks the graph against the manifest and types it; no plan is optimised yet.
    pub(crate) fn load(dir: &ModelDir) -> Result<Self, ModelError> {
        Ok(TractGraph {
            graph: graph::load(dir)?,
            plans: Mutex::new(HashMap::new()),
        })
    }

    /// The (batch, frames) sizes whose plans are optimised so far, sorted.
    pub(crate) fn cached_plans(&self) -> Vec<(usize, usize)> {
        let plans = self.plans.lock().unwrap_or_else(PoisonError::into_inner);
        let mut built: Vec<(usize, usize)> = plans
            .iter()
            // A plan still being optimised holds its slot and does not count yet.
            .filter(|(_, slot)| slot.try_lock().is_ok_and(|plan| plan.is_some()))
            .map(|(k, _)| (k.batch, k.frames))
            .collect();
        built.sort_unstable();
        built
    }

    /// The plan for `batch` (a bucket) x `frames`, optimised on first use.
    pub(crate) fn plan(&self, batch: usize, frames: usize) -> Result<Plan, ModelError> {
        let key = PlanKey { batch, frames };
        let slot = {
            let mut plans = self.plans.lock().unwrap_or_else(PoisonError::into_inner);
            plans.entry(key).or_default().clone()
        };
        // Only this key's slot stays locked while optimising, so other sizes proceed.
        let mut built = slot.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(plan) = built.as_ref() {
            return Ok(plan.clone());
        }
        let plan = self.optimise(key)?;
        *built = Some(plan.clone());
        Ok(plan)
    }

    fn optimise(&self, key: PlanKey) -> Result<Plan, ModelError> {
        let graph = &self.graph;
        let sizes = HashMap::from([
            (graph.batch.clone(), TDim::Val(key.batch as i64)),
            (graph.time.clone(), TDim::Val(key.frames as i64)),
        ]);
        graph
            .model
            .set_symbols(&sizes)
            .and_then(|m| m.into_optimized())
            .and_then(TypedSimplePlan::new)
            .map_err(|e| ModelError::Plan {
                batch: key.batch,
                frames: key.frames,
                message: format!("{e:#}"),
            })
    }
}

/// What one plan needs to run again without any shape work or input allocation.
struct Slot {
    state: TypedSimpleState,
    features: Arc<Tensor>,
    h0: Arc<Tensor>,
    c0: Arc<Tensor>,
}

impl Slot {
    fn new(model: &Model, key: PlanKey) -> Result<Self, ModelError> {
        let plan = model.tract_graph()?.plan(key.batch, key.frames)?;
        let h = model.hidden_size();
        let state_shape = [key.batch, super::NUM_LSTM, h];
        let build = || -> TractResult<Slot> {
            Ok(Slot {
                state: plan.spawn()?,
                features: Arc::new(Tensor::zero::<f32>(&[key.batch, key.frames, FEATURE_LEN])?),
                h0: Arc::new(Tensor::zero::<f32>(&state_shape)?),
                c0: Arc::new(Tensor::zero::<f32>(&state_shape)?),
            })
        };
        build().map_err(|e| ModelError::Plan {
            batch: key.batch,
            frames: key.frames,
            message: format!("{e:#}"),
        })
    }
}

/// The four graph outputs of one run, as flat row-major slices over the padded batch.
struct RunOutputs<'a> {
    pose6d: &'a [f32],
    betas: &'a [f32],
    hn: &'a [f32],
    cn: &'a [f32],
}

/// One thread's tract states: per plan a state and preallocated input tensors, so a repeated
/// step only copies rows in and out; a batch runs as one padded call.
#[derive(Default)]
pub(crate) struct TractWorker {
    slots: HashMap<PlanKey, Slot>,
}

impl TractWorker {
    /// One padded tract run for the whole batch (already validated by `ModelWorker`).
    pub(crate) fn step(
        &mut self,
        model: &Model,
        frames: usize,
        batch: &mut [StepRequest<'_>],
        outputs: &mut [StepOutput],
    ) -> Result<(), ModelError> {
        tract_step(model, &mut self.slots, frames, batch, outputs)
    }
}

fn tract_step(
    model: &Model,
    slots: &mut HashMap<PlanKey, Slot>,
    frames: usize,
    batch: &mut [StepRequest<'_>],
    outputs: &mut [StepOutput],
) -> Result<(), ModelError> {
    let key = PlanKey {
        batch: batch_bucket(batch.len()),
        frames,
    };
    let slot = match slots.entry(key) {
        Entry::Occupied(e) => e.into_mut(),
        Entry::Vacant(e) => e.insert(Slot::new(model, key)?),
    };
    let run_error = |e: TractError| ModelError::Run {
        batch: key.batch,
        frames,
        message: format!("{e:#}"),
    };

    let gathered = fill_rows(&mut slot.features, batch.iter().map(|r| r.features))
        .and_then(|_| fill_rows(&mut slot.h0, batch.iter().map(|r| r.state.h.as_slice())))
        .and_then(|_| fill_rows(&mut slot.c0, batch.iter().map(|r| r.state.c.as_slice())));
    if let Err(e) = gathered {
        return Err(run_error(e));
    }
    let inputs = tvec![
        TValue::from_const(slot.features.clone()),
        TValue::from_const(slot.h0.clone()),
        TValue::from_const(slot.c0.clone()),
    ];
    if frames > 1 {
        // tract 0.23 keeps the LSTM scan's inner state across runs of a multi-frame plan,
        // so a second run would continue from the first one's final state instead of the
        // h0/c0 given. A fresh state per run is cheap next to the scan itself.
        let plan = slot.state.plan().clone();
        slot.state = plan.spawn().map_err(run_error)?;
    }
    let values = match slot.state.run(inputs) {
        Ok(values) => values,
        Err(e) => {
            // A failed turn leaves tract's state half-evaluated; start the next one afresh.
            slots.remove(&key);
            return Err(run_error(e));
        }
    };
    let run = RunOutputs::read(&values, key, model.state_len()).map_err(run_error)?;
    run.check_finite(batch.len(), frames, model.state_len())?;
    run.scatter(frames, model.state_len(), batch, outputs);
    Ok(())
}

impl<'a> RunOutputs<'a> {
    fn read(values: &'a [TValue], key: PlanKey, state_len: usize) -> TractResult<Self> {
        ensure!(
            values.len() == 4,
            "the plan returned {} outputs, expected 4",
            values.len()
        );
        let rows = key.batch * key.frames;
        Ok(Self {
            pose6d: f32s(&values[0], "pose6d", rows * POSE6D_LEN)?,
            betas: f32s(&values[1], "betas", rows * NUM_BETAS)?,
            hn: f32s(&values[2], "hn", key.batch * state_len)?,
            cn: f32s(&values[3], "cn", key.batch * state_len)?,
        })
    }

    /// Only the real sessions count: padded rows are discarded whatever they hold.
    fn check_finite(
        &self,
        sessions: usize,
        frames: usize,
        state_len: usize,
    ) -> Result<(), ModelError> {
        let per_session: [(&'static str, &[f32], usize); 4] = [
            ("pose6d", self.pose6d, frames * POSE6D_LEN),
            ("betas", self.betas, frames * NUM_BETAS),
            ("hn", self.hn, state_len),
            ("cn", self.cn, state_len),
        ];
        for index in 0..sessions {
            for (output, values, len) in per_session {
                if !all_finite(&values[index * len..(index + 1) * len]) {
                    return Err(ModelError::NonFiniteOutput { output, index });
                }
            }
        }
        Ok(())
    }

    fn scatter(
        &self,
        frames: usize,
        state_len: usize,
        batch: &mut [StepRequest<'_>],
        outputs: &mut [StepOutput],
    ) {
        let pose_len = frames * POSE6D_LEN;
        let betas_len = frames * NUM_BETAS;
        for (i, (request, out)) in batch.iter_mut().zip(outputs).enumerate() {
            out.pose6d.clear();
            out.pose6d
                .extend_from_slice(&self.pose6d[i * pose_len..(i + 1) * pose_len]);
            out.betas.clear();
            out.betas
                .extend_from_slice(&self.betas[i * betas_len..(i + 1) * betas_len]);
            let state = &mut *request.state;
            state
                .h
                .copy_from_slice(&self.hn[i * state_len..(i + 1) * state_len]);
            state
                .c
                .copy_from_slice(&self.cn[i * state_len..(i + 1) * state_len]);
        }
    }
}

/// Copies `rows` into the start of `tensor` and zeroes the rest (the padded sessions).
fn fill_rows<'r>(
    tensor: &mut Arc<Tensor>,
    rows: impl Iterator<Item = &'r [f32]>,
) -> TractResult<()> {
    // tract released its references when the previous run ended, so this does not copy.
    let mut view = Arc::make_mut(tensor).to_plain_array_view_mut::<f32>()?;
    let all = view
        .as_slice_mut()
        .context("input tensor is not contiguous")?;
    let mut filled = 0;
    for row in rows {
        all[filled..filled + row.len()].copy_from_slice(row);
        filled += row.len();
    }
    all[filled..].fill(0.0);
    Ok(())
}

fn f32s<'a>(value: &'a TValue, name: &str, len: usize) -> TractResult<&'a [f32]> {
    let values = value
        .as_plain_ram()
        .with_context(|| format!("output {name} is not in plain memory"))?
        .as_slice::<f32>()?;
    ensure!(
        values.len() == len,
        "output {name} has {} values, expected {len}",
        values.len()
    );
    Ok(values)
}
