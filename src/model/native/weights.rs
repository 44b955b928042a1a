//! `weights.npz` (layout `hmdposer-weights/1`: the folded PyTorch state_dict, float32, `[out, in]`)
//! read into packed layers, every array's shape checked against the manifest's config first.

use crate::npy::{NdArray, Npz};

use super::linear::{Kernel, PackedLinear};
use super::{Block, EncoderLayer, Lstm, NativeNetwork, PARTS};
use crate::model::{
    ModelDir, ModelError, NetworkConfig, FEATURE_LEN, NUM_BETAS, NUM_LSTM, POSE6D_LEN,
};

/// Feature ranges each part token embeds, in the order of its embedding list (as the official
/// `network.py` slices the 135-vector; see docs/model-contract.md).
pub(super) const PART_SLICES: [&[(usize, usize)]; PARTS] = [
    &[(0, 6), (36, 42), (72, 75), (81, 84)],
    &[(6, 12), (42, 48), (75, 78), (84, 87)],
    &[(12, 18), (48, 54), (78, 81), (87, 90)],
    &[(18, 24), (54, 60), (126, 129)],
    &[(24, 30), (60, 66), (129, 132)],
    &[(30, 36), (66, 72), (132, 135)],
    &[(90, 96), (102, 108), (114, 117), (120, 123)],
    &[(96, 102), (108, 114), (117, 120), (123, 126)],
];
const PART_NAMES: [&str; PARTS] = [
    "head",
    "lhand",
    "rhand",
    "lfoot",
    "rfoot",
    "pelvis",
    "lhand_inhead",
    "rhand_inhead",
];

/// Output widths of a part's embeddings: quarters for the 4-slice parts, two halves around a
/// fixed 16-wide acceleration slot for the 3-slice (IMU) parts.
fn embedding_widths(slices: usize, hidden: usize) -> Vec<usize> {
    if slices == 4 {
        vec![hidden / 4; 4]
    } else {
        vec![(hidden - 16) / 2, (hidden - 16) / 2, 16]
    }
}

/// Every tensor of `hmdposer-weights/1` for `config` with its shape, in state_dict order (what
/// `load` reads; the checkpoint importer writes exactly these).
pub fn weights_layout(config: &NetworkConfig) -> Vec<(String, Vec<usize>)> {
    let (h, gates, f) = (
        config.hidden_size,
        4 * config.hidden_size,
        config.dim_feedforward,
    );
    let mut out: Vec<(String, Vec<usize>)> = Vec::new();
    let mut add = |name: String, shape: &[usize]| out.push((name, shape.to_vec()));
    for (part, slices) in PART_SLICES.iter().enumerate() {
        let widths = embedding_widths(slices.len(), h);
        for (i, (&(start, end), width)) in slices.iter().zip(widths).enumerate() {
            let prefix = format!("backbone.{}_linear_embeddings.{i}.0", PART_NAMES[part]);
            add(format!("{prefix}.weight"), &[width, end - start]);
            add(format!("{prefix}.bias"), &[width]);
        }
    }
    add("backbone.norm.weight".into(), &[h]);
    add("backbone.norm.bias".into(), &[h]);
    for b in 0..config.block_num {
        for p in 0..PARTS {
            let prefix = format!("backbone.time_encoder.{b}.{p}");
            add(format!("{prefix}.weight_ih_l0"), &[gates, h]);
            add(format!("{prefix}.weight_hh_l0"), &[gates, h]);
            add(format!("{prefix}.bias_ih_l0"), &[gates]);
            add(format!("{prefix}.bias_hh_l0"), &[gates]);
        }
    }
    for b in 0..config.block_num {
        for l in 0..config.num_layers {
            let prefix = format!("backbone.spatial_encoder.{b}.layers.{l}");
            add(format!("{prefix}.self_attn.in_proj_weight"), &[3 * h, h]);
            add(format!("{prefix}.self_attn.in_proj_bias"), &[3 * h]);
            add(format!("{prefix}.self_attn.out_proj.weight"), &[h, h]);
            add(format!("{prefix}.self_attn.out_proj.bias"), &[h]);
            add(format!("{prefix}.linear1.weight"), &[f, h]);
            add(format!("{prefix}.linear1.bias"), &[f]);
            add(format!("{prefix}.linear2.weight"), &[h, f]);
            add(format!("{prefix}.linear2.bias"), &[h]);
            for norm in ["norm1", "norm2"] {
                add(format!("{prefix}.{norm}.weight"), &[h]);
                add(format!("{prefix}.{norm}.bias"), &[h]);
            }
        }
    }
    let flat = PARTS * h;
    for (head, width) in [("pose_est", POSE6D_LEN), ("shape_est", NUM_BETAS)] {
        add(format!("{head}.0.weight"), &[config.head_hidden, flat]);
        add(format!("{head}.0.bias"), &[config.head_hidden]);
        add(format!("{head}.2.weight"), &[width, config.head_hidden]);
        add(format!("{head}.2.bias"), &[width]);
    }
    out
}

struct Reader<'a, 'b> {
    npz: Npz<'b>,
    dir: &'a ModelDir,
}

impl Reader<'_, '_> {
    fn bad(&self, name: &str, problem: String) -> ModelError {
        self.dir.invalid(format!("weights.npz[{name}]"), problem)
    }

    fn array(&mut self, name: &str, shape: &[usize]) -> Result<Vec<f32>, ModelError> {
        let array: NdArray<f32> = self
            .npz
            .read(name)
            .map_err(|e| self.bad(name, format!("cannot be read: {e}")))?;
        if array.shape != shape {
            return Err(self.bad(
                name,
                format!("has shape {:?}, the config needs {shape:?}", array.shape),
            ));
        }
        if let Some(i) = array.data.iter().position(|v| !v.is_finite()) {
            return Err(self.bad(name, format!("value {i} is {}", array.data[i])));
        }
        Ok(array.data)
    }

    fn linear(
        &mut self,
        prefix: &str,
        n: usize,
        k: usize,
        kernel: Kernel,
    ) -> Result<PackedLinear, ModelError> {
        let w = self.array(&format!("{prefix}.weight"), &[n, k])?;
        let b = self.array(&format!("{prefix}.bias"), &[n])?;
        Ok(PackedLinear::new(&w, &b, n, k, kernel))
    }
}

pub(super) fn load(
    dir: &ModelDir,
    bytes: &[u8],
    kernel: Kernel,
) -> Result<NativeNetwork, ModelError> {
    let label = dir.weights_path().display().to_string();
    let npz = Npz::from_bytes(bytes, &label).map_err(|e| {
        dir.invalid(
            "weights.file",
            format!("is not a readable npz archive: {e}"),
        )
    })?;
    let mut r = Reader { npz, dir };
    let config: &NetworkConfig = &dir.manifest().config;
    // Checked before anything is read or packed.
    if config.block_num * PARTS != NUM_LSTM {
        return Err(dir.invalid(
            "config.block_num",
            format!(
                "{} blocks x 8 parts is not the {NUM_LSTM} LSTMs the state carries",
                config.block_num
            ),
        ));
    }
    let h = config.hidden_size;
    if !h.is_multiple_of(4) || h <= 16 || !h.is_multiple_of(config.nhead) {
        return Err(dir.invalid(
            "config.hidden_size",
            format!(
                "{h} cannot be split into the part embeddings and {} heads",
                config.nhead
            ),
        ));
    }

    // The per-part embeddings as one dense [8H, 135] layer: each output row reads only its
    // slice, the rest of the row is zero (the extra multiply-adds are < 0.5 % of a step).
    let mut embed_w = vec![0.0f32; PARTS * h * FEATURE_LEN];
    let mut embed_b = vec![0.0f32; PARTS * h];
    for (part, slices) in PART_SLICES.iter().enumerate() {
        let mut row = part * h;
        for (i, (&(start, end), width)) in slices
            .iter()
            .zip(embedding_widths(slices.len(), h))
            .enumerate()
        {
            let prefix = format!("backbone.{}_linear_embeddings.{i}.0", PART_NAMES[part]);
            let w = r.array(&format!("{prefix}.weight"), &[width, end - start])?;
            let b = r.array(&format!("{prefix}.bias"), &[width])?;
            for o in 0..width {
                let dst = (row + o) * FEATURE_LEN;
                embed_w[dst + start..dst + end]
                    .copy_from_slice(&w[o * (end - start)..(o + 1) * (end - start)]);
                embed_b[row + o] = b[o];
            }
            row += width;
        }
    }
    // The embedding and the heads stay fp32 under bf16: they are ~1 % of the products, and
    // rounding in the heads reached the output as frame-to-frame jitter (held-out MPJVE
    // 9.15 -> 11.05 cm/s with them in bf16, 9.23 without; docs/performance.md).
    let exact = kernel.fp32();
    let embed = PackedLinear::new(&embed_w, &embed_b, PARTS * h, FEATURE_LEN, exact);
    let norm = (
        r.array("backbone.norm.weight", &[h])?,
        r.array("backbone.norm.bias", &[h])?,
    );

    let mut blocks = Vec::with_capacity(config.block_num);
    for b in 0..config.block_num {
        let mut lstms = Vec::with_capacity(PARTS);
        for p in 0..PARTS {
            let prefix = format!("backbone.time_encoder.{b}.{p}");
            let w_ih = r.array(&format!("{prefix}.weight_ih_l0"), &[4 * h, h])?;
            let w_hh = r.array(&format!("{prefix}.weight_hh_l0"), &[4 * h, h])?;
            let b_ih = r.array(&format!("{prefix}.bias_ih_l0"), &[4 * h])?;
            let b_hh = r.array(&format!("{prefix}.bias_hh_l0"), &[4 * h])?;
            // [x | h] against [W_ih | W_hh]: one product per step instead of two.
            let mut w = Vec::with_capacity(4 * h * 2 * h);
            for j in 0..4 * h {
                w.extend_from_slice(&w_ih[j * h..(j + 1) * h]);
                w.extend_from_slice(&w_hh[j * h..(j + 1) * h]);
            }
            let bias: Vec<f32> = b_ih.iter().zip(&b_hh).map(|(a, b)| a + b).collect();
            lstms.push(Lstm {
                gates: PackedLinear::new_segmented(&w, &bias, 4 * h, 2 * h, kernel, &[h]),
            });
        }
        let mut layers = Vec::with_capacity(config.num_layers);
        for l in 0..config.num_layers {
            let prefix = format!("backbone.spatial_encoder.{b}.layers.{l}");
            let f = config.dim_feedforward;
            let in_w = r.array(&format!("{prefix}.self_attn.in_proj_weight"), &[3 * h, h])?;
            let in_b = r.array(&format!("{prefix}.self_attn.in_proj_bias"), &[3 * h])?;
            layers.push(EncoderLayer {
                qkv: PackedLinear::new(&in_w, &in_b, 3 * h, h, kernel),
                out: r.linear(&format!("{prefix}.self_attn.out_proj"), h, h, kernel)?,
                norm1: (
                    r.array(&format!("{prefix}.norm1.weight"), &[h])?,
                    r.array(&format!("{prefix}.norm1.bias"), &[h])?,
                ),
                ff1: r.linear(&format!("{prefix}.linear1"), f, h, kernel)?,
                ff2: r.linear(&format!("{prefix}.linear2"), h, f, kernel)?,
                norm2: (
                    r.array(&format!("{prefix}.norm2.weight"), &[h])?,
                    r.array(&format!("{prefix}.norm2.bias"), &[h])?,
                ),
            });
        }
        blocks.push(Block { lstms, layers });
    }
    let flat = PARTS * h;
    let hh = config.head_hidden;
    Ok(NativeNetwork {
        hidden: h,
        heads: config.nhead,
        embed,
        norm,
        blocks,
        pose1: r.linear("pose_est.0", hh, flat, exact)?,
        pose2: r.linear("pose_est.2", POSE6D_LEN, hh, exact)?,
        shape1: r.linear("shape_est.0", hh, flat, exact)?,
        shape2: r.linear("shape_est.2", NUM_BETAS, hh, exact)?,
        kernel,
    })
}
