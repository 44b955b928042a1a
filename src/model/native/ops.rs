//! The element-wise and per-token pieces of the network between its matrix products: activations,
//! layer norm, the LSTM cell and attention over the 8 part tokens. Written branch-free over
//! slices and always inlined, so they vectorise for whatever target features their caller
//! enables (`NativeNetwork::chunk` has an AVX-512 build); `exp` is a polynomial, not libm.

/// `e^x` to ~2e-7 relative error: `x = n ln2 + r` with `|r| <= ln2 / 2`, then a degree-6
/// polynomial for `e^r` and `2^n` from the exponent bits. Inputs are clamped to the finite range.
#[inline(always)]
pub fn exp(x: f32) -> f32 {
    const LOG2E: f32 = std::f32::consts::LOG2_E;
    // ln 2 split so that n * LN2_HI is exact for the n that occur.
    const LN2_HI: f32 = 0.693_145_75;
    const LN2_LO: f32 = 1.428_606_8e-6;
    // Adding 1.5 * 2^23 rounds to an integer in the low mantissa bits.
    const ROUND: f32 = 12_582_912.0;
    // Plain multiply-adds, not `mul_add`: without FMA in the build target that is a libm call.
    let x = x.clamp(-87.0, 88.0);
    let t = x * LOG2E + ROUND;
    let n = t - ROUND;
    let r = x - n * LN2_HI - n * LN2_LO;
    let p = 1.0 / 720.0;
    let p = p * r + 1.0 / 120.0;
    let p = p * r + 1.0 / 24.0;
    let p = p * r + 1.0 / 6.0;
    let p = p * r + 0.5;
    let p = p * r + 1.0;
    let p = p * r + 1.0;
    let bits = (t.to_bits() as i32 - ROUND.to_bits() as i32 + 127) << 23;
    p * f32::from_bits(bits as u32)
}

#[inline(always)]
pub fn sigmoid(x: f32) -> f32 {
    1.0 / (1.0 + exp(-x))
}

#[inline(always)]
pub fn tanh(x: f32) -> f32 {
    // tanh x = 1 - 2 / (e^{2x} + 1): exact limits at both ends, no cancellation for large |x|.
    1.0 - 2.0 / (exp(2.0 * x) + 1.0)
}

/// Lanes of the partial sums below: one AVX-512 register. Float addition is not associative,
/// so the compiler never splits a single running sum by itself; these sums do it explicitly.
const LANES: usize = 16;

/// Pairwise (tree) sum of the 16 lanes: four dependent vector adds instead of 16 scalar ones.
#[inline(always)]
fn lanes_sum(mut acc: [f32; LANES]) -> f32 {
    let mut width = LANES / 2;
    while width > 0 {
        for i in 0..width {
            acc[i] += acc[i + width];
        }
        width /= 2;
    }
    acc[0]
}

#[inline(always)]
fn sum(values: &[f32]) -> f32 {
    let mut acc = [0.0f32; LANES];
    let chunks = values.chunks_exact(LANES);
    let tail: f32 = chunks.remainder().iter().sum();
    for chunk in chunks {
        for (a, v) in acc.iter_mut().zip(chunk) {
            *a += v;
        }
    }
    lanes_sum(acc) + tail
}

#[inline(always)]
fn dot(a: &[f32], b: &[f32]) -> f32 {
    let mut acc = [0.0f32; LANES];
    let (ca, cb) = (a.chunks_exact(LANES), b.chunks_exact(LANES));
    let tail: f32 = ca
        .remainder()
        .iter()
        .zip(cb.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ca.zip(cb) {
        for ((a, x), y) in acc.iter_mut().zip(x).zip(y) {
            *a += x * y;
        }
    }
    lanes_sum(acc) + tail
}

/// PyTorch's default negative slope.
#[inline(always)]
pub fn leaky_relu(values: &mut [f32]) {
    for v in values {
        *v = if *v < 0.0 { 0.01 * *v } else { *v };
    }
}

#[inline(always)]
pub fn relu(values: &mut [f32]) {
    for v in values {
        *v = v.max(0.0);
    }
}

/// Normalises each `width`-wide row of `rows` in place, then scales and shifts (PyTorch
/// LayerNorm: biased variance, `eps` inside the square root).
#[inline(always)]
pub fn layer_norm(rows: &mut [f32], width: usize, gamma: &[f32], beta: &[f32], eps: f32) {
    for row in rows.chunks_exact_mut(width) {
        let mean = sum(row) / width as f32;
        for v in row.iter_mut() {
            *v -= mean;
        }
        let var = dot(row, row) / width as f32;
        let inv = 1.0 / (var + eps).sqrt();
        for ((v, g), b) in row.iter_mut().zip(gamma).zip(beta) {
            *v = *v * inv * g + b;
        }
    }
}

/// `x += y` row by row (the residual connections).
#[inline(always)]
pub fn add_assign(x: &mut [f32], y: &[f32]) {
    for (a, b) in x.iter_mut().zip(y) {
        *a += b;
    }
}

/// One LSTM step for every row: `gates` holds `[i, f, g, o]` pre-activations (PyTorch order) of
/// width `4h` per row; `c` and `h` (width `h`) are updated in place.
#[inline(always)]
pub fn lstm_cell(gates: &[f32], h: &mut [f32], c: &mut [f32], hidden: usize) {
    for ((g, h), c) in gates
        .chunks_exact(4 * hidden)
        .zip(h.chunks_exact_mut(hidden))
        .zip(c.chunks_exact_mut(hidden))
    {
        let (i, rest) = g.split_at(hidden);
        let (f, rest) = rest.split_at(hidden);
        let (gg, o) = rest.split_at(hidden);
        for j in 0..hidden {
            let c_new = sigmoid(f[j]) * c[j] + sigmoid(i[j]) * tanh(gg[j]);
            c[j] = c_new;
            h[j] = sigmoid(o[j]) * tanh(c_new);
        }
    }
}

/// Tokens attention mixes per group: the 8 body parts of one frame.
pub const MAX_TOKENS: usize = 8;

/// Multi-head self-attention among the `tokens` rows of each group (one group per frame of one
/// session). `qkv` rows are `[q | k | v]`, each `width` wide; `out` rows get the heads' outputs
/// side by side (before the output projection), as PyTorch's MultiheadAttention computes them.
#[inline(always)]
pub fn attention(qkv: &[f32], out: &mut [f32], tokens: usize, width: usize, heads: usize) {
    let d = width / heads;
    let scale = 1.0 / (d as f32).sqrt();
    assert!(tokens <= MAX_TOKENS, "{tokens} tokens per group");
    for (group, out) in qkv
        .chunks_exact(tokens * 3 * width)
        .zip(out.chunks_exact_mut(tokens * width))
    {
        for head in 0..heads {
            let (q0, k0, v0) = (head * d, width + head * d, 2 * width + head * d);
            // All tokens x tokens scores at once, depth outermost: 64 independent sums instead
            // of 64 short dot products each ending in a serial reduction.
            let mut scores = [[0.0f32; MAX_TOKENS]; MAX_TOKENS];
            for j in 0..d {
                let mut k = [0.0f32; MAX_TOKENS];
                for (u, k) in k.iter_mut().enumerate().take(tokens) {
                    *k = group[u * 3 * width + k0 + j];
                }
                for (t, row) in scores.iter_mut().enumerate().take(tokens) {
                    let q = group[t * 3 * width + q0 + j];
                    for (s, k) in row.iter_mut().zip(&k) {
                        *s += q * k;
                    }
                }
            }
            for (t, row) in scores.iter_mut().enumerate().take(tokens) {
                let row = &mut row[..tokens];
                let max = row.iter().fold(f32::NEG_INFINITY, |m, &s| m.max(s * scale));
                let mut total = 0.0;
                for s in row.iter_mut() {
                    *s = exp(*s * scale - max);
                    total += *s;
                }
                let o = &mut out[t * width + head * d..][..d];
                o.fill(0.0);
                for (u, s) in row.iter().enumerate() {
                    let v = &group[u * 3 * width + v0..][..d];
                    let p = s / total;
                    for (o, v) in o.iter_mut().zip(v) {
                        *o += p * v;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exp_sigmoid_tanh_match_libm() {
        let mut worst = [0.0f64; 3];
        for i in -20_000..=20_000 {
            let x = i as f32 / 1000.0;
            let e = f64::from(x).exp();
            worst[0] = worst[0].max((f64::from(exp(x)) - e).abs() / e);
            let s = 1.0 / (1.0 + (-f64::from(x)).exp());
            worst[1] = worst[1].max((f64::from(sigmoid(x)) - s).abs());
            worst[2] = worst[2].max((f64::from(tanh(x)) - f64::from(x).tanh()).abs());
        }
        assert!(worst[0] < 5e-7, "exp relative error {}", worst[0]);
        assert!(worst[1] < 2e-7, "sigmoid error {}", worst[1]);
        assert!(worst[2] < 5e-7, "tanh error {}", worst[2]);
        // Saturation instead of overflow or NaN (exp clamps its input to +-88).
        assert!((0.0..1e-30).contains(&sigmoid(-1000.0)));
        assert_eq!(sigmoid(1000.0), 1.0);
        assert_eq!(tanh(1000.0), 1.0);
        assert_eq!(tanh(-1000.0), -1.0);
        assert!(exp(-1000.0) >= 0.0 && exp(1000.0).is_finite());
    }

    #[test]
    fn layer_norm_is_zero_mean_unit_variance_before_the_affine() {
        let mut rows = vec![1.0, 2.0, 3.0, 4.0, -2.0, 0.0, 2.0, 4.0];
        layer_norm(&mut rows, 4, &[1.0; 4], &[0.0; 4], 0.0);
        for row in rows.chunks(4) {
            let mean: f32 = row.iter().sum::<f32>() / 4.0;
            let var: f32 = row.iter().map(|v| v * v).sum::<f32>() / 4.0;
            assert!(mean.abs() < 1e-6 && (var - 1.0).abs() < 1e-5, "{row:?}");
        }
    }

    #[test]
    fn attention_with_equal_keys_averages_the_values() {
        // Two tokens, one head: equal keys give weights 1/2 each.
        let width = 2;
        let qkv = vec![
            1.0, 0.0, 1.0, 1.0, 2.0, 4.0, // token 0: q, k, v
            0.0, 1.0, 1.0, 1.0, 6.0, 8.0, // token 1
        ];
        let mut out = vec![0.0; 4];
        attention(&qkv, &mut out, 2, width, 1);
        assert_eq!(out, vec![4.0, 6.0, 4.0, 6.0]);
    }
}
