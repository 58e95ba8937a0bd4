// Positive control: calib may include calib.
#include "calib/geometry/rigid3.h"

boresight::Rigid3d ProbeIdentity() { return {}; }
