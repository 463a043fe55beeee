# perception: learned predictors (LibTorch: BEV segmentation, desired route, stop classifier;
# Ceres: GNSS/IMU localisation) and, in dataset/, the driving dataset: its HDF5 episode format,
# writer, reader, index, split, resume reconciliation and batch loader. Links core and render
# only, plus HDF5's C API (through pkg-config: FindHDF5 needs the C language, which this project
# does not enable) and OpenCV's JPEG codec.
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
find_package(Threads REQUIRED)
file(GLOB SD_PERCEPTION_SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/dataset/*.cpp)
add_library(sd_perception STATIC ${SD_PERCEPTION_SRC})
sd_include_root(sd_perception perception)
target_link_libraries(sd_perception PUBLIC sd_core sd_render PkgConfig::HDF5 nlohmann_json::nlohmann_json Threads::Threads
                      ${TORCH_LIBRARIES} Ceres::ceres
                      PRIVATE opencv_imgcodecs)
