// Forwarding header, to be deleted once its callers outside render (cli, ui) include
// render/image_output.h: the file holds only image output, so it is named for that.
#pragma once

#include "render/image_output.h"
