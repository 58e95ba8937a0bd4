// Positive control: io may include calib.
#include "calib/geometry/rigid3.h"

boresight::Rigid3d ProbeIoIdentity() { return {}; }
