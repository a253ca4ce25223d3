// Small, strict command-line parsing shared by the subcommands.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/commands.h"
#include "util/did_you_mean.h"

namespace omokage {

/// The parsed arguments of one subcommand.
struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string>
      values;                   ///< "--name VALUE" or "--name=VALUE"; key without "--"
  std::set<std::string> flags;  ///< "--name"

  bool Has(const std::string& name) const;
  std::optional<std::string> Get(const std::string& name) const;
  /// The value as a finite number; InputError naming the option otherwise.
  std::optional<double> GetDouble(const std::string& name) const;
  std::optional<int> GetInt(const std::string& name) const;
};

/// Parses `args` for `command`: `value_options` take a value, `flag_options` do not
/// ("-o" is accepted for "output"; "-h" for "help"). An unknown option is an InputError
/// with a did-you-mean.
ParsedArgs ParseArgs(const std::string& command, const Args& args,
                     const std::set<std::string>& value_options,
                     const std::set<std::string>& flag_options);

/// "WxH" -> {W, H}, "N" -> {N, N}; each in [1, 16384], else InputError.
std::pair<int, int> ParseSize(const std::string& option, const std::string& text);

/// "A,B,C" -> {A, B, C}: finite numbers within [low, high], at most `max_count` of them,
/// else InputError naming --`option` and showing `example`.
std::vector<double> ParseNumberList(const std::string& option, const std::string& text, double low,
                                    double high, size_t max_count, const std::string& example);

/// Value options of POSE and EXPR (docs/contract.md, "POSE and EXPR"): yaw, pitch, roll,
/// sample, expression, blink, gaze.
extern const std::set<std::string> kPoseAndExpressionOptions;

}  // namespace omokage
