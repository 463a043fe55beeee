#include "core/town_model.hpp"

#include <utility>

namespace sd {

TownModel::TownModel(RoadMap m, std::string src) : map(std::move(m)), lanes(map), source(std::move(src)) {}

}  // namespace sd
