/// @file rcrs-fire-agent: the fire-brigade team for an RCRS kernel (see agent/launcher.h and README).
#include "agent/launcher.h"

int main(int argc, char** argv) {
  return rcrs::agent::run_launcher(argc, argv);
}
