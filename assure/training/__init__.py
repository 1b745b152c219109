"""Training: PPO and PPO-LSTM (truncated BPTT), the incremental curriculum, policy artifacts."""
