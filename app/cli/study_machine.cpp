// Machine description and per-point bookkeeping of the accuracy study.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "study_types.h"

namespace bedlab::cli::study {

std::string load_average_text() {
  std::ifstream f("/proc/loadavg");
  double a = 0, b = 0, c = 0;
  if (!(f >> a >> b >> c)) return "unknown";
  std::ostringstream s;
  s << a << " " << b << " " << c;
  return s.str();
}

double load_average_1min() {
  std::ifstream f("/proc/loadavg");
  double a = -1;
  f >> a;
  return a;
}

Machine describe_machine() {
  Machine m;
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("processor", 0) == 0) ++m.hw_threads;
    if (m.cpu.empty() && line.rfind("model name", 0) == 0) {
      auto c = line.find(':');
      if (c != std::string::npos) m.cpu = line.substr(c + 2);
    }
  }
  if (m.cpu.empty()) m.cpu = "unknown CPU";
  m.omp_threads = omp_get_max_threads();
  m.load_start = load_average_text();
  std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&t));
  m.date_utc = buf;
  return m;
}

void finish_point(Point& p, const Options& o, std::vector<Point>& out) {
  p.threads = omp_get_max_threads();
  p.load1 = load_average_1min();
  if (p.error < 0) p.error = p.reference != 0 ? std::abs(p.measured / p.reference - 1) : std::abs(p.measured);
  out.push_back(p);
  if (o.on_point) o.on_point(p);
}

}  // namespace bedlab::cli::study
