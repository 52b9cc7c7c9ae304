# meshinv::geometry — template sphere, symmetry, map sampling, camera, image and mesh I/O.
add_library(meshinv_geometry STATIC
  atomic_output.cpp
  camera.cpp
  camera_json.cpp
  contact_sheet.cpp
  csv.cpp
  embree_scene.cpp
  half_map.cpp
  half_mesh_map_decoder.cpp
  image_io.cpp
  local_frames.cpp
  map_sampling.cpp
  mesh_arrays.cpp
  mesh_from_arrays.cpp
  mesh_io.cpp
  mesh_map_decoder.cpp
  mirror_fold.cpp
  mesh_texture_path.cpp
  npy.cpp
  obj_scan.cpp
  output_folder.cpp
  process_tag.cpp
  ply_io.cpp
  surface_visibility.cpp
  symmetry.cpp
  template_sphere.cpp
  texture_image.cpp
  texture_projection.cpp
  unit_ball_fit.cpp
  user_paths.cpp
  uv_atlas.cpp
  uv_checker.cpp
)
add_library(meshinv::geometry ALIAS meshinv_geometry)
set_target_properties(meshinv_geometry PROPERTIES EXPORT_NAME geometry)
meshinv_target_warnings(meshinv_geometry)
target_include_directories(meshinv_geometry PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  # Consumers include <meshinv/geometry/x.h>; our headers include each other as "geometry/x.h".
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshinv>)
if(MESHINV_NATIVE)
  target_compile_options(meshinv_geometry PUBLIC -march=native)
endif()
if(MESHINV_SANITIZE)
  target_compile_options(meshinv_geometry PUBLIC
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(meshinv_geometry PUBLIC -fsanitize=address,undefined)
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(embree 3 REQUIRED)
target_link_libraries(meshinv_geometry
  PUBLIC OpenMeshCore Eigen3::Eigen
  # Header-only and used only inside camera_json.cpp: not a dependency of the installed package.
  # Embree handles stay inside embree_scene/surface_visibility (forward-declared in the header).
  PRIVATE embree OpenImageIO::OpenImageIO $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

install(TARGETS meshinv_geometry EXPORT meshinvTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
file(GLOB geometry_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
install(FILES ${geometry_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/geometry)

add_subdirectory(assets)
add_subdirectory(postprocess)
add_subdirectory(metrics)
