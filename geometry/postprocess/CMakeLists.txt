# meshinv::postprocess — editable-mesh post-processing: seam welding, checks (CGAL), subdivision
# with wedge UVs. CGAL stays inside this folder (STYLE.md: optional dependencies in their own
# folder), in as few translation units as possible: each costs ~60 s and ~2 GB to compile.
# Not installed with the package: CGAL's exact predicates link GMP/MPFR, which the exported
# meshinv package does not require of its consumers.
find_package(CGAL REQUIRED)

add_library(meshinv_postprocess STATIC
  mesh_checks.cpp
  postprocess.cpp
  postprocess_file.cpp
  postprocess_report_json.cpp
  postprocess_summary.cpp
  subdivide.cpp
  surface_mesh_conversion.cpp
  weld_seams.cpp
)
add_library(meshinv::postprocess ALIAS meshinv_postprocess)
meshinv_target_warnings(meshinv_postprocess)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(meshinv_postprocess
  PUBLIC meshinv::geometry CGAL::CGAL
  PRIVATE nlohmann_json::nlohmann_json)
