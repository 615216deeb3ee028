# flam_common: configuration, command line, logging, shutdown, data paths, atomic file writes, CSV,
# PNG plots and metrics. Every component depends on it.
flam_library(flam_common
  SOURCES
    atomic_file.cc
    cli.cc
    config.cc
    csv.cc
    checksum.cc
    segment_file.cc
    data_path.cc
    id_set.cc
    font.cc
    log.cc
    metrics.cc
    plot.cc
    shutdown.cc
  DEPS
    yaml-cpp spdlog::spdlog fmt::fmt CLI11::CLI11 Threads::Threads
  PRIVATE_DEPS
    PNG::PNG
)
target_compile_definitions(flam_common PRIVATE FLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
