// Last-resort recovery of snapshot groups whose parent link list (/snapshots) is unreadable:
// a run killed while HDF5 rewrote that group's header in place leaves it with a bad
// checksum, while every snapshot group written before is intact (never modified after its
// own write). The file's bytes are scanned for object-header signatures and each candidate is
// opened by address; `accept` decides which are complete snapshots. Internal to core/io.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <functional>
#include <vector>

namespace bedlab::h5 {

// Addresses (in file order) of the object headers for which accept(group_id) returned true.
std::vector<haddr_t> scan_for_groups(hid_t file, const std::vector<unsigned char>& bytes,
                                     const std::function<bool(hid_t group)>& accept);

}  // namespace bedlab::h5
