# rl: DrivingEnv, observation composition, reward and termination, agents. Links core,
# sumo_bridge, render (perception joins with the learning issues).
file(GLOB SD_RL_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sd_rl STATIC ${SD_RL_SRC})
target_link_libraries(sd_rl PUBLIC sd_core sd_sumo_bridge sd_render)
