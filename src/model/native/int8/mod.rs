//! Int8 layers (the `Kernel::Int8*` kernels): weights quantised once per output column,
//! activations per row and call, products summed exactly in integers, then scaled back to f32.
//! A quarter of the fp32 weight bytes. The sums run on AVX2 `vpmaddubsw` (u8 x s8 pairs), the
//! same on 512-bit registers with AVX-512BW, or AVX-512 VNNI `vpdpbusd` (4 products into i32
//! in one instruction).
//!
//! `vpmaddubsw` saturates each pair sum to i16: weights are held to +-64 and activations to
//! 0..255, so a pair is at most 2 * 255 * 64 = 32640 and never saturates. The AVX2 path also
//! adds two groups' pair sums in i16 before widening (three multiplier instructions per 64
//! products instead of four), so each column's step is coarse enough that every quad of
//! weights one i16 lane then sums has positive and negative totals of at most 128
//! (`QUAD_LIMIT`). The i32 accumulators hold K * 255 * 64 (< 2^31 for K < 131 000). Every path
//! therefore gives exactly the scalar reference's sums, and the tests hold each one to it bit
//! for bit.

use super::linear::grow;
use quads::{limit_quad, quads, Quad, QUAD_LIMIT};

mod quads;

/// Largest weight magnitude after quantisation (see the module note on saturation).
pub(super) const WEIGHT_LEVELS: i32 = 64;
/// Activations are unsigned 0..=ACTIVATION_MAX with a zero point per row.
const ACTIVATION_MAX: i32 = 255;
/// Output columns per panel: two 8-lane i32 registers, or one 16-lane.
const COLS: usize = 16;
/// Activation rows per micro-kernel tile (AVX2: 8 accumulators, two groups' 4 weight vectors and
/// 2 broadcasts, 1 ones of the 16 ymm registers).
const ROWS: usize = 4;

/// Which instructions sum the products; all give the same integers. The caller has checked
/// the CPU (`Kernel::runnable`) before naming a SIMD path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Path {
    /// Plain Rust (any CPU; the tests' yardstick). No kernel names it: every CPU that runs
    /// native-int8 has AVX2.
    #[cfg_attr(not(test), allow(dead_code))]
    Reference,
    /// AVX2 `vpmaddubsw` (two groups' pair sums added in i16) + `vpmaddwd` on 256-bit
    /// registers.
    Avx2,
    /// The same pair on 512-bit registers: one register per 16-column panel.
    Avx512Bw,
    /// AVX-512 VNNI `vpdpbusd`: 64 products and their sums in one instruction.
    Avx512Vnni,
}

/// Depth rounded up to whole groups of 4 (one i32 lane of `vpmaddwd` sums 4 products).
fn depth4(k: usize) -> usize {
    k.div_ceil(4)
}

/// A layer's int8 weights in panel order, with per-column scales and sums.
pub(super) struct Int8Weights {
    k: usize,
    n: usize,
    /// Panel `p`, depth group `g`, column `j`, byte `b` at `((p * groups + g) * COLS + j) * 4 +
    /// b` = q(W[p * COLS + j, 4 g + b]); zero past `n` and `k`.
    panels: Vec<i8>,
    /// W[j, :] = scale[j] * q[j, :] (approximately); padded to whole panels.
    scale: Vec<f32>,
    /// Input ranges quantised each with their own scale (an LSTM's `[x | h]`: the token and
    /// the state differ in range, and one scale for both cost the state its resolution).
    segments: Vec<(usize, usize)>,
    /// `colsum[s * padded_n + j]` = sum over segment s of q[j, kk], for its zero point.
    colsum: Vec<i32>,
}

impl Int8Weights {
    /// `splits`: where a new input segment starts (multiples of 4, increasing, inside k).
    pub fn new(weight: &[f32], n: usize, k: usize, splits: &[usize]) -> Self {
        let groups = depth4(k);
        let panel_count = n.div_ceil(COLS);
        let bounds: Vec<usize> = std::iter::once(0)
            .chain(splits.iter().copied())
            .chain(std::iter::once(k))
            .collect();
        assert!(
            bounds.windows(2).all(|w| w[0] < w[1]) && splits.iter().all(|s| s % 4 == 0),
            "segments must increase and start on whole groups of 4"
        );
        let segments: Vec<(usize, usize)> = bounds.windows(2).map(|w| (w[0], w[1])).collect();
        let padded_n = panel_count * COLS;
        let mut panels = vec![0i8; panel_count * groups * COLS * 4];
        let mut scale = vec![0.0f32; padded_n];
        let mut colsum = vec![0i32; segments.len() * padded_n];
        let mut q = vec![0i32; k];
        // The same depth indices for every column.
        let layer_quads: Vec<Quad> = segments
            .iter()
            .flat_map(|&(start, end)| quads(start, end))
            .collect();
        for j in 0..n {
            let row = &weight[j * k..(j + 1) * k];
            // The finest step at which every weight fits +-WEIGHT_LEVELS and every quad
            // QUAD_LIMIT: a column with a heavy quad gets a coarser step rather than a clipped
            // weight (clipping cost more accuracy; 71 % of the default model's columns keep
            // all 64 levels).
            let max = row.iter().fold(0.0f32, |m, w| m.max(w.abs()));
            let quad_max = layer_quads
                .iter()
                .fold(0.0f32, |m, quad| m.max(quad.extent(row)));
            let step = (max / WEIGHT_LEVELS as f32).max(quad_max / QUAD_LIMIT as f32);
            let s = if step > 0.0 { step } else { 1.0 };
            scale[j] = s;
            for (q, &w) in q.iter_mut().zip(row) {
                *q = (w / s)
                    .round()
                    .clamp(-WEIGHT_LEVELS as f32, WEIGHT_LEVELS as f32) as i32;
            }
            for quad in &layer_quads {
                limit_quad(&mut q, quad);
            }
            let (p, jj) = (j / COLS, j % COLS);
            for (kk, &q) in q.iter().enumerate() {
                let segment = segments.iter().position(|&(_, end)| kk < end).unwrap_or(0);
                colsum[segment * padded_n + j] += q;
                panels[((p * groups + kk / 4) * COLS + jj) * 4 + kk % 4] = q as i8;
            }
        }
        Self {
            k,
            n,
            panels,
            scale,
            segments,
            colsum,
        }
    }

    /// `y[r * y_stride + j] = b[j] + sum_kk x[r, kk] W[j, kk]` through the quantised weights,
    /// summed on `path`; every path gives the same bits. `scratch` holds the quantised rows.
    ///
    /// Safety: the CPU supports `path`'s instructions (AVX2 and FMA for all SIMD paths, plus
    /// AVX-512F/BW, plus AVX-512 VNNI); the slices are as `PackedLinear::forward` asserts.
    #[allow(clippy::too_many_arguments)]
    pub unsafe fn forward(
        &self,
        x: &[f32],
        x_stride: usize,
        rows: usize,
        y: &mut [f32],
        y_stride: usize,
        bias: &[f32],
        scratch: &mut Vec<f32>,
        path: Path,
    ) {
        let io = Io {
            x,
            x_stride,
            rows,
            y,
            y_stride,
            bias,
        };
        match path {
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 => self.forward_avx2(io, scratch),
            #[cfg(target_arch = "x86_64")]
            Path::Avx512Bw => self.forward_avx512bw(io, scratch),
            #[cfg(target_arch = "x86_64")]
            Path::Avx512Vnni => self.forward_vnni(io, scratch),
            _ => self.forward_body(io, scratch, reference_tile, reference_pack),
        }
    }

    /// The body built with AVX2 and FMA, so the quantisation and the scaling (`mul_add`)
    /// compile to vector instructions instead of calls.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn forward_avx2(&self, io: Io<'_>, scratch: &mut Vec<f32>) {
        self.forward_body(
            io,
            scratch,
            // Safety (both): this function runs only on CPUs with AVX2; the slices hold the
            // groups.
            |a, w, groups, rows, sums| unsafe { avx2_tile(a, w, groups, rows, sums) },
            |values, inverse, zero_point, dst| unsafe {
                avx2_pack(values, inverse, zero_point, dst)
            },
        )
    }

    /// The body built with AVX-512 (the epilogue on 16 lanes) over the 512-bit pair sums.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512bw,avx2,fma")]
    unsafe fn forward_avx512bw(&self, io: Io<'_>, scratch: &mut Vec<f32>) {
        self.forward_body(
            io,
            scratch,
            // Safety (both): this function runs only on CPUs with AVX-512BW (and so AVX2).
            |a, w, groups, rows, sums| unsafe { avx512bw_tile(a, w, groups, rows, sums) },
            |values, inverse, zero_point, dst| unsafe {
                avx2_pack(values, inverse, zero_point, dst)
            },
        )
    }

    /// The same over `vpdpbusd`.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512bw,avx512vnni,avx2,fma")]
    unsafe fn forward_vnni(&self, io: Io<'_>, scratch: &mut Vec<f32>) {
        self.forward_body(
            io,
            scratch,
            // Safety (both): this function runs only on CPUs with AVX-512 VNNI (and so AVX2).
            |a, w, groups, rows, sums| unsafe { vnni_tile(a, w, groups, rows, sums) },
            |values, inverse, zero_point, dst| unsafe {
                avx2_pack(values, inverse, zero_point, dst)
            },
        )
    }

    #[inline(always)]
    fn forward_body(
        &self,
        io: Io<'_>,
        scratch: &mut Vec<f32>,
        tile: impl Fn(&[u8], PanelRun<'_>, usize, usize, &mut Sums),
        pack: impl Fn(&[f32], f32, i32, &mut [u8]),
    ) {
        let Io {
            x,
            x_stride,
            rows,
            y,
            y_stride,
            bias,
        } = io;
        let groups = depth4(self.k);
        let blocks = rows.div_ceil(ROWS);
        // The packed rows as bytes inside the f32 scratch: block `rb`, group `g`, row `r`,
        // byte `b` at `((rb * groups + g) * ROWS + r) * 4 + b`. After them, each row's scale
        // and zero point per segment (`quants[(row * segments + s) * 2 ..]`; no allocation
        // once the scratch has grown).
        let bytes = blocks * groups * ROWS * 4;
        let words = bytes.div_ceil(4);
        let nseg = self.segments.len();
        grow(scratch, words + 2 * rows * nseg);
        let (packed, quants) = scratch.split_at_mut(words);
        // Safety: `words` f32 slots are at least `bytes` bytes, and u8 has no alignment.
        let packed =
            unsafe { std::slice::from_raw_parts_mut(packed.as_mut_ptr().cast::<u8>(), bytes) };
        quantise_rows(
            x,
            x_stride,
            rows,
            &self.segments,
            groups,
            packed,
            quants,
            pack,
        );
        let padded_n = self.scale.len();
        let panel_bytes = groups * COLS * 4;
        let panel_count = self.n.div_ceil(COLS);
        let mut sums: Sums = [[0i32; COLS * PANELS]; ROWS];
        for p in (0..panel_count).step_by(PANELS) {
            let count = PANELS.min(panel_count - p);
            let first = p * COLS;
            let cols = (count * COLS).min(self.n - first);
            for rb in 0..blocks {
                let a = &packed[rb * groups * ROWS * 4..(rb + 1) * groups * ROWS * 4];
                let real = ROWS.min(rows - rb * ROWS);
                for (seg, &(start, end)) in self.segments.iter().enumerate() {
                    let (g0, g1) = (start / 4, depth4(end));
                    let a = &a[g0 * ROWS * 4..g1 * ROWS * 4];
                    let run = PanelRun {
                        w: &self.panels[p * panel_bytes + g0 * COLS * 4
                            ..(p + count - 1) * panel_bytes + g1 * COLS * 4],
                        stride: panel_bytes,
                        count,
                    };
                    tile(a, run, g1 - g0, real, &mut sums);
                    let colsum = &self.colsum[seg * padded_n + first..][..cols];
                    let scale = &self.scale[first..][..cols];
                    let bias = &bias[first..][..cols];
                    for (r, sums) in sums.iter().enumerate().take(real) {
                        let row = rb * ROWS + r;
                        let at = (row * nseg + seg) * 2;
                        let (row_scale, zero_point) = (quants[at], quants[at + 1] as i32);
                        let out = &mut y[row * y_stride + first..][..cols];
                        let terms = sums.iter().zip(colsum).zip(scale).zip(bias);
                        for (o, (((&sum, &colsum), &w_scale), &b)) in out.iter_mut().zip(terms) {
                            let exact = sum - zero_point * colsum;
                            // The first segment starts from the bias, the others from its sum
                            // (no bias copy per tile).
                            let from = if seg == 0 { b } else { *o };
                            *o = (exact as f32).mul_add(row_scale * w_scale, from);
                        }
                    }
                }
            }
        }
    }
}

/// Panels one tile covers: a row's broadcast feeds both, and (VNNI) 8 accumulators hide the
/// instruction's latency.
const PANELS: usize = 2;

/// One tile's integer sums: `ROWS` rows (the first `rows` real) by up to `PANELS * COLS`
/// columns.
type Sums = [[i32; COLS * PANELS]; ROWS];

/// The weights of one tile: `count` (1 or `PANELS`) panels `stride` bytes apart, each from the
/// segment's first group; `w` ends with the last panel's last group.
#[derive(Clone, Copy)]
struct PanelRun<'a> {
    w: &'a [i8],
    stride: usize,
    count: usize,
}

impl PanelRun<'_> {
    /// Checks that `groups` groups of every panel lie inside `w` (the SIMD tiles read through
    /// raw pointers).
    fn holds(&self, groups: usize) -> bool {
        (1..=PANELS).contains(&self.count)
            && self.w.len() >= (self.count - 1) * self.stride + groups * COLS * 4
    }
}

/// A forward call's operands, passed as one to the per-CPU bodies.
struct Io<'a> {
    x: &'a [f32],
    x_stride: usize,
    rows: usize,
    y: &'a mut [f32],
    y_stride: usize,
    bias: &'a [f32],
}

/// Quantises each row to 0..=255 with its own scale and zero point (the range always includes
/// 0, so zero stays exact) into `packed`; `quants[2 r]` gets the scale, `quants[2 r + 1]` the
/// zero point (an integer, exact in f32). `pack` writes one segment of one row.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn quantise_rows(
    x: &[f32],
    stride: usize,
    rows: usize,
    segments: &[(usize, usize)],
    groups: usize,
    packed: &mut [u8],
    quants: &mut [f32],
    pack: impl Fn(&[f32], f32, i32, &mut [u8]),
) {
    for r in 0..rows {
        let (rb, rr) = (r / ROWS, r % ROWS);
        for (seg, &(start, end)) in segments.iter().enumerate() {
            let part = &x[r * stride + start..r * stride + end];
            let (lo, hi) = part
                .iter()
                .fold((0.0f32, 0.0f32), |(lo, hi), &v| (lo.min(v), hi.max(v)));
            let scale = if hi > lo {
                (hi - lo) / ACTIVATION_MAX as f32
            } else {
                1.0
            };
            let inverse = 1.0 / scale;
            let zero_point = (-lo * inverse)
                .round_ties_even()
                .clamp(0.0, ACTIVATION_MAX as f32) as i32;
            let first = ((rb * groups + start / 4) * ROWS + rr) * 4;
            pack(part, inverse, zero_point, &mut packed[first..]);
            let at = (r * segments.len() + seg) * 2;
            quants[at] = scale;
            quants[at + 1] = zero_point as f32;
        }
    }
}

/// One activation: nearest (ties to even, as `cvtps2dq` rounds), shifted, clamped.
#[inline(always)]
fn quantise(v: f32, inverse: f32, zero_point: i32) -> u8 {
    ((v * inverse).round_ties_even() as i32 + zero_point).clamp(0, ACTIVATION_MAX) as u8
}

/// Writes `values` as groups of 4 bytes `ROWS * 4` apart; the last group's padding holds the
/// zero point (it meets zero weights).
fn reference_pack(values: &[f32], inverse: f32, zero_point: i32, dst: &mut [u8]) {
    for (g, chunk) in values.chunks(4).enumerate() {
        for b in 0..4 {
            dst[g * ROWS * 4 + b] = chunk
                .get(b)
                .map_or(zero_point as u8, |&v| quantise(v, inverse, zero_point));
        }
    }
}

/// The same 8 values at a time: multiply, `cvtps2dq`, add, then the saturating packs clamp to
/// 0..=255 exactly as `quantise` does.
///
/// Safety: the CPU supports AVX2; `dst` holds the segment's groups.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2_pack(values: &[f32], inverse: f32, zero_point: i32, dst: &mut [u8]) {
    use std::arch::x86_64::*;
    let whole = values.len() / 8 * 8;
    let (scale, zp) = (_mm256_set1_ps(inverse), _mm256_set1_epi32(zero_point));
    for (i, chunk) in values[..whole].chunks_exact(8).enumerate() {
        let v = _mm256_loadu_ps(chunk.as_ptr());
        let q = _mm256_add_epi32(_mm256_cvtps_epi32(_mm256_mul_ps(v, scale)), zp);
        let words = _mm256_packus_epi32(q, q);
        let bytes = _mm256_packus_epi16(words, words);
        let g = 2 * i;
        let low = _mm_cvtsi128_si32(_mm256_castsi256_si128(bytes));
        let high = _mm_cvtsi128_si32(_mm256_extracti128_si256::<1>(bytes));
        dst[g * ROWS * 4..][..4].copy_from_slice(&low.to_le_bytes());
        dst[(g + 1) * ROWS * 4..][..4].copy_from_slice(&high.to_le_bytes());
    }
    if whole < values.len() {
        let tail = &mut dst[whole / 4 * ROWS * 4..];
        reference_pack(&values[whole..], inverse, zero_point, tail);
    }
}

/// The integer sums of one block's first `rows` rows by the run's panels, in plain Rust.
fn reference_tile(a: &[u8], run: PanelRun<'_>, groups: usize, rows: usize, sums: &mut Sums) {
    assert!(run.holds(groups));
    for (r, row) in sums.iter_mut().enumerate().take(rows) {
        for (j, s) in row.iter_mut().enumerate().take(run.count * COLS) {
            let w = &run.w[j / COLS * run.stride..];
            *s = (0..groups)
                .map(|g| {
                    (0..4)
                        .map(|b| {
                            i32::from(a[(g * ROWS + r) * 4 + b])
                                * i32::from(w[(g * COLS + j % COLS) * 4 + b])
                        })
                        .sum::<i32>()
                })
                .sum();
        }
    }
}

/// The same sums with `vpmaddubsw` (u8 x s8, adjacent pairs added into i16, never saturating
/// here), two groups' pair sums added in i16, and `vpmaddwd` by ones (pairs of those into
/// i32): 64 products in five instructions, three of them multiplies (four before the i16
/// add: +20 % on the layers of the official size, AMD EPYC). A tile of fewer real rows
/// computes only those (a single session's step is one row).
///
/// The 16 ymm registers hold one panel's tile, so the run's panels go one after the other.
///
/// Safety: the CPU supports AVX2; `a` holds `groups * ROWS * 4` bytes.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2_tile(a: &[u8], run: PanelRun<'_>, groups: usize, rows: usize, sums: &mut Sums) {
    assert!(a.len() >= groups * ROWS * 4 && run.holds(groups));
    for panel in 0..run.count {
        let (a, w) = (a.as_ptr(), run.w.as_ptr().add(panel * run.stride));
        let col = panel * COLS;
        match rows {
            4 => avx2_rows::<4>(a, w, groups, sums, col),
            3 => avx2_rows::<3>(a, w, groups, sums, col),
            2 => avx2_rows::<2>(a, w, groups, sums, col),
            _ => avx2_rows::<1>(a, w, groups, sums, col),
        }
    }
}

/// One panel's sums into columns `col..col + COLS`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2_rows<const R: usize>(
    a: *const u8,
    w: *const i8,
    groups: usize,
    sums: &mut Sums,
    col: usize,
) {
    use std::arch::x86_64::*;
    let ones = _mm256_set1_epi16(1);
    let mut lo = [_mm256_setzero_si256(); R];
    let mut hi = [_mm256_setzero_si256(); R];
    // Macros, not closures, so the intrinsics inline into this AVX2 function.
    macro_rules! weights {
        ($g:expr, $half:expr) => {
            _mm256_loadu_si256(w.add($g * COLS * 4 + $half * 32).cast())
        };
    }
    macro_rules! x {
        ($g:expr, $r:expr) => {
            _mm256_set1_epi32(a.add(($g * ROWS + $r) * 4).cast::<i32>().read_unaligned())
        };
    }
    let pairs = groups / 2;
    for m in 0..pairs {
        let (g, h) = (2 * m, 2 * m + 1);
        let (w0, w1) = (weights!(g, 0), weights!(g, 1));
        let (v0, v1) = (weights!(h, 0), weights!(h, 1));
        for r in 0..R {
            let (xg, xh) = (x!(g, r), x!(h, r));
            // Wrapping i16 adds: `QUAD_LIMIT` keeps every quad's sum inside i16.
            let quads =
                _mm256_add_epi16(_mm256_maddubs_epi16(xg, w0), _mm256_maddubs_epi16(xh, v0));
            lo[r] = _mm256_add_epi32(lo[r], _mm256_madd_epi16(quads, ones));
            let quads =
                _mm256_add_epi16(_mm256_maddubs_epi16(xg, w1), _mm256_maddubs_epi16(xh, v1));
            hi[r] = _mm256_add_epi32(hi[r], _mm256_madd_epi16(quads, ones));
        }
    }
    // An odd last group alone.
    for g in 2 * pairs..groups {
        let (w0, w1) = (weights!(g, 0), weights!(g, 1));
        for r in 0..R {
            let xg = x!(g, r);
            lo[r] = _mm256_add_epi32(lo[r], _mm256_madd_epi16(_mm256_maddubs_epi16(xg, w0), ones));
            hi[r] = _mm256_add_epi32(hi[r], _mm256_madd_epi16(_mm256_maddubs_epi16(xg, w1), ones));
        }
    }
    for r in 0..R {
        _mm256_storeu_si256(sums[r][col..].as_mut_ptr().cast(), lo[r]);
        _mm256_storeu_si256(sums[r][col + 8..].as_mut_ptr().cast(), hi[r]);
    }
}

/// The AVX2 pair sums on 512-bit registers: one register holds a 16-column panel's group, so
/// a row costs three instructions per 64 products instead of six.
///
/// Safety: the CPU supports AVX-512BW; `a` holds `groups * ROWS * 4` bytes.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn avx512bw_tile(a: &[u8], run: PanelRun<'_>, groups: usize, rows: usize, sums: &mut Sums) {
    assert!(a.len() >= groups * ROWS * 4 && run.holds(groups));
    let (a, w) = (a.as_ptr(), run.w.as_ptr());
    match (run.count, rows) {
        (2, 4) => avx512bw_rows::<4, 2>(a, w, run.stride, groups, sums),
        (2, 3) => avx512bw_rows::<3, 2>(a, w, run.stride, groups, sums),
        (2, 2) => avx512bw_rows::<2, 2>(a, w, run.stride, groups, sums),
        (2, _) => avx512bw_rows::<1, 2>(a, w, run.stride, groups, sums),
        (_, 4) => avx512bw_rows::<4, 1>(a, w, run.stride, groups, sums),
        (_, 3) => avx512bw_rows::<3, 1>(a, w, run.stride, groups, sums),
        (_, 2) => avx512bw_rows::<2, 1>(a, w, run.stride, groups, sums),
        _ => avx512bw_rows::<1, 1>(a, w, run.stride, groups, sums),
    }
}

/// `R` rows by `P` panels `stride` bytes apart.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw")]
// Rows and panels index the broadcasts, the weights and the accumulators together.
#[allow(clippy::needless_range_loop)]
unsafe fn avx512bw_rows<const R: usize, const P: usize>(
    a: *const u8,
    w: *const i8,
    stride: usize,
    groups: usize,
    sums: &mut Sums,
) {
    use std::arch::x86_64::*;
    let ones = _mm512_set1_epi16(1);
    let mut acc = [[_mm512_setzero_si512(); R]; P];
    for g in 0..groups {
        let wv: [__m512i; P] =
            std::array::from_fn(|p| _mm512_loadu_si512(w.add(p * stride + g * COLS * 4).cast()));
        for r in 0..R {
            let x = _mm512_set1_epi32(a.add((g * ROWS + r) * 4).cast::<i32>().read_unaligned());
            for p in 0..P {
                let pairs = _mm512_madd_epi16(_mm512_maddubs_epi16(x, wv[p]), ones);
                acc[p][r] = _mm512_add_epi32(acc[p][r], pairs);
            }
        }
    }
    for (p, acc) in acc.iter().enumerate() {
        for (r, acc) in acc.iter().enumerate() {
            _mm512_storeu_si512(sums[r][p * COLS..].as_mut_ptr().cast(), *acc);
        }
    }
}

/// `vpdpbusd` sums: one instruction per row and group. A few rows alone would wait on the
/// instruction's latency through one accumulator each, so they take turns over several
/// (integer sums do not depend on the order).
///
/// Safety: the CPU supports AVX-512 VNNI; `a` holds `groups * ROWS * 4` bytes.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
unsafe fn vnni_tile(a: &[u8], run: PanelRun<'_>, groups: usize, rows: usize, sums: &mut Sums) {
    assert!(a.len() >= groups * ROWS * 4 && run.holds(groups));
    let (a, w, stride) = (a.as_ptr(), run.w.as_ptr(), run.stride);
    // At least 4 independent accumulators (R * P * C) whatever the tile's shape.
    match (run.count, rows) {
        (2, 4) => vnni_rows::<4, 2, 1>(a, w, stride, groups, sums),
        (2, 3) => vnni_rows::<3, 2, 1>(a, w, stride, groups, sums),
        (2, 2) => vnni_rows::<2, 2, 1>(a, w, stride, groups, sums),
        (2, _) => vnni_rows::<1, 2, 2>(a, w, stride, groups, sums),
        (_, 4) => vnni_rows::<4, 1, 1>(a, w, stride, groups, sums),
        (_, 3) => vnni_rows::<3, 1, 2>(a, w, stride, groups, sums),
        (_, 2) => vnni_rows::<2, 1, 2>(a, w, stride, groups, sums),
        _ => vnni_rows::<1, 1, 4>(a, w, stride, groups, sums),
    }
}

/// `R` rows by `P` panels `stride` bytes apart, each sum over `C` accumulators that take the
/// groups in turn.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512bw,avx512vnni")]
unsafe fn vnni_rows<const R: usize, const P: usize, const C: usize>(
    a: *const u8,
    w: *const i8,
    stride: usize,
    groups: usize,
    sums: &mut Sums,
) {
    use std::arch::x86_64::*;
    let mut acc = [[[_mm512_setzero_si512(); R]; P]; C];
    // One group into one accumulator set (a macro, so the intrinsics inline here).
    macro_rules! group {
        ($acc:expr, $g:expr) => {{
            let g = $g;
            let wv: [__m512i; P] = std::array::from_fn(|p| {
                _mm512_loadu_si512(w.add(p * stride + g * COLS * 4).cast())
            });
            for r in 0..R {
                let x = _mm512_set1_epi32(a.add((g * ROWS + r) * 4).cast::<i32>().read_unaligned());
                for p in 0..P {
                    $acc[p][r] = _mm512_dpbusd_epi32($acc[p][r], x, wv[p]);
                }
            }
        }};
    }
    let whole = groups / C * C;
    for g0 in (0..whole).step_by(C) {
        for (c, acc) in acc.iter_mut().enumerate() {
            group!(acc, g0 + c);
        }
    }
    // The groups past the last whole turn go to the first set alone.
    for g in whole..groups {
        group!(acc[0], g);
    }
    for p in 0..P {
        for r in 0..R {
            let total = acc[1..]
                .iter()
                .fold(acc[0][p][r], |sum, more| _mm512_add_epi32(sum, more[p][r]));
            _mm512_storeu_si512(sums[r][p * COLS..].as_mut_ptr().cast(), total);
        }
    }
}

#[cfg(test)]
mod tests;
