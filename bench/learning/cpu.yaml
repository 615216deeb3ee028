# flam-bench-learning's CPU configuration (flam-train-local's config, a run file's `learner`
# section): both methods, every task and seed run exactly this. Sized so that 2 tasks x 3 seeds x 2
# methods finish in about 2 hours on a 2-core machine with --jobs 2 (one torch and one BLAS thread
# per run). Deviations from the reference's settings, all for CPU time: a small model (the 1M preset
# with encoder/MLP width 128 and latent 64: 2 encoder layers, 2 Q heads, 204,117 parameters for h1;
# about 25 ms per update on one core), batch 128, a budget of 20k env steps and a seed phase of 2000
# steps instead of max(1000, 5 * 1000). It acts with MPPI as the reference (about 18 env steps/s on
# one core; acting with the policy prior alone learned nothing in 20k steps on either task).
learner:
  model_size: "1"
  enc_dim: 128
  mlp_dim: 128
  latent_dim: 64
  batch_size: 128
  mpc: true
  steps: 20000
  seed_steps: 2000
  eval_episodes: 3
  threads: 1
  blas_threads: 1
  save_buffer: false
  progress_interval: 60
  # eval_freq comes from flam-bench-learning --eval-freq (default 2000), which puts the curves on
  # its multiples.
