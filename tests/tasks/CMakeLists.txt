flam_test(tasks_tests SOURCES catalogue_test.cc DEPS flam_tasks LABELS unit)
