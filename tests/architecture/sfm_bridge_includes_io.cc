// Must not compile: io and sfm_bridge are siblings and do not see each other.
#include "io/csv_table.h"
