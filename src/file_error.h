// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
#ifndef FPSMOOTH_FILE_ERROR_H
#define FPSMOOTH_FILE_ERROR_H

#include <stdexcept>
#include <string>

namespace fpsmooth {

// A failure about a file or its contents: the tool prints it and exits with code 2.
// Bytes of the file quoted in the reason are shown printable, so a hostile file cannot
// put control characters on the user's terminal.
struct File_error : std::runtime_error
{
  File_error(const std::string& file, const std::string& reason)
    : std::runtime_error(file + ": " + printable(reason))
  {}

  static std::string printable(std::string text)
  {
    for(char& c : text)
      if(static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
        c = '?';
    return text;
  }
};

} // namespace fpsmooth

#endif
