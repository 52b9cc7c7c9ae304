// The `meshinv` command line: one binary, one subcommand per job.
#include <malloc.h>

#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include "geometry/cancellation.h"
#include "geometry/error.h"
#include "geometry/user_paths.h"
#include "tools/cancellation_signals.h"
#include "tools/commands.h"

namespace {

constexpr char kUsage[] =
    "usage: meshinv <command> [options]   (meshinv <command> --help for its options)\n"
    "commands:\n"
    "  template    write the ConvMesh template sphere with a UV checker texture\n"
    "  render      render a textured mesh from a camera, or the 12-view evaluation turntable\n"
    "  generate    sample a textured mesh from a generator model\n"
    "  reconstruct fit the generator to a photo and its mask: a textured mesh and a report\n"
    "  segment     a photo's object mask from the IS-Net segmenter (scripts/fetch-segmenter.sh)\n"
    "  postprocess weld, check (self-intersections, closed, oriented) and subdivide a mesh\n"
    "  dataset     dataset render: photos, masks and cameras of real 3D assets, with a manifest\n"
    "  pseudogt    pseudo-GT set of a rendered dataset: fitted mesh maps, partial textures\n"
    "  train       GAN pre-training of a generator on a pseudo-GT set (checkpoints, resume)\n"
    "  evaluate    score reconstructions of a dataset split against its 3D truth; sensitivity\n";

}  // namespace

int main(int argc, char** argv) {
  // Keep freed memory in the heap instead of returning it to the kernel: the generator's and
  // renderer's per-iteration buffers of a few MiB would otherwise be mmap'ed afresh and
  // page-faulted on every call (~15 µs per 4 KiB page on these VMs, build-notes §7;
  // docs/performance.md, "End-to-end inversion").
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  meshinv::cli::install_cancellation_signals();
  try {
    if (command == "template") return meshinv::cli::run_template_command(argc, argv);
    if (command == "render") return meshinv::cli::run_render_command(argc, argv);
    if (command == "generate") return meshinv::cli::run_generate_command(argc, argv);
    if (command == "postprocess") return meshinv::cli::run_postprocess_command(argc, argv);
    if (command == "reconstruct") return meshinv::cli::run_reconstruct_command(argc, argv);
    if (command == "segment") return meshinv::cli::run_segment_command(argc, argv);
    if (command == "dataset") return meshinv::cli::run_dataset_command(argc, argv);
    if (command == "pseudogt") return meshinv::cli::run_pseudogt_command(argc, argv);
    if (command == "train") return meshinv::cli::run_train_command(argc, argv);
    if (command == "evaluate") return meshinv::cli::run_evaluate_command(argc, argv);
    std::cerr << "meshinv: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const meshinv::Cancelled&) {
    std::cerr << "meshinv " << command << ": cancelled\n";
    return 128 + meshinv::cli::cancellation_signal();
  } catch (const meshinv::Error& error) {
    std::cerr << "meshinv " << command << ": error: " << meshinv::with_user_paths(error.what())
              << "\n";
    return 1;
  } catch (const std::filesystem::filesystem_error& error) {
    // A folder that cannot be made or read: the user's path, not a bug.
    std::cerr << "meshinv " << command << ": error: " << meshinv::filesystem_error_message(error)
              << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "meshinv " << command
              << ": error: out of memory (an input or an option asks for more than this machine "
                 "has)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "meshinv " << command << ": internal error: " << error.what() << "\n";
    return 3;
  }
}
