//! The official 135-value HMD-Poser input vector, built from consecutive 60 Hz ticks exactly
//! as the official prepare_data.py does, with per-scenario zero padding.
