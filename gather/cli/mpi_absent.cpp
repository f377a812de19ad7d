// gather/cli/cluster.h without MPI (CMake found none, or -DTHRIFTY_MPI=OFF): always one process. start() returns 1,
// so the other functions are never reached; they stop the program if they are.
#include <cstdlib>

#include "gather/cli/cluster.h"

namespace thrifty::cli::cluster {

int start() { return 1; }
int rank() { return 0; }
int size() { return 1; }
void finish() {}
void abort_all(int status) { std::_Exit(status); }
Ticket broadcast_ticket(const Ticket& ticket) { return ticket; }
std::vector<std::uint8_t> broadcast_bytes(std::vector<std::uint8_t> bytes, double& seconds) {
  seconds = 0.0;
  return bytes;
}
bool all_ready(bool ready) { return ready; }
std::vector<std::vector<std::uint8_t>> all_gather_bytes(std::vector<std::uint8_t> bytes, double& seconds) {
  seconds = 0.0;
  std::vector<std::vector<std::uint8_t>> all;
  all.push_back(std::move(bytes));
  return all;
}
Harvest render_tiles_everywhere(const gather::TiledRender*, const std::vector<gather::PixelRect>&, double,
                                scene::Progress&) {
  std::abort();
}
void serve_tiles(const gather::TiledRender*, const std::vector<gather::PixelRect>&, int, const std::string&, double) {
  std::abort();
}

}  // namespace thrifty::cli::cluster
