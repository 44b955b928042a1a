//! Quads: the four weights one i16 lane of the AVX2 int8 kernel sums before widening, and the
//! bound the quantiser holds them to so that those i16 sums never overflow.

use super::depth4;

/// Largest total of a quad's positive weights, and of its negative ones: 255 * 128 = 32640
/// fits i16. A quad is the two pairs one i16 lane of the AVX2 path sums: bytes {0, 1} (or
/// {2, 3}) of groups 2m and 2m + 1, counted from each input segment's first group.
pub(super) const QUAD_LIMIT: i32 = 128;

/// A quad's depth indices inside its segment (two to four; see `QUAD_LIMIT`).
pub(super) struct Quad {
    indices: [usize; 4],
    len: usize,
}

impl Quad {
    pub(super) fn indices(&self) -> &[usize] {
        &self.indices[..self.len]
    }

    /// The larger of its positive and its negative weights' totals (as magnitudes).
    pub(super) fn extent(&self, w: &[f32]) -> f32 {
        let (pos, neg) = self
            .indices()
            .iter()
            .fold((0.0f32, 0.0f32), |(pos, neg), &kk| {
                (pos + w[kk].max(0.0), neg + (-w[kk]).max(0.0))
            });
        pos.max(neg)
    }
}

/// The quads of the segment `start..end` (`start` a multiple of 4) in depth order; those of
/// a single weight are left out (one weight is within the limit by itself).
pub(super) fn quads(start: usize, end: usize) -> impl Iterator<Item = Quad> {
    let pairs = depth4(end - start) / 2;
    (0..pairs).flat_map(move |m| {
        (0..2).filter_map(move |half| {
            let first = start + 8 * m + 2 * half;
            let mut quad = Quad {
                indices: [0; 4],
                len: 0,
            };
            for kk in [first, first + 1, first + 4, first + 5] {
                if kk < end {
                    quad.indices[quad.len] = kk;
                    quad.len += 1;
                }
            }
            (quad.len > 1).then_some(quad)
        })
    })
}

/// Rounding can leave a quad a level or two over `QUAD_LIMIT`: its largest weights give
/// those back, one level at a time.
pub(super) fn limit_quad(q: &mut [i32], quad: &Quad) {
    for sign in [1, -1] {
        let total: i32 = quad.indices().iter().map(|&kk| (sign * q[kk]).max(0)).sum();
        let mut excess = total - QUAD_LIMIT;
        while excess > 0 {
            let largest = *quad
                .indices()
                .iter()
                .max_by_key(|&&kk| sign * q[kk])
                .expect("a quad has weights");
            q[largest] -= sign;
            excess -= 1;
        }
    }
}
