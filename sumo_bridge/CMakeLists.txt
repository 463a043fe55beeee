# sumo_bridge: the TrafficSim backends (libsumo, libtraci) and the .net.xml reader.
# The only folder that knows SUMO's conventions. Links core only.
file(GLOB SD_BRIDGE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sd_sumo_bridge STATIC ${SD_BRIDGE_SRC})
sd_include_root(sd_sumo_bridge sumo_bridge)
target_link_libraries(sd_sumo_bridge PUBLIC sd_core PRIVATE SUMO::libsumocpp SUMO::libtracicpp pugixml::pugixml)

# The libtraci server's loopback-only bind (sumo_bridge/loopback_bind_shim.cc): a module
# preloaded into `sumo` only; sumo_server.cpp finds it at this path (or $SUMODRIVE_LOOPBACK_SHIM).
add_library(sd_loopback_bind MODULE ${CMAKE_CURRENT_SOURCE_DIR}/loopback_bind_shim.cc)
target_link_libraries(sd_loopback_bind PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(sd_sumo_bridge sd_loopback_bind)
target_compile_definitions(sd_sumo_bridge PRIVATE SD_LOOPBACK_SHIM="$<TARGET_FILE:sd_loopback_bind>")
include(GNUInstallDirs)
install(TARGETS sd_loopback_bind LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/sumodrive)
