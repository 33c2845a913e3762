# Google Benchmark micro-benchmarks, one file per module: build/benchmarks/auvplan_bench_<module>.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${bench_sources})
  get_filename_component(stem ${src} NAME_WE)
  string(REGEX REPLACE "_bench$" "" module ${stem})
  add_executable(auvplan_bench_${module} ${src})
  target_link_libraries(auvplan_bench_${module} PRIVATE auvplan_${module} benchmark::benchmark_main)
  auvplan_target_defaults(auvplan_bench_${module})
endforeach()
