# One test program per folder, its subfolders included (tests mirror the source tree, e.g.
# perception/dataset/ in test_perception); CTest runs each GoogleTest case on its own via
# gtest_discover_tests.
include(GoogleTest)
function(sd_test name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*/*_test.cpp)
  if(_src)
    add_executable(test_${name} ${_src})
    target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest_main)
    target_compile_definitions(test_${name} PRIVATE SD_SOURCE_DIR="${SD_ROOT}" SD_BINARY_DIR="${CMAKE_BINARY_DIR}")
    gtest_discover_tests(test_${name} WORKING_DIRECTORY ${SD_ROOT} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endfunction()
sd_test(core sd_core)
sd_test(sumo_bridge sd_sumo_bridge)
sd_test(render sd_render sd_camera)
sd_test(perception sd_perception)
sd_test(rl sd_rl)
sd_test(experiments sd_experiments)
add_dependencies(test_experiments sumodrive)

# Google Benchmark targets (not run by CTest): build/tests/bench_*
if(SUMODRIVE_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_bev ${CMAKE_CURRENT_SOURCE_DIR}/bench/bev_bench.cpp)
  target_link_libraries(bench_bev PRIVATE sd_render benchmark::benchmark_main)
  add_executable(bench_env ${CMAKE_CURRENT_SOURCE_DIR}/bench/env_bench.cpp)
  target_link_libraries(bench_env PRIVATE sd_rl benchmark::benchmark_main)
  target_compile_definitions(bench_env PRIVATE SD_SOURCE_DIR="${SD_ROOT}")
  add_executable(bench_perception ${CMAKE_CURRENT_SOURCE_DIR}/bench/perception_bench.cpp)
  target_link_libraries(bench_perception PRIVATE sd_perception benchmark::benchmark_main)
endif()
