//! Importing an official HMD-Poser checkpoint (`pretrained_model_protocol1.pt`) without PyTorch:
//! the restricted pickle reader (`pickle`), the `torch.save` archive (`torch_file`), then the
//! config read from the shapes, weight norm folded, and a model directory written for the
//! native runtime (`weights.npz` + `manifest.json`, no `model.onnx`).

pub mod pickle;
pub mod torch_file;

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};
use std::time::{SystemTime, UNIX_EPOCH};

use sha2::{Digest, Sha256};

use crate::model::native::weights_layout;
use crate::model::{
    BodyModelKind, BodyModelSpec, Manifest, ModelDir, NetworkConfig, Provenance, ProvenanceSource,
    WeightsSpec, NUM_LSTM,
};
use crate::npy::NpzOut;
pub use torch_file::Tensor;

/// Attention heads of the official network: the only hyper-parameter the shapes do not show.
pub const OFFICIAL_NHEAD: usize = 8;
const WEIGHTS_FILE: &str = "weights.npz";
const MANIFEST_FILE: &str = "manifest.json";
/// The official LSTMs keep `weight_ih_l0` and `weight_hh_l0` under `torch.nn.utils.weight_norm`
/// (dim 0): a `_g` of shape [4H, 1] and a `_v` of shape [4H, H] each.
const WEIGHT_NORMED: [&str; 2] = ["weight_ih_l0", "weight_hh_l0"];

#[derive(Debug, thiserror::Error)]
pub enum CheckpointError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{0}")]
    Format(String),
    #[error("its pickle {0}")]
    Pickle(pickle::PickleError),
    #[error("is not a state_dict: {0}")]
    NotStateDict(String),
    #[error("tensor '{name}' {problem}")]
    Tensor { name: String, problem: String },
    #[error("is not an HMD_imu_HME_Universe state_dict: {0}")]
    Layout(String),
    #[error("{0}")]
    Output(String),
}

/// What an import wrote: the directory, opened and checked as the server opens it.
#[derive(Debug)]
pub struct Imported {
    pub dir: ModelDir,
    /// Tensors written to weights.npz.
    pub tensors: usize,
}

/// Reads `checkpoint`, checks it is exactly the official layout, folds the weight norm and
/// writes `out_dir` (which must not exist or be empty). Nothing of the file is executed.
pub fn import_official(
    checkpoint: &Path,
    out_dir: &Path,
    nhead: usize,
) -> Result<Imported, CheckpointError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |source| CheckpointError::Io { path, source }
    };
    let bytes = fs::read(checkpoint).map_err(io(checkpoint))?;
    let tensors = torch_file::read_state_dict(&bytes)?;
    let (config, weights) = fold_official(tensors, nhead)?;
    if out_dir.exists() {
        let mut entries = fs::read_dir(out_dir).map_err(io(out_dir))?;
        if entries.next().is_some() {
            return Err(CheckpointError::Output(format!(
                "{} is not empty: import into a new directory",
                out_dir.display()
            )));
        }
    }
    fs::create_dir_all(out_dir).map_err(io(out_dir))?;
    let weights_path = out_dir.join(WEIGHTS_FILE);
    let write_err = |e: crate::npy::NpyError| CheckpointError::Output(e.to_string());
    let mut npz = NpzOut::create(&weights_path).map_err(write_err)?;
    for (name, tensor) in &weights {
        npz.add(name, &tensor.shape, &tensor.data)
            .map_err(write_err)?;
    }
    npz.finish().map_err(write_err)?;
    let weights_sha = hex::encode(Sha256::digest(
        fs::read(&weights_path).map_err(io(&weights_path))?,
    ));

    let mut details = BTreeMap::new();
    let name = checkpoint
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    for (key, value) in [
        ("created", utc_timestamp(SystemTime::now())),
        ("checkpoint", name),
        ("checkpoint_sha256", hex::encode(Sha256::digest(&bytes))),
        ("tool", "hmdposer import-official".to_owned()),
        (
            "upstream",
            "https://github.com/Pico-AI-Team/HMD-Poser (MIT)".to_owned(),
        ),
    ] {
        details.insert(key.to_owned(), value.into());
    }
    let manifest = Manifest::for_weights(
        config,
        Provenance {
            source: ProvenanceSource::OfficialCheckpoint,
            details,
        },
        BodyModelSpec {
            kind: BodyModelKind::SmplhNeutral,
            file: None,
        },
        WeightsSpec::new(WEIGHTS_FILE, weights_sha),
    );
    let manifest_path = out_dir.join(MANIFEST_FILE);
    let text = serde_json::to_string_pretty(&manifest)
        .map_err(|e| CheckpointError::Output(e.to_string()))?;
    // The manifest last: a directory without one is visibly unfinished.
    fs::write(&manifest_path, text + "\n").map_err(io(&manifest_path))?;
    // The contract check the server makes, so a bad import fails here and not at serve time.
    let dir = ModelDir::open(out_dir).map_err(|e| CheckpointError::Output(e.to_string()))?;
    Ok(Imported {
        dir,
        tensors: weights.len(),
    })
}

/// The config the shapes imply and the `hmdposer-weights/1` tensors, weight norm folded, in the
/// layout's order. Every key of the official layout must be present and nothing else.
pub fn fold_official(
    tensors: Vec<(String, Tensor)>,
    nhead: usize,
) -> Result<(NetworkConfig, Vec<(String, Tensor)>), CheckpointError> {
    let config = infer_config(&tensors, nhead)?;
    let mut by_name: BTreeMap<String, Tensor> = BTreeMap::new();
    for (name, tensor) in tensors {
        if by_name.insert(name.clone(), tensor).is_some() {
            return Err(CheckpointError::Layout(format!(
                "key '{name}' appears twice"
            )));
        }
    }
    let layout = weights_layout(&config);
    let mut out = Vec::with_capacity(layout.len());
    let mut take = |name: &str, shape: &[usize]| -> Result<Tensor, CheckpointError> {
        let tensor = by_name.remove(name).ok_or_else(|| {
            CheckpointError::Layout(format!(
                "key '{name}' is missing (config inferred from the shapes: {})",
                config_text(&config)
            ))
        })?;
        if tensor.shape != shape {
            return Err(CheckpointError::Tensor {
                name: name.to_owned(),
                problem: format!("has shape {:?}, the config needs {shape:?}", tensor.shape),
            });
        }
        if let Some(i) = tensor.data.iter().position(|v| !v.is_finite()) {
            return Err(CheckpointError::Tensor {
                name: name.to_owned(),
                problem: format!("holds {} at element {i}", tensor.data[i]),
            });
        }
        Ok(tensor)
    };
    for (name, shape) in layout {
        let normed = WEIGHT_NORMED
            .iter()
            .any(|w| name.ends_with(&format!(".{w}")) && name.contains(".time_encoder."));
        let tensor = if normed {
            let g = take(&format!("{name}_g"), &[shape[0], 1])?;
            let v = take(&format!("{name}_v"), &shape)?;
            fold_weight_norm(&name, &g, v)?
        } else {
            take(&name, &shape)?
        };
        out.push((name, tensor));
    }
    if !by_name.is_empty() {
        let extra: Vec<&String> = by_name.keys().take(5).collect();
        return Err(CheckpointError::Layout(format!(
            "{} unexpected keys, for example {extra:?}",
            by_name.len()
        )));
    }
    Ok((config, out))
}

/// `w = v * (g / ||v||)` row by row, as `torch._weight_norm(v, g, 0)` computes it in float32
/// (the row norm accumulated in f64 and rounded once, so it is the correctly rounded norm).
fn fold_weight_norm(name: &str, g: &Tensor, mut v: Tensor) -> Result<Tensor, CheckpointError> {
    let cols = v.shape[1];
    for (row, &gain) in v.data.chunks_exact_mut(cols).zip(&g.data) {
        let norm = row
            .iter()
            .map(|&x| f64::from(x) * f64::from(x))
            .sum::<f64>()
            .sqrt() as f32;
        if norm == 0.0 {
            return Err(CheckpointError::Tensor {
                name: format!("{name}_v"),
                problem: "has a row of zeros: its weight norm is undefined".into(),
            });
        }
        let scale = gain / norm;
        for x in row {
            *x *= scale;
        }
    }
    Ok(v)
}

fn count_indices(
    tensors: &[(String, Tensor)],
    prefix: &str,
    suffix: &str,
) -> Result<usize, CheckpointError> {
    let mut found: Vec<usize> = tensors
        .iter()
        .filter_map(|(k, _)| k.strip_prefix(prefix)?.strip_suffix(suffix)?.parse().ok())
        .collect();
    found.sort_unstable();
    found.dedup();
    if found.iter().enumerate().any(|(i, &n)| i != n) {
        return Err(CheckpointError::Layout(format!(
            "indices {found:?} of {prefix}N{suffix} are not 0, 1, 2, ..."
        )));
    }
    Ok(found.len())
}

/// Hidden size, depth and widths from the shapes, as tools/model's `infer_config` reads them.
fn infer_config(
    tensors: &[(String, Tensor)],
    nhead: usize,
) -> Result<NetworkConfig, CheckpointError> {
    let shape_of = |key: &str| {
        tensors
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, t)| t.shape.clone())
            .ok_or_else(|| CheckpointError::Layout(format!("key '{key}' is missing")))
    };
    let hidden = match shape_of("backbone.norm.weight")?.as_slice() {
        [h] => *h,
        other => {
            return Err(CheckpointError::Layout(format!(
                "backbone.norm.weight has shape {other:?}"
            )))
        }
    };
    let block_num = count_indices(tensors, "backbone.time_encoder.", ".0.bias_ih_l0")?;
    let num_layers = count_indices(
        tensors,
        "backbone.spatial_encoder.0.layers.",
        ".linear1.weight",
    )?;
    if block_num * 8 != NUM_LSTM || num_layers == 0 {
        return Err(CheckpointError::Layout(format!(
            "found {block_num} LSTM blocks and {num_layers} transformer layers; the network \
             has 2 blocks of 8 LSTMs and at least one layer"
        )));
    }
    let first = |key: &str| shape_of(key).map(|s| s.first().copied().unwrap_or(0));
    let dim_feedforward = first("backbone.spatial_encoder.0.layers.0.linear1.weight")?;
    let head_hidden = first("pose_est.0.weight")?;
    if !hidden.is_multiple_of(4) || hidden <= 16 || nhead == 0 || !hidden.is_multiple_of(nhead) {
        return Err(CheckpointError::Layout(format!(
            "hidden size {hidden} cannot be split into the part embeddings and {nhead} heads"
        )));
    }
    Ok(NetworkConfig {
        hidden_size: hidden,
        num_layers,
        nhead,
        block_num,
        dim_feedforward,
        head_hidden,
    })
}

fn config_text(c: &NetworkConfig) -> String {
    format!(
        "hidden_size {}, num_layers {}, block_num {}, dim_feedforward {}, head_hidden {}",
        c.hidden_size, c.num_layers, c.block_num, c.dim_feedforward, c.head_hidden
    )
}

/// `YYYY-MM-DDTHH:MM:SS+00:00`, as the Python tools write `provenance.created`.
fn utc_timestamp(time: SystemTime) -> String {
    let secs = time.duration_since(UNIX_EPOCH).map_or(0, |d| d.as_secs());
    let (days, rest) = ((secs / 86_400) as i64, secs % 86_400);
    // Civil date from days since 1970-01-01 (H. Hinnant's algorithm).
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}+00:00",
        rest / 3600,
        rest / 60 % 60,
        rest % 60
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn timestamps_are_utc_civil_dates() {
        let at = |s| utc_timestamp(UNIX_EPOCH + Duration::from_secs(s));
        assert_eq!(at(0), "1970-01-01T00:00:00+00:00");
        assert_eq!(at(951_782_400), "2000-02-29T00:00:00+00:00");
        assert_eq!(at(1_798_000_000), "2026-12-23T04:26:40+00:00");
    }

    #[test]
    fn weight_norm_folds_rows() {
        let g = Tensor {
            shape: vec![2, 1],
            data: vec![2.0, 0.5],
        };
        let v = Tensor {
            shape: vec![2, 2],
            data: vec![3.0, 4.0, 0.0, -1.0],
        };
        let w = fold_weight_norm("x", &g, v).unwrap();
        assert_eq!(w.data, vec![1.2, 1.6, 0.0, -0.5]);
        let zero = Tensor {
            shape: vec![1, 2],
            data: vec![0.0, 0.0],
        };
        let err = fold_weight_norm("x", &g, zero).unwrap_err().to_string();
        assert!(err.contains("x_v") && err.contains("zeros"), "{err}");
    }
}
