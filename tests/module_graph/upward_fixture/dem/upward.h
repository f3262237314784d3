// A DEM header that reaches up into the engine: the module graph check refuses it.
#pragma once
#include "engine/simulation.h"
