# duloc-bag: bag inspection from the command line; bag benchmark (built, not run in CI).
add_executable(duloc-bag src/duloc_bag_main.cpp)
target_link_libraries(duloc-bag PRIVATE duloc_bag CLI11::CLI11)
duloc_target_defaults(duloc-bag)

if(DULOC_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_bag bench/bench_bag.cpp)
    target_link_libraries(bench_bag PRIVATE duloc_bag benchmark::benchmark)
    duloc_target_defaults(bench_bag)
  endif()
endif()
