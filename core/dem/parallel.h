// The DEM's name for the shared parallel threshold (model/parallel_threshold.h).
#pragma once
#include "model/parallel_threshold.h"

namespace bedlab::dem {

using bedlab::loops::kMinParallel;
using bedlab::loops::kernel_threads;
using bedlab::loops::parallel;

}  // namespace bedlab::dem
