# FLAM_SANITIZE: every target with ASan + UBSan (any finding aborts). FLAM_FUZZ: the same with clang,
# plus coverage instrumentation for libFuzzer (the harnesses in tests/fuzz link -fsanitize=fuzzer).
# A fuzz build (README, "Fuzzing"):
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
#     -DFLAM_FUZZ=ON -DFLAM_WITH_SIM=OFF -DFLAM_WITH_TORCH=OFF -DFLAM_BUILD_TESTS=OFF \
#     -DFLAM_BUILD_BENCH=OFF
if(FLAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FLAM_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "
                        "(Debian packages clang-14 and libclang-rt-14-dev)")
  endif()
  set(FLAM_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(FLAM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
                      -g)
  add_link_options(-fsanitize=address,undefined)
  # The runtimes' default options, linked into every executable (flam_executable, flam_test).
  add_library(flam_sanitizer_options OBJECT ${CMAKE_CURRENT_LIST_DIR}/sanitizer_options.cc)
endif()

# flam_sanitizer_defaults(<target>): links the defaults into an executable of a sanitized build.
function(flam_sanitizer_defaults target)
  if(TARGET flam_sanitizer_options)
    target_link_libraries(${target} PRIVATE flam_sanitizer_options)
  endif()
endfunction()
