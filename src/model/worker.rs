//! One thread's stepping context over either runtime: the native engine's scratch, or tract's
//! per-plan states (`model::tract`). Either way new LSTM state lands all or nothing.

use std::sync::Arc;

use super::native::NativeWorker;
use super::runtime::{first_non_finite, Backend, Model};
#[cfg(feature = "tract")]
use super::tract::TractWorker;
use super::{ModelError, StepOutput, StepRequest, FEATURE_LEN};

/// Steps batches of sessions on the calling thread. Create one per thread with `Model::worker`.
pub struct ModelWorker {
    model: Model,
    engine: Engine,
}

enum Engine {
    Native(Box<NativeWorker>),
    #[cfg(feature = "tract")]
    Tract(TractWorker),
}

impl ModelWorker {
    pub(crate) fn new(model: Model) -> Self {
        let engine = match model.backend() {
            Backend::Native(network) => {
                Engine::Native(Box::new(NativeWorker::new(Arc::clone(network))))
            }
            #[cfg(feature = "tract")]
            Backend::Tract(_) => Engine::Tract(TractWorker::default()),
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
            #[cfg(feature = "tract")]
            Engine::Tract(tract) => tract.step(&self.model, frames, batch, outputs),
        }
    }
}

/// Everything a request could get wrong, checked before anything runs.
fn validate(frames: usize, state_len: usize, batch: &[StepRequest<'_>]) -> Result<(), ModelError> {
    if frames == 0 {
        return Err(ModelError::NoFrames);
    }
    let want_features = frames * FEATURE_LEN;
    for (index, request) in batch.iter().enumerate() {
        let problem = |problem: String| ModelError::Request { index, problem };
        if request.features.len() != want_features {
            return Err(problem(format!(
                "features has {} values, expected {frames} frame(s) x {FEATURE_LEN} = {want_features}",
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
                j / FEATURE_LEN,
                j % FEATURE_LEN,
                request.features[j]
            )));
        }
    }
    Ok(())
}
