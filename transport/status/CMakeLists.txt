# flam_status: the ProcessStatus publisher every process runs.
flam_library(flam_status
  SOURCES
    status_publisher.cc
  DEPS
    flam_transport flam_common
)
