# experiments: config assembly, batch runner, bench, the sumodrive program.
file(GLOB SD_EXP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SD_EXP_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(sd_experiments STATIC ${SD_EXP_SRC})
sd_include_root(sd_experiments experiments)
target_link_libraries(sd_experiments PUBLIC sd_rl yaml-cpp nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11 opencv_imgcodecs opencv_videoio)
# The source tree: the data folder of last resort (experiments/data_dir.hpp) and git describe.
target_compile_definitions(sd_experiments PRIVATE SD_SOURCE_DIR="${SD_ROOT}" SD_VERSION="${PROJECT_VERSION}")
# Many machines (experiments/mpi_world.hpp): Open MPI when found (scripts/bootstrap installs
# libopenmpi-dev); without it every command works as before and `mpirun -np N>1` is refused.
enable_language(C)  # FindMPI probes the C API with the C compiler
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_link_libraries(sd_experiments PRIVATE MPI::MPI_C)
  target_compile_definitions(sd_experiments PUBLIC SUMODRIVE_HAVE_MPI)
  message(STATUS "sumodrive: MPI support on (${MPI_C_LIBRARIES})")
else()
  message(STATUS "sumodrive: MPI not found, built without multi-machine support")
endif()
add_executable(sumodrive ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(sumodrive PRIVATE sd_experiments CLI11::CLI11)
set_target_properties(sumodrive PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# cmake --install build --prefix P: P/bin/sumodrive finds its towns, configs and models in
# P/share/sumodrive (experiments/data_dir.hpp).
include(GNUInstallDirs)
install(TARGETS sumodrive RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${SD_ROOT}/networks/ DESTINATION ${CMAKE_INSTALL_DATADIR}/sumodrive/networks
        PATTERN "*.py" EXCLUDE PATTERN "__pycache__" EXCLUDE)
install(DIRECTORY ${SD_ROOT}/experiments/configs ${SD_ROOT}/experiments/models ${SD_ROOT}/experiments/studies
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sumodrive/experiments)
add_subdirectory(python)  # the Python package (experiments/python/CMakeLists.txt)
