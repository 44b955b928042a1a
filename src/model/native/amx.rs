//! bf16 products on Intel AMX tiles (opt-in, `Runtime::NativeBf16`, for the LSTM and
//! transformer layers): weights rounded to bf16 once at load in the order the tile unit reads
//! them, activations rounded per call, fp32 sums. Factors keep 8 significant bits, not 24.
//!
//! The tile registers and their configuration live across separate `asm!` blocks within one
//! `forward` call. That holds because nothing else in the process touches AMX state: Rust is
//! built without the `amx-tile` target feature, so it never allocates tmm registers, and
//! libc's memcpy does not use them. `forward` loads the configuration first and releases the
//! tiles last.

use std::arch::asm;
use std::sync::OnceLock;

/// Output columns per tile: 16 fp32 fill one 64-byte tile row.
const TN: usize = 16;
/// Depth per tile step: 32 bf16 fill one 64-byte tile row.
const TK: usize = 32;
/// Rows per tile (the architectural maximum).
const TM: usize = 16;
/// Column tiles per weight group: a lone row block accumulates all 4 at once in tmm0-3 (tmm4
/// activations, tmm5-7 weights); a pair of row blocks takes them 2 at a time.
const GROUP: usize = 4;
/// Bytes in one tile row, and the stride of every packed weight tile.
const ROW_BYTES: usize = 64;

/// Rows of a weight tile: one per depth pair.
const DEPTH_PAIRS: usize = TK / 2;

/// One weight tile, the layout `tdpbf16ps` takes for its second source: row `kp` holds depths
/// `2kp` and `2kp + 1` of 16 columns, interleaved (16 rows x 32 bf16).
#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct WeightTile([u16; DEPTH_PAIRS * 2 * TN]);

/// One 16 x 16 fp32 accumulator tile as stored to memory.
#[derive(Clone, Copy)]
#[repr(C, align(64))]
struct OutTile([f32; TM * TN]);

/// Whether this process may use AMX-BF16: the CPU reports it and Linux granted the tile state
/// (asked once per process). The reason when not.
pub fn available() -> Result<(), String> {
    static GRANTED: OnceLock<Result<(), String>> = OnceLock::new();
    GRANTED.get_or_init(request_tile_state).clone()
}

#[cfg(target_os = "linux")]
fn request_tile_state() -> Result<(), String> {
    // CPUID leaf 7, sub-leaf 0, EDX: bit 22 AMX-BF16, bit 24 AMX-TILE.
    if std::arch::x86_64::__get_cpuid_max(0).0 < 7 {
        return Err("this CPU has no AMX-BF16 (its CPUID stops before leaf 7)".into());
    }
    let leaf = std::arch::x86_64::__cpuid_count(7, 0);
    if (leaf.edx >> 22) & 1 == 0 || (leaf.edx >> 24) & 1 == 0 {
        return Err("this CPU has no AMX-BF16 (Intel Xeon 4th generation or later has it)".into());
    }
    const ARCH_REQ_XCOMP_PERM: libc::c_ulong = 0x1023;
    const XFEATURE_XTILEDATA: libc::c_ulong = 18;
    // Safety: arch_prctl only changes this process's permitted xsave features.
    let rc = unsafe {
        libc::syscall(
            libc::SYS_arch_prctl,
            ARCH_REQ_XCOMP_PERM,
            XFEATURE_XTILEDATA,
        )
    };
    if rc != 0 {
        return Err(format!(
            "Linux refused the AMX tile state: {}",
            std::io::Error::last_os_error()
        ));
    }
    Ok(())
}

#[cfg(not(target_os = "linux"))]
fn request_tile_state() -> Result<(), String> {
    Err("AMX tiles are only enabled on Linux".into())
}

/// Rounds to the nearest bf16, ties to even (what `vcvtneps2bf16` does). Only finite values
/// reach here: the weights are checked at load, and features and state before a step (some NaN
/// bit patterns would round to infinity or zero). An overflow rounds to infinity, which the
/// step's finiteness check then refuses.
#[inline(always)]
pub fn to_bf16(v: f32) -> u16 {
    let bits = v.to_bits();
    (bits.wrapping_add(0x7FFF + ((bits >> 16) & 1)) >> 16) as u16
}

/// The value a bf16 stands for.
#[cfg(test)]
pub fn from_bf16(v: u16) -> f32 {
    f32::from_bits(u32::from(v) << 16)
}

/// A layer's weights `[n, k]` as bf16 tiles: column groups of 4 tiles (64 columns) outermost,
/// then depth steps, then the group's tiles, so one group's pass over K reads one stream.
pub struct AmxWeights {
    k: usize,
    n: usize,
    depth_steps: usize,
    tiles: Vec<WeightTile>,
}

impl AmxWeights {
    pub fn new(weight: &[f32], n: usize, k: usize) -> Self {
        let depth_steps = k.div_ceil(TK);
        let column_tiles = n.div_ceil(TN);
        let mut tiles = vec![WeightTile([0; DEPTH_PAIRS * 2 * TN]); column_tiles * depth_steps];
        for tile in 0..column_tiles {
            let (group, c) = (tile / GROUP, tile % GROUP);
            let in_group = GROUP.min(column_tiles - group * GROUP);
            for step in 0..depth_steps {
                let dst = &mut tiles[group * GROUP * depth_steps + step * in_group + c].0;
                for j in 0..TN.min(n - tile * TN) {
                    let row = &weight[(tile * TN + j) * k..][..k];
                    for d in 0..TK.min(k - step * TK) {
                        dst[(d / 2) * (2 * TN) + 2 * j + d % 2] = to_bf16(row[step * TK + d]);
                    }
                }
            }
        }
        Self {
            k,
            n,
            depth_steps,
            tiles,
        }
    }

    /// `y[r * y_stride + j] = b[j] + sum_kk x[r * x_stride + kk] W[j, kk]`, as
    /// `PackedLinear::forward`; `scratch` holds the bf16 activations. `bias` is zero-padded to
    /// whole tiles: each accumulator tile starts as 16 copies of its slice (a stride-0 load).
    ///
    /// Safety: `available()` returned Ok on this process, the CPU has AVX-512F, `rows` >= 1,
    /// the slices hold `rows` rows at their strides (checked by the caller) and `bias` holds
    /// `n` rounded up to a multiple of 16 values.
    #[target_feature(enable = "avx512f")]
    #[allow(clippy::too_many_arguments)] // `PackedLinear::forward`'s arguments plus its bias
    pub unsafe fn forward(
        &self,
        x: &[f32],
        x_stride: usize,
        rows: usize,
        y: &mut [f32],
        y_stride: usize,
        bias: &[f32],
        scratch: &mut Vec<f32>,
    ) {
        debug_assert!(rows >= 1, "a zero-row tile configuration faults");
        debug_assert!(bias.len() >= self.n.next_multiple_of(TN), "bias not padded");
        let kp = self.depth_steps * TK;
        // Two bf16 per f32 slot: the shared scratch is reused as the bf16 activation buffer.
        super::linear::grow(scratch, (rows * kp).div_ceil(2));
        let a = std::slice::from_raw_parts_mut(scratch.as_mut_ptr().cast::<u16>(), rows * kp);
        pack_activations(x, x_stride, rows, self.k, kp, a);
        let tile_rows = rows.min(TM);
        configure(tile_rows);
        let column_tiles = self.n.div_ceil(TN);
        let a_stride = kp * 2;
        let y_bytes = y_stride * 4;
        // The last column tile when n is not a multiple of 16 goes through these (one per row
        // block of a pair).
        let mut spill = [OutTile([0.0; TM * TN]); 2];
        let blocks = rows.div_ceil(TM);
        // Every output pointer derives from this one, and the spill copies go through it too.
        let y_ptr = y.as_mut_ptr();
        for group in 0..column_tiles.div_ceil(GROUP) {
            let in_group = GROUP.min(column_tiles - group * GROUP);
            let b = self.tiles.as_ptr().add(group * GROUP * self.depth_steps);
            let bias = bias.as_ptr().add(group * GROUP * TN);
            // Row blocks of 16; the last one is shifted back to end at `rows`, so every block is
            // full and the rows two blocks share are computed twice, identically.
            let block_start = |block: usize| (block * TM).min(rows - tile_rows);
            let mut block = 0;
            while block < blocks {
                let pair = block + 1 < blocks;
                let starts = [block_start(block), block_start(block + usize::from(pair))];
                // Two row blocks share each weight tile (half the weight-tile loads per
                // product); a lone block takes the group's 4 column tiles at once instead.
                let width = if pair { 2 } else { GROUP };
                for c0 in (0..in_group).step_by(width) {
                    let cols = width.min(in_group - c0);
                    let mut outs = [[(std::ptr::null_mut(), 0); GROUP]; 2];
                    let mut spilled = None;
                    for (slot, &r0) in starts.iter().enumerate().take(1 + usize::from(pair)) {
                        for (c, out) in outs[slot].iter_mut().enumerate().take(cols) {
                            let col0 = (group * GROUP + c0 + c) * TN;
                            *out = if col0 + TN <= self.n {
                                (y_ptr.add(r0 * y_stride + col0), y_bytes)
                            } else {
                                spilled = Some(col0);
                                (spill[slot].0.as_mut_ptr(), TN * 4)
                            };
                        }
                    }
                    let tiles = Tiles {
                        a: starts.map(|r0| a.as_ptr().add(r0 * kp).cast::<u8>()),
                        a_stride,
                        b: b.add(c0),
                        step_tiles: in_group,
                        depth_steps: self.depth_steps,
                        bias: bias.add(c0 * TN),
                    };
                    match (pair, cols) {
                        (true, 2) => pass_pair::<2>(&tiles, &outs),
                        (true, _) => pass_pair::<1>(&tiles, &outs),
                        (false, 4) => pass::<4>(&tiles, &outs[0]),
                        (false, 3) => pass::<3>(&tiles, &outs[0]),
                        (false, 2) => pass::<2>(&tiles, &outs[0]),
                        (false, _) => pass::<1>(&tiles, &outs[0]),
                    }
                    if let Some(col0) = spilled {
                        let cols = self.n - col0;
                        for (slot, &r0) in starts.iter().enumerate().take(1 + usize::from(pair)) {
                            for r in 0..tile_rows {
                                std::ptr::copy_nonoverlapping(
                                    spill[slot].0.as_ptr().add(r * TN),
                                    y_ptr.add((r0 + r) * y_stride + col0),
                                    cols,
                                );
                            }
                        }
                    }
                }
                block += 1 + usize::from(pair);
            }
        }
        asm!("tilerelease", options(nostack, nomem, preserves_flags));
    }
}

/// Rows of `x` rounded to bf16, `kp` per row with the tail past `k` zeroed (the weights' tail is
/// zero too, but 0 x NaN garbage would not be).
#[inline(always)]
fn pack_activations(x: &[f32], stride: usize, rows: usize, k: usize, kp: usize, a: &mut [u16]) {
    for r in 0..rows {
        let dst = &mut a[r * kp..(r + 1) * kp];
        for (d, &v) in dst.iter_mut().zip(&x[r * stride..r * stride + k]) {
            *d = to_bf16(v);
        }
        dst[k..].fill(0);
    }
}

/// Loads the tile shapes: tmm0-4 hold `rows` rows (accumulators and activations), tmm5-7 the
/// 16 depth pairs of a weight tile. Row-block pairs exist only when `rows` > 16, where every
/// tile has 16 rows, so their use of tmm5 for activations fits too. Every row is 64 bytes.
unsafe fn configure(rows: usize) {
    #[repr(C, align(64))]
    struct Config([u8; 64]);
    let mut config = Config([0; 64]);
    config.0[0] = 1; // palette 1: 8 tiles of up to 16 rows x 64 bytes
    for tile in 0..8 {
        config.0[16 + 2 * tile] = ROW_BYTES as u8;
        config.0[48 + tile] = if tile < 5 { rows as u8 } else { TM as u8 };
    }
    asm!("ldtilecfg [{}]", in(reg) config.0.as_ptr(), options(nostack, readonly, preserves_flags));
}

/// A pass's sources: the bf16 activations of its row block(s), its first weight tile (a
/// depth step further is `step_tiles` tiles on) and the bias of its first column.
struct Tiles {
    a: [*const u8; 2],
    a_stride: usize,
    b: *const WeightTile,
    step_tiles: usize,
    depth_steps: usize,
    bias: *const f32,
}

/// `C` column tiles of one row block over the whole depth, each started from its bias and
/// stored to its `(pointer, row stride in bytes)`.
#[inline(always)]
unsafe fn pass<const C: usize>(t: &Tiles, outs: &[(*mut f32, usize); GROUP]) {
    init_from_bias::<0>(t.bias);
    if C > 1 {
        init_from_bias::<1>(t.bias.add(TN));
    }
    if C > 2 {
        init_from_bias::<2>(t.bias.add(2 * TN));
    }
    if C > 3 {
        init_from_bias::<3>(t.bias.add(3 * TN));
    }
    for step in 0..t.depth_steps {
        let w = t.b.add(step * t.step_tiles);
        load::<4>(t.a[0].add(step * ROW_BYTES), t.a_stride);
        load::<5>(w.cast(), ROW_BYTES);
        dot::<0, 4, 5>();
        if C > 1 {
            load::<6>(w.add(1).cast(), ROW_BYTES);
            dot::<1, 4, 6>();
        }
        if C > 2 {
            load::<7>(w.add(2).cast(), ROW_BYTES);
            dot::<2, 4, 7>();
        }
        if C > 3 {
            load::<5>(w.add(3).cast(), ROW_BYTES);
            dot::<3, 4, 5>();
        }
    }
    store::<0>(outs[0]);
    if C > 1 {
        store::<1>(outs[1]);
    }
    if C > 2 {
        store::<2>(outs[2]);
    }
    if C > 3 {
        store::<3>(outs[3]);
    }
}

/// `C` (1 or 2) column tiles of two row blocks: tmm0/1 accumulate the first block, tmm2/3 the
/// second, tmm4/5 hold their activations and tmm6/7 the weight tiles both use.
#[inline(always)]
unsafe fn pass_pair<const C: usize>(t: &Tiles, outs: &[[(*mut f32, usize); GROUP]; 2]) {
    init_from_bias::<0>(t.bias);
    init_from_bias::<2>(t.bias);
    if C > 1 {
        init_from_bias::<1>(t.bias.add(TN));
        init_from_bias::<3>(t.bias.add(TN));
    }
    for step in 0..t.depth_steps {
        let w = t.b.add(step * t.step_tiles);
        load::<4>(t.a[0].add(step * ROW_BYTES), t.a_stride);
        load::<6>(w.cast(), ROW_BYTES);
        dot::<0, 4, 6>();
        load::<5>(t.a[1].add(step * ROW_BYTES), t.a_stride);
        dot::<2, 5, 6>();
        if C > 1 {
            load::<7>(w.add(1).cast(), ROW_BYTES);
            dot::<1, 4, 7>();
            dot::<3, 5, 7>();
        }
    }
    store::<0>(outs[0][0]);
    store::<2>(outs[1][0]);
    if C > 1 {
        store::<1>(outs[0][1]);
        store::<3>(outs[1][1]);
    }
}

/// tmm`T` = its configured rows of 64 bytes from `p`, `stride` bytes apart.
#[inline(always)]
unsafe fn load<const T: u8>(p: *const u8, stride: usize) {
    asm!(
        "tileloadd tmm{t}, [{p} + {s}]",
        t = const T,
        p = in(reg) p,
        s = in(reg) stride,
        options(nostack, readonly, preserves_flags)
    );
}

/// tmm`ACC` += tmm`A` (activations) x tmm`B` (weights).
#[inline(always)]
unsafe fn dot<const ACC: u8, const A: u8, const B: u8>() {
    asm!(
        "tdpbf16ps tmm{acc}, tmm{a}, tmm{b}",
        acc = const ACC,
        a = const A,
        b = const B,
        options(nostack, nomem, preserves_flags)
    );
}

/// tmm`ACC` = 16 copies of the 16 bias values at `bias` (a tile load with row stride 0).
#[inline(always)]
unsafe fn init_from_bias<const ACC: u8>(bias: *const f32) {
    asm!(
        "tileloadd tmm{acc}, [{p} + {s}]",
        acc = const ACC,
        p = in(reg) bias,
        s = in(reg) 0usize,
        options(nostack, readonly, preserves_flags)
    );
}

#[inline(always)]
unsafe fn store<const ACC: u8>((p, stride): (*mut f32, usize)) {
    asm!(
        "tilestored [{p} + {s}], tmm{acc}",
        acc = const ACC,
        p = in(reg) p,
        s = in(reg) stride,
        options(nostack, preserves_flags)
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bf16_rounding_is_to_nearest_even() {
        assert_eq!(to_bf16(1.0), 0x3F80);
        // 1 + 2^-8 is halfway between 1 and 1 + 2^-7: ties go to the even mantissa (1.0).
        assert_eq!(to_bf16(1.0 + 1.0 / 256.0), 0x3F80);
        assert_eq!(to_bf16(1.0 + 3.0 / 256.0), 0x3F82);
        assert_eq!(from_bf16(to_bf16(-2.5)), -2.5);
        assert_eq!(to_bf16(f32::MAX), 0x7F80, "overflow rounds to infinity");
    }
}
