# stylevo_render: OpenGL 3.3 core drawing of bodies, fields, curves, panels; offscreen frames for screenshots.
file(GLOB STYLEVO_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(stylevo_render STATIC ${STYLEVO_RENDER_SOURCES})
target_include_directories(stylevo_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_include_directories(stylevo_render SYSTEM PUBLIC /usr/include/imgui)
target_compile_definitions(stylevo_render PUBLIC STYLEVO_SHADER_DIR="${STYLEVO_SHADER_DIR}" GLFW_INCLUDE_NONE)
target_link_libraries(stylevo_render PUBLIC stylevo_core PkgConfig::GLFW3 PkgConfig::IMGUI OpenGL::GL glm::glm ${CMAKE_DL_LIBS}
  PRIVATE stylevo_warnings)
