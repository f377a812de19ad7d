// The thrifty executable. Everything it does lives in thrifty_cli (gather/cli/*.cpp) so tests can call it.
#include "gather/cli/commands.h"

int main(int argc, char** argv) { return thrifty::cli::run(argc, argv); }
