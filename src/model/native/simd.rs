//! The SIMD micro-kernels of `linear`: one block of packed activations times one 32-column
//! weight panel, in registers for the whole depth. Both sum each output from its bias with one
//! fused multiply-add per input, in input order, so they give the same bits.

pub(super) mod avx512 {
    use std::arch::x86_64::*;

    use super::super::linear::{Block, MR, NR};

    /// Safety: as `PackedLinear::block`, and the CPU supports AVX-512F (`Kernel::detect`).
    pub(in crate::model::native) unsafe fn block(
        block: Block,
        a: *const f32,
        b: *const f32,
        bias: *const f32,
        c: *mut f32,
        ldc: usize,
    ) {
        let lanes = |n: usize| -> u16 { ((1u32 << n.min(16)) - 1) as u16 };
        let masks = (lanes(block.cols), lanes(block.cols.saturating_sub(16)));
        match block.rows {
            12 => tile::<12>(block, masks, a, b, bias, c, ldc),
            11 => tile::<11>(block, masks, a, b, bias, c, ldc),
            10 => tile::<10>(block, masks, a, b, bias, c, ldc),
            9 => tile::<9>(block, masks, a, b, bias, c, ldc),
            8 => tile::<8>(block, masks, a, b, bias, c, ldc),
            7 => tile::<7>(block, masks, a, b, bias, c, ldc),
            6 => tile::<6>(block, masks, a, b, bias, c, ldc),
            5 => tile::<5>(block, masks, a, b, bias, c, ldc),
            4 => tile::<4>(block, masks, a, b, bias, c, ldc),
            3 => tile::<3>(block, masks, a, b, bias, c, ldc),
            2 => tile::<2>(block, masks, a, b, bias, c, ldc),
            _ => tile::<1>(block, masks, a, b, bias, c, ldc),
        }
    }

    /// R rows x 32 columns kept in 2R registers for the whole depth.
    #[target_feature(enable = "avx512f")]
    unsafe fn tile<const R: usize>(
        block: Block,
        (m0, m1): (u16, u16),
        a: *const f32,
        b: *const f32,
        bias: *const f32,
        c: *mut f32,
        ldc: usize,
    ) {
        let mut lo = [_mm512_setzero_ps(); R];
        let mut hi = [_mm512_setzero_ps(); R];
        if block.first {
            let (b0, b1) = (
                _mm512_maskz_loadu_ps(m0, bias),
                _mm512_maskz_loadu_ps(m1, bias.add(16)),
            );
            lo = [b0; R];
            hi = [b1; R];
        } else {
            for r in 0..R {
                lo[r] = _mm512_maskz_loadu_ps(m0, c.add(r * ldc));
                hi[r] = _mm512_maskz_loadu_ps(m1, c.add(r * ldc + 16));
            }
        }
        for kk in 0..block.depth {
            let w0 = _mm512_load_ps(b.add(kk * NR));
            let w1 = _mm512_load_ps(b.add(kk * NR + 16));
            for r in 0..R {
                let x = _mm512_set1_ps(*a.add(kk * MR + r));
                lo[r] = _mm512_fmadd_ps(x, w0, lo[r]);
                hi[r] = _mm512_fmadd_ps(x, w1, hi[r]);
            }
        }
        for r in 0..R {
            _mm512_mask_storeu_ps(c.add(r * ldc), m0, lo[r]);
            _mm512_mask_storeu_ps(c.add(r * ldc + 16), m1, hi[r]);
        }
    }
}

pub(super) mod avx2 {
    use std::arch::x86_64::*;

    use super::super::linear::{Block, MR, NR};

    /// Rows per register tile: 6 rows x 16 columns is 12 accumulators, 2 weight registers and
    /// one broadcast of the 16 ymm registers.
    const TR: usize = 6;

    /// Safety: as `PackedLinear::block`, and the CPU supports AVX2 and FMA (`Kernel::detect`).
    pub(in crate::model::native) unsafe fn block(
        block: Block,
        a: *const f32,
        b: *const f32,
        bias: *const f32,
        c: *mut f32,
        ldc: usize,
    ) {
        // The 32-column panel as two 16-column halves, each over the block's rows in tiles of
        // up to 6; a half past the layer's last column is skipped.
        for half in 0..NR / 16 {
            let cols = block.cols.saturating_sub(half * 16).min(16);
            if cols == 0 {
                break;
            }
            let mut r0 = 0;
            while r0 < block.rows {
                let rows = TR.min(block.rows - r0);
                let at = Tile {
                    a: a.add(r0),
                    b: b.add(half * 16),
                    bias: bias.add(half * 16),
                    c: c.add(r0 * ldc + half * 16),
                    cols,
                };
                match rows {
                    6 => tile::<6>(block, at, ldc),
                    5 => tile::<5>(block, at, ldc),
                    4 => tile::<4>(block, at, ldc),
                    3 => tile::<3>(block, at, ldc),
                    2 => tile::<2>(block, at, ldc),
                    _ => tile::<1>(block, at, ldc),
                }
                r0 += rows;
            }
        }
    }

    /// A tile's first packed activation row, weight lanes, bias lanes and output, and how
    /// many of its 16 columns are real.
    #[derive(Clone, Copy)]
    struct Tile {
        a: *const f32,
        b: *const f32,
        bias: *const f32,
        c: *mut f32,
        cols: usize,
    }

    /// The lanes of 8-lane group `g` (0 or 1) that hold real columns, as a mask load wants.
    #[target_feature(enable = "avx2,fma")]
    unsafe fn mask(cols: usize, g: usize) -> __m256i {
        let real = cols.saturating_sub(g * 8).min(8) as i32;
        let lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
        _mm256_cmpgt_epi32(_mm256_set1_epi32(real), lane)
    }

    /// R rows x 16 columns kept in 2R registers for the whole depth; the same sum order as
    /// the AVX-512 tile (start from the bias or the previous pass, one FMA per depth).
    #[target_feature(enable = "avx2,fma")]
    unsafe fn tile<const R: usize>(block: Block, t: Tile, ldc: usize) {
        let (m0, m1) = (mask(t.cols, 0), mask(t.cols, 1));
        let mut lo = [_mm256_setzero_ps(); R];
        let mut hi = [_mm256_setzero_ps(); R];
        if block.first {
            let (b0, b1) = (
                _mm256_maskload_ps(t.bias, m0),
                _mm256_maskload_ps(t.bias.add(8), m1),
            );
            lo = [b0; R];
            hi = [b1; R];
        } else {
            for r in 0..R {
                lo[r] = _mm256_maskload_ps(t.c.add(r * ldc), m0);
                hi[r] = _mm256_maskload_ps(t.c.add(r * ldc + 8), m1);
            }
        }
        for kk in 0..block.depth {
            // Panels are 64-byte aligned and NR = 32 lanes deep per depth: both halves of
            // both 16-column groups are 32-byte aligned.
            let w0 = _mm256_load_ps(t.b.add(kk * NR));
            let w1 = _mm256_load_ps(t.b.add(kk * NR + 8));
            for r in 0..R {
                let x = _mm256_broadcast_ss(&*t.a.add(kk * MR + r));
                lo[r] = _mm256_fmadd_ps(x, w0, lo[r]);
                hi[r] = _mm256_fmadd_ps(x, w1, hi[r]);
            }
        }
        for r in 0..R {
            _mm256_maskstore_ps(t.c.add(r * ldc), m0, lo[r]);
            _mm256_maskstore_ps(t.c.add(r * ldc + 8), m1, hi[r]);
        }
    }
}
