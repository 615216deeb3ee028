# flam-bench-learning's h1-walk anchor: plain TD-MPC2 on the H1 without hands for 100k env steps,
# against Humanoid-Bench's logged runs of TD-MPC2 without hands. Sized for about 1 hour per seed
# on one core: the 1M preset with encoder/MLP width 128 and latent 64 (as cpu.yaml), batch 128,
# MPPI with half the reference's samples (256 of 512) and 4 of its 6 iterations; the reference's
# seed phase (5 episodes of 1000 steps), 100k env steps, 3 evaluation episodes every --eval-freq
# steps and at the end.
learner:
  model_size: "1"
  enc_dim: 128
  mlp_dim: 128
  latent_dim: 64
  batch_size: 128
  mpc: true
  num_samples: 256
  iterations: 4
  steps: 100000
  seed_steps: 5000
  eval_episodes: 3
  threads: 1
  blas_threads: 1
  # A checkpoint every 20k steps with its replay buffer (~40 MB): an interrupted run resumes
  # exactly.
  save_buffer: true
  checkpoint_freq: 20000
  progress_interval: 120
