// Reads a SUMO .net.xml into core's RoadMap: lanes (shape, width, speed, permissions,
// neighbours, connections), junctions, crossings, stop lines of signalised and stop-sign
// links, traffic-light programmes, lane markings and the geo reference. Pure XML
// (pugixml): needs no running simulation. Throws ConfigError naming the file on bad input.
#pragma once

#include <string>

#include "core/road_map.hpp"

namespace sd {

RoadMap ReadSumoNet(const std::string& net_file);

}  // namespace sd
