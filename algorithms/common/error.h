// One error type for everything a user can get wrong: the message names the file, line or
// option, and the CLI turns it into one line on stderr and a non-zero exit.
#pragma once
#include <stdexcept>
#include <string>

#include "diagnostics.h"

namespace umvr {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "file:line: what" (line 0 means the file as a whole), with the file's bytes that `what` may
// quote escaped (diagnostics.h) before a NUL could cut the message.
inline InputError inputError(const std::string& file, std::size_t line, const std::string& what) {
  return InputError(printableText(line ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what));
}

}  // namespace umvr
