//! Body models: the SMPL kinematic tree of the first 22 joints with rest joints linear in
//! shape, J(beta) = J0 + S beta, loaded from a user's SMPL-H `model.npz` or the open body file.
