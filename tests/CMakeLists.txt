# Every tests/**/*_test.cpp is its own GoogleTest executable, registered with ctest.
# tests/core/<module>/x_test.cpp links stylevo_core_<module> (and what it builds on); tests/app/* link everything
# and may run the executables. Files named *_slow_test.cpp get the ctest label "slow", the others "unit";
# gui_*_test.cpp get "gui" and run only when the app is built. Each TEST is its own ctest entry, except in the modules
# whose tests share a heavy fixture (below).
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE STYLEVO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB STYLEVO_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(stylevo_test_support STATIC ${STYLEVO_TEST_SUPPORT})
target_include_directories(stylevo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stylevo_test_support PUBLIC stylevo_core_mesh GTest::gtest PRIVATE stylevo_warnings)
target_compile_options(stylevo_test_support PRIVATE $<$<CONFIG:Release>:-O1>)
target_compile_definitions(stylevo_test_support PUBLIC
  STYLEVO_SHARED_BODIES_DIR="${CMAKE_SOURCE_DIR}/../shared/bodies"
  STYLEVO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

# ASan builds: the GUI tests run the app with tests/sanitizer/keep_loaded.cpp preloaded (see there why).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address" AND TARGET stylevo)
  add_library(stylevo_keep_loaded SHARED ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/keep_loaded.cpp)
  target_compile_options(stylevo_keep_loaded PRIVATE -fno-sanitize=all)
  target_link_options(stylevo_keep_loaded PRIVATE -fno-sanitize=all)
endif()

foreach(src ${STYLEVO_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${src})
  set(labels unit)
  if(name MATCHES "_slow_test$")
    set(labels slow)
  endif()
  if(rel MATCHES "^core/([a-z_]+)/")
    set(lib stylevo_core_${CMAKE_MATCH_1})
  else()
    set(lib stylevo_core)
  endif()
  if(name MATCHES "^gui_")
    if(NOT TARGET stylevo)
      continue()
    endif()
    set(labels gui)
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${lib} stylevo_test_support GTest::gtest_main stylevo_warnings)
  # The test code itself is assertions around calls into the libraries (built -O3): -O1 halves its compile time, a
  # third of a fresh build, without slowing what the tests run.
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-O1>)
  if(rel MATCHES "^app/")
    target_link_libraries(${name} PRIVATE stylevo_app)
    target_compile_definitions(${name} PRIVATE STYLEVO_CLI_PATH="$<TARGET_FILE:stylevo-cli>")
    add_dependencies(${name} stylevo-cli)
    if(TARGET stylevo)
      target_compile_definitions(${name} PRIVATE STYLEVO_APP_PATH="$<TARGET_FILE:stylevo>")
      add_dependencies(${name} stylevo)
      if(TARGET stylevo_keep_loaded)
        target_compile_definitions(${name} PRIVATE STYLEVO_APP_PRELOAD="$<TARGET_FILE:stylevo_keep_loaded>")
        add_dependencies(${name} stylevo_keep_loaded)
      endif()
    endif()
  endif()
  if(rel MATCHES "^core/(evolve|work|pattern)/" OR name MATCHES "^anatomy_(detect|tpose|variants_slow)_test$")
    # These executables share one work surface (the default body, its domain and factorisations, several seconds to
    # build) or the generated test bodies (support/bodies.h, seconds each) between their tests: one ctest entry per
    # executable builds them once, where one per TEST would build them for every test.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 120)
  endif()
endforeach()
