file(GLOB STYLEVO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(stylevo-cli ${STYLEVO_CLI_SOURCES})
target_link_libraries(stylevo-cli PRIVATE stylevo_core stylevo_warnings)

# stylevo_app: the GL-free part of the desktop app (workspace, stroke history, job scheduler, design and field
# preparation, the population list, design exports, the drawing tool's editor), linked by the app and by its tests.
set(STYLEVO_APP_LIB_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/contact_sheet.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/curve_drawing.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/design_export.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/design_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/evolution_state.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/job_scheduler.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/population.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/stroke_history.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/gui/workspace.cpp)
add_library(stylevo_app STATIC ${STYLEVO_APP_LIB_SOURCES})
target_include_directories(stylevo_app PUBLIC ${CMAKE_SOURCE_DIR})
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STYLEVO_STB REQUIRED IMPORTED_TARGET stb) # libstb-dev: stb_image_write, stb_easy_font
target_link_libraries(stylevo_app PUBLIC stylevo_core Threads::Threads PRIVATE PkgConfig::STYLEVO_STB stylevo_warnings)

if(STYLEVO_BUILD_GUI)
  file(GLOB STYLEVO_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp)
  list(REMOVE_ITEM STYLEVO_GUI_SOURCES ${STYLEVO_APP_LIB_SOURCES})
  if(STYLEVO_GUI_SOURCES)
    add_executable(stylevo ${STYLEVO_GUI_SOURCES})
    target_link_libraries(stylevo PRIVATE stylevo_app stylevo_render stylevo_core stylevo_warnings)
  endif()
endif()
