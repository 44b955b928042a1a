//! Coordinate conventions: converts poses between a session's declared world (OpenXR, Unity,
//! native z-up) and the model's AMASS z-up world, and back for outputs.
