// Algorithm options given as --option KEY=VALUE. Every key must be consumed by the
// algorithm it is given to: an unknown or unused option is an error naming it.
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

namespace umvr {

class Options {
 public:
  // What an algorithm asked for: every take() records its key, default and accepted values,
  // so that `umvr render --help` lists each algorithm's options from the algorithm itself.
  struct Declared {
    std::string key, fallback, accepted;  // accepted: "a|b", "LO..HI", or "" for any
  };

  Options() = default;
  // Parse "KEY=VALUE" strings; throws InputError for a malformed or repeated one.
  static Options parse(const std::vector<std::string>& keyValues);
  void set(const std::string& key, const std::string& value) { values_[key] = value; }

  // Take a value (marking the key used); `allowed` lists the accepted values when not empty.
  std::string take(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed = {});
  bool takeBool(const std::string& key, bool fallback);
  long takeInt(const std::string& key, long fallback, long lo, long hi);

  // Throws InputError naming the first option nobody took.
  void requireAllUsed(const std::string& algorithm) const;
  const std::map<std::string, std::string>& values() const { return values_; }
  const std::vector<Declared>& declared() const { return declared_; }

 private:
  void declare(const std::string& key, const std::string& fallback, const std::string& accepted);
  std::string takeDeclared(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed,
                           const std::string& accepted);
  std::vector<Declared> declared_;
  std::map<std::string, std::string> values_;
  std::set<std::string> used_;
};

}  // namespace umvr
