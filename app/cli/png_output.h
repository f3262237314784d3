// PNG outputs of a headless run: numbered snapshots of the views and the run's charts
// (pressure drop and bed height vs time; dP vs U beside the Ergun curves for sweeps).
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "model/frame.h"
#include "engine/run_recorder.h"

namespace bedlab::cli {

struct PngOptions {
  int width = 1280, height = 720;
};
// "WxH" (each 64..8192); nullopt gives the default. Throws InputError("--png-size").
PngOptions parse_png_size(const std::optional<std::string>& s);

class PngOutput {
 public:
  // Throws InputError("--png-every") in a build without the headless renderer.
  PngOutput(std::filesystem::path dir, PngOptions o);
  ~PngOutput();
  void write(const Frame& f, long index);     // dir/frame_NNNNNN.png (index = t / png interval)
  void write_charts(const RunRecorder& rec);  // dir/../*.png
  std::size_t written() const { return count_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path dir_;
  std::size_t count_ = 0;
};

}  // namespace bedlab::cli
