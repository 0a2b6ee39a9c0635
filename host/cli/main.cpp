// facet: microfacet BRDFs on OpenCL devices. One binary, git-style subcommands (cli/app.cpp).
#include "cli/app.h"

int main(int argc, char** argv) { return facet::cli::run(argc, argv); }
