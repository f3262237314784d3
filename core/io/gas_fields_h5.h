// HDF5 form of the gas data of a snapshot (GasField3D -> group "gas", GasSlice -> "gas_slice").
// Internal to core/io; the layout is documented in hdf5_snapshots.h. Throws h5::H5Failure.
#pragma once
#include <hdf5.h>

#include <memory>

#include "io/h5_util.h"
#include "model/frame.h"

namespace bedlab::h5 {

void write_gas_field(hid_t snapshot_group, const GasField3D& field, Storage storage = Storage::exact);
void write_gas_slice(hid_t snapshot_group, const GasSlice& slice, Storage storage = Storage::exact);
// Null when the snapshot has none.
std::shared_ptr<const GasField3D> read_gas_field(hid_t snapshot_group);
std::shared_ptr<const GasSlice> read_gas_slice(hid_t snapshot_group);

}  // namespace bedlab::h5
