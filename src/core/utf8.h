#pragma once
// UTF-8 checks for text read from files and the command line: names, descriptions and values end in
// JSON, CSV and HTML, whose writers need valid UTF-8, so bad bytes are refused where they are read.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace ridersim::utf8 {

/// The offset of the first byte of `text` that does not start a valid UTF-8 sequence (overlong
/// forms, UTF-16 surrogates and code points above U+10FFFF are invalid), or nothing if all is valid.
inline std::optional<std::size_t> firstInvalid(std::string_view text) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const auto continuation = [&](std::size_t i) { return i < text.size() && (byte(i) & 0xC0) == 0x80; };
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char c = byte(i);
    std::size_t length = 0;
    unsigned lo = 0x80, hi = 0xBF;  // the accepted range of the second byte
    if (c < 0x80) length = 1;
    else if (c >= 0xC2 && c <= 0xDF) length = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      if (c == 0xE0) lo = 0xA0;       // overlong
      else if (c == 0xED) hi = 0x9F;  // surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      if (c == 0xF0) lo = 0x90;       // overlong
      else if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return i;
    }
    if (length > 1 && !(i + 1 < text.size() && byte(i + 1) >= lo && byte(i + 1) <= hi)) return i;
    for (std::size_t k = 2; k < length; ++k)
      if (!continuation(i + k)) return i;
    i += length;
  }
  return std::nullopt;
}

inline bool valid(std::string_view text) { return !firstInvalid(text).has_value(); }

/// `text` with every byte that is not valid UTF-8 written as \xNN, for messages.
inline std::string printable(std::string_view text) {
  std::string out;
  while (!text.empty()) {
    const auto bad = firstInvalid(text);
    if (!bad) {
      out += text;
      break;
    }
    out += text.substr(0, *bad);
    out += fmt::format("\\x{:02X}", static_cast<unsigned char>(text[*bad]));
    text.remove_prefix(*bad + 1);
  }
  return out;
}

/// `text` as it may be shown on a terminal: invalid UTF-8 bytes and control characters (C0, DEL and
/// the C1 range U+0080-U+009F) written as \xNN or \u00NN, so that a key or a value echoed in a
/// message cannot move the cursor, clear the screen or retitle the window (ESC c resets a terminal).
/// Line breaks and tabs are kept when `keepLineBreaks`, for messages that span lines on purpose.
inline std::string terminalSafe(std::string_view text, bool keepLineBreaks = false) {
  const std::string valid = printable(text);
  std::string out;
  out.reserve(valid.size());
  for (std::size_t i = 0; i < valid.size(); ++i) {
    const auto c = static_cast<unsigned char>(valid[i]);
    const bool kept = keepLineBreaks && (c == '\n' || c == '\t');
    if ((c < 0x20 && !kept) || c == 0x7F) {
      out += fmt::format("\\x{:02X}", c);
    } else if (c == 0xC2 && i + 1 < valid.size() && static_cast<unsigned char>(valid[i + 1]) <= 0x9F) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned char>(valid[i + 1]));  // C2 80..9F: U+0080..U+009F
      ++i;
    } else {
      out += valid[i];
    }
  }
  return out;
}

/// "not valid UTF-8 text: byte 0xNN at byte K" for messages.
inline std::string problem(std::string_view text) {
  const std::size_t at = firstInvalid(text).value_or(0);
  return fmt::format("not valid UTF-8 text (byte 0x{:02X} at byte {} of '{}')",
                     static_cast<unsigned char>(text[at]), at + 1, printable(text));
}

}  // namespace ridersim::utf8
