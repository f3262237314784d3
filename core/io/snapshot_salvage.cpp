#include "io/snapshot_salvage.h"

#include <cstring>

#include "io/h5_util.h"

namespace bedlab::h5 {

std::vector<haddr_t> scan_for_groups(hid_t file, const std::vector<unsigned char>& bytes,
                                     const std::function<bool(hid_t)>& accept) {
  std::vector<haddr_t> found;
  static const unsigned char kSig[4] = {'O', 'H', 'D', 'R'};  // version-2 object header
  for (std::size_t at = 0; at + 4 <= bytes.size(); ++at) {
    if (std::memcmp(&bytes[at], kSig, 4) != 0) continue;
    // A false match (the bytes "OHDR" inside raw data) fails its checksum and is skipped.
    Handle obj(H5Oopen_by_addr(file, static_cast<haddr_t>(at)));
    if (!obj.valid()) {
      last_error();
      continue;
    }
    bool ok = false;
    if (H5Iget_type(obj) == H5I_GROUP) {
      try {
        ok = accept(obj);
      } catch (const H5Failure&) {
        ok = false;
      }
    }
    last_error();
    if (ok) found.push_back(static_cast<haddr_t>(at));
  }
  return found;
}

}  // namespace bedlab::h5
