# rl: DrivingEnv, observation composition, reward and termination, agents, the PPO trainer
# and its env workers. Links core, sumo_bridge, render, LibTorch.
file(GLOB SD_RL_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(sd_rl STATIC ${SD_RL_SRC})
sd_include_root(sd_rl rl)
target_link_libraries(sd_rl PUBLIC sd_core sd_sumo_bridge sd_render sd_perception ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
