//! Dense layers `y = x W^T + b` with W packed once at load into 32-column panels, so a step only
//! packs its (small) activations. AVX-512 micro-kernel where the CPU has it, else AVX2 + FMA,
//! portable otherwise; AMX bf16 tiles when asked for (`amx`).

use super::int8::{self, Int8Weights};
#[cfg(target_arch = "x86_64")]
use super::{amx, simd};

/// Output columns per packed panel: two 16-lane AVX-512 registers.
pub(super) const NR: usize = 32;
/// Activation rows per micro-kernel call (24 accumulators + 2 weight registers of the 32).
pub(super) const MR: usize = 12;
/// Depth processed per pass, so a weight sub-panel (KC x 32 floats = 64 KB) stays in L2 next to
/// the packed activations while every row block uses it.
const KC: usize = 512;

crate::named_enum! {
    /// Which inner loop a layer runs; fixed at load (the CPU does not change under a process).
    /// The names are what `/v1/model` reports as `kernel`.
    pub enum Kernel: "kernel" {
        /// `std::arch` AVX-512F intrinsics (x86-64 CPUs that report the feature).
        Avx512 = "avx512",
        /// `std::arch` AVX2 + FMA intrinsics (x86-64 CPUs without AVX-512: AMD Zen 1-3, Intel
        /// Haswell to Comet Lake, Alder Lake and later client cores). Each output is summed in
        /// the same order with the same fused multiply-adds as `Avx512`, so the two give the
        /// same bits.
        Avx2 = "avx2",
        /// Plain Rust over the same packed layout; the compiler vectorises it for the target.
        Portable = "portable",
        /// Intel AMX tiles over bf16 weights and activations with fp32 sums (`amx`): opt-in, as
        /// it rounds the factors of every product to 8 significant bits.
        AmxBf16 = "amx-bf16",
        /// AVX2 `vpmaddubsw` over int8 weights (7 bits per output column) and 8-bit activations
        /// (per row and call), exact integer sums (`int8`): opt-in, for CPUs without AMX, as it
        /// quantises every factor.
        Int8Avx2 = "int8-avx2",
        /// The same products on 512-bit registers (AVX-512BW: Skylake-SP to Sapphire Rapids,
        /// Zen 4 and later); the same integers, so the same bits as `Int8Avx2`.
        Int8Avx512Bw = "int8-avx512bw",
        /// AVX-512 VNNI `vpdpbusd` (Cascade Lake, Ice Lake, Zen 4 and later): four products
        /// and their sum per lane in one instruction; again the same integers.
        Int8Avx512Vnni = "int8-avx512vnni",
    }
}

impl Kernel {
    /// The fastest kernel this CPU runs. The AVX-512 build of a step also enables AVX2 and
    /// FMA (`NativeNetwork::chunk_avx512`), so all three are checked.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            let avx2_fma =
                std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma");
            if avx2_fma && std::is_x86_feature_detected!("avx512f") {
                return Kernel::Avx512;
            }
            if avx2_fma {
                return Kernel::Avx2;
            }
        }
        Kernel::Portable
    }

    /// Every fp32 kernel this CPU runs, fastest first (for tests and benchmarks).
    pub fn fp32_runnable() -> Vec<Kernel> {
        [Kernel::Avx512, Kernel::Avx2, Kernel::Portable]
            .into_iter()
            .filter(|k| k.runnable().is_ok())
            .collect()
    }

    /// The int8 kernels, fastest first.
    pub const INT8: [Kernel; 3] = [
        Kernel::Int8Avx512Vnni,
        Kernel::Int8Avx512Bw,
        Kernel::Int8Avx2,
    ];

    /// The fastest int8 kernel this CPU runs, or `Int8Avx2` (whose load then says why not).
    pub fn int8() -> Self {
        Self::INT8
            .into_iter()
            .find(|k| k.runnable().is_ok())
            .unwrap_or(Kernel::Int8Avx2)
    }

    /// Whether the layers' products are int8 (`native-int8`).
    pub fn is_int8(self) -> bool {
        self.int8_path().is_some()
    }

    /// The instructions an int8 kernel sums with; none for the others.
    pub(super) fn int8_path(self) -> Option<int8::Path> {
        match self {
            Kernel::Int8Avx2 => Some(int8::Path::Avx2),
            Kernel::Int8Avx512Bw => Some(int8::Path::Avx512Bw),
            Kernel::Int8Avx512Vnni => Some(int8::Path::Avx512Vnni),
            _ => None,
        }
    }

    /// The AMX-BF16 kernel, or why this CPU or OS cannot run it.
    pub fn amx_bf16() -> Result<Self, String> {
        #[cfg(target_arch = "x86_64")]
        {
            if Kernel::detect() != Kernel::Avx512 {
                return Err("this CPU has no AVX-512".into());
            }
            amx::available().map(|()| Kernel::AmxBf16)
        }
        #[cfg(not(target_arch = "x86_64"))]
        Err("AMX-BF16 exists only on x86-64".into())
    }

    /// Whether this CPU (and OS) runs the kernel; the reason when not. Loading a network checks
    /// it first (to report the reason), and `PackedLinear::new` asserts it (the check is
    /// cached), so a kernel named by hand cannot reach an unsupported instruction.
    pub fn runnable(self) -> Result<(), String> {
        match self {
            Kernel::Portable => Ok(()),
            Kernel::Avx512 if Kernel::detect() == Kernel::Avx512 => Ok(()),
            Kernel::Avx512 => Err("this CPU has no AVX-512".into()),
            Kernel::Avx2 if matches!(Kernel::detect(), Kernel::Avx512 | Kernel::Avx2) => Ok(()),
            Kernel::Avx2 => Err("this CPU has no AVX2 and FMA".into()),
            Kernel::AmxBf16 => Kernel::amx_bf16().map(|_| ()),
            Kernel::Int8Avx2 => Kernel::Avx2.runnable(),
            Kernel::Int8Avx512Bw => {
                Kernel::Avx512.runnable()?;
                #[cfg(target_arch = "x86_64")]
                if std::is_x86_feature_detected!("avx512bw") {
                    return Ok(());
                }
                Err("this CPU has no AVX-512BW".into())
            }
            Kernel::Int8Avx512Vnni => {
                Kernel::Int8Avx512Bw.runnable()?;
                #[cfg(target_arch = "x86_64")]
                if std::is_x86_feature_detected!("avx512vnni") {
                    return Ok(());
                }
                Err("this CPU has no AVX-512 VNNI".into())
            }
        }
    }

    /// The fp32 kernel of the same CPU, for the layers a bf16 or int8 network keeps exact.
    pub fn fp32(self) -> Self {
        match self {
            Kernel::AmxBf16 => Kernel::Avx512,
            Kernel::Int8Avx2 => Kernel::Avx2,
            Kernel::Int8Avx512Bw | Kernel::Int8Avx512Vnni => Kernel::Avx512,
            other => other,
        }
    }

    /// Whether the element-wise ops may be built for AVX-512 (every AMX CPU has it too).
    pub fn avx512(self) -> bool {
        self.fp32() == Kernel::Avx512
    }

    /// Whether the element-wise ops may be built for AVX2 and FMA.
    pub fn avx2(self) -> bool {
        self.fp32() == Kernel::Avx2
    }
}

/// Makes `buffer` at least `len` long and never shorter: scratch shared by layers (and steps)
/// of every size would otherwise be truncated and zero-filled again on the next larger one.
pub(super) fn grow(buffer: &mut Vec<f32>, len: usize) {
    if buffer.len() < len {
        buffer.resize(len, 0.0);
    }
}

/// A linear layer's weights in panel order plus its bias.
pub struct PackedLinear {
    /// Inputs (K) and outputs (N).
    pub k: usize,
    pub n: usize,
    body: Body,
    /// Zero-padded to whole panels (`NR`, a multiple of the AMX tile width): both kernels read
    /// it in 16-lane units.
    bias: Vec<f32>,
    kernel: Kernel,
}

enum Body {
    /// Panel `p`, depth `kk`, lane `j` at `panels[(p * k + kk) * NR + j]` = `W[p * NR + j, kk]`;
    /// the columns past `n` in the last panel are zero. Stored in 64-byte units so every
    /// 16-lane load is aligned.
    Panels(Vec<Aligned>),
    #[cfg(target_arch = "x86_64")]
    Amx(amx::AmxWeights),
    Int8(Int8Weights),
}

#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct Aligned([f32; 16]);

impl std::fmt::Debug for PackedLinear {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PackedLinear")
            .field("k", &self.k)
            .field("n", &self.n)
            .field("kernel", &self.kernel)
            .finish()
    }
}

impl PackedLinear {
    /// `weight` is `[n, k]` row-major (PyTorch's `[out, in]`), `bias` has `n` values.
    pub fn new(weight: &[f32], bias: &[f32], n: usize, k: usize, kernel: Kernel) -> Self {
        Self::new_segmented(weight, bias, n, k, kernel, &[])
    }

    /// The same for an input made of parts with different ranges (an LSTM's `[x | h]`):
    /// `splits` are where each later part starts (multiples of 4). Only the int8 kernel uses
    /// them, quantising each part with its own scale; the float kernels compute the same.
    pub fn new_segmented(
        weight: &[f32],
        bias: &[f32],
        n: usize,
        k: usize,
        kernel: Kernel,
        splits: &[usize],
    ) -> Self {
        assert_eq!(weight.len(), n * k, "weight shape");
        assert_eq!(bias.len(), n, "bias length");
        // Safety net for the unsafe dispatch in `forward`: the network loader reports this
        // error properly before any layer is built.
        if let Err(reason) = kernel.runnable() {
            panic!("{kernel:?} layer on a machine that cannot run it: {reason}");
        }
        let mut padded_bias = bias.to_vec();
        padded_bias.resize(n.div_ceil(NR) * NR, 0.0);
        let body = match kernel {
            #[cfg(target_arch = "x86_64")]
            Kernel::AmxBf16 => Body::Amx(amx::AmxWeights::new(weight, n, k)),
            _ if kernel.is_int8() => Body::Int8(Int8Weights::new(weight, n, k, splits)),
            _ => Body::Panels(panels(weight, n, k)),
        };
        Self {
            k,
            n,
            body,
            bias: padded_bias,
            kernel,
        }
    }

    /// `y[r * y_stride + j] = b[j] + sum_kk x[r * x_stride + kk] W[j, kk]` for `rows` rows.
    /// `scratch` holds the packed activations between calls (no allocation once it has grown).
    pub fn forward(
        &self,
        x: &[f32],
        x_stride: usize,
        rows: usize,
        y: &mut [f32],
        y_stride: usize,
        scratch: &mut Vec<f32>,
    ) {
        if rows == 0 {
            return;
        }
        assert!(x_stride >= self.k && y_stride >= self.n, "strides");
        assert!(x.len() >= (rows - 1) * x_stride + self.k, "x too short");
        assert!(y.len() >= (rows - 1) * y_stride + self.n, "y too short");
        let panels = match &self.body {
            Body::Panels(panels) => panels.as_ptr().cast::<f32>(),
            #[cfg(target_arch = "x86_64")]
            // Safety: an `Amx` body is only built for `Kernel::AmxBf16` after `runnable()`
            // (AVX-512 CPU, AMX-BF16 reported, tile state granted); the asserts above bound
            // the slices and `rows` is at least 1.
            Body::Amx(tiles) => {
                return unsafe {
                    tiles.forward(x, x_stride, rows, y, y_stride, &self.bias, scratch)
                }
            }
            // Safety: an `Int8` body is only built for an int8 kernel after `runnable()` (its
            // instructions reported); the asserts above bound the slices.
            Body::Int8(weights) => {
                let path = self.kernel.int8_path().expect("an int8 kernel");
                return unsafe {
                    weights.forward(x, x_stride, rows, y, y_stride, &self.bias, scratch, path)
                };
            }
        };
        let row_blocks = rows.div_ceil(MR);
        let mut k0 = 0;
        while k0 < self.k {
            let depth = KC.min(self.k - k0);
            pack_rows(x, x_stride, rows, k0, depth, scratch);
            for p in 0..self.n.div_ceil(NR) {
                let cols = NR.min(self.n - p * NR);
                for rb in 0..row_blocks {
                    let block = Block {
                        rows: MR.min(rows - rb * MR),
                        cols,
                        depth,
                        first: k0 == 0,
                    };
                    let a = &scratch[rb * depth * MR..(rb + 1) * depth * MR];
                    // Safety: the asserts above bound every row and column the block touches;
                    // the panel holds `k` depths of `NR` lanes for panel `p`.
                    unsafe {
                        let b = panels.add((p * self.k + k0) * NR);
                        let c = y.as_mut_ptr().add(rb * MR * y_stride + p * NR);
                        let bias = self.bias.as_ptr().add(p * NR);
                        self.block(block, a.as_ptr(), b, bias, c, y_stride);
                    }
                }
            }
            k0 += depth;
        }
    }

    /// Safety: `a` holds `depth * MR` packed values, `b` `depth * NR`, `bias` `cols`, and `c`
    /// is writable for `rows` rows of `cols` values at stride `ldc`.
    unsafe fn block(
        &self,
        block: Block,
        a: *const f32,
        b: *const f32,
        bias: *const f32,
        c: *mut f32,
        ldc: usize,
    ) {
        match self.kernel {
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx512 => simd::avx512::block(block, a, b, bias, c, ldc),
            #[cfg(target_arch = "x86_64")]
            Kernel::Avx2 => simd::avx2::block(block, a, b, bias, c, ldc),
            _ => portable_block(block, a, b, bias, c, ldc),
        }
    }
}

/// `weight` (`[n, k]`) in `NR`-column panels: panel `p`, depth `kk`, lane `j` at
/// `(p * k + kk) * NR + j`; the columns past `n` in the last panel are zero.
fn panels(weight: &[f32], n: usize, k: usize) -> Vec<Aligned> {
    let panel_count = n.div_ceil(NR);
    let mut flat = vec![0.0f32; panel_count * k * NR];
    for p in 0..panel_count {
        for j in 0..NR.min(n - p * NR) {
            let row = &weight[(p * NR + j) * k..(p * NR + j + 1) * k];
            for (kk, &w) in row.iter().enumerate() {
                flat[(p * k + kk) * NR + j] = w;
            }
        }
    }
    flat.chunks_exact(16)
        .map(|c| Aligned(c.try_into().expect("16 lanes")))
        .collect()
}

/// One micro-kernel call: up to MR rows by up to NR columns over `depth` inputs; the first pass
/// over K starts from the bias, later ones add to what `c` holds.
#[derive(Clone, Copy)]
pub(super) struct Block {
    pub rows: usize,
    pub cols: usize,
    pub depth: usize,
    pub first: bool,
}

/// Copies `rows` rows of `x[.., k0..k0 + depth]` into MR-row blocks, depth-major inside a block
/// (`a[kk * MR + r]`). The slots past `rows` in the last block keep whatever they held: both
/// kernels store only a block's real rows, so those values never reach an output.
fn pack_rows(x: &[f32], stride: usize, rows: usize, k0: usize, depth: usize, a: &mut Vec<f32>) {
    let blocks = rows.div_ceil(MR);
    grow(a, blocks * depth * MR);
    for rb in 0..blocks {
        let dst = &mut a[rb * depth * MR..(rb + 1) * depth * MR];
        for r in 0..MR.min(rows - rb * MR) {
            let start = (rb * MR + r) * stride + k0;
            for (kk, &v) in x[start..start + depth].iter().enumerate() {
                dst[kk * MR + r] = v;
            }
        }
    }
}

/// Rows and columns of one register tile of the portable kernel: 4 x 8 sums are 8 registers of
/// 4 lanes (SSE2, NEON), which the compiler keeps in registers; the whole 12 x 32 block spilled
/// on every multiply-add (10-30x slower, docs/performance.md).
const PORTABLE_ROWS: usize = 4;
const PORTABLE_COLS: usize = 8;

/// Safety: as `PackedLinear::block`.
unsafe fn portable_block(
    block: Block,
    a: *const f32,
    b: *const f32,
    bias: *const f32,
    c: *mut f32,
    ldc: usize,
) {
    for c0 in (0..block.cols).step_by(PORTABLE_COLS) {
        let cols = PORTABLE_COLS.min(block.cols - c0);
        for r0 in (0..block.rows).step_by(PORTABLE_ROWS) {
            let rows = PORTABLE_ROWS.min(block.rows - r0);
            portable_tile(
                block,
                rows,
                cols,
                a.add(r0),
                b.add(c0),
                bias.add(c0),
                c.add(r0 * ldc + c0),
                ldc,
            );
        }
    }
}

/// One tile: `rows` x `cols` of the block from `a` (its first row) and `b` (its first column),
/// summed from the bias or the previous pass, one multiply and one add per input, in order.
/// Padding rows and columns are computed in registers and never stored.
///
/// Safety: as `PackedLinear::block`, for the tile's rows and columns.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
unsafe fn portable_tile(
    block: Block,
    rows: usize,
    cols: usize,
    a: *const f32,
    b: *const f32,
    bias: *const f32,
    c: *mut f32,
    ldc: usize,
) {
    let mut acc = [[0.0f32; PORTABLE_COLS]; PORTABLE_ROWS];
    for (r, row) in acc.iter_mut().enumerate().take(rows) {
        for (j, v) in row.iter_mut().enumerate().take(cols) {
            *v = if block.first {
                *bias.add(j)
            } else {
                *c.add(r * ldc + j)
            };
        }
    }
    for kk in 0..block.depth {
        // The panel's columns past the layer's last are zero; what the block's rows past its
        // last hold does not matter, as those sums are never stored.
        let w: &[f32; PORTABLE_COLS] = &*b.add(kk * NR).cast();
        let x: &[f32; PORTABLE_ROWS] = &*a.add(kk * MR).cast();
        for (row, &x) in acc.iter_mut().zip(x) {
            for (v, &w) in row.iter_mut().zip(w) {
                *v += x * w;
            }
        }
    }
    for (r, row) in acc.iter().enumerate().take(rows) {
        for (j, &v) in row.iter().enumerate().take(cols) {
            *c.add(r * ldc + j) = v;
        }
    }
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// Deterministic values in [-0.5, 0.5) for the kernel tests (`int8` uses them too).
    pub(in crate::model::native) fn values(n: usize, seed: u64) -> Vec<f32> {
        // A small LCG: deterministic, no dependency.
        let mut s = seed.wrapping_mul(6364136223846793005).wrapping_add(1);
        (0..n)
            .map(|_| {
                s = s
                    .wrapping_mul(6364136223846793005)
                    .wrapping_add(1442695040888963407);
                ((s >> 40) as f32 / (1u64 << 24) as f32) - 0.5
            })
            .collect()
    }

    fn reference(
        x: &[f32],
        xs: usize,
        rows: usize,
        w: &[f32],
        b: &[f32],
        n: usize,
        k: usize,
    ) -> Vec<f64> {
        let mut y = vec![0.0; rows * n];
        for r in 0..rows {
            for j in 0..n {
                let dot: f64 = (0..k)
                    .map(|kk| f64::from(x[r * xs + kk]) * f64::from(w[j * k + kk]))
                    .sum();
                y[r * n + j] = dot + f64::from(b[j]);
            }
        }
        y
    }

    /// Odd sizes cover row tails (rows % 12), column tails (n % 32, n < 16) and depth passes
    /// (k > 512), with strided input and output.
    #[test]
    fn every_kernel_matches_a_float64_reference() {
        let mut kernels = Kernel::fp32_runnable();
        for kernel in [Kernel::Avx512, Kernel::Avx2] {
            if let Err(reason) = kernel.runnable() {
                eprintln!("{kernel:?} kernel not tested: {reason}");
            }
        }
        match Kernel::amx_bf16() {
            Ok(amx) => kernels.push(amx),
            Err(reason) => eprintln!("AMX-BF16 kernel not tested: {reason}"),
        }
        for &(rows, k, n) in &[
            (1, 3, 5),
            (12, 64, 32),
            (13, 135, 132),
            (25, 600, 16),
            (7, 1100, 47),
            // AMX row-block pairs (rows > 16), overlapping at the tail, with a column spill.
            (40, 70, 47),
            (20, 64, 20),
            // Pairs over several column groups (4, 4, 1 tiles) with odd depth and a spill.
            (33, 135, 132),
        ] {
            let (xs, ys) = (k + 3, n + 5);
            let x = values(rows * xs, 1);
            let w = values(n * k, 2);
            let b = values(n, 3);
            let exact = reference(&x, xs, rows, &w, &b, n, k);
            // bf16 kernels see rounded factors; their products are then exact in fp32.
            #[cfg(target_arch = "x86_64")]
            let rounded = {
                let round = |v: &[f32]| -> Vec<f32> {
                    v.iter().map(|&v| amx::from_bf16(amx::to_bf16(v))).collect()
                };
                reference(&round(&x), xs, rows, &round(&w), &b, n, k)
            };
            for &kernel in &kernels {
                #[cfg(target_arch = "x86_64")]
                let want = if kernel == Kernel::AmxBf16 {
                    &rounded
                } else {
                    &exact
                };
                #[cfg(not(target_arch = "x86_64"))]
                let want = &exact;
                let layer = PackedLinear::new(&w, &b, n, k, kernel);
                let mut y = vec![f32::NAN; rows * ys];
                layer.forward(&x, xs, rows, &mut y, ys, &mut Vec::new());
                for r in 0..rows {
                    for j in 0..n {
                        let got = f64::from(y[r * ys + j]);
                        let err = (got - want[r * n + j]).abs();
                        assert!(
                            err < 1e-4,
                            "{kernel:?} {rows}x{k}x{n} [{r},{j}] off by {err}"
                        );
                    }
                    // Columns between n and the stride are never written.
                    assert!(y[r * ys + n..(r + 1) * ys].iter().all(|v| v.is_nan()));
                }
            }
        }
    }

    /// The SIMD kernels sum each output from its bias with one fused multiply-add per input, in
    /// input order (depth passes continue from the stored sum): the bits of this scalar model,
    /// so a session moves between AVX2 and AVX-512 replicas bit for bit.
    #[test]
    fn the_simd_kernels_give_the_bits_of_ordered_fused_sums() {
        let simd: Vec<Kernel> = Kernel::fp32_runnable()
            .into_iter()
            .filter(|&k| k != Kernel::Portable)
            .collect();
        if simd.is_empty() {
            eprintln!("no AVX2 or AVX-512 kernel on this CPU: not tested");
            return;
        }
        for &(rows, k, n) in &[(1, 3, 5), (13, 135, 132), (7, 1100, 47), (25, 600, 16)] {
            let x = values(rows * k, 4);
            let w = values(n * k, 5);
            let b = values(n, 6);
            let want: Vec<u32> = (0..rows * n)
                .map(|i| {
                    let (r, j) = (i / n, i % n);
                    (0..k)
                        .fold(b[j], |acc, kk| x[r * k + kk].mul_add(w[j * k + kk], acc))
                        .to_bits()
                })
                .collect();
            for &kernel in &simd {
                let layer = PackedLinear::new(&w, &b, n, k, kernel);
                let mut y = vec![0.0; rows * n];
                layer.forward(&x, k, rows, &mut y, n, &mut Vec::new());
                let got: Vec<u32> = y.iter().map(|v| v.to_bits()).collect();
                assert!(
                    got == want,
                    "{kernel:?} {rows}x{k}x{n}: not the ordered FMA sums"
                );
            }
        }
    }
}
