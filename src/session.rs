//! One tracked user: resampler, feature history, LSTM state and last betas. `push(frame)` yields
//! ticks ready for the model; applying a model output is a pure function of the session.
