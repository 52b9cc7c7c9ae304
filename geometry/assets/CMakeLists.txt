# meshinv::assets — real 3D assets as training data: import (assimp, kept inside asset_import.cpp),
# one texture atlas per asset, the canonical frame, the committed per-asset table. Not installed
# with the package: it serves the dataset tools, not library consumers.
find_package(assimp 5 REQUIRED)

add_library(meshinv_assets STATIC
  asset_import.cpp
  asset_table.cpp
  canonical_asset.cpp
  canonical_frame.cpp
  texture_atlas.cpp
)
add_library(meshinv::assets ALIAS meshinv_assets)
meshinv_target_warnings(meshinv_assets)
target_link_libraries(meshinv_assets PUBLIC meshinv::geometry PRIVATE assimp::assimp)
