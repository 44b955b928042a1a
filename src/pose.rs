//! Pose output for one model tick: local and global rotations, joints, betas, root position.
