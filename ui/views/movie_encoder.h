// An MP4 movie from RGB frames, encoded by Debian's `ffmpeg` program (H.264, yuv420p, so
// every common player opens it). Frames are piped to ffmpeg's stdin as raw RGB; nothing is
// written to disk but the movie. Used by `bedlab-cli movie` and the GUI's replay export.
//
//   MovieEncoder m("out/run/movie.mp4", 1280, 720, 20.0);
//   for (...) m.add_frame(rgb);   // width*height*3 bytes, top row first
//   m.finish();                   // waits for ffmpeg; throws if it failed
//
// Errors: InputError("ffmpeg") when the program is missing (install: scripts/setup.sh),
// std::runtime_error when ffmpeg exits non-zero (its stderr is passed through).
#pragma once
#include <string>
#include <vector>

namespace bedlab::views {

class MovieEncoder {
 public:
  // Odd sizes are padded by one pixel (H.264 with 4:2:0 chroma needs even sizes).
  MovieEncoder(const std::string& path, int width, int height, double fps);
  ~MovieEncoder();  // kills an unfinished encoder (the partial file is removed)
  MovieEncoder(const MovieEncoder&) = delete;
  MovieEncoder& operator=(const MovieEncoder&) = delete;

  void add_frame(const std::vector<unsigned char>& rgb);
  void finish();
  std::size_t frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_;
  int pipe_fd_ = -1;
  int pid_ = -1;
  std::size_t frames_ = 0;
};

// Path of the ffmpeg program on PATH, or "" when there is none.
std::string find_ffmpeg();

}  // namespace bedlab::views
