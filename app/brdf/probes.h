// Forwarding header, to be deleted once its callers outside brdf (studies, ui) include
// brdf/extreme_regions.h or brdf/error_units.h, the files its two halves moved to.
#pragma once

#include "brdf/error_units.h"
#include "brdf/extreme_regions.h"
