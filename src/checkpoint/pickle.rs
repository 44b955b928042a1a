//! A restricted unpickler: the opcodes and the handful of globals a PyTorch `state_dict` uses,
//! decoded into plain values. Nothing is ever called or imported: a global is only a name, and
//! one that a state_dict does not use (`os.system`, `builtins.eval`, ...) refuses the file.

use std::collections::HashMap;

/// A tensor's element type, from the storage class its persistent id names.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StorageType {
    Float,
    Double,
    Half,
    BFloat16,
    /// Any other storage a checkpoint may carry beside the weights (step counters, masks): read
    /// as raw bytes, never converted; a weight of this type is refused by name.
    Other(&'static str),
}

impl StorageType {
    /// Bytes per element.
    pub fn size(self) -> usize {
        match self {
            StorageType::Float => 4,
            StorageType::Double => 8,
            StorageType::Half | StorageType::BFloat16 => 2,
            StorageType::Other(name) => match name {
                "LongStorage" => 8,
                "IntStorage" => 4,
                "ShortStorage" => 2,
                _ => 1, // Byte, Char, Bool
            },
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            StorageType::Float => "FloatStorage",
            StorageType::Double => "DoubleStorage",
            StorageType::Half => "HalfStorage",
            StorageType::BFloat16 => "BFloat16Storage",
            StorageType::Other(name) => name,
        }
    }

    fn from_class(name: &str) -> Option<StorageType> {
        Some(match name {
            "FloatStorage" => StorageType::Float,
            "DoubleStorage" => StorageType::Double,
            "HalfStorage" => StorageType::Half,
            "BFloat16Storage" => StorageType::BFloat16,
            "LongStorage" => StorageType::Other("LongStorage"),
            "IntStorage" => StorageType::Other("IntStorage"),
            "ShortStorage" => StorageType::Other("ShortStorage"),
            "CharStorage" => StorageType::Other("CharStorage"),
            "ByteStorage" => StorageType::Other("ByteStorage"),
            "BoolStorage" => StorageType::Other("BoolStorage"),
            _ => return None,
        })
    }
}

/// The only globals the reader accepts: what `torch.save(model.state_dict())` writes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Global {
    /// `collections.OrderedDict`: the state_dict itself and every tensor's (empty) hooks.
    OrderedDict,
    /// `torch._utils._rebuild_tensor_v2(storage, offset, size, stride, requires_grad, hooks[, metadata])`.
    RebuildTensorV2,
    /// `torch._utils._rebuild_parameter(tensor, requires_grad, hooks)`: an `nn.Parameter`.
    RebuildParameter,
    /// `torch.FloatStorage` and its siblings: named only inside a persistent id.
    Storage(StorageType),
}

impl Global {
    fn resolve(module: &str, name: &str) -> Option<Global> {
        match (module, name) {
            ("collections", "OrderedDict") => Some(Global::OrderedDict),
            ("torch._utils", "_rebuild_tensor_v2") => Some(Global::RebuildTensorV2),
            ("torch._utils", "_rebuild_parameter") => Some(Global::RebuildParameter),
            ("torch", storage) => StorageType::from_class(storage).map(Global::Storage),
            _ => None,
        }
    }
}

/// A tensor as the pickle describes it: a view into a storage record of the archive.
#[derive(Debug, Clone, PartialEq)]
pub struct TensorRef {
    pub storage: StorageRef,
    pub offset: usize,
    pub shape: Vec<usize>,
    pub stride: Vec<usize>,
}

/// A persistent id `('storage', torch.FloatStorage, key, location, numel)`: the archive's
/// `data/<key>` record.
#[derive(Debug, Clone, PartialEq)]
pub struct StorageRef {
    pub dtype: StorageType,
    pub key: String,
    pub numel: usize,
}

/// What the reader builds. Dicts keep their insertion order (a state_dict's order).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    None,
    Bool(bool),
    Int(i64),
    Float(f64),
    Str(String),
    Bytes(Vec<u8>),
    Tuple(Vec<Value>),
    List(Vec<Value>),
    Dict(Vec<(Value, Value)>),
    Global(Global),
    Storage(StorageRef),
    Tensor(TensorRef),
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::None => "None",
            Value::Bool(_) => "bool",
            Value::Int(_) => "int",
            Value::Float(_) => "float",
            Value::Str(_) => "str",
            Value::Bytes(_) => "bytes",
            Value::Tuple(_) => "tuple",
            Value::List(_) => "list",
            Value::Dict(_) => "dict",
            Value::Global(_) => "global",
            Value::Storage(_) => "storage",
            Value::Tensor(_) => "tensor",
        }
    }
}

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum PickleError {
    #[error("refuses global {0}: the restricted reader accepts only what a state_dict uses (collections.OrderedDict, torch._utils._rebuild_tensor_v2, torch._utils._rebuild_parameter, torch.*Storage)")]
    Global(String),
    #[error("refuses opcode 0x{0:02x} at byte {1}: not one a state_dict uses")]
    Opcode(u8, usize),
    #[error("ends inside an opcode at byte {0}")]
    Truncated(usize),
    #[error("is malformed at byte {at}: {problem}")]
    Malformed { at: usize, problem: String },
}

/// Nesting and memo bounds: a state_dict is two or three levels deep and memoises a few
/// entries per tensor; the bounds only stop a crafted file from making the reader hold more.
const MAX_STACK: usize = 1 << 20;
const MAX_MEMO: usize = 1 << 22;

/// Decodes one pickle (protocol 2 to 5) into a `Value`, calling nothing.
pub fn read(data: &[u8]) -> Result<Value, PickleError> {
    Reader {
        data,
        pos: 0,
        stack: Vec::new(),
        marks: Vec::new(),
        memo: HashMap::new(),
    }
    .run()
}

struct Reader<'a> {
    data: &'a [u8],
    pos: usize,
    stack: Vec<Value>,
    /// Stack lengths at each MARK.
    marks: Vec<usize>,
    memo: HashMap<u32, Value>,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], PickleError> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.data.len())
            .ok_or(PickleError::Truncated(self.pos))?;
        let bytes = &self.data[self.pos..end];
        self.pos = end;
        Ok(bytes)
    }

    fn u8(&mut self) -> Result<u8, PickleError> {
        Ok(self.take(1)?[0])
    }

    fn u16(&mut self) -> Result<u16, PickleError> {
        Ok(u16::from_le_bytes(self.take(2)?.try_into().unwrap()))
    }

    fn u32(&mut self) -> Result<u32, PickleError> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }

    fn u64(&mut self) -> Result<u64, PickleError> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }

    fn line(&mut self) -> Result<String, PickleError> {
        let rest = &self.data[self.pos..];
        let end = rest
            .iter()
            .position(|&b| b == b'\n')
            .ok_or(PickleError::Truncated(self.pos))?;
        let text = std::str::from_utf8(&rest[..end])
            .map_err(|_| self.bad("a global's name is not UTF-8"))?
            .to_owned();
        self.pos += end + 1;
        Ok(text)
    }

    fn text(&mut self, n: usize) -> Result<String, PickleError> {
        let at = self.pos;
        let bytes = self.take(n)?;
        String::from_utf8(bytes.to_vec()).map_err(|_| PickleError::Malformed {
            at,
            problem: "a string is not UTF-8".into(),
        })
    }

    fn bad(&self, problem: impl Into<String>) -> PickleError {
        PickleError::Malformed {
            at: self.pos,
            problem: problem.into(),
        }
    }

    fn push(&mut self, value: Value) -> Result<(), PickleError> {
        if self.stack.len() >= MAX_STACK {
            return Err(self.bad("the stack is deeper than any state_dict needs"));
        }
        self.stack.push(value);
        Ok(())
    }

    fn pop(&mut self) -> Result<Value, PickleError> {
        if self.marks.last().is_some_and(|&m| m >= self.stack.len()) {
            return Err(self.bad("pops past a mark"));
        }
        self.stack
            .pop()
            .ok_or_else(|| self.bad("pops an empty stack"))
    }

    fn top(&mut self) -> Result<&mut Value, PickleError> {
        let at = self.pos;
        self.stack.last_mut().ok_or(PickleError::Malformed {
            at,
            problem: "the stack is empty".into(),
        })
    }

    /// Everything above the last mark, the mark removed.
    fn pop_mark(&mut self) -> Result<Vec<Value>, PickleError> {
        let mark = self.marks.pop().ok_or_else(|| self.bad("no mark"))?;
        if mark > self.stack.len() {
            return Err(self.bad("a mark above the stack"));
        }
        Ok(self.stack.split_off(mark))
    }

    fn memoize(&mut self, key: u32) -> Result<(), PickleError> {
        if self.memo.len() >= MAX_MEMO {
            return Err(self.bad("the memo is larger than any state_dict needs"));
        }
        let value = self.top()?.clone();
        self.memo.insert(key, value);
        Ok(())
    }

    fn recall(&mut self, key: u32) -> Result<(), PickleError> {
        let value = self
            .memo
            .get(&key)
            .ok_or_else(|| self.bad(format!("memo entry {key} was never stored")))?;
        // The memo holds copies taken when the value was stored; a dict or list filled later
        // would come back empty, so a second reference to one is refused (a state_dict has
        // none: only names, globals and tuples are shared).
        if matches!(value, Value::Dict(_) | Value::List(_)) {
            return Err(self.bad(format!(
                "refers to memoised {} {key} a second time, which a state_dict never does",
                value.kind()
            )));
        }
        let value = value.clone();
        self.push(value)
    }

    fn global(&mut self, module: &str, name: &str) -> Result<(), PickleError> {
        let global = Global::resolve(module, name)
            .ok_or_else(|| PickleError::Global(format!("{module}.{name}")))?;
        self.push(Value::Global(global))
    }

    fn set_items(&mut self, items: Vec<Value>) -> Result<(), PickleError> {
        if !items.len().is_multiple_of(2) {
            return Err(self.bad("SETITEMS with an odd number of values"));
        }
        let at = self.pos;
        let Value::Dict(dict) = self.top()? else {
            return Err(PickleError::Malformed {
                at,
                problem: "sets items on something that is not a dict".into(),
            });
        };
        let mut items = items.into_iter();
        while let (Some(k), Some(v)) = (items.next(), items.next()) {
            // Python keeps the first position and the last value of a repeated key.
            match dict.iter_mut().find(|(old, _)| *old == k) {
                Some(entry) => entry.1 = v,
                None => dict.push((k, v)),
            }
        }
        Ok(())
    }

    fn append(&mut self, items: Vec<Value>) -> Result<(), PickleError> {
        let at = self.pos;
        match self.top()? {
            Value::List(list) => {
                list.extend(items);
                Ok(())
            }
            _ => Err(PickleError::Malformed {
                at,
                problem: "appends to something that is not a list".into(),
            }),
        }
    }

    fn reduce(&mut self, callable: Value, args: Value) -> Result<Value, PickleError> {
        let Value::Global(global) = callable else {
            return Err(self.bad(format!("calls a {}", callable.kind())));
        };
        let Value::Tuple(args) = args else {
            return Err(self.bad("REDUCE arguments are not a tuple"));
        };
        match global {
            Global::OrderedDict if args.is_empty() => Ok(Value::Dict(Vec::new())),
            Global::RebuildTensorV2 if (6..=7).contains(&args.len()) => self.tensor(args),
            Global::RebuildParameter if args.len() == 3 => match args.into_iter().next() {
                Some(tensor @ Value::Tensor(_)) => Ok(tensor),
                _ => Err(self.bad("_rebuild_parameter of something that is not a tensor")),
            },
            other => Err(self.bad(format!(
                "calls {other:?} with {} arguments, which a state_dict never does",
                args.len()
            ))),
        }
    }

    fn tensor(&self, args: Vec<Value>) -> Result<Value, PickleError> {
        let mut args = args.into_iter();
        let storage = match args.next() {
            Some(Value::Storage(s)) => s,
            _ => return Err(self.bad("a tensor without a storage")),
        };
        let offset = match args.next() {
            Some(Value::Int(o)) if o >= 0 => o as usize,
            _ => return Err(self.bad("a tensor's storage offset is not a count")),
        };
        let shape = self.sizes(args.next(), "size")?;
        let stride = self.sizes(args.next(), "stride")?;
        if shape.len() != stride.len() {
            return Err(self.bad("a tensor's size and stride differ in rank"));
        }
        Ok(Value::Tensor(TensorRef {
            storage,
            offset,
            shape,
            stride,
        }))
    }

    fn sizes(&self, value: Option<Value>, what: &str) -> Result<Vec<usize>, PickleError> {
        match value {
            Some(Value::Tuple(items)) => items
                .into_iter()
                .map(|v| match v {
                    Value::Int(n) if n >= 0 => Ok(n as usize),
                    _ => Err(self.bad(format!("a tensor's {what} holds a non-count"))),
                })
                .collect(),
            _ => Err(self.bad(format!("a tensor's {what} is not a tuple"))),
        }
    }

    fn persistent(&self, pid: Value) -> Result<Value, PickleError> {
        let bad =
            || self.bad("a persistent id that is not ('storage', type, key, location, numel)");
        let Value::Tuple(items) = pid else {
            return Err(bad());
        };
        match items.as_slice() {
            [Value::Str(tag), Value::Global(Global::Storage(dtype)), Value::Str(key), Value::Str(_location), Value::Int(numel)]
                if tag == "storage" && *numel >= 0 =>
            {
                Ok(Value::Storage(StorageRef {
                    dtype: *dtype,
                    key: key.clone(),
                    numel: *numel as usize,
                }))
            }
            _ => Err(bad()),
        }
    }

    fn run(mut self) -> Result<Value, PickleError> {
        loop {
            let at = self.pos;
            let op = self.u8()?;
            match op {
                0x80 => {
                    let proto = self.u8()?;
                    if !(2..=5).contains(&proto) {
                        return Err(self.bad(format!("pickle protocol {proto}")));
                    }
                }
                0x95 => {
                    self.u64()?; // FRAME: a length hint
                }
                b'.' => {
                    let value = self.pop()?;
                    return if self.stack.is_empty() {
                        Ok(value)
                    } else {
                        Err(self.bad("values left on the stack at STOP"))
                    };
                }
                b'(' => {
                    if self.marks.len() >= MAX_STACK {
                        return Err(self.bad("too many marks"));
                    }
                    self.marks.push(self.stack.len());
                }
                b'}' => self.push(Value::Dict(Vec::new()))?,
                b']' => self.push(Value::List(Vec::new()))?,
                b')' => self.push(Value::Tuple(Vec::new()))?,
                b't' => {
                    let items = self.pop_mark()?;
                    self.push(Value::Tuple(items))?;
                }
                0x85..=0x87 => {
                    let n = (op - 0x84) as usize;
                    let mut items = Vec::with_capacity(n);
                    for _ in 0..n {
                        items.push(self.pop()?);
                    }
                    items.reverse();
                    self.push(Value::Tuple(items))?;
                }
                b'a' => {
                    let item = self.pop()?;
                    self.append(vec![item])?;
                }
                b'e' => {
                    let items = self.pop_mark()?;
                    self.append(items)?;
                }
                b's' => {
                    let v = self.pop()?;
                    let k = self.pop()?;
                    self.set_items(vec![k, v])?;
                }
                b'u' => {
                    let items = self.pop_mark()?;
                    self.set_items(items)?;
                }
                b'q' => {
                    let key = u32::from(self.u8()?);
                    self.memoize(key)?;
                }
                b'r' => {
                    let key = self.u32()?;
                    self.memoize(key)?;
                }
                0x94 => {
                    let key = self.memo.len() as u32;
                    self.memoize(key)?;
                }
                b'h' => {
                    let key = u32::from(self.u8()?);
                    self.recall(key)?;
                }
                b'j' => {
                    let key = self.u32()?;
                    self.recall(key)?;
                }
                b'J' => {
                    let v = i32::from_le_bytes(self.take(4)?.try_into().unwrap());
                    self.push(Value::Int(v.into()))?;
                }
                b'K' => {
                    let v = self.u8()?;
                    self.push(Value::Int(v.into()))?;
                }
                b'M' => {
                    let v = self.u16()?;
                    self.push(Value::Int(v.into()))?;
                }
                0x8a => {
                    let n = self.u8()? as usize;
                    let bytes = self.take(n)?;
                    if n > 8 {
                        return Err(self.bad("an integer wider than 64 bits"));
                    }
                    // Little-endian two's complement, sign-extended from its top byte.
                    let fill = if bytes.last().is_some_and(|b| b & 0x80 != 0) {
                        0xff
                    } else {
                        0
                    };
                    let mut wide = [fill; 8];
                    wide[..n].copy_from_slice(bytes);
                    self.push(Value::Int(i64::from_le_bytes(wide)))?;
                }
                b'G' => {
                    let v = f64::from_be_bytes(self.take(8)?.try_into().unwrap());
                    self.push(Value::Float(v))?;
                }
                0x88 => self.push(Value::Bool(true))?,
                0x89 => self.push(Value::Bool(false))?,
                b'N' => self.push(Value::None)?,
                b'X' => {
                    let n = self.u32()? as usize;
                    let s = self.text(n)?;
                    self.push(Value::Str(s))?;
                }
                0x8c => {
                    let n = self.u8()? as usize;
                    let s = self.text(n)?;
                    self.push(Value::Str(s))?;
                }
                0x8d => {
                    let n = usize::try_from(self.u64()?).map_err(|_| self.bad("string length"))?;
                    let s = self.text(n)?;
                    self.push(Value::Str(s))?;
                }
                b'B' => {
                    let n = self.u32()? as usize;
                    let b = self.take(n)?.to_vec();
                    self.push(Value::Bytes(b))?;
                }
                b'C' => {
                    let n = self.u8()? as usize;
                    let b = self.take(n)?.to_vec();
                    self.push(Value::Bytes(b))?;
                }
                b'c' => {
                    let module = self.line()?;
                    let name = self.line()?;
                    self.global(&module, &name)?;
                }
                0x93 => {
                    let name = self.pop()?;
                    let module = self.pop()?;
                    match (module, name) {
                        (Value::Str(module), Value::Str(name)) => self.global(&module, &name)?,
                        _ => return Err(self.bad("STACK_GLOBAL of non-strings")),
                    }
                }
                b'R' => {
                    let args = self.pop()?;
                    let callable = self.pop()?;
                    let value = self.reduce(callable, args)?;
                    self.push(value)?;
                }
                b'Q' => {
                    let pid = self.pop()?;
                    let storage = self.persistent(pid)?;
                    self.push(storage)?;
                }
                b'b' => {
                    // BUILD sets an object's __dict__: a state_dict's `_metadata` (versions
                    // per module), which the weights do not need.
                    let _state = self.pop()?;
                    let target = self.top()?.kind();
                    if !matches!(target, "dict" | "tensor") {
                        return Err(self.bad(format!("BUILD on a {target}")));
                    }
                }
                b'0' => {
                    self.pop()?;
                }
                b'1' => {
                    self.pop_mark()?;
                }
                b'2' => {
                    let top = self.top()?.clone();
                    self.push(top)?;
                }
                _ => return Err(PickleError::Opcode(op, at)),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An OrderedDict with an int, a list (float, bool, None, negative LONG1) and a BUILD
    /// state, as protocol 2 writes it.
    #[test]
    fn reads_the_data_opcodes() {
        let mut p = vec![0x80, 2];
        p.extend_from_slice(b"ccollections\nOrderedDict\nq\x00)Rq\x01(");
        p.extend_from_slice(b"X\x01\x00\x00\x00aK\x01");
        p.extend_from_slice(
            b"X\x01\x00\x00\x00b]q\x02(G\x3f\xf8\x00\x00\x00\x00\x00\x00\x88N\x8a\x02\x00\xffe",
        );
        p.extend_from_slice(b"u}b.");
        let value = read(&p).unwrap();
        let Value::Dict(items) = value else {
            panic!("{value:?}")
        };
        assert_eq!(items[0], (Value::Str("a".into()), Value::Int(1)));
        assert_eq!(
            items[1].1,
            Value::List(vec![
                Value::Float(1.5),
                Value::Bool(true),
                Value::None,
                Value::Int(-256)
            ])
        );
    }

    #[test]
    fn refuses_code_execution() {
        // pickle.dumps of an object whose __reduce__ is (os.system, ('true',)), protocol 2.
        let evil = b"\x80\x02cposix\nsystem\nq\x00X\x04\x00\x00\x00trueq\x01\x85q\x02Rq\x03.";
        assert_eq!(
            read(evil).unwrap_err(),
            PickleError::Global("posix.system".into())
        );
        let evil4 = b"\x80\x04\x8c\x08builtins\x94\x8c\x04eval\x94\x93\x94.";
        assert_eq!(
            read(evil4).unwrap_err(),
            PickleError::Global("builtins.eval".into())
        );
        // INST, OBJ, NEWOBJ: object construction of any class.
        for op in [b'i', b'o', 0x81, 0x92] {
            let p = [0x80, 2, op];
            assert!(matches!(read(&p), Err(PickleError::Opcode(o, 2)) if o == op));
        }
        // An allowed global called the wrong way is refused too.
        let p = b"\x80\x02ccollections\nOrderedDict\nK\x01\x85R.";
        assert!(matches!(read(p), Err(PickleError::Malformed { .. })));
    }

    #[test]
    fn refuses_malformed_streams() {
        assert_eq!(
            read(b"\x80\x02X\x05\x00\x00\x00ab"),
            Err(PickleError::Truncated(7))
        );
        assert!(read(b"\x80\x02K\x01K\x02.").is_err(), "two values at STOP");
        assert!(read(b"\x80\x02h\x07.").is_err(), "recall of nothing");
        assert!(
            read(b"\x80\x02}q\x00h\x00.").is_err(),
            "second reference to a dict"
        );
        assert!(read(b"\x80\x02(t").is_err(), "no STOP");
        assert!(read(b"\x80\x09N.").is_err(), "unknown protocol");
    }

    #[test]
    fn stack_and_memo_are_bounded() {
        let mut deep = vec![0x80, 2];
        deep.extend(std::iter::repeat_n(b'N', MAX_STACK + 1));
        let err = read(&deep).unwrap_err().to_string();
        assert!(err.contains("stack is deeper"), "{err}");
        let mut wide = vec![0x80, 2, b'N'];
        wide.extend(std::iter::repeat_n(0x94, MAX_MEMO + 1));
        let err = read(&wide).unwrap_err().to_string();
        assert!(err.contains("memo is larger"), "{err}");
    }
}
