flam_test(common_tests
  SOURCES bounded_queue_test.cc checksum_test.cc config_test.cc csv_test.cc metrics_test.cc plot_test.cc run_config_test.cc seed_test.cc
          segment_file_test.cc shutdown_test.cc statistics_test.cc
  DEPS flam_common PNG::PNG nlohmann_json::nlohmann_json
  LABELS unit)
