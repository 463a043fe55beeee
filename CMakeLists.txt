cmake_minimum_required(VERSION 3.20)
project(sumodrive VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")

option(SUMODRIVE_TESTS "Build the GoogleTest suite" ON)
option(SUMODRIVE_BENCH "Build the Google Benchmark targets" ON)
option(SUMODRIVE_SOAK "Add the soak test (label soak: 1 M env steps through batch, ~30 min)" OFF)

# Dependencies (Debian packages; scripts/bootstrap installs them). See ../shared/DEPENDENCIES.md.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SUMO REQUIRED CONFIG)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(pugixml REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)
find_package(Ceres 2.1 REQUIRED)  # GNSS/IMU localisation (perception); "Could NOT find METIS" is harmless
find_package(Torch REQUIRED)  # CPU LibTorch 1.13 (Debian); learning code keeps torch out of widely used headers

set(SD_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
option(SUMODRIVE_WERROR "Treat compiler warnings as errors (.ci/run turns it on)" OFF)
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wshadow)
if(SUMODRIVE_WERROR)
  add_compile_options(-Werror)
endif()

# Layering (../shared/DESIGN.md): headers are included as "core/geometry.hpp", but a folder's
# library puts on the include path only an include root holding a link to its own folder;
# folders further down come with the libraries it links. An upward include (core including
# rl/...) then fails to compile (tests/layering proves it).
function(sd_include_root target folder)
  set(_root ${CMAKE_BINARY_DIR}/include_roots/${folder})
  if(NOT EXISTS ${_root}/${folder})
    file(MAKE_DIRECTORY ${_root})
    file(CREATE_LINK ${SD_ROOT}/${folder} ${_root}/${folder} SYMBOLIC)
  endif()
  target_include_directories(${target} PUBLIC ${_root})
endfunction()

# Fuzzing (tests/fuzz): a separate clang build of the libFuzzer targets only, e.g.
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSUMODRIVE_FUZZ=ON && cmake --build build-fuzz -j2
#   ctest --test-dir build-fuzz -L fuzz
option(SUMODRIVE_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang)" OFF)
if(SUMODRIVE_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(sumo_bridge)
add_subdirectory(render)
add_subdirectory(perception)
add_subdirectory(rl)
add_subdirectory(experiments)

if(SUMODRIVE_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
