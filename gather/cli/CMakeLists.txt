# The thrifty executable: the only place that calls every stage.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER cli_sources EXCLUDE REGEX "/(main|mpi_transport|mpi_absent)\\.cpp$")
# MPI (mpirun tiles, gather/cli/cluster.h) lives in mpi_transport.cpp alone; without MPI, mpi_absent.cpp says
# "one process" and the binary works as before.
option(THRIFTY_MPI "Render with the ranks of mpirun when MPI is found" ON)
if(THRIFTY_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
if(THRIFTY_MPI AND MPI_CXX_FOUND)
  list(APPEND cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/mpi_transport.cpp)
  message(STATUS "thrifty: MPI found (${MPI_CXX_LIBRARY_VERSION_STRING}); mpirun renders tiles on every rank")
else()
  list(APPEND cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/mpi_absent.cpp)
  message(STATUS "thrifty: built without MPI")
endif()
if(THRIFTY_MPI AND MPI_CXX_FOUND)
  set_property(GLOBAL PROPERTY THRIFTY_HAVE_MPI ON)  # the tests labelled mpi run only then
endif()
add_library(thrifty_cli STATIC ${cli_sources})
target_include_directories(thrifty_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(thrifty_cli PUBLIC thrifty_lang thrifty_gather thrifty_export TBB::tbb)
# Header-only, seen by gather/cli/*.cpp alone (options, usage, the JSON files); no public header names them.
target_link_libraries(thrifty_cli PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
if(THRIFTY_MPI AND MPI_CXX_FOUND)
  target_link_libraries(thrifty_cli PRIVATE MPI::MPI_CXX)
endif()
target_compile_definitions(thrifty_cli PRIVATE THRIFTY_VERSION="${PROJECT_VERSION}")

add_executable(thrifty main.cpp)
target_link_libraries(thrifty PRIVATE thrifty_cli)
set_target_properties(thrifty PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
