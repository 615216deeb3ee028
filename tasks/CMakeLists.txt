# flam_tasks: the task catalogue (tasks/catalogue.h), plain data every component reads: actors to
# build their envs, the reward service for Eq. 7's constants, the learner for its network sizes.
flam_library(flam_tasks SOURCES catalogue.cc)
