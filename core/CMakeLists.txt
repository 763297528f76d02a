# stylevo_core: geometry, body, streamlines, designs, evolution, file formats. No GL, GLFW or ImGui.
# One static library per folder (stylevo_core_<folder>), each linking the folders it builds on;
# stylevo_core is the whole of it.
get_target_property(_om_inc OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)

function(stylevo_core_module name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  set(_target stylevo_core_${name})
  if(_src)
    add_library(${_target} STATIC ${_src})
    target_include_directories(${_target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_link_libraries(${_target} PUBLIC ${ARGN} PRIVATE stylevo_warnings)
  else()
    add_library(${_target} INTERFACE)
    target_include_directories(${_target} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_link_libraries(${_target} INTERFACE ${ARGN})
  endif()
endfunction()

add_library(stylevo_core_deps INTERFACE)
# Third-party headers are SYSTEM so that our warning flags do not apply to them.
target_include_directories(stylevo_core_deps SYSTEM INTERFACE ${_om_inc})
target_compile_definitions(stylevo_core_deps INTERFACE _USE_MATH_DEFINES STYLEVO_ASSET_DIR="${STYLEVO_ASSET_DIR}")
target_link_libraries(stylevo_core_deps INTERFACE
  Eigen3::Eigen OpenMeshCore OpenMeshTools nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF Threads::Threads)

file(GLOB _util_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/util/*.cpp)
stylevo_core_module(mesh stylevo_core_deps)
if(_util_src)
  target_sources(stylevo_core_mesh PRIVATE ${_util_src})
endif()
stylevo_core_module(geodesic stylevo_core_mesh)
stylevo_core_module(anatomy stylevo_core_geodesic)
stylevo_core_module(streamlines stylevo_core_anatomy)
stylevo_core_module(design stylevo_core_streamlines)
stylevo_core_module(work stylevo_core_design)
stylevo_core_module(evolve stylevo_core_work)
stylevo_core_module(pattern stylevo_core_design)
# Flat patterns: CGAL (header-only, Eigen solvers) for ARAP, Clipper for seam allowances, cairo for PDF.
find_package(PkgConfig REQUIRED)
pkg_check_modules(STYLEVO_CAIRO REQUIRED IMPORTED_TARGET cairo)
find_library(STYLEVO_POLYCLIPPING polyclipping REQUIRED)
find_path(STYLEVO_POLYCLIPPING_INCLUDE polyclipping/clipper.hpp REQUIRED)
find_path(STYLEVO_CGAL_INCLUDE CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h REQUIRED)
target_include_directories(stylevo_core_pattern SYSTEM PRIVATE ${STYLEVO_CGAL_INCLUDE} ${STYLEVO_POLYCLIPPING_INCLUDE})
target_link_libraries(stylevo_core_pattern PRIVATE PkgConfig::STYLEVO_CAIRO ${STYLEVO_POLYCLIPPING})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/pattern/arap_flatten.cpp PROPERTIES
  COMPILE_DEFINITIONS "CGAL_EIGEN3_ENABLED")

add_library(stylevo_core INTERFACE)
target_link_libraries(stylevo_core INTERFACE stylevo_core_evolve stylevo_core_pattern)
