# deploy/: the launcher (deploy/flam), DDS profiles, systemd units, and the monitor flam-top.
flam_library(flam_monitor
  SOURCES monitor/run_view.cc
  DEPS flam_msgs flam_common nlohmann_json::nlohmann_json)

flam_executable(flam-top
  SOURCES monitor/flam_top_main.cc
  DEPS flam_monitor flam_transport flam_common)

# flam-security reads certificates with OpenSSL's libcrypto (libssl-dev).
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
flam_executable(flam-security
  SOURCES security/flam_security_main.cc
  DEPS flam_transport flam_common OpenSSL::Crypto)
