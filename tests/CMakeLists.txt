# One test program per folder, its subfolders included (tests mirror the source tree, e.g.
# perception/dataset/ in test_perception). CTest runs each GoogleTest suite as one test, in one
# process (tests/gtest_suites.cmake, after every link): starting a program that links LibTorch
# costs ~0.5 s of CPU (its operator registry, 326 shared libraries), which per case was a
# quarter of the suite's time. The cases named in tests/long_tests.txt run on their own, with
# the opt-in label `long`.
# Tests run in a folder of the build tree, so a relative path a test (or the program it runs,
# e.g. batch's default runs/) writes never lands in the source tree; temp folders are made
# per test run (tests/temp_dir.hpp).
set(SD_TEST_CWD ${CMAKE_BINARY_DIR}/test_cwd)
file(MAKE_DIRECTORY ${SD_TEST_CWD})
function(sd_test name)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*_test.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*/*_test.cpp)
  if(_src)
    add_executable(test_${name} ${_src})
    target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest_main)
    target_include_directories(test_${name} PRIVATE ${SD_ROOT})  # tests may include any folder
    target_compile_definitions(test_${name} PRIVATE SD_SOURCE_DIR="${SD_ROOT}" SD_BINARY_DIR="${CMAKE_BINARY_DIR}")
    set(_list ${CMAKE_CURRENT_BINARY_DIR}/test_${name}_suites.cmake)
    # Relinked (and the list rewritten) when the long list or the script changes.
    set_target_properties(test_${name} PROPERTIES LINK_DEPENDS
                          "${CMAKE_CURRENT_SOURCE_DIR}/long_tests.txt;${CMAKE_CURRENT_SOURCE_DIR}/gtest_suites.cmake")
    add_custom_command(
      TARGET test_${name} POST_BUILD
      COMMAND ${CMAKE_COMMAND} -D EXE=$<TARGET_FILE:test_${name}> -D OUT=${_list} -D CWD=${SD_TEST_CWD}
              -D LONG=${CMAKE_CURRENT_SOURCE_DIR}/long_tests.txt -D TIMEOUT=1200 -D ENV=${SD_TEST_ENV_${name}} -P
              ${CMAKE_CURRENT_SOURCE_DIR}/gtest_suites.cmake
      BYPRODUCTS ${_list}
      VERBATIM)
    set(_include ${CMAKE_CURRENT_BINARY_DIR}/test_${name}_include.cmake)
    file(WRITE ${_include} "if(EXISTS \"${_list}\")\n  include(\"${_list}\")\nelse()\n"
                           "  add_test(test_${name}_NOT_BUILT test_${name}_NOT_BUILT)\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${_include})
  endif()
endfunction()
sd_test(core sd_core)
sd_test(sumo_bridge sd_sumo_bridge SUMO::libsumocpp)  # libsumo: tests read SUMO back
sd_test(render sd_render sd_camera)
sd_test(perception sd_perception)
sd_test(rl sd_rl)
# `train`, `train-perception` and `eval-perception` restart themselves once to set
# OMP_WAIT_POLICY=PASSIVE (experiments/main.cpp); given here, the tests' many runs of them skip
# that second start (~0.5 s of LibTorch loading each). TrainCommand.NonPositiveUpdates... runs
# one without it, so the restart stays tested.
set(SD_TEST_ENV_experiments OMP_WAIT_POLICY=PASSIVE)
sd_test(experiments sd_experiments)
add_dependencies(test_experiments sumodrive)
target_compile_definitions(test_experiments PRIVATE SD_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_subdirectory(python)  # the Python package's tests (tests/python/CMakeLists.txt)

# Soak (opt-in, label soak): 1 M env steps through `batch`, memory flat (tests/soak/).
if(SUMODRIVE_SOAK)
  add_executable(test_soak ${CMAKE_CURRENT_SOURCE_DIR}/soak/batch_rss_soak_test.cpp)
  target_link_libraries(test_soak PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
  target_include_directories(test_soak PRIVATE ${SD_ROOT})
  target_compile_definitions(test_soak PRIVATE SD_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(test_soak sumodrive)
  add_test(NAME Soak.BatchMemoryDoesNotGrowWithTheRun COMMAND test_soak WORKING_DIRECTORY ${SD_TEST_CWD})
  set_tests_properties(Soak.BatchMemoryDoesNotGrowWithTheRun PROPERTIES LABELS soak TIMEOUT 7200)
endif()

# The layering guard: each probe includes a header of a folder its library may not see, and
# must fail to compile; the control includes an allowed one and must compile (so a failure
# means the include, nothing else). Built only by these tests.
function(sd_layering_probe name lib)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/layering/${name}.cpp)
  target_link_libraries(layering_${name} PRIVATE ${lib})
  add_test(NAME Layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${name})
  set_tests_properties(Layering.${name} PROPERTIES TIMEOUT 300 ${ARGN})
endfunction()
sd_layering_probe(core_includes_rl sd_core WILL_FAIL TRUE)
sd_layering_probe(render_includes_perception sd_render WILL_FAIL TRUE)
sd_layering_probe(sumo_bridge_includes_render sd_sumo_bridge WILL_FAIL TRUE)
sd_layering_probe(render_includes_core sd_render)

# Google Benchmark targets (not run by CTest): build/tests/bench_*
if(SUMODRIVE_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_bev ${CMAKE_CURRENT_SOURCE_DIR}/bench/bev_bench.cpp)
  target_link_libraries(bench_bev PRIVATE sd_render benchmark::benchmark_main)
  target_include_directories(bench_bev PRIVATE ${SD_ROOT})
  add_executable(bench_env ${CMAKE_CURRENT_SOURCE_DIR}/bench/env_bench.cpp)
  target_link_libraries(bench_env PRIVATE sd_rl benchmark::benchmark_main)
  target_include_directories(bench_env PRIVATE ${SD_ROOT})
  target_compile_definitions(bench_env PRIVATE SD_SOURCE_DIR="${SD_ROOT}")
  add_executable(bench_perception ${CMAKE_CURRENT_SOURCE_DIR}/bench/perception_bench.cpp)
  target_link_libraries(bench_perception PRIVATE sd_perception benchmark::benchmark_main)
  target_include_directories(bench_perception PRIVATE ${SD_ROOT})
endif()
