//! The ONNX graph of a model directory: parsed and typed by tract once, then held against the
//! manifest (names, order, element type, ranks, fixed and symbolic dims) before anything runs.

use tract_onnx::prelude::*;

use crate::model::manifest::{shape_text, Dim, ModelDir, TensorSpec};
use crate::model::ModelError;

/// The typed, decluttered graph with its two symbolic axes still open.
pub(crate) struct SymbolicGraph {
    pub model: TypedModel,
    pub batch: Symbol,
    pub time: Symbol,
}

pub(crate) fn load(dir: &ModelDir) -> Result<SymbolicGraph, ModelError> {
    let path = dir.onnx_path();
    let onnx_error = |stage: &str, e: TractError| ModelError::Onnx {
        path: path.clone(),
        message: format!("{stage}: {e:#}"),
    };
    let bytes = dir.onnx_bytes()?;
    // value_info only restates shapes tract infers itself, and exporters emit entries tract
    // misreads (seen with the dynamo exporter), so it is ignored.
    let inference = tract_onnx::onnx()
        .with_ignore_value_info(true)
        .model_for_read(&mut std::io::Cursor::new(&bytes[..]))
        .map_err(|e| onnx_error("parsing", e))?;
    drop(bytes);

    let manifest = dir.manifest();
    let input_names = inference
        .input_outlets()
        .map_err(|e| onnx_error("reading inputs", e))?
        .iter()
        .map(|o| inference.node(o.node).name.clone())
        .collect::<Vec<_>>();
    let output_names = inference
        .output_outlets()
        .map_err(|e| onnx_error("reading outputs", e))?
        .iter()
        .map(|o| {
            inference
                .outlet_label(*o)
                .unwrap_or(inference.node(o.node).name.as_str())
                .to_string()
        })
        .collect::<Vec<_>>();
    check_names(dir, "inputs", &manifest.inputs, &input_names)?;
    check_names(dir, "outputs", &manifest.outputs, &output_names)?;

    let model = inference
        .into_typed()
        .and_then(|m| m.into_decluttered())
        .map_err(|e| onnx_error("typing", e))?;
    for (i, spec) in manifest.inputs.iter().enumerate() {
        let fact = model
            .input_fact(i)
            .map_err(|e| onnx_error("reading inputs", e))?;
        check_fact(dir, &format!("inputs[{i}]"), spec, fact)?;
    }
    for (i, spec) in manifest.outputs.iter().enumerate() {
        let fact = model
            .output_fact(i)
            .map_err(|e| onnx_error("reading outputs", e))?;
        check_fact(dir, &format!("outputs[{i}]"), spec, fact)?;
    }
    // check_fact has shown both symbols are present in the graph under these names.
    let batch = model.sym("batch");
    let time = model.sym("time");
    Ok(SymbolicGraph { model, batch, time })
}

fn check_names(
    dir: &ModelDir,
    list: &str,
    specs: &[TensorSpec],
    graph: &[String],
) -> Result<(), ModelError> {
    if specs.len() != graph.len() {
        return Err(dir.invalid(
            list,
            format!(
                "lists {} tensors but the graph has {} ({})",
                specs.len(),
                graph.len(),
                graph.join(", ")
            ),
        ));
    }
    for (i, (spec, name)) in specs.iter().zip(graph).enumerate() {
        if spec.name != *name {
            return Err(dir.invalid(
                format!("{list}[{i}].name"),
                format!(
                    "is \"{}\" but the graph's {list}[{i}] is \"{name}\"",
                    spec.name
                ),
            ));
        }
    }
    Ok(())
}

fn check_fact(
    dir: &ModelDir,
    field: &str,
    spec: &TensorSpec,
    fact: &TypedFact,
) -> Result<(), ModelError> {
    if fact.datum_type != f32::datum_type() {
        return Err(dir.invalid(
            field,
            format!(
                "(\"{}\") must be float32 but the graph says {:?}",
                spec.name, fact.datum_type
            ),
        ));
    }
    let dims: &[TDim] = &fact.shape;
    if dims.len() != spec.shape.len() {
        return Err(dir.invalid(
            format!("{field}.shape"),
            format!(
                "is {} but the graph says rank {} ({:?})",
                shape_text(&spec.shape),
                dims.len(),
                fact.shape
            ),
        ));
    }
    for (d, (want, have)) in spec.shape.iter().zip(dims).enumerate() {
        let agrees = match want {
            Dim::Fixed(n) => have.as_i64() == Some(*n as i64),
            Dim::Symbol(s) => matches!(have, TDim::Sym(sym) if sym.to_string() == *s),
        };
        if !agrees {
            return Err(dir.invalid(
                format!("{field}.shape[{d}]"),
                format!("is {want} but the graph says {have}"),
            ));
        }
    }
    Ok(())
}
