// Breaks one rule: MPI outside gather/cli/mpi_transport.cpp.
#include <mpi.h>
