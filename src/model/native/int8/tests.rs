//! The int8 paths against the scalar reference, bit for bit, and the quantiser's bounds.

use super::super::linear::tests::values;
use super::super::linear::Kernel;
use super::quads::{quads, QUAD_LIMIT};
use super::*;

fn run(layer: &Int8Weights, x: &[f32], xs: usize, rows: usize, b: &[f32], path: Path) -> Vec<f32> {
    let ys = layer.n + 3;
    let mut y = vec![f32::NAN; rows * ys];
    let mut bias = b.to_vec();
    bias.resize(layer.scale.len(), 0.0);
    // Safety: `path` is the reference or one `Kernel::runnable` allows on this CPU.
    unsafe { layer.forward(x, xs, rows, &mut y, ys, &bias, &mut Vec::new(), path) };
    for r in 0..rows {
        assert!(y[r * ys + layer.n..(r + 1) * ys].iter().all(|v| v.is_nan()));
    }
    y
}

/// The reference's outputs, after checking that each of `paths` gives them bit for bit.
fn every_path_gives_the_reference(
    layer: &Int8Weights,
    x: &[f32],
    xs: usize,
    rows: usize,
    b: &[f32],
    paths: &[Path],
) -> Vec<f32> {
    let reference = run(layer, x, xs, rows, b, Path::Reference);
    for &path in paths {
        let fast = run(layer, x, xs, rows, b, path);
        let same = reference
            .iter()
            .zip(&fast)
            .all(|(a, b)| a.to_bits() == b.to_bits());
        let (k, n) = (layer.k, layer.n);
        assert!(same, "{rows}x{k}x{n}: {path:?} differs from the reference");
    }
    reference
}

/// The SIMD paths this CPU runs; the others are named with the reason.
fn simd_paths() -> Vec<Path> {
    let mut paths = Vec::new();
    for kernel in Kernel::INT8 {
        match kernel.runnable() {
            Ok(()) => paths.extend(kernel.int8_path()),
            Err(reason) => eprintln!("{kernel:?} not tested: {reason}"),
        }
    }
    paths
}

/// The quantisation error stays within what 7-bit weights and 8-bit activations allow,
/// and every SIMD path's sums are the reference's bit for bit (sizes with row, column and
/// depth tails, and group counts that are not multiples of the VNNI accumulator turns).
#[test]
fn every_path_equals_the_reference_and_all_approximate_fp32() {
    let paths = simd_paths();
    for &(rows, k, n) in &[
        (1, 3, 5),
        (4, 64, 16),
        (5, 135, 132),
        (13, 257, 47),
        (9, 2048, 40),
        (2, 22, 33),
        (3, 70, 17),
        (6, 9, 64),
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
        let reference = every_path_gives_the_reference(&layer, &x, xs, rows, &b, &paths);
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

/// The stored weight of column `j` at depth `kk`.
fn stored(layer: &Int8Weights, j: usize, kk: usize) -> i32 {
    let groups = depth4(layer.k);
    let at = (((j / COLS) * groups + kk / 4) * COLS + j % COLS) * 4 + kk % 4;
    i32::from(layer.panels[at])
}

/// Columns of one repeated weight make every quad as heavy as it can be: all 255
/// activations against them would overflow the AVX2 path's i16 quads without the limit.
fn heavy_weights(n: usize, k: usize) -> Vec<f32> {
    let random = values(n * k, 5);
    (0..n * k)
        .map(|i| match (i / k) % 3 {
            0 => 0.7,
            1 => -0.7,
            _ => random[i],
        })
        .collect()
}

#[test]
fn every_quad_fits_i16_and_light_columns_keep_every_level() {
    let (n, k) = (24, 70);
    let mut w = heavy_weights(n, k);
    // A column with one large weight among small ones needs no coarser step.
    for (kk, v) in w[2 * k..3 * k].iter_mut().enumerate() {
        *v = if kk == 5 { 1.0 } else { 0.01 };
    }
    let layer = Int8Weights::new(&w, n, k, &[32]);
    for j in 0..n {
        for &(start, end) in &layer.segments {
            for quad in quads(start, end) {
                let q: Vec<i32> = quad
                    .indices()
                    .iter()
                    .map(|&kk| stored(&layer, j, kk))
                    .collect();
                let pos: i32 = q.iter().map(|&v| v.max(0)).sum();
                let neg: i32 = q.iter().map(|&v| (-v).max(0)).sum();
                assert!(
                    pos <= QUAD_LIMIT && neg <= QUAD_LIMIT,
                    "column {j}: quad {q:?}"
                );
            }
        }
    }
    // The repeated weight: four of them share 128, so 32 each.
    assert_eq!(stored(&layer, 0, 0), 32);
    assert_eq!(stored(&layer, 1, 0), -32);
    assert_eq!(stored(&layer, 2, 5), WEIGHT_LEVELS);
    // Two adjacent segments' quads never mix their depth ranges.
    assert!(quads(0, 32).all(|quad| quad.indices().iter().all(|&kk| kk < 32)));
    // 38 inputs: 10 groups, so 5 pairs of groups and 2 quads each (the last two hold 4 and 2
    // weights).
    assert_eq!(quads(32, 70).count(), 10);
}

#[test]
fn saturated_activations_on_heavy_quads_equal_the_reference() {
    let paths = simd_paths();
    for &(rows, k, n) in &[(4, 2048, 48), (5, 70, 33), (1, 9, 16)] {
        let w = heavy_weights(n, k);
        let b = values(n, 6);
        // Rows of one value: every activation quantises to 255 (or to 0 below a zero
        // point of 255).
        let x: Vec<f32> = (0..rows * k)
            .map(|i| if (i / k) % 2 == 0 { 1.0 } else { -1.0 })
            .collect();
        let layer = Int8Weights::new(&w, n, k, &[]);
        every_path_gives_the_reference(&layer, &x, k, rows, &b, &paths);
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
