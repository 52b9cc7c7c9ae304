# plugin/: the MeshLab 2020.09 filter plugin (docs/meshlab-plugin.md).
#
# meshinv_plugin_facade (C++17, always built and unit-tested): plain-data calls over the product
# libraries. filter_meshinv (a MeshLab module, gnu++14 like Debian's MeshLab): the adapter, built
# when MESHINV_BUILD_PLUGIN is ON, or AUTO and MeshLab, its headers
# (scripts/fetch-meshlab-sdk.sh) and Qt 5 are found.
add_library(meshinv_plugin_facade STATIC meshinv_facade.cpp facade_mesh.cpp)
meshinv_target_warnings(meshinv_plugin_facade)
# PUBLIC: only the source root, for plugin/meshinv_facade.h. The product libraries are PRIVATE, so
# their compile options (-march=native, Eigen) stay out of the MeshLab translation unit.
target_include_directories(meshinv_plugin_facade PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(meshinv_plugin_facade PRIVATE meshinv::reconstruction)

set(MESHINV_BUILD_PLUGIN AUTO CACHE STRING
  "Build the MeshLab plugin: ON, OFF, or AUTO (when MeshLab and its headers are found)")
set_property(CACHE MESHINV_BUILD_PLUGIN PROPERTY STRINGS AUTO ON OFF)
set(MESHLAB_SDK_DIR ${PROJECT_SOURCE_DIR}/third_party/meshlab-sdk/hdr CACHE PATH
  "MeshLab 2020.09 headers (src/common, vcglib), from scripts/fetch-meshlab-sdk.sh")
set(MESHLAB_LIBRARY_DIR /usr/lib/x86_64-linux-gnu/meshlab CACHE PATH
  "Folder of Debian's libmeshlab-common.so (its plugins/ folder is where MeshLab loads plugins)")

# Why the plugin cannot be built here; empty when it can.
set(skip_reason "")
find_library(MESHLAB_COMMON_LIBRARY meshlab-common PATHS ${MESHLAB_LIBRARY_DIR} NO_DEFAULT_PATH)
if(MESHINV_BUILD_PLUGIN STREQUAL "OFF")
  set(skip_reason "MESHINV_BUILD_PLUGIN is OFF")
elseif(NOT MESHLAB_COMMON_LIBRARY)
  set(skip_reason "MeshLab not found (no libmeshlab-common.so in ${MESHLAB_LIBRARY_DIR}: apt-get install meshlab)")
elseif(NOT EXISTS ${MESHLAB_SDK_DIR}/src/common/interfaces.h OR NOT EXISTS ${MESHLAB_SDK_DIR}/vcglib/vcg)
  set(skip_reason "MeshLab headers not found in ${MESHLAB_SDK_DIR} (run scripts/fetch-meshlab-sdk.sh)")
elseif(MESHINV_SANITIZE)
  set(skip_reason "MESHINV_SANITIZE is ON (a sanitized module cannot load into MeshLab)")
else()
  find_package(Qt5 5.15 QUIET COMPONENTS Core Gui Widgets OpenGL Xml)
  find_package(GLEW QUIET)
  if(NOT Qt5_FOUND)
    set(skip_reason "Qt 5.15 development files not found (apt-get install qtbase5-dev libqt5opengl5-dev)")
  elseif(NOT GLEW_FOUND)
    set(skip_reason "GLEW not found (apt-get install libglew-dev)")
  endif()
endif()

if(skip_reason)
  if(MESHINV_BUILD_PLUGIN STREQUAL "ON")
    message(FATAL_ERROR "MESHINV_BUILD_PLUGIN is ON but the MeshLab plugin cannot be built: ${skip_reason}")
  endif()
  message(STATUS "MeshLab plugin: NOT built: ${skip_reason}")
  set(MESHINV_PLUGIN_SKIP_REASON ${skip_reason} PARENT_SCOPE)
  return()
endif()
message(STATUS "MeshLab plugin: built (headers ${MESHLAB_SDK_DIR}, library ${MESHLAB_COMMON_LIBRARY})")
set(MESHINV_PLUGIN_SKIP_REASON "" PARENT_SCOPE)

add_library(meshlab_common SHARED IMPORTED)
set_target_properties(meshlab_common PROPERTIES IMPORTED_LOCATION ${MESHLAB_COMMON_LIBRARY})

add_library(meshinv_meshlab_plugin MODULE filter_meshinv.cpp filter_meshinv.h)
# libfilter_meshinv.so, beside MeshLab's own libfilter_*.so.
set_target_properties(meshinv_meshlab_plugin PROPERTIES OUTPUT_NAME filter_meshinv
  CXX_STANDARD 14 CXX_EXTENSIONS ON AUTOMOC ON
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plugin_exports.map)
# SYSTEM: vcglib's own warnings are not ours.
target_include_directories(meshinv_meshlab_plugin SYSTEM PRIVATE
  ${MESHLAB_SDK_DIR}/src ${MESHLAB_SDK_DIR}/vcglib)
# MESHLAB_SCALAR=float: Debian's MeshLab layout of CMeshO (double links but crashes).
target_compile_definitions(meshinv_meshlab_plugin PRIVATE MESHLAB_SCALAR=float)
target_compile_options(meshinv_meshlab_plugin PRIVATE -Wall -Wextra)
target_link_libraries(meshinv_meshlab_plugin PRIVATE meshinv_plugin_facade meshlab_common
  Qt5::Widgets Qt5::OpenGL Qt5::Xml Eigen3::Eigen GLEW::GLEW)
target_link_options(meshinv_meshlab_plugin PRIVATE -Wl,--no-undefined
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/plugin_exports.map)

# MeshLab loads plugins only from its own folder, whatever the install prefix; a component of its
# own, so that installing meshinv elsewhere (a prefix, a package test) never writes there:
#   sudo cmake --install build --component meshlab_plugin
set(MESHINV_MESHLAB_PLUGIN_DIR ${MESHLAB_LIBRARY_DIR}/plugins CACHE PATH
  "Where `cmake --install --component meshlab_plugin` puts the plugin")
install(TARGETS meshinv_meshlab_plugin LIBRARY DESTINATION ${MESHINV_MESHLAB_PLUGIN_DIR}
  COMPONENT meshlab_plugin EXCLUDE_FROM_ALL)
