# core: geometry, map model, world state, clock, interfaces, dynamics, sensors, monitors,
# metrics. Links no other folder of the project.
file(GLOB SD_CORE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sd_core STATIC ${SD_CORE_SRC})
sd_include_root(sd_core core)
target_link_libraries(sd_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::PROJ)
