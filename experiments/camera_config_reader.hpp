// Reads the `cameras:` and `weather:` config sections into CameraConfig and WeatherConfig
// (keys in experiments/configs/README.md). A `cameras:` section turns the cameras on unless it
// says `enabled: false`; `rig:` maps camera names to their mounting (angles in *_deg keys).
#pragma once

#include "core/weather_presets.hpp"
#include "experiments/yaml_reader.hpp"
#include "render/camera/camera_config.hpp"

namespace sd {

void ReadCameraConfig(YamlReader& y, CameraConfig& c);
void ReadWeatherConfig(YamlReader& y, WeatherConfig& w);

}  // namespace sd
