#pragma once
/// The JSON files the command line writes (OUT.stats.json, OUT-sheet.json), built as nlohmann-json values and
/// laid out for people: objects and arrays down to a depth on lines of their own, deeper ones on one line.
/// Private to gather/cli (nlohmann-json is seen by gather/cli/*.cpp alone).
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "lang/scene/statistics.h"

namespace thrifty::cli {

/// `value` as JSON text ending with a newline: containers above depth `one_line_from` (0: the whole value) open
/// a line per member, indented by two spaces a level; those at or below it are written on one line with ", " and
/// ": ". Bytes that are not UTF-8 in strings are replaced by U+FFFD, so the file is always valid JSON.
std::string json_text(const nlohmann::ordered_json& value, int one_line_from);

/// `text` as a JSON string, quotes included, escaped as json_text escapes it.
std::string json_string(std::string_view text);

/// A finite figure rounded to `digits` significant digits (an integer if it is one), or null: the files keep
/// only the digits their readers use.
nlohmann::ordered_json json_figure(double value, int digits);

/// OUT.stats.json: the figures as one flat object, keys in the order first set, 9 significant digits, null for a
/// figure that is not finite.
std::string statistics_json(const scene::Statistics& statistics);

}  // namespace thrifty::cli
