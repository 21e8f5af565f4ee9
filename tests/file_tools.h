// File helpers of the tests: a file's content, and whether a resumed run
// wrote the same bytes as an uninterrupted one.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace test_tools
{
  inline std::string
  file_content(const std::string &file)
  {
    std::ifstream     in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  /// Whether both files exist, are not empty and hold the same bytes (the
  /// results of a resumed run against those of an uninterrupted one).
  inline bool
  same_file_content(const std::string &a, const std::string &b)
  {
    const std::string content = file_content(a);
    return !content.empty() && content == file_content(b);
  }
} // namespace test_tools
