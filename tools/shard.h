#pragma once
// `--shard i/N` of the batch commands: this process runs the items k with k mod N = i.
#include <string>
#include <utility>

namespace meshinv::cli {

// "i/N" with 0 ≤ i < N as (i, N). Throws meshinv::Error naming the option otherwise.
std::pair<int, int> parse_shard(const std::string& text);

}  // namespace meshinv::cli
