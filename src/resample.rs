//! Resampling on the device timeline: jittered 72/90/120 Hz samples in, exact 60 Hz model ticks
//! out (slerp rotations, lerp positions), gaps reset history, never extrapolating.
