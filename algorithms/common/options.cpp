#include "options.h"

#include <cerrno>
#include <cstdlib>

#include "error.h"

namespace umvr {

Options Options::parse(const std::vector<std::string>& kvs) {
  Options o;
  for (const std::string& kv : kvs) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--option: expected KEY=VALUE, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    if (o.values_.count(key)) throw InputError("--option: '" + key + "' given twice");
    o.values_[key] = kv.substr(eq + 1);
  }
  return o;
}

void Options::declare(const std::string& key, const std::string& fallback, const std::string& accepted) {
  for (const Declared& d : declared_)
    if (d.key == key) return;
  declared_.push_back({key, fallback, accepted});
}

std::string Options::take(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  std::string accepted;
  for (const auto& a : allowed) accepted += (accepted.empty() ? "" : "|") + a;
  return takeDeclared(key, fallback, allowed, accepted);
}

std::string Options::takeDeclared(const std::string& key, const std::string& fallback,
                                  const std::vector<std::string>& allowed, const std::string& accepted) {
  declare(key, fallback, accepted);
  auto it = values_.find(key);
  if (it == values_.end()) return fallback;
  used_.insert(key);
  if (!allowed.empty()) {
    bool ok = false;
    std::string list;
    for (const auto& a : allowed) {
      ok |= a == it->second;
      list += (list.empty() ? "" : ", ") + a;
    }
    if (!ok) throw InputError("--option " + key + "=" + it->second + ": expected one of " + list);
  }
  return it->second;
}

bool Options::takeBool(const std::string& key, bool fallback) {
  // The synonyms are accepted but need not crowd the help.
  const std::string v = takeDeclared(key, fallback ? "1" : "0", {"0", "1", "true", "false", "on", "off"}, "0|1");
  return v == "1" || v == "true" || v == "on";
}

long Options::takeInt(const std::string& key, long fallback, long lo, long hi) {
  const std::string v =
      takeDeclared(key, std::to_string(fallback), {}, std::to_string(lo) + ".." + std::to_string(hi));
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end || errno || x < lo || x > hi)
    throw InputError("--option " + key + "=" + v + ": expected an integer in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "]");
  return x;
}

void Options::requireAllUsed(const std::string& algorithm) const {
  for (const auto& [k, v] : values_)
    if (!used_.count(k)) throw InputError("--option " + k + "=" + v + ": not an option of algorithm '" + algorithm + "'");
}

}  // namespace umvr
