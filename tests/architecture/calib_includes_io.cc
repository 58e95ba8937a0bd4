// Must not compile: calib knows nothing of file formats.
#include "io/csv_table.h"
