# The tiny TD-MPC2 of the learning test (tests/learner/learning_test.cc reads this file) and of the
# cart-pole anchor runs, in flam-train-local's config (a run file's `learner` section): 57k
# parameters (2 encoder layers of 64, MLP 64, latent 32, 2 Q heads), batch 128, MPPI with 128
# samples, 16 elites, 8 policy trajectories and 4 iterations, the paper-era entropy term; everything
# else (lr, rho, coefficients, tau, horizon 3, temperature, seed phase max(1000, 5 * 500)) as the
# reference. About 60-80 env steps/s on one core.
learner:
  model_size: custom
  num_enc_layers: 2
  enc_dim: 64
  mlp_dim: 64
  latent_dim: 32
  num_q: 2
  batch_size: 128
  num_samples: 128
  num_elites: 16
  num_pi_trajs: 8
  iterations: 4
  entropy_version: paper
  eval_episodes: 10
  threads: 1
  blas_threads: 1
  save_buffer: false
  progress_interval: 60
