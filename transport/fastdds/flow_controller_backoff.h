// A reliable Fast DDS 2.9 writer in synchronous mode sends new samples from the writing thread and
// leaves repairs (samples a reader asked for again) to its participant's flow-controller thread.
// That thread takes the writer's lock with try_lock and, when the writer holds it (for the whole
// of every send), tries again at once: a busy loop for as long as the writer keeps writing,
// measured at 13% of a Fast DDS publisher's core (docs/transport.md §1). The transport library
// defines `pthread_create` and `pthread_mutex_trylock` itself, so that the Fast DDS and C++
// libraries bind to them: with the backoff on, a thread that runs a Fast DDS flow controller is
// recognised when it is created, made SCHED_BATCH (no preemption of the writer on wake-up, the
// same share of the CPU), and sleeps kRetryMicroseconds after each try_lock that finds its lock
// taken. Every other thread, and every other call, is passed to the C library unchanged.
#pragma once

#include <cstdint>

// The sanitizers' runtimes intercept pthread_create themselves (clang's with weak definitions in
// the executable, which these would replace): sanitizer builds leave both calls to them.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define FLAM_FLOW_CONTROLLER_BACKOFF_BUILT 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define FLAM_FLOW_CONTROLLER_BACKOFF_BUILT 0
#endif
#endif
#ifndef FLAM_FLOW_CONTROLLER_BACKOFF_BUILT
#define FLAM_FLOW_CONTROLLER_BACKOFF_BUILT 1
#endif

namespace flam::transport::fastdds {

// Whether this build defines the two functions (not in a sanitizer build).
inline constexpr bool kFlowControllerBackoffBuilt = FLAM_FLOW_CONTROLLER_BACKOFF_BUILT != 0;

// How long a flow-controller thread sleeps after finding a lock taken. A writer holds its lock
// for ~40 us per 150 KB segment; a repair then waits at most a few such sleeps.
inline constexpr int kFlowControllerRetryMicroseconds = 50;

// Turns the backoff on or off for the whole process (transport.flow_controller_backoff; the first
// Fast DDS participant of a process sets it, before it starts its threads). Threads created while
// it is off are not recognised later.
void SetFlowControllerBackoff(bool enabled);

// Whether the Fast DDS and C++ libraries' calls reach these definitions: the process's
// `pthread_create` and `pthread_mutex_trylock` are the ones defined here.
bool FlowControllerBackoffInterposed();

// Flow-controller threads recognised so far (counted when created: a thread marks itself when it
// starts to run, which may be later), and sleeps they took after a taken lock.
std::uint64_t FlowControllerThreadsRecognised();
std::uint64_t FlowControllerBackoffs();

namespace detail {
// Marks the calling thread as a flow-controller thread (what a recognised thread does first).
void MarkCurrentThreadAsFlowController();
// Sleeps the calling thread took after a taken lock.
std::uint64_t CurrentThreadBackoffs();
}  // namespace detail

}  // namespace flam::transport::fastdds
