//! Forward kinematics with glam: 6D local rotations -> rotation matrices -> global rotations ->
//! joint positions, shifted so the head joint sits at the measured head position.
