//! Rotation representations shared by features and kinematics: the official 6D form (first two
//! matrix columns), Gram-Schmidt back to a matrix, and quaternion helpers.
