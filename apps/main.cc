// Entry point of the `boresight` binary: dispatches to one command per sub-command.
#include "apps/command.h"

int main(int argc, char** argv) { return boresight::apps::Dispatch(argc, argv); }
