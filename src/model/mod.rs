//! The HMD-Poser network as the server runs it: a model directory (manifest + ONNX) loaded and
//! optimised once with tract, stepped for a batch of sessions with their carried LSTM state.
