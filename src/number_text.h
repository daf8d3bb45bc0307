// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers read from and written to text files: std::from_chars and std::to_chars (no
// locale, shortest round-trip output), with the leading '+' that from_chars refuses.
#ifndef FPSMOOTH_NUMBER_TEXT_H
#define FPSMOOTH_NUMBER_TEXT_H

#include <charconv>
#include <limits>
#include <string>
#include <string_view>

namespace fpsmooth {

// The text without a leading '+'.
inline std::string_view without_plus(std::string_view text)
{
  return !text.empty() && text.front() == '+' ? text.substr(1) : text;
}

// Whether `text` is, whole, an integer that fits a long long.
inline bool parse_integer(std::string_view text, long long& value)
{
  text = without_plus(text);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return !text.empty() && error == std::errc() && end == text.data() + text.size();
}

// Whether `text` is, whole, a real number (nan and inf included; a magnitude past
// double's range reads as an infinity).
inline bool parse_real(std::string_view text, double& value)
{
  text = without_plus(text);
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if(text.empty() || end != text.data() + text.size())
    return false;
  if(error == std::errc::result_out_of_range) // from_chars leaves value unset
    value = (text.front() == '-' ? -1 : 1) * std::numeric_limits<double>::infinity();
  return error == std::errc() || error == std::errc::result_out_of_range;
}

// Appends the shortest text that reads back as `value`.
template <typename Number>
void append_shortest(std::string& out, Number value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

} // namespace fpsmooth

#endif
