// Gas fields of the CFD-DEM state for the views (GasSlice through the z mid-plane) and the
// HDF5 snapshots (GasField3D), cell-centred: "gas_velocity_y_m_per_s", "gas_speed_m_per_s",
// "pressure_Pa" (hydrostatic gas head removed, relative to the outlet) and "void_fraction".
#pragma once
#include "cfd/gas_state.h"
#include "model/frame.h"

namespace bedlab::cfd {

GasSlice make_gas_slice(const GasState& s);
GasField3D make_gas_field(const GasState& s);

}  // namespace bedlab::cfd
