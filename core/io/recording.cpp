#include "io/recording.h"

#include <filesystem>
#include <stdexcept>

#include "common/errors.h"
#include "io/atomic_file.h"
#include "io/hdf5_snapshots.h"
#include "io/xdmf_writer.h"

namespace bedlab {

GasSlice coarsened_slice(const GasSlice& s, int k) {
  if (k < 1) throw std::invalid_argument("slice stride must be >= 1");
  if (k == 1) return s;
  if (k > s.nu || k > s.nv) throw std::invalid_argument("slice stride larger than the slice");
  GasSlice c = s;
  c.nu = s.nu / k;
  c.nv = s.nv / k;
  c.du = s.du * k;
  c.dv = s.dv * k;
  for (auto& [name, v] : c.values) {
    const std::vector<float>& src = s.values.at(name);
    v.assign(static_cast<std::size_t>(c.nu) * c.nv, 0.f);
    for (int j = 0; j < c.nv; ++j)
      for (int i = 0; i < c.nu; ++i) {
        double sum = 0;
        for (int b = 0; b < k; ++b)
          for (int a = 0; a < k; ++a) sum += src[static_cast<std::size_t>(j * k + b) * s.nu + (i * k + a)];
        v[static_cast<std::size_t>(j) * c.nu + i] = static_cast<float>(sum / (k * k));
      }
  }
  return c;
}

RecordingResult write_recording(const std::string& source, const std::string& out, const RecordingOptions& o) {
  if (o.slice_stride < 1) throw InputError("--slice-stride", "must be >= 1, got " + std::to_string(o.slice_stride));
  if (!(o.every_s >= 0)) throw InputError("--every", "must be >= 0 s");
  if (!(o.to_s >= o.from_s)) throw InputError("--to", "must not be before --from");
  if (std::filesystem::absolute(source) == std::filesystem::absolute(out))
    throw InputError("--out", "\"" + out + "\" is the source file itself");
  SnapshotReader reader(source);
  const std::vector<double> times = reader.times();
  std::vector<std::size_t> keep;
  const double eps = 1e-9;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < o.from_s - eps || times[i] > o.to_s + eps) continue;
    if (!keep.empty() && times[i] < times[keep.back()] + o.every_s - eps) continue;
    keep.push_back(i);
  }
  if (keep.empty())
    throw InputError("--from", "no snapshot of \"" + source + "\" lies in [" + std::to_string(o.from_s) + ", " +
                                   std::to_string(o.to_s) + "] s");

  Json meta = reader.run_metadata();
  meta["recording"] = {{"source", std::filesystem::path(source).filename().string()},
                       {"slice_stride", o.slice_stride},
                       {"every_s", o.every_s},
                       {"keep_field", o.keep_field}};
  RecordingResult r;
  r.snapshots = keep.size();
  const std::string xmf = xdmf_path_for(out);
  std::vector<XdmfSnapshot> index;
  io::replace_atomically(out, [&](const std::string& temp) {
    SnapshotWriter::Options wo;
    wo.compact = true;
    wo.xdmf = false;  // written below, naming `out`, not the temp file
    SnapshotWriter w(temp, reader.scene_json(), meta, wo);
    for (std::size_t i : keep) {
      Frame f = reader.frame(i);
      if (!o.keep_field) f.field.reset();
      if (f.slice) {
        try {
          f.slice = std::make_shared<GasSlice>(coarsened_slice(*f.slice, o.slice_stride));
        } catch (const std::invalid_argument& e) {
          throw InputError("--slice-stride", std::string(e.what()) + " (" + std::to_string(f.slice->nu) + " x " +
                                                 std::to_string(f.slice->nv) + " cells)");
        }
      }
      w.write(f);
    }
  });
  index = SnapshotReader(out).index();
  write_xdmf(xmf, std::filesystem::path(out).filename().string(), index);
  r.source_bytes = std::filesystem::file_size(source);
  r.bytes = std::filesystem::file_size(out);
  return r;
}

}  // namespace bedlab
