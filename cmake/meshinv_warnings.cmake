# meshinv_target_warnings(target): our own warning set, applied to our targets only, so that
# third-party headers (Eigen, OpenMesh, OIIO) do not drown out our warnings.
function(meshinv_target_warnings target)
  # -Wmaybe-uninitialized is off: with GCC 12 it fires only inside OpenMesh's VectorT (default
  # constructor leaves it uninitialised by design) and GCC's own AVX-512 headers under Eigen.
  # -Wpsabi is off: without AVX-512 (MESHINV_NATIVE=OFF) GCC warns that the renderer's 64-byte
  # lane vectors change the calling convention; they only pass between inline functions built
  # with one set of flags (the -march flag is a usage requirement of our targets).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor
    -Wno-maybe-uninitialized -Wno-psabi)
endfunction()
