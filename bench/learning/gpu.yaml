# flam-bench-learning's GPU configuration (the `learner` section of flam-train-local's config): the
# reference's settings (5M model, full MPPI planning, batch 256, seed phase max(1000, 5 * episode
# length)) on CUDA. The step budget is given per run on the command line
# (bench/learning/gpu/run.sh), sized to the device time a machine is lent for.
learner:
  model_size: "5"
  mpc: true
  device: cuda
  threads: 0
  eval_episodes: 5
  save_buffer: false
  progress_interval: 30
