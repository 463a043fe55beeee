# experiments: config assembly, batch runner, bench, the sumodrive program.
file(GLOB SD_EXP_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM SD_EXP_SRC ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(sd_experiments STATIC ${SD_EXP_SRC})
sd_include_root(sd_experiments experiments)
target_link_libraries(sd_experiments PUBLIC sd_rl yaml-cpp nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11 opencv_imgcodecs opencv_videoio)
# The source tree: the data folder of last resort (experiments/data_dir.hpp) and git describe.
target_compile_definitions(sd_experiments PRIVATE SD_SOURCE_DIR="${SD_ROOT}" SD_VERSION="${PROJECT_VERSION}")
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
