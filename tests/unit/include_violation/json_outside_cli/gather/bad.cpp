// Breaks one rule: nlohmann-json outside the command line (gather/cli/json_text.h).
#include <nlohmann/json.hpp>
