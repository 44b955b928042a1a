//! A `torch.save` file (the zip format PyTorch writes since 1.6): `<name>/data.pkl` read by the
//! restricted unpickler, each tensor then copied out of its `<name>/data/<key>` storage record.

use std::collections::HashMap;
use std::io::{Cursor, Read};

use super::pickle::{self, StorageType, TensorRef, Value};
use super::CheckpointError;

/// A float tensor, row-major, converted to f32 (f64, f16 and bf16 storages are widened or
/// rounded to nearest as PyTorch's `.float()` would).
#[derive(Debug, Clone, PartialEq)]
pub struct Tensor {
    pub shape: Vec<usize>,
    pub data: Vec<f32>,
}

/// The tensors of a checkpoint's state_dict, in the file's order: `{'state_dict': sd, ...}` (as
/// the official train.py saves it) or a bare state_dict.
pub fn read_state_dict(bytes: &[u8]) -> Result<Vec<(String, Tensor)>, CheckpointError> {
    let mut archive = Archive::open(bytes)?;
    let root = pickle::read(&archive.record("data.pkl")?).map_err(CheckpointError::Pickle)?;
    let entries = state_dict(root)?;
    let mut tensors = Vec::with_capacity(entries.len());
    for (name, tensor) in entries {
        let data = archive
            .tensor(&tensor)
            .map_err(|problem| CheckpointError::Tensor {
                name: name.clone(),
                problem,
            })?;
        tensors.push((
            name,
            Tensor {
                shape: tensor.shape,
                data,
            },
        ));
    }
    Ok(tensors)
}

/// The state_dict inside the unpickled root, its values all tensors.
fn state_dict(root: Value) -> Result<Vec<(String, TensorRef)>, CheckpointError> {
    let Value::Dict(mut items) = root else {
        return Err(CheckpointError::NotStateDict(
            "the file holds neither a state_dict nor a dict with a 'state_dict' entry".into(),
        ));
    };
    let nested = items
        .iter()
        .position(|(k, v)| matches!((k, v), (Value::Str(k), Value::Dict(_)) if k == "state_dict"));
    if let Some(i) = nested {
        let Value::Dict(inner) = items.swap_remove(i).1 else {
            unreachable!("matched a dict above")
        };
        items = inner;
    }
    items
        .into_iter()
        .map(|(k, v)| match (k, v) {
            (Value::Str(k), Value::Tensor(t)) => Ok((k, t)),
            (Value::Str(k), other) => Err(CheckpointError::NotStateDict(format!(
                "entry '{k}' is not a tensor ({other:?})"
            ))),
            (k, _) => Err(CheckpointError::NotStateDict(format!(
                "a key that is not a string ({k:?})"
            ))),
        })
        .collect()
}

/// The zip archive and the prefix (`archive/`, or the saved file's stem) its records share.
struct Archive<'a> {
    zip: zip::ZipArchive<Cursor<&'a [u8]>>,
    prefix: String,
    little_endian: bool,
    /// Storage records already read, by key: tensors may share one (views of one buffer).
    storages: HashMap<String, Vec<u8>>,
}

/// PyTorch's legacy (pre-1.6) format starts with a pickled magic number: protocol 2, LONG1.
const LEGACY_MAGIC: [u8; 3] = [0x80, 0x02, 0x8a];

impl<'a> Archive<'a> {
    fn open(bytes: &'a [u8]) -> Result<Self, CheckpointError> {
        if bytes.starts_with(&LEGACY_MAGIC) {
            return Err(CheckpointError::Format(
                "is in PyTorch's legacy (pre-1.6) format; load and save it again with \
                 torch.save in PyTorch 1.6 or later (or import it with \
                 tools/model/import_official.py)"
                    .into(),
            ));
        }
        let zip = zip::ZipArchive::new(Cursor::new(bytes)).map_err(|e| {
            CheckpointError::Format(format!("is not a torch.save zip archive ({e})"))
        })?;
        let pickles: Vec<&str> = zip
            .file_names()
            .filter(|n| n.ends_with("/data.pkl") && n.matches('/').count() == 1)
            .collect();
        let prefix = match pickles.as_slice() {
            [one] => one.trim_end_matches("data.pkl").to_owned(),
            [] => {
                return Err(CheckpointError::Format(
                    "has no <name>/data.pkl record: not a torch.save archive".into(),
                ))
            }
            _ => {
                return Err(CheckpointError::Format(format!(
                    "has {} data.pkl records; torch.save writes one",
                    pickles.len()
                )))
            }
        };
        let mut archive = Archive {
            zip,
            prefix,
            little_endian: true,
            storages: HashMap::new(),
        };
        // Absent in files from PyTorch < 1.10, which were all written little-endian.
        if archive.has("byteorder") {
            let order = archive.record("byteorder")?;
            archive.little_endian = match order.as_slice() {
                b"little" => true,
                b"big" => false,
                other => {
                    return Err(CheckpointError::Format(format!(
                        "names byte order {:?}",
                        String::from_utf8_lossy(other)
                    )))
                }
            };
        }
        Ok(archive)
    }

    fn has(&self, name: &str) -> bool {
        let full = format!("{}{name}", self.prefix);
        self.zip.file_names().any(|n| n == full)
    }

    fn record(&mut self, name: &str) -> Result<Vec<u8>, CheckpointError> {
        let full = format!("{}{name}", self.prefix);
        let mut file = self
            .zip
            .by_name(&full)
            .map_err(|e| CheckpointError::Format(format!("record {full}: {e}")))?;
        let mut out = Vec::with_capacity(file.size().min(1 << 30) as usize);
        file.read_to_end(&mut out)
            .map_err(|e| CheckpointError::Format(format!("record {full}: {e}")))?;
        Ok(out)
    }

    /// The tensor's elements in row-major order, as f32.
    fn tensor(&mut self, t: &TensorRef) -> Result<Vec<f32>, String> {
        let dtype = t.storage.dtype;
        let convert: fn([u8; 8], bool) -> f32 = match dtype {
            StorageType::Float => |b, le| {
                let b = [b[0], b[1], b[2], b[3]];
                if le {
                    f32::from_le_bytes(b)
                } else {
                    f32::from_be_bytes(b)
                }
            },
            StorageType::Double => |b, le| {
                if le {
                    f64::from_le_bytes(b) as f32
                } else {
                    f64::from_be_bytes(b) as f32
                }
            },
            StorageType::Half => |b, le| half_to_f32(order16(b, le)),
            StorageType::BFloat16 => |b, le| f32::from_bits(u32::from(order16(b, le)) << 16),
            StorageType::Other(name) => {
                return Err(format!("is a {name} tensor, not a float one"));
            }
        };
        let key = format!("data/{}", t.storage.key);
        if !self.storages.contains_key(&key) {
            let bytes = self.record(&key).map_err(|e| e.to_string())?;
            self.storages.insert(key.clone(), bytes);
        }
        let storage = &self.storages[&key];
        let size = dtype.size();
        let available = storage.len() / size;
        if available < t.storage.numel {
            return Err(format!(
                "storage {} holds {available} elements, the pickle says {}",
                t.storage.key, t.storage.numel
            ));
        }
        let numel = t
            .shape
            .iter()
            .try_fold(1usize, |n, &d| n.checked_mul(d))
            .ok_or("has a size that overflows")?;
        if numel == 0 {
            return Ok(Vec::new());
        }
        // The last element any index reaches must lie inside the storage.
        let last = t
            .shape
            .iter()
            .zip(&t.stride)
            .try_fold(t.offset, |end, (&d, &s)| {
                (d - 1).checked_mul(s).and_then(|x| end.checked_add(x))
            })
            .filter(|&end| end < t.storage.numel)
            .ok_or_else(|| {
                format!(
                    "views past the end of its storage (offset {}, size {:?}, stride {:?}, {} elements)",
                    t.offset, t.shape, t.stride, t.storage.numel
                )
            })?;
        debug_assert!(last < available);
        let le = self.little_endian;
        let element = |i: usize| {
            let mut b = [0u8; 8];
            b[..size].copy_from_slice(&storage[i * size..(i + 1) * size]);
            convert(b, le)
        };
        let mut out = Vec::with_capacity(numel);
        let mut index = vec![0usize; t.shape.len()];
        for _ in 0..numel {
            let at = t.offset
                + index
                    .iter()
                    .zip(&t.stride)
                    .map(|(i, s)| i * s)
                    .sum::<usize>();
            out.push(element(at));
            for d in (0..index.len()).rev() {
                index[d] += 1;
                if index[d] < t.shape[d] {
                    break;
                }
                index[d] = 0;
            }
        }
        Ok(out)
    }
}

fn order16(b: [u8; 8], little_endian: bool) -> u16 {
    if little_endian {
        u16::from_le_bytes([b[0], b[1]])
    } else {
        u16::from_be_bytes([b[0], b[1]])
    }
}

/// IEEE half to f32 (exact: every half is an f32).
fn half_to_f32(h: u16) -> f32 {
    let sign = u32::from(h >> 15) << 31;
    let exp = u32::from((h >> 10) & 0x1f);
    let frac = u32::from(h & 0x3ff);
    let bits = match (exp, frac) {
        (0, 0) => sign,
        (0, f) => {
            // Subnormal: f * 2^-24.
            let v = f as f32 * (-24f32).exp2();
            return if sign != 0 { -v } else { v };
        }
        (0x1f, f) => sign | 0x7f80_0000 | (f << 13),
        (e, f) => sign | ((e + 127 - 15) << 23) | (f << 13),
    };
    f32::from_bits(bits)
}

#[cfg(test)]
mod tests {
    use super::half_to_f32;

    #[test]
    fn halves_widen_exactly() {
        assert_eq!(half_to_f32(0x3c00), 1.0);
        assert_eq!(half_to_f32(0xc000), -2.0);
        assert_eq!(half_to_f32(0x7bff), 65504.0);
        assert_eq!(half_to_f32(0x0001), 2f32.powi(-24));
        assert_eq!(half_to_f32(0x8001), -(2f32.powi(-24)));
        assert!(half_to_f32(0x7e00).is_nan());
        assert_eq!(half_to_f32(0x7c00), f32::INFINITY);
    }
}
