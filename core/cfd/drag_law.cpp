#include "cfd/drag_law.h"

#include "cfd/beetstra_drag.h"
#include "cfd/difelice_drag.h"
#include "cfd/gidaspow_drag.h"
#include "common/errors.h"

namespace bedlab::cfd {

std::unique_ptr<DragLaw> make_drag_law(const std::string& name, bool polydisperse_correction) {
  if (name == "beetstra") return std::make_unique<BeetstraDrag>(polydisperse_correction);
  if (polydisperse_correction)
    throw InputError("gas.cfd.polydisperse_correction", "is available for gas.drag = \"beetstra\" only");
  if (name == "gidaspow") return std::make_unique<GidaspowDrag>();
  if (name == "difelice") return std::make_unique<DiFeliceDrag>();
  throw InputError("gas.drag", "= \"" + name + "\" is not a drag law; use \"beetstra\", \"gidaspow\" or \"difelice\"");
}

}  // namespace bedlab::cfd
