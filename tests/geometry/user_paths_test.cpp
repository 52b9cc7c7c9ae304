#include "geometry/user_paths.h"

#include <doctest/doctest.h>

namespace meshinv {

TEST_CASE("with_user_paths: staged names become the user's paths they stand for") {
  CHECK(with_user_paths("ro/.p-0.partial-vm-14288.png: cannot write the image (Could not open "
                        "file \"ro/..p-0.partial-vm-14288-0.partial-vm-14288.png\")") ==
        "ro/p.png: cannot write the image (Could not open file \"ro/p.png\")");
  CHECK(with_user_paths("out/.out.reconstruct-partial-node.lab_2-77/mesh.obj: cannot write") ==
        "out/out/mesh.obj: cannot write");
  CHECK(with_user_paths("a/.b.reconstruct-replaced-vm-9: x") == "a/b: x");
  CHECK(with_user_paths(".x.reconstruct-partial-vm-9/.mesh-2.partial-vm-9.obj: full") ==
        "x/mesh.obj: full");
  CHECK(with_user_paths("mine/.reconstruct-partial-vm-3/z.npy: cannot write") ==
        "mine/z.npy: cannot write");
  for (const char* plain : {"photo.png: no such file", "a-1.partial.png: x", "out/.hidden: y"}) {
    CHECK(with_user_paths(plain) == plain);
  }
}

}  // namespace meshinv
