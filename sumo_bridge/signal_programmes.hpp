// Signal programmes for traffic-light studies: the net's tlLogic rewritten per
// TrafficConfig (programme type, timing, convention) into a SUMO additional file, plus the
// vehicle type of the background's red-light runners. Times in s.
//
//   signal_mode  sumo: the net's programmes (rewritten only when a timing or convention key
//                asks for it, keeping each light's own type); static (alias scaled): fixed
//                times; actuated, delay_based: SUMO's tlLogic types, with minDur/maxDur around
//                each green; off: every light off (set at run time, nothing written).
//   cycle_scale, yellow_scale: green/red and yellow durations x these.
//   all_red      s of all-red clearance after every yellow (0: none).
//   signal_convention  net: as the net has it; eu: red+yellow (SUMO 'u', kRedYellowSeconds)
//                before every green; us: right turns may go on red after stopping (SUMO 's'
//                on right-turn links wherever they show red).
//   red_light_runners  fraction of background vehicles of type kRedRunnerType, which drive
//                through a red that has lasted less than red_runner_time (jmDriveAfterRedTime).
#pragma once

#include <string>
#include <vector>

#include "core/road_map.hpp"
#include "core/traffic_sim.hpp"

namespace sd {

inline constexpr double kRedYellowSeconds = 1.0;                // EU red+yellow before green
inline constexpr const char* kRedRunnerType = "sd_red_runner";  // vType of red-light runners

// The values traffic.signal_mode and traffic.signal_convention may take.
bool IsSignalMode(const std::string& mode);              // sumo, static, scaled, actuated, delay_based, off
bool IsSignalConvention(const std::string& convention);  // net, eu, us

// True when `config` changes the net's programmes or adds the runners' type (then
// WriteSignalProgrammes writes a file).
bool RewritesSignals(const TrafficConfig& config);

// The phases of light `tls` (index into map.traffic_lights) as `config` makes them.
std::vector<SignalPhase> RewritePhases(const RoadMap& map, int tls, const TrafficConfig& config);

// The SUMO type of light `tl` under `config` ("static", "actuated", "delay_based").
std::string ProgrammeType(const TrafficLight& tl, const TrafficConfig& config);

// Writes a SUMO additional file with the rewritten programmes (programID "sd_<mode>") and the
// runners' vType; returns its path, or "" when nothing is rewritten. `tag` makes the file
// name unique per simulation within one process; `only` (per map.traffic_lights, when given)
// the lights to write (those a cut net holds as the whole net has them: net_crop.hpp). Throws
// ConfigError for an unknown mode or convention, RuntimeFailure when the file cannot be written.
std::string WriteSignalProgrammes(const RoadMap& map, const TrafficConfig& config, const std::string& tag = "0",
                                  const std::vector<bool>* only = nullptr);

}  // namespace sd
