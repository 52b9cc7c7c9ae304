# meshinv_target_warnings(target): our own warning set, applied to our targets only, so that
# third-party headers (Eigen, OpenMesh, OIIO) do not drown out our warnings.
function(meshinv_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Wnon-virtual-dtor)
endfunction()
