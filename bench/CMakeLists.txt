# Every bench/*_bench.cpp is a Google Benchmark program. Numbers are reported, never asserted.
find_package(benchmark REQUIRED)
file(GLOB STYLEVO_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${STYLEVO_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE stylevo_core benchmark::benchmark benchmark::benchmark_main stylevo_warnings)
  # Real bodies for comparisons (never committed; benchmarks on them skip when absent).
  target_compile_definitions(${name} PRIVATE STYLEVO_SHARED_BODIES_DIR="${CMAKE_SOURCE_DIR}/../shared/bodies")
endforeach()
