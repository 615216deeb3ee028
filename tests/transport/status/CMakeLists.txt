# Tests of the status publisher (transport/status/): loopback, one partition per test.
flam_test(transport_status_tests
  SOURCES
    status_publisher_test.cc
  DEPS flam_status flam_transport_test_support
  LABELS dds
  TIMEOUT 300)
