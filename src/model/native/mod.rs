//! The network written out by hand over packed weights (`weights.npz`): the same step as the ONNX
//! graph, without a graph runtime's per-operator overhead or batch padding. Only the LSTMs walk
//! the frames of a chunk one by one; everything else runs over all T x B rows at once.

#[cfg(target_arch = "x86_64")]
mod amx;
mod int8;
mod linear;
mod ops;
#[cfg(target_arch = "x86_64")]
mod simd;
mod weights;

use std::sync::Arc;

pub use linear::Kernel;
use linear::PackedLinear;
pub use weights::weights_layout;

use super::runtime::all_finite;
use super::{ModelDir, ModelError, StepOutput, StepRequest, FEATURE_LEN, NUM_BETAS};
use super::{Runtime, NUM_LSTM, POSE6D_LEN};

/// Part tokens per frame (head, hands, lower legs, pelvis, hands in the head frame).
const PARTS: usize = 8;
/// LayerNorm epsilons: the backbone's shared norm sets 1e-6, the transformer layers keep
/// PyTorch's default.
const BACKBONE_EPS: f32 = 1e-6;
const ENCODER_EPS: f32 = 1e-5;

/// The loaded, packed network; shared read-only by every worker thread.
pub struct NativeNetwork {
    hidden: usize,
    heads: usize,
    embed: PackedLinear,
    norm: (Vec<f32>, Vec<f32>),
    blocks: Vec<Block>,
    pose1: PackedLinear,
    pose2: PackedLinear,
    shape1: PackedLinear,
    shape2: PackedLinear,
    kernel: Kernel,
}

/// 8 LSTMs (one per part token) then the transformer layers that mix the tokens of a frame.
struct Block {
    lstms: Vec<Lstm>,
    layers: Vec<EncoderLayer>,
}

/// Gates of `[x | h]` in one product: weights `[4H, 2H]`, bias `b_ih + b_hh`.
struct Lstm {
    gates: PackedLinear,
}

/// PyTorch `TransformerEncoderLayer`, post-norm, ReLU feed-forward.
struct EncoderLayer {
    qkv: PackedLinear,
    out: PackedLinear,
    norm1: (Vec<f32>, Vec<f32>),
    ff1: PackedLinear,
    ff2: PackedLinear,
    norm2: (Vec<f32>, Vec<f32>),
}

impl std::fmt::Debug for NativeNetwork {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NativeNetwork")
            .field("hidden", &self.hidden)
            .field("blocks", &self.blocks.len())
            .field("kernel", &self.kernel)
            .finish()
    }
}

impl NativeNetwork {
    /// Reads and packs the directory's `weights.npz` with the fastest kernel of this CPU.
    pub fn load(dir: &ModelDir) -> Result<Self, ModelError> {
        Self::load_with(dir, Kernel::detect())
    }

    /// The same with a chosen kernel: an error, before anything is read, where this CPU or OS
    /// cannot run it.
    pub fn load_with(dir: &ModelDir, kernel: Kernel) -> Result<Self, ModelError> {
        kernel
            .runnable()
            .map_err(|reason| ModelError::Unsupported {
                runtime: Runtime::of_kernel(kernel).name(),
                reason,
            })?;
        let bytes = dir.weights_bytes()?;
        weights::load(dir, &bytes, kernel)
    }

    /// The inner loop every layer runs.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// Advances every request by `frames` frames. The caller has validated the requests
    /// (lengths, finite inputs); on a non-finite result nothing is written back.
    pub fn step(
        &self,
        frames: usize,
        batch: &mut [StepRequest<'_>],
        outputs: &mut [StepOutput],
        s: &mut Scratch,
    ) -> Result<(), ModelError> {
        let (n, h) = (batch.len(), self.hidden);
        s.size(self, n, frames);
        // Working copies of the state, LSTM-major ([k][session][H]), so one LSTM's rows are
        // contiguous for its product; written back only when every value came out finite.
        for (i, request) in batch.iter().enumerate() {
            for k in 0..NUM_LSTM {
                let row = (k * n + i) * h;
                s.h[row..row + h].copy_from_slice(&request.state.h[k * h..(k + 1) * h]);
                s.c[row..row + h].copy_from_slice(&request.state.c[k * h..(k + 1) * h]);
            }
        }
        for out in outputs.iter_mut() {
            out.pose6d.resize(frames * POSE6D_LEN, 0.0);
            out.betas.resize(frames * NUM_BETAS, 0.0);
        }
        // Rows are frame-major: row `t * n + i` is frame t of session i.
        for t in 0..frames {
            for (i, request) in batch.iter().enumerate() {
                let src = &request.features[t * FEATURE_LEN..(t + 1) * FEATURE_LEN];
                let row = t * n + i;
                s.x[row * FEATURE_LEN..(row + 1) * FEATURE_LEN].copy_from_slice(src);
            }
        }
        self.chunk(n, frames, s);
        for t in 0..frames {
            for (i, out) in outputs.iter_mut().enumerate() {
                let row = t * n + i;
                let pose = &s.pose[row * POSE6D_LEN..(row + 1) * POSE6D_LEN];
                let betas = &s.betas[row * NUM_BETAS..(row + 1) * NUM_BETAS];
                for (output, values) in [("pose6d", pose), ("betas", betas)] {
                    if !all_finite(values) {
                        return Err(ModelError::NonFiniteOutput { output, index: i });
                    }
                }
                out.pose6d[t * POSE6D_LEN..(t + 1) * POSE6D_LEN].copy_from_slice(pose);
                out.betas[t * NUM_BETAS..(t + 1) * NUM_BETAS].copy_from_slice(betas);
            }
        }
        for i in 0..n {
            for (output, state) in [("hn", &s.h), ("cn", &s.c)] {
                let finite = (0..NUM_LSTM).all(|k| {
                    let row = (k * n + i) * h;
                    all_finite(&state[row..row + h])
                });
                if !finite {
                    return Err(ModelError::NonFiniteOutput { output, index: i });
                }
            }
        }
        for (i, request) in batch.iter_mut().enumerate() {
            for k in 0..NUM_LSTM {
                let row = (k * n + i) * h;
                request.state.h[k * h..(k + 1) * h].copy_from_slice(&s.h[row..row + h]);
                request.state.c[k * h..(k + 1) * h].copy_from_slice(&s.c[row..row + h]);
            }
        }
        Ok(())
    }

    /// `frames` frames for `n` sessions: `s.x` in, `s.pose` / `s.betas` out (frame-major rows),
    /// `s.h` / `s.c` advanced by every frame.
    fn chunk(&self, n: usize, frames: usize, s: &mut Scratch) {
        #[cfg(target_arch = "x86_64")]
        if self.kernel.avx512() {
            // Safety: the AVX-512 kernels (fp32, AMX-BF16, the AVX-512 int8 ones) are only
            // chosen on CPUs that report AVX-512F (`Kernel::runnable`).
            return unsafe { self.chunk_avx512(n, frames, s) };
        }
        #[cfg(target_arch = "x86_64")]
        if self.kernel.avx2() {
            // Safety: the AVX2 kernels (fp32, int8) are only chosen on CPUs that report AVX2
            // and FMA.
            return unsafe { self.chunk_avx2(n, frames, s) };
        }
        self.chunk_body(n, frames, s)
    }

    /// The same code built with AVX2 and FMA enabled (8 lanes). The element-wise ops keep
    /// their results: Rust does not fuse a separate multiply and add into an FMA.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn chunk_avx2(&self, n: usize, frames: usize, s: &mut Scratch) {
        self.chunk_body(n, frames, s)
    }

    /// The same code built with AVX-512 enabled, so the inlined element-wise ops use 16 lanes.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx2,fma")]
    unsafe fn chunk_avx512(&self, n: usize, frames: usize, s: &mut Scratch) {
        self.chunk_body(n, frames, s)
    }

    /// Only the LSTMs walk the frames one by one; the embeddings, the transformer layers and the
    /// heads run over all `frames * n` rows at once. A row's arithmetic does not depend on the
    /// other rows, so a T-frame chunk gives bit for bit what T single-frame calls give.
    #[inline(always)]
    fn chunk_body(&self, n: usize, frames: usize, s: &mut Scratch) {
        let h = self.hidden;
        let width = PARTS * h;
        let rows = n * frames;
        let tokens = rows * PARTS;
        let pack = &mut s.pack;
        self.embed
            .forward(&s.x, FEATURE_LEN, rows, &mut s.tokens, width, pack);
        ops::leaky_relu(&mut s.tokens);
        ops::layer_norm(&mut s.tokens, h, &self.norm.0, &self.norm.1, BACKBONE_EPS);
        for (b, block) in self.blocks.iter().enumerate() {
            for (p, lstm) in block.lstms.iter().enumerate() {
                let k = b * PARTS + p;
                let state = k * n * h..(k + 1) * n * h;
                for t in 0..frames {
                    for i in 0..n {
                        let token = (t * n + i) * width + p * h;
                        let input = &mut s.lstm_in[i * 2 * h..(i + 1) * 2 * h];
                        input[..h].copy_from_slice(&s.tokens[token..token + h]);
                        input[h..].copy_from_slice(&s.h[state.start + i * h..][..h]);
                    }
                    lstm.gates
                        .forward(&s.lstm_in, 2 * h, n, &mut s.gates, 4 * h, pack);
                    let (hs, cs) = (&mut s.h[state.clone()], &mut s.c[state.clone()]);
                    ops::lstm_cell(&s.gates, hs, cs, h);
                    // The part's token was this LSTM's input; its output replaces it.
                    for i in 0..n {
                        let token = (t * n + i) * width + p * h;
                        s.tokens[token..token + h].copy_from_slice(&hs[i * h..(i + 1) * h]);
                    }
                }
            }
            for layer in &block.layers {
                let f = layer.ff1.n;
                let (norm1, norm2) = (&layer.norm1, &layer.norm2);
                layer
                    .qkv
                    .forward(&s.tokens, h, tokens, &mut s.qkv, 3 * h, pack);
                ops::attention(&s.qkv, &mut s.attn, PARTS, h, self.heads);
                layer.out.forward(&s.attn, h, tokens, &mut s.proj, h, pack);
                ops::add_assign(&mut s.tokens, &s.proj);
                ops::layer_norm(&mut s.tokens, h, &norm1.0, &norm1.1, ENCODER_EPS);
                layer.ff1.forward(&s.tokens, h, tokens, &mut s.ff, f, pack);
                ops::relu(&mut s.ff);
                layer.ff2.forward(&s.ff, f, tokens, &mut s.proj, h, pack);
                ops::add_assign(&mut s.tokens, &s.proj);
                ops::layer_norm(&mut s.tokens, h, &norm2.0, &norm2.1, ENCODER_EPS);
            }
        }
        let hh = self.pose1.n;
        for (first, second, out, width_out) in [
            (&self.pose1, &self.pose2, &mut s.pose, POSE6D_LEN),
            (&self.shape1, &self.shape2, &mut s.betas, NUM_BETAS),
        ] {
            first.forward(&s.tokens, width, rows, &mut s.head, hh, pack);
            ops::leaky_relu(&mut s.head);
            second.forward(&s.head, hh, rows, out, width_out, pack);
        }
    }
}

/// A worker's buffers, grown to the largest batch seen and then reused: a step allocates nothing.
#[derive(Debug, Default)]
pub struct Scratch {
    x: Buffer,
    tokens: Buffer,
    lstm_in: Buffer,
    gates: Buffer,
    h: Buffer,
    c: Buffer,
    qkv: Buffer,
    attn: Buffer,
    proj: Buffer,
    ff: Buffer,
    head: Buffer,
    pose: Buffer,
    betas: Buffer,
    pack: Vec<f32>,
}

/// A buffer that reads as exactly the current step's length but never gives back what it has
/// grown to: the server's batch size changes from call to call, and a `Vec` resized down and
/// up again zero-fills the regrown part every time (up to a megabyte per call at the
/// official size). Every value a step reads it has written first in the same step.
#[derive(Debug, Default)]
struct Buffer {
    storage: Vec<f32>,
    len: usize,
}

impl Buffer {
    fn set_len(&mut self, len: usize) {
        linear::grow(&mut self.storage, len);
        self.len = len;
    }
}

impl std::ops::Deref for Buffer {
    type Target = [f32];
    fn deref(&self) -> &[f32] {
        &self.storage[..self.len]
    }
}

impl std::ops::DerefMut for Buffer {
    fn deref_mut(&mut self) -> &mut [f32] {
        &mut self.storage[..self.len]
    }
}

impl Scratch {
    /// Exactly `n` sessions x `frames` frames in every buffer.
    fn size(&mut self, net: &NativeNetwork, n: usize, frames: usize) {
        let h = net.hidden;
        let f = net
            .blocks
            .first()
            .and_then(|b| b.layers.first())
            .map_or(0, |l| l.ff1.n);
        let rows = n * frames;
        let tokens = rows * PARTS;
        for (buffer, len) in [
            (&mut self.x, rows * FEATURE_LEN),
            (&mut self.tokens, tokens * h),
            (&mut self.lstm_in, n * 2 * h),
            (&mut self.gates, n * 4 * h),
            (&mut self.h, NUM_LSTM * n * h),
            (&mut self.c, NUM_LSTM * n * h),
            (&mut self.qkv, tokens * 3 * h),
            (&mut self.attn, tokens * h),
            (&mut self.proj, tokens * h),
            (&mut self.ff, tokens * f),
            (&mut self.head, rows * net.pose1.n),
            (&mut self.pose, rows * POSE6D_LEN),
            (&mut self.betas, rows * NUM_BETAS),
        ] {
            buffer.set_len(len);
        }
    }
}

/// A shared network plus one thread's scratch.
#[derive(Debug)]
pub struct NativeWorker {
    network: Arc<NativeNetwork>,
    scratch: Scratch,
}

impl NativeWorker {
    pub fn new(network: Arc<NativeNetwork>) -> Self {
        Self {
            network,
            scratch: Scratch::default(),
        }
    }

    pub fn step_into(
        &mut self,
        frames: usize,
        batch: &mut [StepRequest<'_>],
        outputs: &mut [StepOutput],
    ) -> Result<(), ModelError> {
        self.network.step(frames, batch, outputs, &mut self.scratch)
    }
}
