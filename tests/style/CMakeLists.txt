# Style gates (.clang-format, .clang-tidy, namespaces that follow folders) as ctest tests, so
# .ci/run checks them.
add_test(NAME style.layout COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_style.sh layout ${PROJECT_SOURCE_DIR})
set_tests_properties(style.layout PROPERTIES LABELS style TIMEOUT 300)
find_program(FLAM_CLANG_FORMAT clang-format)
find_program(FLAM_CLANG_TIDY clang-tidy)
if(FLAM_CLANG_FORMAT)
  add_test(NAME style.clang_format
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_style.sh format ${PROJECT_SOURCE_DIR})
  set_tests_properties(style.clang_format PROPERTIES LABELS style TIMEOUT 300)
else()
  message(WARNING "clang-format not found: the format gate is not registered (deploy/install-deps.sh installs it)")
endif()
if(FLAM_CLANG_TIDY)
  add_test(NAME style.clang_tidy
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_style.sh tidy ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(style.clang_tidy PROPERTIES LABELS "style;slow" TIMEOUT 1800)
else()
  message(WARNING "clang-tidy not found: the tidy gate is not registered (deploy/install-deps.sh installs it)")
endif()
