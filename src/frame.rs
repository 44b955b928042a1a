//! Raw device frames and their validation: `Frame` is what a client sends, `ValidFrame` is the
//! only type later stages accept.
