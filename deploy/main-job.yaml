# The main job: the run file `deploy/flam run` (and `up`) use when no --config is given. One learner,
# one reward service and 2 actors on h1-stand-v0 with the learner's default small model, on the CPU,
# sized so that a 2-core machine without a GPU finishes in about 11 minutes, training and the final
# evaluation of `deploy/flam run` included (measured: 10.6 and 11.6 min on a 2-core machine with one
# other training job), and that the learned policy acts for most of the run (log.csv:
# policy_version > 1 from the first episode after the seed burst on). What it shows at the end
# (learned weights against random actions, 10 episodes each) is in README §3: at this budget one of
# two seeds beat random actions clearly, the other did not.
#
# Two settings deviate from what a real run gets by default (a run file without them):
#  - learner.seed_steps 1000 instead of the reference's max(1000, 5 x episode length) = 5000 for
#    h1-stand: 1000 random-action steps, then a burst of 1000 updates (the reference rule would
#    spend two thirds of the budget on the seed phase);
#  - actor.max_steps_per_s 8 instead of 100: the two actors together step at 16 env steps/s, below
#    what one learner thread consumes at 1 update per env step (11-25 updates/s measured). Faster
#    actors are held back by back-pressure anyway, but only after every DDS history and queue
#    between them and the learner is full (hundreds of segments per actor), so the learner would
#    then train on data acted by weights minutes old; paced, the data it ingests are seconds old.
# Everything else is the processes' defaults (print them with
# `build/bin/flam-learner --config deploy/main-job.yaml --print-config`, likewise flam-actor and
# flam-reward).
run:
  task: h1-stand-v0
  seed: 1
actor:
  max_steps_per_s: 8
learner:
  steps: 8000       # env steps to ingest, then the final checkpoint, log.csv and learning curve
  seed_steps: 1000
