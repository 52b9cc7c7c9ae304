#include "core/reconstruction/staging_folder.h"

#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "geometry/error.h"
#include "geometry/process_tag.h"
#include "tests/test_support.h"

namespace meshinv::reconstruction {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> entries(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// The tag of a process of this host that has exited (a forked child, reaped).
std::string dead_process_tag() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  const std::string ours = process_tag();
  return ours.substr(0, ours.rfind('-')) + "-" + std::to_string(child);
}

const FolderContents kContents = {{"mesh.obj", "z.npy", "report.json"}, "report.json"};

}  // namespace

TEST_CASE("StagingFolder: a new output folder appears with its files at commit, parents made") {
  test::ScratchFolder scratch;
  const fs::path output = fs::path(scratch.file("a")) / "b" / "out";
  {
    StagingFolder staging(output, kContents);
    write_text(staging.file("mesh.obj"), "mesh");
    write_text(staging.file("report.json"), "{}");
    CHECK_FALSE(fs::exists(output));  // nothing visible before the commit
    staging.commit();
  }
  CHECK(entries(output) == std::vector<std::string>{"mesh.obj", "report.json"});
  CHECK(entries(output.parent_path()) == std::vector<std::string>{"out"});  // no staging left
  CHECK(holds_finished_output(output, kContents));
}

TEST_CASE("StagingFolder: uncommitted, it leaves nothing, not even the parents it made") {
  test::ScratchFolder scratch;
  {
    StagingFolder staging(fs::path(scratch.file("n1")) / "n2" / "out", kContents);
    write_text(staging.file("mesh.obj"), "half");
  }
  CHECK(scratch.entries().empty());
}

TEST_CASE("StagingFolder: a commit replaces an earlier run whole; its stale files go") {
  test::ScratchFolder scratch;
  const fs::path output = scratch.file("out");
  fs::create_directory(output);
  write_text(output / "z.npy", "old z");
  write_text(output / "mesh.obj", "old mesh");
  write_text(output / "report.json", "old");
  StagingFolder staging(output, kContents);
  write_text(staging.file("mesh.obj"), "new mesh");
  write_text(staging.file("report.json"), "new");
  CHECK(read_text(output / "report.json") == "old");  // the earlier run stays until the commit
  staging.commit();
  CHECK(entries(output) == std::vector<std::string>{"mesh.obj", "report.json"});
  CHECK(read_text(output / "mesh.obj") == "new mesh");
  CHECK(entries(scratch.file("")) == std::vector<std::string>{"out"});
}

TEST_CASE("StagingFolder: a folder with the user's own files keeps them; only listed ones go") {
  test::ScratchFolder scratch;
  const fs::path output = scratch.file("mine");
  fs::create_directories(output / "photos");
  write_text(output / "notes.txt", "user");
  write_text(output / "z.npy", "old z");
  write_text(output / "report.json", "old");
  {
    StagingFolder staging(output, kContents);
    write_text(staging.file("mesh.obj"), "new mesh");
    write_text(staging.file("report.json"), "new");
    staging.commit();
  }
  CHECK(entries(output) ==
        std::vector<std::string>{"mesh.obj", "notes.txt", "photos", "report.json"});
  CHECK(read_text(output / "notes.txt") == "user");
  CHECK(read_text(output / "report.json") == "new");
}

TEST_CASE("StagingFolder: a folder in a file's place fails the commit before anything changed") {
  test::ScratchFolder scratch;
  const fs::path output = scratch.file("out");
  fs::create_directories(output / "overlay.png" / "sub");
  write_text(output / "overlay.png" / "sub" / "f", "x");
  write_text(output / "mesh.obj", "old mesh");
  write_text(output / "report.json", "old");
  {
    StagingFolder staging(output, kContents);
    write_text(staging.file("mesh.obj"), "new mesh");
    write_text(staging.file("overlay.png"), "new picture");
    write_text(staging.file("report.json"), "new");
    const std::string blocked = (output / "overlay.png").string();
    CHECK_THROWS_WITH_AS(staging.commit(), doctest::Contains(blocked.c_str()), Error);
  }
  CHECK(entries(output) == std::vector<std::string>{"mesh.obj", "overlay.png", "report.json"});
  CHECK(read_text(output / "mesh.obj") == "old mesh");
  CHECK(read_text(output / "report.json") == "old");
  CHECK(entries(scratch.file("")) == std::vector<std::string>{"out"});
}

TEST_CASE("StagingFolder: stale staging of dead local processes is swept, others are kept") {
  test::ScratchFolder scratch;
  const fs::path output = scratch.file("out");
  fs::create_directory(output);
  const std::string dead = dead_process_tag();
  const std::string live =
      process_tag().substr(0, process_tag().rfind('-')) + "-" + std::to_string(::getppid());
  const std::vector<fs::path> swept = {fs::path(scratch.file(".out.reconstruct-partial-" + dead)),
                                       fs::path(scratch.file(".r2.reconstruct-partial-" + dead)),
                                       output / (".reconstruct-partial-" + dead)};
  const std::vector<fs::path> kept = {
      fs::path(scratch.file(".out.reconstruct-partial-" + live)),
      fs::path(scratch.file(".out.reconstruct-partial-other-node.example-" +
                            dead.substr(dead.rfind('-') + 1)))};
  for (const fs::path& folder : swept) fs::create_directory(folder);
  for (const fs::path& folder : kept) fs::create_directory(folder);
  StagingFolder staging(output, kContents);
  for (const fs::path& folder : swept) CHECK_FALSE(fs::exists(folder));
  for (const fs::path& folder : kept) CHECK(fs::exists(folder));
}

TEST_CASE("StagingFolder: an earlier output a dead process had renamed aside goes back") {
  test::ScratchFolder scratch;
  const fs::path aside = scratch.file(".out.reconstruct-replaced-" + dead_process_tag());
  fs::create_directory(aside);
  write_text(aside / "report.json", "earlier");
  StagingFolder staging(scratch.file("out"), kContents);
  CHECK(read_text(fs::path(scratch.file("out")) / "report.json") == "earlier");
  CHECK_FALSE(fs::exists(aside));
}

TEST_CASE("StagingFolder: an output path through a file is refused, naming the output") {
  test::ScratchFolder scratch;
  write_text(scratch.file("afile"), "x");
  const fs::path output = fs::path(scratch.file("afile")) / "out";
  CHECK_THROWS_WITH_AS(StagingFolder(output, kContents), doctest::Contains(output.c_str()), Error);
  CHECK_THROWS_WITH_AS(StagingFolder(scratch.file("afile"), kContents),
                       doctest::Contains("afile: cannot create the output folder"), Error);
  CHECK(scratch.entries() == std::vector<std::string>{"afile"});
}

TEST_CASE("holds_finished_output: the done marker, and only a file") {
  test::ScratchFolder scratch;
  const fs::path folder = scratch.file("item");
  fs::create_directories(folder / "report.json");
  CHECK_FALSE(holds_finished_output(folder, kContents));
  CHECK_FALSE(holds_finished_output(scratch.file("none"), kContents));
  CHECK_FALSE(holds_finished_output(folder, FolderContents{}));
}

}  // namespace meshinv::reconstruction
