# meshinv::metrics — geometric and image metrics of the evaluation (docs/evaluation.md): surface
# samples, point-to-surface distances (CGAL AABB tree), Chamfer-L2 / F-score, voxel 3D IoU (CGAL
# Side_of_triangle_mesh, or a ray-parity vote for open surfaces), masked PSNR and SSIM. CGAL is in two translation units only
# (surface_distance.cpp, voxel_iou.cpp). Not installed, like meshinv::postprocess (CGAL links
# GMP/MPFR).
find_package(CGAL REQUIRED)

add_library(meshinv_metrics STATIC
  image_checks.cpp
  masked_psnr.cpp
  masked_ssim.cpp
  parity_occupancy.cpp
  surface_chamfer.cpp
  surface_distance.cpp
  surface_samples.cpp
  voxel_iou.cpp
)
add_library(meshinv::metrics ALIAS meshinv_metrics)
meshinv_target_warnings(meshinv_metrics)
target_link_libraries(meshinv_metrics PUBLIC meshinv::geometry PRIVATE CGAL::CGAL)
