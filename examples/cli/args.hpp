// SPDX-License-Identifier: MIT
#pragma once
/// \file A small argument reader shared by the tandem subcommands.
///
/// Options are `--name value`, `--name=value` or flags `--name`; everything else is a
/// positional argument; `--` ends the options. A usage error throws UsageError, which the
/// tool turns into exit status 2.

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace tandem::cli {

/// A mistake in how the tool was called (exit status 2).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  /// `valued`: the options that take a value; `flags`: those that do not.
  Args(const std::vector<std::string>& argv, std::set<std::string> valued,
       std::set<std::string> flags = {})
      : valued_(valued) {
    flags.insert("help");
    bool options_done = false;
    for (std::size_t i = 0; i < argv.size(); ++i) {
      const std::string& a = argv[i];
      if (options_done || a.size() < 2 || a.rfind("--", 0) != 0) {
        positional_.push_back(a);
        continue;
      }
      if (a == "--") {
        options_done = true;
        continue;
      }
      std::string name = a.substr(2);
      std::optional<std::string> value;
      if (auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (flags.count(name) != 0) {
        if (value) throw UsageError("option --" + name + " takes no value");
        flags_.insert(name);
      } else if (valued.count(name) != 0) {
        if (!value) {
          if (i + 1 >= argv.size()) throw UsageError("option --" + name + " needs a value");
          value = argv[++i];
        }
        values_[name] = *value;
      } else {
        throw UsageError("unknown option --" + name);
      }
    }
  }

  bool flag(const std::string& name) const { return flags_.count(name) != 0; }
  std::optional<std::string> value(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) return std::nullopt;
    return it->second;
  }
  std::string value_or(const std::string& name, std::string fallback) const {
    return value(name).value_or(std::move(fallback));
  }
  /// The value of `name`, which must be one of `choices`.
  std::string choice(const std::string& name, const std::vector<std::string>& choices,
                     const std::string& fallback) const {
    std::string v = value_or(name, fallback);
    for (const auto& c : choices)
      if (c == v) return v;
    std::string list;
    for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
    throw UsageError("--" + name + " must be one of " + list + ", not '" + v + "'");
  }
  /// An integer option, with its range checked.
  long long integer(const std::string& name, long long fallback, long long lo, long long hi) const {
    auto v = value(name);
    if (!v) return fallback;
    std::size_t used = 0;
    long long x = 0;
    try {
      x = std::stoll(*v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != v->size() || v->empty() || x < lo || x > hi)
      throw UsageError("--" + name + " must be a whole number from " + std::to_string(lo) + " to " +
                       std::to_string(hi) + ", not '" + *v + "'");
    return x;
  }
  const std::vector<std::string>& positional() const { return positional_; }
  /// Does the command take `--name VALUE`? (For messages that name the option to raise.)
  bool accepts(const std::string& name) const { return valued_.count(name) != 0; }

 private:
  std::set<std::string> valued_;
  std::vector<std::string> positional_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace tandem::cli
