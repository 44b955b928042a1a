//! One thread's stepping context over either runtime. Tract: per plan a tract state and
//! preallocated input tensors, so a repeated step only copies rows in and out; a batch runs as
//! one padded call. Native: the engine's scratch. Either way new LSTM state lands all or nothing.

use std::collections::hash_map::Entry;
use std::collections::HashMap;

use tract_onnx::prelude::tract_data::internal::{ensure, TractErrorContext};
use tract_onnx::prelude::*;

use super::native::NativeWorker;
use super::runtime::{all_finite, batch_bucket, first_non_finite, Backend, Model, PlanKey};
use super::{
    ModelError, StepOutput, StepRequest, BETAS_PER_FRAME, FEATURES_PER_FRAME, POSE6D_PER_FRAME,
};

/// Steps batches of sessions on the calling thread. Create one per thread with `Model::worker`.
pub struct ModelWorker {
    model: Model,
    engine: Engine,
}

enum Engine {
    Native(Box<NativeWorker>),
    Tract(HashMap<PlanKey, Slot>),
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
        let plan = model.plan(key)?;
        let h = model.hidden_size();
        let state_shape = [key.batch, super::NUM_LSTM, h];
        let build = || -> TractResult<Slot> {
            Ok(Slot {
                state: plan.spawn()?,
                features: Arc::new(Tensor::zero::<f32>(&[
                    key.batch,
                    key.frames,
                    FEATURES_PER_FRAME,
                ])?),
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

impl ModelWorker {
    pub(crate) fn new(model: Model) -> Self {
        let engine = match model.backend() {
            Backend::Native(network) => {
                Engine::Native(Box::new(NativeWorker::new(Arc::clone(network))))
            }
            Backend::Tract(_) => Engine::Tract(HashMap::new()),
        };
        Self { model, engine }
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Advances every request by `frames` frames in one batched run and returns each one's
    /// predictions, in request order. Several frames at once give exactly what as many
    /// single-frame steps would. On any error no state is changed.
    pub fn step(
        &mut self,
        frames: usize,
        batch: &mut [StepRequest<'_>],
    ) -> Result<Vec<StepOutput>, ModelError> {
        let mut outputs = Vec::with_capacity(batch.len());
        self.step_into(frames, batch, &mut outputs)?;
        Ok(outputs)
    }

    /// `step`, writing into `outputs` (resized to the batch) so a caller that keeps them reuses
    /// their allocations. On error `outputs` holds nothing meaningful and no state is changed.
    pub fn step_into(
        &mut self,
        frames: usize,
        batch: &mut [StepRequest<'_>],
        outputs: &mut Vec<StepOutput>,
    ) -> Result<(), ModelError> {
        validate(frames, self.model.state_len(), batch)?;
        outputs.resize_with(batch.len(), StepOutput::default);
        if batch.is_empty() {
            return Ok(());
        }
        match &mut self.engine {
            Engine::Native(native) => native.step_into(frames, batch, outputs),
            Engine::Tract(slots) => tract_step(&self.model, slots, frames, batch, outputs),
        }
    }
}

/// One padded tract run for the whole batch.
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
            pose6d: f32s(&values[0], "pose6d", rows * POSE6D_PER_FRAME)?,
            betas: f32s(&values[1], "betas", rows * BETAS_PER_FRAME)?,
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
            ("pose6d", self.pose6d, frames * POSE6D_PER_FRAME),
            ("betas", self.betas, frames * BETAS_PER_FRAME),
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
        let pose_len = frames * POSE6D_PER_FRAME;
        let betas_len = frames * BETAS_PER_FRAME;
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

/// Everything a request could get wrong, checked before anything runs.
fn validate(frames: usize, state_len: usize, batch: &[StepRequest<'_>]) -> Result<(), ModelError> {
    if frames == 0 {
        return Err(ModelError::NoFrames);
    }
    let want_features = frames * FEATURES_PER_FRAME;
    for (index, request) in batch.iter().enumerate() {
        let problem = |problem: String| ModelError::Request { index, problem };
        if request.features.len() != want_features {
            return Err(problem(format!(
                "features has {} values, expected {frames} frame(s) x {FEATURES_PER_FRAME} = {want_features}",
                request.features.len()
            )));
        }
        for (name, values) in [("state.h", &request.state.h), ("state.c", &request.state.c)] {
            if values.len() != state_len {
                return Err(problem(format!(
                    "{name} has {} values, expected {state_len}",
                    values.len()
                )));
            }
            if let Some(j) = first_non_finite(values) {
                return Err(problem(format!("{name}[{j}] is {}", values[j])));
            }
        }
        if let Some(j) = first_non_finite(request.features) {
            return Err(problem(format!(
                "features[{j}] (frame {}, index {}) is {}",
                j / FEATURES_PER_FRAME,
                j % FEATURES_PER_FRAME,
                request.features[j]
            )));
        }
    }
    Ok(())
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
