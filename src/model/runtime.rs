//! The loaded network, shared by every worker thread, on one of its runtimes: the native engine
//! over `weights.npz` (fp32, or bf16 on AMX), or tract over `model.onnx` (`model::tract`, in
//! builds with the `tract` feature).

use std::path::Path;
use std::sync::Arc;

use super::manifest::{Manifest, ModelDir};
use super::native::{Kernel, NativeNetwork};
#[cfg(feature = "tract")]
use super::tract::TractGraph;
use super::worker::ModelWorker;
use super::{LstmState, ModelError, StepRequest, FEATURE_LEN, NUM_LSTM};

/// The batch size a step of `sessions` requests runs at: the next power of two, so a handful of
/// plans covers every load and the padding never more than doubles the work.
pub fn batch_bucket(sessions: usize) -> usize {
    sessions.max(1).next_power_of_two()
}

/// Whether every value is finite. Every step checks its states and outputs (~32 K values per
/// session at the official size): an early-exit `all` is a scalar loop, while OR-ing a flag
/// over fixed blocks vectorises and still stops at the first bad block.
pub(crate) fn all_finite(values: &[f32]) -> bool {
    values
        .chunks(256)
        .all(|block| !block.iter().fold(false, |bad, v| bad | !v.is_finite()))
}

/// Where the first non-finite value is, found by the vectorised scan first.
pub(crate) fn first_non_finite(values: &[f32]) -> Option<usize> {
    if all_finite(values) {
        return None;
    }
    values.iter().position(|v| !v.is_finite())
}

crate::named_enum! {
    /// Which engine steps the network. Native and tract compute the same function of the same
    /// weights (tested to 1e-4 against each other and against the PyTorch golden outputs);
    /// native-bf16 rounds the factors of every product to bf16 and is tested to its own bound.
    pub enum Runtime: "runtime" {
        /// Hand-written step over `weights.npz` (`model::native`): no graph interpreter, no
        /// batch padding, AVX-512 where the CPU has it.
        Native = "native",
        /// The native step with the LSTM gate and transformer linear layers on Intel AMX tiles
        /// in bf16 (fp32 sums; embedding and heads stay fp32), opt-in: about twice the fp32
        /// throughput at a measured accuracy cost (docs/performance.md). Needs AMX-BF16 (Xeon
        /// 4th generation or later) and Linux.
        NativeBf16 = "native-bf16",
        /// tract-onnx over `model.onnx`: the reference runtime, and the one for directories
        /// without `weights.npz` (built with the `tract` cargo feature).
        Tract = "tract",
        /// The native step with the LSTM gate and transformer linear layers in int8 (weights
        /// quantised per output column, activations per row; exact integer sums with AVX-512
        /// VNNI `vpdpbusd`, AVX-512BW or AVX2 `vpmaddubsw`, whichever the CPU has, all with the
        /// same bits), embedding and heads fp32, opt-in: for CPUs without AMX, at a measured
        /// accuracy cost (docs/performance.md). Needs AVX2.
        NativeInt8 = "native-int8",
    }
}

impl Runtime {
    /// The native runtime a kernel belongs to.
    pub fn of_kernel(kernel: Kernel) -> Self {
        match kernel {
            Kernel::AmxBf16 => Runtime::NativeBf16,
            k if k.is_int8() => Runtime::NativeInt8,
            _ => Runtime::Native,
        }
    }

    /// Native (fp32) when the directory has its weights file, tract otherwise.
    pub fn preferred(dir: &ModelDir) -> Self {
        if dir.has_weights() {
            Runtime::Native
        } else {
            Runtime::Tract
        }
    }
}

/// A model directory loaded and checked; cheap to clone (shared state), Send + Sync.
#[derive(Clone)]
pub struct Model {
    inner: Arc<Inner>,
}

struct Inner {
    dir: ModelDir,
    backend: Backend,
}

pub(crate) enum Backend {
    Native(Arc<NativeNetwork>),
    #[cfg(feature = "tract")]
    Tract(Box<TractGraph>),
}

impl std::fmt::Debug for Model {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Model")
            .field("dir", &self.inner.dir.label())
            .field("runtime", &self.runtime())
            .field("hidden_size", &self.hidden_size())
            .field("plans", &self.cached_plans())
            .finish()
    }
}

impl Model {
    /// Opens `dir`, checks manifest and checksums, and loads it on its preferred runtime
    /// (`Runtime::preferred`). For tract no plan is optimised yet: see `warm_up`.
    pub fn load(dir: impl AsRef<Path>) -> Result<Self, ModelError> {
        Self::from_dir(ModelDir::open(dir)?)
    }

    pub fn load_with(dir: impl AsRef<Path>, runtime: Runtime) -> Result<Self, ModelError> {
        Self::from_dir_with(ModelDir::open(dir)?, runtime)
    }

    pub fn from_dir(dir: ModelDir) -> Result<Self, ModelError> {
        let runtime = Runtime::preferred(&dir);
        Self::from_dir_with(dir, runtime)
    }

    /// A native runtime on a kernel named by hand (benchmarks comparing the kernels of one
    /// CPU; `from_dir_with` names the runtime's own); an error where this CPU cannot run it.
    /// The runtime follows from the kernel (`Runtime::of_kernel`).
    pub fn native_with_kernel(dir: ModelDir, kernel: Kernel) -> Result<Self, ModelError> {
        let backend = Backend::Native(Arc::new(NativeNetwork::load_with(&dir, kernel)?));
        Ok(Self {
            inner: Arc::new(Inner { dir, backend }),
        })
    }

    /// Native: reads and packs `weights.npz` (an error if the directory has none). Tract:
    /// checks the graph against the manifest and types it.
    pub fn from_dir_with(dir: ModelDir, runtime: Runtime) -> Result<Self, ModelError> {
        let kernel = match runtime {
            Runtime::Native => Kernel::detect(),
            Runtime::NativeBf16 => Kernel::AmxBf16,
            Runtime::NativeInt8 => Kernel::int8(),
            #[cfg(feature = "tract")]
            Runtime::Tract => {
                let backend = Backend::Tract(Box::new(TractGraph::load(&dir)?));
                return Ok(Self {
                    inner: Arc::new(Inner { dir, backend }),
                });
            }
            #[cfg(not(feature = "tract"))]
            Runtime::Tract => {
                return Err(ModelError::NotBuilt {
                    runtime: Runtime::Tract,
                    feature: "tract",
                })
            }
        };
        Self::native_with_kernel(dir, kernel)
    }

    pub fn runtime(&self) -> Runtime {
        match &self.inner.backend {
            Backend::Native(net) => Runtime::of_kernel(net.kernel()),
            #[cfg(feature = "tract")]
            Backend::Tract(_) => Runtime::Tract,
        }
    }

    /// The native runtimes' inner loop on this CPU (AVX-512, AVX2, portable or AMX-BF16); none
    /// for tract.
    pub fn native_kernel(&self) -> Option<Kernel> {
        match &self.inner.backend {
            Backend::Native(net) => Some(net.kernel()),
            #[cfg(feature = "tract")]
            Backend::Tract(_) => None,
        }
    }

    pub(crate) fn backend(&self) -> &Backend {
        &self.inner.backend
    }

    #[cfg(feature = "tract")]
    pub(crate) fn tract_graph(&self) -> Result<&TractGraph, ModelError> {
        match &self.inner.backend {
            Backend::Tract(tract) => Ok(tract),
            Backend::Native(_) => Err(ModelError::NotBuilt {
                runtime: Runtime::Tract,
                feature: "tract",
            }),
        }
    }

    pub fn dir(&self) -> &ModelDir {
        &self.inner.dir
    }

    pub fn manifest(&self) -> &Manifest {
        self.inner.dir.manifest()
    }

    pub fn hidden_size(&self) -> usize {
        self.manifest().state.hidden_size
    }

    /// Values in each of `LstmState::h` and `LstmState::c`: 16 LSTMs x hidden size.
    pub fn state_len(&self) -> usize {
        NUM_LSTM * self.hidden_size()
    }

    /// A stepping context for one thread. Workers share this model's plans.
    pub fn worker(&self) -> ModelWorker {
        ModelWorker::new(self.clone())
    }

    /// Optimises the tract plans for every bucket of `batch_sizes` crossed with every entry of
    /// `frames`, so the first real steps do not pay for it (seconds per plan for the official
    /// model size). The native runtime has nothing to prepare.
    pub fn warm_up(&self, batch_sizes: &[usize], frames: &[usize]) -> Result<(), ModelError> {
        if frames.contains(&0) {
            return Err(ModelError::NoFrames);
        }
        #[cfg(feature = "tract")]
        if let Backend::Tract(tract) = &self.inner.backend {
            for &b in batch_sizes {
                for &t in frames {
                    tract.plan(batch_bucket(b), t)?;
                }
            }
        }
        #[cfg(not(feature = "tract"))]
        let _ = batch_sizes;
        Ok(())
    }

    /// Runs one real single-frame step from the zero state and checks the outputs are finite:
    /// proof that the model can serve (for a readiness probe).
    pub fn readiness_check(&self) -> Result<(), ModelError> {
        let features = vec![0.0; FEATURE_LEN];
        let mut state = LstmState::zeros(self.state_len());
        let mut worker = self.worker();
        worker.step(
            1,
            &mut [StepRequest {
                features: &features,
                state: &mut state,
            }],
        )?;
        Ok(())
    }

    /// The (batch, frames) sizes whose tract plans are optimised so far, sorted (none native).
    pub fn cached_plans(&self) -> Vec<(usize, usize)> {
        match &self.inner.backend {
            #[cfg(feature = "tract")]
            Backend::Tract(tract) => tract.cached_plans(),
            Backend::Native(_) => Vec::new(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn all_finite_finds_any_non_finite_value_in_any_block() {
        let mut values = vec![1.0f32; 1000];
        values[3] = -0.0;
        values[4] = f32::MIN_POSITIVE / 2.0; // subnormal
        values[5] = f32::MAX;
        assert!(all_finite(&values));
        assert!(all_finite(&[]));
        assert_eq!(first_non_finite(&values), None);
        for at in [0, 255, 256, 999] {
            for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
                let mut v = values.clone();
                v[at] = bad;
                assert!(!all_finite(&v), "{bad} at {at}");
                assert_eq!(first_non_finite(&v), Some(at), "{bad} at {at}");
            }
        }
    }

    #[test]
    fn buckets_are_powers_of_two_covering_the_batch() {
        let buckets: Vec<usize> = [0, 1, 2, 3, 4, 5, 8, 9, 33, 128].map(batch_bucket).to_vec();
        assert_eq!(buckets, vec![1, 1, 2, 4, 4, 8, 8, 16, 64, 128]);
    }

    #[test]
    fn model_and_worker_cross_threads() {
        fn send_sync<T: Send + Sync>() {}
        fn send<T: Send>() {}
        send_sync::<Model>();
        send::<ModelWorker>();
    }
}
