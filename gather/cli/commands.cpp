// Placeholder until the command line lands.
#include "gather/cli/commands.h"

namespace thrifty::cli {
int run(int, char**) { return kExitInternal; }
}  // namespace thrifty::cli
