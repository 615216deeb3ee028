// Linked into every executable of a FLAM_SANITIZE build (cmake/FlamSanitizers.cmake): the default
// options of the sanitizer runtimes, so that tests and the processes they start need no
// environment. Each silences findings inside third-party libraries only.
extern "C" {

// Fast DDS 2.9 deletes its RTPS endpoints through a base-class sized delete
// (new-delete-type-mismatch in ~RTPSReader); not instrumented and not ours.
const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }

// libtorch 1.13's CPUGeneratorImpl::get_state clones the generator into a pointer it never frees
// (2,632 bytes per checkpoint). Fast DDS 2.9's PKIDH::get_identity_handle leaks the identity it
// built when DDS-Security refuses a participant (27 KB of OpenSSL objects per refusal, seen in the
// secure refusal tests); its OpenSSL allocations are reported with stacks that end in libcrypto,
// so libcrypto is suppressed as a whole (the project's own OpenSSL use is flam-security's, which
// frees through RAII owners).
const char* __lsan_default_suppressions() {
  return "leak:libtorch_cpu.so\nleak:PKIDH\nleak:libcrypto.so\n";
}

}  // extern "C"
