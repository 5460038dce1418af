# Google Benchmark programs, one per *_bench.cc. Run them from the build tree, e.g.
#   build/bench/dynamics_bench
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cc)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ROBOCERT_LIBRARIES} benchmark::benchmark)
endforeach()
file(GLOB extra CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(file ${extra})
  include(${file})
endforeach()
