// Fast DDS 2.9's UDP transport sets SO_SNDTIMEO on its socket before every datagram it sends, with
// a timeval whose microseconds field is far out of range (seen: 0 s and ~8.6e10 us). The kernel
// refuses every such call (EDOM: microseconds must be in [0, 1e6)), so the call changes nothing
// and costs a system call: three per 150 KB segment. The transport library defines `setsockopt`
// itself, so that the Fast DDS library binds to it: with the shortcut on, exactly that refused case
// (SOL_SOCKET, SO_SNDTIMEO or SO_RCVTIMEO, a timeval with microseconds out of range) fails with
// EDOM without entering the kernel; every other call goes on to the C library unchanged
// (docs/transport.md §1). The one difference from the kernel: for a descriptor that is not an open
// socket the kernel would answer EBADF or ENOTSOCK; the shortcut answers EDOM. Both fail and
// change nothing.
#pragma once

namespace flam::transport::fastdds {

// Turns the shortcut on or off for the whole process (transport.send_timeout_shortcut; the first
// Fast DDS participant of a process sets it). Off, `setsockopt` passes every call through.
void SetSendTimeoutShortcut(bool enabled);

// Whether the Fast DDS library's calls reach this shortcut: the process's `setsockopt` is the one
// defined here, not the C library's.
bool SendTimeoutShortcutInterposed();

}  // namespace flam::transport::fastdds
