// Writes the tests' tiny pseudo-GT set (tests/support/tiny_pseudogt.h) for the CLI tests.
// Usage: make_tiny_pseudogt FOLDER TEXTURE_RESOLUTION [ITEMS]
#include <iostream>
#include <string>

#include "geometry/error.h"
#include "tests/support/tiny_pseudogt.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: make_tiny_pseudogt FOLDER TEXTURE_RESOLUTION [ITEMS]\n";
    return 2;
  }
  try {
    meshinv::test::TinyPseudoGtOptions options;
    options.texture_resolution = std::stoi(argv[2]);
    if (argc > 3) options.items = std::stoi(argv[3]);
    meshinv::test::write_tiny_pseudogt(argv[1], options);
  } catch (const std::exception& error) {
    std::cerr << "make_tiny_pseudogt: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
