// `sumodrive dataset-info DIR`: what a driving dataset holds: frames, episodes, hours, bytes,
// the split, frames per town, truncated episodes and skipped (unreadable) files; the class
// balance (red-light frames over all frames; road, lane, vehicle and pedestrian pixels of the
// current-tick BEV planes over a seeded sample of frames); and a sample sheet PNG (cameras and
// colour BEV of a few random frames). Text, or one JSON object with --json. --verify reads every
// frame in full, so that each chunk's checksum is checked, and counts the unreadable frames.
#pragma once

#include <cstdint>
#include <string>

namespace CLI {
class App;
}  // namespace CLI

namespace sd {

struct DatasetInfoOptions {
  std::string dir;
  std::string sheet;                 // "" = DIR/sample_sheet.png
  int samples = 6;                   // frames on the sample sheet
  std::int64_t pixel_frames = 2000;  // frames sampled for the pixel balance (0 = all)
  int seed = 0;
  bool json = false;
  bool verify = false;  // read every frame in full (checksums of every chunk) and count the unreadable ones
};

int RunDatasetInfo(const DatasetInfoOptions& options);
// Adds `dataset-info` to `app`. When the command line names it, it runs after parsing and stores
// its exit status in *exit_status.
void AddDatasetInfoCommand(CLI::App& app, int* exit_status);

}  // namespace sd
