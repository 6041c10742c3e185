#pragma once
/// @file The error of a broken map or scenario file: it names the file, the element and (when known) the
/// line.

#include <stdexcept>
#include <string>

namespace rcrs::map {

/// A broken map or scenario (missing file, bad XML, dangling reference, bad number, bad geometry).
class MapError : public std::runtime_error {
 public:
  /// `file`: path or name of the document; `element`: e.g. `rcr:building gml:id="956"`; `line` 0 = unknown.
  MapError(std::string file, std::string element, int line, const std::string& problem);

  /// The file (or source name) the error is in.
  const std::string& file() const { return file_; }
  /// The element the error is about (empty for whole-file errors).
  const std::string& element() const { return element_; }
  /// The 1-based line of the element, or 0 when unknown.
  int line() const { return line_; }

 private:
  std::string file_;
  std::string element_;
  int line_ = 0;
};

}  // namespace rcrs::map
