#include "geometry/process_tag.h"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <climits>

namespace meshinv {

std::string host_name() {
  char name[HOST_NAME_MAX + 1] = {};
  if (::gethostname(name, sizeof name - 1) != 0) return "unknown-host";
  std::string host(name);
  for (char& c : host) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_') c = '_';
  }
  return host.empty() ? "unknown-host" : host;
}

std::string process_tag() {
  // The host is read once: it names this process's files for its whole life.
  static const std::string host = host_name();
  return host + "-" + std::to_string(::getpid());
}

bool is_dead_local_process(const std::string& tag) {
  const size_t dash = tag.rfind('-');
  if (dash == std::string::npos || dash == 0 || dash + 1 == tag.size()) return false;
  const std::string pid_text = tag.substr(dash + 1);
  for (const char c : pid_text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  if (pid_text.size() > 9) return false;  // no such pid; also keeps stol in range
  const std::string ours = process_tag();
  if (tag.substr(0, dash) != ours.substr(0, ours.rfind('-'))) return false;
  const pid_t pid = pid_t(std::stol(pid_text));
  if (pid <= 0) return false;
  return ::kill(pid, 0) != 0 && errno == ESRCH;
}

std::string tag_after(const std::string& name, const std::string& marker) {
  const size_t at = name.find(marker);
  return at == std::string::npos ? std::string() : name.substr(at + marker.size());
}

}  // namespace meshinv
