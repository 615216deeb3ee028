# flam-bench-transport: 150 KB segment throughput and 20 MB weights delivery per vendor pair, with
# Cyclone's ddsperf on the same sample size and configuration as the baseline (JSON on stdout).
flam_library(flam_bench_transport
  SOURCES transport_bench.cc
  DEPS flam_transport nlohmann_json::nlohmann_json
)
flam_executable(flam-bench-transport
  SOURCES bench_transport_main.cc
  DEPS flam_bench_transport CLI11::CLI11
)
# --security issues each child's identity with the launcher's script and flam-security.
target_compile_definitions(flam_bench_transport PRIVATE
  FLAM_PKI_SCRIPT="${PROJECT_SOURCE_DIR}/deploy/security/pki.sh")
add_dependencies(flam-bench-transport flam-security)
