// Text shown to the user about their input: bytes of a file echoed in a message are escaped
// (an escape sequence from a file must not reach the terminal, a NUL byte must not cut the
// message), and notes about input that was read but changed go to stderr in one format.
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace umvr {

// `text` with control bytes (C0, DEL, C1) and invalid UTF-8 shown as \xNN escapes; valid
// printable UTF-8 stays as it is, so escaping twice changes nothing. Longer than `maxBytes`:
// cut, with "...".
std::string printableText(std::string_view text, std::size_t maxBytes = std::string_view::npos);

// One line "umvr: note: <text>" on stderr (escaped).
void note(const std::string& text);

// Skip a UTF-8 byte-order mark at the start of a text file.
std::string_view withoutByteOrderMark(std::string_view text);

}  // namespace umvr
