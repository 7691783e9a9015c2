// splinelab's entry point: the command line (src/app/commands) decides what runs.
#include "commands/commands.hpp"

#ifndef SPLINELAB_VERSION
#define SPLINELAB_VERSION "0.0.0"
#endif

int main(int argc, char** argv) { return splinelab::runCommandLine(argc, argv, SPLINELAB_VERSION); }
