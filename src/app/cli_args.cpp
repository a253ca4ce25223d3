#include "app/cli_args.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "util/error.h"
#include "util/printable.h"

namespace omokage {

const std::set<std::string> kPoseAndExpressionOptions = {"yaw",        "pitch", "roll", "sample",
                                                         "expression", "blink", "gaze"};

bool ParsedArgs::Has(const std::string& name) const {
  return values.count(name) > 0 || flags.count(name) > 0;
}

std::optional<std::string> ParsedArgs::Get(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::optional<double> ParsedArgs::GetDouble(const std::string& name) const {
  auto text = Get(name);
  if (!text) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(text->c_str(), &end);
  if (text->empty() || *end != '\0' || !std::isfinite(value)) {
    throw InputError("--" + name + " wants a finite number, got '" + *text + "'");
  }
  return value;
}

std::optional<int> ParsedArgs::GetInt(const std::string& name) const {
  auto text = Get(name);
  if (!text) return std::nullopt;
  char* end = nullptr;
  const long value = std::strtol(text->c_str(), &end, 10);
  if (text->empty() || *end != '\0' || value < -1000000000L || value > 1000000000L) {
    throw InputError("--" + name + " wants a whole number, got '" + *text + "'");
  }
  return static_cast<int>(value);
}

namespace {

std::string OptionName(const std::string& arg) {
  if (arg == "-o") return "output";
  if (arg == "-h") return "help";
  return arg.substr(2);
}

}  // namespace

ParsedArgs ParseArgs(const std::string& command, const Args& args,
                     const std::set<std::string>& value_options,
                     const std::set<std::string>& flag_options) {
  ParsedArgs parsed;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool is_option =
        (arg.size() > 2 && arg.rfind("--", 0) == 0) || arg == "-o" || arg == "-h";
    if (!is_option) {
      parsed.positional.push_back(arg);
      continue;
    }
    std::string name = OptionName(arg);
    std::optional<std::string> inline_value;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (value_options.count(name)) {
      if (inline_value) {
        parsed.values[name] = *inline_value;
      } else if (i + 1 < args.size()) {
        parsed.values[name] = args[++i];
      } else {
        throw InputError(command + ": --" + name + " needs a value");
      }
    } else if (flag_options.count(name) && !inline_value) {
      parsed.flags.insert(name);
    } else {
      std::vector<std::string> known(value_options.begin(), value_options.end());
      known.insert(known.end(), flag_options.begin(), flag_options.end());
      const std::string guess = DidYouMean(name, known);
      throw InputError(command + ": unknown option '" + arg + "'" +
                       (guess.empty() ? "" : "; did you mean --" + guess + "?") +
                       " (see 'omokage " + command + " --help')");
    }
  }
  return parsed;
}

std::pair<int, int> ParseSize(const std::string& option, const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  const int read = std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra);
  const bool square =
      read == 1 && !text.empty() && text.find_first_not_of("0123456789") == std::string::npos;
  if (square) h = w;
  if (!(square || (read == 3 && (x == 'x' || x == 'X'))) || w < 1 || h < 1 || w > 16384 ||
      h > 16384) {
    throw InputError("--" + option +
                     " wants WIDTHxHEIGHT (or N for N by N) with each in 1..16384, e.g. 512x512; "
                     "got '" +
                     text + "'");
  }
  return {w, h};
}

namespace {

// 90 as "90", 0.5 as "0.5": numbers in messages as people write them.
std::string Shortest(double number) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", number);
  return text;
}

}  // namespace

std::vector<double> ParseNumberList(const std::string& option, const std::string& text, double low,
                                    double high, size_t max_count, const std::string& example) {
  std::vector<double> numbers;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double number = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !(number >= low && number <= high) ||
        numbers.size() >= max_count) {
      throw InputError("--" + option + " wants up to " + std::to_string(max_count) +
                       " numbers within " + Shortest(low) + ".." + Shortest(high) + " like " +
                       example + "; got '" + Printable(text) + "'");
    }
    numbers.push_back(number);
  }
  if (numbers.empty()) throw InputError("--" + option + " wants numbers like " + example);
  return numbers;
}

}  // namespace omokage
