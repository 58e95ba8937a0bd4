// Must not compile: calib knows nothing of COLMAP.
#include "sfm_bridge/colmap_camera.h"
