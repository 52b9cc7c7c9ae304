# meshinv::core — the method: renderer (and, with later issues, generator, losses, inversion).
find_package(OpenMP REQUIRED)

add_library(meshinv_core STATIC
  loss/chamfer_mask.cpp
  loss/chamfer_texture.cpp
  loss/chamfer_texture_feature.cpp
  loss/chamfer_texture_pixel.cpp
  loss/latent.cpp
  loss/loss_options.cpp
  loss/mask_points.cpp
  loss/nearest_match.cpp
  loss/point_sampling.cpp
  loss/random_subset.cpp
  loss/silhouette_baselines.cpp
  loss/smoothness.cpp
  loss/texture_l1.cpp
  render/renderer.cpp
  render/tile_bins.cpp
  render/turntable.cpp
)
add_library(meshinv::core ALIAS meshinv_core)
set_target_properties(meshinv_core PROPERTIES EXPORT_NAME core)
meshinv_target_warnings(meshinv_core)
target_link_libraries(meshinv_core PUBLIC meshinv::geometry PRIVATE OpenMP::OpenMP_CXX)

install(TARGETS meshinv_core EXPORT meshinvTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
file(GLOB render_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.h)
install(FILES ${render_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/render)
file(GLOB loss_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loss/*.h)
install(FILES ${loss_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/loss)
