// Outputs of a run: time-series CSV, metrics JSON, gnuplot plots (PNG).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "simulation.h"

namespace rodbot {

void write_csv(const RunResult& run, const std::string& path);

/// The predicted positions of a few replans (blocks "t,k,x,y" separated by blank lines): `count` replans spread
/// over the run, after the transient and, with obstacles, the ones nearest them first. Returns the blocks written.
int write_predictions(const Scenario& s, const RunResult& run, const std::string& path, int count = 6);

nlohmann::ordered_json metrics_json(const Metrics& m);

/// Mean, SD and worst of each metric over several seeds ("worst" in the metric's bad direction).
nlohmann::ordered_json aggregate(const std::vector<Metrics>& runs);

/// trajectory.png (path, reference, obstacles with both boundary circles), inputs.png (v, ω with bounds),
/// error.png (tracking and cross-track error). Returns false (and says why on stderr) when gnuplot fails.
bool write_plots(const Scenario& s, const std::string& csv, const std::string& predictions, const std::string& dir);

}  // namespace rodbot
