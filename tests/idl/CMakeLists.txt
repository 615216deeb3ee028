flam_test(idl_unit_tests
  SOURCES cdr_float_sequences_test.cc
  DEPS flam_msgs
  LABELS unit)
