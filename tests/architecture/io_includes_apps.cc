// Must not compile: io does not depend on the command line.
#include "apps/command.h"
