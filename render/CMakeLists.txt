# render: bev/ (privileged BEV rasterizer), viz/ (colour BEV, videos). Links core only.
file(GLOB SD_RENDER_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bev/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/viz/*.cpp)
add_library(sd_render STATIC ${SD_RENDER_SRC})
sd_include_root(sd_render render)
target_link_libraries(sd_render PUBLIC sd_core opencv_core opencv_imgproc PRIVATE opencv_imgcodecs opencv_videoio)

# render/camera: OSMesa off-screen camera renderer (sd_camera). Links core only, plus OSMesa
# through pkg-config: never OpenGL::GL or -lGL (every GL call would silently do nothing).
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
file(GLOB SD_CAMERA_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/camera/*.cpp)
add_library(sd_camera STATIC ${SD_CAMERA_SRC})
sd_include_root(sd_camera render)
target_link_libraries(sd_camera PUBLIC sd_core PRIVATE PkgConfig::OSMESA opencv_core opencv_imgproc)
# Whoever links render (rl, experiments, tests) gets the cameras too.
target_link_libraries(sd_render PUBLIC sd_camera)
