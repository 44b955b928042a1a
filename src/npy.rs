//! Minimal `.npy` / `.npz` reading and writing of numeric arrays for fixtures, replay and body
//! model files. Any integer or float dtype reads into `f64`/`f32`/`i64`; Fortran order is
//! transposed to C order on read so callers only ever see row-major data.

use std::fs::File;
use std::io::{self, BufReader, Cursor, Read, Seek};
use std::path::{Path, PathBuf};

use npyz::{DType, NpyFile, Order, TypeChar, WriterBuilder};

/// A dense row-major array.
#[derive(Debug, Clone, PartialEq)]
pub struct NdArray<T> {
    pub shape: Vec<usize>,
    pub data: Vec<T>,
}

impl<T> NdArray<T> {
    pub fn new(shape: Vec<usize>, data: Vec<T>) -> Self {
        debug_assert_eq!(shape.iter().product::<usize>(), data.len());
        Self { shape, data }
    }

    /// Fails with a message naming `what` unless the shape equals `expected` (`None` = any size).
    pub fn expect_shape(&self, what: &str, expected: &[Option<usize>]) -> Result<(), NpyError> {
        let ok = self.shape.len() == expected.len()
            && self
                .shape
                .iter()
                .zip(expected)
                .all(|(s, e)| e.is_none_or(|e| e == *s));
        if ok {
            Ok(())
        } else {
            let want: Vec<String> = expected
                .iter()
                .map(|e| e.map_or("*".to_string(), |v| v.to_string()))
                .collect();
            Err(NpyError::Shape {
                what: what.to_string(),
                expected: format!("[{}]", want.join(", ")),
                actual: format!("{:?}", self.shape),
            })
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum NpyError {
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error("{path}: array `{name}` is missing")]
    Missing { path: PathBuf, name: String },
    #[error("{path}: array `{name}` has unsupported dtype {dtype}")]
    DType {
        path: PathBuf,
        name: String,
        dtype: String,
    },
    #[error("{what}: expected shape {expected}, found {actual}")]
    Shape {
        what: String,
        expected: String,
        actual: String,
    },
}

/// Element types an array can be read into.
pub trait Element: Copy {
    fn from_f64(v: f64) -> Self;
    fn from_i64(v: i64) -> Self;
}
impl Element for f64 {
    fn from_f64(v: f64) -> Self {
        v
    }
    fn from_i64(v: i64) -> Self {
        v as f64
    }
}
impl Element for f32 {
    fn from_f64(v: f64) -> Self {
        v as f32
    }
    fn from_i64(v: i64) -> Self {
        v as f32
    }
}
impl Element for i64 {
    fn from_f64(v: f64) -> Self {
        v as i64
    }
    fn from_i64(v: i64) -> Self {
        v
    }
}

fn decode<T: Element, R: Read>(npy: NpyFile<R>) -> Result<NdArray<T>, String> {
    let dtype = npy.dtype();
    let shape: Vec<usize> = npy.shape().iter().map(|&s| s as usize).collect();
    let fortran = npy.order() == Order::Fortran;
    let DType::Plain(ts) = &dtype else {
        return Err(dtype.descr());
    };
    let bytes = ts.num_bytes().unwrap_or(0);
    let err = |e: io::Error| e.to_string();
    let data: Vec<T> = match (ts.type_char(), bytes) {
        (TypeChar::Float, 4) => npy
            .into_vec::<f32>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_f64(v as f64))
            .collect(),
        (TypeChar::Float, 8) => npy
            .into_vec::<f64>()
            .map_err(err)?
            .into_iter()
            .map(T::from_f64)
            .collect(),
        (TypeChar::Int, 1) => npy
            .into_vec::<i8>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Int, 2) => npy
            .into_vec::<i16>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Int, 4) => npy
            .into_vec::<i32>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Int, 8) => npy
            .into_vec::<i64>()
            .map_err(err)?
            .into_iter()
            .map(T::from_i64)
            .collect(),
        (TypeChar::Uint, 1) => npy
            .into_vec::<u8>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Uint, 2) => npy
            .into_vec::<u16>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Uint, 4) => npy
            .into_vec::<u32>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Uint, 8) => npy
            .into_vec::<u64>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        (TypeChar::Bool, 1) => npy
            .into_vec::<bool>()
            .map_err(err)?
            .into_iter()
            .map(|v| T::from_i64(v as i64))
            .collect(),
        _ => return Err(dtype.descr()),
    };
    let data = if fortran && shape.len() > 1 {
        fortran_to_c(&shape, data)
    } else {
        data
    };
    Ok(NdArray::new(shape, data))
}

fn fortran_to_c<T: Copy>(shape: &[usize], data: Vec<T>) -> Vec<T> {
    let n = data.len();
    let mut out = Vec::with_capacity(n);
    let mut idx = vec![0usize; shape.len()];
    for _ in 0..n {
        // Fortran offset of the C-order multi-index `idx`.
        let mut off = 0;
        let mut stride = 1;
        for (i, &s) in shape.iter().enumerate() {
            off += idx[i] * stride;
            stride *= s;
        }
        out.push(data[off]);
        for d in (0..shape.len()).rev() {
            idx[d] += 1;
            if idx[d] < shape[d] {
                break;
            }
            idx[d] = 0;
        }
    }
    out
}

fn io_err(path: &Path) -> impl FnOnce(io::Error) -> NpyError + '_ {
    move |source| NpyError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Reads a whole `.npy` file.
pub fn read_npy<T: Element>(path: impl AsRef<Path>) -> Result<NdArray<T>, NpyError> {
    let path = path.as_ref();
    let file = File::open(path).map_err(io_err(path))?;
    let npy = NpyFile::new(BufReader::new(file)).map_err(io_err(path))?;
    decode(npy).map_err(|dtype| NpyError::DType {
        path: path.to_path_buf(),
        name: String::new(),
        dtype,
    })
}

/// Anything an archive can be read from: a file, or bytes already in memory.
trait ArchiveSource: Read + Seek + Send {}
impl<T: Read + Seek + Send> ArchiveSource for T {}

/// An opened `.npz` archive (stored or deflated members both work), from a file or from bytes
/// borrowed for `'a` (e.g. a body model embedded in the binary).
pub struct Npz<'a> {
    /// The file, or the label standing in for it in error messages.
    path: PathBuf,
    archive: zip::ZipArchive<Box<dyn ArchiveSource + 'a>>,
}

/// How an array's member of an `.npz` is named (numpy's convention: `name.npy`).
const MEMBER_SUFFIX: &str = ".npy";

fn member(name: &str) -> String {
    format!("{name}{MEMBER_SUFFIX}")
}

fn zip_err(path: &Path) -> impl Fn(zip::result::ZipError) -> NpyError + '_ {
    move |e| NpyError::Io {
        path: path.to_path_buf(),
        source: io::Error::other(e),
    }
}

impl Npz<'static> {
    pub fn open(path: impl AsRef<Path>) -> Result<Self, NpyError> {
        let path = path.as_ref().to_path_buf();
        let file = File::open(&path).map_err(io_err(&path))?;
        Self::from_source(path, Box::new(BufReader::new(file)))
    }
}

impl<'a> Npz<'a> {
    /// Reads an archive held in memory; `label` names it in errors as a path would.
    pub fn from_bytes(bytes: &'a [u8], label: impl Into<PathBuf>) -> Result<Self, NpyError> {
        Self::from_source(label.into(), Box::new(Cursor::new(bytes)))
    }

    fn from_source(path: PathBuf, source: Box<dyn ArchiveSource + 'a>) -> Result<Self, NpyError> {
        let archive = zip::ZipArchive::new(source).map_err(zip_err(&path))?;
        Ok(Self { path, archive })
    }

    /// The file, or the label given to `from_bytes`.
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn array_names(&self) -> impl Iterator<Item = &str> {
        self.archive
            .file_names()
            .filter_map(|n| n.strip_suffix(MEMBER_SUFFIX))
    }

    pub fn names(&self) -> Vec<String> {
        self.array_names().map(str::to_string).collect()
    }

    pub fn contains(&self, name: &str) -> bool {
        self.array_names().any(|n| n == name)
    }

    pub fn read<T: Element>(&mut self, name: &str) -> Result<NdArray<T>, NpyError> {
        let path = self.path.clone();
        let file = match self.archive.by_name(&member(name)) {
            Ok(file) => file,
            Err(zip::result::ZipError::FileNotFound) => {
                return Err(NpyError::Missing {
                    path,
                    name: name.to_string(),
                })
            }
            Err(e) => return Err(zip_err(&path)(e)),
        };
        let npy = NpyFile::new(file).map_err(io_err(&path))?;
        decode(npy).map_err(|dtype| NpyError::DType {
            path,
            name: name.to_string(),
            dtype,
        })
    }
}

/// Writes `data` (row-major, `shape`) as a little-endian `.npy` file.
pub fn write_npy<T: npyz::AutoSerialize + Copy>(
    path: impl AsRef<Path>,
    shape: &[usize],
    data: &[T],
) -> Result<(), NpyError> {
    let path = path.as_ref();
    let shape: Vec<u64> = shape.iter().map(|&s| s as u64).collect();
    let file = io::BufWriter::new(File::create(path).map_err(io_err(path))?);
    let mut w = npyz::WriteOptions::new()
        .default_dtype()
        .shape(&shape)
        .writer(file)
        .begin_nd()
        .map_err(io_err(path))?;
    w.extend(data.iter().copied()).map_err(io_err(path))?;
    w.finish().map_err(io_err(path))
}

/// Writes several named arrays into one uncompressed `.npz` (readable by `numpy.load`).
pub struct NpzOut {
    path: PathBuf,
    writer: zip::ZipWriter<io::BufWriter<File>>,
}

impl NpzOut {
    pub fn create(path: impl AsRef<Path>) -> Result<Self, NpyError> {
        let path = path.as_ref().to_path_buf();
        let file = io::BufWriter::new(File::create(&path).map_err(io_err(&path))?);
        let writer = zip::ZipWriter::new(file);
        Ok(Self { path, writer })
    }

    pub fn add<T: npyz::AutoSerialize + Copy>(
        &mut self,
        name: &str,
        shape: &[usize],
        data: &[T],
    ) -> Result<(), NpyError> {
        let shape: Vec<u64> = shape.iter().map(|&s| s as u64).collect();
        let path = self.path.clone();
        let opts =
            zip::write::FileOptions::default().compression_method(zip::CompressionMethod::Stored);
        self.writer
            .start_file(member(name), opts)
            .map_err(zip_err(&path))?;
        let mut w = npyz::WriteOptions::<T>::new()
            .default_dtype()
            .shape(&shape)
            .writer(&mut self.writer)
            .begin_nd()
            .map_err(io_err(&path))?;
        w.extend(data.iter().copied()).map_err(io_err(&path))?;
        w.finish().map_err(io_err(&path))
    }

    pub fn finish(mut self) -> Result<(), NpyError> {
        let path = self.path.clone();
        self.writer.finish().map(|_| ()).map_err(zip_err(&path))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn npy_and_npz_round_trip() {
        let dir = std::env::temp_dir().join(format!("hmdposer-npy-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let data: Vec<f32> = (0..24).map(|i| i as f32 * 0.5).collect();
        write_npy(dir.join("a.npy"), &[2, 3, 4], &data).unwrap();
        let back: NdArray<f32> = read_npy(dir.join("a.npy")).unwrap();
        assert_eq!(back.shape, vec![2, 3, 4]);
        assert_eq!(back.data, data);

        let mut out = NpzOut::create(dir.join("b.npz")).unwrap();
        out.add("x", &[2, 3, 4], &data).unwrap();
        out.add("k", &[3], &[1i64, -1, 7]).unwrap();
        out.finish().unwrap();
        let mut npz = Npz::open(dir.join("b.npz")).unwrap();
        assert!(npz.contains("x") && npz.contains("k"));
        let x: NdArray<f64> = npz.read("x").unwrap();
        assert_eq!(x.data[5], 2.5);
        let k: NdArray<i64> = npz.read("k").unwrap();
        assert_eq!(k.data, vec![1, -1, 7]);
        assert!(matches!(
            npz.read::<f32>("nope"),
            Err(NpyError::Missing { .. })
        ));
        assert!(x.expect_shape("x", &[Some(2), None, Some(4)]).is_ok());
        let bytes = std::fs::read(dir.join("b.npz")).unwrap();
        let mut in_memory = Npz::from_bytes(&bytes, "<bytes>").unwrap();
        assert_eq!(in_memory.read::<f32>("x").unwrap().data, data);
        assert!(Npz::from_bytes(&bytes[..bytes.len() / 2], "<half>")
            .err()
            .is_some_and(|e| e.to_string().starts_with("<half>: ")));
        assert!(x.expect_shape("x", &[Some(3), None, Some(4)]).is_err());
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn fortran_order_is_transposed() {
        // shape [2,3]: C order [[0,1,2],[3,4,5]] is stored column-major as 0,3,1,4,2,5.
        let c = fortran_to_c(&[2, 3], vec![0, 3, 1, 4, 2, 5]);
        assert_eq!(c, vec![0, 1, 2, 3, 4, 5]);
    }
}
