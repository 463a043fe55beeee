// ReconcileDatasetIndex: what `collect --resume` does to a dataset folder before it continues:
// brings the folder's index to the episode files that are really on disk and finished. Listed
// episodes whose file is missing, unreadable or disagrees with the index are dropped, and all
// after them (they are re-collected); a finished file the index missed (a crash between its
// rename and the index write) is adopted; unfinished *.h5.tmp files are removed. Each change
// is reported on stderr unless `quiet`.
#pragma once

#include <string>

#include "perception/dataset/dataset_index.hpp"

namespace sd {

void ReconcileDatasetIndex(const std::string& dir, DatasetIndex& index, bool quiet);

}  // namespace sd
