// Must not compile: io and sfm_bridge are siblings and do not see each other.
#include "sfm_bridge/colmap_camera.h"
