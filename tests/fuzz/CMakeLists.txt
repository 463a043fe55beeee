# libFuzzer targets for the readers of user-given files (SUMODRIVE_FUZZ=ON, clang only; see
# the top CMakeLists.txt). Each target compiles only the sources its reader needs, with
# ASan+UBSan and coverage, and links with --gc-sections so the code of those files that the
# reader does not reach needs no other library. `ctest --test-dir build-fuzz -L fuzz` runs
# each target for SUMODRIVE_FUZZ_SECONDS (default 60) from its seeds.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SUMODRIVE_FUZZ=ON needs clang (libFuzzer): CC=clang CXX=clang++ cmake -S . -B build-fuzz "
                      "-DSUMODRIVE_FUZZ=ON (Debian packages clang and libclang-rt-14-dev)")
endif()
set(SUMODRIVE_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under CTest (label fuzz)")
set(_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
set(_sanitize -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)

# Seeds: shipped files copied per target (libFuzzer reads a corpus from folders).
file(GLOB _configs ${SD_ROOT}/experiments/configs/*.yaml)
file(GLOB _routes ${SD_ROOT}/networks/*/routes*.yaml)
file(GLOB _nets ${SD_ROOT}/networks/*/*.net.xml)
file(GLOB _models ${SD_ROOT}/experiments/models/*.pt)
file(COPY ${_configs} DESTINATION ${_seeds}/config_reader)
file(COPY ${_nets} DESTINATION ${_seeds}/net_reader)
foreach(_r ${_routes})  # every town's file is called routes.yaml: name the copy for the town
  get_filename_component(_town ${_r} DIRECTORY)
  get_filename_component(_town ${_town} NAME)
  configure_file(${_r} ${_seeds}/routes_reader/${_town}_routes.yaml COPYONLY)
endforeach()

# Seeds made from checkpoints and a DatasetIndex (make_fuzz_seeds.cpp), before any fuzz test.
add_executable(make_fuzz_seeds make_fuzz_seeds.cpp ${SD_ROOT}/perception/dataset/dataset_index.cpp)
target_include_directories(make_fuzz_seeds PRIVATE ${SD_ROOT})
target_link_libraries(make_fuzz_seeds PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
add_test(NAME Fuzz.Seeds COMMAND make_fuzz_seeds ${_seeds} ${_models})
set_tests_properties(Fuzz.Seeds PROPERTIES FIXTURES_SETUP fuzz_seeds LABELS fuzz)

# All of core (it links nothing of the project), instrumented once for every target.
file(GLOB _core_src ${SD_ROOT}/core/*.cpp)
add_library(sd_fuzz_core STATIC ${_core_src})
target_include_directories(sd_fuzz_core PUBLIC ${SD_ROOT})
target_compile_options(sd_fuzz_core PRIVATE -fsanitize=fuzzer-no-link,address,undefined -g -O1 -ffunction-sections)
target_link_libraries(sd_fuzz_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::PROJ)

# sd_fuzz_target(NAME SOURCES files... LIBS libs...): builds NAME_fuzz and its CTest run.
function(sd_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_fuzz ${name}_fuzz.cpp ${F_SOURCES})
  target_include_directories(${name}_fuzz PRIVATE ${SD_ROOT})
  target_compile_options(${name}_fuzz PRIVATE ${_sanitize} -g -O1 -ffunction-sections -fdata-sections)
  target_compile_definitions(${name}_fuzz PRIVATE SD_SOURCE_DIR="${SD_ROOT}" SD_VERSION="${PROJECT_VERSION}")
  target_link_options(${name}_fuzz PRIVATE ${_sanitize} -Wl,--gc-sections)
  target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS} sd_fuzz_core)
  file(MAKE_DIRECTORY ${_seeds}/${name} ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  add_test(NAME Fuzz.${name}
           COMMAND ${name}_fuzz -max_total_time=${SUMODRIVE_FUZZ_SECONDS} -timeout=10 -rss_limit_mb=4096
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/${name}- ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
                   ${_seeds}/${name})
  set_tests_properties(Fuzz.${name} PROPERTIES LABELS fuzz FIXTURES_REQUIRED fuzz_seeds
                       TIMEOUT ${SUMODRIVE_FUZZ_SECONDS}0 ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
endfunction()

set(_exp ${SD_ROOT}/experiments)
sd_fuzz_target(config_reader
  SOURCES ${_exp}/experiment_config.cpp ${_exp}/yaml_reader.cpp ${_exp}/camera_config_reader.cpp
          ${_exp}/data_dir.cpp ${_exp}/yaml_json.cpp ${SD_ROOT}/perception/json_config.cpp
          ${SD_ROOT}/render/camera/camera_config.cpp ${SD_ROOT}/render/camera/camera_rig.cpp
          ${SD_ROOT}/perception/pose_localizer.cpp ${_exp}/expect_check.cpp ${SD_ROOT}/sumo_bridge/signal_programmes.cpp
  LIBS Ceres::ceres yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core ${TORCH_LIBRARIES})
sd_fuzz_target(routes_reader
  SOURCES ${_exp}/route_set.cpp
  LIBS yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core ${TORCH_LIBRARIES})
sd_fuzz_target(net_reader
  SOURCES ${SD_ROOT}/sumo_bridge/net_reader.cpp
  LIBS pugixml::pugixml Eigen3::Eigen PkgConfig::PROJ)
sd_fuzz_target(dataset_index
  SOURCES ${SD_ROOT}/perception/dataset/dataset_index.cpp
  LIBS nlohmann_json::nlohmann_json)
# LibTorch 1.13's headers do not compile with clang 14 + libstdc++ 12 in C++20 (c10::IValue is
# incomplete where C++20's constexpr std::vector needs it): its targets build as C++17.
set(_torch17 policy_checkpoint_meta_fuzz perception_checkpoint_meta_fuzz make_fuzz_seeds)
sd_fuzz_target(policy_checkpoint_meta
  SOURCES ${SD_ROOT}/rl/policy_checkpoint.cpp ${SD_ROOT}/rl/policy_network.cpp ${SD_ROOT}/rl/beta_distribution.cpp
  LIBS nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core ${TORCH_LIBRARIES})
sd_fuzz_target(perception_checkpoint_meta
  SOURCES ${SD_ROOT}/perception/perception_checkpoint.cpp perception_task_stub.cpp
  LIBS nlohmann_json::nlohmann_json Eigen3::Eigen opencv_core ${TORCH_LIBRARIES})
set_target_properties(${_torch17} PROPERTIES CXX_STANDARD 17)
foreach(_t ${_torch17})
  target_compile_options(${_t} PRIVATE -Wno-c++20-extensions)
endforeach()
