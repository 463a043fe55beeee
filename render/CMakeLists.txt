# render: bev/ (privileged BEV rasterizer), viz/ (colour BEV, videos). Links core only.
file(GLOB SD_RENDER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bev/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/viz/*.cpp)
add_library(sd_render STATIC ${SD_RENDER_SRC})
target_link_libraries(sd_render PUBLIC sd_core opencv_core opencv_imgproc PRIVATE opencv_imgcodecs opencv_videoio)
