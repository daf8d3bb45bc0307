// Copyright (c) 2026 The fpsmooth developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A file written through a text buffer of about a megabyte: the writers build lines in
// the buffer and hand it to the stream in large blocks.
#ifndef FPSMOOTH_BUFFERED_OUTPUT_H
#define FPSMOOTH_BUFFERED_OUTPUT_H

#include <fstream>
#include <string>

namespace fpsmooth {

class Buffered_output
{
public:
  explicit Buffered_output(const std::string& path) : stream_(path, std::ios::binary | std::ios::trunc) {}

  bool is_open() const { return bool(stream_); }

  // The text not yet written, to append to.
  std::string& buffer() { return buffer_; }

  // Writes the buffer out once it holds a megabyte.
  void flush_when_full()
  {
    if(buffer_.size() >= (std::size_t(1) << 20))
      flush();
  }

  // Writes `size` bytes at `data` after what the buffer holds.
  void write(const void* data, std::size_t size)
  {
    flush();
    stream_.write(static_cast<const char*>(data), std::streamsize(size));
  }

  // Writes what is left and closes the file; whether every write succeeded.
  bool close()
  {
    flush();
    stream_.flush();
    const bool ok = stream_.good();
    stream_.close();
    return ok && !stream_.fail();
  }

private:
  void flush()
  {
    stream_.write(buffer_.data(), std::streamsize(buffer_.size()));
    buffer_.clear();
  }

  std::ofstream stream_;
  std::string buffer_;
};

} // namespace fpsmooth

#endif
