// `bedlab-cli study accuracy`: one measured point of an accuracy knob (setting -> error, wall time)
// and the machine it was measured on. Shared by the per-model studies and the report writers.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace bedlab::cli::study {

struct Machine {
  std::string cpu;       // /proc/cpuinfo "model name"
  int hw_threads = 0;    // logical CPUs (/proc/cpuinfo processor entries)
  int omp_threads = 0;   // OpenMP threads the study runs with
  std::string load_start, load_end;  // /proc/loadavg (1, 5, 15 min) at start and end
  std::string date_utc;  // ISO 8601 at start
  std::string kept_from; // --keep: the CSV that the rows of the models not run come from
};

struct Point {
  std::string model;      // "DEM", "CFD-DEM", "LBM-DEM"
  std::string problem;    // reference problem, e.g. "periodic SC array"
  std::string knob;       // e.g. "cells per diameter"
  std::string setting;    // e.g. "8"
  double knob_value = 0;  // numeric position along the knob (for ordering), or the index
  std::string error_name; // e.g. "drag K vs Zick & Homsy"
  double measured = 0, reference = 0;
  double error = -1;      // |measured / reference - 1| (relative); < 0: finish_point computes it
  double wall_s = 0;      // steady_clock, whole point (build + run)
  long long steps = 0;    // DEM steps taken
  double sim_time_s = 0;  // simulated time
  int threads = 0;        // OpenMP threads at the time
  double load1 = 0;       // 1-min load average when the point finished
  std::string note;
};

struct Options {
  bool quick = false;
  std::function<void(const Point&)> on_point;  // progress: called after every point
};

// Fill model-independent fields (threads, load) and the relative error; call on_point.
void finish_point(Point& p, const Options& o, std::vector<Point>& out);
Machine describe_machine();
double load_average_1min();
std::string load_average_text();

std::vector<Point> run_dem(const Options& o);
std::vector<Point> run_lbm(const Options& o);
std::vector<Point> run_cfd(const Options& o);
std::vector<Point> run_psm(const Options& o);  // PSM drag on SC arrays vs N (study_psm_accuracy.cpp)
// The moving-bed time step from bench/lbm/timestep's table (study_timestep.cpp).
std::vector<Point> read_timestep(const Options& o, const std::filesystem::path& csv);

}  // namespace bedlab::cli::study
