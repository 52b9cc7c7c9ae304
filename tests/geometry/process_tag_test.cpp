#include "geometry/process_tag.h"

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

namespace meshinv {

TEST_CASE("process_tag: host and pid; only a dead process of this host counts as dead") {
  const std::string tag = process_tag();
  const std::string host = tag.substr(0, tag.rfind('-'));
  CHECK(tag == host + "-" + std::to_string(::getpid()));
  CHECK(tag.find('/') == std::string::npos);
  CHECK_FALSE(is_dead_local_process(tag));  // this process
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  CHECK(is_dead_local_process(host + "-" + std::to_string(child)));
  CHECK_FALSE(is_dead_local_process("another-node-" + std::to_string(child)));
  for (const char* malformed : {"", "-", "host-", "host-12x", "12", "host-99999999999"}) {
    CHECK_FALSE(is_dead_local_process(malformed));
  }
  CHECK(tag_after(".out.reconstruct-partial-" + tag, ".reconstruct-partial-") == tag);
  CHECK(tag_after("out", ".reconstruct-partial-").empty());
}

}  // namespace meshinv
