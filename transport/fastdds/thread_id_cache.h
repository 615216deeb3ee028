// Fast DDS 2.9 as Debian builds it keeps its lock-owner assertions, which ask the kernel for the
// calling thread's id (`syscall(SYS_gettid)`) about ten times per datagram a reader receives:
// ~30 system calls per segment, measured at a third of a Fast DDS reader's CPU on a virtual
// machine. The transport library defines `syscall` itself, so that the Fast DDS library binds to
// it: with the cache on, a thread's id is asked of the kernel once and then answered from memory;
// every other call goes on to the C library unchanged (docs/transport.md §1).
#pragma once

namespace flam::transport::fastdds {

// Turns the cache on or off for the whole process (transport.thread_id_cache; the first Fast DDS
// participant of a process sets it). Off, `syscall` passes every call through.
void SetThreadIdCache(bool enabled);

// Whether the Fast DDS library's calls reach this cache: the process's `syscall` is the one
// defined here, not the C library's.
bool ThreadIdCacheInterposed();

}  // namespace flam::transport::fastdds
