// LoadTown: the TownModel of a SUMO network file, read and indexed once per process while
// anyone holds it (a cache of weak references keyed by the file's canonical path, size and
// modification time, so an edited file is read again). Thread-safe. Throws ConfigError for a
// missing or unreadable net, as ReadSumoNet does.
#pragma once

#include <memory>
#include <string>

#include "core/town_model.hpp"

namespace sd {

std::shared_ptr<const TownModel> LoadTown(const std::string& net_file);

// How many times LoadTown has read a network file in this process (for tests and logs).
long TownReads();

}  // namespace sd
