// Linked into every executable of a FLAM_SANITIZE build (cmake/FlamSanitizers.cmake): the default
// options of the sanitizer runtimes, so that tests and the processes they start need no
// environment. Both silence findings inside third-party libraries only.
extern "C" {

// Fast DDS 2.9 deletes its RTPS endpoints through a base-class sized delete
// (new-delete-type-mismatch in ~RTPSReader); not instrumented and not ours.
const char* __asan_default_options() { return "new_delete_type_mismatch=0"; }

// libtorch 1.13's CPUGeneratorImpl::get_state clones the generator into a pointer it never frees
// (2,632 bytes per checkpoint).
const char* __lsan_default_suppressions() { return "leak:libtorch_cpu.so\n"; }

}  // extern "C"
