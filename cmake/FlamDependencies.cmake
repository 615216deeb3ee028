# Finds every dependency; a missing one stops the configure step with the Debian package to install.
# All of them are installed by deploy/install-deps.sh.

macro(flam_require cmake_name debian_package)
  find_package(${cmake_name} ${ARGN} QUIET)
  if(NOT ${cmake_name}_FOUND)
    message(FATAL_ERROR
      "FLAM-DDS: ${cmake_name} was not found. Install the Debian package '${debian_package}' "
      "(or run deploy/install-deps.sh, which installs everything the build needs).")
  endif()
endmacro()

find_package(Threads REQUIRED)
flam_require(yaml-cpp libyaml-cpp-dev)
flam_require(spdlog libspdlog-dev)
flam_require(fmt libfmt-dev)
flam_require(CLI11 libcli11-dev)
flam_require(nlohmann_json nlohmann-json3-dev)
flam_require(PNG libpng-dev)
# The metrics endpoint (common/metrics.h) serves HTTP with cpp-httplib (Debian builds it as a
# library; its .pc file carries the feature macros the header must see).
find_package(PkgConfig REQUIRED)
if(FLAM_METRICS_HTTP)
  pkg_check_modules(FLAM_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
  if(NOT FLAM_HTTPLIB_FOUND)
    message(FATAL_ERROR "FLAM-DDS: cpp-httplib was not found. Install the Debian package "
                        "'libcpp-httplib-dev' (or run deploy/install-deps.sh), or configure with "
                        "-DFLAM_METRICS_HTTP=OFF to build without the metrics endpoint.")
  endif()
endif()

if(FLAM_WITH_DDS)
  flam_require(fastcdr libfastcdr-dev)
  flam_require(fastrtps libfastrtps-dev)
  flam_require(CycloneDDS cyclonedds-dev)
  find_program(FLAM_FASTDDSGEN fastddsgen)
  if(NOT FLAM_FASTDDSGEN)
    message(FATAL_ERROR "FLAM-DDS: fastddsgen was not found. Install the Debian package 'fastddsgen'.")
  endif()
  find_program(FLAM_IDLC idlc)
  if(NOT FLAM_IDLC)
    message(FATAL_ERROR "FLAM-DDS: idlc was not found. Install the Debian package 'cyclonedds-tools'.")
  endif()
endif()

if(FLAM_WITH_SIM OR FLAM_WITH_TORCH)
  # Eigen: the simulator's tools and the reward service's rotations. Every project target zeroes a
  # default-constructed Eigen matrix (reward_service/skeleton/rotation.h relies on it); one setting
  # for all, so no two translation units see different Eigen inline functions.
  flam_require(Eigen3 libeigen3-dev)
  add_compile_definitions(EIGEN_INITIALIZE_MATRICES_BY_ZERO)
endif()

if(FLAM_WITH_SIM)
  # tinyxml2 is what MuJoCo 2.2.2 itself parses MJCF with; the asset loader patches XML with it.
  flam_require(tinyxml2 libtinyxml2-dev CONFIG)
  # Debian's mujoco::mujoco target lists /usr/include/libqhull_r/ (absent unless libqhull-dev is
  # installed) as an include directory, which CMake rejects at generate time; link the library
  # through our own target instead.
  find_library(FLAM_MUJOCO_LIBRARY NAMES mujoco)
  find_path(FLAM_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
  if(NOT FLAM_MUJOCO_LIBRARY OR NOT FLAM_MUJOCO_INCLUDE_DIR)
    message(FATAL_ERROR "FLAM-DDS: MuJoCo was not found. Install the Debian package 'libmujoco-dev' "
                        "(or run deploy/install-deps.sh).")
  endif()
  # Rendering (render/): EGL headers (the library is opened at run time) and FFmpeg's libraries.
  find_path(FLAM_EGL_INCLUDE_DIR EGL/egl.h)
  if(NOT FLAM_EGL_INCLUDE_DIR)
    message(FATAL_ERROR "FLAM-DDS: EGL/egl.h was not found. Install the Debian package 'libegl-dev' "
                        "(or run deploy/install-deps.sh).")
  endif()
  pkg_check_modules(FLAM_LIBAV QUIET IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
  if(NOT FLAM_LIBAV_FOUND)
    message(FATAL_ERROR "FLAM-DDS: FFmpeg's libraries were not found. Install the Debian packages "
                        "'libavcodec-dev libavformat-dev libavutil-dev libswscale-dev' (or run "
                        "deploy/install-deps.sh).")
  endif()
  add_library(flam_mujoco INTERFACE)
  target_link_libraries(flam_mujoco INTERFACE ${FLAM_MUJOCO_LIBRARY})
  target_include_directories(flam_mujoco SYSTEM INTERFACE ${FLAM_MUJOCO_INCLUDE_DIR})
endif()

if(FLAM_WITH_TORCH)
  flam_require(Torch libtorch-dev)
  # Debian's libtorch calls sgemm_ through libblas.so.3. With the netlib reference BLAS an update is
  # 15-20x slower, so warn loudly when OpenBLAS is not the selected provider.
  if(EXISTS /usr/lib/x86_64-linux-gnu/libblas.so.3)
    get_filename_component(_flam_blas /usr/lib/x86_64-linux-gnu/libblas.so.3 REALPATH)
    if(NOT _flam_blas MATCHES "openblas")
      message(WARNING "FLAM-DDS: libblas.so.3 resolves to ${_flam_blas}, not OpenBLAS; libtorch will be "
                      "very slow. Install 'libopenblas0-openmp' (deploy/install-deps.sh does).")
    endif()
  endif()
endif()

if(FLAM_BUILD_TESTS)
  flam_require(GTest libgtest-dev)
endif()
