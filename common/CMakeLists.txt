# flam_common: configuration, command line, logging, shutdown, data paths, atomic file writes, CSV,
# checksums, statistics, a bounded queue, child processes, figures (drawn by plot_figure.py with
# matplotlib) and metrics. Every component depends on it.
flam_library(flam_common
  SOURCES
    atomic_file.cc
    cli.cc
    config.cc
    csv.cc
    checksum.cc
    child_process.cc
    segment_file.cc
    data_path.cc
    id_set.cc
    log.cc
    metrics.cc
    plot.cc
    shutdown.cc
  DEPS
    yaml-cpp spdlog::spdlog fmt::fmt CLI11::CLI11 Threads::Threads
  PRIVATE_DEPS
    nlohmann_json::nlohmann_json
)
if(FLAM_METRICS_HTTP)
  target_link_libraries(flam_common PRIVATE PkgConfig::FLAM_HTTPLIB)
  target_compile_definitions(flam_common PRIVATE FLAM_METRICS_HTTP=1)
endif()
target_compile_definitions(flam_common PRIVATE FLAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
