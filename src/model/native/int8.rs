//! Int8 layers (`Kernel::Int8Avx2`): weights quantised once per output column, activations per
//! row and call, products summed exactly in integers with AVX2 `vpmaddubsw` (u8 x s8 pairs),
//! then scaled back to f32. A quarter of the fp32 weight bytes, and more products per
//! instruction than fp32 FMA on CPUs without VNNI.
//!
//! `vpmaddubsw` saturates each pair sum to i16: weights are held to +-64 and activations to
//! 0..255, so a pair is at most 2 * 255 * 64 = 32640 and no sum ever saturates; the i32
//! accumulators hold K * 255 * 64 (< 2^31 for K < 131 000). The result is therefore exactly
//! `reference_forward`'s, and the tests hold the AVX2 path to it bit for bit.

use super::linear::grow;

/// Largest weight magnitude after quantisation (see the module note on saturation).
pub(super) const WEIGHT_LEVELS: i32 = 64;
/// Activations are unsigned 0..=ACTIVATION_MAX with a zero point per row.
const ACTIVATION_MAX: i32 = 255;
/// Output columns per panel: two 8-lane i32 registers.
const COLS: usize = 16;
/// Activation rows per micro-kernel tile (8 accumulators, 2 weights, 1 broadcast, 1 ones of
/// the 16 ymm registers).
const ROWS: usize = 4;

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
        for j in 0..n {
            let row = &weight[j * k..(j + 1) * k];
            let max = row.iter().fold(0.0f32, |m, w| m.max(w.abs()));
            let s = if max > 0.0 {
                max / WEIGHT_LEVELS as f32
            } else {
                1.0
            };
            scale[j] = s;
            let (p, jj) = (j / COLS, j % COLS);
            for (kk, &w) in row.iter().enumerate() {
                let q = (w / s)
                    .round()
                    .clamp(-WEIGHT_LEVELS as f32, WEIGHT_LEVELS as f32)
                    as i32;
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
    /// on the AVX2 micro-kernel when `avx2` is set (the caller has checked the CPU), else on
    /// the scalar reference; both give the same bits. `scratch` holds the quantised rows.
    ///
    /// Safety: with `avx2`, the CPU supports AVX2 and FMA; the slices are as
    /// `PackedLinear::forward` asserts.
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
        avx2: bool,
    ) {
        let io = Io {
            x,
            x_stride,
            rows,
            y,
            y_stride,
            bias,
        };
        #[cfg(target_arch = "x86_64")]
        if avx2 {
            return self.forward_avx2(io, scratch);
        }
        let _ = avx2;
        self.forward_body(io, scratch, reference_tile, reference_pack);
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

    #[inline(always)]
    fn forward_body(
        &self,
        io: Io<'_>,
        scratch: &mut Vec<f32>,
        tile: impl Fn(&[u8], &[i8], usize, usize, &mut Sums),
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
        let mut sums: Sums = [[0i32; COLS]; ROWS];
        for p in 0..self.n.div_ceil(COLS) {
            let cols = COLS.min(self.n - p * COLS);
            let w = &self.panels[p * groups * COLS * 4..(p + 1) * groups * COLS * 4];
            for rb in 0..blocks {
                let a = &packed[rb * groups * ROWS * 4..(rb + 1) * groups * ROWS * 4];
                let real = ROWS.min(rows - rb * ROWS);
                for row in rb * ROWS..rb * ROWS + real {
                    y[row * y_stride + p * COLS..][..cols]
                        .copy_from_slice(&bias[p * COLS..p * COLS + cols]);
                }
                for (seg, &(start, end)) in self.segments.iter().enumerate() {
                    let (g0, g1) = (start / 4, depth4(end));
                    let a = &a[g0 * ROWS * 4..g1 * ROWS * 4];
                    let w = &w[g0 * COLS * 4..g1 * COLS * 4];
                    tile(a, w, g1 - g0, real, &mut sums);
                    let colsum = &self.colsum[seg * padded_n + p * COLS..][..cols];
                    let scale = &self.scale[p * COLS..][..cols];
                    for (r, sums) in sums.iter().enumerate().take(real) {
                        let row = rb * ROWS + r;
                        let at = (row * nseg + seg) * 2;
                        let (row_scale, zero_point) = (quants[at], quants[at + 1] as i32);
                        let out = &mut y[row * y_stride + p * COLS..][..cols];
                        for (((o, &sum), &colsum), &w_scale) in
                            out.iter_mut().zip(sums).zip(colsum).zip(scale)
                        {
                            let exact = sum - zero_point * colsum;
                            *o = (exact as f32).mul_add(row_scale * w_scale, *o);
                        }
                    }
                }
            }
        }
    }
}

/// One tile's integer sums: `ROWS` rows (the first `rows` real) by `COLS` columns.
type Sums = [[i32; COLS]; ROWS];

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

/// The integer sums of one block's first `rows` rows by one panel, in plain Rust.
fn reference_tile(a: &[u8], w: &[i8], groups: usize, rows: usize, sums: &mut Sums) {
    for (r, row) in sums.iter_mut().enumerate().take(rows) {
        for (j, s) in row.iter_mut().enumerate() {
            *s = (0..groups)
                .map(|g| {
                    (0..4)
                        .map(|b| {
                            i32::from(a[(g * ROWS + r) * 4 + b])
                                * i32::from(w[(g * COLS + j) * 4 + b])
                        })
                        .sum::<i32>()
                })
                .sum();
        }
    }
}

/// The same sums with `vpmaddubsw` (u8 x s8, adjacent pairs added into i16, never saturating
/// here) and `vpmaddwd` by ones (pairs of those into i32): 32 products in three instructions.
/// A tile of fewer real rows computes only those (a single session's step is one row).
///
/// Safety: the CPU supports AVX2; `a` holds `groups * ROWS * 4` bytes, `w` `groups * COLS * 4`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2_tile(a: &[u8], w: &[i8], groups: usize, rows: usize, sums: &mut Sums) {
    debug_assert!(a.len() >= groups * ROWS * 4 && w.len() >= groups * COLS * 4);
    let (a, w) = (a.as_ptr(), w.as_ptr());
    match rows {
        4 => avx2_rows::<4>(a, w, groups, sums),
        3 => avx2_rows::<3>(a, w, groups, sums),
        2 => avx2_rows::<2>(a, w, groups, sums),
        _ => avx2_rows::<1>(a, w, groups, sums),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn avx2_rows<const R: usize>(a: *const u8, w: *const i8, groups: usize, sums: &mut Sums) {
    use std::arch::x86_64::*;
    let ones = _mm256_set1_epi16(1);
    let mut lo = [_mm256_setzero_si256(); R];
    let mut hi = [_mm256_setzero_si256(); R];
    for g in 0..groups {
        let w0 = _mm256_loadu_si256(w.add(g * COLS * 4).cast());
        let w1 = _mm256_loadu_si256(w.add(g * COLS * 4 + 32).cast());
        for r in 0..R {
            let x = _mm256_set1_epi32(a.add((g * ROWS + r) * 4).cast::<i32>().read_unaligned());
            lo[r] = _mm256_add_epi32(lo[r], _mm256_madd_epi16(_mm256_maddubs_epi16(x, w0), ones));
            hi[r] = _mm256_add_epi32(hi[r], _mm256_madd_epi16(_mm256_maddubs_epi16(x, w1), ones));
        }
    }
    for r in 0..R {
        _mm256_storeu_si256(sums[r].as_mut_ptr().cast(), lo[r]);
        _mm256_storeu_si256(sums[r].as_mut_ptr().add(8).cast(), hi[r]);
    }
}

#[cfg(test)]
mod tests {
    use super::super::linear::tests::values;
    use super::*;

    fn run(
        layer: &Int8Weights,
        x: &[f32],
        xs: usize,
        rows: usize,
        b: &[f32],
        avx2: bool,
    ) -> Vec<f32> {
        let ys = layer.n + 3;
        let mut y = vec![f32::NAN; rows * ys];
        let mut bias = b.to_vec();
        bias.resize(layer.scale.len(), 0.0);
        unsafe { layer.forward(x, xs, rows, &mut y, ys, &bias, &mut Vec::new(), avx2) };
        for r in 0..rows {
            assert!(y[r * ys + layer.n..(r + 1) * ys].iter().all(|v| v.is_nan()));
        }
        y
    }

    /// The quantisation error stays within what 7-bit weights and 8-bit activations allow,
    /// and the AVX2 sums are the reference's bit for bit (sizes with row, column and depth
    /// tails).
    #[test]
    fn avx2_equals_the_reference_and_both_approximate_fp32() {
        let avx2 = cfg!(target_arch = "x86_64") && std::is_x86_feature_detected!("avx2");
        if !avx2 {
            eprintln!("no AVX2 on this CPU: only the reference path is tested");
        }
        for &(rows, k, n) in &[
            (1, 3, 5),
            (4, 64, 16),
            (5, 135, 132),
            (13, 257, 47),
            (9, 2048, 40),
        ] {
            let xs = k + 2;
            let mut x = values(rows * xs, 1);
            // A post-ReLU row: the asymmetric range must cover it with all 256 levels.
            for v in &mut x[..k] {
                *v = v.max(0.0);
            }
            let w = values(n * k, 2);
            let b = values(n, 3);
            let layer = Int8Weights::new(&w, n, k, if k > 64 { &[64] } else { &[] });
            let reference = run(&layer, &x, xs, rows, &b, false);
            if avx2 {
                let fast = run(&layer, &x, xs, rows, &b, true);
                let same = reference
                    .iter()
                    .zip(&fast)
                    .all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(same, "{rows}x{k}x{n}: AVX2 differs from the reference");
            }
            let ys = n + 3;
            for r in 0..rows {
                for j in 0..n {
                    let exact: f64 = b[j] as f64
                        + (0..k)
                            .map(|kk| f64::from(x[r * xs + kk]) * f64::from(w[j * k + kk]))
                            .sum::<f64>();
                    // Error per product <= |x| dw + |w| dx with dw = max|w|/128, dx = range/510,
                    // summed as random signs: a generous sqrt(k) bound.
                    let bound = 0.5 * 0.5 / 64.0 * (k as f64).sqrt() + 1e-3;
                    let err = (f64::from(reference[r * ys + j]) - exact).abs();
                    assert!(err < bound, "{rows}x{k}x{n} [{r},{j}]: {err} > {bound}");
                }
            }
        }
    }

    #[test]
    fn weights_never_exceed_the_saturation_bound() {
        let w = values(40 * 70, 9);
        let layer = Int8Weights::new(&w, 40, 70, &[]);
        assert!(layer
            .panels
            .iter()
            .all(|&q| i32::from(q).abs() <= WEIGHT_LEVELS));
        assert!(layer
            .panels
            .iter()
            .any(|&q| i32::from(q).abs() == WEIGHT_LEVELS));
        // 2 * 255 * 64 fits i16: vpmaddubsw cannot saturate.
        assert!(2 * ACTIVATION_MAX * WEIGHT_LEVELS <= i32::from(i16::MAX));
    }
}
