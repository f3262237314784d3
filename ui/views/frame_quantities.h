// Per-particle and per-cell numbers the views colour by, computed from a Frame. No VTK.
#pragma once
#include <cstddef>
#include <vector>

#include "model/frame.h"
#include "views/view_options.h"

namespace bedlab::views {

constexpr int kVerticalAxis = 1;  // y is up in every scene (gravity (0, -g, 0))

// The value of `c` for every particle (size: diameter in mm; id stripes: band index
// floor(id * bands / (max_id + 1)) so that bands are contiguous id ranges).
std::vector<float> particle_values(const Frame& f, ColourBy c, int id_bands);

// Indices of the particles to draw: all, or those whose centre lies in the mid third of z.
std::vector<std::size_t> visible_particles(const Frame& f, bool clip_to_slab);

// Range for a colour bar: [min, max] of the values, symmetric about 0 (+-max |v|) when
// `symmetric`; a degenerate range is widened so the lookup table stays valid.
ColourRange data_range(const std::vector<float>& v, bool symmetric);
bool is_signed(ColourBy c);
bool is_signed(SliceField f);

// Cell values of `field` in the slice, or empty if the slice lacks it. Gas speed is
// computed from the velocity components when only those are present.
std::vector<float> slice_values(const GasSlice& s, SliceField field);

// The plane `normal_axis` = position cut through a 3-D field (nearest cell layer), in the
// same layout as the solver's slices; in-plane axes are the other two in increasing order.
GasSlice extract_slice(const GasField3D& g, int normal_axis, double position_m);

// The slice to draw for these options: the frame's own, or one resampled from Frame::field
// at options.slice_position_m. Null if the frame has no gas.
std::shared_ptr<const GasSlice> slice_for(const Frame& f, const ViewOptions& o);

}  // namespace bedlab::views
