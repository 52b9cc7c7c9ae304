#pragma once
// Which process wrote a temporary file or folder: `<host>-<pid>` in its name. On a shared
// filesystem the host keeps another node's live work apart from a dead local process's leftovers,
// which a later run may remove (the process died without unwinding: SIGKILL, libgomp's exit on a
// failed thread creation, a power cut).
#include <string>

namespace meshinv {

// This machine's name, its characters other than letters, digits, '.' and '_' as '_' so that it
// fits in one path component ("unknown-host" when it has none).
std::string host_name();

// `<host_name()>-<pid>` of this process.
std::string process_tag();

// Whether `tag` (as process_tag() writes it) names a process of this host that no longer exists
// (kill(pid, 0) fails with ESRCH). Another host's tag, a live process or a malformed tag: false.
bool is_dead_local_process(const std::string& tag);

// The tag at the end of `name` after `marker` (e.g. ".x.reconstruct-partial-" then the tag), or
// an empty string when `name` does not contain `marker`.
std::string tag_after(const std::string& name, const std::string& marker);

}  // namespace meshinv
