# sumo_bridge: the TrafficSim backends (libsumo, libtraci) and the .net.xml reader.
# The only folder that knows SUMO's conventions. Links core only.
file(GLOB SD_BRIDGE_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sd_sumo_bridge STATIC ${SD_BRIDGE_SRC})
sd_include_root(sd_sumo_bridge sumo_bridge)
target_link_libraries(sd_sumo_bridge PUBLIC sd_core PRIVATE SUMO::libsumocpp SUMO::libtracicpp pugixml::pugixml)
